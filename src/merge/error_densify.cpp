// merge/error_densify.cpp — the densification step of the error objective (ccm/error_mesh.hpp,
// docs/error-mesh.md): Steiner points where a piecewise-constant approximation of the image errs
// most, so the triangulation offers the error merge small triangles there.
//
// A quadtree over the image: the leaf with the largest squared deviation from its own mean,
// SSE = Σ I² − (Σ I)² / n (summed-area tables, O(1) per cell), is split into four until there are
// as many leaves as points wanted or no leaf larger than the smallest cell remains. A leaf's
// centre (or, in larger leaves, its pixel of largest gradient) becomes a point unless it lies within the clearance of G (including the border), which
// keeps the refinement from crowding G's edges with tiny triangles. Leaf centres are at least the
// smallest cell apart. Deterministic: ties broken by the cell's position and size.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/error_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <vector>

namespace ccm {
namespace {

struct Cell {
    double sse;
    std::int32_t x, y, size;
};

struct CellOrder {  // largest SSE first, then top-left, then larger
    bool operator()(const Cell& a, const Cell& b) const {
        if (a.sse != b.sse) return a.sse < b.sse;
        if (a.y != b.y) return a.y > b.y;
        if (a.x != b.x) return a.x > b.x;
        return a.size < b.size;
    }
};

// Channel 0 of a pixel as ImageView::at gives it, read from the image itself (8-bit rows
// directly). A copy of the image as doubles would be 8 bytes a pixel, tens of MB for a large
// photo, and first touches of fresh memory (page faults) cost more than the reads they save.
class GraySamples {
public:
    explicit GraySamples(const ImageView& gray) : gray_(gray) {}
    double operator()(std::int32_t x, std::int32_t y) const {
        if (gray_.type == SampleType::u8) return gray_.row(y)[static_cast<std::size_t>(x) * gray_.channels];
        return gray_.at(x, y, 0);
    }

private:
    const ImageView& gray_;
};

class Sat {
public:
    Sat(const GraySamples& gray, std::int32_t w, std::int32_t h, SampleType type) : w_(w), h_(h) {
        const std::size_t stride = static_cast<std::size_t>(w_) + 1;
        s1_.assign(stride * (static_cast<std::size_t>(h_) + 1), 0.0);
        s2_.assign(s1_.size(), 0.0);
        for (std::int32_t y = 0; y < h_; ++y) {
            double r1 = 0.0, r2 = 0.0;
            for (std::int32_t x = 0; x < w_; ++x) {
                const double v = gray(x, y) * scale(type);
                r1 += v;
                r2 += v * v;
                const std::size_t i = (static_cast<std::size_t>(y) + 1) * stride + x + 1;
                s1_[i] = s1_[i - stride] + r1;
                s2_[i] = s2_[i - stride] + r2;
            }
        }
    }
    /// SSE of the pixels [x0, x1) x [y0, y1) around their mean.
    double sse(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1) const {
        const double n = static_cast<double>(x1 - x0) * (y1 - y0);
        if (n <= 0) return 0.0;
        const double a = box(s1_, x0, y0, x1, y1), b = box(s2_, x0, y0, x1, y1);
        return std::max(0.0, b - a * a / n);
    }

private:
    static double scale(SampleType t) { return t == SampleType::u16 ? 1.0 / 257.0 : 1.0; }
    double box(const std::vector<double>& s, std::int32_t x0, std::int32_t y0, std::int32_t x1,
               std::int32_t y1) const {
        const std::size_t stride = static_cast<std::size_t>(w_) + 1;
        return s[y1 * stride + x1] - s[y0 * stride + x1] - s[y1 * stride + x0] + s[y0 * stride + x0];
    }
    std::int32_t w_, h_;
    std::vector<double> s1_, s2_;
};

// Pixels whose centre is within r + 1/2 of a segment of G. Each segment visits only the rows
// and columns that can be that close (a band one pixel wider than needed, so rounding of the
// bounds never drops a pixel), and tests each pixel there once.
std::vector<std::uint8_t> graph_mask(const Pslg& graph, std::int32_t w, std::int32_t h, double r) {
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h, 0);
    const double reach = r + 0.5, band = reach + 1.0;
    for (const auto& s : graph.segments) {
        if (s[0] >= graph.vertices.size() || s[1] >= graph.vertices.size()) continue;
        const Vec2 a = graph.vertices[s[0]], b = graph.vertices[s[1]];
        const Vec2 d = b - a;
        const double len2 = dot(d, d);
        const double ylo = std::max(0.0, std::floor(std::min(a.y, b.y) - band));
        const double yhi = std::min(h - 1.0, std::ceil(std::max(a.y, b.y) + band));
        for (std::int32_t y = static_cast<std::int32_t>(ylo); y <= static_cast<std::int32_t>(yhi); ++y) {
            const double cy = y + 0.5;
            // The part of the segment within `band` of the row's centre line, as a range of t.
            double t0 = 0.0, t1 = 1.0;
            if (d.y != 0) {
                const double ta = (cy - band - a.y) / d.y, tb = (cy + band - a.y) / d.y;
                t0 = std::max(0.0, std::min(ta, tb));
                t1 = std::min(1.0, std::max(ta, tb));
                if (t0 > t1) continue;
            } else if (std::fabs(a.y - cy) > band) {
                continue;
            }
            const double xa = a.x + t0 * d.x, xb = a.x + t1 * d.x;
            const double xlo = std::max(0.0, std::floor(std::min(xa, xb) - band));
            const double xhi = std::min(w - 1.0, std::ceil(std::max(xa, xb) + band));
            for (std::int32_t x = static_cast<std::int32_t>(xlo); x <= static_cast<std::int32_t>(xhi); ++x) {
                const Vec2 c{x + 0.5, cy};
                const double t = len2 > 0 ? std::clamp(dot(c - a, d) / len2, 0.0, 1.0) : 0.0;
                const Vec2 q = a + t * d - c;
                if (dot(q, q) <= reach * reach) mask[static_cast<std::size_t>(y) * w + x] = 1;
            }
        }
    }
    return mask;
}

// The quadtree's leaves, top-left first: the leaf of the largest SSE is split into four until
// there are count leaves or none is larger than min_cell.
std::vector<Cell> quadtree_leaves(const Sat& sat, std::int32_t w, std::int32_t h, std::size_t count,
                                  std::int32_t min_cell) {
    // Root cells: the largest power of two that still gives about count / 4 roots, so the
    // splitting has room to follow the error.
    const double area = static_cast<double>(w) * h;
    std::int32_t root = 1;
    while (root < std::max(w, h) && area / (4.0 * root * root) > static_cast<double>(count) / 4.0) root *= 2;
    std::priority_queue<Cell, std::vector<Cell>, CellOrder> open;
    std::vector<Cell> leaves;
    const auto add = [&](std::int32_t x, std::int32_t y, std::int32_t size) {
        if (x >= w || y >= h) return;
        const Cell c{sat.sse(x, y, std::min(w, x + size), std::min(h, y + size)), x, y, size};
        if (size >= 2 * min_cell) open.push(c);
        else leaves.push_back(c);
    };
    for (std::int32_t y = 0; y < h; y += root)
        for (std::int32_t x = 0; x < w; x += root) add(x, y, root);
    while (!open.empty() && open.size() + leaves.size() < count) {
        const Cell c = open.top();
        open.pop();
        if (c.sse <= 0) {  // nothing left to explain: keep it whole
            leaves.push_back(c);
            continue;
        }
        const std::int32_t half = c.size / 2;
        add(c.x, c.y, half);
        add(c.x + half, c.y, half);
        add(c.x, c.y + half, half);
        add(c.x + half, c.y + half, half);
    }
    while (!open.empty()) {
        leaves.push_back(open.top());
        open.pop();
    }
    std::sort(leaves.begin(), leaves.end(), [](const Cell& a, const Cell& b) {
        return a.y != b.y ? a.y < b.y : a.x < b.x;
    });
    return leaves;
}

// A leaf's point: its centre or, in a leaf of 4 pixels or more, the pixel of the largest gradient
// in the middle half of the cell: a point on the edge that makes the cell's error lets the
// merge's edges follow that edge. The middle half keeps points of neighbouring leaves at least a
// quarter cell apart.
Vec2 leaf_point(const Cell& c, const GraySamples& samples, std::int32_t w, std::int32_t h) {
    double cx = 0.5 * (c.x + std::min(w, c.x + c.size));
    double cy = 0.5 * (c.y + std::min(h, c.y + c.size));
    if (c.size >= 4 && c.sse > 0) {
        const auto value = [&](std::int32_t x, std::int32_t y) {
            return samples(std::clamp(x, 0, w - 1), std::clamp(y, 0, h - 1));
        };
        double best = 0.0;
        const std::int32_t q = c.size / 4;
        for (std::int32_t y = c.y + q; y < std::min(h, c.y + c.size - q); ++y) {
            for (std::int32_t x = c.x + q; x < std::min(w, c.x + c.size - q); ++x) {
                const double g = std::fabs(value(x + 1, y) - value(x - 1, y)) +
                                 std::fabs(value(x, y + 1) - value(x, y - 1));
                if (g > best) best = g, cx = x + 0.5, cy = y + 0.5;
            }
        }
    }
    return {cx, cy};
}

}  // namespace

