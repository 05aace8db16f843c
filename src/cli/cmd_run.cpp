// cli/cmd_run.cpp — `ccm run`: the whole CCM pipeline (ccm/pipeline.hpp) on one image or on every
// image of a directory, writing the mesh (OFF), a JSON summary, an SVG, the reconstruction (PNG,
// any scale) and the mesh drawn over the photo; optionally one CSV row per image.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/cli.hpp"
#include "cli/html_page.hpp"
#include "cli/run_curve.hpp"
#include "cli/sanitized.hpp"

#include "ccm/detail/parallel.hpp"
#include "ccm/io.hpp"
#include "ccm/mesh_io.hpp"
#include "ccm/metrics.hpp"
#include "ccm/pipeline.hpp"
#include "ccm/render.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>
#include <vector>

#ifdef _WIN32
#include <io.h>
#define CCM_ISATTY(fd) _isatty(fd)
#else
#include <unistd.h>
#define CCM_ISATTY(fd) isatty(fd)
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ccm::cli {

const char* const kHelpRun =
    "usage: ccm run IMAGE|DIR [-o PREFIX] [options]\n"
    "\n"
    "Convex constrained mesh of an image (Forsythe, Kurlin, Fitzgibbon, ISVC 2016): LSD segments\n"
    "-> planar graph G (Alg. 3) -> constrained Delaunay triangulation refined to a minimum angle\n"
    "-> merged into strictly convex faces (Alg. 4) -> least-squares colours and nRMS.\n"
    "\n"
    "Writes PREFIX.off (the polygon mesh, pixel-corner frame), PREFIX.json (counts, min angle,\n"
    "nRMS, per-stage times), PREFIX.svg, PREFIX.png (reconstruction) and PREFIX-overlay.png (mesh\n"
    "over the photo). PREFIX defaults to the image's name without extension, in the current\n"
    "directory. With a directory DIR every image in it is processed (sorted by name); -o then\n"
    "names the output directory (default: the current one).\n"
    "\n"
    "options:\n"
    "  -o PREFIX            output prefix (or directory, for DIR input)\n"
    "  --scale S            render PREFIX.png at S times the image size            (1)\n"
    "  --min-distance PX    Min Distance eps: graph snapping and merge perturbation (3)\n"
    "  --min-angle DEG      minimum angle of the triangulation and the faces       (20)\n"
    "  --graph-angle DEG    smallest angle between edges of G (phi)               (30)\n"
    "  --cut-fraction F     G: parts of a segment closer than F*eps to G are left out (0.65)\n"
    "  --faces N[,N2,...]   stop merging at N faces (0: merge as far as possible)  (0);\n"
    "                       several counts: PREFIX-N.off/.json/.svg for each from one run,\n"
    "                       and PREFIX-curve.csv + PREFIX-curve.svg (nRMS against faces)\n"
    "                       (voronoi: aim at N faces; 0: use --spacing)\n"
    "  --method M           ccm, or voronoi: Duan & Lafarge's Voronoi superpixels   (ccm)\n"
    "                       (CVPR 2015), LSD -> mirrored anchor pairs -> clipped Voronoi\n"
    "  --spacing PX         voronoi: centre spacing when --faces is 0              (24)\n"
    "  --objective O        faithful: the paper's merge, longest edges first (default);\n"
    "                       error: faces where they lower the reconstruction error most\n"
    "                       (cheapest merges first on a densified triangulation, same\n"
    "                       guarantees); both: error's meshes, both curves plotted\n"
    "  --max-merge-cost C   error objective without --faces: refuse merges adding more\n"
    "                       than C nRMS % over the merged face                       (8)\n"
    "  --triangles-per-face T  error objective: densify the triangulation to about T\n"
    "                       triangles per face of the largest count             (4.5)\n"
    "  --min-contrast C     error objective: leave out of G the segments whose two sides\n"
    "                       differ by less than C gray levels (listed in PREFIX.json)  (0)\n"
    "  --no-trades          error objective at --faces N: no trades of the cheapest merge\n"
    "                       for the best split of a face while they lower the error\n"
    "  --color-edges E      colour input: LSD on the colour gradient (Di Zenzo) to find\n"
    "                       edges between colours of equal luminance: on, off, or auto\n"
    "                       (on for --objective error, off for faithful)          (off)\n"
    "  --no-perturb         no perturbation pass in the merge\n"
    "  --max-steiner N      Steiner-point budget of the refinement (0: automatic)  (0)\n"
    "  --lsd-scale S        LSD: image scale before detection                     (0.8)\n"
    "  --lsd-sigma C        LSD: sigma = C / scale                                 (0.6)\n"
    "  --lsd-quant Q        LSD: gradient quantisation error bound                 (2.0)\n"
    "  --lsd-angle DEG      LSD: gradient angle tolerance                          (22.5)\n"
    "  --lsd-log-eps E      LSD: detection threshold -log10(NFA) > E               (0)\n"
    "  --lsd-density D      LSD: minimal density of region points                  (0.7)\n"
    "  --lsd-bins N         LSD: bins of the gradient pseudo-ordering              (1024)\n"
    "  --no-images          write only PREFIX.off and PREFIX.json\n"
    "  --png-level L        PNG compression 1 (fast) .. 9 (smallest); same pixels   (1)\n"
    "  --validate           check the mesh's guarantees (convex, angles, tiling, G\n"
    "                       covered); a failure is an error (default in debug builds)\n"
    "  --no-validate        skip that check\n"
    "  --csv FILE           append one row per image to FILE (header if it is new)\n"
    "  --gt LABELS          ground truth: add the benchmark metrics (ccm help eval) to\n"
    "                       PREFIX.json; for DIR input a directory of NAME.seg/.png/.pgm\n"
    "  --peers CSV          with several --faces: add other methods' points to\n"
    "                       PREFIX-curve.svg, the rows of CSV (columns image, method,\n"
    "                       count, nrms_gray) whose image is IMAGE's name without extension\n"
    "  --html FILE          also write the stage explorer: one self-contained HTML page with\n"
    "                       every stage as a layer over the photo (single IMAGE only)\n"
    "  --threads N          threads inside each image's run; same output for any N\n"
    "                       (default: every core, shared among the --jobs)\n"
    "  -j, --jobs N         DIR: process N images at once; output and CSV rows stay in\n"
    "                       sorted order                                           (1)\n"
    "  --shard K/M          DIR: only the images at positions K, K+M, K+2M, ... (1-based)\n"
    "                       of the sorted listing: M processes (a job array) share a\n"
    "                       directory without coordination                        (1/1)\n"
    "  -Q                   quiet: no summary line per image (and no progress line)\n"
    "  -V                   verbose: a per-stage report per image\n"
    "  -h, --help           this text\n"
    "\n"
    "exit codes: 0 ok, 1 failure (some image failed; the others are still written), 2 usage\n";

namespace {

constexpr const char* kName = "run";

struct RunConfig {
    PipelineOptions pipeline;
    double scale = 1.0;
    int png_level = kDefaultPngLevel;
    int jobs = 1;               // images processed at once (DIR input)
    bool threads_given = false;  // --threads N; else every core, shared among the jobs
    std::int64_t shard_k = 1;   // --shard K/M: this process takes every M-th image from the K-th
    std::int64_t shard_m = 1;
    bool images = true;
    bool quiet = false;
    bool verbose = false;
    std::string csv_path;
    std::string gt_path;  ///< ground truth file, or directory of them for DIR input
    bool gt_is_dir = false;
    std::string html_path;  ///< stage explorer page (single image)
    std::string peers_path;  ///< --peers: other methods' points for PREFIX-curve.svg
    bool both_objectives = false;  ///< --objective both: the curve of each (error mode's mesh written)
    /// Per image, not an option: whether its run gives free heap memory back to the system
    /// between its stages (release_free_memory; LargestImage decides).
    bool release_memory = true;
};

// The largest image (in pixels) begun so far in this process, shared by the --jobs workers.
// Only an image at least as large as every one before it gives free memory back between its
// stages: that shapes the peak of the largest image, which is the process's. A smaller image
// fits in what a larger one left free, so giving that back would only make it fault the same
// pages in again. On 2 cores, the 13 photos in a directory took 1049 ms with every image giving
// back, 972 ms so, at a peak of 42.7 and 45.3 thousand KiB (docs/threads.md#giving-memory-back).
class LargestImage {
public:
    /// Notes an image of `pixels` that begins; true when none begun before it was larger.
    bool begins(std::int64_t pixels) {
        std::int64_t largest = largest_.load();
        while (pixels > largest && !largest_.compare_exchange_weak(largest, pixels)) {
        }
        return pixels >= largest;
    }

private:
    std::atomic<std::int64_t> largest_{0};
};

// "400" or "400,800,1600": the counts of --faces.
bool parse_face_counts(const char* text, std::vector<std::size_t>& counts) {
    counts.clear();
    std::string item;
    const std::string all = text;
    for (std::size_t i = 0; i <= all.size(); ++i) {
        if (i < all.size() && all[i] != ',') {
            item += all[i];
            continue;
        }
        std::int64_t n = 0;
        if (!parse_int(item.c_str(), n) || n < 0 || n > (std::int64_t{1} << 40)) return false;
        counts.push_back(static_cast<std::size_t>(n));
        item.clear();
    }
    return !counts.empty();
}

bool is_image_name(const std::string& name) {
    std::string ext = name.substr(name.find_last_of('.') + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c); });
    if (name.find('.') == std::string::npos) return false;
    for (const char* e : {"png", "jpg", "jpeg", "pgm", "ppm", "pnm", "bmp", "tga", "gif", "psd", "hdr"}) {
        if (ext == e) return true;
    }
    return false;
}

