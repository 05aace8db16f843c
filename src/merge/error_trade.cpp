// merge/error_trade.cpp — fixed-count trades of the error objective (ccm/error_mesh.hpp,
// docs/error-mesh.md#fixed-count-trades): at the target count, the cheapest merge of two adjacent
// faces is traded for the best split of another face along a chord, while that lowers the
// reconstruction error RE (Definition 1 of the CCM paper) with mean colours per face.
//
// Both sides of a trade are measured with the model the merge is ordered by (merge_error.cpp):
// with mean colours, merging faces A and B raises RE by Ward's |A||B|/(|A|+|B|)·|c_A − c_B|²,
// and splitting a face F into A and B lowers it by the same expression of its halves (it is
// SSE(F) − SSE(A) − SSE(B)). Every decision uses exact moments (PolygonMoments rasterisations):
// a trade is made only when the exact gain exceeds the exact cost, so RE falls with each one.
// The queues are ordered from cheaper moments first: every face starts with the moments of the
// pixels whose centres it contains (TradeRowSums, row prefix sums), a face's chords are ranked
// by those, and the exact moments of a face, of a merge's cost and of a chord's gain are computed
// only when its entry comes to the top of its queue (lazy re-scoring).
//
// Why the guarantees hold. A merge removes one unconstrained edge u-v shared by two strictly
// convex faces (two convex polygons share at most one edge); the merged corners at u and v are
// strict left turns by exact orient2d, and their angles are sums of two angles that each met the
// bound. A chord between two non-adjacent vertices of a strictly convex face lies inside it and
// leaves two strictly convex halves; the four corners it makes are checked by exact orient2d and
// against the angle bound as validate_convex_mesh computes angles. Vertices never move, G's
// edges are never removed and the faces still tile the image. Ties are broken by vertex indices:
// deterministic.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "merge/error_trade_internal.hpp"

#include "merge/merge_internal.hpp"

#include "ccm/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

