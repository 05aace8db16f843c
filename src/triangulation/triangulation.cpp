// triangulation/triangulation.cpp — constrained Delaunay triangulation of a (possibly unclean) PSLG.
//
// 1. Merge exactly equal vertices (sort by coordinates with an index tie-break).
// 2. Delaunay triangulation by incremental insertion in Hilbert-curve order with a walking point
//    location from the last insertion, Lawson flips, and ghost triangles for the hull
//    (docs/triangulation.md#delaunay-triangulation). Expected O(n log n) (the sort), O(1) per
//    insertion.
// 3. Segment insertion (docs/triangulation.md#segment-insertion): walk from a towards b through
//    the crossed triangles.
//    A vertex exactly on the open segment (orient2d = 0) splits it; a constrained edge crossed
//    is split at the (rounded) intersection, which becomes a `crossing` vertex; otherwise the
//    crossed edges are flipped away (Sloan 1993: flip when the quadrilateral is strictly
//    convex, requeue otherwise) and Delaunay is restored by Lawson flips of the new edges.
// 4. Domain: hull edges constrained (convex_hull) or exterior triangles eaten back to the
//    segments (enclosed_by_segments); then holes are eaten from their seed points.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/triangulation.hpp"

#include "triangulation/triangulation_internal.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ccm {
namespace {

using mesh_detail::kGhost;
using mesh_detail::LocateKind;
using mesh_detail::next3;
using mesh_detail::prev3;
using mesh_detail::Work;

constexpr double kMaxCoordinate = 1e60;

std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y) {
    // Position along the Hilbert curve of order 16 (the classic rotate-and-reflect recursion).
    constexpr std::uint32_t n = 1u << 16;
    std::uint64_t d = 0;
    for (std::uint32_t s = n / 2; s > 0; s /= 2) {
        const std::uint32_t rx = (x & s) ? 1u : 0u;
        const std::uint32_t ry = (y & s) ? 1u : 0u;
        d += static_cast<std::uint64_t>(s) * s * ((3u * rx) ^ ry);
        if (ry == 0) {
            if (rx == 1) {
                x = n - 1 - x;
                y = n - 1 - y;
            }
            std::swap(x, y);
        }
    }
    return d;
}

// One piece a-b of the input segment oa-ob being inserted (crossing points are rounded, so a
// piece may be a hair off its input segment's line).
struct SegmentPiece {
    std::uint32_t a, b, oa, ob;
    Vec2 pa, pb, poa, pob;
    bool is_piece;  // a-b is not the whole input segment
};

// Where the walk along a piece starts (triangle and the index of a in it), where it ends (b, or
// a vertex on the piece), and whether it split the piece at a crossed constrained edge instead.
struct SegmentWalk {
    std::uint32_t start = kNoIndex;
    int start_k = -1;
    std::uint32_t end = kNoIndex;
    bool split = false;
};

struct Builder {
    Work w;
    std::vector<VertexKind> kind;
    TriangulateReport* report = nullptr;
    std::size_t max_crossings = 0;
    double snap_distance = 0.0;
    // Segment pieces still to insert: (a, b, oa, ob) with oa-ob the input segment it lies on
    // (crossing points are rounded, so a piece may be a hair off its input segment's line).
    std::vector<std::array<std::uint32_t, 4>> pending;
    std::vector<std::uint32_t> scratch_star;
    std::vector<std::array<std::uint32_t, 2>> queue;
    std::vector<std::array<std::uint32_t, 2>> new_edges;

