// tests/test_pslg.cpp — segment refinement (CCM Algorithm 3, ccm/pslg.hpp): known answers,
// validator properties over seeded random soups and real LSD output, hostile input.
//
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/pslg.hpp"
#include "ccm/predicates.hpp"
#include "support/lsd_reference.hpp"
#include "support/rng.hpp"
#include "support/data_paths.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using ccm::PslgOptions;
using ccm::PslgReport;
using ccm::SegmentEnds;
using ccm::Vec2;

namespace {

using ccm::testing::SplitMix64;

struct Built {
    ccm::Status status;
    ccm::Pslg graph;
    PslgReport report;
    PslgReport check;
};

Built run(const std::vector<SegmentEnds>& segs, int w, int h, const PslgOptions& o = PslgOptions{}) {
    Built b;
    b.status = ccm::build_pslg_corner_frame(segs, w, h, o, b.graph, b.report);
    if (b.status.ok()) b.check = ccm::validate_pslg_corner_frame(b.graph, w, h, o, segs);
    return b;
}

std::string dump(const std::vector<SegmentEnds>& s) {
    std::ostringstream o;
    o.precision(17);
    for (const SegmentEnds& e : s) o << "{" << e[0].x << "," << e[0].y << "," << e[1].x << "," << e[1].y << "},\n";
    return o.str();
}

std::string problems(const PslgReport& r) {
    std::string s;
    for (const std::string& p : r.problems) s += p + "\n";
    return s;
}

// Index of the vertex at p (within tol), or -1.
int find_vertex(const ccm::Pslg& g, Vec2 p, double tol = 1e-9) {
    for (std::size_t i = 0; i < g.vertices.size(); ++i)
        if (std::fabs(g.vertices[i].x - p.x) <= tol && std::fabs(g.vertices[i].y - p.y) <= tol)
            return static_cast<int>(i);
    return -1;
}

int degree(const ccm::Pslg& g, int v) {
    int d = 0;
    for (const auto& s : g.segments) d += (static_cast<int>(s[0]) == v) + (static_cast<int>(s[1]) == v);
    return d;
}

#define REQUIRE_VALID(b)                          \
    do {                                          \
        REQUIRE((b).status.ok());                 \
        INFO(problems((b).check));                \
        REQUIRE((b).check.ok());                  \
    } while (0)

}  // namespace

// ---------------------------------------------------------------------------------------------
// Known answers

TEST_CASE("pslg: no segments gives the image rectangle", "[pslg]") {
    Built b = run({}, 40, 30);
    REQUIRE_VALID(b);
    CHECK(b.graph.vertices.size() == 4);
    CHECK(b.graph.segments.size() == 4);
    CHECK(find_vertex(b.graph, {40, 30}) >= 0);
    CHECK(b.check.min_angle_deg == Approx(90.0));
}

TEST_CASE("pslg: a near-miss T is extended onto the bar", "[pslg]") {
    Built b = run({{Vec2{10, 50}, Vec2{90, 50}}, {Vec2{50, 10}, Vec2{50, 48}}}, 100, 100);
    REQUIRE_VALID(b);
    CHECK(b.report.t_junctions == 1);
    const int v = find_vertex(b.graph, {50, 50});
    REQUIRE(v >= 0);
    CHECK(degree(b.graph, v) == 3);
    CHECK(b.graph.segments.size() == 4 + 2 + 1);
}

TEST_CASE("pslg: a stem longer than its bar is extended onto it (reverse T)", "[pslg]") {
    Built b = run({{Vec2{40, 50}, Vec2{60, 50}}, {Vec2{50, 10}, Vec2{50, 48}}}, 100, 100);
    REQUIRE_VALID(b);
    CHECK(b.report.reverse_t_junctions == 1);
    const int v = find_vertex(b.graph, {50, 50});
    REQUIRE(v >= 0);
    CHECK(degree(b.graph, v) == 3);
}

