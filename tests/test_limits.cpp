// tests/test_limits.cpp — hostile sizes (issue 9): images at the `Limits` (1 x N, N x 1,
// 65535 x 1, the largest allowed pixel count), planar graphs with 10^6 segments, meshes with 10^6
// faces. Each gets a clear Status or a result, never a crash, a hang or an allocation beyond the
// limits (a size above them is refused from the header or the count, before anything is
// allocated). The large cases are tagged [.slow]: hidden from the default run, run once by CI
// (.ci/fuzz: ccm_tests "[slow]" in the Release build).
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/coverage.hpp"
#include "ccm/colors.hpp"
#include "ccm/io.hpp"
#include "ccm/mesh_io.hpp"
#include "ccm/pipeline.hpp"
#include "support/rng.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace {

// A gray image with some structure (a bright band and a slope) so LSD finds segments.
ccm::Image banded(std::int32_t w, std::int32_t h) {
    ccm::Image img;
    REQUIRE(img.resize(w, h, 1, ccm::SampleType::u8).ok());
    for (std::int32_t y = 0; y < h; ++y)
        for (std::int32_t x = 0; x < w; ++x)
            img.u8_data()[std::size_t(y) * std::size_t(w) + std::size_t(x)] =
                std::uint8_t(((x / 37 + y / 29) % 3) * 90 + (x + y) % 7);
    return img;
}

// run_pipeline's verdict: ok with a valid mesh, or a clear error that is not internal_error.
void require_result_or_clear_status(const ccm::Image& img, const ccm::PipelineOptions& options) {
    ccm::PipelineResult r;
    const ccm::Status s = ccm::run_pipeline(img.view(), options, r);
    INFO(img.width << "x" << img.height << ": " << s.message);
    CHECK(s.code != ccm::StatusCode::internal_error);
    if (s.ok()) {
        CHECK(r.validation.ok());
        CHECK(std::isfinite(r.nrms));
        CHECK(!r.polygons.faces.empty());
    } else {
        CHECK(!s.message.empty());
    }
}

ccm::PipelineOptions validating() {
    ccm::PipelineOptions o;
    o.validate = true;
    return o;
}

ccm::Status decode(const std::string& text, const ccm::Limits& limits = {}) {
    ccm::Image img;
    return ccm::load_image_from_memory(text.data(), text.size(), img, limits, "t");
}

// A mesh of a w x h grid of unit squares, each split into two triangles (2 w h faces).
ccm::PolygonMesh triangle_grid(std::uint32_t w, std::uint32_t h) {
    ccm::PolygonMesh m;
    for (std::uint32_t y = 0; y <= h; ++y)
        for (std::uint32_t x = 0; x <= w; ++x) m.vertices.push_back({double(x), double(y)});
    const auto at = [w](std::uint32_t x, std::uint32_t y) { return y * (w + 1) + x; };
    for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x) {
            // Positive orientation in the y-down frame (shoelace area > 0).
            m.faces.push_back({at(x, y), at(x + 1, y), at(x + 1, y + 1)});
            m.faces.push_back({at(x, y), at(x + 1, y + 1), at(x, y + 1)});
        }
    return m;
}

// n disjoint short segments on a grid inside [0, side]^2 (no crossings: the work is the size).
ccm::Pslg segment_grid(std::uint32_t per_row, std::uint32_t rows) {
    ccm::Pslg g;
    for (std::uint32_t r = 0; r < rows; ++r)
        for (std::uint32_t c = 0; c < per_row; ++c) {
            const auto i = static_cast<std::uint32_t>(g.vertices.size());
            g.vertices.push_back({3.0 * c, 2.0 * r});
            g.vertices.push_back({3.0 * c + 2.0, 2.0 * r + 0.5});
            g.segments.push_back({i, i + 1});
        }
    return g;
}

}  // namespace

// --- images

