// merge/moment_raster.hpp — exact moments Σa, Σa·I_c, Σa·I_c² of a polygon over an image, where
// a = Area(pixel ∩ polygon) (the coverage of the CCM paper's Definition 1), for the error
// objective (ccm/error_mesh.hpp). The polygon is rasterised exactly (coverage/rasterize.cpp); whole
// interior runs of a row are summed from per-row prefix sums, so a polygon costs O(perimeter in
// pixels), not O(area). Private to src/merge.
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "coverage/coverage_internal.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ccm::merge_detail {

class MomentRaster {
public:
    /// `pixels`: width x height samples, `channels` (1 or 3) interleaved, 0..255.
    MomentRaster(const std::vector<float>& pixels, std::int32_t channels, std::int32_t width,
                 std::int32_t height);
    std::int32_t channels() const { return channels_; }
    std::size_t stride() const { return 1 + 2 * static_cast<std::size_t>(channels_); }
    /// Adds the moments of the simple polygon pts[0..n-1] (vertices inside the image, either
    /// orientation) to m[0 .. stride()).
    void add(const Vec2* pts, std::size_t n, double* m);

private:
    double sample(std::size_t pixel, std::int32_t c) const {
        return (*pixels_)[pixel * channels_ + c];
    }
    const std::vector<float>* pixels_;
    std::int32_t channels_, width_, height_;
    std::vector<double> prefix_;  // per row and channel: W + 1 sums of I, then W + 1 of I²
    raster::Scratch scratch_;
    std::vector<raster::Cell> cells_;
    std::vector<raster::Run> runs_;
};

}  // namespace ccm::merge_detail
