// merge/merge_validate.cpp — validate_convex_mesh (ccm/merge.hpp): the guarantees of the convex
// constrained mesh (paper Theorem 5; docs/merge.md#guarantee-and-proof) checked as data:
// simple strictly convex faces (exact orient2d), angles, a tiling of the rectangle, the graph's
// edges covered by mesh edges.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/merge.hpp"

#include "ccm/predicates.hpp"
#include "merge/merge_internal.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace ccm {
namespace {

// Angles are computed in doubles: an angle exactly at the bound may read a few ulps below.
constexpr double kAngleAllowanceDeg = 1e-9;
// The shoelace sum of a tiling equals W·H up to rounding, relative to W·H.
constexpr double kRelativeAreaTolerance = 1e-9;
// A graph edge is covered when a chain of mesh edges runs along it within this distance (pixels):
// Steiner points the refinement put on a segment are rounded constructions, off by a few ulps.
constexpr double kCoverageTolerancePx = 1e-6;

struct Problem {
    ConvexMeshReport& r;
    void note(std::string m, std::size_t face = static_cast<std::size_t>(-1)) {
        r.add_problem(std::move(m));
        if (face != static_cast<std::size_t>(-1) && r.first_bad_face == static_cast<std::size_t>(-1))
            r.first_bad_face = face;
    }
};

bool on_border_side(Vec2 a, Vec2 b, double w, double h) {
    return (a.x == 0 && b.x == 0) || (a.x == w && b.x == w) || (a.y == 0 && b.y == 0) ||
           (a.y == h && b.y == h);
}

// A uniform grid of mesh edges for the coverage test: each edge is sampled every half cell and
// listed in the cells of its samples, so any point of an edge is within a quarter cell of a
// listed sample, and a query point within kCoverageTolerancePx of an edge finds it among the
// 3 x 3 cells around it.
struct EdgeGrid {
    double cell = 1.0;
    std::int64_t nx = 1, ny = 1;
    std::vector<std::uint32_t> start;  // CSR over cells
    std::vector<std::uint32_t> items;  // edge indices

    std::int64_t cell_of(double v, std::int64_t n) const {
        const double c = std::floor(v / cell);
        return c < 0 ? 0 : (c >= static_cast<double>(n) ? n - 1 : static_cast<std::int64_t>(c));
    }
    template <class F>
    void samples(Vec2 a, Vec2 b, F&& f) const {
        const Vec2 d = b - a;
        const double len = std::sqrt(dot(d, d));
        const std::int64_t k = static_cast<std::int64_t>(std::ceil(len / (0.5 * cell))) + 1;
        for (std::int64_t i = 0; i <= k; ++i) {
            const Vec2 p = a + (static_cast<double>(i) / static_cast<double>(k)) * d;
            f(cell_of(p.y, ny) * nx + cell_of(p.x, nx));
        }
    }
};

void build_grid(const PolygonMesh& m, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges,
                double width, double height, EdgeGrid& g) {
    double total = 0.0;
    for (const auto& e : edges) {
        const Vec2 d = m.vertices[e.second] - m.vertices[e.first];
        total += std::sqrt(dot(d, d));
    }
    // About two cells per edge length on average, and never more cells than 4 per edge.
    const double mean = edges.empty() ? 1.0 : total / static_cast<double>(edges.size());
    g.cell = std::max({mean, std::sqrt(width * height / (4.0 * static_cast<double>(edges.size()) + 1.0)), 1e-3});
    g.nx = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(width / g.cell)));
    g.ny = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(height / g.cell)));
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (cell, edge)
    for (std::uint32_t i = 0; i < edges.size(); ++i) {
        g.samples(m.vertices[edges[i].first], m.vertices[edges[i].second], [&](std::int64_t c) {
            if (pairs.empty() || pairs.back() != std::make_pair(static_cast<std::uint32_t>(c), i))
                pairs.emplace_back(static_cast<std::uint32_t>(c), i);
        });
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    g.start.assign(static_cast<std::size_t>(g.nx * g.ny) + 1, 0);
    for (const auto& p : pairs) ++g.start[p.first + 1];
    for (std::size_t c = 1; c < g.start.size(); ++c) g.start[c] += g.start[c - 1];
    g.items.resize(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) g.items[i] = pairs[i].second;
}