    Status insert_point(std::uint32_t v, std::uint32_t start, std::uint32_t& used_vertex);
    std::uint32_t real_triangle_at(std::uint32_t v);
    Status insert_segment(std::uint32_t a, std::uint32_t b, std::uint32_t oa, std::uint32_t ob);
    bool on_segment_line(const SegmentPiece& s, std::uint32_t q, double o_piece) const;
    bool queue_crosses(std::uint32_t from, std::uint32_t q) const;
    bool split_at_vertex_by_start(const SegmentPiece& s, SegmentWalk& walk);
    Status walk_crossed_edges(const SegmentPiece& s, SegmentWalk& walk);
    Status flip_crossed_edges(const SegmentPiece& s, std::uint32_t end);
    Status split_at_crossing(std::uint32_t a, std::uint32_t b, std::uint32_t oa, std::uint32_t ob, std::uint32_t t, int edge);
    void requeue_split_halves(std::uint32_t a, std::uint32_t b, std::uint32_t oa, std::uint32_t ob, std::uint32_t c,
                              std::uint32_t d, std::uint32_t x);
    void restore_delaunay();
};

std::uint32_t Builder::real_triangle_at(std::uint32_t v) {
    const std::uint32_t t = w.vertex_triangle[v];
    if (t != kNoIndex && !w.is_ghost(t)) return t;
    w.star(v, scratch_star);
    for (std::uint32_t t : scratch_star)
        if (!w.is_ghost(t)) return t;
    return w.last;
}

// Inserts point v; when it coincides with an existing vertex, reports that one instead.
Status Builder::insert_point(std::uint32_t v, std::uint32_t start, std::uint32_t& used_vertex) {
    const mesh_detail::Location loc = w.locate(w.points[v], start, false);
    used_vertex = v;
    switch (loc.kind) {
        case LocateKind::in_triangle:
        case LocateKind::outside:
            w.insert_in_triangle(loc.triangle, v);
            break;
        case LocateKind::on_edge:
            w.split_edge(loc.triangle, loc.edge, v);
            break;
        case LocateKind::on_vertex:
            used_vertex = loc.vertex;
            return Status::success();
        default:
            return Status::error(StatusCode::internal_error, "triangulate: point location failed");
    }
    w.last = real_triangle_at(v);
    return Status::success();
}

void Builder::restore_delaunay() { w.restore_delaunay(new_edges); }

// The intersection of lines ab and cd (a rounded construction; the exact predicates then
// place it in the mesh wherever it really falls), kept inside the bounding box of both
// segments (rounding can push it out).
Vec2 crossing_point(Vec2 pa, Vec2 pb, Vec2 pc, Vec2 pd) {
    const Vec2 r = pb - pa, s = pd - pc;
    const double den = cross(r, s);
    double u = den != 0.0 ? cross(pc - pa, s) / den : 0.5;
    if (!(u > 0.0)) u = 0.0;
    if (!(u < 1.0)) u = 1.0;
    Vec2 x = pa + u * r;
    x.x = std::min(std::max(x.x, std::max(std::min(pa.x, pb.x), std::min(pc.x, pd.x))),
                   std::min(std::max(pa.x, pb.x), std::max(pc.x, pd.x)));
    x.y = std::min(std::max(x.y, std::max(std::min(pa.y, pb.y), std::min(pc.y, pd.y))),
                   std::min(std::max(pa.y, pb.y), std::max(pc.y, pd.y)));
    return x;
}

