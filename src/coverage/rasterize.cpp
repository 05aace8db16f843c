// coverage/rasterize.cpp — exact area of a polygon inside every pixel by signed-area accumulation
// (docs/coverage.md#signed-area-accumulation; the "exact coverage" idea of font rasterisers). See
// coverage_internal.hpp for the formulas. Written for ccm.
//
// Numerics. The polygon is translated by the integer corner (ox, oy) of its bounding box first:
// for coordinates ≥ 0 that subtraction is exact, and every later product involves numbers of
// the size of the polygon, not of the image, so the rounding error stays ~1e-16 × polygon size.
// Crossings with pixel lines are computed from the edge's own end points (never from an earlier
// crossing), and clamped into the edge's range, so pieces are monotone and never overlap.
//
// Column shift. A piece running exactly along a vertical pixel line x = c is booked in the cell
// to its left (c - 1) with u = 1: it then adds nothing to that cell's area and only changes the
// running cover, so both neighbours of a pixel-aligned edge stay "whole" cells. Local column −1
// can occur that way, hence the stored column is local column + 1.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "coverage/coverage_internal.hpp"

#include <algorithm>
#include <cmath>

namespace ccm::raster {
namespace {

struct Accumulator {
    std::vector<Record>* records;
    std::int64_t stride;

    void push(std::int64_t row, std::int64_t col, double area, double cover) {
        records->push_back({row * stride + (col + 1), area, cover});
    }
};

double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

// Books the piece of edge p→q (p.y < q.y, `sign` = +1 when the polygon edge runs from p to q,
// −1 when from q to p) that lies in local row r, between (x0, y0) and (x1, y1), y0 < y1.
void add_row_piece(Accumulator& acc, Vec2 p, Vec2 q, double sign, std::int64_t r, double x0,
                   double y0, double x1, double y1) {
    if (x0 == x1) {
        const double c = std::floor(x0);
        const double dv = sign * (y1 - y0);
        if (c == x0) {
            acc.push(r, static_cast<std::int64_t>(c) - 1, 0.0, dv);  // on the line: u = 1
        } else {
            acc.push(r, static_cast<std::int64_t>(c), dv * (1.0 - (x0 - c)), dv);
        }
        return;
    }
    const bool rightwards = x0 < x1;
    const double xl = rightwards ? x0 : x1;
    const double xr = rightwards ? x1 : x0;
    const double yl = rightwards ? y0 : y1;
    const double yr = rightwards ? y1 : y0;
    const double cl = std::floor(xl);
    const double cr = std::ceil(xr) - 1.0;
    if (cl >= cr) {
        const double dv = sign * (y1 - y0);
        acc.push(r, static_cast<std::int64_t>(cl), dv * (1.0 - 0.5 * ((xl - cl) + (xr - cl))), dv);
        return;
    }
    const double dydx = (q.y - p.y) / (q.x - p.x);
    double xa = xl;
    double ya = yl;
    for (double c = cl; c <= cr; c += 1.0) {
        double xb, yb;
        if (c == cr) {
            xb = xr;
            yb = yr;
        } else {
            xb = c + 1.0;
            yb = clamp(p.y + (xb - p.x) * dydx, y0, y1);
        }
        const double dv = sign * std::fabs(yb - ya);
        acc.push(r, static_cast<std::int64_t>(c), dv * (1.0 - 0.5 * ((xa - c) + (xb - c))), dv);
        xa = xb;
        ya = yb;
    }
}

// Appends [x0, x1) with winding w to `runs`, merging with the previous run when contiguous.
void add_run(std::vector<Run>& runs, std::int32_t y, std::int32_t x0, std::int32_t x1,
             std::int32_t w) {
    if (w == 0 || x1 <= x0) return;
    if (!runs.empty()) {
        Run& last = runs.back();
        if (last.y == y && last.x1 == x0 && last.winding == w) {
            last.x1 = x1;
            return;
        }
    }
    runs.push_back({y, x0, x1, w});
}

// The running cover drifts from its exact value by rounding only (~1e-16 per piece), far below
// this; a true fraction this close to an integer would misplace at most 1e-11 px² of area.
bool near_integer(double v) { return std::fabs(v - std::nearbyint(v)) <= 1e-11; }

// Records in a total order (key, then values), so that equal-key records are summed in an order
// that does not depend on the sort implementation. The same order as one comparison sort, in
// two steps: a counting sort by local row (key / stride, below `rows`), then each row sorted on
// its own. A row of a face holds few records (the cells of the edges crossing it, each edge's in
// increasing column order), where insertion sort is cheapest; long rows use std::sort.
void sort_records(Scratch& scratch, std::int64_t stride, std::size_t rows) {
    const std::vector<Record>& rec = scratch.records;
    std::vector<std::uint32_t>& start = scratch.row_start;
    start.assign(rows + 1, 0);
    for (const Record& r : rec) ++start[static_cast<std::size_t>(r.key / stride) + 1];
    for (std::size_t i = 0; i < rows; ++i) start[i + 1] += start[i];
    std::vector<Record>& out = scratch.sorted;
    out.resize(rec.size());
    for (const Record& r : rec) out[start[static_cast<std::size_t>(r.key / stride)]++] = r;
    // start[i] is now the end of row i (the beginning of row i + 1).
    const auto less = [](const Record& l, const Record& r) {
        if (l.key != r.key) return l.key < r.key;
        if (l.area != r.area) return l.area < r.area;
        return l.cover < r.cover;
    };
    constexpr std::size_t kInsertionMax = 32;
    std::size_t b = 0;
    for (std::size_t i = 0; i < rows; ++i) {
        const std::size_t e = start[i];
        if (e - b <= kInsertionMax) {
            for (std::size_t k = b + 1; k < e; ++k) {
                const Record v = out[k];
                std::size_t m = k;
                for (; m > b && less(v, out[m - 1]); --m) out[m] = out[m - 1];
                out[m] = v;
            }
        } else {
            std::sort(out.begin() + static_cast<std::ptrdiff_t>(b),
                      out.begin() + static_cast<std::ptrdiff_t>(e), less);
        }
        b = e;
    }
}

// Books the pieces of every non-horizontal edge of the polygon (translated by (ox, oy)) row by
// row into `acc`; horizontal edges bound no area in a row sweep.
void book_edge_pieces(const Vec2* pts, std::size_t n, double ox, double oy, Accumulator& acc) {
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a{pts[i].x - ox, pts[i].y - oy};
        const Vec2 b{pts[(i + 1) % n].x - ox, pts[(i + 1) % n].y - oy};
        if (a.y == b.y) continue;
        const bool down = a.y < b.y;
        const Vec2 p = down ? a : b;
        const Vec2 q = down ? b : a;
        const double sign = down ? 1.0 : -1.0;
        const double dxdy = (q.x - p.x) / (q.y - p.y);
        const double xlo = std::min(p.x, q.x), xhi = std::max(p.x, q.x);
        const double r0 = std::floor(p.y);
        const double r1 = std::ceil(q.y);
        for (double r = r0; r < r1; r += 1.0) {
            const double y0 = std::max(p.y, r);
            const double y1 = std::min(q.y, r + 1.0);
            if (!(y1 > y0)) continue;
            const double x0 = (y0 == p.y) ? p.x : clamp(p.x + (r - p.y) * dxdy, xlo, xhi);
            const double x1 = (y1 == q.y) ? q.x : clamp(p.x + (r + 1.0 - p.y) * dxdy, xlo, xhi);
            add_row_piece(acc, p, q, sign, static_cast<std::int64_t>(r), x0, y0, x1, y1);
        }
    }
}

// The records of one row, rec[i..] (sorted by key = row * stride + stored column), swept left
// to right with the running cover: boundary cells to `cells`, whole interior cells to `runs`
// (global row gy; gx0 is the global x of stored column 0). Returns the index after the row.
std::size_t sweep_row(const std::vector<Record>& rec, std::size_t i, std::int64_t stride, std::int32_t gx0,
                      std::int32_t gy, std::vector<Cell>& cells, std::vector<Run>& runs) {
    const std::int64_t row = rec[i].key / stride;
    double cover_sum = 0.0;
    std::int64_t next = 0;
    while (i < rec.size() && rec[i].key / stride == row) {
        const std::int64_t k = rec[i].key % stride;
        double area = 0.0, cover = 0.0;
        for (; i < rec.size() && rec[i].key == row * stride + k; ++i) {
            area += rec[i].area;
            cover += rec[i].cover;
        }
        // Cells no edge piece enters are inside the polygon for the fraction −cover_sum of
        // the row's height: a whole run when that is an integer, else cells cut only by a
        // horizontal edge (which books nothing), each with the area −cover_sum.
        const std::int32_t winding = -static_cast<std::int32_t>(std::nearbyint(cover_sum));
        if (near_integer(cover_sum)) {
            add_run(runs, gy, gx0 + static_cast<std::int32_t>(next), gx0 + static_cast<std::int32_t>(k), winding);
        } else if (std::fabs(cover_sum) > kNegligibleArea) {
            for (std::int64_t g = next; g < k; ++g) cells.push_back({gx0 + static_cast<std::int32_t>(g), gy, -cover_sum});
        }
        const std::int32_t gx = gx0 + static_cast<std::int32_t>(k);
        if (area == 0.0 && near_integer(cover_sum)) {
            add_run(runs, gy, gx, gx + 1, winding);
        } else {
            const double v = -(cover_sum + area);
            if (std::fabs(v) > kNegligibleArea) cells.push_back({gx, gy, v});
        }
        cover_sum += cover;
        next = k + 1;
    }
    return i;
}

}  // namespace

