// tests/test_tri_cli.cpp — `ccm tri`: Triangle's switches and file formats (a .poly with a hole
// round-trips to .1.node/.1.ele/.1.poly/.1.edge/.1.neigh with consistent counts and numbering),
// and hostile files (missing sections, wrong counts, NaN/inf, indices out of range, empty files,
// unknown switches): an error naming the file and line, exit code 1 or 2, nothing written.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "support/run_command.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>
#include <fstream>
#include <sstream>
#include <string>

#ifdef CCM_EXE

namespace {

using ccm_test::run_command;
using ccm_test::shell_quote;

std::string ccm(const std::string& args) { return shell_quote(CCM_EXE) + " tri " + args; }

void write(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

long first_number(const std::string& text) { return std::strtol(text.c_str(), nullptr, 10); }

const char* const kBoxPoly =
    "# box with a square hole\n"
    "8 2 0 1\n"
    "1 0 0 1\n2 3 0 1\n3 3 3 1\n4 0 3 1\n"
    "5 1 1 0\n6 2 1 0\n7 2 2 0\n8 1 2 0\n"
    "8 1\n"
    "1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1\n5 5 6 0\n6 6 7 0\n7 7 8 0\n8 8 5 0\n"
    "1\n1 1.5 1.5\n";

}  // namespace

TEST_CASE("ccm tri: a .poly with a hole, Triangle's switches and outputs", "[tri_cli]") {
    const std::string dir = ccm_test::make_temp_dir("tri_cli");
    write(dir + "/box.poly", kBoxPoly);
    const auto r = run_command(ccm("-pq30a0.5enQ " + shell_quote(dir + "/box.poly")), true);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output.empty());  // -Q
    const std::string node = slurp(dir + "/box.1.node"), ele = slurp(dir + "/box.1.ele");
    const std::string poly = slurp(dir + "/box.1.poly"), edge = slurp(dir + "/box.1.edge"), neigh = slurp(dir + "/box.1.neigh");
    const long nv = first_number(node), nt = first_number(ele);
    CHECK(nv > 8);
    CHECK(nt > 8);
    CHECK(first_number(neigh) == nt);
    // Euler for a disc with one hole: V - E + F = 0 (F = triangles).
    CHECK(nv - first_number(edge) + nt == 0);
    // One-based numbering as in the input; the first triangle line starts with "1".
    std::istringstream es(ele);
    std::string header, line;
    std::getline(es, header);
    std::getline(es, line);
    CHECK(line.rfind("1 ", 0) == 0);
    CHECK(poly.rfind("0  2  0  1\n", 0) == 0);
    // Base name iteration: box.1.poly -> box.2.*
    const auto r2 = run_command(ccm("-pQ " + shell_quote(dir + "/box.1")), true);
    INFO(r2.output);
    CHECK(r2.exit_code == 0);
    CHECK(exists(dir + "/box.2.node"));
    CHECK(exists(dir + "/box.2.ele"));
}

TEST_CASE("ccm tri: .node input, zero-based numbering, -V statistics", "[tri_cli]") {
    const std::string dir = ccm_test::make_temp_dir("tri_cli_node");
    write(dir + "/pts.node", "5 2 1 0\n0 0 0 10\n1 4 0 11\n2 4 4 12\n3 0 4 13\n4 2 2 14\n");
    const auto r = run_command(ccm("-qV " + shell_quote(dir + "/pts")), true);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output.find("Angle histogram") != std::string::npos);
    CHECK(r.output.find("Smallest angle") != std::string::npos);
    CHECK(r.output.find("ms") != std::string::npos);
    const std::string node = slurp(dir + "/pts.1.node");
    CHECK(node.rfind("5  2  1  1\n0  ", 0) == 0);  // zero-based from the input; attribute kept
    CHECK(node.find("  10  ") != std::string::npos);
    CHECK(first_number(slurp(dir + "/pts.1.ele")) == 4);
}