TEST_CASE("pslg: a stub overshooting an edge is cut back to a T", "[pslg]") {
    Built b = run({{Vec2{10, 50}, Vec2{90, 50}}, {Vec2{50, 10}, Vec2{50, 51.5}}}, 100, 100);
    REQUIRE_VALID(b);
    CHECK(b.report.t_junctions == 1);
    const int v = find_vertex(b.graph, {50, 50});
    REQUIRE(v >= 0);
    CHECK(degree(b.graph, v) == 3);
}

TEST_CASE("pslg: two near-meeting ends are joined at their lines' intersection (L)", "[pslg]") {
    Built b = run({{Vec2{18, 50}, Vec2{58, 50}}, {Vec2{60, 10}, Vec2{60, 48}}}, 100, 100);
    REQUIRE_VALID(b);
    CHECK(b.report.l_junctions == 1);
    const int v = find_vertex(b.graph, {60, 50});
    REQUIRE(v >= 0);
    CHECK(degree(b.graph, v) == 2);
    CHECK(b.graph.vertices.size() == 4 + 3);
}

TEST_CASE("pslg: a crossing is split at the intersection", "[pslg]") {
    Built b = run({{Vec2{10, 10}, Vec2{90, 90}}, {Vec2{10, 90}, Vec2{90, 10}}}, 100, 100);
    REQUIRE_VALID(b);
    CHECK(b.report.crossings_split == 1);
    const int v = find_vertex(b.graph, {50, 50}, 1e-9);
    REQUIRE(v >= 0);
    CHECK(degree(b.graph, v) == 4);
}

TEST_CASE("pslg: a crossing below phi is cut, not split", "[pslg]") {
    Built b = run({{Vec2{10, 50}, Vec2{90, 50}}, {Vec2{10, 45}, Vec2{90, 55}}}, 100, 100);
    REQUIRE_VALID(b);
    CHECK(b.report.crossings_split == 0);
    CHECK(b.report.crossings_cut == 1);
    CHECK(b.report.segments_shortened == 1);
    CHECK(b.check.min_angle_deg >= 30.0);
}

TEST_CASE("pslg: segments near the border", "[pslg]") {
    SECTION("one parallel to the border within epsilon is covered by it") {
        Built b = run({{Vec2{1, 10}, Vec2{1, 90}}}, 100, 100);
        REQUIRE_VALID(b);
        CHECK(b.report.segments_dropped == 1);
        CHECK(b.graph.segments.size() == 4);
    }
    SECTION("one ending near the border is extended to it") {
        Built b = run({{Vec2{2, 50}, Vec2{50, 50}}}, 100, 100);
        REQUIRE_VALID(b);
        CHECK(b.report.t_junctions == 1);
        const int v = find_vertex(b.graph, {0, 50});
        REQUIRE(v >= 0);
        CHECK(degree(b.graph, v) == 3);
    }
    SECTION("one leaving the image is clipped and joined to the border") {
        Built b = run({{Vec2{-20, 30}, Vec2{50, 30}}}, 100, 100);
        REQUIRE_VALID(b);
        CHECK(find_vertex(b.graph, {0, 30}) >= 0);
    }
    SECTION("one ending near a corner at a shallow angle stays clear of it") {
        Built b = run({{Vec2{2, 1}, Vec2{60, 20}}}, 100, 100);
        REQUIRE_VALID(b);
    }
}

TEST_CASE("pslg: two near-parallel close segments become one", "[pslg]") {
    Built b = run({{Vec2{10, 50}, Vec2{90, 50}}, {Vec2{10, 51.5}, Vec2{90, 51.6}}}, 100, 100);
    REQUIRE_VALID(b);
    CHECK(b.report.segments_dropped == 1);
    CHECK(b.graph.segments.size() == 5);
}

