// cli/cmd_tri.cpp — `ccm tri`: constrained Delaunay triangulation and quality refinement with
// Triangle's command-line syntax (the subset p q[deg] a[area] A c z e n S<n> Q V, switches glued into
// one word as in `-pq30a5`), reading .node/.poly and writing .1.node/.1.ele (.1.edge, .1.neigh,
// .1.poly when asked) in Triangle's formats and numbering. Unknown switches are an error.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/cli.hpp"
#include "cli/tri_carry.hpp"
#include "cli/tri_files.hpp"

#include "ccm/io.hpp"
#include "ccm/triangulation.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace ccm::cli {

const char* const kHelpTri =
    "usage: ccm tri [-switches] FILE\n"
    "\n"
    "Constrained Delaunay triangulation and Delaunay refinement, with Triangle's switches and\n"
    "files: `ccm tri -pq30a5 box.poly` writes box.1.node and box.1.ele (and box.1.poly), so\n"
    "scripts made for Triangle work unchanged. FILE is a .node file (points; the triangulation\n"
    "of their convex hull) or, with -p, a .poly file (a PSLG: vertices, segments, holes). An\n"
    "extension may be omitted. Output goes next to FILE as BASE.1.*, or BASE.N+1.* when FILE is\n"
    "BASE.N.poly. Crossing segments, duplicate vertices and overlaps are repaired, not refused.\n"
    "\n"
    "switches (glued after one '-', or separate; numbers follow their letter directly):\n"
    "  p        read a .poly file; triangles outside the segments and in holes are removed\n"
    "  q[deg]   quality: no angle smaller than deg degrees (default 20; up to about 34 works)\n"
    "  a<area>  no triangle larger than area\n"
    "  a        (no number, with -p) the regional area constraints of the .poly file: no\n"
    "           triangle of a region larger than its area (negative: no constraint)\n"
    "  A        regional attributes: one attribute per triangle, the region's from the .poly\n"
    "           file (0 outside every listed region), written in BASE.1.ele\n"
    "  c        keep the whole convex hull (its edges become segments)\n"
    "  z        number items from zero (when the input file does not decide it)\n"
    "  e        also write BASE.1.edge\n"
    "  n        also write BASE.1.neigh\n"
    "  S<n>     at most n Steiner points (default: max(10^6, 100 x the vertices); bounds time\n"
    "           and memory, about 200 bytes a point, on inputs that never meet the bound)\n"
    "  Q        quiet\n"
    "  V        verbose: repairs, quality statistics, an angle histogram and timings\n"
    "  -h       this text\n"
    "\n"
    "Vertex attributes are copied for input vertices and interpolated linearly for new ones\n"
    "(along the segment, or in the triangle of the unrefined triangulation that holds them).\n"
    "Output edges on an input segment carry its marker (in BASE.1.poly and .edge); vertices\n"
    "with marker 0 take the marker of a segment they lie on, else 1 on the boundary.\n"
    "When holes and the exterior remove every triangle, the output files are written empty\n"
    "(0 items) with a warning, and the exit code is 0, as Triangle does. -r and .area files\n"
    "(refining an earlier mesh) are not supported.\n"
    "exit codes: 0 ok, 1 failure (message on stderr naming the file and line), 2 usage error\n";

