// cli/tri_files.cpp — Triangle's .node/.poly readers and .node/.ele/.edge/.neigh/.poly writers
// (see tri_files.hpp). Every malformed input is an error naming the file and line.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/tri_files.hpp"

#include "cli/cli.hpp"
#include "cli/tri_carry.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string_view>

namespace ccm::cli {
namespace {

constexpr std::int64_t kMaxCount = std::int64_t{1} << 26;  // vertices, segments or holes per file
constexpr std::int64_t kMaxAttributes = 1024;

/// A finite number: std::from_chars (no locale, no allocation; correctly rounded as strtod is),
/// and for what it does not take (a leading '+', hexadecimal) or reads differently (subnormals,
/// which strtod flags as a range error) the strtod of parse_double, so the accepted set is
/// parse_double's.
bool parse_real(std::string_view token, double& v) {
    double x = 0;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), x);
    if (r.ec == std::errc() && r.ptr == token.data() + token.size() && std::isfinite(x) &&
        (x == 0 || std::fabs(x) >= std::numeric_limits<double>::min())) {
        v = x;
        return true;
    }
    return parse_double(std::string(token).c_str(), v);
}

bool parse_integer(std::string_view token, std::int64_t& v) {
    const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
    return r.ec == std::errc() && r.ptr == token.data() + token.size() && !token.empty();
}

/// Splits a text into records: whitespace-separated tokens of a line, '#' to end of line a
/// comment, blank lines skipped. Tokens are views into the text.
class Records {
public:
    Records(const std::string& name, const std::string& text) : name_(name), text_(text) {}

    bool next(std::vector<std::string_view>& tokens) {
        tokens.clear();
        const char* const data = text_.data();
        const std::size_t size = text_.size();
        while (pos_ < size) {
            const void* newline = std::memchr(data + pos_, '\n', size - pos_);
            const std::size_t end = newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - data) : size;
            ++line_;
            std::size_t i = pos_;
            pos_ = end + 1;
            while (i < end) {
                while (i < end && is_separator(data[i])) ++i;
                if (i < end && data[i] == '#') break;  // a comment to the end of the line
                std::size_t j = i;
                while (j < end && !is_separator(data[j]) && data[j] != '#') ++j;
                if (j > i) tokens.emplace_back(data + i, j - i);
                i = j;
            }
            if (!tokens.empty()) return true;
        }
        return false;
    }

    Status error(const std::string& what) const {
        return Status::error(StatusCode::decode_error, name_ + ":" + std::to_string(line_) + ": " + what);
    }
    Status integer(std::string_view token, std::int64_t& v, const char* what) const {
        if (!parse_integer(token, v))
            return error(std::string("expected an integer for ") + what + ", got '" + std::string(token) + "'");
        return Status::success();
    }
    Status real(std::string_view token, double& v, const char* what) const {
        if (!parse_real(token, v))
            return error(std::string("expected a finite number for ") + what + ", got '" + std::string(token) + "'");
        return Status::success();
    }
    Status count(std::string_view token, std::int64_t& v, const char* what) const {
        Status st = integer(token, v, what);
        if (!st) return st;
        if (v < 0) return error(std::string("negative ") + what);
        if (v > kMaxCount) return Status::error(StatusCode::limit_exceeded, name_ + ":" + std::to_string(line_) + ": too many " + what);
        return Status::success();
    }

private:
    static bool is_separator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; }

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
Status read_vertices(Records& rec, const std::vector<std::string_view>& header, TriangleInput& out) {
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
    std::vector<std::string_view> tok;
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

/// Reads the segment section: endpoints in the numbering of the vertices already read.
Status read_segments(Records& rec, TriangleInput& out) {
    const std::int64_t nv = static_cast<std::int64_t>(out.pslg.vertices.size());
    const std::int64_t base = out.first_number;
    std::vector<std::string_view> tok;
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
    return Status::success();
}

/// Reads the hole section.
Status read_holes(Records& rec, TriangleInput& out) {
    std::vector<std::string_view> tok;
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
    return Status::success();
}

/// Reads the optional regional attribute / area constraint section (-A, -a without a number).
Status read_regions(Records& rec, TriangleInput& out) {
    std::vector<std::string_view> tok;
    if (!rec.next(tok)) return Status::success();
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
    return Status::success();
}

}  // namespace

Status parse_node(const std::string& name, const std::string& text, TriangleInput& out) {
    out = TriangleInput{};
    Records rec(name, text);
    std::vector<std::string_view> header;
    if (!rec.next(header)) return rec.error("empty file (expected '<#vertices> 2 <#attributes> <#markers>')");
    return read_vertices(rec, header, out);
}

