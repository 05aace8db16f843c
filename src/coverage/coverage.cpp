// coverage/coverage.cpp — compute_coverage: validates a polygon mesh, rasterises every face exactly
// (rasterize.cpp) and assembles the pixel-major sparse matrix a_pj of Definition 1 (CCM paper,
// ISVC 2016; docs/coverage.md), checking that the faces tile the image rectangle.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/coverage.hpp"
#include "ccm/core.hpp"

#include "ccm/predicates.hpp"
#include "coverage/coverage_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace ccm {
namespace {

// Numbers in messages: shortest round-trip form, independent of the C locale.
std::string num(double v) { return format_double(v); }

std::string pixel_name(std::size_t p, std::int32_t width) {
    return "(" + std::to_string(p % static_cast<std::size_t>(width)) + ", " +
           std::to_string(p / static_cast<std::size_t>(width)) + ")";
}

Status bad(const std::string& message) {
    return Status::error(StatusCode::invalid_argument, message);
}

// True when closed segments ab and cd share a point (exact).
bool segments_touch(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const double o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
    const double o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
        return true;
    auto on = [](Vec2 p, Vec2 q, Vec2 r) {  // r on segment pq, given collinear
        return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
               r.y <= std::max(p.y, q.y);
    };
    return (o1 == 0 && on(a, b, c)) || (o2 == 0 && on(a, b, d)) || (o3 == 0 && on(c, d, a)) ||
           (o4 == 0 && on(c, d, b));
}

// Exact simplicity test of a closed polygon; empty string when simple, else why not.
std::string simplicity_problem(const std::vector<Vec2>& v) {
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
        if (a == b) return "repeats vertex " + std::to_string(i) + " at the next position";
        if (orient2d(a, b, c) == 0 && dot(a - b, c - b) > 0)
            return "folds back on itself at its vertex " + std::to_string((i + 1) % n);
    }
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
            if (segments_touch(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]))
                return "is not simple: its edges " + std::to_string(i) + " and " + std::to_string(j) +
                       " touch or cross";
        }
    }
    return {};
}

// A vertex as coverage uses it: within the tolerance outside the image rectangle (rounding
// residue of an earlier stage) it is moved onto the border. That depends on the vertex alone, so
// faces sharing it still share its position.
Vec2 onto_image(Vec2 p, std::int32_t width, std::int32_t height, double slack) {
    if (p.x < 0 && p.x >= -slack) p.x = 0;
    if (p.y < 0 && p.y >= -slack) p.y = 0;
    if (p.x > width && p.x <= width + slack) p.x = width;
    if (p.y > height && p.y <= height + slack) p.y = height;
    return p;
}

Status check_face(const PolygonMesh& mesh, std::size_t j, std::int32_t width, std::int32_t height,
                  const CoverageOptions& options, std::vector<Vec2>& pts) {
    const std::vector<std::uint32_t>& f = mesh.faces[j];
    const std::string name = "face " + std::to_string(j);
    if (f.size() < 3) return bad(name + " has " + std::to_string(f.size()) + " vertices (needs >= 3)");
    pts.clear();
    for (std::uint32_t vi : f) {
        if (vi >= mesh.vertices.size())
            return bad(name + " refers to vertex " + std::to_string(vi) + " but the mesh has " +
                       std::to_string(mesh.vertices.size()));
        const Vec2 v = mesh.vertices[vi];
        if (!std::isfinite(v.x) || !std::isfinite(v.y))
            return bad("vertex " + std::to_string(vi) + " (of " + name + ") has a NaN or infinite coordinate");
        const Vec2 p = onto_image(v, width, height, options.outside_tolerance_px);
        if (p.x < 0 || p.y < 0 || p.x > width || p.y > height)
            return bad("vertex " + std::to_string(vi) + " (" + num(p.x) + ", " + num(p.y) + ") of " + name +
                       " lies outside the image rectangle [0, " + std::to_string(width) + "] x [0, " +
                       std::to_string(height) + "]");
        pts.push_back(p);
    }
    bool collinear = true;
    for (std::size_t i = 1; i + 1 < pts.size() && collinear; ++i)
        collinear = orient2d(pts[0], pts[i], pts[i + 1]) == 0;
    if (collinear) return bad(name + " has zero area (all its vertices are collinear)");
    const double twice_area = twice_signed_area(pts);
    if (!(twice_area > 0))
        return bad(name + " is negatively oriented (shoelace area " + num(twice_area / 2) +
                   "); faces must list their vertices with positive area in image coordinates");
    if (pts.size() <= options.max_vertices_simple_check) {
        const std::string why = simplicity_problem(pts);
        if (!why.empty()) return bad(name + " " + why);
    }
    return Status::success();
}

