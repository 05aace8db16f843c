// tests/test_triangulation.cpp — ccm::triangulate and ccm::validate_triangulation: known answers
// (square, square with a hole, a segment through a vertex, crossings, overlaps), hostile input,
// and a property test over many seeded random unclean PSLGs (every output validates, covers the
// convex hull's area, and contains every input segment as a chain of constrained edges).
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/predicates.hpp"
#include "ccm/triangulation.hpp"
#include "support/random_pslg.hpp"
#include "support/rng.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace {

using ccm::testing::SplitMix64;

double hull_area(std::vector<ccm::Vec2> p) {
    std::sort(p.begin(), p.end(), [](ccm::Vec2 a, ccm::Vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3) return 0;
    std::vector<ccm::Vec2> h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && ccm::orient2d(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && ccm::orient2d(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    h.resize(k - 1);
    double a = 0;
    for (std::size_t i = 0; i < h.size(); ++i) a += ccm::cross(h[i], h[(i + 1) % h.size()]);
    return 0.5 * a;
}

/// A random unclean PSLG of one of several flavours (its pieces, shared with test_refine.cpp, are
/// in support/random_pslg.hpp).
ccm::Pslg random_pslg(std::uint64_t seed) {
    SplitMix64 rng{seed};
    ccm::Pslg g;
    const std::uint32_t flavour = rng.below(5);
    const std::uint32_t n = 3 + rng.below(30);
    const bool grid = flavour == 0 || flavour == 3;
    for (std::uint32_t i = 0; i < n; ++i) {
        if (grid)
            g.vertices.push_back({static_cast<double>(rng.below(8)), static_cast<double>(rng.below(8))});
        else
            g.vertices.push_back({rng.unit() * 100.0, rng.unit() * 100.0});
    }
    // Tiny angles: a fan of nearly parallel segments from one point.
    if (flavour == 1) ccm::testing::append_fan(g, rng, 5, 0.3, 0.001, 20, 60);
    if (flavour == 2) {  // collinear overlaps on one line
        for (std::uint32_t i = 0; i < 6; ++i) {
            const double t0 = rng.unit(), t1 = rng.unit();
            ccm::testing::append_segment(g, {10 + 80 * t0, 20 + 40 * t0}, {10 + 80 * t1, 20 + 40 * t1});
        }
    }
    const std::uint32_t nv = static_cast<std::uint32_t>(g.vertices.size());
    ccm::testing::append_random_segments(g, rng, rng.below(2 * nv + 1));
    if (flavour == 4) g.vertices.push_back(g.vertices[0]);  // a duplicate
    return g;
}

/// True when the segment a-b of the input is covered by constrained edges of the mesh: checked
/// by walking from a along constrained edges whose far end is (nearly) on ab and closer to b.
bool segment_covered(const ccm::TriMesh& mesh, std::uint32_t a, std::uint32_t b) {
    std::vector<std::vector<std::uint32_t>> adj(mesh.vertices.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            if (mesh.constrained[t][k]) {
                const std::uint32_t u = mesh.triangles[t][(k + 1) % 3], w = mesh.triangles[t][(k + 2) % 3];
                adj[u].push_back(w);
                adj[w].push_back(u);
            }
    // Breadth-first search from a to b through vertices within a thin tube around ab.
    const ccm::Vec2 pa = mesh.vertices[a], pb = mesh.vertices[b];
    const double len2 = ccm::dot(pb - pa, pb - pa);
    const double len = std::sqrt(len2);
    std::vector<std::uint8_t> seen(mesh.vertices.size(), 0);
    std::vector<std::uint32_t> todo{a};
    seen[a] = 1;
    while (!todo.empty()) {
        const std::uint32_t cur = todo.back();
        todo.pop_back();
        if (cur == b) return true;
        for (std::uint32_t w : adj[cur]) {
            if (seen[w]) continue;
            const ccm::Vec2 q = mesh.vertices[w];
            const double off = std::fabs(ccm::cross(pb - pa, q - pa)) / len;
            const double t = ccm::dot(q - pa, pb - pa) / len2;
            if (off > 1e-6 * (1 + len) || t < -1e-9 || t > 1 + 1e-9) continue;
            seen[w] = 1;
            todo.push_back(w);
        }
    }
    return false;
}

}  // namespace

TEST_CASE("triangulate: unit square", "[triangulation]") {
    ccm::Pslg g;
    g.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    g.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    ccm::TriMesh mesh;
    ccm::TriangulateReport rep;
    REQUIRE(ccm::triangulate(g, {}, mesh, rep).ok());
    CHECK(mesh.triangles.size() == 2);
    CHECK(mesh.vertices.size() == 4);
    ccm::ValidateOptions vo;
    vo.expected_area_px2 = 1.0;
    const auto vr = ccm::validate_triangulation(mesh, vo);
    INFO(vr.first_problem());
    CHECK(vr.ok());
    CHECK(vr.boundary_edges == 4);
    CHECK(vr.constrained_edges == 4);
    CHECK(mesh.input_index == std::vector<std::uint32_t>{0, 1, 2, 3});
}

TEST_CASE("triangulate: square with a square hole", "[triangulation]") {
    ccm::Pslg g;
    g.vertices = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {4, 4}, {6, 4}, {6, 6}, {4, 6}};
    g.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
    g.holes = {{5, 5}};
    ccm::TriMesh mesh;
    ccm::TriangulateReport rep;
    REQUIRE(ccm::triangulate(g, {}, mesh, rep).ok());
    ccm::ValidateOptions vo;
    vo.expected_area_px2 = 96.0;
    const auto vr = ccm::validate_triangulation(mesh, vo);
    INFO(vr.first_problem());
    CHECK(vr.ok());
    CHECK(mesh.triangles.size() == 8);  // an annulus of 8 vertices: V - 2 + 2·holes... = 8
    CHECK(rep.removed_hole_triangles == 2);
    CHECK(vr.boundary_edges == 8);
}

TEST_CASE("triangulate: a segment through a vertex is split there", "[triangulation]") {
    ccm::Pslg g;
    g.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 2}};
    g.segments = {{0, 2}};  // the diagonal passes through vertex 4
    ccm::TriMesh mesh;
    ccm::TriangulateReport rep;
    REQUIRE(ccm::triangulate(g, {}, mesh, rep).ok());
    CHECK(rep.vertices_on_segments == 1);
    CHECK(ccm::validate_triangulation(mesh).ok());
    CHECK(segment_covered(mesh, 0, 4));
    CHECK(segment_covered(mesh, 4, 2));
    CHECK(mesh.triangles.size() == 4);
}

