// voronoi/voronoi_mesh.cpp — voronoi_mesh (ccm/voronoi.hpp): the Voronoi diagram of the centres,
// clipped to the image rectangle, as the dual of their Delaunay triangulation (docs/voronoi.md,
// "The diagram").
//
//   * Four far "ghost" sites make every centre an interior vertex of the triangulation, so every
//     cell is a bounded polygon of circumcentres; the ghosts lie farther from the rectangle than
//     its diagonal, so no point of the rectangle is nearer a ghost than a centre and their cells
//     never reach it (the clipped diagram is exactly that of the centres).
//   * Each Voronoi vertex (circumcentre) is computed once and shared by the cells around it.
//     Circumcentres of adjacent triangles that are exactly cocircular (incircle == 0) or closer
//     than vertex_merge_tolerance_px are one vertex.
//   * Clipping (Sutherland–Hodgman, one side at a time) computes a crossing of a Voronoi edge with
//     a side from that edge's two shared endpoints, in a fixed order, so the two cells on either
//     side of the edge get the same bits; edges running along a side meet the next side at its
//     exact corner. Output vertices are then identified by their coordinates.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/voronoi.hpp"

#include "ccm/predicates.hpp"
#include "ccm/triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace ccm {
namespace {

constexpr std::uint32_t kGhosts = 4;

// What a polygon edge lies on: a Voronoi edge between two (representative) vertices, or a side of
// the rectangle (0: x = 0, 1: x = W, 2: y = 0, 3: y = H).
struct Carrier {
    int side = -1;
    std::uint32_t a = 0, b = 0;
};

// A polygon corner and the carrier of the edge leaving it.
struct Corner {
    Vec2 p;
    Carrier out;
};

struct Rectangle {
    double w = 0, h = 0;
    bool inside(Vec2 p, int side) const {
        switch (side) {
            case 0: return p.x >= 0.0;
            case 1: return p.x <= w;
            case 2: return p.y >= 0.0;
            default: return p.y <= h;
        }
    }
    double side_value(int side) const { return side == 0 || side == 2 ? 0.0 : side == 1 ? w : h; }
};

// Circumcentre of a positively oriented triangle: relative to `a`, with the exact orient2d as the
// denominator (a rounded construction; the predicates decide everything topological).
Vec2 circumcentre(Vec2 a, Vec2 b, Vec2 c) {
    const Vec2 ab = b - a, ac = c - a;
    const double d = 2.0 * orient2d(a, b, c);
    const double ab2 = dot(ab, ab), ac2 = dot(ac, ac);
    return {a.x + (ac.y * ab2 - ab.y * ac2) / d, a.y + (ab.x * ac2 - ac.x * ab2) / d};
}

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t t) {
    while (parent[t] != t) {
        parent[t] = parent[parent[t]];
        t = parent[t];
    }
    return t;
}

// The smaller index becomes the root, so a merged vertex takes the coordinates of its
// lowest-numbered triangle whatever the order of the unions.
void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
    a = find_root(parent, a);
    b = find_root(parent, b);
    if (a < b) parent[b] = a;
    else if (b < a) parent[a] = b;
}

// Voronoi vertices: one per class of merged circumcentres, snapped onto a rectangle side when
// within the tolerance of it (so a vertex that is on the border up to rounding is on it).
void voronoi_vertices(const TriMesh& tri, const Rectangle& rect, double tol,
                      std::vector<std::uint32_t>& root, std::vector<Vec2>& position,
                      std::size_t& merged) {
    const std::size_t nt = tri.triangles.size();
    std::vector<Vec2> cc(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& v = tri.triangles[t];
        cc[t] = circumcentre(tri.vertices[v[0]], tri.vertices[v[1]], tri.vertices[v[2]]);
    }
    root.resize(nt);
    for (std::uint32_t t = 0; t < nt; ++t) root[t] = t;
    for (std::uint32_t t = 0; t < nt; ++t) {
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t u = tri.neighbours[t][i];
            if (u == kNoIndex || u < t) continue;
            int j = 0;
            while (j < 3 && tri.neighbours[u][j] != t) ++j;
            if (j == 3) continue;
            const auto& v = tri.triangles[t];
            const Vec2 opposite = tri.vertices[tri.triangles[u][j]];
            const Vec2 d = cc[t] - cc[u];
            const bool cocircular =
                incircle(tri.vertices[v[0]], tri.vertices[v[1]], tri.vertices[v[2]], opposite) == 0.0;
            if (cocircular || std::sqrt(dot(d, d)) <= tol) unite(root, t, u);
        }
    }
    position.assign(nt, Vec2{});
    merged = 0;
    for (std::uint32_t t = 0; t < nt; ++t) {
        root[t] = find_root(root, t);
        if (root[t] != t) {
            ++merged;
            continue;
        }
        Vec2 p = cc[t];
        if (std::fabs(p.x) <= tol) p.x = 0.0;
        if (std::fabs(p.x - rect.w) <= tol) p.x = rect.w;
        if (std::fabs(p.y) <= tol) p.y = 0.0;
        if (std::fabs(p.y - rect.h) <= tol) p.y = rect.h;
        position[t] = p;
    }
}

