// c_api/c_api_stages.cpp — the C API (ccm/ccm.h), part 3: the stages alone. LSD with LSD 1.6's
// seven output columns, and the constrained Delaunay triangulator with optional refinement
// (the functions of ccm/lsd.hpp and ccm/triangulation.hpp).
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "c_api/c_api_internal.hpp"

#include "ccm/triangulation.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

struct ccm_segments {
    std::vector<double> rows;  // 7 per segment: x1 y1 x2 y2 width p -log10(NFA)
};

struct ccm_triangulation {
    ccm::TriMesh mesh;
    std::vector<double> vertices;  // x, y pairs
    std::vector<std::uint32_t> triangles, neighbours;
    std::vector<std::uint8_t> constrained;
    std::uint64_t crossing_vertices = 0;
    std::uint64_t steiner_points = 0;
    double min_angle_deg = 0.0;
    bool budget_exhausted = false;
};

namespace ccm::c_api {
namespace {

ccm_tri_options default_tri_options() {
    ccm_tri_options o{};
    o.struct_size = sizeof(ccm_tri_options);
    o.convex_hull = 1;
    o.use_holes = 1;
    o.quality = 1;
    const RefineOptions refine;
    o.min_angle_deg = refine.min_angle_deg;
    o.max_area_px2 = refine.max_area_px2;
    o.max_steiner_points = refine.max_steiner_points;
    return o;
}

Status read_tri_options(const ccm_tri_options* options, ccm_tri_options& o) {
    o = default_tri_options();
    if (options == nullptr) return Status::success();
    if (options->struct_size < sizeof(std::size_t) || options->struct_size > sizeof(ccm_tri_options))
        return invalid("tri options: struct_size is not sizeof(ccm_tri_options) (call ccm_tri_options_init)");
    std::memcpy(&o, options, options->struct_size);
    const auto flag = [](std::int32_t v) { return v == 0 || v == 1; };
    if (!flag(o.convex_hull) || !flag(o.use_holes) || !flag(o.quality))
        return invalid("tri options: convex_hull, use_holes and quality must be 0 or 1");
    if (o.max_steiner_points > std::numeric_limits<std::size_t>::max())
        return invalid("tri options: max_steiner_points too large for this machine");
    return Status::success();
}

std::vector<Vec2> to_points(const double* xy, std::size_t count) {
    std::vector<Vec2> points(count);
    for (std::size_t i = 0; i < count; ++i) points[i] = {xy[2 * i], xy[2 * i + 1]};
    return points;
}

/// Triangulates (and refines, with quality) into `t`; the C arrays are filled afterwards.
Status triangulate_into(const Pslg& pslg, const ccm_tri_options& o, ccm_triangulation& t) {
    TriangulateOptions tri;
    tri.domain = o.convex_hull ? TriangulateDomain::convex_hull : TriangulateDomain::enclosed_by_segments;
    tri.use_holes = o.use_holes != 0;
    TriangulateReport report;
    Status st = triangulate(pslg, tri, t.mesh, report);
    if (!st) return st;
    t.crossing_vertices = report.crossing_vertices;
    if (o.quality) {
        RefineOptions refine_options;
        refine_options.min_angle_deg = o.min_angle_deg;
        refine_options.max_area_px2 = o.max_area_px2;
        refine_options.max_steiner_points = static_cast<std::size_t>(o.max_steiner_points);
        RefineReport refined;
        st = refine_delaunay(refine_options, t.mesh, refined);
        t.budget_exhausted = st.code == StatusCode::budget_exhausted;  // the mesh is still valid
        if (!st && !t.budget_exhausted) return st;
        t.steiner_points = refined.steiner_points;
    }
    double min_angle = 180.0;
    for (std::size_t i = 0; i < t.mesh.triangles.size(); ++i)
        for (double a : triangle_angles_deg(t.mesh, i)) min_angle = std::min(min_angle, a);
    t.min_angle_deg = t.mesh.triangles.empty() ? 0.0 : min_angle;
    return Status::success();
}

void flatten_triangulation(ccm_triangulation& t) {
    for (const Vec2& v : t.mesh.vertices) {
        t.vertices.push_back(v.x);
        t.vertices.push_back(v.y);
    }
    for (std::size_t i = 0; i < t.mesh.triangles.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            t.triangles.push_back(t.mesh.triangles[i][k]);
            t.neighbours.push_back(t.mesh.neighbours[i][k]);
            t.constrained.push_back(t.mesh.constrained[i][k] ? 1 : 0);
        }
    }
}

}  // namespace

