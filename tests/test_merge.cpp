// tests/test_merge.cpp — convex merging (paper Algorithm 4; ccm/merge.hpp): known answers,
// property tests on seeded random triangulations, the validator against broken meshes, and
// hostile input.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/merge.hpp"
#include "ccm/predicates.hpp"
#include "merge/merge_internal.hpp"
#include "support/rng.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace {

using ccm::kNoIndex;
using ccm::TriMesh;
using ccm::Vec2;

using ccm::testing::SplitMix64;

// Fills neighbours from the triangles (edge map) and marks boundary edges constrained; `cons`
// lists undirected vertex pairs to mark constrained as well.
void finish_mesh(TriMesh& m, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& cons = {}) {
    const std::size_t nt = m.triangles.size();
    m.neighbours.assign(nt, {kNoIndex, kNoIndex, kNoIndex});
    m.constrained.assign(nt, {false, false, false});
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<std::uint32_t, int>> edges;
    for (std::uint32_t t = 0; t < nt; ++t) {
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t a = m.triangles[t][(i + 1) % 3], b = m.triangles[t][(i + 2) % 3];
            auto it = edges.find({b, a});
            if (it != edges.end()) {
                m.neighbours[t][i] = it->second.first;
                m.neighbours[it->second.first][it->second.second] = t;
            } else {
                edges[{a, b}] = {t, i};
            }
        }
    }
    for (std::uint32_t t = 0; t < nt; ++t) {
        for (int i = 0; i < 3; ++i) {
            std::uint32_t a = m.triangles[t][(i + 1) % 3], b = m.triangles[t][(i + 2) % 3];
            if (a > b) std::swap(a, b);
            bool c = m.neighbours[t][i] == kNoIndex;
            for (const auto& e : cons) c = c || (e.first == a && e.second == b);
            m.constrained[t][i] = c;
        }
    }
}

// A jittered (nx+1) x (ny+1) grid over [0, W] x [0, H], cells split along a random diagonal;
// border vertices stay on the border. Some grid lines are made constrained (graph G), and G is
// returned with the border added.
struct Random {
    TriMesh mesh;
    ccm::Pslg graph;
    double width, height;
};

Random random_mesh(std::uint64_t seed, int nx, int ny, double jitter) {
    SplitMix64 rng{seed};
    Random r;
    r.width = nx * 4.0;
    r.height = ny * 4.0;
    const auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
    for (int j = 0; j <= ny; ++j) {
        for (int i = 0; i <= nx; ++i) {
            double x = i * 4.0, y = j * 4.0;
            if (i > 0 && i < nx) x += (rng.uniform() - 0.5) * jitter;
            if (j > 0 && j < ny) y += (rng.uniform() - 0.5) * jitter;
            r.mesh.vertices.push_back({x, y});
        }
    }
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            // Positive orientation in (x, y): a(0,0) b(1,0) c(1,1) is a left turn.
            if (rng.next() & 1) {
                r.mesh.triangles.push_back({a, b, c});
                r.mesh.triangles.push_back({a, c, d});
            } else {
                r.mesh.triangles.push_back({a, b, d});
                r.mesh.triangles.push_back({b, c, d});
            }
        }
    }
    // Constrained chains: a few horizontal runs of grid edges.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> cons;
    r.graph.vertices = r.mesh.vertices;
    for (int k = 0; k < 3; ++k) {
        const int j = 1 + static_cast<int>(rng.next() % static_cast<std::uint64_t>(ny - 1));
        const int i0 = static_cast<int>(rng.next() % static_cast<std::uint64_t>(nx));
        const int len = 1 + static_cast<int>(rng.next() % 4);
        for (int i = i0; i < std::min(nx, i0 + len); ++i) {
            std::uint32_t a = id(i, j), b = id(i + 1, j);
            r.graph.segments.push_back({a, b});
            if (a > b) std::swap(a, b);
            cons.emplace_back(a, b);
        }
    }
    for (int i = 0; i < nx; ++i) {
        r.graph.segments.push_back({id(i, 0), id(i + 1, 0)});
        r.graph.segments.push_back({id(i, ny), id(i + 1, ny)});
    }
    for (int j = 0; j < ny; ++j) {
        r.graph.segments.push_back({id(0, j), id(0, j + 1)});
        r.graph.segments.push_back({id(nx, j), id(nx, j + 1)});
    }
    finish_mesh(r.mesh, cons);
    return r;
}

