// mesh_io/mesh_io.cpp — OFF read/write and GeoJSON write of polygon meshes (mesh_io.hpp).
// Locale-independent: numbers are parsed with std::from_chars and written with std::to_chars
// (detail::append_number, the text format_double gives).
// Written for ccm.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/mesh_io.hpp"

#include "ccm/detail/append_number.hpp"
#include "ccm/io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace ccm {
namespace {

Status bad(const std::string& m) { return Status::error(StatusCode::invalid_argument, m); }

constexpr std::size_t kMaxOffCount = std::size_t{1} << 26;
constexpr char kConstrainedTag[] = "# ccm-constrained";

Status check_mesh(const PolygonMesh& mesh, const char* what) {
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        if (!std::isfinite(mesh.vertices[i].x) || !std::isfinite(mesh.vertices[i].y))
            return bad(std::string(what) + ": vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
    for (std::size_t j = 0; j < mesh.faces.size(); ++j) {
        if (mesh.faces[j].size() < 3)
            return bad(std::string(what) + ": face " + std::to_string(j) + " has fewer than 3 vertices");
        for (std::uint32_t v : mesh.faces[j])
            if (v >= mesh.vertices.size())
                return bad(std::string(what) + ": face " + std::to_string(j) + " refers to vertex " +
                           std::to_string(v) + " but the mesh has " + std::to_string(mesh.vertices.size()));
    }
    for (const auto& e : mesh.constrained_edges)
        if (e.first >= mesh.vertices.size() || e.second >= mesh.vertices.size())
            return bad(std::string(what) + ": a constrained edge refers to a vertex the mesh does not have");
    return Status::success();
}

// A line split into tokens, with its 1-based number for messages.
struct Line {
    std::size_t number = 0;
    std::vector<std::string> tokens;
};

class OffLexer {
public:
    OffLexer(const std::string& text, const char* name) : text_(text), name_(name) {}

    // Next non-empty line (comments removed). False at the end.
    bool next(Line& line) {
        while (pos_ < text_.size()) {
            std::size_t end = text_.find('\n', pos_);
            if (end == std::string::npos) end = text_.size();
            ++number_;
            const std::string raw = text_.substr(pos_, end - pos_);
            pos_ = end + 1;
            if (raw.compare(0, sizeof kConstrainedTag - 1, kConstrainedTag) == 0) {
                constrained_.push_back({number_, split(raw.substr(sizeof kConstrainedTag - 1))});
                continue;
            }
            std::string s = raw;
            const std::size_t hash = s.find('#');
            if (hash != std::string::npos) s.erase(hash);
            line.number = number_;
            line.tokens = split(s);
            if (!line.tokens.empty()) return true;
        }
        return false;
    }
    std::vector<Line>& constrained() { return constrained_; }
    Status error(std::size_t line, const std::string& what) const {
        return Status::error(StatusCode::decode_error,
                             std::string(name_) + ":" + std::to_string(line) + ": " + what);
    }

private:
    static std::vector<std::string> split(const std::string& s) {
        std::vector<std::string> t;
        std::size_t i = 0;
        while (i < s.size()) {
            while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
            std::size_t j = i;
            while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
            if (j > i) t.push_back(s.substr(i, j - i));
            i = j;
        }
        return t;
    }
    const std::string& text_;
    const char* name_;
    std::size_t pos_ = 0;
    std::size_t number_ = 0;
    std::vector<Line> constrained_;
};

bool parse_number(const std::string& s, double& v) {
    const char* b = s.data();
    const char* e = b + s.size();
    if (b != e && *b == '+') ++b;
    const auto r = std::from_chars(b, e, v);
    return r.ec == std::errc() && r.ptr == e && std::isfinite(v);
}

bool parse_count(const std::string& s, std::size_t& v) {
    unsigned long long u = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), u);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return false;
    v = static_cast<std::size_t>(u);
    return u <= kMaxOffCount * 64;
}

std::string hex_colour(const double* c, std::int32_t channels) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string s = "#";
    for (int k = 0; k < 3; ++k) {
        const double v = c[channels == 3 ? k : 0];
        const int b = !(v > 0) ? 0 : v >= 255 ? 255 : static_cast<int>(std::lround(v));
        s += kHex[b >> 4];
        s += kHex[b & 15];
    }
    return s;
}