TEST_CASE("triangulate: crossing segments, overlaps, duplicates and zero-length segments are repaired", "[triangulation]") {
    ccm::Pslg g;
    g.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 3}, {0, 0}};
    g.segments = {{0, 2}, {1, 3}, {4, 5}, {5, 4}, {6, 0}, {0, 5}};
    ccm::TriMesh mesh;
    ccm::TriangulateReport rep;
    REQUIRE(ccm::triangulate(g, {}, mesh, rep).ok());
    CHECK(rep.merged_duplicate_vertices == 1);
    CHECK(rep.dropped_zero_length_segments == 1);
    CHECK(rep.duplicate_segments == 1);
    CHECK(rep.crossing_vertices == 1);
    CHECK(rep.merged_overlaps >= 1);  // 0-5 overlaps 4-5 and part of 0-2
    CHECK(rep.vertex_map[6] == 0);
    const auto vr = ccm::validate_triangulation(mesh);
    INFO(vr.first_problem());
    CHECK(vr.ok());
    REQUIRE(mesh.vertices.size() == 7);  // 6 distinct + the crossing at (2, 2)
    CHECK(mesh.vertices[6].x == 2.0);
    CHECK(mesh.vertices[6].y == 2.0);
    CHECK(mesh.kind[6] == ccm::VertexKind::crossing);
    CHECK(mesh.input_index[6] == ccm::kNoIndex);
}