// True when mesh edges lying along p-q (both ends within kCoverageTolerancePx of its line) cover
// all of it.
bool covered(const PolygonMesh& m, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges,
             const EdgeGrid& g, Vec2 p, Vec2 q, std::vector<std::uint32_t>& cand,
             std::vector<std::pair<double, double>>& iv) {
    const Vec2 d = q - p;
    const double len2 = dot(d, d);
    if (!(len2 > 0)) return true;  // a zero-length graph edge covers nothing
    const double len = std::sqrt(len2);
    const double tol_t = kCoverageTolerancePx / len;
    cand.clear();
    g.samples(p, q, [&](std::int64_t c) {
        const std::int64_t cx = c % g.nx, cy = c / g.nx;
        for (std::int64_t y = std::max<std::int64_t>(0, cy - 1); y <= std::min(g.ny - 1, cy + 1); ++y) {
            for (std::int64_t x = std::max<std::int64_t>(0, cx - 1); x <= std::min(g.nx - 1, cx + 1); ++x) {
                const std::size_t cc = static_cast<std::size_t>(y * g.nx + x);
                cand.insert(cand.end(), g.items.begin() + g.start[cc], g.items.begin() + g.start[cc + 1]);
            }
        }
    });
    std::sort(cand.begin(), cand.end());
    cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
    iv.clear();
    for (std::uint32_t e : cand) {
        const Vec2 x = m.vertices[edges[e].first], y = m.vertices[edges[e].second];
        if (std::fabs(cross(d, x - p)) / len > kCoverageTolerancePx ||
            std::fabs(cross(d, y - p)) / len > kCoverageTolerancePx)
            continue;
        double t0 = dot(x - p, d) / len2, t1 = dot(y - p, d) / len2;
        if (t0 > t1) std::swap(t0, t1);
        if (t1 < 0 || t0 > 1) continue;
        iv.emplace_back(t0, t1);
    }
    std::sort(iv.begin(), iv.end());
    double reach = 0.0;
    for (const auto& x : iv) {
        if (x.first > reach + tol_t) return false;
        reach = std::max(reach, x.second);
    }
    return reach >= 1.0 - tol_t;
}

using DirectedEdges = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// Every vertex finite and inside the image rectangle.
void check_convex_mesh_vertices(const PolygonMesh& mesh, double width, double height, Problem& pr) {
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vec2 v = mesh.vertices[i];
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || v.x < 0 || v.y < 0 || v.x > width || v.y > height) {
            ++pr.r.outside_vertices;
            pr.note("vertex " + std::to_string(i) + " is outside the image or not finite");
        }
    }
}

// At least 3 vertex indices, in range and pairwise distinct (`sorted` is scratch).
bool convex_face_indices_ok(const std::vector<std::uint32_t>& face, std::size_t nv, std::vector<std::uint32_t>& sorted) {
    bool ok = face.size() >= 3;
    for (std::uint32_t v : face) ok = ok && v < nv;
    if (!ok) return false;
    sorted = face;
    std::sort(sorted.begin(), sorted.end());
    return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

// Face f (its points `pts`): every corner a strict left turn with its angle at least the bound,
// and the face winding once. Lowers `min_angle` to the face's smallest angle.
void check_convex_face(const std::vector<Vec2>& pts, std::size_t f, double min_angle_deg, double& min_angle,
                       Problem& pr) {
    const std::size_t n = pts.size();
    bool convex = true;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 p = pts[(i + n - 1) % n], q = pts[i], s = pts[(i + 1) % n];
        if (!(orient2d(p, q, s) > 0)) convex = false;
        const double ang = corner_angle(p, q, s) * (180.0 / kPi);
        min_angle = std::min(min_angle, ang);
        if (ang < min_angle_deg - kAngleAllowanceDeg) {
            ++pr.r.small_angles;
            pr.note("face " + std::to_string(f) + " has an angle of " + std::to_string(ang) + " deg, below " +
                        std::to_string(min_angle_deg),
                    f);
        }
    }
    if (!convex || !merge_detail::winds_once(pts)) {
        ++pr.r.non_convex_faces;
        pr.note("face " + std::to_string(f) + " is not simple and strictly convex", f);
    }
}

