// tests/test_coverage.cpp — exact pixel coverage (coverage.hpp): known answers, a per-pixel
// Sutherland–Hodgman oracle on random convex and non-convex polygons (also with vertices on
// pixel corners and edges on pixel lines), the tiling invariants on random meshes, and hostile
// input.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/coverage.hpp"
#include "support/polygon_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

using namespace ccm;
using ccm::testing::GridFaces;
using ccm::testing::SplitMix64;

namespace {

// The face covering pixel p whole, or Coverage::kMixed when the pixel has a list.
std::uint32_t whole_face(const Coverage& c, std::size_t p) {
    const PixelCoverage pc = c.at(p);
    return pc.count == 1 && pc.areas == &Coverage::kUnitArea ? pc.faces[0] : Coverage::kMixed;
}

double area_of(const Coverage& c, std::size_t p, std::uint32_t face) {
    const PixelCoverage pc = c.at(p);
    for (std::uint32_t k = 0; k < pc.count; ++k)
        if (pc.faces[k] == face) return pc.areas[k];
    return 0.0;
}

// Every invariant of a successful coverage, against the oracle; returns the worst oracle error.
double check_mesh_coverage(const PolygonMesh& m, int w, int h, const Coverage& c) {
    double worst = 0;
    std::vector<double> face_sum(m.faces.size(), 0.0);
    for (std::size_t p = 0; p < c.pixel_count(); ++p) {
        const PixelCoverage pc = c.at(p);
        double s = 0;
        for (std::uint32_t k = 0; k < pc.count; ++k) {
            REQUIRE(pc.areas[k] > 0);
            if (k > 0) REQUIRE(pc.faces[k] > pc.faces[k - 1]);
            s += pc.areas[k];
            face_sum[pc.faces[k]] += pc.areas[k];
        }
        REQUIRE(std::fabs(s - 1.0) <= 1e-12);
    }
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        const auto poly = ccm::testing::face_points(m, f);
        REQUIRE(std::fabs(face_sum[f] - ccm::testing::shoelace_area(poly)) <= 1e-9);
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        for (Vec2 q : poly) {
            x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
        }
        for (int y = std::max(0, static_cast<int>(std::floor(y0)) - 1); y < std::min(h, static_cast<int>(y1) + 2); ++y)
            for (int x = std::max(0, static_cast<int>(std::floor(x0)) - 1); x < std::min(w, static_cast<int>(x1) + 2); ++x)
                worst = std::max(worst, std::fabs(area_of(c, static_cast<std::size_t>(y) * w + x, static_cast<std::uint32_t>(f)) -
                                                  ccm::testing::oracle_pixel_area(poly, x, y)));
    }
    return worst;
}

}  // namespace

TEST_CASE("coverage: known answers", "[coverage]") {
    SECTION("one pixel, one face") {
        PolygonMesh m{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1, 2, 3}}, {}};
        Coverage c;
        REQUIRE(compute_coverage(m, 1, 1, {}, c).ok());
        CHECK(whole_face(c, 0) == 0u);
        CHECK(c.mixed_pixel_count() == 0);
    }
    SECTION("a pixel split by its diagonal") {
        PolygonMesh m{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1, 2}, {0, 2, 3}}, {}};
        Coverage c;
        REQUIRE(compute_coverage(m, 1, 1, {}, c).ok());
        CHECK(area_of(c, 0, 0) == 0.5);
        CHECK(area_of(c, 0, 1) == 0.5);
    }
    SECTION("pixel-aligned faces own whole pixels, no boundary entries") {
        const PolygonMesh m = ccm::testing::jittered_grid(12, 8, 4, 2, 0.0, 1, GridFaces::quads);
        Coverage c;
        REQUIRE(compute_coverage(m, 12, 8, {}, c).ok());
        CHECK(c.mixed_pixel_count() == 0);
        CHECK(whole_face(c, 0) == 0u);
        CHECK(whole_face(c, 11) == 3u);
        CHECK(whole_face(c, 4 * 12 + 3) == 5u);
        CHECK(whole_face(c, 7 * 12 + 11) == 7u);
    }
    SECTION("a vertical cut at x = 1.25 in a 3x2 image") {
        PolygonMesh m{{{0, 0}, {1.25, 0}, {3, 0}, {3, 2}, {1.25, 2}, {0, 2}}, {{0, 1, 4, 5}, {1, 2, 3, 4}}, {}};
        Coverage c;
        REQUIRE(compute_coverage(m, 3, 2, {}, c).ok());
        for (int y = 0; y < 2; ++y) {
            CHECK(whole_face(c, y * 3 + 0) == 0u);
            CHECK(area_of(c, y * 3 + 1, 0) == 0.25);
            CHECK(area_of(c, y * 3 + 1, 1) == 0.75);
            CHECK(whole_face(c, y * 3 + 2) == 1u);
        }
    }
}

