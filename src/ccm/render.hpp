// ccm/render.hpp — pictures of a coloured polygon mesh: a raster image at any resolution with
// exact box-filter anti-aliasing (the CCM paper's "rendered at any resolution": each output
// pixel is Σ_j Area(pixel ∩ F_j) c_j, computed by the same exact coverage as the fit, see
// coverage.hpp), an SVG document, an overlay of the mesh edges on the photo, and the label image
// of the superpixel-benchmark convention (Stutz et al., CVIU 2018).
//
// Colours come as `colors[j * channels + c]` on the 0..255 scale (ColorFit::colors), channels 1
// (gray) or 3 (RGB); values are clamped to 0..255 and rounded to nearest on output.
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/coverage.hpp"
#include "ccm/image.hpp"
#include "ccm/io.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ccm {

/// Largest and smallest accepted render scale (a further bound is limits.max_pixels).
inline constexpr double kMaxRenderScale = 64.0;
inline constexpr double kMinRenderScale = 1.0 / 64.0;

/// Output size for rendering a width x height mesh at `scale`: round(width · scale) x
/// round(height · scale), at least 1 x 1. invalid_argument for a scale that is NaN, infinite,
/// ≤ 0 or outside [kMinRenderScale, kMaxRenderScale]; limit_exceeded when the output would
/// exceed `limits`.
Status scaled_size(std::int32_t width, std::int32_t height, double scale, const Limits& limits,
                   std::int32_t& out_width, std::int32_t& out_height);

struct RenderOptions {
    /// Used at the output resolution (tiling tolerance, limits). The tolerance is in output
    /// pixels, so it is scaled by the output/input area ratio internally.
    CoverageOptions coverage;
    /// Threads filling the output pixels (row bands), >= 1; the same image for every count.
    int threads = 1;
};

/// Renders `mesh`, which tiles [0, width] x [0, height], into an out_width x out_height 8-bit
/// image with `channels` channels (the mesh is scaled by out_width / width horizontally and
/// out_height / height vertically, so any aspect works). Exact box-filter anti-aliasing.
/// Errors: those of compute_coverage at the output size; invalid_argument when channels is not
/// 1 or 3, colors.size() != faces × channels, a colour is NaN, or options.threads < 1.
Status render_mesh(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                   const std::vector<double>& colors, std::int32_t channels, std::int32_t out_width,
                   std::int32_t out_height, const RenderOptions& options, Image& out);

/// The same picture from a coverage already computed at the output size (e.g. the pipeline's
/// PipelineResult::coverage when the output has the image's size): no second coverage pass.
/// Each pixel is Σ area × colour over its faces, rounded, as render_mesh does. Errors:
/// invalid_argument for an empty coverage or colours that do not fit it (as render_mesh), or
/// threads < 1. `threads` as RenderOptions::threads.
Status render_coverage(const Coverage& coverage, const std::vector<double>& colors, std::int32_t channels,
                       Image& out, int threads = 1);

/// render_coverage's picture written as a PNG file, its rows made band by band as the encoder
/// takes them (write_png_rows, io.hpp, on options.threads threads): the bytes of write_image
/// on render_coverage's image, which is never held (1 or 3 bytes per pixel: 12 MB for a 4 MP
/// colour photo). Errors: render_coverage's, then write_image's.
Status write_coverage_png(const Coverage& coverage, const std::vector<double>& colors, std::int32_t channels,
                          const std::string& path, const PngOptions& options);

struct SvgOptions {
    double stroke_width_px = 0.0;  ///< > 0: outline every face
    Rgb8 stroke{0, 0, 0};
};

/// SVG of the mesh: viewBox "0 0 width height" in image pixels (y down), one
/// <polygon id="f<index>"> per face in index order, filled with its clamped, rounded colour.
/// Errors: invalid_argument for bad sizes, channels, colour count, or a face with an invalid
/// vertex index; `out` is then empty. (Geometry is not validated: use compute_coverage for
/// that.) The text is written into `out`'s storage, so a reused string takes no new memory.
Status render_svg(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                  const std::vector<double>& colors, std::int32_t channels, const SvgOptions& options,
                  std::string& out);

struct OverlayOptions {
    double line_width_px = 1.0;                ///< in image pixels, > 0
    Rgb8 color{255, 48, 48};                   ///< mesh edges
    Rgb8 constrained_color{48, 200, 255};      ///< edges listed in mesh.constrained_edges
    double opacity = 1.0;                      ///< in [0, 1]
    /// Threads drawing the edges (row bands), >= 1; the same image for every count.
    int threads = 1;
};

/// The photo (any sample type, gray or colour; converted with to_u8, gray replicated) as 8-bit
/// RGB with every mesh edge drawn over it as a line of the given width with square caps, its
/// pixel coverage exact (box-filter anti-aliasing), blended with alpha = opacity · coverage.
/// Constrained edges are drawn last, in the second colour. Mesh coordinates are in the photo's
/// pixel frame. Errors: invalid_argument for an invalid photo or options, a bad vertex index or
/// a non-finite vertex of an edge that is drawn.
Status render_overlay(const ImageView& photo, const PolygonMesh& mesh, const OverlayOptions& options,
                      Image& out);

/// render_overlay's picture written as a PNG file, its rows drawn band by band as the encoder
/// takes them (write_png_rows, io.hpp, on png.threads threads; options.threads is
/// render_overlay's own and not used here): the bytes of write_image on render_overlay's image,
/// which is never held (3 bytes per pixel: 12 MB for a 4 MP photo). Errors: render_overlay's,
/// before the file is opened, then write_png_rows's.
Status write_overlay_png(const ImageView& photo, const PolygonMesh& mesh, const OverlayOptions& options,
                         const std::string& path, const PngOptions& png);

/// Label of every pixel (row-major): the face with the largest area in it, ties to the lower
/// index; kNoIndex for a pixel no face covers.
Status compute_labels(const Coverage& coverage, std::vector<std::uint32_t>& labels);
/// The labels as a 16-bit one-channel image (write it as PGM or PNG with write_image).
/// limit_exceeded when there are more than 65535 faces (or an uncovered pixel exists, which
/// would need the value 65535 as "none": invalid_argument).
Status labels_to_image(const std::vector<std::uint32_t>& labels, std::int32_t width,
                       std::int32_t height, Image& out);
/// The labels as CSV: one line per image row, comma-separated, no header (the convention of
/// the superpixel benchmark of Stutz et al.). Uncovered pixels are written as -1.
Status labels_to_csv(const std::vector<std::uint32_t>& labels, std::int32_t width,
                     std::int32_t height, std::string& out);

}  // namespace ccm
