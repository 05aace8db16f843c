// Every stage leaves its outputs empty on error (results are built in locals and moved into the
// outputs only on success): each output starts filled with leftovers, the call fails, and the
// outputs must hold nothing of the leftovers and nothing half-made.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/merge.hpp"
#include "ccm/pipeline.hpp"
#include "ccm/pslg.hpp"
#include "ccm/triangulation.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace {

using ccm::Vec2;

ccm::Pslg square_graph() {
    ccm::Pslg g;
    g.vertices = {{0, 0}, {8, 0}, {8, 8}, {0, 8}, {3, 3}};
    g.segments = {{{0, 1}}, {{1, 2}}, {{2, 3}}, {{0, 3}}};
    return g;
}

ccm::TriMesh square_mesh() {
    ccm::TriMesh mesh;
    ccm::TriangulateReport report;
    REQUIRE(ccm::triangulate(square_graph(), {}, mesh, report).ok());
    return mesh;
}

}  // namespace

TEST_CASE("build_pslg leaves graph and report empty on error", "[error_outputs]") {
    ccm::Pslg graph = square_graph();
    ccm::PslgReport report;
    report.t_junctions = 7;
    report.add_problem("leftover");
    const std::vector<ccm::Segment> segments = {{{1, 1}, {5, 5}}};
    const ccm::Status st = ccm::build_pslg(segments, 0, 10, {}, graph, report);  // width 0
    REQUIRE(st.code == ccm::StatusCode::invalid_argument);
    CHECK(graph.vertices.empty());
    CHECK(graph.segments.empty());
    CHECK(report.t_junctions == 0);
    CHECK(report.problems.empty());
    CHECK(report.input_segments == segments.size());  // the one count the header promises
}

TEST_CASE("triangulate leaves mesh empty on error", "[error_outputs]") {
    ccm::TriMesh mesh = square_mesh();
    ccm::TriangulateReport report;
    ccm::Pslg bad = square_graph();
    bad.vertices[4].x = std::numeric_limits<double>::quiet_NaN();
    REQUIRE(ccm::triangulate(bad, {}, mesh, report).code == ccm::StatusCode::invalid_argument);
    CHECK(mesh.vertices.empty());
    CHECK(mesh.triangles.empty());
    CHECK(mesh.kind.empty());
    CHECK(mesh.input_index.empty());
}

TEST_CASE("triangulate leaves mesh empty when a step after the input check fails", "[error_outputs]") {
    // Fails in the Delaunay step (all vertices collinear), after the merge of duplicates has
    // mapped the vertices, and in the last step (a hole eats every triangle).
    ccm::Pslg collinear;
    collinear.vertices = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {1, 1}};
    ccm::Pslg eaten = square_graph();
    eaten.holes = {{4, 4}};
    ccm::TriangulateOptions enclosed;
    enclosed.domain = ccm::TriangulateDomain::enclosed_by_segments;
    const struct {
        const ccm::Pslg* graph;
        ccm::TriangulateOptions options;
    } cases[] = {{&collinear, {}}, {&eaten, enclosed}};
    for (const auto& c : cases) {
        ccm::TriMesh mesh = square_mesh();
        ccm::TriangulateReport report;
        REQUIRE(ccm::triangulate(*c.graph, c.options, mesh, report).code == ccm::StatusCode::invalid_argument);
        CHECK(mesh.vertices.empty());
        CHECK(mesh.triangles.empty());
        CHECK(mesh.neighbours.empty());
        CHECK(mesh.constrained.empty());
        CHECK(mesh.kind.empty());
        CHECK(mesh.input_index.empty());
    }
}

TEST_CASE("refine leaves its mesh unchanged and its report empty on error", "[error_outputs]") {
    const ccm::TriMesh before = square_mesh();
    ccm::TriMesh mesh = before;
    ccm::RefineReport report;
    report.steiner_points = 9;
    ccm::RefineOptions bad;
    bad.min_angle_deg = 75.0;  // outside [0, 60]
    REQUIRE(ccm::refine_delaunay(bad, mesh, report).code == ccm::StatusCode::invalid_argument);
    CHECK(mesh.vertices.size() == before.vertices.size());
    CHECK(mesh.triangles == before.triangles);  // refine works in place: the input stays as it was
    CHECK(report.steiner_points == 0);
}

TEST_CASE("merge_convex leaves out and report empty on error", "[error_outputs]") {
    const ccm::TriMesh mesh = square_mesh();
    ccm::PolygonMesh out;
    out.vertices = {{1, 2}};
    out.faces = {{0, 0, 0}};
    ccm::MergeReport report;
    report.faces = 5;
    ccm::MergeOptions bad;
    bad.min_angle_deg = std::numeric_limits<double>::quiet_NaN();
    REQUIRE(ccm::merge_convex(mesh, bad, out, report).code == ccm::StatusCode::invalid_argument);
    CHECK(out.vertices.empty());
    CHECK(out.faces.empty());
    CHECK(report.faces == 0);
}

TEST_CASE("run_pipeline leaves its result empty on error", "[error_outputs]") {
    // An image that passes LSD and G but fails later: an invalid merge option.
    const int w = 32, h = 32;
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) pixels[static_cast<std::size_t>(y) * w + x] = x < 16 ? 20 : 220;
    const ccm::ImageView image = ccm::make_view_u8(pixels.data(), w, h, 1);
    ccm::PipelineOptions options;
    options.merge.perturb_distance_px = -1.0;
    ccm::PipelineResult result;
    result.nrms = 3.0;
    result.segments.push_back({});
    const ccm::Status st = ccm::run_pipeline(image, options, result);
    REQUIRE(st.code == ccm::StatusCode::invalid_argument);
    CHECK(result.segments.empty());
    CHECK(result.graph.vertices.empty());
    CHECK(result.triangles.triangles.empty());
    CHECK(result.polygons.faces.empty());
    CHECK(result.width == 0);
    CHECK(result.nrms == 0.0);
}
