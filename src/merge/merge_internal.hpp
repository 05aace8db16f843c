// merge/merge_internal.hpp — the half-edge structure and the merger state behind merge_convex
// (ccm/merge.hpp; paper Algorithm 4, docs/merge.md). Private.
//
// Half-edge 3t + k of input triangle t runs from its vertex k to vertex k + 1 (mod 3), with the
// triangle on its left (positive orientation). Faces are the cycles of `next`; there is no outer
// face: a half-edge on the domain boundary has twin == kNoIndex. Every mutation goes through the
// setters below, which log the old value into a journal while one is open, so a tentative
// perturbation (moves, an edge deletion, vertex removals) can be rolled back exactly.
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/coverage.hpp"
#include "ccm/detail/parallel.hpp"
#include "ccm/merge.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <queue>
#include <vector>

namespace ccm::merge_detail {

/// Angles are computed in doubles (atan2); an angle that was exactly at the bound can come back a
/// few ulps lower after a change that does not move it. This allowance (radians) absorbs that.
inline constexpr double kAngleRoundoffRad = 1e-12;

struct QueueEntry {
    double length2;
    std::uint32_t edge;   // a half-edge of the pair (the smaller index when pushed)
    std::uint32_t stamp;  // must equal stamp[edge] when popped, else the entry is stale
};

struct QueueOrder {
    // Longest first; among equal lengths the smaller half-edge index first (total order).
    bool operator()(const QueueEntry& x, const QueueEntry& y) const {
        if (x.length2 != y.length2) return x.length2 < y.length2;
        return x.edge > y.edge;
    }
};

/// `entries`, filled in increasing order of their half-edges, into QueueOrder's order from the
/// top: longest first, and among equal lengths the smaller half-edge first. `scratch` is working
/// room (its contents are lost). The same sequence as std::sort with that order, which is total.
void sort_longest_first(std::vector<QueueEntry>& entries, std::vector<QueueEntry>& scratch);

enum class Field : std::uint8_t { next, prev, twin, alive, constrained, degree, vert_edge, pos };

struct JournalEntry {
    Field field;
    std::uint32_t index;
    std::uint32_t old_u32;
    Vec2 old_pos;
};

class Merger {
public:
    Merger(const MergeOptions& options, double bound_rad) : opt_(options), bound_rad_(bound_rad) {}

    /// Builds the half-edge structure; invalid_argument on a malformed mesh.
    Status build(const TriMesh& mesh);
    void pass_merge();
    void pass_perturb();
    void pass_straight();
    /// Re-partitions the stars of free degree-3 vertices (merge_star.cpp); counts them in
    /// stats.star_splits.
    void pass_stars();
    void output(PolygonMesh& out, MergeReport& report) const;

    std::size_t faces() const { return faces_; }
    MergeReport stats;

    // --- error objective (merge_error.cpp; ccm/error_mesh.hpp) ---------------------------------
    /// Per-triangle moments (stride 1 + 2·channels) and the image (channels interleaved, 0..255)
    /// that cut vertices and recomputations read. Call after build().
    void init_error(std::vector<double> triangle_moments, PolygonMoments& raster);
    /// Merges cheapest first until at most `target` faces (0: threshold mode, refusing merges above
    /// `max_cost_nrms`); with `perturb_pass` the paper's perturbations are allowed. Returns the
    /// number of merges. `on_count` is called at every face count in `counts` on the way down.
    std::size_t pass_cost(std::size_t target, bool perturb_pass, double max_cost_nrms,
                          std::size_t& refused_by_cost);
    /// Exact moments of every face from the geometry (after perturbations or star splits).
    void recompute_regions();
    /// pass_straight, then output (the state stays usable for a smaller count).
    void snapshot(PolygonMesh& out, MergeReport& report);
    void set_target(std::size_t target) { opt_.target_faces = target; }

private:
    // --- build() steps ----------------------------------------------------------------------
    /// One face per triangle: half-edges 3t..3t+2 linked in a cycle (bad index or orientation:
    /// invalid_argument).
    Status link_triangle_faces(const TriMesh& mesh);
    /// The twin of each half-edge from the neighbour links; boundary and constrained flags.
    Status link_twins(const TriMesh& mesh);
    /// Twins must be mutual; a constrained flag on either side constrains both.
    Status make_twins_symmetric();
    /// Each vertex's degree and one out-half-edge.
    void count_degrees(std::size_t nv);