TEST_CASE("pslg: LSD segments are shifted by half a pixel", "[pslg]") {
    std::vector<ccm::Segment> segs(1);
    segs[0].a = {9.5, 49.5};
    segs[0].b = {89.5, 49.5};
    ccm::Pslg g;
    PslgReport rep;
    REQUIRE(ccm::build_pslg(segs, 100, 100, PslgOptions{}, g, rep).ok());
    CHECK(find_vertex(g, {10, 50}) >= 0);
    CHECK(find_vertex(g, {90, 50}) >= 0);
    CHECK(ccm::validate_pslg(g, 100, 100, PslgOptions{}, segs).ok());
}

TEST_CASE("pslg: joins that would make an angle below phi are refused", "[pslg]") {
    SECTION("a T at a shallow angle is cut short of the bar instead") {
        // The stem meets the bar at 20 degrees; its end stops within epsilon of the bar.
        const double c = std::cos(20.0 * ccm::kPi / 180.0), s = std::sin(20.0 * ccm::kPi / 180.0);
        Built b = run({{Vec2{10, 50}, Vec2{190, 50}}, {Vec2{100 - 60 * c, 49.5 - 60 * s}, Vec2{100, 49.5}}},
                      200, 100);
        REQUIRE_VALID(b);
        CHECK(b.report.t_junctions == 0);
        CHECK(b.check.min_angle_deg >= 30.0);
    }
    SECTION("an L corner below phi is not joined") {
        Built b = run({{Vec2{10, 50}, Vec2{98, 50}}, {Vec2{100 - 60 * std::cos(0.35), 53 + 60 * std::sin(0.35)},
                                                       Vec2{100, 53}}},
                      200, 100);
        REQUIRE_VALID(b);
        CHECK(b.report.l_junctions == 0);
    }
    SECTION("an end near an image corner snaps onto it") {
        Built b = run({{Vec2{1, 1}, Vec2{40, 60}}}, 100, 100);
        REQUIRE_VALID(b);
        const int v = find_vertex(b.graph, {0, 0});
        REQUIRE(v >= 0);
        CHECK(degree(b.graph, v) == 3);
    }
    SECTION("lower phi allows what the default refuses") {
        PslgOptions o;
        o.min_graph_angle_deg = 15.0;
        const double c = std::cos(20.0 * ccm::kPi / 180.0), s = std::sin(20.0 * ccm::kPi / 180.0);
        Built b = run({{Vec2{10, 50}, Vec2{190, 50}}, {Vec2{100 - 60 * c, 49.5 - 60 * s}, Vec2{100, 49.5}}},
                      200, 100, o);
        REQUIRE_VALID(b);
        CHECK(b.report.t_junctions == 1);
        CHECK(b.check.min_angle_deg >= 15.0);
    }
}

