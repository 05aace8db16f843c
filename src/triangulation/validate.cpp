// mesh/validate.cpp — validate_triangulation: every TriMesh invariant checked with exact
// predicates (orientation, adjacency symmetry, constraint symmetry, boundary constrained, local
// Delaunay of unconstrained edges), plus the area sum and angle range as data.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/triangulation.hpp"

#include "ccm/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace ccm {
namespace {

int next3(int i) { return i == 2 ? 0 : i + 1; }
int prev3(int i) { return i == 0 ? 2 : i - 1; }

void note(TriangulationReport& r, std::string text) { r.add_problem(std::move(text)); }

}  // namespace

std::array<double, 3> triangle_angles_deg(const TriMesh& mesh, std::size_t t) {
    std::array<double, 3> out{0, 0, 0};
    const auto& v = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
        const Vec2 p = mesh.vertices[v[k]], a = mesh.vertices[v[next3(k)]], b = mesh.vertices[v[prev3(k)]];
        const Vec2 u = a - p, w = b - p;
        out[k] = vector_angle(u, w) * (180.0 / kPi);
    }
    return out;
}

namespace {

// Edge k of triangle t (vertices v): a constrained boundary edge, or a neighbour in range that
// holds the reversed edge and points back at t, with the same constraint mark; unconstrained
// edges locally Delaunay when asked.
void check_triangle_edge(const TriMesh& mesh, std::size_t t, int k, const ValidateOptions& options,
                         TriangulationReport& r) {
    const std::size_t nt = mesh.triangles.size(), nv = mesh.vertices.size();
    const auto& v = mesh.triangles[t];
    const std::uint32_t a = v[next3(k)], b = v[prev3(k)];
    const std::uint32_t s = mesh.neighbours[t][k];
    if (s == kNoIndex) {
        ++r.boundary_edges;
        ++r.constrained_edges;
        if (!mesh.constrained[t][k]) {
            ++r.unconstrained_boundary;
            note(r, "boundary edge " + std::to_string(k) + " of triangle " + std::to_string(t) + " is not constrained");
        }
        return;
    }
    if (s >= nt) {
        ++r.bad_index;
        note(r, "triangle " + std::to_string(t) + " has a neighbour index out of range");
        return;
    }
    // The neighbour must hold the reversed edge b→a and point back at t.
    const auto& sv = mesh.triangles[s];
    int j = -1;
    for (int m = 0; m < 3; ++m)
        if (sv[next3(m)] == b && sv[prev3(m)] == a) j = m;
    if (j < 0 || mesh.neighbours[s][j] != t) {
        ++r.asymmetric_adjacency;
        note(r, "triangles " + std::to_string(t) + " and " + std::to_string(s) + " disagree about their shared edge");
        return;
    }
    if (mesh.constrained[s][j] != mesh.constrained[t][k]) {
        ++r.asymmetric_constraints;
        note(r, "the constraint mark of an edge of triangle " + std::to_string(t) + " differs between its sides");
    }
    if (t < s && mesh.constrained[t][k]) ++r.constrained_edges;
    if (options.check_delaunay && !mesh.constrained[t][k] && t < s && sv[j] < nv) {
        if (incircle(mesh.vertices[v[0]], mesh.vertices[v[1]], mesh.vertices[v[2]], mesh.vertices[sv[j]]) > 0) {
            ++r.non_delaunay_edges;
            note(r, "the edge between triangles " + std::to_string(t) + " and " + std::to_string(s) +
                        " is not locally Delaunay");
        }
    }
}

// Triangle t: vertex indices in range (marking them used), positive orientation, its area and
// angles into the report, then its three edges.
void check_triangle(const TriMesh& mesh, std::size_t t, const ValidateOptions& options, std::vector<std::uint8_t>& used,
                    TriangulationReport& r) {
    const std::size_t nv = mesh.vertices.size();
    const auto& v = mesh.triangles[t];
    if (v[0] >= nv || v[1] >= nv || v[2] >= nv) {
        ++r.bad_index;
        note(r, "triangle " + std::to_string(t) + " has a vertex index out of range");
        return;
    }
    for (int k = 0; k < 3; ++k) used[v[k]] = 1;
    const double o = orient2d(mesh.vertices[v[0]], mesh.vertices[v[1]], mesh.vertices[v[2]]);
    if (!(o > 0)) {
        ++r.non_positive;
        note(r, "triangle " + std::to_string(t) + " is not positively oriented");
    }
    r.area_px2 += 0.5 * cross(mesh.vertices[v[1]] - mesh.vertices[v[0]], mesh.vertices[v[2]] - mesh.vertices[v[0]]);
    if (options.compute_angles) {
        const auto angles = triangle_angles_deg(mesh, t);
        for (double a : angles) {
            r.min_angle_deg = std::min(r.min_angle_deg, a);
            r.max_angle_deg = std::max(r.max_angle_deg, a);
        }
    }
    for (int k = 0; k < 3; ++k) check_triangle_edge(mesh, t, k, options, r);
}

}  // namespace

// The checks of the file header: array sizes, every triangle and its edges, unused vertices,
// the area sum.
TriangulationReport validate_triangulation(const TriMesh& mesh, const ValidateOptions& options) {
    TriangulationReport r;
    const std::size_t nt = mesh.triangles.size(), nv = mesh.vertices.size();
    r.triangles = nt;
    r.vertices = nv;
    if (mesh.neighbours.size() != nt || mesh.constrained.size() != nt) {
        ++r.bad_index;
        note(r, "neighbours/constrained sizes differ from triangles");
        return r;
    }
    if ((!mesh.kind.empty() && mesh.kind.size() != nv) || (!mesh.input_index.empty() && mesh.input_index.size() != nv)) {
        ++r.bad_index;
        note(r, "kind/input_index sizes differ from vertices");
    }
    std::vector<std::uint8_t> used(nv, 0);
    r.min_angle_deg = nt ? 180.0 : 0.0;
    for (std::size_t t = 0; t < nt; ++t) check_triangle(mesh, t, options, used, r);
    for (std::size_t i = 0; i < nv; ++i)
        if (!used[i]) ++r.unused_vertices;
    if (options.expected_area_px2 > 0) {
        const double diff = std::fabs(r.area_px2 - options.expected_area_px2);
        if (!(diff <= options.relative_area_tolerance * options.expected_area_px2)) {
            r.area_mismatch = true;
            note(r, "triangle areas sum to " + std::to_string(r.area_px2) + ", expected " +
                        std::to_string(options.expected_area_px2));
        }
    }
    return r;
}

}  // namespace ccm
