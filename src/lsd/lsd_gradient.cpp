// lsd/lsd_gradient.cpp — gradient, level-line field and pseudo-ordering of LSD (IPOL 2012 LSD
// paper §2.2 "Gradient computation", §2.3 "Gradient threshold", §2.5 "Pseudo-ordering";
// docs/lsd.md#gradient-and-pseudo-ordering).
//
// The 2x2 mask makes the gradient of pixel (x, y) depend only on the four pixels of the square
// it starts, so neighbouring level-line angles are computed from disjoint data where possible
// (less dependence, which is why the paper chose it); it also makes the gradient cheap to
// recompute from the scaled image, which is all that is stored (lsd_internal.hpp, Buffers).
// Pixels whose gradient norm is at most rho = quant / sin(tau) cannot have a trustworthy angle:
// they are marked from the start (Marks), so region growing never looks at them again.
//
// The pseudo-ordering is a counting sort into n_bins bins of equal width in [0, max norm], read
// from the largest bin down; inside a bin, pixels stay in x-major order (x outer, y inner),
// which is the order LSD 1.6's outputs depend on. Only pixels with a defined angle are listed:
// the others would be skipped as seeds anyway, so leaving them out changes nothing else.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "lsd/lsd_internal.hpp"

#include "ccm/detail/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ccm::lsd {

