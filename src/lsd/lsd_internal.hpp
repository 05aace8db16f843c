// lsd/lsd_internal.hpp — the pieces of the LSD detector (IPOL 2012, "LSD: a Line Segment
// Detector", sections 2–5) shared by the files of src/lsd/: the workspace buffers, the rectangle
// record and the step functions. Not part of the public API.
//
// Frame inside this folder: the *scaled* image, integer pixel coordinates, origin at the centre
// of pixel (0, 0) (so the gradient of pixel (x, y) really sits at (x + 0.5, y + 0.5); the 0.5 is
// added once, when a segment is output).
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/lsd.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace ccm {

namespace lsd {

/// Level-line angle of a pixel whose gradient is too small to be trusted (paper §2.3). Chosen far
/// outside [-pi, pi] so that the alignment test rejects it without a separate comparison.
inline constexpr double kNotDef = -1024.0;

inline constexpr double kTwoPi = 6.28318530717958647692;
inline constexpr double kThreeHalvesPi = 4.71238898038468985769;
inline constexpr double kLn10 = 2.30258509299404568402;

struct Pixel {
    std::int32_t x;
    std::int32_t y;
};

/// The pixels of a region, in a workspace buffer that only grows (by doubling, out of line), so
/// that adding a pixel is a store and a well-predicted compare.
class Region {
public:
    explicit Region(std::vector<Pixel>& buffer) : buf_(buffer) {
        if (buf_.size() < 1024) buf_.resize(1024);
        px_ = buf_.data();
        cap_ = buf_.size();
    }
    std::size_t size() const { return n_; }
    void clear() { n_ = 0; }
    void push_back(Pixel p) {
        if (n_ == cap_) grow();
        px_[n_++] = p;
    }
    /// Shrinks to the first k pixels (k <= size()).
    void truncate(std::size_t k) { n_ = k; }
    Pixel& operator[](std::size_t i) { return px_[i]; }
    const Pixel& operator[](std::size_t i) const { return px_[i]; }
    const Pixel* begin() const { return px_; }
    const Pixel* end() const { return px_ + n_; }
    // For loops that keep the pointer and counts in registers (stores to the `used` bytes
    // would otherwise force the members to be reloaded after every write).
    Pixel* data() { return px_; }
    std::size_t capacity() const { return cap_; }
    void set_size(std::size_t k) { n_ = k; }
    void grow() {
        buf_.resize(2 * cap_);
        px_ = buf_.data();
        cap_ = buf_.size();
    }

private:
    std::vector<Pixel>& buf_;
    Pixel* px_ = nullptr;
    std::size_t cap_ = 0;
    std::size_t n_ = 0;
};

/// A candidate segment as a rectangle (paper §4): the centre line from (x1, y1) to (x2, y2), the
/// full width across it, the centre of mass, the direction and the angle precision used to count
/// aligned pixels.
struct Rect {
    double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
    double width = 0;
    double cx = 0, cy = 0;
    double theta = 0;
    double dx = 0, dy = 0;  // cos(theta), sin(theta)
    double prec = 0;        // angle tolerance, radians
    double p = 0;           // prec / pi: probability that a random pixel is aligned
};

/// Where a pixel sits in the seed list (Buffers::order): its key is x << y_bits | y, with y_bits
/// the fewest bits that hold every row, so keys increase in x-major order (x outer, y inner,
/// the order inside a bin, docs/lsd.md#gradient-and-pseudo-ordering). The list stores the low
/// 16 bits of each key; the high bits are shared by a run of entries (SeedRun).
struct SeedKeys {
    int y_bits = 0;

    explicit SeedKeys(std::int32_t height) {
        while ((std::int64_t{1} << y_bits) < height) ++y_bits;
    }
    std::uint64_t key(std::int32_t x, std::int32_t y) const {
        return (static_cast<std::uint64_t>(x) << y_bits) | static_cast<std::uint64_t>(y);
    }
    Pixel pixel(std::uint64_t high, std::uint16_t low) const {
        const std::uint64_t k = (high << 16) | low;
        return {static_cast<std::int32_t>(k >> y_bits),
                static_cast<std::int32_t>(k & ((std::uint64_t{1} << y_bits) - 1))};
    }
};

/// A run of the seed list: the entries of Buffers::order from the previous run's end up to `end`
/// are the low 16 bits of keys whose bits above 16 are `high`. Keys stay below twice the pixel
/// count (< 2^33, check_scaled_size), so `high` fits 32 bits.
struct SeedRun {
    std::uint32_t end;
    std::uint32_t high;
};

/// One output sample of the separable Gaussian resampler: where its taps start in a table.
struct SamplingPlan {
    int taps = 0;                     // 2h + 1
    std::vector<std::int32_t> index;  // out_size * taps source indices (mirrored)
    std::vector<double> weight;       // out_size * taps normalised weights
    std::vector<std::int32_t> first;  // per output: first index when the taps are
                                      // consecutive (no mirroring), else -1
};

/// Is the level-line angle `a` within `tol` of `theta` (paper §2.4; LSD 1.6 uses <=)? Angles in
/// (-pi, pi]; the difference is wrapped once, as the reference does (for tol < pi/2 this is the
/// plain angular distance; above, it is what LSD 1.6 computes).
inline bool is_aligned(double a, double theta, double tol) {
    double d = theta - a;
    if (d < 0) d = -d;
    if (d > kThreeHalvesPi) {
        d -= kTwoPi;
        if (d < 0) d = -d;
    }
    return d <= tol;
}

/// Signed difference a - b wrapped to (-pi, pi].
inline double angle_diff_signed(double a, double b) {
    a -= b;
    while (a <= -kPi) a += kTwoPi;
    while (a > kPi) a -= kTwoPi;
    return a;
}

/// The level-line direction of a pixel as a unit vector (cos, sin) of its angle; (0, 0) when the
/// angle is not defined. Keeping the vector instead of the angle replaces every atan2 of the
/// gradient field, every sin/cos of region growing and every angle difference by a dot product:
/// for a tolerance t < pi/2, |angle(u) - theta| <= t  <=>  u . (cos theta, sin theta) >= cos t.
struct Dir {
    double c;
    double s;
};

/// Level-line angle of a direction, kNotDef for (0, 0).
inline double dir_angle(Dir d) {
    if (d.c == 0.0 && d.s == 0.0) return kNotDef;
    return std::atan2(d.s, d.c);
}

/// Tolerances below this use the dot-product test; larger ones (angle_tolerance_deg >= 90) use
/// LSD's angle test, whose wrap-around differs from the angular distance there.
inline constexpr double kDotTestMaxTol = kPi / 2.0 - 1e-9;

}  // namespace lsd

namespace lsd {

/// std::allocator that default-initialises instead of value-initialising: resize(n) of a vector
/// of a trivial type then leaves the new elements unwritten. For buffers that are written in
/// full before being read (the per-pixel fields): on a fresh workspace the zeroing pass would
/// cost as much as filling them, and it is where the page faults of the new memory would land.
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
    template <typename U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    DefaultInitAllocator() = default;
    template <typename U>
    DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
    template <typename U>
    void construct(U* p) noexcept {
        ::new (static_cast<void*>(p)) U;  // default-initialisation: no value for trivial U
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

/// A vector whose resize does not zero new elements (see DefaultInitAllocator).
template <typename T>
using UninitVector = std::vector<T, DefaultInitAllocator<T>>;

/// Gives a buffer's memory back (`v = {}` and clear() would keep the capacity).
template <typename V>
void release_buffer(V& v) {
    V().swap(v);
}

}  // namespace lsd

namespace lsd {

/// One thread's rows of the sub-sampling (ScaledRows): the input row being read, and the
/// x-filtered input rows in a small direct-mapped cache.
struct RowCache {
    std::vector<double> src_row;          // one input row as gray doubles
    std::vector<double> rows;             // x-filtered input rows, slots x out_w
    std::vector<std::int64_t> tag;        // input row held by each slot, -1 = none
    std::vector<const double*> tap_rows;  // the rows of one output row's taps
};

/// Everything the detector allocates in proportion to the image: what an LsdWorkspace holds
/// (ccm/lsd.hpp keeps the type opaque). Kept for the next call, except what a step no longer
/// needs while a later step allocates (the sub-sampling's buffers, the counting sort's
/// counters, the seed list), which is given back when the step ends.
struct Buffers {
    // Input side: a few rows per thread (ScaledRows::Cursor).
    std::vector<RowCache> row_caches;  // one per worker thread
    SamplingPlan plan_x, plan_y;
    std::vector<Image> gray_image;  // 0 or 1 image: to_gray result for colour input
    // Per scaled pixel, 8 bytes and a bit: the scaled image and the marks. The gradient, the
    // level-line direction and the norm of a pixel are not stored but recomputed from its 2x2
    // square of the scaled image when needed (Field::dir, Field::norm): the same operations on
    // the same doubles give the same bits, and storing them (24 bytes per pixel) is what made
    // LSD's scratch memory about 20 bytes per input pixel. The image is written in full by
    // compute_gradient_and_order before any read, hence not zeroed on resize.
    UninitVector<double> image;        // the scaled image, row-major
    std::vector<std::uint8_t> used;    // the marks (Marks), Marks::bytes_for(pixels) bytes
    // Colour edges only (LsdOptions::color_gradient): the stored gradient field (Field's
    // stored_dir and stored_norm), 24 bytes per scaled pixel; empty for the gray detector.
    UninitVector<Dir> color_dir;
    UninitVector<double> color_norm;
    // The seed list (§2.5): the defined pixels in pseudo-order as 16-bit key parts (SeedKeys)
    // and the runs that give the rest of each key, 2 bytes per defined pixel instead of a 4-byte
    // index; `bucket_start` holds the counting sort's offsets, one per (bin, key high bits).
    std::vector<std::uint32_t> bucket_start;
    UninitVector<std::uint16_t> order;  // written in full after its resize
    std::vector<SeedRun> seed_runs;
    // Per region / rectangle.
    std::vector<Pixel> region;             // buffer of the region being grown
    std::vector<double> log_gamma;         // lnΓ(i) for integer i, NaN = not computed yet

    std::size_t reserved_bytes() const;
    /// The largest reserved_bytes() of the current call so far (LsdWorkspace::peak_bytes):
    /// taken before each release and at the end, the points between which the buffers only grow.
    std::size_t peak = 0;
    void note_peak() { peak = std::max(peak, reserved_bytes()); }
};

/// The marks of the scaled pixels, one bit each (docs/lsd.md#what-we-do-differently): 0 for a
/// free pixel, 1 for one that can no longer join a region, because a region took it (USED in the
/// paper's §3) or because its angle is undefined (§2.3: a norm of at most rho, or the last row or
/// column, which have no 2x2 square). The two reasons need not be told apart: region growing,
/// the seed loop and the refinement only ask whether a pixel is free, and they release only
/// pixels that a region took. Bit j & 7 of byte j >> 3 is pixel j = y * width + x.
class Marks {
public:
    Marks() = default;
    explicit Marks(std::uint8_t* bytes) : bytes_(bytes) {}
    static std::size_t bytes_for(std::size_t pixels) { return (pixels + 7) / 8; }

    bool taken(std::size_t j) const { return (bytes_[j >> 3] >> (j & 7)) & 1u; }
    void take(std::size_t j) const { bytes_[j >> 3] |= static_cast<std::uint8_t>(1u << (j & 7)); }
    void release(std::size_t j) const {
        bytes_[j >> 3] &= static_cast<std::uint8_t>(~(1u << (j & 7)));
    }
    const std::uint8_t* byte_of(std::size_t j) const { return bytes_ + (j >> 3); }

private:
    std::uint8_t* bytes_ = nullptr;
};

/// The buffers of a workspace, for the files of src/lsd/ (LsdWorkspace's friend).
struct WorkspaceAccess {
    static Buffers& buffers(LsdWorkspace& workspace) { return *workspace.buffers_; }
};

/// The 2x2 gradient of the pixel whose square starts at image[j] (paper §2.2): its norm, and the
/// level-line direction as a unit vector (the gradient turned by 90 degrees, angle atan2(gx, -gy),
/// which keeps the light/dark polarity). A = image[j], B = its right neighbour, C = the pixel
/// below, D = below right: gx = (B + D) - (A + C), gy = (C + D) - (A + B), via the two diagonals;
/// |(gx, gy)| = 2 norm exactly. Every use goes through this one function, so that the stored-once
/// and the recomputed values are the same bits.
struct Gradient {
    Dir dir;
    double norm;
};
inline Gradient gradient_at(const double* image, std::size_t j, std::size_t stride) {
    const double d1 = image[j + stride + 1] - image[j];
    const double d2 = image[j + 1] - image[j + stride];
    const double gx = d1 + d2;
    const double gy = d1 - d2;
    const double norm = std::sqrt((gx * gx + gy * gy) / 4.0);
    const double inv = 1.0 / (2.0 * norm);
    return {{-gy * inv, gx * inv}, norm};
}

/// The scaled image, its size and the marks: what the steps after the gradient read.
struct Field {
    const double* image = nullptr;
    Marks used;
    std::int32_t width = 0;
    std::int32_t height = 0;

    /// Colour edges only (docs/lsd.md#colour-edges): Di Zenzo's gradient cannot be recomputed
    /// from one scaled image, so it is stored per pixel; null for the gray detector.
    const Dir* stored_dir = nullptr;
    const double* stored_norm = nullptr;

    /// Gradient norm threshold (paper §2.3): a pixel whose norm is at most rho has no angle.
    double rho = 0.0;

    /// Level-line direction of pixel j (y * width + x), whose angle must be defined: a free
    /// pixel, or one a region took (the marks cannot tell an undefined pixel from a taken one;
    /// dir_without_marks can).
    Dir dir(std::size_t j) const {
        if (stored_dir) return stored_dir[j];
        return gradient_at(image, j, static_cast<std::size_t>(width)).dir;
    }
    /// dir of pixel (x, y) for any pixel, (0, 0) where the angle is undefined, without reading
    /// the marks: for the validation of the candidates, which counts every pixel of a rectangle
    /// and may run on a thread of its own while region growing writes the marks
    /// (docs/threads.md#what-runs-in-parallel). Undefined exactly where the marks were set
    /// first: the last row or column, or a norm of at most rho, decided on the same bits; the
    /// stored colour field is (0, 0) there already.
    Dir dir_without_marks(std::size_t x, std::size_t y) const {
        const std::size_t sw = static_cast<std::size_t>(width);
        const std::size_t j = y * sw + x;
        if (stored_dir) return stored_dir[j];
        if (x + 1 >= sw || y + 1 >= static_cast<std::size_t>(height)) return {0.0, 0.0};
        const Gradient g = gradient_at(image, j, sw);
        return g.norm > rho ? g.dir : Dir{0.0, 0.0};
    }
    /// Gradient norm of a pixel with a defined angle.
    double norm(std::size_t j) const {
        if (stored_norm) return stored_norm[j];
        return gradient_at(image, j, static_cast<std::size_t>(width)).norm;
    }
};

// --- lsd_sampling.cpp -----------------------------------------------------------------------

/// The rows of the image LSD works on: the gray input itself (scale 1) or its Gaussian
/// sub-sampling (paper §2.1, docs/lsd.md#sub-sampling), with only a few rows in memory per
/// thread. Each row depends on the input alone, so rows can be produced in any order and on any
/// thread (one RowCache each), with the same bits.
class ScaledRows {
public:
    /// Checks the samples (a non-finite float is invalid_argument), converts colour to gray and
    /// prepares the filters for an out_w x out_h result. `image` must be valid (check_view).
    Status init(const ImageView& image, const LsdOptions& o, std::int32_t out_w, std::int32_t out_h,
                Buffers& ws);
    /// Sizes a thread's cache for this image (empties it: its rows belong to an earlier image).
    void prepare(RowCache& cache) const;
    /// Row y of the result into out[0 .. out_w), through `cache` (prepared). Increasing y reuse
    /// the cache best.
    void row(std::int32_t y, double* out, RowCache& cache) const;

private:
    void input_row(std::int32_t y, double* out) const;
    const double* filtered_row(std::int64_t y, RowCache& cache) const;

    ImageView src_;  // gray (channel 0 is read)
    const Buffers* ws_ = nullptr;
    bool resample_ = false;
    std::int32_t out_w_ = 0;
    std::int64_t slots_ = 0;
};

// --- lsd_gradient.cpp -----------------------------------------------------------------------

/// 2x2 gradient, level-line angles with threshold rho (paper §2.2–2.3) and the pseudo-ordering
/// by gradient norm in n_bins bins (§2.5; x-major order inside a bin, bins from the largest).
/// Fills ws.image (the scaled image), ws.used (0 or 2) and the seed list. The scaled rows and the
/// marks are computed in bands of rows on up to `threads` threads (same bits for any count).
void compute_gradient_and_order(const ScaledRows& rows, std::int32_t w, std::int32_t h,
                                double rho, int n_bins, int threads, Buffers& ws);

/// The pseudo-ordering alone (§2.5) of the `defined` free pixels (used 0) of f, whose largest
/// norm is max_grad: fills ws.order and ws.seed_runs. Shared by the gray and the colour
/// gradient.
void order_by_gradient(const Field& f, double max_grad, std::size_t defined, int n_bins,
                       Buffers& ws);

// --- lsd_color_gradient.cpp -----------------------------------------------------------------

/// The scaled rows of the three colour channels of an RGB(A) image, each sub-sampled as the
/// gray image would be (docs/lsd.md#colour-edges). Owns its channel copies and row caches.
class ColorScaledRows {
public:
    Status init(const ImageView& image, const LsdOptions& o, std::int32_t out_w, std::int32_t out_h);
    /// Row y of each channel into out[k][0 .. out_w); rows in increasing order.
    void row(std::int32_t y, double* const out[3]);

private:
    Image channel_[3];
    Buffers buffers_[3];  // each channel's sampling plan
    RowCache caches_[3];
    ScaledRows rows_[3];
};

/// compute_gradient_and_order for colour: Di Zenzo's gradient of the three channels (largest
/// eigenvalue of the colour structure tensor, its eigenvector oriented by the dominant channel),
/// then the same threshold and pseudo-ordering.
/// Fills ws.color_dir, ws.color_norm, ws.used (0 or 2) and the seed list; one thread (the colour
/// path is opt-in and not parallelised).
void compute_color_gradient_and_order(ColorScaledRows& rows, std::int32_t w, std::int32_t h,
                                      double rho, int n_bins, Buffers& ws);

// --- lsd_region.cpp -------------------------------------------------------------------------

/// Region growing from a seed (paper §3) with tolerance tol (cos_tol = cos(tol)): fills
/// `region`, marks its pixels used, returns the sum of its unit directions, whose angle
/// atan2(s, c) is the region angle.
Dir region_grow(const Field& f, Pixel seed, double tol, double cos_tol, Region& region);

/// Rectangle approximation of a region (paper §4.1).
Rect region_to_rect(const Field& f, const Region& region, double region_angle, double prec,
                    double p);

/// Rectangle refinement (paper §4.3): when the rectangle is too sparse, regrows the region with a
/// fitted tolerance and then shrinks it around the seed (releasing pixels). False when the
/// region is rejected. ("Refine" alone names Delaunay refinement elsewhere in ccm.)
bool refine_rectangle(const Field& f, Region& region, double prec, double p, double density_threshold,
            Rect& rect);

// --- lsd_nfa.cpp ----------------------------------------------------------------------------

/// -log10(NFA) of n pixels with k aligned at probability p, NT = 10^log_nt (paper §2.6).
double log_nfa(int n, int k, double p, double log_nt, std::vector<double>& log_gamma_table);

/// -log10(NFA) of a rectangle: counts its pixels and aligned pixels (paper §5).
double rect_log_nfa(const Field& f, const Rect& r, double log_nt,
                    std::vector<double>& log_gamma_table);

/// The five rectangle improvements (paper §5.1): returns the best -log10(NFA) and leaves the
/// best rectangle in `r`.
double rect_improve(const Field& f, Rect& r, double log_nt, double log_eps,
                    std::vector<double>& log_gamma_table);

/// lnΓ(x) for x > 0: Windschitl's formula above 15, Lanczos below (docs/lsd.md#nfa-and-log-gamma).
double log_gamma(double x);

}  // namespace lsd
}  // namespace ccm
