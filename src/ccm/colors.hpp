// ccm/colors.hpp — the colours c_j of a polygon mesh that minimise the reconstruction error of
// Definition 1 of the CCM paper (Forsythe, Kurlin, Fitzgibbon, ISVC 2016; docs/colors.md):
//
//     RE = Σ_p ( I(p) − Σ_j a_pj c_j )²,    a_pj = Area(pixel p ∩ face j)  (coverage.hpp),
//
// and its normalised form nRMS = 100 · sqrt(RE / n) / 255 (percent of the 8-bit range).
//
// Solver: the normal equations (AᵀA) c = Aᵀ I, assembled sparse (faces are coupled only through
// the pixels they share), solved by conjugate gradients with a Jacobi preconditioner, started
// from the area-weighted means (already the exact answer for faces made of whole pixels); when
// Jacobi has not converged within half of max_iterations (many tiny faces sharing pixels), the
// remaining steps use symmetric Gauss–Seidel. One matrix, one solve per channel.
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/coverage.hpp"
#include "ccm/image.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ccm {

struct FitOptions {
    /// Stopping rule, per channel: stop when ‖b − M c‖₂ ≤ relative_tolerance · ‖b‖₂ (M, b the
    /// regularised normal equations), or after max_iterations conjugate-gradient steps.
    double relative_tolerance = 1e-10;
    std::uint32_t max_iterations = 1000;
    /// λ ≥ 0: the fit minimises RE + λ Σ_j area_j (c_j − mean_j)², where mean_j is face j's
    /// area-weighted mean. With λ > 0 the matrix AᵀA + λ diag(area) is positive definite even
    /// when faces are indistinguishable (two faces inside the same pixels have proportional
    /// columns of A): such faces keep colours near their means. The pull is relative λ for a
    /// face of whole pixels (diag ≈ area) but ~λ / area for a tiny face (diag ≈ area²), so only
    /// faces too small to matter are affected. 0 gives the plain least squares (may not converge
    /// when AᵀA is singular).
    double regularization = 1e-9;
    /// Threads, >= 1: the error passes run in bands of rows and the channels' solves side by
    /// side. The result is the same, bit for bit, for every count (docs/threads.md).
    int threads = 1;
};

/// Result of fit_colors. Colours are on the 0..255 scale (16-bit images are divided by 257),
/// unclamped (least squares can overshoot at thin faces; renderers clamp).
struct ColorFit {
    std::int32_t channels = 0;       ///< 1 (gray, gray+alpha) or 3 (RGB, RGBA); alpha is ignored
    std::uint32_t face_count = 0;
    std::vector<double> colors;      ///< face_count × channels, face-major: colors[j * channels + c]
    std::vector<double> mean_colors; ///< area-weighted means, same layout
    std::vector<double> face_areas;  ///< Σ_p a_pj, in pixels

    std::size_t samples = 0;  ///< n = pixels × channels
    double re = 0.0;          ///< RE of `colors`, summed over channels
    double rms = 0.0;         ///< sqrt(RE / n)
    double nrms = 0.0;        ///< 100 · rms / 255, percent
    double re_mean = 0.0;     ///< the same three for `mean_colors`
    double rms_mean = 0.0;
    double nrms_mean = 0.0;

    std::uint32_t iterations = 0;    ///< CG steps (the largest over channels)
    double relative_residual = 0.0;  ///< ‖b − M c‖ / ‖b‖ at the end (the largest over channels)
    bool converged = false;          ///< every channel met relative_tolerance
};

/// nRMS in percent from RE and the number of samples n (0 when n is 0).
inline double nrms_percent(double re, std::size_t n) {
    return n == 0 ? 0.0 : 100.0 * std::sqrt(re / static_cast<double>(n)) / 255.0;
}

/// Least-squares colours of the faces of `coverage` for `image` (same width and height).
/// Errors: invalid_argument when the sizes differ, the image view is invalid, has a NaN or
/// infinite sample, or the options are out of range (negative or NaN tolerance / λ,
/// threads < 1). Not reaching the tolerance within max_iterations is not an error: the colours are still the best
/// iterate (never worse than the means in RE, up to rounding) and `converged` is false.
/// Deterministic.
Status fit_colors(const Coverage& coverage, const ImageView& image, const FitOptions& options,
                  ColorFit& out);

/// fit_colors of several images over one coverage: outs[i] is exactly (bit for bit) what
/// fit_colors(coverage, images[i], options, outs[i]) gives, for `count` ≥ 1 images and `outs`
/// pointing to `count` results. Faster than separate calls: the pixels are read in one pass for
/// all images, and the normal matrix (which depends on the coverage only) is assembled once;
/// e.g. a colour photo and its gray version. Errors as fit_colors (any image failing makes the
/// call fail; every out is then reset), and invalid_argument when count is 0.
Status fit_colors(const Coverage& coverage, const ImageView* images, std::size_t count,
                  const FitOptions& options, ColorFit* outs);

/// RE = Σ_p Σ_c (I_c(p) − Σ_j a_pj colors[j * channels + c])² for any colours, e.g. to score
/// colours chosen by another method. `channels` must be 1 or 3 and match the image as in
/// fit_colors. Evaluated directly, never as IᵀI − cᵀb (which cancels badly).
Status reconstruction_error(const Coverage& coverage, const ImageView& image,
                            const std::vector<double>& colors, std::int32_t channels, double& re);

}  // namespace ccm