double min_triangle_angle_deg(const TriMesh& m) {
    double best = 180.0;
    for (const auto& t : m.triangles) {
        for (int i = 0; i < 3; ++i) {
            const Vec2 p = m.vertices[t[(i + 2) % 3]], q = m.vertices[t[i]], r = m.vertices[t[(i + 1) % 3]];
            best = std::min(best, ccm::corner_angle(p, q, r) * 180.0 / ccm::kPi);
        }
    }
    return best;
}

bool same_mesh(const ccm::PolygonMesh& a, const ccm::PolygonMesh& b) {
    if (a.vertices.size() != b.vertices.size() || a.faces != b.faces ||
        a.constrained_edges != b.constrained_edges)
        return false;
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
        if (a.vertices[i] != b.vertices[i]) return false;
    }
    return true;
}

}  // namespace

TEST_CASE("two triangles merge into a square", "[merge]") {
    TriMesh m;
    m.vertices = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    finish_mesh(m);
    ccm::PolygonMesh out;
    ccm::MergeReport rep;
    REQUIRE(ccm::merge_convex(m, {}, out, rep).ok());
    REQUIRE(out.faces.size() == 1);
    CHECK(out.faces[0] == std::vector<std::uint32_t>{0, 1, 2, 3});
    CHECK(rep.merges == 1);
    CHECK(out.constrained_edges.size() == 4);
    const auto v = ccm::validate_convex_mesh(out, 2, 2, nullptr, 45.0);
    CHECK(v.ok());
    CHECK(v.min_angle_deg == Approx(90.0));
}

TEST_CASE("a constrained diagonal is kept", "[merge]") {
    TriMesh m;
    m.vertices = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    finish_mesh(m, {{0, 2}});
    ccm::PolygonMesh out;
    ccm::MergeReport rep;
    REQUIRE(ccm::merge_convex(m, {}, out, rep).ok());
    CHECK(out.faces.size() == 2);
    CHECK(out.constrained_edges.size() == 5);
}

TEST_CASE("a fan does not merge past convexity without perturbation", "[merge]") {
    // Four triangles around the centre of a square: any merge makes the centre a straight
    // vertex of degree 3, which is not strictly convex, so pass 1 merges nothing. Pass 2 may move
    // the free centre (and then cut it away), giving the square.
    TriMesh m;
    m.vertices = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
    m.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    finish_mesh(m);
    ccm::MergeOptions opt;
    opt.perturb = false;
    ccm::PolygonMesh out;
    ccm::MergeReport rep;
    REQUIRE(ccm::merge_convex(m, opt, out, rep).ok());
    CHECK(out.faces.size() == 4);
    CHECK(ccm::validate_convex_mesh(out, 2, 2, nullptr, 45.0).ok());

    opt.perturb = true;
    REQUIRE(ccm::merge_convex(m, opt, out, rep).ok());
    CHECK(out.faces.size() == 1);
    CHECK(out.vertices.size() == 4);
    CHECK(rep.max_move_px <= opt.perturb_distance_px);
    CHECK(ccm::validate_convex_mesh(out, 2, 2, nullptr, 45.0).ok());

    // With the centre on a constrained diagonal it may only be nudged by a rounding-sized step
    // (collinear_tolerance_px) across the diagonal, which lets one side merge; then it is a
    // straight degree-2 vertex of the graph edge and goes: the two triangles of the diagonal.
    finish_mesh(m, {{0, 4}, {2, 4}});
    REQUIRE(ccm::merge_convex(m, opt, out, rep).ok());
    CHECK(out.faces.size() == 2);
    CHECK(out.vertices.size() == 4);
    CHECK(rep.max_move_px <= opt.collinear_tolerance_px);
    opt.collinear_tolerance_px = 0;  // no nudging: every merge would leave a straight degree-3 vertex
    REQUIRE(ccm::merge_convex(m, opt, out, rep).ok());
    CHECK(out.faces.size() == 4);
    CHECK(rep.moved_vertices == 0);
    CHECK(ccm::validate_convex_mesh(out, 2, 2, nullptr, 45.0).ok());
}

