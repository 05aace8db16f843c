// cli/tri_carry.cpp — markers, attributes and regions from `ccm tri`'s input to its output
// (tri_carry.hpp). Conventions, as Triangle documents them for its output files:
// * an output edge on an input segment has that segment's marker; a vertex whose input marker
//   is 0 takes the marker of a segment it lies on, else 1 on the mesh boundary, else 0;
// * a new vertex's attributes are interpolated linearly: along the segment for a vertex on one,
//   and inside the triangle of the triangulation before refinement that contains it otherwise;
// * -A: each region's attribute goes to every triangle reachable from its point without
//   crossing a segment (later regions in the file win); triangles of no region get 0.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/tri_carry.hpp"

#include <algorithm>
#include <cmath>

namespace ccm::cli {
namespace {

double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

// The constrained edges around every vertex (CSR), each vertex's neighbours in increasing order
// (segment_chain breaks ties by that order). Counting sort: every edge is taken once, from the
// triangle on its boundary side or the lower-numbered of its two triangles.
struct ConstrainedAdjacency {
    std::vector<std::uint32_t> offsets, targets;
    explicit ConstrainedAdjacency(const TriMesh& m) {
        offsets.assign(m.vertices.size() + 1, 0);
        const auto for_each_edge = [&m](auto&& visit) {
            for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
                for (int k = 0; k < 3; ++k)
                    if (m.constrained[t][k] && (m.neighbours[t][k] == kNoIndex || m.neighbours[t][k] > t))
                        visit(m.triangles[t][(k + 1) % 3], m.triangles[t][(k + 2) % 3]);
        };
        for_each_edge([&](std::uint32_t a, std::uint32_t b) {
            ++offsets[a + 1];
            ++offsets[b + 1];
        });
        for (std::size_t v = 0; v < m.vertices.size(); ++v) offsets[v + 1] += offsets[v];
        targets.resize(offsets.back());
        std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
        for_each_edge([&](std::uint32_t a, std::uint32_t b) {
            targets[fill[a]++] = b;
            targets[fill[b]++] = a;
        });
        for (std::size_t v = 0; v < m.vertices.size(); ++v)
            std::sort(targets.begin() + offsets[v], targets.begin() + offsets[v + 1]);
    }
};

// The mesh vertices along input segment a-b, from a to b, following constrained edges that make
// progress towards b and stay closest to the line (refinement splits segments at rounded
// points, so "on the segment" is the closest, not the exactly collinear, neighbour). Empty when
// no such path exists (e.g. the segment lies in a removed hole).
std::vector<std::uint32_t> segment_chain(const TriMesh& m, const ConstrainedAdjacency& adj, std::uint32_t a,
                                         std::uint32_t b) {
    std::vector<std::uint32_t> chain{a};
    const Vec2 pa = m.vertices[a], pb = m.vertices[b];
    const Vec2 dir = pb - pa;
    const double len2 = dot(dir, dir);
    if (!(len2 > 0)) return {};
    std::uint32_t cur = a;
    while (cur != b && chain.size() <= m.vertices.size()) {
        const double t_cur = dot(m.vertices[cur] - pa, dir) / len2;
        std::uint32_t best = kNoIndex;
        double best_off = HUGE_VAL;
        for (std::uint32_t i = adj.offsets[cur]; i < adj.offsets[cur + 1]; ++i) {
            const std::uint32_t w = adj.targets[i];
            const double t = dot(m.vertices[w] - pa, dir) / len2;
            if (!(t > t_cur) || t > 1.0 + 1e-9) continue;
            const double off = std::fabs(cross(m.vertices[w] - pa, dir)) / std::sqrt(len2);
            const double step = std::sqrt(dot(m.vertices[w] - m.vertices[cur], m.vertices[w] - m.vertices[cur]));
            if (off > 1e-6 * std::sqrt(len2) + 1e-9 * step) continue;  // not on this segment
            if (off < best_off) {
                best_off = off;
                best = w;
            }
        }
        if (best == kNoIndex) return {};
        chain.push_back(best);
        cur = best;
    }
    return cur == b ? chain : std::vector<std::uint32_t>{};
}

}  // namespace

std::uint32_t locate_triangle(const TriMesh& m, Vec2 p, std::uint32_t hint, std::array<double, 3>& w) {
    const auto weights = [&](std::uint32_t t, std::array<double, 3>& out) {
        const auto& v = m.triangles[t];
        const double area = orient(m.vertices[v[0]], m.vertices[v[1]], m.vertices[v[2]]);
        double least = HUGE_VAL;
        for (int k = 0; k < 3; ++k) {
            out[k] = orient(p, m.vertices[v[(k + 1) % 3]], m.vertices[v[(k + 2) % 3]]) / area;
            least = std::min(least, out[k]);
        }
        return least;
    };
    std::uint32_t t = hint < m.triangles.size() ? hint : 0;
    for (std::size_t step = 0; step < 4 * m.triangles.size() + 8; ++step) {
        if (weights(t, w) >= 0) return t;
        int exit = 0;  // leave across the edge whose weight is most negative
        for (int k = 1; k < 3; ++k)
            if (w[k] < w[exit]) exit = k;
        if (m.neighbours[t][exit] == kNoIndex) break;
        t = m.neighbours[t][exit];
    }
    std::uint32_t best = 0;
    double best_least = -HUGE_VAL;
    std::array<double, 3> tmp;
    for (std::uint32_t s = 0; s < m.triangles.size(); ++s) {
        const double least = weights(s, tmp);
        if (least > best_least) {
            best_least = least;
            best = s;
            w = tmp;
        }
    }
    return best;
}

namespace {

// Attributes of the initial triangulation's vertices: the input's, and for crossing vertices the
// linear interpolation along an input segment through them.
std::vector<std::vector<double>> initial_attributes(const TriMesh& initial, const TriangleInput& input,
                                                    const std::vector<std::uint32_t>& vertex_map) {
    const std::size_t na = input.attribute_count;
    std::vector<std::vector<double>> attr(initial.vertices.size(), std::vector<double>(na, 0.0));
    for (std::size_t v = 0; v < initial.vertices.size(); ++v) {
        const std::uint32_t in = v < initial.input_index.size() ? initial.input_index[v] : kNoIndex;
        if (in != kNoIndex && in < input.attributes.size()) attr[v] = input.attributes[in];
    }
    const ConstrainedAdjacency adj(initial);
    for (const auto& s : input.pslg.segments) {
        const std::uint32_t a = vertex_map[s[0]], b = vertex_map[s[1]];
        if (a == kNoIndex || b == kNoIndex || a == b) continue;
        const std::vector<std::uint32_t> chain = segment_chain(initial, adj, a, b);
        const Vec2 pa = initial.vertices[a], d = initial.vertices[b] - pa;
        for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
            const std::uint32_t v = chain[i];
            if (initial.input_index[v] != kNoIndex) continue;
            const double t = std::clamp(dot(initial.vertices[v] - pa, d) / dot(d, d), 0.0, 1.0);
            for (std::size_t k = 0; k < na; ++k) attr[v][k] = (1 - t) * attr[a][k] + t * attr[b][k];
        }
    }
    return attr;
}

void interpolate_attributes(const TriMesh& initial, const TriMesh& mesh, const TriangleInput& input,
                            const std::vector<std::uint32_t>& vertex_map, TriangleCarry& out) {
    const std::size_t na = input.attribute_count;
    const std::vector<std::vector<double>> base = initial_attributes(initial, input, vertex_map);
    out.vertex_attributes.assign(mesh.vertices.size(), std::vector<double>(na, 0.0));
    std::uint32_t hint = 0;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        const std::uint32_t in = v < mesh.input_index.size() ? mesh.input_index[v] : kNoIndex;
        if (in != kNoIndex && in < input.attributes.size()) {  // an input vertex keeps its own
            out.vertex_attributes[v] = input.attributes[in];
            continue;
        }
        std::array<double, 3> w{};
        hint = locate_triangle(initial, mesh.vertices[v], hint, w);
        double sum = 0;
        for (double& x : w) sum += (x = std::max(0.0, x));
        const auto& tri = initial.triangles[hint];
        for (std::size_t k = 0; k < na; ++k) {
            double value = 0;
            for (int c = 0; c < 3; ++c) value += w[c] / sum * base[tri[c]][k];
            out.vertex_attributes[v][k] = value;
        }
    }
}

}  // namespace

