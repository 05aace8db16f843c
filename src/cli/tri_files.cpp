// cli/tri_files.cpp — Triangle's .node/.poly readers and .node/.ele/.edge/.neigh/.poly writers
// (see tri_files.hpp). Every malformed input is an error naming the file and line.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/tri_files.hpp"

#include "cli/cli.hpp"
#include "cli/tri_carry.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>

namespace ccm::cli {
namespace {

constexpr std::int64_t kMaxCount = std::int64_t{1} << 26;  // vertices, segments or holes per file
constexpr std::int64_t kMaxAttributes = 1024;

/// Splits a text into records: whitespace-separated tokens of a line, '#' to end of line a
/// comment, blank lines skipped.
class Records {
public:
    Records(const std::string& name, const std::string& text) : name_(name), text_(text) {}

    bool next(std::vector<std::string>& tokens) {
        tokens.clear();
        while (pos_ < text_.size()) {
            std::size_t end = text_.find('\n', pos_);
            if (end == std::string::npos) end = text_.size();
            ++line_;
            std::string_view line(text_.data() + pos_, end - pos_);
            pos_ = end + 1;
            const std::size_t hash = line.find('#');
            if (hash != std::string_view::npos) line = line.substr(0, hash);
            std::size_t i = 0;
            while (i < line.size()) {
                while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == ',')) ++i;
                std::size_t j = i;
                while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r' && line[j] != ',') ++j;
                if (j > i) tokens.emplace_back(line.substr(i, j - i));
                i = j;
            }
            if (!tokens.empty()) return true;
        }
        return false;
    }

    Status error(const std::string& what) const {
        return Status::error(StatusCode::decode_error, name_ + ":" + std::to_string(line_) + ": " + what);
    }
    Status integer(const std::string& token, std::int64_t& v, const char* what) const {
        if (!parse_int(token.c_str(), v)) return error(std::string("expected an integer for ") + what + ", got '" + token + "'");
        return Status::success();
    }
    Status real(const std::string& token, double& v, const char* what) const {
        if (!parse_double(token.c_str(), v)) return error(std::string("expected a finite number for ") + what + ", got '" + token + "'");
        return Status::success();
    }
    Status count(const std::string& token, std::int64_t& v, const char* what) const {
        Status st = integer(token, v, what);
        if (!st) return st;
        if (v < 0) return error(std::string("negative ") + what);
        if (v > kMaxCount) return Status::error(StatusCode::limit_exceeded, name_ + ":" + std::to_string(line_) + ": too many " + what);
        return Status::success();
    }

private:
    const std::string& name_;
    const std::string& text_;
    std::size_t pos_ = 0;
    std::size_t line_ = 0;
};

#define CCM_TRY(expr)                \
    do {                             \
        const Status st_ = (expr);   \
        if (!st_) return st_;        \
    } while (0)

/// Reads the vertex section (header already split into `header`).
Status read_vertices(Records& rec, const std::vector<std::string>& header, TriangleInput& out) {
    if (header.size() < 1) return rec.error("missing vertex count");
    std::int64_t n = 0, dim = 2, nattr = 0, nmark = 0;
    CCM_TRY(rec.count(header[0], n, "vertices"));
    if (header.size() > 1) CCM_TRY(rec.integer(header[1], dim, "the dimension"));
    if (dim != 2) return rec.error("the dimension must be 2");
    if (header.size() > 2) CCM_TRY(rec.count(header[2], nattr, "attributes"));
    if (nattr > kMaxAttributes) return rec.error("too many attributes");
    if (header.size() > 3) CCM_TRY(rec.integer(header[3], nmark, "the boundary marker count"));
    if (nmark != 0 && nmark != 1) return rec.error("the boundary marker count must be 0 or 1");
    out.attribute_count = static_cast<std::size_t>(nattr);
    out.has_vertex_markers = nmark == 1;
    out.pslg.vertices.reserve(static_cast<std::size_t>(std::min<std::int64_t>(n, 1 << 20)));
    std::vector<std::string> tok;
    for (std::int64_t i = 0; i < n; ++i) {
        if (!rec.next(tok)) return rec.error("expected " + std::to_string(n) + " vertices, found " + std::to_string(i));
        if (static_cast<std::int64_t>(tok.size()) < 3 + nattr + nmark)
            return rec.error("vertex line needs a number, x, y" + std::string(nattr ? ", attributes" : "") + (nmark ? ", a marker" : ""));
        std::int64_t number = 0;
        CCM_TRY(rec.integer(tok[0], number, "the vertex number"));
        if (i == 0) {
            if (number != 0 && number != 1) return rec.error("the first vertex must be numbered 0 or 1");
            out.first_number = static_cast<int>(number);
            out.numbered = true;
        } else if (number != out.first_number + i) {
            return rec.error("vertex numbers must be consecutive (expected " + std::to_string(out.first_number + i) + ")");
        }
        Vec2 p;
        CCM_TRY(rec.real(tok[1], p.x, "x"));
        CCM_TRY(rec.real(tok[2], p.y, "y"));
        out.pslg.vertices.push_back(p);
        std::vector<double> attrs(static_cast<std::size_t>(nattr));
        for (std::int64_t a = 0; a < nattr; ++a) CCM_TRY(rec.real(tok[3 + a], attrs[a], "an attribute"));
        out.attributes.push_back(std::move(attrs));
        std::int64_t marker = 0;
        if (nmark) CCM_TRY(rec.integer(tok[3 + nattr], marker, "the boundary marker"));
        out.vertex_markers.push_back(marker);
    }
    return Status::success();
}

}  // namespace

