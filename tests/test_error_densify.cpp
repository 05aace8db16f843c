// tests/test_error_densify.cpp — the densification's clearance from G (error_steiner_points,
// ccm/error_mesh.hpp, docs/error-mesh.md): the candidate points do not depend on G, and G only
// removes those whose pixel centre lies within graph_clearance_px + 1/2 of a segment. So the
// points with G must be exactly the points without G less those close to a segment, on seeded
// random images and segment sets (long, short, axis-parallel, degenerate, partly outside).
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/error_mesh.hpp"
#include "ccm/image.hpp"
#include "support/rng.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace ccm;
using ccm::testing::SplitMix64;

namespace {

// The pixel of point p is within r + 1/2 of segment a-b (the same closest-point formula as the
// clearance test of error_densify.cpp).
bool near_segment(Vec2 p, Vec2 a, Vec2 b, double r, std::int32_t w, std::int32_t h) {
    const std::int32_t px = std::min(w - 1, static_cast<std::int32_t>(p.x));
    const std::int32_t py = std::min(h - 1, static_cast<std::int32_t>(p.y));
    const Vec2 c{px + 0.5, py + 0.5};
    const Vec2 d = b - a;
    const double len2 = dot(d, d);
    const double t = len2 > 0 ? std::clamp(dot(c - a, d) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + t * d - c;
    return dot(q, q) <= (r + 0.5) * (r + 0.5);
}

Vec2 random_end(SplitMix64& rng, Vec2 from, double w, double h) {
    const int kind = static_cast<int>(rng.uniform(0.0, 5.0));
    const double len = rng.uniform(0.0, 1.0) < 0.3 ? rng.uniform(0.0, 3.0) : rng.uniform(3.0, w);
    const double ang = rng.uniform(0.0, 6.283185307179586);
    if (kind == 0) return {from.x + len, from.y};  // horizontal
    if (kind == 1) return {from.x, from.y + len};  // vertical
    if (kind == 2) return from;                    // a point
    const Vec2 e{from.x + len * std::cos(ang), from.y + len * std::sin(ang)};
    return {std::clamp(e.x, -2.0, w + 2.0), std::clamp(e.y, -2.0, h + 2.0)};
}

}  // namespace

TEST_CASE("error_steiner_points drops exactly the points within the clearance of G", "[error_mesh]") {
    int checked = 0, dropped = 0;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        SplitMix64 rng(seed * 7919);
        const std::int32_t w = 40 + static_cast<std::int32_t>(rng.uniform(0.0, 60.0));
        const std::int32_t h = 30 + static_cast<std::int32_t>(rng.uniform(0.0, 60.0));
        std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h);
        for (std::int32_t y = 0; y < h; ++y)
            for (std::int32_t x = 0; x < w; ++x)
                pixels[static_cast<std::size_t>(y) * w + x] = static_cast<std::uint8_t>(
                    (x * 7 + y * 3) % 50 + (x > w / 2 ? 120 : 0) + static_cast<int>(rng.uniform(0.0, 30.0)));
        const ImageView gray = make_view_u8(pixels.data(), w, h, 1);
        ErrorMeshOptions options;
        options.graph_clearance_px = seed % 3 == 0 ? 0.0 : seed % 3 == 1 ? 1.5 : 2.75;
        Pslg graph;
        const int segments = 1 + static_cast<int>(rng.uniform(0.0, 12.0));
        for (int s = 0; s < segments; ++s) {
            const Vec2 a{rng.uniform(0.0, w), rng.uniform(0.0, h)};
            graph.vertices.push_back(a);
            graph.vertices.push_back(random_end(rng, a, w, h));
            const auto n = static_cast<std::uint32_t>(graph.vertices.size());
            graph.segments.push_back({n - 2, n - 1});
        }
        const std::size_t count = static_cast<std::size_t>(w) * h / 8;
        std::vector<Vec2> all, kept;
        REQUIRE(error_steiner_points(gray, Pslg{}, count, options, all));
        REQUIRE(error_steiner_points(gray, graph, count, options, kept));
        std::vector<Vec2> expected;
        for (const Vec2& p : all) {
            bool near = false;
            for (const auto& s : graph.segments)
                near = near || near_segment(p, graph.vertices[s[0]], graph.vertices[s[1]],
                                            options.graph_clearance_px, w, h);
            if (near) ++dropped;
            else expected.push_back(p);
        }
        REQUIRE(kept.size() == expected.size());
        for (std::size_t i = 0; i < kept.size(); ++i) {
            CHECK(kept[i].x == expected[i].x);
            CHECK(kept[i].y == expected[i].y);
        }
        checked += static_cast<int>(all.size());
    }
    CHECK(checked > 1000);  // the candidates are many
    CHECK(dropped > 100);   // and G removes a good share of them
}