extern "C" {

ccm_status ccm_lsd(ccm_context* context, const ccm_image* image, const ccm_options* options,
                   ccm_segments** out) {
    return call(context, [&] {
        if (image == nullptr || out == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_lsd: image and out must not be NULL");
        PipelineOptions pipeline;
        ccm_status st = finish(context, to_pipeline_options(options, pipeline));
        if (st != CCM_OK) return st;
        LsdOptions lsd = pipeline.lsd;
        lsd.limits = pipeline.limits;
        std::vector<Segment> segments;
        LsdWorkspace local;  // used only without a context (which keeps one between calls)
        LsdWorkspace& workspace = context != nullptr ? context->lsd_workspace : local;
        st = finish(context, detect_segments(image->image.view(), lsd, segments, workspace));
        if (st != CCM_OK) return st;
        ccm_segments* handle = new_handle<ccm_segments>();
        if (handle == nullptr) return fail(context, CCM_OUT_OF_MEMORY, "out of memory");
        handle->rows.reserve(7 * segments.size());
        for (const Segment& s : segments)
            handle->rows.insert(handle->rows.end(), {s.a.x, s.a.y, s.b.x, s.b.y, s.width, s.p, s.log_nfa});
        *out = handle;
        return CCM_OK;
    });
}

ccm_status ccm_segments_data(ccm_context* context, const ccm_segments* segments,
                             const double** rows, size_t* count) {
    return call(context, [&] {
        if (segments == nullptr || rows == nullptr || count == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_segments_data: NULL argument");
        *rows = segments->rows.data();
        *count = segments->rows.size() / 7;
        return CCM_OK;
    });
}

void ccm_segments_free(ccm_segments* segments) { delete segments; }

ccm_status ccm_tri_options_init(ccm_tri_options* options, size_t struct_size) {
    return init_versioned_options(options, struct_size, default_tri_options());
}

ccm_status ccm_triangulate(ccm_context* context, const double* vertices, size_t vertex_count,
                           const uint32_t* segments, size_t segment_count, const double* holes,
                           size_t hole_count, const ccm_tri_options* options,
                           ccm_triangulation** out) {
    return call(context, [&] {
        if (out == nullptr || (vertices == nullptr && vertex_count > 0) ||
            (segments == nullptr && segment_count > 0) || (holes == nullptr && hole_count > 0))
            return fail(context, CCM_INVALID_ARGUMENT,
                        "ccm_triangulate: out is NULL, or an array is NULL with a non-zero count");
        // Counts beyond what could ever be triangulated are refused before anything is copied.
        const std::size_t max_count = std::size_t{1} << 30;
        if (vertex_count > max_count || segment_count > max_count || hole_count > max_count)
            return fail(context, CCM_LIMIT_EXCEEDED, "ccm_triangulate: more than 2^30 vertices, segments or holes");
        ccm_tri_options o;
        ccm_status st = finish(context, read_tri_options(options, o));
        if (st != CCM_OK) return st;
        Pslg pslg;
        pslg.vertices = to_points(vertices, vertex_count);
        pslg.holes = to_points(holes, hole_count);
        pslg.segments.resize(segment_count);
        for (std::size_t i = 0; i < segment_count; ++i) pslg.segments[i] = {segments[2 * i], segments[2 * i + 1]};
        ccm_triangulation* t = new_handle<ccm_triangulation>();
        if (t == nullptr) return fail(context, CCM_OUT_OF_MEMORY, "out of memory");
        st = finish(context, triangulate_into(pslg, o, *t));
        if (st != CCM_OK) {
            delete t;
            return st;
        }
        flatten_triangulation(*t);
        *out = t;
        return CCM_OK;
    });
}

ccm_status ccm_triangulation_mesh(ccm_context* context, const ccm_triangulation* triangulation,
                                  ccm_tri_mesh* out) {
    return call(context, [&] {
        if (triangulation == nullptr || out == nullptr)
            return fail(context, CCM_INVALID_ARGUMENT, "ccm_triangulation_mesh: NULL argument");
        const ccm_triangulation& t = *triangulation;
        out->vertices = t.vertices.data();
        out->vertex_count = t.vertices.size() / 2;
        out->triangles = t.triangles.data();
        out->neighbours = t.neighbours.data();
        out->constrained = t.constrained.data();
        out->triangle_count = t.triangles.size() / 3;
        out->crossing_vertices = t.crossing_vertices;
        out->steiner_points = t.steiner_points;
        out->min_angle_deg = t.min_angle_deg;
        out->budget_exhausted = t.budget_exhausted ? 1 : 0;
        return CCM_OK;
    });
}

void ccm_triangulation_free(ccm_triangulation* triangulation) { delete triangulation; }

}  // extern "C"

}  // namespace ccm::c_api
