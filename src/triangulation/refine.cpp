// triangulation/refine.cpp — Delaunay refinement to a minimum angle and a maximum area.
//
// Follows Ruppert (1995) and Shewchuk (2002, "Delaunay refinement algorithms for triangular mesh
// generation", CGTA 22) as described in docs/triangulation.md#delaunay-refinement:
// * encroached subsegments (diametral circle, or Chew's lens for fewer points) are split first:
//   at the midpoint, or on a power-of-two "concentric shell" around an endpoint that is an input
//   or crossing vertex, so that splits on segments meeting at a small angle line up and never
//   ping-pong;
// * bad triangles (smallest angle below the bound, or area above the bound) are taken shortest
//   edge first from a priority queue and get their circumcentre, or Üngör's off-centre when that
//   lies closer to the shortest edge (fewer triangles for the same angle bound);
// * a candidate point that would encroach a subsegment (tested on the boundary of its Delaunay
//   cavity before anything changes) or lies beyond a constrained edge is not inserted; the
//   subsegments are split instead and the triangle re-queued;
// * Miller–Pav–Walkington: a triangle whose shortest edge joins two subsegment vertices on
//   different segments at the same distance from their shared endpoint (a small input angle)
//   is not queued — refining it would only cascade towards the apex.
// Termination is guaranteed by the Steiner budget and the minimum edge length; at ≤ 20.7° and
// input angles ≥ 60° by Ruppert's theorem as well.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/triangulation.hpp"

#include "triangulation/triangulation_internal.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ccm {
namespace {

using mesh_detail::LocateKind;
using mesh_detail::next3;
using mesh_detail::prev3;
using mesh_detail::Work;

// The constants of the refinement (docs/triangulation.md#constants):
// Üngör's off-centre height over the shortest edge e is kOffCentreFactor·cot(α/2)·|e|. At
// 0.5·cot(α/2) the new triangle over e would have apex angle exactly α (bad by rounding as often
// as not); 0.475 = 0.95 × 0.5 puts it a little lower, so the new triangle is good with a margin
// (Triangle's value).
constexpr double kOffCentreFactor = 0.475;
// Chew's lens test is used below this bound only: its squared form is right while 2α < 90°, and
// from α = 45° on the lens would equal or contain the diametral circle and save nothing.
constexpr double kLensMaxAngleDeg = 45.0;
// Two shell points at a small input angle count as equidistant from its apex within this
// relative difference (0.1 %): shell points are rounded constructions, so their radii agree only
// to rounding, while two different shells differ by a factor 2.
constexpr double kShellRadiusTolerance = 0.001;

struct BadTriangle {
    double key;  // squared shortest edge: shortest first (bucketed, see BucketQueue)
    std::uint32_t t;
    std::array<std::uint32_t, 3> v;  // its vertices when queued: a changed triangle is skipped
};

/// The bad-triangle queue: 4096 FIFO buckets on a logarithmic scale of the key (two buckets
/// per factor 2 of the squared shortest edge), the smallest key's bucket first (shortest edge
/// first, docs/triangulation.md#the-bad-triangle-queue). O(1) per operation, and deterministic:
/// FIFO order within a bucket is insertion order.
class BucketQueue {
public:
    static constexpr int kBuckets = 4096;
    BucketQueue() : buckets_(kBuckets), heads_(kBuckets, 0) {}
    bool empty() const { return size_ == 0; }
    void push(const BadTriangle& b) {
        int e = 0;
        const double m = std::frexp(b.key, &e);  // key = m·2^e, m in [0.5, 1)
        int index = 2 * (e + 1100) + (m >= 0.7071067811865476 ? 1 : 0);
        index = std::min(kBuckets - 1, std::max(0, index));
        buckets_[index].push_back(b);
        lowest_ = std::min(lowest_, index);
        ++size_;
    }
    BadTriangle pop() {
        while (heads_[lowest_] == buckets_[lowest_].size()) ++lowest_;
        std::vector<BadTriangle>& bucket = buckets_[lowest_];
        const BadTriangle b = bucket[heads_[lowest_]++];
        if (heads_[lowest_] == bucket.size()) {
            bucket.clear();
            heads_[lowest_] = 0;
        }
        --size_;
        return b;
    }

private:
    std::vector<std::vector<BadTriangle>> buckets_;
    std::vector<std::size_t> heads_;
    int lowest_ = kBuckets;
    std::size_t size_ = 0;
};

struct Refiner {
    Work w;
    std::vector<VertexKind> kind;
    std::vector<std::uint32_t> seg_of;  // per vertex: original segment of a `segment` vertex
    std::vector<std::array<std::uint32_t, 3>> corner_segments;  // (min corner, max corner, id), sorted
    std::vector<std::array<std::uint32_t, 2>> segments;         // original segments' corner endpoints