TEST_CASE("pslg: the validator finds broken graphs", "[pslg]") {
    const PslgOptions o;
    auto rect = [](int w, int h) {
        ccm::Pslg g;
        g.vertices = {Vec2{0, 0}, Vec2{double(w), 0}, Vec2{double(w), double(h)}, Vec2{0, double(h)}};
        g.segments = {{0, 1}, {1, 2}, {2, 3}, {0, 3}};
        return g;
    };
    SECTION("the bare rectangle is valid") { CHECK(ccm::validate_pslg_corner_frame(rect(10, 10), 10, 10, o, {}).ok()); }
    SECTION("a crossing") {
        ccm::Pslg g = rect(10, 10);
        g.vertices.insert(g.vertices.end(), {Vec2{2, 2}, Vec2{8, 8}, Vec2{2, 8}, Vec2{8, 2}});
        g.segments.push_back({4, 5});
        g.segments.push_back({6, 7});
        PslgReport r = ccm::validate_pslg_corner_frame(g, 10, 10, o, {});
        CHECK(r.crossing_edges == 1);
        CHECK_FALSE(r.ok());
    }
    SECTION("a vertex inside another edge, and an overlap") {
        ccm::Pslg g = rect(10, 10);
        g.vertices.insert(g.vertices.end(), {Vec2{2, 5}, Vec2{8, 5}, Vec2{5, 5}, Vec2{5, 9}});
        g.segments.push_back({4, 5});
        g.segments.push_back({6, 7});
        PslgReport r = ccm::validate_pslg_corner_frame(g, 10, 10, o, {});
        CHECK(r.vertices_on_edges == 1);
        g.segments.back() = {4, 6};  // collinear with 4-5, sharing vertex 4
        r = ccm::validate_pslg_corner_frame(g, 10, 10, o, {});
        CHECK(r.crossing_edges == 1);
    }
    SECTION("a small angle, also against the border") {
        ccm::Pslg g = rect(100, 100);
        g.vertices.push_back(Vec2{0, 50});
        g.vertices.push_back(Vec2{60, 40});
        g.segments[3] = {0, 4};
        g.segments.push_back({4, 3});
        g.segments.push_back({4, 5});
        PslgReport r = ccm::validate_pslg_corner_frame(g, 100, 100, o, {});
        CHECK(r.small_angles == 0);
        g.vertices[5] = Vec2{2, 60};  // 11.3 degrees from the border piece (0,50)-(0,100)
        r = ccm::validate_pslg_corner_frame(g, 100, 100, o, {});
        CHECK(r.small_angles >= 1);
        CHECK(r.min_angle_deg < 30.0);
    }
    SECTION("border gaps, outside and duplicate vertices, bad edges") {
        ccm::Pslg g = rect(10, 10);
        g.vertices.push_back(Vec2{0, 5});  // on the left side but not split into it
        g.vertices.push_back(Vec2{5, 5});
        g.segments.push_back({4, 5});
        PslgReport r = ccm::validate_pslg_corner_frame(g, 10, 10, o, {});
        CHECK(r.border_gaps >= 1);
        g = rect(10, 10);
        g.vertices.push_back(Vec2{11, 5});
        g.vertices.push_back(Vec2{10, 10});
        g.segments.push_back({4, 4});
        g.segments.push_back({0, 1});
        r = ccm::validate_pslg_corner_frame(g, 10, 10, o, {});
        CHECK(r.outside_vertices == 1);
        CHECK(r.duplicate_vertices == 1);
        CHECK(r.bad_edges == 2);
    }
    SECTION("an uncovered segment") {
        std::vector<SegmentEnds> s = {{Vec2{20, 20}, Vec2{80, 20}}};
        PslgReport r = ccm::validate_pslg_corner_frame(rect(100, 100), 100, 100, o, s);
        CHECK(r.uncovered_segments == 1);
        CHECK(r.max_distance_px[0] >= 3.0);
        s = {{Vec2{20, 2}, Vec2{80, 2.5}}};  // within epsilon of the border
        r = ccm::validate_pslg_corner_frame(rect(100, 100), 100, 100, o, s);
        CHECK(r.ok());
        CHECK(r.max_distance_px[0] == Approx(2.5));
    }
}

// ---------------------------------------------------------------------------------------------
// Hostile input

