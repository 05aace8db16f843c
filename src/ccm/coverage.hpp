// ccm/coverage.hpp — exact pixel coverage of a polygon mesh: a_pj = Area(B_p ∩ F_j), the matrix
// of Definition 1 of the CCM paper (Forsythe, Kurlin, Fitzgibbon, ISVC 2016), computed exactly up
// to floating-point rounding (no sampling, no pixel centres).
//
// Method (docs/coverage.md#signed-area-accumulation): every directed polygon edge
// is cut at the pixel rows and columns it crosses; each piece adds, to the cell it lies in, its
// signed height and the signed area between it and the cell's right side. A sweep along each row
// turns these into the exact area of the polygon inside every cell the boundary touches, and
// whole-pixel runs in between. Cost O(pixels covered + perimeter in pixels) per polygon; works for
// any simple polygon, convex or not. Each polygon is processed in coordinates relative to the
// integer corner of its bounding box, so the rounding error does not grow with the image size.
//
// Storage is pixel-major, because every consumer (least squares, rendering, labels) loops over
// pixels: one 32-bit word per pixel holds the face when a single face covers the whole pixel (the
// usual case), or points into the (face, area) lists of the pixels on face boundaries, which end
// where a bit per entry says. Memory ≈ 4 bytes per pixel + 12⅛ bytes per (boundary pixel, face)
// pair.
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace ccm {

/// Checks compute_coverage performs, with their tolerances.
struct CoverageOptions {
    /// Tiling test: for every pixel, |Σ_j a_pj − 1| must be ≤ this (in pixel areas); larger
    /// deviations are reported as a gap (< 1) or an overlap (> 1). Double-precision meshes with
    /// shared vertices are off by ~1e-12; meshes stored in single precision need ~1e-4.
    double tiling_tolerance_px2 = 1e-7;
    /// Off: skip the tiling test (e.g. for a mesh that covers only part of the image; pixels no
    /// face covers then have an empty list). Overlaps of whole pixels are still reported.
    bool check_tiling = true;
    /// Faces with at most this many vertices are tested for simplicity exactly (O(V²) orient2d
    /// tests: no edge may touch a non-adjacent edge, no vertex may repeat, no edge may fold back).
    /// Larger faces are only checked by their winding numbers (every pixel covered 0..1 times by
    /// each face, the tiling test), which catches every self-overlap that changes any area.
    std::uint32_t max_vertices_simple_check = 256;
    /// Vertices at most this far outside the image rectangle (rounding residue of an earlier
    /// stage, e.g. -1e-13) are treated as lying on its border; farther out is an error.
    double outside_tolerance_px = 1e-9;
    Limits limits;
};

/// The faces covering one pixel and their areas (in pixel areas, each in (0, 1]).
struct PixelCoverage {
    const std::uint32_t* faces = nullptr;
    const double* areas = nullptr;
    std::uint32_t count = 0;
};

namespace detail {
/// The index of the lowest set bit of w != 0 (C++17 has no std::countr_zero).
inline unsigned lowest_set_bit(std::uint64_t w) {
#if defined(__GNUC__) || defined(__clang__)
    return static_cast<unsigned>(__builtin_ctzll(w));
#else
    unsigned n = 0;
    for (; (w & 1u) == 0; w >>= 1) ++n;
    return n;
#endif
}
}  // namespace detail

/// A run of pixels along a row of a Coverage: from pixel x of the row to the pixel before the
/// next run's x (the row's last run: to the row's end).
struct CoverageRun {
    std::uint32_t x = 0;
    /// A face that covers every pixel of the run whole; or Coverage::kMixed | e: every pixel of
    /// the run has a list of entries (several faces, or one face covering only part of it), the
    /// first pixel's starting at entry e and each next pixel's where the one before ends; or
    /// Coverage::kUncovered.
    std::uint32_t value = 0;
};
inline bool operator==(const CoverageRun& a, const CoverageRun& b) { return a.x == b.x && a.value == b.value; }
inline bool operator!=(const CoverageRun& a, const CoverageRun& b) { return !(a == b); }

/// Sparse exact coverage of a width x height image by the faces of a mesh, row by row: each row
/// a sequence of runs (CoverageRun), each pixel of a run either covered whole by one face or
/// given its own list of (face, area) entries. Runs rather than a word per pixel: inside the
/// faces whole pixels repeat along a row, and a busy 4-megapixel mesh has about 500,000 runs,
/// 8 bytes each, against 16 MB for a word per pixel (docs/coverage.md#layout).
/// Invariant after compute_coverage succeeded with check_tiling: for every pixel the areas sum to
/// 1 within the tolerance, and every listed area is > 0.
struct Coverage {
    std::int32_t width = 0;
    std::int32_t height = 0;
    std::uint32_t face_count = 0;

    /// Flag in CoverageRun::value: the low 31 bits are the index of an entry in `mixed_faces` /
    /// `mixed_areas` instead of naming a face.
    static constexpr std::uint32_t kMixed = 0x80000000u;
    /// CoverageRun::value of pixels no face covers (only without check_tiling).
    static constexpr std::uint32_t kUncovered = 0xFFFFFFFFu;
    static constexpr double kUnitArea = 1.0;
    /// A run of listed pixels holds at most this many, so that at() walks at most this many lists
    /// less one (a horizontal edge can make a whole row listed).
    static constexpr std::size_t kMaxListedRun = 16;

    /// The runs of every row, row after row; within a row by x, the first at x = 0, no two
    /// neighbours alike (two runs of listed pixels side by side only when the first holds
    /// kMaxListedRun pixels).
    std::vector<CoverageRun> runs;
    /// height + 1 entries: row y's runs are runs[row_runs[y] .. row_runs[y + 1]).
    std::vector<std::size_t> row_runs;
    /// The listed pixels' lists of (face, area) entries, one after the other in pixel order, each
    /// sorted by face index.
    std::vector<std::uint32_t> mixed_faces;
    std::vector<double> mixed_areas;
    /// Where the lists end: bit e % 64 of word e / 64 is set when entry e is the last of its
    /// pixel's list. A bit per entry rather than an offset per listed pixel (32 bits, about 16
    /// per entry): the busiest meshes have more than a million entries.
    std::vector<std::uint64_t> mixed_list_ends;

    std::size_t pixel_count() const {
        return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    }
    /// Whether the rows are there: a coverage compute_coverage made (an empty Coverage{} has none).
    bool has_rows() const {
        return width > 0 && height > 0 && row_runs.size() == static_cast<std::size_t>(height) + 1 &&
               row_runs.back() == runs.size();
    }
    /// One past the last entry of the list that starts at entry `first`. Pre: `first` starts a
    /// list.
    std::size_t mixed_list_end(std::size_t first) const {
        std::size_t e = first;
        std::uint64_t bits = mixed_list_ends[e / 64] >> (e % 64);
        while (bits == 0) {  // a list longer than what is left of the word
            e = (e | 63) + 1;
            bits = mixed_list_ends[e / 64];
        }
        return e + detail::lowest_set_bit(bits) + 1;
    }
    /// Row y (Pre: 0 <= y < height, has_rows()) from left to right: whole(x0, x1, face) for each
    /// run of pixels [x0, x1) that `face` covers whole, and listed(x, pc) for each other pixel,
    /// with its (face, area) list (count 0 for an uncovered pixel). The lists come in the
    /// entries' order.
    template <typename Whole, typename Listed>
    void for_each_run(std::int32_t y, Whole&& whole, Listed&& listed) const {
        const std::size_t last = row_runs[static_cast<std::size_t>(y) + 1];
        for (std::size_t k = row_runs[static_cast<std::size_t>(y)]; k < last; ++k) {
            const CoverageRun& r = runs[k];
            const std::uint32_t x1 = k + 1 < last ? runs[k + 1].x : static_cast<std::uint32_t>(width);
            if ((r.value & kMixed) == 0) {
                whole(r.x, x1, r.value);
            } else if (r.value == kUncovered) {
                for (std::uint32_t x = r.x; x < x1; ++x) listed(x, PixelCoverage{});
            } else {
                std::size_t e = r.value & ~kMixed;
                for (std::uint32_t x = r.x; x < x1; ++x) {
                    const std::size_t end = mixed_list_end(e);
                    listed(x, PixelCoverage{mixed_faces.data() + e, mixed_areas.data() + e,
                                            static_cast<std::uint32_t>(end - e)});
                    e = end;
                }
            }
        }
    }
    /// visit(x, pc) for every pixel of row y from left to right (Pre as for_each_run), a whole
    /// pixel as a list of its face with area 1, as at() gives it.
    template <typename Visit>
    void for_each_pixel(std::int32_t y, Visit&& visit) const {
        for_each_run(
            y,
            [&](std::uint32_t x0, std::uint32_t x1, const std::uint32_t& face) {
                for (std::uint32_t x = x0; x < x1; ++x) visit(x, PixelCoverage{&face, &kUnitArea, 1});
            },
            visit);
    }
    /// The (face, area) list of pixel `p` = y * width + x, found by a binary search among row
    /// y's runs (the walks above are the way through many pixels). Pre: p < pixel_count(),
    /// has_rows().
    PixelCoverage at(std::size_t p) const {
        const std::size_t w = static_cast<std::size_t>(width);
        const std::size_t y = p / w;
        const std::uint32_t x = static_cast<std::uint32_t>(p % w);
        // The last run starting at or before x (the row's first starts at 0).
        const CoverageRun* r = std::upper_bound(runs.data() + row_runs[y], runs.data() + row_runs[y + 1], x,
                                                [](std::uint32_t px, const CoverageRun& run) { return px < run.x; }) -
                               1;
        if (r->value == kUncovered) return {};
        if ((r->value & kMixed) == 0) return {&r->value, &kUnitArea, 1};
        std::size_t e = r->value & ~kMixed;
        for (std::uint32_t before = r->x; before < x; ++before) e = mixed_list_end(e);
        return {mixed_faces.data() + e, mixed_areas.data() + e, static_cast<std::uint32_t>(mixed_list_end(e) - e)};
    }
    /// Number of pixels with a list (several faces, or a partial face): the lists' ends.
    std::size_t mixed_pixel_count() const {
        std::size_t n = 0;
        for (std::uint64_t w : mixed_list_ends)
            for (; w != 0; w &= w - 1) ++n;
        return n;
    }
    /// Heap bytes held (for memory reports).
    std::size_t bytes() const {
        return runs.capacity() * sizeof(CoverageRun) + row_runs.capacity() * sizeof(std::size_t) +
               mixed_faces.capacity() * 4 + mixed_areas.capacity() * 8 + mixed_list_ends.capacity() * 8;
    }
};

/// Exact coverage of the image rectangle [0, width] x [0, height] (pixel (x, y) = [x, x+1] x
/// [y, y+1]) by the faces of `mesh`.
/// Pre (each violation → invalid_argument naming the face / vertex / pixel): width, height ≥ 1
/// and within options.limits (else limit_exceeded); at least one face and fewer than 2^31; every
/// vertex finite and inside the rectangle (up to options.outside_tolerance_px); every face has ≥ 3 valid vertex indices, is simple
/// (see CoverageOptions), positively oriented (core.hpp) and of non-zero area; the faces tile the
/// rectangle (no gap, no overlap) within options.tiling_tolerance_px2.
/// On error `out` is left empty. Deterministic: same input bits, same output bits.
Status compute_coverage(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                        const CoverageOptions& options, Coverage& out);

/// The same matrix face by face (the transpose of Coverage's layout): face j touches pixels
/// pixels[offsets[j] .. offsets[j+1]) in increasing order, with the areas alongside. For callers
/// that work per superpixel (statistics, bounding boxes, per-face masks). ~12 bytes per
/// (pixel, face) pair.
struct FaceCoverage {
    std::vector<std::uint32_t> offsets;  ///< face_count + 1 entries
    std::vector<std::uint32_t> pixels;   ///< y * width + x
    std::vector<double> areas;
};
/// Builds `out` from `coverage` in O(pixels + entries). invalid_argument for an empty coverage.
Status face_major(const Coverage& coverage, FaceCoverage& out);

/// Exact area of polygon ∩ pixel for one polygon (any orientation, simple), for callers that
/// draw shapes (overlay lines, custom renderers). Appends (pixel index y * width + x, area) for
/// every pixel of the width x height image with non-zero area; parts outside the image are
/// clipped away. invalid_argument for non-finite points or fewer than 3 points.
struct PixelArea {
    std::uint32_t pixel = 0;
    double area = 0.0;
};
Status polygon_pixel_areas(const std::vector<Vec2>& polygon, std::int32_t width,
                           std::int32_t height, std::vector<PixelArea>& out);

class PolygonMoments;
/// The clipper's and the rasteriser's buffers, kept across polygons by a caller that computes
/// many (the overlay draws one per mesh edge; PolygonMoments::add takes one as its Workspace):
/// one per thread.
class PixelAreaWorkspace {
public:
    PixelAreaWorkspace();
    ~PixelAreaWorkspace();
    PixelAreaWorkspace(PixelAreaWorkspace&&) noexcept;
    PixelAreaWorkspace& operator=(PixelAreaWorkspace&&) noexcept;

private:
    friend Status polygon_pixel_areas_in_rows(const Vec2*, std::size_t, std::int32_t, std::int32_t, std::int32_t,
                                              std::int32_t, PixelAreaWorkspace&, std::vector<PixelArea>&);
    friend class PolygonMoments;
    struct Buffers;
    std::unique_ptr<Buffers> buffers_;
};
/// polygon_pixel_areas of the n points at `polygon`, with the buffers of `workspace`: the same
/// areas in the same order.
Status polygon_pixel_areas(const Vec2* polygon, std::size_t n, std::int32_t width, std::int32_t height,
                           PixelAreaWorkspace& workspace, std::vector<PixelArea>& out);
/// polygon_pixel_areas' entries in the rows [first_row, end_row) only, the same areas in the same
/// order: each row of the rasterisation is computed from the edges that cross it alone, so only
/// those rows are computed. For a caller that draws a picture band by band (the overlay's PNG),
/// which so rasterises each row of a polygon once.
Status polygon_pixel_areas_in_rows(const Vec2* polygon, std::size_t n, std::int32_t width, std::int32_t height,
                                   std::int32_t first_row, std::int32_t end_row, PixelAreaWorkspace& workspace,
                                   std::vector<PixelArea>& out);

/// Exact moments of polygons over an image, for costs of candidate faces (the error objective,
/// docs/error-mesh.md): for a simple polygon P with a = Area(B_p ∩ P), the sums Σa, Σa·I_c and
/// Σa·I_c² over the pixels p and channels c, from the same exact rasterisation as
/// compute_coverage (docs/coverage.md#signed-area-accumulation). Whole pixel runs are summed from
/// per-row prefix sums, so a polygon costs O(its perimeter in pixels), not O(its area).
class PolygonMoments {
public:
    PolygonMoments();
    ~PolygonMoments();
    PolygonMoments(PolygonMoments&&) noexcept;
    PolygonMoments& operator=(PolygonMoments&&) noexcept;
    /// `samples`: width x height pixels, row-major, `channels` (1 to 4) interleaved, finite.
    /// invalid_argument when the sizes do not match or a sample is not finite; the object is then
    /// empty (channels() == 0).
    Status reset(std::vector<float> samples, std::int32_t channels, std::int32_t width,
                 std::int32_t height);
    std::int32_t channels() const { return channels_; }
    /// Values per moment record: Σa, then Σa·I_c for every channel, then Σa·I_c².
    std::size_t stride() const { return 1 + 2 * static_cast<std::size_t>(channels_); }
    /// The rasteriser's buffers for add, reused across polygons. add without one uses the
    /// object's own; threads that add at once each pass a workspace of their own (add only reads
    /// the object then).
    using Workspace = PixelAreaWorkspace;
    /// Adds the moments of the simple polygon pts[0..n-1] (either orientation; parts outside the
    /// image count for nothing) to m[0 .. stride()). Fewer than 3 points, a point that is not
    /// finite or farther than 1e9 from the origin in x or y (polygon_pixel_areas refuses the same),
    /// or an empty object, add nothing.
    void add(const Vec2* pts, std::size_t n, double* m) { add(pts, n, m, workspace_); }
    void add(const Vec2* pts, std::size_t n, double* m, Workspace& workspace) const;
    /// Adds weight × the moments of the whole pixels x0 .. x1-1 of row y (each pixel counted
    /// with area 1) to m[0 .. stride()), from the per-row prefix sums: O(channels), whatever the
    /// run's length. Pre: 0 <= y < height, 0 <= x0 <= x1 <= width.
    void add_row_run(std::int32_t y, std::int32_t x0, std::int32_t x1, double weight, double* m) const;
    /// Sample of channel c at pixel y * width + x. Pre: both in range.
    float sample(std::size_t pixel, std::int32_t c) const { return samples_[pixel * channels_ + c]; }

private:
    std::vector<float> samples_;
    // Per row and prefix position x = 0..W, per channel: the sum of I, then of I², over the
    // pixels left of x. The two sums of one position lie side by side so that a run's ends
    // (add_row_run) touch one or two cache lines, not four: the table is tens of MB, and the
    // error objective reads it in cost order, all over the image.
    std::vector<double> prefix_;
    std::int32_t channels_ = 0, width_ = 0, height_ = 0;
    Workspace workspace_;
};

}  // namespace ccm
