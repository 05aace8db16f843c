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
// Row sweep. The polygon is swept row by row: the edges crossing a row give their pieces, the
// row's few pieces are sorted, and the row's cells and runs follow at once, so the working set
// stays one row (the error objective rasterises tens of thousands of small triangles,
// docs/error-mesh.md; compute_coverage every face, docs/coverage.md).
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "coverage/coverage_internal.hpp"

#include <algorithm>
#include <cmath>

namespace ccm::raster {
namespace {

double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

// std::floor and std::ceil, exactly, for every input: a positive value below 2^62 (every local
// coordinate of a polygon inside the image) takes the truncating conversion, which is floor
// there; anything else (zero, negative, huge, NaN) goes to the library. std::floor and std::ceil
// compile to a dozen instructions each without SSE4.1, and book_row_piece needs two per piece.
double floor_local(double v) {
    if (v > 0 && v < 0x1p62) return static_cast<double>(static_cast<std::int64_t>(v));
    return std::floor(v);
}
double ceil_local(double v) {
    if (v > 0 && v < 0x1p62) {
        const double t = static_cast<double>(static_cast<std::int64_t>(v));
        return t < v ? t + 1.0 : t;
    }
    return std::ceil(v);
}

// The appenders below write each field in place. `v.push_back({a, b, c})` builds the struct in a
// temporary with narrow stores and copies it with one wide load, which stalls store forwarding:
// that stall took about a quarter of the sweep's time at the error objective's tens of thousands
// of small polygons (docs/error-mesh.md). Same values, only the stores differ.
void push_record(std::vector<Record>& row, std::int64_t key, double area, double cover) {
    Record& rec = row.emplace_back();
    rec.key = key;
    rec.area = area;
    rec.cover = cover;
}

void push_cell(std::vector<Cell>& cells, std::int32_t x, std::int32_t y, double area) {
    Cell& cell = cells.emplace_back();
    cell.x = x;
    cell.y = y;
    cell.area = area;
}

// Books the piece of edge e in one row, between (x0, y0) and (x1, y1), y0 < y1, into `row`,
// keyed by the shifted local column: the cells' area and cover terms (coverage_internal.hpp).
void book_row_piece(std::vector<Record>& row, const SweepEdge& e, double x0, double y0, double x1,
                    double y1) {
    if (x0 == x1) {
        const double c = floor_local(x0);
        const double dv = e.sign * (y1 - y0);
        if (c == x0) {
            push_record(row, static_cast<std::int64_t>(c), 0.0, dv);  // on the line: u = 1, column c - 1
        } else {
            push_record(row, static_cast<std::int64_t>(c) + 1, dv * (1.0 - (x0 - c)), dv);
        }
        return;
    }
    const bool rightwards = x0 < x1;
    const double xl = rightwards ? x0 : x1;
    const double xr = rightwards ? x1 : x0;
    const double yl = rightwards ? y0 : y1;
    const double yr = rightwards ? y1 : y0;
    const double cl = floor_local(xl);
    const double cr = ceil_local(xr) - 1.0;
    if (cl >= cr) {
        const double dv = e.sign * (y1 - y0);
        push_record(row, static_cast<std::int64_t>(cl) + 1, dv * (1.0 - 0.5 * ((xl - cl) + (xr - cl))), dv);
        return;
    }
    const double dydx = (e.q.y - e.p.y) / (e.q.x - e.p.x);
    double xa = xl;
    double ya = yl;
    for (double c = cl; c <= cr; c += 1.0) {
        double xb, yb;
        if (c == cr) {
            xb = xr;
            yb = yr;
        } else {
            xb = c + 1.0;
            yb = clamp(e.p.y + (xb - e.p.x) * dydx, y0, y1);
        }
        const double dv = e.sign * std::fabs(yb - ya);
        push_record(row, static_cast<std::int64_t>(c) + 1, dv * (1.0 - 0.5 * ((xa - c) + (xb - c))), dv);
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
    Run& run = runs.emplace_back();  // in place, as push_cell (above)
    run.y = y;
    run.x0 = x0;
    run.x1 = x1;
    run.winding = w;
}

// The running cover drifts from its exact value by rounding only (~1e-16 per piece), far below
// this; a true fraction this close to an integer would misplace at most 1e-11 px² of area.
bool near_integer(double v) { return std::fabs(v - std::nearbyint(v)) <= 1e-11; }

// The pieces of one row in a total order (column, then values), so that equal-column pieces are
// summed in an order that does not depend on the edges' order or the sort implementation. A row
// of a face holds few pieces (the cells of the edges crossing it), where insertion sort is
// cheapest; long rows use std::sort.
void sort_row(std::vector<Record>& row) {
    const auto less = [](const Record& l, const Record& r) {
        if (l.key != r.key) return l.key < r.key;
        if (l.area != r.area) return l.area < r.area;
        return l.cover < r.cover;
    };
    constexpr std::size_t kInsertionMax = 32;
    if (row.size() > kInsertionMax) {
        std::sort(row.begin(), row.end(), less);
        return;
    }
    for (std::size_t k = 1; k < row.size(); ++k) {
        const Record v = row[k];
        std::size_t m = k;
        for (; m > 0 && less(v, row[m - 1]); --m) row[m] = row[m - 1];
        row[m] = v;
    }
}

// The non-horizontal edges of the polygon (translated by (ox, oy)) into `edges`, sorted by first
// row; horizontal edges bound no area in a row sweep.
void collect_edges(const Vec2* pts, std::size_t n, double ox, double oy, std::vector<SweepEdge>& edges) {
    edges.clear();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a{pts[i].x - ox, pts[i].y - oy};
        const Vec2 b{pts[(i + 1) % n].x - ox, pts[(i + 1) % n].y - oy};
        if (a.y == b.y) continue;
        const bool down = a.y < b.y;
        SweepEdge e;
        e.p = down ? a : b;
        e.q = down ? b : a;
        e.sign = down ? 1.0 : -1.0;
        e.dxdy = (e.q.x - e.p.x) / (e.q.y - e.p.y);
        e.xlo = std::min(e.p.x, e.q.x);
        e.xhi = std::max(e.p.x, e.q.x);
        e.r0 = floor_local(e.p.y);
        e.r1 = ceil_local(e.q.y);
        edges.push_back(e);
    }
    std::sort(edges.begin(), edges.end(), [](const SweepEdge& l, const SweepEdge& r) { return l.r0 < r.r0; });
}

// The open edges (those whose rows include r): the ones that ended above row r leave `open`, the
// ones that start at row r join it (edges[next..] in first-row order). Each edge joins and leaves
// once, so a polygon of n edges over h rows costs O(h + n + the pieces) however its edges are
// spread; the order of `open` stays the first-row order, so the pieces are booked as before.
void update_open_edges(const std::vector<SweepEdge>& edges, double r, std::size_t& next,
                       std::vector<std::uint32_t>& open) {
    open.erase(std::remove_if(open.begin(), open.end(), [&](std::uint32_t j) { return !(r < edges[j].r1); }),
               open.end());
    for (; next < edges.size() && edges[next].r0 <= r; ++next)
        if (r < edges[next].r1) open.push_back(static_cast<std::uint32_t>(next));
}

// The pieces of the open edges in local row r, into `row`. Crossings come from each edge's own
// end points, clamped into its range (see the top of this file).
void book_row(const std::vector<SweepEdge>& edges, const std::vector<std::uint32_t>& open, double r,
              std::vector<Record>& row) {
    row.clear();
    for (const std::uint32_t j : open) {
        const SweepEdge& e = edges[j];
        const double y0 = std::max(e.p.y, r);
        const double y1 = std::min(e.q.y, r + 1.0);
        if (!(y1 > y0)) continue;
        const double x0 = (y0 == e.p.y) ? e.p.x : clamp(e.p.x + (r - e.p.y) * e.dxdy, e.xlo, e.xhi);
        const double x1 = (y1 == e.q.y) ? e.q.x : clamp(e.p.x + (r + 1.0 - e.p.y) * e.dxdy, e.xlo, e.xhi);
        book_row_piece(row, e, x0, y0, x1, y1);
    }
}

// The sorted pieces of one row swept left to right with the running cover: boundary cells to
// `cells`, whole interior cells to `runs` (global row gy; gx0 is the global x of stored column 0).
void sweep_row(const std::vector<Record>& rec, std::int32_t gx0, std::int32_t gy, std::vector<Cell>& cells,
               std::vector<Run>& runs) {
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
        // Cells no edge piece enters are inside the polygon for the fraction −cover_sum of
        // the row's height: a whole run when that is an integer, else cells cut only by a
        // horizontal edge (which books nothing), each with the area −cover_sum.
        const std::int32_t winding = -static_cast<std::int32_t>(std::nearbyint(cover_sum));
        if (near_integer(cover_sum)) {
            add_run(runs, gy, gx0 + static_cast<std::int32_t>(next), gx0 + static_cast<std::int32_t>(k), winding);
        } else if (std::fabs(cover_sum) > kNegligibleArea) {
            for (std::int64_t g = next; g < k; ++g) push_cell(cells, gx0 + static_cast<std::int32_t>(g), gy, -cover_sum);
        }
        const std::int32_t gx = gx0 + static_cast<std::int32_t>(k);
        if (area == 0.0 && near_integer(cover_sum)) {
            add_run(runs, gy, gx, gx + 1, winding);
        } else {
            const double v = -(cover_sum + area);
            if (std::fabs(v) > kNegligibleArea) push_cell(cells, gx, gy, v);
        }
        cover_sum += cover;
        next = k + 1;
    }
}

}  // namespace