TEST_CASE("a straight degree-2 vertex on the border is removed", "[merge]") {
    // (1, 0) lies on the bottom border: once both triangles below the apex merge, it is straight.
    TriMesh m;
    m.vertices = {{0, 0}, {1, 0}, {2, 0}, {1, 2}};
    m.vertices.push_back({2, 2});
    m.vertices.push_back({0, 2});
    m.triangles = {{0, 1, 3}, {1, 2, 3}, {2, 4, 3}, {0, 3, 5}};
    finish_mesh(m);
    ccm::PolygonMesh out;
    ccm::MergeReport rep;
    REQUIRE(ccm::merge_convex(m, {}, out, rep).ok());
    const auto v = ccm::validate_convex_mesh(out, 2, 2, nullptr, 20.0);
    CHECK(v.ok());
    CHECK(out.faces.size() == 1);
    CHECK(out.vertices.size() == 4);
    CHECK(rep.removed_straight >= 1);
}

TEST_CASE("a rounded Steiner point on a graph edge goes, the edge stays", "[merge]") {
    // c1 on the left border, c2 on the right one, w their rounded midpoint (a few ulps off the
    // line c1-c2, on either side); the chain c1-w-c2 is constrained. Both sides merge into one
    // quadrilateral each, and w, straight up to rounding, is removed.
    SplitMix64 rng{7};
    int off_line = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const Vec2 c1{0.0, 0.5 + 3.0 * rng.uniform()}, c2{4.0, 0.5 + 3.0 * rng.uniform()};
        const Vec2 w = 0.5 * (c1 + c2);
        if (ccm::orient2d(c1, w, c2) != 0) ++off_line;
        TriMesh m;
        m.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, c1, c2, w};
        m.triangles = {{0, 1, 6}, {0, 6, 4}, {1, 5, 6}, {4, 6, 3}, {6, 2, 3}, {6, 5, 2}};
        finish_mesh(m, {{4, 6}, {5, 6}});
        ccm::PolygonMesh out;
        ccm::MergeReport rep;
        REQUIRE(ccm::merge_convex(m, {}, out, rep).ok());
        CHECK(out.faces.size() == 2);
        CHECK(out.vertices.size() == 6);
        ccm::Pslg g;
        g.vertices = m.vertices;
        g.segments = {{4, 6}, {6, 5}};
        const auto v = ccm::validate_convex_mesh(out, 4, 4, &g, 10.0);
        INFO(v.first_problem());
        CHECK(v.ok());
    }
    CHECK(off_line > 20);  // the test does exercise the rounding case
}