// The constrained edge c-d of triangle t (edge `edge`) crosses piece a-b (of input segment
// oa-ob): both are split at their crossing point (snapped to an endpoint within snap_distance,
// else a new `crossing` vertex), and the four halves are queued.
Status Builder::split_at_crossing(std::uint32_t a, std::uint32_t b, std::uint32_t oa, std::uint32_t ob, std::uint32_t t, int edge) {
    const std::uint32_t c = w.tri[t][next3(edge)], d = w.tri[t][prev3(edge)];
    if (report->crossing_vertices >= max_crossings)
        return Status::error(StatusCode::limit_exceeded, "triangulate: more than " + std::to_string(max_crossings) +
                                                             " segment crossings (TriangulateOptions::max_crossing_vertices)");
    const Vec2 x = crossing_point(w.points[a], w.points[b], w.points[c], w.points[d]);
    // Snap to an endpoint within snap_distance: without it, nearly concurrent segments can make
    // an endless cascade of crossing vertices one ulp apart (each rounded crossing point makes a
    // new, slightly different crossing with the next segment).
    std::uint32_t snap = kNoIndex;
    double best = snap_distance * snap_distance;
    for (std::uint32_t e : {a, b, c, d}) {
        const Vec2 q = w.points[e] - x;
        const double d2 = dot(q, q);
        if (d2 <= best) {
            best = d2;
            snap = e;
        }
    }
    w.set_constrained(t, edge, false);
    if (snap != kNoIndex) {
        ++report->snapped_crossings;
        requeue_split_halves(a, b, oa, ob, c, d, snap);
        return Status::success();
    }
    const std::uint32_t v = static_cast<std::uint32_t>(w.points.size());
    w.points.push_back(x);
    w.vertex_triangle.push_back(kNoIndex);
    kind.push_back(VertexKind::crossing);
    std::uint32_t used = v;
    const Status st = insert_point(v, w.is_ghost(t) ? w.last : t, used);
    if (!st) return st;
    if (used != v) {  // rounded onto an existing vertex: use it
        w.points.pop_back();
        w.vertex_triangle.pop_back();
        kind.pop_back();
    } else {
        ++report->crossing_vertices;
    }
    // The unmarked edge c-d may survive (when x rounded onto another vertex) without having
    // been tested: requeue_split_halves restores the Delaunay property around it.
    requeue_split_halves(a, b, oa, ob, c, d, used);
    return Status::success();
}

// After splitting piece a-b (of oa-ob) and the unmarked edge c-d at vertex x: Delaunay restored
// around c-d, and the four halves queued.
void Builder::requeue_split_halves(std::uint32_t a, std::uint32_t b, std::uint32_t oa, std::uint32_t ob, std::uint32_t c,
                                   std::uint32_t d, std::uint32_t x) {
    new_edges.clear();
    new_edges.push_back({c, d});
    restore_delaunay();
    pending.push_back({a, x, oa, ob});
    pending.push_back({x, b, oa, ob});
    pending.push_back({x, d, c, d});
    pending.push_back({c, x, c, d});
}

// Step 3 for one piece: an existing edge is constrained; a vertex on the open piece splits it;
// otherwise the walk collects the crossed edges (splitting at a constrained one) and the flips
// clear them.
Status Builder::insert_segment(std::uint32_t a, std::uint32_t b, std::uint32_t oa, std::uint32_t ob) {
    if (a == b) return Status::success();
    std::uint32_t t;
    int k;
    if (w.find_edge(a, b, t, k)) {
        const int e = prev3(k);
        if (w.con[t][e]) ++report->merged_overlaps;
        w.set_constrained(t, e, true);
        return Status::success();
    }
    const SegmentPiece s{a, b, oa, ob, w.points[a], w.points[b], w.points[oa], w.points[ob], oa != a || ob != b};
    SegmentWalk walk;
    if (split_at_vertex_by_start(s, walk)) return Status::success();
    if (walk.start == kNoIndex) return Status::error(StatusCode::internal_error, "triangulate: lost a segment's start");
    const Status walked = walk_crossed_edges(s, walk);
    if (!walked || walk.split) return walked;
    return flip_crossed_edges(s, walk.end);
}

// q is on the segment when exactly on the piece's line, or exactly on the input segment's
// line (when the piece starts or ends at a rounded crossing point).
bool Builder::on_segment_line(const SegmentPiece& s, std::uint32_t q, double o_piece) const {
    return o_piece == 0 || (s.is_piece && q != s.oa && q != s.ob && orient2d(s.poa, s.pob, w.points[q]) == 0);
}

