// tests/test_lsd.cpp — the LSD stage (src/lsd, ccm/lsd.hpp; IPOL 2012 LSD paper): known answers
// on synthetic images, the a-contrario property on noise, equivariance under 90° rotation and
// mirroring, agreement with LSD 1.6's outputs on the smaller reference photos, hostile input,
// and the `ccm lsd` command.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/lsd.hpp"
#include "support/lsd_reference.hpp"
#include "support/rng.hpp"
#include "support/run_command.hpp"
#include "support/data_paths.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace {

using ccm::kPi;
using ccm::LsdOptions;
using ccm::Segment;
using ccm::Vec2;


using ccm::testing::SplitMix64;

struct GrayImage {
    int w = 0, h = 0;
    std::vector<std::uint8_t> px;
    GrayImage(int width, int height, std::uint8_t v)
        : w(width), h(height), px(static_cast<std::size_t>(width) * height, v) {}
    std::uint8_t& at(int x, int y) { return px[static_cast<std::size_t>(y) * w + x]; }
    ccm::ImageView view() const { return ccm::make_view_u8(px.data(), w, h, 1); }
};

std::vector<Segment> detect(const GrayImage& im, const LsdOptions& opt = {}) {
    std::vector<Segment> segs;
    const ccm::Status st = ccm::detect_segments(im.view(), opt, segs);
    REQUIRE(st.ok());
    return segs;
}

// Distance from p to the infinite line through a and b.
double line_distance(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    return std::fabs(ccm::cross(d, p - a)) / std::sqrt(ccm::dot(d, d));
}

double length(const Segment& s) { return std::hypot(s.b.x - s.a.x, s.b.y - s.a.y); }

// Pixel (x, y) = fraction of its square [x, x+1) x [y, y+1) on the bright side of the line
// through `c` with direction angle `theta` (16 x 16 supersampling): an anti-aliased edge.
GrayImage tilted_edge(int w, int h, double theta, Vec2 c, int dark, int bright) {
    GrayImage im(w, h, 0);
    const double nx = -std::sin(theta), ny = std::cos(theta);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int inside = 0;
            for (int j = 0; j < 16; ++j)
                for (int i = 0; i < 16; ++i) {
                    const double px = x + (i + 0.5) / 16.0, py = y + (j + 0.5) / 16.0;
                    if ((px - c.x) * nx + (py - c.y) * ny > 0) ++inside;
                }
            im.at(x, y) =
                static_cast<std::uint8_t>(std::lround(dark + (bright - dark) * inside / 256.0));
        }
    return im;
}

// Separate bright rectangles of random size and gray level, one per cell of a 2 x 2 grid, on a
// dark background. They do not touch: where regions meet (T-junctions), which region takes the
// contested pixels depends on the seed order, and LSD's order inside a bin (x-major) is not
// mirror-symmetric, so only isolated structures are exactly equivariant.
GrayImage random_shapes(SplitMix64& rng, int w, int h) {
    GrayImage im(w, h, 40);
    for (int cy = 0; cy < 2; ++cy)
        for (int cx = 0; cx < 2; ++cx) {
            const int cw = w / 2, ch = h / 2;
            const int x0 = cx * cw + 8 + static_cast<int>(rng.uniform() * (cw / 4));
            const int y0 = cy * ch + 8 + static_cast<int>(rng.uniform() * (ch / 4));
            const int x1 = (cx + 1) * cw - 8 - static_cast<int>(rng.uniform() * (cw / 4));
            const int y1 = (cy + 1) * ch - 8 - static_cast<int>(rng.uniform() * (ch / 4));
            const int v = 120 + static_cast<int>(rng.uniform() * 120);
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x) im.at(x, y) = static_cast<std::uint8_t>(v);
        }
    return im;
}

