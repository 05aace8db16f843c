// tests/test_json_svg.cpp — the text writers of ccm/io.hpp: JsonWriter and format_double
// (escaping, shortest round-trip numbers, structure and misuse) and SvgWriter (pixel viewBox,
// elements, well-formedness).
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/io.hpp"
#include "support/rng.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

using ccm::testing::SplitMix64;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// JSON
// ---------------------------------------------------------------------------------------------

TEST_CASE("format_double: shortest round trip, known answers", "[io][json]") {
    CHECK(ccm::format_double(0.1) == "0.1");
    CHECK(ccm::format_double(1.0) == "1");
    CHECK(ccm::format_double(-0.0) == "-0");
    CHECK(ccm::format_double(1e300) == "1e+300");
    CHECK(ccm::format_double(9.626) == "9.626");
    CHECK(ccm::format_double(5e-324) == "5e-324");
    CHECK(ccm::format_double(std::numeric_limits<double>::quiet_NaN()) == "nan");
    CHECK(ccm::format_double(std::numeric_limits<double>::infinity()) == "inf");
    CHECK(ccm::format_double(-std::numeric_limits<double>::infinity()) == "-inf");
}

TEST_CASE("format_double: random bit patterns read back bit-identically with strtod", "[io][json]") {
    SplitMix64 rng{2024};
    int tested = 0;
    for (int i = 0; i < 20000; ++i) {
        std::uint64_t bits = rng.next();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v)) continue;
        if (i % 2) v = static_cast<double>(static_cast<std::int64_t>(bits >> 20)) / 1024.0;  // "ordinary" values too
        const std::string text = ccm::format_double(v);
        const double back = std::strtod(text.c_str(), nullptr);
        std::uint64_t a, b;
        std::memcpy(&a, &v, 8);
        std::memcpy(&b, &back, 8);
        INFO(text);
        REQUIRE(a == b);
        ++tested;
    }
    CHECK(tested > 15000);
}

TEST_CASE("JsonWriter: structure, commas, escaping, non-finite numbers", "[io][json]") {
    ccm::JsonWriter j;
    j.begin_object()
        .key("name").value("ca\"t\\\n\x01\x1f")
        .key("utf8").value("déjà vu")
        .key("n").value(42)
        .key("big").value(std::int64_t{-9007199254740993})
        .key("u").value(std::uint32_t{4000000000u})
        .key("x").value(0.25)
        .key("nan").value(std::numeric_limits<double>::quiet_NaN())
        .key("inf").value(-std::numeric_limits<double>::infinity())
        .key("ok").value(true)
        .key("none").null()
        .key("list").begin_array().value(1).value(2.5).begin_object().end_object().begin_array().end_array().end_array()
        .key("c_str").value(static_cast<const char*>(nullptr))
        .end_object();
    REQUIRE(j.ok());
    CHECK(j.str() ==
          "{\"name\":\"ca\\\"t\\\\\\n\\u0001\\u001f\",\"utf8\":\"déjà vu\",\"n\":42,\"big\":-9007199254740993,"
          "\"u\":4000000000,\"x\":0.25,\"nan\":null,\"inf\":null,\"ok\":true,\"none\":null,"
          "\"list\":[1,2.5,{},[]],\"c_str\":null}\n");

    ccm::JsonWriter scalar;
    scalar.value(1.5);
    CHECK(scalar.ok());
    CHECK(scalar.str() == "1.5\n");
}

TEST_CASE("JsonWriter: misuse is reported by ok()", "[io][json]") {
    {
        ccm::JsonWriter j;
        j.begin_object().value(1);  // a value where a key is due
        CHECK_FALSE(j.ok());
    }
    {
        ccm::JsonWriter j;
        j.begin_array().key("k");  // a key in an array
        CHECK_FALSE(j.ok());
    }
    {
        ccm::JsonWriter j;
        j.begin_object().end_array();
        CHECK_FALSE(j.ok());
    }
    {
        ccm::JsonWriter j;
        j.begin_object().key("k").end_object();  // the key's value is missing
        CHECK_FALSE(j.ok());
    }
    {
        ccm::JsonWriter j;
        j.value(1).value(2);  // two top-level values
        CHECK_FALSE(j.ok());
    }
    {
        ccm::JsonWriter j;
        j.end_object();
        CHECK_FALSE(j.ok());
    }
}