namespace ccm::merge_detail {
namespace {

// A trade must lower RE by more than rounding: the split's gain has to exceed the merge's cost by
// this share of the two (the moments are sums over thousands of pixels).
constexpr double kTradeRelativeMargin = 1e-9;

// Ward's increase of RE (mean colours) when the regions with moments A and B are merged.
double ward(const double* A, const double* B, std::int32_t channels) {
    const double na = A[0], nb = B[0];
    if (!(na > 0 && nb > 0)) return 0.0;
    double d2 = 0.0;
    for (std::int32_t c = 0; c < channels; ++c) {
        const double d = A[1 + c] / na - B[1 + c] / nb;
        d2 += d * d;
    }
    return na * nb / (na + nb) * d2;
}

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | b;
}

struct TradeMerge {
    double cost;
    std::uint32_t a, b;          // face holding u→v, face holding v→u
    std::uint32_t ver_a, ver_b;  // their versions when scored
    std::uint32_t u, v;          // u < v
    bool exact;                  // scored from the exact moments of both faces
};
struct CheapestFirst {  // ties by the edge's vertex indices (a total order on distinct edges)
    bool operator()(const TradeMerge& x, const TradeMerge& y) const {
        if (x.cost != y.cost) return x.cost > y.cost;
        if (x.u != y.u) return x.u > y.u;
        return x.v > y.v;
    }
};

struct TradeSplit {
    double gain;
    std::uint32_t face, ver;
    std::uint32_t i, j;  // chord between positions i < j of the face's vertex list
    bool exact;          // `gain` is exact for chord i-j
    bool ranked;         // (when not exact) i-j is the best chord by centre-sampled moments and
                         // `gain` its sampled gain; neither: `gain` is the bound SSE(face)
};
struct LargestGainFirst {  // ties: exact, then ranked, then bounds, then by face index
    bool operator()(const TradeSplit& x, const TradeSplit& y) const {
        if (x.gain != y.gain) return x.gain < y.gain;
        if (x.exact != y.exact) return y.exact;
        if (x.ranked != y.ranked) return y.ranked;
        return x.face > y.face;
    }
};

// Approximate moments for ranking chords: the pixels whose centres lie in a convex polygon,
// each counted whole, summed per row from prefix sums (O(rows · vertices) per polygon, no
// rasterisation). Only the order of the chords of one face uses them; the chosen chord's gain
// is then measured exactly.
class TradeRowSums {
public:
    TradeRowSums(const PolygonMoments& moments, std::int32_t width, std::int32_t height)
        : moments_(moments), width_(width), height_(height) {}
    /// Adds the centre-sampled moments of the convex polygon pts[0..n-1] to m (stride of the
    /// moments: Σa, Σa·I_c, Σa·I_c²).
    void add(const Vec2* pts, std::size_t n, double* m) const {
        double ymin = pts[0].y, ymax = pts[0].y;
        for (std::size_t k = 1; k < n; ++k) ymin = std::min(ymin, pts[k].y), ymax = std::max(ymax, pts[k].y);
        const std::int32_t y0 = std::max<std::int32_t>(0, static_cast<std::int32_t>(std::floor(ymin)));
        const std::int32_t y1 = std::min<std::int32_t>(height_, static_cast<std::int32_t>(std::ceil(ymax)));
        for (std::int32_t y = y0; y < y1; ++y) {
            const double yc = y + 0.5;
            double xl = 1e300, xr = -1e300;
            for (std::size_t k = 0; k < n; ++k) {
                const Vec2 a = pts[k], b = pts[(k + 1) % n];
                if ((a.y <= yc) == (b.y <= yc)) continue;  // the edge does not cross the centre line
                const double x = a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y);
                xl = std::min(xl, x);
                xr = std::max(xr, x);
            }
            if (!(xr > xl)) continue;
            const std::int32_t x0 = std::max<std::int32_t>(0, static_cast<std::int32_t>(std::ceil(xl - 0.5)));
            const std::int32_t x1 = std::min<std::int32_t>(width_, static_cast<std::int32_t>(std::ceil(xr - 0.5)));
            if (x1 <= x0) continue;
            moments_.add_row_run(y, x0, x1, 1.0, m);
        }
    }

private:
    const PolygonMoments& moments_;  // its per-row prefix sums
    std::int32_t width_, height_;
};

class FaceTrader {
public:
    FaceTrader(PolygonMesh& mesh, PolygonMoments& moments, double min_angle_deg, std::int32_t width,
               std::int32_t height)
        : mesh_(mesh), moments_(moments), channels_(moments.channels()), stride_(moments.stride()),
          bound_deg_(min_angle_deg), faces_(mesh.faces), rows_(moments, width, height) {
        constrained_ = mesh.constrained_edges;
        for (auto& e : constrained_)
            if (e.first > e.second) std::swap(e.first, e.second);
        std::sort(constrained_.begin(), constrained_.end());
        alive_.assign(faces_.size(), 1);
        version_.assign(faces_.size(), 0);
        m_.assign(faces_.size() * stride_, 0.0);
        std::size_t corners = 0;
        for (const auto& face : faces_) corners += face.size();
        edge_face_.reserve(corners + 2 * faces_.size());  // room for the chords of the trades
        half_m_.assign(stride_, 0.0);
        other_m_.assign(stride_, 0.0);
        exact_.assign(faces_.size(), 0);
        for (std::uint32_t f = 0; f < faces_.size(); ++f) {
            approximate_moments(f);
            const auto& face = faces_[f];
            for (std::size_t k = 0; k < face.size(); ++k)
                edge_face_[edge_key(face[k], face[(k + 1) % face.size()])] = f;
        }
        for (std::uint32_t f = 0; f < faces_.size(); ++f) {
            push_merges_of(f, true);
            push_split_of(f);
        }
    }

    /// Trades while the best split gains more than the cheapest merge elsewhere costs.
    std::size_t run(std::size_t max_trades) {
        std::size_t trades = 0;
        while (trades < max_trades) {
            TradeMerge m;
            TradeSplit s;
            if (!cheapest_merge(m) || !best_split_above(m.cost, s)) break;
            if ((m.a == s.face || m.b == s.face) && !cheapest_merge_avoiding(s.face, m)) break;
            if (!(s.gain - m.cost > kTradeRelativeMargin * (s.gain + m.cost))) break;
            apply_merge(m);
            apply_split(s);
            ++trades;
        }
        return trades;
    }