Segment transform(const Segment& s, int w, int h, bool rotate) {
    // Centre-origin frame: mirroring x is x -> (w - 1) - x; rotating 90° clockwise maps
    // (x, y) -> (h - 1 - y, x).
    Segment t = s;
    auto f = [&](Vec2 p) -> Vec2 {
        if (rotate) return {static_cast<double>(h - 1) - p.y, p.x};
        return {static_cast<double>(w - 1) - p.x, p.y};
    };
    t.a = f(s.a);
    t.b = f(s.b);
    return t;
}

}  // namespace

TEST_CASE("lsd: a bright rectangle gives its four sides", "[lsd]") {
    GrayImage im(201, 151, 50);
    // Pixels [60, 150) x [40, 110) are bright: the sides are the lines x = 59.5, x = 149.5,
    // y = 39.5, y = 109.5 in LSD's centre-origin frame.
    for (int y = 40; y < 110; ++y)
        for (int x = 60; x < 150; ++x) im.at(x, y) = 200;
    const std::vector<Segment> segs = detect(im);
    REQUIRE(segs.size() == 4);
    const Vec2 c00{59.5, 39.5}, c10{149.5, 39.5}, c11{149.5, 109.5}, c01{59.5, 109.5};
    const Vec2 sides[4][2] = {{c00, c10}, {c10, c11}, {c11, c01}, {c01, c00}};
    for (const auto& side : sides) {
        bool found = false;
        for (const Segment& s : segs) {
            if (line_distance(s.a, side[0], side[1]) <= 0.5 &&
                line_distance(s.b, side[0], side[1]) <= 0.5 &&
                length(s) >= 0.8 * std::hypot(side[1].x - side[0].x, side[1].y - side[0].y))
                found = true;
        }
        CHECK(found);
    }
    for (const Segment& s : segs) {
        CHECK(s.log_nfa > 0.0);
        CHECK(s.width >= 1.0);
        CHECK(s.p == Approx(0.125));
    }
}

TEST_CASE("lsd: a tilted edge gives its angle within 0.5 degree", "[lsd]") {
    for (const double deg : {12.0, 30.0, 57.0, 101.0, 148.0}) {
        const double theta = deg * kPi / 180.0;
        const GrayImage im = tilted_edge(160, 160, theta, {80.0, 80.0}, 30, 220);
        const std::vector<Segment> segs = detect(im);
        REQUIRE(!segs.empty());
        const Segment& longest = *std::max_element(
            segs.begin(), segs.end(),
            [](const Segment& a, const Segment& b) { return length(a) < length(b); });
        CHECK(length(longest) > 100.0);
        double got = std::atan2(longest.b.y - longest.a.y, longest.b.x - longest.a.x) * 180.0 / kPi;
        double diff = std::fmod(std::fabs(got - deg), 180.0);
        diff = std::min(diff, 180.0 - diff);
        INFO("edge at " << deg << " degrees, detected " << got);
        CHECK(diff <= 0.5);
        // The edge passes through (80, 80) in corner coordinates: (79.5, 79.5) in LSD's frame.
        CHECK(line_distance({79.5, 79.5}, longest.a, longest.b) <= 0.5);
    }
}

TEST_CASE("lsd: constant images give nothing", "[lsd]") {
    for (const int v : {0, 77, 255})
        CHECK(detect(GrayImage(64, 48, static_cast<std::uint8_t>(v))).empty());
}

TEST_CASE("lsd: on Gaussian noise, at most about one false detection per image", "[lsd]") {
    SplitMix64 rng{12345};
    const int images = 24;
    std::size_t total = 0;
    for (int i = 0; i < images; ++i) {
        GrayImage im(128, 128, 0);
        for (auto& v : im.px)
            v = static_cast<std::uint8_t>(std::clamp(128.0 + 40.0 * rng.gaussian(), 0.0, 255.0));
        total += detect(im).size();
    }
    INFO(total << " detections in " << images << " noise images");
    CHECK(static_cast<double>(total) / images <= 1.0);
}

