// c_api/c_api.cpp — the C API (ccm/ccm.h), part 1: status names, version, contexts, images and
// options. The pipeline's result is in c_api_result.cpp, the stages alone in c_api_stages.cpp;
// docs/c-api.md describes the whole interface.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "c_api/c_api_internal.hpp"

#include "ccm/io.hpp"
#include "ccm/version.hpp"

#include <cstdint>
#include <cstring>
#include <limits>

namespace ccm::c_api {

ccm_status to_c_status(StatusCode code) {
    switch (code) {
        case StatusCode::ok: return CCM_OK;
        case StatusCode::invalid_argument: return CCM_INVALID_ARGUMENT;
        case StatusCode::limit_exceeded: return CCM_LIMIT_EXCEEDED;
        case StatusCode::budget_exhausted: return CCM_BUDGET_EXHAUSTED;
        case StatusCode::decode_error: return CCM_DECODE_ERROR;
        case StatusCode::io_error: return CCM_IO_ERROR;
        case StatusCode::internal_error: return CCM_INTERNAL_ERROR;
    }
    return CCM_INTERNAL_ERROR;
}

namespace {

/// The defaults of ccm_options, read from the C++ option structs so the two never disagree.
ccm_options default_options() {
    const PipelineOptions p;
    ccm_options o{};
    o.struct_size = sizeof(ccm_options);
    o.lsd_scale = p.lsd.scale;
    o.lsd_sigma_scale = p.lsd.sigma_scale;
    o.lsd_quant = p.lsd.quant;
    o.lsd_angle_tolerance_deg = p.lsd.angle_tolerance_deg;
    o.lsd_log_eps = p.lsd.log_eps;
    o.lsd_density_threshold = p.lsd.density_threshold;
    o.lsd_n_bins = p.lsd.n_bins;
    o.min_distance_px = p.pslg.min_distance_px;
    o.min_graph_angle_deg = p.pslg.min_graph_angle_deg;
    o.cut_fraction = p.pslg.cut_fraction;
    o.min_angle_deg = p.min_angle_deg;
    o.max_area_px2 = p.refine.max_area_px2;
    o.max_steiner_points = p.refine.max_steiner_points;
    o.target_faces = p.merge.target_faces;
    o.perturb = p.merge.perturb ? 1 : 0;
    o.fit_colors = p.fit_colors ? 1 : 0;
    o.validate = p.validate ? 1 : 0;
    o.max_pixels = p.limits.max_pixels;
    o.max_dimension = p.limits.max_dimension;
    o.max_segments = p.limits.max_segments;
    o.threads = p.threads;
    return o;
}

bool is_flag(std::int32_t v) { return v == 0 || v == 1; }

bool fits_size_t(std::uint64_t v) { return v <= std::numeric_limits<std::size_t>::max(); }

}  // namespace

Status to_pipeline_options(const ccm_options* options, PipelineOptions& out) {
    out = PipelineOptions{};
    ccm_options o = default_options();
    if (options != nullptr) {
        // A caller compiled against an older ccm.h passes a shorter struct: its fields are copied,
        // the newer ones keep their defaults.
        if (options->struct_size < sizeof(std::size_t) || options->struct_size > sizeof(ccm_options))
            return invalid("options: struct_size is not sizeof(ccm_options) (call ccm_options_init)");
        std::memcpy(&o, options, options->struct_size);
    }
    if (!is_flag(o.perturb) || !is_flag(o.fit_colors) || !is_flag(o.validate))
        return invalid("options: perturb, fit_colors and validate must be 0 or 1");
    if (o.threads < 1) return invalid("options: threads must be >= 1");
    if (o.max_pixels <= 0 || o.max_dimension <= 0 || o.max_segments <= 0)
        return invalid("options: max_pixels, max_dimension and max_segments must be > 0");
    if (!fits_size_t(o.max_steiner_points) || !fits_size_t(o.target_faces))
        return invalid("options: max_steiner_points or target_faces too large for this machine");
    out.lsd.scale = o.lsd_scale;
    out.lsd.sigma_scale = o.lsd_sigma_scale;
    out.lsd.quant = o.lsd_quant;
    out.lsd.angle_tolerance_deg = o.lsd_angle_tolerance_deg;
    out.lsd.log_eps = o.lsd_log_eps;
    out.lsd.density_threshold = o.lsd_density_threshold;
    out.lsd.n_bins = o.lsd_n_bins;
    // As `ccm run` does: epsilon is also the merge's largest vertex move, the angle bound is the
    // refinement's and the merge's, and the vertex clearance never exceeds r = cut_fraction * eps.
    out.pslg.min_distance_px = o.min_distance_px;
    out.merge.perturb_distance_px = o.min_distance_px;
    out.pslg.min_graph_angle_deg = o.min_graph_angle_deg;
    out.pslg.cut_fraction = o.cut_fraction;
    if (o.cut_fraction * o.min_distance_px < out.pslg.vertex_clearance_px)
        out.pslg.vertex_clearance_px = o.cut_fraction * o.min_distance_px;
    out.min_angle_deg = o.min_angle_deg;
    out.refine.max_area_px2 = o.max_area_px2;
    out.refine.max_steiner_points = static_cast<std::size_t>(o.max_steiner_points);
    out.merge.target_faces = static_cast<std::size_t>(o.target_faces);
    out.merge.perturb = o.perturb != 0;
    out.fit_colors = o.fit_colors != 0;
    out.validate = o.validate != 0;
    out.limits.max_pixels = o.max_pixels;
    out.limits.max_dimension = o.max_dimension;
    out.limits.max_segments = o.max_segments;
    out.threads = o.threads;
    return Status::success();
}

// The C functions, defined in this namespace so that its helpers need no qualification (a function
// with C language linkage is the same function in whatever namespace it is declared).
extern "C" {

const char* ccm_status_name(int status) {
    switch (status) {
        case CCM_OK: return "ok";
        case CCM_INVALID_ARGUMENT: return "invalid_argument";
        case CCM_LIMIT_EXCEEDED: return "limit_exceeded";
        case CCM_BUDGET_EXHAUSTED: return "budget_exhausted";
        case CCM_DECODE_ERROR: return "decode_error";
        case CCM_IO_ERROR: return "io_error";
        case CCM_INTERNAL_ERROR: return "internal_error";
        case CCM_OUT_OF_MEMORY: return "out_of_memory";
    }
    return "unknown";
}

const char* ccm_version(void) { return CCM_VERSION_STRING; }

int ccm_c_api_version(void) { return CCM_C_API_VERSION; }

ccm_context* ccm_context_new(void) { return new_handle<ccm_context>(); }

void ccm_context_free(ccm_context* context) { delete context; }

const char* ccm_context_message(const ccm_context* context) {
    return context == nullptr ? "" : context->message.c_str();
}

ccm_status ccm_image_load(ccm_context* context, const char* path, ccm_image** out) {
    return call(context, [&] {
        if (path == nullptr || out == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_image_load: path and out must not be NULL");
        ccm::Image image;
        const ccm_status st = finish(context, ccm::load_image(path, image));
        if (st != CCM_OK) return st;
        ccm_image* handle = new_handle<ccm_image>();
        if (handle == nullptr) return fail(context, CCM_OUT_OF_MEMORY, "out of memory");
        handle->image = std::move(image);
        *out = handle;
        return CCM_OK;
    });
}

ccm_status ccm_image_create(ccm_context* context, const void* pixels, int32_t width, int32_t height,
                            int32_t channels, ptrdiff_t stride_bytes, int32_t sample_type,
                            ccm_image** out) {
    return call(context, [&] {
        if (pixels == nullptr || out == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_image_create: pixels and out must not be NULL");
        if (sample_type != CCM_U8 && sample_type != CCM_U16 && sample_type != CCM_F32)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_image_create: unknown sample type");
        ccm::ImageView view;
        view.data = pixels;
        view.width = width;
        view.height = height;
        view.channels = channels;
        view.stride_bytes = stride_bytes;
        view.type = sample_type == CCM_U8 ? ccm::SampleType::u8
                    : sample_type == CCM_U16 ? ccm::SampleType::u16 : ccm::SampleType::f32;
        ccm_status st = finish(context, ccm::check_view(view, ccm::Limits{}, "ccm_image_create"));
        if (st != CCM_OK) return st;
        ccm::Image image;
        st = finish(context, image.resize(width, height, channels, view.type));
        if (st != CCM_OK) return st;
        const std::size_t row_bytes = static_cast<std::size_t>(width) * channels * ccm::sample_bytes(view.type);
        for (std::int32_t y = 0; y < height; ++y)
            std::memcpy(image.bytes.data() + y * row_bytes, view.row(y), row_bytes);
        ccm_image* handle = new_handle<ccm_image>();
        if (handle == nullptr) return fail(context, CCM_OUT_OF_MEMORY, "out of memory");
        handle->image = std::move(image);
        *out = handle;
        return CCM_OK;
    });
}

void ccm_image_free(ccm_image* image) { delete image; }

ccm_status ccm_image_info(ccm_context* context, const ccm_image* image, int32_t* width,
                          int32_t* height, int32_t* channels, ccm_sample_type* type) {
    return call(context, [&] {
        if (image == nullptr) return fail(context, CCM_INVALID_ARGUMENT, "ccm_image_info: image is NULL");
        const ccm::Image& im = image->image;
        if (width != nullptr) *width = im.width;
        if (height != nullptr) *height = im.height;
        if (channels != nullptr) *channels = im.channels;
        if (type != nullptr)
            *type = im.type == ccm::SampleType::u8 ? CCM_U8 : im.type == ccm::SampleType::u16 ? CCM_U16 : CCM_F32;
        return CCM_OK;
    });
}

ccm_status ccm_image_write(ccm_context* context, const ccm_image* image, const char* path) {
    return call(context, [&] {
        if (image == nullptr || path == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_image_write: image and path must not be NULL");
        return finish(context, ccm::write_image(image->image.view(), path));
    });
}

ccm_status ccm_options_init(ccm_options* options, size_t struct_size) {
    return init_versioned_options(options, struct_size, default_options());
}

}  // extern "C"

}  // namespace ccm::c_api
