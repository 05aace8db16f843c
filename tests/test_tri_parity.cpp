// tests/test_tri_parity.cpp — `ccm tri` against Triangle's documented behaviour (its switches and
// file formats are public documentation): segment and vertex markers carried to the output on
// the box.poly example of Triangle's .poly page, an input whose holes and exterior remove every
// triangle (empty files, exit 0), vertex attributes interpolated linearly at Steiner points,
// regional attributes (-A), regional area constraints (-a without a number), -S.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "support/run_command.hpp"
#include "support/triangle_files.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <fstream>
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


}  // namespace

TEST_CASE("ccm tri parity: markers of Triangle's box.poly example", "[tri_parity]") {
    const std::string dir = ccm_test::make_temp_dir("tri_parity_box");
    write(dir + "/box.poly", kTriangleBox);
    auto r = run_command(tri("-pcqeQ " + shell_quote(dir + "/box.poly")), true);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const auto nodes = records(dir + "/box.1.node");
    REQUIRE(nodes.size() >= 8);
    for (const auto& n : nodes) {
        const double x = n[1], y = n[2], marker = n[3];
        INFO("vertex " << n[0] << " (" << x << ", " << y << ") marker " << marker);
        if (n[0] == 4) CHECK(marker == 33);                     // its own marker
        else if (x == 0) CHECK(marker == 5);                    // on the marked left side
        else if (y == 2 && x >= 1 && x <= 2) CHECK(marker == 10);  // on the marked hole side 8-6
        else if (x == 3 || y == 0 || y == 3 || x == 1 || x == 2) CHECK(marker == 1);  // boundary
        else CHECK(marker == 0);
    }
    // Output segments and edges: the input segment's marker, 1 on other boundary edges.
    const auto segments = records(dir + "/box.1.poly");
    std::size_t left = 0, hole_top = 0;
    for (const auto& s : segments) {
        if (s.size() < 4) continue;  // the hole line
        const auto& a = nodes[static_cast<std::size_t>(s[1]) - 1];
        const auto& b = nodes[static_cast<std::size_t>(s[2]) - 1];
        const double marker = s[3];
        if (a[1] == 0 && b[1] == 0) {
            CHECK(marker == 5);
            ++left;
        } else if (a[2] == 2 && b[2] == 2 && a[1] >= 1 && b[1] <= 2 && a[1] <= 2 && b[1] >= 1) {
            CHECK(marker == 10);
            ++hole_top;
        } else {
            CHECK(marker == 1);
        }
    }
    CHECK(left >= 1);
    CHECK(hole_top >= 1);
    for (const auto& e : records(dir + "/box.1.edge")) CHECK((e[3] == 0 || e[3] == 1 || e[3] == 5 || e[3] == 10));
}

TEST_CASE("ccm tri parity: holes and exterior removing everything give empty files and exit 0", "[tri_parity]") {
    // Without -c, box.poly's outer square has one segment only: the exterior eats every triangle.
    const std::string dir = ccm_test::make_temp_dir("tri_parity_empty");
    write(dir + "/box.poly", kTriangleBox);
    const auto r = run_command(tri("-pe " + shell_quote(dir + "/box.poly")), true);
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(r.output.find("warning") != std::string::npos);
    std::vector<double> header;
    CHECK(records(dir + "/box.1.node", &header).empty());
    CHECK(header.at(0) == 0);
    CHECK(records(dir + "/box.1.ele", &header).empty());
    CHECK(header.at(0) == 0);
    CHECK(records(dir + "/box.1.edge", &header).empty());
    CHECK(header.at(0) == 0);
    CHECK(run_command(tri("-pQ " + shell_quote(dir + "/box.poly")), true).output.empty());  // -Q: silent
}

TEST_CASE("ccm tri parity: vertex attributes are interpolated linearly at new vertices", "[tri_parity]") {
    // Attributes x + 2y and 3 - y on the input; a linear function is reproduced exactly by the
    // piecewise-linear interpolation, so every output vertex must carry it.
    const std::string dir = ccm_test::make_temp_dir("tri_parity_attr");
    std::string poly = "5 2 2 0\n";
    const double xy[5][2] = {{0, 0}, {4, 0}, {4, 3}, {0, 3}, {1.3, 0.7}};
    for (int i = 0; i < 5; ++i) {
        std::ostringstream line;
        line.precision(17);
        line << i + 1 << " " << xy[i][0] << " " << xy[i][1] << " " << xy[i][0] + 2 * xy[i][1] << " " << 3 - xy[i][1] << "\n";
        poly += line.str();
    }
    poly += "5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 3\n0\n";  // segment 5 crosses nothing, ends inside
    write(dir + "/a.poly", poly);
    const auto r = run_command(tri("-pq30a0.05Q " + shell_quote(dir + "/a.poly")), true);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    std::vector<double> header;
    const auto nodes = records(dir + "/a.1.node", &header);
    CHECK(header.at(2) == 2);
    CHECK(nodes.size() > 100);
    for (const auto& n : nodes) {
        INFO("vertex " << n[0]);
        CHECK(n[3] == Approx(n[1] + 2 * n[2]).margin(1e-9));
        CHECK(n[4] == Approx(3 - n[2]).margin(1e-9));
    }
}

