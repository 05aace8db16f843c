// tests/test_pipeline.cpp — the whole pipeline (ccm/pipeline.hpp) and `ccm run`: known answers on
// synthetic images, the guarantees on seeded noise, determinism, hostile input.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/detail/parallel.hpp"
#include "ccm/io.hpp"
#include "ccm/lsd.hpp"
#include "ccm/pipeline.hpp"
#include "cli/sanitized.hpp"
#include "support/rng.hpp"
#include "support/run_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>
#include <string>
#include <thread>
#include <vector>

namespace {

using ccm::testing::SplitMix64;

ccm::Image gray_image(int w, int h, std::uint8_t value) {
    ccm::Image img;
    REQUIRE(img.resize(w, h, 1, ccm::SampleType::u8).ok());
    for (auto& b : img.bytes) b = value;
    return img;
}

void fill_rect(ccm::Image& img, int x0, int y0, int x1, int y1, std::uint8_t v) {
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) img.bytes[static_cast<std::size_t>(y) * img.width + x] = v;
    }
}

double dist_to_segment(ccm::Vec2 p, ccm::Vec2 a, ccm::Vec2 b) {
    const ccm::Vec2 d = b - a;
    double t = ccm::dot(p - a, d) / ccm::dot(d, d);
    t = std::max(0.0, std::min(1.0, t));
    const ccm::Vec2 q = a + t * d - p;
    return std::sqrt(ccm::dot(q, q));
}

// Largest distance from points sampled along a-b to the nearest mesh edge.
double max_distance_to_mesh(const ccm::PolygonMesh& m, ccm::Vec2 a, ccm::Vec2 b) {
    double worst = 0.0;
    for (int k = 0; k <= 20; ++k) {
        const ccm::Vec2 p = a + (k / 20.0) * (b - a);
        double best = 1e300;
        for (const auto& f : m.faces) {
            for (std::size_t i = 0; i < f.size(); ++i)
                best = std::min(best, dist_to_segment(p, m.vertices[f[i]], m.vertices[f[(i + 1) % f.size()]]));
        }
        worst = std::max(worst, best);
    }
    return worst;
}

// Options with the guarantees checked (validation is off by default in release builds).
ccm::PipelineOptions checked() {
    ccm::PipelineOptions opt;
    opt.validate = true;
    return opt;
}

}  // namespace

TEST_CASE("pipeline: two rectangles give a handful of faces along their edges", "[pipeline]") {
    ccm::Image img = gray_image(96, 64, 40);
    fill_rect(img, 10, 8, 50, 40, 200);
    fill_rect(img, 60, 20, 88, 56, 120);
    ccm::PipelineResult r;
    const ccm::Status st = ccm::run_pipeline(img.view(), checked(), r);
    INFO(st.message);
    REQUIRE(st.ok());
    CHECK(r.validation.ok());
    CHECK(r.segments.size() >= 8);
    CHECK(r.polygons.faces.size() >= 3);
    CHECK(r.polygons.faces.size() <= 60);
    CHECK(r.min_angle_deg >= std::min(20.0, r.refine_report.min_angle_deg) - 1e-9);
    // Every side of both rectangles lies within Min Distance of a mesh edge.
    const double rects[2][4] = {{10, 8, 50, 40}, {60, 20, 88, 56}};
    for (const auto& q : rects) {
        const ccm::Vec2 c[4] = {{q[0], q[1]}, {q[2], q[1]}, {q[2], q[3]}, {q[0], q[3]}};
        for (int i = 0; i < 4; ++i) CHECK(max_distance_to_mesh(r.polygons, c[i], c[(i + 1) % 4]) <= 3.0);
    }
    CHECK(r.nrms < 5.0);
    CHECK(r.nrms_rgb < 0);
    CHECK(r.time_ms.total >= 0);
}