Status parse_node(const std::string& name, const std::string& text, TriangleInput& out) {
    out = TriangleInput{};
    Records rec(name, text);
    std::vector<std::string> header;
    if (!rec.next(header)) return rec.error("empty file (expected '<#vertices> 2 <#attributes> <#markers>')");
    return read_vertices(rec, header, out);
}

Status parse_poly(const std::string& name, const std::string& text, const std::string& node_name,
                  const std::string* node_text, TriangleInput& out) {
    out = TriangleInput{};
    Records rec(name, text);
    std::vector<std::string> tok;
    if (!rec.next(tok)) return rec.error("empty file (expected '<#vertices> 2 <#attributes> <#markers>')");
    std::int64_t n = 0;
    CCM_TRY(rec.count(tok[0], n, "vertices"));
    if (n == 0) {
        if (!node_text) return rec.error("0 vertices here and no " + node_name + " to read them from");
        CCM_TRY(parse_node(node_name, *node_text, out));
    } else {
        CCM_TRY(read_vertices(rec, tok, out));
    }
    const std::int64_t nv = static_cast<std::int64_t>(out.pslg.vertices.size());
    const std::int64_t base = out.first_number;
    if (!rec.next(tok)) return rec.error("missing the segment section ('<#segments> <#markers>')");
    std::int64_t ns = 0, smark = 0;
    CCM_TRY(rec.count(tok[0], ns, "segments"));
    if (tok.size() > 1) CCM_TRY(rec.integer(tok[1], smark, "the segment marker count"));
    if (smark != 0 && smark != 1) return rec.error("the segment marker count must be 0 or 1");
    for (std::int64_t i = 0; i < ns; ++i) {
        if (!rec.next(tok)) return rec.error("expected " + std::to_string(ns) + " segments, found " + std::to_string(i));
        if (static_cast<std::int64_t>(tok.size()) < 3 + smark) return rec.error("segment line needs a number and two endpoints");
        std::int64_t number, a, b, marker = 0;
        CCM_TRY(rec.integer(tok[0], number, "the segment number"));
        CCM_TRY(rec.integer(tok[1], a, "an endpoint"));
        CCM_TRY(rec.integer(tok[2], b, "an endpoint"));
        if (smark) CCM_TRY(rec.integer(tok[3], marker, "the segment marker"));
        if (a < base || a >= base + nv || b < base || b >= base + nv)
            return rec.error("segment endpoint out of range (vertices are " + std::to_string(base) + ".." + std::to_string(base + nv - 1) + ")");
        out.pslg.segments.push_back({static_cast<std::uint32_t>(a - base), static_cast<std::uint32_t>(b - base)});
        out.segment_markers.push_back(marker);
    }
    if (!rec.next(tok)) return rec.error("missing the hole section ('<#holes>')");
    std::int64_t nh = 0;
    CCM_TRY(rec.count(tok[0], nh, "holes"));
    for (std::int64_t i = 0; i < nh; ++i) {
        if (!rec.next(tok)) return rec.error("expected " + std::to_string(nh) + " holes, found " + std::to_string(i));
        if (tok.size() < 3) return rec.error("hole line needs a number, x and y");
        Vec2 h;
        CCM_TRY(rec.real(tok[1], h.x, "x"));
        CCM_TRY(rec.real(tok[2], h.y, "y"));
        out.pslg.holes.push_back(h);
    }
    // The optional regional attribute / area constraint section (-A, -a without a number).
    if (rec.next(tok)) {
        std::int64_t nr = 0;
        CCM_TRY(rec.count(tok[0], nr, "regions"));
        for (std::int64_t i = 0; i < nr; ++i) {
            if (!rec.next(tok)) return rec.error("expected " + std::to_string(nr) + " regions, found " + std::to_string(i));
            if (tok.size() < 4) return rec.error("region line needs a number, x, y and an attribute or area");
            TriangleRegion r;
            CCM_TRY(rec.real(tok[1], r.point.x, "x"));
            CCM_TRY(rec.real(tok[2], r.point.y, "y"));
            CCM_TRY(rec.real(tok[3], r.attribute, "the regional attribute"));
            r.max_area = r.attribute;  // one value serves as both
            if (tok.size() > 4) CCM_TRY(rec.real(tok[4], r.max_area, "the maximum area"));
            out.regions.push_back(r);
        }
    }
    return Status::success();
}