    /// The surviving faces, in slot order (merged faces keep the slot of the face holding u→v,
    /// the second half of a split is appended), each starting at its smallest vertex index as
    /// the merge outputs them.
    void write_back() {
        mesh_.faces.clear();
        for (std::size_t f = 0; f < faces_.size(); ++f) {
            if (!alive_[f]) continue;
            auto& face = faces_[f];
            std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
            mesh_.faces.push_back(std::move(face));
        }
    }

private:
    // Faces start with centre-sampled moments (TradeRowSums), which only order the queues; the
    // exact ones (one rasterisation) are computed for the faces a decision is about.
    void approximate_moments(std::uint32_t f) {
        double* m = &m_[f * stride_];
        std::fill(m, m + stride_, 0.0);
        pts_.clear();
        for (std::uint32_t v : faces_[f]) pts_.push_back(mesh_.vertices[v]);
        rows_.add(pts_.data(), pts_.size(), m);
    }
    void ensure_exact(std::uint32_t f) {
        if (exact_[f]) return;
        face_moments(faces_[f], &m_[f * stride_]);
        exact_[f] = 1;
    }
    void face_moments(const std::vector<std::uint32_t>& face, double* m) {
        std::fill(m, m + stride_, 0.0);
        pts_.clear();
        for (std::uint32_t v : face) pts_.push_back(mesh_.vertices[v]);
        moments_.add(pts_.data(), pts_.size(), m);
    }
    bool constrained(std::uint32_t a, std::uint32_t b) const {
        return std::binary_search(constrained_.begin(), constrained_.end(),
                                  std::make_pair(std::min(a, b), std::max(a, b)));
    }
    Vec2 at(std::uint32_t v) const { return mesh_.vertices[v]; }
    /// Corner p-q-r of a new face: a strict left turn with an angle at least the bound, computed
    /// as validate_convex_mesh computes it.
    bool corner_ok(std::uint32_t p, std::uint32_t q, std::uint32_t r) const {
        return orient2d(at(p), at(q), at(r)) > 0 &&
               corner_angle(at(p), at(q), at(r)) * (180.0 / kPi) >= bound_deg_;
    }