TEST_CASE("coverage: a row of listed pixels is split into runs of at most kMaxListedRun", "[coverage]") {
    // A horizontal edge through the middle of row 1: all 100 of its pixels have two faces.
    PolygonMesh m{{{0, 0}, {100, 0}, {100, 1.5}, {0, 1.5}, {100, 4}, {0, 4}}, {{1, 2, 3, 0}, {2, 4, 5, 3}}, {}};
    Coverage c;
    const Status st = compute_coverage(m, 100, 4, {}, c);
    INFO(st.message);
    REQUIRE(st.ok());
    REQUIRE(c.has_rows());
    static_assert(Coverage::kMaxListedRun == 16, "row 1 below: 6 runs of 16 pixels and one of 4");
    CHECK(c.row_runs[2] - c.row_runs[1] == 7);
    for (std::uint32_t x = 0; x < 100; ++x) {
        CHECK(area_of(c, 100 + x, 0) == 0.5);
        CHECK(area_of(c, 100 + x, 1) == 0.5);
        CHECK(c.at(100 + x).count == 2);
    }
    CHECK(c.row_runs[1] - c.row_runs[0] == 1);  // rows 0, 2 and 3: one whole run each
    CHECK(whole_face(c, 0) == 0u);
    CHECK(whole_face(c, 399) == 1u);
}

TEST_CASE("coverage: T-junctions (a vertex on a neighbour's edge) tile within rounding", "[coverage]") {
    // Vertex 4 = (2, 1) lies on the edge (0, 0.7)-(4, 1.3) of the top face, which does not list it.
    PolygonMesh m{{{0, 0}, {4, 0}, {4, 1.3}, {0, 0.7}, {2, 1.0}, {2, 2}, {0, 2}, {4, 2}},
                  {{0, 1, 2, 3}, {3, 4, 5, 6}, {4, 2, 7, 5}}, {}};
    Coverage c;
    const Status st = compute_coverage(m, 4, 2, {}, c);
    INFO(st.message);
    REQUIRE(st.ok());
    CHECK(check_mesh_coverage(m, 4, 2, c) <= 1e-12);
}

TEST_CASE("coverage: single polygons agree with the Sutherland-Hodgman oracle", "[coverage]") {
    SplitMix64 rng(20261212);
    const int w = 24, h = 20;
    double worst = 0;
    int tested = 0;
    for (int it = 0; it < 400; ++it) {
        const bool convex = it % 2 == 0;
        const double snap = (it % 5 == 0) ? 1.0 : (it % 5 == 1) ? 0.5 : (it % 5 == 2) ? 0.25 : 0.0;
        const int n = 3 + static_cast<int>(rng.below(12));
        const Vec2 centre{rng.uniform(-3, w + 3), rng.uniform(-3, h + 3)};
        std::vector<Vec2> poly =
            ccm::testing::random_star_polygon(rng, centre, 0.3, convex ? 9.0 : 7.0, n, convex, snap);
        if (it % 7 == 3) std::reverse(poly.begin(), poly.end());  // negatively oriented
        std::vector<PixelArea> areas;
        REQUIRE(polygon_pixel_areas(poly, w, h, areas).ok());
        std::map<std::uint32_t, double> got;
        for (const PixelArea& a : areas) got[a.pixel] += a.area;
        const double sign = ccm::testing::shoelace_area(poly) < 0 ? -1.0 : 1.0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const auto itp = got.find(static_cast<std::uint32_t>(y * w + x));
                const double mine = itp == got.end() ? 0.0 : itp->second;
                worst = std::max(worst, std::fabs(mine - sign * ccm::testing::oracle_pixel_area(poly, x, y)));
            }
        ++tested;
    }
    CHECK(tested == 400);
    CHECK(worst <= 1e-12);
}

