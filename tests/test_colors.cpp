// tests/test_colors.cpp — least-squares colours and nRMS (colors.hpp): exact reconstruction of
// piecewise-constant images and of a blend along a diagonal edge, optimality on random images,
// gray vs RGB convention, tiny faces, hostile input.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/colors.hpp"
#include "support/coverage_image.hpp"
#include "support/polygon_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace ccm;
using ccm::testing::GridFaces;
using ccm::testing::SplitMix64;
using ccm::testing::image_of_coverage;

TEST_CASE("colors: piecewise-constant image on a pixel-aligned mesh has RE = 0", "[colors]") {
    const PolygonMesh m = ccm::testing::jittered_grid(30, 20, 5, 4, 0.0, 1, GridFaces::quads);
    Coverage c;
    REQUIRE(compute_coverage(m, 30, 20, {}, c).ok());
    std::vector<std::uint8_t> img(600);
    for (std::size_t p = 0; p < img.size(); ++p) img[p] = static_cast<std::uint8_t>(11 * c.at(p).faces[0] + 3);  // every pixel whole
    ColorFit fit;
    REQUIRE(fit_colors(c, make_view_u8(img.data(), 30, 20, 1), {}, fit).ok());
    CHECK(fit.re == 0.0);
    CHECK(fit.nrms == 0.0);
    CHECK(fit.re_mean == 0.0);
    CHECK(fit.converged);
    for (std::size_t j = 0; j < m.faces.size(); ++j) CHECK(fit.colors[j] == 11.0 * j + 3);
    CHECK(fit.samples == 600u);
}

TEST_CASE("colors: a blend along a diagonal edge is reconstructed by its two faces", "[colors]") {
    const int w = 37, h = 23;
    PolygonMesh m{{{0, 0}, {w, 0}, {w, h}, {0, h}}, {{0, 1, 3}, {1, 2, 3}}, {}};
    Coverage c;
    REQUIRE(compute_coverage(m, w, h, {}, c).ok());
    const std::vector<double> truth{40.0, 200.0};
    const std::vector<float> img = image_of_coverage(c, truth);
    FitOptions opt;
    opt.regularization = 0;
    ColorFit fit;
    REQUIRE(fit_colors(c, make_view_f32(img.data(), w, h, 1), opt, fit).ok());
    CHECK(fit.colors[0] == Approx(40.0).margin(1e-4));
    CHECK(fit.colors[1] == Approx(200.0).margin(1e-4));
    CHECK(fit.nrms < 1e-5);            // float rounding of the synthetic image only
    CHECK(fit.nrms_mean > 100 * fit.nrms);  // the means blur across the edge
    // With the default regularisation the answer moves by ~1e-9 relative only.
    ColorFit reg;
    REQUIRE(fit_colors(c, make_view_f32(img.data(), w, h, 1), {}, reg).ok());
    CHECK(reg.colors[0] == Approx(40.0).margin(1e-4));
    CHECK(reg.colors[1] == Approx(200.0).margin(1e-4));
}

TEST_CASE("colors: random meshes reconstruct synthetic images exactly", "[colors]") {
    const GridFaces kinds[] = {GridFaces::quads, GridFaces::triangles, GridFaces::hexagons, GridFaces::mixed};
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        SplitMix64 rng(seed * 101);
        const int w = 40 + static_cast<int>(seed) * 3, h = 30 + static_cast<int>(seed);
        const PolygonMesh m = ccm::testing::jittered_grid(w, h, 4 + static_cast<int>(seed % 5), 3 + static_cast<int>(seed % 4),
                                                          0.24, seed, kinds[seed % 4], seed % 3 == 0 ? 0.5 : 0.0);
        Coverage c;
        REQUIRE(compute_coverage(m, w, h, {}, c).ok());
        std::vector<double> truth(m.faces.size());
        for (double& t : truth) t = rng.uniform(0, 255);
        const std::vector<float> img = image_of_coverage(c, truth);
        ColorFit fit;
        REQUIRE(fit_colors(c, make_view_f32(img.data(), w, h, 1), {}, fit).ok());
        CHECK(fit.converged);
        CHECK(fit.nrms < 1e-5);
        for (std::size_t j = 0; j < truth.size(); ++j) CHECK(fit.colors[j] == Approx(truth[j]).margin(1e-3));
        double area = 0;
        for (std::size_t j = 0; j < truth.size(); ++j) {
            CHECK(fit.face_areas[j] == Approx(ccm::testing::shoelace_area(ccm::testing::face_points(m, j))).margin(1e-9));
            area += fit.face_areas[j];
        }
        CHECK(area == Approx(w * h).margin(1e-9));
    }
}