void regional_values(const TriMesh& mesh, const std::vector<TriangleRegion>& regions, bool areas,
                     std::vector<double>& out) {
    out.assign(mesh.triangles.size(), 0.0);
    if (mesh.triangles.empty()) return;
    std::vector<std::uint32_t> stack, seen_by(mesh.triangles.size(), kNoIndex);
    for (std::uint32_t r = 0; r < regions.size(); ++r) {
        const double value = areas ? std::max(0.0, regions[r].max_area) : regions[r].attribute;
        std::array<double, 3> w{};
        const std::uint32_t start = locate_triangle(mesh, regions[r].point, 0, w);
        if (*std::min_element(w.begin(), w.end()) < -1e-9) continue;  // in a hole or outside
        stack.assign(1, start);
        seen_by[start] = r;
        while (!stack.empty()) {
            const std::uint32_t t = stack.back();
            stack.pop_back();
            out[t] = value;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t n = mesh.neighbours[t][k];
                if (n == kNoIndex || mesh.constrained[t][k] || seen_by[n] == r) continue;
                seen_by[n] = r;
                stack.push_back(n);
            }
        }
    }
}

std::function<double(Vec2, Vec2, Vec2)> regional_area_bound(const TriMesh& cdt, const std::vector<TriangleRegion>& regions) {
    std::vector<double> bound;
    regional_values(cdt, regions, true, bound);
    std::uint32_t hint = 0;
    return [cdt, bound, hint](Vec2 a, Vec2 b, Vec2 c) mutable {
        std::array<double, 3> w{};
        hint = locate_triangle(cdt, (1.0 / 3.0) * (a + b + c), hint, w);
        return bound[hint];
    };
}