Status error_steiner_points(const ImageView& gray, const Pslg& graph, std::size_t count,
                            const ErrorMeshOptions& options, std::vector<Vec2>& points) {
    points.clear();
    Status st = check_view(gray, Limits{}, "error densify: image");
    if (!st) return st;
    if (!(options.min_cell_px >= 0.5) || !std::isfinite(options.min_cell_px) ||
        !(options.graph_clearance_px >= 0) || !std::isfinite(options.graph_clearance_px))
        return Status::error(StatusCode::invalid_argument, "error densify: options out of range");
    const std::int32_t w = gray.width, h = gray.height;
    if (count == 0) return Status::success();
    count = std::min<std::size_t>(count, static_cast<std::size_t>(w) * h / 4 + 1);
    const GraySamples samples(gray);
    const Sat sat(samples, w, h, gray.type);
    const std::int32_t min_cell = static_cast<std::int32_t>(std::ceil(options.min_cell_px));
    const std::vector<Cell> leaves = quadtree_leaves(sat, w, h, count, min_cell);
    const std::vector<std::uint8_t> mask = graph_mask(graph, w, h, options.graph_clearance_px);
    const double clearance = options.graph_clearance_px;
    for (const Cell& c : leaves) {
        const Vec2 p = leaf_point(c, samples, w, h);
        // Within the clearance of the border or of G: left out (see the top of this file).
        if (p.x < clearance || p.y < clearance || p.x > w - clearance || p.y > h - clearance)
            continue;
        const std::int32_t px = std::min(w - 1, static_cast<std::int32_t>(p.x));
        const std::int32_t py = std::min(h - 1, static_cast<std::int32_t>(p.y));
        if (mask[static_cast<std::size_t>(py) * w + px]) continue;
        points.push_back(p);
    }
    return Status::success();
}

}  // namespace ccm
