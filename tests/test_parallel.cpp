// tests/test_parallel.cpp — the `threads` options (docs/threads.md): LSD, the colour fit, the
// render, the overlay and the whole pipeline give the same bits with 1, 2, 3 and 7 threads, on the bundled
// photo and on seeded random images (gray and colour, sizes that do not divide into the bands),
// colours fitted after the run (fit_pipeline_colors, what `ccm run` does beside the overlay) are
// the run's, and a thread count below 1 is refused. CI also runs these in the ThreadSanitizer build
// (.ci/fuzz, tag [threads]), which reports any data race the comparisons would miss.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/detail/parallel.hpp"
#include "ccm/io.hpp"
#include "ccm/pipeline.hpp"
#include "ccm/render.hpp"
#include "support/rng.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

namespace {

constexpr int kThreadCounts[] = {1, 2, 3, 7};

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Random rectangles and discs of random gray levels (or colours) with noise: edges LSD finds,
// and sizes that are not multiples of the row bands.
ccm::Image random_picture(ccm::testing::SplitMix64& rng, int w, int h, int channels) {
    ccm::Image img;
    REQUIRE(img.resize(w, h, channels, ccm::SampleType::u8).ok());
    std::vector<double> value(static_cast<std::size_t>(w) * h * channels, 128.0);
    for (int shape = 0; shape < 12; ++shape) {
        const double cx = rng.uniform(0, w), cy = rng.uniform(0, h), r = rng.uniform(4, w / 3.0);
        const bool disc = rng.uniform() < 0.5;
        double colour[3];
        for (double& c : colour) c = rng.uniform(0, 255);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double dx = x - cx, dy = y - cy;
                const bool inside = disc ? dx * dx + dy * dy < r * r : std::fabs(dx) < r && std::fabs(dy) < r / 2;
                if (!inside) continue;
                for (int c = 0; c < channels; ++c) value[(static_cast<std::size_t>(y) * w + x) * channels + c] = colour[c];
            }
    }
    for (std::size_t i = 0; i < value.size(); ++i)
        img.u8_data()[i] = static_cast<std::uint8_t>(std::clamp(value[i] + rng.uniform(-12, 12), 0.0, 255.0));
    return img;
}

std::vector<ccm::Image> test_images() {
    std::vector<ccm::Image> images;
    ccm::Image camera;
    REQUIRE(ccm::load_image(std::string(CCM_SOURCE_DIR) + "/examples/data/camera.png", camera).ok());
    images.push_back(std::move(camera));
    ccm::testing::SplitMix64 rng{20261221};
    images.push_back(random_picture(rng, 157, 101, 1));
    images.push_back(random_picture(rng, 90, 211, 3));
    images.push_back(random_picture(rng, 33, 40, 1));
    return images;
}

// The photo's samples as RGB bytes (gray repeated), what an overlay with nothing drawn holds.
std::vector<std::uint8_t> photo_as_rgb(const ccm::Image& photo) {
    std::vector<std::uint8_t> rgb;
    for (std::size_t p = 0; p < static_cast<std::size_t>(photo.width) * photo.height; ++p)
        for (int c = 0; c < 3; ++c) rgb.push_back(photo.bytes[p * photo.channels + (photo.channels == 3 ? c : 0)]);
    return rgb;
}

bool same_segments(const std::vector<ccm::Segment>& a, const std::vector<ccm::Segment>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!same_bits(a[i].a.x, b[i].a.x) || !same_bits(a[i].a.y, b[i].a.y) || !same_bits(a[i].b.x, b[i].b.x) ||
            !same_bits(a[i].b.y, b[i].b.y) || !same_bits(a[i].width, b[i].width) || !same_bits(a[i].p, b[i].p) ||
            !same_bits(a[i].log_nfa, b[i].log_nfa))
            return false;
    return true;
}

}  // namespace

