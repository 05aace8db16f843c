// tests/bench/bench_tri.cpp — benchmark of ccm::triangulate + ccm::refine.
//
// 1. PSLGs from the reference LSD 1.6 outputs (CCM_SHARED_DIR/reference/lsd16/*.lsd.txt): segment
//    endpoints shifted by +0.5 (LSD's centre origin to ccm's corner origin), clipped to
//    [0,W]x[0,H] (W, H from the matching .pgm header), plus the image border. The raw segments
//    cross; triangulate resolves that. Refined at 20.7° and 30° (Triangle's -pq20.7 / -pq30):
//    triangles, vertices, min angle, triangles below the bound, median ms, and Triangle 1.6's
//    figures from issue 4 where known.
// 2. Random PSLGs of 10^3 .. 10^6 vertices (uniform points, 5 % of them joined by short
//    segments), CDT only and CDT + refine at 20°: time per triangle, to show O(n log n).
//
// Usage: bench_tri [lsd16_dir]   (default: CCM_SHARED_DIR/reference/lsd16). Build with -O3 -DNDEBUG.
// SPDX-License-Identifier: MIT
#include "bench/bench_support.hpp"
#include "ccm/triangulation.hpp"
#include "support/lsd_reference.hpp"
#include "support/rng.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#ifndef CCM_SHARED_DIR
#define CCM_SHARED_DIR "../shared"
#endif