TEST_CASE("coverage: polygon_pixel_areas with a reused workspace gives the same areas", "[coverage]") {
    SplitMix64 rng(20261222);
    const int w = 24, h = 20;
    PixelAreaWorkspace workspace;
    int compared = 0;
    for (int it = 0; it < 300; ++it) {
        const int n = 3 + static_cast<int>(rng.below(12));
        const Vec2 centre{rng.uniform(-8, w + 8), rng.uniform(-8, h + 8)};
        std::vector<Vec2> poly = ccm::testing::random_star_polygon(rng, centre, 0.3, 9.0, n, it % 2 == 0, 0.0);
        if (it % 50 == 7) poly[0].x = std::numeric_limits<double>::quiet_NaN();  // refused, workspace kept
        std::vector<PixelArea> fresh, reused;
        const Status a = polygon_pixel_areas(poly, w, h, fresh);
        const Status b = polygon_pixel_areas(poly.data(), poly.size(), w, h, workspace, reused);
        REQUIRE(a.code == b.code);
        REQUIRE(fresh.size() == reused.size());
        for (std::size_t i = 0; i < fresh.size(); ++i) {
            CHECK(fresh[i].pixel == reused[i].pixel);
            CHECK(std::memcmp(&fresh[i].area, &reused[i].area, sizeof(double)) == 0);
        }
        compared += a.ok() && !fresh.empty() ? 1 : 0;
    }
    CHECK(compared > 150);  // most of them reach into the image
}

// The overlay draws its PNG band by band with only each band's rows of a stroke rasterised: the
// entries must be the whole rasterisation's in those rows, bit for bit and in order, for any
// range, also one above, below or across the polygon, and for polygons reaching out of the image.
TEST_CASE("coverage: polygon_pixel_areas_in_rows gives the whole call's entries of those rows", "[coverage]") {
    SplitMix64 rng(20261225);
    const int w = 24, h = 40;
    PixelAreaWorkspace workspace;
    int compared = 0;
    for (int it = 0; it < 2000; ++it) {
        const int n = 3 + static_cast<int>(rng.below(12));
        const Vec2 centre{rng.uniform(-8, w + 8), rng.uniform(-8, h + 8)};
        const double snap = (it % 4 == 0) ? 1.0 : (it % 4 == 1) ? 0.5 : 0.0;
        std::vector<Vec2> poly =
            ccm::testing::random_star_polygon(rng, centre, 0.3, it % 3 == 0 ? 25.0 : 9.0, n, it % 2 == 0, snap);
        if (it % 7 == 3) std::reverse(poly.begin(), poly.end());  // negatively oriented
        std::vector<PixelArea> whole;
        REQUIRE(polygon_pixel_areas(poly.data(), poly.size(), w, h, workspace, whole).ok());
        const int y0 = static_cast<int>(rng.below(h + 4)) - 2;
        const int y1 = y0 + static_cast<int>(rng.below(h / 2));
        std::vector<PixelArea> expected, rows;
        for (const PixelArea& a : whole)
            if (static_cast<int>(a.pixel / w) >= y0 && static_cast<int>(a.pixel / w) < y1) expected.push_back(a);
        REQUIRE(polygon_pixel_areas_in_rows(poly.data(), poly.size(), w, h, y0, y1, workspace, rows).ok());
        INFO("polygon " << it << ", rows " << y0 << " .. " << y1);
        REQUIRE(rows.size() == expected.size());
        for (std::size_t i = 0; i < rows.size(); ++i) {
            CHECK(rows[i].pixel == expected[i].pixel);
            CHECK(std::memcmp(&rows[i].area, &expected[i].area, sizeof(double)) == 0);
        }
        compared += expected.empty() ? 0 : 1;
    }
    CHECK(compared > 400);  // 593 of the 2000 ranges meet their polygon
    std::vector<PixelArea> none;
    const std::vector<Vec2> far{{0, 0}, {std::numeric_limits<double>::infinity(), 0}, {0, 5}};
    CHECK(polygon_pixel_areas_in_rows(far.data(), far.size(), w, h, 0, h, workspace, none).code ==
          StatusCode::invalid_argument);
}

