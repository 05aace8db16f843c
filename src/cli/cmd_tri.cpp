// cli/cmd_tri.cpp — `ccm tri`: constrained Delaunay triangulation and quality refinement with
// Triangle's command-line syntax (the subset p r q[deg] a[area] A c z e n S<n> Q V, switches glued into
// one word as in `-pq30a5`), reading .node/.poly and writing .1.node/.1.ele (.1.edge, .1.neigh,
// .1.poly when asked) in Triangle's formats and numbering. Unknown switches are an error.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/cli.hpp"
#include "cli/tri_carry.hpp"
#include "cli/tri_files.hpp"
#include "cli/tri_previous_mesh.hpp"

#include "ccm/io.hpp"
#include "ccm/triangulation.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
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
    "  r        refine an earlier mesh: read FILE.node and FILE.ele (with -p also FILE.poly for\n"
    "           segments, with -a and no number FILE.area: one maximum area per triangle); its\n"
    "           boundary edges act as segments (see docs/tri.md for what differs from Triangle)\n"
    "  q[deg]   quality: no angle smaller than deg degrees (default 20; up to about 34 works)\n"
    "  a<area>  no triangle larger than area\n"
    "  a        (no number, with -p) the regional area constraints of the .poly file: no\n"
    "           triangle of a region larger than its area (negative: no constraint); with -r\n"
    "           the .area file's\n"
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
    "(0 items) with a warning, and the exit code is 0, as Triangle does.\n"
    "exit codes: 0 ok, 1 failure (message on stderr naming the file and line), 2 usage error\n";

