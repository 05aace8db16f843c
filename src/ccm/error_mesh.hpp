// ccm/error_mesh.hpp — the error objective of the convex merge (`--objective error`): the same
// guarantees as the paper's merge (Forsythe, Kurlin, Fitzgibbon, ISVC 2016, Algorithm 4: strictly
// convex faces, angles ≥ the bound, G covered, faces tiling the image), but the faces are chosen to
// lower the reconstruction error RE of Definition 1 instead of removing the longest edges first.
// How it works and when to use which objective: docs/error-mesh.md.
//
//   1. densify: Steiner points at the centres of the leaves of a quadtree split where the image's
//      squared deviation from its mean is largest (summed-area tables), kept away from G, so the
//      triangulation has small triangles where the error is and the merge has freedom there;
//   2. moments: Σa, Σa·I, Σa·I² per triangle from one exact coverage pass (a = Area(pixel ∩ face));
//   3. merge cheapest first by the Ward cost |A||B|/(|A|+|B|)·|c_A − c_B|² (the exact increase of
//      RE with mean colours), among the merges the convexity and angle checks of Algorithm 4 allow;
//      when no such merge remains above the target count, the same in cost order with the paper's
//      perturbations, then star splits (ccm/merge.hpp), so the minimal count stays reachable;
//   4. vertex optimisation: vertices move downhill in RE (optimize_vertices), the guarantees kept;
//   5. at a fixed count, the cheapest merge is traded for the best chord split of another face
//      while that lowers RE (docs/error-mesh.md#fixed-count-trades).
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/coverage.hpp"
#include "ccm/image.hpp"
#include "ccm/lsd.hpp"
#include "ccm/merge.hpp"
#include "ccm/triangulation.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ccm {

/// Which faces the merge keeps.
enum class MergeObjective : std::uint8_t {
    faithful = 0,  ///< the paper's Algorithm 4: longest edges first (the default)
    error = 1,     ///< cheapest first by the increase of RE (this header)
};

struct ErrorMeshOptions {
    /// Without a target count: a merge is refused when it would add more than this RMS error
    /// (nRMS %, i.e. percent of 255) over the pixels of the merged face: 100·sqrt(ΔRE / (|A∪B|·C))
    /// / 255 > max_merge_cost. Ignored when face counts are given. Must be ≥ 0. The default lands
    /// near the paper's face counts on photographs (4: 1.0-1.8x of them; 6: 1.0-1.3x; 9: 0.98-1.08x).
    double max_merge_cost = 8.0;
    /// Triangles per face of the largest target count that the densification aims at: Steiner
    /// points are added until the refined triangulation has about this many (none when the
    /// paper's triangulation has that many already, e.g. at the paper's own count). Greedy convex
    /// merging gets stuck at about a quarter of the triangles it starts from, so more than ~5
    /// makes the count unreachable without perturbations; fewer leaves the merge no choice
    /// (4.5: the middle of 3.5-5.5, which all did better than the paper's triangulation).
    /// 0 adds no points.
    double triangles_per_face = 4.5;
    /// Smallest quadtree cell (pixels): added points are at least this far apart.
    double min_cell_px = 2.0;
    /// Added points keep this distance (pixels) from G, so the refinement does not crowd G.
    double graph_clearance_px = 1.5;
    /// Segment selection (docs/error-mesh.md#segment-selection): a segment of LSD whose two sides
    /// differ by less than this (gray levels, 0..255; segment_contrasts) is left out of G, so its
    /// faces are free to go where the error is. 0 (default): every segment is kept.
    double min_contrast = 0.0;
    /// Vertex optimisation after the merge (docs/error-mesh.md#vertex-optimisation): at most this
    /// many sweeps over the vertices (fewer when a sweep moves none). 0: vertices stay where the
    /// merge left them.
    std::uint32_t vertex_sweeps = 1;
    /// Candidate positions evaluated per vertex and sweep at most (the effort bound; each costs
    /// two exact triangle rasterisations per face around the vertex). Must be ≥ 1.
    std::uint32_t vertex_evaluations = 4;
    /// Share of the movable vertices visited per sweep: those with the largest predicted gain
    /// (the derivative of RE times the first step). In (0, 1].
    double vertex_fraction = 0.5;
    /// Fixed-count trades (docs/error-mesh.md#fixed-count-trades): at each target count, the
    /// cheapest merge of two adjacent faces is traded for the best split of another face along a
    /// chord while that lowers RE, at most once per face of the count. Ignored in threshold mode.
    bool trades = true;
    /// Threads, >= 1, for the exact moments of the triangles and of the faces before the vertex
    /// optimisation (polygons side by side); the result is the same, bit for bit, for every
    /// count (docs/threads.md). run_pipeline sets it from PipelineOptions::threads.
    int threads = 1;
};