TEST_CASE("pslg: hostile input", "[pslg]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    ccm::Pslg g;
    PslgReport rep;
    SECTION("non-finite endpoints name the segment") {
        std::vector<SegmentEnds> s = {{Vec2{1, 1}, Vec2{5, 5}}, {Vec2{nan, 1}, Vec2{5, 5}}};
        ccm::Status st = ccm::build_pslg_corner_frame(s, 10, 10, PslgOptions{}, g, rep);
        CHECK(st.code == ccm::StatusCode::invalid_argument);
        CHECK(st.message.find("segment 1") != std::string::npos);
        s[1] = {Vec2{1, 1}, Vec2{5, -inf}};
        CHECK(ccm::build_pslg_corner_frame(s, 10, 10, PslgOptions{}, g, rep).code ==
              ccm::StatusCode::invalid_argument);
    }
    SECTION("bad sizes and options") {
        CHECK(ccm::build_pslg_corner_frame({}, 0, 10, PslgOptions{}, g, rep).code ==
              ccm::StatusCode::invalid_argument);
        CHECK(ccm::build_pslg_corner_frame({}, 10, -3, PslgOptions{}, g, rep).code ==
              ccm::StatusCode::invalid_argument);
        CHECK(ccm::build_pslg_corner_frame({}, 1 << 30, 10, PslgOptions{}, g, rep).code ==
              ccm::StatusCode::limit_exceeded);
        PslgOptions o;
        o.min_distance_px = nan;
        CHECK(ccm::build_pslg_corner_frame({}, 10, 10, o, g, rep).code == ccm::StatusCode::invalid_argument);
        o = PslgOptions{};
        o.min_graph_angle_deg = 0.0;
        CHECK(ccm::build_pslg_corner_frame({}, 10, 10, o, g, rep).code == ccm::StatusCode::invalid_argument);
        o = PslgOptions{};
        o.limits.max_segments = 1;
        std::vector<SegmentEnds> two(2, SegmentEnds{Vec2{1, 1}, Vec2{5, 5}});
        CHECK(ccm::build_pslg_corner_frame(two, 10, 10, o, g, rep).code == ccm::StatusCode::limit_exceeded);
    }
    SECTION("degenerate segments validate") {
        std::vector<SegmentEnds> s = {
            {Vec2{5, 5}, Vec2{5, 5}},        // zero length
            {Vec2{-5, -5}, Vec2{-1, -9}},    // outside
            {Vec2{10, 10}, Vec2{40, 30}},    // duplicated
            {Vec2{10, 10}, Vec2{40, 30}},    //
            {Vec2{40, 30}, Vec2{10, 10}},    // reversed duplicate
            {Vec2{10, 60}, Vec2{50, 60}},    // collinear overlapping
            {Vec2{30, 60}, Vec2{70, 60}},    //
            {Vec2{20, 60}, Vec2{25, 60}},    //
            {Vec2{0, 0}, Vec2{100, 100}},    // through a corner, along the border
            {Vec2{0, 80}, Vec2{100, 80}},    //
            {Vec2{0, 100}, Vec2{100, 100}},  //
        };
        Built b = run(s, 100, 100);
        REQUIRE_VALID(b);
        CHECK(b.report.ignored_segments == 2);
    }
    SECTION("tiny and thin images") {
        std::vector<SegmentEnds> s = {{Vec2{0.2, 0.2}, Vec2{0.8, 0.9}}, {Vec2{-3, 0.5}, Vec2{4, 0.5}}};
        Built one = run(s, 1, 1);
        REQUIRE_VALID(one);
        CHECK(one.report.segments_dropped >= 1);  // all within epsilon of the border
        std::vector<SegmentEnds> t = {{Vec2{0.5, 10}, Vec2{0.5, 900}}, {Vec2{-1, 500}, Vec2{3, 501}}};
        Built thin = run(t, 1, 1000);
        REQUIRE_VALID(thin);
    }
    SECTION("huge finite coordinates are clipped") {
        std::vector<SegmentEnds> s = {{Vec2{-1e300, 50}, Vec2{1e300, 50}}, {Vec2{50, -1e300}, Vec2{50, 1e300}},
                                      {Vec2{1e-300, 1e-300}, Vec2{3e-300, 5e-300}}};
        Built b = run(s, 100, 100);
        REQUIRE_VALID(b);
        CHECK(b.report.crossings_split == 1);
    }
    SECTION("a star of many segments through one point") {
        std::vector<SegmentEnds> s;
        for (int i = 0; i < 200; ++i) {
            const double a = 0.0314159 * i;
            s.push_back({Vec2{100 - 80 * std::cos(a), 100 - 80 * std::sin(a)},
                         Vec2{100 + 80 * std::cos(a), 100 + 80 * std::sin(a)}});
        }
        Built b = run(s, 200, 200);
        REQUIRE_VALID(b);
    }
    SECTION("all collinear overlapping") {
        std::vector<SegmentEnds> s;
        for (int i = 0; i < 50; ++i) s.push_back({Vec2{1.0 + i, 40.0}, Vec2{20.0 + 1.5 * i, 40.0}});
        Built b = run(s, 120, 80);
        REQUIRE_VALID(b);
    }
}