// The faces one by one (indices, convexity, angles); returns their directed edges, sorted, and
// sets the report's smallest angle and `area` (the sum of the faces' signed areas).
DirectedEdges check_convex_faces(const PolygonMesh& mesh, double min_angle_deg, double& area, Problem& pr) {
    double min_angle = 180.0;
    DirectedEdges directed;
    std::vector<Vec2> pts;
    std::vector<std::uint32_t> sorted;
    area = 0.0;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const auto& face = mesh.faces[f];
        if (!convex_face_indices_ok(face, mesh.vertices.size(), sorted)) {
            ++pr.r.bad_indices;
            pr.note("face " + std::to_string(f) + " has bad or repeated vertex indices", f);
            continue;
        }
        pts.clear();
        for (std::uint32_t v : face) pts.push_back(mesh.vertices[v]);
        check_convex_face(pts, f, min_angle_deg, min_angle, pr);
        area += 0.5 * twice_signed_area(pts);
        for (std::size_t i = 0; i < face.size(); ++i) directed.emplace_back(face[i], face[(i + 1) % face.size()]);
    }
    pr.r.min_angle_deg = mesh.faces.empty() ? 0.0 : min_angle;
    if (mesh.faces.empty()) pr.note("the mesh has no faces");
    std::sort(directed.begin(), directed.end());
    return directed;
}

// A tiling: every directed edge once, with a twin exactly when it is not on the border.
void check_convex_edge_pairing(const PolygonMesh& mesh, const DirectedEdges& directed, double width, double height,
                               Problem& pr) {
    for (std::size_t i = 0; i < directed.size(); ++i) {
        const auto e = directed[i];
        if (i > 0 && directed[i - 1] == e) {
            ++pr.r.unmatched_edges;
            pr.note("edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
                    " is used twice in the same direction");
            continue;
        }
        const bool has_twin = std::binary_search(directed.begin(), directed.end(), std::make_pair(e.second, e.first));
        const bool border = on_border_side(mesh.vertices[e.first], mesh.vertices[e.second], width, height);
        if (has_twin == border) {
            ++pr.r.unmatched_edges;
            pr.note("edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
                    (border ? " on the border has a second face" : " has no face on its other side"));
        }
    }
}

// Every graph segment covered by a chain of mesh edges.
void check_graph_covered(const PolygonMesh& mesh, const DirectedEdges& directed, const Pslg& graph, double width,
                         double height, Problem& pr) {
    // Undirected edges, each once.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const auto& e : directed) {
        if (e.first < e.second || !std::binary_search(directed.begin(), directed.end(), std::make_pair(e.second, e.first)))
            edges.emplace_back(std::min(e.first, e.second), std::max(e.first, e.second));
    }
    EdgeGrid grid;
    build_grid(mesh, edges, width, height, grid);
    std::vector<std::uint32_t> cand;
    std::vector<std::pair<double, double>> iv;
    for (std::size_t s = 0; s < graph.segments.size(); ++s) {
        const auto seg = graph.segments[s];
        if (seg[0] >= graph.vertices.size() || seg[1] >= graph.vertices.size()) {
            ++pr.r.uncovered_graph_edges;
            pr.note("graph segment " + std::to_string(s) + " has a bad vertex index");
            continue;
        }
        if (!covered(mesh, edges, grid, graph.vertices[seg[0]], graph.vertices[seg[1]], cand, iv)) {
            ++pr.r.uncovered_graph_edges;
            pr.note("graph segment " + std::to_string(s) + " is not covered by mesh edges");
        }
    }
}

}  // namespace

double min_face_angle_deg(const PolygonMesh& mesh) {
    double best = 180.0;
    for (const auto& f : mesh.faces) {
        const std::size_t n = f.size();
        for (std::size_t i = 0; i < n; ++i) {
            best = std::min(best, corner_angle(mesh.vertices[f[(i + n - 1) % n]],
                                                             mesh.vertices[f[i]],
                                                             mesh.vertices[f[(i + 1) % n]]));
        }
    }
    return mesh.faces.empty() ? 0.0 : best * (180.0 / kPi);
}

// The checks of the file header, in its order.
ConvexMeshReport validate_convex_mesh(const PolygonMesh& mesh, double width, double height,
                                      const Pslg* graph, double min_angle_deg) {
    ConvexMeshReport r;
    Problem pr{r};
    check_convex_mesh_vertices(mesh, width, height, pr);
    double area = 0.0;
    const DirectedEdges directed = check_convex_faces(mesh, min_angle_deg, area, pr);
    check_convex_edge_pairing(mesh, directed, width, height, pr);
    r.area_sum = area;
    r.area_error = std::fabs(area - width * height);
    r.area_mismatch = !(r.area_error <= kRelativeAreaTolerance * width * height);
    if (r.area_mismatch) pr.note("face areas sum to " + std::to_string(area) + ", not W*H");
    if (graph != nullptr && r.bad_indices == 0) check_graph_covered(mesh, directed, *graph, width, height, pr);
    return r;
}

}  // namespace ccm
