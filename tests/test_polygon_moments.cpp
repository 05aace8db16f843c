// tests/test_polygon_moments.cpp — PolygonMoments (ccm/coverage.hpp, src/coverage/moments.cpp)
// sums the coverage rasteriser's cells and runs (rasterize_polygon, coverage_internal.hpp) with
// per-row prefix sums, clipped to the image (coverage_internal.hpp's clip_to_rect when a polygon
// reaches outside), with a loop of its own for gray; its moments must be
// the very bits of a plain sum of those cells and runs in the same order: runs first, then cells. Checked on seeded random triangles, thin
// slivers, convex and non-convex polygons (coordinates free, or on pixel lines, halves and
// quarters), both orientations, partly outside the image, gray and RGB.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // the reference sums below round like the library's

#include "catch2/catch.hpp"

#include "ccm/coverage.hpp"
#include "ccm/predicates.hpp"
#include "coverage/coverage_internal.hpp"
#include "support/polygon_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace ccm;
using ccm::testing::SplitMix64;

namespace {

constexpr std::int32_t kW = 41, kH = 29;

// The moments summed plainly from rasterize_polygon's cells and runs.
struct ReferenceMoments {
    std::vector<float> samples;
    std::int32_t channels;
    std::vector<double> prefix;

    ReferenceMoments(std::vector<float> s, std::int32_t c) : samples(std::move(s)), channels(c) {
        const std::size_t row = 2 * static_cast<std::size_t>(c) * (kW + 1);
        prefix.assign(row * kH, 0.0);
        for (std::int32_t y = 0; y < kH; ++y) {
            for (std::int32_t ch = 0; ch < c; ++ch) {
                double* s1 = &prefix[y * row + 2 * ch * (kW + 1)];
                double* s2 = s1 + kW + 1;
                for (std::int32_t x = 0; x < kW; ++x) {
                    const double v = samples[(static_cast<std::size_t>(y) * kW + x) * c + ch];
                    s1[x + 1] = s1[x] + v;
                    s2[x + 1] = s2[x] + v * v;
                }
            }
        }
    }

    // The polygon as PolygonMoments rasterises it: clipped to the image when it reaches outside
    // (`clip` false: as given, for the values the clipping must keep).
    void add(std::vector<Vec2> pts, double* m, bool clip = true) const {
        if (clip && !raster::inside_rect(pts.data(), pts.size(), kW, kH)) {
            std::vector<Vec2> clipped, tmp;
            raster::clip_to_rect(pts.data(), pts.size(), kW, kH, clipped, tmp);
            pts.swap(clipped);
            if (pts.size() < 3) return;
        }
        const double sign = twice_signed_area(pts.data(), pts.size()) < 0 ? -1.0 : 1.0;
        raster::Scratch scratch;
        std::vector<raster::Cell> cells;
        std::vector<raster::Run> runs;
        raster::rasterize_polygon(pts.data(), pts.size(), scratch, cells, runs);
        const std::size_t row = 2 * static_cast<std::size_t>(channels) * (kW + 1);
        for (const raster::Run& r : runs) {
            if (r.y < 0 || r.y >= kH) continue;
            const std::int32_t x0 = std::max(r.x0, 0), x1 = std::min(r.x1, kW);
            if (x1 <= x0) continue;
            const double a = sign * r.winding;
            m[0] += a * (x1 - x0);
            for (std::int32_t c = 0; c < channels; ++c) {
                const double* s1 = &prefix[r.y * row + 2 * c * (kW + 1)];
                const double* s2 = s1 + kW + 1;
                m[1 + c] += a * (s1[x1] - s1[x0]);
                m[1 + channels + c] += a * (s2[x1] - s2[x0]);
            }
        }
        for (const raster::Cell& cell : cells) {
            if (cell.y < 0 || cell.y >= kH || cell.x < 0 || cell.x >= kW) continue;
            const double a = sign * cell.area;
            const std::size_t p = static_cast<std::size_t>(cell.y) * kW + cell.x;
            m[0] += a;
            for (std::int32_t c = 0; c < channels; ++c) {
                const double v = samples[p * channels + c];
                m[1 + c] += a * v;
                m[1 + channels + c] += a * v * v;
            }
        }
    }
};

Vec2 random_point(SplitMix64& rng, double snap) {
    Vec2 p{rng.uniform(-3.0, kW + 3.0), rng.uniform(-3.0, kH + 3.0)};
    if (snap > 0) p = {std::round(p.x / snap) * snap, std::round(p.y / snap) * snap};
    return p;
}

// Triangles, slivers, convex and star-shaped polygons; `snap` 0 (free), 1, 0.5 or 0.25.
std::vector<Vec2> random_polygon(SplitMix64& rng, int kind, double snap) {
    if (kind == 0) return {random_point(rng, snap), random_point(rng, snap), random_point(rng, snap)};
    if (kind == 1) {  // a sliver: the third point close to the first edge's middle
        const Vec2 a = random_point(rng, snap), b = random_point(rng, snap);
        const double t = rng.uniform(-0.05, 0.05);
        return {a, b, {0.5 * (a.x + b.x) + t * (b.y - a.y), 0.5 * (a.y + b.y) - t * (b.x - a.x)}};
    }
    const Vec2 c{rng.uniform(0.0, kW), rng.uniform(0.0, kH)};
    const int n = 3 + static_cast<int>(rng.uniform(0.0, 9.0));
    return ccm::testing::random_star_polygon(rng, c, 0.5, 12.0, n, kind == 2, snap);
}

// No two edges that do not share a corner cross or touch (orient2d's exact signs), to pick the
// random polygons whose signed area means something.
bool is_simple(const std::vector<Vec2>& p) {
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a corner
            const Vec2 a = p[i], b = p[(i + 1) % n], c = p[j], d = p[(j + 1) % n];
            if (orient2d(a, b, c) * orient2d(a, b, d) <= 0 && orient2d(c, d, a) * orient2d(c, d, b) <= 0) return false;
        }
    }
    return true;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("PolygonMoments gives rasterize_polygon's moments bit for bit", "[coverage]") {
    for (const std::int32_t channels : {1, 3}) {
        SplitMix64 rng(0x5eed0000u + static_cast<std::uint64_t>(channels));
        std::vector<float> samples(static_cast<std::size_t>(kW) * kH * channels);
        for (float& v : samples) v = static_cast<float>(std::floor(rng.uniform(0.0, 256.0)));
        samples[7] = 0.3f;  // a sample that is not an integer
        const ReferenceMoments ref(samples, channels);
        PolygonMoments moments;
        REQUIRE(moments.reset(samples, channels, kW, kH));
        const double snaps[] = {0.0, 1.0, 0.5, 0.25};
        int differing = 0, tested = 0, compared = 0;
        for (int i = 0; i < 4000; ++i) {
            std::vector<Vec2> poly = random_polygon(rng, i % 4, snaps[(i / 4) % 4]);
            if (i % 8 >= 4) std::reverse(poly.begin(), poly.end());
            std::vector<double> want(moments.stride(), 0.0), got(moments.stride(), 0.0);
            // Start from non-zero sums: add() adds to what is there.
            want[0] = got[0] = 1.0 / 3.0;
            ref.add(poly, want.data());
            moments.add(poly.data(), poly.size(), got.data());
            ++tested;
            if (!same_bits(want, got)) ++differing;
            // Clipping keeps the values: the unclipped polygon's cells outside count for nothing.
            // Only for simple polygons (add's precondition); some random stars cross themselves.
            if (!is_simple(poly)) continue;
            std::vector<double> unclipped(moments.stride(), 0.0);
            unclipped[0] = 1.0 / 3.0;
            ref.add(poly, unclipped.data(), false);
            ++compared;
            for (std::size_t k = 0; k < got.size(); ++k)
                CHECK(got[k] == Approx(unclipped[k]).epsilon(1e-9).margin(1e-9 * (1.0 + std::fabs(unclipped[k]))));
        }
        CHECK(tested == 4000);
        CHECK(differing == 0);
        CHECK(compared > 3000);  // most of them: every triangle and most stars
    }
}

