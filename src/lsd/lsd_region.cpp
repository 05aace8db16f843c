// lsd/lsd_region.cpp — line-support regions of LSD (IPOL 2012 LSD paper §3 "Region growing",
// §4 "Rectangular approximation", §4.3 "Refinement";
// docs/lsd.md#regions-rectangles-and-refinement).
//
// A region grows from a seed by adding 8-connected free pixels whose level-line angle is within
// the tolerance of the region's angle; the region angle is the direction of the sum of the unit
// vectors of its pixels and is updated after every addition (the paper's θ_region), so the
// order of visits matters and follows the reference (breadth first, neighbours x-major).
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "lsd/lsd_internal.hpp"

#include <algorithm>
#include <cmath>

namespace ccm::lsd {

namespace {

// LSD's own test, for tolerances where it differs from the angular distance (>= pi/2).
Dir region_grow_by_angle(const Field& f, Pixel seed, double tol, Region& region) {
    const std::size_t sw = static_cast<std::size_t>(f.width);
    const std::size_t s = static_cast<std::size_t>(seed.y) * sw + static_cast<std::size_t>(seed.x);
    double theta = dir_angle(f.dir(s));
    double sx = std::cos(theta);
    double sy = std::sin(theta);
    f.used.take(s);
    const std::int32_t w = f.width, h = f.height;
    for (std::size_t i = 0; i < region.size(); ++i) {
        const Pixel p = region[i];
        const std::int32_t x0 = std::max(p.x - 1, 0), x1 = std::min(p.x + 1, w - 1);
        const std::int32_t y0 = std::max(p.y - 1, 0), y1 = std::min(p.y + 1, h - 1);
        for (std::int32_t xx = x0; xx <= x1; ++xx) {
            for (std::int32_t yy = y0; yy <= y1; ++yy) {
                const std::size_t j =
                    static_cast<std::size_t>(yy) * sw + static_cast<std::size_t>(xx);
                if (f.used.taken(j)) continue;
                const double a = dir_angle(f.dir(j));
                if (!is_aligned(a, theta, tol)) continue;
                f.used.take(j);
                region.push_back({xx, yy});
                sx += std::cos(a);
                sy += std::sin(a);
                theta = std::atan2(sy, sx);
            }
        }
    }
    return {sx, sy};
}

// Out of line on purpose: it runs a few times per image, the loop it is called from is hot.
[[gnu::noinline]] Pixel* grow_region(Region& region, std::size_t count, std::size_t& cap) {
    region.set_size(count);
    region.grow();
    cap = region.capacity();
    return region.data();
}

// The dot-product region growing of region_grow, over the level-line directions dir_of(j): a
// template so that the gray detector's recomputed directions (gradient_at) and the colour
// detector's stored ones compile to the same tight loop.
template <typename DirOf>
Dir region_grow_by_dot(const Field& f, Pixel seed, double cos_tol, Region& region, DirOf dir_of) {
    // The region angle theta = atan2(sy, sx) changes after every addition; a pixel of direction
    // u is aligned when u . (sx, sy) >= |(sx, sy)| cos(tol), so theta itself is never needed
    // here. Neighbours are visited x-major (x - 1 .. x + 1 outer, y inner), as the reference.
    const std::int32_t w = f.width, h = f.height;
    const std::ptrdiff_t sw = w;
    const std::size_t s0 = static_cast<std::size_t>(seed.y) * static_cast<std::size_t>(w) +
                           static_cast<std::size_t>(seed.x);
    const Marks used = f.used;
    const Dir d0 = dir_of(s0);
    double sx = d0.c;
    double sy = d0.s;
    double thr = cos_tol * std::sqrt(sx * sx + sy * sy);
    used.take(s0);
    // Offsets of the 8 neighbours in visiting order, and their (dx, dy).
    const std::ptrdiff_t offsets[8] = {-sw - 1, -1, sw - 1, -sw, sw, -sw + 1, 1, sw + 1};
    static constexpr std::int32_t kDx[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
    static constexpr std::int32_t kDy[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
    Pixel* px = region.data();
    std::size_t count = 1, cap = region.capacity();
    for (std::size_t i = 0; i < count; ++i) {
        const Pixel p = px[i];
        const std::ptrdiff_t c = static_cast<std::ptrdiff_t>(p.y) * sw + p.x;
        if (p.x > 0 && p.y > 0 && p.x + 1 < w && p.y + 1 < h) {
            // Interior pixel: no bounds to check.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC unroll 8
#endif
            for (int k = 0; k < 8; ++k) {
                const std::ptrdiff_t j = c + offsets[k];
                if (used.taken(static_cast<std::size_t>(j))) continue;  // taken, or undefined
                const Dir d = dir_of(static_cast<std::size_t>(j));
                if (!(d.c * sx + d.s * sy >= thr)) continue;
                used.take(static_cast<std::size_t>(j));
                if (count == cap) px = grow_region(region, count, cap);
                px[count++] = {p.x + kDx[k], p.y + kDy[k]};
                sx += d.c;
                sy += d.s;
                thr = cos_tol * std::sqrt(sx * sx + sy * sy);
            }
            continue;
        }
        const std::int32_t x0 = std::max(p.x - 1, 0), x1 = std::min(p.x + 1, w - 1);
        const std::int32_t y0 = std::max(p.y - 1, 0), y1 = std::min(p.y + 1, h - 1);
        for (std::int32_t xx = x0; xx <= x1; ++xx) {
            for (std::int32_t yy = y0; yy <= y1; ++yy) {
                const std::size_t j = static_cast<std::size_t>(yy) * static_cast<std::size_t>(w) +
                                      static_cast<std::size_t>(xx);
                if (used.taken(j)) continue;
                const Dir d = dir_of(j);
                if (!(d.c * sx + d.s * sy >= thr)) continue;
                used.take(j);
                if (count == cap) px = grow_region(region, count, cap);
                px[count++] = {xx, yy};
                sx += d.c;
                sy += d.s;
                thr = cos_tol * std::sqrt(sx * sx + sy * sy);
            }
        }
    }
    region.set_size(count);
    return {sx, sy};
}

}  // namespace

Dir region_grow(const Field& f, Pixel seed, double tol, double cos_tol, Region& region) {
    region.clear();
    region.push_back(seed);
    if (tol > kDotTestMaxTol) return region_grow_by_angle(f, seed, tol, region);
    if (f.stored_dir) {
        const Dir* stored = f.stored_dir;
        return region_grow_by_dot(f, seed, cos_tol, region,
                                  [stored](std::size_t j) { return stored[j]; });
    }
    const double* image = f.image;
    const std::size_t stride = static_cast<std::size_t>(f.width);
    return region_grow_by_dot(f, seed, cos_tol, region, [image, stride](std::size_t j) {
        return gradient_at(image, j, stride).dir;
    });
}

namespace {

// Direction of the principal axis of the inertia matrix [[ixx, ixy], [ixy, iyy]] (the
// eigenvector of the smallest eigenvalue), taking the better conditioned of the two equivalent
// formulas, then turned by pi if needed to keep the region's orientation.
double principal_angle(double ixx, double iyy, double ixy, double region_angle, double prec) {
    const double lambda =
        0.5 * (ixx + iyy - std::sqrt((ixx - iyy) * (ixx - iyy) + 4.0 * ixy * ixy));
    double theta = std::fabs(ixx) > std::fabs(iyy) ? std::atan2(lambda - ixx, ixy)
                                                   : std::atan2(ixy, lambda - iyy);
    if (std::fabs(angle_diff_signed(theta, region_angle)) > prec) theta += kPi;
    return theta;
}

double density_of(const Region& region, const Rect& r) {
    const double len = std::hypot(r.x2 - r.x1, r.y2 - r.y1);
    return static_cast<double>(region.size()) / (len * r.width);
}

double dist(double ax, double ay, double bx, double by) {
    return std::sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by));
}

}  // namespace

Rect region_to_rect(const Field& f, const Region& region, double region_angle, double prec,
                    double p) {
    const std::size_t sw = static_cast<std::size_t>(f.width);
    // Centre of mass, pixels weighted by their gradient norm.
    double cx = 0.0, cy = 0.0, sum = 0.0;
    for (const Pixel& q : region) {
        const double wgt = f.norm(static_cast<std::size_t>(q.y) * sw + static_cast<std::size_t>(q.x));
        cx += q.x * wgt;
        cy += q.y * wgt;
        sum += wgt;
    }
    cx /= sum;
    cy /= sum;
    double ixx = 0.0, iyy = 0.0, ixy = 0.0;
    for (const Pixel& q : region) {
        const double wgt = f.norm(static_cast<std::size_t>(q.y) * sw + static_cast<std::size_t>(q.x));
        const double ex = q.x - cx, ey = q.y - cy;
        ixx += ey * ey * wgt;
        iyy += ex * ex * wgt;
        ixy -= ex * ey * wgt;
    }
    const double theta = principal_angle(ixx, iyy, ixy, region_angle, prec);
    const double dx = std::cos(theta), dy = std::sin(theta);
    double l_min = 0.0, l_max = 0.0, w_min = 0.0, w_max = 0.0;
    for (const Pixel& q : region) {
        const double ex = q.x - cx, ey = q.y - cy;
        const double l = ex * dx + ey * dy;
        const double w = -ex * dy + ey * dx;
        l_min = std::min(l_min, l);
        l_max = std::max(l_max, l);
        w_min = std::min(w_min, w);
        w_max = std::max(w_max, w);
    }
    Rect r;
    r.x1 = cx + l_min * dx;
    r.y1 = cy + l_min * dy;
    r.x2 = cx + l_max * dx;
    r.y2 = cy + l_max * dy;
    r.width = std::max(w_max - w_min, 1.0);
    r.cx = cx;
    r.cy = cy;
    r.theta = theta;
    r.dx = dx;
    r.dy = dy;
    r.prec = prec;
    r.p = p;
    return r;
}

namespace {

// Paper §4.3, second remedy: shrink the region around its seed until dense enough.
bool reduce_radius(const Field& f, Region& region, double region_angle, double prec, double p,
                   double density_threshold, Rect& rect) {
    double density = density_of(region, rect);
    if (density >= density_threshold) return true;
    const std::size_t sw = static_cast<std::size_t>(f.width);
    const double xc = region[0].x, yc = region[0].y;
    double rad = std::max(dist(xc, yc, rect.x1, rect.y1), dist(xc, yc, rect.x2, rect.y2));
    while (density < density_threshold) {
        rad *= 0.75;
        std::size_t kept = 0;
        for (std::size_t i = 0; i < region.size(); ++i) {
            const Pixel q = region[i];
            if (dist(xc, yc, q.x, q.y) <= rad) {
                region[kept++] = q;
            } else {
                f.used.release(static_cast<std::size_t>(q.y) * sw + static_cast<std::size_t>(q.x));
            }
        }
        region.truncate(kept);
        if (region.size() < 2) return false;
        rect = region_to_rect(f, region, region_angle, prec, p);
        density = density_of(region, rect);
    }
    return true;
}

}  // namespace

bool refine_rectangle(const Field& f, Region& region, double prec, double p,
                      double density_threshold, Rect& rect) {
    if (density_of(region, rect) >= density_threshold) return true;

    // First remedy: a tolerance fitted to the angles near the seed (twice their standard
    // deviation), then grow again from the same seed. The rectangle keeps the original
    // precision, as LSD 1.6 does (docs/lsd.md#regions-rectangles-and-refinement).
    const std::size_t sw = static_cast<std::size_t>(f.width);
    const Pixel seed = region[0];
    const Dir dc = f.dir(static_cast<std::size_t>(seed.y) * sw + static_cast<std::size_t>(seed.x));
    double sum = 0.0, s_sum = 0.0;
    int n = 0;
    for (const Pixel& q : region) {
        const std::size_t j = static_cast<std::size_t>(q.y) * sw + static_cast<std::size_t>(q.x);
        f.used.release(j);
        if (dist(seed.x, seed.y, q.x, q.y) < rect.width) {
            // Signed angle from the seed's direction to this pixel's, in (-pi, pi].
            const Dir dj = f.dir(j);
            const double d = std::atan2(dc.c * dj.s - dc.s * dj.c, dc.c * dj.c + dc.s * dj.s);
            sum += d;
            s_sum += d * d;
            ++n;
        }
    }
    const double mean = sum / n;
    const double var = s_sum / n - mean * mean;
    const double tau = 2.0 * std::sqrt(std::max(var, 0.0));

    const Dir sum_dir = region_grow(f, seed, tau, std::cos(tau), region);
    if (region.size() < 2) return false;
    const double new_angle = std::atan2(sum_dir.s, sum_dir.c);
    rect = region_to_rect(f, region, new_angle, prec, p);
    if (density_of(region, rect) >= density_threshold) return true;
    // Second remedy.
    return reduce_radius(f, region, new_angle, prec, p, density_threshold, rect);
}

}  // namespace ccm::lsd
