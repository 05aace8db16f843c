// cli/tri_previous_mesh.cpp — the input side of `ccm tri -r` (tri_previous_mesh.hpp): the
// previous mesh with adjacency, its boundary, the holes it leaves, and point location in it.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/tri_previous_mesh.hpp"

#include "cli/tri_carry.hpp"

#include "ccm/predicates.hpp"

#include <algorithm>
#include <unordered_map>

namespace ccm::cli {
namespace {

std::uint64_t directed_key(std::uint32_t a, std::uint32_t b) { return std::uint64_t{a} << 32 | b; }

std::array<std::uint32_t, 3> sorted_corners(std::array<std::uint32_t, 3> v) {
    std::sort(v.begin(), v.end());
    return v;
}

// Per vertex, one triangle of `m` that has it as a corner (kNoIndex for a vertex of none).
std::vector<std::uint32_t> incident_triangle(const TriMesh& m) {
    std::vector<std::uint32_t> out(m.vertices.size(), kNoIndex);
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
        for (std::uint32_t v : m.triangles[t]) out[v] = t;
    return out;
}

// Whether the interiors of two positively oriented triangles overlap: they do unless an edge of
// one has the whole other triangle on or beyond its outer side (separating axis theorem; the
// edge normals of two triangles are the only candidate axes in the plane).
bool interiors_overlap(const std::array<Vec2, 3>& a, const std::array<Vec2, 3>& b) {
    const auto separated_by_edge_of = [](const std::array<Vec2, 3>& p, const std::array<Vec2, 3>& q) {
        for (int k = 0; k < 3; ++k) {
            const Vec2 from = p[k], to = p[(k + 1) % 3];
            if (orient2d(from, to, q[0]) <= 0 && orient2d(from, to, q[1]) <= 0 && orient2d(from, to, q[2]) <= 0) return true;
        }
        return false;
    };
    return !separated_by_edge_of(a, b) && !separated_by_edge_of(b, a);
}

std::array<Vec2, 3> corners(const TriMesh& m, std::uint32_t t) {
    return {m.vertices[m.triangles[t][0]], m.vertices[m.triangles[t][1]], m.vertices[m.triangles[t][2]]};
}

}  // namespace

Status previous_mesh(const std::string& name, const std::vector<Vec2>& vertices, const TriangleElements& elements,
                     TriMesh& out) {
    out = TriMesh{};
    TriMesh m;
    m.vertices = vertices;
    m.triangles = elements.triangles;
    const std::size_t nt = m.triangles.size();
    m.neighbours.assign(nt, {kNoIndex, kNoIndex, kNoIndex});
    m.constrained.assign(nt, {false, false, false});
    std::unordered_map<std::uint64_t, std::uint32_t> edge_owner;  // directed edge -> triangle * 3 + side
    edge_owner.reserve(3 * nt);
    for (std::uint32_t t = 0; t < nt; ++t) {
        auto& v = m.triangles[t];
        const double turn = orient2d(m.vertices[v[0]], m.vertices[v[1]], m.vertices[v[2]]);
        if (turn == 0)
            return Status::error(StatusCode::invalid_argument, name + ": triangle " + std::to_string(t) + " (from 0) is degenerate");
        if (turn < 0) std::swap(v[1], v[2]);  // Triangle writes counterclockwise; accept either
        for (std::uint32_t k = 0; k < 3; ++k) {
            const std::uint32_t a = v[(k + 1) % 3], b = v[(k + 2) % 3];
            if (!edge_owner.emplace(directed_key(a, b), 3 * t + k).second)
                return Status::error(StatusCode::invalid_argument, name + ": triangles overlap (edge " + std::to_string(a) +
                                                                       "-" + std::to_string(b) + " from 0, used twice in one direction)");
            const auto twin = edge_owner.find(directed_key(b, a));
            if (twin == edge_owner.end()) continue;
            m.neighbours[t][k] = twin->second / 3;
            m.neighbours[twin->second / 3][twin->second % 3] = t;
        }
    }
    for (std::uint32_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k) m.constrained[t][k] = m.neighbours[t][k] == kNoIndex;
    out = std::move(m);
    return Status::success();
}

std::vector<std::array<std::uint32_t, 2>> boundary_edges(const TriMesh& previous) {
    std::vector<std::array<std::uint32_t, 2>> edges;
    for (std::size_t t = 0; t < previous.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            if (previous.neighbours[t][k] == kNoIndex)
                edges.push_back({previous.triangles[t][(k + 1) % 3], previous.triangles[t][(k + 2) % 3]});
    return edges;
}

std::vector<Vec2> holes_outside(const TriMesh& previous, const TriMesh& cdt, const std::vector<std::uint32_t>& vertex_map) {
    // A cdt triangle with the corners of a previous triangle is inside; only the others (where
    // the two triangulations differ, or outside the previous mesh) need point location.
    std::vector<std::array<std::uint32_t, 3>> known;
    known.reserve(previous.triangles.size());
    for (const auto& v : previous.triangles) known.push_back(sorted_corners({vertex_map[v[0]], vertex_map[v[1]], vertex_map[v[2]]}));
    std::sort(known.begin(), known.end());
    std::vector<std::uint32_t> cdt_to_previous(cdt.vertices.size(), kNoIndex);
    for (std::uint32_t v = 0; v < vertex_map.size(); ++v)
        if (vertex_map[v] != kNoIndex) cdt_to_previous[vertex_map[v]] = v;
    const std::vector<std::uint32_t> incident = incident_triangle(previous);

    std::vector<Vec2> holes;
    std::vector<std::uint8_t> removed(cdt.triangles.size(), 0);
    std::vector<std::uint32_t> stack;
    for (std::uint32_t t = 0; t < cdt.triangles.size(); ++t) {
        const auto& v = cdt.triangles[t];
        if (removed[t] || std::binary_search(known.begin(), known.end(), sorted_corners(v))) continue;
        const Vec2 centroid = (1.0 / 3.0) * (cdt.vertices[v[0]] + cdt.vertices[v[1]] + cdt.vertices[v[2]]);
        const std::uint32_t from = cdt_to_previous[v[0]];
        std::array<double, 3> w{};
        locate_triangle(previous, centroid, from != kNoIndex && incident[from] != kNoIndex ? incident[from] : 0, w);
        if (*std::min_element(w.begin(), w.end()) >= 0) continue;
        holes.push_back(centroid);  // outside: this point removes its piece; mark the piece
        stack.assign(1, t);
        removed[t] = 1;
        while (!stack.empty()) {
            const std::uint32_t s = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t n = cdt.neighbours[s][k];
                if (n == kNoIndex || cdt.constrained[s][k] || removed[n]) continue;
                removed[n] = 1;
                stack.push_back(n);
            }
        }
    }
    return holes;
}

std::vector<std::uint32_t> containing_triangles(const TriMesh& previous, const TriMesh& mesh) {
    std::vector<std::uint32_t> found(mesh.triangles.size(), kNoIndex), stack;
    const std::vector<std::uint32_t> incident = incident_triangle(previous);
    std::uint32_t hint = 0;
    for (std::uint32_t seed = 0; seed < mesh.triangles.size(); ++seed) {
        if (found[seed] != kNoIndex) continue;
        // Start each connected piece at a triangle of its first input vertex, if it has one.
        for (std::uint32_t v : mesh.triangles[seed]) {
            const std::uint32_t in = v < mesh.input_index.size() ? mesh.input_index[v] : kNoIndex;
            if (in != kNoIndex && in < incident.size() && incident[in] != kNoIndex) hint = incident[in];
        }
        stack.assign(1, seed);
        std::vector<std::uint32_t> hints(1, hint);
        found[seed] = kNoIndex - 1;  // queued
        while (!stack.empty()) {
            const std::uint32_t t = stack.back(), from = hints.back();
            stack.pop_back();
            hints.pop_back();
            const auto& v = mesh.triangles[t];
            const Vec2 centroid = (1.0 / 3.0) * (mesh.vertices[v[0]] + mesh.vertices[v[1]] + mesh.vertices[v[2]]);
            std::array<double, 3> w{};
            found[t] = locate_triangle(previous, centroid, from, w);
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t n = mesh.neighbours[t][k];
                if (n == kNoIndex || found[n] != kNoIndex) continue;
                found[n] = kNoIndex - 1;
                stack.push_back(n);
                hints.push_back(found[t]);
            }
        }
    }
    return found;
}

