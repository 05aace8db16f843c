// coverage/moments.cpp — exact polygon moments over an image (PolygonMoments, ccm/coverage.hpp):
// the exact rasterisation of compute_coverage (docs/coverage.md#signed-area-accumulation) with
// whole pixel runs summed from per-row prefix sums.
//
// The error objective rasterises tens of thousands of small triangles (docs/error-mesh.md), so the
// polygon is swept here row by row: the edges crossing a row give their pieces, the row's few
// pieces are sorted, and the row's cells and runs follow at once. These are the same pieces, the
// same per-cell sums in the same order and the same cells and runs as rasterize_polygon's
// (coverage_internal.hpp), which first books every piece of the polygon and then sorts them all;
// tests/test_polygon_moments.cpp checks that both give the same bits.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/coverage.hpp"
#include "coverage/coverage_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace ccm {

namespace {

// One edge of the polygon, translated by the polygon's integer corner: from p to q downwards,
// sign +1 when the polygon runs that way; it crosses the local rows [r0, r1).
struct SweepEdge {
    Vec2 p, q;
    double sign, dxdy, xlo, xhi, r0, r1;
};

double clamp_to(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

// rasterize_polygon's test for a whole-cell cover (see rasterize.cpp).
bool whole_cover(double v) { return std::fabs(v - std::nearbyint(v)) <= 1e-11; }

// Books the piece of edge e in one row, between (x0, y0) and (x1, y1), y0 < y1, keyed by the
// shifted local column (column + 1; a piece on a vertical pixel line goes to the cell on its
// left with u = 1): the cells' area and cover terms of docs/coverage.md.
void book_row_piece(std::vector<raster::Record>& out, const SweepEdge& e, double x0, double y0,
                    double x1, double y1) {
    if (x0 == x1) {
        const double c = std::floor(x0);
        const double dv = e.sign * (y1 - y0);
        if (c == x0) out.push_back({static_cast<std::int64_t>(c), 0.0, dv});
        else out.push_back({static_cast<std::int64_t>(c) + 1, dv * (1.0 - (x0 - c)), dv});
        return;
    }
    const bool rightwards = x0 < x1;
    const double xl = rightwards ? x0 : x1, xr = rightwards ? x1 : x0;
    const double yl = rightwards ? y0 : y1, yr = rightwards ? y1 : y0;
    const double cl = std::floor(xl);
    const double cr = std::ceil(xr) - 1.0;
    if (cl >= cr) {
        const double dv = e.sign * (y1 - y0);
        out.push_back({static_cast<std::int64_t>(cl) + 1, dv * (1.0 - 0.5 * ((xl - cl) + (xr - cl))), dv});
        return;
    }
    const double dydx = (e.q.y - e.p.y) / (e.q.x - e.p.x);
    double xa = xl, ya = yl;
    for (double c = cl; c <= cr; c += 1.0) {
        double xb, yb;
        if (c == cr) {
            xb = xr;
            yb = yr;
        } else {
            xb = c + 1.0;
            yb = clamp_to(e.p.y + (xb - e.p.x) * dydx, y0, y1);
        }
        const double dv = e.sign * std::fabs(yb - ya);
        out.push_back({static_cast<std::int64_t>(c) + 1, dv * (1.0 - 0.5 * ((xa - c) + (xb - c))), dv});
        xa = xb;
        ya = yb;
    }
}

// The pieces of one row in the total order (column, area, cover), so equal-column pieces are
// summed in an order that does not depend on the edges' order. A row holds few pieces.
void sort_row(std::vector<raster::Record>& row) {
    const auto less = [](const raster::Record& l, const raster::Record& r) {
        if (l.key != r.key) return l.key < r.key;
        if (l.area != r.area) return l.area < r.area;
        return l.cover < r.cover;
    };
    if (row.size() > 32) {
        std::sort(row.begin(), row.end(), less);
        return;
    }
    for (std::size_t k = 1; k < row.size(); ++k) {
        const raster::Record v = row[k];
        std::size_t m = k;
        for (; m > 0 && less(v, row[m - 1]); --m) row[m] = row[m - 1];
        row[m] = v;
    }
}

// Appends [x0, x1) with winding w to `runs`, merged with the previous run when contiguous.
void append_run(std::vector<raster::Run>& runs, std::int32_t y, std::int32_t x0, std::int32_t x1,
                std::int32_t w) {
    if (w == 0 || x1 <= x0) return;
    if (!runs.empty()) {
        raster::Run& last = runs.back();
        if (last.y == y && last.x1 == x0 && last.winding == w) {
            last.x1 = x1;
            return;
        }
    }
    runs.push_back({y, x0, x1, w});
}

// The cells and runs of one row (global row gy; gx0 = global x of shifted column 0) from its
// sorted pieces: a cell no piece enters is inside for the fraction −(running cover).
void sweep_row(const std::vector<raster::Record>& rec, std::int32_t gx0, std::int32_t gy,
               std::vector<raster::Cell>& cells, std::vector<raster::Run>& runs) {
    double cover_sum = 0.0;
    std::int64_t next = 0;
    std::size_t i = 0;
    while (i < rec.size()) {
        const std::int64_t k = rec[i].key;
        double area = 0.0, cover = 0.0;
        for (; i < rec.size() && rec[i].key == k; ++i) {
            area += rec[i].area;
            cover += rec[i].cover;
        }
        const std::int32_t winding = -static_cast<std::int32_t>(std::nearbyint(cover_sum));
        if (whole_cover(cover_sum)) {
            append_run(runs, gy, gx0 + static_cast<std::int32_t>(next), gx0 + static_cast<std::int32_t>(k),
                       winding);
        } else if (std::fabs(cover_sum) > raster::kNegligibleArea) {
            for (std::int64_t g = next; g < k; ++g)
                cells.push_back({gx0 + static_cast<std::int32_t>(g), gy, -cover_sum});
        }
        const std::int32_t gx = gx0 + static_cast<std::int32_t>(k);
        if (area == 0.0 && whole_cover(cover_sum)) {
            append_run(runs, gy, gx, gx + 1, winding);
        } else {
            const double v = -(cover_sum + area);
            if (std::fabs(v) > raster::kNegligibleArea) cells.push_back({gx, gy, v});
        }
        cover_sum += cover;
        next = k + 1;
    }
}

}  // namespace

struct PolygonMoments::Scratch {
    std::vector<SweepEdge> edges;  // by first row
    std::vector<raster::Record> row;
    std::vector<raster::Cell> cells;
    std::vector<raster::Run> runs;
};

// The polygon's cells and runs, row by row (see the top of this file).
void PolygonMoments::sweep(const Vec2* pts, std::size_t n) {
    Scratch& sc = *scratch_;
    sc.cells.clear();
    sc.runs.clear();
    sc.edges.clear();
    double xmin = pts[0].x, ymin = pts[0].y;
    for (std::size_t i = 1; i < n; ++i) {
        xmin = std::min(xmin, pts[i].x);
        ymin = std::min(ymin, pts[i].y);
    }
    const double ox = std::floor(xmin), oy = std::floor(ymin);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a{pts[i].x - ox, pts[i].y - oy};
        const Vec2 b{pts[(i + 1) % n].x - ox, pts[(i + 1) % n].y - oy};
        if (a.y == b.y) continue;  // horizontal edges bound no area in a row sweep
        const bool down = a.y < b.y;
        SweepEdge e;
        e.p = down ? a : b;
        e.q = down ? b : a;
        e.sign = down ? 1.0 : -1.0;
        e.dxdy = (e.q.x - e.p.x) / (e.q.y - e.p.y);
        e.xlo = std::min(e.p.x, e.q.x);
        e.xhi = std::max(e.p.x, e.q.x);
        e.r0 = std::floor(e.p.y);
        e.r1 = std::ceil(e.q.y);
        sc.edges.push_back(e);
    }
    if (sc.edges.empty()) return;
    std::sort(sc.edges.begin(), sc.edges.end(), [](const SweepEdge& l, const SweepEdge& r) { return l.r0 < r.r0; });
    double last_row = sc.edges[0].r1;
    for (const SweepEdge& e : sc.edges) last_row = std::max(last_row, e.r1);
    const std::int32_t gx0 = static_cast<std::int32_t>(ox) - 1;  // global x of shifted column 0
    std::size_t first_open = 0;  // edges before it end above the current row
    for (double r = sc.edges[0].r0; r < last_row; r += 1.0) {
        sc.row.clear();
        while (first_open < sc.edges.size() && sc.edges[first_open].r1 <= r) ++first_open;
        for (std::size_t j = first_open; j < sc.edges.size() && sc.edges[j].r0 <= r; ++j) {
            const SweepEdge& e = sc.edges[j];
            if (!(r < e.r1)) continue;
            const double y0 = std::max(e.p.y, r);
            const double y1 = std::min(e.q.y, r + 1.0);
            if (!(y1 > y0)) continue;
            const double x0 = (y0 == e.p.y) ? e.p.x : clamp_to(e.p.x + (r - e.p.y) * e.dxdy, e.xlo, e.xhi);
            const double x1 = (y1 == e.q.y) ? e.q.x : clamp_to(e.p.x + (r + 1.0 - e.p.y) * e.dxdy, e.xlo, e.xhi);
            book_row_piece(sc.row, e, x0, y0, x1, y1);
        }
        if (sc.row.empty()) continue;
        sort_row(sc.row);
        sweep_row(sc.row, gx0, static_cast<std::int32_t>(oy) + static_cast<std::int32_t>(static_cast<std::int64_t>(r)),
                  sc.cells, sc.runs);
    }
}