    RefineOptions opt;
    RefineReport* report = nullptr;
    double good_cos2 = 0;   // cos² of the angle bound
    double lens_cos2 = 0;   // cos²(2α) for the lens test, or 0 for the circle
    double off_constant = 0;
    double min_edge2 = 0;
    std::size_t budget = 0;

    std::vector<std::array<std::uint32_t, 2>> encroached;  // subsegments to split (vertex pairs)
    BucketQueue bad;
    std::vector<std::uint32_t> star_scratch, cavity;
    std::vector<std::array<std::uint32_t, 2>> hits, restore_edges;
    std::vector<std::uint32_t> stamp;
    std::uint32_t epoch = 0;
    // Bad triangles (as vertex triples) refine_triangle had to leave as they are: the report
    // counts those still in the mesh at the end as blocked, not as unexplained.
    std::vector<std::array<std::uint32_t, 3>> given_up;

    bool is_corner(std::uint32_t v) const { return kind[v] == VertexKind::input || kind[v] == VertexKind::crossing; }
    Vec2 p(std::uint32_t v) const { return w.points[v]; }

    std::uint32_t segment_of_edge(std::uint32_t u, std::uint32_t v) const {
        if (kind[u] == VertexKind::segment) return seg_of[u];
        if (kind[v] == VertexKind::segment) return seg_of[v];
        const std::array<std::uint32_t, 3> key{std::min(u, v), std::max(u, v), 0};
        const auto it = std::lower_bound(corner_segments.begin(), corner_segments.end(), key);
        if (it != corner_segments.end() && (*it)[0] == key[0] && (*it)[1] == key[1]) return (*it)[2];
        return kNoIndex;
    }

    /// Does v encroach the subsegment u-x?
    bool encroaches(std::uint32_t u, std::uint32_t x, Vec2 v) const {
        const Vec2 a = p(u) - v, b = p(x) - v;
        const double d = dot(a, b);
        if (!(d < 0)) return false;
        if (lens_cos2 <= 0) return true;
        return d * d >= lens_cos2 * dot(a, a) * dot(b, b);
    }

    /// Queues the constrained edge (t, i) if an apex on either side encroaches it.
    void check_subsegment(std::uint32_t t, int i) {
        if (!w.con[t][i]) return;
        const std::uint32_t u = w.tri[t][next3(i)], x = w.tri[t][prev3(i)];
        bool hit = encroaches(u, x, p(w.tri[t][i]));
        const std::uint32_t s = w.nbr[t][i];
        if (!hit && s != kNoIndex) hit = encroaches(u, x, p(w.tri[s][w.opposite_index(s, u, x)]));
        if (hit) encroached.push_back({u, x});
    }

    bool splittable(std::uint32_t u, std::uint32_t x) const {
        const Vec2 d = p(x) - p(u);
        return dot(d, d) >= 4 * min_edge2;
    }

    /// Squared lengths of the edges of triangle v (edge k opposite vertex k) into l2, and the
    /// index of the shortest (the lowest index among equals).
    int shortest_edge(const std::array<std::uint32_t, 3>& v, double l2[3]) const {
        for (int k = 0; k < 3; ++k) {
            const Vec2 e = p(v[prev3(k)]) - p(v[next3(k)]);
            l2[k] = dot(e, e);
        }
        int s = 0;
        if (l2[1] < l2[s]) s = 1;
        if (l2[2] < l2[s]) s = 2;
        return s;
    }

    /// Above the caller's varying area bound (RefineOptions::max_area_of_triangle), if any.
    bool above_varying_bound(const std::array<std::uint32_t, 3>& v, double area) const {
        if (!opt.max_area_of_triangle) return false;
        const double bound = opt.max_area_of_triangle(opt.max_area_context, p(v[0]), p(v[1]), p(v[2]));
        return bound > 0 && area > bound;
    }

    /// Is triangle t bad, and with which key; `skip` set when the MPW rule exempts it.
    bool classify(std::uint32_t t, double& key, bool& exempt) const {
        const auto& v = w.tri[t];
        double l2[3];
        const int s = shortest_edge(v, l2);
        key = l2[s];
        exempt = false;
        const Vec2 a = p(v[next3(s)]) - p(v[s]), b = p(v[prev3(s)]) - p(v[s]);
        const double d = dot(a, b);
        const bool bad_angle = d > 0 && d * d > good_cos2 * l2[next3(s)] * l2[prev3(s)];
        const double area = 0.5 * std::fabs(cross(a, b));
        const bool bad_area = (opt.max_area_px2 > 0 && area > opt.max_area_px2) || above_varying_bound(v, area);
        if (!bad_angle && !bad_area) return false;
        if (bad_area) return true;  // the small-angle exemption is for angles only
        // Miller–Pav–Walkington: both ends of the shortest edge on different segments that share
        // an endpoint, at equal distance from it (one concentric shell).
        const std::uint32_t e0 = v[next3(s)], e1 = v[prev3(s)];
        if (kind[e0] == VertexKind::segment && kind[e1] == VertexKind::segment && seg_of[e0] != seg_of[e1]) {
            const auto& s0 = segments[seg_of[e0]];
            const auto& s1 = segments[seg_of[e1]];
            for (std::uint32_t j : {s0[0], s0[1]})
                if (j == s1[0] || j == s1[1]) {
                    const Vec2 d0 = p(e0) - p(j), d1 = p(e1) - p(j);
                    const double r0 = std::sqrt(dot(d0, d0)), r1 = std::sqrt(dot(d1, d1));
                    // Only at a small input angle (below 60°, where the termination proofs stop):
                    // elsewhere the triangle is an ordinary bad triangle.
                    const bool small_angle = dot(d0, d1) > 0.5 * r0 * r1;
                    // "Equidistant" up to rounding (kShellRadiusTolerance).
                    if (small_angle && std::fabs(r0 - r1) <= kShellRadiusTolerance * std::max(r0, r1))
                        exempt = true;
                }
        }
        return true;
    }

