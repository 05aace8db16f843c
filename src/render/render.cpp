// render/render.cpp — the coloured mesh as a raster image at any resolution (exact box-filter
// anti-aliasing through compute_coverage at the output size), as SVG, and as label images
// (render.hpp). Written for ccm.
//
// Scaling: a vertex (x, y) maps to (x · out_w / w, y · out_h / h), multiplied before dividing,
// so the image corners map exactly onto the output corners ((w · out_w) / w is exact for
// integers) and vertices shared by faces stay shared: the scaled mesh still tiles.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/render.hpp"

#include "ccm/detail/parallel.hpp"
#include "render/to_byte.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ccm {
namespace {

using render_detail::to_byte;

Status bad(const std::string& m) { return Status::error(StatusCode::invalid_argument, m); }

Status check_colors(std::size_t faces, const std::vector<double>& colors, std::int32_t channels,
                    const char* what) {
    if (channels != 1 && channels != 3)
        return bad(std::string(what) + ": colours must have 1 or 3 channels, not " + std::to_string(channels));
    if (colors.size() != faces * static_cast<std::size_t>(channels))
        return bad(std::string(what) + ": " + std::to_string(colors.size()) + " colour values for " +
                   std::to_string(faces) + " faces x " + std::to_string(channels) + " channels");
    for (std::size_t i = 0; i < colors.size(); ++i)
        if (std::isnan(colors[i]))
            return bad(std::string(what) + ": colour of face " + std::to_string(i / channels) + " is NaN");
    return Status::success();
}

// Rows [y0, y1) of the reconstruction into dst (tightly packed): each pixel Σ area × colour over
// the faces covering it, rounded (the box filter). A run of whole pixels of one face is that
// face's colour, rounded once (0 + 1 · c is c exactly: the same bytes as the sum).
void fill_rows(const Coverage& cov, const std::vector<double>& colors, std::int32_t channels, std::size_t y0,
               std::size_t y1, std::uint8_t* dst) {
    const std::size_t w = static_cast<std::size_t>(cov.width);
    const std::size_t nc = static_cast<std::size_t>(channels);
    for (std::size_t y = y0; y < y1; ++y, dst += w * nc) {
        cov.for_each_run(
            static_cast<std::int32_t>(y),
            [&](std::uint32_t x0, std::uint32_t x1, std::uint32_t face) {
                std::uint8_t bytes[3];
                for (std::size_t c = 0; c < nc; ++c) bytes[c] = to_byte(colors[face * nc + c]);
                for (std::size_t x = x0; x < x1; ++x)
                    for (std::size_t c = 0; c < nc; ++c) dst[x * nc + c] = bytes[c];
            },
            [&](std::uint32_t x, const PixelCoverage& pc) {
                for (std::size_t c = 0; c < nc; ++c) {
                    double v = 0;
                    for (std::uint32_t k = 0; k < pc.count; ++k) v += pc.areas[k] * colors[pc.faces[k] * nc + c];
                    dst[x * nc + c] = to_byte(v);
                }
            });
    }
}

// The whole reconstruction. Pixels are independent, so bands of rows run on `threads` threads
// with the same bytes.
Status fill_from_coverage(const Coverage& cov, const std::vector<double>& colors, std::int32_t channels,
                          const Limits& limits, int threads, Image& out) {
    if (threads < 1) return bad("render: threads must be >= 1");
    Status st = out.resize(cov.width, cov.height, channels, SampleType::u8, limits);
    if (!st) return st;
    std::uint8_t* px = out.u8_data();
    const std::size_t w = static_cast<std::size_t>(cov.width);
    const std::size_t h = static_cast<std::size_t>(cov.height);
    detail::parallel_for(threads, detail::band_count(h), [&](std::size_t band, std::size_t) {
        const std::size_t y0 = band * detail::kRowsPerBand;
        const std::size_t y1 = std::min(h, y0 + detail::kRowsPerBand);
        fill_rows(cov, colors, channels, y0, y1, px + y0 * w * static_cast<std::size_t>(channels));
    });
    return Status::success();
}

// render_coverage's checks of its inputs.
Status check_coverage_colors(const Coverage& coverage, const std::vector<double>& colors, std::int32_t channels) {
    if (!coverage.has_rows()) return bad("render: the coverage is empty or inconsistent");
    return check_colors(coverage.face_count, colors, channels, "render");
}

}  // namespace