// Where the current edge p→q (on carrier c) crosses `side`. An endpoint on the side is returned
// as it is; a Voronoi edge is intersected from its two shared endpoints in index order, so both
// cells along it compute the same point; an edge along another side crosses at the corner.
Vec2 crossing(Vec2 p, Vec2 q, const Carrier& c, int side, const Rectangle& rect,
              const std::vector<Vec2>& position) {
    const bool vertical = side < 2;  // the side is x = const
    const double v = rect.side_value(side);
    if ((vertical ? p.x : p.y) == v) return p;
    if ((vertical ? q.x : q.y) == v) return q;
    if (c.side >= 0) {
        const double other = rect.side_value(c.side);
        return vertical ? Vec2{v, other} : Vec2{other, v};
    }
    const Vec2 a = position[std::min(c.a, c.b)], b = position[std::max(c.a, c.b)];
    if (vertical) {
        const double t = (v - a.x) / (b.x - a.x);
        return {v, a.y + t * (b.y - a.y)};  // y is clipped later, by sides 2 and 3
    }
    // Sides 0 and 1 are clipped already: x within [0, W] up to rounding, which the clamp removes.
    const double t = (v - a.y) / (b.y - a.y);
    return {std::clamp(a.x + t * (b.x - a.x), 0.0, rect.w), v};
}

// One Sutherland–Hodgman step: the part of the convex polygon on the inner side of `side`.
std::vector<Corner> clip_side(const std::vector<Corner>& poly, int side, const Rectangle& rect,
                              const std::vector<Vec2>& position) {
    std::vector<Corner> out;
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n; ++k) {
        const Corner& p = poly[(k + n - 1) % n];
        const Corner& q = poly[k];
        const bool p_in = rect.inside(p.p, side), q_in = rect.inside(q.p, side);
        if (q_in) {
            if (!p_in) out.push_back({crossing(p.p, q.p, p.out, side, rect, position), p.out});
            out.push_back(q);
        } else if (p_in) {
            Carrier along;
            along.side = side;
            out.push_back({crossing(p.p, q.p, p.out, side, rect, position), along});
        }
    }
    return out;
}

// The Voronoi vertices around centre `v` in positive order: the circumcentres of the triangles
// of its fan, walked through the neighbour links. False if the fan does not close (a bug).
bool cell_of(const TriMesh& tri, std::uint32_t v, std::uint32_t t0, const std::vector<std::uint32_t>& root,
             std::vector<std::uint32_t>& cell) {
    cell.clear();
    std::uint32_t t = t0;
    for (std::size_t guard = 0; guard <= tri.triangles.size(); ++guard) {
        int i = 0;
        while (i < 3 && tri.triangles[t][i] != v) ++i;
        if (i == 3) return false;
        if (cell.empty() || cell.back() != root[t]) cell.push_back(root[t]);
        t = tri.neighbours[t][(i + 1) % 3];  // across the edge (v, next-but-one): the next triangle
        if (t == kNoIndex) return false;
        if (t == t0) {
            if (cell.size() > 1 && cell.front() == cell.back()) cell.pop_back();
            return true;
        }
    }
    return false;
}

// Corners of a clipped cell as mesh vertex indices, with coinciding points merged and straight
// corners dropped; false when fewer than three corners remain.
bool to_face(const std::vector<Corner>& poly, std::map<std::pair<double, double>, std::uint32_t>& ids,
             std::vector<Vec2>& vertices, std::vector<std::uint32_t>& face) {
    face.clear();
    for (const Corner& c : poly) {
        const Vec2 p{c.p.x + 0.0, c.p.y + 0.0};  // + 0.0 turns -0 into +0
        auto it = ids.emplace(std::make_pair(p.x, p.y), static_cast<std::uint32_t>(vertices.size()));
        if (it.second) vertices.push_back(p);
        const std::uint32_t id = it.first->second;
        if (face.empty() || face.back() != id) face.push_back(id);
    }
    while (face.size() > 1 && face.front() == face.back()) face.pop_back();
    for (bool changed = true; changed && face.size() >= 3;) {
        changed = false;
        for (std::size_t k = 0; k < face.size() && face.size() >= 3; ++k) {
            const std::size_t n = face.size();
            const Vec2 a = vertices[face[(k + n - 1) % n]], b = vertices[face[k]], c = vertices[face[(k + 1) % n]];
            if (orient2d(a, b, c) == 0.0) {
                face.erase(face.begin() + static_cast<std::ptrdiff_t>(k));
                changed = true;
            }
        }
    }
    return face.size() >= 3;
}

