// pipeline/pipeline.cpp — run_pipeline (ccm/pipeline.hpp): the CCM pipeline of the ISVC 2016
// paper in the order the paper gives (docs/README.md#the-pipeline), composed
// from the stage functions: gray → LSD → build_pslg (adds the +0.5 shift and the border) →
// triangulate + refine → merge_convex → coverage → least-squares colours.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <string>
#include <utility>

namespace ccm {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

Status stage_error(const char* stage, const Status& st) {
    return Status::error(st.code, std::string(stage) + ": " + st.message);
}

// Exact coverage of `mesh` and its least-squares colours: per channel for colour input, and on
// the gray image for the gray nRMS (comparable with the authors' gray-only program).
Status fit_mesh_colors(const PolygonMesh& mesh, const ImageView& image, const ImageView& gray_view,
                       const PipelineOptions& options, Coverage& coverage, ColorFit& fit,
                       double& nrms, double& nrms_rgb) {
    CoverageOptions cov = options.coverage;
    cov.limits = options.limits;
    Status st = compute_coverage(mesh, image.width, image.height, cov, coverage);
    if (!st) return stage_error("coverage", st);
    FitOptions fit_options = options.fit;
    fit_options.threads = options.threads;
    const bool colour = image.channels >= 3;
    if (colour) {
        // The colour fit and the gray one share the coverage: one call, one pass over the
        // pixels and one normal matrix for both (same results as two fit_colors calls).
        const ImageView images[2] = {image, gray_view};
        ColorFit fits[2];
        st = fit_colors(coverage, images, 2, fit_options, fits);
        if (!st) return stage_error("colors", st);
        fit = std::move(fits[0]);
        nrms_rgb = fit.nrms;
        nrms = fits[1].nrms;
    } else {
        st = fit_colors(coverage, gray_view, fit_options, fit);
        if (!st) return stage_error("colors", st);
        nrms = fit.nrms;
    }
    return Status::success();
}

// The guarantees of G, checked (validate_pslg). When the build stopped at its work budget the
// segments it skipped are not covered, as documented; then every guarantee but coverage is checked.
Status validate_graph(const PslgOptions& pslg, PipelineResult& result) {
    static const std::vector<Segment> kNoSegments;
    const std::vector<Segment>& covered = result.pslg_budget_exhausted ? kNoSegments : result.segments;
    result.graph_validation = validate_pslg(result.graph, result.width, result.height, pslg, covered);
    if (!result.graph_validation.ok())
        return Status::error(StatusCode::internal_error,
                             "pslg: the graph fails validation: " + result.graph_validation.first_problem());
    return Status::success();
}

// The invariants of the refined triangulation, checked (validate_triangulation): it covers the
// image rectangle.
Status validate_triangles(PipelineResult& result) {
    ValidateOptions check;
    check.compute_angles = false;
    check.expected_area_px2 = static_cast<double>(result.width) * static_cast<double>(result.height);
    result.triangulation_validation = validate_triangulation(result.triangles, check);
    if (!result.triangulation_validation.ok())
        return Status::error(StatusCode::internal_error, "refine: the triangulation fails validation: " +
                                                             result.triangulation_validation.first_problem());
    return Status::success();
}

// The guarantees of one mesh, checked (validate_convex_mesh).
Status validate_mesh(const PolygonMesh& mesh, const PipelineOptions& options, PipelineResult& result) {
    // The angle bound inherited from the triangulation is the smaller of the merge's bound and
    // the triangulation's own smallest angle (small input angles of G).
    const double bound = std::min(options.merge.min_angle_deg, result.refine_report.min_angle_deg);
    result.validation = validate_convex_mesh(mesh, result.width, result.height, &result.graph, bound);
    result.min_angle_deg = result.validation.min_angle_deg;
    if (!result.validation.ok())
        return Status::error(StatusCode::internal_error,
                             "merge: the convex mesh fails validation: " + result.validation.first_problem());
    return Status::success();
}

// Error objective, densification (ccm/error_mesh.hpp): G plus Steiner points where the image's
// error is, triangulated; the added points are free vertices for the merge (they may be cut).
// The paper's triangulation is made first; points are added only as far as it has fewer than
// error.triangles_per_face triangles per face of the largest count (one point makes about two).
Status triangulate_densified(const ImageView& gray, const PipelineOptions& options,
                             const TriangulateOptions& tri, PipelineResult& result) {
    Status st = triangulate(result.graph, tri, result.triangles, result.triangulate_report);
    if (!st) return stage_error("triangulate", st);
    std::size_t faces = options.merge.target_faces;
    for (std::size_t n : options.face_counts) faces = std::max(faces, n);
    if (faces == 0 || options.error.triangles_per_face <= 0) return Status::success();
    TriMesh plain = result.triangles;
    RefineReport plain_report;
    st = refine_delaunay(options.refine, plain, plain_report);
    if (!st && st.code != StatusCode::budget_exhausted) return stage_error("refine", st);
    const double wanted = options.error.triangles_per_face * static_cast<double>(faces) -
                          static_cast<double>(plain.triangles.size());
    if (wanted <= 0) return Status::success();
    std::vector<Vec2> points;
    st = error_steiner_points(gray, result.graph, static_cast<std::size_t>(std::min(wanted / 2, 1e9)),
                              options.error, points);
    if (!st) return stage_error("densify", st);
    Pslg dense = result.graph;
    const std::size_t graph_vertices = dense.vertices.size();
    dense.vertices.insert(dense.vertices.end(), points.begin(), points.end());
    st = triangulate(dense, tri, result.triangles, result.triangulate_report);
    if (!st) return stage_error("triangulate", st);
    for (std::size_t i = graph_vertices; i < dense.vertices.size(); ++i) {
        const std::uint32_t v = result.triangulate_report.vertex_map[i];
        if (v < result.triangles.kind.size() && result.triangles.kind[v] == VertexKind::input &&
            result.triangles.input_index[v] >= graph_vertices) {
            result.triangles.kind[v] = VertexKind::free;
            result.triangles.input_index[v] = kNoIndex;
        }
    }
    result.error_report.added_points = points.size();
    return Status::success();
}

// Error objective, merge: one cost-ordered merge through every requested count.
Status merge_error_objective(const ImageView& image, const PipelineOptions& options,
                             PipelineResult& result, std::vector<PolygonMesh>& meshes,
                             std::vector<MergeReport>& reports) {
    std::vector<std::size_t> counts = options.face_counts;
    if (counts.empty() && options.merge.target_faces != 0) counts.push_back(options.merge.target_faces);
    ErrorMeshOptions error = options.error;
    error.threads = options.threads;
    Status st = merge_by_error(result.triangles, image, options.merge, error, counts, meshes,
                               reports, result.error_report);
    if (!st) return stage_error("merge", st);
    return Status::success();
}

// 5. Exact coverage and least-squares colours of the result's mesh, and of every further count
// of a curve (the first count is `polygons` itself). Shared by both methods.
Status fit_stage(const ImageView& image, const ImageView& gray_view, const PipelineOptions& options,
                 PipelineResult& result) {
    const Clock::time_point t0 = Clock::now();
    Status st = fit_mesh_colors(result.polygons, image, gray_view, options, result.coverage, result.fit,
                                result.nrms, result.nrms_rgb);
    if (!st) return st;
    result.time_ms.colors = ms_since(t0);
    for (std::size_t i = 0; i < result.curve.size(); ++i) {
        CurvePoint& c = result.curve[i];
        if (i == 0) {
            c.fit = result.fit;
            c.nrms = result.nrms;
            c.nrms_rgb = result.nrms_rgb;
            continue;
        }
        Coverage coverage;
        st = fit_mesh_colors(c.polygons, image, gray_view, options, coverage, c.fit, c.nrms, c.nrms_rgb);
        if (!st) return st;
    }
    return Status::success();
}

// Method::voronoi after LSD: the Voronoi partition of Duan & Lafarge (ccm/voronoi.hpp) on LSD's
// segments shifted into the pixel-corner frame, then the same validation as the CCM's (no graph,
// no angle bound: Voronoi cells have none).
Status voronoi_stage(const ImageView& gray_view, const PipelineOptions& options, PipelineResult& result) {
    const Clock::time_point t0 = Clock::now();
    std::vector<Segment> shifted = result.segments;
    for (Segment& s : shifted) {
        s.a = {s.a.x + 0.5, s.a.y + 0.5};
        s.b = {s.b.x + 0.5, s.b.y + 0.5};
    }
    VoronoiOptions vor = options.voronoi;
    vor.limits = options.limits;
    Status st = voronoi_partition(gray_view, shifted, vor, result.polygons, result.voronoi);
    if (!st) return stage_error("voronoi", st);
    result.time_ms.voronoi = ms_since(t0);
    if (options.validate) {
        result.validation = validate_convex_mesh(result.polygons, result.width, result.height, nullptr, 0.0);
        if (!result.validation.ok())
            return Status::error(StatusCode::internal_error,
                                 "voronoi: the partition fails validation: " + result.validation.first_problem());
    }
    result.min_angle_deg = min_face_angle_deg(result.polygons);
    return Status::success();
}

// Error objective, segment selection (docs/error-mesh.md#segment-selection): segments whose
// two sides differ by less than error.min_contrast, measured on the image LSD saw, are left out
// of G. `segments` keeps the others, so G, its coverage guarantee and the validation are about
// exactly the kept set.
Status select_segments(const ImageView& lsd_image, const PipelineOptions& options, PipelineResult& result) {
    const double threshold = options.error.min_contrast;
    if (!(threshold >= 0.0) || !std::isfinite(threshold))
        return Status::error(StatusCode::invalid_argument, "segments: error.min_contrast must be finite and >= 0");
    if (options.objective != MergeObjective::error || threshold == 0.0) return Status::success();
    std::vector<double> contrast;
    Status st = segment_contrasts(lsd_image, result.segments, contrast);
    if (!st) return stage_error("segments", st);
    std::vector<Segment> kept;
    for (std::size_t i = 0; i < result.segments.size(); ++i) {
        if (contrast[i] >= threshold) {
            kept.push_back(result.segments[i]);
        } else {
            result.dropped_segments.push_back(result.segments[i]);
            result.dropped_segment_indices.push_back(i);
        }
    }
    result.segments.swap(kept);
    return Status::success();
}

// ColorEdges::automatic: colour edges serve the error objective (faces where the error is, and
// an isoluminant boundary is error the gray image cannot see); the faithful objective keeps the
// paper's gray LSD and its outputs.
bool use_color_edges(const PipelineOptions& options) {
    if (options.color_edges == ColorEdges::automatic) return options.objective == MergeObjective::error;
    return options.color_edges == ColorEdges::on;
}

}  // namespace