TEST_CASE("parallel: LSD gives the same segments and regions for 1, 2, 3 and 7 threads", "[threads][lsd]") {
    for (const ccm::Image& image : test_images()) {
        ccm::LsdOptions options;
        std::vector<ccm::Segment> first;
        ccm::LsdRegionImage first_region;
        ccm::LsdWorkspace workspace;  // reused across thread counts: stale caches must not leak
        for (int threads : kThreadCounts) {
            options.threads = threads;
            std::vector<ccm::Segment> segments;
            ccm::LsdRegionImage region;
            REQUIRE(ccm::detect_segments(image.view(), options, segments, workspace, &region).ok());
            if (threads == 1) {
                first = segments;
                first_region = region;
                continue;
            }
            CHECK(same_segments(segments, first));
            CHECK(region.labels == first_region.labels);
        }
        CHECK(!first.empty());
    }
}

TEST_CASE("parallel: LSD's segment budget keeps the same first segments for 1, 2, 3 and 7 threads", "[threads][lsd]") {
    // With two threads or more the candidates are validated on a thread of their own and the
    // meaningful ones counted afterwards: the budget must still keep the first max_segments, in
    // detection order, with their regions only.
    for (const ccm::Image& image : test_images()) {
        ccm::LsdOptions options;
        std::vector<ccm::Segment> all;
        REQUIRE(ccm::detect_segments(image.view(), options, all).ok());
        if (all.size() < 4) continue;
        options.limits.max_segments = static_cast<std::int64_t>(all.size() / 2);
        const std::vector<ccm::Segment> first_half(all.begin(), all.begin() + options.limits.max_segments);
        ccm::LsdRegionImage first_region;
        for (int threads : kThreadCounts) {
            options.threads = threads;
            std::vector<ccm::Segment> segments;
            ccm::LsdRegionImage region;
            ccm::LsdWorkspace workspace;
            const ccm::Status st = ccm::detect_segments(image.view(), options, segments, workspace, &region);
            CHECK(st.code == ccm::StatusCode::budget_exhausted);
            CHECK(same_segments(segments, first_half));
            const std::int32_t most = *std::max_element(region.labels.begin(), region.labels.end());
            CHECK(most == options.limits.max_segments);
            if (threads == 1) first_region = region;
            else CHECK(region.labels == first_region.labels);
        }
    }
}

TEST_CASE("parallel: the pipeline, its colour fit and its render are the same for 1, 2, 3 and 7 threads",
          "[threads][pipeline]") {
    for (const ccm::Image& image : test_images()) {
        ccm::PipelineOptions options;
        options.validate = true;
        ccm::PipelineResult first;
        ccm::Image first_render;
        for (int threads : kThreadCounts) {
            options.threads = threads;
            ccm::PipelineResult r;
            REQUIRE(ccm::run_pipeline(image.view(), options, r).ok());
            ccm::Image render;
            REQUIRE(ccm::render_coverage(r.coverage, r.fit.colors, r.fit.channels, render, threads).ok());
            // The reconstruction's PNG made band by band on the encoder's threads (write_png_rows).
            const std::string png_path =
                (std::filesystem::temp_directory_path() / ("ccm_parallel_rows_" + std::to_string(threads) + ".png"))
                    .string();
            ccm::PngOptions png;
            png.threads = threads;
            REQUIRE(ccm::write_coverage_png(r.coverage, r.fit.colors, r.fit.channels, png_path, png).ok());
            std::vector<std::uint8_t> png_bytes;
            REQUIRE(ccm::read_file(png_path, png_bytes).ok());
            std::filesystem::remove(png_path);
            render.bytes.insert(render.bytes.end(), png_bytes.begin(), png_bytes.end());
            ccm::RenderOptions ropt;
            ropt.threads = threads;
            ccm::Image rescaled;
            REQUIRE(ccm::render_mesh(r.polygons, r.width, r.height, r.fit.colors, r.fit.channels, r.width * 2 + 1,
                                     r.height + 3, ropt, rescaled)
                        .ok());
            render.bytes.insert(render.bytes.end(), rescaled.bytes.begin(), rescaled.bytes.end());
            ccm::OverlayOptions oopt;
            oopt.threads = threads;
            ccm::Image overlay;
            REQUIRE(ccm::render_overlay(image.view(), r.polygons, oopt, overlay).ok());
            render.bytes.insert(render.bytes.end(), overlay.bytes.begin(), overlay.bytes.end());
            if (threads == 1) {
                first = std::move(r);
                first_render = std::move(render);
                continue;
            }
            CHECK(same_segments(r.segments, first.segments));
            CHECK(r.polygons.faces == first.polygons.faces);
            CHECK(same_bits(r.polygons.vertices, first.polygons.vertices));
            CHECK(same_bits(r.fit.colors, first.fit.colors));
            CHECK(same_bits(r.fit.mean_colors, first.fit.mean_colors));
            CHECK(same_bits(r.fit.re, first.fit.re));
            CHECK(same_bits(r.fit.re_mean, first.fit.re_mean));
            CHECK(same_bits(r.nrms, first.nrms));
            CHECK(same_bits(r.nrms_rgb, first.nrms_rgb));
            CHECK(r.fit.iterations == first.fit.iterations);
            CHECK(same_bits(r.fit.relative_residual, first.fit.relative_residual));
            CHECK(same_bits(render.bytes, first_render.bytes));
        }
        CHECK(first.fit.re > 0);
    }
}