TEST_CASE("pipeline: a flat image gives the minimal mesh of the rectangle", "[pipeline]") {
    for (const auto& wh : {std::pair<int, int>{40, 30}, std::pair<int, int>{1, 1}, std::pair<int, int>{1, 7}}) {
        ccm::Image img = gray_image(wh.first, wh.second, 128);
        ccm::PipelineResult r;
        const ccm::Status st = ccm::run_pipeline(img.view(), checked(), r);
        INFO(wh.first << "x" << wh.second << ": " << st.message);
        REQUIRE(st.ok());
        CHECK(r.segments.empty());
        CHECK(r.polygons.faces.size() == 1);
        CHECK(r.polygons.vertices.size() == 4);
        CHECK(r.validation.ok());
        CHECK(r.nrms == Approx(0.0).margin(1e-9));
        REQUIRE(r.fit.colors.size() == 1);
        CHECK(r.fit.colors[0] == Approx(128.0));
    }
}

TEST_CASE("pipeline: bit-identical on two runs, colour input", "[pipeline]") {
    ccm::Image img;
    REQUIRE(img.resize(80, 60, 3, ccm::SampleType::u8).ok());
    for (int y = 0; y < 60; ++y) {
        for (int x = 0; x < 80; ++x) {
            std::uint8_t* p = &img.bytes[(static_cast<std::size_t>(y) * 80 + x) * 3];
            const bool in_a = (x - 30) * (x - 30) + (y - 28) * (y - 28) < 300;
            const bool in_b = x > 45 && y > 10 && x < 75 && y < 50 && x + y < 100;
            p[0] = in_a ? 220 : 30;
            p[1] = in_b ? 200 : 60;
            p[2] = static_cast<std::uint8_t>(x * 3);
        }
    }
    ccm::PipelineResult a, b;
    REQUIRE(ccm::run_pipeline(img.view(), checked(), a).ok());
    REQUIRE(ccm::run_pipeline(img.view(), checked(), b).ok());
    CHECK(a.validation.ok());
    REQUIRE(a.polygons.vertices.size() == b.polygons.vertices.size());
    for (std::size_t i = 0; i < a.polygons.vertices.size(); ++i) CHECK(a.polygons.vertices[i] == b.polygons.vertices[i]);
    CHECK(a.polygons.faces == b.polygons.faces);
    CHECK(a.fit.colors == b.fit.colors);
    CHECK(a.nrms == b.nrms);
    CHECK(a.fit.channels == 3);
    CHECK(a.nrms_rgb >= 0);
    CHECK(a.nrms > 0);
    // The colour image goes to LSD as it is and the pipeline makes its gray after LSD: the
    // segments are those of LSD on the gray image, and the mesh and gray nRMS those of a run on
    // the gray image (8-bit and 16-bit samples).
    for (const ccm::SampleType type : {ccm::SampleType::u8, ccm::SampleType::u16}) {
        ccm::Image colour;
        if (type == ccm::SampleType::u8) {
            colour = img;
        } else {
            REQUIRE(colour.resize(80, 60, 3, ccm::SampleType::u16).ok());
            for (std::size_t i = 0; i < img.bytes.size(); ++i) colour.u16_data()[i] = static_cast<std::uint16_t>(img.bytes[i] * 257);
        }
        ccm::Image gray;
        REQUIRE(ccm::to_gray(colour.view(), gray).ok());
        std::vector<ccm::Segment> segments;
        REQUIRE(ccm::detect_segments(gray.view(), ccm::LsdOptions{}, segments).ok());
        ccm::PipelineResult from_colour, from_gray;
        REQUIRE(ccm::run_pipeline(colour.view(), checked(), from_colour).ok());
        REQUIRE(ccm::run_pipeline(gray.view(), checked(), from_gray).ok());
        REQUIRE(from_colour.segments.size() == segments.size());
        for (std::size_t i = 0; i < segments.size(); ++i) {
            CHECK(from_colour.segments[i].a == segments[i].a);
            CHECK(from_colour.segments[i].b == segments[i].b);
        }
        CHECK(from_colour.polygons.faces == from_gray.polygons.faces);
        CHECK(from_colour.nrms == from_gray.nrms);
    }
}