Status parse_ele(const std::string& name, const std::string& text, int first_vertex, std::size_t vertex_count,
                 TriangleElements& out) {
    out = TriangleElements{};
    Records rec(name, text);
    std::vector<std::string> tok;
    if (!rec.next(tok)) return rec.error("empty file (expected '<#triangles> <nodes per triangle> <#attributes>')");
    std::int64_t n = 0, corners = 3, nattr = 0;
    CCM_TRY(rec.count(tok[0], n, "triangles"));
    if (tok.size() > 1) CCM_TRY(rec.integer(tok[1], corners, "the nodes per triangle"));
    if (corners != 3 && corners != 6) return rec.error("the nodes per triangle must be 3 or 6");
    if (tok.size() > 2) CCM_TRY(rec.count(tok[2], nattr, "attributes"));
    if (nattr > kMaxAttributes) return rec.error("too many attributes");
    out.attribute_count = static_cast<std::size_t>(nattr);
    const std::int64_t nv = static_cast<std::int64_t>(vertex_count);
    std::int64_t first = 0;
    for (std::int64_t i = 0; i < n; ++i) {
        if (!rec.next(tok)) return rec.error("expected " + std::to_string(n) + " triangles, found " + std::to_string(i));
        if (static_cast<std::int64_t>(tok.size()) < 1 + corners + nattr)
            return rec.error("triangle line needs a number, " + std::to_string(corners) + " nodes" + (nattr ? " and attributes" : ""));
        std::int64_t number = 0;
        CCM_TRY(rec.integer(tok[0], number, "the triangle number"));
        if (i == 0 && number != 0 && number != 1) return rec.error("the first triangle must be numbered 0 or 1");
        if (i == 0) first = number;
        if (number != first + i) return rec.error("triangle numbers must be consecutive (expected " + std::to_string(first + i) + ")");
        std::array<std::uint32_t, 3> tri{};
        for (int k = 0; k < 3; ++k) {
            std::int64_t v = 0;
            CCM_TRY(rec.integer(tok[1 + k], v, "a node"));
            if (v < first_vertex || v >= first_vertex + nv)
                return rec.error("node out of range (vertices are " + std::to_string(first_vertex) + ".." +
                                 std::to_string(first_vertex + nv - 1) + ")");
            tri[k] = static_cast<std::uint32_t>(v - first_vertex);
        }
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) return rec.error("a triangle repeats a node");
        out.triangles.push_back(tri);
        for (std::int64_t a = 0; a < nattr; ++a) {
            double value = 0;
            CCM_TRY(rec.real(tok[1 + corners + a], value, "an attribute"));
            out.attributes.push_back(value);
        }
    }
    return Status::success();
}

Status parse_area(const std::string& name, const std::string& text, std::size_t triangle_count,
                  std::vector<double>& max_areas) {
    max_areas.clear();
    Records rec(name, text);
    std::vector<std::string> tok;
    if (!rec.next(tok)) return rec.error("empty file (expected '<#triangles>')");
    std::int64_t n = 0, first = 0;
    CCM_TRY(rec.count(tok[0], n, "triangles"));
    if (n != static_cast<std::int64_t>(triangle_count))
        return rec.error(std::to_string(n) + " triangles, but the .ele file has " + std::to_string(triangle_count));
    std::vector<double> areas;
    for (std::int64_t i = 0; i < n; ++i) {
        if (!rec.next(tok)) return rec.error("expected " + std::to_string(n) + " triangles, found " + std::to_string(i));
        if (tok.size() < 2) return rec.error("area line needs a triangle number and a maximum area");
        std::int64_t number = 0;
        CCM_TRY(rec.integer(tok[0], number, "the triangle number"));
        if (i == 0 && number != 0 && number != 1) return rec.error("the first triangle must be numbered 0 or 1");
        if (i == 0) first = number;
        if (number != first + i) return rec.error("triangle numbers must be consecutive (expected " + std::to_string(first + i) + ")");
        double area = 0;
        CCM_TRY(rec.real(tok[1], area, "the maximum area"));
        areas.push_back(std::max(0.0, area));
    }
    max_areas = std::move(areas);
    return Status::success();
}