    /// Below the resolution refinement works at: the shortest edge or the smallest altitude is
    /// under min_edge_length_px (a vertex a hair from an edge, e.g. where rounded crossing points
    /// make a segment bend by an ulp). Splitting such triangles only makes more of them.
    bool too_small(std::uint32_t t, double shortest2) const {
        if (shortest2 < min_edge2) return true;
        const auto& v = w.tri[t];
        const Vec2 a = p(v[1]) - p(v[0]), b = p(v[2]) - p(v[0]), c = p(v[2]) - p(v[1]);
        const double longest2 = std::max({dot(a, a), dot(b, b), dot(c, c)});
        const double twice_area = std::fabs(cross(a, b));
        return twice_area * twice_area < min_edge2 * longest2;  // altitude² < min_edge²
    }

    void queue_triangle(std::uint32_t t) {
        double key;
        bool exempt;
        if (!classify(t, key, exempt) || exempt) return;
        if (too_small(t, key)) return;  // left below the bound
        bad.push({key, t, w.tri[t]});
    }

    void after_insert(std::uint32_t v, bool off_line_split) {
        if (off_line_split) {
            // The edges at v are Delaunay when v lies exactly where the topology says (inside
            // its triangle or on its edge), but a subsegment split point is a rounded
            // construction a hair off the subsegment: re-check them (and what they flip).
            w.star(v, star_scratch);
            for (std::uint32_t t : star_scratch) {
                const int k = w.index_of(t, v);
                restore_edges.push_back({v, w.tri[t][next3(k)]});
            }
            w.restore_delaunay(restore_edges);
        }
        w.star(v, star_scratch);
        for (std::uint32_t t : star_scratch)
            for (int k = 0; k < 3; ++k) check_subsegment(t, k);
        for (std::uint32_t t : star_scratch) queue_triangle(t);
    }

    std::uint32_t add_vertex(Vec2 q, VertexKind k, std::uint32_t seg) {
        w.points.push_back(q);
        w.vertex_triangle.push_back(kNoIndex);
        kind.push_back(k);
        seg_of.push_back(seg);
        return static_cast<std::uint32_t>(w.points.size() - 1);
    }
    void drop_vertex() {
        w.points.pop_back();
        w.vertex_triangle.pop_back();
        kind.pop_back();
        seg_of.pop_back();
    }

    bool split_valid(std::uint32_t t, int i, Vec2 m) const {
        const std::uint32_t a = w.tri[t][i], b = w.tri[t][next3(i)], c = w.tri[t][prev3(i)];
        if (!(orient2d(m, p(a), p(b)) > 0) || !(orient2d(m, p(c), p(a)) > 0)) return false;
        const std::uint32_t s = w.nbr[t][i];
        if (s == kNoIndex) return true;
        const std::uint32_t d = w.tri[s][w.opposite_index(s, b, c)];
        return orient2d(m, p(d), p(c)) > 0 && orient2d(m, p(b), p(d)) > 0;
    }

    /// Splits subsegment u-x (if it still exists and is long enough). Returns true if split.
    bool split_subsegment(std::uint32_t u, std::uint32_t x) {
        std::uint32_t t;
        int k;
        if (!w.find_edge(u, x, t, k) && !w.find_edge(x, u, t, k)) return false;
        const int i = prev3(k);
        if (!w.con[t][i]) return false;
        const std::uint32_t a = w.tri[t][next3(i)], b = w.tri[t][prev3(i)];
        if (!splittable(a, b)) return false;
        if (report->steiner_points >= budget) {
            report->budget_exhausted = true;
            return false;
        }
        const Vec2 pa = p(a), pb = p(b);
        const Vec2 d = pb - pa;
        const double len = std::sqrt(dot(d, d));
        double frac = 0.5;
        // Concentric shells: a power-of-two distance from a corner endpoint, so the pieces keep
        // a ratio within 1:2 and splits on segments sharing that corner fall on common circles.
        const bool corner_a = is_corner(a), corner_b = is_corner(b);
        if (corner_a || corner_b) {
            double shell = 1.0;
            while (len > 3 * shell) shell *= 2;
            while (len < 1.5 * shell) shell *= 0.5;
            frac = corner_a ? shell / len : 1.0 - shell / len;
        }
        Vec2 m = pa + frac * d;
        if (!split_valid(t, i, m)) {
            m = pa + 0.5 * d;
            if (!split_valid(t, i, m)) return false;
        }
        const std::uint32_t seg = segment_of_edge(a, b);
        const std::uint32_t v = add_vertex(m, VertexKind::segment, seg);
        w.split_edge(t, i, v);
        ++report->steiner_points;
        ++report->segment_steiner_points;
        after_insert(v, orient2d(pa, pb, m) != 0);
        return true;
    }