TEST_CASE("pipeline: without keep_triangles the triangulation is released, its count kept, the rest the same",
          "[pipeline]") {
    ccm::Image img;
    REQUIRE(img.resize(90, 70, 1, ccm::SampleType::u8).ok());
    for (int y = 0; y < 70; ++y)
        for (int x = 0; x < 90; ++x)
            img.bytes[static_cast<std::size_t>(y) * 90 + x] =
                static_cast<std::uint8_t>((x - 40) * (x - 40) + (y - 30) * (y - 30) < 500 ? 210 : 40 + x);
    for (const ccm::MergeObjective objective : {ccm::MergeObjective::faithful, ccm::MergeObjective::error}) {
        ccm::PipelineOptions kept = checked();
        kept.objective = objective;
        ccm::PipelineOptions released = kept;
        released.keep_triangles = false;
        ccm::PipelineResult a, b;
        REQUIRE(ccm::run_pipeline(img.view(), kept, a).ok());
        REQUIRE(ccm::run_pipeline(img.view(), released, b).ok());
        CHECK(a.triangle_count == a.triangles.triangles.size());
        CHECK(a.triangle_count > 20);
        CHECK(b.triangle_count == a.triangle_count);
        CHECK(b.triangles.triangles.empty());
        CHECK(b.triangles.vertices.empty());
        CHECK(b.polygons.faces == a.polygons.faces);
        REQUIRE(b.polygons.vertices.size() == a.polygons.vertices.size());
        for (std::size_t i = 0; i < a.polygons.vertices.size(); ++i) CHECK(b.polygons.vertices[i] == a.polygons.vertices[i]);
        CHECK(b.fit.colors == a.fit.colors);
        CHECK(b.nrms == a.nrms);
    }
}

// The pipeline builds G without measuring each segment's distance to it (PipelineOptions::pslg):
// asked for, the distances are there, one per segment and within epsilon, and G and the mesh
// are the same.
TEST_CASE("pipeline: the distances to G only when asked for, the mesh the same", "[pipeline]") {
    ccm::Image img = gray_image(120, 90, 30);
    fill_rect(img, 10, 12, 70, 60, 200);
    fill_rect(img, 50, 30, 110, 80, 120);
    ccm::PipelineOptions plain = checked();
    ccm::PipelineOptions measured = plain;
    CHECK_FALSE(plain.pslg.report_distances);
    measured.pslg.report_distances = true;
    ccm::PipelineResult a, b;
    REQUIRE(ccm::run_pipeline(img.view(), plain, a).ok());
    REQUIRE(ccm::run_pipeline(img.view(), measured, b).ok());
    CHECK(a.pslg_report.max_distance_px.empty());
    REQUIRE(a.segments.size() >= 4);
    REQUIRE(b.pslg_report.max_distance_px.size() == b.segments.size());
    for (double d : b.pslg_report.max_distance_px) CHECK(d <= measured.pslg.min_distance_px + 1e-6);
    CHECK(b.graph.vertices == a.graph.vertices);
    CHECK(b.graph.segments == a.graph.segments);
    CHECK(b.polygons.faces == a.polygons.faces);
    REQUIRE(b.polygons.vertices.size() == a.polygons.vertices.size());
    for (std::size_t i = 0; i < a.polygons.vertices.size(); ++i) CHECK(b.polygons.vertices[i] == a.polygons.vertices[i]);
    CHECK(b.nrms == a.nrms);
}

