// colors/colors.cpp — least-squares face colours of Definition 1 (CCM paper, ISVC 2016;
// docs/colors.md#least-squares): sparse normal equations, preconditioned conjugate gradients
// (Jacobi, then symmetric Gauss–Seidel if needed) from the area-weighted means, and the
// reconstruction error evaluated directly. Written for ccm.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/colors.hpp"

#include "ccm/detail/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace ccm {
namespace {

Status bad(const std::string& m) { return Status::error(StatusCode::invalid_argument, m); }

// The fitted channels of an image with `channels` channels: gray+alpha → 1, RGB(A) → 3.
std::int32_t fitted_channels(std::int32_t channels) { return channels >= 3 ? 3 : 1; }

// Row y of `image` as doubles on the 0..255 scale, `nc` fitted channels per pixel, written to
// out[x * stride + c] (stride ≥ nc): several images can share one interleaved row buffer.
void load_image_row(const ImageView& image, std::int32_t y, std::int32_t nc, std::size_t stride,
              double* out) {
    const std::uint8_t* row = image.row(y);
    const std::size_t ch = static_cast<std::size_t>(image.channels);
    const std::size_t w = static_cast<std::size_t>(image.width);
    switch (image.type) {
        case SampleType::u8:
            // The common cases get loops with constant counts (the compiler unrolls them).
            if (nc == 1) {
                for (std::size_t x = 0; x < w; ++x) out[x * stride] = row[x * ch];
            } else {
                for (std::size_t x = 0; x < w; ++x) {
                    out[x * stride] = row[x * ch];
                    out[x * stride + 1] = row[x * ch + 1];
                    out[x * stride + 2] = row[x * ch + 2];
                }
            }
            break;
        case SampleType::u16:
            for (std::size_t x = 0; x < w; ++x)
                for (std::int32_t c = 0; c < nc; ++c) {
                    std::uint16_t v;
                    std::memcpy(&v, row + 2 * (x * ch + static_cast<std::size_t>(c)), 2);
                    out[x * stride + static_cast<std::size_t>(c)] = v / 257.0;
                }
            break;
        case SampleType::f32:
            for (std::size_t x = 0; x < w; ++x)
                for (std::int32_t c = 0; c < nc; ++c) {
                    float v;
                    std::memcpy(&v, row + 4 * (x * ch + static_cast<std::size_t>(c)), 4);
                    out[x * stride + static_cast<std::size_t>(c)] = v;
                }
            break;
    }
}

// The fitted channels of several images side by side: channel k of the set (0 ≤ k < total) is
// channel k − first[i] of image i = image_of[k]. Passes over the pixels load every image's row
// into one buffer of `total` doubles per pixel, so that one pass serves all images.
struct ChannelSet {
    const ImageView* images = nullptr;
    std::size_t count = 0;
    std::vector<std::int32_t> first;     // per image: its first channel in the set
    std::vector<std::int32_t> nc;        // per image: its fitted channels
    std::vector<std::uint32_t> image_of; // per set channel: its image
    std::int32_t total = 0;

    ChannelSet(const ImageView* imgs, std::size_t n) : images(imgs), count(n) {
        for (std::size_t i = 0; i < n; ++i) {
            first.push_back(total);
            nc.push_back(fitted_channels(imgs[i].channels));
            for (std::int32_t c = 0; c < nc.back(); ++c) image_of.push_back(static_cast<std::uint32_t>(i));
            total += nc.back();
        }
    }

    void load_row(std::int32_t y, double* out) const {
        for (std::size_t i = 0; i < count; ++i)
            load_image_row(images[i], y, nc[i], static_cast<std::size_t>(total), out + first[i]);
    }
};

Status check_inputs(const Coverage& cov, const ImageView& image) {
    Limits unbounded;
    unbounded.max_pixels = std::int64_t{1} << 40;
    unbounded.max_dimension = 1 << 30;
    Status st = check_view(image, unbounded, "image");
    if (!st) return st;
    if (!cov.has_rows() || cov.face_count == 0) return bad("colors: the coverage is empty");
    if (image.width != cov.width || image.height != cov.height)
        return bad("colors: the image is " + std::to_string(image.width) + "x" +
                   std::to_string(image.height) + " but the coverage is " + std::to_string(cov.width) +
                   "x" + std::to_string(cov.height));
    return Status::success();
}

// Symmetric sparse M = AᵀA + λ diag(area): diagonal apart, off-diagonal rows in CSR with sorted
// columns.
struct NormalMatrix {
    std::vector<double> diag;
    std::vector<std::uint32_t> row_ptr;
    std::vector<std::uint32_t> col;
    std::vector<double> val;