TEST_CASE("parallel: colours fitted after the run (fit_pipeline_colors) are run_pipeline's, bit for bit",
          "[threads][pipeline]") {
    // `ccm run` fits the colours on its own thread count while another thread draws the overlay:
    // run_pipeline without colours, then fit_pipeline_colors, must give what one run_pipeline
    // gives, for every thread count, both objectives and a curve of several meshes.
    for (const ccm::Image& image : test_images()) {
        for (const ccm::MergeObjective objective : {ccm::MergeObjective::faithful, ccm::MergeObjective::error}) {
            ccm::PipelineOptions options;
            options.objective = objective;
            if (objective == ccm::MergeObjective::error) options.face_counts = {60, 25};
            ccm::PipelineResult whole;
            REQUIRE(ccm::run_pipeline(image.view(), options, whole).ok());
            for (int threads : kThreadCounts) {
                ccm::PipelineOptions split = options;
                split.fit_colors = false;
                ccm::PipelineResult r;
                REQUIRE(ccm::run_pipeline(image.view(), split, r).ok());
                CHECK(r.fit.colors.empty());
                split.threads = threads;
                const ccm::Status st = ccm::fit_pipeline_colors(image.view(), split, r);
                INFO(st.message);
                REQUIRE(st.ok());
                CHECK(r.coverage.runs == whole.coverage.runs);
                CHECK(r.coverage.row_runs == whole.coverage.row_runs);
                CHECK(r.coverage.mixed_list_ends == whole.coverage.mixed_list_ends);
                CHECK(r.coverage.mixed_faces == whole.coverage.mixed_faces);
                CHECK(same_bits(r.coverage.mixed_areas, whole.coverage.mixed_areas));
                CHECK(same_bits(r.fit.colors, whole.fit.colors));
                CHECK(same_bits(r.fit.re, whole.fit.re));
                CHECK(same_bits(r.nrms, whole.nrms));
                CHECK(same_bits(r.nrms_rgb, whole.nrms_rgb));
                CHECK(r.time_ms.total >= r.time_ms.colors);
                REQUIRE(r.curve.size() == whole.curve.size());
                for (std::size_t i = 0; i < r.curve.size(); ++i) {
                    CHECK(same_bits(r.curve[i].fit.colors, whole.curve[i].fit.colors));
                    CHECK(same_bits(r.curve[i].nrms, whole.curve[i].nrms));
                }
            }
            CHECK(!whole.fit.colors.empty());
        }
    }
}