// ---------------------------------------------------------------------------------------------
// Properties

namespace {
std::vector<SegmentEnds> random_soup(SplitMix64& rng, int w, int h, int n, bool lattice) {
    std::vector<SegmentEnds> s;
    for (int i = 0; i < n; ++i) {
        Vec2 a{rng.range(-5, w + 5), rng.range(-5, h + 5)};
        const double len = rng.uniform() < 0.3 ? rng.range(0, 8) : rng.range(2, 0.7 * std::max(w, h));
        const double ang = rng.range(0, 6.283185307179586);
        Vec2 b{a.x + len * std::cos(ang), a.y + len * std::sin(ang)};
        if (lattice) {  // degenerate on purpose: shared endpoints, collinear, on the border
            a = {std::round(a.x / 4) * 4, std::round(a.y / 4) * 4};
            b = {std::round(b.x / 4) * 4, std::round(b.y / 4) * 4};
        }
        s.push_back({a, b});
        if (rng.uniform() < 0.1 && !s.empty()) {  // a near-copy of an earlier one
            SegmentEnds c = s[static_cast<std::size_t>(rng.below_int(static_cast<int>(s.size())))];
            c[0].x += rng.range(-2, 2);
            c[1].y += rng.range(-2, 2);
            s.push_back(c);
        }
    }
    return s;
}
}  // namespace

TEST_CASE("pslg: random soups validate", "[pslg]") {
    SplitMix64 rng{12345};
    std::size_t junctions = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const int w = 20 + rng.below_int(180);
        const int h = 20 + rng.below_int(180);
        const int n = rng.below_int(40);
        const bool lattice = trial % 3 == 0;
        PslgOptions o;
        if (trial % 5 == 1) o.min_graph_angle_deg = 10.0 + rng.range(0, 50);
        if (trial % 7 == 2) o.min_distance_px = 1.0 + rng.range(0, 5);
        if (trial % 11 == 3) o.vertex_clearance_px = 0.05 + rng.range(0, 0.6);
        if (trial % 13 == 4) o.cut_fraction = 0.3 + rng.range(0, 0.69);
        if (o.vertex_clearance_px > o.cut_fraction * o.min_distance_px)
            o.vertex_clearance_px = o.cut_fraction * o.min_distance_px;
        o.report_distances = trial % 4 == 0;  // coverage is checked exactly either way
        std::vector<SegmentEnds> s = random_soup(rng, w, h, n, lattice);
        Built b = run(s, w, h, o);
        REQUIRE(b.status.ok());
        if (!b.check.ok()) {
            FAIL("trial " << trial << " " << w << "x" << h << " eps " << o.min_distance_px << " phi "
                          << o.min_graph_angle_deg << "\n" << problems(b.check) << dump(s));
        }
        junctions += b.report.t_junctions + b.report.l_junctions + b.report.crossings_split;
    }
    CHECK(junctions > 700);
}

TEST_CASE("pslg: the build is deterministic and its distances agree with the validator", "[pslg]") {
    SplitMix64 rng{777};
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<SegmentEnds> s = random_soup(rng, 150, 100, 60, false);
        Built a = run(s, 150, 100);
        Built b = run(s, 150, 100);
        REQUIRE(a.status.ok());
        REQUIRE(a.graph.segments == b.graph.segments);
        REQUIRE(a.graph.vertices.size() == b.graph.vertices.size());
        for (std::size_t i = 0; i < a.graph.vertices.size(); ++i) REQUIRE(a.graph.vertices[i] == b.graph.vertices[i]);
        REQUIRE(a.report.max_distance_px == a.check.max_distance_px);
        for (double d : a.report.max_distance_px) CHECK(d <= 3.0 + 1e-6);
    }
}