TEST_CASE("lsd: mirroring and 90-degree rotation give the mirrored / rotated segments", "[lsd]") {
    // Sizes = 1 (mod 5), so that the 0.8 sampling grid is itself symmetric.
    const int w = 156, h = 121;
    SplitMix64 rng{777};
    for (int trial = 0; trial < 6; ++trial) {
        const GrayImage im = random_shapes(rng, w, h);
        const std::vector<Segment> base = detect(im);
        REQUIRE(!base.empty());
        for (const bool rotate : {false, true}) {
            GrayImage t(rotate ? h : w, rotate ? w : h, 0);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    if (rotate)
                        t.at(h - 1 - y, x) = im.px[static_cast<std::size_t>(y) * w + x];
                    else
                        t.at(w - 1 - x, y) = im.px[static_cast<std::size_t>(y) * w + x];
                }
            std::vector<Segment> expected;
            for (const Segment& s : base) expected.push_back(transform(s, w, h, rotate));
            const std::vector<Segment> got = detect(t);
            INFO("trial " << trial << (rotate ? " rotated" : " mirrored"));
            CHECK(got.size() == expected.size());
            // Lines are exactly where they should be; an endpoint may move by one pixel of the
            // scaled image (1.25 px) when a corner pixel, claimed by both sides' regions, goes to
            // the other side because the seed order inside a bin is x-major (LSD's order).
            CHECK(ccm::test_support::matched_fraction(expected, got, 1.3) == 1.0);
            CHECK(ccm::test_support::matched_fraction(expected, got, 0.5) >= 0.75);
            for (const Segment& e : expected) {
                bool on_line = false;
                for (const Segment& g : got)
                    on_line = on_line || (line_distance(g.a, e.a, e.b) <= 0.5 &&
                                          line_distance(g.b, e.a, e.b) <= 0.5 &&
                                          std::fabs(length(g) - length(e)) <= 2.6);
                CHECK(on_line);
            }
        }
    }
}

// The agreement measure: the share of LSD 1.6's segments we reproduce with both endpoints within
// 0.5 px (and of ours that LSD 1.6 has), and the difference in counts
// (docs/lsd.md#guarantee-and-proof).
namespace {
void check_agreement_with_lsd16(const std::string& pgm_path, const std::string& txt_path,
                                double min_matched, double max_count_diff) {
    ccm::test_support::GrayPgm img;
    std::vector<Segment> ref, ours;
    REQUIRE(ccm::test_support::read_pgm(pgm_path, img));
    REQUIRE(ccm::test_support::read_lsd_txt(txt_path, ref));
    REQUIRE(ccm::detect_segments(img.view(), LsdOptions{}, ours).ok());
    const double matched = ccm::test_support::matched_fraction(ref, ours, 0.5);
    const double converse = ccm::test_support::matched_fraction(ours, ref, 0.5);
    INFO(pgm_path << ": " << ours.size() << " segments, LSD 1.6 " << ref.size() << ", matched "
                  << matched << ", converse " << converse);
    CHECK(matched >= min_matched);
    CHECK(converse >= min_matched);
    CHECK(std::fabs(static_cast<double>(ours.size()) - static_cast<double>(ref.size())) <=
          max_count_diff * static_cast<double>(ref.size()));
}
}  // namespace

// tests/data holds two of the reference photos with LSD 1.6's output, so this runs on a clean
// clone. On these two the segments are the same, each endpoint within 0.5 px.
TEST_CASE("lsd: agrees with LSD 1.6 on the reference photos in tests/data", "[lsd]") {
    for (const char* name : {"camera", "brick"}) {
        const std::string base = ccm::test_support::repo_data(name);
        check_agreement_with_lsd16(base + ".pgm", base + ".lsd.txt", 1.0, 0.0);
    }
}

// The README's claim, over all 13 reference photos (data outside the repository: skipped without
// it): >= 99.8 % matched both ways and counts within 0.2 % on every photo (measured: 10 of 13
// identical, the lowest 99.84 % on astronaut and scenetext01, one segment fewer each).
TEST_CASE("lsd: agrees with LSD 1.6 on all 13 reference photos", "[lsd][shared]") {
    for (const char* name : ccm::test_support::kReferencePhotos) {
        const std::string base = ccm::test_support::lsd16_reference(name);
        if (base.empty()) continue;
        check_agreement_with_lsd16(base + ".pgm", base + ".lsd.txt", 0.998, 0.002);
    }
}