// The request itself: a non-empty image within the limits, faces to cover, sane tolerances.
Status check_coverage_request(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                     const CoverageOptions& options) {
    if (width <= 0 || height <= 0)
        return bad("coverage: image size " + std::to_string(width) + "x" + std::to_string(height) +
                   " is empty");
    if (width > options.limits.max_dimension || height > options.limits.max_dimension ||
        static_cast<std::int64_t>(width) * height > options.limits.max_pixels)
        return Status::error(StatusCode::limit_exceeded,
                             "coverage: image size " + std::to_string(width) + "x" +
                                 std::to_string(height) + " exceeds the limits");
    if (mesh.faces.empty()) return bad("coverage: the mesh has no faces");
    if (mesh.faces.size() >= Coverage::kMixed)
        return Status::error(StatusCode::limit_exceeded, "coverage: more than 2^31 faces");
    if (!(options.tiling_tolerance_px2 >= 0) || !std::isfinite(options.tiling_tolerance_px2))
        return bad("coverage: tiling_tolerance_px2 must be finite and >= 0");
    if (!(options.outside_tolerance_px >= 0) || !(options.outside_tolerance_px <= 1))
        return bad("coverage: outside_tolerance_px must be in [0, 1]");
    return Status::success();
}

// Face j's whole pixels into `owner`, the rows [y0, y1) of the band being swept: each run must
// have winding 1 and meet no other face.
Status paint_runs(const std::vector<raster::Run>& runs, std::uint32_t j, std::int32_t width, std::int32_t y0,
                  std::int32_t y1, std::vector<std::uint32_t>& owner) {
    for (const raster::Run& r : runs) {
        if (r.winding != 1)
            return bad("face " + std::to_string(j) + " covers pixel " +
                       pixel_name(static_cast<std::size_t>(r.y) * width + r.x0, width) + " " +
                       std::to_string(r.winding) + " times: it is not a simple polygon");
        if (r.y < y0 || r.y >= y1 || r.x0 < 0 || r.x1 > width)
            return Status::error(StatusCode::internal_error, "coverage: run outside the band");
        std::uint32_t* row = owner.data() + static_cast<std::size_t>(r.y - y0) * width;
        for (std::int32_t x = r.x0; x < r.x1; ++x) {
            if (row[x] != Coverage::kUncovered)
                return bad("faces do not tile the image: faces " + std::to_string(row[x]) + " and " +
                           std::to_string(j) + " overlap at pixel (" + std::to_string(x) + ", " +
                           std::to_string(r.y) + ")");
            row[x] = j;
        }
    }
    return Status::success();
}

// A boundary cell of a band of rows: a face's area in the pixel `offset` places after the band's
// first pixel.
struct BandCell {
    std::uint32_t offset;
    std::uint32_t face;
    double area;
};

// Face j's boundary cells, each an area in [0, 1] up to the tolerance, into `band` (whose first
// pixel is `band_first`).
Status collect_cells(const std::vector<raster::Cell>& cells, std::uint32_t j, std::int32_t width,
                     std::int32_t height, double tol, std::size_t band_first, std::vector<BandCell>& band) {
    for (const raster::Cell& c : cells) {
        if (c.y < 0 || c.y >= height || c.x < 0 || c.x >= width)
            return Status::error(StatusCode::internal_error, "coverage: cell outside the image");
        const std::size_t p = static_cast<std::size_t>(c.y) * width + c.x;
        if (c.area < -tol || c.area > 1.0 + tol)
            return bad("face " + std::to_string(j) + " has area " + num(c.area) + " in pixel " +
                       pixel_name(p, width) + ": it is not a simple polygon");
        if (c.area > 0) band.push_back({static_cast<std::uint32_t>(p - band_first), j, c.area});
    }
    return Status::success();
}