TEST_CASE("a strip between two graph lines with rounded Steiner points merges to one face", "[merge]") {
    // Two nearly parallel constrained chains c1-w1-c2 and d1-w2-d2 (w rounded midpoints); the
    // strip between them is two quadrilaterals split into triangles, whose merge must remove
    // both w1 and w2 at once (regression: the first removal used to be refused because the
    // merged face was still reflex, by rounding, at the second).
    SplitMix64 rng{11};
    int both_off = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const Vec2 c1{0.0, 0.5 + rng.uniform()}, c2{4.0, 0.5 + rng.uniform()};
        const Vec2 d1{0.0, 2.5 + rng.uniform()}, d2{4.0, 2.5 + rng.uniform()};
        const Vec2 w1 = 0.5 * (c1 + c2), w2 = 0.5 * (d1 + d2);
        if (ccm::orient2d(c1, w1, c2) != 0 && ccm::orient2d(d1, w2, d2) != 0) ++both_off;
        TriMesh m;
        m.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, c1, c2, d1, d2, w1, w2};
        m.triangles = {{0, 1, 8}, {0, 8, 4}, {1, 5, 8}, {4, 8, 9}, {4, 9, 6},
                       {8, 5, 7}, {8, 7, 9}, {6, 9, 3}, {9, 2, 3}, {9, 7, 2}};
        finish_mesh(m, {{4, 8}, {5, 8}, {6, 9}, {7, 9}});
        ccm::PolygonMesh out;
        ccm::MergeReport rep;
        REQUIRE(ccm::merge_convex(m, {}, out, rep).ok());
        CHECK(out.faces.size() == 3);
        CHECK(out.vertices.size() == 8);
        ccm::Pslg g;
        g.vertices = m.vertices;
        g.segments = {{4, 8}, {8, 5}, {6, 9}, {9, 7}};
        const auto v = ccm::validate_convex_mesh(out, 4, 4, &g, 5.0);
        INFO(v.first_problem());
        CHECK(v.ok());
    }
    CHECK(both_off > 20);
}

TEST_CASE("merge property: random jittered grids", "[merge]") {
    std::size_t moved_total = 0, cut_total = 0, stars_total = 0, faces_total[2] = {0, 0};
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        const int nx = 3 + static_cast<int>(seed % 7), ny = 3 + static_cast<int>((seed * 7) % 5);
        const double jitter = (seed % 3 == 0) ? 0.0 : 1.6;  // exact grids: many straight vertices
        Random r = random_mesh(seed, nx, ny, jitter);
        const double tri_min = min_triangle_angle_deg(r.mesh);
        for (int perturb = 0; perturb < 2; ++perturb) {
            ccm::MergeOptions opt;
            opt.perturb = perturb != 0;
            ccm::PolygonMesh out, again;
            ccm::MergeReport rep, rep2;
            REQUIRE(ccm::merge_convex(r.mesh, opt, out, rep).ok());
            const auto v = ccm::validate_convex_mesh(out, r.width, r.height, &r.graph,
                                                     std::min(opt.min_angle_deg, tri_min));
            INFO("seed " << seed << " perturb " << perturb << ": " << v.first_problem());
            REQUIRE(v.ok());
            CHECK(v.area_sum == Approx(r.width * r.height));
            CHECK(rep.faces == out.faces.size());
            CHECK(rep.faces < r.mesh.triangles.size());
            CHECK(rep.max_move_px <= opt.perturb_distance_px);
            if (perturb) CHECK(rep.faces <= rep.faces_after_merge);
            if (perturb) { moved_total += rep.moved_vertices; cut_total += rep.cut_vertices; }
            stars_total += rep.star_splits;
            faces_total[perturb] += rep.faces;
            REQUIRE(ccm::merge_convex(r.mesh, opt, again, rep2).ok());
            CHECK(same_mesh(out, again));
        }
    }
    // Pass 2 is exercised (moves and cuts happen) and does reduce the count.
    INFO("faces without/with perturbation: " << faces_total[0] << " / " << faces_total[1]
         << ", moves " << moved_total << ", cuts " << cut_total << ", stars " << stars_total);
    CHECK(moved_total > 0);
    CHECK(cut_total > 0);
    CHECK(stars_total > 0);
    CHECK(faces_total[1] < faces_total[0]);
}

TEST_CASE("merge stops at a target face count", "[merge]") {
    Random r = random_mesh(99, 8, 6, 1.2);
    ccm::MergeOptions opt;
    ccm::PolygonMesh out;
    ccm::MergeReport rep;
    REQUIRE(ccm::merge_convex(r.mesh, opt, out, rep).ok());
    const std::size_t least = rep.faces;
    for (std::size_t target : {r.mesh.triangles.size() - 1, std::size_t{50}, least + 3}) {
        opt.target_faces = target;
        REQUIRE(ccm::merge_convex(r.mesh, opt, out, rep).ok());
        CHECK(out.faces.size() == target);
        CHECK(rep.target_reached);
        CHECK(ccm::validate_convex_mesh(out, r.width, r.height, &r.graph, 0.0).ok());
    }
    opt.target_faces = 1;  // unreachable: merge as far as possible and say so
    REQUIRE(ccm::merge_convex(r.mesh, opt, out, rep).ok());
    CHECK_FALSE(rep.target_reached);
    CHECK(rep.faces == out.faces.size());
}