std::string stem_of(const std::string& path) {
    const std::filesystem::path p(path);
    return p.stem().string();
}

// The "merge" object: what the merge of Algorithm 4 did.
void write_merge_json(const PipelineResult& r, const RunConfig& cfg, JsonWriter& j) {
    j.key("merge").begin_object();
    j.key("faces_after_merge").value(static_cast<std::int64_t>(r.merge_report.faces_after_merge));
    j.key("perturb_merges").value(static_cast<std::int64_t>(r.merge_report.perturb_merges));
    j.key("moved_vertices").value(static_cast<std::int64_t>(r.merge_report.moved_vertices));
    j.key("cut_vertices").value(static_cast<std::int64_t>(r.merge_report.cut_vertices));
    j.key("removed_straight").value(static_cast<std::int64_t>(r.merge_report.removed_straight));
    j.key("max_move_px").value(r.merge_report.max_move_px);
    j.key("target_faces").value(static_cast<std::int64_t>(cfg.pipeline.merge.target_faces));
    j.key("target_reached").value(r.merge_report.target_reached);
    j.end_object();
}

// The "voronoi" object of --method voronoi.
void write_voronoi_json(const PipelineResult& r, JsonWriter& j) {
    const VoronoiReport& v = r.voronoi.report;
    j.key("voronoi").begin_object();
    j.key("consolidated_segments").value(static_cast<std::int64_t>(r.voronoi.segments.size()));
    j.key("merged_segments").value(static_cast<std::int64_t>(v.merged_segments));
    j.key("budget_dropped_segments").value(static_cast<std::int64_t>(v.budget_dropped_segments));
    j.key("anchored_segments").value(static_cast<std::int64_t>(v.anchored_segments));
    j.key("anchor_pairs").value(static_cast<std::int64_t>(v.anchor_pairs));
    j.key("dropped_pairs").value(static_cast<std::int64_t>(v.dropped_pairs));
    j.key("free_centres").value(static_cast<std::int64_t>(v.free_centres));
    j.key("spacing_px").value(v.spacing_px);
    j.key("target_faces").value(static_cast<std::int64_t>(v.target_faces));
    j.key("target_clamped").value(v.target_clamped);
    j.key("time_ms").value(r.time_ms.voronoi);
    j.end_object();
}

// The "options" object: the options that shape the mesh.
void write_options_json(const RunConfig& cfg, JsonWriter& j) {
    j.key("options").begin_object();
    j.key("min_distance_px").value(cfg.pipeline.pslg.min_distance_px);
    j.key("min_angle_deg").value(cfg.pipeline.min_angle_deg);
    j.key("graph_angle_deg").value(cfg.pipeline.pslg.min_graph_angle_deg);
    j.key("perturb").value(cfg.pipeline.merge.perturb);
    j.key("lsd_scale").value(cfg.pipeline.lsd.scale);
    j.end_object();
}

// The "error_merge" object of --objective error.
void write_error_merge_json(const PipelineResult& r, const RunConfig& cfg, JsonWriter& j) {
    const ErrorMergeReport& e = r.error_report;
    j.key("error_merge").begin_object();
    j.key("added_points").value(static_cast<std::int64_t>(e.added_points));
    j.key("cost_merges").value(static_cast<std::int64_t>(e.cost_merges));
    j.key("perturbed_merges").value(static_cast<std::int64_t>(e.perturbed_merges));
    j.key("star_splits").value(static_cast<std::int64_t>(e.star_splits));
    j.key("vertex_moves").value(static_cast<std::int64_t>(e.vertex_moves));
    j.key("trades").value(static_cast<std::int64_t>(e.trades));
    j.key("stuck").value(e.stuck);
    j.key("max_merge_cost").value(cfg.pipeline.error.max_merge_cost);
    j.key("min_contrast").value(cfg.pipeline.error.min_contrast);
    j.key("dropped_segments").value(static_cast<std::int64_t>(r.dropped_segments.size()));
    j.key("dropped_segment_indices").begin_array();
    for (std::size_t i : r.dropped_segment_indices) j.value(static_cast<std::int64_t>(i));
    j.end_array();
    j.end_object();
}

// The "curve" array of several --faces: one point per count.
void write_curve_json(const PipelineResult& r, JsonWriter& j) {
    j.key("curve").begin_array();
    for (const CurvePoint& c : r.curve) {
        j.begin_object();
        j.key("target").value(static_cast<std::int64_t>(c.target));
        j.key("faces").value(static_cast<std::int64_t>(c.polygons.faces.size()));
        j.key("nrms").value(c.nrms);
        if (c.nrms_rgb >= 0) j.key("nrms_rgb").value(c.nrms_rgb);
        j.end_object();
    }
    j.end_array();
}

// The "time_ms" object: each stage's time.
void write_times_json(const PipelineResult& r, JsonWriter& j) {
    j.key("time_ms").begin_object();
    j.key("lsd").value(r.time_ms.lsd);
    j.key("pslg").value(r.time_ms.pslg);
    j.key("triangulate").value(r.time_ms.triangulate);
    j.key("refine").value(r.time_ms.refine);
    j.key("merge").value(r.time_ms.merge);
    j.key("colors").value(r.time_ms.colors);
    j.key("total").value(r.time_ms.total);
    j.end_object();
}

