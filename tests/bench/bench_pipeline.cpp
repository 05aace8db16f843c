// tests/bench/bench_pipeline.cpp — the whole CCM pipeline (ccm/pipeline.hpp) per image: each
// stage's median milliseconds, the counts, the smallest face angle, nRMS, the faces and nRMS of
// the authors' program (issue 6, their program on the gray PGMs), and the peak resident memory of
// one pipeline run in a child process, in bytes per pixel.
//
// usage: bench_pipeline [--repeats N] [--no-rss] [--max-cut PX] [--no-stars] [--no-perturb]
//                       [--min-angle DEG] [--graph-angle DEG] [--cut-fraction F] [DIR_OR_IMAGE ...]
//        (default: CCM_SHARED_DIR/images)
// SPDX-License-Identifier: MIT
#include "bench/bench_support.hpp"
#include "ccm/io.hpp"
#include "ccm/pipeline.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#ifndef CCM_SHARED_DIR
#define CCM_SHARED_DIR "../shared"
#endif

namespace {

using ccm::bench::median;
using ccm::bench::stem_of;

struct Authors {
    const char* name;
    int faces;
    double nrms;
    double total_ms;  // 0 = not given
};

// Issue 6: the authors' program on the gray PGMs; whole-program times where the issue gives them.
const Authors kAuthors[] = {
    {"camera", 401, 6.30, 79},       {"chelsea", 409, 6.77, 0},    {"china481", 299, 13.56, 54},
    {"coffee", 679, 7.34, 0},        {"astronaut", 1005, 8.98, 0}, {"brick", 497, 3.92, 0},
    {"board", 1499, 16.69, 922},     {"graffiti", 2147, 7.98, 0},  {"china", 534, 15.72, 0},
    {"scenetext01", 1093, 11.10, 0}, {"scenetext02", 937, 7.56, 0}, {"aloe", 7011, 6.48, 5600},
    {"eveningglow", 4777, 9.59, 2500},
};

const Authors* authors_for(const std::string& stem) {
    for (const Authors& a : kAuthors) {
        if (stem == a.name) return &a;
    }
    return nullptr;
}

bool is_image(const std::string& name) {
    const std::string ext = name.substr(name.find_last_of('.') + 1);
    return ext == "png" || ext == "jpg" || ext == "jpeg" || ext == "pgm" || ext == "ppm";
}

// Peak RSS (bytes) of a child that loads the image and runs the pipeline once.
long peak_rss_child(const std::string& path, const ccm::PipelineOptions& opt) {
    const pid_t pid = fork();
    if (pid == 0) {
        ccm::Image img;
        if (!ccm::load_image(path, img).ok()) _exit(1);
        ccm::PipelineResult r;
        _exit(ccm::run_pipeline(img.view(), opt, r).ok() ? 0 : 2);
    }
    if (pid < 0) return -1;
    int status = 0;
    struct rusage ru;
    std::memset(&ru, 0, sizeof ru);
    if (wait4(pid, &status, 0, &ru) < 0) return -1;
    return ru.ru_maxrss * 1024L;
}

}  // namespace

int main(int argc, char** argv) {
    int repeats = 3;
    bool rss = true;
    std::vector<std::string> inputs;
    ccm::PipelineOptions opt;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
        else if (a == "--no-rss") rss = false;
        else if (a == "--max-cut" && i + 1 < argc) opt.merge.max_cut_distance_px = std::atof(argv[++i]);
        else if (a == "--no-stars") opt.merge.split_stars = false;
        else if (a == "--no-perturb") opt.merge.perturb = false;
        else if (a == "--min-angle" && i + 1 < argc) opt.min_angle_deg = std::atof(argv[++i]);
        else if (a == "--graph-angle" && i + 1 < argc) opt.pslg.min_graph_angle_deg = std::atof(argv[++i]);
        else if (a == "--cut-fraction" && i + 1 < argc) opt.pslg.cut_fraction = std::atof(argv[++i]);
        else inputs.push_back(a);
    }
    if (inputs.empty()) inputs.push_back(std::string(CCM_SHARED_DIR) + "/images");
    std::vector<std::string> files;
    for (const std::string& in : inputs) {
        std::vector<std::string> names;
        if (!ccm::bench::list_dir(in, names)) {
            files.push_back(in);
            continue;
        }
        for (const std::string& name : names)
            if (is_image(name)) files.push_back(in + "/" + name);
    }
    std::printf("| image | W×H | segments | G edges | triangles | faces | authors | Δ faces | min angle ° "
                "| nRMS %% | authors | nRMS RGB %% | lsd | pslg | tri (refine) | merge | colors | total ms "
                "| authors ms | RSS B/px |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    int failures = 0;
    for (const std::string& path : files) {
        ccm::Image img;
        ccm::Status st = ccm::load_image(path, img);
        if (!st) {
            std::printf("| %s | load failed: %s |\n", stem_of(path).c_str(), st.message.c_str());
            ++failures;
            continue;
        }
        std::vector<double> t[7];
        ccm::PipelineResult r;
        for (int k = 0; k < repeats; ++k) {
            st = ccm::run_pipeline(img.view(), opt, r);
            if (!st) break;
            const ccm::StageTimes& s = r.time_ms;
            const double v[7] = {s.lsd, s.pslg, s.triangulate, s.refine, s.merge, s.colors, s.total};
            for (int j = 0; j < 7; ++j) t[j].push_back(v[j]);
        }
        if (!st) {
            std::printf("| %s | pipeline failed: %s |\n", stem_of(path).c_str(), st.message.c_str());
            ++failures;
            continue;
        }
        const Authors* au = authors_for(stem_of(path));
        const long bytes = rss ? peak_rss_child(path, opt) : -1;
        const double px = static_cast<double>(img.width) * img.height;
        char authors_faces[32] = "–", delta[32] = "–", authors_nrms[32] = "–", authors_ms[32] = "–";
        if (au) {
            std::snprintf(authors_faces, sizeof authors_faces, "%d", au->faces);
            std::snprintf(delta, sizeof delta, "%+.1f%%",
                          100.0 * (static_cast<double>(r.polygons.faces.size()) - au->faces) / au->faces);
            std::snprintf(authors_nrms, sizeof authors_nrms, "%.2f", au->nrms);
            if (au->total_ms > 0) std::snprintf(authors_ms, sizeof authors_ms, "%.0f", au->total_ms);
        }
        char rgb[32] = "–";
        if (r.nrms_rgb >= 0) std::snprintf(rgb, sizeof rgb, "%.2f", r.nrms_rgb);
        std::printf("| %s | %dx%d | %zu | %zu | %zu | %zu | %s | %s | %.2f | %.2f | %s | %s | %.1f | %.1f "
                    "| %.1f (%.1f) | %.1f | %.1f | %.1f | %s | %s |\n",
                    stem_of(path).c_str(), img.width, img.height, r.segments.size(),
                    r.graph.segments.size(), r.triangles.triangles.size(), r.polygons.faces.size(),
                    authors_faces, delta, r.min_angle_deg, r.nrms, authors_nrms, rgb, median(t[0]),
                    median(t[1]), median(t[2]), median(t[3]), median(t[4]), median(t[5]), median(t[6]),
                    authors_ms,
                    bytes > 0 ? std::to_string(static_cast<long>(bytes / px)).c_str() : "–");
        std::fflush(stdout);
    }
    return failures == 0 ? 0 : 1;
}