Status scaled_size(std::int32_t width, std::int32_t height, double scale, const Limits& limits,
                   std::int32_t& out_width, std::int32_t& out_height) {
    out_width = out_height = 0;
    if (width <= 0 || height <= 0)
        return bad("render: image size " + std::to_string(width) + "x" + std::to_string(height) + " is empty");
    if (!std::isfinite(scale) || !(scale >= kMinRenderScale && scale <= kMaxRenderScale)) {
        return bad("render: scale " + format_double(scale) + " is outside [1/64, 64]");
    }
    const double w = std::max(1.0, std::round(width * scale));
    const double h = std::max(1.0, std::round(height * scale));
    if (w > limits.max_dimension || h > limits.max_dimension || w * h > static_cast<double>(limits.max_pixels))
        return Status::error(StatusCode::limit_exceeded,
                             "render: output " + std::to_string(static_cast<long long>(w)) + "x" +
                                 std::to_string(static_cast<long long>(h)) + " exceeds the limits");
    out_width = static_cast<std::int32_t>(w);
    out_height = static_cast<std::int32_t>(h);
    return Status::success();
}

Status render_mesh(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                   const std::vector<double>& colors, std::int32_t channels, std::int32_t out_width,
                   std::int32_t out_height, const RenderOptions& options, Image& out) {
    out = Image{};
    if (width <= 0 || height <= 0 || out_width <= 0 || out_height <= 0)
        return bad("render: sizes must be positive (mesh " + std::to_string(width) + "x" +
                   std::to_string(height) + ", output " + std::to_string(out_width) + "x" +
                   std::to_string(out_height) + ")");
    if (options.threads < 1) return bad("render: threads must be >= 1");
    Status st = check_colors(mesh.faces.size(), colors, channels, "render");
    if (!st) return st;
    PolygonMesh scaled;
    scaled.faces = mesh.faces;
    scaled.vertices.reserve(mesh.vertices.size());
    for (const Vec2& v : mesh.vertices)
        scaled.vertices.push_back({v.x * out_width / width, v.y * out_height / height});
    CoverageOptions copt = options.coverage;
    copt.tiling_tolerance_px2 *= static_cast<double>(out_width) * out_height /
                                 (static_cast<double>(width) * height);
    copt.tiling_tolerance_px2 = std::max(copt.tiling_tolerance_px2, 1e-12);
    Coverage cov;
    st = compute_coverage(scaled, out_width, out_height, copt, cov);
    if (!st) return st;
    scaled = PolygonMesh{};  // released before the image is allocated
    return fill_from_coverage(cov, colors, channels, copt.limits, options.threads, out);
}

Status render_coverage(const Coverage& coverage, const std::vector<double>& colors, std::int32_t channels,
                       Image& out, int threads) {
    out = Image{};
    Status st = check_coverage_colors(coverage, colors, channels);
    if (!st) return st;
    Limits any;
    any.max_pixels = std::int64_t{1} << 40;
    any.max_dimension = 1 << 30;
    return fill_from_coverage(coverage, colors, channels, any, threads, out);
}

Status write_coverage_png(const Coverage& coverage, const std::vector<double>& colors, std::int32_t channels,
                          const std::string& path, const PngOptions& options) {
    const Status st = check_coverage_colors(coverage, colors, channels);
    if (!st) return st;
    return write_png_rows(coverage.width, coverage.height, channels,
                          [&](std::int32_t y0, std::int32_t y1, std::uint8_t* dst) {
                              fill_rows(coverage, colors, channels, static_cast<std::size_t>(y0),
                                        static_cast<std::size_t>(y1), dst);
                              return Status::success();
                          },
                          path, options);
}

