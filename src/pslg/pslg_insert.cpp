// pslg/pslg_insert.cpp — inserting one segment into the growing graph G: the T-, L- and vertex
// plans for its ends, reverse T-junctions, clean crossings, cuts within r, revocation, commit.
// The overall method and why it keeps the guarantees: see pslg.cpp and ccm/pslg.hpp
// (CCM Algorithm 3; docs/pslg.md).
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/predicates.hpp"
#include "pslg/pslg_internal.hpp"

#include <algorithm>
#include <cmath>

namespace ccm {
namespace pslg_detail {

namespace {
// Rounding allowance when comparing arclengths computed along different routes (px).
constexpr double kTinyPx = 1e-9;

Vec2 unit(Vec2 v) {
    const double l = length(v);
    return l > 0.0 ? (1.0 / l) * v : Vec2{1.0, 0.0};
}

void merge_intervals(std::vector<Inserter::Interval>& iv) {
    // An interval of (nearly) zero length is a touch at distance exactly r: nothing to cut, and
    // cutting there would leave two coincident piece ends.
    iv.erase(std::remove_if(iv.begin(), iv.end(),
                            [](const Inserter::Interval& x) { return x.hi - x.lo <= kTinyPx; }),
             iv.end());
    std::sort(iv.begin(), iv.end(), [](const Inserter::Interval& a, const Inserter::Interval& b) {
        if (a.lo != b.lo) return a.lo < b.lo;
        return a.hi < b.hi;
    });
    std::size_t k = 0;
    for (std::size_t i = 0; i < iv.size(); ++i) {
        if (k > 0 && iv[i].lo <= iv[k - 1].hi) {
            iv[k - 1].hi = std::max(iv[k - 1].hi, iv[i].hi);
            iv[k - 1].grow = std::max(iv[k - 1].grow, iv[i].grow);
        } else {
            iv[k++] = iv[i];
        }
    }
    iv.resize(k);
}

bool contains(const std::vector<std::uint32_t>& v, std::uint32_t x) {
    return std::find(v.begin(), v.end(), x) != v.end();
}

// Distance from s to the union of the first n intervals of iv (merged: sorted, disjoint); 0
// inside. Binary search: only the intervals on either side of s can be nearest.
double gap_to(const std::vector<Inserter::Interval>& iv, std::size_t n, double s) {
    std::size_t lo = 0, hi = n;  // first interval with lo > s
    while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (iv[mid].lo > s) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    double best = 1e300;
    if (lo < n) best = iv[lo].lo - s;
    if (lo > 0) best = std::min(best, std::max(0.0, s - iv[lo - 1].hi));
    return best;
}
}  // namespace

// ---------------------------------------------------------------------------------------------
// The graph

Inserter::Inserter(int width, int height, const PslgOptions& o, std::size_t expected)
    : width_(width),
      height_(height),
      eps_(o.min_distance_px),
      r_(o.cut_fraction * o.min_distance_px),
      delta_(o.vertex_clearance_px),
      phi_(o.min_graph_angle_deg * kPi / 180.0) {
    const double cell = choose_cell_size(width_, height_, expected + 4, 2.0 * eps_);
    egrid_.init(width_, height_, cell);
    vgrid_.init(width_, height_, cell);
    const std::uint32_t c0 = add_vertex({0.0, 0.0});
    const std::uint32_t c1 = add_vertex({width_, 0.0});
    const std::uint32_t c2 = add_vertex({width_, height_});
    const std::uint32_t c3 = add_vertex({0.0, height_});
    add_edge(c0, c1, 0);
    add_edge(c1, c2, 1);
    add_edge(c2, c3, 2);
    add_edge(c3, c0, 3);
}

std::uint32_t Inserter::add_vertex(Vec2 p) {
    const std::uint32_t id = static_cast<std::uint32_t>(pos_.size());
    pos_.push_back(p);
    inc_.emplace_back();
    vgrid_.add_point(id, p);
    return id;
}

std::uint32_t Inserter::add_edge(std::uint32_t a, std::uint32_t b, int side) {
    const std::uint32_t id = static_cast<std::uint32_t>(edges_.size());
    edges_.push_back({a, b});
    side_.push_back(side);
    inc_[a].push_back(id);
    inc_[b].push_back(id);
    egrid_.add_segment(id, pos_[a], pos_[b], 0.0);
    return id;
}

std::uint32_t Inserter::split_edge(std::uint32_t e, Vec2 p) {
    // A split point on a border edge is put exactly on the border line, so that border vertices
    // are exactly collinear and inside the image.
    switch (side_[e]) {
        case 0: p.y = 0.0; break;
        case 1: p.x = width_; break;
        case 2: p.y = height_; break;
        case 3: p.x = 0.0; break;
        default: break;
    }
    const std::uint32_t v = add_vertex(p);
    const std::uint32_t b = edges_[e][1];
    edges_[e][1] = v;
    inc_[v].push_back(e);
    std::vector<std::uint32_t>& ib = inc_[b];
    ib.erase(std::find(ib.begin(), ib.end(), e));
    add_edge(v, b, side_[e]);  // also pushes the new id onto inc_[b] and inc_[v]
    return v;
}

void Inserter::move_dangling(std::uint32_t v, Vec2 p) {
    pos_[v] = p;
    vgrid_.add_point(v, p);
    const std::uint32_t e = inc_[v][0];
    egrid_.add_segment(e, pos_[edges_[e][0]], pos_[edges_[e][1]], 0.0);
}

void Inserter::output(Pslg& graph) const {
    graph.vertices = pos_;
    graph.segments.clear();
    graph.segments.reserve(edges_.size());
    for (const auto& e : edges_) graph.segments.push_back({std::min(e[0], e[1]), std::max(e[0], e[1])});
    graph.holes.clear();
}

bool Inserter::angles_ok_at(std::uint32_t w, Vec2 dir) const {
    for (std::uint32_t e : inc_[w]) {
        if (vector_angle(dir, pos_[other(e, w)] - pos_[w]) < phi_) return false;
    }
    return true;
}

bool Inserter::extension_clear(std::uint32_t v, Vec2 p, Vec2 q) {
    // The new stretch pq of v's edge must keep clearance delta from everything not at v.
    egrid_.query_segment(p, q, delta_, scratch2_);
    for (std::uint32_t e : scratch2_) {
        if (edges_[e][0] == v || edges_[e][1] == v) continue;
        const Vec2 a = pos_[edges_[e][0]];
        const Vec2 b = pos_[edges_[e][1]];
        if (segments_meet(p, q, a, b)) return false;
        if (dist_point_segment(a, p, q) < delta_ || dist_point_segment(b, p, q) < delta_ ||
            dist_point_segment(q, a, b) < delta_)
            return false;
    }
    return true;
}

// ---------------------------------------------------------------------------------------------
// Plans for an end of S

Inserter::EndPlan Inserter::plan_tee(Vec2 end, Vec2 dir, double len) {
    // The ray from `end` along `dir` for epsilon, plus a stub behind it (the end overshoots an
    // edge): whichever edge it meets nearest the end.
    EndPlan plan;
    const double back = std::min(eps_, 0.5 * len);
    const Vec2 r0 = end - back * dir;
    const Vec2 r1 = end + eps_ * dir;
    egrid_.query_segment(r0, r1, delta_, scratch2_);
    double best = 1e300;
    std::uint32_t best_e = kNoIndex;
    Vec2 best_p;
    for (std::uint32_t e : scratch2_) {
        const Vec2 a = pos_[edges_[e][0]];
        const Vec2 b = pos_[edges_[e][1]];
        if (!proper_crossing(r0, r1, a, b)) continue;
        const Vec2 p = line_intersection(end, end + dir, a, b);
        const double sigma = dot(p - end, dir);
        if (std::fabs(sigma) < best) {
            best = std::fabs(sigma);
            best_e = e;
            best_p = p;
        }
    }
    if (best_e == kNoIndex) return plan;
    const Vec2 a = pos_[edges_[best_e][0]];
    const Vec2 b = pos_[edges_[best_e][1]];
    const double theta = acute_angle(dir, b - a);
    if (theta < phi_) return plan;
    const double sigma = dot(best_p - end, dir);
    // A stub cut away must lie within r of the edge it is cut at; its far point is the end, and
    // the distance to the edge is convex along the stub and 0 at the cut.
    if (sigma < 0.0 && dist_point_segment(end, a, b) > r_) return plan;
    const double margin = delta_ / std::sin(theta);
    if (length(best_p - a) < margin || length(best_p - b) < margin) return plan;
    plan.kind = EndKind::tee;
    plan.point = best_p;
    plan.edge = best_e;
    return plan;
}

Inserter::EndPlan Inserter::plan_ell(Vec2 end, Vec2 dir, Vec2 far) {
    // A dangling end v of G near `end`: move both forward to the intersection of their lines.
    EndPlan plan;
    vgrid_.query_point(end, eps_, scratch_);
    double best = 1e300;
    for (std::uint32_t v : scratch_) {
        if (inc_[v].size() != 1) continue;
        const std::uint32_t e = inc_[v][0];
        if (side_[e] >= 0) continue;
        const Vec2 pv = pos_[v];
        const double d = length(pv - end);
        if (d > eps_ || d >= best) continue;
        const Vec2 pu = pos_[other(e, v)];
        const Vec2 dv = unit(pv - pu);
        if (acute_angle(dir, dv) < phi_) continue;
        const Vec2 p = line_intersection(end, end + dir, pu, pv);
        const double se = dot(p - end, dir);
        const double sv = dot(p - pv, dv);
        if (se < 0.0 || se > eps_ || sv < 0.0 || sv > eps_) continue;
        if (p.x < delta_ || p.y < delta_ || p.x > width_ - delta_ || p.y > height_ - delta_) continue;
        if (vector_angle(pu - p, far - p) < phi_) continue;
        if (!extension_clear(v, pv, p)) continue;
        best = d;
        plan.kind = EndKind::ell;
        plan.point = p;
        plan.edge = e;
        plan.vertex = v;
    }
    return plan;
}

Inserter::EndPlan Inserter::plan_vertex(Vec2 end, Vec2 far, std::uint32_t avoid) {
    EndPlan plan;
    vgrid_.query_point(end, eps_, scratch_);
    double best = 1e300;
    for (std::uint32_t w : scratch_) {
        if (w == avoid || inc_[w].empty()) continue;
        const double d = length(pos_[w] - end);
        if (d > eps_ || d >= best) continue;
        if (length(far - pos_[w]) <= delta_) continue;
        if (!angles_ok_at(w, unit(far - pos_[w]))) continue;
        best = d;
        plan.kind = EndKind::vertex;
        plan.point = pos_[w];
        plan.vertex = w;
        plan.deviation = d;
    }
    return plan;
}

// ---------------------------------------------------------------------------------------------
// Inserting S

void Inserter::plan_ends(Attempt& at) {
    const double len = length(at.B - at.A);
    const Vec2 u0 = unit(at.B - at.A);
    const Vec2 ends[2] = {at.A, at.B};
    const Vec2 outward[2] = {-1.0 * u0, u0};
    for (int k = 0; k < 2; ++k) {
        EndPlan& p = at.plan[k];
        p = plan_tee(ends[k], outward[k], len);
        if (p.kind == EndKind::none) p = plan_ell(ends[k], outward[k], ends[1 - k]);
        if (p.kind == EndKind::none) p = plan_vertex(ends[k], ends[1 - k], k == 1 ? at.plan[0].vertex : kNoIndex);
    }
    // Two plans on one edge or vertex would make S degenerate; two L stretches must not meet.
    EndPlan* plan = at.plan;
    if (plan[1].kind != EndKind::none && plan[0].kind != EndKind::none &&
        ((plan[1].edge != kNoIndex && plan[1].edge == plan[0].edge) ||
         (plan[1].vertex != kNoIndex && plan[1].vertex == plan[0].vertex)))
        plan[1] = EndPlan{};
    if (plan[0].kind == EndKind::ell && plan[1].kind == EndKind::ell &&
        segments_meet(pos_[plan[0].vertex], plan[0].point, pos_[plan[1].vertex], plan[1].point))
        plan[1] = EndPlan{};
}

// The steps: S' from the planned ends (a too short S' drops a plan), the ends' angles on S',
// the edges meeting S' at a junction (their far ends clear of S').
bool Inserter::place(Attempt& at) {
    EndPlan* plan = at.plan;
    at.P0 = plan[0].kind != EndKind::none ? plan[0].point : at.A;
    at.P1 = plan[1].kind != EndKind::none ? plan[1].point : at.B;
    at.L = length(at.P1 - at.P0);
    if (at.L <= delta_ && (plan[0].kind != EndKind::none || plan[1].kind != EndKind::none)) {
        plan[plan[1].kind != EndKind::none ? 1 : 0] = EndPlan{};
        return false;
    }
    at.u = unit(at.P1 - at.P0);
    // Where the input segment's own ends lie on S' (an extension reaches beyond them).
    at.s_orig0 = plan[0].kind == EndKind::tee || plan[0].kind == EndKind::ell ? dot(at.A - at.P0, at.u) : 0.0;
    at.s_orig1 = plan[1].kind == EndKind::tee || plan[1].kind == EndKind::ell ? dot(at.B - at.P0, at.u) : at.L;
    if (revoke_ends_at_small_angles(at)) return false;
    return !exclude_junction_edges(at);
}

bool Inserter::revoke_ends_at_small_angles(Attempt& at) {
    EndPlan* plan = at.plan;
    // The ends' angles, now on S' (the other end may have turned S).
    bool changed = false;
    for (int k = 0; k < 2; ++k) {
        const Vec2 here = k == 0 ? at.P0 : at.P1;
        const Vec2 away = k == 0 ? at.u : -1.0 * at.u;
        const EndPlan& p = plan[k];
        bool ok = true;
        if (p.kind == EndKind::tee) {
            const Vec2 a = pos_[edges_[p.edge][0]];
            const Vec2 b = pos_[edges_[p.edge][1]];
            const double th = acute_angle(away, b - a);
            ok = th >= phi_ && length(here - a) * std::sin(th) >= delta_ && length(here - b) * std::sin(th) >= delta_;
        } else if (p.kind == EndKind::ell) {
            ok = vector_angle(away, pos_[other(p.edge, p.vertex)] - here) >= phi_;
        } else if (p.kind == EndKind::vertex) {
            ok = angles_ok_at(p.vertex, away);
        }
        if (!ok) {
            plan[k] = EndPlan{};
            changed = true;
        }
    }
    return changed;
}

bool Inserter::exclude_junction_edges(Attempt& at) {
    EndPlan* plan = at.plan;
    // Edges that meet S' at a planned junction are not cuts; their far ends must stay clear.
    bool changed = false;
    at.excl_edges.clear();
    at.exempt.clear();
    for (int k = 0; k < 2; ++k) {
        const EndPlan& p = plan[k];
        std::vector<std::uint32_t> far_ends;
        if (p.kind == EndKind::tee) {
            at.excl_edges.push_back(p.edge);
        } else if (p.kind == EndKind::ell) {
            at.excl_edges.push_back(p.edge);
            at.exempt.push_back(p.vertex);
            far_ends.push_back(other(p.edge, p.vertex));
        } else if (p.kind == EndKind::vertex) {
            at.exempt.push_back(p.vertex);
            for (std::uint32_t e : inc_[p.vertex]) {
                at.excl_edges.push_back(e);
                far_ends.push_back(other(e, p.vertex));
            }
        }
        for (std::uint32_t f : far_ends) {
            if (dist_point_segment(pos_[f], at.P0, at.P1) < delta_) {
                plan[k] = EndPlan{};
                changed = true;
                break;
            }
        }
    }
    return changed;
}

void Inserter::find_reverse_tees(Attempt& at) {
    at.events.clear();
    at.stretches.clear();  // pairs: stretches G's edges grow by, which must not meet
    for (int k = 0; k < 2; ++k) {
        if (at.plan[k].kind != EndKind::ell) continue;
        at.stretches.push_back(pos_[at.plan[k].vertex]);
        at.stretches.push_back(at.plan[k].point);
    }
    if (at.give_up_events) return;
    // extension_clear below queries into scratch2_, so scratch_ stays intact for this loop.
    vgrid_.query_segment(at.P0, at.P1, eps_, scratch_);
    for (std::uint32_t v : scratch_) {
        if (inc_[v].size() != 1) continue;
        const std::uint32_t e = inc_[v][0];
        if (side_[e] >= 0) continue;
        if (contains(at.exempt, v) || contains(at.revoked, v) || contains(at.excl_edges, e)) continue;
        const Vec2 pv = pos_[v];
        const Vec2 pu = pos_[other(e, v)];
        const Vec2 dv = unit(pv - pu);
        if (!proper_crossing(pv, pv + eps_ * dv, at.P0, at.P1)) continue;
        const double th = acute_angle(dv, at.u);
        if (th < phi_) continue;
        const Vec2 q = line_intersection(at.P0, at.P1, pu, pv);
        const double s = dot(q - at.P0, at.u);
        const double margin = delta_ / std::sin(th);
        if (s < margin || s > at.L - margin) continue;
        if (dist_point_segment(pu, at.P0, at.P1) < delta_) continue;
        if (!extension_clear(v, pv, q)) continue;
        bool crosses = false;
        for (std::size_t i = 0; i + 1 < at.stretches.size(); i += 2)
            if (segments_meet(pv, q, at.stretches[i], at.stretches[i + 1])) crosses = true;
        if (crosses) continue;
        at.stretches.push_back(pv);
        at.stretches.push_back(q);
        Event ev;
        ev.s = s;
        ev.margin = margin;
        ev.point = q;
        ev.edge = e;
        ev.vertex = v;
        at.events.push_back(ev);
        at.excl_edges.push_back(e);
        at.exempt.push_back(v);
    }
}

void Inserter::find_crossings_and_cuts(Attempt& at) {
    at.bad.clear();
    at.refused_crossings = 0;
    egrid_.query_segment(at.P0, at.P1, r_, scratch_);
    for (std::uint32_t e : scratch_) {
        if (contains(at.excl_edges, e)) continue;
        const Vec2 a = pos_[edges_[e][0]];
        const Vec2 b = pos_[edges_[e][1]];
        if (!at.give_up_events && proper_crossing(at.P0, at.P1, a, b)) {
            const double th = acute_angle(at.u, b - a);
            if (th >= phi_) {
                const Vec2 p = line_intersection(at.P0, at.P1, a, b);
                const double s = dot(p - at.P0, at.u);
                const double margin = delta_ / std::sin(th);
                if (length(p - a) >= margin && length(p - b) >= margin && s >= margin && s <= at.L - margin) {
                    Event ev;
                    ev.s = s;
                    ev.margin = margin;
                    ev.point = p;
                    ev.edge = e;
                    at.events.push_back(ev);
                    continue;
                }
            }
            ++at.refused_crossings;
        }
        double lo, hi;
        if (within_interval(at.P0, at.u, at.L, a, b, r_, lo, hi)) at.bad.push_back({lo, hi});
    }
    vgrid_.query_segment(at.P0, at.P1, delta_, scratch_);
    for (std::uint32_t v : scratch_) {
        if (inc_[v].empty() || contains(at.exempt, v)) continue;
        double lo, hi;
        // Slightly under delta: the ends of a cleanly crossed edge sit at exactly >= delta.
        if (within_interval_point(at.P0, at.u, at.L, pos_[v], delta_ * (1.0 - 1e-6), lo, hi))
            at.bad.push_back({lo, hi});
    }
    // A very short cut (S' grazing something at nearly r or delta) would leave two piece ends
    // almost on top of each other: widen it to 2 delta where coverage allows (points moved into
    // the cut are within r + widening <= epsilon of G).
    const double widen = std::min(delta_, std::max(0.0, eps_ - r_ - at.deviation()));
    for (Interval& x : at.bad) {
        const double grow = std::min(widen, 0.5 * std::max(0.0, 2.0 * delta_ - (x.hi - x.lo)));
        if (x.hi - x.lo <= kTinyPx || grow <= 0.0) continue;
        x.lo = std::max(0.0, x.lo - grow);
        x.hi = std::min(at.L, x.hi + grow);
        x.grow = grow;
    }
    std::sort(at.events.begin(), at.events.end(), [](const Event& x, const Event& y) {
        if (x.s != y.s) return x.s < y.s;
        return x.edge < y.edge;
    });
}

// The steps: crowded events turned into cuts (or refused), the ends revoked that the cuts
// reach, the pieces between the cuts, the ends revoked whose piece is tiny.
bool Inserter::settle(Attempt& at) {
    if (!cut_crowded_events(at)) return false;
    if (revoke_ends_in_cuts(at)) return false;
    collect_pieces(at);
    return !revoke_ends_on_tiny_pieces(at);
}

bool Inserter::cut_crowded_events(Attempt& at) {
    // Events too near a cut or each other: crossings become cuts (within delta of their edge),
    // reverse T are refused (and the attempt redone without them). All in one sweep, repeated
    // only while new cuts appear (a new cut can crowd an event before it); one conversion per
    // sweep would be quadratic in the events of a long segment through a dense graph.
    bool refused = false;
    for (bool again = true; again;) {
        again = false;
        merge_intervals(at.bad);
        const std::size_t merged = at.bad.size();
        double prev_s = -1e300;
        for (Event& ev : at.events) {
            if (ev.cut) continue;
            bool crowded = ev.s - prev_s < delta_ || gap_to(at.bad, merged, ev.s) < ev.margin;
            for (std::size_t i = merged; i < at.bad.size() && !crowded; ++i)  // cuts of this sweep
                crowded = ev.s > at.bad[i].lo - ev.margin && ev.s < at.bad[i].hi + ev.margin;
            if (!crowded) {
                prev_s = ev.s;
                continue;
            }
            ev.cut = true;
            if (ev.vertex != kNoIndex) {
                at.revoked.push_back(ev.vertex);
                refused = true;
            } else {
                at.bad.push_back({std::max(0.0, ev.s - ev.margin), std::min(at.L, ev.s + ev.margin)});
                again = true;
            }
        }
        if (refused) return false;
    }
    return true;
}

bool Inserter::revoke_ends_in_cuts(Attempt& at) {
    EndPlan* plan = at.plan;
    // A planned end inside a cut (or with a cut across its extension) is revoked.
    bool changed = false;
    for (const Interval& x : at.bad) {
        if (plan[0].kind != EndKind::none &&
            x.lo <= std::max(0.0, plan[0].kind == EndKind::vertex ? 0.0 : at.s_orig0) + kTinyPx) {
            plan[0] = EndPlan{};
            changed = true;
        }
        if (plan[1].kind != EndKind::none &&
            x.hi >= std::min(at.L, plan[1].kind == EndKind::vertex ? at.L : at.s_orig1) - kTinyPx) {
            plan[1] = EndPlan{};
            changed = true;
        }
    }
    // A snap to a vertex turns S'; beyond epsilon - r that is only allowed without cuts.
    for (int k = 0; k < 2; ++k)
        if (plan[k].kind == EndKind::vertex && plan[k].deviation > eps_ - r_ && !at.bad.empty()) {
            plan[k] = EndPlan{};
            changed = true;
        }
    return changed;
}

void Inserter::collect_pieces(Attempt& at) {
    // Pieces: the complement of the cuts; Interval::grow holds the widening of the cuts on
    // either side (max), for the drop rule.
    at.pieces.clear();
    double cursor = 0.0;
    double left_grow = 0.0;
    for (const Interval& x : at.bad) {
        if (x.lo > cursor) at.pieces.push_back({cursor, x.lo, std::max(left_grow, x.grow)});
        cursor = std::max(cursor, x.hi);
        left_grow = x.grow;
    }
    if (cursor < at.L) at.pieces.push_back({cursor, at.L, left_grow});
}

bool Inserter::revoke_ends_on_tiny_pieces(Attempt& at) {
    EndPlan* plan = at.plan;
    // An attached piece must not be tiny (a needless short edge at a junction).
    bool changed = false;
    for (const Interval& pc : at.pieces) {
        if (pc.lo == 0.0 && plan[0].kind != EndKind::none && pc.hi - pc.lo < delta_) {
            plan[0] = EndPlan{};
            changed = true;
        }
        if (pc.hi == at.L && plan[1].kind != EndKind::none && pc.hi - pc.lo < delta_) {
            plan[1] = EndPlan{};
            changed = true;
        }
    }
    return changed;
}

std::uint32_t Inserter::commit_end(const EndPlan& p, PslgReport& report) {
    if (p.kind == EndKind::tee) {
        ++report.t_junctions;
        return split_edge(p.edge, p.point);
    }
    if (p.kind == EndKind::ell) {
        ++report.l_junctions;
        move_dangling(p.vertex, p.point);
        return p.vertex;
    }
    ++report.vertex_joins;
    return p.vertex;
}

void Inserter::commit(const Attempt& at, PslgReport& report) {
    report.crossings_cut += at.refused_crossings;
    for (const Event& ev : at.events)
        if (ev.cut) ++report.crossings_cut;
    const double slack = eps_ - r_ - at.deviation();
    const double orig_lo = std::max(0.0, at.s_orig0);
    const double orig_hi = std::min(at.L, at.s_orig1);
    std::size_t kept = 0;
    bool shortened = false;
    for (const Interval& x : at.bad)
        if (x.hi > orig_lo + kTinyPx && x.lo < orig_hi - kTinyPx) shortened = true;
    for (const Interval& pc : at.pieces) {
        const bool attached0 = pc.lo == 0.0 && at.plan[0].kind != EndKind::none;
        const bool attached1 = pc.hi == at.L && at.plan[1].kind != EndKind::none;
        const bool free0 = pc.lo == 0.0 && !attached0;
        const bool free1 = pc.hi == at.L && !attached1;
        bool has_event = false;
        for (const Event& ev : at.events)
            if (!ev.cut && ev.s > pc.lo && ev.s < pc.hi) has_event = true;
        // Dropping keeps coverage: every point of the piece is within (its distance to the
        // nearest cut) of a point within r + grow of G. Pieces with a junction are kept.
        const double piece_slack = slack - pc.grow;
        if (!attached0 && !attached1 && !has_event && piece_slack > 0.0 && !(free0 && free1)) {
            const double allowance = (free0 || free1) ? piece_slack : 2.0 * piece_slack;
            if (pc.hi - pc.lo <= allowance) {
                ++report.pieces_dropped;
                shortened = true;
                continue;
            }
        }
        ++kept;
        std::uint32_t prev = attached0 ? commit_end(at.plan[0], report) : add_vertex(at.P0 + pc.lo * at.u);
        for (const Event& ev : at.events) {
            if (ev.cut || !(ev.s > pc.lo && ev.s < pc.hi)) continue;
            std::uint32_t v;
            if (ev.vertex != kNoIndex) {
                move_dangling(ev.vertex, ev.point);
                v = ev.vertex;
                ++report.reverse_t_junctions;
            } else {
                v = split_edge(ev.edge, ev.point);
                ++report.crossings_split;
            }
            add_edge(prev, v, -1);
            prev = v;
        }
        const std::uint32_t last = attached1 ? commit_end(at.plan[1], report) : add_vertex(at.P0 + pc.hi * at.u);
        add_edge(prev, last, -1);
    }
    if (kept == 0) {
        ++report.segments_dropped;
    } else if (shortened) {
        ++report.segments_shortened;
    }
}

void Inserter::insert(Vec2 A, Vec2 B, PslgReport& report) {
    // One Attempt reused across insertions: its vectors keep their capacity (no allocation per
    // segment); every field is reset here.
    Attempt& at = attempt_;
    at.A = A;
    at.B = B;
    at.plan[0] = at.plan[1] = EndPlan{};
    at.revoked.clear();
    at.events.clear();
    at.bad.clear();
    at.pieces.clear();
    at.refused_crossings = 0;
    at.give_up_events = false;
    plan_ends(at);
    // Each failed round revokes a plan or a reverse T, so this ends; the cap is a safety net
    // (after it: no plans, no junctions, only cuts, which always settles). kMaxPlannedRounds is
    // far more than the two end plans and the few reverse T's of one segment can need; it bounds
    // the time only, never the result's guarantees (docs/pslg.md#constants).
    constexpr int kMaxPlannedRounds = 48;
    for (int round = 0;; ++round) {
        if (round > kMaxPlannedRounds && !at.give_up_events) {
            at.plan[0] = at.plan[1] = EndPlan{};
            at.give_up_events = true;
        }
        if (!place(at)) continue;
        find_reverse_tees(at);
        find_crossings_and_cuts(at);
        if (settle(at)) break;
    }
    commit(at, report);
}

}  // namespace pslg_detail
}  // namespace ccm