// At most this many boundary cells, as the list sizes to reserve. Every boundary cell is on an
// edge, and an edge from a to b passes through at most 1 + |⌊bx⌋ − ⌊ax⌋| + |⌊by⌋ − ⌊ay⌋| cells,
// the first and the last of them shared with the edges before and after it. On a busy photo
// that is about 1.07 times the cells there are. The reserve matters: `ccm run` faults in every
// page of a large block when it is handed out (src/cli/large_pages.cpp), so the part never
// written is resident too; and were the lists to grow instead, each growth would copy them.
// Pre: check_faces.
std::size_t boundary_bound(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                           const CoverageOptions& options) {
    double bound = 0;
    for (const auto& f : mesh.faces) {
        Vec2 a = onto_image(mesh.vertices[f.back()], width, height, options.outside_tolerance_px);
        for (const std::uint32_t vi : f) {
            const Vec2 b = onto_image(mesh.vertices[vi], width, height, options.outside_tolerance_px);
            bound += std::fabs(std::floor(b.x) - std::floor(a.x)) + std::fabs(std::floor(b.y) - std::floor(a.y));
            a = b;
        }
    }
    return static_cast<std::size_t>(std::min(bound, 1e15));
}

// The image is swept in bands of this many rows: every face crossing a band sweeps all its rows
// of the band at once, so that its sweep's state is fetched once per band rather than once per
// row, and the band's cells, a few hundred kilobytes, stay in the cache while they are sorted.
constexpr std::int32_t kRowsPerBand = 16;

// The faces the sweep has reached and not finished, each with its sweep (rasterize.cpp).
// Finished sweeps are kept in `spare` for the faces that start later: no allocation once warm.
struct ActiveFace {
    std::uint32_t face;
    raster::PolygonSweep sweep;
};

// The state of the band-by-band assembly (compute_coverage).
struct BandSweep {
    std::vector<std::uint32_t> starting;  // faces by first row (CSR over rows)
    std::vector<std::uint32_t> starting_first;
    std::vector<ActiveFace> active;
    std::vector<raster::PolygonSweep> spare;
    std::vector<Vec2> pts;
    std::vector<raster::Record> pieces;
    std::vector<raster::Cell> cells;
    std::vector<raster::Run> runs;
    std::vector<BandCell> band, by_pixel;  // the band's boundary cells: as swept, by pixel
    std::vector<std::uint32_t> pixel_first;  // kRowsPerBand * width + 2 zeros between bands
};

// Every face checked in face order (check_face), and listed under the row its sweep starts at
// (the row of its lowest y).
Status check_faces(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                   const CoverageOptions& options, BandSweep& sweep) {
    sweep.starting_first.assign(static_cast<std::size_t>(height) + 1, 0);
    std::vector<std::uint32_t> first_row(mesh.faces.size());
    for (std::size_t j = 0; j < mesh.faces.size(); ++j) {
        Status st = check_face(mesh, j, width, height, options, sweep.pts);
        if (!st) return st;
        double ymin = sweep.pts[0].y;
        for (const Vec2& p : sweep.pts) ymin = std::min(ymin, p.y);
        first_row[j] = static_cast<std::uint32_t>(std::min<double>(std::floor(ymin), height - 1));
        ++sweep.starting_first[first_row[j] + 1];
    }
    for (std::int32_t y = 0; y < height; ++y) sweep.starting_first[y + 1] += sweep.starting_first[y];
    sweep.starting.resize(mesh.faces.size());
    std::vector<std::uint32_t> fill(sweep.starting_first.begin(), sweep.starting_first.end() - 1);
    for (std::size_t j = 0; j < mesh.faces.size(); ++j)
        sweep.starting[fill[first_row[j]]++] = static_cast<std::uint32_t>(j);
    return Status::success();
}

// The faces whose sweep starts in rows [y0, y1) join the active ones.
void activate_faces(const PolygonMesh& mesh, std::int32_t y0, std::int32_t y1, std::int32_t width,
                    std::int32_t height, const CoverageOptions& options, BandSweep& sweep) {
    for (std::uint32_t i = sweep.starting_first[y0]; i < sweep.starting_first[y1]; ++i) {
        const std::uint32_t j = sweep.starting[i];
        sweep.pts.clear();
        for (std::uint32_t vi : mesh.faces[j])
            sweep.pts.push_back(onto_image(mesh.vertices[vi], width, height, options.outside_tolerance_px));
        ActiveFace a{j, {}};
        if (!sweep.spare.empty()) {
            a.sweep = std::move(sweep.spare.back());
            sweep.spare.pop_back();
        }
        if (a.sweep.start(sweep.pts.data(), sweep.pts.size())) {
            sweep.active.push_back(std::move(a));
        } else {
            sweep.spare.push_back(std::move(a.sweep));
        }
    }
}

