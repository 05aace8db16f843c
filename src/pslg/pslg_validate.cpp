// pslg/pslg_validate.cpp — the validator of segment refinement (CCM Algorithm 3's guarantees as
// stated in ccm/pslg.hpp and docs/pslg.md#guarantee-and-proof): planarity by exact orient2d,
// angles >= phi at every
// vertex, the border chain, vertices inside the image, and coverage of every input segment
// within epsilon. Independent of how the graph was built: it only reads the Pslg.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/predicates.hpp"
#include "pslg/pslg_internal.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace ccm {
namespace pslg_detail {

namespace {
constexpr double kAngleTolRad = 1e-9;
constexpr double kDistTolPx = 1e-6;

void note(PslgReport& rep, std::string what) { rep.add_problem(std::move(what)); }

std::string pt(Vec2 p) { return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")"; }

void fill_grid(Grid& grid, const Pslg& g, double width, double height) {
    grid.init(width, height, choose_cell_size(width, height, g.segments.size() + 4, 4.0));
    for (std::size_t i = 0; i < g.segments.size(); ++i)
        grid.add_segment(static_cast<std::uint32_t>(i), g.vertices[g.segments[i][0]], g.vertices[g.segments[i][1]],
                         1e-6);
}
}  // namespace

namespace {
// Whether the within-rho intervals of the edges `near` cover all of segment ab.
bool covered_within(const Pslg& g, const std::vector<std::uint32_t>& near, Vec2 a, Vec2 u, double len, double rho,
                    std::vector<std::pair<double, double>>& iv) {
    iv.clear();
    for (std::uint32_t e : near) {
        double lo, hi;
        if (within_interval(a, u, len, g.vertices[g.segments[e][0]], g.vertices[g.segments[e][1]], rho, lo, hi))
            iv.push_back({lo, hi});
    }
    std::sort(iv.begin(), iv.end());
    double reach = 0.0;
    for (const auto& x : iv) {
        if (x.first > reach + 1e-12) return false;
        reach = std::max(reach, x.second);
    }
    return reach >= len - 1e-12;
}
}  // namespace

double max_distance_to_graph(const Pslg& g, Grid& grid, Vec2 a, Vec2 b, double eps, bool& covered,
                             std::vector<std::uint32_t>& near, bool exact) {
    const double pad = eps + 1.0;
    grid.query_segment(a, b, pad, near);
    const double len = length(b - a);
    const Vec2 u = len > 0.0 ? (1.0 / len) * (b - a) : Vec2{1.0, 0.0};
    std::vector<std::pair<double, double>> iv;
    covered = covered_within(g, near, a, u, len, eps + kDistTolPx, iv);
    if (!exact) return covered ? eps : pad;
    // The largest distance is the smallest radius whose intervals cover the segment (the union
    // grows with the radius): bisection, to 1e-7 px.
    double lo = 0.0;
    double hi = eps + kDistTolPx;
    // Most segments are edges of G (distance ~0): try that first, it saves most of the steps.
    // The radius of that first try is kDistTolPx on purpose: a distance below the validator's
    // tolerance is reported as "on G" (docs/pslg.md#constants).
    if (covered && covered_within(g, near, a, u, len, kDistTolPx, iv)) {
        hi = kDistTolPx;
    } else if (covered) {
        lo = kDistTolPx;
    }
    if (!covered) {
        if (!covered_within(g, near, a, u, len, pad, iv)) return pad;
        lo = eps;
        hi = pad;
    }
    // Edges farther than hi from the whole segment cannot matter at smaller radii: drop them.
    near.erase(std::remove_if(near.begin(), near.end(),
                              [&](std::uint32_t e) {
                                  double l, h;
                                  return !within_interval(a, u, len, g.vertices[g.segments[e][0]],
                                                          g.vertices[g.segments[e][1]], hi, l, h);
                              }),
               near.end());
    while (hi - lo > 1e-7) {
        const double mid = 0.5 * (lo + hi);
        if (covered_within(g, near, a, u, len, mid, iv)) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    return hi;
}

// The coverage loop shared by build_pslg's distance report and the validator: for each segment
// (skipped when not finite or ignored, distance -1) its distance to G, the largest of them, and
// the indices of the segments not covered within epsilon.
void cover_segments(const Pslg& g, Grid& grid, int width, int height, const PslgOptions& options,
                    const std::vector<SegmentEnds>& segments, bool exact, std::vector<double>& out,
                    std::vector<std::size_t>& uncovered, double& worst) {
    std::vector<std::uint32_t> near;
    out.assign(segments.size(), -1.0);
    uncovered.clear();
    worst = 0.0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        Vec2 a = segments[i][0];
        Vec2 b = segments[i][1];
        if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) continue;
        if (!clip_or_ignore(a, b, width, height, options)) continue;
        bool covered = false;
        out[i] = max_distance_to_graph(g, grid, a, b, options.min_distance_px, covered, near, exact);
        worst = std::max(worst, out[i]);
        if (!covered) uncovered.push_back(i);
    }
}

