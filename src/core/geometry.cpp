// core/geometry.cpp — the small geometric helpers every stage shares (ccm/core.hpp): the angle
// between two vectors, a corner's angle, a polygon's signed area.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/core.hpp"

#include <cmath>

namespace ccm {

double vector_angle(Vec2 u, Vec2 v) { return std::atan2(std::fabs(cross(u, v)), dot(u, v)); }

double corner_angle(Vec2 p, Vec2 q, Vec2 r) { return vector_angle(p - q, r - q); }

double twice_signed_area(const Vec2* pts, std::size_t n) {
    double twice_area = 0;
    for (std::size_t i = 1; i + 1 < n; ++i) twice_area += cross(pts[i] - pts[0], pts[i + 1] - pts[0]);
    return twice_area;
}

}  // namespace ccm
