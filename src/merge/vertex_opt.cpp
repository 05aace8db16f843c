// merge/vertex_opt.cpp — vertex optimisation of the error objective (ccm/error_mesh.hpp,
// docs/error-mesh.md#vertex-optimisation): after the cost-ordered merge, vertices move to lower
// the reconstruction error RE (Definition 1 of the CCM paper) with mean colours per face.
//
// A move of vertex w to p changes only the faces around w, and in each such face f (corner
// u-w-v, strictly convex before and after) exactly the triangle u-w-v becomes u-p-v: the rest of
// f is the polygon with w left out, the same before and after: f gains the signed quadrilateral
// u-p-v-w, i.e. the thin triangles the edges w-u and w-v sweep, each shared with the face across
// the edge. One exact rasterisation per edge at w (PolygonMoments) gives the new moments, and the
// change of RE is exact up to rounding. A line search per vertex (anywhere for a free vertex,
// along its line for a vertex between two collinear constrained edges: a Steiner point on G or a
// border vertex) along minus the derivative of RE, with halving steps and a bounded number of
// evaluations, and only at the vertices of largest predicted gain, accepts the first move that
// lowers RE and keeps every corner it changes strictly convex (exact orient2d) with its angle
// ≥ min(bound, its angle before). Faces stay positively oriented and convex, and the outline of
// w's star does not change, so the faces still tile the image: the winding numbers of the star's
// faces sum to that of its outline, each is 0 or 1, so none overlap. Constrained edges keep their
// line (sliding vertices stay on it), so G stays covered. Vertices are visited by predicted gain,
// ties by index: deterministic.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "merge/merge_internal.hpp"

#include "ccm/coverage.hpp"
#include "ccm/error_mesh.hpp"
#include "ccm/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ccm {
namespace {

// A vertex between two collinear constrained edges may slide along them when it is this close
// (pixels) to the chord of its two constrained neighbours: far below the validator's 1e-6 px, so a
// slide of a few pixels keeps the edges on G's line.
constexpr double kSlideCollinearPx = 1e-9;
// The first step is at most this (pixels) and a quarter of the shortest edge at the vertex; the
// search stops below the smallest step.
constexpr double kMaxStepPx = 2.0;
constexpr double kMinStepPx = 1.0 / 16.0;
// At most one vertex visit per this many pixels and sweep (see visiting_order).
constexpr double kPixelsPerVisit = 128.0;
// PolygonMoments holds 1 to 4 channels.
constexpr std::size_t kMaxChannels = 4;

enum class Mobility : std::uint8_t { fixed, free, slide };

struct Corner {
    std::uint32_t face, index;
};

class VertexOptimizer {
public:
    VertexOptimizer(PolygonMesh& mesh, PolygonMoments& moments, double bound_rad, double width,
                    double height, std::size_t max_evaluations, double fraction, int threads)
        : mesh_(mesh), moments_(moments), stride_(moments.stride()), bound_rad_(bound_rad),
          width_(width), height_(height), max_evaluations_(max_evaluations), fraction_(fraction) {
        index_corners();
        classify_vertices();
        gradient_.assign(mesh_.vertices.size(), Vec2{0.0, 0.0});
        gradient_known_.assign(mesh_.vertices.size(), 0);
        face_m_.assign(mesh_.faces.size() * stride_, 0.0);
        merge_detail::add_polygon_moments(moments_, mesh_.faces.size(), threads, face_m_.data(),
                                          [&](std::size_t f, std::vector<Vec2>& pts) {
                                              for (std::uint32_t v : mesh_.faces[f]) pts.push_back(mesh_.vertices[v]);
                                          });
    }

    /// One pass over the vertices in index order; returns the number of accepted moves. After
    /// the first pass only vertices next to a move of the pass before are visited (elsewhere
    /// nothing changed since their last, unsuccessful, search).
    std::size_t sweep() {
        std::size_t moves = 0;
        const std::size_t n = mesh_.vertices.size();
        std::vector<std::uint8_t> visit = first_sweep_ ? std::vector<std::uint8_t>(n, 1) : changed_;
        first_sweep_ = false;
        changed_.assign(n, 0);
        for (std::uint32_t w : visiting_order(visit)) {
            const std::size_t m = optimise_vertex(w);
            if (m == 0) continue;
            moves += m;
            changed_[w] = 1;
            for (std::uint32_t k = corner_start_[w]; k < corner_start_[w + 1]; ++k) {
                const auto& face = mesh_.faces[corners_[k].face];
                for (std::uint32_t x : face) changed_[x] = 1;  // their faces' colours changed
            }
        }
        return moves;
    }