/// What the error merge did.
struct ErrorMergeReport {
    std::size_t added_points = 0;      ///< Steiner points of the densification
    std::size_t cost_merges = 0;       ///< merges in cost order without perturbation
    std::size_t perturbed_merges = 0;  ///< merges in cost order with perturbation
    std::size_t star_splits = 0;
    std::size_t refused_by_cost = 0;   ///< merges above max_merge_cost (threshold mode)
    bool stuck = false;                ///< a requested count could not be reached
    std::size_t vertex_moves = 0;      ///< vertex moves of the vertex optimisation (all counts)
    std::size_t trades = 0;            ///< merge-for-split trades at the target counts (all counts)
};

/// What optimize_vertices did.
struct VertexOptimizationReport {
    std::size_t sweeps = 0;
    std::size_t moves = 0;       ///< accepted moves (each lowers RE with mean colours)
    double max_move_px = 0.0;    ///< largest distance of a vertex from where it started
};

/// The contrast of each segment (LSD's centre-origin frame, as detect_segments gives them): the
/// difference between the image's means over two strips along it, one on each side, from 1 to
/// 3 pixels off the segment (exact pixel areas, ccm/coverage.hpp), in gray levels on the 0..255
/// scale (16-bit samples divided by 257); for RGB(A) the root mean square over the three
/// channels' differences (alpha ignored). A strip with no pixel inside the image gives +inf
/// (nothing to compare: the segment is kept). `contrast` gets one value per segment.
/// Errors: invalid_argument for an invalid view or a non-finite segment (contrast left empty).
Status segment_contrasts(const ImageView& image, const std::vector<Segment>& segments,
                         std::vector<double>& contrast);

/// Steiner points for the densification (step 1 above): at most `count` points, at quadtree leaf
/// centres, each ≥ options.graph_clearance_px from every segment of `graph` and inside the
/// image. Deterministic. `gray` is the gray image the cost is measured on.
Status error_steiner_points(const ImageView& gray, const Pslg& graph, std::size_t count,
                            const ErrorMeshOptions& options, std::vector<Vec2>& points);

/// The error merge (steps 2-3) of `mesh` for `image` (same rectangle as the mesh; gray or
/// gray+alpha: the cost is on gray; RGB(A): summed over the three channels; samples on the 0..255
/// scale). `counts` are the target face counts, any order (empty: threshold mode with
/// options.max_merge_cost); `outs` and `reports` get one mesh per count in the order given (a
/// single mesh in threshold mode), each with the post-conditions of merge_convex. One merge serves
/// every count: before the vertex moves and trades each output gets on its own copy
/// (options.vertex_sweeps, options.trades), the faces of a smaller count are unions of those of a
/// larger one, except where a count needed perturbations or star splits. A count below what the merge can reach gives the
/// smallest reachable mesh (MergeReport::target_reached false, error_report.stuck). Deterministic.
/// Errors: invalid_argument (mesh as merge_convex, image size, options out of range), and those of
/// compute_coverage on the triangles.
Status merge_by_error(const TriMesh& mesh, const ImageView& image, const MergeOptions& merge_options,
                      const ErrorMeshOptions& options, const std::vector<std::size_t>& counts,
                      std::vector<PolygonMesh>& outs, std::vector<MergeReport>& reports,
                      ErrorMergeReport& error_report);

/// Vertex optimisation (docs/error-mesh.md#vertex-optimisation): moves the vertices of the convex
/// mesh `mesh` of the width x height image of `moments` to lower RE with mean colours per face:
/// free vertices (no constrained edge, inside the image) anywhere, a vertex between exactly two
/// collinear constrained edges (a Steiner point on G, a vertex of the border) along them; other
/// vertices stay. A move is accepted only when it lowers RE and every corner it changes stays
/// strictly convex (exact orient2d) with an angle ≥ min(min_angle_deg, its angle before), so the
/// post-conditions of merge_convex stay true and G stays covered. At most options.vertex_sweeps
/// sweeps in vertex order, options.vertex_evaluations candidates per vertex and sweep.
/// Deterministic. Topology (faces, constrained_edges) is unchanged.
/// Errors: invalid_argument (empty `moments`, bad indices, faces of < 3 vertices, a bound outside
/// [0, 180)); `mesh` is then unchanged.
Status optimize_vertices(PolygonMesh& mesh, PolygonMoments& moments, double width, double height,
                         double min_angle_deg, const ErrorMeshOptions& options,
                         VertexOptimizationReport& report);

}  // namespace ccm
