// tests/bench/bench_lsd.cpp — speed, memory and agreement of ccm's LSD against LSD 1.6 on the
// reference photos (issue 3). For each NAME.pgm with a NAME.lsd.txt (LSD 1.6, default options)
// in the directory: size, segments (ours / reference), median detection time over repeats (one
// thread, workspace reused, image already in memory), ms per megapixel, the share of reference
// segments we match with both endpoints within 0.5 px (and the converse), the count difference,
// (also the minimum and the median thread CPU time: on a shared machine those are steadier;
// and the CPU time of the first, cold call on a fresh workspace),
// and the scratch memory per megapixel of input (LsdWorkspace::peak_bytes of the call).
//
// usage: bench_lsd [DIR] [--repeats N]     (DIR defaults to CCM_SHARED_DIR/reference/lsd16)
// Build with -O3 -DNDEBUG for figures worth quoting.
//
// SPDX-License-Identifier: MIT
#include "bench/bench_support.hpp"
#include "ccm/lsd.hpp"
#include "support/lsd_reference.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#ifndef CCM_SHARED_DIR
#define CCM_SHARED_DIR "../shared"
#endif

using ccm::bench::thread_cpu_ms;
using ccm::bench::vm_hwm_kib;

int main(int argc, char** argv) {
    std::string dir = std::string(CCM_SHARED_DIR) + "/reference/lsd16";
    int repeats = 0;  // 0: adaptive (at least 3 runs, about 1 s per image)
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) {
            repeats = std::max(1, std::atoi(argv[++i]));
        } else {
            dir = argv[i];
        }
    }
    std::vector<std::string> entries, names;
    ccm::bench::list_dir(dir, entries);
    for (const std::string& n : entries)
        if (n.size() > 4 && ccm::bench::ends_with(n, ".pgm")) names.push_back(n.substr(0, n.size() - 4));
    std::sort(names.begin(), names.end());
    if (names.empty()) {
        std::fprintf(stderr, "bench_lsd: no .pgm files in %s\n", dir.c_str());
        return 1;
    }

    std::printf(
        "| image | size | segments | LSD 1.6 | ref matched | ours matched | count diff | "
        "median ms | min ms | CPU ms | cold CPU ms | ms/MP | scratch MB/MP |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    std::vector<double> per_mp, cpu_per_mp;
    bool all_pass = true;
    for (const std::string& name : names) {
        ccm::test_support::GrayPgm img;
        std::vector<ccm::Segment> ref;
        if (!ccm::test_support::read_pgm(dir + "/" + name + ".pgm", img)) {
            std::fprintf(stderr, "bench_lsd: cannot read %s.pgm\n", name.c_str());
            continue;
        }
        const bool has_ref = ccm::test_support::read_lsd_txt(dir + "/" + name + ".lsd.txt", ref);
        ccm::LsdOptions opt;
        ccm::LsdWorkspace ws;
        std::vector<ccm::Segment> segs;
        std::vector<double> times, cpu_times;
        double spent = 0.0;
        for (int r = 0; repeats ? r < repeats : (r < 3 || (spent < 1000.0 && r < 50)); ++r) {
            const double c0 = thread_cpu_ms();
            const auto t0 = std::chrono::steady_clock::now();
            const ccm::Status st = ccm::detect_segments(img.view(), opt, segs, ws);
            const auto t1 = std::chrono::steady_clock::now();
            cpu_times.push_back(thread_cpu_ms() - c0);
            if (!st.ok()) {
                std::fprintf(stderr, "bench_lsd: %s: %s\n", name.c_str(), st.message.c_str());
                return 1;
            }
            const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
            times.push_back(ms);
            spent += ms;
        }
        // The first call runs on a fresh workspace: it pays for touching new memory (page
        // faults), as a one-shot program such as `ccm lsd` does.
        const double cold_cpu = cpu_times.front();
        std::sort(times.begin(), times.end());
        std::sort(cpu_times.begin(), cpu_times.end());
        const double cpu = cpu_times[cpu_times.size() / 2];
        const double med = times[times.size() / 2];
        const double mp = img.width * static_cast<double>(img.height) / 1e6;
        per_mp.push_back(med / mp);
        cpu_per_mp.push_back(cpu / mp);
        const double bytes_mp = static_cast<double>(ws.peak_bytes()) / mp / 1e6;
        if (has_ref) {
            const double fr = ccm::test_support::matched_fraction(ref, segs, 0.5);
            const double fo = ccm::test_support::matched_fraction(segs, ref, 0.5);
            const double diff = 100.0 * (static_cast<double>(segs.size()) - ref.size()) /
                                static_cast<double>(std::max<std::size_t>(ref.size(), 1));
            if (fr < 0.98 || diff > 2.0 || diff < -2.0) all_pass = false;
            std::printf(
                "| %s | %dx%d | %zu | %zu | %.2f%% | %.2f%% | %+.2f%% | %.2f | %.2f | %.2f | %.2f "
                "| %.1f | %.1f |\n",
                name.c_str(), img.width, img.height, segs.size(), ref.size(), 100.0 * fr,
                100.0 * fo, diff, med, times.front(), cpu, cold_cpu, med / mp, bytes_mp);
        } else {
            std::printf(
                "| %s | %dx%d | %zu | - | - | - | - | %.2f | %.2f | %.2f | %.2f | %.1f | %.1f |\n",
                name.c_str(), img.width, img.height, segs.size(), med, times.front(), cpu, cold_cpu,
                med / mp, bytes_mp);
        }
        std::fflush(stdout);
    }
    std::sort(per_mp.begin(), per_mp.end());
    std::sort(cpu_per_mp.begin(), cpu_per_mp.end());
    std::printf("\nmedian over %zu images: %.1f ms/MP wall, %.1f ms/MP thread CPU (LSD 1.6: 110, "
                "goal <= 55); agreement goal (>= 98%% matched, count within 2%%) %s on every "
                "image; process VmHWM %ld KiB\n",
                per_mp.size(), per_mp[per_mp.size() / 2], cpu_per_mp[cpu_per_mp.size() / 2],
                all_pass ? "met" : "NOT met", vm_hwm_kib());
    return 0;
}
