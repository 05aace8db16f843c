// ccm/merge.hpp — merging a constrained triangulation into a mesh of strictly convex polygons:
// Algorithm 4 of J. Forsythe, V. Kurlin, A. Fitzgibbon, "Resolution-independent superpixels based on
// convex constrained meshes without small angles" (ISVC 2016), as described in
// docs/merge.md, with exact convexity (no angular slack).
//
// Four steps over a half-edge structure built once from the triangles:
//   1. remove unconstrained edges, longest first, whenever the merged face stays strictly convex
//      (exact orient2d at the two junction vertices). A junction left with degree 2 is removed at
//      once when it is straight, or cut away when it is a free vertex (a Steiner point not on G:
//      the triangle it spans changes face, G does not move), so faces stay strictly convex;
//   2. perturbation: for an edge that pass 1 refused, move a junction vertex by at most
//      `perturb_distance_px` when that makes the merge possible without breaking the convexity
//      or the angle bound of any face around it (free vertices move anywhere within ε, vertices
//      on axis-parallel graph lines such as the border slide along them, other graph vertices stay);
//   3. star splits (ccm's addition): the three faces around a free degree-3 vertex become one or
//      two convex faces when one chord allows it; then passes 1-2 again, while that helps;
//   4. a final sweep removing straight degree-2 vertices.
// A vertex on a graph edge that is straight only up to rounding (refinement Steiner points are
// rounded constructions) may be nudged across the line by at most `collinear_tolerance_px`.
// Merging two convex faces only adds angles at the junctions, so the triangulation's angle bound
// carries over; perturbations are accepted only when no angle around the moved vertex falls below
// min(bound, its previous value).
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/triangulation.hpp"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