// The integer corner of the bounding box, then the edges sorted by first row.
bool PolygonSweep::start(const Vec2* pts, std::size_t n) {
    r_ = last_row_ = 0;
    if (n < 3) return false;
    double xmin = pts[0].x, ymin = pts[0].y;
    for (std::size_t i = 1; i < n; ++i) {
        xmin = std::min(xmin, pts[i].x);
        ymin = std::min(ymin, pts[i].y);
    }
    const double ox = std::floor(xmin);
    const double oy = std::floor(ymin);
    collect_edges(pts, n, ox, oy, edges_);
    if (edges_.empty()) return false;
    last_row_ = edges_[0].r1;
    for (const SweepEdge& e : edges_) last_row_ = std::max(last_row_, e.r1);
    gx0_ = static_cast<std::int32_t>(ox) - 1;
    oy_ = static_cast<std::int32_t>(oy);
    next_ = 0;
    open_.clear();
    r_ = edges_[0].r0;
    return true;
}

// One row: its pieces booked, sorted, swept.
void PolygonSweep::next_row(std::vector<Record>& pieces, std::vector<Cell>& cells, std::vector<Run>& runs) {
    update_open_edges(edges_, r_, next_, open_);
    book_row(edges_, open_, r_, pieces);
    if (!pieces.empty()) {
        sort_row(pieces);
        sweep_row(pieces, gx0_, row(), cells, runs);
    }
    r_ += 1.0;
}