TEST_CASE("coverage: random meshes tile exactly and match the oracle", "[coverage]") {
    const GridFaces kinds[] = {GridFaces::quads, GridFaces::triangles, GridFaces::hexagons, GridFaces::mixed};
    const double snaps[] = {0.0, 1.0, 0.5, 0.125};
    double worst = 0;
    for (std::uint64_t seed = 1; seed <= 24; ++seed) {
        const int w = 17 + static_cast<int>(seed % 5) * 7, h = 13 + static_cast<int>(seed % 3) * 9;
        const int nx = 2 + static_cast<int>(seed % 6), ny = 2 + static_cast<int>(seed % 4);
        const PolygonMesh m = ccm::testing::jittered_grid(w, h, nx, ny, 0.24, seed,
                                                          kinds[seed % 4], snaps[(seed / 4) % 4]);
        Coverage c;
        const Status st = compute_coverage(m, w, h, {}, c);
        INFO(st.message);
        REQUIRE(st.ok());
        worst = std::max(worst, check_mesh_coverage(m, w, h, c));
    }
    CHECK(worst <= 1e-12);
}

// compute_coverage reserves its lists at Σ over the edges of |Δ⌊x⌋| + |Δ⌊y⌋| (docs/coverage.md):
// that must bound the boundary cells of every mesh, or the lists would grow by copying. Checked on
// seeded random meshes of every kind, with vertices anywhere, on half and whole pixels.
TEST_CASE("coverage: the boundary entries never exceed the reserved bound", "[coverage]") {
    const GridFaces kinds[] = {GridFaces::quads, GridFaces::triangles, GridFaces::hexagons, GridFaces::mixed};
    const double snaps[] = {0.0, 1.0, 0.5, 0.25};
    std::size_t meshes = 0;
    double tightest = 0;
    for (std::uint64_t seed = 1; seed <= 400; ++seed) {
        const int w = 17 + static_cast<int>(seed % 23) * 3, h = 13 + static_cast<int>(seed % 17) * 3;
        const int nx = 2 + static_cast<int>(seed % 8), ny = 2 + static_cast<int>((seed / 8) % 6);
        const PolygonMesh m = ccm::testing::jittered_grid(w, h, nx, ny, 0.3, seed, kinds[seed % 4],
                                                          snaps[(seed / 4) % 4]);
        Coverage c;
        const Status st = compute_coverage(m, w, h, {}, c);
        INFO("seed " << seed << ": " << st.message);
        REQUIRE(st.ok());
        double bound = 0;
        for (const auto& f : m.faces)
            for (std::size_t i = 0; i < f.size(); ++i) {
                const Vec2 a = m.vertices[f[i]], b = m.vertices[f[(i + 1) % f.size()]];
                bound += std::fabs(std::floor(b.x) - std::floor(a.x)) + std::fabs(std::floor(b.y) - std::floor(a.y));
            }
        REQUIRE(static_cast<double>(c.mixed_faces.size()) <= bound);
        tightest = std::max(tightest, static_cast<double>(c.mixed_faces.size()) / bound);
        ++meshes;
    }
    CHECK(meshes == 400);
    CHECK(tightest > 0.5);  // a bound, not a blanket
}