// PREFIX.json: the counts and results of every stage, then the objects above.
std::string json_summary(const std::string& path, const PipelineResult& r, const RunConfig& cfg,
                         const SegmentationScores* scores) {
    JsonWriter j;
    j.begin_object();
    j.key("image").value(path);
    j.key("width").value(r.width);
    j.key("height").value(r.height);
    j.key("channels").value(r.channels);
    j.key("method").value(cfg.pipeline.method == Method::voronoi ? "voronoi" : "ccm");
    j.key("segments").value(static_cast<std::int64_t>(r.segments.size()));
    j.key("color_edges").value(r.color_edges);
    j.key("graph_vertices").value(static_cast<std::int64_t>(r.graph.vertices.size()));
    j.key("graph_edges").value(static_cast<std::int64_t>(r.graph.segments.size()));
    j.key("triangles").value(static_cast<std::int64_t>(r.triangle_count));
    j.key("steiner_points").value(static_cast<std::int64_t>(r.refine_report.steiner_points));
    j.key("pslg_budget_exhausted").value(r.pslg_budget_exhausted);
    j.key("refine_budget_exhausted").value(r.refine_budget_exhausted);
    j.key("faces").value(static_cast<std::int64_t>(r.polygons.faces.size()));
    j.key("vertices").value(static_cast<std::int64_t>(r.polygons.vertices.size()));
    j.key("min_angle_deg").value(r.min_angle_deg);
    j.key("validated").value(cfg.pipeline.validate);
    j.key("triangle_min_angle_deg").value(r.refine_report.min_angle_deg);
    j.key("nrms").value(r.nrms);
    if (r.nrms_rgb >= 0) j.key("nrms_rgb").value(r.nrms_rgb);
    else j.key("nrms_rgb").null();
    if (scores != nullptr) write_scores_json(*scores, MetricsOptions{}, j);
    write_merge_json(r, cfg, j);
    if (cfg.pipeline.method == Method::voronoi) write_voronoi_json(r, j);
    write_options_json(cfg, j);
    j.key("objective").value(cfg.pipeline.objective == MergeObjective::error ? "error" : "faithful");
    if (cfg.pipeline.objective == MergeObjective::error) write_error_merge_json(r, cfg, j);
    if (!r.curve.empty()) write_curve_json(r, j);
    write_times_json(r, j);
    j.end_object();
    return j.str();
}

const char* const kCsvHeader =
    "image,width,height,segments,graph_edges,triangles,faces,min_angle_deg,nrms,nrms_rgb,"
    "lsd_ms,pslg_ms,triangulate_ms,merge_ms,colors_ms,total_ms,status\n";

std::string csv_row(const std::string& path, const PipelineResult* r, const Status& st) {
    std::string row = path;
    for (char& c : row) {
        if (c == ',' || c == '\n') c = '_';
    }
    if (r == nullptr) {
        std::string msg = st.message;
        for (char& c : msg) {
            if (c == ',' || c == '\n' || c == '"') c = ' ';
        }
        return row + ",,,,,,,,,,,,,,,," + msg + "\n";
    }
    const auto d = [](double v) { return format_double(v); };
    row += "," + std::to_string(r->width) + "," + std::to_string(r->height) + "," +
           std::to_string(r->segments.size()) + "," + std::to_string(r->graph.segments.size()) + "," +
           std::to_string(r->triangle_count) + "," +
           std::to_string(r->polygons.faces.size()) + "," + d(r->min_angle_deg) + "," + d(r->nrms) +
           "," + (r->nrms_rgb >= 0 ? d(r->nrms_rgb) : std::string()) + "," + d(r->time_ms.lsd) + "," +
           d(r->time_ms.pslg) + "," + d(r->time_ms.triangulate) + "," + d(r->time_ms.merge) + "," +
           d(r->time_ms.colors) + "," + d(r->time_ms.total) + ",ok\n";
    return row;
}

Status append_file(const std::string& path, const std::string& text) {
    std::FILE* f = std::fopen(path.c_str(), "ab");
    if (f == nullptr) return Status::error(StatusCode::io_error, path + ": cannot open for appending");
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) return Status::error(StatusCode::io_error, path + ": write failed");
    return Status::success();
}

// Gives the free pages of the heap back to the system when they are many. glibc keeps freed
// blocks resident once its trim threshold has grown past the largest block freed (LSD's and the
// coverage's per-pixel buffers), so without this the pictures' buffers of a large photo would be
// added to the leftovers of the pipeline instead of reusing their room: about 1 byte per pixel
// of the peak (eveningglow, 4 MP: 47.6 MB with the trims, 51.6 without). Below
// kWorthReleasing the memory is kept: giving it back saves nothing a machine would notice, and
// taking it again costs a page fault per 4 KiB (on this project's 2-core machine 5-13 % of a
// small photo's whole `ccm run`, docs/threads.md#memory-and-page-faults). Not in sanitizer
// builds: their allocator owns the memory there, and glibc's trim would set up and walk its own
// unused arenas, two `--jobs` workers at once (a crash under ASan). Only for the images
// cfg.release_memory names (LargestImage).
void release_free_memory(const RunConfig& cfg) {
    if (!cfg.release_memory) return;
#if defined(__GLIBC__) && !defined(CCM_SANITIZED)
    constexpr std::size_t kWorthReleasing = std::size_t{8} << 20;
#if __GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33)
    if (mallinfo2().fordblks < kWorthReleasing) return;  // free bytes in all of malloc's arenas
#else
    (void)kWorthReleasing;  // no mallinfo2 before glibc 2.33: always released, as before
#endif
    malloc_trim(0);
#endif
}

// PREFIX.png, the reconstruction: at the image's size drawn from r.coverage band by band as
// its PNG is encoded, the picture never held whole; at another scale drawn from the mesh.
// r.coverage is released either way: nothing after this reads it.
Status write_reconstruction(const std::string& prefix, PipelineResult& r, const RunConfig& cfg, int threads) {
    std::int32_t ow = 0, oh = 0;
    Status st = scaled_size(r.width, r.height, cfg.scale, cfg.pipeline.limits, ow, oh);
    if (!st) return st;
    const PngOptions png{cfg.png_level, threads};
    // At the image's size the pipeline's coverage is the one render_mesh would compute.
    if (ow == r.width && oh == r.height && r.coverage.width == ow && r.coverage.height == oh) {
        st = write_coverage_png(r.coverage, r.fit.colors, r.fit.channels, prefix + ".png", png);
        r.coverage = Coverage{};
        return st;
    }
    r.coverage = Coverage{};  // before render_mesh computes its own at the output's size
    Image rec;
    RenderOptions ropt;
    ropt.threads = threads;
    st = render_mesh(r.polygons, r.width, r.height, r.fit.colors, r.fit.channels, ow, oh, ropt, rec);
    if (!st) return st;
    return write_image(rec.view(), prefix + ".png", png);
}

// Every output but the overlay: with pictures PREFIX.png (the reconstruction) first, then
// PREFIX.off, PREFIX.json and, with pictures, PREFIX.svg. The reconstruction comes first because
// it is drawn from the coverage, the largest thing a run holds: the run's peak memory is there,
// and the texts of the OFF and the SVG (megabytes for a busy photo) are not yet beside it.
// `text` holds the OFF and then the SVG text; it is the caller's, so that its buffer outlives
// this call (write_outputs).
Status write_mesh_and_colours(const std::string& prefix, const std::string& path, PipelineResult& r,
                              const RunConfig& cfg, const SegmentationScores* scores, int threads,
                              std::string& text) {
    const bool pictures = cfg.images && !r.fit.colors.empty();
    Status st = pictures ? write_reconstruction(prefix, r, cfg, threads) : Status::success();
    if (!st) return st;
    // The coverage, released once the reconstruction is drawn from it, goes back to the system
    // before the texts: held free beside them, it made a second peak as high as the first.
    if (pictures) release_free_memory(cfg);
    st = write_off(r.polygons, text);
    if (!st) return st;
    st = write_file(prefix + ".off", text);
    if (!st) return st;
    st = write_file(prefix + ".json", json_summary(path, r, cfg, scores));
    if (!st || !pictures) return st;
    st = render_svg(r.polygons, r.width, r.height, r.fit.colors, r.fit.channels, SvgOptions{}, text);
    if (!st) return st;
    return write_file(prefix + ".svg", text);
}

