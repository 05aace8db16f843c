// tests/support/voronoi_cells_image.hpp — a deterministic colour test image made of flat convex
// cells: the Voronoi diagram of seeded points, each cell one colour, rendered with exact-area
// anti-aliasing (polygon_pixel_areas, ccm/coverage.hpp) and Gaussian noise. Colours are drawn on
// a few luminance levels only, so that many neighbouring cells have the same gray value
// (isoluminant boundaries, invisible to LSD on the gray image; docs/lsd.md#colour-edges).
// Used by test_lsd_color and the colour-edge benchmark numbers in docs/lsd.md. Header-only.
// SPDX-License-Identifier: MIT
#pragma once

#include "support/rng.hpp"

#include "ccm/coverage.hpp"
#include "ccm/image.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ccm::testing {

struct VoronoiCellsOptions {
    std::int32_t width = 256;
    std::int32_t height = 192;
    int cells = 40;
    double noise_sigma = 2.0;  ///< per channel, gray levels
    std::uint64_t seed = 11;
    /// Luminance levels (BT.601 weights) the cells are drawn on, one chosen at random per cell.
    std::vector<double> luminances = {100.0, 135.0, 170.0};
};

struct VoronoiCellsImage {
    Image noisy;                     ///< RGB u8, the test input
    std::vector<double> clean;       ///< width × height × 3, the noise-free anti-aliased image
    std::vector<std::vector<Vec2>> cells;  ///< the cells' polygons (counter-clockwise)
    std::vector<double> colors;      ///< cells × 3
};

/// The cell of seed i: the image rectangle clipped by the half-plane of every bisector.
inline std::vector<Vec2> voronoi_cell_polygon(const std::vector<Vec2>& seeds, std::size_t i,
                                              double width, double height) {
    std::vector<Vec2> poly = {{0, 0}, {width, 0}, {width, height}, {0, height}};
    for (std::size_t j = 0; j < seeds.size() && !poly.empty(); ++j) {
        if (j == i) continue;
        // Keep points p with (p - mid) . (s_j - s_i) <= 0 (closer to s_i).
        const Vec2 n = seeds[j] - seeds[i];
        const Vec2 mid = 0.5 * (seeds[i] + seeds[j]);
        std::vector<Vec2> out;
        for (std::size_t k = 0; k < poly.size(); ++k) {
            const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
            const double da = dot(a - mid, n), db = dot(b - mid, n);
            if (da <= 0) out.push_back(a);
            if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (da / (da - db)) * (b - a));
        }
        poly.swap(out);
    }
    return poly;
}

/// A colour of luminance `lum` (0.299 R + 0.587 G + 0.114 B) with random red and blue.
inline void isoluminant_color(SplitMix64& rng, double lum, double* rgb) {
    for (;;) {
        const double r = rng.uniform(20.0, 235.0), b = rng.uniform(20.0, 235.0);
        const double g = (lum - 0.299 * r - 0.114 * b) / 0.587;
        if (g >= 20.0 && g <= 235.0) {
            rgb[0] = r, rgb[1] = g, rgb[2] = b;
            return;
        }
    }
}

inline VoronoiCellsImage make_voronoi_cells_image(const VoronoiCellsOptions& o = {}) {
    SplitMix64 rng(o.seed);
    VoronoiCellsImage out;
    std::vector<Vec2> seeds;
    for (int i = 0; i < o.cells; ++i) seeds.push_back({rng.uniform(0.0, o.width), rng.uniform(0.0, o.height)});
    out.colors.resize(static_cast<std::size_t>(o.cells) * 3);
    const std::size_t n = static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.height);
    out.clean.assign(n * 3, 0.0);
    std::vector<PixelArea> areas;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
        const double lum = o.luminances[rng.below(static_cast<std::uint32_t>(o.luminances.size()))];
        double* c = &out.colors[i * 3];
        isoluminant_color(rng, lum, c);
        out.cells.push_back(voronoi_cell_polygon(seeds, i, o.width, o.height));
        areas.clear();
        if (out.cells.back().size() < 3) continue;
        (void)polygon_pixel_areas(out.cells.back(), o.width, o.height, areas);
        for (const PixelArea& pa : areas)
            for (int k = 0; k < 3; ++k) out.clean[pa.pixel * 3 + static_cast<std::size_t>(k)] += pa.area * c[k];
    }
    (void)out.noisy.resize(o.width, o.height, 3, SampleType::u8);
    for (std::size_t i = 0; i < n * 3; ++i) {
        const double v = std::round(out.clean[i] + o.noise_sigma * rng.gaussian());
        out.noisy.bytes[i] = static_cast<std::uint8_t>(std::min(255.0, std::max(0.0, v)));
    }
    return out;
}

/// nRMS % of the noisy image against the clean one, over all channels: what the noise alone
/// costs a mesh that found every cell exactly (the noise floor).
inline double voronoi_cells_noise_floor(const VoronoiCellsImage& im) {
    double sum = 0;
    for (std::size_t i = 0; i < im.clean.size(); ++i) {
        const double d = static_cast<double>(im.noisy.bytes[i]) - im.clean[i];
        sum += d * d;
    }
    return 100.0 * std::sqrt(sum / static_cast<double>(im.clean.size())) / 255.0;
}

}  // namespace ccm::testing
