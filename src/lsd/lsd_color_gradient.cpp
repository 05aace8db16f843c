// lsd/lsd_color_gradient.cpp — LSD's gradient for colour input (LsdOptions::color_gradient;
// docs/lsd.md#colour-edges): the gradient of the colour structure tensor of S. Di Zenzo, "A note
// on the gradient of a multi-image", Computer Vision, Graphics and Image Processing 33, 1986,
// in place of the gradient of the gray image (IPOL 2012 LSD paper §2.2). Everything after the
// gradient (threshold §2.3, pseudo-ordering §2.5, region growing, rectangles, NFA) is LSD's own.
//
// Each channel is sub-sampled as the gray image would be (§2.1) and gets LSD's 2x2 gradient
// (gx_k, gy_k). Di Zenzo's tensor [[Σ gx², Σ gx gy], [Σ gx gy, Σ gy²]] gives the direction e in
// which the colour changes fastest (the eigenvector of its largest eigenvalue λ) and the rate
// sqrt(λ). The norm is sqrt(λ / 3) halved as LSD's is, i.e. the root mean square over the three
// channels of the derivative along e: an image with R = G = B gets exactly its gray gradient.
//
// Sign: e is defined up to its sign, but LSD's level-line angle is oriented (modulo 2π: region
// growing and the NFA count pixels within τ of the region's angle, so opposite polarities never
// join one region). The sign is chosen so that the channel changing most along e increases: the
// dominant channel's polarity, constant along an edge between two flat colours (it depends only
// on their difference), and the gray polarity when R = G = B. It can flip only where two channels
// change equally fast in opposite directions.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "lsd/lsd_internal.hpp"

#include <cmath>
#include <cstring>
#include <utility>

