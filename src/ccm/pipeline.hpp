// ccm/pipeline.hpp — the whole convex constrained mesh (CCM) pipeline of Forsythe, Kurlin and
// Fitzgibbon (ISVC 2016; docs/README.md#the-pipeline):
// LSD on the gray image → segment refinement (Alg. 3) → constrained Delaunay triangulation and
// Delaunay refinement → convex merge (Alg. 4) → exact pixel coverage → least-squares colours and
// nRMS. `run_pipeline` is only the composition of the stage functions and keeps every
// intermediate, so a caller can stop at any stage or inspect it.
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/colors.hpp"
#include "ccm/core.hpp"
#include "ccm/coverage.hpp"
#include "ccm/error_mesh.hpp"
#include "ccm/image.hpp"
#include "ccm/lsd.hpp"
#include "ccm/merge.hpp"
#include "ccm/pslg.hpp"
#include "ccm/triangulation.hpp"
#include "ccm/voronoi.hpp"

#include <vector>

namespace ccm {

/// True when the library itself was built without NDEBUG (a debug build): the default of
/// PipelineOptions::validate. A function, not an inline constant, so that the library's build
/// decides it, never the NDEBUG of the code that includes this header.
bool validate_by_default();

/// Which partition run_pipeline makes after LSD.
enum class Method {
    ccm,      ///< the convex constrained mesh: G, CDT + refinement, convex merge (the default)
    voronoi,  ///< Duan & Lafarge's Voronoi superpixels (ccm/voronoi.hpp), the paper's baseline
};

/// Whether LSD reads the colours of a colour image (LsdOptions::color_gradient, Di Zenzo's
/// colour gradient; docs/lsd.md#colour-edges) or its gray version. No effect on gray input.
/// Off by default for both objectives: on photographs the colour gradient adds segments that
/// raise the error more often than they lower it (docs/lsd.md#colour-edges, measured); it is for
/// images whose boundaries are colour edges (graphics, maps, synthetic partitions).
enum class ColorEdges {
    automatic,  ///< on for the error objective, off for the faithful one (the paper's gray LSD)
    on,
    off,
};

struct PipelineOptions {
    Method method = Method::ccm;
    /// Min Angle, the one angle bound of the mesh (degrees, 0..45): run_pipeline gives it to the
    /// refinement and to the merge (it overrides refine.min_angle_deg and merge.min_angle_deg),
    /// and the validator checks every face corner against it. Its relation to φ
    /// (pslg.min_graph_angle_deg, 30° by default), by Definition 2 of the CCM paper: for a graph
    /// whose angles are all ≥ φ ≤ 60°, a mesh with every angle ≥ arcsin(sin(φ/2)/√2) exists, which
    /// is what the paper proves (10.5° for φ = 30°, 20.7° for φ = 60°). The default 20° is the
    /// authors' value: above the proven 10.5°, what the refinement reaches on every reference
    /// photo, and checked (not assumed) by validate_convex_mesh (docs/paper-map.md, "Definition 2").
    double min_angle_deg = 20.0;
    VoronoiOptions voronoi;  ///< Method::voronoi only (its target_faces is the face count)
    LsdOptions lsd;  ///< its color_gradient is set from color_edges
    ColorEdges color_edges = ColorEdges::off;
    /// G's options, with report_distances off: nothing after G reads PslgReport::max_distance_px,
    /// and measuring every segment's distance to G took about half of G's time (aloe: 22.3 ms
    /// with it, 10.8 without). Set it to have them reported; validate checks that G covers
    /// every segment exactly either way.
    PslgOptions pslg = [] {
        PslgOptions o;
        o.report_distances = false;
        return o;
    }();
    TriangulateOptions triangulate;
    RefineOptions refine;
    MergeOptions merge;
    CoverageOptions coverage;
    FitOptions fit;
    /// Fit colours and compute nRMS (coverage + least squares). Off: stop after the merge.
    bool fit_colors = true;
    /// Keep the refined triangulation in PipelineResult::triangles. Off: it is released once the
    /// merge has used it, before the coverage, where the memory of a large photo's run peaks (a
    /// busy 4 MP photo's triangulation holds about 5 MB); PipelineResult::triangle_count still
    /// gives its size.
    bool keep_triangles = true;
    /// Run every stage's validator on its output (validate_pslg on G, validate_triangulation on
    /// the refined triangulation, validate_convex_mesh on every merged mesh; O(n log n) each, about
    /// as long as the stages they check) and fail with internal_error at the first broken
    /// guarantee. On by default in debug builds (docs/README.md#validators); release callers turn
    /// it on when they want the proof.
    bool validate = validate_by_default();
    /// Bounds on the input, copied into every stage's own limits.
    Limits limits;
    /// Threads for the data-parallel steps, >= 1, copied into every stage's own `threads` (LSD,
    /// the error objective's moments, colours). The result is the same, bit for bit, for every
    /// count (docs/threads.md).
    int threads = 1;
    /// Which faces the merge keeps: the paper's merge (default) or the error objective
    /// (ccm/error_mesh.hpp, docs/error-mesh.md: densified triangulation, cheapest merges first).
    MergeObjective objective = MergeObjective::faithful;
    ErrorMeshOptions error;
    /// Several face counts from one run (PipelineResult::curve; the first one is also
    /// `polygons`). Empty: merge.target_faces alone. In error mode one merge serves every count.
    std::vector<std::size_t> face_counts;
};

/// Wall-clock milliseconds per stage (steady clock). Only these numbers differ between runs.
struct StageTimes {
    double lsd = 0, pslg = 0, triangulate = 0, merge = 0, colors = 0, total = 0;
    double refine = 0;  ///< part of `triangulate` spent in Delaunay refinement
    double voronoi = 0; ///< Method::voronoi: consolidation, centres and the clipped diagram
};

/// One mesh of PipelineOptions::face_counts, with its colours.
struct CurvePoint {
    std::size_t target = 0;     ///< the requested count
    PolygonMesh polygons;
    MergeReport merge_report;
    ColorFit fit;               ///< when fit_colors
    double nrms = 0.0;          ///< gray, least-squares colours
    double nrms_rgb = -1.0;     ///< -1 for gray input
};

struct PipelineResult {
    std::int32_t width = 0;
    std::int32_t height = 0;
    std::int32_t channels = 0;        ///< of the input image
    std::vector<Segment> segments;    ///< LSD output, in LSD's centre-origin frame: those G is
                                      ///< built from (the kept ones, with error.min_contrast)
    /// Error objective with error.min_contrast: the segments left out of G, and their indices in
    /// LSD's output (detection order). G covers `segments` only; the validation checks that.
    std::vector<Segment> dropped_segments;
    std::vector<std::size_t> dropped_segment_indices;
    bool color_edges = false;         ///< LSD ran on the colour gradient (colour input only)
    Pslg graph;                       ///< G, pixel-corner frame, border included
    PslgReport pslg_report;
    TriMesh triangles;                ///< after refinement (empty without options.keep_triangles)
    std::size_t triangle_count = 0;   ///< triangles.triangles.size() before any release
    TriangulateReport triangulate_report;
    RefineReport refine_report;
    PolygonMesh polygons;             ///< the CCM (or the Voronoi partition), pixel-corner frame
    /// Method::voronoi: consolidated segments, centres (face f is the cell of centres[f]) and the
    /// report. With that method `graph`, `pslg_report`, `triangles` and the triangulate, refine
    /// and merge reports stay empty; segments, polygons, validation, coverage, fit and the nRMS
    /// are filled as for the CCM.
    VoronoiResult voronoi;
    MergeReport merge_report;
    PslgReport graph_validation;      ///< validate_pslg of `graph`, filled when options.validate
    TriangulationReport triangulation_validation;  ///< of `triangles`, when options.validate
    ConvexMeshReport validation;      ///< validate_convex_mesh of `polygons`, when options.validate
    Coverage coverage;                ///< exact pixel coverage of `polygons` (when fit_colors)
    ColorFit fit;                     ///< colours for the input's channels (1 or 3)
    double nrms = 0.0;                ///< nRMS %, gray image (LSD's input), least-squares colours
    double nrms_rgb = -1.0;           ///< nRMS %, RGB channels; -1 for gray input
    double min_angle_deg = 0.0;       ///< smallest angle over all faces
    /// The budget_exhausted policy (ccm/core.hpp, StatusCode::budget_exhausted): a stage that ran
    /// out of its work budget left a valid but weaker output; the pipeline goes on and says so.
    bool pslg_budget_exhausted = false;    ///< build_pslg skipped segments (pslg_report.segments_skipped)
    bool refine_budget_exhausted = false;  ///< the refinement stopped at its Steiner budget
    ErrorMergeReport error_report;    ///< error objective only
    std::vector<CurvePoint> curve;    ///< one per PipelineOptions::face_counts, in that order
    StageTimes time_ms;
};

/// Runs the pipeline on `image` (any check_view-valid view: gray, gray+alpha, RGB, RGBA; u8, u16
/// or f32). LSD (unless color_edges is on) and the gray nRMS use the gray image (to_gray); for colour input the colours are
/// fitted per channel as well (nrms_rgb, fit.channels == 3). Deterministic apart from time_ms.
/// Errors: whatever a stage returns (invalid_argument, limit_exceeded, ...), with the stage named
/// in the message; internal_error if validation finds a broken guarantee. A stage that runs out of
/// its budget is not an error (its output stays valid, only weaker): build_pslg's work budget
/// (pslg_budget_exhausted) and the refinement's Steiner budget (refine_budget_exhausted).
/// With options.method == Method::voronoi the steps after LSD are voronoi_partition (ccm/voronoi.hpp,
/// on LSD's segments shifted by +0.5 into the pixel-corner frame), the same validation without a
/// graph or an angle bound, then coverage and colours as above.
Status run_pipeline(const ImageView& image, const PipelineOptions& options, PipelineResult& result);

/// The last step of run_pipeline on its own: the exact coverage and least-squares colours of
/// result.polygons (and of every mesh of result.curve), exactly as run_pipeline computes them
/// with fit_colors on. For a caller that ran run_pipeline with fit_colors = false and works with
/// the mesh meanwhile (`ccm run` draws the overlay on another thread while the colours are
/// fitted). `image` and `options` are the ones of that run (options.fit_colors is ignored);
/// time_ms.colors is set and added to time_ms.total. Errors: invalid_argument when `image` is not
/// the size and channel count of `result`; whatever the coverage or the fit returns (the stage is
/// named). On failure the colours, the coverage and the nRMS of `result` are cleared, the mesh is
/// kept.
Status fit_pipeline_colors(const ImageView& image, const PipelineOptions& options, PipelineResult& result);

}  // namespace ccm