namespace {

// The stage options as run_pipeline uses them: the one Min Angle given to the refinement and to
// the merge.
PipelineOptions with_one_angle_bound(const PipelineOptions& given) {
    PipelineOptions options = given;
    options.refine.min_angle_deg = given.min_angle_deg;
    options.merge.min_angle_deg = given.min_angle_deg;
    return options;
}

// The gray image: LSD's input and the reference for the gray nRMS (the authors' program reads the
// image as 8-bit gray). A one-channel image is its own gray image (to_gray would copy it sample
// for sample): no copy, one byte per pixel less for the whole run; else it is made in `gray`.
Status gray_of(const ImageView& image, Image& gray, ImageView& view) {
    view = image;
    if (image.channels == 1) return Status::success();
    const Status st = to_gray(image, gray);
    if (!st) return stage_error("gray", st);
    view = gray.view();
    return Status::success();
}

// 1. LSD on the gray image (on the colour image with colour edges), then, in error mode, the
// segment selection; `gray` and `gray_view` receive the gray image (gray_of). An 8- or 16-bit
// colour image goes to LSD as it is: LSD makes the same gray of it (to_gray) and frees it once
// it has sampled it, so the gray made here afterwards is never held beside LSD's buffers (a
// byte per pixel less at the peak of a colour run, which is LSD's). A float image is made gray
// first, as before: LSD would check its alpha for finite values too, which the gray never reads.
Status lsd_stage(const ImageView& image, const PipelineOptions& options, PipelineResult& result, Image& gray,
                 ImageView& gray_view) {
    const Clock::time_point t0 = Clock::now();
    LsdOptions lsd = options.lsd;
    lsd.limits = options.limits;
    lsd.threads = options.threads;
    lsd.color_gradient = image.channels >= 3 && use_color_edges(options);
    result.color_edges = lsd.color_gradient;
    const bool gray_first = image.type == SampleType::f32;
    Status st = gray_first ? gray_of(image, gray, gray_view) : Status::success();
    if (!st) return st;
    st = detect_segments(lsd.color_gradient || !gray_first ? image : gray_view, lsd, result.segments);
    if (!st) return stage_error("lsd", st);
    if (!gray_first) st = gray_of(image, gray, gray_view);
    if (!st) return st;
    const ImageView& lsd_image = lsd.color_gradient ? image : gray_view;
    if (options.method == Method::ccm) {
        st = select_segments(lsd_image, options, result);
        if (!st) return st;
    }
    result.time_ms.lsd = ms_since(t0);
    return Status::success();
}

// 2. Segment refinement (Algorithm 3): planar graph G with the border. A work budget that runs
// out is tolerated (the budget_exhausted policy, core.hpp).
Status graph_stage(const PipelineOptions& options, PipelineResult& result) {
    const Clock::time_point t0 = Clock::now();
    PslgOptions pslg = options.pslg;
    pslg.limits = options.limits;
    const Status st = build_pslg(result.segments, result.width, result.height, pslg, result.graph,
                                 result.pslg_report);
    if (st.code == StatusCode::budget_exhausted) {
        result.pslg_budget_exhausted = true;  // G is valid, some segments were not inserted
    } else if (!st) {
        return stage_error("pslg", st);
    }
    result.time_ms.pslg = ms_since(t0);
    return options.validate ? validate_graph(pslg, result) : Status::success();
}

// The automatic Steiner budget (RefineOptions) is 20 per vertex + 10^4; here its constant is at
// most the pixel count, so the work downstream (faces, coverage, colour fit) stays bounded by the
// input's size on tiny images refined to angles where refinement need not end (above ~34°).
// Unchanged for any image of 10^4 pixels or more.
RefineOptions pipeline_refine_options(const PipelineOptions& options, const PipelineResult& result) {
    RefineOptions refine_options = options.refine;
    if (refine_options.max_steiner_points == 0) {
        const std::size_t pixels = static_cast<std::size_t>(result.width) * static_cast<std::size_t>(result.height);
        refine_options.max_steiner_points = 20 * result.triangles.vertices.size() + std::min<std::size_t>(10000, pixels);
    }
    return refine_options;
}

// 3. Constrained Delaunay triangulation of G (densified for the error objective) and refinement
// to the minimum angle; a Steiner budget that runs out is tolerated (core.hpp).
Status triangulation_stage(const ImageView& gray_view, const PipelineOptions& options, PipelineResult& result) {
    const Clock::time_point t0 = Clock::now();
    TriangulateOptions tri = options.triangulate;
    tri.limits = options.limits;
    Status st;
    if (options.objective == MergeObjective::error) {
        st = triangulate_densified(gray_view, options, tri, result);
        if (!st) return st;
    } else {
        st = triangulate(result.graph, tri, result.triangles, result.triangulate_report);
        if (!st) return stage_error("triangulate", st);
    }
    const Clock::time_point t_refine = Clock::now();
    st = refine_delaunay(pipeline_refine_options(options, result), result.triangles, result.refine_report);
    if (st.code == StatusCode::budget_exhausted) {
        result.refine_budget_exhausted = true;  // the mesh is valid, only some angles are worse
    } else if (!st) {
        return stage_error("refine", st);
    }
    result.time_ms.refine = ms_since(t_refine);
    result.time_ms.triangulate = ms_since(t0);
    return options.validate ? validate_triangles(result) : Status::success();
}

// 4. Convex merge (Algorithm 4), or the error objective's merge (ccm/error_mesh.hpp): one mesh
// per requested face count, the first one into `polygons`, the others into the curve.
Status merge_stage(const ImageView& image, const PipelineOptions& options, PipelineResult& result) {
    const Clock::time_point t0 = Clock::now();
    std::vector<PolygonMesh> meshes;
    std::vector<MergeReport> reports;
    if (options.objective == MergeObjective::error) {
        const Status st = merge_error_objective(image, options, result, meshes, reports);
        if (!st) return st;
    } else {
        const std::size_t runs = std::max<std::size_t>(1, options.face_counts.size());
        meshes.resize(runs);
        reports.resize(runs);
        for (std::size_t i = 0; i < runs; ++i) {
            MergeOptions merge = options.merge;
            if (!options.face_counts.empty()) merge.target_faces = options.face_counts[i];
            const Status st = merge_convex(result.triangles, merge, meshes[i], reports[i]);
            if (!st) return stage_error("merge", st);
        }
    }
    result.polygons = std::move(meshes[0]);
    result.merge_report = reports[0];
    for (std::size_t i = 1; i < meshes.size(); ++i) {
        CurvePoint c;
        c.target = options.face_counts[i];
        c.polygons = std::move(meshes[i]);
        c.merge_report = reports[i];
        result.curve.push_back(std::move(c));
    }
    result.time_ms.merge = ms_since(t0);
    return Status::success();
}

// The guarantees of every merged mesh, checked (when options.validate), and the smallest angle;
// then the curve gets its first point, `polygons` itself.
Status check_meshes(const PipelineOptions& options, PipelineResult& result) {
    if (options.validate) {
        for (const CurvePoint& c : result.curve) {
            const Status st = validate_mesh(c.polygons, options, result);
            if (!st) return st;
        }
        const Status st = validate_mesh(result.polygons, options, result);
        if (!st) return st;
    } else {
        result.min_angle_deg = min_face_angle_deg(result.polygons);
    }
    if (!options.face_counts.empty()) {  // the first count is `polygons`; the curve lists all
        CurvePoint first;
        first.target = options.face_counts[0];
        first.polygons = result.polygons;
        first.merge_report = result.merge_report;
        result.curve.insert(result.curve.begin(), std::move(first));
    }
    return Status::success();
}

// The steps of run_pipeline, into a fresh `result`.
Status run_steps(const ImageView& image, const PipelineOptions& options, PipelineResult& result) {
    const Clock::time_point t_start = Clock::now();
    Status st = check_view(image, options.limits, "image");
    if (!st) return st;
    result.width = image.width;
    result.height = image.height;
    result.channels = image.channels;

    Image gray;
    ImageView gray_view;
    st = lsd_stage(image, options, result, gray, gray_view);
    if (st && options.method == Method::voronoi) {
        st = voronoi_stage(gray_view, options, result);
    } else {
        if (st) st = graph_stage(options, result);
        if (st) st = triangulation_stage(gray_view, options, result);
        if (st) st = merge_stage(image, options, result);
        if (st) st = check_meshes(options, result);
        result.triangle_count = result.triangles.triangles.size();
        if (!options.keep_triangles) result.triangles = TriMesh{};  // before the coverage's peak
    }
    if (st && options.fit_colors) st = fit_stage(image, gray_view, options, result);  // 5. coverage and colours
    result.time_ms.total = ms_since(t_start);
    return st;
}

}  // namespace