// "OFF" and the counts (on its line or the next): the vertex and face counts, at most 2^26 each.
Status read_off_header(OffLexer& lex, const char* name, Line& line, std::size_t& nv, std::size_t& nf) {
    if (!lex.next(line)) return lex.error(1, "empty file, expected the header \"OFF\"");
    if (line.tokens[0] != "OFF")
        return lex.error(line.number, "expected the header \"OFF\", found \"" + line.tokens[0].substr(0, 32) + "\"");
    std::vector<std::string> counts(line.tokens.begin() + 1, line.tokens.end());
    std::size_t count_line = line.number;
    if (counts.empty()) {
        if (!lex.next(line)) return lex.error(count_line, "missing the vertex and face counts");
        counts = line.tokens;
        count_line = line.number;
    }
    std::size_t ne = 0;
    if (counts.size() < 2 || !parse_count(counts[0], nv) || !parse_count(counts[1], nf) ||
        (counts.size() > 2 && !parse_count(counts[2], ne)))
        return lex.error(count_line, "expected \"vertices faces edges\" counts");
    if (nv > kMaxOffCount || nf > kMaxOffCount)
        return Status::error(StatusCode::limit_exceeded, std::string(name) + ": " + std::to_string(nv) +
                                                             " vertices and " + std::to_string(nf) +
                                                             " faces exceed the limit of 2^26");
    return Status::success();
}

// nv lines "x y z" (z ignored) into m.vertices; the reservation is bounded by the text's size.
// `line` is the last line read, before and after.
Status read_off_vertices(OffLexer& lex, std::size_t nv, std::size_t text_size, Line& line, PolygonMesh& m) {
    m.vertices.reserve(std::min(nv, text_size / 4 + 1));
    for (std::size_t i = 0; i < nv; ++i) {
        if (!lex.next(line))
            return lex.error(line.number, "the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
        double x = 0, y = 0, z = 0;
        if (line.tokens.size() < 3 || !parse_number(line.tokens[0], x) || !parse_number(line.tokens[1], y) ||
            !parse_number(line.tokens[2], z))
            return lex.error(line.number, "vertex " + std::to_string(i) + ": expected three finite numbers \"x y z\"");
        m.vertices.push_back({x, y});
    }
    return Status::success();
}

// nf lines "n v1 .. vn" (n >= 3, indices of m.vertices) into m.faces.
Status read_off_faces(OffLexer& lex, std::size_t nf, std::size_t text_size, Line& line, PolygonMesh& m) {
    const std::size_t nv = m.vertices.size();
    m.faces.reserve(std::min(nf, text_size / 8 + 1));
    for (std::size_t j = 0; j < nf; ++j) {
        if (!lex.next(line))
            return lex.error(line.number, "the file ends after " + std::to_string(j) + " of " + std::to_string(nf) + " faces");
        std::size_t n = 0;
        if (!parse_count(line.tokens[0], n) || n < 3)
            return lex.error(line.number, "face " + std::to_string(j) + ": expected a vertex count >= 3");
        if (line.tokens.size() < n + 1)
            return lex.error(line.number, "face " + std::to_string(j) + ": " + std::to_string(n) +
                                              " vertices announced, " + std::to_string(line.tokens.size() - 1) + " given");
        std::vector<std::uint32_t> f(n);
        for (std::size_t k = 0; k < n; ++k) {
            std::size_t v = 0;
            if (!parse_count(line.tokens[k + 1], v) || v >= nv)
                return lex.error(line.number, "face " + std::to_string(j) + ": vertex index \"" +
                                                  line.tokens[k + 1].substr(0, 32) + "\" is not in 0.." +
                                                  std::to_string(nv == 0 ? 0 : nv - 1));
            f[k] = static_cast<std::uint32_t>(v);
        }
        m.faces.push_back(std::move(f));
    }
    return Status::success();
}

// Skips the trailing lines (edges of some writers) and reads the constrained-edge comments
// the lexer collected on the way.
Status read_constrained_edges(OffLexer& lex, PolygonMesh& m) {
    const std::size_t nv = m.vertices.size();
    Line line;
    while (lex.next(line)) {
    }
    for (const Line& c : lex.constrained()) {
        std::size_t a = 0, b = 0;
        if (c.tokens.size() != 2 || !parse_count(c.tokens[0], a) || !parse_count(c.tokens[1], b) || a >= nv || b >= nv)
            return lex.error(c.number, "bad constrained edge, expected two vertex indices");
        m.constrained_edges.push_back({static_cast<std::uint32_t>(std::min(a, b)), static_cast<std::uint32_t>(std::max(a, b))});
    }
    return Status::success();
}

}  // namespace