// Rows [y0, y1) of every active face: whole pixels into `owner` (the band's rows), boundary
// cells into sweep.band; the faces the band finishes leave the active ones.
Status sweep_band(std::int32_t y0, std::int32_t y1, std::int32_t width, std::int32_t height,
                  const CoverageOptions& options, std::vector<std::uint32_t>& owner, BandSweep& sweep) {
    sweep.band.clear();
    const std::size_t band_first = static_cast<std::size_t>(y0) * width;
    for (ActiveFace& a : sweep.active) {
        if (a.sweep.row() < y0 || a.sweep.row() >= y1)
            return Status::error(StatusCode::internal_error, "coverage: a face's sweep lost its row");
        sweep.cells.clear();
        sweep.runs.clear();
        while (!a.sweep.done() && a.sweep.row() < y1) a.sweep.next_row(sweep.pieces, sweep.cells, sweep.runs);
        Status st = paint_runs(sweep.runs, a.face, width, y0, y1, owner);
        if (st)
            st = collect_cells(sweep.cells, a.face, width, height, options.tiling_tolerance_px2, band_first,
                               sweep.band);
        if (!st) return st;
    }
    std::size_t kept = 0;
    for (std::size_t i = 0; i < sweep.active.size(); ++i) {
        ActiveFace& a = sweep.active[i];
        if (a.sweep.done()) {
            sweep.spare.push_back(std::move(a.sweep));
        } else {
            if (kept != i) sweep.active[kept] = std::move(a);  // never onto itself: that empties it
            ++kept;
        }
    }
    sweep.active.resize(kept);
    return Status::success();
}

// The band's boundary cells in pixel order, into sweep.by_pixel: a counting sort over the
// pixels the cells span. (The faces of a pixel are then in the order the active faces were
// swept; assemble_band puts them in face order.)
void sort_by_pixel(BandSweep& sweep) {
    const std::vector<BandCell>& band = sweep.band;
    std::vector<std::uint32_t>& first = sweep.pixel_first;
    sweep.by_pixel.resize(band.size());
    if (band.empty()) return;
    std::uint32_t lo = band[0].offset, hi = band[0].offset;
    for (const BandCell& c : band) {
        lo = std::min(lo, c.offset), hi = std::max(hi, c.offset);
        ++first[c.offset + 1];
    }
    for (std::uint32_t q = lo + 1; q <= hi; ++q) first[q] += first[q - 1];
    for (const BandCell& c : band) sweep.by_pixel[first[c.offset]++] = c;
    std::fill(first.begin() + lo, first.begin() + hi + 2, 0u);
}