TEST_CASE("limits: sizes above max_dimension or max_pixels are refused from the header", "[limits][io]") {
    const ccm::Limits defaults;
    const std::string side = std::to_string(defaults.max_dimension);
    const std::string above = std::to_string(defaults.max_dimension + 1);
    // No sample bytes follow: a header within the limits is then truncated (decode_error), one
    // above them is limit_exceeded before the data is even looked at.
    CHECK(decode("P5 " + above + " 1 255\n").code == ccm::StatusCode::limit_exceeded);
    CHECK(decode("P5 1 " + above + " 255\n").code == ccm::StatusCode::limit_exceeded);
    CHECK(decode("P5 " + side + " 1 255\n").code == ccm::StatusCode::decode_error);
    CHECK(decode("P5 1 " + side + " 255\n").code == ccm::StatusCode::decode_error);
    // 16384 x 16384 = 2^28 = max_pixels exactly: allowed; one row more is not.
    CHECK(decode("P5 16384 16384 255\n").code == ccm::StatusCode::decode_error);
    const ccm::Status too_many = decode("P5 16384 16385 255\n");
    CHECK(too_many.code == ccm::StatusCode::limit_exceeded);
    CHECK(too_many.message.find("more than the limit") != std::string::npos);
    // The same through Image::resize and check_view.
    ccm::Image img;
    CHECK(img.resize(defaults.max_dimension + 1, 1, 1, ccm::SampleType::u8).code == ccm::StatusCode::limit_exceeded);
    CHECK(img.resize(16384, 16385, 1, ccm::SampleType::u8).code == ccm::StatusCode::limit_exceeded);
    CHECK(img.bytes.empty());
}

TEST_CASE("limits: the pipeline at the largest allowed pixel count of small limits, and one above", "[limits][pipeline]") {
    ccm::PipelineOptions o = validating();
    o.limits.max_pixels = 64 * 64;
    o.limits.max_dimension = 64;
    require_result_or_clear_status(banded(64, 64), o);
    ccm::PipelineResult r;
    CHECK(ccm::run_pipeline(banded(64, 65).view(), o, r).code == ccm::StatusCode::limit_exceeded);
    CHECK(ccm::run_pipeline(banded(65, 1).view(), o, r).code == ccm::StatusCode::limit_exceeded);
}

TEST_CASE("limits: the pipeline on 1 x N and N x 1 images", "[limits][pipeline]") {
    for (std::int32_t n : {1, 2, 3, 17, 1000}) {
        require_result_or_clear_status(banded(n, 1), validating());
        require_result_or_clear_status(banded(1, n), validating());
        require_result_or_clear_status(banded(n, 2), validating());
    }
}

TEST_CASE("limits (slow): the pipeline on 65535 x 1, 1 x 65535 and max_dimension x 1", "[.slow][limits][pipeline]") {
    const std::int32_t max_side = ccm::Limits{}.max_dimension;
    for (std::int32_t n : {65535, max_side}) {
        require_result_or_clear_status(banded(n, 1), validating());
        require_result_or_clear_status(banded(1, n), validating());
    }
}

TEST_CASE("limits (slow): the pipeline at the largest pixel count of 2048 x 2048 limits", "[.slow][limits][pipeline]") {
    ccm::PipelineOptions o = validating();
    o.limits.max_pixels = std::int64_t{2048} * 2048;
    require_result_or_clear_status(banded(2048, 2048), o);
    ccm::PipelineResult r;
    CHECK(ccm::run_pipeline(banded(2048, 2049).view(), o, r).code == ccm::StatusCode::limit_exceeded);
}

// --- planar graphs

TEST_CASE("limits: more segments than max_segments are refused by every stage", "[limits][pslg]") {
    const ccm::Pslg g = segment_grid(40, 30);  // 1200 segments
    ccm::TriangulateOptions topt;
    topt.limits.max_segments = 1000;
    ccm::TriMesh mesh;
    ccm::TriangulateReport tr;
    CHECK(ccm::triangulate(g, topt, mesh, tr).code == ccm::StatusCode::limit_exceeded);
    CHECK(mesh.triangles.empty());
    std::vector<ccm::Segment> lsd(1200);
    for (std::size_t i = 0; i < lsd.size(); ++i) lsd[i] = {{1.0 + i % 40, 2.0}, {1.0 + i % 40, 9.0}, 1.0, 0.125, 5.0};
    ccm::PslgOptions popt;
    popt.limits.max_segments = 1000;
    ccm::Pslg graph;
    ccm::PslgReport pr;
    CHECK(ccm::build_pslg(lsd, 64, 64, popt, graph, pr).code == ccm::StatusCode::limit_exceeded);
}

