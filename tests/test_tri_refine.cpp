// tests/test_tri_refine.cpp — `ccm tri -r` (refining a previously generated mesh) against
// Triangle's documented behaviour (its -r page and .ele/.area formats are public): the box.poly
// iterations of Triangle's refinement page (box.1 -> box.2 -> box.3 with -rpa), a .area file
// constraining one triangle, .ele attributes carried to the triangles, and seeded random meshes:
// the output is a valid mesh of the same domain, -r without -q/-a keeps the vertices, every
// triangle meets the area bound of the previous triangle holding its centroid and the angle bound.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "support/run_command.hpp"
#include "support/triangle_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifdef CCM_EXE

namespace {

using ccm_test::run_command;
using ccm_test::shell_quote;

using ccm_test::kTriangleBox;
using ccm_test::records;
using ccm_test::tri;
using ccm_test::write;

struct P {
    double x, y;
};
double orient(P a, P b, P c) { return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y); }
double angle_at(P a, P b, P c) {  // at a, in degrees
    const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
    return std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy) * 57.295779513082320876798;
}

// A mesh as written by ccm tri / Triangle: vertices by number, triangles as three numbers.
struct Mesh {
    std::map<long, P> vertices;
    std::vector<std::array<long, 3>> triangles;
    std::vector<std::vector<double>> attributes;
    std::array<P, 3> corners(std::size_t t) const {
        return {vertices.at(triangles[t][0]), vertices.at(triangles[t][1]), vertices.at(triangles[t][2])};
    }
    double area(std::size_t t) const {
        const auto c = corners(t);
        return 0.5 * orient(c[0], c[1], c[2]);
    }
    double total_area() const {
        double s = 0;
        for (std::size_t t = 0; t < triangles.size(); ++t) s += area(t);
        return s;
    }
    // The triangle holding p (strictly inside or on its edges), or -1.
    long holder(P p) const {
        for (std::size_t t = 0; t < triangles.size(); ++t) {
            const auto c = corners(t);
            if (orient(c[0], c[1], p) >= 0 && orient(c[1], c[2], p) >= 0 && orient(c[2], c[0], p) >= 0) return static_cast<long>(t);
        }
        return -1;
    }
    P centroid(std::size_t t) const {
        const auto c = corners(t);
        return {(c[0].x + c[1].x + c[2].x) / 3, (c[0].y + c[1].y + c[2].y) / 3};
    }
};

Mesh read_mesh(const std::string& base) {
    Mesh m;
    for (const auto& n : records(base + ".node")) m.vertices[static_cast<long>(n.at(0))] = {n.at(1), n.at(2)};
    for (const auto& e : records(base + ".ele")) {
        m.triangles.push_back({static_cast<long>(e.at(1)), static_cast<long>(e.at(2)), static_cast<long>(e.at(3))});
        m.attributes.emplace_back(e.begin() + 4, e.end());
    }
    return m;
}

// Valid: every triangle counterclockwise and of positive area, every directed edge used once
// (no overlaps, each edge shared by at most two triangles, oppositely), Euler's formula for a
// connected mesh with `holes` holes.
void check_valid(const Mesh& m, int holes) {
    std::map<std::pair<long, long>, int> directed;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        INFO("triangle " << t);
        CHECK(m.area(t) > 0);
        for (int k = 0; k < 3; ++k) ++directed[{m.triangles[t][k], m.triangles[t][(k + 1) % 3]}];
    }
    std::size_t edges = 0;
    for (const auto& d : directed) {
        CHECK(d.second == 1);
        if (!directed.count({d.first.second, d.first.first}) || d.first.first < d.first.second) ++edges;
    }
    const long v = static_cast<long>(m.vertices.size()), e = static_cast<long>(edges), f = static_cast<long>(m.triangles.size());
    CHECK(v - e + f == 1 - holes);
}

double smallest_angle(const Mesh& m) {
    double least = 180;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const auto c = m.corners(t);
        least = std::min({least, angle_at(c[0], c[1], c[2]), angle_at(c[1], c[2], c[0]), angle_at(c[2], c[0], c[1])});
    }
    return least;
}


}  // namespace