// PREFIX-overlay.png: the mesh over the photo (with pictures only; the callers decide), drawn
// band by band as its PNG is encoded, the picture never held whole. Needs the mesh alone.
Status write_overlay(const std::string& prefix, const Image& img, const PolygonMesh& mesh, const RunConfig& cfg,
                     int threads) {
    return write_overlay_png(img.view(), mesh, OverlayOptions{}, prefix + "-overlay.png",
                             PngOptions{cfg.png_level, threads});
}

// Writes every output of a run, one after the other, on cfg.pipeline.threads threads. The
// text buffer of the OFF and the SVG is kept until the overlay is written: it was allocated
// last, at the top of the heap, and freeing it there would let free() hand the room the
// reconstruction just left back to the system (glibc trims the top of the heap beyond its trim
// threshold) right before the overlay takes it again, a page fault per 4 KiB (graffiti on one
// thread: 25 ms for the overlay and its PNG instead of 19). release_free_memory decides instead.
Status write_outputs(const std::string& prefix, const std::string& path, const Image& img,
                     PipelineResult& r, const RunConfig& cfg, const SegmentationScores* scores) {
    std::string text;
    Status st = write_mesh_and_colours(prefix, path, r, cfg, scores, cfg.pipeline.threads, text);
    if (!st || !cfg.images || r.fit.colors.empty()) return st;
    release_free_memory(cfg);  // the OFF's buffer, if the SVG outgrew it, before the overlay's
    return write_overlay(prefix, img, r.polygons, cfg, cfg.pipeline.threads);
}

// Whether `ccm run` draws and writes the overlay on a thread of its own while the calling thread
// fits the colours and writes the other outputs. After the merge the two need nothing of each
// other, and on a small photo each keeps about one core busy (their parallel parts are short),
// so side by side they finish sooner; every output has the same bytes
// (docs/threads.md#the-overlay-beside-the-colours). Only with pictures, at least two threads and
// one mesh (no curve, one objective), and only up to kMaxBesidePixels: the overlay is never held
// (write_overlay_png), but its PNG encoder's buffers and the overlay thread's heap are, beside the
// coverage, where the run peaks; on a busy 4 MP photo that took 2.7-3.8 MB more (graffiti's
// colour tiles 46.3 -> 50.2 thousand KiB, over the 12 bytes per pixel of the goal) for 8-12 %
// of the time, so a larger photo keeps the order one after the other, in which the coverage is
// released before the overlay is drawn.
bool overlay_beside(const RunConfig& cfg, const Image& img) {
    constexpr std::size_t kMaxBesidePixels = (std::size_t{8} << 20) / 3;  // about 2.8 megapixels
    const std::size_t pixels = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
    return cfg.images && cfg.pipeline.threads >= 2 && cfg.pipeline.face_counts.empty() && !cfg.both_objectives &&
           pixels <= kMaxBesidePixels;
}

// write_overlay on a thread of its own (overlay_beside), on one thread. The thread is started
// before the pipeline and waits until draw() hands it the mesh: where the other core has been
// idle for a while, a thread just started first runs some milliseconds later (on the 2-core
// machine 1.4 ms in the median, up to 4), a waiting thread that is woken within tens of
// microseconds. Started at the end of the merge, the overlay began 2-3.5 ms late on a small
// photo, where it is the longer of the two chains (docs/threads.md#the-overlay-beside-the-colours).
// Joined by finish() or else by the destructor, so that an exception on the calling thread
// (std::bad_alloc, caught by run_one) never leaves a joinable std::thread behind; without a
// draw() the thread ends without drawing.
class OverlayBeside {
public:
    OverlayBeside() = default;
    OverlayBeside(const OverlayBeside&) = delete;
    OverlayBeside& operator=(const OverlayBeside&) = delete;
    ~OverlayBeside() { finish(); }

    /// Starts the thread, which waits for draw(); false when the system cannot start one, and
    /// the overlay is then drawn in order. `img` and `cfg` must stay unchanged until finish().
    bool start(const std::string& prefix, const Image& img, const RunConfig& cfg) {
        return detail::try_start_thread(thread_, [this, prefix, &img, &cfg] {
            const PolygonMesh* mesh = wait_for_mesh();
            if (mesh == nullptr) return;  // finish() came first: nothing to draw
#if defined(__cpp_exceptions)
            try {
                status_ = write_overlay(prefix, img, *mesh, cfg, 1);
            } catch (const std::bad_alloc&) {  // would end the program on this thread
                status_ = Status::error(StatusCode::limit_exceeded, "out of memory");
            }
#else
            status_ = write_overlay(prefix, img, *mesh, cfg, 1);
#endif
        });
    }
    /// The thread draws and writes the overlay of `mesh`, which must stay unchanged until
    /// finish().
    void draw(const PolygonMesh& mesh) {
        std::lock_guard<std::mutex> lock(mutex_);
        mesh_ = &mesh;
        handed_ = true;
        handed_over_.notify_one();
    }
    /// Waits for the overlay; success when none was started or drawn.
    Status finish() {
        if (!thread_.joinable()) return status_;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            handed_ = true;  // with no mesh when draw() never came: the thread just ends
            handed_over_.notify_one();
        }
        thread_.join();
        return status_;
    }

private:
    const PolygonMesh* wait_for_mesh() {
        std::unique_lock<std::mutex> lock(mutex_);
        handed_over_.wait(lock, [this] { return handed_; });
        return mesh_;
    }

    std::mutex mutex_;
    std::condition_variable handed_over_;
    bool handed_ = false;                  // under mutex_: draw() or finish() has come
    const PolygonMesh* mesh_ = nullptr;    // under mutex_: draw()'s mesh
    std::thread thread_;                   // started by start(), once everything above is constructed
    Status status_ = Status::success();    // the thread's until the join
};

// printf into a string (the report of an image is printed as one piece, in order, also with
// --jobs).
#if defined(__GNUC__)
void appendf(std::string& out, const char* format, ...) __attribute__((format(printf, 2, 3)));
#endif
void appendf(std::string& out, const char* format, ...) {
    char small[512];
    std::va_list args;
    va_start(args, format);
    std::va_list again;
    va_copy(again, args);
    const int n = std::vsnprintf(small, sizeof small, format, args);
    va_end(args);
    if (n >= 0 && static_cast<std::size_t>(n) < sizeof small) {
        out.append(small, static_cast<std::size_t>(n));
    } else if (n > 0) {
        std::string big(static_cast<std::size_t>(n) + 1, '\0');
        std::vsnprintf(&big[0], big.size(), format, again);
        out.append(big.data(), static_cast<std::size_t>(n));
    }
    va_end(again);
}