    // --- topology helpers -------------------------------------------------------------------
    std::uint32_t head(std::uint32_t h) const { return origin_[next_[h]]; }
    bool target_reached() const { return opt_.target_faces != 0 && faces_ <= opt_.target_faces; }
    bool mergeable_edge(std::uint32_t h) const {
        return alive_[h] && twin_[h] != kNoIndex && !constrained_[h];
    }
    void push_edge(std::uint32_t h);
    void push_face_edges(std::uint32_t h);
    void push_edges_around(std::uint32_t w);
    /// Out-half-edges of w (each one's face is a face around w), in rotation order.
    void out_edges(std::uint32_t w, std::vector<std::uint32_t>& edges) const;
    /// Vertices of the face of h, starting at origin[h].
    void face_vertices(std::uint32_t h, std::vector<std::uint32_t>& verts) const;

    // --- journaled setters ------------------------------------------------------------------
    void log(Field f, std::uint32_t i, std::uint32_t old) {
        if (journaling_) journal_.push_back({f, i, old, {}});
    }
    void set_next(std::uint32_t h, std::uint32_t v) { log(Field::next, h, next_[h]); next_[h] = v; }
    void set_prev(std::uint32_t h, std::uint32_t v) { log(Field::prev, h, prev_[h]); prev_[h] = v; }
    void set_twin(std::uint32_t h, std::uint32_t v) { log(Field::twin, h, twin_[h]); twin_[h] = v; }
    void set_alive(std::uint32_t h, std::uint8_t v) { log(Field::alive, h, alive_[h]); alive_[h] = v; }
    void set_constrained(std::uint32_t h, std::uint8_t v) {
        log(Field::constrained, h, constrained_[h]);
        constrained_[h] = v;
    }
    void set_degree(std::uint32_t w, std::uint32_t v) { log(Field::degree, w, degree_[w]); degree_[w] = v; }
    void set_vert_edge(std::uint32_t w, std::uint32_t v) {
        log(Field::vert_edge, w, vert_edge_[w]);
        vert_edge_[w] = v;
    }
    void set_pos(std::uint32_t w, Vec2 p) {
        if (journaling_) journal_.push_back({Field::pos, w, 0, pos_[w]});
        pos_[w] = p;
    }
    void begin() { journal_.clear(); journaling_ = true; saved_faces_ = faces_; }
    void commit() { journal_.clear(); journaling_ = false; }
    void rollback();