    void split_encroached() {
        while (!encroached.empty()) {
            const auto e = encroached.back();
            encroached.pop_back();
            split_subsegment(e[0], e[1]);
            if (report->budget_exhausted) return;
        }
    }

    struct BoundaryEdge {
        std::uint32_t a, b, outer;
        bool constrained;
    };
    std::vector<BoundaryEdge> boundary;

    /// Bowyer–Watson: replaces the cavity just computed (`cavity`, stamped `epoch`) by the fan
    /// of triangles from v to its boundary, reusing the incircle tests of the cavity search
    /// instead of repeating them in Lawson flips. Returns false (changing nothing) when the fan
    /// would not be a valid triangulation (a pinched boundary or a non-positive triangle);
    /// the caller then inserts by flips.
    bool insert_into_cavity(std::uint32_t v) {
        boundary.clear();
        for (std::uint32_t ct : cavity)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t o = w.nbr[ct][k];
                if (o != kNoIndex && stamp[o] == epoch) continue;
                boundary.push_back({w.tri[ct][next3(k)], w.tri[ct][prev3(k)], o, w.con[ct][k]});
            }
        const std::size_t nb = boundary.size();
        if (nb != cavity.size() + 2) return false;
        for (std::size_t j = 0; j < nb; ++j) {
            if (!(orient2d(p(v), p(boundary[j].a), p(boundary[j].b)) > 0)) return false;
            for (std::size_t m = j + 1; m < nb; ++m)
                if (boundary[m].a == boundary[j].a) return false;
        }
        // Triangle ids: the cavity's, then two new ones.
        std::uint32_t ids[64];
        if (nb > 64) return false;
        for (std::size_t j = 0; j < cavity.size(); ++j) ids[j] = cavity[j];
        ids[nb - 2] = w.new_triangle();
        ids[nb - 1] = w.new_triangle();
        for (std::size_t j = 0; j < nb; ++j) {
            std::size_t next = nb, prev = nb;  // the fan triangles sharing (v, b_j) and (v, a_j)
            for (std::size_t m = 0; m < nb; ++m) {
                if (boundary[m].a == boundary[j].b) next = m;
                if (boundary[m].b == boundary[j].a) prev = m;
            }
            if (next == nb || prev == nb) return false;  // cannot happen for a closed boundary
            const std::uint32_t t = ids[j];
            w.tri[t] = {v, boundary[j].a, boundary[j].b};
            w.nbr[t] = {boundary[j].outer, ids[next], ids[prev]};
            w.con[t] = {boundary[j].constrained, false, false};
        }
        for (std::size_t j = 0; j < nb; ++j) {
            w.relink(boundary[j].outer, boundary[j].a, boundary[j].b, ids[j]);
            w.touch(ids[j]);
        }
        return true;
    }

    void give_up(const std::array<std::uint32_t, 3>& v) { given_up.push_back(v); }

    /// Tries to remove bad triangle t by inserting its circumcentre or off-centre: locate the
    /// point; beyond a constrained edge, split that edge instead; otherwise grow its Delaunay
    /// cavity, split the subsegments the point encroaches instead, or insert it.
    void refine_triangle(std::uint32_t t) {
        const auto v = w.tri[t];
        double l2[3];
        const int s = shortest_edge(v, l2);
        const Vec2 centre = insertion_point(v, s, l2);
        if (!std::isfinite(centre.x) || !std::isfinite(centre.y)) return give_up(v);
        const mesh_detail::Location loc = w.locate(centre, t, true);
        if (loc.kind == LocateKind::blocked || (loc.kind == LocateKind::on_edge && w.con[loc.triangle][loc.edge]))
            return split_blocking_edge(t, v, l2[s], loc);
        if (loc.kind != LocateKind::in_triangle && loc.kind != LocateKind::on_edge) return give_up(v);
        // The Delaunay cavity of the centre; every subsegment on its boundary it encroaches is
        // split instead of inserting the centre.
        collect_cavity(loc, centre);
        if (!hits.empty()) {
            // Split the encroached subsegments instead; revisit t only if one could be split
            // (otherwise the centre goes in after all, encroaching only unsplittable pieces).
            bool any = false;
            for (const auto& h : hits) any = split_subsegment(h[0], h[1]) || any;
            if (any || report->budget_exhausted) {
                bad.push({l2[s], t, v});
                return;
            }
            if (w.tri[t] != v) return;
        }
        if (report->steiner_points >= budget) {
            report->budget_exhausted = true;
            return;
        }
        insert_free_vertex(centre, loc);
    }