namespace {

constexpr const char* kName = "tri";

struct Switches {
    bool poly = false, quality = false, area = false, hull = false, zero = false, edges = false, neigh = false;
    bool quiet = false, verbose = false, regional_attributes = false, regional_areas = false;
    bool previous = false;  ///< -r: refine the mesh of NAME.node + NAME.ele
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

// A .node file, or with -p a .poly file (and the .node of the same name when the .poly has no
// vertices of its own).
Status read_input(const std::string& path, const Switches& sw, TriangleInput& in) {
    std::string text;
    if (const Status st = read_text(path, text); !st) return st;
    if (!sw.poly) return parse_node(path, text, in);
    const std::string node_path = path.substr(0, path.size() - 5) + ".node";
    std::string node_text;
    const bool have_node = read_text(node_path, node_text).ok();
    return parse_poly(path, text, node_path, have_node ? &node_text : nullptr, in);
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

// A varying area bound (RefineOptions::max_area_of_triangle), made from the triangulation
// before refinement; empty when there is none.
using AreaBoundFactory = std::function<std::function<double(Vec2, Vec2, Vec2)>(const TriMesh&)>;

// Triangulation of `start` and its refinement (with the varying bound `make_bound` gives, if
// any). `initial` receives the triangulation before refinement when `keep_initial`.
Status build_mesh(const Pslg& start, const TriangulateOptions& topt, const Switches& sw, const AreaBoundFactory& make_bound,
                  bool keep_initial, TriMesh& initial, TriMesh& mesh, TriangulateReport& tr, RefineReport& rr,
                  double& tri_ms, double& refine_ms) {
    const auto t0 = std::chrono::steady_clock::now();
    if (const Status st = triangulate(start, topt, mesh, tr); !st) return st;
    const auto t1 = std::chrono::steady_clock::now();
    tri_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    if (keep_initial) initial = mesh;  // the attributes' interpolant
    if (!(sw.quality || sw.area || make_bound)) return Status::success();
    RefineOptions ropt;
    ropt.min_angle_deg = sw.quality ? sw.angle_deg : 0.0;
    ropt.max_area_px2 = sw.max_area;
    std::function<double(Vec2, Vec2, Vec2)> bound;
    if (make_bound) {
        bound = make_bound(mesh);
        ropt.max_area_of_triangle = [](void* f, Vec2 a, Vec2 b, Vec2 c) {
            return (*static_cast<std::function<double(Vec2, Vec2, Vec2)>*>(f))(a, b, c);
        };
        ropt.max_area_context = &bound;
    }
    // The automatic budget scales with the input so that what Triangle finishes (e.g. 10,000
    // random segments at -q20.7: ~31 Steiner points per vertex) finishes here too.
    ropt.max_steiner_points = sw.max_steiner ? sw.max_steiner : std::max<std::size_t>(1000000, 100 * mesh.vertices.size());
    const Status result = refine_delaunay(ropt, mesh, rr);
    refine_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    return result;
}

// What -r reads besides the TriangleInput: the previous mesh and its per-triangle data.
struct PreviousMesh {
    TriMesh mesh;
    TriangleElements elements;
    std::vector<double> max_areas;  ///< per triangle of the .area file (0: none); empty without one
};

// -r: NAME.node, NAME.ele, with -p NAME.poly (its segments, holes and regions; its vertices are
// the .node's), with -a and no number NAME.area. The previous mesh's boundary edges become
// segments (marker 0, before the .poly's so that a .poly marker wins where they coincide).
Status read_previous(const std::string& base, const Switches& sw, TriangleInput& in, PreviousMesh& prev) {
    std::string node_text, ele_text;
    if (const Status st = read_text(base + ".node", node_text); !st) return st;
    if (const Status st = parse_node(base + ".node", node_text, in); !st) return st;
    if (const Status st = read_text(base + ".ele", ele_text); !st) return st;
    if (const Status st = parse_ele(base + ".ele", ele_text, in.first_number, in.pslg.vertices.size(), prev.elements); !st) return st;
    if (prev.elements.triangles.empty())
        return Status::error(StatusCode::invalid_argument, base + ".ele: no triangles to refine");
    if (const Status st = previous_mesh(base + ".ele", in.pslg.vertices, prev.elements, prev.mesh); !st) return st;
    for (const auto& e : boundary_edges(prev.mesh)) {
        in.pslg.segments.push_back(e);
        in.segment_markers.push_back(0);
    }
    if (sw.poly) {
        std::string poly_text;
        TriangleInput poly;
        if (const Status st = read_text(base + ".poly", poly_text); !st) return st;
        if (const Status st = parse_poly(base + ".poly", poly_text, base + ".node", &node_text, poly); !st) return st;
        if (poly.pslg.vertices.size() != in.pslg.vertices.size())
            return Status::error(StatusCode::invalid_argument, base + ".poly: with -r its vertices are those of " + base +
                                                                   ".node (give 0 vertices or the same ones)");
        in.pslg.segments.insert(in.pslg.segments.end(), poly.pslg.segments.begin(), poly.pslg.segments.end());
        in.segment_markers.insert(in.segment_markers.end(), poly.segment_markers.begin(), poly.segment_markers.end());
        in.pslg.holes = poly.pslg.holes;  // written back to NAME.N+1.poly; the mesh itself says where holes are
        in.regions = poly.regions;
    }
    if (sw.regional_areas) {
        std::string area_text;
        if (const Status st = read_text(base + ".area", area_text); !st) return st;
        if (const Status st = parse_area(base + ".area", area_text, prev.elements.triangles.size(), prev.max_areas); !st) return st;
    }
    return Status::success();
}

// -r's starting point: the constrained Delaunay triangulation of the previous mesh's vertices and
// boundary edges (and segments), with a hole in every piece that lies outside its triangles.
Status previous_start(const TriangleInput& in, const PreviousMesh& prev, const TriangulateOptions& topt, Pslg& start) {
    start = in.pslg;
    start.holes.clear();
    TriMesh cdt;
    TriangulateReport report;
    if (const Status st = triangulate(start, topt, cdt, report); !st) return st;
    start.holes = holes_outside(prev.mesh, cdt, report.vertex_map);
    return Status::success();
}

// -r: each triangle's .ele attributes are those of the previous triangle holding its centroid,
// followed by the regional attribute when -A gave one.
void carry_previous_attributes(const PreviousMesh& prev, const TriMesh& mesh, TriangleCarry& carry) {
    const std::size_t na = prev.elements.attribute_count, nt = mesh.triangles.size();
    if (na == 0 || nt == 0) return;
    const std::vector<std::uint32_t> holder = containing_triangles(prev.mesh, mesh);
    const std::size_t regional = carry.triangle_attribute_count;
    std::vector<double> attributes;
    attributes.reserve(nt * (na + regional));
    for (std::size_t t = 0; t < nt; ++t) {
        const double* from = prev.elements.attributes.data() + holder[t] * na;
        attributes.insert(attributes.end(), from, from + na);
        if (regional) attributes.push_back(carry.triangle_attributes[t]);
    }
    carry.triangle_attributes = std::move(attributes);
    carry.triangle_attribute_count = na + regional;
}

// One word of switches ("-pq30a5") into `sw`: -1 when it parses, else the exit code.
int parse_switch_word(const char* arg, Switches& sw) {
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
            case 'r': sw.previous = true; break;
            default:
                return usage_error(kName, std::string("unknown switch '") + c + "' in '" + arg + "' (supported: p r q a A c z e n S Q V)");
        }
    }
    return -1;
}

// The command line into `sw` and `input`: -1 when it parses, else the exit code (help included).
int parse_tri_args(int argc, char** argv, Switches& sw, std::string& input) {
    for (int i = 1; i < argc; ++i) {
        const char* arg = argv[i];
        if (is_help(arg)) return print_help(kHelpTri);
        if (arg[0] != '-' || arg[1] == '\0') {
            if (!input.empty()) return usage_error(kName, "more than one input file");
            input = arg;
            continue;
        }
        if (const int rc = parse_switch_word(arg, sw); rc != -1) return rc;
    }
    if (input.empty()) return usage_error(kName, "no input file");
    return -1;
}

// Resolves the file name the way Triangle does (the extension may be left out) into `path`
// and reads the input (with -r the previous mesh): -1 when it reads, else the exit code.
int read_tri_input(const std::string& input, const Switches& sw, std::string& path, TriangleInput& in,
                   PreviousMesh& prev) {
    path = input;
    Status st;
    if (sw.previous) {
        for (const char* ext : {".node", ".ele", ".poly", ".area"})
            if (ends_with(path, ext)) path.resize(path.size() - std::strlen(ext));
        st = read_previous(path, sw, in, prev);
        path += ".node";
    } else {
        if (sw.poly && !ends_with(path, ".poly")) path += ".poly";
        if (!sw.poly && !ends_with(path, ".node")) {
            if (ends_with(path, ".poly")) return usage_error(kName, path + " is a .poly file: add -p");
            path += ".node";
        }
        st = read_input(path, sw, in);
    }
    if (!st) return fail(kName, st);
    return -1;
}

// What the triangulation and refinement produced.
struct TriResult {
    TriMesh mesh, initial;  ///< initial: before refinement (the attributes' interpolant)
    TriangulateReport tr;
    RefineReport rr;
    double tri_ms = 0, refine_ms = 0;
};

// The starting graph (for -r the previous mesh's), the varying area bound, the triangulation
// and its refinement: -1 when there is a mesh to write (maybe empty, maybe short of the
// Steiner budget, both with a warning), else the exit code.
int triangulate_input(const std::string& path, const Switches& sw, const TriangleInput& in, const PreviousMesh& prev,
                      TriResult& r) {
    TriangulateOptions topt;
    topt.domain = (sw.poly && !sw.hull) || sw.previous ? TriangulateDomain::enclosed_by_segments : TriangulateDomain::convex_hull;
    Pslg start = in.pslg;
    AreaBoundFactory make_bound;
    Status st;
    if (sw.previous) {
        st = previous_start(in, prev, topt, start);
        if (!st) return fail(kName, Status::error(st.code, path + ": " + st.message));
        if (!prev.max_areas.empty())
            make_bound = [&prev](const TriMesh&) { return PreviousAreaBound(prev.mesh, prev.max_areas); };
    } else if (sw.regional_areas) {
        make_bound = [&in](const TriMesh& cdt) { return regional_area_bound(cdt, in.regions); };
    }
    st = build_mesh(start, topt, sw, make_bound, in.attribute_count > 0, r.initial, r.mesh, r.tr, r.rr, r.tri_ms,
                    r.refine_ms);
    const bool empty = !st && st.code == StatusCode::invalid_argument &&
                       st.message.find("remove every triangle") != std::string::npos;
    if (empty) {
        // Triangle writes empty files and succeeds; a script that swaps it for ccm tri needs the
        // same files and exit code, so this is a warning, not an error.
        if (!sw.quiet) std::fprintf(stderr, "ccm tri: warning: %s: %s; writing empty files\n", path.c_str(), st.message.c_str());
        r.mesh = TriMesh{};
        r.tr.vertex_map.assign(in.pslg.vertices.size(), kNoIndex);
    } else if (!st && st.code != StatusCode::budget_exhausted) {
        return fail(kName, Status::error(st.code, path + ": " + st.message));
    } else if (!st) {
        std::fprintf(stderr, "ccm tri: warning: %s\n", st.message.c_str());
    }
    return -1;
}

// BASE.node and BASE.ele, and BASE.poly, .edge, .neigh when asked.
Status write_tri_files(const std::string& base, const Switches& sw, const TriangleOutput& out) {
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
        if (const Status st = write_file(f.name, *f.text); !st) return st;
    }
    return Status::success();
}