TEST_CASE("coverage: a large image with small faces far from the origin", "[coverage]") {
    const PolygonMesh m = ccm::testing::jittered_grid(3000, 40, 300, 4, 0.2, 77, GridFaces::triangles);
    Coverage c;
    REQUIRE(compute_coverage(m, 3000, 40, {}, c).ok());
    double worst_sum = 0;
    for (std::size_t p = 0; p < c.pixel_count(); ++p) {
        const PixelCoverage pc = c.at(p);
        double s = 0;
        for (std::uint32_t k = 0; k < pc.count; ++k) s += pc.areas[k];
        worst_sum = std::max(worst_sum, std::fabs(s - 1));
    }
    CHECK(worst_sum <= 1e-12);
    CHECK(c.bytes() >= c.pixel_count() * 4);
}

TEST_CASE("coverage: the face-major view lists the same areas", "[coverage]") {
    const PolygonMesh m = ccm::testing::jittered_grid(45, 31, 6, 4, 0.24, 12, GridFaces::mixed);
    Coverage c;
    REQUIRE(compute_coverage(m, 45, 31, {}, c).ok());
    FaceCoverage fc;
    REQUIRE(face_major(c, fc).ok());
    REQUIRE(fc.offsets.size() == m.faces.size() + 1);
    for (std::size_t j = 0; j < m.faces.size(); ++j) {
        double sum = 0;
        for (std::uint32_t i = fc.offsets[j]; i < fc.offsets[j + 1]; ++i) {
            if (i > fc.offsets[j]) REQUIRE(fc.pixels[i] > fc.pixels[i - 1]);
            CHECK(fc.areas[i] == area_of(c, fc.pixels[i], static_cast<std::uint32_t>(j)));
            sum += fc.areas[i];
        }
        CHECK(sum == Approx(ccm::testing::shoelace_area(ccm::testing::face_points(m, j))).margin(1e-9));
    }
    CHECK(face_major(Coverage{}, fc).code == StatusCode::invalid_argument);
}

TEST_CASE("coverage: deterministic", "[coverage]") {
    const PolygonMesh m = ccm::testing::jittered_grid(50, 40, 7, 5, 0.24, 9, GridFaces::mixed);
    Coverage a, b;
    REQUIRE(compute_coverage(m, 50, 40, {}, a).ok());
    REQUIRE(compute_coverage(m, 50, 40, {}, b).ok());
    CHECK(a.runs == b.runs);
    CHECK(a.row_runs == b.row_runs);
    CHECK(a.mixed_faces == b.mixed_faces);
    CHECK(a.mixed_areas == b.mixed_areas);
    CHECK(a.mixed_list_ends == b.mixed_list_ends);
}

