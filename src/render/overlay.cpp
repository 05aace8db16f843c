// render/overlay.cpp — the mesh edges drawn over the photo (render.hpp, render_overlay, and
// write_overlay_png, which draws it band by band into its PNG): each edge is a rectangle of the
// line width with square caps whose exact pixel coverage (polygon_pixel_areas, coverage.hpp) is
// the alpha of the blend, i.e. box-filter anti-aliasing.
// Written for ccm.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/render.hpp"

#include "ccm/detail/parallel.hpp"
#include "ccm/io.hpp"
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

// Rows per bucket of the strokes (OverlayPlan): a band of rows draws the strokes of the buckets
// it meets. Each band draws, in the drawing order, every stroke whose rows meet it, and blends
// only its own rows: every pixel then sees the same strokes in the same order with the same
// areas as when one thread draws the whole image as one band, so the bytes depend neither on
// the bands (render_overlay's of kBucketRows rows, the PNG encoder's of write_overlay_png) nor
// on the thread count. A stroke that crosses into the next band is set up once more there, but
// each band rasterises only its own rows of it (polygon_pixel_areas_in_rows).
constexpr std::int32_t kBucketRows = 128;

// What render_overlay and write_overlay_png draw: the 8-bit photo, the strokes in drawing order
// (the other edges, then the constrained ones over them) and, for each bucket of kBucketRows
// rows, the strokes whose rows meet it: in_bucket[bucket_start[k] .. bucket_start[k + 1]), in
// drawing order. Made in place by plan_overlay (`photo` may view `converted`).
struct OverlayPlan {
    Image converted;  // the photo as 8 bits, for 16-bit and float samples only
    ImageView photo;  // the 8-bit photo: the input's view or `converted`'s
    double opacity = 1;
    std::vector<Stroke> strokes;
    std::vector<std::size_t> bucket_start;
    std::vector<std::uint32_t> in_bucket;
};

// A drawing thread's buffers, on cache lines of their own: `areas` grows by a push_back per
// pixel, and two workers' vectors side by side in one line made 2 threads 1.3x as fast as one
// instead of 1.6x (false sharing).
struct alignas(64) DrawScratch {
    PixelAreaWorkspace workspace;
    std::vector<PixelArea> areas;
    std::vector<std::uint32_t> strokes;  // the strokes of a band that spans several buckets
};

// Blends the stroke into rows y0 .. y1-1 of the picture, held at `rows` (3 bytes a pixel,
// tightly packed), with alpha = opacity times the exact area of the rectangle in the pixel: the
// areas of those rows only (polygon_pixel_areas_in_rows), the ones a rasterisation of the whole
// rectangle gives there. A rectangle polygon_pixel_areas refuses (points absurdly far away)
// draws nothing.
void draw_stroke(const Stroke& s, const OverlayPlan& plan, std::size_t y0, std::size_t y1, std::uint8_t* rows,
                 DrawScratch& scratch) {
    const std::size_t p0 = y0 * static_cast<std::size_t>(plan.photo.width);
    std::vector<PixelArea>& areas = scratch.areas;
    areas.clear();
    if (!polygon_pixel_areas_in_rows(s.rect.data(), s.rect.size(), plan.photo.width, plan.photo.height,
                                     static_cast<std::int32_t>(y0), static_cast<std::int32_t>(y1), scratch.workspace,
                                     areas)
             .ok())
        return;
    const double rgb[3] = {static_cast<double>(s.colour.r), static_cast<double>(s.colour.g),
                           static_cast<double>(s.colour.b)};
    for (const PixelArea& pa : areas) {
        const double alpha = plan.opacity * std::min(1.0, std::fabs(pa.area));
        std::uint8_t* q = rows + (static_cast<std::size_t>(pa.pixel) - p0) * 3;
        for (int c = 0; c < 3; ++c)
            q[c] = render_detail::to_byte(q[c] * (1.0 - alpha) + rgb[c] * alpha);
    }
}