void segment_distances(const Pslg& g, int width, int height, const PslgOptions& options,
                       const std::vector<SegmentEnds>& segments, std::vector<double>& out, std::size_t& uncovered,
                       double& worst) {
    Grid grid;
    fill_grid(grid, g, width, height);
    std::vector<std::size_t> missed;
    cover_segments(g, grid, width, height, options, segments, true, out, missed, worst);
    uncovered = missed.size();
}

}  // namespace pslg_detail

using namespace pslg_detail;

namespace {

// Vertices: inside the image, pairwise distinct.
void check_pslg_vertices(const Pslg& g, double W, double H, PslgReport& rep) {
    const std::size_t nv = g.vertices.size();
    for (std::size_t i = 0; i < nv; ++i) {
        const Vec2 p = g.vertices[i];
        if (!(p.x >= 0.0 && p.x <= W && p.y >= 0.0 && p.y <= H)) {
            ++rep.outside_vertices;
            note(rep, "vertex " + std::to_string(i) + " " + pt(p) + " is outside the image");
        }
    }
    std::vector<std::uint32_t> order(nv);
    for (std::size_t i = 0; i < nv; ++i) order[i] = static_cast<std::uint32_t>(i);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const Vec2 p = g.vertices[a], q = g.vertices[b];
        if (p.x != q.x) return p.x < q.x;
        if (p.y != q.y) return p.y < q.y;
        return a < b;
    });
    for (std::size_t i = 1; i < nv; ++i)
        if (g.vertices[order[i]] == g.vertices[order[i - 1]]) {
            ++rep.duplicate_vertices;
            note(rep, "vertices " + std::to_string(order[i - 1]) + " and " + std::to_string(order[i]) + " coincide at " +
                          pt(g.vertices[order[i]]));
        }
}

// Edges: valid indices, positive length, no duplicates. Returns each vertex's incident edges
// (the good ones) and counts the vertices without any.
std::vector<std::vector<std::uint32_t>> check_pslg_edges(const Pslg& g, PslgReport& rep) {
    const std::size_t nv = g.vertices.size();
    std::vector<std::vector<std::uint32_t>> inc(nv);
    std::vector<std::array<std::uint32_t, 2>> keys;
    for (std::size_t i = 0; i < g.segments.size(); ++i) {
        const auto s = g.segments[i];
        if (s[0] >= nv || s[1] >= nv || s[0] == s[1] || g.vertices[s[0]] == g.vertices[s[1]]) {
            ++rep.bad_edges;
            note(rep, "edge " + std::to_string(i) + " has a bad index or zero length");
            continue;
        }
        keys.push_back({std::min(s[0], s[1]), std::max(s[0], s[1])});
        inc[s[0]].push_back(static_cast<std::uint32_t>(i));
        inc[s[1]].push_back(static_cast<std::uint32_t>(i));
    }
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 1; i < keys.size(); ++i)
        if (keys[i] == keys[i - 1]) {
            ++rep.bad_edges;
            note(rep, "edge " + std::to_string(keys[i][0]) + "-" + std::to_string(keys[i][1]) + " is duplicated");
        }
    for (std::size_t i = 0; i < nv; ++i)
        if (inc[i].empty()) ++rep.isolated_vertices;
    return inc;
}