    /// The circumcentre of triangle v, or Üngör's off-centre over its shortest edge s (squared
    /// edge lengths l2) when that lies closer to the edge.
    Vec2 insertion_point(const std::array<std::uint32_t, 3>& v, int s, const double* l2) const {
        const Vec2 a = p(v[0]);
        const Vec2 b = p(v[1]) - a, c = p(v[2]) - a;
        const double den = 2 * cross(b, c);
        const double bb = dot(b, b), cc = dot(c, c);
        Vec2 centre{a.x + (c.y * bb - b.y * cc) / den, a.y + (b.x * cc - c.x * bb) / den};
        if (opt.use_offcentres) {
            const Vec2 m = 0.5 * (p(v[next3(s)]) + p(v[prev3(s)]));
            const Vec2 to_c = centre - m;
            const double dc = std::sqrt(dot(to_c, to_c));
            const double off = off_constant * std::sqrt(l2[s]);
            if (dc > off && dc > 0) centre = m + (off / dc) * to_c;
        }
        return centre;
    }

    /// The point of bad triangle t (vertices v, queue key `key`) lies beyond the constrained edge
    /// at `loc`: split that edge instead, and come back to t later if that worked. If it cannot
    /// be split (too short, or a vertex so close to it that no split point keeps both sides
    /// positively oriented), t is left as it is.
    void split_blocking_edge(std::uint32_t t, const std::array<std::uint32_t, 3>& v, double key,
                             const mesh_detail::Location& loc) {
        const std::uint32_t u = w.tri[loc.triangle][next3(loc.edge)], x = w.tri[loc.triangle][prev3(loc.edge)];
        if (split_subsegment(u, x))
            bad.push({key, t, v});
        else if (!report->budget_exhausted)
            give_up(v);
    }

