// coverage/coverage_internal.hpp — the exact polygon rasteriser behind coverage.hpp (private).
//
// Signed-area accumulation (docs/coverage.md#signed-area-accumulation): each directed edge is cut
// at pixel rows
// and columns; a piece inside cell (row r, column c) with signed height dv (+ when the edge runs
// downwards) and horizontal cell-local mid-point u_mid adds dv·(1 − u_mid) to the cell's "area"
// and dv to its "cover". Sweeping a row from left to right with acc = Σ cover of the cells
// already passed, the polygon's signed area in a cell is −(acc + area), and a cell no edge
// piece enters has the area −acc: its winding number when acc is an integer, a fraction when a
// horizontal edge cuts the row (horizontal edges book nothing). For a positively oriented polygon
// (core.hpp) the values are the exact areas in [0, 1].
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/coverage.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ccm::raster {

/// A cell the boundary passes through, with the polygon's signed area inside it.
struct Cell {
    std::int32_t x = 0;
    std::int32_t y = 0;
    double area = 0.0;
};

/// Whole cells [x0, x1) of row y inside the polygon `winding` times (±1 for a simple polygon).
struct Run {
    std::int32_t y = 0;
    std::int32_t x0 = 0;
    std::int32_t x1 = 0;
    std::int32_t winding = 0;
};

/// A piece of an edge inside one cell of the row being swept (column shifted by one, see
/// rasterize.cpp): its area and cover terms.
struct Record {
    std::int64_t key = 0;  // shifted local column
    double area = 0.0;
    double cover = 0.0;
};

/// One non-horizontal edge of the polygon, translated by the polygon's integer corner: from p to
/// q downwards, sign +1 when the polygon runs that way; it crosses the local rows [r0, r1).
struct SweepEdge {
    Vec2 p, q;
    double sign, dxdy, xlo, xhi, r0, r1;
};

/// One polygon's row sweep (rasterize.cpp), resumable: start() takes the polygon's edges, then
/// each next_row() books, sorts and sweeps one more row, top to bottom. rasterize_polygon runs
/// one sweep to its end; compute_coverage advances the sweeps of all the faces crossing a row
/// together, so that the whole mesh's cells come out row by row (docs/coverage.md#steps-in-the-code).
/// The same rows give the same bits either way. No allocation once warm.
class PolygonSweep {
public:
    /// Prepares the closed polygon pts[0..n-1] (the preconditions of rasterize_polygon); false
    /// when there is nothing to sweep (n < 3, or no edge that is not horizontal).
    bool start(const Vec2* pts, std::size_t n);
    /// Every row swept (also before a successful start).
    bool done() const { return !(r_ < last_row_); }
    /// The global row the next next_row() sweeps.
    std::int32_t row() const { return oy_ + static_cast<std::int32_t>(r_); }
    /// Skips ahead to global row `y` when it is below row(): a row's cells come from the edges
    /// that cross it alone (its own pieces and running cover), so the rows swept after the
    /// skip give the bits they give in a sweep from the top.
    void skip_to(std::int32_t y) {
        const double r = static_cast<double>(y) - static_cast<double>(oy_);
        if (r > r_) r_ = r;
    }
    /// That row's boundary cells with non-negligible area into `cells`, its runs of whole cells
    /// into `runs` (both appended, left to right); `pieces` is scratch. Pre: !done().
    void next_row(std::vector<Record>& pieces, std::vector<Cell>& cells, std::vector<Run>& runs);

private:
    std::vector<SweepEdge> edges_;     // sorted by first row
    std::vector<std::uint32_t> open_;  // the edges crossing the current row, in that order
    std::size_t next_ = 0;             // edges_[next_..] start below the current row
    double r_ = 0, last_row_ = 0;      // local rows
    std::int32_t gx0_ = 0, oy_ = 0;    // global x of stored column 0, global y of local row 0
};

/// Scratch space reused across polygons (no allocation once warm).
struct Scratch {
    PolygonSweep sweep;
    std::vector<Record> row;  // the pieces of the row being swept
};

/// Areas below this (in pixel areas) that remain in a cell are rounding residue of cancelling
/// edge pieces (e.g. an edge running exactly along a pixel line) and are dropped.
inline constexpr double kNegligibleArea = 1e-14;

/// Rasterises the closed polygon pts[0..n-1] (n ≥ 3, finite coordinates of magnitude < 2^30).
/// Appends boundary cells with non-negligible signed area to `cells` and runs of whole interior cells with a
/// non-zero winding to `runs`, row by row, left to right. Coordinates are global pixel indices;
/// the caller clips to its image (with vertices inside [0, W] x [0, H] every cell is inside).
void rasterize_polygon(const Vec2* pts, std::size_t n, Scratch& scratch, std::vector<Cell>& cells,
                       std::vector<Run>& runs);
/// rasterize_polygon's cells and runs of the global rows [row0, row1) only, the same bits: only
/// those rows are swept (PolygonSweep::skip_to).
void rasterize_polygon_rows(const Vec2* pts, std::size_t n, std::int32_t row0, std::int32_t row1, Scratch& scratch,
                            std::vector<Cell>& cells, std::vector<Run>& runs);

/// Farther than this from the origin, a point is refused by the callers of rasterize_polygon
/// (polygon_pixel_areas, PolygonMoments::add): beyond any image ccm takes, and far enough that
/// clipping's intersections and the rasteriser's pixel indices stay exact in scale.
inline constexpr double kFarthestPoint = 1e9;

/// Every point finite and within kFarthestPoint in both coordinates.
bool points_usable(const Vec2* pts, std::size_t n);

/// Every point inside [0, w] x [0, h].
bool inside_rect(const Vec2* pts, std::size_t n, double w, double h);

/// The part of the polygon pts[0..n-1] inside [0, w] x [0, h] into `out` (fewer than 3 points
/// when nothing is left), by Sutherland–Hodgman: the window is convex, so the result has the
/// right area inside every pixel even for a non-convex polygon. `tmp` is scratch.
void clip_to_rect(const Vec2* pts, std::size_t n, double w, double h, std::vector<Vec2>& out,
                  std::vector<Vec2>& tmp);

}  // namespace ccm::raster

namespace ccm {

/// PixelAreaWorkspace's buffers (coverage.hpp), and the step polygon_pixel_areas and
/// PolygonMoments::add share: one polygon's exact rasterisation over a width x height image.
struct PixelAreaWorkspace::Buffers {
    raster::Scratch raster;
    std::vector<raster::Cell> cells;
    std::vector<raster::Run> runs;
    std::vector<Vec2> clipped, clip_tmp;  // a polygon reaching outside the image, clipped to it

    /// The buffers of `workspace`, made on its first use (or after it was moved from).
    static Buffers& of(PixelAreaWorkspace& workspace);
    /// The cells and runs of pts[0..n-1] (n >= 3, raster::points_usable) into `cells` and
    /// `runs`; a polygon that reaches outside the image is clipped to it first, so that it costs
    /// its perimeter inside (clipping one inside it would give the same points). `sign` is the
    /// sign of the rasterised polygon's area. False, with nothing rasterised, when fewer than 3
    /// points are left.
    bool sweep(const Vec2* pts, std::size_t n, std::int32_t width, std::int32_t height, double& sign);
    /// sweep's cells and runs of the rows [row0, row1) only.
    bool sweep_rows(const Vec2* pts, std::size_t n, std::int32_t width, std::int32_t height, std::int32_t row0,
                    std::int32_t row1, double& sign);
};

}  // namespace ccm