void rasterize_polygon(const Vec2* pts, std::size_t n, Scratch& scratch, std::vector<Cell>& cells,
                       std::vector<Run>& runs) {
    if (!scratch.sweep.start(pts, n)) return;
    while (!scratch.sweep.done()) scratch.sweep.next_row(scratch.row, cells, runs);
}

void rasterize_polygon_rows(const Vec2* pts, std::size_t n, std::int32_t row0, std::int32_t row1, Scratch& scratch,
                            std::vector<Cell>& cells, std::vector<Run>& runs) {
    if (!scratch.sweep.start(pts, n)) return;
    scratch.sweep.skip_to(row0);
    while (!scratch.sweep.done() && scratch.sweep.row() < row1) scratch.sweep.next_row(scratch.row, cells, runs);
}

bool points_usable(const Vec2* pts, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 p = pts[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::fabs(p.x) > kFarthestPoint ||
            std::fabs(p.y) > kFarthestPoint)
            return false;
    }
    return true;
}

bool inside_rect(const Vec2* pts, std::size_t n, double w, double h) {
    for (std::size_t i = 0; i < n; ++i)
        if (!(pts[i].x >= 0 && pts[i].x <= w && pts[i].y >= 0 && pts[i].y <= h)) return false;
    return true;
}

namespace {

// One Sutherland–Hodgman step: the part of polygon `in` on the inside of one window edge.
template <typename Inside, typename Cut>
void clip_by_edge(const std::vector<Vec2>& in, Inside inside, Cut cut, std::vector<Vec2>& out) {
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
        const Vec2 p = in[i], q = in[(i + 1) % in.size()];
        const bool ip = inside(p), iq = inside(q);
        if (ip) out.push_back(p);
        if (ip != iq) out.push_back(cut(p, q));
    }
}

}  // namespace

void clip_to_rect(const Vec2* pts, std::size_t n, double w, double h, std::vector<Vec2>& out,
                  std::vector<Vec2>& tmp) {
    out.assign(pts, pts + n);
    clip_by_edge(out, [](Vec2 p) { return p.x >= 0; },
                 [](Vec2 p, Vec2 q) { return Vec2{0.0, p.y + (0 - p.x) * (q.y - p.y) / (q.x - p.x)}; }, tmp);
    clip_by_edge(tmp, [w](Vec2 p) { return p.x <= w; },
                 [w](Vec2 p, Vec2 q) { return Vec2{w, p.y + (w - p.x) * (q.y - p.y) / (q.x - p.x)}; }, out);
    clip_by_edge(out, [](Vec2 p) { return p.y >= 0; },
                 [](Vec2 p, Vec2 q) { return Vec2{p.x + (0 - p.y) * (q.x - p.x) / (q.y - p.y), 0.0}; }, tmp);
    clip_by_edge(tmp, [h](Vec2 p) { return p.y <= h; },
                 [h](Vec2 p, Vec2 q) { return Vec2{p.x + (h - p.y) * (q.x - p.x) / (q.y - p.y), h}; }, out);
}

}  // namespace ccm::raster