// Do all edges crossed so far strictly cross from-q? (Then from-q can replace the piece up to q.)
bool Builder::queue_crosses(std::uint32_t from, std::uint32_t q) const {
    const Vec2 pf = w.points[from], pq = w.points[q];
    for (const auto& e : queue) {
        const Vec2 e0 = w.points[e[0]], e1 = w.points[e[1]];
        const double s0 = orient2d(pf, pq, e0), s1 = orient2d(pf, pq, e1);
        const double s2 = orient2d(e0, e1, pf), s3 = orient2d(e0, e1, pq);
        if (!((s0 > 0 && s1 < 0) || (s0 < 0 && s1 > 0)) || !((s2 > 0 && s3 < 0) || (s2 < 0 && s3 > 0))) return false;
    }
    return true;
}

// Finds the triangle at a whose corner contains the direction to b (walk.start), or a vertex on
// the open piece next to a: then the piece is split there (both halves pending) and it returns true.
bool Builder::split_at_vertex_by_start(const SegmentPiece& s, SegmentWalk& walk) {
    w.star(s.a, scratch_star);
    for (std::uint32_t t : scratch_star) {
        if (w.is_ghost(t)) continue;
        const int ka = w.index_of(t, s.a);
        const std::uint32_t u = w.tri[t][next3(ka)], v = w.tri[t][prev3(ka)];
        const double ou = orient2d(s.pa, w.points[u], s.pb), ov = orient2d(s.pa, w.points[v], s.pb);
        for (std::uint32_t q : {u, v}) {
            const double o = q == u ? ou : ov;
            // Exact: the angles at a and at b of triangle a-q-b both acute (dot2d), i.e. q projects
            // inside the open segment, however long the segment is against q's distance to a or b.
            if (on_segment_line(s, q, o) && dot2d(w.points[q], s.pb, s.pa) > 0 && dot2d(w.points[q], s.pa, s.pb) > 0) {
                // q lies on the open segment ab (it is not b, or the edge would exist).
                ++report->vertices_on_segments;
                pending.push_back({q, s.b, s.oa, s.ob});
                pending.push_back({s.a, q, s.oa, s.ob});
                return true;
            }
        }
        if (ou > 0 && ov < 0) {
            walk.start = t;
            walk.start_k = ka;
        }
    }
    return false;
}

// Walks from walk.start towards b, collecting the crossed edges in `queue` (u right of a→b, v
// left). Ends at b, or at a vertex on the segment (walk.end, the rest pending), or splits at a
// crossed constrained edge (walk.split).
Status Builder::walk_crossed_edges(const SegmentPiece& s, SegmentWalk& walk) {
    queue.clear();
    std::uint32_t cur = walk.start;
    int edge = walk.start_k;
    std::uint32_t u = w.tri[cur][next3(edge)], v = w.tri[cur][prev3(edge)];
    walk.end = s.b;
    for (std::size_t guard = 0;; ++guard) {
        if (guard > w.tri.size()) return Status::error(StatusCode::internal_error, "triangulate: segment walk did not end");
        if (w.con[cur][edge]) {
            walk.split = true;
            return split_at_crossing(s.a, s.b, s.oa, s.ob, cur, edge);
        }
        queue.push_back({u, v});
        const std::uint32_t t = w.nbr[cur][edge];
        if (t == kNoIndex || w.is_ghost(t)) return Status::error(StatusCode::internal_error, "triangulate: segment left the hull");
        const int kt = w.opposite_index(t, u, v);
        const std::uint32_t q = w.tri[t][kt];
        if (q == s.b) return Status::success();
        const double oq = orient2d(s.pa, s.pb, w.points[q]);
        if (oq == 0 || (on_segment_line(s, q, oq) && queue_crosses(s.a, q))) {
            ++report->vertices_on_segments;
            pending.push_back({q, s.b, s.oa, s.ob});
            walk.end = q;
            return Status::success();
        }
        cur = t;
        if (oq > 0) {
            edge = next3(kt);
            v = q;
        } else {
            edge = prev3(kt);
            u = q;
        }
    }
}