Status check_centres(const std::vector<Vec2>& centres, std::int32_t width, std::int32_t height) {
    if (width < 1 || height < 1)
        return Status::error(StatusCode::invalid_argument,
                             "image is " + std::to_string(width) + "x" + std::to_string(height));
    if (centres.empty()) return Status::error(StatusCode::invalid_argument, "no centre");
    for (std::size_t i = 0; i < centres.size(); ++i) {
        const Vec2 c = centres[i];
        if (!(c.x > 0.0 && c.x < width && c.y > 0.0 && c.y < height))
            return Status::error(StatusCode::invalid_argument,
                                 "centre " + std::to_string(i) + " is not strictly inside the image");
    }
    return Status::success();
}

// The Delaunay triangulation of the centres and four ghosts at 4 (W + H) from the rectangle's
// centre: more than the diagonal plus half of it away from every point of the rectangle, while
// some centre is within the diagonal of it. Vertex kGhosts + k is centre k.
Status delaunay_of_centres(const std::vector<Vec2>& centres, const Rectangle& rect, const VoronoiOptions& options,
                           TriMesh& tri) {
    Pslg sites;
    const Vec2 mid{0.5 * rect.w, 0.5 * rect.h};
    const double far = 4.0 * (rect.w + rect.h);
    sites.vertices = {{mid.x - far, mid.y}, {mid.x + far, mid.y}, {mid.x, mid.y - far}, {mid.x, mid.y + far}};
    sites.vertices.insert(sites.vertices.end(), centres.begin(), centres.end());
    TriangulateOptions topt;
    topt.use_holes = false;
    topt.limits = options.limits;
    TriangulateReport trep;
    const Status st = triangulate(sites, topt, tri, trep);
    if (!st) return Status::error(st.code, "Delaunay triangulation of the centres: " + st.message);
    for (std::uint32_t i = 0; i < sites.vertices.size(); ++i) {
        if (trep.vertex_map[i] != i)
            return Status::error(StatusCode::invalid_argument,
                                 "centre " + std::to_string(i - kGhosts) + " equals an earlier centre");
    }
    return Status::success();
}

// Each centre's cell: the Voronoi vertices around it (from the Delaunay fan of the first
// triangle holding it), clipped to the rectangle, as a face of `mesh`.
Status clip_cells(std::size_t centre_count, const TriMesh& tri, const Rectangle& rect,
                  const std::vector<std::uint32_t>& root, const std::vector<Vec2>& position, PolygonMesh& mesh) {
    std::vector<std::uint32_t> first_triangle(tri.vertices.size(), kNoIndex);
    for (std::uint32_t t = 0; t < tri.triangles.size(); ++t) {
        for (std::uint32_t v : tri.triangles[t]) {
            if (first_triangle[v] == kNoIndex) first_triangle[v] = t;
        }
    }
    std::map<std::pair<double, double>, std::uint32_t> ids;
    std::vector<std::uint32_t> cell, face;
    mesh.faces.reserve(centre_count);
    for (std::uint32_t k = 0; k < centre_count; ++k) {
        const std::uint32_t v = k + kGhosts;
        if (first_triangle[v] == kNoIndex || !cell_of(tri, v, first_triangle[v], root, cell) || cell.size() < 3)
            return Status::error(StatusCode::internal_error,
                                 "the Delaunay fan of centre " + std::to_string(k) + " is broken");
        std::vector<Corner> poly(cell.size());
        for (std::size_t i = 0; i < cell.size(); ++i) {
            poly[i].p = position[cell[i]];
            poly[i].out = Carrier{-1, cell[i], cell[(i + 1) % cell.size()]};
        }
        for (int side = 0; side < 4 && !poly.empty(); ++side) poly = clip_side(poly, side, rect, position);
        if (!to_face(poly, ids, mesh.vertices, face))
            return Status::error(StatusCode::internal_error,
                                 "the cell of centre " + std::to_string(k) + " is degenerate");
        mesh.faces.push_back(face);
    }
    return Status::success();
}

}  // namespace

Status voronoi_mesh(const std::vector<Vec2>& centres, std::int32_t width, std::int32_t height,
                    const VoronoiOptions& options, PolygonMesh& mesh, std::size_t& merged_vertices) {
    mesh = PolygonMesh{};
    merged_vertices = 0;
    Status st = check_centres(centres, width, height);
    if (!st) return st;
    if (!(options.vertex_merge_tolerance_px >= 0.0))
        return Status::error(StatusCode::invalid_argument, "vertex_merge_tolerance_px must be >= 0");
    const Rectangle rect{static_cast<double>(width), static_cast<double>(height)};
    TriMesh tri;
    st = delaunay_of_centres(centres, rect, options, tri);
    if (!st) return st;
    std::vector<std::uint32_t> root;
    std::vector<Vec2> position;
    std::size_t merged = 0;
    voronoi_vertices(tri, rect, options.vertex_merge_tolerance_px, root, position, merged);
    // Built in a local and moved out only on success: on error `mesh` stays empty.
    PolygonMesh cells;
    st = clip_cells(centres.size(), tri, rect, root, position, cells);
    if (!st) return st;
    mesh = std::move(cells);
    merged_vertices = merged;
    return Status::success();
}

}  // namespace ccm