    /// The Delaunay cavity of `centre` (located at `loc`) in `cavity`, its triangles stamped
    /// `epoch`; the subsegments on its boundary that `centre` encroaches and that can be split
    /// in `hits`.
    void collect_cavity(const mesh_detail::Location& loc, Vec2 centre) {
        if (++epoch == 0) {
            std::fill(stamp.begin(), stamp.end(), 0u);
            epoch = 1;
        }
        stamp.resize(w.tri.size(), 0u);
        cavity.clear();
        cavity.push_back(loc.triangle);
        stamp[loc.triangle] = epoch;
        if (loc.kind == LocateKind::on_edge) {
            const std::uint32_t o = w.nbr[loc.triangle][loc.edge];
            if (o != kNoIndex) {
                cavity.push_back(o);
                stamp[o] = epoch;
            }
        }
        hits.clear();
        for (std::size_t q = 0; q < cavity.size(); ++q) {
            const std::uint32_t ct = cavity[q];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t u = w.tri[ct][next3(k)], x = w.tri[ct][prev3(k)];
                if (w.con[ct][k]) {
                    if (encroaches(u, x, centre) && splittable(u, x)) hits.push_back({u, x});
                    continue;
                }
                const std::uint32_t o = w.nbr[ct][k];
                if (o == kNoIndex || stamp[o] == epoch) continue;
                if (incircle(p(w.tri[o][0]), p(w.tri[o][1]), p(w.tri[o][2]), centre) > 0) {
                    stamp[o] = epoch;
                    cavity.push_back(o);
                }
            }
        }
    }

    /// Inserts `centre` as a free Steiner point: into its cavity (Bowyer–Watson), or by flips
    /// from the triangle or edge at `loc` when the cavity's fan would not be valid.
    void insert_free_vertex(Vec2 centre, const mesh_detail::Location& loc) {
        const std::uint32_t nv = add_vertex(centre, VertexKind::free, kNoIndex);
        if (!insert_into_cavity(nv)) {
            if (loc.kind == LocateKind::in_triangle)
                w.insert_in_triangle(loc.triangle, nv);
            else
                w.split_edge(loc.triangle, loc.edge, nv);
        }
        ++report->steiner_points;
        ++report->free_steiner_points;
        after_insert(nv, false);
    }

    /// Is v a vertex where two constrained edges meet at less than the angle bound? (Memoised.)
    std::vector<std::int8_t> small_corner_memo;
    std::vector<double> dirs;
    bool small_corner(std::uint32_t v) {
        if (small_corner_memo.size() != w.points.size()) small_corner_memo.assign(w.points.size(), -1);
        if (small_corner_memo[v] >= 0) return small_corner_memo[v] == 1;
        dirs.clear();
        w.star(v, star_scratch);
        for (std::uint32_t s : star_scratch) {
            const int kv = w.index_of(s, v);
            // Edge v–tri[s][kv+1] is opposite kv+2; edge v–tri[s][kv+2] is opposite kv+1.
            if (w.con[s][prev3(kv)]) {
                const Vec2 d = p(w.tri[s][next3(kv)]) - p(v);
                dirs.push_back(std::atan2(d.y, d.x));
            }
            if (w.con[s][next3(kv)]) {
                const Vec2 d = p(w.tri[s][prev3(kv)]) - p(v);
                dirs.push_back(std::atan2(d.y, d.x));
            }
        }
        std::sort(dirs.begin(), dirs.end());
        dirs.erase(std::unique(dirs.begin(), dirs.end()), dirs.end());
        bool small = false;
        const double bound = opt.min_angle_deg * kPi / 180.0;
        for (std::size_t q = 0; q + 1 < dirs.size(); ++q)
            if (dirs[q + 1] - dirs[q] < bound) small = true;
        if (dirs.size() >= 2 && dirs.front() + 2 * kPi - dirs.back() < bound) small = true;
        small_corner_memo[v] = small ? 1 : 0;
        return small;
    }

    /// Rebuilds the original segments from chains of constrained edges between corners.
    void find_segments() {
        const std::size_t nv = w.points.size();
        seg_of.assign(nv, kNoIndex);
        std::vector<std::uint32_t> nb;
        // Adjacency of constrained edges per vertex (each edge once per endpoint).
        std::vector<std::vector<std::uint32_t>> adj(nv);
        for (std::uint32_t t = 0; t < w.tri.size(); ++t)
            for (int k = 0; k < 3; ++k) {
                if (!w.con[t][k]) continue;
                const std::uint32_t u = w.tri[t][next3(k)], x = w.tri[t][prev3(k)];
                const std::uint32_t s = w.nbr[t][k];
                if (s != kNoIndex && s < t) continue;  // the other side already added it
                adj[u].push_back(x);
                adj[x].push_back(u);
            }
        // A `segment` vertex that is not on exactly two constrained edges is treated as a corner.
        for (std::uint32_t v = 0; v < nv; ++v)
            if (kind[v] == VertexKind::segment && adj[v].size() != 2) kind[v] = VertexKind::crossing;
        for (std::uint32_t c = 0; c < nv; ++c) {
            if (!is_corner(c)) continue;
            for (std::uint32_t first : adj[c]) {
                if (is_corner(first)) {
                    if (c < first) {
                        corner_segments.push_back({c, first, static_cast<std::uint32_t>(segments.size())});
                        segments.push_back({c, first});
                    }
                    continue;
                }
                if (seg_of[first] != kNoIndex) continue;  // chain traced from its other end
                const std::uint32_t id = static_cast<std::uint32_t>(segments.size());
                std::uint32_t prev = c, cur = first;
                std::size_t guard = 0;
                while (!is_corner(cur) && seg_of[cur] == kNoIndex && ++guard <= nv) {
                    seg_of[cur] = id;
                    const std::uint32_t next = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
                    prev = cur;
                    cur = next;
                }
                segments.push_back({c, cur});
            }
        }
        // Closed loops of segment vertices without a corner: make one vertex a corner.
        for (std::uint32_t v = 0; v < nv; ++v)
            if (kind[v] == VertexKind::segment && seg_of[v] == kNoIndex) kind[v] = VertexKind::crossing;
        std::sort(corner_segments.begin(), corner_segments.end());
    }
};

// Step 0: the options in range and the mesh a valid triangulation (checked first, so a hand-made
// broken mesh gives an error, never a crash).
Status check_refine_input(const RefineOptions& options, const TriMesh& mesh) {
    if (!(options.min_angle_deg >= 0 && options.min_angle_deg <= 60))
        return Status::error(StatusCode::invalid_argument, "refine: min_angle_deg must be in [0, 60]");
    if (!(options.max_area_px2 >= 0) || !std::isfinite(options.max_area_px2))
        return Status::error(StatusCode::invalid_argument, "refine: max_area_px2 must be finite and >= 0");
    if (!(options.min_edge_length_px >= 0) || !std::isfinite(options.min_edge_length_px))
        return Status::error(StatusCode::invalid_argument, "refine: min_edge_length_px must be finite and >= 0");
    const std::size_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
    if (mesh.neighbours.size() != nt || mesh.constrained.size() != nt)
        return Status::error(StatusCode::invalid_argument, "refine: neighbours/constrained sizes differ from triangles");
    if ((!mesh.kind.empty() && mesh.kind.size() != nv) || (!mesh.input_index.empty() && mesh.input_index.size() != nv))
        return Status::error(StatusCode::invalid_argument, "refine: kind/input_index sizes differ from vertices");
    if (nv >= (std::size_t{1} << 30)) return Status::error(StatusCode::limit_exceeded, "refine: more than 2^30 vertices");
    for (std::size_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k)
            if (mesh.triangles[t][k] >= nv || (mesh.neighbours[t][k] != kNoIndex && mesh.neighbours[t][k] >= nt))
                return Status::error(StatusCode::invalid_argument, "refine: triangle " + std::to_string(t) + " has an index out of range");
    for (const Vec2& v : mesh.vertices)
        if (!std::isfinite(v.x) || !std::isfinite(v.y))
            return Status::error(StatusCode::invalid_argument, "refine: a vertex has a non-finite coordinate");
    {
        ValidateOptions vo;
        vo.check_delaunay = false;
        vo.compute_angles = false;
        const TriangulationReport vr = validate_triangulation(mesh, vo);
        if (!vr.ok()) return Status::error(StatusCode::invalid_argument, "refine: the input mesh is not a valid triangulation: " + vr.first_problem());
    }
    return Status::success();
}

