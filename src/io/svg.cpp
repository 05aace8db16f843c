// io/svg.cpp — SvgWriter (ccm/io.hpp, "SVG"): an SVG 1.1 document whose user units are image
// pixels (viewBox 0 0 W H, y down), so drawings overlay the image exactly.
//
// Coordinates are written rounded to 1/10000 px in their shortest decimal form: far below what
// any renderer resolves, and it keeps files small. Non-finite values, which a validated mesh
// never has, are written as 0 so the document always parses.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/detail/append_number.hpp"
#include "ccm/io.hpp"

#include <cmath>
#include <utility>

namespace ccm {

namespace {

double rounded(double v) {
    if (!std::isfinite(v)) return 0.0;
    const double r = std::round(v * 1e4) / 1e4;
    return r == 0.0 ? 0.0 : r;  // no "-0"
}

std::string num(double v) { return format_double(rounded(v)); }

// num(v) appended without a temporary string (the polygon loop's allocations were most of the
// SVG time).
void append_num(std::string& out, double v) { detail::append_number(out, rounded(v)); }

void append_colour(std::string& out, Rgb8 c) {
    static constexpr char kHex[] = "0123456789abcdef";
    const char s[7] = {'#', kHex[c.r >> 4], kHex[c.r & 15], kHex[c.g >> 4], kHex[c.g & 15], kHex[c.b >> 4], kHex[c.b & 15]};
    out.append(s, 7);
}

std::string colour(Rgb8 c) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string s = "#";
    for (const std::uint8_t v : {c.r, c.g, c.b}) {
        s += kHex[v >> 4];
        s += kHex[v & 15];
    }
    return s;
}

}  // namespace

SvgWriter::SvgWriter(double width, double height) : SvgWriter(width, height, std::string{}) {}

SvgWriter::SvgWriter(double width, double height, std::string buffer) : text_(std::move(buffer)) {
    const std::string w = num(width), h = num(height);
    text_.clear();
    text_ += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
            w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
}

void SvgWriter::polygon(const std::vector<Vec2>& points, Rgb8 fill, double stroke_width, Rgb8 stroke,
                        std::int64_t id) {
    text_ += "<polygon";
    if (id >= 0) {
        text_ += " id=\"f";
        detail::append_number(text_, id);
        text_ += '"';
    }
    text_ += " points=\"";
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (i) text_ += ' ';
        append_num(text_, points[i].x);
        text_ += ',';
        append_num(text_, points[i].y);
    }
    text_ += "\" fill=\"";
    append_colour(text_, fill);
    text_ += '"';
    if (stroke_width > 0.0 && std::isfinite(stroke_width))
        text_ += " stroke=\"" + colour(stroke) + "\" stroke-width=\"" + num(stroke_width) + "\" stroke-linejoin=\"round\"";
    text_ += "/>\n";
}

void SvgWriter::line(Vec2 a, Vec2 b, Rgb8 stroke, double stroke_width) {
    text_ += "<line x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) + "\" x2=\"" + num(b.x) + "\" y2=\"" + num(b.y) +
             "\" stroke=\"" + colour(stroke) + "\" stroke-width=\"" + num(stroke_width) +
             "\" stroke-linecap=\"round\"/>\n";
}

void SvgWriter::circle(Vec2 centre, double radius, Rgb8 fill) {
    text_ += "<circle cx=\"" + num(centre.x) + "\" cy=\"" + num(centre.y) + "\" r=\"" + num(radius) + "\" fill=\"" +
             colour(fill) + "\"/>\n";
}

void SvgWriter::raw(const std::string& markup) { text_ += markup; }

std::string SvgWriter::finish() {
    // The writer keeps its text, so finish() can be called again (same result plus anything
    // added in between).
    return text_ + "</svg>\n";
}

std::string SvgWriter::release() {
    text_ += "</svg>\n";
    std::string document = std::move(text_);
    text_.clear();  // a moved-from string is only "valid": make it empty
    return document;
}

}  // namespace ccm