namespace {

constexpr const char* kName = "tri";

struct Switches {
    bool poly = false, quality = false, area = false, hull = false, zero = false, edges = false, neigh = false;
    bool quiet = false, verbose = false, regional_attributes = false, regional_areas = false;
    double angle_deg = 20.0, max_area = 0.0;
    std::size_t max_steiner = 0;  ///< 0: automatic
};

bool ends_with(const std::string& s, const char* suffix) {
    const std::size_t n = std::strlen(suffix);
    return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// Reads the number glued after a switch letter (digits, '.', and an exponent), advancing i.
bool glued_number(const char* arg, std::size_t& i, double& value, bool& present) {
    const std::size_t start = i;
    while (arg[i] && (std::isdigit(static_cast<unsigned char>(arg[i])) || arg[i] == '.' ||
                      ((arg[i] == 'e' || arg[i] == 'E') && i > start && std::isdigit(static_cast<unsigned char>(arg[i + 1])))))
        ++i;
    present = i > start;
    if (!present) return true;
    return parse_double(std::string(arg + start, i - start).c_str(), value);
}

std::string output_base(const std::string& input_path) {
    // BASE.N.ext -> BASE.(N+1); BASE.ext -> BASE.1 (Triangle's iteration numbering).
    std::string base = input_path;
    const std::size_t slash = base.find_last_of('/');
    const std::size_t dot = base.find_last_of('.');
    if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) base.resize(dot);
    const std::size_t dot2 = base.find_last_of('.');
    if (dot2 != std::string::npos && (slash == std::string::npos || dot2 > slash) && dot2 + 1 < base.size()) {
        const std::string digits = base.substr(dot2 + 1);
        std::int64_t n = 0;
        if (digits.find_first_not_of("0123456789") == std::string::npos && digits.size() < 9 && parse_int(digits.c_str(), n))
            return base.substr(0, dot2 + 1) + std::to_string(n + 1);
    }
    return base + ".1";
}

Status read_text(const std::string& path, std::string& text) {
    std::vector<std::uint8_t> bytes;
    const Status st = read_file(path, bytes);
    if (!st) return st;
    text.assign(bytes.begin(), bytes.end());
    return Status::success();
}

void print_statistics(const TriMesh& mesh, const TriangulateReport& tr, const RefineReport& rr, bool refined,
                      double tri_ms, double refine_ms) {
    std::printf("\nRepairs: %zu duplicate vertices merged, %zu zero-length and %zu repeated segments dropped,\n"
                "  %zu vertices on segments, %zu crossing vertices (%zu snapped), %zu overlaps merged\n",
                tr.merged_duplicate_vertices, tr.dropped_zero_length_segments, tr.duplicate_segments, tr.vertices_on_segments,
                tr.crossing_vertices, tr.snapped_crossings, tr.merged_overlaps);
    double min_area = HUGE_VAL, max_area = 0, min_edge = HUGE_VAL, max_edge = 0, min_angle = 180, max_angle = 0;
    std::size_t histogram[18] = {};
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& v = mesh.triangles[t];
        const Vec2 a = mesh.vertices[v[0]], b = mesh.vertices[v[1]], c = mesh.vertices[v[2]];
        const double area = 0.5 * cross(b - a, c - a);
        min_area = std::min(min_area, area);
        max_area = std::max(max_area, area);
        for (const Vec2 e : {b - a, c - b, a - c}) {
            const double len = std::sqrt(dot(e, e));
            min_edge = std::min(min_edge, len);
            max_edge = std::max(max_edge, len);
        }
        for (double angle : triangle_angles_deg(mesh, t)) {
            min_angle = std::min(min_angle, angle);
            max_angle = std::max(max_angle, angle);
            histogram[std::min(17, static_cast<int>(angle / 10.0))]++;
        }
    }
    std::printf("\nMesh quality statistics:\n\n");
    std::printf("  Smallest area: %16.5g   |  Largest area: %16.5g\n", min_area, max_area);
    std::printf("  Shortest edge: %16.5g   |  Longest edge: %16.5g\n", min_edge, max_edge);
    std::printf("  Smallest angle: %15.5g   |  Largest angle: %15.5g\n\n", min_angle, max_angle);
    std::printf("  Angle histogram:\n");
    for (int i = 0; i < 9; ++i)
        std::printf("    %3d - %3d degrees: %8zu    |  %3d - %3d degrees: %8zu\n", 10 * i, 10 * i + 10, histogram[i],
                    10 * i + 90, 10 * i + 100, histogram[i + 9]);
    if (refined)
        std::printf("\n  Steiner points: %zu (%zu on segments); triangles below the bound: %zu (%zu at small input angles or\n"
                    "  below the minimum edge length)%s\n",
                    rr.steiner_points, rr.segment_steiner_points, rr.triangles_below_bound,
                    rr.triangles_below_bound - rr.triangles_below_bound_not_at_small_input_angle,
                    rr.budget_exhausted ? "; the Steiner budget ran out" : "");
    std::printf("\n  Triangulation: %.3f ms   Refinement: %.3f ms\n", tri_ms, refine_ms);
}

