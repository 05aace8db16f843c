// merge/merge_passes.cpp — the three passes of the convex merge (paper Algorithm 4,
// docs/merge.md#the-passes), written for ccm from that description:
//   pass 1  remove unconstrained edges longest first when the merged face stays strictly convex;
//   pass 2  the same with perturbations within ε (vertex moves, cutting a degree-2 vertex);
//   pass 3  remove straight degree-2 vertices left over.
// Differences from the authors' program, on purpose: convexity is exact (orient2d > 0, no
// 0.01 rad slack); every perturbation is re-checked on every face around the moved vertex
// (strictly convex, angles kept) and is at most ε long; edges are popped from a priority queue
// (longest first, smaller index on ties), so edges made longer by a vertex removal are seen again.
//
// Why one greedy pass is enough for pass 1: the merge test of an edge depends only on the angles
// of its two faces at its endpoints, and those only grow while merging goes on. An edge refused
// once stays refused, so nothing needs re-queueing except edges that a removal made new.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "merge/merge_internal.hpp"

#include "ccm/predicates.hpp"

#include <algorithm>
#include <cmath>

namespace ccm::merge_detail {

bool Merger::corners_convex_at(const std::vector<std::uint32_t>& verts, std::size_t i) const {
    const std::size_t n = verts.size();
    return orient2d(pos_[verts[(i + n - 1) % n]], pos_[verts[i]], pos_[verts[(i + 1) % n]]) > 0;
}

bool Merger::angle_kept(Vec2 op, Vec2 oq, Vec2 orr, Vec2 p, Vec2 q, Vec2 r) const {
    const double now = corner_angle(p, q, r);
    // `required` below is at most the bound, and subtracting the allowance is monotone, so an
    // angle that meets the bound passes whatever the corner was before: the same decision
    // without the second atan2 and the orient2d.
    if (now >= bound_rad_ - kAngleRoundoffRad) return true;
    double required = bound_rad_;
    if (orient2d(op, oq, orr) > 0) required = std::min(bound_rad_, corner_angle(op, oq, orr));
    return now >= required - kAngleRoundoffRad;
}

// ---------------------------------------------------------------------------------------------
// Degree-2 vertices
// ---------------------------------------------------------------------------------------------

// The steps: whether w may go (straight, or a cut within the options), both faces kept without
// w, the removal, and in a merge attempt the corners at a and b made strictly convex.
bool Merger::try_remove_degree2(std::uint32_t w, bool full_check) {
    Degree2Removal r;
    if (!plan_degree2_removal(w, r)) return false;
    std::vector<std::uint32_t>& A = scratch_a_;
    std::vector<std::uint32_t>& B = scratch_b_;
    // Face A: w, b, ..., a. Face B: w, a, ..., b. Without w each must stay a strictly convex
    // polygon, and the two corners that change (at a and b) must keep their angles.
    face_vertices(r.e1, A);
    if (A.size() < 4) return false;
    if (r.x2 != kNoIndex) {
        face_vertices(r.x2, B);
        if (B.size() < 4) return false;
    }
    if (!r.exact) {
        if (!face_kept_without_first(A, r.pw, r.pb, r.pa, full_check)) return false;
        if (r.x2 != kNoIndex && !face_kept_without_first(B, r.pw, r.pa, r.pb, full_check)) return false;
    }
    remove_vertex(w, r.p1, r.e1);
    if (!r.exact && !full_check) {
        // Inside a journaled merge attempt (the caller rolls back on false): the corners at a and
        // b must be strictly convex in both faces. One of them may be straight only up to
        // rounding itself (a chain of Steiner points on one graph segment); a rounding-sized
        // nudge of that vertex fixes it.
        const auto corner_ok = [&](std::uint32_t in, std::uint32_t out) {
            const std::uint32_t q = origin_[out];
            if (orient2d(pos_[origin_[in]], pos_[q], pos_[head(out)]) > 0) return true;
            return degree_[q] >= 3 && try_move(q, in, out, false);
        };
        if (!corner_ok(prev_[r.p1], r.p1) || !corner_ok(r.p1, next_[r.p1])) return false;
        if (r.y2 != kNoIndex && (!corner_ok(prev_[r.y2], r.y2) || !corner_ok(r.y2, next_[r.y2]))) return false;
    }
    if (!r.exact) {
        ++pending_cuts_;
        pending_max_cut_ = std::max(pending_max_cut_, r.dist);
    }
    return true;
}

bool Merger::plan_degree2_removal(std::uint32_t w, Degree2Removal& r) const {
    if (degree_[w] != 2) return false;
    r.e1 = vert_edge_[w];  // w→b in face A
    if (r.e1 == kNoIndex) return false;
    r.p1 = prev_[r.e1];  // a→w in face A
    const std::uint32_t a = origin_[r.p1];
    const std::uint32_t b = head(r.e1);
    if (a == b) return false;
    r.x2 = twin_[r.p1];  // w→a in face B
    r.y2 = twin_[r.e1];  // b→w in face B
    if ((r.x2 == kNoIndex) != (r.y2 == kNoIndex)) return false;
    r.pa = pos_[a];
    r.pb = pos_[b];
    r.pw = pos_[w];
    const Vec2 pa = r.pa, pb = r.pb, pw = r.pw;
    const double o = orient2d(pa, pw, pb);
    const Vec2 d = pb - pa;
    const double len2 = dot(d, d);
    if (!(len2 > 0)) return false;
    const double t = dot(pw - pa, d) / len2;
    const bool between = t > 0 && t < 1;
    r.exact = (o == 0);
    if (r.exact) return between;  // else angle 0 or 2π: not a straight vertex (cannot happen in a valid mesh)
    const double dist_line = std::fabs(cross(d, pw - pa)) / std::sqrt(len2);
    const Vec2 da = pw - pa, db = pw - pb;
    const double dist_seg = between ? dist_line : std::sqrt(std::min(dot(da, da), dot(db, db)));
    const bool constrained = constrained_[r.p1] || constrained_[r.e1];
    if (constrained) {
        // Keep graph edges where they are: only a rounding-level kink may go.
        if (!(between && dist_line <= opt_.collinear_tolerance_px)) return false;
    } else if (graph_vertex_[w] || !(dist_seg <= opt_.max_cut_distance_px)) {
        // A free vertex (not on G) may be cut away at any distance from its chord up to the
        // option (the authors' collapse has no bound): G does not move. Cutting as soon as a
        // merge allows it, in pass 1 already, gives fewer faces than waiting for pass 2.
        return false;
    }
    r.dist = dist_seg;
    return true;
}

bool Merger::face_kept_without_first(std::vector<std::uint32_t>& F, Vec2 pw, Vec2 after, Vec2 before,
                                     bool full_check) const {
    const std::size_t n = F.size();  // F = [w, after, F2, ..., F(n-2), before]
    if (!angle_kept(pw, after, pos_[F[2]], before, after, pos_[F[2]])) return false;
    if (!angle_kept(pos_[F[n - 2]], before, pw, pos_[F[n - 2]], before, after)) return false;
    F.erase(F.begin());
    return !full_check || (corners_convex_at(F, 0) && corners_convex_at(F, F.size() - 1) && polygon_convex(F));
}

// ---------------------------------------------------------------------------------------------
// Vertex moves (pass 2)
// ---------------------------------------------------------------------------------------------

bool Merger::faces_ok_around(std::uint32_t w, Vec2 old_w, std::uint32_t merged_edge) {
    out_edges(w, ring_check_);
    const std::vector<std::uint32_t>& ring = ring_check_;
    std::vector<std::uint32_t>& L = scratch_b_;
    const auto old_at = [&](std::uint32_t v) { return v == w ? old_w : pos_[v]; };
    for (std::uint32_t e : ring) {
        L.clear();
        bool merged_face = false;
        std::uint32_t x = e;
        do {
            L.push_back(origin_[x]);
            merged_face = merged_face || x == merged_edge;
            x = next_[x];
        } while (x != e);  // L[0] == w
        const std::size_t n = L.size();
        if (n < 3) return false;
        for (std::size_t k : {n - 1, std::size_t{0}, std::size_t{1}}) {
            const std::uint32_t p = L[(k + n - 1) % n], q = L[k], r = L[(k + 1) % n];
            if (!(orient2d(pos_[p], pos_[q], pos_[r]) > 0)) return false;
            if (!angle_kept(old_at(p), old_at(q), old_at(r), pos_[p], pos_[q], pos_[r])) return false;
        }
        // The merged face may still be reflex at its other junction here; try_merge checks it
        // as a whole at the end.
        if (!merged_face && !polygon_convex(L)) return false;
    }
    return true;
}

// The steps: w's mobility (plan_move), the candidate positions nearest first, the first one
// every face around w accepts.
bool Merger::try_move(std::uint32_t w, std::uint32_t in, std::uint32_t out, bool perturb_pass) {
    MovePlan plan;
    if (!plan_move(w, in, out, perturb_pass, plan)) return false;
    MoveCandidates cands;
    if (plan.nudge) {
        nudge_candidates(plan, cands);
    } else {
        move_candidates(plan, cands);
    }
    return accept_first_move(w, plan, cands);
}

bool Merger::plan_move(std::uint32_t w, std::uint32_t in, std::uint32_t out, bool perturb_pass, MovePlan& plan) {
    plan.eps = opt_.perturb_distance_px;
    plan.a = origin_[in];
    plan.b = head(out);
    plan.pa = pos_[plan.a];
    plan.pb = pos_[plan.b];
    plan.pw = pos_[w];
    plan.d = plan.pb - plan.pa;
    plan.len2 = dot(plan.d, plan.d);
    if (!(plan.len2 > 0)) return false;

    // Mobility. Free: no constrained edge at w. Sliding: exactly two constrained edges, exactly
    // collinear on an axis-parallel line (the image border, mostly), along which a move keeps
    // the vertex exactly on the line. Otherwise w is fixed: moving it would move graph edges.
    out_edges(w, ring_move_);
    const std::vector<std::uint32_t>& ring = ring_move_;
    std::uint32_t cn[3];
    for (std::uint32_t e : ring) {
        if (constrained_[e]) {
            if (plan.ncons < 3) cn[plan.ncons] = head(e);
            ++plan.ncons;
        }
    }
    const std::uint32_t in_last = prev_[ring.back()];
    if (twin_[in_last] == kNoIndex) {  // open ring: the boundary in-edge is constrained too
        if (plan.ncons < 3) cn[plan.ncons] = origin_[in_last];
        ++plan.ncons;
    }
    // Nudge: w lies on a graph edge, the merged face's two edges at w are graph edges, and it is
    // straight up to rounding (a Steiner point the refinement put on a segment, or a crossing,
    // is a rounded construction). Moving it across the line by a rounding-sized step
    // (at most collinear_tolerance_px) makes the corner strictly convex without moving the graph
    // edge by more than that tolerance. Allowed in every pass: it is not a perturbation.
    const bool on_border = twin_[in_last] == kNoIndex;  // w may not leave the border
    if (!on_border && constrained_[in] && constrained_[out] &&
        std::fabs(cross(plan.d, plan.pw - plan.pa)) / std::sqrt(plan.len2) <= opt_.collinear_tolerance_px) {
        // Also at a T-junction (a third graph edge ends at w): the split segment is straight
        // through w only up to the rounding of the intersection point.
        plan.nudge = true;
        plan.eps = opt_.collinear_tolerance_px;
    } else if (!perturb_pass) {
        return false;
    } else if (plan.ncons == 2) {
        const Vec2 c0 = pos_[cn[0]], c1 = pos_[cn[1]], pw = plan.pw;
        if (orient2d(c0, pw, c1) != 0) return false;
        if (c0.x == pw.x && c1.x == pw.x) plan.slide = {0.0, 1.0};
        else if (c0.y == pw.y && c1.y == pw.y) plan.slide = {1.0, 0.0};
        else return false;
    } else if (plan.ncons != 0 || graph_vertex_[w]) {
        return false;
    }
    return true;
}

void Merger::nudge_candidates(const MovePlan& plan, MoveCandidates& cands) const {
    // Steps of 2, 8, 32, ... ulps of the coordinates, off the rounded foot point, to the right
    // of a→b (the side where the corner is convex).
    const Vec2 pw = plan.pw, d = plan.d;
    const double scale = std::max({1.0, std::fabs(pw.x), std::fabs(pw.y)}) * 0x1p-52;
    const double t = dot(pw - plan.pa, d) / plan.len2;
    const Vec2 foot = plan.pa + t * d;
    const Vec2 nr = (1.0 / std::sqrt(plan.len2)) * Vec2{d.y, -d.x};
    for (int k = 1; k <= 21 && cands.count < MoveCandidates::kMax; k += 2) {
        const Vec2 p = foot + (scale * static_cast<double>(1u << k)) * nr;
        const Vec2 disp = p - pw;
        const double dist = std::sqrt(dot(disp, disp));
        if (dist <= plan.eps) cands.at[cands.count] = {dist, cands.count, p}, ++cands.count;
    }
}

void Merger::move_candidates(const MovePlan& plan, MoveCandidates& cands) const {
    // Candidate displacements D, each tried a little beyond the chord a-b (factors below), so
    // the corner becomes strictly convex.
    const Vec2 pw = plan.pw, d = plan.d;
    const double kOvershoot[] = {1e-4, 1e-2, 0.1, 0.3};
    const auto add = [&](Vec2 disp) {
        const double len = std::sqrt(dot(disp, disp));
        if (!(len > 0)) return;
        for (double f : kOvershoot) {
            const double dist = len * (1.0 + f);
            if (dist > plan.eps || cands.count >= MoveCandidates::kMax) continue;
            Vec2 p = pw + (1.0 + f) * disp;
            if (plan.slide.x == 0.0 && plan.ncons == 2) p.x = pw.x;  // stay exactly on the line
            if (plan.slide.y == 0.0 && plan.ncons == 2) p.y = pw.y;
            cands.at[cands.count] = {dist, cands.count, p};
            ++cands.count;
        }
    };
    const double side = cross(d, pw - plan.pa);  // > 0: w left of a→b, i.e. the corner is reflex
    if (plan.ncons == 2) {
        const double den = cross(d, plan.slide);
        if (den != 0) add((-side / den) * plan.slide);
        return;
    }
    const double t = dot(pw - plan.pa, d) / plan.len2;
    const Vec2 foot = plan.pa + t * d;
    if (foot != pw) add(foot - pw);
    else add(1e-6 * Vec2{d.y, -d.x});  // exactly on the chord: step off it, to the right
    for (std::uint32_t e : ring_move_) {
        const std::uint32_t c = head(e);
        if (c == plan.a || c == plan.b) continue;
        const Vec2 dir = pos_[c] - pw;
        const double den = cross(d, dir);
        if (den == 0) continue;
        const double s = -side / den;
        if (s > 0 && s < 1) add(s * dir);
    }
}

bool Merger::accept_first_move(std::uint32_t w, const MovePlan& plan, MoveCandidates& cands) {
    MoveCandidate* const first = cands.at;
    std::sort(first, first + cands.count, [](const MoveCandidate& x, const MoveCandidate& y) {
        return x.dist != y.dist ? x.dist < y.dist : x.order < y.order;
    });
    const Vec2 pw = plan.pw;
    for (std::uint32_t i = 0; i < cands.count; ++i) {
        const Vec2 p = cands.at[i].p;
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
        if (!(orient2d(plan.pa, p, plan.pb) > 0)) continue;
        pos_[w] = p;  // tentative, not journaled: restored below unless accepted
        const bool ok = faces_ok_around(w, pw, merged_face_edge_);
        pos_[w] = pw;
        if (ok) {
            set_pos(w, p);
            moved_.push_back(w);
            pending_max_move_ = std::max(pending_max_move_, cands.at[i].dist);
            return true;
        }
    }
    return false;
}

// ---------------------------------------------------------------------------------------------
// One merge attempt
// ---------------------------------------------------------------------------------------------

bool Merger::try_merge(std::uint32_t h, bool perturb_pass) {
    if (!mergeable_edge(h)) return false;
    created_.clear();
    moved_.clear();
    pending_cuts_ = 0;
    pending_max_move_ = 0.0;
    pending_max_cut_ = 0.0;
    const std::uint32_t g = twin_[h];
    const std::uint32_t u = origin_[h];
    const std::uint32_t v = origin_[g];
    const std::uint32_t ph = prev_[h], nh = next_[h], pg = prev_[g], ng = next_[g];
    if (nh == g || ng == h) return false;  // a dangling edge: not a link between two faces
    merged_face_edge_ = ph;
    // The merged face M runs ... ph (→u), ng (u→), ..., pg (→v), nh (v→) ...: its only new
    // corners are at u (ph, ng) and at v (pg, nh).
    const double ou = orient2d(pos_[origin_[ph]], pos_[u], pos_[head(ng)]);
    const double ov = orient2d(pos_[origin_[pg]], pos_[v], pos_[head(nh)]);
    if (ou > 0 && ov > 0) {
        delete_edge(h);  // the common case: no journal, no allocation
        return true;
    }
    begin();
    delete_edge(h);
    bool ok = true;
    bool changed = false;
    const std::uint32_t junction[2][3] = {{u, ph, ng}, {v, pg, nh}};
    for (const auto& j : junction) {
        const std::uint32_t w = j[0], in = j[1], out = j[2];
        if (orient2d(pos_[origin_[in]], pos_[w], pos_[head(out)]) > 0) continue;
        if (degree_[w] == 2) {
            if (try_remove_degree2(w, false)) {  // M is checked as a whole below
                changed = true;
                continue;
            }
        } else if (try_move(w, in, out, perturb_pass)) {
            changed = true;
            continue;
        }
        ok = false;
        break;
    }
    if (ok && changed) {
        face_vertices(ph, scratch_a_);
        ok = polygon_convex(scratch_a_);
    }
    if (!ok) {
        rollback();
        created_.clear();
        moved_.clear();
        return false;
    }
    commit();
    return true;
}

void Merger::account_success() {
    stats.removed_straight += created_.size() - pending_cuts_;
    stats.cut_vertices += pending_cuts_;
    stats.moved_vertices += moved_.size();
    stats.max_move_px = std::max(stats.max_move_px, pending_max_move_);
    stats.max_cut_px = std::max(stats.max_cut_px, pending_max_cut_);
}

// ---------------------------------------------------------------------------------------------
// Passes
// ---------------------------------------------------------------------------------------------

void Merger::pass_merge() {
    start_queue();
    while (!queue_empty() && !target_reached()) {
        const QueueEntry top = queue_pop();
        if (!alive_[top.edge] || stamp_[top.edge] != top.stamp) continue;
        if (!try_merge(top.edge, false)) continue;
        ++stats.merges;
        account_success();
        for (std::uint32_t x : created_) push_edge(x);
    }
}

void Merger::pass_perturb() {
    start_queue();
    while (!queue_empty() && !target_reached()) {
        const QueueEntry top = queue_pop();
        if (!alive_[top.edge] || stamp_[top.edge] != top.stamp) continue;
        if (!try_merge(top.edge, true)) continue;
        ++stats.perturb_merges;
        account_success();
        // A merge (and a move) changes the angles of the faces around it: their edges get another
        // chance. Only successes push, so the loop ends after at most one pass per merge.
        const std::vector<std::uint32_t> moved = moved_;
        const std::vector<std::uint32_t> created = created_;
        push_face_edges(merged_face_edge_);
        for (std::uint32_t w : moved) push_edges_around(w);
        for (std::uint32_t x : created) push_edge(x);
    }
}

void Merger::pass_straight() {
    for (std::uint32_t w = 0; w < pos_.size(); ++w) {
        if (degree_[w] != 2) continue;
        created_.clear();
        pending_cuts_ = 0;
        pending_max_move_ = 0.0;
    pending_max_cut_ = 0.0;
        if (try_remove_degree2(w, true)) account_success();
    }
    created_.clear();
    moved_.clear();
}

}  // namespace ccm::merge_detail
