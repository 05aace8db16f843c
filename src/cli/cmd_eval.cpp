// cli/cmd_eval.cpp — `ccm eval IMAGE MESH.off [-o PREFIX] [--scale S]`: the least-squares
// colours and reconstruction error (CCM paper, Definition 1) of any polygon mesh on an image,
// the superpixel benchmark metrics (metrics.hpp, docs/metrics.md), and its renders; and
// `ccm eval IMAGE --labels L.png`: the same metrics for any label image. Uses coverage.hpp,
// colors.hpp, metrics.hpp, render.hpp and mesh_io.hpp.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/cli.hpp"

#include "ccm/colors.hpp"
#include "ccm/coverage.hpp"
#include "ccm/image.hpp"
#include "ccm/io.hpp"
#include "ccm/mesh_io.hpp"
#include "ccm/metrics.hpp"
#include "ccm/render.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace ccm::cli {

const char* const kHelpEval =
    "usage: ccm eval IMAGE MESH.off [-o PREFIX] [--scale S] [--gt LABELS] [--json FILE] [options]\n"
    "       ccm eval IMAGE --labels L.png [--gt LABELS] [--json FILE]\n"
    "\n"
    "Scores any polygon mesh (ours, another tool's, a hand-made one) on an image with the measure\n"
    "of the CCM paper (Definition 1): the exact area a_pj of every face in every pixel, the face\n"
    "colours c_j minimising RE = sum_p (I(p) - sum_j a_pj c_j)^2, and\n"
    "nRMS = 100 * sqrt(RE / n) / 255 %. The mesh is OFF in image pixels (x right, y down, pixel\n"
    "(x, y) = [x, x+1] x [y, y+1]); its faces must tile [0, W] x [0, H]. Faces listed in the\n"
    "other orientation are reversed (and counted on stderr).\n"
    "\n"
    "nrms is measured on the gray image (0.299 R + 0.587 G + 0.114 B), as in the paper; for a\n"
    "colour image nrms_rgb is the RGB fit (RE over the three channels, n = 3 x pixels, so a gray\n"
    "image and its RGB copy score the same). nrms_mean uses each face's area-weighted mean colour\n"
    "instead of least squares.\n"
    "\n"
    "Benchmark metrics (Stutz et al. 2018; formulas in docs/metrics.md): explained_variation\n"
    "(colour; explained_variation_gray on the gray image; 1 - RE / total variance with the\n"
    "least-squares colours) and compactness (Schick et al. 2012, exact polygon areas and\n"
    "perimeters); with --gt, boundary_recall and boundary_precision (tolerance\n"
    "--boundary-tolerance px), undersegmentation_error (Neubert-Protzel) and\n"
    "achievable_segmentation_accuracy, with each pixel given to the face covering most of it and\n"
    "the mesh's boundary pixels taken from its edges. With --labels L.png (and no MESH) the same\n"
    "metrics score any label image (e.g. another method's superpixels); only the JSON is written\n"
    "(--json, default standard output). Label images: 8- or 16-bit one-channel PNG/PGM, one\n"
    "integer label per pixel, or the BSDS .seg text format.\n"
    "\n"
    "Writes PREFIX.json (faces, nrms, nrms_mean, nrms_rgb, time_ms, ...), PREFIX.png (the mesh\n"
    "filled with its colours, exact anti-aliasing, at --scale), PREFIX.svg and PREFIX-overlay.png\n"
    "(the mesh edges on the photo). PREFIX defaults to MESH without its .off extension.\n"
    "\n"
    "  -o, --output PREFIX   output file prefix\n"
    "  --scale S             render scale, 1/64 .. 64 (default 1); e.g. 0.25, 2, 8\n"
    "  --line-width PX       overlay line width in image pixels (default 1)\n"
    "  --stroke PX           outline the SVG faces with black lines of this width (default none)\n"
    "  --gt LABELS           ground-truth segmentation for the boundary and region metrics\n"
    "  --json FILE           write the JSON here instead of PREFIX.json ('-': standard output)\n"
    "  --boundary-tolerance PX  boundary match distance, 0..64 (default 2)\n"
    "  --labels FILE         score this label image instead of a mesh (IMAGE only)\n"
    "  --labels              also write PREFIX-labels.png (16-bit: face covering most of each\n"
    "                        pixel, ties to the lower index) and PREFIX-labels.csv\n"
    "  --tolerance A         tiling tolerance in pixel areas (default 1e-7; ~1e-4 for meshes\n"
    "                        stored in single precision)\n"
    "  -h, --help            this text\n"
    "\n"
    "time_ms is coverage + colour fits (not file I/O or rendering).\n"
    "Exit codes: 0 ok, 1 unreadable files or a mesh that does not tile the image, 2 usage error.\n";