namespace ccm {

struct MergeOptions {
    /// The angle bound to keep (degrees): perturbations never create an angle below it (nor lower
    /// an angle that was already below it). The default is the refinement's 20°.
    double min_angle_deg = 20.0;
    /// ε, Min Distance of the paper (pixels): the largest move of a vertex in the perturbation
    /// pass. 0 disables pass 2.
    double perturb_distance_px = 3.0;
    /// 0: merge as far as possible. Otherwise stop as soon as the mesh has this many faces (the
    /// paper's way of making larger meshes); MergeReport::faces says exactly what was reached.
    std::size_t target_faces = 0;
    /// A degree-2 vertex between two edges of which at least one is constrained is removed when it
    /// lies within this distance (pixels) of the chord of its neighbours. Steiner points that the
    /// refinement put on a segment are rounded constructions, a few ulps off their segment; this
    /// lets them go without moving the graph's edges by more than this distance. Unconstrained
    /// straight vertices are removed only when exactly collinear (orient2d == 0).
    double collinear_tolerance_px = 1e-7;
    /// Run pass 2 (perturbation). When false the result is pass 1 + pass 3 only.
    bool perturb = true;
    /// A free vertex (not on the graph: a Steiner point inside a region) that a merge leaves with
    /// degree 2 is cut away, in any pass: the triangle it spans moves from one face to the other. This is the largest distance (pixels) of such a vertex from its chord; the
    /// default, infinity, is the authors' rule (their collapse has no distance bound). Graph
    /// edges and vertices never move in a cut, so the guarantees do not depend on it.
    double max_cut_distance_px = std::numeric_limits<double>::infinity();
    /// After the merge passes, replace the three faces around a free vertex of degree 3 (a "Y"
    /// no merge can remove) by one or two strictly convex faces when a chord allows it, then
    /// merge again; repeated while it helps (at most `max_rounds` times). Not in the authors'
    /// program; it keeps every guarantee (graph untouched, new corners checked).
    bool split_stars = true;
    int max_rounds = 4;
};

struct MergeReport {
    std::size_t triangles = 0;            ///< input triangles
    std::size_t faces_after_merge = 0;    ///< after pass 1
    std::size_t faces = 0;                ///< final face count (exactly the output's)
    std::size_t vertices = 0;             ///< output vertices
    std::size_t merges = 0;               ///< edges removed in pass 1
    std::size_t perturb_merges = 0;       ///< edges removed in pass 2
    std::size_t moved_vertices = 0;       ///< vertex moves accepted in pass 2
    std::size_t cut_vertices = 0;         ///< degree-2 vertices cut away (free ones, or graph
                                          ///< vertices straight up to collinear_tolerance_px)
    std::size_t removed_straight = 0;     ///< straight degree-2 vertices removed (any pass)
    std::size_t star_splits = 0;          ///< free degree-3 stars re-partitioned
    double max_move_px = 0.0;             ///< largest accepted vertex move (<= ε)
    double max_cut_px = 0.0;              ///< largest distance of a cut vertex from its chord
    bool target_reached = false;          ///< target_faces > 0 and the count was reached
};

/// Merges the triangles of `mesh` into strictly convex polygons.
/// Pre: `mesh` as documented in triangulation.hpp (triangles positively oriented, `neighbours`
/// symmetric, `constrained` symmetric, every boundary edge constrained).
/// Post (ok): `out.faces` positively oriented, strictly convex (every corner orient2d > 0), tiling
/// the triangulated domain; every constrained edge of `mesh` lies on an output edge (up to
/// `collinear_tolerance_px`); `out.constrained_edges` lists output edges (a < b, sorted) that
/// carry constrained triangle edges; every angle ≥ min(min_angle_deg, the smallest triangle angle
/// at that place). Unused vertices are dropped and the rest renumbered in their original order.
/// Deterministic. O(n log n) for n triangles (faces of bounded size).
/// Errors: invalid_argument (bad indices, non-finite coordinates, a non-positive triangle,
/// asymmetric neighbours, options out of range); `out` is then left empty.
Status merge_convex(const TriMesh& mesh, const MergeOptions& options, PolygonMesh& out,
                    MergeReport& report);

/// Smallest corner angle (degrees, computed in doubles) over all faces; 0 for an empty mesh.
/// Pre: valid vertex indices. O(total face size).
double min_face_angle_deg(const PolygonMesh& mesh);

/// What validate_convex_mesh found, as data: counts per kind of broken guarantee, each with its
/// problems (ValidationReport); `ok()` when every count is zero and the mesh has faces.
struct ConvexMeshReport : ValidationReport {
    std::size_t bad_indices = 0;         ///< out-of-range or repeated vertex indices, < 3 vertices
    std::size_t outside_vertices = 0;    ///< vertices not finite or outside [0, W] x [0, H]
    std::size_t non_convex_faces = 0;    ///< faces not simple and strictly convex (exact)
    std::size_t small_angles = 0;        ///< corners below min_angle_deg
    std::size_t unmatched_edges = 0;     ///< interior edges not shared by exactly two faces in
                                         ///< opposite directions, or border edges used twice
    std::size_t uncovered_graph_edges = 0;  ///< edges of G not covered by chains of mesh edges
    double area_sum = 0.0;               ///< Σ face areas (pixels²)
    double area_error = 0.0;             ///< |area_sum - W·H|
    bool area_mismatch = false;          ///< area_error above rounding (1e-9 · W·H)
    double min_angle_deg = 0.0;          ///< smallest corner angle over all faces
    std::size_t first_bad_face = static_cast<std::size_t>(-1);
};

/// Checks a convex mesh of the rectangle [0, W] x [0, H]: faces simple and strictly convex by exact
/// orient2d, every angle ≥ `min_angle_deg` (angles computed in doubles, 1e-9° allowance for
/// rounding), each interior edge shared by exactly two faces in opposite directions, areas summing
/// to W·H, and, when `graph` is not null, every segment of G covered by a chain of mesh edges
/// within 1e-6 px of it. O(n log n).
ConvexMeshReport validate_convex_mesh(const PolygonMesh& mesh, double width, double height,
                                      const Pslg* graph, double min_angle_deg);

}  // namespace ccm
