// tests/test_refine.cpp — ccm::refine: known answers (a square refines to the bound, input
// vertices keep their indices, constrained edges survive as chains), option checking, the
// budget (budget_exhausted with a valid mesh), and a property test over 10,000 seeded random
// unclean PSLGs: every refined mesh validates, refinement ends within its budget, and every
// triangle below the angle bound is at a small input angle or below the minimum edge length.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/triangulation.hpp"
#include "support/random_pslg.hpp"
#include "support/rng.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

using ccm::testing::SplitMix64;

// Small unclean PSLGs: integer grids (degenerate), random points, fans at tiny angles, collinear
// overlaps, shared endpoints, crossings.
ccm::Pslg small_pslg(std::uint64_t seed) {
    SplitMix64 rng{seed * 7919 + 17};
    ccm::Pslg g;
    const std::uint32_t flavour = rng.below(4);
    const std::uint32_t n = 3 + rng.below(8);
    for (std::uint32_t i = 0; i < n; ++i) {
        if (flavour == 0)
            g.vertices.push_back({10.0 * rng.below(6), 10.0 * rng.below(6)});
        else
            g.vertices.push_back({rng.unit() * 50.0, rng.unit() * 50.0});
    }
    if (flavour == 2) ccm::testing::append_fan(g, rng, 3, 0.5, 0.05, 4, 30);  // small angles at vertex 0
    if (flavour == 3) {  // exactly collinear overlapping pieces on one line
        for (std::uint32_t i = 0; i < 3; ++i) {
            const double t0 = rng.below(11), t1 = rng.below(11);
            ccm::testing::append_segment(g, {5 + 4 * t0, 5 + 2 * t0}, {5 + 4 * t1, 5 + 2 * t1});
        }
    }
    ccm::testing::append_random_segments(g, rng, rng.below(static_cast<std::uint32_t>(g.vertices.size())));
    return g;
}

ccm::TriMesh square_mesh() {
    ccm::Pslg g;
    g.vertices = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    g.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    ccm::TriMesh mesh;
    ccm::TriangulateReport rep;
    REQUIRE(ccm::triangulate(g, {}, mesh, rep).ok());
    return mesh;
}

}  // namespace

TEST_CASE("refine: a square reaches the angle bound and the area bound", "[refine]") {
    for (double angle : {20.0, 25.0, 30.0, 33.0}) {
        ccm::TriMesh mesh = square_mesh();
        ccm::RefineOptions opt;
        opt.min_angle_deg = angle;
        opt.max_area_px2 = 2.0;
        ccm::RefineReport rep;
        REQUIRE(ccm::refine_delaunay(opt, mesh, rep).ok());
        ccm::ValidateOptions vo;
        vo.expected_area_px2 = 100.0;
        const auto vr = ccm::validate_triangulation(mesh, vo);
        INFO(vr.first_problem());
        CHECK(vr.ok());
        CHECK(rep.triangles_below_bound == 0);
        CHECK(rep.min_angle_deg >= angle);
        CHECK(vr.min_angle_deg >= angle);
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            const auto& v = mesh.triangles[t];
            const double area = 0.5 * ccm::cross(mesh.vertices[v[1]] - mesh.vertices[v[0]], mesh.vertices[v[2]] - mesh.vertices[v[0]]);
            CHECK(area <= 2.0);
        }
        // Input vertices keep their indices and their kind; Steiner points are appended.
        for (std::uint32_t i = 0; i < 4; ++i) {
            CHECK(mesh.kind[i] == ccm::VertexKind::input);
            CHECK(mesh.input_index[i] == i);
        }
        CHECK(rep.steiner_points == mesh.vertices.size() - 4);
        for (std::size_t i = 4; i < mesh.vertices.size(); ++i) {
            CHECK(mesh.input_index[i] == ccm::kNoIndex);
            CHECK((mesh.kind[i] == ccm::VertexKind::segment || mesh.kind[i] == ccm::VertexKind::free));
            if (mesh.kind[i] == ccm::VertexKind::segment) {
                const ccm::Vec2 p = mesh.vertices[i];
                CHECK((p.x == 0 || p.x == 10 || p.y == 0 || p.y == 10));
            }
        }
        CHECK(vr.boundary_edges == vr.constrained_edges);
    }
}

