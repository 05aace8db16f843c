// cli/tri_previous_mesh.hpp — `ccm tri -r`: refining a previously generated mesh (.node + .ele,
// with -p a .poly for segments, with -a and no number a .area file of one maximum area per
// triangle), as Triangle's documentation of -r and of its file formats describes. ccm's
// triangulator builds its own starting triangulation: the constrained Delaunay triangulation of
// the mesh's vertices, constrained by the mesh's boundary edges (and the .poly's segments), with
// what lies outside the mesh's triangles removed; it is the input mesh whenever that mesh is
// the constrained Delaunay triangulation of those edges, as every mesh Triangle or ccm writes is.
// Triangles take their .ele attributes from the input triangle that holds their centroid, and
// the smallest area bound of the input triangles they overlap (docs/tri.md, "Refining an
// earlier mesh"). CLI only.
// SPDX-License-Identifier: MIT
#pragma once

#include "cli/tri_files.hpp"

#include "ccm/triangulation.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ccm::cli {

/// The mesh of a .node's vertices and a .ele's triangles as a TriMesh: every triangle positively
/// oriented (a clockwise one is turned), neighbours across shared edges, boundary edges
/// constrained (kind and input_index are left empty). Errors (naming `name`): a degenerate
/// triangle, an edge shared by more than two triangles or twice in one direction.
Status previous_mesh(const std::string& name, const std::vector<Vec2>& vertices, const TriangleElements& elements,
                     TriMesh& out);

/// The boundary edges of `previous` (each once, as vertex pairs): they bound the domain of -r.
std::vector<std::array<std::uint32_t, 2>> boundary_edges(const TriMesh& previous);

/// One point in every connected piece of `cdt` (across unconstrained edges) that lies outside
/// the triangles of `previous`: the holes that remove those pieces. `vertex_map` maps the
/// previous mesh's vertices to cdt's (TriangulateReport::vertex_map).
std::vector<Vec2> holes_outside(const TriMesh& previous, const TriMesh& cdt, const std::vector<std::uint32_t>& vertex_map);

/// Per triangle of `mesh`, the triangle of `previous` that contains its centroid (the nearest
/// one when rounding puts the centroid just outside). Neighbours are visited one after another
/// so that each walk is short.
std::vector<std::uint32_t> containing_triangles(const TriMesh& previous, const TriMesh& mesh);

/// The area bound of a triangle (RefineOptions::max_area_of_triangle) from the .area file: the
/// smallest positive bound of the triangles of `previous` its interior overlaps (0 when none has
/// one), so that every part of a constrained previous triangle ends up covered by triangles within
/// its bound. Walks from the last answer, so nearby queries are quick. Keeps references.
class PreviousAreaBound {
public:
    PreviousAreaBound(const TriMesh& previous, const std::vector<double>& max_areas);
    double operator()(Vec2 a, Vec2 b, Vec2 c);

private:
    const TriMesh* previous_;
    const std::vector<double>* max_areas_;
    std::uint32_t hint_ = 0, query_ = 0;
    std::vector<std::uint32_t> seen_in_query_, stack_;
};

}  // namespace ccm::cli