// Triangulation and refinement of the input. With regional area constraints (-a without a
// number) the refinement only knows one global bound, so the mesh is rebuilt in rounds: every
// vertex of the last round and the centroid of every triangle above its region's bound become
// input vertices of the next, until no triangle is too large (each round at least splits
// every offending triangle, so areas shrink geometrically; at most 64 rounds).
Status build_mesh(const TriangleInput& in, const Switches& sw, TriMesh& initial, TriMesh& mesh,
                  TriangulateReport& tr, RefineReport& rr, double& tri_ms, double& refine_ms) {
    TriangulateOptions topt;
    topt.domain = sw.poly && !sw.hull ? TriangulateDomain::enclosed_by_segments : TriangulateDomain::convex_hull;
    Pslg pslg = in.pslg;
    Status result;
    for (int round = 0; round < 64; ++round) {
        const auto t0 = std::chrono::steady_clock::now();
        Status st = triangulate(pslg, topt, mesh, tr);
        const auto t1 = std::chrono::steady_clock::now();
        tri_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
        if (!st) return st;
        if (round == 0 && in.attribute_count > 0) initial = mesh;  // the attributes' interpolant
        if (sw.quality || sw.area || sw.regional_areas) {
            RefineOptions ropt;
            ropt.min_angle_deg = sw.quality ? sw.angle_deg : 0.0;
            ropt.max_area_px2 = sw.max_area;
            // The automatic budget scales with the input so that what Triangle finishes (e.g.
            // 10,000 random segments at -q20.7: ~31 Steiner points per vertex) finishes here too.
            ropt.max_steiner_points = sw.max_steiner ? sw.max_steiner
                                                     : std::max<std::size_t>(1000000, 100 * mesh.vertices.size());
            result = refine_delaunay(ropt, mesh, rr);
            refine_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
            if (!result && result.code != StatusCode::budget_exhausted) return result;
        }
        if (!sw.regional_areas || rr.budget_exhausted) break;
        std::vector<double> bound;
        regional_values(mesh, in.regions, true, bound);
        std::vector<Vec2> centroids;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            const Vec2 a = mesh.vertices[mesh.triangles[t][0]], b = mesh.vertices[mesh.triangles[t][1]],
                       c = mesh.vertices[mesh.triangles[t][2]];
            if (bound[t] > 0 && 0.5 * cross(b - a, c - a) > bound[t]) centroids.push_back((1.0 / 3.0) * (a + b + c));
        }
        if (centroids.empty()) break;
        pslg.vertices.resize(in.pslg.vertices.size());
        for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
            if (mesh.input_index[v] == kNoIndex || mesh.input_index[v] >= in.pslg.vertices.size())
                pslg.vertices.push_back(mesh.vertices[v]);
        pslg.vertices.insert(pslg.vertices.end(), centroids.begin(), centroids.end());
    }
    return result;
}

}  // namespace

