// tests/test_threads.cpp — "no global mutable state, so pipelines can run on several threads"
// (ccm's design rule), checked: run_pipeline on four different images in four std::threads at
// once must give bit for bit what the same calls give one after another. CI also runs this test
// in a ThreadSanitizer build (.ci/fuzz), which reports any data race the comparison would miss.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/io.hpp"
#include "ccm/pipeline.hpp"
#include "support/rng.hpp"

#include <cmath>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace {

// Small synthetic images of different kinds (sample types, channels, structure), so the threads
// run different code paths at the same time.
ccm::Image disc_rgb(int w, int h) {
    ccm::Image img;
    REQUIRE(img.resize(w, h, 3, ccm::SampleType::u8).ok());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool inside = (x - w / 2) * (x - w / 2) + (y - h / 3) * (y - h / 3) < (w * w) / 10;
            std::uint8_t* p = img.u8_data() + 3 * (std::size_t(y) * w + x);
            p[0] = inside ? 220 : 30;
            p[1] = std::uint8_t(4 * x);
            p[2] = std::uint8_t(inside ? 40 : 180 + y);
        }
    return img;
}

ccm::Image stripes_u16(int w, int h) {
    ccm::Image img;
    REQUIRE(img.resize(w, h, 1, ccm::SampleType::u16).ok());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img.u16_data()[std::size_t(y) * w + x] = ((x + 2 * y) / 7) % 2 ? 60000 : 9000;
    return img;
}

ccm::Image noisy_f32(int w, int h, std::uint64_t seed) {
    ccm::Image img;
    REQUIRE(img.resize(w, h, 1, ccm::SampleType::f32).ok());
    ccm::testing::SplitMix64 rng(seed);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.f32_data()[std::size_t(y) * w + x] =
                float((x > w / 2 ? 200.0 : 50.0) + (y > h / 2 ? 0.0 : 30.0) + 10.0 * rng.uniform());
    return img;
}

bool same_bits(const void* a, const void* b, std::size_t n) { return n == 0 || std::memcmp(a, b, n) == 0; }

// Bit-for-bit equality of what a caller keeps: the polygons, the colours and the errors.
bool same_result(const ccm::PipelineResult& a, const ccm::PipelineResult& b) {
    return a.polygons.faces == b.polygons.faces && a.polygons.vertices.size() == b.polygons.vertices.size() &&
           same_bits(a.polygons.vertices.data(), b.polygons.vertices.data(), a.polygons.vertices.size() * sizeof(ccm::Vec2)) &&
           a.polygons.constrained_edges == b.polygons.constrained_edges && a.fit.colors.size() == b.fit.colors.size() &&
           same_bits(a.fit.colors.data(), b.fit.colors.data(), a.fit.colors.size() * sizeof(double)) &&
           same_bits(&a.nrms, &b.nrms, sizeof(double)) && same_bits(&a.nrms_rgb, &b.nrms_rgb, sizeof(double));
}

}  // namespace

TEST_CASE("run_pipeline on 4 threads at once gives the sequential results bit for bit", "[threads][pipeline]") {
    std::vector<ccm::Image> images;
    ccm::Image camera;
    const std::string camera_path = std::string(CCM_SOURCE_DIR) + "/examples/data/camera.png";
    REQUIRE(ccm::load_image(camera_path, camera).ok());  // bundled with the repository
    images.push_back(std::move(camera));
    images.push_back(disc_rgb(48, 40));
    images.push_back(stripes_u16(40, 33));
    images.push_back(noisy_f32(36, 36, 9));

    ccm::PipelineOptions options;
    options.validate = true;
    std::vector<ccm::PipelineResult> sequential(images.size());
    for (std::size_t i = 0; i < images.size(); ++i) {
        REQUIRE(ccm::run_pipeline(images[i].view(), options, sequential[i]).ok());
        REQUIRE(sequential[i].polygons.faces.size() > 1);  // something to compare
    }

    // Each thread runs every image, starting at a different one, so at any time the four threads
    // work on four different images (and later on the same ones).
    constexpr std::size_t kThreads = 4;
    std::vector<std::vector<ccm::PipelineResult>> concurrent(kThreads, std::vector<ccm::PipelineResult>(images.size()));
    // char, not bool: std::vector<bool> packs bits, and threads writing neighbours would race.
    std::vector<std::vector<char>> ok(kThreads, std::vector<char>(images.size(), 0));
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < kThreads; ++t)
        threads.emplace_back([&, t] {
            for (std::size_t k = 0; k < images.size(); ++k) {
                const std::size_t i = (t + k) % images.size();
                ok[t][i] = ccm::run_pipeline(images[i].view(), options, concurrent[t][i]).ok();
            }
        });
    for (std::thread& th : threads) th.join();

    for (std::size_t t = 0; t < kThreads; ++t)
        for (std::size_t i = 0; i < images.size(); ++i) {
            INFO("thread " << t << ", image " << i);
            CHECK(ok[t][i]);
            CHECK(same_result(concurrent[t][i], sequential[i]));
        }
}

TEST_CASE("image decoding on 4 threads at once, failures included, gives the same results", "[threads][io]") {
    // stb_image keeps its failure reason in a thread_local (io/load_stb.cpp): a message must
    // never come from another thread's call.
    std::vector<std::uint8_t> png;
    ccm::Image img = disc_rgb(20, 10);
    REQUIRE(ccm::encode_png(img.view(), png).ok());
    const std::string broken = "BM not a bitmap at all";
    constexpr int kThreads = 4, kRounds = 50;
    std::vector<int> good(kThreads, 0), messages_ok(kThreads, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&, t] {
            for (int r = 0; r < kRounds; ++r) {
                ccm::Image out;
                if ((r + t) % 2 == 0) {
                    good[t] += ccm::load_image_from_memory(png.data(), png.size(), out).ok() && out.bytes == img.bytes;
                } else {
                    const ccm::Status s = ccm::load_image_from_memory(broken.data(), broken.size(), out);
                    messages_ok[t] += s.code == ccm::StatusCode::decode_error;
                }
            }
        });
    for (std::thread& th : threads) th.join();
    for (int t = 0; t < kThreads; ++t) {
        CHECK(good[t] == kRounds / 2);
        CHECK(messages_ok[t] == kRounds / 2);
    }
}