TEST_CASE("pipeline: seeded noise stays within limits and keeps the guarantees", "[pipeline]") {
    SplitMix64 rng{12345};
    ccm::Image img = gray_image(160, 120, 0);
    for (auto& v : img.bytes) v = static_cast<std::uint8_t>(rng.next() >> 56);
    ccm::PipelineResult r;
    const ccm::Status st = ccm::run_pipeline(img.view(), checked(), r);
    INFO(st.message);
    REQUIRE(st.ok());
    CHECK(r.validation.ok());
    CHECK(r.polygons.faces.size() >= 1);

    // Noise with structure: many short segments (random bars).
    ccm::Image bars = gray_image(200, 200, 128);
    for (int k = 0; k < 400; ++k) {
        const int x = static_cast<int>(rng.next() % 190), y = static_cast<int>(rng.next() % 190);
        const bool horizontal = rng.next() & 1;
        fill_rect(bars, x, y, x + (horizontal ? 10 : 2), y + (horizontal ? 2 : 10),
                  static_cast<std::uint8_t>(rng.next() >> 56));
    }
    REQUIRE(ccm::run_pipeline(bars.view(), checked(), r).ok());
    CHECK(r.validation.ok());
    CHECK(r.segments.size() > 50);

    // More segments than the limits allow: a clear error naming the stage, no partial result.
    ccm::PipelineOptions tight = checked();
    tight.limits.max_segments = 10;
    const ccm::Status lim = ccm::run_pipeline(bars.view(), tight, r);
    INFO(lim.message);
    // LSD stops at the limit (budget_exhausted), or a later stage refuses the input.
    CHECK((lim.code == ccm::StatusCode::limit_exceeded || lim.code == ccm::StatusCode::budget_exhausted));
    CHECK((lim.message.find("pslg") != std::string::npos || lim.message.find("lsd") != std::string::npos));
}

TEST_CASE("pipeline: hostile input is an error, not a crash", "[pipeline]") {
    ccm::PipelineResult r;
    ccm::ImageView empty;
    CHECK(ccm::run_pipeline(empty, {}, r).code == ccm::StatusCode::invalid_argument);
    std::vector<float> f(16, 1.0f);
    f[5] = std::nanf("");
    CHECK_FALSE(ccm::run_pipeline(ccm::make_view_f32(f.data(), 4, 4, 1), {}, r).ok());
    ccm::Image img = gray_image(20, 20, 10);
    ccm::PipelineOptions opt;
    opt.merge.perturb_distance_px = -1;
    CHECK(ccm::run_pipeline(img.view(), opt, r).code == ccm::StatusCode::invalid_argument);
    opt = {};
    opt.limits.max_pixels = 100;
    CHECK(ccm::run_pipeline(img.view(), opt, r).code == ccm::StatusCode::limit_exceeded);
}

TEST_CASE("pipeline: merging can stop at a target face count", "[pipeline]") {
    ccm::Image img = gray_image(96, 64, 40);
    fill_rect(img, 10, 8, 50, 40, 200);
    fill_rect(img, 60, 20, 88, 56, 120);
    ccm::PipelineResult full;
    REQUIRE(ccm::run_pipeline(img.view(), checked(), full).ok());
    ccm::PipelineOptions opt = checked();
    opt.merge.target_faces = full.polygons.faces.size() + 5;
    ccm::PipelineResult r;
    REQUIRE(ccm::run_pipeline(img.view(), opt, r).ok());
    CHECK(r.polygons.faces.size() == opt.merge.target_faces);
    CHECK(r.validation.ok());
    CHECK(r.nrms <= full.nrms + 1e-9);
}