    // The mobile vertices to visit, the share `fraction_` of them with the largest predicted
    // gain (|derivative| times the first step) first; ties by index.
    std::vector<std::uint32_t> visiting_order(const std::vector<std::uint8_t>& visit) {
        std::vector<std::pair<double, std::uint32_t>> ranked;
        for (std::uint32_t w = 0; w < mesh_.vertices.size(); ++w) {
            if (mobility_[w] == Mobility::fixed || !visit[w]) continue;
            Vec2 g = cached_gradient(w);
            if (mobility_[w] == Mobility::slide) g = dot(g, slide_dir_[w]) * slide_dir_[w];
            ranked.push_back({std::sqrt(dot(g, g)) * first_step(w), w});
        }
        std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
            return a.first != b.first ? a.first > b.first : a.second < b.second;
        });
        // The share of the vertices, and at most one per kPixelsPerVisit pixels: the search
        // then costs a bounded share of the stages that are linear in the pixels (LSD, coverage).
        const double cap = std::floor(width_ * height_ / kPixelsPerVisit);
        const std::size_t keep = static_cast<std::size_t>(
            std::min(std::ceil(fraction_ * static_cast<double>(ranked.size())), std::max(1.0, cap)));
        std::vector<std::uint32_t> order;
        for (std::size_t i = 0; i < std::min(keep, ranked.size()); ++i) order.push_back(ranked[i].second);
        return order;
    }

    double first_step(std::uint32_t w) const {
        double shortest = kMaxStepPx * 4;
        for (std::uint32_t k = corner_start_[w]; k < corner_start_[w + 1]; ++k) {
            const Corner c = corners_[k];
            const Vec2 u = at(c.face, c.index + mesh_.faces[c.face].size() - 1) - mesh_.vertices[w];
            shortest = std::min(shortest, std::sqrt(dot(u, u)));
        }
        return std::min(kMaxStepPx, 0.25 * shortest);
    }

    double max_move_px() const { return max_move_; }