TEST_CASE("pslg: vertices keep their clearance from other edges", "[pslg]") {
    SplitMix64 rng{4242};
    for (int trial = 0; trial < 300; ++trial) {
        const int w = 40 + rng.below_int(120);
        const int h = 40 + rng.below_int(120);
        std::vector<SegmentEnds> s = random_soup(rng, w, h, 10 + rng.below_int(40), trial % 2 == 0);
        PslgOptions o;
        o.report_distances = false;
        Built b = run(s, w, h, o);
        REQUIRE_VALID(b);
        const double bound = o.vertex_clearance_px * std::sin(o.min_graph_angle_deg * ccm::kPi / 180.0);
        double worst = 1e300;
        for (std::size_t v = 0; v < b.graph.vertices.size(); ++v) {
            for (const auto& e : b.graph.segments) {
                if (e[0] == v || e[1] == v) continue;
                const Vec2 p = b.graph.vertices[v], a = b.graph.vertices[e[0]], c = b.graph.vertices[e[1]];
                const Vec2 ac = c - a;
                double t = ccm::dot(p - a, ac) / ccm::dot(ac, ac);
                t = std::min(1.0, std::max(0.0, t));
                const Vec2 q = a + t * ac;
                worst = std::min(worst, std::hypot(p.x - q.x, p.y - q.y));
            }
        }
        INFO("trial " << trial);
        CHECK(worst >= bound * (1.0 - 1e-6));
    }
}

TEST_CASE("pslg: rebuilding from the graph's own edges validates", "[pslg]") {
    SplitMix64 rng{31337};
    for (int trial = 0; trial < 200; ++trial) {
        const int w = 40 + rng.below_int(160);
        const int h = 40 + rng.below_int(160);
        std::vector<SegmentEnds> s = random_soup(rng, w, h, rng.below_int(40), trial % 3 == 0);
        PslgOptions o;
        o.report_distances = false;
        Built a = run(s, w, h, o);
        REQUIRE_VALID(a);
        std::vector<SegmentEnds> again;
        for (const auto& e : a.graph.segments) again.push_back({a.graph.vertices[e[0]], a.graph.vertices[e[1]]});
        Built b = run(again, w, h, o);
        INFO("trial " << trial << "\n" << problems(b.check));
        REQUIRE_VALID(b);
        // Nothing new to join: the second pass does not grow the graph by more than a few joins.
        CHECK(b.graph.segments.size() <= a.graph.segments.size() + 2 * (b.report.t_junctions + b.report.l_junctions +
                                                                         b.report.reverse_t_junctions));
    }
}

TEST_CASE("pslg: a clean graph is rebuilt unchanged", "[pslg]") {
    // Segments that already meet exactly at right angles, far from everything else.
    std::vector<SegmentEnds> s = {{Vec2{20, 20}, Vec2{80, 20}}, {Vec2{80, 20}, Vec2{80, 70}},
                                  {Vec2{20, 20}, Vec2{20, 70}}, {Vec2{20, 70}, Vec2{80, 70}},
                                  {Vec2{50, 0}, Vec2{50, 20}}};
    Built a = run(s, 100, 100);
    REQUIRE_VALID(a);
    std::vector<SegmentEnds> again;
    for (const auto& e : a.graph.segments) again.push_back({a.graph.vertices[e[0]], a.graph.vertices[e[1]]});
    Built b = run(again, 100, 100);
    REQUIRE_VALID(b);
    CHECK(b.graph.vertices.size() == a.graph.vertices.size());
    CHECK(b.graph.segments.size() == a.graph.segments.size());
}