TEST_CASE("validate_convex_mesh finds broken meshes", "[merge]") {
    ccm::PolygonMesh m;
    m.vertices = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
    m.faces = {{0, 1, 2, 3}};
    CHECK(ccm::validate_convex_mesh(m, 2, 2, nullptr, 20).ok());
    SECTION("reversed face") {
        m.faces = {{3, 2, 1, 0}};
        const auto v = ccm::validate_convex_mesh(m, 2, 2, nullptr, 20);
        CHECK_FALSE(v.ok());
        CHECK(v.non_convex_faces == 1);
    }
    SECTION("straight vertex is not strictly convex") {
        m.vertices.push_back({1, 0});
        m.faces = {{0, 5, 1, 2, 3}};
        CHECK(ccm::validate_convex_mesh(m, 2, 2, nullptr, 20).non_convex_faces == 1);
    }
    SECTION("reflex face") {
        m.vertices[4] = {1, 0.5};
        m.faces = {{0, 1, 2, 4}, {0, 4, 2, 3}};
        const auto v = ccm::validate_convex_mesh(m, 2, 2, nullptr, 0);
        CHECK(v.non_convex_faces == 1);
    }
    SECTION("gap") {
        m.faces = {{0, 1, 2}};
        const auto v = ccm::validate_convex_mesh(m, 2, 2, nullptr, 20);
        CHECK(v.area_mismatch);
        CHECK(v.unmatched_edges == 1);
    }
    SECTION("pentagram winds twice") {
        ccm::PolygonMesh s;
        for (int k = 0; k < 5; ++k) {
            const double a = 2 * ccm::kPi * (2 * k) / 5;
            s.vertices.push_back({5 + 4 * std::cos(a), 5 + 4 * std::sin(a)});
        }
        s.faces = {{0, 1, 2, 3, 4}};
        CHECK(ccm::validate_convex_mesh(s, 10, 10, nullptr, 0).non_convex_faces == 1);
    }
    SECTION("small angle and uncovered graph edge") {
        ccm::Pslg g;
        g.vertices = {{0, 0}, {2, 2}};
        g.segments = {{0, 1}};
        const auto v = ccm::validate_convex_mesh(m, 2, 2, &g, 95);
        CHECK(v.small_angles == 4);
        CHECK(v.uncovered_graph_edges == 1);
        m.faces = {{0, 1, 2}, {0, 2, 3}};
        CHECK(ccm::validate_convex_mesh(m, 2, 2, &g, 20).ok());
    }
    SECTION("bad indices and outside vertices") {
        m.faces = {{0, 1, 9}};
        CHECK(ccm::validate_convex_mesh(m, 2, 2, nullptr, 20).bad_indices == 1);
        m.faces = {{0, 1, 1, 2}};
        CHECK(ccm::validate_convex_mesh(m, 2, 2, nullptr, 20).bad_indices == 1);
        m.vertices[4] = {3, 1};
        CHECK(ccm::validate_convex_mesh(m, 2, 2, nullptr, 20).outside_vertices == 1);
    }
}

