// pslg/pslg_geometry.cpp — geometry helpers of segment refinement (CCM Algorithm 3): the bucket
// grid that replaces the authors' all-pairs loops (docs/pslg.md#the-bucket-grid),
// clipping, distances, and the within-r interval along a segment.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "pslg/pslg_internal.hpp"

#include "ccm/predicates.hpp"

#include <algorithm>
#include <cmath>

namespace ccm {
namespace pslg_detail {

// ---------------------------------------------------------------------------------------------
// Grid

void Grid::init(double width, double height, double cell_px) {
    cell_ = cell_px > 0.0 ? cell_px : 1.0;
    nx_ = std::max(1, static_cast<int>(std::ceil(width / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(height / cell_)));
    cells_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
    mark_.clear();
    query_ = 0;
    scanned_ = 0;
}

double choose_cell_size(double width, double height, std::size_t items, double min_cell) {
    // About four cells per item at most: memory O(items), and a cell still holds O(1) items
    // on average.
    const double per_item = std::sqrt(width * height / (4.0 * static_cast<double>(items) + 64.0));
    return std::max(min_cell, per_item);
}

namespace {
int clamp_index(double v, int n) {
    if (!(v > 0.0)) return 0;  // also NaN
    if (v >= static_cast<double>(n - 1)) return n - 1;
    return static_cast<int>(v);
}
}  // namespace

template <class F>
void Grid::for_cells_near_segment(Vec2 p, Vec2 q, double pad, F&& f) const {
    // Row by row: the part of pq whose y lies in the row's band (grown by pad), grown by pad in
    // x. A superset of the cells within pad of pq, proportional to its length over cell size.
    const double ylo = std::min(p.y, q.y) - pad;
    const double yhi = std::max(p.y, q.y) + pad;
    const int j0 = clamp_index(ylo / cell_, ny_);
    const int j1 = clamp_index(yhi / cell_, ny_);
    for (int j = j0; j <= j1; ++j) {
        const double b0 = j * cell_ - pad;
        const double b1 = (j + 1) * cell_ + pad;
        double t0 = 0.0;
        double t1 = 1.0;
        const double dy = q.y - p.y;
        if (dy != 0.0) {
            double ta = (b0 - p.y) / dy;
            double tb = (b1 - p.y) / dy;
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            if (t0 > t1) {
                // Rounding can empty the band of a segment that touches it; keep the nearer end.
                t0 = t1 = (std::fabs(b0 - p.y) < std::fabs(b0 - q.y)) ? 0.0 : 1.0;
            }
        }
        const double xa = p.x + t0 * (q.x - p.x);
        const double xb = p.x + t1 * (q.x - p.x);
        const int i0 = clamp_index((std::min(xa, xb) - pad) / cell_, nx_);
        const int i1 = clamp_index((std::max(xa, xb) + pad) / cell_, nx_);
        for (int i = i0; i <= i1; ++i) f(static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + i);
    }
}

void Grid::add_segment(std::uint32_t id, Vec2 p, Vec2 q, double pad) {
    for_cells_near_segment(p, q, pad, [&](std::size_t c) {
        std::vector<std::uint32_t>& cell = cells_[c];
        if (cell.empty() || cell.back() != id) cell.push_back(id);
    });
}

void Grid::add_point(std::uint32_t id, Vec2 p) {
    const int i = clamp_index(p.x / cell_, nx_);
    const int j = clamp_index(p.y / cell_, ny_);
    std::vector<std::uint32_t>& cell = cells_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + i];
    if (cell.empty() || cell.back() != id) cell.push_back(id);
}

void Grid::begin_query(std::vector<std::uint32_t>& out) {
    out.clear();
    if (++query_ == 0) {  // wrapped: forget all marks
        std::fill(mark_.begin(), mark_.end(), 0u);
        query_ = 1;
    }
}

void Grid::take(std::uint32_t id, std::vector<std::uint32_t>& out) {
    // A long segment sits in many cells: dedupe on the way in, so only distinct ids are sorted.
    ++scanned_;
    if (id >= mark_.size()) mark_.resize(static_cast<std::size_t>(id) + 1 + mark_.size() / 2, 0u);
    if (mark_[id] == query_) return;
    mark_[id] = query_;
    out.push_back(id);
}

void Grid::query_segment(Vec2 p, Vec2 q, double pad, std::vector<std::uint32_t>& out) {
    begin_query(out);
    for_cells_near_segment(p, q, pad, [&](std::size_t c) {
        for (std::uint32_t id : cells_[c]) take(id, out);
    });
    // Increasing order: results must not depend on the cell visiting order.
    std::sort(out.begin(), out.end());
}

void Grid::query_point(Vec2 p, double pad, std::vector<std::uint32_t>& out) {
    begin_query(out);
    const int i0 = clamp_index((p.x - pad) / cell_, nx_);
    const int i1 = clamp_index((p.x + pad) / cell_, nx_);
    const int j0 = clamp_index((p.y - pad) / cell_, ny_);
    const int j1 = clamp_index((p.y + pad) / cell_, ny_);
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
            for (std::uint32_t id : cells_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + i])
                take(id, out);
    std::sort(out.begin(), out.end());
}

// ---------------------------------------------------------------------------------------------
// Geometry

namespace {
// Keep the part of ab with coordinate `axis` >= bound (greater) or <= bound. The new endpoint
// is put exactly on the line and its other coordinate interpolated from the endpoints, which
// stays accurate for huge coordinates (a parameter t and a + t(b - a) would not).
bool clip_half(Vec2& a, Vec2& b, bool x_axis, double bound, bool greater) {
    auto coord = [&](Vec2 p) { return x_axis ? p.x : p.y; };
    auto inside = [&](Vec2 p) { return greater ? coord(p) >= bound : coord(p) <= bound; };
    const bool ia = inside(a);
    const bool ib = inside(b);
    if (!ia && !ib) return false;
    if (ia && ib) return true;
    Vec2& out = ia ? b : a;
    const Vec2 in = ia ? a : b;
    double num = bound - coord(in);
    double den = coord(out) - coord(in);
    double other_in = x_axis ? in.y : in.x;
    double other_out = x_axis ? out.y : out.x;
    double dother = other_out - other_in;
    if (!std::isfinite(den) || !std::isfinite(dother)) {  // overflow of a difference: halve all
        num = 0.5 * bound - 0.5 * coord(in);
        den = 0.5 * coord(out) - 0.5 * coord(in);
        const double t = num / den;
        const double other = other_in + 2.0 * (t * (0.5 * other_out - 0.5 * other_in));
        out = x_axis ? Vec2{bound, other} : Vec2{other, bound};
        return true;
    }
    const double other = other_in + dother * (num / den);
    out = x_axis ? Vec2{bound, other} : Vec2{other, bound};
    return true;
}
}  // namespace

bool clip_to_box(Vec2& a, Vec2& b, double width, double height) {
    Vec2 na = a;
    Vec2 nb = b;
    if (!clip_half(na, nb, true, 0.0, true) || !clip_half(na, nb, true, width, false) ||
        !clip_half(na, nb, false, 0.0, true) || !clip_half(na, nb, false, height, false))
        return false;
    auto clamp = [&](Vec2& v) {
        v.x = std::min(std::max(v.x, 0.0), width);
        v.y = std::min(std::max(v.y, 0.0), height);
    };
    clamp(na);
    clamp(nb);
    if (na == nb) return false;
    a = na;
    b = nb;
    return true;
}

// sqrt is correctly rounded (IEEE 754), so this is the same on every platform; hypot is not, and
// is slower. Coordinates here are clipped pixel positions: no overflow.
double length(Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }

double dist_point_segment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double l2 = dot(ab, ab);
    double t = l2 > 0.0 ? dot(p - a, ab) / l2 : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    return length(p - (a + t * ab));
}