TEST_CASE("ccm tri -r: the iterations of Triangle's refinement page on box.poly", "[tri_refine]") {
    const std::string dir = ccm_test::make_temp_dir("tri_refine_box");
    write(dir + "/box.poly", kTriangleBox);
    const std::string box = shell_quote(dir + "/box");
    REQUIRE(run_command(tri("-pcQ " + box + ".poly"), true).exit_code == 0);
    const Mesh first = read_mesh(dir + "/box.1");
    const double areas[] = {0.2, 0.05, 0.0125};
    for (int i = 0; i < 3; ++i) {
        // triangle -rpa0.2 box.1; triangle -rpa.05 box.2; triangle -rpa.0125 box.3
        char sw[32];
        std::snprintf(sw, sizeof sw, "-rpa%gQ ", areas[i]);
        const auto r = run_command(tri(sw + shell_quote(dir + "/box." + std::to_string(i + 1))), true);
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        const Mesh m = read_mesh(dir + "/box." + std::to_string(i + 2));
        check_valid(m, 1);
        CHECK(m.total_area() == Approx(8.0).epsilon(1e-12));  // the hole stays a hole, nothing added outside
        for (std::size_t t = 0; t < m.triangles.size(); ++t) CHECK(m.area(t) <= areas[i] * (1 + 1e-12));
        CHECK(m.triangles.size() >= static_cast<std::size_t>(8 / areas[i]));
        // The previous vertices are kept, with their numbers and markers.
        for (const auto& v : first.vertices) {
            CHECK(m.vertices.at(v.first).x == v.second.x);
            CHECK(m.vertices.at(v.first).y == v.second.y);
        }
        std::vector<double> header;
        records(dir + "/box." + std::to_string(i + 2) + ".poly", &header);
        CHECK(header.at(0) == 0);
    }
}

TEST_CASE("ccm tri -r: a .area file constrains one triangle", "[tri_refine]") {
    // Triangle's refinement page: box.1.area constrains one triangle to 0.02, the rest are free.
    const std::string dir = ccm_test::make_temp_dir("tri_refine_area");
    write(dir + "/box.poly", kTriangleBox);
    REQUIRE(run_command(tri("-pcQ " + shell_quote(dir + "/box.poly")), true).exit_code == 0);
    const Mesh previous = read_mesh(dir + "/box.1");
    REQUIRE(previous.triangles.size() == 8);
    std::string area = "8\n";
    for (int t = 1; t <= 8; ++t) area += std::to_string(t) + (t == 3 ? " 0.02\n" : t % 2 ? " -1\n" : " 0\n");
    write(dir + "/box.1.area", area);
    for (const char* sw : {"-rpaQ ", "-rpqaQ "}) {
        const auto r = run_command(tri(sw + shell_quote(dir + "/box.1")), true);
        INFO(sw << r.output);
        REQUIRE(r.exit_code == 0);
        const Mesh m = read_mesh(dir + "/box.2");
        check_valid(m, 1);
        std::size_t in_constrained = 0;
        double largest_free = 0;
        for (std::size_t t = 0; t < m.triangles.size(); ++t) {
            const long h = previous.holder(m.centroid(t));
            REQUIRE(h >= 0);
            if (h == 2) {
                CHECK(m.area(t) <= 0.02 * (1 + 1e-12));
                ++in_constrained;
            } else {
                largest_free = std::max(largest_free, m.area(t));
            }
        }
        CHECK(in_constrained * 0.02 >= 0.5 * previous.area(2));  // the constrained triangle is refined
        CHECK(largest_free > 0.25);                              // the others are not
        if (sw[3] == 'q') CHECK(smallest_angle(m) >= 20.0);
    }
    // A .area file with the wrong count, and a missing one: errors naming the file.
    write(dir + "/box.1.area", "7\n1 1\n2 1\n3 1\n4 1\n5 1\n6 1\n7 1\n");
    auto r = run_command(tri("-rpaQ " + shell_quote(dir + "/box.1")), true);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("box.1.area:1:") != std::string::npos);
    std::remove((dir + "/box.1.area").c_str());
    r = run_command(tri("-rpaQ " + shell_quote(dir + "/box.1")), true);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("box.1.area") != std::string::npos);
}