// Step 1: the bounds as the refinement tests them (squared cosines, the off-centre height).
void configure(Refiner& r, const RefineOptions& options, std::size_t nv, RefineReport& report) {
    r.opt = options;
    r.report = &report;
    const double alpha = options.min_angle_deg * kPi / 180.0;
    r.good_cos2 = std::cos(alpha) * std::cos(alpha);
    // Chew's lens: v encroaches ab when the angle avb >= 180° - 2α, i.e. cos(avb) <= cos(2α)
    // (d < 0 and d² >= cos²(2α)|a-v|²|b-v|², see encroaches()). The squared form is right only
    // while 2α < 90°; from α = kLensMaxAngleDeg on the test falls back to the circle
    // (lens_cos2 = 0).
    if (options.encroachment == Encroachment::diametral_lens && options.min_angle_deg < kLensMaxAngleDeg) {
        const double c2 = std::cos(2 * alpha);
        r.lens_cos2 = c2 * c2;
    }
    // Üngör's off-centre: the point on the bisector of the shortest edge e at height
    // off_constant·|e| (kOffCentreFactor).
    r.off_constant = alpha > 0 ? kOffCentreFactor * std::cos(alpha / 2) / std::sin(alpha / 2) : 1e300;
    r.min_edge2 = options.min_edge_length_px * options.min_edge_length_px;
    r.budget = options.max_steiner_points ? options.max_steiner_points : 20 * nv + 10000;
}

// Step 2: the caller's arrays moved into the work structure, the vertex kinds and the input
// segments found.
void take_mesh(Refiner& r, TriMesh& mesh) {
    const std::size_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
    Work& w = r.w;
    // Work in place on the caller's arrays (moved in, moved back by give_back; nothing fails after
    // this).
    w.points = std::move(mesh.vertices);
    w.tri = std::move(mesh.triangles);
    w.nbr = std::move(mesh.neighbours);
    w.con = std::move(mesh.constrained);
    for (std::size_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k)
            if (w.nbr[t][k] == kNoIndex) w.con[t][k] = true;
    // Room for the usual growth (a few times the input), so insertions rarely reallocate.
    w.points.reserve(4 * nv + 64);
    w.tri.reserve(8 * nt + 128);
    w.nbr.reserve(8 * nt + 128);
    w.con.reserve(8 * nt + 128);
    w.vertex_triangle.reserve(4 * nv + 64);
    w.vertex_triangle.assign(nv, kNoIndex);
    for (std::uint32_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k) w.vertex_triangle[w.tri[t][k]] = t;
    r.kind = mesh.kind.empty() ? std::vector<VertexKind>(nv, VertexKind::input) : mesh.kind;
    r.find_segments();
}

// Step 3: split encroached subsegments and bad triangles, shortest shortest-edge first, until
// none is left or the budget runs out.
void run_refinement(Refiner& r, const RefineOptions& options, RefineReport& report) {
    Work& w = r.w;
    const std::size_t nt = w.tri.size();
    if (options.min_angle_deg > 0 || options.max_area_px2 > 0 || options.max_area_of_triangle) {
        for (std::uint32_t t = 0; t < nt; ++t)
            for (int k = 0; k < 3; ++k)
                if (w.con[t][k] && (w.nbr[t][k] == kNoIndex || w.nbr[t][k] > t)) r.check_subsegment(t, k);
        r.split_encroached();
        for (std::uint32_t t = 0; t < w.tri.size(); ++t) r.queue_triangle(t);
        while (!report.budget_exhausted) {
            if (!r.encroached.empty()) {
                r.split_encroached();
                continue;
            }
            if (r.bad.empty()) break;
            const BadTriangle b = r.bad.pop();
            if (w.tri[b.t] != b.v) continue;  // changed since it was queued
            r.refine_triangle(b.t);
        }
    }
}

