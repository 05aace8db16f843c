// triangulation/mesh_core.cpp — point location, insertion, edge split and Lawson flips on the shared
// triangle structure (triangulation_internal.hpp). Textbook incremental (constrained) Delaunay machinery
// (Lawson 1977; Guibas–Stolfi's ghost-triangle view of the hull); every decision is an exact
// orient2d / incircle sign (Shewchuk 1997).
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "triangulation/triangulation_internal.hpp"

namespace ccm::mesh_detail {

Location Work::locate(Vec2 p, std::uint32_t start, bool stop_at_constraints) {
    Location result;
    std::uint32_t t = start;
    // A visibility walk with a randomised edge order terminates with probability 1 (Devillers,
    // Pion, Teillaud 2002); the step bound and the scan below make it total regardless.
    const std::size_t max_steps = 4 * tri.size() + 64;
    for (std::size_t step = 0; step < max_steps; ++step) {
        const std::uint32_t r = next_random() % 3;
        int zeros = 0;
        int zero_edges[3] = {-1, -1, -1};
        bool moved = false;
        for (std::uint32_t j = 0; j < 3; ++j) {
            const int k = static_cast<int>((r + j) % 3);
            const std::uint32_t a = tri[t][next3(k)], b = tri[t][prev3(k)];
            const double o = orient2d(points[a], points[b], p);
            if (o < 0) {
                const std::uint32_t n = nbr[t][k];
                if (n == kNoIndex || (stop_at_constraints && con[t][k])) {
                    result.kind = LocateKind::blocked;
                    result.triangle = t;
                    result.edge = k;
                    return result;
                }
                if (is_ghost(n)) {
                    result.kind = LocateKind::outside;
                    result.triangle = n;
                    return result;
                }
                t = n;
                moved = true;
                break;
            }
            if (o == 0) zero_edges[zeros++] = k;
        }
        if (moved) continue;
        result.triangle = t;
        if (zeros == 0) {
            result.kind = LocateKind::in_triangle;
        } else if (zeros == 1) {
            result.kind = LocateKind::on_edge;
            result.edge = zero_edges[0];
        } else {
            result.kind = LocateKind::on_vertex;
            result.vertex = tri[t][3 - zero_edges[0] - zero_edges[1]];
        }
        return result;
    }
    return locate_by_scan(p);  // fallback, never seen in practice
}

Location Work::locate_by_scan(Vec2 p) const {
    Location result;
    for (std::uint32_t s = 0; s < tri.size(); ++s) {
        if (is_ghost(s)) continue;
        int zeros = 0, zero_edges[3] = {-1, -1, -1};
        bool inside = true;
        for (int k = 0; k < 3; ++k) {
            const double o = orient2d(points[tri[s][next3(k)]], points[tri[s][prev3(k)]], p);
            if (o < 0) {
                inside = false;
                break;
            }
            if (o == 0) zero_edges[zeros++] = k;
        }
        if (!inside) continue;
        result.triangle = s;
        result.kind = zeros == 0 ? LocateKind::in_triangle : (zeros == 1 ? LocateKind::on_edge : LocateKind::on_vertex);
        result.edge = zero_edges[0];
        if (zeros >= 2) result.vertex = tri[s][3 - zero_edges[0] - zero_edges[1]];
        return result;
    }
    result.kind = LocateKind::failed;
    return result;
}

void Work::insert_in_triangle(std::uint32_t t, std::uint32_t v) {
    const std::uint32_t a = tri[t][0], b = tri[t][1], c = tri[t][2];
    const std::uint32_t na = nbr[t][0], nb = nbr[t][1], nc = nbr[t][2];
    const bool ca = con[t][0], cb = con[t][1], cc = con[t][2];
    const std::uint32_t t1 = new_triangle();
    const std::uint32_t t2 = new_triangle();
    tri[t] = {v, a, b};
    nbr[t] = {nc, t1, t2};
    con[t] = {cc, false, false};
    tri[t1] = {v, b, c};
    nbr[t1] = {na, t2, t};
    con[t1] = {ca, false, false};
    tri[t2] = {v, c, a};
    nbr[t2] = {nb, t, t1};
    con[t2] = {cb, false, false};
    relink(na, b, c, t1);
    relink(nb, c, a, t2);
    touch(t);
    touch(t1);
    touch(t2);
    flip_stack.push_back(t);
    flip_stack.push_back(t1);
    flip_stack.push_back(t2);
    legalize(v);
}

void Work::split_edge(std::uint32_t t, int i, std::uint32_t v) {
    const std::uint32_t a = tri[t][i], b = tri[t][next3(i)], c = tri[t][prev3(i)];
    const std::uint32_t tb = nbr[t][next3(i)], tc = nbr[t][prev3(i)];
    const bool cb = con[t][next3(i)], cc = con[t][prev3(i)], c0 = con[t][i];
    const std::uint32_t u = nbr[t][i];
    const std::uint32_t t2 = new_triangle();
    if (u == kNoIndex) {
        tri[t] = {v, a, b};
        nbr[t] = {tc, kNoIndex, t2};
        con[t] = {cc, c0, false};
        tri[t2] = {v, c, a};
        nbr[t2] = {tb, t, kNoIndex};
        con[t2] = {cb, false, c0};
        relink(tb, c, a, t2);
        touch(t);
        touch(t2);
        flip_stack.push_back(t);
        flip_stack.push_back(t2);
        legalize(v);
        return;
    }
    const int k = opposite_index(u, b, c);
    const std::uint32_t d = tri[u][k];
    const std::uint32_t u_opp_c = nbr[u][next3(k)], u_opp_b = nbr[u][prev3(k)];
    const bool ucc = con[u][next3(k)], ucb = con[u][prev3(k)];
    const std::uint32_t u2 = new_triangle();
    tri[t] = {v, a, b};
    nbr[t] = {tc, u2, t2};
    con[t] = {cc, c0, false};
    tri[t2] = {v, c, a};
    nbr[t2] = {tb, t, u};
    con[t2] = {cb, false, c0};
    tri[u] = {v, d, c};
    nbr[u] = {u_opp_b, t2, u2};
    con[u] = {ucb, c0, false};
    tri[u2] = {v, b, d};
    nbr[u2] = {u_opp_c, u, t};
    con[u2] = {ucc, false, c0};
    relink(tb, c, a, t2);
    relink(u_opp_c, b, d, u2);
    touch(t);
    touch(t2);
    touch(u);
    touch(u2);
    flip_stack.push_back(t);
    flip_stack.push_back(t2);
    flip_stack.push_back(u);
    flip_stack.push_back(u2);
    legalize(v);
}

void Work::flip(std::uint32_t t, int i) {
    const std::uint32_t a = tri[t][i], b = tri[t][next3(i)], c = tri[t][prev3(i)];
    const std::uint32_t s = nbr[t][i];
    const int k = opposite_index(s, b, c);
    const std::uint32_t d = tri[s][k];
    const std::uint32_t tb = nbr[t][next3(i)], tc = nbr[t][prev3(i)];
    const bool tcb = con[t][next3(i)], tcc = con[t][prev3(i)];
    const std::uint32_t s_opp_c = nbr[s][next3(k)], s_opp_b = nbr[s][prev3(k)];
    const bool scc = con[s][next3(k)], scb = con[s][prev3(k)];
    tri[t] = {a, b, d};
    nbr[t] = {s_opp_c, s, tc};
    con[t] = {scc, false, tcc};
    tri[s] = {a, d, c};
    nbr[s] = {s_opp_b, tb, t};
    con[s] = {scb, tcb, false};
    relink(s_opp_c, b, d, t);
    relink(tb, c, a, s);
    touch(t);
    touch(s);
}

bool Work::should_flip(std::uint32_t t, int i) const {
    const std::uint32_t s = nbr[t][i];
    if (s == kNoIndex || con[t][i]) return false;
    const std::uint32_t p = tri[t][i], b = tri[t][next3(i)], c = tri[t][prev3(i)];
    if (p == kGhost) return false;
    if (is_ghost(s)) {
        if (b != kGhost && c != kGhost) return false;
        // The degenerate "circle" of a ghost triangle on hull edge x→y is the open half-plane
        // beyond it: p there means x→y stops being a hull edge.
        const int g = index_of(s, kGhost);
        const std::uint32_t x = tri[s][next3(g)], y = tri[s][prev3(g)];
        return orient2d(points[x], points[y], points[p]) > 0;
    }
    if (is_ghost(t)) return false;
    return incircle(points[tri[s][0]], points[tri[s][1]], points[tri[s][2]], points[p]) > 0;
}

void Work::legalize(std::uint32_t v) {
    while (!flip_stack.empty()) {
        const std::uint32_t t = flip_stack.back();
        flip_stack.pop_back();
        if (tri[t][0] != v) continue;
        if (!should_flip(t, 0)) continue;
        const std::uint32_t s = nbr[t][0];
        flip(t, 0);
        flip_stack.push_back(t);
        flip_stack.push_back(s);
    }
}

bool Work::find_edge(std::uint32_t u, std::uint32_t w, std::uint32_t& t_out, int& k_out) const {
    const std::uint32_t start = vertex_triangle[u];
    if (start == kNoIndex) return false;
    // Rotate one way (across the edge u→next) until back at the start or at the boundary, then
    // the other way from the start.
    for (int direction = 0; direction < 2; ++direction) {
        std::uint32_t t = start;
        std::size_t guard = 0;
        do {
            const int k = index_of(t, u);
            if (k < 0) return false;
            if (tri[t][next3(k)] == w) {
                t_out = t;
                k_out = k;
                return true;
            }
            t = direction == 0 ? nbr[t][prev3(k)] : nbr[t][next3(k)];
            if (++guard > tri.size()) return false;
        } while (t != kNoIndex && t != start);
        if (t == start) return false;
    }
    return false;
}

void Work::star(std::uint32_t v, std::vector<std::uint32_t>& out) const {
    out.clear();
    const std::uint32_t start = vertex_triangle[v];
    if (start == kNoIndex) return;
    std::uint32_t t = start;
    std::size_t guard = 0;
    do {
        out.push_back(t);
        const int k = index_of(t, v);
        if (k < 0) return;
        t = nbr[t][prev3(k)];
        if (++guard > tri.size()) return;
    } while (t != kNoIndex && t != start);
    if (t == start) return;
    t = start;
    for (;;) {
        const int k = index_of(t, v);
        if (k < 0) return;
        t = nbr[t][next3(k)];
        if (t == kNoIndex || t == start) return;
        out.push_back(t);
        if (++guard > tri.size()) return;
    }
}

void Work::restore_delaunay(std::vector<std::array<std::uint32_t, 2>>& edges) {
    // Terminates: each flip raises the triangulation in the lifted-paraboloid order.
    while (!edges.empty()) {
        const auto e = edges.back();
        edges.pop_back();
        std::uint32_t t;
        int k;
        if (!find_edge(e[0], e[1], t, k)) continue;
        const int i = prev3(k);
        if (!should_flip(t, i)) continue;
        const std::uint32_t p = tri[t][i], b = tri[t][next3(i)], c = tri[t][prev3(i)];
        const std::uint32_t s = nbr[t][i];
        const std::uint32_t d = tri[s][opposite_index(s, b, c)];
        flip(t, i);
        edges.push_back({p, b});
        edges.push_back({b, d});
        edges.push_back({d, c});
        edges.push_back({c, p});
    }
}

void Work::set_constrained(std::uint32_t t, int i, bool value) {
    con[t][i] = value;
    const std::uint32_t s = nbr[t][i];
    if (s == kNoIndex) return;
    const int k = opposite_index(s, tri[t][next3(i)], tri[t][prev3(i)]);
    if (k >= 0) con[s][k] = value;
}

}  // namespace ccm::mesh_detail
