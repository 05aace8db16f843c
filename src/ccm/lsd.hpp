// ccm/lsd.hpp — LSD, the Line Segment Detector (R. Grompone von Gioi, J. Jakubowicz, J.-M. Morel,
// G. Randall, "LSD: a Line Segment Detector", Image Processing On Line 2, 2012), written for ccm
// from the paper. Same parameters, defaults and output convention as the reference LSD 1.6.
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/image.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace ccm {

/// Parameters of LSD 1.6, with its defaults.
struct LsdOptions {
    double scale = 0.8;                 ///< image scale before detection (Gaussian sub-sampling)
    double sigma_scale = 0.6;           ///< Gaussian sigma = sigma_scale / scale (when scale < 1)
    double quant = 2.0;                 ///< bound to the quantisation error on the gradient norm
    double angle_tolerance_deg = 22.5;  ///< gradient angle tolerance (LSD's ang_th)
    double log_eps = 0.0;               ///< detection threshold: -log10(NFA) > log_eps
    double density_threshold = 0.7;     ///< minimal density of region points in the rectangle
    int n_bins = 1024;                  ///< bins in the pseudo-ordering of gradient magnitudes
    /// Colour input (3 or 4 channels) only: detect on the gradient of the colour structure
    /// tensor (Di Zenzo 1986) instead of the gray image's, so that edges between colours of
    /// equal luminance are found (docs/lsd.md#colour-edges). Off: LSD 1.6's gray detector.
    bool color_gradient = false;
    /// Threads for the data-parallel steps (the sub-sampling and the gradient field), >= 1. The
    /// output is the same, bit for bit, for every count (docs/threads.md).
    int threads = 1;
    /// Bounds on the input and on the scaled image (a huge `scale` is refused, not allocated).
    Limits limits{};
};

/// A detected segment, in LSD 1.6's frame: the origin is the centre of pixel (0, 0), so add 0.5
/// to both coordinates to reach ccm's pixel-corner frame (core.hpp).
struct Segment {
    Vec2 a;
    Vec2 b;
    double width = 0.0;    ///< width of the fitted rectangle, pixels of the input image
    double p = 0.0;        ///< angle precision (tolerance / 180°)
    double log_nfa = 0.0;  ///< -log10(NFA); larger is more meaningful
};

/// Which pixel of the *scaled* image (the one LSD works on: ceil(width * scale) x
/// ceil(height * scale)) belongs to which detected segment, as LSD 1.6's -R output:
/// labels[x + y * width] is 0 for "no segment" and i + 1 for segments[i].
struct LsdRegionImage {
    std::int32_t width = 0;
    std::int32_t height = 0;
    std::vector<std::int32_t> labels;
};

namespace lsd {
struct Buffers;          ///< implementation detail: the scratch buffers (src/lsd/)
struct WorkspaceAccess;  ///< implementation detail: how src/lsd/ reaches them
}  // namespace lsd

/// Scratch memory of the detector. Its per-pixel buffers (the scaled image and the marks, most
/// of it) are kept between calls, so that detecting segments in many images (or video frames)
/// allocates them only when an image is larger than any before; the smaller buffers of single
/// steps are given back when their step ends, which keeps the peak low (docs/lsd.md). Opaque:
/// its buffers are an implementation detail. Not thread-safe: use one workspace per thread.
/// Movable, not copyable.
class LsdWorkspace {
public:
    LsdWorkspace();
    ~LsdWorkspace();
    LsdWorkspace(LsdWorkspace&&) noexcept;
    LsdWorkspace& operator=(LsdWorkspace&&) noexcept;
    LsdWorkspace(const LsdWorkspace&) = delete;
    LsdWorkspace& operator=(const LsdWorkspace&) = delete;

    /// Bytes currently reserved by the scratch buffers (capacity, not size). A call gives back
    /// the buffers of its early steps before the later ones allocate, so after it this is less
    /// than peak_bytes().
    std::size_t reserved_bytes() const;
    /// The most the scratch buffers reserved at once during the last call: the detector's peak
    /// heap use apart from the output vectors and the candidate rectangles in flight.
    std::size_t peak_bytes() const;
    /// Releases all scratch memory.
    void clear();

private:
    friend struct lsd::WorkspaceAccess;
    std::unique_ptr<lsd::Buffers> buffers_;
};

/// Detects line segments in `image` with LSD 1.6's algorithm and parameters, replacing the
/// contents of `segments`. Segments come in detection order (LSD 1.6's order), in LSD's
/// centre-origin frame of the input image (see Segment).
///
/// Input: any valid view (check_view). u8 samples are used as they are, u16 samples are divided by
/// 257 (so a 16-bit image behaves as the 8-bit one it rounds to), f32 samples are read on the
/// 0..255 scale. One channel is the gray level; gray+alpha uses the gray channel; RGB(A) is
/// converted to luma as ccm::to_gray does (BT.601 weights, rounded for integer types). Alpha is
/// ignored.
///
/// Errors (segments left empty unless stated): invalid_argument for an empty or malformed view,
/// a NaN or infinite float sample, or an option outside LSD's domain (scale <= 0, sigma_scale <= 0,
/// quant < 0, angle_tolerance_deg outside (0, 180), density_threshold outside [0, 1],
/// n_bins <= 0, threads < 1, any non-finite option); limit_exceeded when the input, the scaled
/// image or the Gaussian kernel (tiny scale or huge sigma_scale) is larger than options.limits
/// allow;
/// budget_exhausted when more than limits.max_segments segments are found (the first
/// max_segments are kept). Images too small to hold a segment (fewer than 2 scaled pixels in
/// either direction, or constant) give an empty result and ok.
Status detect_segments(const ImageView& image, const LsdOptions& options,
                       std::vector<Segment>& segments);

/// The same, with reusable scratch memory and, when `region` is not null, the region image
/// (the scaled image's size; empty on error, except budget_exhausted, where it labels the
/// segments kept).
Status detect_segments(const ImageView& image, const LsdOptions& options,
                       std::vector<Segment>& segments, LsdWorkspace& workspace,
                       LsdRegionImage* region = nullptr);

}  // namespace ccm