PolygonMoments::PolygonMoments() = default;
PolygonMoments::~PolygonMoments() = default;
PolygonMoments::PolygonMoments(PolygonMoments&&) noexcept = default;
PolygonMoments& PolygonMoments::operator=(PolygonMoments&&) noexcept = default;

Status PolygonMoments::reset(std::vector<float> samples, std::int32_t channels, std::int32_t width,
                             std::int32_t height) {
    samples_.clear();
    prefix_.clear();
    channels_ = width_ = height_ = 0;
    if (channels < 1 || channels > 4 || width < 1 || height < 1 ||
        samples.size() != static_cast<std::size_t>(channels) * static_cast<std::size_t>(width) *
                              static_cast<std::size_t>(height))
        return Status::error(StatusCode::invalid_argument,
                             "polygon moments: sample count does not match channels x width x height");
    for (const float v : samples)
        if (!std::isfinite(v))
            return Status::error(StatusCode::invalid_argument, "polygon moments: a sample is not finite");
    samples_ = std::move(samples);
    channels_ = channels;
    width_ = width;
    height_ = height;
    if (!scratch_) scratch_.reset(new Scratch);
    const std::size_t row = 2 * static_cast<std::size_t>(channels) * (static_cast<std::size_t>(width) + 1);
    prefix_.assign(row * static_cast<std::size_t>(height), 0.0);
    for (std::int32_t y = 0; y < height; ++y) {
        for (std::int32_t c = 0; c < channels; ++c) {
            double* s1 = &prefix_[y * row + 2 * c * (width + 1)];
            double* s2 = s1 + width + 1;
            for (std::int32_t x = 0; x < width; ++x) {
                const double v = samples_[(static_cast<std::size_t>(y) * width + x) * channels + c];
                s1[x + 1] = s1[x] + v;
                s2[x + 1] = s2[x] + v * v;
            }
        }
    }
    return Status::success();
}