TEST_CASE("ccm tri parity: regional attributes (-A) and regional area constraints (-a)", "[tri_parity]") {
    // A 4x4 square cut by its diagonal; region 1 (below the diagonal, y < x) has attribute 7 and
    // area bound 0.05, region 2 attribute -2 and no bound (negative area).
    const std::string dir = ccm_test::make_temp_dir("tri_parity_region");
    write(dir + "/r.poly",
          "4 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4\n5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 1 3\n0\n"
          "2\n1 3 1 7 0.05\n2 1 3 -2 -1\n");
    auto r = run_command(tri("-pAQ " + shell_quote(dir + "/r.poly")), true);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    std::vector<double> header;
    auto nodes = records(dir + "/r.1.node");
    auto eles = records(dir + "/r.1.ele", &header);
    CHECK(header.at(2) == 1);  // one attribute per triangle
    REQUIRE(eles.size() == 2);
    const auto centroid = [&](const std::vector<double>& e, int c) {
        return (nodes[static_cast<std::size_t>(e[1]) - 1][c] + nodes[static_cast<std::size_t>(e[2]) - 1][c] +
                nodes[static_cast<std::size_t>(e[3]) - 1][c]) / 3;
    };
    for (const auto& e : eles) CHECK(e[4] == (centroid(e, 2) < centroid(e, 1) ? 7 : -2));
    // -a without a number: region 1's bound holds, region 2 stays coarse; -A still labels.
    r = run_command(tri("-pqaAQ " + shell_quote(dir + "/r.poly")), true);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    nodes = records(dir + "/r.1.node");
    eles = records(dir + "/r.1.ele");
    double largest_1 = 0, largest_2 = 0;
    std::size_t in_1 = 0;
    for (const auto& e : eles) {
        const auto& a = nodes[static_cast<std::size_t>(e[1]) - 1];
        const auto& b = nodes[static_cast<std::size_t>(e[2]) - 1];
        const auto& c = nodes[static_cast<std::size_t>(e[3]) - 1];
        const double area = 0.5 * std::fabs((b[1] - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (b[2] - a[2]));
        const bool below = centroid(e, 2) < centroid(e, 1);
        CHECK(e[4] == (below ? 7 : -2));
        if (below) {
            largest_1 = std::max(largest_1, area);
            ++in_1;
        } else {
            largest_2 = std::max(largest_2, area);
        }
    }
    CHECK(in_1 >= 8 / 0.05);  // region 1 has area 8
    CHECK(largest_1 <= 0.05);
    CHECK(largest_2 > 0.05);
}

TEST_CASE("ccm tri parity: -S bounds the Steiner points and still writes a valid mesh", "[tri_parity]") {
    const std::string dir = ccm_test::make_temp_dir("tri_parity_s");
    write(dir + "/s.poly", kTriangleBox);
    const auto r = run_command(tri("-pcq33a0.001S10 " + shell_quote(dir + "/s.poly")), true);
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(r.output.find("budget") != std::string::npos);
    CHECK(records(dir + "/s.1.node").size() == 8 + 10);  // the 8 input vertices and 10 Steiner points
}

TEST_CASE("ccm tri parity: the automatic Steiner budget lets a small input refine far", "[tri_parity]") {
    // A unit square at -a0.00002 needs ~39,000 vertices from 4: the refinement's own automatic
    // budget (20 x 4 + 10^4 = 10,080) would stop it; ccm tri's (max(10^6, 100 x vertices)) must not.
    const std::string dir = ccm_test::make_temp_dir("tri_parity_budget");
    write(dir + "/sq.poly", "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
    auto r = run_command(tri("-pq20.7a0.00002 " + shell_quote(dir + "/sq.poly")), true);
    CHECK(r.exit_code == 0);
    CHECK(r.output.find("exhausted") == std::string::npos);
    CHECK(records(dir + "/sq.1.node").size() > 30000);
    r = run_command(tri("-pq20.7a0.00002S10080 " + shell_quote(dir + "/sq.poly")), true);
    CHECK(r.output.find("budget of 10080 was exhausted") != std::string::npos);
}

TEST_CASE("ccm tri parity: 10,000 random crossing segments in a box finish at -pq20.7", "[tri_parity][slow]") {
    // Like the debug2 input of an independent CDT library's suite (Triangle finishes it): seeded
    // random segments up to 100 long in a 1000 x 1000 box, crossing each other ~76,000 times.
    // The automatic Steiner budget must not stop the refinement (docs/tri.md).
    const std::string dir = ccm_test::make_temp_dir("tri_parity_debug2");
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int n = 10000;
    std::ostringstream poly;
    poly.precision(17);
    poly << 4 + 2 * n << " 2 0 0\n1 0 0\n2 1000 0\n3 1000 1000\n4 0 1000\n";
    for (int i = 0; i < n; ++i) {
        const double x = 1000 * unit(rng), y = 1000 * unit(rng), angle = 6.283185307179586 * unit(rng), length = 100 * unit(rng);
        const double x2 = std::clamp(x + length * std::cos(angle), 0.0, 1000.0), y2 = std::clamp(y + length * std::sin(angle), 0.0, 1000.0);
        poly << 5 + 2 * i << " " << x << " " << y << "\n" << 6 + 2 * i << " " << x2 << " " << y2 << "\n";
    }
    poly << 4 + n << " 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n";
    for (int i = 0; i < n; ++i) poly << 5 + i << " " << 5 + 2 * i << " " << 6 + 2 * i << "\n";
    poly << "0\n";
    write(dir + "/d.poly", poly.str());
    const auto r = run_command(tri("-pq20.7V " + shell_quote(dir + "/d.poly")), true);
    INFO(r.output.substr(0, 2000));
    REQUIRE(r.exit_code == 0);
    CHECK(r.output.find("budget") == std::string::npos);
    CHECK(r.output.find("crossing vertices") != std::string::npos);
    std::vector<double> header;
    records(dir + "/d.1.node", &header);
    CHECK(header.at(0) > 20000 + 50000);  // the input, the crossings and the Steiner points
}

#endif  // CCM_EXE