void print_report(std::string& out, const std::string& path, const PipelineResult& r, bool verbose) {
    appendf(out, "%s: %dx%d, %zu segments, %zu graph edges, %zu triangles, %zu faces, min angle "
                "%.2f deg, nRMS %.3f %%",
                path.c_str(), r.width, r.height, r.segments.size(), r.graph.segments.size(),
                r.triangle_count, r.polygons.faces.size(), r.min_angle_deg, r.nrms);
    if (r.nrms_rgb >= 0) appendf(out, " (RGB %.3f %%)", r.nrms_rgb);
    appendf(out, ", %.1f ms\n", r.time_ms.total);
    if (!verbose) return;
    if (!r.voronoi.centres.empty()) {
        const VoronoiReport& v = r.voronoi.report;
        appendf(out, "  lsd          %8.2f ms  %zu segments\n", r.time_ms.lsd, r.segments.size());
        appendf(out, "  voronoi      %8.2f ms  %zu segments after consolidation (%zu merged, %zu left out "
                    "for the face count), %zu anchored by %zu pairs (%zu pairs dropped), %zu free "
                    "centres, spacing %.2f px, %zu faces%s\n",
                    r.time_ms.voronoi, r.voronoi.segments.size(), v.merged_segments,
                    v.budget_dropped_segments, v.anchored_segments, v.anchor_pairs, v.dropped_pairs,
                    v.free_centres, v.spacing_px, v.faces, v.target_clamped ? " (target clamped)" : "");
        appendf(out, "  colors       %8.2f ms  %u CG iterations\n", r.time_ms.colors, r.fit.iterations);
        return;
    }
    const MergeReport& m = r.merge_report;
    appendf(out, "  lsd          %8.2f ms  %zu segments\n", r.time_ms.lsd, r.segments.size());
    appendf(out, "  pslg         %8.2f ms  %zu vertices, %zu edges (%zu T-, %zu L-junctions, %zu "
                "crossings split, %zu cut)%s\n",
                r.time_ms.pslg, r.graph.vertices.size(), r.graph.segments.size(),
                r.pslg_report.t_junctions, r.pslg_report.l_junctions, r.pslg_report.crossings_split,
                r.pslg_report.crossings_cut, r.pslg_budget_exhausted ? ", budget exhausted" : "");
    appendf(out, "  triangulate  %8.2f ms  %zu triangles, %zu Steiner points (refine %.2f ms), min "
                "angle %.2f deg%s\n",
                r.time_ms.triangulate, r.triangle_count, r.refine_report.steiner_points,
                r.time_ms.refine, r.refine_report.min_angle_deg,
                r.refine_budget_exhausted ? ", budget exhausted" : "");
    appendf(out, "  merge        %8.2f ms  %zu faces after pass 1, %zu after perturbation (%zu moves, "
                "%zu cuts, largest %.3f px), %zu straight vertices removed\n",
                r.time_ms.merge, m.faces_after_merge, m.faces, m.moved_vertices, m.cut_vertices,
                m.max_move_px, m.removed_straight);
    appendf(out, "  colors       %8.2f ms  %u CG iterations%s\n", r.time_ms.colors, r.fit.iterations,
                r.fit.converged ? "" : " (not converged)");
    appendf(out, "  total        %8.2f ms\n", r.time_ms.total);
}

// Creates `dir` and its parents when missing, like `mkdir -p`: writing into a new output
// directory is the usual case, not an error.
Status ensure_directory(const std::string& dir) {
    std::error_code ec;
    if (std::filesystem::is_directory(dir, ec) || std::filesystem::create_directories(dir, ec))
        return Status::success();
    return Status::error(StatusCode::io_error, dir + ": cannot create the output directory" +
                                                   (ec ? " (" + ec.message() + ")" : std::string()));
}

// The directory a file (or output prefix) will be written in.
Status ensure_parent_directory(const std::string& path) {
    const std::string parent = std::filesystem::path(path).parent_path().string();
    return parent.empty() ? Status::success() : ensure_directory(parent);
}

// The ground truth of image `path`: cfg.gt_path itself, or for a directory the first of
// NAME.seg, NAME.png, NAME.pgm in it.
std::string ground_truth_path(const std::string& path, const RunConfig& cfg) {
    if (!cfg.gt_is_dir) return cfg.gt_path;
    for (const char* ext : {".seg", ".png", ".pgm"}) {
        const std::string candidate = (std::filesystem::path(cfg.gt_path) / (stem_of(path) + ext)).string();
        std::error_code ec;
        if (std::filesystem::exists(candidate, ec)) return candidate;
    }
    return (std::filesystem::path(cfg.gt_path) / (stem_of(path) + ".seg")).string();
}

// The benchmark metrics of the run's mesh against its ground truth (metrics.hpp).
Status score_run(const std::string& path, const Image& img, const PipelineResult& r, const RunConfig& cfg,
                 SegmentationScores& scores) {
    LabelImage gt;
    Status st = load_label_image(ground_truth_path(path, cfg), gt, cfg.pipeline.limits);
    if (!st) return st;
    return score_mesh(r.polygons, r.coverage, img.view(), &gt, MetricsOptions{}, scores);
}

// The progress line of a directory run, "[12/240] name.jpg 0.6 s", rewritten in place (\r) on a
// terminal; nothing when standard error is not a terminal (logs, pipes) or with -Q.
struct ProgressLine {
    bool on = false;
    void clear() const {
        if (on) std::fputs("\r\x1b[K", stderr);
    }
    void show(std::size_t done, std::size_t total, const std::string& path, double seconds) const {
        if (!on) return;
        std::fflush(stdout);  // the summary lines go first, the progress line stays below them
        std::fprintf(stderr, "\r\x1b[K[%zu/%zu] %s %.1f s", done, total,
                     std::filesystem::path(path).filename().string().c_str(), seconds);
        std::fflush(stderr);
    }
};

// --faces N1,N2,...: PREFIX-N.off (and .svg/.png unless --no-images) per count, the curve as
// PREFIX-curve.csv and PREFIX-curve.svg; with --objective both, `faithful` is the other curve.
Status write_curve_outputs(const std::string& prefix, const std::string& path, const Image& img,
                           const PipelineResult& r, const PipelineResult* faithful,
                           const RunConfig& cfg) {
    std::vector<CurveSeries> series;
    if (faithful != nullptr) series.push_back({"faithful", faithful->curve});
    series.push_back({cfg.pipeline.objective == MergeObjective::error ? "error" : "faithful", r.curve});
    for (const CurvePoint& c : r.curve) {
        PipelineResult one;  // the fields write_outputs reads, for this count
        one.width = r.width;
        one.height = r.height;
        one.polygons = c.polygons;
        one.fit = c.fit;
        Status st = write_outputs(prefix + "-" + std::to_string(c.target), path, img, one, cfg, nullptr);
        if (!st) return st;
    }
    std::vector<PeerSeries> peers;
    if (!cfg.peers_path.empty()) {
        std::vector<std::uint8_t> bytes;
        Status st = read_file(cfg.peers_path, bytes);
        if (!st) return st;
        if (!parse_peer_points(std::string(bytes.begin(), bytes.end()), stem_of(path), peers))
            return Status::error(StatusCode::invalid_argument,
                                 cfg.peers_path + ": needs the columns image,method,count,nrms_gray");
    }
    Status st = write_file(prefix + "-curve.csv", curve_csv(series));
    if (!st) return st;
    return write_file(prefix + "-curve.svg", curve_svg(series, stem_of(path), peers));
}

// What one image produced, printed and appended in the listing's order (also with --jobs).
struct Outcome {
    bool ok = false;
    std::string report;  // stdout
    std::string error;   // stderr
    std::string csv_row;
    double seconds = 0.0;  // wall time of the image, for the progress line
};