void format_outputs(const TriMesh& mesh, const TriangleInput& input, const TriangleCarry& carry, int first,
                    bool want_edge, bool want_neigh, bool want_poly, TriangleOutput& out) {
    const std::size_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
    char buf[128];
    auto append_number = [&](std::string& s, double v) {
        std::snprintf(buf, sizeof buf, "  %.17g", v);
        s += buf;
    };
    // .node
    std::string& node = out.node;
    node = std::to_string(nv) + "  2  " + std::to_string(input.attribute_count) + "  1\n";
    for (std::size_t v = 0; v < nv; ++v) {
        node += std::to_string(v + first);
        append_number(node, mesh.vertices[v].x);
        append_number(node, mesh.vertices[v].y);
        for (std::size_t a = 0; a < input.attribute_count; ++a)
            append_number(node, v < carry.vertex_attributes.size() ? carry.vertex_attributes[v][a] : 0.0);
        node += "  " + std::to_string(v < carry.vertex_markers.size() ? carry.vertex_markers[v] : 0) + "\n";
    }
    // .ele
    std::string& ele = out.ele;
    const std::size_t na =
        nt > 0 && carry.triangle_attributes.size() == nt * carry.triangle_attribute_count ? carry.triangle_attribute_count : 0;
    ele = std::to_string(nt) + "  3  " + std::to_string(na) + "\n";
    for (std::size_t t = 0; t < nt; ++t) {
        ele += std::to_string(t + first) + "  " + std::to_string(mesh.triangles[t][0] + first) + "  " +
               std::to_string(mesh.triangles[t][1] + first) + "  " + std::to_string(mesh.triangles[t][2] + first);
        for (std::size_t a = 0; a < na; ++a) append_number(ele, carry.triangle_attributes[t * na + a]);
        ele += "\n";
    }
    // Edges, each once, with boundary markers; constrained ones for .poly.
    std::string edges, segments;
    std::size_t ne = 0, nseg = 0;
    for (std::size_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t s = mesh.neighbours[t][k];
            if (s != kNoIndex && s < t) continue;
            const std::uint32_t a = mesh.triangles[t][(k + 1) % 3], b = mesh.triangles[t][(k + 2) % 3];
            // An edge on an input segment has its marker; other boundary edges 1, the rest 0.
            const auto found = carry.segment_markers.find(edge_key(a, b));
            std::int64_t marker = found != carry.segment_markers.end() ? found->second : 0;
            if (marker == 0 && s == kNoIndex) marker = 1;
            const std::string body = std::to_string(a + first) + "  " + std::to_string(b + first) + "  " + std::to_string(marker) + "\n";
            if (want_edge) edges += std::to_string(ne + first) + "  " + body;
            ++ne;
            if (want_poly && mesh.constrained[t][k]) {
                segments += std::to_string(nseg + first) + "  " + body;
                ++nseg;
            }
        }
    if (want_edge) out.edge = std::to_string(ne) + "  1\n" + edges;
    if (want_poly) {
        out.poly = "0  2  " + std::to_string(input.attribute_count) + "  1\n" + std::to_string(nseg) + "  1\n" + segments;
        out.poly += std::to_string(input.pslg.holes.size()) + "\n";
        for (std::size_t h = 0; h < input.pslg.holes.size(); ++h) {
            out.poly += std::to_string(h + first);
            append_number(out.poly, input.pslg.holes[h].x);
            append_number(out.poly, input.pslg.holes[h].y);
            out.poly += "\n";
        }
    }
    if (want_neigh) {
        std::string& ng = out.neigh;
        ng = std::to_string(nt) + "  3\n";
        for (std::size_t t = 0; t < nt; ++t) {
            ng += std::to_string(t + first);
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t s = mesh.neighbours[t][k];
                ng += "  " + (s == kNoIndex ? std::string("-1") : std::to_string(s + first));
            }
            ng += "\n";
        }
    }
}

}  // namespace ccm::cli