namespace {

// The marks of rows [y0, y1) (y1 <= h - 1), or-ed into zeroed bytes: set for a pixel whose
// angle is undefined (norm <= rho, or the last column, which has no 2x2 square). Returns the
// number of defined pixels and their largest norm. The bits are gathered in a register and
// stored a byte at a time. y0 * w is a multiple of 8 (y0 is a multiple of kRowsPerBand), so
// two bands never share a byte; only the last band shares one with the last row, which is
// marked after the bands.
std::size_t mark_rows(const double* image, std::int32_t w, std::int32_t y0, std::int32_t y1,
                      double rho, std::uint8_t* marks, double& max_grad) {
    const std::size_t sw = static_cast<std::size_t>(w);
    max_grad = 0.0;
    std::size_t defined = 0;
    std::size_t j = static_cast<std::size_t>(y0) * sw;
    unsigned bits = 0;
    auto put = [&](bool undefined) {
        bits |= static_cast<unsigned>(undefined) << (j & 7);
        if ((j & 7) == 7) {
            marks[j >> 3] |= static_cast<std::uint8_t>(bits);
            bits = 0;
        }
        ++j;
    };
    for (std::int32_t y = y0; y < y1; ++y) {
        const std::size_t row = static_cast<std::size_t>(y) * sw;
        for (std::int32_t x = 0; x + 1 < w; ++x) {
            const double norm = gradient_at(image, row + static_cast<std::size_t>(x), sw).norm;
            // Branch-free (the test is unpredictable on textures).
            const bool def = norm > rho;
            put(!def);
            defined += def ? 1 : 0;
            max_grad = def && norm > max_grad ? norm : max_grad;
        }
        put(true);
    }
    if (j & 7) marks[j >> 3] |= static_cast<std::uint8_t>(bits);
    return defined;
}

// The scaled image into ws.image and the marks (the last row: set, no 2x2 square), in bands of
// kRowsPerBand rows on up to `threads` threads: first every row of the image, then the marks,
// which read two rows. The bands' counts and maxima combine exactly in any order. Returns the
// number of defined pixels and their largest norm.
std::size_t scale_and_mark(const ScaledRows& rows, std::int32_t w, std::int32_t h, double rho,
                           int threads, Buffers& ws, double& max_grad) {
    static_assert(detail::kRowsPerBand % 8 == 0, "a band of marks must start on a byte");
    const std::size_t sw = static_cast<std::size_t>(w);
    const std::size_t n = sw * static_cast<std::size_t>(h);
    // Every pixel of the image is written below, so a reused workspace needs no clearing pass
    // for it; the marks are or-ed into zeroed bytes.
    ws.image.resize(n);
    ws.used.assign(Marks::bytes_for(n), 0);
    double* image = ws.image.data();
    std::uint8_t* marks = ws.used.data();
    const std::size_t bands = detail::band_count(static_cast<std::size_t>(h));
    const std::size_t workers = detail::worker_count(threads, bands);
    if (ws.row_caches.size() < workers) ws.row_caches.resize(workers);
    for (std::size_t t = 0; t < workers; ++t) rows.prepare(ws.row_caches[t]);
    auto band_rows = [&](std::size_t b, std::int32_t last) {
        const std::size_t y0 = b * detail::kRowsPerBand;
        return std::pair<std::int32_t, std::int32_t>(
            static_cast<std::int32_t>(y0),
            static_cast<std::int32_t>(std::min<std::size_t>(y0 + detail::kRowsPerBand, last)));
    };
    detail::parallel_for(threads, bands, [&](std::size_t b, std::size_t worker) {
        const auto yy = band_rows(b, h);
        for (std::int32_t y = yy.first; y < yy.second; ++y)
            rows.row(y, image + static_cast<std::size_t>(y) * sw, ws.row_caches[worker]);
    });
    std::vector<std::size_t> defined(bands, 0);
    std::vector<double> band_max(bands, 0.0);
    detail::parallel_for(threads, bands, [&](std::size_t b, std::size_t) {
        const auto yy = band_rows(b, h - 1);
        if (yy.first < yy.second)
            defined[b] = mark_rows(image, w, yy.first, yy.second, rho, marks, band_max[b]);
    });
    const Marks last_row(marks);
    for (std::size_t j = static_cast<std::size_t>(h - 1) * sw; j < n; ++j) last_row.take(j);
    max_grad = 0.0;
    std::size_t total = 0;
    for (std::size_t b = 0; b < bands; ++b) {
        total += defined[b];
        max_grad = std::max(max_grad, band_max[b]);
    }
    return total;
}

// Bin of a defined pixel counted from the top (0 = the largest norms), of `bins` bins of equal
// width in [0, max_grad].
std::size_t bin_rank(double norm, double max_grad, std::size_t bins) {
    const double nb = static_cast<double>(bins);
    const double v = norm * nb / max_grad;
    std::size_t b = v >= nb ? bins - 1 : static_cast<std::size_t>(v);
    if (b >= bins) b = bins - 1;
    return bins - 1 - b;
}

// The seed runs of a list whose entries [0, end) are in seed order, from the offsets of
// consecutive buckets: bucket c (bin rank c / highs, key high bits c % highs) ends at ends[c].
void runs_from_bucket_ends(const std::uint32_t* ends, std::size_t buckets, std::size_t highs,
                           std::vector<SeedRun>& runs) {
    std::size_t non_empty = 0;
    for (std::size_t c = 0; c < buckets; ++c) non_empty += ends[c] != (c ? ends[c - 1] : 0u);
    runs.reserve(non_empty);  // exactly: about one run per 30 pixels on a photo
    std::uint32_t previous = 0;
    for (std::size_t c = 0; c < buckets; ++c) {
        if (ends[c] == previous) continue;  // an empty bucket makes no run
        runs.push_back({ends[c], static_cast<std::uint32_t>(c % highs)});
        previous = ends[c];
    }
}

// Very many buckets (an unusual n_bins): a comparison sort on (bin from the top, key) gives the
// same order without a table of counters per bucket.
void order_by_sort(const Field& f, double max_grad, std::size_t bins, std::size_t defined,
                   Buffers& ws) {
    const std::size_t sw = static_cast<std::size_t>(f.width);
    const SeedKeys keys(f.height);
    std::vector<std::pair<std::uint64_t, std::uint64_t>> keyed;
    keyed.reserve(defined);
    for (std::int32_t y = 0; y + 1 < f.height; ++y) {
        for (std::int32_t x = 0; x + 1 < f.width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * sw + static_cast<std::size_t>(x);
            if (f.used.taken(i)) continue;
            keyed.push_back({static_cast<std::uint64_t>(bin_rank(f.norm(i), max_grad, bins)),
                             keys.key(x, y)});
        }
    }
    // Keys are distinct: a total order, the x-major order inside a bin.
    std::sort(keyed.begin(), keyed.end());
    ws.order.resize(defined);
    for (std::size_t j = 0; j < defined; ++j) {
        ws.order[j] = static_cast<std::uint16_t>(keyed[j].second & 0xFFFFu);
        const bool last = j + 1 == defined;
        if (last || keyed[j + 1].first != keyed[j].first ||
            keyed[j + 1].second >> 16 != keyed[j].second >> 16)
            ws.seed_runs.push_back({static_cast<std::uint32_t>(j + 1),
                                    static_cast<std::uint32_t>(keyed[j].second >> 16)});
    }
}

// Counting sort into buckets (bin from the largest norm down, then the key's high bits), x-major
// inside a bucket, hence inside a bin. The norms are computed again in each of the two passes
// rather than kept (2 bytes per pixel less, for two square roots per defined pixel); the count
// pass runs in row order, which reads the image in memory order.
void order_by_counting(const Field& f, double max_grad, std::size_t bins, std::size_t highs,
                       std::size_t defined, Buffers& ws) {
    const std::size_t sw = static_cast<std::size_t>(f.width);
    const SeedKeys keys(f.height);
    const std::size_t buckets = bins * highs;
    ws.bucket_start.assign(buckets + 1, 0u);
    std::uint32_t* count = ws.bucket_start.data();
    for (std::int32_t y = 0; y + 1 < f.height; ++y) {
        const std::size_t row = static_cast<std::size_t>(y) * sw;
        for (std::int32_t x = 0; x + 1 < f.width; ++x) {
            const std::size_t i = row + static_cast<std::size_t>(x);
            if (f.used.taken(i)) continue;
            ++count[bin_rank(f.norm(i), max_grad, bins) * highs + (keys.key(x, y) >> 16) + 1];
        }
    }
    for (std::size_t c = 1; c <= buckets; ++c) count[c] += count[c - 1];
    ws.order.resize(defined);
    std::uint16_t* order = ws.order.data();
    for (std::int32_t x = 0; x + 1 < f.width; ++x) {
        for (std::int32_t y = 0; y + 1 < f.height; ++y) {
            const std::size_t i = static_cast<std::size_t>(y) * sw + static_cast<std::size_t>(x);
            if (f.used.taken(i)) continue;
            const std::uint64_t key = keys.key(x, y);
            const std::size_t c = bin_rank(f.norm(i), max_grad, bins) * highs + (key >> 16);
            order[count[c]++] = static_cast<std::uint16_t>(key & 0xFFFFu);
        }
    }
    // Each bucket's offset has moved to its end.
    runs_from_bucket_ends(count, buckets, highs, ws.seed_runs);
    // The counters are not needed again: given back before the search, which allocates.
    ws.note_peak();
    release_buffer(ws.bucket_start);
}

}  // namespace