TEST_CASE("refine: no Steiner points when the mesh is already good", "[refine]") {
    ccm::Pslg g;
    g.vertices = {{0, 0}, {2, 0}, {1, 1.7320508075688772}};  // equilateral
    ccm::TriMesh mesh;
    ccm::TriangulateReport trep;
    REQUIRE(ccm::triangulate(g, {}, mesh, trep).ok());
    ccm::RefineReport rep;
    REQUIRE(ccm::refine_delaunay({}, mesh, rep).ok());
    CHECK(rep.steiner_points == 0);
    CHECK(mesh.triangles.size() == 1);
}

TEST_CASE("refine: a small input angle is left alone without ping-pong", "[refine]") {
    ccm::Pslg g;
    // Two segments from the origin at 5 degrees, inside a box.
    const double a = 5.0 * ccm::kPi / 180.0;
    g.vertices = {{-1, -1}, {60, -1}, {60, 60}, {-1, 60}, {0, 0}, {50, 0}, {50 * std::cos(a), 50 * std::sin(a)}};
    g.segments = {{4, 5}, {4, 6}};
    ccm::TriMesh mesh;
    ccm::TriangulateReport trep;
    REQUIRE(ccm::triangulate(g, {}, mesh, trep).ok());
    ccm::RefineOptions opt;
    opt.min_angle_deg = 25;
    ccm::RefineReport rep;
    REQUIRE(ccm::refine_delaunay(opt, mesh, rep).ok());
    CHECK(ccm::validate_triangulation(mesh).ok());
    CHECK(rep.triangles_below_bound_not_at_small_input_angle == 0);
    CHECK(rep.triangles_below_bound > 0);  // the 5 degree corner itself
    CHECK(rep.steiner_points < 2000);
}

TEST_CASE("refine: the budget stops refinement with a valid mesh", "[refine]") {
    ccm::TriMesh mesh = square_mesh();
    ccm::RefineOptions opt;
    opt.max_area_px2 = 0.01;
    opt.max_steiner_points = 50;
    ccm::RefineReport rep;
    const ccm::Status st = ccm::refine_delaunay(opt, mesh, rep);
    CHECK(st.code == ccm::StatusCode::budget_exhausted);
    CHECK(rep.budget_exhausted);
    CHECK(rep.steiner_points == 50);
    CHECK(rep.triangles_below_bound > 0);
    const auto vr = ccm::validate_triangulation(mesh);
    INFO(vr.first_problem());
    CHECK(vr.ok());
}

TEST_CASE("refine: bad options and broken meshes are rejected", "[refine]") {
    ccm::TriMesh mesh = square_mesh();
    ccm::RefineReport rep;
    ccm::RefineOptions opt;
    opt.min_angle_deg = 61;
    CHECK(ccm::refine_delaunay(opt, mesh, rep).code == ccm::StatusCode::invalid_argument);
    opt.min_angle_deg = std::numeric_limits<double>::quiet_NaN();
    CHECK(ccm::refine_delaunay(opt, mesh, rep).code == ccm::StatusCode::invalid_argument);
    opt = {};
    opt.max_area_px2 = -1;
    CHECK(ccm::refine_delaunay(opt, mesh, rep).code == ccm::StatusCode::invalid_argument);
    opt = {};
    opt.min_edge_length_px = std::numeric_limits<double>::infinity();
    CHECK(ccm::refine_delaunay(opt, mesh, rep).code == ccm::StatusCode::invalid_argument);
    ccm::TriMesh broken = mesh;
    broken.triangles[0][0] = 99;
    CHECK(ccm::refine_delaunay({}, broken, rep).code == ccm::StatusCode::invalid_argument);
    broken = mesh;
    broken.neighbours[0] = {0, 0, 0};  // adjacency that does not match the edges
    CHECK(ccm::refine_delaunay({}, broken, rep).code == ccm::StatusCode::invalid_argument);
    broken = mesh;
    std::swap(broken.triangles[1][0], broken.triangles[1][1]);  // a negatively oriented triangle
    CHECK(ccm::refine_delaunay({}, broken, rep).code == ccm::StatusCode::invalid_argument);
    broken = mesh;
    broken.neighbours.pop_back();
    CHECK(ccm::refine_delaunay({}, broken, rep).code == ccm::StatusCode::invalid_argument);
    ccm::TriMesh empty;
    CHECK(ccm::refine_delaunay({}, empty, rep).ok());
}