    // --- merges -------------------------------------------------------------------------------
    /// The polygon of faces a (holding u→v) and b (holding v→u) without their edge u-v, when it
    /// is strictly convex; false otherwise.
    bool merged_polygon(std::uint32_t a, std::uint32_t b, std::uint32_t u, std::uint32_t v,
                        std::vector<std::uint32_t>& out) const {
        const auto& A = faces_[a];
        const auto& B = faces_[b];
        const std::size_t na = A.size(), nb = B.size();
        const std::size_t p = static_cast<std::size_t>(std::find(A.begin(), A.end(), u) - A.begin());
        const std::size_t q = static_cast<std::size_t>(std::find(B.begin(), B.end(), v) - B.begin());
        if (p == na || q == nb || A[(p + 1) % na] != v || B[(q + 1) % nb] != u) return false;
        out.clear();
        for (std::size_t k = 1; k <= na; ++k) out.push_back(A[(p + k) % na]);      // v ... u
        for (std::size_t k = 2; k < nb; ++k) out.push_back(B[(q + k) % nb]);       // after u ... before v
        // Only the corners at u and v change; the rest are corners of A or B.
        const std::size_t n = out.size();
        const std::size_t iu = na - 1;
        if (orient2d(at(out[iu - 1]), at(u), at(out[(iu + 1) % n])) <= 0) return false;
        if (orient2d(at(out[n - 1]), at(v), at(out[1])) <= 0) return false;
        pts_.clear();
        for (std::uint32_t w : out) pts_.push_back(at(w));
        return winds_once(pts_);
    }
    /// Queues the merges of face f with its neighbours across unconstrained edges; with `once`, only those of
    /// edges that f holds from the smaller to the larger vertex (each edge once over all faces).
    void push_merges_of(std::uint32_t f, bool once = false) {
        const auto& face = faces_[f];
        for (std::size_t k = 0; k < face.size(); ++k) {
            std::uint32_t u = face[k], v = face[(k + 1) % face.size()];
            if (constrained(u, v)) continue;
            const auto it = edge_face_.find(edge_key(v, u));
            if (it == edge_face_.end()) continue;  // the border
            std::uint32_t a = f, b = it->second;
            if (u > v) {
                if (once) continue;
                std::swap(u, v);
                std::swap(a, b);
            }
            merges_.push({ward(&m_[a * stride_], &m_[b * stride_], channels_), a, b, version_[a],
                          version_[b], u, v, exact_[a] && exact_[b]});
        }
    }
    bool current(const TradeMerge& m) const {
        return alive_[m.a] && alive_[m.b] && version_[m.a] == m.ver_a && version_[m.b] == m.ver_b;
    }
    /// The cheapest current admissible merge (left in the queue); false when there is none.
    /// Admissibility is checked here, not when queued: only the few merges that come to the top
    /// need the test (one that fails stays inadmissible until a face of it changes, which
    /// queues it again).
    /// A merge scored from approximate moments is scored again exactly when it comes to the top.
    bool cheapest_merge(TradeMerge& out) {
        while (!merges_.empty()) {
            out = merges_.top();
            if (current(out) && merged_polygon(out.a, out.b, out.u, out.v, merged_)) {
                if (out.exact) return true;
                merges_.pop();
                ensure_exact(out.a);
                ensure_exact(out.b);
                out.cost = ward(&m_[out.a * stride_], &m_[out.b * stride_], channels_);
                out.exact = true;
                merges_.push(out);
                continue;
            }
            merges_.pop();
        }
        return false;
    }
    /// The cheapest current merge not involving face f. Merges involving f are dropped: when the
    /// trade is made f changes (they become stale), when not the trades stop.
    bool cheapest_merge_avoiding(std::uint32_t f, TradeMerge& out) {
        while (cheapest_merge(out)) {
            if (out.a != f && out.b != f) return true;
            merges_.pop();
        }
        return false;
    }
    void apply_merge(const TradeMerge& m) {
        merged_polygon(m.a, m.b, m.u, m.v, merged_);
        edge_face_.erase(edge_key(m.u, m.v));
        edge_face_.erase(edge_key(m.v, m.u));
        const auto& B = faces_[m.b];
        for (std::size_t k = 0; k < B.size(); ++k) {
            const std::uint64_t key = edge_key(B[k], B[(k + 1) % B.size()]);
            const auto it = edge_face_.find(key);
            if (it != edge_face_.end()) it->second = m.a;
        }
        for (std::size_t k = 0; k < stride_; ++k) m_[m.a * stride_ + k] += m_[m.b * stride_ + k];
        faces_[m.a] = merged_;
        faces_[m.b].clear();
        alive_[m.b] = 0;
        ++version_[m.a];
        ++version_[m.b];
        push_merges_of(m.a);
        push_split_of(m.a);
    }