namespace {
// Intersect [lo, hi] with {s : c0 + s*c1 in [vlo, vhi]}; false if empty.
bool linear_band(double c0, double c1, double vlo, double vhi, double& lo, double& hi) {
    if (c1 == 0.0) return c0 >= vlo && c0 <= vhi;
    double a = (vlo - c0) / c1;
    double b = (vhi - c0) / c1;
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
    return lo <= hi;
}
}  // namespace

bool within_interval_point(Vec2 A, Vec2 u, double len, Vec2 c, double r, double& lo, double& hi) {
    // |A - c + s u|^2 <= r^2  <=>  s^2 + 2 b s + cc <= 0.
    const Vec2 w = A - c;
    const double b = dot(u, w);
    const double cc = dot(w, w) - r * r;
    const double disc = b * b - cc;
    if (disc < 0.0) return false;
    const double sq = std::sqrt(disc);
    lo = std::max(0.0, -b - sq);
    hi = std::min(len, -b + sq);
    return lo <= hi;
}

bool within_interval(Vec2 A, Vec2 u, double len, Vec2 ea, Vec2 eb, double r, double& lo, double& hi) {
    bool any = false;
    double l = 0.0;
    double h = 0.0;
    double tl = 0.0;
    double th = 0.0;
    if (within_interval_point(A, u, len, ea, r, tl, th)) {
        l = tl;
        h = th;
        any = true;
    }
    if (within_interval_point(A, u, len, eb, r, tl, th)) {
        l = any ? std::min(l, tl) : tl;
        h = any ? std::max(h, th) : th;
        any = true;
    }
    const Vec2 ev = eb - ea;
    const double el = length(ev);
    if (el > 0.0) {
        const Vec2 v = (1.0 / el) * ev;
        const Vec2 n{-v.y, v.x};
        const Vec2 w = A - ea;
        double sl = 0.0;
        double sh = len;
        if (linear_band(dot(n, w), dot(n, u), -r, r, sl, sh) && linear_band(dot(v, w), dot(v, u), 0.0, el, sl, sh)) {
            l = any ? std::min(l, sl) : sl;
            h = any ? std::max(h, sh) : sh;
            any = true;
        }
    }
    if (!any) return false;
    lo = std::max(0.0, l);
    hi = std::min(len, h);
    return lo <= hi;
}

