// merge/merge_star.cpp — a step after Algorithm 4's merge passes (ccm's own addition, not in the
// authors' program; docs/merge.md#star-splits): re-partition the star of a free
// vertex of degree 3.
//
// Why: after greedy merging, a Steiner point inside a region typically ends as a "Y" where three
// convex faces meet, each with an angle below π there, so no merge of two of them can remove it.
// But the union P of the three faces, without the vertex, often splits into just two convex
// faces by one chord between two of its vertices (or is convex itself). Graph edges do not move,
// every new corner is checked (strictly convex by orient2d, angle ≥ the bound), so the
// guarantees stay; the face count drops by one (or two).
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "merge/merge_internal.hpp"

#include "ccm/predicates.hpp"

#include <algorithm>
#include <cmath>

namespace ccm::merge_detail {

// The steps (docs/merge.md#star-splits): P's boundary, a plan (P convex, or the best chord), the
// face-count limit, then the surgery.
bool Merger::try_split_star(std::uint32_t w) {
    if (degree_[w] != 3 || graph_vertex_[w]) return false;
    if (!collect_star_boundary(w)) return false;
    const std::vector<std::uint32_t>& B = scratch_out_;
    const std::vector<std::uint32_t>& P = scratch_a_;
    StarSplit plan;
    if (!plan_star_split(P, plan)) return false;
    // Never go below a target face count (a convex P would remove two faces at once).
    if (opt_.target_faces != 0 && faces_ - (plan.chord ? 1 : 2) < opt_.target_faces) return false;
    split_star(w, ring_move_, B, P, plan);
    return true;
}

bool Merger::collect_star_boundary(std::uint32_t w) {
    out_edges(w, ring_move_);
    const std::vector<std::uint32_t>& ring = ring_move_;
    if (ring.size() != 3) return false;
    for (std::uint32_t e : ring) {
        if (constrained_[e] || twin_[e] == kNoIndex) return false;  // free vertex, closed ring only
    }
    // P's boundary: every half-edge of the three faces except the spokes, in order. The face of
    // out-edge e runs w → head(e) → ... → origin(prev(e)) → w, and the next face in the rotation
    // starts with twin(prev(e)), out of origin(prev(e)).
    std::vector<std::uint32_t>& B = scratch_out_;
    B.clear();
    std::uint32_t e = ring[0];
    for (int k = 0; k < 3; ++k) {
        for (std::uint32_t x = next_[e]; x != prev_[e]; x = next_[x]) B.push_back(x);
        e = twin_[prev_[e]];
    }
    if (e != ring[0]) return false;
    const std::size_t n = B.size();
    if (n < 3 || n > 4096) return false;
    std::vector<std::uint32_t>& P = scratch_a_;
    P.clear();
    for (std::uint32_t x : B) P.push_back(origin_[x]);
    // A vertex repeated in P (two of the faces share more than their spokes) makes P not simple.
    std::vector<std::uint32_t>& sorted = scratch_b_;
    sorted = P;
    std::sort(sorted.begin(), sorted.end());
    return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

bool Merger::plan_star_split(const std::vector<std::uint32_t>& P, StarSplit& plan) {
    const std::size_t n = P.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (!(orient2d(pos_[P[(i + n - 1) % n]], pos_[P[i]], pos_[P[(i + 1) % n]]) > 0)) {
            if (plan.reflex_count == 3) return false;
            plan.reflex[plan.reflex_count++] = i;
        }
    }
    if (plan.reflex_count == 0) return polygon_convex(P);
    if (!find_star_chord(P, plan)) return false;
    // Both parts as a whole (the corners away from the chord are P's own, convex).
    std::vector<std::uint32_t>& part = scratch_b_;
    part.assign(P.begin() + static_cast<std::ptrdiff_t>(plan.i), P.begin() + static_cast<std::ptrdiff_t>(plan.j) + 1);
    if (!polygon_convex(part)) return false;
    part.assign(P.begin() + static_cast<std::ptrdiff_t>(plan.j), P.end());
    part.insert(part.end(), P.begin(), P.begin() + static_cast<std::ptrdiff_t>(plan.i) + 1);
    if (!polygon_convex(part)) return false;
    plan.chord = true;
    return true;
}

bool Merger::find_star_chord(const std::vector<std::uint32_t>& P, StarSplit& plan) const {
    const std::size_t n = P.size();
    const auto at = [&](std::size_t i) { return pos_[P[i % n]]; };
    // Chord (i, j), i < j: parts P[i..j] and P[j..i]. Both new corners at i and at j must be
    // strictly convex and keep the angle bound; the best chord maximises the smallest of the
    // four new angles (ties: the first found, so the choice is deterministic).
    double best = -1.0;
    const auto consider = [&](std::size_t i, std::size_t j) {
        if (j < i) std::swap(i, j);
        if (j - i < 2 || n - (j - i) < 2) return;
        for (int k = 0; k < plan.reflex_count; ++k) {
            if (plan.reflex[k] != i && plan.reflex[k] != j) return;  // a reflex corner left unresolved
        }
        const Vec2 pi = at(i), pj = at(j);
        const Vec2 pi_next = at(i + 1), pi_prev = at(i + n - 1);
        const Vec2 pj_next = at(j + 1), pj_prev = at(j + n - 1);
        if (!(orient2d(pj, pi, pi_next) > 0) || !(orient2d(pj_prev, pj, pi) > 0) || !(orient2d(pi, pj, pj_next) > 0) ||
            !(orient2d(pi_prev, pi, pj) > 0))
            return;
        const double m = std::min({corner_angle(pj, pi, pi_next), corner_angle(pj_prev, pj, pi),
                                   corner_angle(pi, pj, pj_next), corner_angle(pi_prev, pi, pj)});
        if (m < bound_rad_ - kAngleRoundoffRad || m <= best) return;
        best = m;
        plan.i = i;
        plan.j = j;
    };
    if (plan.reflex_count == 2) {
        consider(plan.reflex[0], plan.reflex[1]);
    } else if (plan.reflex_count == 1) {
        for (std::size_t j = 0; j < n; ++j) consider(plan.reflex[0], j);
    }
    return best >= 0;
}

void Merger::split_star(std::uint32_t w, const std::vector<std::uint32_t>& ring, const std::vector<std::uint32_t>& B,
                        const std::vector<std::uint32_t>& P, const StarSplit& plan) {
    const std::size_t n = B.size();
    // The six spoke half-edges die; two of them come back as the chord.
    std::uint32_t spokes[6];
    for (int k = 0; k < 3; ++k) {
        spokes[2 * k] = ring[k];
        spokes[2 * k + 1] = twin_[ring[k]];
    }
    for (std::uint32_t s : spokes) {
        set_alive(s, 0);
        const std::uint32_t x = origin_[s] == w ? origin_[twin_[s]] : origin_[s];
        if (origin_[s] != w) set_degree(x, degree_[x] - 1);
    }
    for (std::size_t i = 0; i < n; ++i) {
        set_next(B[i], B[(i + 1) % n]);
        set_prev(B[(i + 1) % n], B[i]);
        set_vert_edge(P[i], B[i]);
    }
    set_degree(w, 0);
    set_vert_edge(w, kNoIndex);
    if (!plan.chord) {
        faces_ -= 2;
        return;
    }
    const std::uint32_t c1 = spokes[0], c2 = spokes[1];  // c1: P[i]→P[j], c2: P[j]→P[i]
    origin_[c1] = P[plan.i];  // origin is not journaled: the chord is never rolled back
    origin_[c2] = P[plan.j];
    set_alive(c1, 1);
    set_alive(c2, 1);
    set_twin(c1, c2);
    set_twin(c2, c1);
    set_constrained(c1, 0);
    set_constrained(c2, 0);
    // Part 1: B[i] .. B[j-1], then c2. Part 2: B[j] .. B[i-1], then c1.
    set_next(B[plan.j - 1], c2);
    set_prev(c2, B[plan.j - 1]);
    set_next(c2, B[plan.i]);
    set_prev(B[plan.i], c2);
    set_next(B[(plan.i + n - 1) % n], c1);
    set_prev(c1, B[(plan.i + n - 1) % n]);
    set_next(c1, B[plan.j]);
    set_prev(B[plan.j], c1);
    set_degree(P[plan.i], degree_[P[plan.i]] + 1);
    set_degree(P[plan.j], degree_[P[plan.j]] + 1);
    faces_ -= 1;
}

void Merger::pass_stars() {
    for (std::uint32_t w = 0; w < pos_.size() && !target_reached(); ++w) {
        if (try_split_star(w)) ++stats.star_splits;
    }
}

}  // namespace ccm::merge_detail