int cmd_tri(int argc, char** argv) {
    Switches sw;
    std::string input;
    for (int i = 1; i < argc; ++i) {
        const char* arg = argv[i];
        if (is_help(arg)) return print_help(kHelpTri);
        if (arg[0] != '-' || arg[1] == '\0') {
            if (!input.empty()) return usage_error(kName, "more than one input file");
            input = arg;
            continue;
        }
        for (std::size_t k = 1; arg[k];) {
            const char c = arg[k++];
            bool present = false;
            double value = 0;
            switch (c) {
                case 'p': sw.poly = true; break;
                case 'c': sw.hull = true; break;
                case 'z': sw.zero = true; break;
                case 'e': sw.edges = true; break;
                case 'n': sw.neigh = true; break;
                case 'Q': sw.quiet = true; break;
                case 'V': sw.verbose = true; break;
                case 'q':
                    sw.quality = true;
                    if (!glued_number(arg, k, value, present)) return usage_error(kName, std::string("bad number after -q in '") + arg + "'");
                    if (present) sw.angle_deg = value;
                    if (!(sw.angle_deg >= 0 && sw.angle_deg <= 60)) return usage_error(kName, "the -q angle must be in [0, 60] degrees");
                    break;
                case 'a':
                    if (!glued_number(arg, k, value, present) || (present && !(value > 0)))
                        return usage_error(kName, std::string("-a needs a positive area glued to it (e.g. -a5), or none, in '") + arg + "'");
                    if (present) {
                        sw.area = true;
                        sw.max_area = value;
                    } else {
                        sw.regional_areas = true;
                    }
                    break;
                case 'A': sw.regional_attributes = true; break;
                case 'S':
                    if (!glued_number(arg, k, value, present) || !present || !(value >= 1) || value > 1e12 || value != std::floor(value))
                        return usage_error(kName, std::string("-S needs a positive whole number of Steiner points glued to it, in '") + arg + "'");
                    sw.max_steiner = static_cast<std::size_t>(value);
                    break;
                case 'r':
                    return usage_error(kName, "-r (refining an earlier mesh, with its .ele and .area files) is not supported");
                default:
                    return usage_error(kName, std::string("unknown switch '") + c + "' in '" + arg + "' (supported: p q a A c z e n S Q V)");
            }
        }
    }
    if (input.empty()) return usage_error(kName, "no input file");

    // Resolve the file name the way Triangle does: the extension may be left out.
    std::string path = input;
    if (sw.poly && !ends_with(path, ".poly")) path += ".poly";
    if (!sw.poly && !ends_with(path, ".node")) {
        if (ends_with(path, ".poly")) return usage_error(kName, path + " is a .poly file: add -p");
        path += ".node";
    }
    std::string text;
    Status st = read_text(path, text);
    if (!st) return fail(kName, st);
    TriangleInput in;
    if (sw.poly) {
        const std::string node_path = path.substr(0, path.size() - 5) + ".node";
        std::string node_text;
        const bool have_node = read_text(node_path, node_text).ok();
        st = parse_poly(path, text, node_path, have_node ? &node_text : nullptr, in);
    } else {
        st = parse_node(path, text, in);
    }
    if (!st) return fail(kName, st);
    if (!sw.quiet) std::printf("Opening %s.\n", path.c_str());

    if (sw.regional_areas && !sw.poly) sw.regional_areas = false;  // no .poly, no regional constraints
    TriMesh mesh, initial;
    TriangulateReport tr;
    RefineReport rr;
    double tri_ms = 0, refine_ms = 0;
    st = build_mesh(in, sw, initial, mesh, tr, rr, tri_ms, refine_ms);
    const bool refining = sw.quality || sw.area || sw.regional_areas;
    const bool empty = !st && st.code == StatusCode::invalid_argument &&
                       st.message.find("remove every triangle") != std::string::npos;
    if (empty) {
        // Triangle writes empty files and succeeds; a script that swaps it for ccm tri needs the
        // same files and exit code, so this is a warning, not an error.
        if (!sw.quiet) std::fprintf(stderr, "ccm tri: warning: %s: %s; writing empty files\n", path.c_str(), st.message.c_str());
        mesh = TriMesh{};
        tr.vertex_map.assign(in.pslg.vertices.size(), kNoIndex);
    } else if (!st && st.code != StatusCode::budget_exhausted) {
        return fail(kName, Status::error(st.code, path + ": " + st.message));
    } else if (!st) {
        std::fprintf(stderr, "ccm tri: warning: %s\n", st.message.c_str());
    }
    TriangleCarry carry;
    carry_over(initial, mesh, in, tr.vertex_map, sw.regional_attributes && sw.poly, carry);

    const int first = in.numbered ? in.first_number : (sw.zero ? 0 : 1);
    TriangleOutput out;
    format_outputs(mesh, in, carry, first, sw.edges, sw.neigh, sw.poly, out);
    const std::string base = output_base(path);
    struct File {
        std::string name;
        const std::string* text;
    };
    std::vector<File> files = {{base + ".node", &out.node}, {base + ".ele", &out.ele}};
    if (sw.poly) files.push_back({base + ".poly", &out.poly});
    if (sw.edges) files.push_back({base + ".edge", &out.edge});
    if (sw.neigh) files.push_back({base + ".neigh", &out.neigh});
    for (const File& f : files) {
        if (!sw.quiet) std::printf("Writing %s.\n", f.name.c_str());
        st = write_file(f.name, *f.text);
        if (!st) return fail(kName, st);
    }
    if (!sw.quiet) {
        std::size_t edges = 0, boundary = 0, segments = 0;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t s = mesh.neighbours[t][k];
                if (s != kNoIndex && s < t) continue;
                ++edges;
                if (s == kNoIndex) ++boundary;
                if (mesh.constrained[t][k]) ++segments;
            }
        std::printf("\nOutput vertices: %zu\nOutput triangles: %zu\nOutput edges: %zu\nOutput boundary edges: %zu\n",
                    mesh.vertices.size(), mesh.triangles.size(), edges, boundary);
        if (sw.poly) std::printf("Output segments: %zu\n", segments);
        if (sw.verbose) print_statistics(mesh, tr, rr, refining, tri_ms, refine_ms);
    }
    return kExitOk;
}

}  // namespace ccm::cli
