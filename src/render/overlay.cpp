// render/overlay.cpp — the mesh edges drawn over the photo (render.hpp, render_overlay): each edge
// is a rectangle of the line width with square caps whose exact pixel coverage
// (polygon_pixel_areas, coverage.hpp) is the alpha of the blend, i.e. box-filter anti-aliasing.
// Written for ccm.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/render.hpp"

#include "ccm/detail/parallel.hpp"
#include "render/to_byte.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

namespace ccm {
namespace {

Status bad(const std::string& m) { return Status::error(StatusCode::invalid_argument, m); }

using Edge = std::pair<std::uint32_t, std::uint32_t>;

// One mesh edge as drawn: the rectangle of the line (the edge widened by half the line width on
// both sides and at both ends: square caps), its colour, and the rows its pixels can lie in.
struct Stroke {
    std::array<Vec2, 4> rect;
    Rgb8 colour;
    std::int32_t first_row, last_row;  // first_row > last_row: nothing to draw
};

Stroke make_stroke(Vec2 a, Vec2 b, double half_width, Rgb8 colour, std::int32_t height) {
    Stroke s{};
    s.colour = colour;
    s.first_row = 1;
    s.last_row = 0;
    const Vec2 d = b - a;
    const double len = std::sqrt(dot(d, d));
    if (!(len > 0)) return s;  // a point: no direction to draw in
    const Vec2 u = (half_width / len) * d;
    const Vec2 n{-u.y, u.x};
    s.rect = {a - u + n, b + u + n, b + u - n, a - u - n};
    double y_min = s.rect[0].y, y_max = s.rect[0].y;
    for (const Vec2& p : s.rect) y_min = std::min(y_min, p.y), y_max = std::max(y_max, p.y);
    // Non-finite corners (an edge too long for doubles): polygon_pixel_areas draws nothing.
    if (!std::isfinite(y_min) || !std::isfinite(y_max)) return s;
    // A row more on either side than the rectangle reaches, clamped to the image: a superset of
    // the rows polygon_pixel_areas can return pixels in.
    const double first = std::floor(y_min) - 1, last = std::floor(y_max) + 1;
    if (last < 0 || first > height - 1) return s;  // wholly above or below the image
    s.first_row = first < 0 ? 0 : static_cast<std::int32_t>(first);
    s.last_row = last > height - 1 ? height - 1 : static_cast<std::int32_t>(last);
    return s;
}

// Blends the stroke into the pixels p0 .. p1-1 of `out` (whole rows), with alpha = opacity times
// the exact area of the rectangle in the pixel. A rectangle polygon_pixel_areas refuses (points
// absurdly far away) draws nothing.
void draw_stroke(const Stroke& s, double opacity, std::size_t p0, std::size_t p1, Image& out,
                 PixelAreaWorkspace& workspace, std::vector<PixelArea>& areas) {
    areas.clear();
    if (!polygon_pixel_areas(s.rect.data(), s.rect.size(), out.width, out.height, workspace, areas).ok()) return;
    std::uint8_t* px = out.u8_data();
    const double rgb[3] = {static_cast<double>(s.colour.r), static_cast<double>(s.colour.g),
                           static_cast<double>(s.colour.b)};
    for (const PixelArea& pa : areas) {
        if (pa.pixel < p0 || pa.pixel >= p1) continue;
        const double alpha = opacity * std::min(1.0, std::fabs(pa.area));
        std::uint8_t* q = px + static_cast<std::size_t>(pa.pixel) * 3;
        for (int c = 0; c < 3; ++c)
            q[c] = render_detail::to_byte(q[c] * (1.0 - alpha) + rgb[c] * alpha);
    }
}

// Rows y0 .. y1-1 of the 8-bit photo `src` into the RGB canvas (gray repeated in the three
// channels).
void copy_rows_as_rgb(const ImageView& src, std::size_t y0, std::size_t y1, Image& canvas) {
    const std::size_t nc = static_cast<std::size_t>(src.channels);
    for (std::size_t y = y0; y < y1; ++y) {
        const std::uint8_t* row = src.row(static_cast<std::int32_t>(y));
        std::uint8_t* dst = canvas.u8_data() + y * static_cast<std::size_t>(canvas.width) * 3;
        for (std::int32_t x = 0; x < src.width; ++x, dst += 3) {
            const std::uint8_t* s = row + static_cast<std::size_t>(x) * nc;
            if (nc >= 3) {
                dst[0] = s[0], dst[1] = s[1], dst[2] = s[2];
            } else {
                dst[0] = dst[1] = dst[2] = s[0];
            }
        }
    }
}

// Rows per band when several threads draw. Each band draws, in the drawing order, every stroke
// whose rows meet it, and blends only its own rows: every pixel then sees the same strokes in
// the same order with the same areas as when one thread draws the whole image as one band, so
// the bytes do not depend on the bands or the thread count. A stroke that crosses into the next
// band is rasterised once more there: with 128 rows, 7 % of aloe's strokes are.
constexpr std::int32_t kBandRows = 128;

// The 8-bit photo `src` as RGB into `canvas` (its size, 3 channels) with the strokes drawn over
// it in order, on up to `threads` threads: each band copies its rows of the photo, then draws.
void draw_over_photo(const ImageView& src, const std::vector<Stroke>& strokes, double opacity, int threads,
                     Image& canvas) {
    const std::int32_t band_rows = threads > 1 ? kBandRows : canvas.height;
    const std::size_t bands = static_cast<std::size_t>((canvas.height + band_rows - 1) / band_rows);
    // The strokes of each band, in drawing order (a counting sort by band, stable).
    std::vector<std::size_t> start(bands + 1, 0);
    for (const Stroke& s : strokes)
        if (s.first_row <= s.last_row)
            for (std::int32_t b = s.first_row / band_rows; b <= s.last_row / band_rows; ++b) ++start[b + 1];
    for (std::size_t b = 0; b < bands; ++b) start[b + 1] += start[b];
    std::vector<std::uint32_t> in_band(start.back());
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < strokes.size(); ++i)
        if (strokes[i].first_row <= strokes[i].last_row)
            for (std::int32_t b = strokes[i].first_row / band_rows; b <= strokes[i].last_row / band_rows; ++b)
                in_band[fill[b]++] = static_cast<std::uint32_t>(i);
    // A worker's buffers, each on cache lines of its own: `areas` grows by a push_back per
    // pixel, and two workers' vectors side by side in one line made 2 threads 1.3x as fast as
    // one instead of 1.6x (false sharing).
    struct alignas(64) Scratch {
        PixelAreaWorkspace workspace;
        std::vector<PixelArea> areas;
    };
    std::vector<Scratch> scratch(detail::worker_count(threads, bands));
    const std::size_t w = static_cast<std::size_t>(canvas.width);
    detail::parallel_for(threads, bands, [&](std::size_t b, std::size_t worker) {
        const std::size_t y0 = b * static_cast<std::size_t>(band_rows);
        const std::size_t y1 = std::min(y0 + static_cast<std::size_t>(band_rows), static_cast<std::size_t>(canvas.height));
        copy_rows_as_rgb(src, y0, y1, canvas);
        for (std::size_t k = start[b]; k < start[b + 1]; ++k)
            draw_stroke(strokes[in_band[k]], opacity, y0 * w, y1 * w, canvas, scratch[worker].workspace,
                        scratch[worker].areas);
    });
}

// The mesh's edges, each once and sorted, and its constrained edges apart (drawn in their own
// colour, over the others).
Status collect_overlay_edges(const PolygonMesh& mesh, std::vector<Edge>& edges, std::vector<Edge>& constrained) {
    for (std::size_t j = 0; j < mesh.faces.size(); ++j) {
        const auto& f = mesh.faces[j];
        for (std::size_t i = 0; i < f.size(); ++i) {
            const std::uint32_t a = f[i], b = f[(i + 1) % f.size()];
            if (a >= mesh.vertices.size() || b >= mesh.vertices.size())
                return bad("overlay: face " + std::to_string(j) + " refers to a vertex the mesh does not have");
            const Vec2 pa = mesh.vertices[a], pb = mesh.vertices[b];
            if (!std::isfinite(pa.x) || !std::isfinite(pa.y) || !std::isfinite(pb.x) || !std::isfinite(pb.y))
                return bad("overlay: face " + std::to_string(j) + " has a NaN or infinite vertex");
            if (a != b) edges.push_back({std::min(a, b), std::max(a, b)});
        }
    }
    for (Edge e : mesh.constrained_edges) {
        if (e.first >= mesh.vertices.size() || e.second >= mesh.vertices.size())
            return bad("overlay: a constrained edge refers to a vertex the mesh does not have");
        constrained.push_back({std::min(e.first, e.second), std::max(e.first, e.second)});
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::sort(constrained.begin(), constrained.end());
    constrained.erase(std::unique(constrained.begin(), constrained.end()), constrained.end());
    return Status::success();
}

}  // namespace

Status render_overlay(const ImageView& photo, const PolygonMesh& mesh, const OverlayOptions& options,
                      Image& out) {
    out = Image{};
    Status st = check_view(photo, Limits{}, "photo");
    if (!st) return st;
    if (!std::isfinite(options.line_width_px) || !(options.line_width_px > 0) ||
        options.line_width_px > 1000)
        return bad("overlay: line width must be in (0, 1000] px");
    if (!(options.opacity >= 0 && options.opacity <= 1)) return bad("overlay: opacity must be in [0, 1]");
    if (options.threads < 1) return bad("overlay: threads must be >= 1");
    std::vector<Edge> edges, constrained;
    st = collect_overlay_edges(mesh, edges, constrained);
    if (!st) return st;
    // The strokes in drawing order: the other edges, then the constrained ones over them.
    const double hw = 0.5 * options.line_width_px;
    std::vector<Stroke> strokes;
    strokes.reserve(edges.size());
    for (const Edge& e : edges)
        if (!std::binary_search(constrained.begin(), constrained.end(), e))
            strokes.push_back(make_stroke(mesh.vertices[e.first], mesh.vertices[e.second], hw, options.color, photo.height));
    for (const Edge& e : constrained) {
        const Vec2 a = mesh.vertices[e.first], b = mesh.vertices[e.second];
        if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
            return bad("overlay: a constrained edge has a NaN or infinite vertex");
        strokes.push_back(make_stroke(a, b, hw, options.constrained_color, photo.height));
    }
    // An 8-bit photo is read in place: a converted copy (to_u8) only for 16-bit and float
    // samples, so the usual run holds no second copy of the photo next to the overlay.
    Image converted;
    ImageView src = photo;
    if (photo.type != SampleType::u8) {
        st = to_u8(photo, converted);
        if (!st) return st;
        src = converted.view();
    }
    // Drawn on a local canvas and moved into `out` only when it is complete: on error `out`
    // stays empty.
    Image canvas;
    st = canvas.resize(photo.width, photo.height, 3, SampleType::u8);
    if (!st) return st;
    draw_over_photo(src, strokes, options.opacity, options.threads, canvas);
    out = std::move(canvas);
    return Status::success();
}

}  // namespace ccm