TEST_CASE("lsd: deterministic, workspace reuse changes nothing, region image consistent", "[lsd]") {
    SplitMix64 rng{99};
    GrayImage a = random_shapes(rng, 141, 96);
    for (auto& v : a.px)
        v = static_cast<std::uint8_t>(std::clamp(v + 8.0 * rng.gaussian(), 0.0, 255.0));
    const GrayImage b = random_shapes(rng, 300, 200);
    ccm::LsdWorkspace ws;
    std::vector<Segment> s1, s2, s3;
    ccm::LsdRegionImage region;
    REQUIRE(ccm::detect_segments(b.view(), LsdOptions{}, s1, ws).ok());  // larger image first
    REQUIRE(ccm::detect_segments(a.view(), LsdOptions{}, s2, ws, &region).ok());
    REQUIRE(ccm::detect_segments(a.view(), LsdOptions{}, s3).ok());
    REQUIRE(s2.size() == s3.size());
    REQUIRE(!s2.empty());
    for (std::size_t i = 0; i < s2.size(); ++i) {
        CHECK(s2[i].a == s3[i].a);
        CHECK(s2[i].b == s3[i].b);
        CHECK(s2[i].log_nfa == s3[i].log_nfa);
    }
    // Scratch memory is linear in the image size (the bound per pixel is tested below); what
    // is kept after a call is at most its peak, and clear() gives everything back.
    CHECK(ws.reserved_bytes() > 0);
    CHECK(ws.reserved_bytes() <= ws.peak_bytes());
    CHECK(ws.peak_bytes() <= 11 * 240 * 160 + 200000);
    ws.clear();
    CHECK(ws.reserved_bytes() == 0);
    CHECK(ws.peak_bytes() == 0);
    CHECK(region.width == static_cast<int>(std::ceil(141 * 0.8)));
    CHECK(region.height == static_cast<int>(std::ceil(96 * 0.8)));
    std::vector<int> count(s2.size() + 1, 0);
    for (const int l : region.labels) {
        REQUIRE(l >= 0);
        REQUIRE(l <= static_cast<int>(s2.size()));
        ++count[static_cast<std::size_t>(l)];
    }
    for (std::size_t i = 1; i < count.size(); ++i) CHECK(count[i] >= 2);
}

// Scratch memory per scaled pixel (docs/lsd.md#what-we-do-differently): the scaled image as
// doubles (8 bytes), a bit of marks and 2 bytes of seed list per pixel with a defined angle,
// plus buffers of a few rows. On strong noise nearly every pixel has a defined angle, so the
// peak sits near the bound; a mark byte per pixel instead of a bit would exceed it by 0.875
// bytes per pixel, four times the slack.
TEST_CASE("lsd: peak scratch memory is 8 bytes and a bit per scaled pixel, and 2 per seed",
          "[lsd]") {
    SplitMix64 rng{2026};
    GrayImage noise(600, 600, 0);
    for (auto& v : noise.px) v = static_cast<std::uint8_t>(rng.next() >> 56);
    std::vector<Segment> segs;
    ccm::LsdWorkspace ws;
    REQUIRE(ccm::detect_segments(noise.view(), LsdOptions{}, segs, ws).ok());
    const double scaled = 480.0 * 480.0;
    CHECK(static_cast<double>(ws.peak_bytes()) > 8.0 * scaled);
    CHECK(static_cast<double>(ws.peak_bytes()) <= (8.0 + 1.0 / 8.0 + 2.0) * scaled + 50000.0);
}

