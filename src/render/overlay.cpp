// render/overlay.cpp — the mesh edges drawn over the photo (render.hpp, render_overlay): each edge
// is a rectangle of the line width with square caps whose exact pixel coverage
// (polygon_pixel_areas, coverage.hpp) is the alpha of the blend, i.e. box-filter anti-aliasing.
// Written for ccm.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/render.hpp"

#include "render/to_byte.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace ccm {
namespace {

Status bad(const std::string& m) { return Status::error(StatusCode::invalid_argument, m); }

using Edge = std::pair<std::uint32_t, std::uint32_t>;

void draw_edge(Vec2 a, Vec2 b, double half_width, Rgb8 colour, double opacity, Image& out,
               std::vector<PixelArea>& areas) {
    const Vec2 d = b - a;
    const double len = std::sqrt(dot(d, d));
    if (!(len > 0)) return;
    const Vec2 u = (half_width / len) * d;
    const Vec2 n{-u.y, u.x};
    const std::vector<Vec2> rect{a - u + n, b + u + n, b + u - n, a - u - n};
    areas.clear();
    if (!polygon_pixel_areas(rect, out.width, out.height, areas).ok()) return;
    std::uint8_t* px = out.u8_data();
    const double rgb[3] = {static_cast<double>(colour.r), static_cast<double>(colour.g),
                           static_cast<double>(colour.b)};
    for (const PixelArea& pa : areas) {
        const double alpha = opacity * std::min(1.0, std::fabs(pa.area));
        std::uint8_t* q = px + static_cast<std::size_t>(pa.pixel) * 3;
        for (int c = 0; c < 3; ++c)
            q[c] = render_detail::to_byte(q[c] * (1.0 - alpha) + rgb[c] * alpha);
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

// The photo as 8-bit RGB (gray repeated in the three channels), the canvas of the overlay.
Status photo_as_rgb(const ImageView& photo, Image& out) {
    Status st;
    // An 8-bit photo is read in place: a converted copy (to_u8) only for 16-bit and float
    // samples, so the usual run holds no second copy of the photo next to the overlay.
    Image converted;
    ImageView src = photo;
    if (photo.type != SampleType::u8) {
        st = to_u8(photo, converted);
        if (!st) return st;
        src = converted.view();
    }
    st = out.resize(photo.width, photo.height, 3, SampleType::u8);
    if (!st) return st;
    std::uint8_t* dst = out.u8_data();
    const std::size_t nc = static_cast<std::size_t>(src.channels);
    for (std::int32_t y = 0; y < photo.height; ++y) {
        const std::uint8_t* row = src.row(y);
        for (std::int32_t x = 0; x < photo.width; ++x, dst += 3) {
            const std::uint8_t* s = row + static_cast<std::size_t>(x) * nc;
            if (nc >= 3) {
                dst[0] = s[0], dst[1] = s[1], dst[2] = s[2];
            } else {
                dst[0] = dst[1] = dst[2] = s[0];
            }
        }
    }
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
    std::vector<Edge> edges, constrained;
    st = collect_overlay_edges(mesh, edges, constrained);
    if (!st) return st;
    // Drawn on a local canvas and moved into `out` only when every edge was drawn: on error
    // `out` stays empty.
    Image canvas;
    st = photo_as_rgb(photo, canvas);
    if (!st) return st;
    // The constrained edges last, over the others.
    const double hw = 0.5 * options.line_width_px;
    std::vector<PixelArea> areas;
    for (const Edge& e : edges)
        if (!std::binary_search(constrained.begin(), constrained.end(), e))
            draw_edge(mesh.vertices[e.first], mesh.vertices[e.second], hw, options.color, options.opacity, canvas,
                      areas);
    for (const Edge& e : constrained) {
        const Vec2 a = mesh.vertices[e.first], b = mesh.vertices[e.second];
        if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
            return bad("overlay: a constrained edge has a NaN or infinite vertex");
        draw_edge(a, b, hw, options.constrained_color, options.opacity, canvas, areas);
    }
    out = std::move(canvas);
    return Status::success();
}

}  // namespace ccm
