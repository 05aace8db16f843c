// coverage/moments.cpp — exact polygon moments over an image (PolygonMoments, ccm/coverage.hpp):
// the exact rasterisation of compute_coverage (docs/coverage.md#signed-area-accumulation) with
// whole pixel runs summed from per-row prefix sums.
//
// The cells and runs are rasterize_polygon's (coverage_internal.hpp), the one rasteriser of ccm.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/coverage.hpp"
#include "coverage/coverage_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace ccm {

PolygonMoments::PolygonMoments() = default;
PolygonMoments::~PolygonMoments() = default;
PolygonMoments::PolygonMoments(PolygonMoments&&) noexcept = default;
PolygonMoments& PolygonMoments::operator=(PolygonMoments&&) noexcept = default;

Status PolygonMoments::reset(std::vector<float> samples, std::int32_t channels, std::int32_t width,
                             std::int32_t height) {
    samples_.clear();
    prefix_.clear();
    channels_ = width_ = height_ = 0;
    if (channels < 1 || channels > 4 || width < 1 || height < 1 ||
        samples.size() != static_cast<std::size_t>(channels) * static_cast<std::size_t>(width) *
                              static_cast<std::size_t>(height))
        return Status::error(StatusCode::invalid_argument,
                             "polygon moments: sample count does not match channels x width x height");
    for (const float v : samples)
        if (!std::isfinite(v))
            return Status::error(StatusCode::invalid_argument, "polygon moments: a sample is not finite");
    samples_ = std::move(samples);
    channels_ = channels;
    width_ = width;
    height_ = height;
    const std::size_t step = 2 * static_cast<std::size_t>(channels);  // doubles per prefix position
    const std::size_t row = step * (static_cast<std::size_t>(width) + 1);
    prefix_.assign(row * static_cast<std::size_t>(height), 0.0);
    for (std::int32_t y = 0; y < height; ++y) {
        for (std::int32_t c = 0; c < channels; ++c) {
            double* s = &prefix_[y * row + 2 * static_cast<std::size_t>(c)];  // ΣI at s[0], ΣI² at s[1]
            for (std::int32_t x = 0; x < width; ++x, s += step) {
                const double v = samples_[(static_cast<std::size_t>(y) * width + x) * channels + c];
                s[step] = s[0] + v;
                s[step + 1] = s[1] + v * v;
            }
        }
    }
    return Status::success();
}

void PolygonMoments::add_row_run(std::int32_t y, std::int32_t x0, std::int32_t x1, double weight,
                                 double* m) const {
    const std::size_t step = 2 * static_cast<std::size_t>(channels_);
    const std::size_t row = step * (static_cast<std::size_t>(width_) + 1);
    const double* s0 = &prefix_[y * row + step * static_cast<std::size_t>(x0)];
    const double* s1 = &prefix_[y * row + step * static_cast<std::size_t>(x1)];
    m[0] += weight * (x1 - x0);
    for (std::int32_t c = 0; c < channels_; ++c) {
        m[1 + c] += weight * (s1[2 * c] - s0[2 * c]);
        m[1 + channels_ + c] += weight * (s1[2 * c + 1] - s0[2 * c + 1]);
    }
}

void PolygonMoments::add(const Vec2* pts, std::size_t n, double* m, Workspace& workspace) const {
    if (n < 3 || channels_ == 0) return;
    // A point the rasteriser cannot take adds nothing (NaN or infinite coordinates never end its
    // row loop, and one edge 1e9 pixels long crosses as many cells). The polygon's cells and
    // runs are compute_coverage's exact rasterisation, clipped to the image where it reaches
    // outside (coverage_internal.hpp).
    if (!raster::points_usable(pts, n)) return;
    Workspace::Buffers& ws = Workspace::Buffers::of(workspace);
    double sign = 1.0;
    if (!ws.sweep(pts, n, width_, height_, sign)) return;
    const std::vector<raster::Cell>& cells = ws.cells;
    const std::vector<raster::Run>& runs = ws.runs;
    for (const raster::Run& r : runs) {
        if (r.y < 0 || r.y >= height_) continue;
        const std::int32_t x0 = std::max(r.x0, 0), x1 = std::min(r.x1, width_);
        if (x1 <= x0) continue;
        add_row_run(r.y, x0, x1, sign * r.winding, m);
    }
    // Unsigned comparisons reject negative and too large coordinates at once; the gray case
    // (one channel, the usual one) has its own loop. Same terms in the same order either way.
    const auto inside = [&](const raster::Cell& cell) {
        return static_cast<std::uint32_t>(cell.x) < static_cast<std::uint32_t>(width_) &&
               static_cast<std::uint32_t>(cell.y) < static_cast<std::uint32_t>(height_);
    };
    if (channels_ == 1) {
        double m0 = m[0], m1 = m[1], m2 = m[2];
        for (const raster::Cell& cell : cells) {
            if (!inside(cell)) continue;
            const double a = sign * cell.area;
            const double v = samples_[static_cast<std::size_t>(cell.y) * width_ + cell.x];
            m0 += a;
            m1 += a * v;
            m2 += a * v * v;
        }
        m[0] = m0, m[1] = m1, m[2] = m2;
        return;
    }
    for (const raster::Cell& cell : cells) {
        if (!inside(cell)) continue;
        const double a = sign * cell.area;
        const std::size_t p = static_cast<std::size_t>(cell.y) * width_ + cell.x;
        m[0] += a;
        for (std::int32_t c = 0; c < channels_; ++c) {
            const double v = samples_[p * channels_ + c];
            m[1 + c] += a * v;
            m[1 + channels_ + c] += a * v * v;
        }
    }
}

}  // namespace ccm
