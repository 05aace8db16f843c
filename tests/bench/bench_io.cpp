// tests/bench/bench_io.cpp — image I/O figures: decode time (stb_image), PNG encode time of our
// encoder (median of repeats) and its speed in MB/s of raw samples, PNG size against raw samples
// and against the original file, and PGM encode time. Times are CPU time of the thread (the
// machine may be shared), so with one thread MB/s is what one core does; with --threads N the
// PNG encoder runs on N threads and its time is wall time (medians either way).
// With --mesh MESH.off (e.g. the .off of a `ccm run`) it also times render_svg on that mesh
// (gray colours from the face index) and prints the SVG's MB/s of text.
// Usage: bench_io [--level L] [--threads N] [--mesh MESH.off] [FILE ...] (default level: kDefaultPngLevel; default files:
// CCM_SHARED_DIR/images, the photos camera.png, chelsea.png, coffee.png, graffiti.png,
// eveningglow.jpg; give the PNGs of a `ccm run` to measure what it writes). Prints a Markdown
// table. Build with -O3 -DNDEBUG for figures worth quoting.
// SPDX-License-Identifier: MIT
#include "bench/bench_support.hpp"
#include "ccm/io.hpp"
#include "ccm/mesh_io.hpp"
#include "ccm/render.hpp"

#include <algorithm>
#include <cmath>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::vector<std::string> files;
    int level = ccm::kDefaultPngLevel, threads = 1;
    std::string mesh_path;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--level" && i + 1 < argc) level = std::atoi(argv[++i]);
        else if (std::string(argv[i]) == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
        else if (std::string(argv[i]) == "--mesh" && i + 1 < argc) mesh_path = argv[++i];
        else files.emplace_back(argv[i]);
    }
    if (!mesh_path.empty()) {
        ccm::PolygonMesh mesh;
        std::string text;
        ccm::Status s = ccm::load_off(mesh_path, mesh);
        if (!s) {
            std::fprintf(stderr, "%s\n", s.message.c_str());
            return 1;
        }
        double w = 1, h = 1;  // the image's size: the mesh tiles it from (0, 0)
        for (const ccm::Vec2& v : mesh.vertices) {
            w = std::max(w, v.x);
            h = std::max(h, v.y);
        }
        std::vector<double> colors(mesh.faces.size());
        for (std::size_t f = 0; f < colors.size(); ++f) colors[f] = static_cast<double>((f * 37) % 256);
        const double ms = ccm::bench::median_thread_cpu_ms(5, [&] {
            s = ccm::render_svg(mesh, static_cast<std::int32_t>(std::ceil(w)), static_cast<std::int32_t>(std::ceil(h)),
                                colors, 1, ccm::SvgOptions{}, text);
        });
        if (!s) {
            std::fprintf(stderr, "%s\n", s.message.c_str());
            return 1;
        }
        std::printf("SVG of %s: %zu faces, %zu bytes in %.1f ms (thread CPU): %.1f MB/s\n\n",
                    ccm::bench::base_name(mesh_path).c_str(), mesh.faces.size(), text.size(), ms,
                    static_cast<double>(text.size()) / 1e3 / ms);
        if (files.empty()) return 0;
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
    std::printf("PNG level %d, %d thread%s, PNG encode in %s\n\n", level, threads, threads == 1 ? "" : "s",
                threads == 1 ? "thread CPU time" : "wall time");
    std::printf("| image | size | decode ms | PNG encode ms | MB/s | raw bytes | PNG bytes | PNG/raw | PNG/original | PGM/PPM encode ms |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    double all_raw = 0, all_ms = 0, all_png = 0;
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
        ccm::PngOptions png_options;
        png_options.level = level;
        png_options.threads = threads;
        const auto encode_once = [&] { (void)ccm::encode_png(img.view(), png_options, png); };
        const double encode = threads == 1 ? ccm::bench::median_thread_cpu_ms(repeats, encode_once)
                                           : ccm::bench::median_wall_ms(repeats, encode_once);
        const double pnm_ms = ccm::bench::median_thread_cpu_ms(repeats, [&] { (void)ccm::encode_pnm(img.view(), pnm); });
        ccm::Image back;
        const bool exact = ccm::load_image_from_memory(png.data(), png.size(), back).ok() && back.bytes == img.bytes;
        const double raw = static_cast<double>(img.bytes.size());
        std::printf("| %s%s | %dx%dx%d | %.1f | %.1f | %.1f | %zu | %zu | %.3f | %.3f | %.1f |\n", ccm::bench::base_name(path).c_str(),
                    exact ? "" : " (ROUND TRIP FAILED)", img.width, img.height, img.channels, decode, encode,
                    raw / 1e6 / (encode / 1e3), img.bytes.size(), png.size(), static_cast<double>(png.size()) / raw,
                    static_cast<double>(png.size()) / static_cast<double>(file.size()), pnm_ms);
        all_raw += raw;
        all_ms += encode;
        all_png += static_cast<double>(png.size());
    }
    if (files.size() > 1)
        std::printf("| all | | | %.1f | %.1f | %.0f | %.0f | %.3f | | |\n", all_ms, all_raw / 1e6 / (all_ms / 1e3), all_raw,
                    all_png, all_png / all_raw);
    return 0;
}