void carry_over(const TriMesh& initial, const TriMesh& mesh, const TriangleInput& input,
                const std::vector<std::uint32_t>& vertex_map, bool regional, TriangleCarry& out) {
    out = TriangleCarry{};
    const std::size_t nv = mesh.vertices.size();
    out.vertex_markers.assign(nv, 0);
    std::vector<std::uint8_t> on_boundary(nv, 0);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            if (mesh.neighbours[t][k] == kNoIndex) {
                on_boundary[mesh.triangles[t][(k + 1) % 3]] = 1;
                on_boundary[mesh.triangles[t][(k + 2) % 3]] = 1;
            }
    // Segment markers along each input segment's chain of output edges (later segments win where
    // merged overlaps share edges); vertices on a marked segment inherit its marker.
    std::vector<std::int64_t> from_segment(nv, 0);
    const ConstrainedAdjacency adj(mesh);
    for (std::size_t s = 0; s < input.pslg.segments.size(); ++s) {
        const std::int64_t marker = s < input.segment_markers.size() ? input.segment_markers[s] : 0;
        const std::uint32_t a = vertex_map[input.pslg.segments[s][0]], b = vertex_map[input.pslg.segments[s][1]];
        if (a == kNoIndex || b == kNoIndex || a == b) continue;
        const std::vector<std::uint32_t> chain = segment_chain(mesh, adj, a, b);
        for (std::size_t i = 0; i + 1 < chain.size(); ++i) out.segment_markers[edge_key(chain[i], chain[i + 1])] = marker;
        if (marker != 0)
            for (std::uint32_t v : chain) from_segment[v] = marker;
    }
    for (std::size_t v = 0; v < nv; ++v) {
        const std::uint32_t in = v < mesh.input_index.size() ? mesh.input_index[v] : kNoIndex;
        const std::int64_t own = in != kNoIndex && in < input.vertex_markers.size() ? input.vertex_markers[in] : 0;
        out.vertex_markers[v] = own != 0 ? own : from_segment[v] != 0 ? from_segment[v] : on_boundary[v] ? 1 : 0;
    }
    if (input.attribute_count > 0) interpolate_attributes(initial, mesh, input, vertex_map, out);
    if (regional) {
        regional_values(mesh, input.regions, false, out.triangle_attributes);
        out.triangle_attribute_count = 1;
    }
}

}  // namespace ccm::cli