// Step 4: the statistics of the final mesh: its angle range and every triangle left below the
// bound, with the reason.
void measure(Refiner& r, RefineReport& report) {
    Work& w = r.w;
    std::sort(r.given_up.begin(), r.given_up.end());
    // The smallest angle of a triangle is opposite its shortest edge and the largest opposite its
    // longest: track their cosines (law of cosines, one sqrt each) and take acos once at the end.
    double max_cos_small = -1.0, min_cos_large = 1.0;
    for (std::uint32_t t = 0; t < w.tri.size(); ++t) {
        {
            const auto& v = w.tri[t];
            double l2[3];
            for (int k = 0; k < 3; ++k) {
                const Vec2 e = w.points[v[prev3(k)]] - w.points[v[next3(k)]];
                l2[k] = dot(e, e);
            }
            const int lo = l2[0] <= l2[1] ? (l2[0] <= l2[2] ? 0 : 2) : (l2[1] <= l2[2] ? 1 : 2);
            const int hi = l2[0] > l2[1] ? (l2[0] > l2[2] ? 0 : 2) : (l2[1] > l2[2] ? 1 : 2);
            const double cs = (l2[next3(lo)] + l2[prev3(lo)] - l2[lo]) / (2 * std::sqrt(l2[next3(lo)] * l2[prev3(lo)]));
            const double cl = (l2[next3(hi)] + l2[prev3(hi)] - l2[hi]) / (2 * std::sqrt(l2[next3(hi)] * l2[prev3(hi)]));
            max_cos_small = std::max(max_cos_small, cs);
            min_cos_large = std::min(min_cos_large, cl);
        }
        double key;
        bool exempt;
        if (!r.classify(t, key, exempt)) continue;
        ++report.triangles_below_bound;
        if (r.too_small(t, key)) {
            ++report.triangles_below_bound_too_small;
            continue;
        }
        // Explained by a small input angle: MPW-exempt, or a vertex that is (or lies on a
        // segment ending at) a corner where two constrained edges meet below the bound.
        bool small_input = exempt;
        for (int k = 0; k < 3 && !small_input; ++k) {
            const std::uint32_t c = w.tri[t][k];
            if (r.small_corner(c)) small_input = true;
            if (r.kind[c] == VertexKind::segment && r.seg_of[c] != kNoIndex) {
                const auto& sg = r.segments[r.seg_of[c]];
                if (r.small_corner(sg[0]) || r.small_corner(sg[1])) small_input = true;
            }
        }
        if (small_input) continue;
        if (std::binary_search(r.given_up.begin(), r.given_up.end(), w.tri[t]))
            ++report.triangles_below_bound_blocked;
        else
            ++report.triangles_below_bound_not_at_small_input_angle;
    }
    if (!w.tri.empty()) {
        report.min_angle_deg = std::acos(std::min(1.0, std::max(-1.0, max_cos_small))) * 180.0 / kPi;
        report.max_angle_deg = std::acos(std::min(1.0, std::max(-1.0, min_cos_large))) * 180.0 / kPi;
    }
}

// Step 5: the arrays moved back; the original vertex ids are unchanged, Steiner points appended.
void give_back(Refiner& r, std::size_t nv, TriMesh& mesh) {
    Work& w = r.w;
    const std::size_t final_vertices = w.points.size();
    mesh.vertices = std::move(w.points);
    mesh.triangles = std::move(w.tri);
    mesh.neighbours = std::move(w.nbr);
    mesh.constrained = std::move(w.con);
    if (mesh.kind.empty()) mesh.kind.assign(nv, VertexKind::input);
    mesh.kind.resize(final_vertices, VertexKind::free);
    for (std::size_t v = nv; v < final_vertices; ++v) mesh.kind[v] = r.kind[v];
    if (mesh.input_index.empty()) {
        mesh.input_index.resize(nv);
        for (std::size_t v = 0; v < nv; ++v) mesh.input_index[v] = static_cast<std::uint32_t>(v);
    }
    mesh.input_index.resize(final_vertices, kNoIndex);
}

}  // namespace

Status refine_delaunay(const RefineOptions& options, TriMesh& mesh, RefineReport& report) {
    report = RefineReport{};
    const Status st = check_refine_input(options, mesh);
    if (!st) return st;
    const std::size_t nv = mesh.vertices.size();
    Refiner r;
    configure(r, options, nv, report);
    take_mesh(r, mesh);  // nothing fails from here on
    run_refinement(r, options, report);
    measure(r, report);
    give_back(r, nv, mesh);
    if (report.budget_exhausted)
        return Status::error(StatusCode::budget_exhausted, "refine: the Steiner-point budget of " + std::to_string(r.budget) +
                                                               " was exhausted; " + std::to_string(report.triangles_below_bound) +
                                                               " triangles are left below the bound");
    return Status::success();
}

}  // namespace ccm
