// pslg/pslg_internal.hpp — private helpers of segment refinement (CCM Algorithm 3, see
// ccm/pslg.hpp): a uniform bucket grid for neighbour queries, clipping, distances and the
// "where along S is S within r of e" interval. Constructions here are plain doubles; the
// topological questions are asked with ccm::orient2d by the callers.
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/pslg.hpp"

#include <cstdint>
#include <vector>

namespace ccm {
namespace pslg_detail {

/// A uniform grid over [0,W] x [0,H] whose cells hold ids (of edges or vertices). An id may sit
/// in a cell it no longer touches (geometry changed): queries return candidates, callers test
/// the actual geometry. Query results are sorted and deduplicated, so they never depend on the
/// order in which cells are visited.
class Grid {
public:
    void init(double width, double height, double cell_px);
    /// Register id in every cell within `pad` of segment pq.
    void add_segment(std::uint32_t id, Vec2 p, Vec2 q, double pad);
    /// Register id in the cell of p.
    void add_point(std::uint32_t id, Vec2 p);
    /// Ids registered in cells within `pad` of segment pq, each once, in increasing order.
    void query_segment(Vec2 p, Vec2 q, double pad, std::vector<std::uint32_t>& out);
    /// Ids registered in cells within `pad` of p (a square), each once, in increasing order.
    void query_point(Vec2 p, double pad, std::vector<std::uint32_t>& out);
    /// Cell entries scanned by all queries so far: the measure of work for the budget.
    std::uint64_t scanned() const { return scanned_; }

private:
    template <class F>
    void for_cells_near_segment(Vec2 p, Vec2 q, double pad, F&& f) const;
    void take(std::uint32_t id, std::vector<std::uint32_t>& out);
    void begin_query(std::vector<std::uint32_t>& out);