TEST_CASE("lsd: invariants of the output on random images", "[lsd]") {
    SplitMix64 rng{2024};
    for (int trial = 0; trial < 30; ++trial) {
        const int w = 20 + static_cast<int>(rng.uniform() * 140);
        const int h = 20 + static_cast<int>(rng.uniform() * 140);
        GrayImage im = random_shapes(rng, w, h);
        const double noise = rng.uniform() * 30.0;
        for (auto& v : im.px)
            v = static_cast<std::uint8_t>(std::clamp(v + noise * rng.gaussian(), 0.0, 255.0));
        LsdOptions opt;
        if (trial % 3 == 1) opt.scale = 1.0;
        if (trial % 5 == 2) opt.angle_tolerance_deg = 10.0 + 50.0 * rng.uniform();
        std::vector<Segment> segs, again;
        REQUIRE(ccm::detect_segments(im.view(), opt, segs).ok());
        REQUIRE(ccm::detect_segments(im.view(), opt, again).ok());
        REQUIRE(segs.size() == again.size());
        INFO("trial " << trial << ": " << w << "x" << h << ", " << segs.size() << " segments");
        const double p0 = opt.angle_tolerance_deg / 180.0;
        for (std::size_t i = 0; i < segs.size(); ++i) {
            const Segment& s = segs[i];
            // Bit-identical on a second run.
            CHECK(s.a == again[i].a);
            CHECK(s.b == again[i].b);
            CHECK(s.log_nfa == again[i].log_nfa);
            for (const double v : {s.a.x, s.a.y, s.b.x, s.b.y, s.width, s.p, s.log_nfa})
                CHECK(std::isfinite(v));
            // Endpoints come from pixels of the scaled image: inside the image, give or take
            // one scaled pixel.
            for (const Vec2 q : {s.a, s.b}) {
                CHECK(q.x >= -1.5);
                CHECK(q.x <= w + 0.5);
                CHECK(q.y >= -1.5);
                CHECK(q.y <= h + 0.5);
            }
            // Widths shrink in steps of 0.5 scaled pixels, down to 0.5; p = p0 / 2^k, k <= 10.
            CHECK(s.width >= 0.5 / opt.scale - 1e-9);
            double k = std::log2(p0 / s.p);
            CHECK(std::fabs(k - std::round(k)) < 1e-9);
            CHECK(k > -1e-9);
            CHECK(k < 10.5);
            CHECK(s.log_nfa > opt.log_eps);
        }
    }
}

TEST_CASE("lsd: sample types and channels read the same gray image", "[lsd]") {
    SplitMix64 rng{5};
    const GrayImage im = random_shapes(rng, 121, 81);
    const std::vector<Segment> ref = detect(im);
    REQUIRE(!ref.empty());
    const std::size_t n = im.px.size();
    std::vector<float> f(n);
    std::vector<std::uint16_t> u16(n);
    std::vector<std::uint8_t> rgb(3 * n), gray_alpha(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        gray_alpha[2 * i] = im.px[i];
        gray_alpha[2 * i + 1] = static_cast<std::uint8_t>(i * 13);  // alpha is ignored
        f[i] = im.px[i];
        u16[i] = static_cast<std::uint16_t>(im.px[i] * 257);
        rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = im.px[i];
    }
    ccm::ImageView v16;
    v16.data = u16.data();
    v16.width = im.w;
    v16.height = im.h;
    v16.channels = 1;
    v16.stride_bytes = im.w * 2;
    v16.type = ccm::SampleType::u16;
    const ccm::ImageView views[4] = {ccm::make_view_f32(f.data(), im.w, im.h, 1), v16,
                                     ccm::make_view_u8(rgb.data(), im.w, im.h, 3),
                                     ccm::make_view_u8(gray_alpha.data(), im.w, im.h, 2)};
    for (const ccm::ImageView& v : views) {
        std::vector<Segment> got;
        REQUIRE(ccm::detect_segments(v, LsdOptions{}, got).ok());
        REQUIRE(got.size() == ref.size());
        for (std::size_t i = 0; i < got.size(); ++i) {
            CHECK(got[i].a.x == Approx(ref[i].a.x).margin(1e-9));
            CHECK(got[i].b.y == Approx(ref[i].b.y).margin(1e-9));
        }
    }
}

