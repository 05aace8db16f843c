// cli/tri_files.hpp — reading and writing Triangle's file formats (.node, .poly, .ele, .edge,
// .neigh) for `ccm tri`, written from the formats' public descriptions (Triangle's web pages),
// so files and scripts made for Triangle work unchanged. CLI only.
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/triangulation.hpp"

#include <unordered_map>

#include <cstdint>
#include <string>
#include <vector>

namespace ccm::cli {

/// A line of a .poly file's regional attribute section: `<#> <x> <y> <attribute> <max area>`
/// (one value after x y serves as both; a negative area means no area constraint).
struct TriangleRegion {
    Vec2 point;
    double attribute = 0.0;
    double max_area = -1.0;
};

/// What a .node / .poly file holds.
struct TriangleInput {
    Pslg pslg;
    std::vector<std::vector<double>> attributes;  ///< per vertex
    std::vector<std::int64_t> vertex_markers;     ///< per vertex (0 when the file has none)
    std::vector<std::int64_t> segment_markers;    ///< per segment
    std::vector<TriangleRegion> regions;          ///< .poly regional attributes / area constraints
    std::size_t attribute_count = 0;
    bool has_vertex_markers = false;
    int first_number = 1;  ///< numbering base of the file (its first vertex's number: 0 or 1)
    bool numbered = false; ///< false when the file had no vertex to take the base from
};

/// Parses a .node file's text. `name` is used in messages ("name:LINE: problem").
Status parse_node(const std::string& name, const std::string& text, TriangleInput& out);
/// Parses a .poly file's text. When its vertex count is 0 the vertices come from `node_text`
/// (the .node file of the same base name, read by the caller; `node_name` for messages).
Status parse_poly(const std::string& name, const std::string& text, const std::string& node_name,
                  const std::string* node_text, TriangleInput& out);

/// The triangles of a .ele file (for -r, refining an earlier mesh): corners as 0-based vertex
/// indices (the first three nodes of a line; a 6-node line's extra nodes are ignored) and
/// `attribute_count` attributes per triangle.
struct TriangleElements {
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::size_t attribute_count = 0;
    std::vector<double> attributes;  ///< attribute_count per triangle, triangle after triangle
};

/// Parses a .ele file's text: `<#triangles> <nodes per triangle> <#attributes>`, then
/// `<#> <node> <node> <node> ... [attributes]`, triangles numbered consecutively from 0 or 1,
/// nodes numbered like the .node file (`first_vertex`, `vertex_count` vertices).
Status parse_ele(const std::string& name, const std::string& text, int first_vertex, std::size_t vertex_count,
                 TriangleElements& out);
/// Parses a .area file's text: `<#triangles>`, then `<#> <maximum area>` per triangle (numbered
/// consecutively from 0 or 1); `triangle_count` must match the .ele. A maximum area <= 0 means
/// no constraint (Triangle documents a negative one) and is stored as 0.
Status parse_area(const std::string& name, const std::string& text, std::size_t triangle_count,
                  std::vector<double>& max_areas);

/// Output files as text, in Triangle's formats with numbering base `first`.
struct TriangleOutput {
    std::string node, ele, edge, neigh, poly;
};
struct TriangleCarry;  // tri_carry.hpp: markers and attributes per output item
/// The output files of `mesh` with the markers and attributes of `carry` (tri_carry.hpp).
void format_outputs(const TriMesh& mesh, const TriangleInput& input, const TriangleCarry& carry, int first,
                    bool want_edge, bool want_neigh, bool want_poly, TriangleOutput& out);

}  // namespace ccm::cli