    double cell_ = 1.0;
    int nx_ = 1;
    int ny_ = 1;
    std::vector<std::vector<std::uint32_t>> cells_;
    std::vector<std::uint32_t> mark_;  ///< per id: the query that last returned it (dedupe)
    std::uint32_t query_ = 0;
    std::uint64_t scanned_ = 0;
};

/// Cell size for a grid holding about `items` segments in a width x height image: at least
/// `min_cell` px, and large enough that the grid has O(items) cells.
double choose_cell_size(double width, double height, std::size_t items, double min_cell);

/// Clip segment ab to [0,W] x [0,H] (one half-plane after the other), clamping the result into the rectangle.
/// Returns false when nothing of positive length remains.
bool clip_to_box(Vec2& a, Vec2& b, double width, double height);

double length(Vec2 v);
double dist_point_segment(Vec2 p, Vec2 a, Vec2 b);

/// The set {s in [0, len] : |A + s*u - e| <= r} for the segment e = [ea, eb], with u a unit
/// vector. It is an interval because the distance to a segment is convex along a line.
/// Returns false when empty.
bool within_interval(Vec2 A, Vec2 u, double len, Vec2 ea, Vec2 eb, double r, double& lo, double& hi);

/// The same for a point c instead of a segment.
bool within_interval_point(Vec2 A, Vec2 u, double len, Vec2 c, double r, double& lo, double& hi);

/// True when segments ab and cd cross at a single point interior to both (exact).
bool proper_crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// True when closed segments ab and cd have a common point (exact).
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// Intersection point of the lines ab and cd (plain doubles; lines must not be parallel).
Vec2 line_intersection(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// Largest distance from a point of segment ab to the edges of `graph`, as the smallest radius
/// whose within-radius intervals cover ab (bisection, to 1e-7 px); `covered` tells whether ab is
/// covered within `eps` (+1e-6). `edges` must be a grid of graph's segments; distances beyond
/// `eps + 1` are reported as eps + 1. Without `exact`, only `covered` is computed and the result
/// is eps (covered) or eps + 1.
double max_distance_to_graph(const Pslg& graph, Grid& edges, Vec2 a, Vec2 b, double eps, bool& covered,
                             std::vector<std::uint32_t>& scratch, bool exact);

/// Fill `out` with max_distance_to_graph for each segment (corner frame, clipped to the image;
/// -1 for segments that build_pslg ignores) and count the uncovered ones.
void segment_distances(const Pslg& graph, int width, int height, const PslgOptions& options,
                       const std::vector<SegmentEnds>& segments, std::vector<double>& out,
                       std::size_t& uncovered, double& worst);

/// Whether build_pslg ignores segment ab (corner frame); if not, ab is clipped in place.
bool clip_or_ignore(Vec2& a, Vec2& b, int width, int height, const PslgOptions& options);

/// Acute angle in radians between the directions u and v, in [0, pi/2].
double acute_angle(Vec2 u, Vec2 v);

/// The graph G being built and the insertion of one segment into it (pslg_insert.cpp). G only
/// grows: edges are split at a point on them, or extended along their own line at a dangling
/// end; nothing is ever removed or shortened.
class Inserter {
public:
    Inserter(int width, int height, const PslgOptions& options, std::size_t expected_segments);
    /// Insert segment ab (corner frame, clipped, positive length), updating the counts.
    void insert(Vec2 a, Vec2 b, PslgReport& report);
    /// Work done so far (grid entries scanned), for PslgOptions::max_work.
    std::uint64_t work() const { return egrid_.scanned() + vgrid_.scanned(); }
    /// G as a Pslg (vertices in creation order, the four corners first; segments (a < b)).
    void output(Pslg& graph) const;

    // Plans and events of one insertion (public for the helpers in pslg_insert.cpp).
    enum class EndKind { none, tee, ell, vertex };
    struct EndPlan {
        EndKind kind = EndKind::none;
        Vec2 point;                        ///< where the end of S goes
        std::uint32_t edge = kNoIndex;     ///< tee: the edge split; ell: the dangling edge
        std::uint32_t vertex = kNoIndex;   ///< ell: the dangling vertex; vertex: the target
        double deviation = 0.0;            ///< vertex: |end - target|
    };
    struct Event {                         ///< a junction inside S'
        double s = 0.0;                    ///< arclength along S'
        double margin = 0.0;               ///< delta / sin(angle): how near a cut it may be
        Vec2 point;
        std::uint32_t edge = kNoIndex;     ///< crossing: the edge split; reverse T: the stem
        std::uint32_t vertex = kNoIndex;   ///< reverse T: the dangling vertex moved onto S'
        bool cut = false;                  ///< crossing turned into a cut
    };
    struct Interval {
        double lo, hi;
        double grow = 0.0;  ///< how far it was widened beyond the within-r set (find_crossings_and_cuts)
    };

    /// One try at inserting S = AB with the current plans (insert redoes it after a revocation).
    struct Attempt {
        Vec2 A, B;
        EndPlan plan[2];
        Vec2 P0, P1, u;                ///< S' (S with its planned ends) and its direction
        double L = 0.0;                ///< |S'|
        double s_orig0 = 0.0, s_orig1 = 0.0;  ///< where A and B lie along S'
        std::vector<std::uint32_t> excl_edges;  ///< edges meeting S' at a planned junction
        std::vector<std::uint32_t> exempt;      ///< vertices that become S' junctions
        std::vector<std::uint32_t> revoked;     ///< dangling vertices refused as reverse T
        std::vector<Vec2> stretches;            ///< pairs: where G's edges will grow
        std::vector<Event> events;              ///< sorted by s
        std::vector<Interval> bad;              ///< cuts, merged once settled
        std::vector<Interval> pieces;           ///< what is inserted
        std::size_t refused_crossings = 0;      ///< crossings not split (angle or position)
        bool give_up_events = false;
        /// The largest turn of S' by a vertex snap (its coverage cost).
        double deviation() const {
            double d = 0.0;
            for (const EndPlan& p : plan)
                if (p.kind == EndKind::vertex && p.deviation > d) d = p.deviation;
            return d;
        }
    };

private:
    void plan_ends(Attempt& at);
    bool place(Attempt& at);  ///< false: a plan was revoked, try again
    bool revoke_ends_at_small_angles(Attempt& at);  ///< true: a plan was revoked
    bool exclude_junction_edges(Attempt& at);       ///< true: a plan was revoked (far end near S')
    void find_reverse_tees(Attempt& at);
    void find_crossings_and_cuts(Attempt& at);
    bool settle(Attempt& at);  ///< false: a plan or reverse T was revoked, try again
    bool cut_crowded_events(Attempt& at);         ///< false: a reverse T was refused
    bool revoke_ends_in_cuts(Attempt& at);        ///< true: a plan was revoked
    void collect_pieces(Attempt& at);             ///< the complement of the cuts
    bool revoke_ends_on_tiny_pieces(Attempt& at); ///< true: a plan was revoked
    std::uint32_t commit_end(const EndPlan& p, PslgReport& report);
    void commit(const Attempt& at, PslgReport& report);
    std::uint32_t add_vertex(Vec2 p);
    std::uint32_t add_edge(std::uint32_t a, std::uint32_t b, int side);
    std::uint32_t split_edge(std::uint32_t e, Vec2 p);
    void move_dangling(std::uint32_t v, Vec2 p);
    std::uint32_t other(std::uint32_t e, std::uint32_t v) const {
        return edges_[e][0] == v ? edges_[e][1] : edges_[e][0];
    }
    bool angles_ok_at(std::uint32_t w, Vec2 dir) const;
    bool extension_clear(std::uint32_t v, Vec2 p, Vec2 q);
    EndPlan plan_tee(Vec2 end, Vec2 dir, double len);
    EndPlan plan_ell(Vec2 end, Vec2 dir, Vec2 far);
    EndPlan plan_vertex(Vec2 end, Vec2 far, std::uint32_t avoid);

    double width_, height_;
    double eps_, r_, delta_, phi_;
    std::vector<Vec2> pos_;
    std::vector<std::vector<std::uint32_t>> inc_;
    std::vector<std::array<std::uint32_t, 2>> edges_;
    std::vector<int> side_;  ///< -1, or the border side: 0 y=0, 1 x=W, 2 y=H, 3 x=0
    Grid egrid_, vgrid_;
    std::vector<std::uint32_t> scratch_, scratch2_;
    Attempt attempt_;
};

}  // namespace pslg_detail
}  // namespace ccm
