// ccm/triangulation.hpp — constrained Delaunay triangulation of a planar straight-line graph and
// Delaunay refinement to a minimum angle (Triangle-style, written for ccm from the papers):
//   * CDT: incremental Delaunay insertion with Lawson flips in Hilbert order, then segment
//     insertion by edge flipping (Sloan), with exact predicates for every decision;
//   * refinement: Ruppert 1995 and Shewchuk 2002 ("Delaunay refinement algorithms for triangular
//     mesh generation", CGTA 22): encroached subsegments split first (concentric shells at
//     vertices shared by segments), bad triangles removed by circumcentre or Üngör's off-centre,
//     shortest edge first, and the Miller–Pav–Walkington rule at small input angles.
// See docs/triangulation.md.
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ccm {

/// Where a mesh vertex came from.
enum class VertexKind : std::uint8_t {
    input = 0,     ///< a vertex of the input Pslg (duplicates merged into one)
    crossing = 1,  ///< made by `triangulate` where two input segments cross
    segment = 2,   ///< a Steiner point made by `refine_delaunay` on a subsegment
    free = 3,      ///< a Steiner point made by `refine_delaunay` inside the domain
};

/// A triangle mesh with adjacency and per-edge constraint marks.
///
/// Invariants (checked by `validate_triangulation`):
/// * `triangles[t]` is positively oriented: orient2d(v0, v1, v2) > 0 (see core.hpp's frame).
/// * `neighbours[t][i]` is the triangle across the edge opposite vertex i, i.e. the edge
///   (v[(i+1)%3], v[(i+2)%3]); kNoIndex on the domain boundary. Adjacency is symmetric.
/// * `constrained[t][i]` marks that edge as lying on an input segment; domain boundary edges are
///   always constrained. The mark is the same on both sides of an edge.
/// * Unconstrained edges are locally Delaunay (exact incircle), so the mesh is the constrained
///   Delaunay triangulation of its vertices and constrained edges.
/// * `kind` and `input_index` have one entry per vertex (they may be left empty by code that
///   builds a TriMesh by hand; `refine_delaunay` then treats every vertex as `input`).
///   Vertex numbering: `triangulate` puts the distinct input vertices first, in the order of
///   their first occurrence in Pslg::vertices, then the crossing vertices; `refine_delaunay` appends its
///   Steiner points. `input_index[v]` is the Pslg vertex index (first of merged duplicates) for
///   `input` vertices and kNoIndex otherwise.
struct TriMesh {
    std::vector<Vec2> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;   // orient2d(v0, v1, v2) > 0
    std::vector<std::array<std::uint32_t, 3>> neighbours;  // [t][i]: triangle across edge opposite vertex i, kNoIndex on the boundary
    std::vector<std::array<bool, 3>> constrained;          // edge opposite vertex i lies on an input segment (boundary edges always)
    std::vector<VertexKind> kind;                          // per vertex
    std::vector<std::uint32_t> input_index;                // per vertex: Pslg vertex index, kNoIndex for made vertices
};

/// Which region `triangulate` meshes.
enum class TriangulateDomain {
    /// The convex hull of the vertices; hull edges become constrained (Triangle's `-pc`). The
    /// pipeline's domain: its PSLG includes the image border, whose hull is the image rectangle.
    convex_hull,
    /// The region enclosed by segments: triangles reachable from outside the hull without
    /// crossing a segment are removed (Triangle's `-p` without `-c`).
    enclosed_by_segments,
};

struct TriangulateOptions {
    TriangulateDomain domain = TriangulateDomain::convex_hull;
    /// Remove the triangles reachable from each Pslg::holes point without crossing a segment.
    bool use_holes = true;
    /// Bound on the crossing vertices made while resolving crossing segments (guards against
    /// pathological inputs; every crossing normally makes one).
    std::size_t max_crossing_vertices = std::size_t{1} << 24;
    /// A crossing point (a rounded construction) closer than this fraction of the bounding box's
    /// larger side to an endpoint of either segment is snapped onto that endpoint. Nearly
    /// concurrent segments otherwise make endless cascades of crossing vertices an ulp apart.
    double crossing_snap_fraction_of_extent = 1e-12;
    Limits limits;
};

/// What `triangulate` had to repair in the input, so the caller knows.
struct TriangulateReport {
    std::size_t input_vertices = 0;
    std::size_t merged_duplicate_vertices = 0;  ///< vertices equal to an earlier one
    std::size_t dropped_zero_length_segments = 0;
    std::size_t duplicate_segments = 0;          ///< segments that were already present (same or reversed)
    std::size_t vertices_on_segments = 0;        ///< times a vertex on a segment's interior split it
    std::size_t crossing_vertices = 0;           ///< vertices made where segments cross
    std::size_t snapped_crossings = 0;           ///< crossings resolved by snapping onto an endpoint
    std::size_t merged_overlaps = 0;             ///< collinear overlapping pieces merged into one
    std::size_t removed_hole_triangles = 0;      ///< triangles removed by holes or as exterior
    /// Per Pslg vertex, the mesh vertex it became (duplicates map to the same one).
    std::vector<std::uint32_t> vertex_map;
};

/// Constrained Delaunay triangulation of `pslg` inside the domain chosen by `options`.
/// Post on ok: `mesh` satisfies every invariant of TriMesh; every input segment is the union of
/// constrained edges (split at vertices on it and at crossings).
/// Errors: invalid_argument (NaN/inf coordinate or one beyond 1e60, segment index out of range, fewer than 3
/// distinct vertices, all vertices collinear, a hole or the exterior removing every triangle),
/// limit_exceeded (more segments than options.limits.max_segments, more than 2^30 vertices, or
/// more crossings than max_crossing_vertices). On error `mesh` is cleared.
Status triangulate(const Pslg& pslg, const TriangulateOptions& options, TriMesh& mesh, TriangulateReport& report);

/// Which circle a vertex must be in to encroach a subsegment.
enum class Encroachment {
    diametral_circle,  ///< Ruppert: the vertex sees the subsegment at an angle > 90°
    diametral_lens,    ///< Chew: at an angle >= 180° − 2·min_angle (fewer Steiner points)
};

struct RefineOptions {
    double min_angle_deg = 20.0;  ///< Triangle's -q: no angle below this (except at small input angles); 0..60
    double max_area_px2 = 0.0;    ///< Triangle's -a: no triangle larger than this; 0 = no bound
    /// A varying area bound besides max_area_px2 (Triangle's -a without a number: regional
    /// constraints or a .area file): max_area_of_triangle(max_area_context, a, b, c) is the
    /// largest area allowed for the triangle with corners a, b, c (counterclockwise), <= 0 for
    /// none. Called whenever a triangle is classified, so it must give the same answer for the
    /// same triangle. A plain function and context keep the options trivially copyable. Null: none.
    double (*max_area_of_triangle)(void* context, Vec2 a, Vec2 b, Vec2 c) = nullptr;
    void* max_area_context = nullptr;
    /// Steiner-point budget; 0 = automatic (20 × the mesh's vertices + 10^4).
    std::size_t max_steiner_points = 0;
    /// Triangles whose shortest edge or smallest altitude is below this are left alone;
    /// subsegments shorter than twice this are not split. Guarantees termination at any bound.
    double min_edge_length_px = 1e-3;
    Encroachment encroachment = Encroachment::diametral_lens;
    bool use_offcentres = true;  ///< Üngör's off-centres (fewer triangles) instead of circumcentres only
};

struct RefineReport {
    std::size_t steiner_points = 0;          ///< vertices added (segment_steiner + free_steiner)
    std::size_t segment_steiner_points = 0;  ///< of which on subsegments
    std::size_t free_steiner_points = 0;     ///< of which inside the domain
    bool budget_exhausted = false;           ///< stopped by max_steiner_points
    /// Triangles with an angle below min_angle_deg at the end (or larger than the area bound).
    /// A small input angle is a corner where two constrained edges meet below min_angle_deg, or
    /// the Miller–Pav–Walkington case (see refine.cpp).
    std::size_t triangles_below_bound = 0;
    /// Of those, the ones whose shortest edge or smallest altitude is below min_edge_length_px
    /// (never split: features below the resolution, e.g. a vertex an ulp from a segment).
    std::size_t triangles_below_bound_too_small = 0;
    /// Of the rest (not at a small input angle), the ones refinement had to leave: their centre lies
    /// beyond a constrained edge that cannot be split (shorter than 2 · min_edge_length_px, or with
    /// a vertex so close to it that no split point keeps the triangles on both sides positively
    /// oriented), or coincides with a vertex. Like too_small, a feature below the resolution.
    std::size_t triangles_below_bound_blocked = 0;
    /// Of the rest, the ones neither at a small input angle nor blocked (0 unless the budget ran out).
    std::size_t triangles_below_bound_not_at_small_input_angle = 0;
    double min_angle_deg = 0.0;  ///< smallest angle of the final mesh
    double max_angle_deg = 0.0;  ///< largest angle of the final mesh
};

/// Delaunay refinement of `mesh` (as made by `triangulate`) in place.
/// Post: `mesh` still satisfies every TriMesh invariant (also on budget_exhausted); constrained
/// edges are only ever split, never removed; input vertices keep their indices.
/// Returns ok, or budget_exhausted (the mesh is valid, the report says how many triangles were
/// left below the bound), or invalid_argument (options out of range: NaN, angle outside [0, 60],
/// negative area or edge length; or the mesh breaks a TriMesh invariant other than Delaunay —
/// it is validated first, so a hand-made broken mesh gives an error, never a crash).
Status refine_delaunay(const RefineOptions& options, TriMesh& mesh, RefineReport& report);

/// Options for `validate_triangulation`.
struct ValidateOptions {
    bool check_delaunay = true;  ///< every unconstrained edge locally Delaunay (exact incircle)
    bool compute_angles = true;  ///< fill min_angle_deg / max_angle_deg (three atan2 per triangle)
    /// If > 0: the triangle areas must sum to this within relative_area_tolerance.
    double expected_area_px2 = 0.0;
    double relative_area_tolerance = 1e-9;
};

/// The result of `validate_triangulation`, as data: counts per kind of broken invariant, each
/// with its problems (ValidationReport); `ok()` when no invariant is broken.
struct TriangulationReport : ValidationReport {
    std::size_t triangles = 0;
    std::size_t vertices = 0;
    std::size_t constrained_edges = 0;  ///< counted once per edge
    std::size_t boundary_edges = 0;
    std::size_t bad_index = 0;            ///< vertex/neighbour indices out of range, size mismatches
    std::size_t non_positive = 0;         ///< triangles with orient2d <= 0
    std::size_t asymmetric_adjacency = 0; ///< neighbour links not mirrored or edges not matching
    std::size_t asymmetric_constraints = 0;
    std::size_t unconstrained_boundary = 0;
    std::size_t non_delaunay_edges = 0;
    std::size_t unused_vertices = 0;      ///< vertices in no triangle (informational, not an error)
    double area_px2 = 0.0;
    bool area_mismatch = false;
    double min_angle_deg = 0.0;
    double max_angle_deg = 0.0;
};

/// Checks every TriMesh invariant. Never fails; reports.
TriangulationReport validate_triangulation(const TriMesh& mesh, const ValidateOptions& options = {});

/// The three angles of triangle t in degrees (floating point, for statistics only).
std::array<double, 3> triangle_angles_deg(const TriMesh& mesh, std::size_t t);

}  // namespace ccm