TEST_CASE("PolygonMoments: far, infinite and NaN points end at once", "[coverage]") {
    // Such points used to loop for ever (NaN or infinite coordinates) or for hours (an edge
    // 1e9 pixels long crosses as many cells). Now far polygons are clipped to the image first,
    // and points polygon_pixel_areas refuses add nothing.
    std::vector<float> samples(static_cast<std::size_t>(kW) * kH, 2.0f);
    PolygonMoments moments;
    REQUIRE(moments.reset(samples, 1, kW, kH));
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    for (const double far : {1e9, -1e9, 2e9, 1e20, 1e300, inf, -inf, nan}) {
        INFO(far);
        const std::vector<Vec2> poly = {{1, 1}, {far, 2}, {3, 20}};
        std::vector<double> m(moments.stride(), 0.0);
        moments.add(poly.data(), poly.size(), m.data());
        std::vector<PixelArea> areas;
        const bool usable = polygon_pixel_areas(poly, kW, kH, areas).ok();
        CHECK(usable == (std::fabs(far) <= 1e9));  // the same points refused by both
        double area = 0.0;
        for (const PixelArea& a : areas) area += a.area;
        CHECK(m[0] == Approx(area).margin(1e-9));  // nothing when refused, the clipped area else
        CHECK(m[1] == Approx(2.0 * area).margin(1e-9));
        if (usable) CHECK(area > 1.0);
    }
}

TEST_CASE("PolygonMoments: a pixel-aligned square and a degenerate polygon", "[coverage]") {
    std::vector<float> samples(static_cast<std::size_t>(kW) * kH, 2.0f);
    PolygonMoments moments;
    REQUIRE(moments.reset(samples, 1, kW, kH));
    const std::vector<Vec2> square = {{3, 4}, {8, 4}, {8, 9}, {3, 9}};
    std::vector<double> m(3, 0.0);
    moments.add(square.data(), square.size(), m.data());
    CHECK(m[0] == 25.0);
    CHECK(m[1] == 50.0);
    CHECK(m[2] == 100.0);
    const std::vector<Vec2> flat = {{1, 2}, {5, 2}, {9, 2}};  // all edges horizontal
    std::vector<double> z(3, 0.0);
    moments.add(flat.data(), flat.size(), z.data());
    CHECK(z[0] == 0.0);
    CHECK(z[2] == 0.0);
}
