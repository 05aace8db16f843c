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

struct Partial {
    std::uint32_t pixel;
    std::uint32_t face;
    double area;
};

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
        Vec2 p = mesh.vertices[vi];
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            return bad("vertex " + std::to_string(vi) + " (of " + name + ") has a NaN or infinite coordinate");
        // Clamping depends on the vertex alone, so faces sharing it still share its position.
        const double slack = options.outside_tolerance_px;
        if (p.x < 0 && p.x >= -slack) p.x = 0;
        if (p.y < 0 && p.y >= -slack) p.y = 0;
        if (p.x > width && p.x <= width + slack) p.x = width;
        if (p.y > height && p.y <= height + slack) p.y = height;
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

// Boundary cells of a face number about 2 (bbox width + height): reserving their sum once avoids
// the repeated copying of a growing vector (only an estimate; growth still works).
std::size_t boundary_estimate(const PolygonMesh& mesh) {
    std::size_t estimate = 0;
    for (const auto& f : mesh.faces) {
        double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
        bool first = true;
        for (std::uint32_t vi : f) {
            if (vi >= mesh.vertices.size()) continue;
            const Vec2 p = mesh.vertices[vi];
            if (!(std::fabs(p.x) <= 1e9 && std::fabs(p.y) <= 1e9)) continue;  // checked later
            if (first) x0 = x1 = p.x, y0 = y1 = p.y, first = false;
            x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
        }
        estimate += 2 * static_cast<std::size_t>(std::min(x1 - x0 + y1 - y0, 1e6)) + 4;
    }
    return estimate;
}