// Runs one image; never prints (the caller emits the outcome).
Outcome run_image(const std::string& path, const std::string& prefix, const RunConfig& shared,
                  LargestImage& largest) {
    Outcome o;
    const auto t0 = std::chrono::steady_clock::now();
    Image img;
    Status st = load_image(path, img, shared.pipeline.limits);
    RunConfig cfg = shared;
    cfg.release_memory = largest.begins(std::int64_t{img.width} * img.height);
    PipelineResult r;
    PipelineResult faithful;
    // Only the explorer page draws the triangulation; the files need its size alone. Released,
    // it is not held through the coverage and the pictures, where the memory peaks.
    PipelineOptions options = cfg.pipeline;
    options.keep_triangles = !cfg.html_path.empty();
    if (st && cfg.both_objectives) {
        PipelineOptions f = options;
        f.objective = MergeObjective::faithful;
        st = run_pipeline(img.view(), f, faithful);
    }
    // The overlay's thread, when it draws beside the colours: started now, it waits, using no
    // core, until draw() hands it the mesh (OverlayBeside).
    OverlayBeside overlay;
    const bool beside = st && overlay_beside(cfg, img) && overlay.start(prefix, img, cfg);
    // The colours are fitted below, on their own: after the memory the stages before left free
    // is given back (the coverage and the fit come next, the peak of a busy image), and beside the
    // overlay when it is drawn there. The same bits as in run_pipeline.
    options.fit_colors = false;
    if (st) st = run_pipeline(img.view(), options, r);
    release_free_memory(cfg);
    if (st && beside) {
        overlay.draw(r.polygons);
        options.threads = cfg.pipeline.threads - 1;  // one thread is the overlay's
    }
    if (st && cfg.pipeline.fit_colors) st = fit_pipeline_colors(img.view(), options, r);
    SegmentationScores scores;
    const bool scored = !cfg.gt_path.empty();
    // The metrics and the explorer page read r.coverage, which write_outputs releases.
    if (st && scored) st = score_run(path, img, r, cfg, scores);
    if (st && !cfg.html_path.empty()) {
        std::string page;
        st = stage_explorer_html(path, img, r, cfg.pipeline, json_summary(path, r, cfg, scored ? &scores : nullptr), page);
        if (st) st = write_file(cfg.html_path, page);
    }
    release_free_memory(cfg);  // the colour fit's scratch, before the pictures
    std::string text;
    if (st && beside) st = write_mesh_and_colours(prefix, path, r, cfg, scored ? &scores : nullptr, options.threads, text);
    else if (st) st = write_outputs(prefix, path, img, r, cfg, scored ? &scores : nullptr);
    const Status overlay_written = overlay.finish();
    if (st) st = overlay_written;
    if (st && !r.curve.empty())
        st = write_curve_outputs(prefix, path, img, r, cfg.both_objectives ? &faithful : nullptr, cfg);
    if (!cfg.csv_path.empty()) o.csv_row = csv_row(path, st ? &r : nullptr, st);
    if (!st) {
        // Loader messages already start with the file's name; pipeline messages name the stage.
        const bool named = st.message.compare(0, path.size(), path) == 0;
        o.error = "ccm run: " + (named ? std::string() : path + ": ") + st.message + "\n";
        return o;
    }
    if (!cfg.quiet) print_report(o.report, path, r, cfg.verbose);
    o.ok = true;
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return o;
}

// run_image, where running out of memory fails this image only: its memory is released as the
// run unwinds, and the other images of a directory still run. (Built without exceptions, a
// failed allocation ends the program, as everywhere.)
Outcome run_one(const std::string& path, const std::string& prefix, const RunConfig& cfg, LargestImage& largest) {
#if defined(__cpp_exceptions)
    try {
        return run_image(path, prefix, cfg, largest);
    } catch (const std::bad_alloc&) {
        const Status st = Status::error(StatusCode::limit_exceeded, "out of memory");
        Outcome o;
        o.error = "ccm run: " + path + ": " + st.message + "\n";
        if (!cfg.csv_path.empty()) o.csv_row = csv_row(path, nullptr, st);
        return o;
    }
#else
    return run_image(path, prefix, cfg, largest);
#endif
}

// Prints an outcome and appends its CSV row; false when the image or the CSV append failed.
bool emit(const Outcome& o, const RunConfig& cfg) {
    if (!o.csv_row.empty()) {
        Status cs = append_file(cfg.csv_path, o.csv_row);
        if (!cs) {
            fail(kName, cs);
            return false;
        }
    }
    if (!o.error.empty()) std::fputs(o.error.c_str(), stderr);
    if (!o.report.empty()) std::fputs(o.report.c_str(), stdout);
    std::fflush(stdout);
    return o.ok;
}

// The order in which `jobs` workers start the images: the largest file first (the longest
// processing time first rule), ties in list order. In list order the directory's largest image
// could start last and run alone on one core while the others' cores stand idle: on 2 cores,
// the 13 photos with --jobs 2 took 750 ms so, 711 ms largest first (means of 7). A file's
// size stands for its work (pixels, and for a JPEG also detail); a file that cannot be
// measured counts as empty and fails as usual when its turn comes.
std::vector<std::size_t> largest_first(const std::vector<std::string>& files) {
    std::vector<std::uintmax_t> size(files.size(), 0);
    for (std::size_t i = 0; i < files.size(); ++i) {
        std::error_code ec;
        const std::uintmax_t bytes = std::filesystem::file_size(files[i], ec);
        if (!ec) size[i] = bytes;
    }
    std::vector<std::size_t> order(files.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&size](std::size_t a, std::size_t b) { return size[a] > size[b]; });
    return order;
}

// The images of a directory, `jobs` at a time: workers take the next image, largest first
// (largest_first); outcomes are emitted strictly in list order as soon as all earlier ones are,
// so the CSV rows and the report read the same for every --jobs. Returns the number that failed.
int run_all(const std::vector<std::string>& files, const std::string& dir, const RunConfig& cfg, int jobs) {
    const auto prefix_of = [&](const std::string& f) { return (std::filesystem::path(dir) / stem_of(f)).string(); };
    const ProgressLine progress{!cfg.quiet && CCM_ISATTY(2) != 0};
    LargestImage largest;
    int failed = 0;
    // Emits outcome k (in list order) below a cleared progress line, then shows the progress.
    const auto emit_in_order = [&](std::size_t k, const Outcome& o) {
        progress.clear();
        if (!emit(o, cfg)) ++failed;
        progress.show(k + 1, files.size(), files[k], o.seconds);
    };
    if (jobs <= 1 || files.size() <= 1) {
        for (std::size_t k = 0; k < files.size(); ++k)
            emit_in_order(k, run_one(files[k], prefix_of(files[k]), cfg, largest));
        progress.clear();
        return failed;
    }
    std::vector<Outcome> outcomes(files.size());
    std::vector<char> done(files.size(), 0);
    std::atomic<std::size_t> next{0};
    std::mutex mutex;
    std::size_t next_emit = 0;
    const std::vector<std::size_t> order = largest_first(files);
    const auto work = [&] {
        for (std::size_t k = next++; k < files.size(); k = next++) {
            const std::size_t i = order[k];
            Outcome o = run_one(files[i], prefix_of(files[i]), cfg, largest);
            std::lock_guard<std::mutex> lock(mutex);
            outcomes[i] = std::move(o);
            done[i] = 1;
            for (; next_emit < files.size() && done[next_emit]; ++next_emit) {
                emit_in_order(next_emit, outcomes[next_emit]);
                outcomes[next_emit] = Outcome{};
            }
        }
    };
    // The calling thread is one of the workers, so that the images are done even when the
    // system cannot start another thread (detail::start_workers).
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(jobs), files.size());
    std::vector<std::thread> workers = detail::start_workers(n, [&work](std::size_t) { work(); });
    work();
    for (std::thread& t : workers) t.join();
    progress.clear();
    return failed;
}