#ifdef CCM_EXE
TEST_CASE("ccm run: a directory with a broken file", "[pipeline]") {
    const std::string dir = ccm_test::make_temp_dir("run");
    const std::string out = dir + "/out/batch";  // does not exist yet: ccm run creates it
    ccm::Image a = gray_image(48, 32, 30);
    fill_rect(a, 8, 8, 30, 24, 220);
    REQUIRE(ccm::write_image(a.view(), dir + "/a.png").ok());
    REQUIRE(ccm::write_image(gray_image(16, 16, 90).view(), dir + "/c.pgm").ok());
    REQUIRE(ccm::write_file(dir + "/b.png", std::string("\x89PNG\r\n\x1a\n this is not a png")).ok());
    const std::string cmd = std::string("'") + CCM_EXE + "' run '" + dir + "' -o '" + out + "' -Q --validate --csv '" +
                            out + "/rows.csv' 2> '" + dir + "/stderr.txt'";
    const int rc = std::system(cmd.c_str());
    CHECK(WIFEXITED(rc));
    CHECK(WEXITSTATUS(rc) == 1);
    std::vector<std::uint8_t> bytes;
    CHECK(ccm::read_file(out + "/a.off", bytes).ok());
    CHECK(ccm::read_file(out + "/a.json", bytes).ok());
    CHECK(ccm::read_file(out + "/a-overlay.png", bytes).ok());
    CHECK(ccm::read_file(out + "/c.png", bytes).ok());
    CHECK_FALSE(ccm::read_file(out + "/b.off", bytes).ok());
    REQUIRE(ccm::read_file(dir + "/stderr.txt", bytes).ok());
    const std::string err(bytes.begin(), bytes.end());
    CHECK(err.find("b.png") != std::string::npos);
    CHECK(err.find("b.png: " + dir) == std::string::npos);  // the file is named once, not twice
    REQUIRE(ccm::read_file(out + "/rows.csv", bytes).ok());
    const std::string csv(bytes.begin(), bytes.end());
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 4);  // header + 3 rows
    REQUIRE(ccm::read_file(out + "/a.json", bytes).ok());
    const std::string json(bytes.begin(), bytes.end());
    for (const char* key : {"\"width\"", "\"height\"", "\"segments\"", "\"graph_edges\"", "\"triangles\"",
                            "\"faces\"", "\"min_angle_deg\"", "\"nrms\"", "\"nrms_rgb\"", "\"time_ms\"",
                            "\"lsd\"", "\"pslg\"", "\"triangulate\"", "\"merge\"", "\"colors\"", "\"total\""})
        CHECK(json.find(key) != std::string::npos);
    // A single image, and a usage error.
    CHECK(std::system((std::string("'") + CCM_EXE + "' run '" + dir + "/a.png' -o '" + out +
                       "/single' -Q --scale 2 --faces 3 --min-angle 15").c_str()) == 0);
    CHECK(ccm::read_file(out + "/single.png", bytes).ok());
    // A prefix in a directory that does not exist yet: created, like mkdir -p.
    CHECK(std::system((std::string("'") + CCM_EXE + "' run '" + dir + "/c.pgm' -o '" + dir +
                       "/new/deeper/c' -Q --no-images").c_str()) == 0);
    CHECK(ccm::read_file(dir + "/new/deeper/c.off", bytes).ok());
    const int bad = std::system((std::string("'") + CCM_EXE + "' run --bogus 2>/dev/null").c_str());
    CHECK(WEXITSTATUS(bad) == 2);
    std::system(("rm -rf '" + dir + "'").c_str());
}

TEST_CASE("ccm run: the same output bytes on 1, 2 and 3 threads (the overlay drawn beside the colours)",
          "[pipeline][threads]") {
    // On two threads or more `ccm run` draws the overlay on a thread of its own while the
    // colours are fitted (a small photo); on one thread everything runs in order. A gray photo and
    // a colour picture, small enough for the overlay to go beside the colours.
    const std::string dir = ccm_test::make_temp_dir("beside");
    ccm::Image colour;
    REQUIRE(colour.resize(97, 70, 3, ccm::SampleType::u8).ok());
    for (int y = 0; y < colour.height; ++y)
        for (int x = 0; x < colour.width; ++x)
            for (int c = 0; c < 3; ++c)
                colour.bytes[(static_cast<std::size_t>(y) * colour.width + x) * 3 + c] = static_cast<std::uint8_t>(
                    (x - 2 * y > 10 * c ? 200 : 40) + ((x * 7 + y * 3 + c) % 13));
    REQUIRE(ccm::write_image(colour.view(), dir + "/colour.png").ok());
    for (const std::string& input : {std::string(CCM_SOURCE_DIR) + "/examples/data/camera.png", dir + "/colour.png"}) {
        std::vector<std::uint8_t> first[4];
        for (const int threads : {1, 2, 3}) {
            const std::string out = dir + "/t" + std::to_string(threads);
            const std::string cmd = std::string("'") + CCM_EXE + "' run '" + input + "' -o '" + out + "' -Q --threads " +
                                    std::to_string(threads);
            REQUIRE(std::system(cmd.c_str()) == 0);
            const char* const suffixes[4] = {".off", ".svg", ".png", "-overlay.png"};
            for (int k = 0; k < 4; ++k) {
                std::vector<std::uint8_t> bytes;
                REQUIRE(ccm::read_file(out + suffixes[k], bytes).ok());
                CHECK(bytes.size() > 100);
                INFO(input << suffixes[k] << " on " << threads << " threads");
                if (threads == 1) first[k] = bytes;
                else CHECK(bytes == first[k]);
            }
        }
    }
    std::system(("rm -rf '" + dir + "'").c_str());
}