Status parse_poly(const std::string& name, const std::string& text, const std::string& node_name,
                  const std::string* node_text, TriangleInput& out) {
    out = TriangleInput{};
    Records rec(name, text);
    std::vector<std::string_view> tok;
    if (!rec.next(tok)) return rec.error("empty file (expected '<#vertices> 2 <#attributes> <#markers>')");
    std::int64_t n = 0;
    CCM_TRY(rec.count(tok[0], n, "vertices"));
    if (n == 0) {
        if (!node_text) return rec.error("0 vertices here and no " + node_name + " to read them from");
        CCM_TRY(parse_node(node_name, *node_text, out));
    } else {
        CCM_TRY(read_vertices(rec, tok, out));
    }
    CCM_TRY(read_segments(rec, out));
    CCM_TRY(read_holes(rec, out));
    return read_regions(rec, out);
}

Status parse_ele(const std::string& name, const std::string& text, int first_vertex, std::size_t vertex_count,
                 TriangleElements& out) {
    out = TriangleElements{};
    Records rec(name, text);
    std::vector<std::string_view> tok;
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
    std::vector<std::string_view> tok;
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

namespace {

/// m * t as a 128-bit number (hi, lo), from 32-bit halves (standard C++ has no 128-bit type).
void multiply_64x64(std::uint64_t m, std::uint64_t t, std::uint64_t& hi, std::uint64_t& lo) {
    const std::uint64_t m_lo = m & 0xffffffffu, m_hi = m >> 32, t_lo = t & 0xffffffffu, t_hi = t >> 32;
    const std::uint64_t p0 = m_lo * t_lo, p1 = m_lo * t_hi, p2 = m_hi * t_lo, p3 = m_hi * t_hi;
    const std::uint64_t mid = (p0 >> 32) + (p1 & 0xffffffffu) + (p2 & 0xffffffffu);
    lo = (mid << 32) | (p0 & 0xffffffffu);
    hi = p3 + (p1 >> 32) + (p2 >> 32) + (mid >> 32);
}

/// Writes v as printf's "%.17g" does and returns the end (room for 32 characters), for the
/// magnitudes mesh coordinates have, [1e-3, 2^53): there v = m / 2^s exactly (m < 2^53, s in
/// 1..63), so its 17 significant digits N = v * 10^p (p = 16 - X, X its decimal exponent, 0 <= p
/// <= 19) are m * 10^p / 2^s rounded half to even — exact in 128-bit integer arithmetic — and
/// %g prints them in fixed notation (X in -3..15) without trailing zeros. Other magnitudes, zero
/// and non-finite values go to std::to_chars (the same text, slower: it handles every case).
char* write_g17(char* at, char* end, double v) {
    const double a = std::fabs(v);
    if (!(a >= 1e-3 && a < 9007199254740992.0)) return std::to_chars(at, end, v, std::chars_format::general, 17).ptr;
    int binary_exponent = 0;
    const double fraction = std::frexp(a, &binary_exponent);  // a = fraction * 2^e, fraction in [0.5, 1)
    const std::uint64_t m = static_cast<std::uint64_t>(std::ldexp(fraction, 53));
    const int s = 53 - binary_exponent;
    if (s < 1 || s > 63) return std::to_chars(at, end, v, std::chars_format::general, 17).ptr;
    static constexpr std::uint64_t kPow10[20] = {1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull,
                                                 10000000ull, 100000000ull, 1000000000ull, 10000000000ull,
                                                 100000000000ull, 1000000000000ull, 10000000000000ull,
                                                 100000000000000ull, 1000000000000000ull, 10000000000000000ull,
                                                 100000000000000000ull, 1000000000000000000ull,
                                                 10000000000000000000ull};
    // A guess at the decimal exponent from the binary one (log10(2) = 0.30103), off by at most one
    // and corrected below.
    int x = static_cast<int>(std::floor((binary_exponent - 1) * 0.30102999566398120));
    std::uint64_t n = 0;
    for (int attempt = 0;; ++attempt) {
        const int p = 16 - x;
        if (attempt == 4 || p < 0 || p > 19) return std::to_chars(at, end, v, std::chars_format::general, 17).ptr;
        std::uint64_t hi = 0, lo = 0;
        multiply_64x64(m, kPow10[p], hi, lo);
        n = (lo >> s) | (hi << (64 - s));  // s in 1..63; the quotient fits (it is below 10^18)
        const std::uint64_t rest = lo & ((std::uint64_t{1} << s) - 1), half = std::uint64_t{1} << (s - 1);
        if ((hi >> s) != 0) n = ~std::uint64_t{0};  // far too large: x was too small
        else if (rest > half || (rest == half && (n & 1))) ++n;
        if (n >= kPow10[17]) ++x;
        else if (n < kPow10[16]) --x;
        else break;
    }
    char digits[17];
    for (int i = 16; i >= 0; --i, n /= 10) digits[i] = static_cast<char>('0' + n % 10);
    if (v < 0) *at++ = '-';
    int last = 16;  // the last digit kept: trailing zeros after the point go
    while (last > std::max(x, 0) && digits[last] == '0') --last;
    if (x >= 0) {
        std::memcpy(at, digits, static_cast<std::size_t>(x) + 1);
        at += x + 1;
        if (last > x) {
            *at++ = '.';
            std::memcpy(at, digits + x + 1, static_cast<std::size_t>(last - x));
            at += last - x;
        }
    } else {
        *at++ = '0';
        *at++ = '.';
        for (int i = 0; i < -x - 1; ++i) *at++ = '0';
        std::memcpy(at, digits, static_cast<std::size_t>(last) + 1);
        at += last + 1;
    }
    return at;
}

/// Appends Triangle's text records to a string: integers, and reals as "  %.17g" would print
/// them (write_g17), numbers separated by two spaces. Writes into
/// spare capacity through a pointer (one size check a number, no call per piece); the string
/// has its final length once the writer is gone.
class RecordWriter {
public:
    RecordWriter(std::string& out, std::size_t expected_bytes) : out_(out) {
        out_.clear();
        grow(expected_bytes);
    }
    ~RecordWriter() { out_.resize(static_cast<std::size_t>(at_ - out_.data())); }
    RecordWriter(const RecordWriter&) = delete;
    RecordWriter& operator=(const RecordWriter&) = delete;

    RecordWriter& integer(std::int64_t v) {
        room(24);
        at_ = std::to_chars(at_, end_, v).ptr;
        return *this;
    }
    RecordWriter& then_integer(std::int64_t v) {
        room(26);
        *at_++ = ' ';
        *at_++ = ' ';
        at_ = std::to_chars(at_, end_, v).ptr;
        return *this;
    }
    RecordWriter& then_real(double v) {
        room(40);  // two spaces, sign, 17 digits, point, "e-308"
        *at_++ = ' ';
        *at_++ = ' ';
        at_ = write_g17(at_, end_, v);
        return *this;
    }
    RecordWriter& text(const std::string& s) {
        room(s.size());
        std::memcpy(at_, s.data(), s.size());
        at_ += s.size();
        return *this;
    }
    RecordWriter& end_line() {
        room(1);
        *at_++ = '\n';
        return *this;
    }

private:
    void room(std::size_t n) {
        if (static_cast<std::size_t>(end_ - at_) < n) grow(2 * out_.size() + n + 256);
    }
    void grow(std::size_t size) {
        const std::size_t used = at_ ? static_cast<std::size_t>(at_ - out_.data()) : 0;
        out_.resize(std::max(size, used));
        at_ = out_.data() + used;
        end_ = out_.data() + out_.size();
    }

    std::string& out_;
    char* at_ = nullptr;
    char* end_ = nullptr;
};

// .node: number, x, y, attributes, marker.
void format_node(const TriMesh& mesh, const TriangleInput& input, const TriangleCarry& carry, std::int64_t base,
                 std::string& out) {
    const std::size_t nv = mesh.vertices.size(), nva = input.attribute_count;
    RecordWriter node(out, 64 + nv * (52 + 25 * nva));
    node.integer(static_cast<std::int64_t>(nv)).then_integer(2).then_integer(static_cast<std::int64_t>(nva)).then_integer(1).end_line();
    for (std::size_t v = 0; v < nv; ++v) {
        node.integer(static_cast<std::int64_t>(v) + base).then_real(mesh.vertices[v].x).then_real(mesh.vertices[v].y);
        for (std::size_t a = 0; a < nva; ++a) node.then_real(v < carry.vertex_attributes.size() ? carry.vertex_attributes[v][a] : 0.0);
        node.then_integer(v < carry.vertex_markers.size() ? carry.vertex_markers[v] : 0).end_line();
    }
}

// .ele: number, three corners, triangle attributes.
void format_ele(const TriMesh& mesh, const TriangleCarry& carry, std::int64_t base, std::string& out) {
    const std::size_t nt = mesh.triangles.size();
    const std::size_t na =
        nt > 0 && carry.triangle_attributes.size() == nt * carry.triangle_attribute_count ? carry.triangle_attribute_count : 0;
    RecordWriter ele(out, 64 + nt * (32 + 25 * na));
    ele.integer(static_cast<std::int64_t>(nt)).then_integer(3).then_integer(static_cast<std::int64_t>(na)).end_line();
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& v = mesh.triangles[t];
        ele.integer(static_cast<std::int64_t>(t) + base).then_integer(v[0] + base).then_integer(v[1] + base).then_integer(v[2] + base);
        for (std::size_t a = 0; a < na; ++a) ele.then_real(carry.triangle_attributes[t * na + a]);
        ele.end_line();
    }
}

// The mesh's edges, each once, with boundary markers (the lines of .edge when asked), and the
// constrained ones among them (the segment lines of .poly when asked); counts for the headers.
struct EdgeRecords {
    std::string edge_lines, segment_lines;
    std::int64_t edges = 0, segments = 0;
};

void format_edge_records(const TriMesh& mesh, const TriangleCarry& carry, std::int64_t base, bool want_edge,
                         bool want_poly, EdgeRecords& r) {
    const std::size_t nt = mesh.triangles.size();
    // The writers give the strings their length when they go, at the end of this function.
    RecordWriter edges(r.edge_lines, want_edge ? 16 + nt * 40 : 0), segments(r.segment_lines, want_poly ? 16 + nt * 8 : 0);
    for (std::size_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t s = mesh.neighbours[t][k];
            if (s != kNoIndex && s < t) continue;
            const bool segment = want_poly && mesh.constrained[t][k];
            if (!want_edge && !segment) {
                ++r.edges;
                continue;
            }
            const std::uint32_t a = mesh.triangles[t][(k + 1) % 3], b = mesh.triangles[t][(k + 2) % 3];
            // An edge on an input segment has its marker; other boundary edges 1, the rest 0.
            const auto found = carry.segment_markers.find(edge_key(a, b));
            std::int64_t marker = found != carry.segment_markers.end() ? found->second : 0;
            if (marker == 0 && s == kNoIndex) marker = 1;
            if (want_edge) edges.integer(r.edges + base).then_integer(a + base).then_integer(b + base).then_integer(marker).end_line();
            ++r.edges;
            if (segment) {
                segments.integer(r.segments + base).then_integer(a + base).then_integer(b + base).then_integer(marker).end_line();
                ++r.segments;
            }
        }
}

// .poly: no vertices (they are in .node), the segments, the holes.
void format_poly(const TriangleInput& input, const EdgeRecords& r, std::int64_t base, std::string& out) {
    RecordWriter poly(out, 64 + r.segment_lines.size() + 60 * input.pslg.holes.size());
    poly.integer(0).then_integer(2).then_integer(static_cast<std::int64_t>(input.attribute_count)).then_integer(1).end_line();
    poly.integer(r.segments).then_integer(1).end_line();
    poly.text(r.segment_lines);
    poly.integer(static_cast<std::int64_t>(input.pslg.holes.size())).end_line();
    for (std::size_t h = 0; h < input.pslg.holes.size(); ++h)
        poly.integer(static_cast<std::int64_t>(h) + base).then_real(input.pslg.holes[h].x).then_real(input.pslg.holes[h].y).end_line();
}

// .neigh: each triangle's three neighbours, -1 on the boundary.
void format_neigh(const TriMesh& mesh, std::int64_t base, std::string& out) {
    const std::size_t nt = mesh.triangles.size();
    RecordWriter neigh(out, 16 + nt * 32);
    neigh.integer(static_cast<std::int64_t>(nt)).then_integer(3).end_line();
    for (std::size_t t = 0; t < nt; ++t) {
        neigh.integer(static_cast<std::int64_t>(t) + base);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t s = mesh.neighbours[t][k];
            neigh.then_integer(s == kNoIndex ? -1 : s + base);
        }
        neigh.end_line();
    }
}

}  // namespace

void format_outputs(const TriMesh& mesh, const TriangleInput& input, const TriangleCarry& carry, int first,
                    bool want_edge, bool want_neigh, bool want_poly, TriangleOutput& out) {
    const std::int64_t base = first;
    format_node(mesh, input, carry, base, out.node);
    format_ele(mesh, carry, base, out.ele);
    EdgeRecords records;
    format_edge_records(mesh, carry, base, want_edge, want_poly, records);
    if (want_edge) {
        RecordWriter(out.edge, 16 + records.edge_lines.size()).integer(records.edges).then_integer(1).end_line().text(records.edge_lines);
    }
    if (want_poly) format_poly(input, records, base, out.poly);
    if (want_neigh) format_neigh(mesh, base, out.neigh);
}

}  // namespace ccm::cli
