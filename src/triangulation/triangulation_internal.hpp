// triangulation/triangulation_internal.hpp — the triangle-based working structure shared by triangulate and refine:
// point location by walking, 1→3 insertion, edge split, Lawson flips (exact predicates only).
// Private to src/triangulation. Ghost triangles (one vertex = kGhost, "at infinity") close the convex hull
// while triangulating, as in the textbook incremental algorithm; refine works without them (the
// boundary is kNoIndex and always constrained).
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/predicates.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace ccm::mesh_detail {

/// The vertex at infinity of ghost triangles: a ghost (x, y, kGhost) sits on hull edge x→y, with
/// the exterior to the left of x→y (orient2d(x, y, p) > 0 for p beyond the edge).
inline constexpr std::uint32_t kGhost = 0xFFFFFFFEu;

inline int next3(int i) { return i == 2 ? 0 : i + 1; }
inline int prev3(int i) { return i == 0 ? 2 : i - 1; }

enum class LocateKind { in_triangle, on_edge, on_vertex, outside, blocked, failed };

struct Location {
    LocateKind kind = LocateKind::failed;
    std::uint32_t triangle = kNoIndex;  ///< the triangle (a ghost for `outside`)
    int edge = -1;                      ///< on_edge / blocked: the edge index in `triangle`
    std::uint32_t vertex = kNoIndex;    ///< on_vertex
};

struct Work {
    std::vector<Vec2> points;
    std::vector<std::array<std::uint32_t, 3>> tri;
    std::vector<std::array<std::uint32_t, 3>> nbr;
    std::vector<std::array<bool, 3>> con;
    std::vector<std::uint32_t> vertex_triangle;  ///< one triangle incident to each vertex
    std::uint32_t last = 0;                      ///< where the next walk starts (a real triangle)
    std::uint64_t rng = 0x2545F4914F6CDD1Dull;   ///< deterministic walk randomisation
    std::vector<std::uint32_t> flip_stack;       ///< triangles whose edge 0 (opposite the new vertex) to test

    bool is_ghost(std::uint32_t t) const {
        const auto& v = tri[t];
        return v[0] == kGhost || v[1] == kGhost || v[2] == kGhost;
    }
    int index_of(std::uint32_t t, std::uint32_t v) const {
        const auto& a = tri[t];
        return a[0] == v ? 0 : (a[1] == v ? 1 : (a[2] == v ? 2 : -1));
    }
    /// Index k in triangle s of the edge it shares with vertices (u, w): the vertex that is neither.
    int opposite_index(std::uint32_t s, std::uint32_t u, std::uint32_t w) const {
        for (int k = 0; k < 3; ++k)
            if (tri[s][k] != u && tri[s][k] != w) return k;
        return -1;
    }
    std::uint32_t next_random() {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        return static_cast<std::uint32_t>(rng >> 32);
    }

    /// Walk from `start` (a real triangle) to p. With `stop_at_constraints`, never crosses a
    /// constrained edge or the boundary: returns `blocked` with that edge instead.
    Location locate(Vec2 p, std::uint32_t start, bool stop_at_constraints);
    /// locate's fallback when the walk exceeds its step bound: every real triangle tested.
    Location locate_by_scan(Vec2 p) const;
    /// Inserts vertex v (already in `points`) inside triangle t (a ghost when outside the hull),
    /// then restores the (constrained) Delaunay property by flips.
    void insert_in_triangle(std::uint32_t t, std::uint32_t v);
    /// Inserts v on the edge opposite index i of t, splitting it (and its constraint mark).
    void split_edge(std::uint32_t t, int i, std::uint32_t v);
    /// Flips the edge opposite index i of t; t[i] stays at index 0 of both new triangles.
    void flip(std::uint32_t t, int i);
    /// Processes flip_stack for the newly inserted vertex v.
    void legalize(std::uint32_t v);
    /// True when the edge opposite index i of t should be flipped to be locally Delaunay.
    bool should_flip(std::uint32_t t, int i) const;
    /// Finds the triangle with directed edge u→w (u at index k, w at k+1); false if none.
    bool find_edge(std::uint32_t u, std::uint32_t w, std::uint32_t& t, int& k) const;
    /// The triangles around v, in order (starting anywhere); into `out`.
    void star(std::uint32_t v, std::vector<std::uint32_t>& out) const;
    /// Lawson: flips every non-locally-Delaunay unconstrained edge among `edges` (vertex pairs),
    /// re-examining the four edges around each flip, until none is left. Consumes `edges`.
    void restore_delaunay(std::vector<std::array<std::uint32_t, 2>>& edges);
    /// Sets the constraint mark of edge (t, i) on both sides.
    void set_constrained(std::uint32_t t, int i, bool value);

    void touch(std::uint32_t t) {
        for (int k = 0; k < 3; ++k)
            if (tri[t][k] != kGhost) vertex_triangle[tri[t][k]] = t;
    }
    std::uint32_t new_triangle() {
        tri.push_back({0, 0, 0});
        nbr.push_back({kNoIndex, kNoIndex, kNoIndex});
        con.push_back({false, false, false});
        return static_cast<std::uint32_t>(tri.size() - 1);
    }
    /// Points neighbour n's link for edge (u, w) at t (if n exists).
    void relink(std::uint32_t n, std::uint32_t u, std::uint32_t w, std::uint32_t t) {
        if (n == kNoIndex) return;
        const int k = opposite_index(n, u, w);
        if (k >= 0) nbr[n][k] = t;
    }
};

}  // namespace ccm::mesh_detail