// Face j's whole pixels into `owner`: each run must have winding 1 and meet no other face.
Status paint_runs(const std::vector<raster::Run>& runs, std::uint32_t j, std::int32_t width,
                  std::int32_t height, std::vector<std::uint32_t>& owner) {
    for (const raster::Run& r : runs) {
        if (r.winding != 1)
            return bad("face " + std::to_string(j) + " covers pixel " +
                       pixel_name(static_cast<std::size_t>(r.y) * width + r.x0, width) + " " +
                       std::to_string(r.winding) + " times: it is not a simple polygon");
        if (r.y < 0 || r.y >= height || r.x0 < 0 || r.x1 > width)
            return Status::error(StatusCode::internal_error, "coverage: run outside the image");
        std::uint32_t* row = owner.data() + static_cast<std::size_t>(r.y) * width;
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

// Face j's boundary cells, each an area in [0, 1] up to the tolerance, into `partial`.
Status collect_cells(const std::vector<raster::Cell>& cells, std::uint32_t j, std::int32_t width,
                     std::int32_t height, double tol, std::vector<Partial>& partial) {
    for (const raster::Cell& c : cells) {
        if (c.y < 0 || c.y >= height || c.x < 0 || c.x >= width)
            return Status::error(StatusCode::internal_error, "coverage: cell outside the image");
        const std::size_t p = static_cast<std::size_t>(c.y) * width + c.x;
        if (c.area < -tol || c.area > 1.0 + tol)
            return bad("face " + std::to_string(j) + " has area " + num(c.area) + " in pixel " +
                       pixel_name(p, width) + ": it is not a simple polygon");
        if (c.area > 0) partial.push_back({static_cast<std::uint32_t>(p), j, c.area});
    }
    return Status::success();
}

// Every face checked and rasterised exactly (rasterize.cpp), in face order: whole pixels into
// `owner`, boundary cells into `partial`.
Status rasterize_faces(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                       const CoverageOptions& options, std::vector<std::uint32_t>& owner,
                       std::vector<Partial>& partial) {
    raster::Scratch scratch;
    std::vector<raster::Cell> cells;
    std::vector<raster::Run> runs;
    std::vector<Vec2> pts;
    for (std::size_t j = 0; j < mesh.faces.size(); ++j) {
        Status st = check_face(mesh, j, width, height, options, pts);
        if (!st) return st;
        cells.clear();
        runs.clear();
        raster::rasterize_polygon(pts.data(), pts.size(), scratch, cells, runs);
        const std::uint32_t fj = static_cast<std::uint32_t>(j);
        st = paint_runs(runs, fj, width, height, owner);
        if (st) st = collect_cells(cells, fj, width, height, options.tiling_tolerance_px2, partial);
        if (!st) return st;
    }
    return Status::success();
}

// The boundary entries grouped by pixel, faces ascending inside a pixel: two stable counting
// sorts, by column then by row. That is the (pixel, face) order without a comparison sort:
// entries arrive face by face in increasing face order, and a face has at most one entry per
// pixel (the rasteriser merges the pieces of a cell), so stability alone keeps the faces of a
// pixel ascending. `partial` is released.
std::vector<Partial> sort_by_pixel(std::vector<Partial>& partial, std::int32_t width,
                                   std::int32_t height) {
    std::vector<Partial> by_column(partial.size());
    {
        std::vector<std::size_t> start(static_cast<std::size_t>(width) + 1, 0);
        for (const Partial& e : partial) ++start[e.pixel % width + 1];
        for (std::int32_t x = 0; x < width; ++x) start[x + 1] += start[x];
        for (const Partial& e : partial) by_column[start[e.pixel % width]++] = e;
    }
    partial = std::vector<Partial>{};
    std::vector<Partial> sorted(by_column.size());
    std::vector<std::size_t> start(static_cast<std::size_t>(height) + 1, 0);
    for (const Partial& e : by_column) ++start[e.pixel / width + 1];
    for (std::int32_t y = 0; y < height; ++y) start[y + 1] += start[y];
    for (const Partial& e : by_column) sorted[start[e.pixel / width]++] = e;
    return sorted;
}

// Appends the entries of one mixed pixel p (sorted[i ..], same pixel) to `cov`, the whole-pixel
// face `whole` (if any) merged in face order; returns their area sum and advances i.
Status append_mixed_pixel(const std::vector<Partial>& sorted, std::size_t& i, std::uint32_t whole,
                          std::int32_t width, Coverage& cov, double& sum) {
    const std::uint32_t p = sorted[i].pixel;
    sum = 0;
    bool whole_done = whole == Coverage::kUncovered;
    for (; i < sorted.size() && sorted[i].pixel == p; ++i) {
        if (!whole_done && whole < sorted[i].face) {
            cov.mixed_faces.push_back(whole);
            cov.mixed_areas.push_back(1.0);
            sum += 1.0;
            whole_done = true;
        }
        if (sorted[i].face == whole)
            return bad("face " + std::to_string(whole) + " covers pixel " + pixel_name(p, width) +
                       " more than once: it is not a simple polygon");
        cov.mixed_faces.push_back(sorted[i].face);
        cov.mixed_areas.push_back(sorted[i].area);
        sum += sorted[i].area;
    }
    if (!whole_done) {
        cov.mixed_faces.push_back(whole);
        cov.mixed_areas.push_back(1.0);
        sum += 1.0;
    }
    return Status::success();
}

// The CSR table of the mixed pixels, each one's areas summing to 1 (check_tiling), and their
// entries in `owner` turned into kMixed | m.
Status assemble_mixed(const std::vector<Partial>& sorted, std::int32_t width,
                      const CoverageOptions& options, std::vector<std::uint32_t>& owner,
                      Coverage& cov) {
    cov.mixed_offsets.push_back(0);
    cov.mixed_faces.reserve(sorted.size() + sorted.size() / 8);
    cov.mixed_areas.reserve(sorted.size() + sorted.size() / 8);
    for (std::size_t i = 0; i < sorted.size();) {
        const std::uint32_t p = sorted[i].pixel;
        double sum = 0;
        Status st = append_mixed_pixel(sorted, i, owner[p], width, cov, sum);
        if (!st) return st;
        if (options.check_tiling && std::fabs(sum - 1.0) > options.tiling_tolerance_px2) {
            const std::uint32_t b = cov.mixed_offsets.back();
            std::string faces;
            for (std::size_t k = b; k < cov.mixed_faces.size() && k < b + 6; ++k)
                faces += (k == b ? "" : ", ") + std::to_string(cov.mixed_faces[k]);
            return bad(std::string("faces do not tile the image: ") + (sum < 1 ? "gap" : "overlap") +
                       " at pixel " + pixel_name(p, width) + ", covered area " + num(sum) +
                       " (faces " + faces + ")");
        }
        owner[p] = Coverage::kMixed | static_cast<std::uint32_t>(cov.mixed_offsets.size() - 1);
        cov.mixed_offsets.push_back(static_cast<std::uint32_t>(cov.mixed_faces.size()));
    }
    if (cov.mixed_faces.size() >= Coverage::kMixed)
        return Status::error(StatusCode::limit_exceeded, "coverage: too many boundary entries");
    return Status::success();
}

// With check_tiling: no pixel is left without a face.
Status check_no_gap(const std::vector<std::uint32_t>& owner, std::int32_t width) {
    for (std::size_t p = 0; p < owner.size(); ++p)
        if (owner[p] == Coverage::kUncovered)
            return bad("faces do not tile the image: gap at pixel " + pixel_name(p, width) +
                       ", no face covers it");
    return Status::success();
}

}  // namespace

// The steps of coverage.hpp: check the request, rasterise every face (whole pixels and boundary
// cells), group the boundary cells by pixel, assemble the mixed pixels with the tiling test,
// check for gaps. Built in a local Coverage, moved into `out` only on success.
Status compute_coverage(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                        const CoverageOptions& options, Coverage& out) {
    // Keep out's buffers: a caller that reuses its Coverage (video, benchmarks, renders at
    // several scales) then pays no allocation and no page faults for the per-pixel array.
    std::vector<std::uint32_t> owner = std::move(out.pixel_face);
    out = Coverage{};
    Status st = check_coverage_request(mesh, width, height, options);
    if (!st) return st;
    owner.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                 Coverage::kUncovered);
    std::vector<Partial> partial;
    partial.reserve(std::min(boundary_estimate(mesh), owner.size() * 4));
    st = rasterize_faces(mesh, width, height, options, owner, partial);
    if (!st) return st;
    const std::vector<Partial> sorted = sort_by_pixel(partial, width, height);
    Coverage cov;
    cov.width = width;
    cov.height = height;
    cov.face_count = static_cast<std::uint32_t>(mesh.faces.size());
    st = assemble_mixed(sorted, width, options, owner, cov);
    if (st && options.check_tiling) st = check_no_gap(owner, width);
    if (!st) return st;
    cov.pixel_face = std::move(owner);
    out = std::move(cov);
    return Status::success();
}