PreviousAreaBound::PreviousAreaBound(const TriMesh& previous, const std::vector<double>& max_areas)
    : previous_(&previous), max_areas_(&max_areas), seen_in_query_(previous.triangles.size(), 0) {}

double PreviousAreaBound::operator()(Vec2 a, Vec2 b, Vec2 c) {
    if (++query_ == 0) {  // the stamps wrapped: start afresh
        std::fill(seen_in_query_.begin(), seen_in_query_.end(), 0);
        query_ = 1;
    }
    // The previous triangles the query overlaps are connected (it is convex), starting at the one
    // holding its centroid.
    const std::array<Vec2, 3> shape = {a, b, c};
    std::array<double, 3> w{};
    hint_ = locate_triangle(*previous_, (1.0 / 3.0) * (a + b + c), hint_, w);
    double bound = 0;
    stack_.assign(1, hint_);
    seen_in_query_[hint_] = query_;
    while (!stack_.empty()) {
        const std::uint32_t p = stack_.back();
        stack_.pop_back();
        const double own = (*max_areas_)[p];
        if (own > 0) bound = bound > 0 ? std::min(bound, own) : own;
        for (std::uint32_t n : previous_->neighbours[p]) {
            if (n == kNoIndex || seen_in_query_[n] == query_ || !interiors_overlap(shape, corners(*previous_, n))) continue;
            seen_in_query_[n] = query_;
            stack_.push_back(n);
        }
    }
    return bound;
}

}  // namespace ccm::cli