// Triangle's closing counts (and with -V the statistics).
void print_output_counts(const Switches& sw, const TriResult& r) {
    const TriMesh& mesh = r.mesh;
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
    const bool refining = sw.quality || sw.area || sw.regional_areas;
    if (sw.verbose) print_statistics(mesh, r.tr, r.rr, refining, r.tri_ms, r.refine_ms);
}

}  // namespace

int cmd_tri(int argc, char** argv) {
    Switches sw;
    std::string input;
    if (const int rc = parse_tri_args(argc, argv, sw, input); rc != -1) return rc;
    std::string path;
    TriangleInput in;
    PreviousMesh prev;
    if (const int rc = read_tri_input(input, sw, path, in, prev); rc != -1) return rc;
    if (!sw.quiet) std::printf("Opening %s.\n", path.c_str());

    if (sw.regional_areas && !sw.poly && !sw.previous) sw.regional_areas = false;  // no .poly, no regional constraints
    TriResult r;
    if (const int rc = triangulate_input(path, sw, in, prev, r); rc != -1) return rc;
    TriangleCarry carry;
    carry_over(r.initial, r.mesh, in, r.tr.vertex_map, sw.regional_attributes && sw.poly, carry);
    if (sw.previous) carry_previous_attributes(prev, r.mesh, carry);

    const int first = in.numbered ? in.first_number : (sw.zero ? 0 : 1);
    TriangleOutput out;
    format_outputs(r.mesh, in, carry, first, sw.edges, sw.neigh, sw.poly, out);
    if (const Status st = write_tri_files(output_base(path), sw, out); !st) return fail(kName, st);
    if (!sw.quiet) print_output_counts(sw, r);
    return kExitOk;
}

}  // namespace ccm::cli
