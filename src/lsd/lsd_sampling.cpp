// lsd/lsd_sampling.cpp — LSD's input stage: the gray image as doubles, and the Gaussian
// sub-sampling that precedes the gradient (IPOL 2012 LSD paper §2.1: scale 0.8 with
// sigma = 0.6 / 0.8 removes the staircase aliasing of straight edges; docs/lsd.md#sub-sampling).
//
// Speed and memory: the kernel of each output sample depends only on its position, so the
// weights and the mirrored source indices of every output column and row are computed once
// (2 * (w' + h') kernels instead of one per output pixel). The scaled image is produced row by
// row, in bands of rows (one thread each): horizontally filtered input rows sit in a small
// direct-mapped cache per thread (more slots than taps, so one output row's taps never evict
// each other and each input row is filtered once per band), and the vertical pass runs along
// whole rows. The sums are taken in the same order as a per-pixel evaluation would (taps in
// increasing order, starting from 0), so the result does not depend on this organisation.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "lsd/lsd_internal.hpp"

#include <cmath>
#include <cstring>
#include <string>

namespace ccm::lsd {

namespace {

// Source index for tap position j on an axis of length n: symmetric extension with period 2n,
// as LSD's sampler does (docs/lsd.md#sub-sampling).
std::int32_t mirror(std::int64_t j, std::int64_t n) {
    const std::int64_t period = 2 * n;
    j %= period;
    if (j < 0) j += period;
    if (j >= n) j = period - 1 - j;
    return static_cast<std::int32_t>(j);
}

void make_plan(std::int32_t in_size, std::int32_t out_size, double scale, double sigma,
               SamplingPlan& plan) {
    // Half-width: the kernel is cut where it falls below 10^-3 of its peak
    // (h = ceil(sigma * sqrt(2 * 3 * ln 10))), 7 taps for sigma = 0.75.
    const int h = static_cast<int>(std::ceil(sigma * std::sqrt(2.0 * 3.0 * std::log(10.0))));
    const int taps = 1 + 2 * h;
    plan.taps = taps;
    const std::size_t total = static_cast<std::size_t>(out_size) * static_cast<std::size_t>(taps);
    plan.index.resize(total);
    plan.weight.resize(total);
    plan.first.resize(static_cast<std::size_t>(out_size));
    for (std::int32_t x = 0; x < out_size; ++x) {
        // LSD maps output x to input x / scale in centre-origin coordinates; kept to match it.
        const double xx = static_cast<double>(x) / scale;
        const double xc = std::floor(xx + 0.5);
        const double mean = static_cast<double>(h) + xx - xc;
        std::int32_t* idx = plan.index.data() + static_cast<std::size_t>(x) * taps;
        double* wgt = plan.weight.data() + static_cast<std::size_t>(x) * taps;
        double sum = 0.0;
        for (int i = 0; i < taps; ++i) {
            const double val = (static_cast<double>(i) - mean) / sigma;
            wgt[i] = std::exp(-0.5 * val * val);
            sum += wgt[i];
        }
        for (int i = 0; i < taps; ++i) wgt[i] /= sum;
        const std::int64_t first = static_cast<std::int64_t>(xc) - h;
        for (int i = 0; i < taps; ++i) idx[i] = mirror(first + i, in_size);
        plan.first[static_cast<std::size_t>(x)] =
            first >= 0 && first + taps <= in_size ? static_cast<std::int32_t>(first) : -1;
    }
}

// The horizontal pass for one row. T > 0: the tap count as a constant (the default options'
// 7), so the inner loop unrolls; T = 0: any count.
template <int T>
void filter_row(const double* src, const SamplingPlan& plan, std::int32_t out_w, double* dst) {
    const int taps = T > 0 ? T : plan.taps;
    const std::int32_t* idx = plan.index.data();
    const double* wgt = plan.weight.data();
    const std::int32_t* first = plan.first.data();
    for (std::int32_t x = 0; x < out_w; ++x, idx += taps, wgt += taps) {
        double sum = 0.0;
        if (first[x] >= 0) {
            const double* s = src + first[x];
            for (int i = 0; i < taps; ++i) sum += s[i] * wgt[i];
        } else {
            for (int i = 0; i < taps; ++i) sum += src[idx[i]] * wgt[i];
        }
        dst[x] = sum;
    }
}

// The vertical pass for one output row: out[x] = sum_i rows[i][x] * wgt[i], the terms in tap
// order from 0 (as a per-pixel evaluation), accumulated in a register; T as in filter_row.
template <int T>
void vertical_taps(const double* const* rows, const double* wgt, int ty, std::int32_t out_w,
                   double* out) {
    const int taps = T > 0 ? T : ty;
    for (std::int32_t x = 0; x < out_w; ++x) {
        double sum = 0.0;
        for (int i = 0; i < taps; ++i) sum += rows[i][x] * wgt[i];
        out[x] = sum;
    }
}

template <typename T>
void convert_row(const ImageView& v, std::int32_t y, double gain, double* out) {
    const std::uint8_t* row = v.row(y);
    const std::size_t step = static_cast<std::size_t>(v.channels) * sizeof(T);
    for (std::int32_t x = 0; x < v.width; ++x) {
        T s;
        std::memcpy(&s, row + static_cast<std::size_t>(x) * step, sizeof(T));
        out[x] = static_cast<double>(s) * gain;
    }
}

Status check_finite(const ImageView& v) {
    const std::size_t count =
        static_cast<std::size_t>(v.width) * static_cast<std::size_t>(v.channels);
    for (std::int32_t y = 0; y < v.height; ++y) {
        const std::uint8_t* row = v.row(y);
        for (std::size_t i = 0; i < count; ++i) {
            float s;
            std::memcpy(&s, row + i * sizeof(float), sizeof(float));
            if (!std::isfinite(s))
                return Status::error(StatusCode::invalid_argument,
                                     "image: sample " + std::to_string(i % v.channels) +
                                         " of pixel (" + std::to_string(i / v.channels) + ", " +
                                         std::to_string(y) + ") is not finite");
        }
    }
    return Status::success();
}

}  // namespace

Status ScaledRows::init(const ImageView& image, const LsdOptions& o, std::int32_t out_w,
                        std::int32_t out_h, Buffers& ws) {
    ws_ = &ws;
    out_w_ = out_w;
    resample_ = o.scale != 1.0;
    if (image.type == SampleType::f32) {
        Status st = check_finite(image);
        if (!st.ok()) return st;
    }
    src_ = image;
    if (image.channels >= 3) {
        // Colour: the library's one gray conversion, so `ccm lsd` on a PNG sees exactly the PGM
        // that ccm convert (and LSD 1.6's reference data) would produce.
        ws.gray_image.resize(1);
        Status st = to_gray(image, ws.gray_image[0]);
        if (!st.ok()) return st;
        src_ = ws.gray_image[0].view();
    }
    if (!resample_) return Status::success();

    const double sigma = o.scale < 1.0 ? o.sigma_scale / o.scale : o.sigma_scale;
    make_plan(image.width, out_w, o.scale, sigma, ws.plan_x);
    make_plan(image.height, out_h, o.scale, sigma, ws.plan_y);
    slots_ = 4;
    while (slots_ < ws.plan_y.taps + 2) slots_ *= 2;
    return Status::success();
}

void ScaledRows::prepare(RowCache& cache) const {
    cache.src_row.resize(static_cast<std::size_t>(src_.width));
    if (!resample_) return;
    cache.rows.resize(static_cast<std::size_t>(slots_) * static_cast<std::size_t>(out_w_));
    cache.tag.assign(static_cast<std::size_t>(slots_), -1);
    cache.tap_rows.assign(static_cast<std::size_t>(ws_->plan_y.taps), nullptr);
}

void ScaledRows::input_row(std::int32_t y, double* out) const {
    switch (src_.type) {
        case SampleType::u8:
            convert_row<std::uint8_t>(src_, y, 1.0, out);
            break;
        // A 16-bit image is read on the 8-bit scale, so that LSD's quantisation bound (quant,
        // in 8-bit gray levels) keeps its meaning.
        case SampleType::u16:
            convert_row<std::uint16_t>(src_, y, 1.0 / 257.0, out);
            break;
        case SampleType::f32:
            convert_row<float>(src_, y, 1.0, out);
            break;
    }
}

const double* ScaledRows::filtered_row(std::int64_t y, RowCache& cache) const {
    const std::size_t slot = static_cast<std::size_t>(y & (slots_ - 1));
    double* dst = cache.rows.data() + slot * static_cast<std::size_t>(out_w_);
    if (cache.tag[slot] == y) return dst;
    cache.tag[slot] = y;
    double* src = cache.src_row.data();
    input_row(static_cast<std::int32_t>(y), src);
    if (ws_->plan_x.taps == 7)
        filter_row<7>(src, ws_->plan_x, out_w_, dst);
    else
        filter_row<0>(src, ws_->plan_x, out_w_, dst);
    return dst;
}

void ScaledRows::row(std::int32_t y, double* out, RowCache& cache) const {
    if (!resample_) {
        input_row(y, out);
        return;
    }
    const int ty = ws_->plan_y.taps;
    const std::int32_t* idx = ws_->plan_y.index.data() + static_cast<std::size_t>(y) * ty;
    const double* wgt = ws_->plan_y.weight.data() + static_cast<std::size_t>(y) * ty;
    // Make sure every tap's row is in the cache first (distinct rows of one window never share
    // a slot), then sum.
    const double** taps = cache.tap_rows.data();
    for (int i = 0; i < ty; ++i) taps[i] = filtered_row(idx[i], cache);
    if (ty == 7)
        vertical_taps<7>(taps, wgt, ty, out_w_, out);
    else
        vertical_taps<0>(taps, wgt, ty, out_w_, out);
}

}  // namespace ccm::lsd