void order_by_gradient(const Field& f, double max_grad, std::size_t defined, int n_bins,
                       Buffers& ws) {
    ws.order.clear();
    ws.seed_runs.clear();
    if (defined == 0) return;
    const std::size_t bins = static_cast<std::size_t>(n_bins);
    const std::size_t highs = (SeedKeys(f.height).key(f.width - 1, f.height - 1) >> 16) + 1;
    // The counters stay small next to the image: at most a quarter of a counter per pixel
    // (always so for the default 1024 bins, which need about one per 32 pixels).
    const std::size_t pixels = static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height);
    if (bins > 65536 || bins * highs > std::max<std::size_t>(65536, pixels / 4))
        order_by_sort(f, max_grad, bins, defined, ws);
    else
        order_by_counting(f, max_grad, bins, highs, defined, ws);
}

void compute_gradient_and_order(const ScaledRows& rows, std::int32_t w, std::int32_t h,
                                double rho, int n_bins, int threads, Buffers& ws) {
    double max_grad = 0.0;
    const std::size_t defined = scale_and_mark(rows, w, h, rho, threads, ws, max_grad);
    // The sub-sampling is done (`rows` is not used again): its filters and row caches, and the
    // gray copy of a colour input, are given back before the seed list is made, so that they do
    // not add to LSD's peak memory. A reused workspace makes them again, for far less time
    // than the sub-sampling itself takes.
    ws.note_peak();
    release_buffer(ws.row_caches);
    ws.plan_x = SamplingPlan();  // a fresh plan owns no memory
    ws.plan_y = SamplingPlan();
    release_buffer(ws.gray_image);
    Field f;
    f.image = ws.image.data();
    f.used = Marks(ws.used.data());
    f.width = w;
    f.height = h;
    order_by_gradient(f, max_grad, defined, n_bins, ws);
}

}  // namespace ccm::lsd