TEST_CASE("limits (slow): triangulate a PSLG of 10^6 segments", "[.slow][limits][pslg]") {
    const ccm::Pslg g = segment_grid(1000, 1000);
    REQUIRE(g.segments.size() == 1000000);
    ccm::TriMesh mesh;
    ccm::TriangulateReport tr;
    const ccm::Status s = ccm::triangulate(g, ccm::TriangulateOptions{}, mesh, tr);
    INFO(s.message);
    REQUIRE(s.ok());
    ccm::ValidateOptions vopt;
    vopt.compute_angles = false;
    CHECK(ccm::validate_triangulation(mesh, vopt).ok());
    CHECK(mesh.vertices.size() == 2000000);
}

TEST_CASE("limits (slow): build_pslg on 10^6 segments: a graph or budget_exhausted", "[.slow][limits][pslg]") {
    // Random short segments over a 2000 x 2000 image, most of them crossing or near others.
    ccm::testing::SplitMix64 rng(42);
    std::vector<ccm::Segment> segments(1000000);
    for (ccm::Segment& s : segments) {
        const double x = rng.uniform(0, 2000), y = rng.uniform(0, 2000), a = rng.uniform(0, 6.283185307179586);
        const double len = rng.uniform(2, 12);
        s = {{x, y}, {x + len * std::cos(a), y + len * std::sin(a)}, 1.0, 0.125, 5.0};
    }
    ccm::PslgOptions popt;
    popt.report_distances = false;
    ccm::Pslg graph;
    ccm::PslgReport pr;
    const ccm::Status s = ccm::build_pslg(segments, 2000, 2000, popt, graph, pr);
    INFO(s.message);
    CHECK((s.ok() || s.code == ccm::StatusCode::budget_exhausted));
    CHECK(graph.vertices.size() >= 4);  // the border at least, also when the budget ran out
}

// --- meshes

TEST_CASE("limits: OFF counts beyond 2^26 are refused before anything is allocated", "[limits][mesh_io]") {
    ccm::PolygonMesh m;
    CHECK(ccm::read_off("OFF\n67108865 1 0\n", m).code == ccm::StatusCode::limit_exceeded);
    CHECK(ccm::read_off("OFF\n3 67108865 0\n0 0 0\n1 0 0\n0 1 0\n", m).code == ccm::StatusCode::limit_exceeded);
    // Within the limit but the lines are missing: decode_error, quickly (no 2^26-entry allocation needed).
    CHECK(ccm::read_off("OFF\n67108864 67108864 0\n0 0 0\n", m).code == ccm::StatusCode::decode_error);
    CHECK(m.vertices.empty());
}

TEST_CASE("limits (slow): a mesh of 10^6 faces through OFF, coverage and the colour fit", "[.slow][limits][mesh_io]") {
    const ccm::PolygonMesh grid = triangle_grid(1000, 500);
    REQUIRE(grid.faces.size() == 1000000);
    std::string off;
    REQUIRE(ccm::write_off(grid, off).ok());
    ccm::PolygonMesh mesh;
    REQUIRE(ccm::read_off(off, mesh).ok());
    CHECK(mesh.faces.size() == 1000000);
    ccm::Coverage cov;
    REQUIRE(ccm::compute_coverage(mesh, 1000, 500, ccm::CoverageOptions{}, cov).ok());
    const ccm::Image img = banded(1000, 500);
    ccm::ColorFit fit;
    REQUIRE(ccm::fit_colors(cov, img.view(), ccm::FitOptions{}, fit).ok());
    CHECK(fit.colors.size() == 1000000);
    CHECK(std::isfinite(fit.nrms));
}