TEST_CASE("parallel: fit_pipeline_colors refuses an image that is not the run's and keeps the mesh", "[pipeline]") {
    ccm::testing::SplitMix64 rng{20261222};
    const ccm::Image image = random_picture(rng, 64, 48, 3);
    ccm::PipelineOptions options;
    options.fit_colors = false;
    ccm::PipelineResult r;
    REQUIRE(ccm::run_pipeline(image.view(), options, r).ok());
    const ccm::PolygonMesh mesh = r.polygons;
    const ccm::Image smaller = random_picture(rng, 63, 48, 3);
    const ccm::Image gray = random_picture(rng, 64, 48, 1);
    for (const ccm::Image* other : {&smaller, &gray}) {
        const ccm::Status st = ccm::fit_pipeline_colors(other->view(), options, r);
        CHECK(st.code == ccm::StatusCode::invalid_argument);
        CHECK(st.message.find("not the one of the result") != std::string::npos);
        CHECK(r.fit.colors.empty());
        CHECK(!r.coverage.has_rows());
        CHECK(r.polygons.faces == mesh.faces);
    }
    // A fit that fails inside (a tiling tolerance below zero is refused by the coverage) leaves
    // no colours behind either, and the mesh stays.
    ccm::PipelineOptions bad = options;
    bad.coverage.tiling_tolerance_px2 = -1.0;
    const ccm::Status st = ccm::fit_pipeline_colors(image.view(), bad, r);
    CHECK(!st.ok());
    CHECK(st.message.rfind("coverage: ", 0) == 0);
    CHECK(r.fit.colors.empty());
    CHECK(r.polygons.faces == mesh.faces);
    REQUIRE(ccm::fit_pipeline_colors(image.view(), options, r).ok());
    CHECK(!r.fit.colors.empty());
}

TEST_CASE("parallel: the error objective's meshes are the same for 1, 2, 3 and 7 threads", "[threads][pipeline]") {
    // Counts large enough on the bundled photo that the triangles' moments span several work
    // items of 1024 polygons (the densified triangulation has thousands of triangles).
    for (const ccm::Image& image : test_images()) {
        ccm::PipelineOptions options;
        options.objective = ccm::MergeObjective::error;
        options.face_counts = {1200, 300};
        options.validate = true;
        ccm::PipelineResult first;
        for (int threads : kThreadCounts) {
            options.threads = threads;
            ccm::PipelineResult r;
            REQUIRE(ccm::run_pipeline(image.view(), options, r).ok());
            REQUIRE(r.curve.size() == 2);
            if (threads == 1) {
                first = std::move(r);
                continue;
            }
            for (std::size_t k = 0; k < 2; ++k) {
                CHECK(r.curve[k].polygons.faces == first.curve[k].polygons.faces);
                CHECK(same_bits(r.curve[k].polygons.vertices, first.curve[k].polygons.vertices));
                CHECK(same_bits(r.curve[k].nrms, first.curve[k].nrms));
            }
        }
        if (image.width == 512) CHECK(first.triangles.triangles.size() > 2048);
    }
}