// Where the system cannot start a thread, `ccm run` runs on the threads it has: LSD validates on
// the calling thread, the overlay is drawn after the colours instead of beside them, and --jobs
// runs the images one after the other, with the bytes of a run on one thread. (It used to end
// with an uncaught std::system_error.) The limits that make every thread fail: glibc gives a
// new thread a stack of the process's stack limit (RLIMIT_STACK, read when the process starts),
// here 2 GB, more than the whole address space allowed (1 GB), while the main thread's stack
// only grows as it is used. The probe below checks that premise in a process of its own.
// Not in sanitizer builds (their runtimes reserve far more address space than the limit), not
// without exceptions (there std::thread cannot report a thread that fails to start). Tagged
// [cli], not [pipeline]: these test the process under the system's limits, which an emulator
// does not reproduce (qemu-user, where .ci/fp-portability runs [pipeline], maps address space
// of its own and runs the binaries through a wrapper).
#if defined(__cpp_exceptions) && !defined(CCM_SANITIZED) && defined(__linux__) && defined(__GLIBC__)
TEST_CASE("probe: a thread starts except under the no-thread limits", "[cli][threads]") {
    // CCM_NO_THREAD_LIMITS is set by the test below when it runs this one under the limits.
    const bool limited = std::getenv("CCM_NO_THREAD_LIMITS") != nullptr;
    std::thread thread;
    CHECK(ccm::detail::try_start_thread(thread, [] {}) == !limited);
    if (thread.joinable()) thread.join();
}

TEST_CASE("ccm run: where no thread can be started, the same bytes as on one thread", "[cli][threads]") {
    using ccm_test::run_command;
    using ccm_test::shell_quote;
    const std::string limited = "ulimit -s 2000000 && ulimit -v 1000000 && exec ";
    const auto under_limits = [&](const std::string& command) {
        return run_command("sh -c " + shell_quote(limited + command), true);
    };
    // This test binary, on the probe alone.
    const std::string tests = std::filesystem::read_symlink("/proc/self/exe").string();
    REQUIRE(under_limits("env CCM_NO_THREAD_LIMITS=1 " + shell_quote(tests) +
                         " 'probe: a thread starts except under the no-thread limits'")
                .exit_code == 0);
    const std::string dir = ccm_test::make_temp_dir("no_threads");
    const std::string in = dir + "/in";
    std::filesystem::create_directories(in);
    std::filesystem::copy_file(std::string(CCM_SOURCE_DIR) + "/examples/data/camera.png", in + "/camera.png");
    ccm::Image small = gray_image(70, 50, 30);
    fill_rect(small, 10, 8, 50, 40, 210);
    REQUIRE(ccm::write_image(small.view(), in + "/small.pgm").ok());
    const std::string exe = shell_quote(CCM_EXE);
    // One thread, as the yardstick; then two threads and two jobs where none starts: a directory
    // (LSD's threads, --jobs) and a single photo (the overlay's thread).
    REQUIRE(run_command(exe + " run " + shell_quote(in) + " -o " + shell_quote(dir + "/one") + " -Q --threads 1")
                .exit_code == 0);
    const auto many = under_limits(exe + " run " + shell_quote(in) + " -o " + shell_quote(dir + "/many") +
                                   " -Q --threads 2 --jobs 2");
    CHECK(many.exit_code == 0);
    CHECK(many.output.empty());
    const auto single = under_limits(exe + " run " + shell_quote(in + "/camera.png") + " -o " +
                                     shell_quote(dir + "/single/camera") + " -Q --threads 2");
    CHECK(single.exit_code == 0);
    CHECK(single.output.empty());
    for (const std::string out : {"many/camera", "many/small", "single/camera"}) {
        const std::string stem = out.substr(out.find('/'));
        for (const char* suffix : {".off", ".svg", ".png", "-overlay.png"}) {
            INFO(out << suffix);
            std::vector<std::uint8_t> expected, got;
            REQUIRE(ccm::read_file(dir + "/one" + stem + suffix, expected).ok());
            REQUIRE(ccm::read_file(dir + "/" + out + suffix, got).ok());
            CHECK(expected.size() > 50);
            CHECK(got == expected);
        }
    }
    std::filesystem::remove_all(dir);
}