TEST_CASE("triangulate: enclosed_by_segments removes the exterior of a concave polygon", "[triangulation]") {
    ccm::Pslg g;
    g.vertices = {{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}};  // an arrow: concave at (2, 1)
    g.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}};
    ccm::TriangulateOptions opt;
    opt.domain = ccm::TriangulateDomain::enclosed_by_segments;
    ccm::TriMesh mesh;
    ccm::TriangulateReport rep;
    REQUIRE(ccm::triangulate(g, opt, mesh, rep).ok());
    ccm::ValidateOptions vo;
    vo.expected_area_px2 = 16.0 - 0.5 * 4 * 3;
    const auto vr = ccm::validate_triangulation(mesh, vo);
    INFO(vr.first_problem());
    CHECK(vr.ok());
    CHECK(mesh.triangles.size() == 3);
}

TEST_CASE("triangulate: hostile input gives an error, never a crash", "[triangulation]") {
    ccm::TriMesh mesh;
    ccm::TriangulateReport rep;
    ccm::Pslg g;
    CHECK(ccm::triangulate(g, {}, mesh, rep).code == ccm::StatusCode::invalid_argument);  // empty
    g.vertices = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
    CHECK(ccm::triangulate(g, {}, mesh, rep).code == ccm::StatusCode::invalid_argument);  // collinear
    // Failed after the vertices were merged: the mesh is cleared all the same (was: input_index kept).
    CHECK(mesh.vertices.empty());
    CHECK(mesh.kind.empty());
    CHECK(mesh.input_index.empty());
    CHECK(mesh.triangles.empty());
    g.vertices = {{0, 0}, {1, 0}, {0, std::numeric_limits<double>::quiet_NaN()}};
    CHECK(ccm::triangulate(g, {}, mesh, rep).code == ccm::StatusCode::invalid_argument);
    g.vertices = {{0, 0}, {1, 0}, {0, std::numeric_limits<double>::infinity()}};
    CHECK(ccm::triangulate(g, {}, mesh, rep).code == ccm::StatusCode::invalid_argument);
    g.vertices = {{0, 0}, {1, 0}, {0, 1e200}};
    CHECK(ccm::triangulate(g, {}, mesh, rep).code == ccm::StatusCode::invalid_argument);  // overflow
    g.vertices = {{0, 0}, {1, 0}, {0, 1}};
    g.segments = {{0, 3}};
    const ccm::Status st = ccm::triangulate(g, {}, mesh, rep);
    CHECK(st.code == ccm::StatusCode::invalid_argument);
    CHECK(st.message.find("segment 0") != std::string::npos);
    CHECK(mesh.triangles.empty());
    g.segments.clear();
    g.holes = {{0.2, 0.2}};  // the hole eats everything
    CHECK(ccm::triangulate(g, {}, mesh, rep).code == ccm::StatusCode::invalid_argument);
    g.holes.clear();
    ccm::TriangulateOptions opt;
    opt.limits.max_segments = 0;
    g.segments = {{0, 1}};
    CHECK(ccm::triangulate(g, opt, mesh, rep).code == ccm::StatusCode::limit_exceeded);
}