Status write_off(const PolygonMesh& mesh, std::string& out) {
    out.clear();
    Status st = check_mesh(mesh, "OFF");
    if (!st) return st;
    // Room for the whole text at once, not a doubling series of copies: a vertex or constrained
    // edge line takes up to about 40 bytes, a face 8 and each of its indices 6 (aloe: 38, 2 and
    // 5.4 on average).
    std::size_t indices = 0;
    for (const auto& f : mesh.faces) indices += f.size();
    out.reserve(64 + 40 * mesh.vertices.size() + 8 * mesh.faces.size() + 6 * indices + 40 * mesh.constrained_edges.size());
    out += "OFF\n";
    detail::append_number(out, mesh.vertices.size());
    out += ' ';
    detail::append_number(out, mesh.faces.size());
    out += " 0\n";
    for (const Vec2& v : mesh.vertices) {
        detail::append_number(out, v.x);
        out += ' ';
        detail::append_number(out, v.y);
        out += " 0\n";
    }
    for (const auto& f : mesh.faces) {
        detail::append_number(out, f.size());
        for (std::uint32_t v : f) {
            out += ' ';
            detail::append_number(out, v);
        }
        out += '\n';
    }
    for (const auto& e : mesh.constrained_edges) {
        out += kConstrainedTag;
        out += ' ';
        detail::append_number(out, e.first);
        out += ' ';
        detail::append_number(out, e.second);
        out += '\n';
    }
    out += "# ccm polygon mesh: image pixels, x right, y down; faces with positive shoelace area\n";
    return Status::success();
}

Status read_off(const std::string& text, PolygonMesh& out, const char* name) {
    out = PolygonMesh{};
    OffLexer lex(text, name);
    Line line;  // the last line read: an early end of the file is reported at it
    std::size_t nv = 0, nf = 0;
    if (const Status st = read_off_header(lex, name, line, nv, nf); !st) return st;
    PolygonMesh m;
    if (const Status st = read_off_vertices(lex, nv, text.size(), line, m); !st) return st;
    if (const Status st = read_off_faces(lex, nf, text.size(), line, m); !st) return st;
    if (const Status st = read_constrained_edges(lex, m); !st) return st;
    out = std::move(m);
    return Status::success();
}

Status load_off(const std::string& path, PolygonMesh& out) {
    out = PolygonMesh{};
    std::vector<std::uint8_t> bytes;
    Status st = read_file(path, bytes);
    if (!st) return st;
    return read_off(std::string(bytes.begin(), bytes.end()), out, path.c_str());
}

std::size_t orient_faces_positively(PolygonMesh& mesh) {
    std::size_t reversed = 0;
    for (auto& f : mesh.faces) {
        if (f.size() < 3) continue;
        bool ok = true;
        for (std::uint32_t v : f) ok = ok && v < mesh.vertices.size();
        if (!ok) continue;
        const Vec2 o = mesh.vertices[f[0]];
        double s = 0;
        for (std::size_t i = 1; i + 1 < f.size(); ++i)
            s += cross(mesh.vertices[f[i]] - o, mesh.vertices[f[i + 1]] - o);
        if (s < 0) {
            std::reverse(f.begin(), f.end());
            ++reversed;
        }
    }
    return reversed;
}

Status write_geojson(const PolygonMesh& mesh, const std::vector<double>& colors, std::int32_t channels,
                     std::string& out) {
    out.clear();
    Status st = check_mesh(mesh, "GeoJSON");
    if (!st) return st;
    if (!colors.empty() && ((channels != 1 && channels != 3) ||
                            colors.size() != mesh.faces.size() * static_cast<std::size_t>(channels)))
        return bad("GeoJSON: " + std::to_string(colors.size()) + " colour values for " +
                   std::to_string(mesh.faces.size()) + " faces x " + std::to_string(channels) + " channels");
    JsonWriter w;
    w.begin_object();
    w.key("type").value("FeatureCollection");
    w.key("ccm_frame").value("image pixels: x right, y down, pixel (x, y) = [x, x+1] x [y, y+1]");
    w.key("features").begin_array();
    for (std::size_t j = 0; j < mesh.faces.size(); ++j) {
        w.begin_object();
        w.key("type").value("Feature");
        w.key("properties").begin_object();
        w.key("index").value(static_cast<std::int64_t>(j));
        if (!colors.empty()) w.key("color").value(hex_colour(&colors[j * channels], channels));
        w.end_object();
        w.key("geometry").begin_object();
        w.key("type").value("Polygon");
        w.key("coordinates").begin_array().begin_array();
        const auto& f = mesh.faces[j];
        for (std::size_t k = 0; k <= f.size(); ++k) {
            const Vec2 p = mesh.vertices[f[k % f.size()]];
            w.begin_array().value(p.x).value(p.y).end_array();
        }
        w.end_array().end_array();
        w.end_object();
        w.end_object();
    }
    w.end_array();
    w.end_object();
    if (!w.ok()) return Status::error(StatusCode::internal_error, "GeoJSON: JSON writer misuse");
    out = w.str();
    return Status::success();
}

}  // namespace ccm