// Under any limit on its address space, `ccm run` on two threads writes every output, or fails
// with exit code 1 and "out of memory"; it never ends otherwise. The limits go from too little
// to start to plenty, so that somewhere on the way the overlay's thread starts and the run
// fails after it, a thread fails to start, or an allocation fails on a worker. (On the 2-core
// machine, between about 12 and 20 MB the threads failed to start and the run used to end with
// an uncaught std::system_error.)
TEST_CASE("ccm run: under every address-space limit, all outputs or a clean out of memory", "[cli][threads]") {
    using ccm_test::run_command;
    using ccm_test::shell_quote;
    const std::string dir = ccm_test::make_temp_dir("limits");
    // 1100 x 1000: small enough for the overlay to be drawn beside the colours.
    ccm::Image img = gray_image(1100, 1000, 40);
    for (int k = 0; k < 12; ++k)
        fill_rect(img, 60 + 80 * k, 50 + 70 * k, 300 + 60 * k, 260 + 55 * k, static_cast<std::uint8_t>(90 + 13 * k));
    REQUIRE(ccm::write_image(img.view(), dir + "/in.pgm").ok());
    const char* const suffixes[5] = {".off", ".json", ".svg", ".png", "-overlay.png"};
    int completed = 0, out_of_memory = 0;
    for (int kib = 8000; kib <= 96000; kib += 4000) {
        const std::string out = dir + "/out" + std::to_string(kib);
        const auto run = run_command("sh -c " + shell_quote("ulimit -v " + std::to_string(kib) + " && exec " +
                                                            shell_quote(CCM_EXE) + " run " + shell_quote(dir + "/in.pgm") +
                                                            " -o " + shell_quote(out) + " -Q --threads 2"),
                                     true);
        INFO("ulimit -v " << kib << ": exit code " << run.exit_code << ", " << run.output);
        if (run.exit_code == 0) {
            ++completed;
            std::vector<std::uint8_t> bytes;
            for (const char* suffix : suffixes) CHECK(ccm::read_file(out + suffix, bytes).ok());
        } else {
            ++out_of_memory;
            CHECK(run.exit_code == 1);
            CHECK(run.output.find("out of memory") != std::string::npos);
        }
    }
    CHECK(completed > 0);
    CHECK(out_of_memory > 0);
    std::filesystem::remove_all(dir);
}
#endif