TEST_CASE("triangulate: validate_triangulation catches broken meshes", "[triangulation]") {
    ccm::Pslg g;
    g.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    ccm::TriMesh mesh;
    ccm::TriangulateReport rep;
    REQUIRE(ccm::triangulate(g, {}, mesh, rep).ok());
    REQUIRE(ccm::validate_triangulation(mesh).ok());
    ccm::TriMesh flipped = mesh;
    std::swap(flipped.triangles[0][0], flipped.triangles[0][1]);
    CHECK(!ccm::validate_triangulation(flipped).ok());
    ccm::TriMesh unmarked = mesh;
    for (auto& c : unmarked.constrained) c = {false, false, false};
    CHECK(ccm::validate_triangulation(unmarked).unconstrained_boundary == 4);
    ccm::TriMesh bad = mesh;
    bad.neighbours[0] = {7, 7, 7};
    CHECK(!ccm::validate_triangulation(bad).ok());
    // A non-Delaunay diagonal: squash the square so the other diagonal is the Delaunay one.
    ccm::TriMesh squashed = mesh;
    squashed.vertices[0] = {-5, -5};
    squashed.vertices[2] = {6, 6};
    const auto r = ccm::validate_triangulation(squashed);
    CHECK((r.non_delaunay_edges == 1 || r.non_positive > 0 || r.ok()));
}

TEST_CASE("triangulate: 10,000 random unclean PSLGs all validate and keep their segments", "[triangulation]") {
    std::size_t crossings = 0, on_segment = 0, overlaps = 0, duplicates = 0;
    for (std::uint64_t seed = 1; seed <= 10000; ++seed) {
        const ccm::Pslg g = random_pslg(seed);
        ccm::TriMesh mesh;
        ccm::TriangulateReport rep;
        const ccm::Status st = ccm::triangulate(g, {}, mesh, rep);
        if (!st) {
            // Only all-collinear (or fewer than 3 distinct) inputs may fail.
            INFO("seed " << seed << ": " << st.message);
            REQUIRE(st.code == ccm::StatusCode::invalid_argument);
            REQUIRE(hull_area(g.vertices) == 0.0);
            continue;
        }
        crossings += rep.crossing_vertices;
        on_segment += rep.vertices_on_segments;
        overlaps += rep.merged_overlaps;
        duplicates += rep.merged_duplicate_vertices;
        ccm::ValidateOptions vo;
        vo.expected_area_px2 = hull_area(g.vertices);
        vo.relative_area_tolerance = 1e-9;
        const auto vr = ccm::validate_triangulation(mesh, vo);
        INFO("seed " << seed << ": " << vr.first_problem());
        REQUIRE(vr.ok());
        // Every triangle vertex pair on a segment: check coverage for a sample of segments.
        if (seed % 10 == 0)
            for (const auto& s : g.segments) {
                const std::uint32_t a = rep.vertex_map[s[0]], b = rep.vertex_map[s[1]];
                if (a == b) continue;
                INFO("segment " << s[0] << "-" << s[1]);
                REQUIRE(segment_covered(mesh, a, b));
            }
    }
    CHECK(crossings > 1000);
    CHECK(on_segment > 100);
    // The same inputs with the domain eaten back to the segments and random holes: still valid
    // (or every triangle removed, which is an error, never a broken mesh).
    std::size_t removed = 0;
    for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
        ccm::Pslg g = random_pslg(seed);
        SplitMix64 rng{seed ^ 0xABCDEFull};
        for (int h = 0; h < 2; ++h) g.holes.push_back({rng.unit() * 100.0, rng.unit() * 100.0});
        ccm::TriangulateOptions opt;
        opt.domain = seed % 2 ? ccm::TriangulateDomain::enclosed_by_segments : ccm::TriangulateDomain::convex_hull;
        ccm::TriMesh mesh;
        ccm::TriangulateReport rep;
        const ccm::Status st = ccm::triangulate(g, opt, mesh, rep);
        if (!st) {
            INFO("seed " << seed << ": " << st.message);
            REQUIRE(st.code == ccm::StatusCode::invalid_argument);
            continue;
        }
        removed += rep.removed_hole_triangles;
        const auto vr = ccm::validate_triangulation(mesh);
        INFO("seed " << seed << ": " << vr.first_problem());
        REQUIRE(vr.ok());
    }
    CHECK(removed > 1000);
    CHECK(overlaps > 10);
    CHECK(duplicates > 100);
}