// Flips the crossed edges away (Sloan): each flip of a strictly convex quadrilateral either
// removes a crossing or keeps it queued; a non-convex one waits for its neighbours. Then a-end
// is an edge: constrain it and restore Delaunay around the new edges.
Status Builder::flip_crossed_edges(const SegmentPiece& s, std::uint32_t end) {
    const Vec2 pe = w.points[end];
    new_edges.clear();
    std::size_t head = 0;
    const std::size_t max_iterations = 64 * (queue.size() + 4) * (queue.size() + 4);
    std::uint32_t t;
    int k;
    for (std::size_t iter = 0; head < queue.size(); ++iter) {
        if (iter > max_iterations) return Status::error(StatusCode::internal_error, "triangulate: segment flips did not end");
        const auto e = queue[head++];
        if (!w.find_edge(e[0], e[1], t, k)) return Status::error(StatusCode::internal_error, "triangulate: lost a crossed edge");
        const int i = prev3(k);
        const std::uint32_t p = w.tri[t][i];
        const std::uint32_t n = w.nbr[t][i];
        const std::uint32_t q = w.tri[n][w.opposite_index(n, e[0], e[1])];
        const double o1 = orient2d(w.points[p], w.points[q], w.points[e[0]]);
        const double o2 = orient2d(w.points[p], w.points[q], w.points[e[1]]);
        if (!((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0))) {
            queue.push_back(e);
            continue;
        }
        w.flip(t, i);
        const bool touches_end = p == s.a || p == end || q == s.a || q == end;
        const double op = orient2d(s.pa, pe, w.points[p]), oq = orient2d(s.pa, pe, w.points[q]);
        if (!touches_end && ((op > 0 && oq < 0) || (op < 0 && oq > 0)))
            queue.push_back({p, q});
        else
            new_edges.push_back({p, q});
    }
    if (!w.find_edge(s.a, end, t, k)) return Status::error(StatusCode::internal_error, "triangulate: segment missing after flips");
    w.set_constrained(t, prev3(k), true);
    restore_delaunay();
    return Status::success();
}

}  // namespace

namespace {

// Step 0: sizes within the limits, coordinates finite and small enough for the exact
// predicates, segment indices in range.
Status check_triangulate_input(const Pslg& pslg, const TriangulateOptions& options) {
    const std::size_t n = pslg.vertices.size();
    if (n > (std::size_t{1} << 30)) return Status::error(StatusCode::limit_exceeded, "triangulate: more than 2^30 vertices");
    if (pslg.segments.size() > static_cast<std::size_t>(options.limits.max_segments))
        return Status::error(StatusCode::limit_exceeded, "triangulate: " + std::to_string(pslg.segments.size()) +
                                                             " segments exceed Limits::max_segments");
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 p = pslg.vertices[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            return Status::error(StatusCode::invalid_argument, "triangulate: vertex " + std::to_string(i) + " has a non-finite coordinate");
        // incircle is a degree-4 polynomial of the coordinates: keep its terms far from overflow.
        if (std::fabs(p.x) > kMaxCoordinate || std::fabs(p.y) > kMaxCoordinate)
            return Status::error(StatusCode::invalid_argument, "triangulate: vertex " + std::to_string(i) +
                                                                   " has a coordinate beyond 1e60 (too large for the exact predicates)");
    }
    for (std::size_t i = 0; i < pslg.segments.size(); ++i)
        if (pslg.segments[i][0] >= n || pslg.segments[i][1] >= n)
            return Status::error(StatusCode::invalid_argument, "triangulate: segment " + std::to_string(i) + " has a vertex index out of range");
    for (std::size_t i = 0; i < pslg.holes.size(); ++i)
        if (!std::isfinite(pslg.holes[i].x) || !std::isfinite(pslg.holes[i].y))
            return Status::error(StatusCode::invalid_argument, "triangulate: hole " + std::to_string(i) + " has a non-finite coordinate");
    return Status::success();
}

// Step 1: merges exactly equal vertices into the builder's points; distinct vertices keep the
// order of their first occurrence. Fills report.vertex_map and `input_index` (the input vertex
// of each mesh vertex).
void merge_duplicate_vertices(const Pslg& pslg, Builder& builder, std::vector<std::uint32_t>& input_index,
                              TriangulateReport& report) {
    const std::size_t n = pslg.vertices.size();
    std::vector<std::uint32_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
    std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
        const Vec2 p = pslg.vertices[i], q = pslg.vertices[j];
        if (p.x != q.x) return p.x < q.x;
        if (p.y != q.y) return p.y < q.y;
        return i < j;
    });
    std::vector<std::uint32_t> representative(n);
    for (std::size_t r = 0; r < n; ++r) {
        const std::uint32_t i = order[r];
        representative[i] = (r > 0 && pslg.vertices[order[r - 1]] == pslg.vertices[i]) ? representative[order[r - 1]] : i;
    }
    report.vertex_map.assign(n, kNoIndex);
    Work& w = builder.w;
    w.points.reserve(n + n / 8 + 16);  // room for crossing vertices
    input_index.reserve(n + n / 8 + 16);
    for (std::size_t i = 0; i < n; ++i) {
        if (representative[i] == i) {
            report.vertex_map[i] = static_cast<std::uint32_t>(w.points.size());
            w.points.push_back(pslg.vertices[i]);
            input_index.push_back(static_cast<std::uint32_t>(i));
        } else {
            report.vertex_map[i] = report.vertex_map[representative[i]];
            ++report.merged_duplicate_vertices;
        }
    }
}