// Rows y0 .. y1-1 of the 8-bit photo `src` as RGB at `rows` (gray repeated in the three
// channels).
void copy_rows_as_rgb(const ImageView& src, std::size_t y0, std::size_t y1, std::uint8_t* rows) {
    const std::size_t nc = static_cast<std::size_t>(src.channels);
    std::uint8_t* dst = rows;
    for (std::size_t y = y0; y < y1; ++y) {
        const std::uint8_t* row = src.row(static_cast<std::int32_t>(y));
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

// Rows y0 .. y1-1 of the overlay at `rows` (3 bytes a pixel, tightly packed): the photo's rows,
// then every stroke that meets them, in drawing order.
void draw_rows(const OverlayPlan& plan, std::size_t y0, std::size_t y1, std::uint8_t* rows, DrawScratch& scratch) {
    copy_rows_as_rgb(plan.photo, y0, y1, rows);
    const std::size_t k0 = y0 / kBucketRows, k1 = (y1 - 1) / kBucketRows;
    const std::uint32_t* first = plan.in_bucket.data() + plan.bucket_start[k0];
    const std::uint32_t* last = plan.in_bucket.data() + plan.bucket_start[k0 + 1];
    if (k1 > k0) {  // the strokes of several buckets, once each, in drawing order
        scratch.strokes.assign(first, plan.in_bucket.data() + plan.bucket_start[k1 + 1]);
        std::sort(scratch.strokes.begin(), scratch.strokes.end());
        scratch.strokes.erase(std::unique(scratch.strokes.begin(), scratch.strokes.end()), scratch.strokes.end());
        first = scratch.strokes.data();
        last = first + scratch.strokes.size();
    }
    for (const std::uint32_t* i = first; i != last; ++i) {
        const Stroke& s = plan.strokes[*i];
        if (static_cast<std::size_t>(s.first_row) < y1 && static_cast<std::size_t>(s.last_row) >= y0)
            draw_stroke(s, plan, y0, y1, rows, scratch);
    }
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

// The checks of render_overlay and write_overlay_png, then their OverlayPlan.
Status plan_overlay(const ImageView& photo, const PolygonMesh& mesh, const OverlayOptions& options, OverlayPlan& plan) {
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
    plan.strokes.reserve(edges.size());
    for (const Edge& e : edges)
        if (!std::binary_search(constrained.begin(), constrained.end(), e))
            plan.strokes.push_back(make_stroke(mesh.vertices[e.first], mesh.vertices[e.second], hw, options.color, photo.height));
    for (const Edge& e : constrained) {
        const Vec2 a = mesh.vertices[e.first], b = mesh.vertices[e.second];
        if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
            return bad("overlay: a constrained edge has a NaN or infinite vertex");
        plan.strokes.push_back(make_stroke(a, b, hw, options.constrained_color, photo.height));
    }
    // The strokes of each bucket, in drawing order (a counting sort by bucket, stable).
    const std::size_t buckets = static_cast<std::size_t>((photo.height + kBucketRows - 1) / kBucketRows);
    plan.bucket_start.assign(buckets + 1, 0);
    for (const Stroke& s : plan.strokes)
        if (s.first_row <= s.last_row)
            for (std::int32_t k = s.first_row / kBucketRows; k <= s.last_row / kBucketRows; ++k) ++plan.bucket_start[k + 1];
    for (std::size_t k = 0; k < buckets; ++k) plan.bucket_start[k + 1] += plan.bucket_start[k];
    plan.in_bucket.resize(plan.bucket_start.back());
    std::vector<std::size_t> fill(plan.bucket_start.begin(), plan.bucket_start.end() - 1);
    for (std::size_t i = 0; i < plan.strokes.size(); ++i)
        if (plan.strokes[i].first_row <= plan.strokes[i].last_row)
            for (std::int32_t k = plan.strokes[i].first_row / kBucketRows; k <= plan.strokes[i].last_row / kBucketRows; ++k)
                plan.in_bucket[fill[k]++] = static_cast<std::uint32_t>(i);
    plan.opacity = options.opacity;
    // An 8-bit photo is read in place: a converted copy (to_u8) only for 16-bit and float
    // samples, so the usual run holds no second copy of the photo next to the overlay.
    plan.photo = photo;
    if (photo.type != SampleType::u8) {
        st = to_u8(photo, plan.converted);
        if (!st) return st;
        plan.photo = plan.converted.view();
    }
    return Status::success();
}

}  // namespace

Status render_overlay(const ImageView& photo, const PolygonMesh& mesh, const OverlayOptions& options,
                      Image& out) {
    out = Image{};
    OverlayPlan plan;
    Status st = plan_overlay(photo, mesh, options, plan);
    if (!st) return st;
    // Drawn on a local canvas and moved into `out` only when it is complete: on error `out`
    // stays empty. The bands are the buckets, on any number of threads.
    Image canvas;
    st = canvas.resize(photo.width, photo.height, 3, SampleType::u8);
    if (!st) return st;
    const std::size_t h = static_cast<std::size_t>(photo.height);
    const std::size_t band_rows = static_cast<std::size_t>(kBucketRows);
    const std::size_t bands = plan.bucket_start.size() - 1;
    std::vector<DrawScratch> scratch(detail::worker_count(options.threads, bands));
    const std::size_t row_bytes = static_cast<std::size_t>(photo.width) * 3;
    detail::parallel_for(options.threads, bands, [&](std::size_t b, std::size_t worker) {
        const std::size_t y0 = b * band_rows, y1 = std::min(y0 + band_rows, h);
        draw_rows(plan, y0, y1, canvas.u8_data() + y0 * row_bytes, scratch[worker]);
    });
    out = std::move(canvas);
    return Status::success();
}

Status write_overlay_png(const ImageView& photo, const PolygonMesh& mesh, const OverlayOptions& options,
                         const std::string& path, const PngOptions& png) {
    OverlayPlan plan;
    const Status st = plan_overlay(photo, mesh, options, plan);
    if (!st) return st;
    return write_png_rows(
        photo.width, photo.height, 3,
        [&plan](std::int32_t y0, std::int32_t y1, std::uint8_t* rows) {
            DrawScratch scratch;  // the calling encoder thread's, for this band
            draw_rows(plan, static_cast<std::size_t>(y0), static_cast<std::size_t>(y1), rows, scratch);
            return Status::success();
        },
        path, png);
}

}  // namespace ccm
