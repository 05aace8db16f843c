// lsd/lsd_gradient.cpp — gradient, level-line field and pseudo-ordering of LSD (IPOL 2012 LSD
// paper §2.2 "Gradient computation", §2.3 "Gradient threshold", §2.5 "Pseudo-ordering";
// docs/lsd.md#gradient-and-pseudo-ordering).
//
// The 2x2 mask makes the gradient of pixel (x, y) depend only on the four pixels of the square
// it starts, so neighbouring level-line angles are computed from disjoint data where possible
// (less dependence, which is why the paper chose it). Pixels whose gradient norm is at most
// rho = quant / sin(tau) cannot have a trustworthy angle: their direction is (0, 0) and their
// `used` mark 2, so region growing never looks at them again.
//
// The pseudo-ordering is a counting sort into n_bins bins of equal width in [0, max norm], read
// from the largest bin down; inside a bin, pixels stay in x-major order (x outer, y inner),
// which is the order LSD 1.6's outputs depend on. Only pixels with a defined angle are listed:
// the others would be skipped as seeds anyway, so leaving them out changes nothing else.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "lsd/lsd_internal.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ccm::lsd {

void compute_gradient_and_order(ScaledRows& rows, std::int32_t w, std::int32_t h, double rho,
                                int n_bins, Buffers& ws) {
    const std::size_t sw = static_cast<std::size_t>(w);
    const std::size_t n = sw * static_cast<std::size_t>(h);
    // Every element is written below, so a reused workspace needs no clearing pass.
    ws.dir.resize(n);
    ws.modgrad.resize(n);
    ws.used.resize(n);
    ws.order.clear();
    ws.rows.resize(2 * sw);
    double* r0 = ws.rows.data();
    double* r1 = r0 + sw;
    rows.row(0, r0);

    Dir* dir = ws.dir.data();
    double* modgrad = ws.modgrad.data();
    std::uint8_t* used = ws.used.data();
    double max_grad = 0.0;
    std::size_t defined = 0;
    for (std::int32_t y = 0; y + 1 < h; ++y) {
        rows.row(y + 1, r1);
        Dir* dr = dir + static_cast<std::size_t>(y) * sw;
        double* mod = modgrad + static_cast<std::size_t>(y) * sw;
        std::uint8_t* us = used + static_cast<std::size_t>(y) * sw;
        for (std::int32_t x = 0; x + 1 < w; ++x) {
            // A = r0[x], B = r0[x+1], C = r1[x], D = r1[x+1]:
            // gx = (B + D) - (A + C), gy = (C + D) - (A + B), via the two diagonals.
            const double d1 = r1[x + 1] - r0[x];
            const double d2 = r0[x + 1] - r1[x];
            const double gx = d1 + d2;
            const double gy = d1 - d2;
            const double norm = std::sqrt((gx * gx + gy * gy) / 4.0);
            mod[x] = norm;
            // Branch-free (the test is unpredictable on textures): an undefined pixel gets the
            // direction (0, 0) and the mark 2.
            const bool def = norm > rho;
            // The level line is the gradient turned by 90 degrees, angle atan2(gx, -gy); its
            // orientation keeps the light/dark polarity. |(gx, gy)| = 2 norm exactly.
            const double inv = def ? 1.0 / (2.0 * norm) : 0.0;
            dr[x] = {-gy * inv, gx * inv};
            us[x] = def ? 0 : 2;
            defined += def ? 1 : 0;
            max_grad = def && norm > max_grad ? norm : max_grad;
        }
        // The last column has no 2x2 square.
        dr[w - 1] = {0.0, 0.0};
        mod[w - 1] = 0.0;
        us[w - 1] = 2;
        std::swap(r0, r1);
    }
    {
        const std::size_t last = static_cast<std::size_t>(h - 1) * sw;
        for (std::size_t x = 0; x < sw; ++x) {
            dir[last + x] = {0.0, 0.0};
            modgrad[last + x] = 0.0;
            used[last + x] = 2;
        }
    }
    if (defined == 0) return;

    const std::size_t bins = static_cast<std::size_t>(n_bins);
    const double nb = static_cast<double>(n_bins);
    if (bins > 65536) {
        // Very many bins (an unusual option value): a comparison sort on (bin from the top, x,
        // y) gives the same order without a table of n_bins counters.
        std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
        keyed.reserve(defined);
        for (std::int32_t x = 0; x + 1 < w; ++x) {
            for (std::int32_t y = 0; y + 1 < h; ++y) {
                const std::size_t i =
                    static_cast<std::size_t>(y) * sw + static_cast<std::size_t>(x);
                if (used[i]) continue;
                const double v = modgrad[i] * nb / max_grad;
                std::size_t b = v >= nb ? bins - 1 : static_cast<std::size_t>(v);
                if (b >= bins) b = bins - 1;
                keyed.push_back({static_cast<std::uint64_t>(bins - 1 - b),
                                 static_cast<std::uint32_t>(keyed.size())});
                ws.order.push_back(static_cast<std::uint32_t>(i));
            }
        }
        // The second member (position in x-major order) breaks ties: a total order.
        std::sort(keyed.begin(), keyed.end());
        lsd::UninitVector<std::uint32_t> sorted(defined);
        for (std::size_t j = 0; j < defined; ++j) sorted[j] = ws.order[keyed[j].second];
        ws.order.swap(sorted);
        return;
    }

    // Counting sort, bins from the largest norm down.
    ws.bin_of.resize(n);
    ws.bin_start.assign(bins + 1, 0u);
    std::uint16_t* bin_of = ws.bin_of.data();
    std::uint32_t* count = ws.bin_start.data();
    for (std::int32_t y = 0; y + 1 < h; ++y) {
        const std::uint8_t* us = used + static_cast<std::size_t>(y) * sw;
        const double* mod = modgrad + static_cast<std::size_t>(y) * sw;
        std::uint16_t* bo = bin_of + static_cast<std::size_t>(y) * sw;
        for (std::int32_t x = 0; x + 1 < w; ++x) {
            if (us[x]) continue;
            const double v = mod[x] * nb / max_grad;
            std::size_t b = v >= nb ? bins - 1 : static_cast<std::size_t>(v);
            if (b >= bins) b = bins - 1;
            // Store the rank of the bin counted from the top, so that the sort is ascending.
            const std::uint16_t rank = static_cast<std::uint16_t>(bins - 1 - b);
            bo[x] = rank;
            ++count[rank + 1];
        }
    }
    for (std::size_t b = 1; b <= bins; ++b) count[b] += count[b - 1];
    ws.order.resize(defined);
    std::uint32_t* order = ws.order.data();
    for (std::int32_t x = 0; x + 1 < w; ++x) {
        for (std::int32_t y = 0; y + 1 < h; ++y) {
            const std::size_t i = static_cast<std::size_t>(y) * sw + static_cast<std::size_t>(x);
            if (used[i]) continue;
            order[count[bin_of[i]]++] = static_cast<std::uint32_t>(i);
        }
    }
}

}  // namespace ccm::lsd