// `count` strokes in random places over a w x h image: short and long ones, across the band
// boundaries, partly or wholly outside the image, one with a point too far away to draw, and
// every fourth a constrained edge, drawn over the others.
ccm::PolygonMesh random_strokes(ccm::testing::SplitMix64& rng, int w, int h, int count) {
    ccm::PolygonMesh mesh;
    for (int i = 0; i < count; ++i) {
        const ccm::Vec2 a{rng.uniform(-20, w + 20), rng.uniform(-20, h + 20)};
        const double len = i % 10 == 0 ? rng.uniform(100, 500) : rng.uniform(0, 12);
        const double angle = rng.uniform(0, 6.283185307179586);
        const ccm::Vec2 b{a.x + len * std::cos(angle), a.y + len * std::sin(angle)};
        const std::uint32_t k = static_cast<std::uint32_t>(mesh.vertices.size());
        mesh.vertices.push_back(a);
        mesh.vertices.push_back(b);
        mesh.faces.push_back({k, k + 1});  // a two-point face: one edge
        if (i % 4 == 0) mesh.constrained_edges.push_back({k, k + 1});
    }
    mesh.vertices.push_back({1e12, 5});
    mesh.faces.push_back({0, static_cast<std::uint32_t>(mesh.vertices.size() - 1)});
    return mesh;
}

// Random strokes over a tall image (many row bands), half transparent so that the order of the
// blends shows in the bytes.
TEST_CASE("parallel: the overlay is the same for 1, 2, 3 and 7 threads", "[threads][render]") {
    ccm::testing::SplitMix64 rng{20261222};
    for (int channels : {1, 3}) {
        const int w = channels == 1 ? 61 : 200, h = channels == 1 ? 403 : 300;
        const ccm::Image photo = random_picture(rng, w, h, channels);
        const ccm::PolygonMesh mesh = random_strokes(rng, w, h, 600);
        for (double width : {1.0, 3.5}) {
            ccm::OverlayOptions options;
            options.line_width_px = width;
            options.opacity = 0.6;
            ccm::Image first;
            for (int threads : kThreadCounts) {
                options.threads = threads;
                ccm::Image overlay;
                REQUIRE(ccm::render_overlay(photo.view(), mesh, options, overlay).ok());
                if (threads == 1) {
                    first = std::move(overlay);
                    continue;
                }
                CHECK(same_bits(overlay.bytes, first.bytes));
            }
            REQUIRE(first.bytes.size() == static_cast<std::size_t>(w) * h * 3);
            CHECK(first.bytes != photo_as_rgb(photo));  // something was drawn
        }
    }
}

// write_overlay_png draws the rows of each PNG band as the encoder asks for them (the row above a
// band a second time), on the encoder's threads: the file must be write_image's of
// render_overlay's picture, byte for byte. Gray 61 x 2900 is three bands of the RGB overlay,
// colour 700 x 500 five; the 16-bit photo goes through the 8-bit conversion first.
TEST_CASE("parallel: write_overlay_png writes render_overlay's picture on 1, 2, 3 and 7 threads",
          "[threads][render][png]") {
    ccm::testing::SplitMix64 rng{20261225};
    const std::string dir = std::filesystem::temp_directory_path().string();
    const std::string whole = dir + "/ccm_overlay_whole.png", streamed = dir + "/ccm_overlay_streamed.png";
    const int sizes[][3] = {{61, 2900, 1}, {700, 500, 3}, {45, 31, 1}};
    for (const auto& size : sizes) {
        const int w = size[0], h = size[1], channels = size[2];
        ccm::Image photo = random_picture(rng, w, h, channels);
        if (w == 45) {  // 16-bit samples
            ccm::Image wide;
            REQUIRE(wide.resize(w, h, channels, ccm::SampleType::u16).ok());
            for (std::size_t i = 0; i < photo.bytes.size(); ++i) {
                const std::uint16_t v = static_cast<std::uint16_t>(photo.bytes[i] * 257 + (i % 7));
                std::memcpy(wide.bytes.data() + 2 * i, &v, 2);
            }
            photo = std::move(wide);
        }
        const ccm::PolygonMesh mesh = random_strokes(rng, w, h, 900);
        ccm::OverlayOptions options;
        options.line_width_px = 2.5;
        options.opacity = 0.6;
        ccm::Image picture;
        REQUIRE(ccm::render_overlay(photo.view(), mesh, options, picture).ok());
        REQUIRE(ccm::write_image(picture.view(), whole).ok());
        std::vector<std::uint8_t> expected;
        REQUIRE(ccm::read_file(whole, expected).ok());
        REQUIRE(expected.size() > 1000);
        for (int threads : kThreadCounts) {
            ccm::PngOptions png;
            png.threads = threads;
            REQUIRE(ccm::write_overlay_png(photo.view(), mesh, options, streamed, png).ok());
            std::vector<std::uint8_t> bytes;
            REQUIRE(ccm::read_file(streamed, bytes).ok());
            INFO(w << "x" << h << ", " << channels << " channels, " << threads << " threads");
            CHECK(bytes == expected);
        }
    }
    // Refused options and meshes fail before the file is opened: none is left behind.
    std::filesystem::remove(streamed);
    const ccm::Image photo = random_picture(rng, 40, 30, 1);
    ccm::OverlayOptions transparent;
    transparent.opacity = 2;
    CHECK(ccm::write_overlay_png(photo.view(), random_strokes(rng, 40, 30, 10), transparent, streamed, {}).code ==
          ccm::StatusCode::invalid_argument);
    ccm::PolygonMesh broken = random_strokes(rng, 40, 30, 10);
    broken.faces.push_back({0, 99999});
    CHECK(ccm::write_overlay_png(photo.view(), broken, {}, streamed, {}).code == ccm::StatusCode::invalid_argument);
    CHECK(!std::filesystem::exists(streamed));
    std::filesystem::remove(whole);
}