TEST_CASE("pslg: 100,000 random segments", "[pslg]") {
    SplitMix64 rng{99};
    std::vector<SegmentEnds> s;
    const int w = 3000, h = 3000;
    for (int i = 0; i < 100000; ++i) {
        Vec2 a{rng.range(0, w), rng.range(0, h)};
        const double len = rng.range(1, 30);
        const double ang = rng.range(0, 6.283185307179586);
        s.push_back({a, Vec2{a.x + len * std::cos(ang), a.y + len * std::sin(ang)}});
    }
    PslgOptions o;
    o.report_distances = false;
    ccm::Pslg g;
    PslgReport rep;
    REQUIRE(ccm::build_pslg_corner_frame(s, w, h, o, g, rep).ok());
    CHECK(g.segments.size() > 50000);
    PslgReport check = ccm::validate_pslg_corner_frame(g, w, h, o, s);
    INFO(problems(check));
    CHECK(check.ok());
}

TEST_CASE("pslg: a dense soup of long segments stops at the work budget with a valid graph", "[pslg]") {
    SplitMix64 rng{5};
    std::vector<SegmentEnds> s;
    for (int i = 0; i < 3000; ++i) {
        Vec2 a{rng.range(0, 400), rng.range(0, 400)};
        const double len = rng.range(100, 400), ang = rng.range(0, 6.283185307179586);
        s.push_back({a, Vec2{a.x + len * std::cos(ang), a.y + len * std::sin(ang)}});
    }
    PslgOptions o;
    o.report_distances = false;
    ccm::Pslg g;
    PslgReport rep;
    const ccm::Status st = ccm::build_pslg_corner_frame(s, 400, 400, o, g, rep);
    REQUIRE(st.code == ccm::StatusCode::budget_exhausted);
    CHECK(st.message.find("not inserted") != std::string::npos);
    CHECK(rep.segments_skipped > 0);
    CHECK(rep.work <= 256u * (3000u + 64u) + 100000u);
    PslgReport check = ccm::validate_pslg_corner_frame(g, 400, 400, o, s);
    INFO(problems(check));
    CHECK(check.crossing_edges == 0);
    CHECK(check.vertices_on_edges == 0);
    CHECK(check.duplicate_vertices == 0);
    CHECK(check.small_angles == 0);
    CHECK(check.border_gaps == 0);
    CHECK(check.outside_vertices == 0);
    CHECK(check.bad_edges == 0);
    CHECK(check.uncovered_segments <= rep.segments_skipped);
}

// ---------------------------------------------------------------------------------------------
// Real LSD output (tests/data/ and the reference set: LSD 1.6 text output and the matching PGM,
// read by support/lsd_reference.hpp)

namespace {
// build_pslg on LSD 1.6's output for one reference photo, then the independent validator.
void check_graph_of_lsd16_output(const std::string& base) {
    int w = 0, h = 0;
    std::vector<ccm::Segment> segs;
    REQUIRE(ccm::test_support::read_pgm_size(base + ".pgm", w, h));
    REQUIRE(ccm::test_support::read_lsd_txt(base + ".lsd.txt", segs));
    ccm::Pslg g;
    PslgReport rep;
    REQUIRE(ccm::build_pslg(segs, w, h, PslgOptions{}, g, rep).ok());
    PslgReport check = ccm::validate_pslg(g, w, h, PslgOptions{}, segs);
    INFO(base << "\n" << problems(check));
    REQUIRE(check.ok());
    CHECK(check.worst_distance_px <= 3.0 + 1e-6);
}
}  // namespace

TEST_CASE("pslg: reference LSD output validates (tests/data)", "[pslg]") {
    for (const char* name : {"camera", "brick"})
        check_graph_of_lsd16_output(ccm::test_support::repo_data(name));
}

TEST_CASE("pslg: reference LSD output validates on all 13 reference photos", "[pslg][shared]") {
    for (const char* name : ccm::test_support::kReferencePhotos) {
        const std::string base = ccm::test_support::lsd16_reference(name);
        if (base.empty()) continue;
        check_graph_of_lsd16_output(base);
    }
}