bool proper_crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const double o1 = orient2d(a, b, c);
    const double o2 = orient2d(a, b, d);
    if (!((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0))) return false;
    const double o3 = orient2d(c, d, a);
    const double o4 = orient2d(c, d, b);
    return (o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0);
}

namespace {
// For p collinear with ab: is p within the closed bounding box of ab?
bool on_collinear_segment(Vec2 a, Vec2 b, Vec2 p) {
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
}
int sign(double v) { return (v > 0.0) - (v < 0.0); }
}  // namespace

bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const int o1 = sign(orient2d(a, b, c));
    const int o2 = sign(orient2d(a, b, d));
    const int o3 = sign(orient2d(c, d, a));
    const int o4 = sign(orient2d(c, d, b));
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    if (o1 == 0 && on_collinear_segment(a, b, c)) return true;
    if (o2 == 0 && on_collinear_segment(a, b, d)) return true;
    if (o3 == 0 && on_collinear_segment(c, d, a)) return true;
    if (o4 == 0 && on_collinear_segment(c, d, b)) return true;
    return false;
}

Vec2 line_intersection(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const Vec2 r = b - a;
    const Vec2 s = d - c;
    const double den = cross(r, s);
    const double t = cross(c - a, s) / den;
    return a + t * r;
}

double acute_angle(Vec2 u, Vec2 v) { return std::atan2(std::fabs(cross(u, v)), std::fabs(dot(u, v))); }

}  // namespace pslg_detail
}  // namespace ccm