TEST_CASE("refine: deterministic", "[refine]") {
    ccm::Pslg g = small_pslg(42);
    ccm::TriMesh a, b;
    ccm::TriangulateReport ra, rb;
    REQUIRE(ccm::triangulate(g, {}, a, ra).ok());
    REQUIRE(ccm::triangulate(g, {}, b, rb).ok());
    ccm::RefineReport qa, qb;
    ccm::RefineOptions opt;
    opt.min_angle_deg = 30;
    ccm::refine_delaunay(opt, a, qa);
    ccm::refine_delaunay(opt, b, qb);
    REQUIRE(a.vertices.size() == b.vertices.size());
    CHECK(a.triangles == b.triangles);
    bool same = true;
    for (std::size_t i = 0; i < a.vertices.size(); ++i) same = same && a.vertices[i] == b.vertices[i];
    CHECK(same);
}

TEST_CASE("refine: 10,000 random unclean PSLGs refine to valid meshes within budget", "[refine]") {
    std::size_t exhausted = 0, with_small_angles = 0, steiner = 0;
    for (std::uint64_t seed = 1; seed <= 10000; ++seed) {
        const ccm::Pslg g = small_pslg(seed);
        ccm::TriMesh mesh;
        ccm::TriangulateReport trep;
        if (!ccm::triangulate(g, {}, mesh, trep)) continue;  // all collinear: tested elsewhere
        ccm::RefineOptions opt;
        opt.min_angle_deg = seed % 3 == 0 ? 30.0 : 20.7;
        opt.max_steiner_points = 4000;
        opt.min_edge_length_px = 1e-2;
        ccm::RefineReport rep;
        const ccm::Status st = ccm::refine_delaunay(opt, mesh, rep);
        INFO("seed " << seed << ": " << st.message);
        REQUIRE((st.ok() || st.code == ccm::StatusCode::budget_exhausted));
        if (!st) ++exhausted;
        steiner += rep.steiner_points;
        const auto vr = ccm::validate_triangulation(mesh);
        INFO(vr.first_problem());
        REQUIRE(vr.ok());
        if (st.ok()) REQUIRE(rep.triangles_below_bound_not_at_small_input_angle == 0);
        if (rep.triangles_below_bound) ++with_small_angles;
    }
    // At most a few pathological inputs may run out of budget.
    CHECK(exhausted <= 20);
    CHECK(with_small_angles > 0);
    CHECK(steiner > 0);
}

TEST_CASE("refine: a square with a hole keeps its hole and area", "[refine]") {
    ccm::Pslg g;
    g.vertices = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {4, 4}, {6, 4}, {6, 6}, {4, 6}};
    g.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
    g.holes = {{5, 5}};
    ccm::TriMesh mesh;
    ccm::TriangulateReport trep;
    REQUIRE(ccm::triangulate(g, {}, mesh, trep).ok());
    ccm::RefineOptions opt;
    opt.min_angle_deg = 30;
    opt.max_area_px2 = 1.0;
    ccm::RefineReport rep;
    REQUIRE(ccm::refine_delaunay(opt, mesh, rep).ok());
    ccm::ValidateOptions vo;
    vo.expected_area_px2 = 96.0;
    const auto vr = ccm::validate_triangulation(mesh, vo);
    INFO(vr.first_problem());
    CHECK(vr.ok());
    CHECK(rep.min_angle_deg >= 30.0);
    CHECK(rep.triangles_below_bound == 0);
    // No vertex inside the hole's open square.
    for (const ccm::Vec2& p : mesh.vertices) CHECK(!(p.x > 4 && p.x < 6 && p.y > 4 && p.y < 6));
}
