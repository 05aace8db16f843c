// tests/test_lsd_color.cpp — colour edges (LsdOptions::color_gradient, PipelineOptions::color_edges;
// docs/lsd.md#colour-edges): LSD on Di Zenzo's colour gradient finds the boundaries between
// cells of equal luminance that gray LSD cannot see, which brings the RGB error of the mesh of
// an isoluminant Voronoi partition close to its noise floor; gray input and gray images stored
// as RGB are unaffected.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "support/data_paths.hpp"
#include "support/run_command.hpp"
#include "support/voronoi_cells_image.hpp"

#include "ccm/io.hpp"
#include "ccm/lsd.hpp"
#include "ccm/pipeline.hpp"

#include <string>
#include <vector>

using namespace ccm;

namespace {

PipelineResult run_cells(const Image& image, MergeObjective objective, ColorEdges edges) {
    PipelineOptions o;
    o.objective = objective;
    o.color_edges = edges;
    o.validate = true;
    PipelineResult r;
    const Status st = run_pipeline(image.view(), o, r);
    REQUIRE(st.ok());
    return r;
}

bool same_segments(const std::vector<Segment>& a, const std::vector<Segment>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].a != b[i].a || a[i].b != b[i].b || a[i].width != b[i].width || a[i].log_nfa != b[i].log_nfa)
            return false;
    return true;
}

}  // namespace

TEST_CASE("colour edges: the isoluminant Voronoi cells' RGB error falls near the noise floor", "[lsd]") {
    const testing::VoronoiCellsImage cells = testing::make_voronoi_cells_image();
    const double floor = testing::voronoi_cells_noise_floor(cells);
    CHECK(floor == Approx(0.793).margin(0.002));  // sigma 2 and rounding: sqrt(4 + 1/12) / 255

    // Defaults: colour edges on in error mode, off in faithful mode.
    const PipelineResult error_auto = run_cells(cells.noisy, MergeObjective::error, ColorEdges::automatic);
    const PipelineResult error_gray = run_cells(cells.noisy, MergeObjective::error, ColorEdges::off);
    const PipelineResult faithful_auto = run_cells(cells.noisy, MergeObjective::faithful, ColorEdges::automatic);
    const PipelineResult faithful_color = run_cells(cells.noisy, MergeObjective::faithful, ColorEdges::on);
    CHECK(error_auto.color_edges);
    CHECK_FALSE(error_gray.color_edges);
    CHECK_FALSE(faithful_auto.color_edges);
    CHECK(faithful_color.color_edges);
    INFO("RGB nRMS: error " << error_auto.nrms_rgb << " (gray edges " << error_gray.nrms_rgb
                            << "), faithful " << faithful_color.nrms_rgb << " (gray edges "
                            << faithful_auto.nrms_rgb << "), noise floor " << floor);
    // Gray LSD misses about a third of the boundaries (measured: 57 segments against 84).
    CHECK(error_auto.segments.size() > error_gray.segments.size() + 15);
    // Measured 1.68 and 1.58 % against 5.76 and 8.32 % with gray edges; what is left is the
    // CCM's own geometry (graph snapping within eps = 3 px), which gray edges on a gray image of
    // the same cells leave as well (docs/lsd.md#colour-edges).
    CHECK(error_auto.nrms_rgb < 2.5 * floor);
    CHECK(faithful_color.nrms_rgb < 2.5 * floor);
    CHECK(error_auto.nrms_rgb < 0.4 * error_gray.nrms_rgb);
    CHECK(faithful_color.nrms_rgb < 0.3 * faithful_auto.nrms_rgb);
}

TEST_CASE("colour edges: gray input is unaffected, a gray image stored as RGB gives LSD's segments", "[lsd]") {
    const std::string path = ccm::test_support::repo_data("camera.pgm");
    Image gray;
    REQUIRE(load_image(path, gray).ok());

    // Gray input: the switch changes nothing (the pipeline reports it off).
    PipelineOptions o;
    o.objective = MergeObjective::error;
    o.merge.target_faces = 300;
    PipelineResult on, off;
    o.color_edges = ColorEdges::on;
    REQUIRE(run_pipeline(gray.view(), o, on).ok());
    o.color_edges = ColorEdges::off;
    REQUIRE(run_pipeline(gray.view(), o, off).ok());
    CHECK_FALSE(on.color_edges);
    CHECK(same_segments(on.segments, off.segments));
    CHECK(on.polygons.faces == off.polygons.faces);
    CHECK(on.nrms == off.nrms);

    // R = G = B: the colour gradient is the gray gradient, bit for bit.
    Image rgb;
    REQUIRE(rgb.resize(gray.width, gray.height, 3, SampleType::u8).ok());
    for (std::size_t i = 0; i < gray.bytes.size(); ++i)
        for (std::size_t k = 0; k < 3; ++k) rgb.bytes[3 * i + k] = gray.bytes[i];
    LsdOptions lo;
    std::vector<Segment> from_gray, from_rgb;
    REQUIRE(detect_segments(gray.view(), lo, from_gray).ok());
    lo.color_gradient = true;
    REQUIRE(detect_segments(rgb.view(), lo, from_rgb).ok());
    CHECK(from_gray.size() > 100);
    CHECK(same_segments(from_gray, from_rgb));
}

TEST_CASE("colour edges: the colour detector keeps LSD's guarantees on random colour images", "[lsd]") {
    // Pure colour noise: the a-contrario threshold still holds (about one false detection per
    // image at most, as for gray LSD), and the output stays deterministic.
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        testing::SplitMix64 rng(seed);
        Image noise;
        REQUIRE(noise.resize(96, 80, 3, SampleType::u8).ok());
        for (std::uint8_t& b : noise.bytes) b = static_cast<std::uint8_t>(rng.below(256));
        LsdOptions lo;
        lo.color_gradient = true;
        std::vector<Segment> a, b;
        REQUIRE(detect_segments(noise.view(), lo, a).ok());
        LsdWorkspace ws;
        REQUIRE(detect_segments(noise.view(), lo, b, ws).ok());
        CHECK(a.size() <= 2);
        CHECK(same_segments(a, b));
    }
}

#ifdef CCM_EXE
TEST_CASE("ccm run --color-edges: parsed, and reported in the JSON", "[lsd]") {
    const std::string dir = ccm_test::make_temp_dir("color_edges");
    const testing::VoronoiCellsImage cells = testing::make_voronoi_cells_image();
    REQUIRE(write_image(cells.noisy.view(), dir + "/cells.png").ok());
    const std::string exe = ccm_test::shell_quote(CCM_EXE) + " run " + ccm_test::shell_quote(dir + "/cells.png") +
                            " --no-images -Q -o " + ccm_test::shell_quote(dir + "/out");
    for (const char* mode : {"on", "off", "auto"}) {
        const auto r = ccm_test::run_command(exe + " --color-edges " + mode);
        REQUIRE(r.exit_code == 0);
        std::vector<std::uint8_t> json;
        REQUIRE(read_file(dir + "/out.json", json).ok());
        const std::string text(json.begin(), json.end());
        const bool expect_on = std::string(mode) == "on";  // auto: faithful, so off
        INFO(mode);
        CHECK(text.find(expect_on ? "\"color_edges\":true" : "\"color_edges\":false") != std::string::npos);
    }
    const auto bad = ccm_test::run_command(exe + " --color-edges maybe", true);
    CHECK(bad.exit_code == 2);
    CHECK(bad.output.find("--color-edges") != std::string::npos);
}
#endif
