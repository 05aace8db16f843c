// render/to_byte.hpp — a colour value to an 8-bit sample, for the renderers (private).
//
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

namespace ccm::render_detail {

/// v rounded to the nearest integer (halves away from zero, as std::lround) and clamped to
/// 0..255; NaN gives 0. For 0.5 <= v < 255, v + 0.5 rounds to a double whose integer part is
/// that of the exact sum (0.5 is a multiple of v's ulp, and a sum that reaches the next binade
/// can round only to within that binade's first half-integer), so truncation gives lround(v)
/// without the library call. Below 0.5 the answer is 0: the largest double below 0.5 would
/// round up in v + 0.5.
inline std::uint8_t to_byte(double v) {
    if (!(v >= 0.5)) return 0;
    if (v >= 255) return 255;
    return static_cast<std::uint8_t>(v + 0.5);
}

}  // namespace ccm::render_detail