// Planarity of edges i and j: two edges may only share an endpoint, and then not overlap.
void check_pslg_edge_pair(const Pslg& g, std::size_t i, std::uint32_t j, PslgReport& rep) {
    const auto si = g.segments[i];
    const auto sj = g.segments[j];
    const Vec2 a = g.vertices[si[0]], b = g.vertices[si[1]];
    const Vec2 c = g.vertices[sj[0]], d = g.vertices[sj[1]];
    std::uint32_t shared = kNoIndex, oi = 0;
    if (si[0] == sj[0] || si[0] == sj[1]) {
        shared = si[0];
        oi = si[1];
    } else if (si[1] == sj[0] || si[1] == sj[1]) {
        shared = si[1];
        oi = si[0];
    }
    if (shared != kNoIndex) {
        const std::uint32_t oj = sj[0] == shared ? sj[1] : sj[0];
        const Vec2 s = g.vertices[shared], p = g.vertices[oi], q = g.vertices[oj];
        if (orient2d(s, p, q) == 0.0 && dot(p - s, q - s) > 0.0) {
            ++rep.crossing_edges;
            note(rep, "edges " + std::to_string(i) + " and " + std::to_string(j) + " overlap");
        }
        return;
    }
    if (!segments_meet(a, b, c, d)) return;
    // A vertex inside the other edge, or a crossing.
    const bool on = (orient2d(a, b, c) == 0.0 || orient2d(a, b, d) == 0.0 || orient2d(c, d, a) == 0.0 ||
                     orient2d(c, d, b) == 0.0);
    if (on) {
        ++rep.vertices_on_edges;
    } else {
        ++rep.crossing_edges;
    }
    note(rep, std::string(on ? "a vertex of edge " : "edge ") + std::to_string(i) +
                  (on ? " touches edge " : " crosses edge ") + std::to_string(j) + " near " + pt(a));
}

// Planarity: every pair of edges near each other, then the isolated vertices inside edges.
void check_pslg_planarity(const Pslg& g, Grid& grid, const std::vector<std::vector<std::uint32_t>>& inc,
                          PslgReport& rep) {
    std::vector<std::uint32_t> near;
    for (std::size_t i = 0; i < g.segments.size(); ++i) {
        grid.query_segment(g.vertices[g.segments[i][0]], g.vertices[g.segments[i][1]], 1e-6, near);
        for (std::uint32_t j : near)
            if (j > i) check_pslg_edge_pair(g, i, j, rep);
    }
    for (std::size_t v = 0; v < g.vertices.size(); ++v) {
        if (!inc[v].empty()) continue;
        grid.query_point(g.vertices[v], 1e-6, near);
        for (std::uint32_t j : near) {
            const Vec2 c = g.vertices[g.segments[j][0]], d = g.vertices[g.segments[j][1]];
            if (segments_meet(c, d, g.vertices[v], g.vertices[v])) {
                ++rep.vertices_on_edges;
                note(rep, "isolated vertex " + std::to_string(v) + " lies on edge " + std::to_string(j));
            }
        }
    }
}

// Angles: every angle between consecutive edges around a vertex is at least phi.
void check_pslg_angles(const Pslg& g, const std::vector<std::vector<std::uint32_t>>& inc, const PslgOptions& options,
                       PslgReport& rep) {
    const double phi = options.min_graph_angle_deg * kPi / 180.0;
    std::vector<double> dirs;
    for (std::size_t v = 0; v < g.vertices.size(); ++v) {
        if (inc[v].size() < 2) continue;
        dirs.clear();
        for (std::uint32_t e : inc[v]) {
            const std::uint32_t o = g.segments[e][0] == v ? g.segments[e][1] : g.segments[e][0];
            const Vec2 d = g.vertices[o] - g.vertices[v];
            dirs.push_back(std::atan2(d.y, d.x));
        }
        std::sort(dirs.begin(), dirs.end());
        for (std::size_t k = 0; k < dirs.size(); ++k) {
            const double gap = k + 1 < dirs.size() ? dirs[k + 1] - dirs[k] : dirs[0] + 2.0 * kPi - dirs[k];
            rep.min_angle_deg = std::min(rep.min_angle_deg, gap * 180.0 / kPi);
            if (gap < phi - kAngleTolRad) {
                ++rep.small_angles;
                note(rep, "angle of " + std::to_string(gap * 180.0 / kPi) + " deg at vertex " + std::to_string(v) + " " +
                              pt(g.vertices[v]));
            }
        }
    }
}