Status face_major(const Coverage& coverage, FaceCoverage& out) {
    out = FaceCoverage{};
    if (coverage.face_count == 0 || coverage.pixel_face.size() != coverage.pixel_count() ||
        coverage.pixel_face.empty())
        return bad("face_major: the coverage is empty or inconsistent");
    const std::size_t n = coverage.pixel_count();
    out.offsets.assign(static_cast<std::size_t>(coverage.face_count) + 1, 0);
    for (std::size_t p = 0; p < n; ++p) {
        const PixelCoverage pc = coverage.at(p);
        for (std::uint32_t k = 0; k < pc.count; ++k) ++out.offsets[pc.faces[k] + 1];
    }
    for (std::size_t j = 0; j < coverage.face_count; ++j) out.offsets[j + 1] += out.offsets[j];
    out.pixels.resize(out.offsets.back());
    out.areas.resize(out.offsets.back());
    std::vector<std::uint32_t> fill(out.offsets.begin(), out.offsets.end() - 1);
    for (std::size_t p = 0; p < n; ++p) {  // pixels in increasing order → sorted per face
        const PixelCoverage pc = coverage.at(p);
        for (std::uint32_t k = 0; k < pc.count; ++k) {
            const std::uint32_t i = fill[pc.faces[k]]++;
            out.pixels[i] = static_cast<std::uint32_t>(p);
            out.areas[i] = pc.areas[k];
        }
    }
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
    if (!raster::inside_rect(pts, n, width, height)) {
        raster::clip_to_rect(pts, n, width, height, clipped, clip_tmp);
        pts = clipped.data();
        n = clipped.size();
        if (n < 3) return false;
    }
    sign = twice_signed_area(pts, n) < 0 ? -1.0 : 1.0;
    cells.clear();
    runs.clear();
    raster::rasterize_polygon(pts, n, raster, cells, runs);
    return true;
}

Status polygon_pixel_areas(const std::vector<Vec2>& polygon, std::int32_t width,
                           std::int32_t height, std::vector<PixelArea>& out) {
    PixelAreaWorkspace workspace;
    return polygon_pixel_areas(polygon.data(), polygon.size(), width, height, workspace, out);
}

Status polygon_pixel_areas(const Vec2* polygon, std::size_t n, std::int32_t width, std::int32_t height,
                           PixelAreaWorkspace& workspace, std::vector<PixelArea>& out) {
    if (n < 3) return bad("polygon_pixel_areas: fewer than 3 points");
    if (width <= 0 || height <= 0) return bad("polygon_pixel_areas: empty image");
    if (!raster::points_usable(polygon, n))
        return bad("polygon_pixel_areas: a point is NaN, infinite or absurdly far away");
    PixelAreaWorkspace::Buffers& ws = PixelAreaWorkspace::Buffers::of(workspace);
    double sign = 1.0;
    if (!ws.sweep(polygon, n, width, height, sign)) return Status::success();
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