TEST_CASE("ccm run DIR: --jobs keeps outputs and CSV order; --shard partitions the listing", "[pipeline]") {
    const std::string dir = ccm_test::make_temp_dir("jobs");
    for (int i = 0; i < 7; ++i) {
        ccm::Image a = gray_image(40 + 3 * i, 30 + i, 20 + 10 * i);
        fill_rect(a, 5 + i, 4, 25 + i, 20, 200 - 9 * i);
        REQUIRE(ccm::write_image(a.view(), dir + "/img" + std::to_string(i) + ".pgm").ok());
    }
    // The files (PGMs, a byte a pixel) grow with their names, so workers that start the largest
    // first take them in the reverse of the listing's order, which the report and the CSV must
    // still follow.
    for (int i = 1; i < 7; ++i)
        REQUIRE(std::filesystem::file_size(dir + "/img" + std::to_string(i) + ".pgm") >
                std::filesystem::file_size(dir + "/img" + std::to_string(i - 1) + ".pgm"));
    const auto run = [&](const std::string& out, const std::string& extra) {
        const std::string cmd = std::string("'") + CCM_EXE + "' run '" + dir + "' -o '" + dir + "/" + out +
                                "' -Q --csv '" + dir + "/" + out + ".csv' " + extra;
        return std::system(cmd.c_str());
    };
    // The CSV without its timing columns (lsd_ms .. total_ms).
    const auto rows = [&](const std::string& out) {
        std::vector<std::uint8_t> bytes;
        REQUIRE(ccm::read_file(dir + "/" + out + ".csv", bytes).ok());
        std::vector<std::string> kept;
        std::string line;
        for (const std::uint8_t c : bytes) {
            if (c != '\n') {
                line += static_cast<char>(c);
                continue;
            }
            std::string fields;
            std::size_t column = 0, start = 0;
            for (std::size_t k = 0; k <= line.size(); ++k) {
                if (k < line.size() && line[k] != ',') continue;
                if (column < 10 || column == 16) fields += line.substr(start, k - start) + ",";
                ++column;
                start = k + 1;
            }
            kept.push_back(fields);
            line.clear();
        }
        return kept;
    };
    REQUIRE(run("one", "--jobs 1") == 0);
    REQUIRE(run("three", "--jobs 3") == 0);
    const std::vector<std::string> one = rows("one"), three = rows("three");
    CHECK(one.size() == 8);
    CHECK(one == three);
    for (int i = 0; i < 7; ++i) {
        std::vector<std::uint8_t> a, b;
        const std::string name = "/img" + std::to_string(i);
        REQUIRE(ccm::read_file(dir + "/one" + name + ".off", a).ok());
        REQUIRE(ccm::read_file(dir + "/three" + name + ".off", b).ok());
        CHECK(a == b);
        REQUIRE(ccm::read_file(dir + "/one" + name + ".png", a).ok());
        REQUIRE(ccm::read_file(dir + "/three" + name + ".png", b).ok());
        CHECK(a == b);
    }
    // Three shards: every image exactly once, shard k taking positions k-1, k+2, ...
    std::vector<std::string> union_rows{one[0]};
    for (int k = 1; k <= 3; ++k) {
        REQUIRE(run("shard" + std::to_string(k), "--jobs 2 --shard " + std::to_string(k) + "/3") == 0);
        const std::vector<std::string> part = rows("shard" + std::to_string(k));
        REQUIRE(!part.empty());
        CHECK(part[0] == one[0]);
        for (std::size_t j = 1; j < part.size(); ++j) {
            CHECK(part[j] == one[static_cast<std::size_t>(k) + 3 * (j - 1)]);
            union_rows.push_back(part[j]);
        }
    }
    CHECK(union_rows.size() == one.size());
    CHECK(WEXITSTATUS(run("bad", "--shard 4/3 2>/dev/null")) == 2);
    CHECK(WEXITSTATUS(run("bad", "--shard 0/3 2>/dev/null")) == 2);
    CHECK(WEXITSTATUS(run("bad", "--jobs 0 2>/dev/null")) == 2);
    std::system(("rm -rf '" + dir + "'").c_str());
}
#endif

TEST_CASE("a graph budget that runs out is tolerated and reported (budget_exhausted policy)", "[pipeline]") {
    const int w = 64, h = 64;
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) pixels[static_cast<std::size_t>(y) * w + x] = ((x / 16 + y / 16) % 2) ? 230 : 25;
    ccm::PipelineOptions options;
    options.pslg.max_work = 1;  // runs out after the first segment
    options.validate = true;    // every guarantee but coverage still holds
    ccm::PipelineResult r;
    const ccm::Status st = ccm::run_pipeline(ccm::make_view_u8(pixels.data(), w, h, 1), options, r);
    INFO(st.message);
    REQUIRE(st.ok());
    CHECK(r.pslg_budget_exhausted);
    CHECK(r.pslg_report.segments_skipped > 0);
    CHECK(r.graph_validation.ok());
    CHECK(r.triangulation_validation.ok());
    CHECK(r.validation.ok());
    CHECK(!r.polygons.faces.empty());
}