void PolygonMoments::add(const Vec2* pts, std::size_t n, double* m) {
    if (n < 3 || channels_ == 0) return;
    const double sign = twice_signed_area(pts, n) < 0 ? -1.0 : 1.0;
    sweep(pts, n);
    const std::vector<raster::Cell>& cells = scratch_->cells;
    const std::vector<raster::Run>& runs = scratch_->runs;
    const std::size_t row = 2 * static_cast<std::size_t>(channels_) * (static_cast<std::size_t>(width_) + 1);
    for (const raster::Run& r : runs) {
        if (r.y < 0 || r.y >= height_) continue;
        const std::int32_t x0 = std::max(r.x0, 0), x1 = std::min(r.x1, width_);
        if (x1 <= x0) continue;
        const double a = sign * r.winding;
        m[0] += a * (x1 - x0);
        for (std::int32_t c = 0; c < channels_; ++c) {
            const double* s1 = &prefix_[r.y * row + 2 * c * (width_ + 1)];
            const double* s2 = s1 + width_ + 1;
            m[1 + c] += a * (s1[x1] - s1[x0]);
            m[1 + channels_ + c] += a * (s2[x1] - s2[x0]);
        }
    }
    // Unsigned comparisons reject negative and too large coordinates at once; the gray case
    // (one channel, the usual one) has its own loop. Same terms in the same order either way.
    const auto inside = [&](const raster::Cell& cell) {
        return static_cast<std::uint32_t>(cell.x) < static_cast<std::uint32_t>(width_) &&
               static_cast<std::uint32_t>(cell.y) < static_cast<std::uint32_t>(height_);
    };
    if (channels_ == 1) {
        double m0 = m[0], m1 = m[1], m2 = m[2];
        for (const raster::Cell& cell : cells) {
            if (!inside(cell)) continue;
            const double a = sign * cell.area;
            const double v = samples_[static_cast<std::size_t>(cell.y) * width_ + cell.x];
            m0 += a;
            m1 += a * v;
            m2 += a * v * v;
        }
        m[0] = m0, m[1] = m1, m[2] = m2;
        return;
    }
    for (const raster::Cell& cell : cells) {
        if (!inside(cell)) continue;
        const double a = sign * cell.area;
        const std::size_t p = static_cast<std::size_t>(cell.y) * width_ + cell.x;
        m[0] += a;
        for (std::int32_t c = 0; c < channels_; ++c) {
            const double v = samples_[p * channels_ + c];
            m[1 + c] += a * v;
            m[1 + channels_ + c] += a * v * v;
        }
    }
}

}  // namespace ccm