TEST_CASE("colors: least squares is optimal and beats the means on noise", "[colors]") {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        SplitMix64 rng(seed);
        const int w = 48, h = 36;
        const PolygonMesh m = ccm::testing::jittered_grid(w, h, 9, 7, 0.24, seed, GridFaces::triangles);
        Coverage c;
        REQUIRE(compute_coverage(m, w, h, {}, c).ok());
        std::vector<std::uint8_t> img(static_cast<std::size_t>(w) * h);
        for (auto& v : img) v = static_cast<std::uint8_t>(rng.below(256));
        const ImageView view = make_view_u8(img.data(), w, h, 1);
        ColorFit fit;
        REQUIRE(fit_colors(c, view, {}, fit).ok());
        CHECK(fit.converged);
        CHECK(fit.re <= fit.re_mean);
        CHECK(fit.nrms == Approx(100.0 * std::sqrt(fit.re / (w * h)) / 255.0));
        for (int t = 0; t < 5; ++t) {
            std::vector<double> other = fit.colors;
            other[rng.below(static_cast<std::uint32_t>(other.size()))] += (t % 2 ? 0.5 : -0.5);
            double re = 0;
            REQUIRE(reconstruction_error(c, view, other, 1, re).ok());
            CHECK(re >= fit.re);
        }
    }
}

TEST_CASE("colors: RGB copies of a gray image give the same nRMS", "[colors]") {
    SplitMix64 rng(5);
    const int w = 32, h = 24;
    const PolygonMesh m = ccm::testing::jittered_grid(w, h, 5, 4, 0.2, 5, GridFaces::mixed);
    Coverage c;
    REQUIRE(compute_coverage(m, w, h, {}, c).ok());
    std::vector<std::uint8_t> gray(static_cast<std::size_t>(w) * h), rgb(gray.size() * 3);
    std::vector<std::uint16_t> g16(gray.size());
    for (std::size_t p = 0; p < gray.size(); ++p) {
        gray[p] = static_cast<std::uint8_t>(rng.below(256));
        rgb[3 * p] = rgb[3 * p + 1] = rgb[3 * p + 2] = gray[p];
        g16[p] = static_cast<std::uint16_t>(gray[p] * 257);
    }
    ColorFit fg, fc, f16;
    REQUIRE(fit_colors(c, make_view_u8(gray.data(), w, h, 1), {}, fg).ok());
    REQUIRE(fit_colors(c, make_view_u8(rgb.data(), w, h, 3), {}, fc).ok());
    ImageView v16{g16.data(), w, h, 1, static_cast<std::ptrdiff_t>(w * 2), SampleType::u16};
    REQUIRE(fit_colors(c, v16, {}, f16).ok());
    CHECK(fc.channels == 3);
    CHECK(fc.samples == 3 * gray.size());
    CHECK(fc.nrms == Approx(fg.nrms).epsilon(1e-9));
    CHECK(fc.nrms_mean == Approx(fg.nrms_mean).epsilon(1e-9));
    CHECK(f16.nrms == Approx(fg.nrms).epsilon(1e-9));
    for (std::size_t j = 0; j < m.faces.size(); ++j) CHECK(fc.colors[3 * j + 1] == Approx(fg.colors[j]));
    ColorFit again;  // deterministic: the same bits twice
    REQUIRE(fit_colors(c, make_view_u8(rgb.data(), w, h, 3), {}, again).ok());
    CHECK(again.colors == fc.colors);
    CHECK(again.re == fc.re);
}

TEST_CASE("colors: faces inside one pixel do not make the system singular", "[colors]") {
    // Pixel (0, 0) of a 4x1 image is cut into three triangles; faces 0 and 1 touch no other
    // pixel (their columns of A are proportional), plus a tiny sliver face.
    PolygonMesh m{{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {4, 0}, {4, 1}, {1, 1e-9}},
                  {{0, 6, 2}, {0, 2, 3}, {0, 1, 6}, {1, 4, 5, 2, 6}}, {}};
    Coverage c;
    const Status cst = compute_coverage(m, 4, 1, {}, c);
    INFO(cst.message);
    REQUIRE(cst.ok());
    const std::uint8_t img[4] = {100, 10, 20, 30};
    ColorFit fit;
    REQUIRE(fit_colors(c, make_view_u8(img, 4, 1, 1), {}, fit).ok());
    for (double v : fit.colors) CHECK(std::isfinite(v));
    CHECK(fit.colors[0] == Approx(fit.mean_colors[0]).margin(1e-3));
    CHECK(fit.re <= fit.re_mean + 1e-9);
}

// A fan of n triangles from a point inside pixel (cx, cy) to the image border: that pixel has
// all n faces, the spokes' pixels two or three. Corners are fan points, so the faces tile.
PolygonMesh border_fan(int w, int h, Vec2 centre, int n, SplitMix64& rng) {
    std::vector<double> t;  // positions along the border, 0 .. 2(w + h), corners included
    for (double c : {0.0, double(w), double(w + h), double(2 * w + h)}) t.push_back(c);
    while (static_cast<int>(t.size()) < n) t.push_back(rng.uniform(0, 2.0 * (w + h)));
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    PolygonMesh m;
    m.vertices.push_back(centre);
    for (double s : t) {
        if (s <= w) m.vertices.push_back({s, 0});
        else if (s <= w + h) m.vertices.push_back({double(w), s - w});
        else if (s <= 2 * w + h) m.vertices.push_back({w - (s - w - h), double(h)});
        else m.vertices.push_back({0, h - (s - 2 * w - h)});
    }
    const std::uint32_t k = static_cast<std::uint32_t>(t.size());
    for (std::uint32_t i = 0; i < k; ++i) m.faces.push_back({0, 1 + i, 1 + (i + 1) % k});
    return m;
}