TEST_CASE("coverage: rows of runs; the mixed pixels' lists follow each other in pixel order, their ends marked", "[coverage]") {
    // Each row's runs start at 0 and cover it; pixel by pixel, each mixed pixel's list starts
    // where the one before ended, and the lists use up every entry; lists of up to a hundred
    // faces cross the 64-entry words of the ends.
    std::size_t longest = 0;
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        SplitMix64 rng(seed);
        const int w = 10 + static_cast<int>(rng.below(30)), h = 8 + static_cast<int>(rng.below(20));
        PolygonMesh m;
        if (seed % 3 == 0) {  // a fan of thin triangles around a point inside a pixel
            const Vec2 c{rng.uniform(1, w - 1), rng.uniform(1, h - 1)};
            m.vertices = {c, {0, 0}};
            const int n = 20 + static_cast<int>(rng.below(100));
            for (int i = 1; i < n; ++i) m.vertices.push_back({w * double(i) / n, 0});
            for (Vec2 v : std::vector<Vec2>{{double(w), 0}, {double(w), double(h)}, {0, double(h)}}) m.vertices.push_back(v);
            const std::uint32_t k = static_cast<std::uint32_t>(m.vertices.size() - 1);
            for (std::uint32_t i = 1; i <= k; ++i) m.faces.push_back({0, i, i % k + 1});
        } else {
            m = ccm::testing::jittered_grid(w, h, 2 + static_cast<int>(seed % 9), 2 + static_cast<int>(seed % 7), 0.24,
                                            seed, GridFaces::mixed);
        }
        Coverage c;
        const Status st = compute_coverage(m, w, h, {}, c);
        INFO("seed " << seed << ": " << st.message);
        REQUIRE(st.ok());
        // The rows' runs: each row's first at x = 0, x increasing, no two neighbours alike.
        REQUIRE(c.has_rows());
        REQUIRE(c.row_runs[0] == 0);
        for (int y = 0; y < h; ++y) {
            REQUIRE(c.row_runs[y] < c.row_runs[y + 1]);
            CHECK(c.runs[c.row_runs[y]].x == 0u);
            for (std::size_t k = c.row_runs[y] + 1; k < c.row_runs[y + 1]; ++k) {
                CHECK(c.runs[k].x > c.runs[k - 1].x);
                CHECK(c.runs[k].x < static_cast<std::uint32_t>(w));
                const bool listed = (c.runs[k].value & Coverage::kMixed) != 0,
                           listed_before = (c.runs[k - 1].value & Coverage::kMixed) != 0;
                if (listed_before) CHECK(c.runs[k].x - c.runs[k - 1].x <= Coverage::kMaxListedRun);
                if (listed && listed_before) CHECK(c.runs[k].x - c.runs[k - 1].x == Coverage::kMaxListedRun);
                CHECK(c.runs[k].value != c.runs[k - 1].value);
            }
            const CoverageRun& last = c.runs[c.row_runs[y + 1] - 1];
            if ((last.value & Coverage::kMixed) != 0) CHECK(w - last.x <= Coverage::kMaxListedRun);
        }
        // Pixel by pixel, as the rows' walk gives them: each whole run's face, and each listed
        // pixel's list starting where the one before ended; at() finds the same.
        std::size_t next = 0, mixed = 0, whole_pixels = 0;
        for (int y = 0; y < h; ++y) {
            std::uint32_t expect_x = 0;
            const std::size_t row = static_cast<std::size_t>(y) * w;
            c.for_each_run(
                y,
                [&](std::uint32_t x0, std::uint32_t x1, std::uint32_t face) {
                    REQUIRE(x0 == expect_x);
                    REQUIRE(x1 > x0);
                    REQUIRE(face < m.faces.size());
                    for (std::uint32_t x = x0; x < x1; ++x) REQUIRE(whole_face(c, row + x) == face);
                    whole_pixels += x1 - x0;
                    expect_x = x1;
                },
                [&](std::uint32_t x, const PixelCoverage& pc) {
                    REQUIRE(x == expect_x);
                    REQUIRE(pc.faces == c.mixed_faces.data() + next);
                    REQUIRE(pc.areas == c.mixed_areas.data() + next);
                    REQUIRE(pc.count >= 1);
                    for (std::uint32_t k = 1; k < pc.count; ++k) CHECK(pc.faces[k - 1] < pc.faces[k]);
                    const PixelCoverage found = c.at(row + x);
                    REQUIRE(found.faces == pc.faces);
                    REQUIRE(found.count == pc.count);
                    next += pc.count;
                    longest = std::max<std::size_t>(longest, pc.count);
                    ++mixed;
                    expect_x = x + 1;
                });
            REQUIRE(expect_x == static_cast<std::uint32_t>(w));
        }
        CHECK(whole_pixels + mixed == c.pixel_count());
        CHECK(next == c.mixed_faces.size());
        CHECK(mixed == c.mixed_pixel_count());
        CHECK(c.mixed_list_ends.size() == (c.mixed_faces.size() + 63) / 64);
    }
    CHECK(longest > 64);
}