// The (face, area) list of each mixed pixel of the band, in face order, appended to the
// Coverage's lists with the tiling test (their areas sum to 1); the pixel's entry in `owner`
// (the band's rows), until now kUncovered or the face whose run covers it whole, becomes kMixed |
// (the list's first entry), and the list's last entry is marked in mixed_list_ends. A whole face
// there comes from a neighbour's rounding residue in the pixel; it joins the list with area 1.
Status assemble_band(std::size_t band_first, std::int32_t width, const CoverageOptions& options,
                     BandSweep& sweep, std::vector<std::uint32_t>& owner, Coverage& cov) {
    std::vector<BandCell>& cells = sweep.by_pixel;
    for (std::size_t i = 0; i < cells.size();) {
        std::size_t end = i + 1;
        while (end < cells.size() && cells[end].offset == cells[i].offset) ++end;
        // A pixel has few faces: insertion sort.
        for (std::size_t k = i + 1; k < end; ++k)
            for (std::size_t m = k; m > i && cells[m].face < cells[m - 1].face; --m) std::swap(cells[m], cells[m - 1]);
        const std::size_t p = band_first + cells[i].offset;
        const std::uint32_t whole = owner[cells[i].offset];
        const std::size_t list_first = cov.mixed_faces.size();
        double sum = 0;
        auto add = [&cov, &sum](std::uint32_t face, double area) {
            cov.mixed_faces.push_back(face);
            cov.mixed_areas.push_back(area);
            sum += area;
        };
        bool whole_pending = whole != Coverage::kUncovered;
        for (std::size_t k = i; k < end; ++k) {
            if (cells[k].face == whole)
                return bad("face " + std::to_string(whole) + " covers pixel " + pixel_name(p, width) +
                           " more than once: it is not a simple polygon");
            if (whole_pending && whole < cells[k].face) add(whole, 1.0), whole_pending = false;
            add(cells[k].face, cells[k].area);
        }
        if (whole_pending) add(whole, 1.0);
        if (options.check_tiling && std::fabs(sum - 1.0) > options.tiling_tolerance_px2) {
            std::string faces;
            for (std::size_t k = list_first; k < cov.mixed_faces.size() && k < list_first + 6; ++k)
                faces += (k == list_first ? "" : ", ") + std::to_string(cov.mixed_faces[k]);
            return bad(std::string("faces do not tile the image: ") + (sum < 1 ? "gap" : "overlap") +
                       " at pixel " + pixel_name(p, width) + ", covered area " + num(sum) +
                       " (faces " + faces + ")");
        }
        if (cov.mixed_faces.size() >= Coverage::kMixed)
            return Status::error(StatusCode::limit_exceeded, "coverage: too many boundary entries");
        owner[cells[i].offset] = Coverage::kMixed | static_cast<std::uint32_t>(list_first);
        const std::size_t last = cov.mixed_faces.size() - 1;
        if (last / 64 >= cov.mixed_list_ends.size()) cov.mixed_list_ends.resize(last / 64 + 1, 0);
        cov.mixed_list_ends[last / 64] |= std::uint64_t{1} << (last % 64);
        i = end;
    }
    return Status::success();
}

// The band's rows [y0, y1) of `owner` as runs, appended to the coverage's: a run of whole pixels
// ends where the value changes, a run of listed pixels where a pixel without a list comes (their
// lists follow each other) or after Coverage::kMaxListedRun of them. With check_tiling a run of
// uncovered pixels is a gap: the first one is reported.
Status append_runs(const std::vector<std::uint32_t>& owner, std::int32_t y0, std::int32_t y1, std::int32_t width,
                   bool check_tiling, Coverage& cov) {
    const auto listed = [](std::uint32_t v) { return (v & Coverage::kMixed) != 0 && v != Coverage::kUncovered; };
    const std::size_t w = static_cast<std::size_t>(width);
    for (std::int32_t y = y0; y < y1; ++y) {
        const std::uint32_t* row = owner.data() + static_cast<std::size_t>(y - y0) * w;
        std::uint32_t value = row[0];  // the current run's
        std::size_t start = 0;         // and its first pixel
        cov.runs.push_back({0, value});
        for (std::size_t x = 1; x < w; ++x) {
            if (listed(value)) {
                const std::size_t end = std::min(w, start + Coverage::kMaxListedRun);
                while (x < end && listed(row[x])) ++x;
            } else {
                // Whole pixels 16 at a time: a mask of the ones that differ, then the first of
                // them by its lowest bit, so that a run's end costs one mispredicted branch.
                for (; x + 16 <= w; x += 16) {
                    std::uint32_t differ = 0;
                    for (unsigned k = 0; k < 16; ++k) differ |= static_cast<std::uint32_t>(row[x + k] != value) << k;
                    if (differ != 0) {
                        x += detail::lowest_set_bit(differ);
                        break;
                    }
                }
                while (x < w && row[x] == value) ++x;
            }
            if (x == w) break;
            value = row[x];
            start = x;
            cov.runs.push_back({static_cast<std::uint32_t>(x), value});
        }
        cov.row_runs.push_back(cov.runs.size());
        if (check_tiling)
            for (std::size_t k = cov.row_runs[static_cast<std::size_t>(y)]; k < cov.runs.size(); ++k)
                if (cov.runs[k].value == Coverage::kUncovered)
                    return bad("faces do not tile the image: gap at pixel (" + std::to_string(cov.runs[k].x) + ", " +
                               std::to_string(y) + "), no face covers it");
    }
    return Status::success();
}

}  // namespace