    void multiply(const std::vector<double>& x, std::vector<double>& y) const {
        const std::size_t n = diag.size();
        for (std::size_t j = 0; j < n; ++j) {
            double s = diag[j] * x[j];
            for (std::uint32_t k = row_ptr[j]; k < row_ptr[j + 1]; ++k) s += val[k] * x[col[k]];
            y[j] = s;
        }
    }
};

// The key of the pair of faces j < k: j·2³² + k.
std::uint64_t pair_key(std::uint32_t j, std::uint32_t k) { return (std::uint64_t{j} << 32) | k; }

// Fibonacci hashing: the high bits of the product mix every bit of both faces.
std::uint64_t mix(std::uint64_t key) { return key * 0x9E3779B97F4A7C15ull; }

// The pairs met last, in a direct-mapped table of 4096 (the high bits of mix(key) pick the
// entry), each with what was looked up for it. The pixels along the edge between two faces come
// a row or a few apart in the coverage's order, with the other pairs of those rows in between
// (about a thousand on a busy 4 MP mesh), so most pairs are found here, in a table that stays in
// the cache, rather than in the set or the matrix's rows.
template <typename Found>
struct RecentPairs {
    static constexpr int kBits = 12;
    struct Entry {
        std::uint64_t key = ~std::uint64_t{0};  // no pair (see FacePairSet::kEmpty)
        Found found{};
    };
    std::vector<Entry> entries = std::vector<Entry>(std::size_t{1} << kBits);
    Entry& at(std::uint64_t key) { return entries[static_cast<std::size_t>(mix(key) >> (64 - kBits))]; }
};

// The unordered pairs {j, k} (j < k) of faces that share a mixed pixel: an open-addressing set
// of their pair_keys with linear probing, kept at most half full. A set of pairs rather
// than a list per face: a face can share pixels with any number of others, and a lookup in a
// list per face would then cost as much as the list.
class FacePairSet {
public:
    void insert(std::uint64_t key) {
        if (2 * (size_ + 1) > slots_.size()) grow();
        if (place(slots_, key)) ++size_;
    }
    std::size_t size() const { return size_; }
    // Every pair once, in no particular order.
    template <typename Visit>
    void for_each(Visit visit) const {
        for (std::uint64_t key : slots_)
            if (key != kEmpty) visit(static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key));
    }

private:
    // No pair has this key: face indices are below 2³¹ (the coverage's kMixed bit).
    static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
    // True if `key` was not there yet. slots.size() is a power of two with a free slot.
    static bool place(std::vector<std::uint64_t>& slots, std::uint64_t key) {
        const std::size_t mask = slots.size() - 1;
        std::size_t i = static_cast<std::size_t>(mix(key) >> 32) & mask;
        for (; slots[i] != kEmpty; i = (i + 1) & mask)
            if (slots[i] == key) return false;
        slots[i] = key;
        return true;
    }
    void grow() {
        std::vector<std::uint64_t> bigger(std::max<std::size_t>(64, 2 * slots_.size()), kEmpty);
        for (std::uint64_t key : slots_)
            if (key != kEmpty) place(bigger, key);
        slots_.swap(bigger);
    }
    std::vector<std::uint64_t> slots_;
    std::size_t size_ = 0;
};

// visit(first, end) for the entries [first, end) of every mixed pixel, sorted by face, in the
// coverage's order of the pixels.
template <typename Visit>
void for_each_mixed_list(const Coverage& cov, Visit visit) {
    std::size_t first = 0;
    for (std::size_t word = 0; word < cov.mixed_list_ends.size(); ++word)
        for (std::uint64_t ends = cov.mixed_list_ends[word]; ends != 0; ends &= ends - 1) {
            const std::size_t end = word * 64 + detail::lowest_set_bit(ends) + 1;
            visit(first, end);
            first = end;
        }
}

