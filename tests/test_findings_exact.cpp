// tests/test_findings_exact.cpp — regression tests for inputs a fuzzing campaign found (issue 9):
// triangulate losing a segment's start on a vertex next to the end of a very long segment (the
// inside-segment test rounded), refine reporting unexplained bad triangles it had given up on
// (a centre beyond an unsplittable constrained edge), and the colour fit's cost on a tiny image
// refined to 35° (bounded by the pixel count; conjugate gradients converges).
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/io.hpp"
#include "ccm/pipeline.hpp"
#include "ccm/triangulation.hpp"

#include <algorithm>

#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string findings_dir() {
#ifdef CCM_SOURCE_DIR
    return std::string(CCM_SOURCE_DIR) + "/tests/data/findings/";
#else
    return "tests/data/findings/";
#endif
}

// A Triangle .poly file with 2-D vertices, no attributes or markers, 1-based, and no holes (all
// the finding needs; the full reader is the CLI's).
bool read_simple_poly(const std::string& path, ccm::Pslg& g) {
    std::ifstream in(path);
    std::size_t nv = 0, dim = 0, ns = 0, skip = 0;
    if (!(in >> nv >> dim)) return false;
    std::string rest;
    std::getline(in, rest);
    for (std::size_t i = 0; i < nv; ++i) {
        double x, y;
        if (!(in >> skip >> x >> y)) return false;
        g.vertices.push_back({x, y});
    }
    if (!(in >> ns)) return false;
    std::getline(in, rest);
    for (std::size_t i = 0; i < ns; ++i) {
        std::uint32_t a, b;
        if (!(in >> skip >> a >> b)) return false;
        g.segments.push_back({a - 1, b - 1});
    }
    return dim == 2;
}

}  // namespace

TEST_CASE("findings: triangulate splits a segment at a vertex 5 from its end on a 1e18-long segment", "[findings]") {
    ccm::Pslg g;
    const std::string path = findings_dir() + "lost-segment-start.poly";
    INFO(path);
    REQUIRE(read_simple_poly(path, g));
    REQUIRE(g.vertices.size() == 4);
    REQUIRE(g.segments.size() == 1);
    ccm::TriMesh mesh;
    ccm::TriangulateReport report;
    const ccm::Status st = ccm::triangulate(g, {}, mesh, report);
    INFO(st.message);
    REQUIRE(st.ok());
    CHECK(report.vertices_on_segments == 1);
    CHECK(ccm::validate_triangulation(mesh).ok());
    // The segment (0, 1e18)-(0, 0) is covered by the constrained edges 0-2 and 2-1 (vertex 2 =
    // (0, 5) lies on it).
    auto constrained_edge = [&](std::uint32_t a, std::uint32_t b) {
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t u = mesh.triangles[t][(k + 1) % 3], v = mesh.triangles[t][(k + 2) % 3];
                if (((u == a && v == b) || (u == b && v == a)) && mesh.constrained[t][k]) return true;
            }
        return false;
    };
    CHECK(constrained_edge(0, 2));
    CHECK(constrained_edge(2, 1));
    CHECK_FALSE(constrained_edge(0, 1));
}

TEST_CASE("findings: refine reports the triangles it leaves behind an unsplittable edge as blocked", "[findings]") {
    // Vertex 3 lies within rounding of the hull edge 1-2 (exactly collinear in decimal, not in
    // binary). At 33° with circumcentres only, a bad triangle's centre lies beyond the subsegment
    // next to vertex 3, which no split point can divide without inverting the sliver on its
    // other side: refine must leave the triangle and say why, not count it as unexplained.
    ccm::Pslg g;
    g.vertices = {{0.797, 0.703}, {0.426, 0.036}, {0.936, 0.156}, {0.494, 0.052}};
    ccm::TriMesh mesh;
    ccm::TriangulateReport trep;
    REQUIRE(ccm::triangulate(g, {}, mesh, trep).ok());
    ccm::RefineOptions opt;
    opt.min_angle_deg = 33;
    opt.use_offcentres = false;
    ccm::RefineReport rep;
    const ccm::Status st = ccm::refine_delaunay(opt, mesh, rep);
    INFO(st.message);
    REQUIRE(st.ok());
    CHECK(ccm::validate_triangulation(mesh).ok());
    CHECK(rep.triangles_below_bound == 2);
    CHECK(rep.triangles_below_bound_too_small == 1);  // the sliver at vertex 3
    CHECK(rep.triangles_below_bound_blocked == 1);    // the triangle behind it (was unexplained)
    CHECK(rep.triangles_below_bound_not_at_small_input_angle == 0);  // the header's promise
}

TEST_CASE("findings: a 16x16 image at 35 degrees and Min Distance 1 px stays small and its fit converges", "[findings]") {
    // Refinement to 35° need not end (above ~34°) and runs to its Steiner budget. The automatic
    // budget was 20 per vertex + 10^4, i.e. ~40 Steiner points per pixel here: ~2,900 faces, a
    // thousand on one pixel, and CG at its iteration cap. Now the constant is capped by the pixel
    // count, and CG switches to symmetric Gauss–Seidel when Jacobi stalls.
    ccm::Image image;
    const std::string path = findings_dir() + "camera-288-288-16x16.pgm";
    INFO(path);
    REQUIRE(ccm::load_image(path, image).ok());
    REQUIRE(image.width == 16);
    REQUIRE(image.height == 16);
    ccm::PipelineOptions o;
    o.min_angle_deg = 35;
    o.pslg.min_distance_px = o.merge.perturb_distance_px = 1;
    o.pslg.vertex_clearance_px = std::min(o.pslg.vertex_clearance_px, o.pslg.cut_fraction * o.pslg.min_distance_px);
    o.merge.perturb = false;
    o.merge.split_stars = false;
    ccm::PipelineResult r;
    const ccm::Status st = ccm::run_pipeline(image.view(), o, r);
    INFO(st.message);
    REQUIRE(st.ok());
    const std::size_t pixels = 16 * 16;
    const std::size_t graph_vertices = r.triangles.vertices.size() - r.refine_report.steiner_points;
    CHECK(r.refine_report.steiner_points <= 20 * graph_vertices + pixels);
    CHECK(r.polygons.faces.size() <= pixels);
    std::uint32_t most_faces_on_a_pixel = 0;
    for (std::size_t p = 0; p < r.coverage.pixel_count(); ++p)
        most_faces_on_a_pixel = std::max(most_faces_on_a_pixel, r.coverage.at(p).count);
    CHECK(most_faces_on_a_pixel <= 32);  // was 1,037 (11 now)
    CHECK(r.fit.converged);
    CHECK(r.fit.iterations < o.fit.max_iterations);
}
