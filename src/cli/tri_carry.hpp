// cli/tri_carry.hpp — what `ccm tri` carries from its input to its output the way Triangle's
// documentation describes (its switches and file formats are public): segment markers on every
// output edge that lies on an input segment, vertex markers inherited from those segments,
// vertex attributes linearly interpolated at new vertices, and regional attributes (-A) on
// the triangles of each segment-bounded region. CLI only.
// SPDX-License-Identifier: MIT
#pragma once

#include "cli/tri_files.hpp"

#include "ccm/triangulation.hpp"

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

namespace ccm::cli {

/// Per output vertex / edge / triangle, what format_outputs writes.
struct TriangleCarry {
    std::vector<std::vector<double>> vertex_attributes;  ///< per mesh vertex (attribute_count each)
    std::vector<std::int64_t> vertex_markers;            ///< per mesh vertex, final
    std::unordered_map<std::uint64_t, std::int64_t> segment_markers;  ///< edge key → input segment marker
    std::size_t triangle_attribute_count = 0;            ///< per triangle: 1 with -A; with -r the .ele's (+1 with -A)
    std::vector<double> triangle_attributes;             ///< triangle_attribute_count per triangle, triangle after triangle
};

/// Key of the undirected edge (a, b) in TriangleCarry::segment_markers.
inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
    return a < b ? (std::uint64_t{a} << 32 | b) : (std::uint64_t{b} << 32 | a);
}

/// Per triangle of `mesh`, the value of the region it lies in: its attribute, or with `areas`
/// its maximum area (0 when negative); 0 for triangles of no listed region. A region is the set
/// of triangles reachable from its point without crossing a constrained edge; later regions win.
void regional_values(const TriMesh& mesh, const std::vector<TriangleRegion>& regions, bool areas,
                     std::vector<double>& out);

/// The area bound of a triangle (RefineOptions::max_area_of_triangle) from the .poly's regional
/// constraints: the maximum area of the region holding its centroid, located in `cdt` (the
/// triangulation before refinement, whose triangles each lie in one region); 0 for none.
std::function<double(Vec2, Vec2, Vec2)> regional_area_bound(const TriMesh& cdt, const std::vector<TriangleRegion>& regions);

/// The triangle of `m` containing p, walking from triangle `hint` and scanning every triangle
/// when the walk leaves the mesh (then: the triangle p is least outside of), with p's barycentric
/// weights in it (all >= 0 when p is inside).
std::uint32_t locate_triangle(const TriMesh& m, Vec2 p, std::uint32_t hint, std::array<double, 3>& weights);

/// Fills `out` for the final mesh. `initial` is the triangulation before refinement (the
/// piecewise-linear interpolant of the input attributes lives on it); `regional` asks for -A.
void carry_over(const TriMesh& initial, const TriMesh& mesh, const TriangleInput& input,
                const std::vector<std::uint32_t>& vertex_map, bool regional, TriangleCarry& out);

}  // namespace ccm::cli