Status render_svg(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                  const std::vector<double>& colors, std::int32_t channels, const SvgOptions& options,
                  std::string& out) {
    out.clear();  // its capacity is the writer's, below
    if (width <= 0 || height <= 0) return bad("svg: empty image size");
    Status st = check_colors(mesh.faces.size(), colors, channels, "svg");
    if (!st) return st;
    SvgWriter svg(width, height, std::move(out));
    std::vector<Vec2> pts;
    for (std::size_t j = 0; j < mesh.faces.size(); ++j) {
        pts.clear();
        for (std::uint32_t v : mesh.faces[j]) {
            if (v >= mesh.vertices.size()) {
                out.clear();  // it was moved into the writer: empty, as the contract says
                return bad("svg: face " + std::to_string(j) + " refers to vertex " + std::to_string(v) +
                           " but the mesh has " + std::to_string(mesh.vertices.size()));
            }
            pts.push_back(mesh.vertices[v]);
        }
        const double* c = &colors[j * channels];
        const Rgb8 fill = channels == 3 ? Rgb8{to_byte(c[0]), to_byte(c[1]), to_byte(c[2])}
                                        : Rgb8{to_byte(c[0]), to_byte(c[0]), to_byte(c[0])};
        svg.polygon(pts, fill, options.stroke_width_px, options.stroke, static_cast<std::int64_t>(j));
    }
    out = svg.release();
    return Status::success();
}

Status compute_labels(const Coverage& coverage, std::vector<std::uint32_t>& labels) {
    labels.clear();
    if (!coverage.has_rows()) return bad("labels: the coverage is empty or inconsistent");
    labels.assign(coverage.pixel_count(), kNoIndex);
    for (std::int32_t y = 0; y < coverage.height; ++y) {
        std::uint32_t* row = labels.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(coverage.width);
        coverage.for_each_run(
            y, [&](std::uint32_t x0, std::uint32_t x1, std::uint32_t face) { std::fill(row + x0, row + x1, face); },
            [&](std::uint32_t x, const PixelCoverage& pc) {
                double best = -1;
                for (std::uint32_t k = 0; k < pc.count; ++k) {  // faces are sorted: strict > keeps the lower
                    if (pc.areas[k] > best) {
                        best = pc.areas[k];
                        row[x] = pc.faces[k];
                    }
                }
            });
    }
    return Status::success();
}

Status labels_to_image(const std::vector<std::uint32_t>& labels, std::int32_t width,
                       std::int32_t height, Image& out) {
    out = Image{};
    if (width <= 0 || height <= 0 || labels.size() != static_cast<std::size_t>(width) * height)
        return bad("labels: " + std::to_string(labels.size()) + " labels for a " + std::to_string(width) +
                   "x" + std::to_string(height) + " image");
    for (std::uint32_t l : labels) {
        if (l == kNoIndex) return bad("labels: a pixel is covered by no face");
        if (l > 65535)
            return Status::error(StatusCode::limit_exceeded,
                                 "labels: face index " + std::to_string(l) + " does not fit 16 bits");
    }
    Limits unbounded;
    unbounded.max_pixels = std::int64_t{1} << 40;
    unbounded.max_dimension = 1 << 30;
    Status st = out.resize(width, height, 1, SampleType::u16, unbounded);
    if (!st) return st;
    std::uint16_t* d = out.u16_data();
    for (std::size_t p = 0; p < labels.size(); ++p) d[p] = static_cast<std::uint16_t>(labels[p]);
    return Status::success();
}

Status labels_to_csv(const std::vector<std::uint32_t>& labels, std::int32_t width,
                     std::int32_t height, std::string& out) {
    out.clear();
    if (width <= 0 || height <= 0 || labels.size() != static_cast<std::size_t>(width) * height)
        return bad("labels: " + std::to_string(labels.size()) + " labels for a " + std::to_string(width) +
                   "x" + std::to_string(height) + " image");
    out.reserve(labels.size() * 4);
    for (std::int32_t y = 0; y < height; ++y) {
        for (std::int32_t x = 0; x < width; ++x) {
            if (x) out += ',';
            const std::uint32_t l = labels[static_cast<std::size_t>(y) * width + x];
            out += l == kNoIndex ? std::string("-1") : std::to_string(l);
        }
        out += '\n';
    }
    return Status::success();
}

}  // namespace ccm