    // --- splits -------------------------------------------------------------------------------
    // A split's gain is at most the face's own SSE (both halves have SSE >= 0), so a face is
    // queued with its SSE as a bound and its chords are evaluated only when that bound comes to
    // the top (best first with lazy evaluation): faces whose error could not pay for the
    // cheapest merge are never rasterised again.
    double sse_bound(std::uint32_t f) const {
        const double* M = &m_[f * stride_];
        if (!(M[0] > 0)) return 0.0;
        double sse = 0.0, scale = 0.0;
        for (std::int32_t c = 0; c < channels_; ++c) {
            sse += M[1 + channels_ + c] - M[1 + c] * M[1 + c] / M[0];
            scale += M[1 + channels_ + c];
        }
        return sse + kTradeRelativeMargin * scale;  // rounding of the cancellation
    }
    void push_split_of(std::uint32_t f) {
        if (faces_[f].size() < 4) return;  // a triangle has no chord
        splits_.push({sse_bound(f), f, version_[f], 0, 0, false, false});
    }
    /// Whether the chord between positions i < j of face F keeps its four new corners valid.
    bool chord_ok(const std::vector<std::uint32_t>& F, std::size_t i, std::size_t j) const {
        const std::size_t n = F.size();
        if (j < i + 2 || (i == 0 && j == n - 1)) return false;  // adjacent vertices
        const std::uint32_t pi = F[(i + n - 1) % n], vi = F[i], ni = F[i + 1];
        const std::uint32_t pj = F[j - 1], vj = F[j], nj = F[(j + 1) % n];
        return corner_ok(vj, vi, ni) && corner_ok(pi, vi, vj) && corner_ok(pj, vj, vi) &&
               corner_ok(vi, vj, nj);
    }
    /// The best admissible chord of face f, ranked by centre-sampled moments (TradeRowSums),
    /// with its exact gain (one rasterisation of its shorter half; the other half is F minus
    /// it); gain 0 when there is none.
    TradeSplit evaluate_split(std::uint32_t f) {
        const auto& F = faces_[f];
        const std::size_t n = F.size();
        TradeSplit best{0.0, f, version_[f], 0, 0, false, true};
        pts_.clear();
        for (std::uint32_t v : F) pts_.push_back(at(v));
        approx_f_.assign(stride_, 0.0);
        rows_.add(pts_.data(), n, approx_f_.data());
        double best_rank = 0.0;
        for (std::size_t i = 0; i + 2 < n; ++i) {
            for (std::size_t j = i + 2; j < n; ++j) {
                if (!chord_ok(F, i, j)) continue;
                std::fill(half_m_.begin(), half_m_.end(), 0.0);
                rows_.add(pts_.data() + i, j - i + 1, half_m_.data());
                for (std::size_t k = 0; k < stride_; ++k) other_m_[k] = approx_f_[k] - half_m_[k];
                const double rank = ward(half_m_.data(), other_m_.data(), channels_);
                if (rank > best_rank) {
                    best_rank = rank;
                    best.i = static_cast<std::uint32_t>(i);
                    best.j = static_cast<std::uint32_t>(j);
                }
            }
        }
        best.gain = best_rank;  // measured exactly when it comes to the top
        best.exact = false;
        best.ranked = true;
        return best;
    }
    /// The exact gain of splitting face f along the chord between positions i < j.
    double exact_gain(std::uint32_t f, std::size_t i, std::size_t j) {
        ensure_exact(f);
        const auto& F = faces_[f];
        const std::size_t n = F.size();
        pts_.clear();
        if (2 * (j - i) <= n) {
            for (std::size_t k = i; k <= j; ++k) pts_.push_back(at(F[k]));
        } else {
            for (std::size_t k = j; k <= i + n; ++k) pts_.push_back(at(F[k % n]));
        }
        std::fill(half_m_.begin(), half_m_.end(), 0.0);
        moments_.add(pts_.data(), pts_.size(), half_m_.data());
        const double* M = &m_[f * stride_];
        for (std::size_t k = 0; k < stride_; ++k) other_m_[k] = M[k] - half_m_[k];
        return ward(half_m_.data(), other_m_.data(), channels_);
    }
    /// The best current split whose gain exceeds `threshold` (left in the queue); false when
    /// there is none.
    bool best_split_above(double threshold, TradeSplit& out) {
        while (!splits_.empty()) {
            out = splits_.top();
            if (!(out.gain > threshold)) return false;  // bounds too: nothing better below
            if (!alive_[out.face] || version_[out.face] != out.ver) {
                splits_.pop();
            } else if (!out.exact && !out.ranked) {
                splits_.pop();
                const TradeSplit ranked = evaluate_split(out.face);
                if (ranked.gain > 0) splits_.push(ranked);
            } else if (!out.exact) {
                splits_.pop();
                out.gain = exact_gain(out.face, out.i, out.j);
                out.exact = true;
                if (out.gain > 0) splits_.push(out);
            } else {
                return true;
            }
        }
        return false;
    }
    void apply_split(const TradeSplit& s) {
        const std::vector<std::uint32_t> F = faces_[s.face];
        std::vector<std::uint32_t> first(F.begin() + s.i, F.begin() + s.j + 1);  // F[i] ... F[j]
        std::vector<std::uint32_t> second(F.begin() + s.j, F.end());            // F[j] ... F[i]
        second.insert(second.end(), F.begin(), F.begin() + s.i + 1);
        const std::uint32_t g = static_cast<std::uint32_t>(faces_.size());
        for (std::size_t k = 0; k + 1 < second.size(); ++k) edge_face_[edge_key(second[k], second[k + 1])] = g;
        edge_face_[edge_key(F[s.j], F[s.i])] = s.face;
        edge_face_[edge_key(F[s.i], F[s.j])] = g;
        faces_[s.face] = std::move(first);
        faces_.push_back(std::move(second));
        alive_.push_back(1);
        exact_.push_back(1);
        exact_[s.face] = 1;
        version_.push_back(0);
        ++version_[s.face];
        m_.resize(m_.size() + stride_, 0.0);
        face_moments(faces_[s.face], &m_[s.face * stride_]);  // both exact: no drift over rounds
        face_moments(faces_[g], &m_[g * stride_]);
        for (std::uint32_t f : {s.face, g}) {
            push_merges_of(f);
            push_split_of(f);
        }
    }