bool validate_by_default() {
#ifdef NDEBUG
    return false;
#else
    return true;
#endif
}

Status fit_pipeline_colors(const ImageView& image, const PipelineOptions& options, PipelineResult& result) {
    Status st = check_view(image, options.limits, "image");
    if (!st) return st;
    if (image.width != result.width || image.height != result.height || image.channels != result.channels)
        return Status::error(StatusCode::invalid_argument,
                             "colors: the image (" + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                 ", " + std::to_string(image.channels) + " channels) is not the one of the result (" +
                                 std::to_string(result.width) + "x" + std::to_string(result.height) + ", " +
                                 std::to_string(result.channels) + " channels)");
    Image gray;
    ImageView gray_view;
    st = gray_of(image, gray, gray_view);
    if (st) st = fit_stage(image, gray_view, options, result);
    if (!st) {  // nothing half-fitted is left behind
        result.coverage = Coverage{};
        result.fit = ColorFit{};
        result.nrms = 0.0;
        result.nrms_rgb = -1.0;
        for (CurvePoint& c : result.curve) {
            c.fit = ColorFit{};
            c.nrms = 0.0;
            c.nrms_rgb = -1.0;
        }
        return st;
    }
    result.time_ms.total += result.time_ms.colors;
    return Status::success();
}

Status run_pipeline(const ImageView& image, const PipelineOptions& given, PipelineResult& result) {
    PipelineResult local;  // moved into `result` only on success
    const Status st = run_steps(image, with_one_angle_bound(given), local);
    result = st ? std::move(local) : PipelineResult{};
    return st;
}

}  // namespace ccm