// The matrix's pattern: row j's columns are the faces other than j that share a mixed pixel
// with it, sorted (CSR in m.row_ptr and m.col).
void off_diagonal_pattern(const Coverage& cov, NormalMatrix& m) {
    const std::size_t s = cov.face_count;
    FacePairSet pairs;
    struct Inserted {};  // nothing to keep: a pair found among the recent ones is in the set
    RecentPairs<Inserted> recent;
    for_each_mixed_list(cov, [&](std::size_t first, std::size_t end) {
        for (std::size_t a = first; a < end; ++a)
            for (std::size_t b = a + 1; b < end; ++b) {
                const std::uint64_t key = pair_key(cov.mixed_faces[a], cov.mixed_faces[b]);
                auto& seen = recent.at(key);
                if (seen.key == key) continue;
                seen.key = key;
                pairs.insert(key);
            }
    });
    m.row_ptr.assign(s + 1, 0);
    pairs.for_each([&](std::uint32_t j, std::uint32_t k) {
        ++m.row_ptr[j + 1];
        ++m.row_ptr[k + 1];
    });
    for (std::size_t j = 0; j < s; ++j) m.row_ptr[j + 1] += m.row_ptr[j];
    m.col.resize(2 * pairs.size());
    std::vector<std::uint32_t> fill(m.row_ptr.begin(), m.row_ptr.end() - 1);
    pairs.for_each([&](std::uint32_t j, std::uint32_t k) {
        m.col[fill[j]++] = k;
        m.col[fill[k]++] = j;
    });
    for (std::size_t j = 0; j < s; ++j) std::sort(m.col.begin() + m.row_ptr[j], m.col.begin() + m.row_ptr[j + 1]);
}

// Off-diagonal entries (AᵀA)_jk = Σ_p a_pj a_pk over the mixed pixels p that j and k share,
// added up pixel by pixel in the coverage's order into the pattern's slots. That is a pass over
// the pixels the coverage holds anyway: a face-major walk would first need every face's list of
// pixels, 4 bytes per entry of the coverage.
void assemble_off_diagonal(const Coverage& cov, NormalMatrix& m) {
    off_diagonal_pattern(cov, m);
    m.val.assign(m.col.size(), 0.0);
    // Row j's slot of column k (k is in the pattern).
    auto slot = [&](std::uint32_t j, std::uint32_t k) {
        const auto first = m.col.begin() + m.row_ptr[j];
        const auto last = m.col.begin() + m.row_ptr[j + 1];
        return static_cast<std::size_t>(std::lower_bound(first, last, k) - m.col.begin());
    };
    struct Slots {
        std::size_t jk = 0, kj = 0;  // of (j, k) in row j and of (k, j) in row k
    };
    RecentPairs<Slots> recent;
    for_each_mixed_list(cov, [&](std::size_t first, std::size_t end) {
        for (std::size_t a = first; a < end; ++a)
            for (std::size_t b = a + 1; b < end; ++b) {
                const std::uint32_t j = cov.mixed_faces[a], k = cov.mixed_faces[b];
                const std::uint64_t key = pair_key(j, k);
                auto& pair = recent.at(key);
                if (pair.key != key) {
                    pair.key = key;
                    pair.found = {slot(j, k), slot(k, j)};
                }
                // a_pj a_pk = a_pk a_pj exactly, so both halves of M stay symmetric bit for bit.
                const double v = cov.mixed_areas[a] * cov.mixed_areas[b];
                m.val[pair.found.jk] += v;
                m.val[pair.found.kj] += v;
            }
    });
}

double norm2(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s);
}

// Preconditioners for solve_pcg: z = P⁻¹ r.
// Jacobi: P = diag(M). Cheap and enough for meshes of pixel-sized faces.
void apply_jacobi(const NormalMatrix& m, const std::vector<double>& r, std::vector<double>& z) {
    for (std::size_t i = 0; i < r.size(); ++i) z[i] = r[i] / m.diag[i];
}

// Symmetric Gauss–Seidel: P = (D + L) D⁻¹ (D + U), L and U the strict lower and upper parts of M
// (M symmetric, rows with sorted columns). Couples the faces that share pixels, which Jacobi
// ignores: many tiny faces in one pixel (nearly proportional columns of A) make M ill-conditioned
// in a way only such coupling fixes.
void apply_symmetric_gauss_seidel(const NormalMatrix& m, const std::vector<double>& r, std::vector<double>& z) {
    const std::size_t n = r.size();
    for (std::size_t j = 0; j < n; ++j) {  // (D + L) y = r
        double s = r[j];
        for (std::uint32_t k = m.row_ptr[j]; k < m.row_ptr[j + 1] && m.col[k] < j; ++k) s -= m.val[k] * z[m.col[k]];
        z[j] = s / m.diag[j];
    }
    for (std::size_t j = n; j-- > 0;) {  // (D + U) z = D y
        double s = m.diag[j] * z[j];
        for (std::uint32_t k = m.row_ptr[j + 1]; k-- > m.row_ptr[j] && m.col[k] > j;) s -= m.val[k] * z[m.col[k]];
        z[j] = s / m.diag[j];
    }
}