// A pixel inside one face's whole-pixel run that another face also reaches lists both, in face
// order: the rare merge of a run into the boundary cells (a neighbour's rounding residue does it
// in a tiling; overlapping faces, allowed without check_tiling, do it on purpose here). Small
// triangles over a large square, in both face orders, over several pixels and rows.
TEST_CASE("coverage: a whole-pixel face joins the mixed pixels it shares, in face order", "[coverage]") {
    const PolygonMesh base = [] {
        PolygonMesh m;
        m.vertices = {{0, 0}, {9, 0}, {9, 7}, {0, 7}};
        const std::vector<Vec2> small = {{1.2, 1.2}, {3.7, 1.4}, {2.5, 2.8},   // 3 rows, 3 columns
                                         {5.1, 4.1}, {5.9, 4.2}, {5.5, 4.9},   // inside pixel (5, 4)
                                         {6.5, 1.5}, {7.5, 5.5}, {6.2, 2.5}};  // long and thin
        m.vertices.insert(m.vertices.end(), small.begin(), small.end());
        m.faces = {{0, 1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}};
        return m;
    }();
    CoverageOptions o;
    o.check_tiling = false;
    for (const bool square_first : {true, false}) {
        PolygonMesh m = base;
        if (!square_first) std::rotate(m.faces.begin(), m.faces.begin() + 1, m.faces.end());
        const std::uint32_t square = square_first ? 0 : 3;
        Coverage c;
        REQUIRE(compute_coverage(m, 9, 7, o, c).ok());
        std::size_t shared = 0;
        for (std::size_t p = 0; p < c.pixel_count(); ++p) {
            const PixelCoverage pc = c.at(p);
            REQUIRE(pc.count >= 1);
            for (std::uint32_t k = 1; k < pc.count; ++k) REQUIRE(pc.faces[k] > pc.faces[k - 1]);
            const int x = static_cast<int>(p % 9), y = static_cast<int>(p / 9);
            double others = 0;
            for (std::size_t f = 0; f < m.faces.size(); ++f) {
                const double expected = ccm::testing::oracle_pixel_area(ccm::testing::face_points(m, f), x, y);
                CHECK(area_of(c, p, static_cast<std::uint32_t>(f)) == Approx(expected).margin(1e-12));
                if (f != square) others += expected;
            }
            if (others > 0 && area_of(c, p, square) == 1.0) ++shared;
        }
        CHECK(shared >= 6);  // the square's interior pixels the triangles reach
    }
}