// ---------------------------------------------------------------------------------------------
// SVG
// ---------------------------------------------------------------------------------------------

namespace {

// A small well-formedness check: tags balance, attributes are quoted, no stray '<' or '&'.
bool well_formed_xml(const std::string& s, std::string& why) {
    std::vector<std::string> open;
    std::size_t i = 0;
    if (s.compare(0, 5, "<?xml") == 0) i = s.find("?>") + 2;
    while (i < s.size()) {
        if (s[i] == '&') {
            why = "bare & at " + std::to_string(i);
            return false;
        }
        if (s[i] != '<') {
            ++i;
            continue;
        }
        const std::size_t end = s.find('>', i);
        if (end == std::string::npos) {
            why = "unclosed tag";
            return false;
        }
        std::string tag = s.substr(i + 1, end - i - 1);
        std::size_t quotes = 0;
        for (char c : tag) quotes += c == '"';
        if (quotes % 2 || tag.find('<') != std::string::npos) {
            why = "bad tag " + tag;
            return false;
        }
        if (tag[0] == '/') {
            if (open.empty() || open.back() != tag.substr(1)) {
                why = "mismatched " + tag;
                return false;
            }
            open.pop_back();
        } else if (tag.back() != '/') {
            open.push_back(tag.substr(0, tag.find(' ')));
        }
        i = end + 1;
    }
    if (!open.empty()) why = "unclosed " + open.back();
    return open.empty();
}

}  // namespace

TEST_CASE("SvgWriter: viewBox in pixels, elements, well-formed", "[io][svg]") {
    ccm::SvgWriter svg(481, 321);
    svg.polygon({{0, 0}, {10.5, 0}, {10.5, 7.25}}, {255, 0, 16});
    svg.polygon({{1, 1}, {2, 1}, {2, 2}, {1, 2}}, {1, 2, 3}, 0.5, {250, 251, 252}, 17);
    svg.line({0.1234567, 3}, {std::numeric_limits<double>::quiet_NaN(), -0.00001}, {0, 0, 0}, 1.0);
    svg.circle({5, 5}, 2.5, {9, 9, 9});
    svg.raw("<g id=\"extra\"></g>\n");
    const std::string text = svg.finish();
    CHECK(contains(text, "viewBox=\"0 0 481 321\""));
    CHECK(contains(text, "points=\"0,0 10.5,0 10.5,7.25\" fill=\"#ff0010\""));
    CHECK(contains(text, "id=\"f17\""));
    CHECK(contains(text, "stroke=\"#fafbfc\" stroke-width=\"0.5\""));
    CHECK(contains(text, "x1=\"0.1235\""));
    CHECK(contains(text, "x2=\"0\" y2=\"0\""));  // NaN and -0.00001 written as 0
    CHECK(contains(text, "<circle cx=\"5\" cy=\"5\" r=\"2.5\" fill=\"#090909\"/>"));
    CHECK(text.size() > 6);
    CHECK(text.compare(text.size() - 7, 7, "</svg>\n") == 0);
    std::string why;
    CHECK(well_formed_xml(text, why));
    INFO(why);
    CHECK(svg.finish() == text);
}

TEST_CASE("SvgWriter: writing into a reused buffer and releasing the text give finish()'s document", "[io][svg]") {
    auto draw = [](ccm::SvgWriter& svg) {
        svg.polygon({{0, 0}, {10.5, 0}, {10.5, 7.25}}, {255, 0, 16}, 0.0, {}, 3);
        svg.line({1, 2}, {3, 4}, {5, 6, 7}, 0.5);
    };
    ccm::SvgWriter plain(64, 48);
    draw(plain);
    const std::string expected = plain.finish();
    std::string buffer(100000, 'x');  // old text: dropped, its storage reused
    const std::size_t capacity = buffer.capacity();
    ccm::SvgWriter reused(64, 48, std::move(buffer));
    draw(reused);
    const std::string released = reused.release();
    CHECK(released == expected);
    CHECK(released.capacity() == capacity);
    CHECK(reused.release() == "</svg>\n");  // the writer was left empty
}
