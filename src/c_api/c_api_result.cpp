// c_api/c_api_result.cpp — the C API (ccm/ccm.h), part 2: ccm_run and what a result gives back:
// the mesh as flat arrays, colours, statistics, renderings into a caller's buffer, OFF/SVG/PNG.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "c_api/c_api_internal.hpp"

#include "ccm/io.hpp"
#include "ccm/mesh_io.hpp"
#include "ccm/render.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

struct ccm_result {
    ccm::PipelineResult run;
    // The polygon mesh as the flat arrays of ccm_mesh (made once, after the run).
    std::vector<double> vertices;
    std::vector<std::uint32_t> face_offsets;
    std::vector<std::uint32_t> face_vertices;
    std::vector<std::uint32_t> constrained_edges;
};

namespace ccm::c_api {
namespace {

void flatten_mesh(ccm_result& r) {
    const PolygonMesh& m = r.run.polygons;
    r.vertices.reserve(2 * m.vertices.size());
    for (const Vec2& v : m.vertices) {
        r.vertices.push_back(v.x);
        r.vertices.push_back(v.y);
    }
    r.face_offsets.reserve(m.faces.size() + 1);
    r.face_offsets.push_back(0);
    for (const std::vector<std::uint32_t>& f : m.faces) {
        r.face_vertices.insert(r.face_vertices.end(), f.begin(), f.end());
        r.face_offsets.push_back(static_cast<std::uint32_t>(r.face_vertices.size()));
    }
    for (const auto& e : m.constrained_edges) {
        r.constrained_edges.push_back(e.first);
        r.constrained_edges.push_back(e.second);
    }
}

/// The result's colours, or a message when the run did not fit them.
Status need_colors(const ccm_result* result, const char* function) {
    if (result == nullptr) return Status::error(StatusCode::invalid_argument, std::string(function) + ": result is NULL");
    if (result->run.fit.colors.empty())
        return Status::error(StatusCode::invalid_argument,
                             std::string(function) + ": the run had fit_colors = 0, so there are no colours");
    return Status::success();
}

Status render(const ccm_result& r, std::int32_t out_width, std::int32_t out_height, Image& out) {
    const PipelineResult& p = r.run;
    return render_mesh(p.polygons, p.width, p.height, p.fit.colors, p.fit.channels, out_width, out_height,
                       RenderOptions{}, out);
}

/// Checks a caller's buffer for out_width x out_height pixels of `channels` 8-bit samples.
Status check_buffer(const std::uint8_t* pixels, std::int32_t w, std::int32_t h, std::int32_t channels,
                    std::ptrdiff_t stride, std::size_t size) {
    const auto bad = [](const char* m) { return Status::error(StatusCode::invalid_argument, m); };
    if (pixels == nullptr) return bad("ccm_result_render: pixels is NULL");
    if (w <= 0 || h <= 0) return bad("ccm_result_render: out_width and out_height must be > 0");
    const std::uint64_t row = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(channels);
    if (stride < 0 || static_cast<std::uint64_t>(stride) < row)
        return bad("ccm_result_render: stride_bytes is smaller than out_width * channels");
    // stride * (h - 1) + row <= size, without overflow (stride < 2^63, h < 2^31).
    const std::uint64_t s = static_cast<std::uint64_t>(stride);
    if (s > (UINT64_MAX - row) / static_cast<std::uint64_t>(h) || s * (h - 1) + row > size)
        return bad("ccm_result_render: buffer_size is smaller than the image");
    return Status::success();
}

Status write_off_file(const ccm_result& r, const char* path) {
    std::string text;
    Status st = write_off(r.run.polygons, text);
    return st ? write_file(path, text) : st;
}

Status write_svg_file(const ccm_result& r, const char* path) {
    const PipelineResult& p = r.run;
    std::string text;
    Status st = render_svg(p.polygons, p.width, p.height, p.fit.colors, p.fit.channels, SvgOptions{}, text);
    return st ? write_file(path, text) : st;
}

Status write_png_file(const ccm_result& r, const char* path, double scale) {
    std::int32_t w = 0, h = 0;
    Status st = scaled_size(r.run.width, r.run.height, scale, Limits{}, w, h);
    if (!st) return st;
    Image image;
    st = render(r, w, h, image);
    if (!st) return st;
    std::vector<std::uint8_t> bytes;
    st = encode_png(image.view(), bytes);
    return st ? write_file(path, bytes.data(), bytes.size()) : st;
}

}  // namespace

extern "C" {

ccm_status ccm_run(ccm_context* context, const ccm_image* image, const ccm_options* options,
                   ccm_result** out) {
    return call(context, [&] {
        if (image == nullptr || out == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_run: image and out must not be NULL");
        PipelineOptions pipeline;
        ccm_status st = finish(context, to_pipeline_options(options, pipeline));
        if (st != CCM_OK) return st;
        ccm_result* result = new_handle<ccm_result>();
        if (result == nullptr) return fail(context, CCM_OUT_OF_MEMORY, "out of memory");
        st = finish(context, run_pipeline(image->image.view(), pipeline, result->run));
        if (st != CCM_OK) {
            delete result;
            return st;
        }
        flatten_mesh(*result);
        *out = result;
        return CCM_OK;
    });
}

void ccm_result_free(ccm_result* result) { delete result; }

ccm_status ccm_result_mesh(ccm_context* context, const ccm_result* result, ccm_mesh* out) {
    return call(context, [&] {
        if (result == nullptr || out == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_result_mesh: result and out must not be NULL");
        out->vertices = result->vertices.data();
        out->vertex_count = result->vertices.size() / 2;
        out->face_offsets = result->face_offsets.data();
        out->face_vertices = result->face_vertices.data();
        out->face_count = result->face_offsets.size() - 1;
        out->constrained_edges = result->constrained_edges.data();
        out->constrained_edge_count = result->constrained_edges.size() / 2;
        return CCM_OK;
    });
}

ccm_status ccm_result_colors(ccm_context* context, const ccm_result* result, const double** colors,
                             size_t* count, int32_t* channels) {
    return call(context, [&] {
        if (colors == nullptr || count == nullptr || channels == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_result_colors: output pointers must not be NULL");
        const ccm_status st = finish(context, need_colors(result, "ccm_result_colors"));
        if (st != CCM_OK) return st;
        *colors = result->run.fit.colors.data();
        *count = result->run.fit.colors.size();
        *channels = result->run.fit.channels;
        return CCM_OK;
    });
}

ccm_status ccm_result_stats(ccm_context* context, const ccm_result* result, ccm_stats* out,
                            size_t struct_size) {
    return call(context, [&] {
        if (result == nullptr || out == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_result_stats: result and out must not be NULL");
        if (struct_size == 0 || struct_size > sizeof(ccm_stats))
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_result_stats: struct_size must be sizeof(ccm_stats)");
        const PipelineResult& r = result->run;
        ccm_stats s{};
        s.width = r.width;
        s.height = r.height;
        s.channels = r.channels;
        s.segments = r.segments.size();
        s.graph_vertices = r.graph.vertices.size();
        s.graph_edges = r.graph.segments.size();
        s.triangles = r.triangle_count;
        s.steiner_points = r.refine_report.steiner_points;
        s.faces = r.polygons.faces.size();
        s.vertices = r.polygons.vertices.size();
        s.min_angle_deg = r.min_angle_deg;
        s.nrms = r.nrms;
        s.nrms_rgb = r.nrms_rgb;
        s.refine_budget_exhausted = r.refine_budget_exhausted ? 1 : 0;
        s.time_lsd_ms = r.time_ms.lsd;
        s.time_graph_ms = r.time_ms.pslg;
        s.time_triangulate_ms = r.time_ms.triangulate;
        s.time_refine_ms = r.time_ms.refine;
        s.time_merge_ms = r.time_ms.merge;
        s.time_colors_ms = r.time_ms.colors;
        s.time_total_ms = r.time_ms.total;
        std::memcpy(out, &s, struct_size);  // a shorter struct: a caller built with an older ccm.h
        return CCM_OK;
    });
}

ccm_status ccm_result_render_size(ccm_context* context, const ccm_result* result, double scale,
                                  int32_t* out_width, int32_t* out_height) {
    return call(context, [&] {
        if (result == nullptr || out_width == nullptr || out_height == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_result_render_size: NULL argument");
        std::int32_t w = 0, h = 0;  // the outputs are written only on success
        const ccm_status st = finish(context, scaled_size(result->run.width, result->run.height, scale, Limits{}, w, h));
        if (st != CCM_OK) return st;
        *out_width = w;
        *out_height = h;
        return CCM_OK;
    });
}

ccm_status ccm_result_render(ccm_context* context, const ccm_result* result, int32_t out_width,
                             int32_t out_height, uint8_t* pixels, ptrdiff_t stride_bytes,
                             size_t buffer_size) {
    return call(context, [&] {
        ccm_status st = finish(context, need_colors(result, "ccm_result_render"));
        if (st != CCM_OK) return st;
        const std::int32_t channels = result->run.fit.channels;
        st = finish(context, check_buffer(pixels, out_width, out_height, channels, stride_bytes, buffer_size));
        if (st != CCM_OK) return st;
        Image image;
        st = finish(context, render(*result, out_width, out_height, image));
        if (st != CCM_OK) return st;
        const std::size_t row = static_cast<std::size_t>(out_width) * channels;
        for (std::int32_t y = 0; y < out_height; ++y)
            std::memcpy(pixels + y * stride_bytes, image.bytes.data() + y * row, row);
        return CCM_OK;
    });
}

ccm_status ccm_result_write_off(ccm_context* context, const ccm_result* result, const char* path) {
    return call(context, [&] {
        if (result == nullptr || path == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_result_write_off: result and path must not be NULL");
        return finish(context, write_off_file(*result, path));
    });
}

ccm_status ccm_result_write_svg(ccm_context* context, const ccm_result* result, const char* path) {
    return call(context, [&] {
        if (path == nullptr) return fail(context, CCM_INVALID_ARGUMENT, "ccm_result_write_svg: path is NULL");
        const ccm_status st = finish(context, need_colors(result, "ccm_result_write_svg"));
        return st != CCM_OK ? st : finish(context, write_svg_file(*result, path));
    });
}

ccm_status ccm_result_write_png(ccm_context* context, const ccm_result* result, const char* path,
                                double scale) {
    return call(context, [&] {
        if (path == nullptr) return fail(context, CCM_INVALID_ARGUMENT, "ccm_result_write_png: path is NULL");
        const ccm_status st = finish(context, need_colors(result, "ccm_result_write_png"));
        return st != CCM_OK ? st : finish(context, write_png_file(*result, path, scale));
    });
}

}  // extern "C"

}  // namespace ccm::c_api