// Preconditioned CG on M x = b from the given x, at most max_it steps (added to `iterations`).
// Returns the final relative residual.
template <typename Preconditioner>
double solve_pcg(const NormalMatrix& m, const std::vector<double>& b, std::uint32_t max_it, double tol,
                 Preconditioner precondition, std::vector<double>& x, std::uint32_t& iterations) {
    const std::size_t n = b.size();
    std::vector<double> r(n), z(n), p(n), q(n);
    m.multiply(x, q);
    for (std::size_t i = 0; i < n; ++i) r[i] = b[i] - q[i];
    const double bnorm = norm2(b);
    if (bnorm == 0) {
        std::fill(x.begin(), x.end(), 0.0);
        return 0.0;
    }
    double rnorm = norm2(r);
    double rz = 0;
    precondition(m, r, z);
    for (std::size_t i = 0; i < n; ++i) {
        p[i] = z[i];
        rz += r[i] * z[i];
    }
    for (std::uint32_t step = 0; rnorm > tol * bnorm && step < max_it; ++step) {
        m.multiply(p, q);
        double pq = 0;
        for (std::size_t i = 0; i < n; ++i) pq += p[i] * q[i];
        if (!(pq > 0)) break;  // no more descent possible in floating point
        const double alpha = rz / pq;
        for (std::size_t i = 0; i < n; ++i) {
            x[i] += alpha * p[i];
            r[i] -= alpha * q[i];
        }
        ++iterations;
        rnorm = norm2(r);
        precondition(m, r, z);
        double rz_new = 0;
        for (std::size_t i = 0; i < n; ++i) rz_new += r[i] * z[i];
        const double beta = rz_new / rz;
        rz = rz_new;
        for (std::size_t i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
    }
    return rnorm / bnorm;
}

// Jacobi-preconditioned CG; when that has not converged within half of max_it, the rest of the
// steps continue from its iterate with symmetric Gauss–Seidel (meshes of pixel-sized faces never
// get there, so their colours are those of Jacobi alone).
double solve_normal_equations(const NormalMatrix& m, const std::vector<double>& b, std::uint32_t max_it, double tol,
                              std::vector<double>& x, std::uint32_t& iterations) {
    iterations = 0;
    const std::uint32_t jacobi_steps = max_it - max_it / 2;
    const double rel = solve_pcg(m, b, jacobi_steps, tol, apply_jacobi, x, iterations);
    if (rel <= tol || iterations < jacobi_steps) return rel;
    return solve_pcg(m, b, max_it - jacobi_steps, tol, apply_symmetric_gauss_seidel, x, iterations);
}

// The four sums (a0, b0, a1, b1) of errors_of_pair for row y; `row` holds w * set.total doubles.
template <int N0, int N1>
void row_errors(const Coverage& cov, const ChannelSet& set, std::size_t y, std::size_t f0,
                std::size_t f1, const double* colors_a, const double* colors_b, double* row,
                double* sums) {
    const std::size_t nk = static_cast<std::size_t>(set.total);
    set.load_row(static_cast<std::int32_t>(y), row);
    double a0 = 0, b0 = 0, a1 = 0, b1 = 0;
    // Most pixels lie inside one face, in runs: its colour is the reconstruction (the general
    // loop below gives the same bits, 1.0 · c, only slower).
    const auto whole = [&](std::uint32_t x0, std::uint32_t x1, std::uint32_t face) {
        const std::size_t i = static_cast<std::size_t>(face) * nk;
        for (std::size_t x = x0; x < x1; ++x) {
            const double* px = row + x * nk;
            for (std::size_t c = f0; c < f0 + N0; ++c) {
                const double da = px[c] - (colors_a ? colors_a[i + c] : 0.0);
                const double db = px[c] - (colors_b ? colors_b[i + c] : 0.0);
                a0 += da * da;
                b0 += db * db;
            }
            for (std::size_t c = f1; c < f1 + N1; ++c) {
                const double da = px[c] - (colors_a ? colors_a[i + c] : 0.0);
                const double db = px[c] - (colors_b ? colors_b[i + c] : 0.0);
                a1 += da * da;
                b1 += db * db;
            }
        }
    };
    const auto listed = [&](std::uint32_t x, const PixelCoverage& pc) {
        const double* px = row + static_cast<std::size_t>(x) * nk;
        auto mixed = [&](std::size_t c, double& sa, double& sb) {
            double va = 0, vb = 0;
            for (std::uint32_t k = 0; k < pc.count; ++k) {
                const std::size_t i = static_cast<std::size_t>(pc.faces[k]) * nk + c;
                if (colors_a) va += pc.areas[k] * colors_a[i];
                if (colors_b) vb += pc.areas[k] * colors_b[i];
            }
            const double da = px[c] - va, db = px[c] - vb;
            sa += da * da;
            sb += db * db;
        };
        for (std::size_t c = f0; c < f0 + N0; ++c) mixed(c, a0, b0);
        for (std::size_t c = f1; c < f1 + N1; ++c) mixed(c, a1, b1);
    };
    cov.for_each_run(static_cast<std::int32_t>(y), whole, listed);
    sums[0] = a0;
    sums[1] = b0;
    sums[2] = a1;
    sums[3] = b1;
}

// RE of up to two colour sets (face-major, set.total values per face; either may be null) for
// images i0 (N0 channels) and, when N1 > 0, i1 (N1 channels) of the set, in one pass over the
// pixels: re_a[i], re_b[i] for image i. Each image's sum takes the same terms in the same order
// as a pass over that image alone (same bits); the channel counts are template parameters so
// that the per-image sums stay in registers. Row sums first, then the total, to keep the
// rounding error of the sum small. The rows run in bands on up to `threads` threads; their
// sums are added in row order, so the bits do not depend on the thread count (docs/threads.md).
template <int N0, int N1>
void errors_of_pair(const Coverage& cov, const ChannelSet& set, std::size_t i0, std::size_t i1,
                    const double* colors_a, const double* colors_b, int threads, double* re_a,
                    double* re_b) {
    const std::size_t w = static_cast<std::size_t>(cov.width);
    const std::size_t h = static_cast<std::size_t>(cov.height);
    const std::size_t nk = static_cast<std::size_t>(set.total);
    const std::size_t f0 = static_cast<std::size_t>(set.first[i0]);
    const std::size_t f1 = N1 > 0 ? static_cast<std::size_t>(set.first[i1]) : 0;
    // Per row: its four sums, each row on any thread; summed in row order below.
    std::vector<double> row_sums(4 * h);
    std::vector<std::vector<double>> rows(detail::worker_count(threads, detail::band_count(h)));
    detail::parallel_for(threads, detail::band_count(h), [&](std::size_t band, std::size_t worker) {
        std::vector<double>& row = rows[worker];
        row.resize(w * nk);
        const std::size_t y_end = std::min(h, (band + 1) * detail::kRowsPerBand);
        for (std::size_t y = band * detail::kRowsPerBand; y < y_end; ++y)
            row_errors<N0, N1>(cov, set, y, f0, f1, colors_a, colors_b, row.data(), &row_sums[4 * y]);
    });
    double tot_a0 = 0, tot_b0 = 0, tot_a1 = 0, tot_b1 = 0;
    for (std::size_t y = 0; y < h; ++y) {
        tot_a0 += row_sums[4 * y];
        tot_b0 += row_sums[4 * y + 1];
        tot_a1 += row_sums[4 * y + 2];
        tot_b1 += row_sums[4 * y + 3];
    }
    re_a[i0] = tot_a0;
    re_b[i0] = tot_b0;
    if (N1 > 0) {
        re_a[i1] = tot_a1;
        re_b[i1] = tot_b1;
    }
}

template <int N0>
void errors_of_pair_n0(const Coverage& cov, const ChannelSet& set, std::size_t i0, std::size_t i1,
                       const double* colors_a, const double* colors_b, int threads, double* re_a,
                       double* re_b) {
    const std::int32_t n1 = i1 < set.count ? set.nc[i1] : 0;
    if (n1 == 0)
        errors_of_pair<N0, 0>(cov, set, i0, i1, colors_a, colors_b, threads, re_a, re_b);
    else if (n1 == 1)
        errors_of_pair<N0, 1>(cov, set, i0, i1, colors_a, colors_b, threads, re_a, re_b);
    else
        errors_of_pair<N0, 3>(cov, set, i0, i1, colors_a, colors_b, threads, re_a, re_b);
}

// RE of colours a and b (either may be null) for every image of the set: one pass over the
// pixels per two images (a pipeline fits one or two).
void errors_of(const Coverage& cov, const ChannelSet& set, const double* colors_a,
               const double* colors_b, int threads, double* re_a, double* re_b) {
    for (std::size_t i0 = 0; i0 < set.count; i0 += 2) {
        if (set.nc[i0] == 1)
            errors_of_pair_n0<1>(cov, set, i0, i0 + 1, colors_a, colors_b, threads, re_a, re_b);
        else
            errors_of_pair_n0<3>(cov, set, i0, i0 + 1, colors_a, colors_b, threads, re_a, re_b);
    }
}

// The diagonal of AᵀA, the face areas, Aᵀb per set channel (b face-major, set.total per face)
// and the image sum per set channel: one pass over the pixels. (Uncovered pixels, possible only
// without the tiling check, contribute nothing but their samples to the image sum.) K: the set's
// channel count when it is 1, 3 or 4 (sums in a local array, registers), 0 for any other count
// (sums through image_sum).
template <int K>
void accumulate_n(const Coverage& cov, const ChannelSet& set, std::vector<double>& diag,
                  std::vector<double>& area, std::vector<double>& b, std::vector<double>& image_sum) {
    const std::size_t w = static_cast<std::size_t>(cov.width);
    const std::size_t nk = K > 0 ? static_cast<std::size_t>(K) : static_cast<std::size_t>(set.total);
    std::vector<double> row(w * nk);
    // The image sums in a local array (K > 0: registers) rather than through the reference.
    double local_sum[K > 0 ? K : 1] = {};
    double* sum = K > 0 ? local_sum : image_sum.data();
    // A run of whole pixels of face v: a = 1 (the same bits as the listed pixels' loop below).
    // Its sums are kept in registers (K > 0) and stored once, the same additions in the same
    // order (same bits) without a store-to-load dependency from pixel to pixel.
    const auto whole = [&](std::uint32_t x0, std::uint32_t x1, std::uint32_t v) {
        double* bv = &b[static_cast<std::size_t>(v) * nk];
        if (K > 0) {
            double d = diag[v], ar = area[v], bs[K > 0 ? K : 1];
            for (std::size_t c = 0; c < nk; ++c) bs[c] = bv[c];
            for (std::size_t x = x0; x < x1; ++x) {
                const double* px = &row[x * nk];
                for (std::size_t c = 0; c < nk; ++c) sum[c] += px[c];
                d += 1.0;
                ar += 1.0;
                for (std::size_t c = 0; c < nk; ++c) bs[c] += px[c];
            }
            diag[v] = d;
            area[v] = ar;
            for (std::size_t c = 0; c < nk; ++c) bv[c] = bs[c];
            return;
        }
        for (std::size_t x = x0; x < x1; ++x) {
            const double* px = &row[x * nk];
            for (std::size_t c = 0; c < nk; ++c) sum[c] += px[c];
            diag[v] += 1.0;
            area[v] += 1.0;
            for (std::size_t c = 0; c < nk; ++c) bv[c] += px[c];
        }
    };
    const auto listed = [&](std::uint32_t x, const PixelCoverage& pc) {
        const double* px = &row[static_cast<std::size_t>(x) * nk];
        for (std::size_t c = 0; c < nk; ++c) sum[c] += px[c];
        for (std::uint32_t k = 0; k < pc.count; ++k) {
            const std::uint32_t j = pc.faces[k];
            const double a = pc.areas[k];
            diag[j] += a * a;
            area[j] += a;
            for (std::size_t c = 0; c < nk; ++c) b[static_cast<std::size_t>(j) * nk + c] += a * px[c];
        }
    };
    for (std::int32_t y = 0; y < cov.height; ++y) {
        set.load_row(y, row.data());
        cov.for_each_run(y, whole, listed);
    }
    if (K > 0)
        for (std::size_t c = 0; c < nk; ++c) image_sum[c] = local_sum[c];
}

void accumulate(const Coverage& cov, const ChannelSet& set, std::vector<double>& diag,
                std::vector<double>& area, std::vector<double>& b, std::vector<double>& image_sum) {
    switch (set.total) {
        case 1: accumulate_n<1>(cov, set, diag, area, b, image_sum); break;
        case 3: accumulate_n<3>(cov, set, diag, area, b, image_sum); break;
        case 4: accumulate_n<4>(cov, set, diag, area, b, image_sum); break;
        default: accumulate_n<0>(cov, set, diag, area, b, image_sum); break;
    }
}

Status check_fit_inputs(const Coverage& cov, const ImageView* images, std::size_t count, const FitOptions& options) {
    if (count == 0) return bad("colors: no image to fit");
    for (std::size_t i = 0; i < count; ++i) {
        Status st = check_inputs(cov, images[i]);
        if (!st) return st;
    }
    if (!(options.relative_tolerance >= 0) || !(options.regularization >= 0) ||
        !std::isfinite(options.regularization))
        return bad("colors: relative_tolerance and regularization must be >= 0");
    if (options.threads < 1) return bad("colors: threads must be >= 1");
    return Status::success();
}

// The normal equations of Definition 1 for every set channel (face-major, set.total values per
// face): the matrix all channels share, the right-hand sides, the face areas and the
// area-weighted means (the solver's start).
struct FitSystem {
    NormalMatrix m;
    std::vector<double> area, b, mean;
};

// Means, regularisation. A face whose area is entirely below the rasteriser's resolution
// (no pixel lists it) is decoupled: its row is the identity with the image mean as target.
void regularize_fit_system(const Coverage& cov, std::size_t nk, const std::vector<double>& image_sum,
                           const FitOptions& options, FitSystem& sys) {
    const std::size_t s = cov.face_count;
    const double npix = static_cast<double>(cov.pixel_count());
    sys.mean.assign(s * nk, 0.0);
    for (std::size_t j = 0; j < s; ++j) {
        for (std::size_t c = 0; c < nk; ++c)
            sys.mean[j * nk + c] = sys.area[j] > 0 ? sys.b[j * nk + c] / sys.area[j] : image_sum[c] / npix;
        if (sys.area[j] > 0) {
            sys.m.diag[j] += options.regularization * sys.area[j];
            for (std::size_t c = 0; c < nk; ++c) sys.b[j * nk + c] *= 1.0 + options.regularization;
        } else {
            sys.m.diag[j] = 1.0;
            for (std::size_t c = 0; c < nk; ++c) sys.b[j * nk + c] = sys.mean[j * nk + c];
        }
    }
}

Status build_fit_system(const Coverage& cov, const ChannelSet& set, const FitOptions& options, FitSystem& sys) {
    const std::size_t nk = static_cast<std::size_t>(set.total);
    const std::size_t s = cov.face_count;
    // Pass over the pixels: diagonal Σ a², right-hand sides Σ a I, areas Σ a, image sums. The
    // diagonal and the areas depend on the coverage only, so one pass serves every image.
    sys.m.diag.assign(s, 0.0);
    sys.area.assign(s, 0.0);
    sys.b.assign(s * nk, 0.0);
    std::vector<double> image_sum(nk, 0.0);
    accumulate(cov, set, sys.m.diag, sys.area, sys.b, image_sum);
    for (double v : image_sum)
        if (!std::isfinite(v)) return bad("colors: the image has a NaN or infinite sample");
    // The matrix, like the diagonal, is shared by all images and channels.
    assemble_off_diagonal(cov, sys.m);
    regularize_fit_system(cov, nk, image_sum, options, sys);
    return Status::success();
}

// The solution of each set channel (face-major like the system) with its solver's iterations
// and relative residual.
struct ChannelSolutions {
    std::vector<double> colors;
    std::vector<std::uint32_t> iterations;
    std::vector<double> residual;
};

// One solve per set channel, all with the same matrix; the channels are independent, so they
// run on up to `threads` threads with the same bits.
ChannelSolutions solve_fit_channels(const FitSystem& sys, std::size_t nk, const FitOptions& options) {
    const std::size_t s = sys.area.size();
    ChannelSolutions sol;
    sol.colors.assign(s * nk, 0.0);
    sol.iterations.assign(nk, 0);
    sol.residual.assign(nk, 0.0);
    detail::parallel_for(options.threads, nk, [&](std::size_t c, std::size_t) {
        std::vector<double> rhs(s), x(s);
        for (std::size_t j = 0; j < s; ++j) {
            rhs[j] = sys.b[j * nk + c];
            x[j] = sys.mean[j * nk + c];
        }
        sol.residual[c] = solve_normal_equations(sys.m, rhs, options.max_iterations, options.relative_tolerance, x,
                                                 sol.iterations[c]);
        for (std::size_t j = 0; j < s; ++j) sol.colors[j * nk + c] = x[j];
    });
    return sol;
}

// Image i's share of the set, in its own layout, with its errors re / re_mean; `area` is moved
// in for the last image.
void image_fit(const Coverage& cov, const ChannelSet& set, std::size_t i, const FitSystem& sys,
               const ChannelSolutions& sol, double re, double re_mean, std::vector<double>&& area, ColorFit& out) {
    const std::size_t s = cov.face_count;
    const std::size_t nk = static_cast<std::size_t>(set.total);
    const std::size_t nc = static_cast<std::size_t>(set.nc[i]);
    const std::size_t f = static_cast<std::size_t>(set.first[i]);
    out.channels = set.nc[i];
    out.face_count = cov.face_count;
    out.colors.resize(s * nc);
    out.mean_colors.resize(s * nc);
    for (std::size_t j = 0; j < s; ++j)
        for (std::size_t c = 0; c < nc; ++c) {
            out.colors[j * nc + c] = sol.colors[j * nk + f + c];
            out.mean_colors[j * nc + c] = sys.mean[j * nk + f + c];
        }
    out.face_areas = std::move(area);
    out.samples = cov.pixel_count() * nc;
    out.re = re;
    out.re_mean = re_mean;
    out.rms = std::sqrt(out.re / static_cast<double>(out.samples));
    out.nrms = nrms_percent(out.re, out.samples);
    out.rms_mean = std::sqrt(out.re_mean / static_cast<double>(out.samples));
    out.nrms_mean = nrms_percent(out.re_mean, out.samples);
}

}  // namespace