    PolygonMesh& mesh_;
    PolygonMoments& moments_;
    std::int32_t channels_;
    std::size_t stride_;
    double bound_deg_;
    std::vector<std::vector<std::uint32_t>> faces_;
    std::vector<std::uint8_t> alive_;
    std::vector<std::uint32_t> version_;
    std::vector<std::uint8_t> exact_;  // m_ of the slot is exact (else centre-sampled)
    std::vector<double> m_;  // moments per face slot
    std::unordered_map<std::uint64_t, std::uint32_t> edge_face_;  // directed edge -> face slot
    std::vector<std::pair<std::uint32_t, std::uint32_t>> constrained_;  // (a < b), sorted
    std::priority_queue<TradeMerge, std::vector<TradeMerge>, CheapestFirst> merges_;
    std::priority_queue<TradeSplit, std::vector<TradeSplit>, LargestGainFirst> splits_;
    std::vector<double> half_m_, other_m_;
    std::vector<std::uint32_t> merged_;
    TradeRowSums rows_;
    std::vector<double> approx_f_;
    mutable std::vector<Vec2> pts_;
};

Status check_trade_input(const PolygonMesh& mesh, const PolygonMoments& moments) {
    if (moments.channels() == 0)
        return Status::error(StatusCode::invalid_argument, "trades: the moments have no image");
    for (const auto& face : mesh.faces) {
        if (face.size() < 3)
            return Status::error(StatusCode::invalid_argument, "trades: a face has fewer than 3 vertices");
        for (std::uint32_t v : face)
            if (v >= mesh.vertices.size())
                return Status::error(StatusCode::invalid_argument, "trades: a vertex index is out of range");
    }
    return Status::success();
}

}  // namespace

Status trade_merges_for_splits(PolygonMesh& mesh, PolygonMoments& moments, double min_angle_deg,
                               std::size_t max_trades, std::size_t& trades) {
    trades = 0;
    const Status st = check_trade_input(mesh, moments);
    if (!st) return st;
    if (max_trades == 0 || mesh.faces.size() < 2) return Status::success();
    // The faces tile [0, W] x [0, H], so the largest coordinates are the image's size.
    double width = 0.0, height = 0.0;
    for (const Vec2& v : mesh.vertices) width = std::max(width, v.x), height = std::max(height, v.y);
    FaceTrader trader(mesh, moments, min_angle_deg, static_cast<std::int32_t>(std::lround(width)),
                      static_cast<std::int32_t>(std::lround(height)));
    trades = trader.run(max_trades);
    trader.write_back();
    return Status::success();
}

}  // namespace ccm::merge_detail