// The steps: the bounding box and its integer corner, the edge pieces booked per row, the
// records sorted by row and column, each row swept.
void rasterize_polygon(const Vec2* pts, std::size_t n, Scratch& scratch, std::vector<Cell>& cells,
                       std::vector<Run>& runs) {
    if (n < 3) return;
    double xmin = pts[0].x, xmax = pts[0].x, ymin = pts[0].y, ymax = pts[0].y;
    for (std::size_t i = 1; i < n; ++i) {
        xmin = std::min(xmin, pts[i].x);
        xmax = std::max(xmax, pts[i].x);
        ymin = std::min(ymin, pts[i].y);
        ymax = std::max(ymax, pts[i].y);
    }
    const double ox = std::floor(xmin);
    const double oy = std::floor(ymin);
    const std::int64_t ncols = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(xmax - ox)));
    Accumulator acc{&scratch.records, ncols + 2};
    scratch.records.clear();
    book_edge_pieces(pts, n, ox, oy, acc);
    sort_records(scratch, acc.stride, static_cast<std::size_t>(std::ceil(ymax - oy)) + 1);
    const std::vector<Record>& rec = scratch.sorted;
    const std::int32_t gx0 = static_cast<std::int32_t>(ox) - 1;  // global x of stored column 0
    for (std::size_t i = 0; i < rec.size();) {
        const std::int32_t gy = static_cast<std::int32_t>(oy) + static_cast<std::int32_t>(rec[i].key / acc.stride);
        i = sweep_row(rec, i, acc.stride, gx0, gy, cells, runs);
    }
}

}  // namespace ccm::raster