private:
    void index_corners() {
        corner_start_.assign(mesh_.vertices.size() + 1, 0);
        for (const auto& f : mesh_.faces)
            for (std::uint32_t v : f) ++corner_start_[v + 1];
        for (std::size_t v = 0; v < mesh_.vertices.size(); ++v) corner_start_[v + 1] += corner_start_[v];
        corners_.resize(corner_start_.back());
        std::vector<std::uint32_t> fill(corner_start_.begin(), corner_start_.end() - 1);
        for (std::uint32_t f = 0; f < mesh_.faces.size(); ++f)
            for (std::uint32_t i = 0; i < mesh_.faces[f].size(); ++i)
                corners_[fill[mesh_.faces[f][i]]++] = {f, i};
    }

    // Free: no constrained edge and strictly inside the image. Slide: exactly two constrained
    // edges a-w, w-b with w on the chord a-b (up to kSlideCollinearPx). Otherwise fixed.
    void classify_vertices() {
        const std::size_t n = mesh_.vertices.size();
        std::vector<std::uint32_t> count(n, 0), other_a(n, 0), other_b(n, 0);
        const auto note = [&](std::uint32_t v, std::uint32_t o) {
            if (count[v] == 0) other_a[v] = o;
            else if (count[v] == 1) other_b[v] = o;
            ++count[v];
        };
        for (const auto& e : mesh_.constrained_edges) {
            if (e.first >= n || e.second >= n) continue;
            note(e.first, e.second);
            note(e.second, e.first);
        }
        mobility_.assign(n, Mobility::fixed);
        slide_dir_.assign(n, Vec2{0.0, 0.0});
        for (std::uint32_t w = 0; w < n; ++w) {
            const Vec2 p = mesh_.vertices[w];
            if (corner_start_[w + 1] == corner_start_[w]) continue;  // unused
            if (count[w] == 0) {
                if (p.x > 0 && p.y > 0 && p.x < width_ && p.y < height_) mobility_[w] = Mobility::free;
                continue;
            }
            if (count[w] != 2) continue;
            const Vec2 a = mesh_.vertices[other_a[w]], b = mesh_.vertices[other_b[w]];
            const Vec2 d = b - a;
            const double len = std::sqrt(dot(d, d));
            if (!(len > 0) || std::fabs(cross(d, p - a)) / len > kSlideCollinearPx) continue;
            if (!(dot(p - a, d) > 0 && dot(p - b, a - b) > 0)) continue;  // w between a and b
            mobility_[w] = Mobility::slide;
            // Exactly axis-parallel on an axis-parallel line (the image border): w stays on it.
            slide_dir_[w] = d.x == 0 ? Vec2{0.0, 1.0} : d.y == 0 ? Vec2{1.0, 0.0} : Vec2{d.x / len, d.y / len};
            slide_ends_.push_back({w, other_a[w], other_b[w]});
        }
        std::sort(slide_ends_.begin(), slide_ends_.end(),
                  [](const SlideEnds& x, const SlideEnds& y) { return x.w < y.w; });
    }

    double face_error(const double* m) const {
        if (!(m[0] > 0)) return 0.0;
        const std::size_t channels = (stride_ - 1) / 2;
        double e = 0.0;
        for (std::size_t c = 0; c < channels; ++c) e += m[1 + channels + c] - m[1 + c] * m[1 + c] / m[0];
        return e;
    }

    Vec2 at(std::uint32_t f, std::size_t i) const {
        const auto& face = mesh_.faces[f];
        return mesh_.vertices[face[i % face.size()]];
    }

    // The corners a move of w to p changes (at w and at its two neighbours in every face around
    // w) stay strictly convex with their angles ≥ min(bound, before), each face still winds once.
    bool corners_ok(std::uint32_t w, Vec2 p) {
        const Vec2 old = mesh_.vertices[w];
        for (std::uint32_t k = corner_start_[w]; k < corner_start_[w + 1]; ++k) {
            const Corner c = corners_[k];
            const std::size_t n = mesh_.faces[c.face].size();
            const Vec2 uu = at(c.face, c.index + n - 2), u = at(c.face, c.index + n - 1);
            const Vec2 v = at(c.face, c.index + 1), vv = at(c.face, c.index + 2);
            if (!(orient2d(u, p, v) > 0) || !(orient2d(uu, u, p) > 0) || !(orient2d(p, v, vv) > 0))
                return false;
            // min(bound, angle before) is at most the bound (also when the angle is NaN), so
            // a new angle that meets the bound passes without computing the old one.
            const auto kept = [&](Vec2 a, Vec2 b, Vec2 cc, Vec2 na, Vec2 nb, Vec2 nc) {
                const double now = corner_angle(na, nb, nc);
                return now >= bound_rad_ || now >= std::min(bound_rad_, corner_angle(a, b, cc));
            };
            if (!kept(u, old, v, u, p, v) || !kept(uu, u, old, uu, u, p) || !kept(old, v, vv, p, v, vv))
                return false;
            pts_.clear();
            for (std::uint32_t x : mesh_.faces[c.face]) pts_.push_back(x == w ? p : mesh_.vertices[x]);
            if (!merge_detail::winds_once(pts_)) return false;
        }
        return true;
    }

    bool inside_range(std::uint32_t w, Vec2 p) const {
        if (mobility_[w] == Mobility::free) return p.x > 0 && p.y > 0 && p.x < width_ && p.y < height_;
        const auto it = std::lower_bound(slide_ends_.begin(), slide_ends_.end(), w,
                                         [](const SlideEnds& s, std::uint32_t x) { return s.w < x; });
        const Vec2 a = mesh_.vertices[it->a], b = mesh_.vertices[it->b];
        return dot(p - a, b - a) > 0 && dot(p - b, a - b) > 0 && p.x >= 0 && p.y >= 0 &&
               p.x <= width_ && p.y <= height_;
    }

    // Signed moments of the triangle x-p-w (positive when positively oriented) into m.
    void swept_moments(Vec2 x, Vec2 p, Vec2 w, double* m) {
        std::fill(m, m + stride_, 0.0);
        const Vec2 t[3] = {x, p, w};
        moments_.add(t, 3, m);
        if (cross(p - x, w - x) < 0)  // the orientation add() took the absolute value of
            for (std::size_t s = 0; s < stride_; ++s) m[s] = -m[s];
    }

    // RE change of moving w to p, false when the move breaks a guarantee. Face f with corner
    // u-w-v gains the signed quadrilateral u-p-v-w = tri(u,p,w) + tri(w,p,v): the areas the
    // edges w-u and w-v sweep, each shared with the face on the other side of the edge, so one
    // thin triangle per edge at w.
    bool evaluate(std::uint32_t w, Vec2 p, double& delta) {
        if (!inside_range(w, p) || !corners_ok(w, p)) return false;
        const Vec2 pw = mesh_.vertices[w];
        swept_.clear();
        swept_m_.clear();
        const auto ensure = [&](std::uint32_t x) {
            if (swept_lookup(x) != nullptr) return;
            swept_.push_back(x);
            swept_m_.resize(swept_.size() * stride_);
            swept_moments(mesh_.vertices[x], p, pw, &swept_m_[(swept_.size() - 1) * stride_]);
        };
        for (std::uint32_t k = corner_start_[w]; k < corner_start_[w + 1]; ++k) {
            const Corner c = corners_[k];
            const auto& face = mesh_.faces[c.face];
            const std::size_t n = face.size();
            ensure(face[(c.index + n - 1) % n]);
            ensure(face[(c.index + 1) % n]);
        }
        delta = 0.0;
        moved_.resize(stride_);
        for (std::uint32_t k = corner_start_[w]; k < corner_start_[w + 1]; ++k) {
            const Corner c = corners_[k];
            const auto& face = mesh_.faces[c.face];
            const std::size_t n = face.size();
            const double* su = swept_lookup(face[(c.index + n - 1) % n]);
            const double* sv = swept_lookup(face[(c.index + 1) % n]);
            const double* f = &face_m_[c.face * stride_];
            for (std::size_t s = 0; s < stride_; ++s) moved_[s] = f[s] + su[s] - sv[s];
            delta += face_error(moved_.data()) - face_error(f);
        }
        return true;
    }

    // The derivative of RE at w from the image along the edges at w (Hadamard's formula: a
    // boundary point of face f moving by δ along the normal from f into its neighbour g changes
    // RE by ((I − c_f)² − (I − c_g)²)·δ per unit length; a point of edge w-x at t from x moves by
    // t·δw). Samples every half pixel at the nearest pixel; only a search direction.
    Vec2 gradient(std::uint32_t w) {
        Vec2 g{0.0, 0.0};
        const Vec2 pw = mesh_.vertices[w];
        const std::size_t channels = (stride_ - 1) / 2;
        for (std::uint32_t k = corner_start_[w]; k < corner_start_[w + 1]; ++k) {
            const Corner c = corners_[k];
            const auto& face = mesh_.faces[c.face];
            const std::size_t n = face.size();
            const std::uint32_t u = face[(c.index + n - 1) % n], v = face[(c.index + 1) % n];
            // Edge w-v, face f = c.face on the side of u; the face across is the one whose corner
            // at w has v as its previous vertex.
            const std::uint32_t other = face_across(w, v);
            if (other == kNoIndex) continue;  // a border edge sweeps nothing
            const Vec2 pv = mesh_.vertices[v], d = pv - pw;
            const double len = std::sqrt(dot(d, d));
            if (!(len > 0)) continue;
            Vec2 normal{-d.y / len, d.x / len};
            if (dot(normal, mesh_.vertices[u] - pw) > 0) normal = -1.0 * normal;  // f into g
            const double* mf = &face_m_[c.face * stride_];
            const double* mg = &face_m_[other * stride_];
            if (!(mf[0] > 0) || !(mg[0] > 0)) continue;
            double mean_f[kMaxChannels], mean_g[kMaxChannels];
            for (std::size_t ch = 0; ch < channels; ++ch) {
                mean_f[ch] = mf[1 + ch] / mf[0];
                mean_g[ch] = mg[1 + ch] / mg[0];
            }
            const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * len)));
            double sum = 0.0;
            for (int i = 0; i < steps; ++i) {
                const double t = (i + 0.5) / steps;  // from w (t = 0 moves fully) to v
                const Vec2 q = pw + t * d;
                const std::size_t pix = moments_pixel(q);
                double e = 0.0;
                for (std::size_t ch = 0; ch < channels; ++ch) {
                    const double i_v = moments_.sample(pix, static_cast<std::int32_t>(ch));
                    const double df = i_v - mean_f[ch], dg = i_v - mean_g[ch];
                    e += df * df - dg * dg;
                }
                sum += (1.0 - t) * e;
            }
            g = g + (sum * len / steps) * normal;
        }
        return g;
    }

    // gradient(w), computed again only when a move since the last time changed one of its
    // inputs: the positions of the vertices of the faces around w or those faces' moments. A
    // move of x changes exactly the faces around x, so apply_move forgets the gradients of their
    // vertices. The ranking computes every gradient first, and the search at w then starts from
    // the same one.
    Vec2 cached_gradient(std::uint32_t w) {
        if (!gradient_known_[w]) {
            gradient_[w] = gradient(w);
            gradient_known_[w] = 1;
        }
        return gradient_[w];
    }

    // The pixel holding q, clamped into the image. The conversion truncates rather than floors
    // (std::floor is a dozen instructions without SSE4.1, and this runs for every sample of every
    // gradient): the two agree for q >= 0, and any q < 0 clamps to 0 either way.
    std::size_t moments_pixel(Vec2 q) const {
        const std::int32_t x = std::clamp(static_cast<std::int32_t>(q.x), 0, static_cast<std::int32_t>(width_) - 1);
        const std::int32_t y = std::clamp(static_cast<std::int32_t>(q.y), 0, static_cast<std::int32_t>(height_) - 1);
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + x;
    }

    // The face with corner v→w→... ,i.e. the face on the other side of edge w→v; kNoIndex on
    // the border.
    std::uint32_t face_across(std::uint32_t w, std::uint32_t v) const {
        for (std::uint32_t k = corner_start_[w]; k < corner_start_[w + 1]; ++k) {
            const Corner c = corners_[k];
            const auto& face = mesh_.faces[c.face];
            if (face[(c.index + face.size() - 1) % face.size()] == v) return c.face;
        }
        return kNoIndex;
    }

    // The length of the shortest edge at w (at most 4 kMaxStepPx), measured again before every
    // step: a step is at most a quarter of it, so a move leaves every edge at w at least 3/4 of
    // its length, and steps below kMinStepPx are not tried, so no edge at w becomes shorter than
    // 3/16 px. (Measured once per vertex, four steps of a quarter could end within an ulp of a
    // neighbour: a face convex by exact orient2d, with an edge of 1e-14 px that any scaling of
    // the mesh, as a render at another size, rounds to a repeated vertex.)
    double shortest_edge_at(std::uint32_t w) const {
        double shortest = kMaxStepPx * 4;
        const Vec2 p = mesh_.vertices[w];
        for (std::uint32_t k = corner_start_[w]; k < corner_start_[w + 1]; ++k) {
            const Corner c = corners_[k];
            const std::size_t n = mesh_.faces[c.face].size();
            for (const Vec2 x : {at(c.face, c.index + n - 1), at(c.face, c.index + 1)})
                shortest = std::min(shortest, std::sqrt(dot(x - p, x - p)));
        }
        return shortest;
    }

    // Descent at w: along minus the derivative (projected on the line for a sliding vertex),
    // the longest of the halving steps that lowers RE exactly, repeated while the evaluations
    // last. Returns the number of moves.
    std::size_t optimise_vertex(std::uint32_t w) {
        double scale = 0.0;
        for (std::uint32_t k = corner_start_[w]; k < corner_start_[w + 1]; ++k)
            scale += face_m_[corners_[k].face * stride_ + stride_ - 1];
        const double noise = 1e-9 * scale;  // improvements below are rounding of the sums
        const Vec2 start = mesh_.vertices[w];
        std::size_t evaluations = 0, moves = 0;
        while (evaluations < max_evaluations_) {
            const double shortest = shortest_edge_at(w);  // again after every move
            Vec2 g = cached_gradient(w);
            if (mobility_[w] == Mobility::slide) g = dot(g, slide_dir_[w]) * slide_dir_[w];
            const double gl = std::sqrt(dot(g, g));
            if (!(gl > 0)) break;
            const Vec2 dir = (-1.0 / gl) * g;
            bool moved = false;
            for (double step = std::min(kMaxStepPx, 0.25 * shortest);
                 step >= kMinStepPx && evaluations < max_evaluations_; step *= 0.5) {
                ++evaluations;
                const Vec2 p = mesh_.vertices[w] + step * dir;
                double delta = 0.0;
                if (!evaluate(w, p, delta) || !(delta < -noise)) continue;
                apply_move(w, p);
                moved = true;
                ++moves;
                break;
            }
            if (!moved) break;
        }
        const Vec2 moved = mesh_.vertices[w] - start;
        max_move_ = std::max(max_move_, std::sqrt(dot(moved, moved)));
        return moves;
    }

    // Moves w to p and updates the moments of the faces around it from the swept triangles of
    // the last evaluate(w, p).
    void apply_move(std::uint32_t w, Vec2 p) {
        for (std::uint32_t k = corner_start_[w]; k < corner_start_[w + 1]; ++k) {
            const Corner c = corners_[k];
            const auto& face = mesh_.faces[c.face];
            const std::size_t n = face.size();
            const std::uint32_t u = face[(c.index + n - 1) % n], v = face[(c.index + 1) % n];
            const double* su = swept_lookup(u);
            const double* sv = swept_lookup(v);
            double* f = &face_m_[c.face * stride_];
            for (std::size_t s = 0; s < stride_; ++s) f[s] += su[s] - sv[s];
            for (std::uint32_t x : face) gradient_known_[x] = 0;
        }
        mesh_.vertices[w] = p;
    }

    const double* swept_lookup(std::uint32_t x) const {
        for (std::size_t i = 0; i < swept_.size(); ++i)
            if (swept_[i] == x) return &swept_m_[i * stride_];
        return nullptr;
    }

    struct SlideEnds {
        std::uint32_t w, a, b;
    };
    PolygonMesh& mesh_;
    PolygonMoments& moments_;
    std::size_t stride_;
    double bound_rad_, width_, height_;
    std::size_t max_evaluations_;
    double fraction_;
    double max_move_ = 0.0;
    bool first_sweep_ = true;
    std::vector<std::uint8_t> changed_;  // vertices of faces that a move of this sweep changed
    std::vector<std::uint32_t> corner_start_;
    std::vector<Corner> corners_;
    std::vector<Mobility> mobility_;
    std::vector<Vec2> slide_dir_;
    std::vector<SlideEnds> slide_ends_;
    std::vector<double> face_m_;  // moments per face, stride_ each
    std::vector<Vec2> gradient_;  // cached_gradient's values, valid where gradient_known_
    std::vector<std::uint8_t> gradient_known_;
    std::vector<std::uint32_t> swept_;  // neighbours of the vertex being moved
    std::vector<double> swept_m_, moved_;  // their swept triangles' signed moments
    std::vector<Vec2> pts_;
};

}  // namespace