TEST_CASE("ccm tri -r: hostile .ele files are errors naming file and line", "[tri_refine]") {
    const std::string dir = ccm_test::make_temp_dir("tri_refine_bad");
    write(dir + "/m.node", "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n");
    struct Case {
        const char* ele;
        const char* expect;
    };
    const Case cases[] = {
        {"2 3 0\n1 1 2 3\n", "expected 2 triangles"},
        {"1 3 0\n1 1 2 9\n", "out of range"},
        {"1 3 0\n1 1 2 2\n", "repeats"},
        {"2 3 0\n1 1 2 3\n3 1 3 4\n", "consecutive"},
        {"1 3 0\n1 1 2 x\n", "'x'"},
        {"2 3 0\n1 1 2 3\n2 1 2 4\n", "overlap"},
        {"1 3 0\n1 1 2 2\n", "m.ele:2:"},
        {"0 3 0\n", "no triangles"},
        {"1 4 0\n1 1 2 3 4\n", "3 or 6"},
    };
    for (const Case& c : cases) {
        write(dir + "/m.ele", c.ele);
        const auto r = run_command(tri("-rQ " + shell_quote(dir + "/m")), true);
        INFO(c.ele << r.output);
        CHECK(r.exit_code == 1);
        CHECK(r.output.find(c.expect) != std::string::npos);
    }
    std::remove((dir + "/m.ele").c_str());
    CHECK(run_command(tri("-rQ " + shell_quote(dir + "/m")), true).exit_code == 1);  // no .ele
}

TEST_CASE("ccm tri -r: seeded random meshes", "[tri_refine]") {
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const std::string dir = ccm_test::make_temp_dir("tri_refine_random_" + std::to_string(seed));
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> coord(0.0, 100.0);
        // A square with random interior points and one random interior segment.
        const int n = 20 + static_cast<int>(rng() % 60);
        std::ostringstream poly;
        poly.precision(17);
        poly << n + 4 << " 2 0 0\n1 0 0\n2 100 0\n3 100 100\n4 0 100\n";
        for (int i = 0; i < n; ++i) poly << i + 5 << " " << coord(rng) << " " << coord(rng) << "\n";
        poly << "5 1\n1 1 2 0\n2 2 3 0\n3 3 4 0\n4 4 1 0\n5 5 6 7\n0\n";
        write(dir + "/r.poly", poly.str());
        REQUIRE(run_command(tri("-pQ " + shell_quote(dir + "/r.poly")), true).exit_code == 0);
        const Mesh previous = read_mesh(dir + "/r.1");
        // Triangle attributes (the triangle's own number) and random area bounds per triangle.
        std::ostringstream ele, area;
        ele << previous.triangles.size() << " 3 1\n";
        area << previous.triangles.size() << "\n";
        std::vector<double> bound(previous.triangles.size());
        for (std::size_t t = 0; t < previous.triangles.size(); ++t) {
            const auto& v = previous.triangles[t];
            ele << t + 1 << " " << v[0] << " " << v[1] << " " << v[2] << " " << t << "\n";
            bound[t] = rng() % 3 == 0 ? -1.0 : 0.5 + 20.0 * (rng() % 100) / 100.0;
            area << t + 1 << " " << bound[t] << "\n";
        }
        write(dir + "/r.1.ele", ele.str());
        write(dir + "/r.1.area", area.str());
        INFO("seed " << seed);
        // -r with no -q/-a: a valid triangulation of the same vertices and area.
        auto r = run_command(tri("-rpQ " + shell_quote(dir + "/r.1")), true);
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        Mesh same = read_mesh(dir + "/r.2");
        check_valid(same, 0);
        CHECK(same.vertices.size() == previous.vertices.size());
        for (const auto& v : previous.vertices) CHECK(same.vertices.at(v.first).x == v.second.x);
        CHECK(same.triangles.size() == previous.triangles.size());
        CHECK(same.total_area() == Approx(1e4).epsilon(1e-12));
        // -rpq30a: the bounds of the .area file, the angle bound, the attributes carried.
        r = run_command(tri("-rpq30aQ " + shell_quote(dir + "/r.1")), true);
        INFO(r.output);
        REQUIRE(r.exit_code == 0);
        const Mesh m = read_mesh(dir + "/r.2");
        check_valid(m, 0);
        CHECK(m.total_area() == Approx(1e4).epsilon(1e-12));
        CHECK(smallest_angle(m) >= 30.0 - 1e-9);
        CHECK(m.triangles.size() > previous.triangles.size());
        for (std::size_t t = 0; t < m.triangles.size(); ++t) {
            const long h = previous.holder(m.centroid(t));
            REQUIRE(h >= 0);
            if (bound[h] > 0) CHECK(m.area(t) <= bound[h] * (1 + 1e-12));
            REQUIRE(m.attributes[t].size() == 1);
            CHECK(m.attributes[t][0] == h);
        }
    }
}

#endif  // CCM_EXE