// "K/M" with 1 <= K <= M.
bool parse_shard(const std::string& text, std::int64_t& k, std::int64_t& m) {
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos) return false;
    return parse_int(text.substr(0, slash).c_str(), k) && parse_int(text.substr(slash + 1).c_str(), m) && m >= 1 &&
           k >= 1 && k <= m;
}

// The options of `ccm run`, one table per kind of value: flags, numbers in a range (real or
// integer), and words or file names. Each entry names the option and stores its value.
struct RunFlag {
    const char* name;
    void (*set)(RunConfig&);
};
const RunFlag kRunFlags[] = {
    {"--no-perturb", [](RunConfig& c) { c.pipeline.merge.perturb = false; }},
    {"--no-images", [](RunConfig& c) { c.images = false; }},
    {"--no-trades", [](RunConfig& c) { c.pipeline.error.trades = false; }},
    {"--no-validate", [](RunConfig& c) { c.pipeline.validate = false; }},
    {"--validate", [](RunConfig& c) { c.pipeline.validate = true; }},
    {"-Q", [](RunConfig& c) { c.quiet = true; }},
    {"-V", [](RunConfig& c) { c.verbose = true; }},
};

struct RunRealOption {
    const char* name;
    double lo, hi;
    void (*set)(RunConfig&, double);
};
const RunRealOption kRunRealOptions[] = {
    {"--scale", kMinRenderScale, kMaxRenderScale, [](RunConfig& c, double d) { c.scale = d; }},
    {"--min-distance", 1e-3, 1e3,
     [](RunConfig& c, double d) { c.pipeline.pslg.min_distance_px = c.pipeline.merge.perturb_distance_px = d; }},
    {"--min-angle", 0.0, 45.0, [](RunConfig& c, double d) { c.pipeline.min_angle_deg = d; }},
    {"--graph-angle", 1.0, 90.0, [](RunConfig& c, double d) { c.pipeline.pslg.min_graph_angle_deg = d; }},
    {"--cut-fraction", 0.01, 0.99, [](RunConfig& c, double d) { c.pipeline.pslg.cut_fraction = d; }},
    {"--min-contrast", 0.0, 255.0, [](RunConfig& c, double d) { c.pipeline.error.min_contrast = d; }},
    {"--max-merge-cost", 0.0, 100.0, [](RunConfig& c, double d) { c.pipeline.error.max_merge_cost = d; }},
    {"--triangles-per-face", 0.0, 1000.0, [](RunConfig& c, double d) { c.pipeline.error.triangles_per_face = d; }},
    {"--spacing", 0.5, 1e6, [](RunConfig& c, double d) { c.pipeline.voronoi.spacing_px = d; }},
    {"--lsd-scale", 1e-3, 16.0, [](RunConfig& c, double d) { c.pipeline.lsd.scale = d; }},
    {"--lsd-sigma", 1e-3, 100.0, [](RunConfig& c, double d) { c.pipeline.lsd.sigma_scale = d; }},
    {"--lsd-quant", 0.0, 1e3, [](RunConfig& c, double d) { c.pipeline.lsd.quant = d; }},
    {"--lsd-angle", 1e-3, 179.999, [](RunConfig& c, double d) { c.pipeline.lsd.angle_tolerance_deg = d; }},
    {"--lsd-log-eps", -1e3, 1e3, [](RunConfig& c, double d) { c.pipeline.lsd.log_eps = d; }},
    {"--lsd-density", 0.0, 1.0, [](RunConfig& c, double d) { c.pipeline.lsd.density_threshold = d; }},
};

struct RunIntegerOption {
    const char* name;
    std::int64_t lo, hi;
    void (*set)(RunConfig&, std::int64_t);
};
const RunIntegerOption kRunIntegerOptions[] = {
    {"--max-steiner", 0, std::int64_t{1} << 40,
     [](RunConfig& c, std::int64_t n) { c.pipeline.refine.max_steiner_points = static_cast<std::size_t>(n); }},
    {"--lsd-bins", 1, std::int64_t{1} << 30, [](RunConfig& c, std::int64_t n) { c.pipeline.lsd.n_bins = static_cast<int>(n); }},
    {"--threads", 1, 256, [](RunConfig& c, std::int64_t n) {
         c.pipeline.threads = static_cast<int>(n);
         c.threads_given = true;
     }},
    {"--jobs", 1, 4096, [](RunConfig& c, std::int64_t n) { c.jobs = static_cast<int>(n); }},
    {"-j", 1, 4096, [](RunConfig& c, std::int64_t n) { c.jobs = static_cast<int>(n); }},
    {"--png-level", 1, 9, [](RunConfig& c, std::int64_t n) { c.png_level = static_cast<int>(n); }},
};

// --faces N or N1,N2,...: one count is the merge's target, several are a curve.
int set_face_counts(RunConfig& c, const char* v) {
    PipelineOptions& p = c.pipeline;
    if (!parse_face_counts(v, p.face_counts))
        return usage_error(kName, std::string("--faces needs N or N1,N2,... (integers >= 0), not '") + v + "'");
    p.merge.target_faces = p.face_counts.size() == 1 ? p.face_counts[0] : 0;
    if (p.face_counts.size() == 1) p.face_counts.clear();
    return -1;
}

int set_objective(RunConfig& c, const char* v) {
    const std::string o = v;
    if (o == "faithful") c.pipeline.objective = MergeObjective::faithful;
    else if (o == "error") c.pipeline.objective = MergeObjective::error;
    else if (o == "both") c.both_objectives = true, c.pipeline.objective = MergeObjective::error;
    else return usage_error(kName, "--objective needs faithful, error or both, not '" + o + "'");
    return -1;
}

int set_color_edges(RunConfig& c, const char* v) {
    const std::string e = v;
    if (e == "on") c.pipeline.color_edges = ColorEdges::on;
    else if (e == "off") c.pipeline.color_edges = ColorEdges::off;
    else if (e == "auto") c.pipeline.color_edges = ColorEdges::automatic;
    else return usage_error(kName, "--color-edges needs on, off or auto, not '" + e + "'");
    return -1;
}

int set_method(RunConfig& c, const char* v) {
    if (std::strcmp(v, "ccm") == 0) c.pipeline.method = Method::ccm;
    else if (std::strcmp(v, "voronoi") == 0) c.pipeline.method = Method::voronoi;
    else return usage_error(kName, std::string("--method is ccm or voronoi, not '") + v + "'");
    return -1;
}

int set_shard(RunConfig& c, const char* v) {
    if (!parse_shard(v, c.shard_k, c.shard_m)) return usage_error(kName, "--shard needs K/M with 1 <= K <= M, e.g. 2/8");
    return -1;
}

int set_path(std::string& path, const char* v) {
    path = v;
    return -1;
}

// An option with a word or a file name; `missing` is the message when the value is missing,
// `set` returns -1 or the exit code of a bad value.
struct RunTextOption {
    const char* name;
    const char* missing;
    int (*set)(RunConfig&, const char*);
};
const RunTextOption kRunTextOptions[] = {
    {"--faces", "--faces needs a value", set_face_counts},
    {"--objective", "--objective needs faithful or error", set_objective},
    {"--color-edges", "--color-edges needs on, off or auto", set_color_edges},
    {"--method", "--method needs a value", set_method},
    {"--shard", "--shard needs K/M with 1 <= K <= M, e.g. 2/8", set_shard},
    {"--csv", "--csv needs a file name", [](RunConfig& c, const char* v) { return set_path(c.csv_path, v); }},
    {"--gt", "--gt needs a file name", [](RunConfig& c, const char* v) { return set_path(c.gt_path, v); }},
    {"--html", "--html needs a file name", [](RunConfig& c, const char* v) { return set_path(c.html_path, v); }},
    {"--peers", "--peers needs a file name", [](RunConfig& c, const char* v) { return set_path(c.peers_path, v); }},
};