// The steps of coverage.hpp: check the request and every face, then sweep the image band by
// band of rows: the band's rows of every face crossing it (whole pixels and boundary cells), the
// band's boundary cells sorted by pixel and assembled into the mixed pixels' lists with the
// tiling test, and the gap test. The lists are written in their final order as the bands go, so
// the boundary cells are never held twice (docs/coverage.md#steps-in-the-code). Built in a local
// Coverage, moved into `out` only on success.
Status compute_coverage(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                        const CoverageOptions& options, Coverage& out) {
    // Keep out's buffers: a caller that reuses its Coverage (video, benchmarks, renders at
    // several scales) then pays no allocation and no page faults for them.
    Coverage cov;
    cov.runs = std::move(out.runs);
    cov.row_runs = std::move(out.row_runs);
    cov.runs.clear();
    cov.row_runs.clear();
    out = Coverage{};
    Status st = check_coverage_request(mesh, width, height, options);
    if (!st) return st;
    BandSweep sweep;
    st = check_faces(mesh, width, height, options, sweep);
    if (!st) return st;
    cov.width = width;
    cov.height = height;
    cov.face_count = static_cast<std::uint32_t>(mesh.faces.size());
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    const std::size_t bound = std::min(boundary_bound(mesh, width, height, options), pixels * 4);
    cov.mixed_faces.reserve(bound);
    cov.mixed_areas.reserve(bound);
    cov.mixed_list_ends.reserve(bound / 64 + 1);
    // A row's runs alternate between whole pixels and stretches of listed ones, so there are
    // about twice as many as stretches; measured on busy meshes, 0.40-0.44 runs per boundary
    // cell of the bound. Half the bound is room for those; more grows the vector as usual.
    cov.runs.reserve(std::min(pixels, static_cast<std::size_t>(height) + bound / 2));
    cov.row_runs.reserve(static_cast<std::size_t>(height) + 1);
    cov.row_runs.push_back(0);
    // The band's rows, a word per pixel: the face covering it whole, kMixed | its list's first
    // entry, or kUncovered. Turned into runs once the band is assembled.
    std::vector<std::uint32_t> owner(static_cast<std::size_t>(kRowsPerBand) * width);
    sweep.pixel_first.assign(static_cast<std::size_t>(kRowsPerBand) * width + 2, 0);
    for (std::int32_t y0 = 0; y0 < height; y0 += kRowsPerBand) {
        const std::int32_t y1 = std::min(height, y0 + kRowsPerBand);
        // Every pixel kUncovered until a face claims it; kUncovered is all ones, so a byte fill.
        static_assert(Coverage::kUncovered == 0xFFFFFFFFu, "kUncovered must be all ones bytes");
        std::memset(owner.data(), 0xFF, owner.size() * sizeof(std::uint32_t));
        activate_faces(mesh, y0, y1, width, height, options, sweep);
        st = sweep_band(y0, y1, width, height, options, owner, sweep);
        if (!st) return st;
        sort_by_pixel(sweep);
        st = assemble_band(static_cast<std::size_t>(y0) * width, width, options, sweep, owner, cov);
        if (st) st = append_runs(owner, y0, y1, width, options.check_tiling, cov);
        if (!st) return st;
    }
    if (!sweep.active.empty())
        return Status::error(StatusCode::internal_error, "coverage: a face reaches below the image");
    out = std::move(cov);
    return Status::success();
}

Status face_major(const Coverage& coverage, FaceCoverage& out) {
    out = FaceCoverage{};
    if (coverage.face_count == 0 || !coverage.has_rows())
        return bad("face_major: the coverage is empty or inconsistent");
    const std::size_t w = static_cast<std::size_t>(coverage.width);
    // visit(p, pc) for every pixel p in increasing order.
    const auto each_pixel = [&](auto&& visit) {
        for (std::int32_t y = 0; y < coverage.height; ++y) {
            const std::size_t row = static_cast<std::size_t>(y) * w;
            coverage.for_each_pixel(y, [&](std::uint32_t x, const PixelCoverage& pc) { visit(row + x, pc); });
        }
    };
    out.offsets.assign(static_cast<std::size_t>(coverage.face_count) + 1, 0);
    each_pixel([&](std::size_t, const PixelCoverage& pc) {
        for (std::uint32_t k = 0; k < pc.count; ++k) ++out.offsets[pc.faces[k] + 1];
    });
    for (std::size_t j = 0; j < coverage.face_count; ++j) out.offsets[j + 1] += out.offsets[j];
    out.pixels.resize(out.offsets.back());
    out.areas.resize(out.offsets.back());
    std::vector<std::uint32_t> fill(out.offsets.begin(), out.offsets.end() - 1);
    each_pixel([&](std::size_t p, const PixelCoverage& pc) {  // pixels in increasing order → sorted per face
        for (std::uint32_t k = 0; k < pc.count; ++k) {
            const std::uint32_t i = fill[pc.faces[k]]++;
            out.pixels[i] = static_cast<std::uint32_t>(p);
            out.areas[i] = pc.areas[k];
        }
    });
    return Status::success();
}

