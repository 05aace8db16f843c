// core/format.cpp — format_double (ccm/core.hpp): the shortest decimal form that reads back to the
// same double, by std::to_chars, never influenced by the C locale.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/core.hpp"

#include <charconv>
#include <cmath>

namespace ccm {

std::string format_double(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
    char buffer[64];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, r.ptr);  // 64 bytes always suffice for the shortest form
}

}  // namespace ccm