// The entry of `table` named `a`, or null.
template <typename Option, std::size_t N>
const Option* find_run_option(const Option (&table)[N], const std::string& a) {
    for (const Option& o : table)
        if (a == o.name) return &o;
    return nullptr;
}

// The value after option argv[i] (advancing i), or null at the end of the command line.
const char* next_value(int argc, char** argv, int& i) { return i + 1 < argc ? argv[++i] : nullptr; }

int parse_real_option(const RunRealOption& o, int argc, char** argv, int& i, RunConfig& cfg) {
    const std::string a = o.name;
    const char* v = next_value(argc, argv, i);
    double d = 0.0;
    if (v == nullptr) return usage_error(kName, "option " + a + " needs a value");
    if (!parse_double(v, d) || !(d >= o.lo && d <= o.hi))
        return usage_error(kName, "option " + a + " needs a number in [" + format_double(o.lo) + ", " +
                                      format_double(o.hi) + "], not '" + v + "'");
    o.set(cfg, d);
    return -1;
}

int parse_integer_option(const RunIntegerOption& o, int argc, char** argv, int& i, RunConfig& cfg) {
    const std::string a = o.name;
    const char* v = next_value(argc, argv, i);
    std::int64_t n = 0;
    if (v == nullptr) return usage_error(kName, "option " + a + " needs a value");
    if (!parse_int(v, n) || n < o.lo || n > o.hi)
        return usage_error(kName, "option " + a + " needs an integer in [" + std::to_string(o.lo) + ", " +
                                      std::to_string(o.hi) + "], not '" + v + "'");
    o.set(cfg, n);
    return -1;
}

// The command line into `cfg`, `input` and `out` (have_out when -o was given); -1 when it
// parses, else the exit code.
int parse_run_args(int argc, char** argv, RunConfig& cfg, std::string& input, std::string& out, bool& have_out) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        int rc = -1;
        if (is_help(argv[i])) return print_help(kHelpRun);
        if (a == "-o") {
            const char* v = next_value(argc, argv, i);
            if (v == nullptr) return usage_error(kName, "-o needs a value");
            out = v;
            have_out = true;
        } else if (const RunFlag* f = find_run_option(kRunFlags, a)) {
            f->set(cfg);
        } else if (const RunRealOption* r = find_run_option(kRunRealOptions, a)) {
            rc = parse_real_option(*r, argc, argv, i, cfg);
        } else if (const RunIntegerOption* n = find_run_option(kRunIntegerOptions, a)) {
            rc = parse_integer_option(*n, argc, argv, i, cfg);
        } else if (const RunTextOption* t = find_run_option(kRunTextOptions, a)) {
            const char* v = next_value(argc, argv, i);
            rc = v == nullptr ? usage_error(kName, t->missing) : t->set(cfg, v);
        } else if (a.size() > 1 && a[0] == '-') {
            return usage_error(kName, "unknown option '" + a + "'");
        } else if (input.empty()) {
            input = a;
        } else {
            return usage_error(kName, "more than one IMAGE: '" + input + "' and '" + a + "'");
        }
        if (rc != -1) return rc;
    }
    if (input.empty()) return usage_error(kName, "no IMAGE given");
    return -1;
}

// A directory of images: each one run into `dir_out` (or "."), this shard's share only.
int run_directory(const std::string& input, const std::string& dir_out, bool have_out, const RunConfig& cfg) {
    std::error_code ec;
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(input, ec)) {
        if (e.is_regular_file(ec) && is_image_name(e.path().filename().string()))
            files.push_back(e.path().string());
    }
    if (ec) return fail(kName, Status::error(StatusCode::io_error, input + ": " + ec.message()));
    std::sort(files.begin(), files.end());
    if (!cfg.html_path.empty()) return usage_error(kName, "--html takes a single IMAGE, not a directory");
    if (files.empty())
        return fail(kName, Status::error(StatusCode::invalid_argument, input + ": no images in it"));
    const std::string dir = have_out ? dir_out : std::string(".");
    if (Status made = ensure_directory(dir); !made) return fail(kName, made);
    if (cfg.shard_m > 1) {
        // Shard K of M: the images at positions K-1, K-1+M, ... of the sorted list, so the
        // M shards partition the directory and each gets a spread of sizes.
        std::vector<std::string> mine;
        for (std::size_t i = static_cast<std::size_t>(cfg.shard_k - 1); i < files.size();
             i += static_cast<std::size_t>(cfg.shard_m))
            mine.push_back(files[i]);
        files.swap(mine);
        if (files.empty()) return kExitOk;  // more shards than images: nothing to do here
    }
    // Without --threads the cores are shared among the images that run at once: one thread per
    // core in all, since more would only take turns (on 2 cores, 13 photos with --jobs 2: 771 ms
    // with a thread per job, 789 ms with two each).
    RunConfig per_image = cfg;
    const int at_once = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(cfg.jobs), files.size()));
    if (!cfg.threads_given) per_image.pipeline.threads = std::max(1, cfg.pipeline.threads / at_once);
    const int failed = run_all(files, dir, per_image, cfg.jobs);
    if (failed > 0) {
        std::fprintf(stderr, "ccm run: %d of %zu images failed\n", failed, files.size());
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace

int cmd_run(int argc, char** argv) {
    RunConfig cfg;
    cfg.pipeline.threads = default_threads();
    std::string input, out;
    bool have_out = false;
    if (const int rc = parse_run_args(argc, argv, cfg, input, out, have_out); rc != -1) return rc;
    // The graph's vertex clearance may not exceed r = cut_fraction * eps (PslgOptions).
    PipelineOptions& po = cfg.pipeline;
    po.pslg.vertex_clearance_px =
        std::min(po.pslg.vertex_clearance_px, po.pslg.cut_fraction * po.pslg.min_distance_px);
    if (cfg.quiet) cfg.verbose = false;
    po.voronoi.target_faces = po.merge.target_faces;  // --faces means the face count for both
    if (!cfg.gt_path.empty()) {
        std::error_code gec;
        cfg.gt_is_dir = std::filesystem::is_directory(cfg.gt_path, gec);
        if (!po.fit_colors) return usage_error(kName, "--gt needs the colour fit");
    }

    if (!cfg.csv_path.empty()) {
        if (Status made = ensure_parent_directory(cfg.csv_path); !made) return fail(kName, made);
        std::error_code ec;
        const bool fresh = !std::filesystem::exists(cfg.csv_path, ec) ||
                           std::filesystem::file_size(cfg.csv_path, ec) == 0;
        if (fresh) {
            Status st = append_file(cfg.csv_path, kCsvHeader);
            if (!st) return fail(kName, st);
        }
    }

    std::error_code ec;
    if (std::filesystem::is_directory(input, ec)) return run_directory(input, out, have_out, cfg);
    const std::string prefix = have_out ? out : stem_of(input);
    if (Status made = ensure_parent_directory(prefix); !made) return fail(kName, made);
    LargestImage largest;
    return emit(run_one(input, prefix, cfg, largest), cfg) ? kExitOk : kExitFailure;
}

}  // namespace ccm::cli