TEST_CASE("coverage: hostile input is reported, never crashes", "[coverage]") {
    const PolygonMesh good = ccm::testing::jittered_grid(20, 10, 4, 2, 0.2, 3, GridFaces::quads);
    Coverage c;
    auto expect_error = [&](const PolygonMesh& m, int w, int h, const char* word, StatusCode code) {
        const Status st = compute_coverage(m, w, h, {}, c);
        INFO(st.message);
        CHECK(st.code == code);
        CHECK(st.message.find(word) != std::string::npos);
        CHECK(!c.has_rows());
        CHECK(c.runs.empty());
    };
    SECTION("gap") {
        PolygonMesh m = good;
        m.faces.erase(m.faces.begin() + 5);
        expect_error(m, 20, 10, "gap", StatusCode::invalid_argument);
        PolygonMesh one_pixel{{{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, {{0, 1, 2, 3, 4, 5, 6, 7}}, {}};
        expect_error(one_pixel, 3, 2, "gap at pixel (1, 1)", StatusCode::invalid_argument);  // the notch's pixel
    }
    SECTION("overlap") {
        PolygonMesh m = good;
        m.faces.push_back(m.faces[2]);
        expect_error(m, 20, 10, "overlap", StatusCode::invalid_argument);
    }
    SECTION("partial overlap at a boundary") {
        PolygonMesh m = good;
        m.vertices[m.faces[5][0]].x += 0.01;  // a vertex shared by 4 faces moves: still tiles
        REQUIRE(compute_coverage(m, 20, 10, {}, c).ok());
        m.vertices.push_back({m.vertices[m.faces[5][1]].x + 0.3, m.vertices[m.faces[5][1]].y});
        m.faces[5][1] = static_cast<std::uint32_t>(m.vertices.size() - 1);  // only face 5 moves
        expect_error(m, 20, 10, "overlap", StatusCode::invalid_argument);
    }
    SECTION("zero-area face") {
        PolygonMesh m = good;
        m.vertices.push_back({3, 3});
        m.vertices.push_back({4, 4});
        m.vertices.push_back({5, 5});
        const auto n = static_cast<std::uint32_t>(m.vertices.size());
        m.faces.push_back({n - 3, n - 2, n - 1});
        expect_error(m, 20, 10, "zero area", StatusCode::invalid_argument);
    }
    SECTION("NaN and infinite coordinates") {
        PolygonMesh m = good;
        m.vertices[7].x = std::numeric_limits<double>::quiet_NaN();
        expect_error(m, 20, 10, "NaN", StatusCode::invalid_argument);
        m.vertices[7].x = std::numeric_limits<double>::infinity();
        expect_error(m, 20, 10, "NaN", StatusCode::invalid_argument);
    }
    SECTION("vertex outside the image") {
        PolygonMesh m = good;
        m.vertices[0].x = -0.5;
        expect_error(m, 20, 10, "outside", StatusCode::invalid_argument);
        m.vertices[0].x = -1e-12;  // rounding residue: on the border
        m.vertices.back().y = 10 + 1e-12;
        REQUIRE(compute_coverage(m, 20, 10, {}, c).ok());
        CHECK(whole_face(c, 0) == 0u);
    }
    SECTION("bad index, too few vertices, wrong orientation, self-crossing") {
        PolygonMesh m = good;
        m.faces[1][2] = 999;
        expect_error(m, 20, 10, "refers to vertex 999", StatusCode::invalid_argument);
        m = good;
        m.faces[1].resize(2);
        expect_error(m, 20, 10, "needs >= 3", StatusCode::invalid_argument);
        m = good;
        std::reverse(m.faces[1].begin(), m.faces[1].end());
        expect_error(m, 20, 10, "negatively oriented", StatusCode::invalid_argument);
        m = good;
        // Bowtie that still has positive shoelace area: a square with a crossing swap.
        PolygonMesh bow{{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}}, {{0, 1, 2, 4, 3, 0}}, {}};
        bow.faces[0] = {0, 1, 2, 3, 4, 1};
        const Status st = compute_coverage(bow, 4, 4, {}, c);
        CHECK(st.code == StatusCode::invalid_argument);
    }
    SECTION("empty and huge images, no faces") {
        expect_error(good, 0, 10, "empty", StatusCode::invalid_argument);
        expect_error(good, 20, -1, "empty", StatusCode::invalid_argument);
        expect_error(good, 1 << 16, 1 << 16, "limits", StatusCode::limit_exceeded);
        expect_error(PolygonMesh{}, 20, 10, "no faces", StatusCode::invalid_argument);
    }
    SECTION("the tiling check can be switched off") {
        PolygonMesh m = good;
        m.faces.erase(m.faces.begin() + 5);
        CoverageOptions o;
        o.check_tiling = false;
        REQUIRE(compute_coverage(m, 20, 10, o, c).ok());
        std::size_t uncovered = 0;
        for (std::size_t p = 0; p < c.pixel_count(); ++p) uncovered += c.at(p).count == 0;
        CHECK(uncovered > 0);
    }
}