TEST_CASE("colors: the fit solves the normal equations where many faces share pixels", "[colors]") {
    // The normal matrix is assembled from the coverage's pixel lists; here the gradient of the
    // fitted objective is summed again from the coverage directly, pixel by pixel: it must
    // vanish. A matrix entry added to the wrong pair of faces leaves it far from zero.
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        SplitMix64 rng(seed * 7919);
        const int w = 6 + static_cast<int>(seed % 7), h = 5 + static_cast<int>(seed % 5);
        const Vec2 centre{rng.uniform(1, w - 1), rng.uniform(1, h - 1)};
        const int n = 4 + static_cast<int>(rng.below(90));
        const PolygonMesh m = border_fan(w, h, centre, n, rng);
        Coverage c;
        const Status cst = compute_coverage(m, w, h, {}, c);
        INFO("seed " << seed << ": " << cst.message);
        REQUIRE(cst.ok());
        std::vector<std::uint8_t> img(static_cast<std::size_t>(w) * h);
        for (auto& v : img) v = static_cast<std::uint8_t>(rng.below(256));
        FitOptions opt;
        opt.regularization = 1e-3;  // slivers inside one pixel: keep the system well conditioned
        ColorFit fit;
        REQUIRE(fit_colors(c, make_view_u8(img.data(), w, h, 1), opt, fit).ok());
        REQUIRE(fit.converged);
        // g = Aᵀ(A x − I) + λ diag(area)(x − mean), the gradient of RE + λ Σ area (x − mean)²
        // over 2; the solver stops at ‖g‖ ≤ tol ‖(1 + λ) Aᵀ I‖.
        std::vector<double> g(m.faces.size(), 0.0), atb(m.faces.size(), 0.0);
        for (std::size_t p = 0; p < img.size(); ++p) {
            const PixelCoverage pc = c.at(p);
            double r = -double(img[p]);
            for (std::uint32_t e = 0; e < pc.count; ++e) r += pc.areas[e] * fit.colors[pc.faces[e]];
            for (std::uint32_t e = 0; e < pc.count; ++e) {
                g[pc.faces[e]] += pc.areas[e] * r;
                atb[pc.faces[e]] += pc.areas[e] * img[p];
            }
        }
        double g2 = 0, b2 = 0;
        for (std::size_t j = 0; j < g.size(); ++j) {
            g[j] += opt.regularization * fit.face_areas[j] * (fit.colors[j] - fit.mean_colors[j]);
            g2 += g[j] * g[j];
            b2 += atb[j] * atb[j];
        }
        CHECK(std::sqrt(g2) <= 1e-8 * std::sqrt(b2));
        std::size_t shared = 0;  // the pixel of the fan's centre lists every face
        for (std::size_t p = 0; p < img.size(); ++p) shared = std::max<std::size_t>(shared, c.at(p).count);
        CHECK(shared == m.faces.size());
    }
}

TEST_CASE("colors: hostile input", "[colors]") {
    const PolygonMesh m = ccm::testing::jittered_grid(8, 6, 2, 2, 0.2, 1, GridFaces::quads);
    Coverage c;
    REQUIRE(compute_coverage(m, 8, 6, {}, c).ok());
    std::vector<float> img(48, 1.0f);
    ColorFit fit;
    CHECK(fit_colors(c, make_view_f32(img.data(), 8, 5, 1), {}, fit).code == StatusCode::invalid_argument);
    img[7] = std::numeric_limits<float>::quiet_NaN();
    const Status st = fit_colors(c, make_view_f32(img.data(), 8, 6, 1), {}, fit);
    CHECK(st.code == StatusCode::invalid_argument);
    CHECK(st.message.find("NaN") != std::string::npos);
    CHECK(fit_colors(Coverage{}, make_view_f32(img.data(), 8, 6, 1), {}, fit).code == StatusCode::invalid_argument);
    CHECK(fit_colors(c, ImageView{}, {}, fit).code == StatusCode::invalid_argument);
    FitOptions bad;
    bad.regularization = -1;
    img[7] = 0;
    CHECK(fit_colors(c, make_view_f32(img.data(), 8, 6, 1), bad, fit).code == StatusCode::invalid_argument);
    double re = 0;
    CHECK(reconstruction_error(c, make_view_f32(img.data(), 8, 6, 1), {1.0, 2.0}, 1, re).code ==
          StatusCode::invalid_argument);
}
