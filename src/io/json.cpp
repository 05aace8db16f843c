// io/json.cpp — JsonWriter (ccm/io.hpp, "JSON"): RFC 8259 text, escaping per its section 7,
// numbers by std::to_chars (shortest representation that reads back to the same double, never
// influenced by the C locale; format_double in core/format.cpp).
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/detail/append_number.hpp"
#include "ccm/io.hpp"

#include <cmath>

namespace ccm {

namespace {

void append_escaped(std::string& out, const std::string& text) {
    static constexpr char kHex[] = "0123456789abcdef";
    out += '"';
    for (const char ch : text) {
        const unsigned char c = static_cast<unsigned char>(ch);
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\b': out += "\\b"; break;
            case '\f': out += "\\f"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (c < 0x20) {
                    out += "\\u00";
                    out += kHex[c >> 4];
                    out += kHex[c & 15];
                } else {
                    out += ch;  // everything else, including UTF-8 sequences, verbatim
                }
        }
    }
    out += '"';
}

}  // namespace


void JsonWriter::before_value() {
    if (stack_.empty()) {
        if (!text_.empty()) ok_ = false;  // a second top-level value
        return;
    }
    if (stack_.back() == '{') {
        if (!expect_value_) ok_ = false;  // a value where a key is due
        expect_value_ = false;
        return;
    }
    if (has_items_.back()) text_ += ',';
    has_items_.back() = true;
}

JsonWriter& JsonWriter::begin_object() {
    before_value();
    text_ += '{';
    stack_.push_back('{');
    has_items_.push_back(false);
    return *this;
}

JsonWriter& JsonWriter::begin_array() {
    before_value();
    text_ += '[';
    stack_.push_back('[');
    has_items_.push_back(false);
    return *this;
}

JsonWriter& JsonWriter::end_object() {
    if (stack_.empty() || stack_.back() != '{' || expect_value_) {
        ok_ = false;
        return *this;
    }
    text_ += '}';
    stack_.pop_back();
    has_items_.pop_back();
    if (stack_.empty()) text_ += '\n';
    return *this;
}

JsonWriter& JsonWriter::end_array() {
    if (stack_.empty() || stack_.back() != '[') {
        ok_ = false;
        return *this;
    }
    text_ += ']';
    stack_.pop_back();
    has_items_.pop_back();
    if (stack_.empty()) text_ += '\n';
    return *this;
}

JsonWriter& JsonWriter::key(const std::string& name) {
    if (stack_.empty() || stack_.back() != '{' || expect_value_) {
        ok_ = false;
        return *this;
    }
    if (has_items_.back()) text_ += ',';
    has_items_.back() = true;
    append_escaped(text_, name);
    text_ += ':';
    expect_value_ = true;
    return *this;
}

JsonWriter& JsonWriter::value(const std::string& text) {
    before_value();
    append_escaped(text_, text);
    if (stack_.empty()) text_ += '\n';
    return *this;
}

JsonWriter& JsonWriter::value(const char* text) {
    if (!text) return null();
    return value(std::string(text));
}

JsonWriter& JsonWriter::value(double number) {
    if (!std::isfinite(number)) return null();  // JSON has no NaN or infinity
    before_value();
    text_ += format_double(number);
    if (stack_.empty()) text_ += '\n';
    return *this;
}

JsonWriter& JsonWriter::value(std::int64_t number) {
    before_value();
    detail::append_number(text_, number);
    if (stack_.empty()) text_ += '\n';
    return *this;
}

JsonWriter& JsonWriter::value(bool flag) {
    before_value();
    text_ += flag ? "true" : "false";
    if (stack_.empty()) text_ += '\n';
    return *this;
}

JsonWriter& JsonWriter::null() {
    before_value();
    text_ += "null";
    if (stack_.empty()) text_ += '\n';
    return *this;
}

}  // namespace ccm