namespace {

// Liang–Barsky clip of p→q to [0,W]x[0,H]; false when nothing is left.
bool clip(ccm::Vec2& p, ccm::Vec2& q, double W, double H) {
    double t0 = 0, t1 = 1;
    const double dx = q.x - p.x, dy = q.y - p.y;
    const double ps[4] = {-dx, dx, -dy, dy}, qs[4] = {p.x, W - p.x, p.y, H - p.y};
    for (int i = 0; i < 4; ++i) {
        if (ps[i] == 0) {
            if (qs[i] < 0) return false;
            continue;
        }
        const double r = qs[i] / ps[i];
        if (ps[i] < 0) t0 = std::max(t0, r);
        else t1 = std::min(t1, r);
    }
    if (t0 > t1) return false;
    const ccm::Vec2 a = p, d{dx, dy};
    p = a + t0 * d;
    q = a + t1 * d;
    return true;
}

bool lsd_pslg(const std::string& dir, const std::string& name, ccm::Pslg& g, int& W, int& H) {
    std::vector<ccm::Segment> segs;
    if (!ccm::test_support::read_pgm_size(dir + "/" + name + ".pgm", W, H)) return false;
    if (!ccm::test_support::read_lsd_txt(dir + "/" + name + ".lsd.txt", segs)) return false;
    g = ccm::Pslg{};
    g.vertices = {{0, 0}, {double(W), 0}, {double(W), double(H)}, {0, double(H)}};
    g.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    for (const ccm::Segment& s : segs) {
        ccm::Vec2 p{s.a.x + 0.5, s.a.y + 0.5}, q{s.b.x + 0.5, s.b.y + 0.5};
        if (!clip(p, q, W, H)) continue;
        const auto n = static_cast<std::uint32_t>(g.vertices.size());
        g.vertices.push_back(p);
        g.vertices.push_back(q);
        g.segments.push_back({n, n + 1});
    }
    return true;
}

struct Known {
    const char* name;
    double angle;
    long triangles;
    double ms;
};
// Triangle 1.6 on the same PSLGs, from issue 4.
const Known kTriangle[] = {
    {"camera", 20.7, 4147, 3.3}, {"chelsea", 20.7, 3361, 2.4}, {"graffiti", 20.7, 25463, 23.5},
    {"aloe", 20.7, 55387, 55},   {"camera", 30, 9955, 7.7},    {"aloe", 30, 132015, 137},
};

struct Run {
    std::size_t triangles = 0, vertices = 0, below = 0, below_unexplained = 0, crossings = 0;
    double min_angle = 0, cdt_ms = 0, total_ms = 0;
    bool ok = true;
};

// Process CPU time, not wall time: the benchmark machine may be shared, and both stages are
// single-threaded, so CPU time is what compares with Triangle's figures.
constexpr auto now_ms = ccm::bench::process_cpu_ms;
using ccm::bench::median;

Run run(const ccm::Pslg& g, double angle, int repeats) {
    Run r;
    std::vector<double> cdt, total;
    for (int i = 0; i < repeats; ++i) {
        ccm::TriMesh mesh;
        ccm::TriangulateReport tr;
        const double t0 = now_ms();
        ccm::Status st = ccm::triangulate(g, {}, mesh, tr);
        const double t1 = now_ms();
        ccm::RefineReport rr;
        if (st && angle > 0) {
            ccm::RefineOptions ro;
            ro.min_angle_deg = angle;
            st = ccm::refine_delaunay(ro, mesh, rr);
        }
        const double t2 = now_ms();
        cdt.push_back(t1 - t0);
        total.push_back(t2 - t0);
        r.ok = r.ok && (st.ok() || st.code == ccm::StatusCode::budget_exhausted);
        r.triangles = mesh.triangles.size();
        r.vertices = mesh.vertices.size();
        r.below = rr.triangles_below_bound;
        r.below_unexplained = rr.triangles_below_bound_not_at_small_input_angle;
        r.min_angle = rr.min_angle_deg;
        r.crossings = tr.crossing_vertices;
        if (i == 0 && !ccm::validate_triangulation(mesh).ok()) r.ok = false;
    }
    r.cdt_ms = median(cdt);
    r.total_ms = median(total);
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string dir = argc > 1 ? argv[1] : std::string(CCM_SHARED_DIR) + "/reference/lsd16";
    const char* names[] = {"camera", "chelsea", "china", "china481", "coffee", "astronaut", "brick", "board",
                           "scenetext01", "scenetext02", "graffiti", "eveningglow", "aloe"};
    std::printf("## ccm tri on LSD 1.6 PSLGs (median of 5; CPU ms; total = triangulate + refine)\n\n");
    std::printf("| image | angle | segments | crossings | triangles | vertices | min angle | below bound (unexplained) | CDT ms | total ms | Triangle 1.6 triangles | Triangle ms | ratio |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const char* name : names) {
        ccm::Pslg g;
        int W = 0, H = 0;
        if (!lsd_pslg(dir, name, g, W, H)) {
            std::printf("| %s | (missing) |\n", name);
            continue;
        }
        for (double angle : {20.7, 30.0}) {
            const Run r = run(g, angle, 5);
            const Known* k = nullptr;
            for (const Known& kk : kTriangle)
                if (std::strcmp(kk.name, name) == 0 && kk.angle == angle) k = &kk;
            char known_t[32] = "", known_ms[32] = "", ratio[32] = "";
            if (k) {
                std::snprintf(known_t, sizeof known_t, "%ld", k->triangles);
                std::snprintf(known_ms, sizeof known_ms, "%.1f", k->ms);
                std::snprintf(ratio, sizeof ratio, "%.3f", double(r.triangles) / double(k->triangles));
            }
            std::printf("| %s | %.1f | %zu | %zu | %zu | %zu | %.2f | %zu (%zu) | %.2f | %.2f | %s | %s | %s |%s\n", name, angle,
                        g.segments.size(), r.crossings, r.triangles, r.vertices, r.min_angle, r.below, r.below_unexplained,
                        r.cdt_ms, r.total_ms, known_t, known_ms, ratio, r.ok ? "" : " INVALID");
            std::fflush(stdout);
        }
    }

    std::printf("\n## random PSLGs (uniform points in a square, 5%% of them joined by short segments; median of 3; CPU ms)\n\n");
    std::printf("| vertices | CDT triangles | CDT ms | CDT ns/triangle | refined (20°) triangles | refine total ms | ns/triangle |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (std::size_t n : {std::size_t{1000}, std::size_t{10000}, std::size_t{100000}, std::size_t{1000000}}) {
        ccm::Pslg g;
        ccm::testing::SplitMix64 rng{12345};
        const double side = std::sqrt(double(n)) * 10;
        for (std::size_t i = 0; i < n; ++i) g.vertices.push_back({rng.uniform() * side, rng.uniform() * side});
        for (std::size_t i = 0; i + 1 < n; i += 20) {
            // Join vertex i to a nearby point (a short segment that may cross others).
            const ccm::Vec2 p = g.vertices[i];
            g.vertices.push_back({std::min(side, p.x + 5.0), std::min(side, p.y + 3.0)});
            g.segments.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(g.vertices.size() - 1)});
        }
        const int reps = n >= 1000000 ? 1 : 3;
        const Run c = run(g, 0, reps);
        const Run r = run(g, 20, reps);
        std::printf("| %zu | %zu | %.1f | %.0f | %zu | %.1f | %.0f |%s\n", g.vertices.size(), c.triangles, c.cdt_ms,
                    1e6 * c.cdt_ms / double(c.triangles), r.triangles, r.total_ms, 1e6 * r.total_ms / double(r.triangles),
                    c.ok && r.ok ? "" : " INVALID");
        std::fflush(stdout);
    }
    return 0;
}