namespace ccm::lsd {

Status ColorScaledRows::init(const ImageView& image, const LsdOptions& o, std::int32_t out_w,
                             std::int32_t out_h) {
    const std::size_t bytes = sample_bytes(image.type);
    for (int k = 0; k < 3; ++k) {
        Image& ch = channel_[k];
        Status st = ch.resize(image.width, image.height, 1, image.type, o.limits);
        if (!st.ok()) return st;
        for (std::int32_t y = 0; y < image.height; ++y) {
            const std::uint8_t* src = image.row(y) + static_cast<std::size_t>(k) * bytes;
            std::uint8_t* dst = ch.bytes.data() + static_cast<std::size_t>(y) * image.width * bytes;
            for (std::int32_t x = 0; x < image.width; ++x)
                std::memcpy(dst + static_cast<std::size_t>(x) * bytes,
                            src + static_cast<std::size_t>(x) * image.channels * bytes, bytes);
        }
        st = rows_[k].init(ch.view(), o, out_w, out_h, buffers_[k]);
        if (!st.ok()) return st;
        rows_[k].prepare(caches_[k]);
    }
    return Status::success();
}

void ColorScaledRows::row(std::int32_t y, double* const out[3]) {
    for (int k = 0; k < 3; ++k) rows_[k].row(y, out[k], caches_[k]);
}

namespace {

// Di Zenzo's direction and norm at one pixel from the three channels' 2x2 gradients; sets the
// level-line direction `dir` (the gradient direction turned by 90°, as LSD's) and returns the
// norm.
double color_gradient_at(const double gx[3], const double gy[3], Dir& dir) {
    if (gx[0] == gx[1] && gx[0] == gx[2] && gy[0] == gy[1] && gy[0] == gy[2]) {
        // Equal channels (a gray pixel): the tensor's direction is their gradient and its norm
        // theirs; computed with lsd_gradient.cpp's formulas so that a gray image stored as RGB
        // gives LSD's gray segments bit for bit, not only up to rounding.
        const double norm = std::sqrt((gx[0] * gx[0] + gy[0] * gy[0]) / 4.0);
        const double inv = norm > 0.0 ? 1.0 / (2.0 * norm) : 0.0;
        dir = {-gy[0] * inv, gx[0] * inv};
        return norm;
    }
    double a = 0, b = 0, c = 0;
    for (int k = 0; k < 3; ++k) {
        a += gx[k] * gx[k];
        b += gy[k] * gy[k];
        c += gx[k] * gy[k];
    }
    const double lambda = 0.5 * (a + b + std::sqrt((a - b) * (a - b) + 4.0 * c * c));
    // Eigenvector of lambda: (c, lambda - a) or (lambda - b, c), the longer one (the other may
    // vanish when the tensor is diagonal).
    double ex = c, ey = lambda - a;
    if (std::fabs(lambda - b) > std::fabs(ey)) ex = lambda - b, ey = c;
    const double len = std::sqrt(ex * ex + ey * ey);
    if (len == 0.0) ex = 1.0, ey = 0.0;  // isotropic tensor: every direction is one
    else ex /= len, ey /= len;
    double dominant = 0.0;  // derivative along e of the channel that changes most
    for (int k = 0; k < 3; ++k) {
        const double along = gx[k] * ex + gy[k] * ey;
        if (std::fabs(along) > std::fabs(dominant)) dominant = along;
    }
    if (dominant < 0) ex = -ex, ey = -ey;
    dir = {-ey, ex};
    // |(gx, gy)| = 2 LSD norms for one channel; three channels sum in lambda.
    return std::sqrt(lambda / 12.0);
}

}  // namespace

void compute_color_gradient_and_order(ColorScaledRows& rows, std::int32_t w, std::int32_t h,
                                      double rho, int n_bins, Buffers& ws) {
    const std::size_t sw = static_cast<std::size_t>(w);
    const std::size_t n = sw * static_cast<std::size_t>(h);
    // Every element of the field is written below (the last column and row: undefined); the
    // marks are set in zeroed bytes.
    ws.color_dir.resize(n);
    ws.color_norm.resize(n);
    ws.used.assign(Marks::bytes_for(n), 0);
    const Marks marks(ws.used.data());
    std::vector<double> row_pair(6 * sw);
    double* r0[3] = {row_pair.data(), row_pair.data() + sw, row_pair.data() + 2 * sw};
    double* r1[3] = {row_pair.data() + 3 * sw, row_pair.data() + 4 * sw, row_pair.data() + 5 * sw};
    rows.row(0, r0);
    double max_grad = 0.0;
    std::size_t defined = 0;
    for (std::int32_t y = 0; y + 1 < h; ++y) {
        rows.row(y + 1, r1);
        const std::size_t at = static_cast<std::size_t>(y) * sw;
        for (std::int32_t x = 0; x + 1 < w; ++x) {
            double gx[3], gy[3];
            for (int k = 0; k < 3; ++k) {  // LSD's 2x2 mask, as gradient_at's
                const double d1 = r1[k][x + 1] - r0[k][x];
                const double d2 = r0[k][x + 1] - r1[k][x];
                gx[k] = d1 + d2;
                gy[k] = d1 - d2;
            }
            Dir d;
            const double norm = color_gradient_at(gx, gy, d);
            const bool def = norm > rho;
            ws.color_norm[at + x] = norm;
            ws.color_dir[at + x] = def ? d : Dir{0.0, 0.0};
            if (!def) marks.take(at + x);
            defined += def ? 1 : 0;
            max_grad = def && norm > max_grad ? norm : max_grad;
        }
        ws.color_dir[at + sw - 1] = {0.0, 0.0};  // the last column has no 2x2 square
        ws.color_norm[at + sw - 1] = 0.0;
        marks.take(at + sw - 1);
        std::swap(r0, r1);
    }
    const std::size_t last = static_cast<std::size_t>(h - 1) * sw;
    for (std::size_t x = 0; x < sw; ++x) {
        ws.color_dir[last + x] = {0.0, 0.0};
        ws.color_norm[last + x] = 0.0;
        marks.take(last + x);
    }
    Field f;
    f.used = marks;
    f.width = w;
    f.height = h;
    f.stored_dir = ws.color_dir.data();
    f.stored_norm = ws.color_norm.data();
    order_by_gradient(f, max_grad, defined, n_bins, ws);
}

}  // namespace ccm::lsd