TEST_CASE("merge_convex rejects hostile input", "[merge]") {
    ccm::PolygonMesh out;
    ccm::MergeReport rep;
    TriMesh m;
    CHECK(ccm::merge_convex(m, {}, out, rep).code == ccm::StatusCode::invalid_argument);
    m.vertices = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    finish_mesh(m);
    TriMesh bad = m;
    bad.vertices[1].x = std::nan("");
    CHECK(ccm::merge_convex(bad, {}, out, rep).code == ccm::StatusCode::invalid_argument);
    bad = m;
    bad.vertices[1].x = HUGE_VAL;
    CHECK(ccm::merge_convex(bad, {}, out, rep).code == ccm::StatusCode::invalid_argument);
    bad = m;
    bad.triangles[0] = {0, 2, 1};  // clockwise
    CHECK(ccm::merge_convex(bad, {}, out, rep).code == ccm::StatusCode::invalid_argument);
    bad = m;
    bad.triangles[1][2] = 17;
    CHECK(ccm::merge_convex(bad, {}, out, rep).code == ccm::StatusCode::invalid_argument);
    bad = m;
    bad.neighbours[0][1] = 5;
    CHECK(ccm::merge_convex(bad, {}, out, rep).code == ccm::StatusCode::invalid_argument);
    bad = m;
    bad.neighbours.pop_back();
    CHECK(ccm::merge_convex(bad, {}, out, rep).code == ccm::StatusCode::invalid_argument);
    bad = m;
    bad.triangles[1] = {0, 1, 2};  // duplicate triangle: neighbours no longer match
    CHECK_FALSE(ccm::merge_convex(bad, {}, out, rep).ok());
    ccm::MergeOptions opt;
    opt.min_angle_deg = std::nan("");
    CHECK(ccm::merge_convex(m, opt, out, rep).code == ccm::StatusCode::invalid_argument);
    opt = {};
    opt.perturb_distance_px = -1;
    CHECK(ccm::merge_convex(m, opt, out, rep).code == ccm::StatusCode::invalid_argument);
    CHECK(out.faces.empty());
}

// The merge's queue order (longest first, ties by the smaller half-edge) by its radix sort is
// std::sort's with QueueOrder, on seeded entries: lengths over many binades, from a few distinct
// values (many ties), zero, and sizes around the one-entry and one-digit cases.
TEST_CASE("merge: the queue's radix sort orders as std::sort with QueueOrder", "[merge]") {
    ccm::testing::SplitMix64 rng{20261225};
    std::vector<ccm::merge_detail::QueueEntry> scratch;
    for (int trial = 0; trial < 400; ++trial) {
        const std::size_t n = trial < 5 ? static_cast<std::size_t>(trial) : 1 + rng.below(trial % 7 == 0 ? 20000 : 700);
        const int distinct = trial % 3 == 0 ? 1 + static_cast<int>(rng.below(5)) : 0;  // 0: any length
        std::vector<double> pool;
        for (int k = 0; k < distinct; ++k) pool.push_back(k == 0 ? 0.0 : std::ldexp(rng.uniform(1, 2), static_cast<int>(rng.below(40)) - 20));
        std::vector<ccm::merge_detail::QueueEntry> entries;
        std::uint32_t edge = 0;
        for (std::size_t i = 0; i < n; ++i) {
            edge += 1 + static_cast<std::uint32_t>(rng.below(3));  // increasing, as the merge fills them
            const double length2 = distinct > 0 ? pool[rng.below(static_cast<std::uint32_t>(pool.size()))]
                                                : std::ldexp(rng.uniform(), static_cast<int>(rng.below(60)) - 30);
            entries.push_back({length2, edge, static_cast<std::uint32_t>(rng.below(1000))});
        }
        std::vector<ccm::merge_detail::QueueEntry> expected = entries;
        std::sort(expected.begin(), expected.end(), [](const auto& x, const auto& y) {
            return ccm::merge_detail::QueueOrder()(y, x);
        });
        ccm::merge_detail::sort_longest_first(entries, scratch);
        INFO("trial " << trial << ", " << n << " entries");
        REQUIRE(entries.size() == expected.size());
        bool same = true;
        for (std::size_t i = 0; i < n; ++i)
            same = same && entries[i].length2 == expected[i].length2 && entries[i].edge == expected[i].edge &&
                   entries[i].stamp == expected[i].stamp;
        CHECK(same);
    }
}