TEST_CASE("parallel: a thread count below 1 is refused", "[threads]") {
    ccm::testing::SplitMix64 rng{5};
    const ccm::Image image = random_picture(rng, 40, 30, 1);
    ccm::LsdOptions lsd;
    lsd.threads = 0;
    std::vector<ccm::Segment> segments;
    CHECK(ccm::detect_segments(image.view(), lsd, segments).code == ccm::StatusCode::invalid_argument);
    ccm::PipelineOptions options;
    options.threads = -3;
    ccm::PipelineResult r;
    CHECK(ccm::run_pipeline(image.view(), options, r).code == ccm::StatusCode::invalid_argument);
    options.threads = 1;
    REQUIRE(ccm::run_pipeline(image.view(), options, r).ok());
    ccm::FitOptions fit;
    fit.threads = 0;
    ccm::ColorFit out;
    CHECK(ccm::fit_colors(r.coverage, image.view(), fit, out).code == ccm::StatusCode::invalid_argument);
    ccm::Image render;
    CHECK(ccm::render_coverage(r.coverage, r.fit.colors, r.fit.channels, render, 0).code ==
          ccm::StatusCode::invalid_argument);
    ccm::OverlayOptions overlay;
    overlay.threads = 0;
    CHECK(ccm::render_overlay(image.view(), r.polygons, overlay, render).code == ccm::StatusCode::invalid_argument);
}

#if defined(__cpp_exceptions)
TEST_CASE("parallel: an exception out of a worker reaches the caller after the join", "[threads]") {
    // Running out of memory inside a stage's threads must not end the program on a worker
    // thread (std::terminate): parallel_for rethrows it on the calling thread.
    for (int threads : kThreadCounts) {
        for (std::size_t thrower : {std::size_t{0}, std::size_t{5}, std::size_t{99}}) {
            std::atomic<std::size_t> ran{0};
            bool caught = false;
            try {
                ccm::detail::parallel_for(threads, 100, [&](std::size_t i, std::size_t) {
                    if (i == thrower) throw std::bad_alloc();
                    ++ran;
                });
            } catch (const std::bad_alloc&) {
                caught = true;
            }
            CHECK(caught);
            CHECK(ran.load() < 100);  // the item that threw did not count
        }
        std::atomic<std::size_t> ran{0};
        ccm::detail::parallel_for(threads, 100, [&](std::size_t, std::size_t) { ++ran; });
        CHECK(ran.load() == 100);
    }
}
#endif