Status reconstruction_error(const Coverage& cov, const ImageView& image,
                            const std::vector<double>& colors, std::int32_t channels, double& re) {
    re = 0;
    Status st = check_inputs(cov, image);
    if (!st) return st;
    const std::int32_t nc = fitted_channels(image.channels);
    if (channels != nc)
        return bad("colors: " + std::to_string(channels) + " colour channels for an image with " +
                   std::to_string(image.channels));
    if (colors.size() != static_cast<std::size_t>(cov.face_count) * nc)
        return bad("colors: " + std::to_string(colors.size()) + " colour values for " +
                   std::to_string(cov.face_count) + " faces");
    double unused = 0;
    errors_of(cov, ChannelSet(&image, 1), colors.data(), nullptr, 1, &re, &unused);
    if (!std::isfinite(re)) {
        re = 0;
        return bad("colors: the image has a NaN or infinite sample");
    }
    return Status::success();
}

Status fit_colors(const Coverage& cov, const ImageView& image, const FitOptions& options,
                  ColorFit& out) {
    return fit_colors(cov, &image, 1, options, &out);
}

// The steps: check, the normal equations (one pass over the pixels), one solve per channel,
// the errors of the fit and of the means (one pass), each image's share. The fits are built in
// locals and moved into `outs` only on success.
Status fit_colors(const Coverage& cov, const ImageView* images, std::size_t count,
                  const FitOptions& options, ColorFit* outs) {
    for (std::size_t i = 0; i < count; ++i) outs[i] = ColorFit{};
    const Status checked = check_fit_inputs(cov, images, count, options);
    if (!checked) return checked;
    const ChannelSet set(images, count);
    const std::size_t nk = static_cast<std::size_t>(set.total);
    FitSystem sys;
    const Status built = build_fit_system(cov, set, options, sys);
    if (!built) return built;
    const ChannelSolutions sol = solve_fit_channels(sys, nk, options);
    std::vector<ColorFit> fits(count);
    for (std::size_t i = 0; i < count; ++i) fits[i].converged = true;
    for (std::size_t c = 0; c < nk; ++c) {
        ColorFit& fit = fits[set.image_of[c]];
        fit.iterations = std::max(fit.iterations, sol.iterations[c]);
        fit.relative_residual = std::max(fit.relative_residual, sol.residual[c]);
        if (!(sol.residual[c] <= options.relative_tolerance)) fit.converged = false;
    }
    std::vector<double> re(count), re_mean(count);
    errors_of(cov, set, sol.colors.data(), sys.mean.data(), options.threads, re.data(), re_mean.data());
    for (std::size_t i = 0; i < count; ++i) {
        std::vector<double> area = i + 1 < count ? sys.area : std::move(sys.area);
        image_fit(cov, set, i, sys, sol, re[i], re_mean[i], std::move(area), fits[i]);
    }
    for (std::size_t i = 0; i < count; ++i) outs[i] = std::move(fits[i]);
    return Status::success();
}

}  // namespace ccm