// Border: each side is the chain of edges through the vertices on it, corners included.
void check_pslg_border(const Pslg& g, double W, double H, const std::vector<std::vector<std::uint32_t>>& inc,
                       PslgReport& rep) {
    for (int side = 0; side < 4; ++side) {
        std::vector<std::pair<double, std::uint32_t>> on;
        for (std::size_t v = 0; v < g.vertices.size(); ++v) {
            const Vec2 p = g.vertices[v];
            const bool is_on = side == 0 ? p.y == 0.0 : side == 1 ? p.x == W : side == 2 ? p.y == H : p.x == 0.0;
            if (is_on) on.push_back({side % 2 == 0 ? p.x : p.y, static_cast<std::uint32_t>(v)});
        }
        std::sort(on.begin(), on.end());
        const double extent = side % 2 == 0 ? W : H;
        if (on.size() < 2 || on.front().first != 0.0 || on.back().first != extent) {
            ++rep.border_gaps;
            note(rep, "border side " + std::to_string(side) + " lacks a corner");
            continue;
        }
        for (std::size_t k = 1; k < on.size(); ++k) {
            const std::uint32_t a = on[k - 1].second, b = on[k].second;
            bool found = false;
            for (std::uint32_t e : inc[a])
                if ((g.segments[e][0] == a ? g.segments[e][1] : g.segments[e][0]) == b) found = true;
            if (!found) {
                ++rep.border_gaps;
                note(rep, "no border edge between vertices " + std::to_string(a) + " and " + std::to_string(b));
            }
        }
    }
}

}  // namespace

// The checks of the file header, in its order; the geometric ones only when every edge is
// well formed (they index the vertices through the edges).
PslgReport validate_pslg_corner_frame(const Pslg& g, int width, int height, const PslgOptions& options,
                                      const std::vector<SegmentEnds>& segments) {
    PslgReport rep;
    rep.input_segments = segments.size();
    if (width <= 0 || height <= 0) {
        ++rep.outside_vertices;
        note(rep, "image size is not positive");
        return rep;
    }
    const double W = width;
    const double H = height;
    check_pslg_vertices(g, W, H, rep);
    const std::vector<std::vector<std::uint32_t>> inc = check_pslg_edges(g, rep);
    if (rep.bad_edges != 0) return rep;
    Grid grid;
    fill_grid(grid, g, W, H);
    check_pslg_planarity(g, grid, inc, rep);
    check_pslg_angles(g, inc, options, rep);
    check_pslg_border(g, W, H, inc, rep);
    // Coverage: every input segment within epsilon of the graph.
    std::vector<std::size_t> missed;
    cover_segments(g, grid, width, height, options, segments, options.report_distances, rep.max_distance_px, missed,
                   rep.worst_distance_px);
    rep.uncovered_segments += missed.size();
    for (std::size_t i : missed)
        note(rep, "segment " + std::to_string(i) + " has a point " + std::to_string(rep.max_distance_px[i]) +
                      " px from the graph");
    return rep;
}

PslgReport validate_pslg(const Pslg& g, int width, int height, const PslgOptions& options,
                         const std::vector<Segment>& segments) {
    std::vector<SegmentEnds> shifted(segments.size());
    for (std::size_t i = 0; i < segments.size(); ++i) {
        shifted[i][0] = {segments[i].a.x + 0.5, segments[i].a.y + 0.5};
        shifted[i][1] = {segments[i].b.x + 0.5, segments[i].b.y + 0.5};
    }
    return validate_pslg_corner_frame(g, width, height, options, shifted);
}

}  // namespace ccm
