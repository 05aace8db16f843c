// tests/bench/bench_io.cpp — image I/O figures: decode time (stb_image), PNG encode time of our
// encoder (median of repeats) and its speed in MB/s of raw samples, PNG size against raw samples
// and against the original file, and PGM encode time. Times are CPU time of the thread (the
// machine may be shared; the encoder is single-threaded), so MB/s is what one core does.
// Usage: bench_io [--level L] [FILE ...] (default level: kDefaultPngLevel; default files:
// CCM_SHARED_DIR/images, the photos camera.png, chelsea.png, coffee.png, graffiti.png,
// eveningglow.jpg; give the PNGs of a `ccm run` to measure what it writes). Prints a Markdown
// table. Build with -O3 -DNDEBUG for figures worth quoting.
// SPDX-License-Identifier: MIT
#include "bench/bench_support.hpp"
#include "ccm/io.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::vector<std::string> files;
    int level = ccm::kDefaultPngLevel;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--level" && i + 1 < argc) level = std::atoi(argv[++i]);
        else files.emplace_back(argv[i]);
    }
    if (files.empty()) {
#ifdef CCM_SHARED_DIR
        const std::string dir = std::string(CCM_SHARED_DIR) + "/images/";
#else
        const std::string dir = "../shared/images/";
#endif
        for (const char* name : {"camera.png", "chelsea.png", "coffee.png", "graffiti.png", "eveningglow.jpg"})
            files.push_back(dir + name);
    }
    std::printf("PNG level %d, thread CPU time\n\n", level);
    std::printf("| image | size | decode ms | PNG encode ms | MB/s | raw bytes | PNG bytes | PNG/raw | PNG/original | PGM/PPM encode ms |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const std::string& path : files) {
        std::vector<std::uint8_t> file;
        ccm::Status s = ccm::read_file(path, file);
        if (!s) {
            std::fprintf(stderr, "%s\n", s.message.c_str());
            continue;
        }
        ccm::Image img;
        const int repeats = file.size() > 400000 ? 3 : 7;
        const double decode = ccm::bench::median_thread_cpu_ms(repeats, [&] { s = ccm::load_image_from_memory(file.data(), file.size(), img); });
        if (!s) {
            std::fprintf(stderr, "%s\n", s.message.c_str());
            continue;
        }
        std::vector<std::uint8_t> png, pnm;
        const double encode = ccm::bench::median_thread_cpu_ms(repeats, [&] { (void)ccm::encode_png(img.view(), level, png); });
        const double pnm_ms = ccm::bench::median_thread_cpu_ms(repeats, [&] { (void)ccm::encode_pnm(img.view(), pnm); });
        ccm::Image back;
        const bool exact = ccm::load_image_from_memory(png.data(), png.size(), back).ok() && back.bytes == img.bytes;
        const double raw = static_cast<double>(img.bytes.size());
        std::printf("| %s%s | %dx%dx%d | %.1f | %.1f | %.1f | %zu | %zu | %.3f | %.3f | %.1f |\n", ccm::bench::base_name(path).c_str(),
                    exact ? "" : " (ROUND TRIP FAILED)", img.width, img.height, img.channels, decode, encode,
                    raw / 1e6 / (encode / 1e3), img.bytes.size(), png.size(), static_cast<double>(png.size()) / raw,
                    static_cast<double>(png.size()) / static_cast<double>(file.size()), pnm_ms);
    }
    return 0;
}