PixelAreaWorkspace::PixelAreaWorkspace() = default;
PixelAreaWorkspace::~PixelAreaWorkspace() = default;
PixelAreaWorkspace::PixelAreaWorkspace(PixelAreaWorkspace&&) noexcept = default;
PixelAreaWorkspace& PixelAreaWorkspace::operator=(PixelAreaWorkspace&&) noexcept = default;

PixelAreaWorkspace::Buffers& PixelAreaWorkspace::Buffers::of(PixelAreaWorkspace& workspace) {
    if (!workspace.buffers_) workspace.buffers_.reset(new Buffers);
    return *workspace.buffers_;
}

bool PixelAreaWorkspace::Buffers::sweep(const Vec2* pts, std::size_t n, std::int32_t width, std::int32_t height,
                                        double& sign) {
    return sweep_rows(pts, n, width, height, 0, height, sign);
}

bool PixelAreaWorkspace::Buffers::sweep_rows(const Vec2* pts, std::size_t n, std::int32_t width, std::int32_t height,
                                             std::int32_t row0, std::int32_t row1, double& sign) {
    if (!raster::inside_rect(pts, n, width, height)) {
        raster::clip_to_rect(pts, n, width, height, clipped, clip_tmp);
        pts = clipped.data();
        n = clipped.size();
        if (n < 3) return false;
    }
    sign = twice_signed_area(pts, n) < 0 ? -1.0 : 1.0;
    cells.clear();
    runs.clear();
    raster::rasterize_polygon_rows(pts, n, row0, row1, raster, cells, runs);
    return true;
}

Status polygon_pixel_areas(const std::vector<Vec2>& polygon, std::int32_t width,
                           std::int32_t height, std::vector<PixelArea>& out) {
    PixelAreaWorkspace workspace;
    return polygon_pixel_areas(polygon.data(), polygon.size(), width, height, workspace, out);
}

Status polygon_pixel_areas(const Vec2* polygon, std::size_t n, std::int32_t width, std::int32_t height,
                           PixelAreaWorkspace& workspace, std::vector<PixelArea>& out) {
    return polygon_pixel_areas_in_rows(polygon, n, width, height, 0, height, workspace, out);
}

Status polygon_pixel_areas_in_rows(const Vec2* polygon, std::size_t n, std::int32_t width, std::int32_t height,
                                   std::int32_t first_row, std::int32_t end_row, PixelAreaWorkspace& workspace,
                                   std::vector<PixelArea>& out) {
    if (n < 3) return bad("polygon_pixel_areas: fewer than 3 points");
    if (width <= 0 || height <= 0) return bad("polygon_pixel_areas: empty image");
    if (!raster::points_usable(polygon, n))
        return bad("polygon_pixel_areas: a point is NaN, infinite or absurdly far away");
    PixelAreaWorkspace::Buffers& ws = PixelAreaWorkspace::Buffers::of(workspace);
    double sign = 1.0;
    if (!ws.sweep_rows(polygon, n, width, height, first_row, end_row, sign)) return Status::success();
    for (const raster::Run& r : ws.runs) {
        if (r.y < 0 || r.y >= height) continue;
        for (std::int32_t x = std::max(r.x0, 0); x < std::min(r.x1, width); ++x)
            out.push_back({static_cast<std::uint32_t>(static_cast<std::size_t>(r.y) * width + x),
                           sign * r.winding});
    }
    for (const raster::Cell& c : ws.cells) {
        if (c.y < 0 || c.y >= height || c.x < 0 || c.x >= width) continue;
        out.push_back({static_cast<std::uint32_t>(static_cast<std::size_t>(c.y) * width + c.x),
                       sign * c.area});
    }
    return Status::success();
}

}  // namespace ccm
