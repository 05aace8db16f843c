// merge/moment_raster.cpp — exact polygon moments over an image (moment_raster.hpp).
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "merge/moment_raster.hpp"

#include <algorithm>

namespace ccm::merge_detail {

MomentRaster::MomentRaster(const std::vector<float>& pixels, std::int32_t channels,
                           std::int32_t width, std::int32_t height)
    : pixels_(&pixels), channels_(channels), width_(width), height_(height) {
    const std::size_t row = 2 * static_cast<std::size_t>(channels) * (static_cast<std::size_t>(width) + 1);
    prefix_.assign(row * static_cast<std::size_t>(height), 0.0);
    for (std::int32_t y = 0; y < height; ++y) {
        for (std::int32_t c = 0; c < channels; ++c) {
            double* s1 = &prefix_[y * row + 2 * c * (width + 1)];
            double* s2 = s1 + width + 1;
            for (std::int32_t x = 0; x < width; ++x) {
                const double v = sample(static_cast<std::size_t>(y) * width + x, c);
                s1[x + 1] = s1[x] + v;
                s2[x + 1] = s2[x] + v * v;
            }
        }
    }
}

void MomentRaster::add(const Vec2* pts, std::size_t n, double* m) {
    if (n < 3) return;
    const double sign = twice_signed_area(pts, n) < 0 ? -1.0 : 1.0;
    cells_.clear();
    runs_.clear();
    raster::rasterize_polygon(pts, n, scratch_, cells_, runs_);
    const std::size_t row = 2 * static_cast<std::size_t>(channels_) * (static_cast<std::size_t>(width_) + 1);
    for (const raster::Run& r : runs_) {
        if (r.y < 0 || r.y >= height_) continue;
        const std::int32_t x0 = std::max(r.x0, 0), x1 = std::min(r.x1, width_);
        if (x1 <= x0) continue;
        const double a = sign * r.winding;
        m[0] += a * (x1 - x0);
        for (std::int32_t c = 0; c < channels_; ++c) {
            const double* s1 = &prefix_[r.y * row + 2 * c * (width_ + 1)];
            const double* s2 = s1 + width_ + 1;
            m[1 + c] += a * (s1[x1] - s1[x0]);
            m[1 + channels_ + c] += a * (s2[x1] - s2[x0]);
        }
    }
    for (const raster::Cell& cell : cells_) {
        if (cell.y < 0 || cell.y >= height_ || cell.x < 0 || cell.x >= width_) continue;
        const double a = sign * cell.area;
        const std::size_t p = static_cast<std::size_t>(cell.y) * width_ + cell.x;
        m[0] += a;
        for (std::int32_t c = 0; c < channels_; ++c) {
            const double v = sample(p, c);
            m[1 + c] += a * v;
            m[1 + channels_ + c] += a * v * v;
        }
    }
}

}  // namespace ccm::merge_detail