TEST_CASE("ccm tri: hostile files give an error naming file and line, and write nothing", "[tri_cli]") {
    const std::string dir = ccm_test::make_temp_dir("tri_cli_bad");
    struct Case {
        const char* name;
        const char* text;
        const char* expect;  // part of the message
    };
    const Case cases[] = {
        {"empty", "", ":0:"},
        {"comments_only", "# nothing\n\n", ":2:"},
        {"nan", "3 2 0 0\n1 0 0\n2 nan 0\n3 0 1\n0 0\n0\n", ":3:"},
        {"inf", "3 2 0 0\n1 0 0\n2 1 0\n3 0 inf\n0 0\n0\n", ":4:"},
        {"short_vertices", "4 2 0 0\n1 0 0\n2 1 0\n3 0 1\n", "expected 4 vertices"},
        {"no_segments", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n", "segment section"},
        {"no_holes", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 1 2\n", "hole section"},
        {"index_range", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 1 4\n0\n", ":6:"},
        {"bad_count", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2 0\n1 1 2\n0\n", ":7:"},
        {"numbering", "3 2 0 0\n1 0 0\n3 1 0\n4 0 1\n0 0\n0\n", "consecutive"},
        {"dimension", "3 3 0 0\n", "dimension"},
        {"junk", "3 2 0 0\n1 0 0x\n", "'0x'"},
        {"negative", "-3 2 0 0\n", "negative"},
        {"huge", "99999999999 2 0 0\n", "too many"},
        {"collinear", "3 2 0 0\n1 0 0\n2 1 1\n3 2 2\n0 0\n0\n", "collinear"},
    };
    for (const Case& c : cases) {
        const std::string path = dir + "/" + c.name + ".poly";
        write(path, c.text);
        const auto r = run_command(ccm("-pq " + shell_quote(path)), true);
        INFO(c.name << ": " << r.output);
        CHECK(r.exit_code == 1);
        CHECK(r.output.find(c.name) != std::string::npos);  // names the file
        CHECK(r.output.find(c.expect) != std::string::npos);
        CHECK(!exists(dir + "/" + c.name + ".1.node"));
        CHECK(!exists(dir + "/" + c.name + ".1.ele"));
    }
    // Missing file, unknown switch, bad -a / -S, -r without its .ele, .poly without -p.
    CHECK(run_command(ccm("-p " + shell_quote(dir + "/missing.poly")), true).exit_code == 1);
    auto r = run_command(ccm("-pX " + shell_quote(dir + "/empty.poly")), true);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("'X'") != std::string::npos);
    // -a without a number is the regional constraints (parity work: tests/test_tri_parity.cpp);
    // a zero or negative area is a usage error.
    CHECK(run_command(ccm("-pa0 " + shell_quote(dir + "/empty.poly")), true).exit_code == 2);
    CHECK(run_command(ccm("-pS " + shell_quote(dir + "/empty.poly")), true).exit_code == 2);
    CHECK(run_command(ccm("-pr " + shell_quote(dir + "/empty.poly")), true).exit_code == 1);  // -r: no empty.ele
    CHECK(run_command(ccm("-q99 " + shell_quote(dir + "/empty.node")), true).exit_code == 2);
    CHECK(run_command(ccm(shell_quote(dir + "/empty.poly")), true).exit_code == 2);
}

TEST_CASE("ccm tri: coordinates are written exactly as printf's %.17g", "[tri_cli]") {
    // The .node writer formats reals by hand (tri_files.cpp, write_g17) for speed; its text must
    // be printf's. Seeded random vertices of every magnitude the fast path takes and beyond it
    // (to_chars), halves and ties, powers of ten and their neighbours, negatives; the input is
    // written with %.17g too, so the values read back are the same doubles.
    const std::string dir = ccm_test::make_temp_dir("tri_cli_g17");
    std::mt19937_64 rng(17);
    std::vector<double> values = {0.001, 0.1, 0.5, 1, 10, 123.456, 4096, 0.30000000000000004, 9007199254740991.0,
                                  9007199254740992.0, 1e16, 99999999999999999.0, 1e-4, 1.5e40, 2.5, 0.125};
    for (int i = 0; i < 6000; ++i) {
        const int mode = i % 4;
        double v = 0;
        if (mode == 0) v = std::uniform_real_distribution<double>(0, 5000)(rng);
        if (mode == 1) v = std::ldexp(std::uniform_real_distribution<double>(0.5, 1)(rng), static_cast<int>(rng() % 120) - 60);
        if (mode == 2) v = static_cast<double>(rng() % 100000) / static_cast<double>(1 + rng() % 1000);
        if (mode == 3) v = std::nextafter(std::pow(10.0, static_cast<int>(rng() % 24) - 5), (rng() & 1) ? 0.0 : 1e300);
        values.push_back((rng() & 1) ? -v : v);
    }
    // Pairs as (x, y) with a distinct third coordinate pattern so no two vertices coincide.
    std::string node = std::to_string(values.size()) + " 2 0 0\n";
    char line[128];
    for (std::size_t i = 0; i < values.size(); ++i) {
        std::snprintf(line, sizeof line, "%zu %.17g %.17g\n", i + 1, values[i], values[(i * 7919 + 1) % values.size()]);
        node += line;
    }
    write(dir + "/g.node", node);
    const auto r = run_command(ccm("-Q " + shell_quote(dir + "/g.node")), true);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    std::istringstream out(slurp(dir + "/g.1.node"));
    std::string header;
    std::getline(out, header);
    std::size_t checked = 0;
    for (std::string got; std::getline(out, got) && checked < values.size(); ++checked) {
        std::snprintf(line, sizeof line, "%zu  %.17g  %.17g  ", checked + 1, values[checked],
                      values[(checked * 7919 + 1) % values.size()]);
        INFO("vertex " << checked + 1);
        CHECK(got.rfind(line, 0) == 0);
    }
    CHECK(checked == values.size());
}

#endif  // CCM_EXE
