// ccm/detail/append_number.hpp — a number's decimal text appended to a string, for the writers of
// text formats (OFF, SVG, JSON). Like parallel.hpp it serves ccm's own .cpp files only and is not
// installed.
//
// SPDX-License-Identifier: MIT
#pragma once

#include <charconv>
#include <string>

namespace ccm::detail {

/// The text of `v` appended to `out` by std::to_chars, without a temporary string: an integer
/// exactly, a finite double in the shortest form that reads back the same (format_double's
/// text; the callers handle NaN and infinities). A text writer's loop of many numbers spent
/// about half its time in temporary strings before (the OFF of aloe: 2.7 ms, now 1.4).
template <class Number>
void append_number(std::string& out, Number v) {
    char buffer[32];  // the longest shortest double, "-2.2250738585072014e-308", has 24
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, r.ptr);
}

}  // namespace ccm::detail