TEST_CASE("lsd: hostile input gives a Status error or an empty result, never a crash", "[lsd]") {
    std::vector<Segment> segs;
    LsdOptions opt;
    SECTION("tiny and degenerate images") {
        for (const auto& wh : {std::pair<int, int>{1, 1}, {1, 200}, {200, 1}, {2, 2}, {3, 700}}) {
            GrayImage im(wh.first, wh.second, 0);
            for (std::size_t i = 0; i < im.px.size(); ++i)
                im.px[i] = static_cast<std::uint8_t>((i * 37) % 256);
            CHECK(ccm::detect_segments(im.view(), opt, segs).ok());
            CHECK(segs.empty());
        }
    }
    SECTION("empty view") {
        ccm::ImageView v;
        CHECK(!ccm::detect_segments(v, opt, segs).ok());
    }
    SECTION("NaN and infinite float samples") {
        for (const float bad :
             {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
            std::vector<float> all(40 * 30, bad);
            ccm::Status st =
                ccm::detect_segments(ccm::make_view_f32(all.data(), 40, 30, 1), opt, segs);
            CHECK(st.code == ccm::StatusCode::invalid_argument);
            std::vector<float> one(40 * 30, 10.0f);
            one[517] = bad;
            st = ccm::detect_segments(ccm::make_view_f32(one.data(), 40, 30, 1), opt, segs);
            CHECK(st.code == ccm::StatusCode::invalid_argument);
            std::vector<float> rgb(3 * 40 * 30, 10.0f);
            rgb[1001] = bad;
            st = ccm::detect_segments(ccm::make_view_f32(rgb.data(), 40, 30, 3), opt, segs);
            CHECK(st.code == ccm::StatusCode::invalid_argument);
            CHECK(segs.empty());
        }
    }
    SECTION("options outside their domain") {
        const GrayImage im(32, 32, 9);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        auto bad = [&](LsdOptions o) {
            const ccm::Status st = ccm::detect_segments(im.view(), o, segs);
            CHECK(st.code == ccm::StatusCode::invalid_argument);
            CHECK(!st.message.empty());
        };
        for (const double v : {0.0, -1.0, nan}) {
            LsdOptions o;
            o.scale = v;
            bad(o);
            o = {};
            o.sigma_scale = v;
            bad(o);
            o = {};
            o.angle_tolerance_deg = v;
            bad(o);
        }
        LsdOptions o;
        o.quant = -0.5;
        bad(o);
        o = {};
        o.angle_tolerance_deg = 180.0;
        bad(o);
        o = {};
        o.density_threshold = 1.5;
        bad(o);
        o = {};
        o.density_threshold = -0.1;
        bad(o);
        o = {};
        o.n_bins = 0;
        bad(o);
        o = {};
        o.n_bins = -5;
        bad(o);
        o = {};
        o.log_eps = std::numeric_limits<double>::infinity();
        bad(o);
    }
    SECTION("huge scale is refused before allocating") {
        const GrayImage im(64, 64, 9);
        LsdOptions o;
        o.scale = 1e6;
        CHECK(ccm::detect_segments(im.view(), o, segs).code == ccm::StatusCode::limit_exceeded);
        o.scale = 1e300;
        CHECK(ccm::detect_segments(im.view(), o, segs).code == ccm::StatusCode::limit_exceeded);
        // A tiny scale or a huge sigma_scale asks for an absurdly wide Gaussian kernel.
        o.scale = 1e-12;
        CHECK(ccm::detect_segments(im.view(), o, segs).code == ccm::StatusCode::limit_exceeded);
        o.scale = 1e-300;
        CHECK(ccm::detect_segments(im.view(), o, segs).code == ccm::StatusCode::limit_exceeded);
        o.scale = 0.8;
        o.sigma_scale = 1e12;
        CHECK(ccm::detect_segments(im.view(), o, segs).code == ccm::StatusCode::limit_exceeded);
    }
    SECTION("unusual but valid options still work") {
        GrayImage im(61, 41, 30);
        for (int y = 10; y < 30; ++y)
            for (int x = 15; x < 45; ++x) im.at(x, y) = 220;
        const double tolerances[] = {1.0, 60.0, 120.0, 179.0};
        for (const double ang : tolerances) {
            LsdOptions o;
            o.angle_tolerance_deg = ang;
            CHECK(ccm::detect_segments(im.view(), o, segs).ok());
        }
        LsdOptions o;
        o.n_bins = 1 << 30;  // more bins than pixels: comparison-sort path
        std::vector<Segment> many, few;
        CHECK(ccm::detect_segments(im.view(), o, many).ok());
        o.n_bins = 1;
        CHECK(ccm::detect_segments(im.view(), o, few).ok());
        o = {};
        o.scale = 2.0;
        CHECK(ccm::detect_segments(im.view(), o, segs).ok());
        CHECK(segs.size() >= 4);
        o = {};
        o.scale = 1.0;
        o.quant = 0.0;
        o.density_threshold = 1.0;
        o.log_eps = 50.0;
        CHECK(ccm::detect_segments(im.view(), o, segs).ok());
        o = {};
        o.scale = 1e-3;  // scales the image to 1 x 1
        CHECK(ccm::detect_segments(im.view(), o, segs).ok());
        CHECK(segs.empty());
    }
}

#ifdef CCM_EXE
TEST_CASE("lsd: ccm lsd writes LSD 1.6's text format", "[lsd]") {
    const std::string pgm = ccm::test_support::repo_data("camera.pgm");
    ccm::test_support::GrayPgm img;
    REQUIRE(ccm::test_support::read_pgm(pgm, img));
    const std::string dir = ccm_test::make_temp_dir("lsd");
    const std::string out = dir + "/out.txt";
    const ccm_test::CommandResult r = ccm_test::run_command(
        ccm_test::shell_quote(CCM_EXE) + " lsd " + ccm_test::shell_quote(pgm) + " " +
        ccm_test::shell_quote(out) + " -S " + ccm_test::shell_quote(dir + "/out.svg") + " -R " +
        ccm_test::shell_quote(dir + "/reg.pgm"));
    REQUIRE(r.exit_code == 0);
    std::vector<Segment> from_cli, direct;
    REQUIRE(ccm::test_support::read_lsd_txt(out, from_cli));
    REQUIRE(ccm::detect_segments(img.view(), LsdOptions{}, direct).ok());
    REQUIRE(from_cli.size() == direct.size());
    for (std::size_t i = 0; i < direct.size(); ++i) {
        CHECK(from_cli[i].a.x == Approx(direct[i].a.x).margin(1e-6));
        CHECK(from_cli[i].log_nfa == Approx(direct[i].log_nfa).margin(1e-6));
    }
    const ccm_test::CommandResult stdout_run = ccm_test::run_command(
        ccm_test::shell_quote(CCM_EXE) + " lsd -a 30 " + ccm_test::shell_quote(pgm) + " -");
    CHECK(stdout_run.exit_code == 0);
    CHECK(!stdout_run.output.empty());
    CHECK(ccm_test::run_command(ccm_test::shell_quote(CCM_EXE) + " lsd --help").exit_code == 0);
    CHECK(ccm_test::run_command(ccm_test::shell_quote(CCM_EXE) + " lsd -z 1 a b", true).exit_code ==
          2);
    CHECK(
        ccm_test::run_command(
            ccm_test::shell_quote(CCM_EXE) + " lsd -s 0 " + ccm_test::shell_quote(pgm) + " -", true)
            .exit_code == 1);
    CHECK(ccm_test::run_command(ccm_test::shell_quote(CCM_EXE) + " lsd " +
                                    ccm_test::shell_quote(dir + "/missing.png") + " -",
                                true)
              .exit_code == 1);
}
#endif