namespace {

std::string strip_off(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path;
    return path.substr(0, dot);
}

bool take_value(int argc, char** argv, int& i, const char* opt, const char*& value) {
    const std::size_t n = std::strlen(opt);
    if (std::strcmp(argv[i], opt) == 0) {
        if (i + 1 >= argc) return false;
        value = argv[++i];
        return true;
    }
    if (std::strncmp(argv[i], opt, n) == 0 && argv[i][n] == '=') {
        value = argv[i] + n + 1;
        return true;
    }
    return false;
}

bool is_option(const char* arg, const char* opt) {
    const std::size_t n = std::strlen(opt);
    return std::strncmp(arg, opt, n) == 0 && (arg[n] == '\0' || arg[n] == '=');
}

bool ends_with(const std::string& text, const std::string& tail) {
    return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// The ground truth, when a path was given (null otherwise).
Status load_ground_truth(const std::string& path, LabelImage& gt, const LabelImage*& out) {
    out = nullptr;
    if (path.empty()) return Status::success();
    Status st = load_label_image(path, gt);
    if (st) out = &gt;
    return st;
}

void print_scores(const SegmentationScores& s) {
    std::printf("explained_variation %.4f  compactness %.4f", s.explained_variation, s.compactness);
    if (s.has_ground_truth)
        std::printf("  boundary_recall %.4f  boundary_precision %.4f  undersegmentation_error %.4f  "
                    "achievable_segmentation_accuracy %.4f",
                    s.boundary_recall, s.boundary_precision, s.undersegmentation_error,
                    s.achievable_segmentation_accuracy);
    std::printf("\n");
}

// `ccm eval IMAGE --labels L.png`: the metrics of any label image, as JSON.
int eval_label_image(const std::string& image_path, const std::string& labels_path, const std::string& gt_path,
                     const std::string& json_path, const MetricsOptions& mopt) {
    const char* const name = "eval";
    Image photo;
    Status st = load_image(image_path, photo);
    if (!st) return fail(name, st);
    LabelImage labels, gt_storage;
    st = load_label_image(labels_path, labels);
    if (!st) return fail(name, st);
    const LabelImage* gt = nullptr;
    st = load_ground_truth(gt_path, gt_storage, gt);
    if (!st) return fail(name, st);
    SegmentationScores scores;
    st = score_labels(labels, photo.view(), gt, mopt, scores);
    if (!st) return fail(name, Status::error(st.code, labels_path + ": " + st.message));
    JsonWriter j;
    j.begin_object();
    j.key("image").value(image_path);
    j.key("labels").value(labels_path);
    if (!gt_path.empty()) j.key("ground_truth").value(gt_path);
    j.key("width").value(photo.width);
    j.key("height").value(photo.height);
    write_scores_json(scores, mopt, j);
    j.end_object();
    st = write_output(json_path, j.str());
    if (!st) return fail(name, st);
    if (json_path != "-") print_scores(scores);
    return kExitOk;
}

// The command line of `ccm eval`.
struct EvalArgs {
    std::vector<std::string> paths;  ///< IMAGE [MESH.off]
    std::string prefix;
    double scale = 1.0, line_width = 1.0, stroke = 0.0;
    bool labels = false;  ///< bare --labels: also write the mesh's label files
    std::string gt_path, json_path, labels_path;
    MetricsOptions mopt;
    CoverageOptions copt;
};

// A number option ("--scale 2" or "--scale=2"): -1 when it parses, else the usage error.
int take_double(int argc, char** argv, int& i, const char* opt, double& out, const char* message) {
    const char* value = nullptr;
    if (!take_value(argc, argv, i, opt, value) || !parse_double(value, out)) return usage_error("eval", message);
    return -1;
}

// Option argv[i] (advancing i past its value) into `a`: -1 when it parses, else the exit code.
int parse_eval_option(int argc, char** argv, int& i, EvalArgs& a) {
    const char* const name = "eval";
    const char* arg = argv[i];
    const char* value = nullptr;
    if (std::strcmp(arg, "-o") == 0 || is_option(arg, "--output")) {
        if (!take_value(argc, argv, i, std::strcmp(arg, "-o") == 0 ? "-o" : "--output", value))
            return usage_error(name, std::string(arg) + " needs a value");
        a.prefix = value;
    } else if (is_option(arg, "--scale")) {
        return take_double(argc, argv, i, "--scale", a.scale, "--scale needs a number");
    } else if (is_option(arg, "--line-width")) {
        return take_double(argc, argv, i, "--line-width", a.line_width, "--line-width needs a number");
    } else if (is_option(arg, "--stroke")) {
        return take_double(argc, argv, i, "--stroke", a.stroke, "--stroke needs a number");
    } else if (is_option(arg, "--tolerance")) {
        if (!take_value(argc, argv, i, "--tolerance", value) || !parse_double(value, a.copt.tiling_tolerance_px2) ||
            a.copt.tiling_tolerance_px2 < 0)
            return usage_error(name, "--tolerance needs a number >= 0");
    } else if (is_option(arg, "--gt")) {
        if (!take_value(argc, argv, i, "--gt", value)) return usage_error(name, "--gt needs a file");
        a.gt_path = value;
    } else if (is_option(arg, "--json")) {
        if (!take_value(argc, argv, i, "--json", value)) return usage_error(name, "--json needs a file");
        a.json_path = value;
    } else if (is_option(arg, "--boundary-tolerance")) {
        std::int64_t px = 0;
        if (!take_value(argc, argv, i, "--boundary-tolerance", value) || !parse_int(value, px) || px < 0 || px > 64)
            return usage_error(name, "--boundary-tolerance needs an integer in 0..64");
        a.mopt.boundary_tolerance_px = static_cast<std::int32_t>(px);
    } else if (std::strncmp(arg, "--labels=", 9) == 0) {
        a.labels_path = arg + 9;
    } else if (std::strcmp(arg, "--labels") == 0) {
        // `--labels FILE` scores a label image; a bare `--labels` (before an option, at the end,
        // or before the mesh) asks for the label files of the mesh.
        if (i + 1 < argc && argv[i + 1][0] != '-' && !ends_with(argv[i + 1], ".off")) a.labels_path = argv[++i];
        else a.labels = true;
    } else {
        return usage_error(name, std::string("unknown option '") + arg + "'");
    }
    return -1;
}

// The command line into `a`: -1 when it parses, else the exit code (help included).
int parse_eval_args(int argc, char** argv, EvalArgs& a) {
    for (int i = 1; i < argc; ++i) {
        const char* arg = argv[i];
        if (arg[0] != '-' || std::strcmp(arg, "-") == 0) {
            a.paths.emplace_back(arg);
        } else if (is_help(arg)) {
            return print_help(kHelpEval);
        } else if (const int rc = parse_eval_option(argc, argv, i, a); rc != -1) {
            return rc;
        }
    }
    return -1;
}

// Definition 1's least-squares colours of the mesh: on the gray image (the paper's nRMS) and,
// for a colour image, on its RGB channels too. time_ms covers coverage and fits.
struct EvalFit {
    Coverage cov;
    ColorFit fit, fit_rgb;
    bool colour = false;
    double time_ms = 0.0;
};

Status fit_mesh(const std::string& mesh_path, const PolygonMesh& mesh, const Image& photo,
                const CoverageOptions& copt, EvalFit& e) {
    const auto t0 = std::chrono::steady_clock::now();
    Status st = compute_coverage(mesh, photo.width, photo.height, copt, e.cov);
    if (!st) return Status::error(st.code, mesh_path + ": " + st.message);
    Image gray;
    e.colour = photo.channels >= 3;
    if (photo.channels != 1) {
        st = to_gray(photo.view(), gray);
        if (!st) return st;
    }
    st = fit_colors(e.cov, photo.channels == 1 ? photo.view() : gray.view(), FitOptions{}, e.fit);
    if (!st) return st;
    if (e.colour) {
        st = fit_colors(e.cov, photo.view(), FitOptions{}, e.fit_rgb);
        if (!st) return st;
    }
    e.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return Status::success();
}

// PREFIX.png (the mesh in its colours at out_w x out_h), PREFIX.svg and PREFIX-overlay.png: the
// RGB colours for a colour image, else gray.
Status write_renders(const EvalArgs& a, const PolygonMesh& mesh, const Image& photo, const EvalFit& e,
                     std::int32_t out_w, std::int32_t out_h) {
    const ColorFit& shown = e.colour ? e.fit_rgb : e.fit;
    Image render;
    Status st = render_mesh(mesh, photo.width, photo.height, shown.colors, shown.channels, out_w, out_h, {}, render);
    if (!st) return st;
    st = write_image(render.view(), a.prefix + ".png");
    if (!st) return st;
    std::string svg;
    SvgOptions sopt;
    sopt.stroke_width_px = a.stroke;
    st = render_svg(mesh, photo.width, photo.height, shown.colors, shown.channels, sopt, svg);
    if (!st) return st;
    st = write_file(a.prefix + ".svg", svg);
    if (!st) return st;
    OverlayOptions oopt;
    oopt.line_width_px = a.line_width;
    return write_overlay_png(photo.view(), mesh, oopt, a.prefix + "-overlay.png", PngOptions{});
}

// PREFIX-labels.png and PREFIX-labels.csv: the face covering most of each pixel.
Status write_label_files(const Coverage& cov, std::int32_t width, std::int32_t height, const std::string& prefix) {
    std::vector<std::uint32_t> lab;
    Status st = compute_labels(cov, lab);
    Image limg;
    if (st) st = labels_to_image(lab, width, height, limg);
    if (st) st = write_image(limg.view(), prefix + "-labels.png");
    std::string csv;
    if (st) st = labels_to_csv(lab, width, height, csv);
    if (st) st = write_file(prefix + "-labels.csv", csv);
    return st;
}

std::string eval_json(const EvalArgs& a, const PolygonMesh& mesh, const Image& photo, std::size_t reversed,
                      const EvalFit& e, const SegmentationScores& scores, std::int32_t out_w, std::int32_t out_h) {
    JsonWriter j;
    j.begin_object();
    j.key("image").value(a.paths[0]);
    j.key("mesh").value(a.paths[1]);
    j.key("width").value(photo.width);
    j.key("height").value(photo.height);
    j.key("vertices").value(static_cast<std::int64_t>(mesh.vertices.size()));
    j.key("faces").value(static_cast<std::int64_t>(mesh.faces.size()));
    j.key("faces_reversed").value(static_cast<std::int64_t>(reversed));
    j.key("boundary_pixels").value(static_cast<std::int64_t>(e.cov.mixed_pixel_count()));
    j.key("nrms").value(e.fit.nrms);
    j.key("nrms_mean").value(e.fit.nrms_mean);
    j.key("rms").value(e.fit.rms);
    j.key("re").value(e.fit.re);
    if (e.colour) {
        j.key("nrms_rgb").value(e.fit_rgb.nrms);
        j.key("nrms_rgb_mean").value(e.fit_rgb.nrms_mean);
        j.key("re_rgb").value(e.fit_rgb.re);
    }
    j.key("cg_iterations").value(static_cast<std::int64_t>(std::max(e.fit.iterations, e.fit_rgb.iterations)));
    j.key("converged").value(e.fit.converged && (!e.colour || e.fit_rgb.converged));
    if (!a.gt_path.empty()) j.key("ground_truth").value(a.gt_path);
    write_scores_json(scores, a.mopt, j);
    j.key("time_ms").value(e.time_ms);
    j.key("scale").value(a.scale);
    j.key("render_width").value(out_w);
    j.key("render_height").value(out_h);
    j.end_object();
    return j.str();
}

void print_summary(const EvalArgs& a, const PolygonMesh& mesh, const EvalFit& e, const SegmentationScores& scores,
                   std::int32_t out_w, std::int32_t out_h) {
    std::printf("faces %zu  nrms %.4f %%  nrms_mean %.4f %%", mesh.faces.size(), e.fit.nrms, e.fit.nrms_mean);
    if (e.colour) std::printf("  nrms_rgb %.4f %%", e.fit_rgb.nrms);
    std::printf("  time %.1f ms\n", e.time_ms);
    print_scores(scores);
    std::printf("wrote %s %s.png (%dx%d) %s.svg %s-overlay.png%s\n", a.json_path.c_str(), a.prefix.c_str(), out_w,
                out_h, a.prefix.c_str(), a.prefix.c_str(), a.labels ? " and the label files" : "");
}

// `ccm eval IMAGE MESH.off`: load, fit the colours, score, render, then the JSON and summary.
int eval_mesh(EvalArgs& a) {
    const char* const name = "eval";
    const std::string& image_path = a.paths[0];
    const std::string& mesh_path = a.paths[1];
    if (a.prefix.empty()) a.prefix = strip_off(mesh_path);
    Image photo;
    Status st = load_image(image_path, photo);
    if (!st) return fail(name, st);
    std::int32_t out_w = 0, out_h = 0;
    st = scaled_size(photo.width, photo.height, a.scale, Limits{}, out_w, out_h);
    if (st.code == StatusCode::invalid_argument) return usage_error(name, st.message);
    if (!st) return fail(name, st);
    PolygonMesh mesh;
    st = load_off(mesh_path, mesh);
    if (!st) return fail(name, st);
    const std::size_t reversed = orient_faces_positively(mesh);
    if (reversed > 0)
        std::fprintf(stderr, "ccm eval: %s: reversed %zu of %zu faces to positive orientation\n",
                     mesh_path.c_str(), reversed, mesh.faces.size());
    EvalFit e;
    st = fit_mesh(mesh_path, mesh, photo, a.copt, e);
    if (!st) return fail(name, st);
    LabelImage gt_storage;
    const LabelImage* gt = nullptr;
    st = load_ground_truth(a.gt_path, gt_storage, gt);
    if (!st) return fail(name, st);
    SegmentationScores scores;
    st = score_mesh(mesh, e.cov, photo.view(), gt, a.mopt, scores);
    if (!st) return fail(name, Status::error(st.code, mesh_path + ": " + st.message));
    st = write_renders(a, mesh, photo, e, out_w, out_h);
    if (st && a.labels) st = write_label_files(e.cov, photo.width, photo.height, a.prefix);
    if (!st) return fail(name, st);
    if (a.json_path.empty()) a.json_path = a.prefix + ".json";
    st = write_output(a.json_path, eval_json(a, mesh, photo, reversed, e, scores, out_w, out_h));
    if (!st) return fail(name, st);
    if (a.json_path == "-") return kExitOk;  // standard output holds the JSON alone
    print_summary(a, mesh, e, scores, out_w, out_h);
    return kExitOk;
}

}  // namespace

int cmd_eval(int argc, char** argv) {
    const char* const name = "eval";
    EvalArgs a;
    if (const int rc = parse_eval_args(argc, argv, a); rc != -1) return rc;
    if (!a.labels_path.empty()) {
        if (a.paths.size() != 1)
            return usage_error(name, "with --labels FILE give only IMAGE, got " + std::to_string(a.paths.size()) +
                                         " file argument(s)");
        return eval_label_image(a.paths[0], a.labels_path, a.gt_path, a.json_path.empty() ? "-" : a.json_path, a.mopt);
    }
    if (a.paths.size() != 2)
        return usage_error(name, "expected IMAGE and MESH.off, got " + std::to_string(a.paths.size()) +
                                     " file argument(s)");
    if (!(a.line_width > 0) || a.line_width > 1000) return usage_error(name, "--line-width must be in (0, 1000]");
    return eval_mesh(a);
}

}  // namespace ccm::cli