// Step 2a: the points in Hilbert-curve order (index tie-break keeps it a total order), as
// (curve position, point) pairs. Also sets the builder's crossing snap distance from the extent.
std::vector<std::pair<std::uint64_t, std::uint32_t>> hilbert_order(Builder& builder, const TriangulateOptions& options) {
    const std::vector<Vec2>& points = builder.w.points;
    double min_x = points[0].x, max_x = min_x, min_y = points[0].y, max_y = min_y;
    for (const Vec2& p : points) {
        min_x = std::min(min_x, p.x);
        max_x = std::max(max_x, p.x);
        min_y = std::min(min_y, p.y);
        max_y = std::max(max_y, p.y);
    }
    const double span = std::max(max_x - min_x, max_y - min_y);
    builder.snap_distance = options.crossing_snap_fraction_of_extent * span;
    const double scale = span > 0 && std::isfinite(span) ? 65535.0 / span : 0.0;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double fx = (points[i].x - min_x) * scale, fy = (points[i].y - min_y) * scale;
        const auto qx = static_cast<std::uint32_t>(std::min(65535.0, std::max(0.0, fx)));
        const auto qy = static_cast<std::uint32_t>(std::min(65535.0, std::max(0.0, fy)));
        keyed[i] = {hilbert_index(qx, qy), static_cast<std::uint32_t>(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    return keyed;
}

// Step 2b: the first triangle (the first two points in curve order and the first point not
// collinear with them, counter-clockwise) with its three ghost triangles. Sets `third` to the
// curve rank of its third corner.
Status make_first_triangle(const std::vector<std::pair<std::uint64_t, std::uint32_t>>& keyed, Work& w, std::size_t& third) {
    const std::size_t m = keyed.size();
    const std::uint32_t p0 = keyed[0].second;
    std::uint32_t p1 = keyed[1].second;
    third = 2;
    while (third < m && orient2d(w.points[p0], w.points[p1], w.points[keyed[third].second]) == 0) ++third;
    if (third == m) return Status::error(StatusCode::invalid_argument, "triangulate: all vertices are collinear");
    std::uint32_t p2 = keyed[third].second;
    if (orient2d(w.points[p0], w.points[p1], w.points[p2]) < 0) std::swap(p1, p2);
    w.tri.reserve(2 * m + 16);
    w.nbr.reserve(2 * m + 16);
    w.con.reserve(2 * m + 16);
    for (int i = 0; i < 4; ++i) w.new_triangle();
    w.tri[0] = {p0, p1, p2};
    w.nbr[0] = {2, 3, 1};
    w.tri[1] = {p1, p0, kGhost};
    w.nbr[1] = {3, 2, 0};
    w.tri[2] = {p2, p1, kGhost};
    w.nbr[2] = {1, 3, 0};
    w.tri[3] = {p0, p2, kGhost};
    w.nbr[3] = {2, 1, 0};
    for (std::uint32_t t = 0; t < 4; ++t) w.touch(t);
    w.vertex_triangle[p0] = w.vertex_triangle[p1] = w.vertex_triangle[p2] = 0;
    w.last = 0;
    return Status::success();
}

// Step 2: the Delaunay triangulation of the merged points, inserted in Hilbert-curve order.
Status insert_points_in_curve_order(Builder& builder, const TriangulateOptions& options) {
    Work& w = builder.w;
    const auto keyed = hilbert_order(builder, options);
    std::size_t third = 0;
    const Status first = make_first_triangle(keyed, w, third);
    if (!first) return first;
    const std::uint32_t p1 = w.tri[0][1], p2 = w.tri[0][2];  // the first triangle's other corners
    for (std::size_t r = 1; r < keyed.size(); ++r) {
        if (r == third) continue;
        const std::uint32_t v = keyed[r].second;
        if (v == p1 || v == p2) continue;
        std::uint32_t used = v;
        const Status st = builder.insert_point(v, w.last, used);
        if (!st) return st;
        if (used != v) return Status::error(StatusCode::internal_error, "triangulate: duplicate vertex after merging");
    }
    return Status::success();
}

// Step 3: the segments mapped to mesh vertices, zero-length ones and repeats dropped, then
// inserted one by one (with the pieces their splits leave pending).
Status insert_segments(const Pslg& pslg, Builder& builder, TriangulateReport& report) {
    std::vector<std::array<std::uint32_t, 2>> segments;
    segments.reserve(pslg.segments.size());
    for (const auto& s : pslg.segments) {
        std::uint32_t a = report.vertex_map[s[0]], b = report.vertex_map[s[1]];
        if (a == b) {
            ++report.dropped_zero_length_segments;
            continue;
        }
        if (a > b) std::swap(a, b);
        segments.push_back({a, b});
    }
    std::sort(segments.begin(), segments.end());
    const auto unique_end = std::unique(segments.begin(), segments.end());
    report.duplicate_segments = static_cast<std::size_t>(segments.end() - unique_end);
    segments.erase(unique_end, segments.end());
    for (std::size_t i = segments.size(); i-- > 0;) {
        builder.pending.push_back({segments[i][0], segments[i][1], segments[i][0], segments[i][1]});
        while (!builder.pending.empty()) {
            const auto s = builder.pending.back();
            builder.pending.pop_back();
            const Status st = builder.insert_segment(s[0], s[1], s[2], s[3]);
            if (!st) return st;
        }
    }
    return Status::success();
}

// Step 4: marks the triangles outside the domain (1): the ghosts, with options.domain ==
// enclosed_by_segments everything reached from them without crossing a segment, and with
// options.use_holes everything reached from each hole's seed point.
std::vector<std::uint8_t> mark_outside_triangles(const Pslg& pslg, const TriangulateOptions& options, Work& w) {
    const std::size_t total = w.tri.size();
    std::vector<std::uint8_t> outside(total, 0);
    std::vector<std::uint32_t> stack;
    for (std::uint32_t t = 0; t < total; ++t) {
        if (!w.is_ghost(t)) continue;
        outside[t] = 1;
        if (options.domain == TriangulateDomain::enclosed_by_segments) stack.push_back(t);
    }
    auto eat = [&]() {
        while (!stack.empty()) {
            const std::uint32_t t = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t s = w.nbr[t][k];
                if (s == kNoIndex || outside[s] || w.con[t][k]) continue;
                outside[s] = 1;
                stack.push_back(s);
            }
        }
    };
    eat();
    if (options.use_holes) {
        for (const Vec2& h : pslg.holes) {
            const mesh_detail::Location loc = w.locate(h, w.last, false);
            if (loc.kind == LocateKind::failed || loc.kind == LocateKind::outside) continue;
            if (outside[loc.triangle]) continue;
            outside[loc.triangle] = 1;
            stack.push_back(loc.triangle);
            eat();
        }
    }
    return outside;
}

// Step 4 (end): the mesh of the triangles inside the domain, renumbered in order; every edge without
// a neighbour is constrained. Moves the builder's points and kinds into `mesh`.
Status assemble_mesh(const std::vector<std::uint8_t>& outside, Builder& builder, std::vector<std::uint32_t>& input_index,
                     TriMesh& mesh, TriangulateReport& report) {
    Work& w = builder.w;
    const std::size_t total = w.tri.size();
    std::vector<std::uint32_t> new_index(total, kNoIndex);
    std::uint32_t kept = 0;
    for (std::uint32_t t = 0; t < total; ++t) {
        if (outside[t]) {
            if (!w.is_ghost(t)) ++report.removed_hole_triangles;
            continue;
        }
        new_index[t] = kept++;
    }
    if (kept == 0) return Status::error(StatusCode::invalid_argument, "triangulate: the holes and the exterior remove every triangle");
    TriMesh result;
    result.vertices = std::move(w.points);
    result.kind = std::move(builder.kind);
    result.input_index = std::move(input_index);
    result.input_index.resize(result.vertices.size(), kNoIndex);  // crossing vertices have no input vertex
    result.triangles.reserve(kept);
    result.neighbours.reserve(kept);
    result.constrained.reserve(kept);
    for (std::uint32_t t = 0; t < total; ++t) {
        if (new_index[t] == kNoIndex) continue;
        result.triangles.push_back(w.tri[t]);
        std::array<std::uint32_t, 3> nb;
        std::array<bool, 3> cn;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t s = w.nbr[t][k];
            nb[k] = s == kNoIndex ? kNoIndex : new_index[s];
            cn[k] = w.con[t][k] || nb[k] == kNoIndex;
        }
        result.neighbours.push_back(nb);
        result.constrained.push_back(cn);
    }
    mesh = std::move(result);
    return Status::success();
}

}  // namespace

