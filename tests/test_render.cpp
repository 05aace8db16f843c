// tests/test_render.cpp — rendering (render.hpp): exact box-filter anti-aliasing at any scale
// and aspect, SVG structure, edge overlay, label images, hostile input.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/render.hpp"
#include "render/to_byte.hpp"
#include "support/polygon_meshes.hpp"
#include "support/run_command.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace ccm;
using ccm::testing::GridFaces;

namespace {

PolygonMesh diagonal_mesh(double w, double h) {
    return PolygonMesh{{{0, 0}, {w, 0}, {w, h}, {0, h}}, {{0, 1, 3}, {1, 2, 3}}, {}};
}

std::size_t count_of(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE("render: to_byte is lround clamped to 0..255, at every half-integer and between", "[render]") {
    using render_detail::to_byte;
    const auto reference = [](double v) -> int {
        if (!(v > 0)) return 0;
        if (v >= 255) return 255;
        return static_cast<int>(std::lround(v));
    };
    // Every half-integer and every integer of the range and beyond, and the 4 doubles on each
    // side of them: where truncating v + 0.5 could go wrong.
    std::size_t checked = 0;
    for (int k = -4; k <= 2 * 257; ++k) {
        double v = k / 2.0;
        for (int i = 0; i < 4; ++i) v = std::nextafter(v, -1e9);
        for (int i = 0; i < 9; ++i, v = std::nextafter(v, 1e9)) {
            CHECK(static_cast<int>(to_byte(v)) == reference(v));
            ++checked;
        }
    }
    CHECK(checked == 519 * 9);
    CHECK(to_byte(0.49999999999999994) == 0);  // v + 0.5 rounds up to 1 here
    CHECK(to_byte(std::numeric_limits<double>::quiet_NaN()) == 0);
    CHECK(to_byte(-std::numeric_limits<double>::infinity()) == 0);
    CHECK(to_byte(std::numeric_limits<double>::infinity()) == 255);
    std::mt19937_64 rng(20261222);
    std::uniform_real_distribution<double> any(-2.0, 258.0);
    for (int i = 0; i < 100000; ++i) {
        const double v = any(rng);
        REQUIRE(static_cast<int>(to_byte(v)) == reference(v));
    }
}

TEST_CASE("render: scaled sizes and hostile scales", "[render]") {
    std::int32_t w = 0, h = 0;
    REQUIRE(scaled_size(481, 321, 1.0, {}, w, h).ok());
    CHECK((w == 481 && h == 321));
    REQUIRE(scaled_size(481, 321, 0.25, {}, w, h).ok());
    CHECK((w == 120 && h == 80));
    REQUIRE(scaled_size(481, 321, 8.0, {}, w, h).ok());
    CHECK((w == 3848 && h == 2568));
    REQUIRE(scaled_size(3, 3, 1.0 / 64, {}, w, h).ok());
    CHECK((w == 1 && h == 1));
    CHECK(scaled_size(481, 321, 0.0, {}, w, h).code == StatusCode::invalid_argument);
    CHECK(scaled_size(481, 321, -2.0, {}, w, h).code == StatusCode::invalid_argument);
    CHECK(scaled_size(481, 321, 10000.0, {}, w, h).code == StatusCode::invalid_argument);
    CHECK(scaled_size(481, 321, std::numeric_limits<double>::quiet_NaN(), {}, w, h).code ==
          StatusCode::invalid_argument);
    CHECK(scaled_size(20000, 20000, 64.0, {}, w, h).code == StatusCode::limit_exceeded);
    CHECK(w == 0);
}

TEST_CASE("render: pixel-aligned faces render their exact colours at 1x and 0.25x", "[render]") {
    const PolygonMesh m = ccm::testing::jittered_grid(32, 16, 8, 4, 0.0, 1, GridFaces::quads);
    std::vector<double> colors(m.faces.size());
    for (std::size_t j = 0; j < colors.size(); ++j) colors[j] = 7.0 * j;
    Image img;
    REQUIRE(render_mesh(m, 32, 16, colors, 1, 32, 16, {}, img).ok());
    CHECK(img.u8_data()[5 * 32 + 13] == 7 * 11);
    REQUIRE(render_mesh(m, 32, 16, colors, 1, 8, 4, {}, img).ok());
    REQUIRE((img.width == 8 && img.height == 4 && img.channels == 1));
    for (int j = 0; j < 32; ++j) CHECK(img.u8_data()[j] == 7 * j);
}

TEST_CASE("render: anti-aliasing is the exact area at every scale", "[render]") {
    const int w = 13, h = 7;
    const PolygonMesh m = diagonal_mesh(w, h);
    const std::vector<double> colors{0.0, 255.0};
    const int sizes[][2] = {{13, 7}, {26, 14}, {52, 28}, {104, 56}, {4, 2}, {50, 11}, {9, 40}};
    for (const auto& s : sizes) {
        Image img;
        REQUIRE(render_mesh(m, w, h, colors, 1, s[0], s[1], {}, img).ok());
        const std::vector<Vec2> tri{{static_cast<double>(s[0]), 0}, {static_cast<double>(s[0]), static_cast<double>(s[1])},
                                    {0, static_cast<double>(s[1])}};
        double worst = 0;  // rounding to 8 bits only: at most half a level
        for (int y = 0; y < s[1]; ++y)
            for (int x = 0; x < s[0]; ++x) {
                const double want = 255.0 * ccm::testing::oracle_pixel_area(tri, x, y);
                worst = std::max(worst, std::fabs(want - img.u8_data()[y * s[0] + x]));
            }
        CHECK(worst <= 0.5 + 1e-9);
    }
}

TEST_CASE("render: RGB at 3x keeps the mean colour", "[render]") {
    const PolygonMesh m = ccm::testing::jittered_grid(30, 20, 5, 4, 0.24, 4, GridFaces::mixed);
    ccm::testing::SplitMix64 rng(4);
    std::vector<double> colors(m.faces.size() * 3);
    for (double& c : colors) c = rng.uniform(0, 255);
    double want[3] = {0, 0, 0};
    for (std::size_t j = 0; j < m.faces.size(); ++j)
        for (int c = 0; c < 3; ++c)
            want[c] += ccm::testing::shoelace_area(ccm::testing::face_points(m, j)) * colors[3 * j + c] / 600.0;
    Image img;
    REQUIRE(render_mesh(m, 30, 20, colors, 3, 90, 60, {}, img).ok());
    for (int c = 0; c < 3; ++c) {
        double got = 0;
        for (int p = 0; p < 90 * 60; ++p) got += img.u8_data()[3 * p + c];
        CHECK(got / (90 * 60) == Approx(want[c]).margin(0.3));
    }
}

TEST_CASE("render: render_coverage equals render_mesh at the image size", "[render]") {
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        const PolygonMesh m = ccm::testing::jittered_grid(37, 23, 6, 4, 0.3, seed, GridFaces::mixed);
        ccm::testing::SplitMix64 rng(seed);
        for (const int channels : {1, 3}) {
            std::vector<double> colors(m.faces.size() * channels);
            for (double& c : colors) c = rng.uniform(-20, 280);
            Coverage cov;
            REQUIRE(compute_coverage(m, 37, 23, {}, cov).ok());
            Image a, b;
            REQUIRE(render_mesh(m, 37, 23, colors, channels, 37, 23, {}, a).ok());
            REQUIRE(render_coverage(cov, colors, channels, b).ok());
            INFO("seed " << seed << " channels " << channels);
            CHECK(a.bytes == b.bytes);
            CHECK((b.width == 37 && b.height == 23 && b.channels == channels));
        }
    }
    Image img;
    CHECK(render_coverage(Coverage{}, {}, 1, img).code == StatusCode::invalid_argument);
}

TEST_CASE("render: write_coverage_png writes the bytes of render_coverage's picture", "[render][png]") {
    const std::string dir = ccm_test::make_temp_dir("render_png");
    // 700 x 500: a colour picture of several PNG bands; 37 x 23: one band.
    const int sizes[][2] = {{700, 500}, {37, 23}};
    std::uint64_t seed = 5;
    for (const auto& size : sizes) {
        const int w = size[0], h = size[1];
        const PolygonMesh m = ccm::testing::jittered_grid(w, h, 20, 14, 0.3, seed, GridFaces::mixed);
        ccm::testing::SplitMix64 rng(seed++);
        Coverage cov;
        REQUIRE(compute_coverage(m, w, h, {}, cov).ok());
        for (const int channels : {1, 3}) {
            std::vector<double> colors(m.faces.size() * channels);
            for (double& c : colors) c = rng.uniform(-20, 280);
            Image picture;
            REQUIRE(render_coverage(cov, colors, channels, picture).ok());
            for (const int threads : {1, 2, 3}) {
                PngOptions options;
                options.threads = threads;
                const std::string whole = dir + "/whole.png", streamed = dir + "/streamed.png";
                REQUIRE(write_image(picture.view(), whole, options).ok());
                REQUIRE(write_coverage_png(cov, colors, channels, streamed, options).ok());
                std::vector<std::uint8_t> a, b;
                REQUIRE(read_file(whole, a).ok());
                REQUIRE(read_file(streamed, b).ok());
                INFO(w << "x" << h << ", " << channels << " channels, " << threads << " threads");
                CHECK(a.size() > 100);
                CHECK(a == b);
            }
        }
        const std::vector<double> wrong(m.faces.size() * 2 + 1, 1.0);
        CHECK(write_coverage_png(cov, wrong, 1, dir + "/x.png", {}).code == StatusCode::invalid_argument);
    }
    CHECK(write_coverage_png(Coverage{}, {}, 1, dir + "/x.png", {}).code == StatusCode::invalid_argument);
    ccm_test::run_command("rm -rf " + ccm_test::shell_quote(dir));
}

TEST_CASE("render: SVG has one polygon per face with its index and colour", "[render]") {
    const PolygonMesh m = ccm::testing::jittered_grid(40, 30, 4, 3, 0.2, 2, GridFaces::triangles);
    std::vector<double> colors(m.faces.size() * 3, 0.0);
    colors[0] = 255;
    colors[1] = 16.4;
    colors[2] = 300;  // clamped
    std::string svg;
    REQUIRE(render_svg(m, 40, 30, colors, 3, {}, svg).ok());
    CHECK(svg.find("viewBox=\"0 0 40 30\"") != std::string::npos);
    CHECK(count_of(svg, "<polygon") == m.faces.size());
    CHECK(svg.find("id=\"f0\"") != std::string::npos);
    CHECK(svg.find("id=\"f" + std::to_string(m.faces.size() - 1) + "\"") != std::string::npos);
    CHECK(svg.find("#ff10ff") != std::string::npos);
    CHECK(count_of(svg, "stroke=") == 0);
    SvgOptions o;
    o.stroke_width_px = 0.5;
    REQUIRE(render_svg(m, 40, 30, colors, 3, o, svg).ok());
    CHECK(count_of(svg, "stroke=") == m.faces.size());
}

TEST_CASE("render: overlay draws anti-aliased edges, constrained ones in their colour", "[render]") {
    PolygonMesh m{{{0, 0}, {10, 0}, {20, 0}, {20, 20}, {10, 20}, {0, 20}}, {{0, 1, 4, 5}, {1, 2, 3, 4}}, {}};
    std::vector<std::uint8_t> photo(400, 100);
    OverlayOptions o;
    o.color = {255, 0, 0};
    Image out;
    REQUIRE(render_overlay(make_view_u8(photo.data(), 20, 20, 1), m, o, out).ok());
    REQUIRE((out.width == 20 && out.channels == 3));
    auto at = [&](int x, int y, int c) { return static_cast<int>(out.u8_data()[(y * 20 + x) * 3 + c]); };
    // The edge x = 10 is a 1-px line covering half of columns 9 and 10.
    CHECK(at(9, 10, 0) == 178);
    CHECK(at(10, 10, 1) == 50);
    CHECK(at(5, 10, 0) == 100);
    CHECK(at(5, 10, 1) == 100);
    m.constrained_edges.push_back({1, 4});
    o.constrained_color = {0, 0, 255};
    REQUIRE(render_overlay(make_view_u8(photo.data(), 20, 20, 1), m, o, out).ok());
    CHECK(at(9, 10, 2) == 178);
    CHECK(at(9, 10, 0) == 50);
    CHECK(at(0, 10, 0) == 178);  // the image border is an unconstrained edge (half outside)
    o.line_width_px = 0;
    CHECK(render_overlay(make_view_u8(photo.data(), 20, 20, 1), m, o, out).code == StatusCode::invalid_argument);
    o.line_width_px = 1;
    o.opacity = 2;
    CHECK(render_overlay(make_view_u8(photo.data(), 20, 20, 1), m, o, out).code == StatusCode::invalid_argument);
}

TEST_CASE("render: labels take the largest face, ties to the lower index", "[render]") {
    Coverage c;
    REQUIRE(compute_coverage(diagonal_mesh(1, 1), 1, 1, {}, c).ok());
    std::vector<std::uint32_t> labels;
    REQUIRE(compute_labels(c, labels).ok());
    CHECK(labels == std::vector<std::uint32_t>{0});
    PolygonMesh m{{{0, 0}, {1.25, 0}, {3, 0}, {3, 2}, {1.75, 2}, {0, 2}}, {{0, 1, 4, 5}, {1, 2, 3, 4}}, {}};
    REQUIRE(compute_coverage(m, 3, 2, {}, c).ok());
    REQUIRE(compute_labels(c, labels).ok());
    CHECK(labels == std::vector<std::uint32_t>{0, 1, 1, 0, 0, 1});
    std::string csv;
    REQUIRE(labels_to_csv(labels, 3, 2, csv).ok());
    CHECK(csv == "0,1,1\n0,0,1\n");
    Image img;
    REQUIRE(labels_to_image(labels, 3, 2, img).ok());
    CHECK(img.type == SampleType::u16);
    CHECK(img.u16_data()[2] == 1);
    CHECK(labels_to_csv(labels, 2, 2, csv).code == StatusCode::invalid_argument);
    std::vector<std::uint32_t> big(6, 70000);
    CHECK(labels_to_image(big, 3, 2, img).code == StatusCode::limit_exceeded);
}

TEST_CASE("render: hostile input", "[render]") {
    const PolygonMesh m = diagonal_mesh(4, 4);
    Image img;
    CHECK(render_mesh(m, 4, 4, {1.0}, 1, 4, 4, {}, img).code == StatusCode::invalid_argument);
    CHECK(render_mesh(m, 4, 4, {1.0, 2.0}, 2, 4, 4, {}, img).code == StatusCode::invalid_argument);
    CHECK(render_mesh(m, 4, 4, {1.0, std::nan("")}, 1, 4, 4, {}, img).code == StatusCode::invalid_argument);
    CHECK(render_mesh(m, 4, 4, {1.0, 2.0}, 1, 0, 4, {}, img).code == StatusCode::invalid_argument);
    CHECK(render_mesh(m, 4, 4, {1.0, 2.0}, 1, 1 << 20, 1 << 20, {}, img).code == StatusCode::limit_exceeded);
    PolygonMesh gap = m;
    gap.faces.pop_back();
    CHECK(render_mesh(gap, 4, 4, {1.0}, 1, 8, 8, {}, img).code == StatusCode::invalid_argument);
    CHECK(img.empty());
    std::string svg;
    PolygonMesh badidx = m;
    badidx.faces[0][0] = 9;
    CHECK(render_svg(badidx, 4, 4, {1.0, 2.0}, 1, {}, svg).code == StatusCode::invalid_argument);
    Image out;
    CHECK(render_overlay(ImageView{}, m, {}, out).code == StatusCode::invalid_argument);
}