    // --- operations ---------------------------------------------------------------------------
    void delete_edge(std::uint32_t h);
    /// Removes degree-2 vertex w: in-edge x (a→w) and out-edge y (w→b) of one face become a→b.
    void remove_vertex(std::uint32_t w, std::uint32_t x, std::uint32_t y);
    /// Removes degree-2 vertex w when it is straight (exactly; within collinear_tolerance_px when
    /// one of its edges is constrained), or when it is a free vertex (no graph vertex, both edges
    /// unconstrained) within max_cut_distance_px of its chord, and both faces stay strictly
    /// convex with their angles kept. Returns false and changes nothing otherwise.
    /// Without `full_check` only the two changed corners of each face are tested (the caller
    /// tests the merged face as a whole; the other face loses a vertex of a convex polygon).
    bool try_remove_degree2(std::uint32_t w, bool full_check);
    /// A degree-2 vertex w between a and b: its half-edges e1 (w→b) and p1 (a→w) in face A,
    /// x2 (w→a) and y2 (b→w) in face B (kNoIndex on the border), whether it is exactly straight,
    /// and else its distance to the chord a-b.
    struct Degree2Removal {
        std::uint32_t e1 = kNoIndex, p1 = kNoIndex, x2 = kNoIndex, y2 = kNoIndex;
        Vec2 pa, pb, pw;
        bool exact = false;
        double dist = 0.0;
    };
    /// Whether w is a degree-2 vertex that may go: exactly straight, or cut within the options.
    bool plan_degree2_removal(std::uint32_t w, Degree2Removal& r) const;
    /// Face F = [w, after, ..., before] without w: the two changed corners keep their angles
    /// (and with `full_check` F is strictly convex). Removes w from F.
    bool face_kept_without_first(std::vector<std::uint32_t>& F, Vec2 pw, Vec2 after, Vec2 before,
                                 bool full_check) const;
    /// Corner i of the polygon `verts` is a strict left turn.
    bool corners_convex_at(const std::vector<std::uint32_t>& verts, std::size_t i) const;
    /// Moves w (degree >= 3, reflex corner between in-edge `in` and out-edge `out` of its face) by
    /// at most ε so that corner becomes strictly convex with every face around w kept strictly
    /// convex and its angles kept. Journaled. Returns false and changes nothing otherwise.
    /// Without `perturb_pass` only the rounding-sized nudge of a vertex on a graph edge is tried.
    bool try_move(std::uint32_t w, std::uint32_t in, std::uint32_t out, bool perturb_pass);
    /// A tentative move of w: the chord a-b of its reflex corner, how w may move (free, sliding
    /// along an axis-parallel graph line, or nudged by rounding-sized steps) and how far.
    struct MovePlan {
        std::uint32_t a = 0, b = 0;
        Vec2 pa, pb, pw, d;  // d = pb - pa
        double len2 = 0.0;
        double eps = 0.0;
        bool nudge = false;
        Vec2 slide{0.0, 0.0};  // the sliding direction when ncons == 2
        int ncons = 0;         // constrained edges at w
    };
    struct MoveCandidate {
        double dist;
        std::uint32_t order;  // tie-break: the order of generation
        Vec2 p;
    };
    struct MoveCandidates {
        static constexpr std::uint32_t kMax = 64;
        MoveCandidate at[kMax];
        std::uint32_t count = 0;
    };
    /// w's mobility for the corner between in-edge `in` and out-edge `out`; fills ring_move_
    /// with w's out-edges. False when w may not move.
    bool plan_move(std::uint32_t w, std::uint32_t in, std::uint32_t out, bool perturb_pass, MovePlan& plan);
    /// The nudge's positions: rounding-sized steps off the chord, to its convex side.
    void nudge_candidates(const MovePlan& plan, MoveCandidates& cands) const;
    /// The positions of a free or sliding move: onto the chord or onto the lines to w's other
    /// neighbours (ring_move_), each a little beyond; at most plan.eps away.
    void move_candidates(const MovePlan& plan, MoveCandidates& cands) const;
    /// Sorts the candidates nearest first and moves w (journaled) to the first one with the
    /// corner strictly convex and every face around w accepted by faces_ok_around.
    bool accept_first_move(std::uint32_t w, const MovePlan& plan, MoveCandidates& cands);
    /// Checks every face around w with w at its current position against `old_w` (its position
    /// before a tentative move): corners at w and its neighbours strictly convex, angles kept,
    /// and each face convex as a whole except the one holding `merged_edge` (the merge in
    /// progress, checked as a whole by try_merge at the end).
    bool faces_ok_around(std::uint32_t w, Vec2 old_w, std::uint32_t merged_edge);
    /// The corner p-q-r after a change still has an angle >= min(bound, its angle before), or
    /// >= bound if it was not convex before. `o*` are the corner's points before the change.
    bool angle_kept(Vec2 op, Vec2 oq, Vec2 orr, Vec2 p, Vec2 q, Vec2 r) const;
    void account_success();
    bool polygon_convex(const std::vector<std::uint32_t>& verts) const;
    /// Pass 1 (perturb = false) or pass 2 merge attempt of the edge of half-edge h.
    bool try_merge(std::uint32_t h, bool perturb_pass);
    /// Replaces the three faces around free degree-3 vertex w by one or two convex faces.
    bool try_split_star(std::uint32_t w);
    /// How try_split_star re-partitions P: P's reflex corners (at most 3), and whether P splits
    /// by the chord P[i]-P[j] (i < j) or is convex itself.
    struct StarSplit {
        std::size_t reflex[3] = {0, 0, 0};
        int reflex_count = 0;
        bool chord = false;
        std::size_t i = 0, j = 0;
    };
    /// The ring of w's three out-edges (ring_move_, closed and unconstrained), the boundary
    /// half-edges B of the union P of its faces (scratch_out_) and P's vertices (scratch_a_);
    /// false when there is no such ring or P repeats a vertex.
    bool collect_star_boundary(std::uint32_t w);
    /// P convex, or the best chord with both parts convex and the angle bound kept; false if none.
    bool plan_star_split(const std::vector<std::uint32_t>& P, StarSplit& plan);
    /// The chord resolving every reflex corner of P whose four new corners are strictly convex
    /// and keep the bound, with the largest smallest new angle; false if none.
    bool find_star_chord(const std::vector<std::uint32_t>& P, StarSplit& plan) const;
    /// The surgery: the spokes and w die, B's half-edges link into P (or its two parts).
    void split_star(std::uint32_t w, const std::vector<std::uint32_t>& ring, const std::vector<std::uint32_t>& B,
                    const std::vector<std::uint32_t>& P, const StarSplit& plan);