// The steps of the file header's list. The mesh is built in the builder and moved into `mesh`
// only by the last step, so `mesh` stays empty when any step fails (triangulation.hpp).
Status triangulate(const Pslg& pslg, const TriangulateOptions& options, TriMesh& mesh, TriangulateReport& report) {
    mesh = TriMesh{};
    report = TriangulateReport{};
    report.input_vertices = pslg.vertices.size();
    const Status checked = check_triangulate_input(pslg, options);
    if (!checked) return checked;
    Builder builder;
    builder.report = &report;
    builder.max_crossings = options.max_crossing_vertices;
    std::vector<std::uint32_t> input_index;
    merge_duplicate_vertices(pslg, builder, input_index, report);
    const std::size_t m = builder.w.points.size();
    if (m < 3) return Status::error(StatusCode::invalid_argument, "triangulate: fewer than 3 distinct vertices");
    builder.kind.assign(m, VertexKind::input);
    builder.w.vertex_triangle.assign(m, kNoIndex);
    const Status delaunay = insert_points_in_curve_order(builder, options);
    if (!delaunay) return delaunay;
    const Status segments = insert_segments(pslg, builder, report);
    if (!segments) return segments;
    const std::vector<std::uint8_t> outside = mark_outside_triangles(pslg, options, builder.w);
    return assemble_mesh(outside, builder, input_index, mesh, report);
}

}  // namespace ccm
