// tests/fuzz/fuzz_tri.cpp — libFuzzer harness: Triangle's .node and .poly readers of `ccm tri`
// (src/cli/tri_files.cpp) and what `ccm tri` does with what they read: triangulate (either
// domain), optionally refine, validate_triangulation on every mesh, and the .node/.ele/.edge/
// .neigh/.poly writers. Byte 0 picks the file type and switches, bytes 1-2 the -q angle and -a
// area; the rest is the file's text, and for a .poly with 0 vertices the text after the first NUL
// byte is its .node file.
// SPDX-License-Identifier: MIT
#include "fuzz_common.hpp"

#include "ccm/triangulation.hpp"
#include "cli/tri_carry.hpp"
#include "cli/tri_files.hpp"

#include <cstring>
#include <string>

namespace {

// Inputs larger than this are only parsed: triangulate and refine have their own tests at scale,
// and small meshes keep the fuzzer fast (n crossing segments can make n^2 / 4 crossing vertices).
constexpr std::size_t kMaxVerticesToMesh = 256;
constexpr std::size_t kMaxSegmentsToMesh = 64;
constexpr std::size_t kMaxVerticesToRefine = 32;

void require_valid(const ccm::TriMesh& mesh, const char* what) {
    const ccm::TriangulationReport report = ccm::validate_triangulation(mesh);
    if (!report.ok()) std::fprintf(stderr, "fuzz: %s\n", report.first_problem().c_str());
    FUZZ_REQUIRE(report.ok(), what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    ccm::fuzz::ByteReader bytes(data, size);
    const std::uint8_t switches = bytes.byte();
    const double angle = bytes.range(0.0, 34.0);
    const double area = bytes.byte() / 16.0;  // 0 = no area bound
    const char* text = reinterpret_cast<const char*>(bytes.rest());
    const std::size_t text_size = bytes.rest_size();
    const void* nul = std::memchr(text, 0, text_size);
    const std::size_t main_size = nul ? static_cast<std::size_t>(static_cast<const char*>(nul) - text) : text_size;
    const std::string main_text(text, main_size);
    const std::string node_text = nul ? std::string(text + main_size + 1, text_size - main_size - 1) : std::string();

    const bool poly = (switches & 1u) != 0;
    ccm::cli::TriangleInput in;
    const ccm::Status parsed = poly ? ccm::cli::parse_poly("fuzz.poly", main_text, "fuzz.node", nul ? &node_text : nullptr, in)
                                    : ccm::cli::parse_node("fuzz.node", main_text, in);
    if (!parsed) {
        FUZZ_REQUIRE(!parsed.message.empty(), "a parse error says why");
        return 0;
    }
    for (const auto& s : in.pslg.segments)
        FUZZ_REQUIRE(s[0] < in.pslg.vertices.size() && s[1] < in.pslg.vertices.size(), "parsed segments index parsed vertices");
    if (in.pslg.vertices.size() > kMaxVerticesToMesh || in.pslg.segments.size() > kMaxSegmentsToMesh) return 0;

    ccm::TriangulateOptions topt;
    topt.domain = poly && (switches & 2u) == 0 ? ccm::TriangulateDomain::enclosed_by_segments
                                                 : ccm::TriangulateDomain::convex_hull;
    ccm::TriMesh mesh;
    ccm::TriangulateReport tr;
    const ccm::Status st = ccm::triangulate(in.pslg, topt, mesh, tr);
    if (!st) {
        // Valid input never gives internal_error (finding 4 of issue 9, the rounded inside-segment
        // test, is fixed: tests/test_findings_exact.cpp).
        FUZZ_REQUIRE(st.code != ccm::StatusCode::internal_error, "triangulate: no internal_error");
        FUZZ_REQUIRE(mesh.triangles.empty() && mesh.vertices.empty(), "triangulate: cleared on error");
        return 0;
    }
    require_valid(mesh, "triangulate: a valid triangulation");
    const ccm::TriMesh initial = mesh;  // markers and attributes are carried from it (tri_carry.hpp)
    FUZZ_REQUIRE(tr.vertex_map.size() == in.pslg.vertices.size(), "triangulate: one vertex_map entry per vertex");

    if ((switches & 4u) != 0 && in.pslg.vertices.size() <= kMaxVerticesToRefine) {
        ccm::RefineOptions ropt;
        ropt.min_angle_deg = angle;
        ropt.max_area_px2 = area;
        ropt.max_steiner_points = 300;
        ropt.use_offcentres = (switches & 8u) != 0;
        ccm::RefineReport rr;
        const ccm::Status rs = ccm::refine_delaunay(ropt, mesh, rr);
        FUZZ_REQUIRE(rs.ok() || rs.code == ccm::StatusCode::budget_exhausted, "refine: ok or budget_exhausted");
        require_valid(mesh, "refine: a valid triangulation");
    }
    ccm::cli::TriangleCarry carry;
    ccm::cli::carry_over(initial, mesh, in, tr.vertex_map, poly && (switches & 64u) != 0, carry);
    ccm::cli::TriangleOutput out;
    ccm::cli::format_outputs(mesh, in, carry, in.numbered ? in.first_number : 1, (switches & 16u) != 0,
                             (switches & 32u) != 0, poly, out);
    FUZZ_REQUIRE(!out.node.empty() && !out.ele.empty(), "the .node and .ele outputs");
    return 0;
}