    // --- error objective state --------------------------------------------------------------
    struct CutRecord {
        std::uint32_t kept_a;  // surviving half-edge of face A (a→b after the removal)
        std::uint32_t kept_b;  // surviving half-edge of face B (b→a), kNoIndex on the border
        Vec2 a, w, b;          // the triangle that changes face
    };
    std::uint32_t region_of(std::uint32_t h);
    double merge_cost(std::uint32_t h, double* cost_nrms);
    void push_cost(std::uint32_t h);
    void push_cost_face(std::uint32_t h);
    void triangle_moments_exact(Vec2 a, Vec2 b, Vec2 c, double* m);
    void apply_cuts();
    bool error_mode_ = false;
    bool record_cuts_ = false;
    std::vector<CutRecord> cuts_;
    std::vector<std::uint32_t> hregion_, region_parent_;
    std::vector<double> region_m_;  // stride 1 + 2·channels
    std::int32_t channels_ = 1;
    std::size_t stride_ = 3;
    PolygonMoments* raster_ = nullptr;
    struct CostEntry {
        double cost;
        std::uint32_t edge;
        std::uint32_t stamp;
    };
    struct CostOrder {  // cheapest first; smaller half-edge index on ties (total order)
        bool operator()(const CostEntry& x, const CostEntry& y) const {
            if (x.cost != y.cost) return x.cost > y.cost;
            return x.edge > y.edge;
        }
    };
    // A binary heap under CostOrder, driven by std::push_heap / std::pop_heap as
    // std::priority_queue drives its container, so it pops in the same order; a plain vector can
    // be cleared at once (each pass starts afresh) and keeps its capacity across passes.
    std::vector<CostEntry> cost_heap_;
    // Per half-edge (the smaller of a pair): whether its valid entry (stamp == stamp_) is still
    // in cost_heap_, and that entry's cost, so push_cost can skip a push that changes nothing.
    std::vector<std::uint8_t> cost_queued_;
    std::vector<double> queued_cost_;
    std::vector<double> scratch_m_;