Status optimize_vertices(PolygonMesh& mesh, PolygonMoments& moments, double width, double height,
                         double min_angle_deg, const ErrorMeshOptions& options,
                         VertexOptimizationReport& report) {
    report = VertexOptimizationReport{};
    if (moments.channels() == 0)
        return Status::error(StatusCode::invalid_argument, "vertex optimisation: no image moments");
    if (options.vertex_evaluations < 1 || !(options.vertex_fraction > 0 && options.vertex_fraction <= 1))
        return Status::error(StatusCode::invalid_argument, "vertex optimisation: effort options out of range");
    if (!(min_angle_deg >= 0) || !(min_angle_deg < 180))
        return Status::error(StatusCode::invalid_argument, "vertex optimisation: angle bound out of range");
    for (const auto& f : mesh.faces) {
        if (f.size() < 3) return Status::error(StatusCode::invalid_argument, "vertex optimisation: a face has < 3 vertices");
        for (std::uint32_t v : f)
            if (v >= mesh.vertices.size())
                return Status::error(StatusCode::invalid_argument, "vertex optimisation: bad vertex index");
    }
    if (options.threads < 1) return Status::error(StatusCode::invalid_argument, "vertex optimisation: threads must be >= 1");
    if (options.vertex_sweeps == 0 || mesh.faces.empty()) return Status::success();
    const double bound_rad = min_angle_deg * (3.14159265358979323846 / 180.0);
    VertexOptimizer opt(mesh, moments, bound_rad, width, height, options.vertex_evaluations, options.vertex_fraction,
                        options.threads);
    for (std::uint32_t s = 0; s < options.vertex_sweeps; ++s) {
        const std::size_t moves = opt.sweep();
        report.moves += moves;
        ++report.sweeps;
        if (moves == 0) break;
    }
    report.max_move_px = opt.max_move_px();
    return Status::success();
}

}  // namespace ccm