    MergeOptions opt_;
    double bound_rad_;
    std::vector<Vec2> pos_;
    std::vector<std::uint32_t> origin_, next_, prev_, twin_;
    std::vector<std::uint8_t> alive_, constrained_;
    std::vector<std::uint32_t> stamp_;
    std::vector<std::uint32_t> degree_, vert_edge_;
    std::vector<std::uint8_t> graph_vertex_;  // a vertex of the input graph (TriMesh::kind)
    std::size_t faces_ = 0;
    std::uint32_t stamp_counter_ = 0;
    // The edge queue: a sorted array of the edges present when a pass starts (sorting once is
    // much more cache-friendly than a heap of every edge) plus a heap for edges pushed later
    // (made by vertex removals, or re-queued in pass 2); pop takes the better of the two heads.
    std::vector<QueueEntry> base_;
    std::vector<QueueEntry> sort_scratch_;  // sort_longest_first's room, kept between passes
    std::size_t cursor_ = 0;
    std::priority_queue<QueueEntry, std::vector<QueueEntry>, QueueOrder> extra_;
    bool filling_ = false;
    void start_queue();   // fills base_ with every mergeable edge, sorted
    bool queue_empty() const { return cursor_ == base_.size() && extra_.empty(); }
    QueueEntry queue_pop();

    bool journaling_ = false;
    std::vector<JournalEntry> journal_;
    std::size_t saved_faces_ = 0;
    // What the current try_merge did, for the caller's statistics and re-queueing; only
    // meaningful after it returned true.
    std::vector<std::uint32_t> created_;  // surviving half-edges of removed vertices
    std::vector<std::uint32_t> moved_;    // moved vertices
    std::size_t pending_cuts_ = 0;
    double pending_max_move_ = 0.0;
    double pending_max_cut_ = 0.0;
    std::uint32_t merged_face_edge_ = kNoIndex;  // a half-edge of the merged face
    // Scratch buffers reused across calls (no per-merge allocation once they have grown).
    std::vector<std::uint32_t> scratch_a_, scratch_b_, scratch_out_, ring_move_, ring_check_;
    mutable std::vector<Vec2> scratch_pts_;
};

/// The range checks of merge_convex's options (invalid_argument naming the option).
Status check_merge_options(const MergeOptions& options);

/// Exact test that a closed polygon whose every corner is a strict left turn winds once (is
/// simple and convex): the sign of dy along its edges changes exactly twice, cyclically.
bool winds_once(const std::vector<Vec2>& pts);

/// Polygons per work item of add_polygon_moments: fixed, so the items do not depend on the
/// thread count.
inline constexpr std::size_t kPolygonsPerItem = 1024;

/// Adds the moments of polygon k to moments[k * stride .. (k + 1) * stride) for every k < count,
/// where corners(k, pts) fills pts with polygon k's corners. On `threads` threads (each with a
/// workspace of its own); each polygon is one add into its own slot, as in a loop on one thread,
/// so the result is the same for every count.
template <typename Corners>
void add_polygon_moments(const PolygonMoments& raster, std::size_t count, int threads, double* moments,
                         const Corners& corners) {
    const std::size_t stride = raster.stride();
    const std::size_t items = (count + kPolygonsPerItem - 1) / kPolygonsPerItem;
    std::vector<PolygonMoments::Workspace> workspaces(detail::worker_count(threads, items));
    std::vector<std::vector<Vec2>> pts(workspaces.size());
    detail::parallel_for(threads, items, [&](std::size_t item, std::size_t worker) {
        const std::size_t end = std::min(count, (item + 1) * kPolygonsPerItem);
        for (std::size_t k = item * kPolygonsPerItem; k < end; ++k) {
            pts[worker].clear();
            corners(k, pts[worker]);
            raster.add(pts[worker].data(), pts[worker].size(), moments + k * stride, workspaces[worker]);
        }
    });
}

}  // namespace ccm::merge_detail
