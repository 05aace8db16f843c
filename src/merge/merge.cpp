// merge/merge.cpp — the half-edge structure of the convex merge (paper Algorithm 4,
// docs/merge.md): building it from a TriMesh, its elementary
// operations (edge deletion, degree-2 vertex removal, journal rollback), the output as a
// PolygonMesh, and the public entry point merge_convex.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "merge/merge_internal.hpp"

#include "ccm/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace ccm::merge_detail {

// ---------------------------------------------------------------------------------------------
// Geometry helpers
// ---------------------------------------------------------------------------------------------

bool winds_once(const std::vector<Vec2>& pts) {
    // With every turn a strict left turn the direction of the edges rotates monotonically, by
    // 2π times the winding number in total; dy changes sign twice per turn of 2π. Comparisons of
    // coordinates are exact, so this test is too.
    const std::size_t n = pts.size();
    int first = 0;
    int last = 0;
    int changes = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double dy = pts[(i + 1) % n].y - pts[i].y;
        const int s = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
        if (s == 0) continue;
        if (first == 0) first = s;
        else if (s != last) ++changes;
        last = s;
    }
    if (first != 0 && last != first) ++changes;
    return changes == 2;
}

bool Merger::polygon_convex(const std::vector<std::uint32_t>& verts) const {
    const std::size_t n = verts.size();
    if (n < 3) return false;
    for (std::size_t i = 0; i < n; ++i) {
        if (orient2d(pos_[verts[(i + n - 1) % n]], pos_[verts[i]], pos_[verts[(i + 1) % n]]) <= 0)
            return false;
    }
    scratch_pts_.clear();
    for (std::uint32_t v : verts) scratch_pts_.push_back(pos_[v]);
    return winds_once(scratch_pts_);
}

// ---------------------------------------------------------------------------------------------
// Building
// ---------------------------------------------------------------------------------------------

namespace {

// The sizes fit 32-bit half-edge indices and every vertex is finite.
Status check_merge_mesh(const TriMesh& mesh) {
    const std::size_t nv = mesh.vertices.size();
    const std::size_t nt = mesh.triangles.size();
    if (nt == 0) return Status::error(StatusCode::invalid_argument, "merge: the mesh has no triangles");
    if (mesh.neighbours.size() != nt || mesh.constrained.size() != nt)
        return Status::error(StatusCode::invalid_argument,
                             "merge: neighbours/constrained arrays do not match the triangle count");
    if (nv >= kNoIndex || nt >= kNoIndex / 3)
        return Status::error(StatusCode::limit_exceeded, "merge: mesh too large for 32-bit indices");
    for (std::size_t i = 0; i < nv; ++i) {
        if (!std::isfinite(mesh.vertices[i].x) || !std::isfinite(mesh.vertices[i].y))
            return Status::error(StatusCode::invalid_argument,
                                 "merge: vertex " + std::to_string(i) + " is not finite");
    }
    return Status::success();
}

}  // namespace

// The steps: check the mesh, one face per triangle (three half-edges), twins across the
// neighbour links, twins and constrained flags symmetric, degrees, the graph's vertices.
Status Merger::build(const TriMesh& mesh) {
    const Status checked = check_merge_mesh(mesh);
    if (!checked) return checked;
    const Status faces = link_triangle_faces(mesh);
    if (!faces) return faces;
    const Status twins = link_twins(mesh);
    if (!twins) return twins;
    const Status symmetric = make_twins_symmetric();
    if (!symmetric) return symmetric;
    count_degrees(mesh.vertices.size());
    // Vertices of G (input or crossing vertices) without constrained edges are isolated points of
    // G (Algorithm 3 keeps short segments as points): pass 2 must not move them.
    const std::size_t nv = mesh.vertices.size();
    graph_vertex_.assign(nv, 0);
    if (mesh.kind.size() == nv) {
        for (std::size_t v = 0; v < nv; ++v)
            graph_vertex_[v] = mesh.kind[v] == VertexKind::input || mesh.kind[v] == VertexKind::crossing;
    }
    faces_ = mesh.triangles.size();
    stats.triangles = mesh.triangles.size();
    return Status::success();
}

Status Merger::link_triangle_faces(const TriMesh& mesh) {
    const std::size_t nv = mesh.vertices.size();
    const std::size_t nt = mesh.triangles.size();
    pos_ = mesh.vertices;
    const std::size_t nh = 3 * nt;
    origin_.assign(nh, 0);
    next_.assign(nh, 0);
    prev_.assign(nh, 0);
    twin_.assign(nh, kNoIndex);
    alive_.assign(nh, 1);
    constrained_.assign(nh, 0);
    stamp_.assign(nh, 0);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tri = mesh.triangles[t];
        for (int k = 0; k < 3; ++k) {
            if (tri[k] >= nv)
                return Status::error(StatusCode::invalid_argument,
                                     "merge: triangle " + std::to_string(t) + " has a bad vertex index");
        }
        if (!(orient2d(pos_[tri[0]], pos_[tri[1]], pos_[tri[2]]) > 0))
            return Status::error(StatusCode::invalid_argument,
                                 "merge: triangle " + std::to_string(t) + " is not positively oriented");
        for (std::uint32_t k = 0; k < 3; ++k) {
            const std::uint32_t h = static_cast<std::uint32_t>(3 * t) + k;
            origin_[h] = tri[k];
            next_[h] = static_cast<std::uint32_t>(3 * t) + (k + 1) % 3;
            prev_[h] = static_cast<std::uint32_t>(3 * t) + (k + 2) % 3;
        }
    }
    return Status::success();
}

Status Merger::link_twins(const TriMesh& mesh) {
    const std::size_t nt = mesh.triangles.size();
    for (std::size_t t = 0; t < nt; ++t) {
        for (std::uint32_t k = 0; k < 3; ++k) {
            const std::uint32_t h = static_cast<std::uint32_t>(3 * t) + k;
            const std::uint32_t opposite = (k + 2) % 3;  // half-edge k is the edge opposite vertex k+2
            const std::uint32_t nb = mesh.neighbours[t][opposite];
            const bool c = mesh.constrained[t][opposite];
            if (nb == kNoIndex) {
                constrained_[h] = 1;  // the domain boundary is always constrained
                continue;
            }
            if (nb >= nt)
                return Status::error(StatusCode::invalid_argument,
                                     "merge: triangle " + std::to_string(t) + " has a bad neighbour index");
            const std::uint32_t a = origin_[h];
            const std::uint32_t b = origin_[next_[h]];
            std::uint32_t found = kNoIndex;
            for (std::uint32_t j = 0; j < 3; ++j) {
                const std::uint32_t g = static_cast<std::uint32_t>(3 * nb) + j;
                if (origin_[g] == b && origin_[next_[g]] == a) found = g;
            }
            if (found == kNoIndex)
                return Status::error(StatusCode::invalid_argument,
                                     "merge: triangles " + std::to_string(t) + " and " +
                                         std::to_string(nb) + " are neighbours without a shared edge");
            twin_[h] = found;
            if (c) constrained_[h] = 1;
        }
    }
    return Status::success();
}

Status Merger::make_twins_symmetric() {
    // Constrained flags symmetric (either side marking the edge suffices); twins symmetric.
    for (std::uint32_t h = 0; h < twin_.size(); ++h) {
        const std::uint32_t g = twin_[h];
        if (g == kNoIndex) continue;
        if (twin_[g] != h)
            return Status::error(StatusCode::invalid_argument,
                                 "merge: asymmetric neighbours at triangle " + std::to_string(h / 3));
        if (constrained_[g]) constrained_[h] = 1;
    }
    return Status::success();
}

void Merger::count_degrees(std::size_t nv) {
    degree_.assign(nv, 0);
    vert_edge_.assign(nv, kNoIndex);
    for (std::uint32_t h = 0; h < origin_.size(); ++h) {
        if (vert_edge_[origin_[h]] == kNoIndex) vert_edge_[origin_[h]] = h;
        if (twin_[h] == kNoIndex || h < twin_[h]) {
            ++degree_[origin_[h]];
            ++degree_[head(h)];
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Traversal and queue
// ---------------------------------------------------------------------------------------------

void Merger::out_edges(std::uint32_t w, std::vector<std::uint32_t>& edges) const {
    edges.clear();
    const std::uint32_t e0 = vert_edge_[w];
    if (e0 == kNoIndex) return;
    // At a boundary vertex the ring is open: first back up (e -> next(twin(e))) to the out-edge
    // on the boundary, then collect in rotation order (e -> twin(prev(e))) to the other end.
    std::uint32_t start = e0;
    for (;;) {
        const std::uint32_t t = twin_[start];
        if (t == kNoIndex) break;
        start = next_[t];
        if (start == e0) break;  // closed ring: any start will do
    }
    std::uint32_t e = start;
    for (;;) {
        edges.push_back(e);
        const std::uint32_t t = twin_[prev_[e]];
        if (t == kNoIndex || t == start) break;
        e = t;
    }
}

void Merger::face_vertices(std::uint32_t h, std::vector<std::uint32_t>& verts) const {
    verts.clear();
    std::uint32_t e = h;
    do {
        verts.push_back(origin_[e]);
        e = next_[e];
    } while (e != h);
}

void Merger::push_edge(std::uint32_t h) {
    if (!mergeable_edge(h)) return;
    const std::uint32_t e = std::min(h, twin_[h]);
    const Vec2 d = pos_[origin_[e]] - pos_[head(e)];
    stamp_[e] = ++stamp_counter_;
    const QueueEntry entry{dot(d, d), e, stamp_[e]};
    if (filling_) base_.push_back(entry);
    else extra_.push(entry);
}

// A stable radix sort, kDigitBits of the key a pass, lowest digit first. The key is the complement
// of the squared length's bits: a squared length is a non-negative double (never NaN: the
// vertices are finite), and such doubles, their bits read as unsigned integers, order as the
// numbers do, so the complement orders longest first. Stable passes keep the entries' incoming
// order, increasing half-edges, among equal lengths. A pass in which every entry has the same
// digit (the high bits of the exponent, mostly) moves nothing and is skipped. Against std::sort
// with QueueOrder: aloe's merge 31.7 → 27.7 ms, graffiti's 9.0 → 8.1 (bench_pipeline, warm).
void sort_longest_first(std::vector<QueueEntry>& entries, std::vector<QueueEntry>& scratch) {
    constexpr int kDigitBits = 11;
    constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
    const std::size_t n = entries.size();
    if (n < 2) return;
    const auto key = [](const QueueEntry& e) {
        std::uint64_t bits;
        std::memcpy(&bits, &e.length2, sizeof bits);
        return ~bits;
    };
    scratch.resize(n);
    std::vector<std::uint32_t> count(kBuckets);
    for (int shift = 0; shift < 64; shift += kDigitBits) {
        std::fill(count.begin(), count.end(), 0u);
        for (const QueueEntry& e : entries) ++count[(key(e) >> shift) & (kBuckets - 1)];
        if (count[(key(entries[0]) >> shift) & (kBuckets - 1)] == n) continue;  // one digit for all
        std::uint32_t start = 0;
        for (std::uint32_t& c : count) {
            const std::uint32_t here = c;
            c = start;
            start += here;
        }
        for (const QueueEntry& e : entries) scratch[count[(key(e) >> shift) & (kBuckets - 1)]++] = e;
        entries.swap(scratch);
    }
}

void Merger::start_queue() {
    base_.clear();
    cursor_ = 0;
    while (!extra_.empty()) extra_.pop();
    filling_ = true;
    for (std::uint32_t h = 0; h < origin_.size(); ++h) {
        if (alive_[h] && twin_[h] != kNoIndex && h < twin_[h]) push_edge(h);
    }
    filling_ = false;
    sort_longest_first(base_, sort_scratch_);
}

QueueEntry Merger::queue_pop() {
    if (!extra_.empty() && (cursor_ == base_.size() || QueueOrder()(base_[cursor_], extra_.top()))) {
        const QueueEntry e = extra_.top();
        extra_.pop();
        return e;
    }
    return base_[cursor_++];
}

void Merger::push_face_edges(std::uint32_t h) {
    std::uint32_t e = h;
    do {
        push_edge(e);
        e = next_[e];
    } while (e != h);
}

void Merger::push_edges_around(std::uint32_t w) {
    out_edges(w, scratch_out_);
    const std::vector<std::uint32_t> around = scratch_out_;
    for (std::uint32_t e : around) push_face_edges(e);
}

// ---------------------------------------------------------------------------------------------
// Elementary operations
// ---------------------------------------------------------------------------------------------

void Merger::rollback() {
    for (std::size_t i = journal_.size(); i-- > 0;) {
        const JournalEntry& j = journal_[i];
        switch (j.field) {
            case Field::next: next_[j.index] = j.old_u32; break;
            case Field::prev: prev_[j.index] = j.old_u32; break;
            case Field::twin: twin_[j.index] = j.old_u32; break;
            case Field::alive: alive_[j.index] = static_cast<std::uint8_t>(j.old_u32); break;
            case Field::constrained: constrained_[j.index] = static_cast<std::uint8_t>(j.old_u32); break;
            case Field::degree: degree_[j.index] = j.old_u32; break;
            case Field::vert_edge: vert_edge_[j.index] = j.old_u32; break;
            case Field::pos: pos_[j.index] = j.old_pos; break;
        }
    }
    journal_.clear();
    journaling_ = false;
    faces_ = saved_faces_;
}

void Merger::delete_edge(std::uint32_t h) {
    const std::uint32_t g = twin_[h];
    const std::uint32_t u = origin_[h];
    const std::uint32_t v = origin_[g];
    const std::uint32_t ph = prev_[h], nh = next_[h], pg = prev_[g], ng = next_[g];
    set_next(ph, ng);
    set_prev(ng, ph);
    set_next(pg, nh);
    set_prev(nh, pg);
    set_alive(h, 0);
    set_alive(g, 0);
    set_degree(u, degree_[u] - 1);
    set_degree(v, degree_[v] - 1);
    set_vert_edge(u, ng);
    set_vert_edge(v, nh);
    --faces_;
}

void Merger::remove_vertex(std::uint32_t w, std::uint32_t x, std::uint32_t y) {
    // x: a→w and y: w→b in one face; their twins y2: b→w and x2: w→a in the other (if any).
    // x survives as a→b, y2 as b→a.
    const std::uint32_t x2 = twin_[x];
    const std::uint32_t y2 = twin_[y];
    const std::uint8_t c = (constrained_[x] || constrained_[y]) ? 1 : 0;
    if (record_cuts_)  // the error objective moves the triangle a-w-b's moments (merge_error.cpp)
        cuts_.push_back({x, y2, pos_[origin_[x]], pos_[w], pos_[origin_[next_[y]]]});
    set_next(x, next_[y]);
    set_prev(next_[y], x);
    set_alive(y, 0);
    set_constrained(x, c);
    if (y2 != kNoIndex) {
        set_next(y2, next_[x2]);
        set_prev(next_[x2], y2);
        set_alive(x2, 0);
        set_twin(y2, x);
        set_twin(x, y2);
        set_constrained(y2, c);
    } else {
        set_twin(x, kNoIndex);
    }
    set_degree(w, 0);
    set_vert_edge(w, kNoIndex);
    // Both killed half-edges start at w, so no other vertex loses its representative out-edge.
    created_.push_back(x);
}

// ---------------------------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------------------------

void Merger::output(PolygonMesh& out, MergeReport& report) const {
    out = PolygonMesh{};
    const std::size_t nv = pos_.size();
    std::vector<std::uint32_t> renumber(nv, kNoIndex);
    // Reserved at their number: grown by push_back they would hold up to twice it, to the run's end.
    out.vertices.reserve(static_cast<std::size_t>(nv - std::count(degree_.begin(), degree_.end(), 0)));
    for (std::size_t v = 0; v < nv; ++v) {
        if (degree_[v] == 0) continue;
        renumber[v] = static_cast<std::uint32_t>(out.vertices.size());
        out.vertices.push_back(pos_[v]);
    }
    std::vector<std::uint8_t> seen(origin_.size(), 0);
    std::vector<std::uint32_t> face;
    for (std::uint32_t h = 0; h < origin_.size(); ++h) {
        if (!alive_[h] || seen[h]) continue;
        face.clear();
        std::uint32_t e = h;
        do {
            seen[e] = 1;
            face.push_back(renumber[origin_[e]]);
            e = next_[e];
        } while (e != h);
        // Start each face at its smallest vertex index, so faces read the same way every time.
        std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
        out.faces.push_back(face);
    }
    for (std::uint32_t h = 0; h < origin_.size(); ++h) {
        if (!alive_[h] || !constrained_[h]) continue;
        if (twin_[h] != kNoIndex && twin_[h] < h) continue;
        std::uint32_t a = renumber[origin_[h]];
        std::uint32_t b = renumber[head(h)];
        if (a > b) std::swap(a, b);
        out.constrained_edges.emplace_back(a, b);
    }
    std::sort(out.constrained_edges.begin(), out.constrained_edges.end());
    report = stats;
    report.faces = out.faces.size();
    report.vertices = out.vertices.size();
    report.target_reached = opt_.target_faces != 0 && report.faces <= opt_.target_faces;
}

}  // namespace ccm::merge_detail

namespace ccm {

namespace merge_detail {

Status check_merge_options(const MergeOptions& options) {
    if (!std::isfinite(options.min_angle_deg) || options.min_angle_deg < 0 ||
        options.min_angle_deg >= 60.0)
        return Status::error(StatusCode::invalid_argument,
                             "merge: min_angle_deg must be in [0, 60), got " +
                                 std::to_string(options.min_angle_deg));
    if (!std::isfinite(options.perturb_distance_px) || options.perturb_distance_px < 0)
        return Status::error(StatusCode::invalid_argument,
                             "merge: perturb_distance_px must be finite and >= 0");
    if (std::isnan(options.max_cut_distance_px) || options.max_cut_distance_px < 0)
        return Status::error(StatusCode::invalid_argument,
                             "merge: max_cut_distance_px must be >= 0 (infinity allowed)");
    if (options.max_rounds < 0)
        return Status::error(StatusCode::invalid_argument, "merge: max_rounds must be >= 0");
    if (!std::isfinite(options.collinear_tolerance_px) || options.collinear_tolerance_px < 0)
        return Status::error(StatusCode::invalid_argument,
                             "merge: collinear_tolerance_px must be finite and >= 0");
    return Status::success();
}

}  // namespace merge_detail

Status merge_convex(const TriMesh& mesh, const MergeOptions& options, PolygonMesh& out,
                    MergeReport& report) {
    out = PolygonMesh{};
    report = MergeReport{};
    if (Status valid = merge_detail::check_merge_options(options); !valid) return valid;
    const double bound_rad = options.min_angle_deg * (kPi / 180.0);
    merge_detail::Merger merger(options, bound_rad);
    Status st = merger.build(mesh);
    if (!st) return st;
    merger.pass_merge();
    merger.stats.faces_after_merge = merger.faces();
    const bool perturb = options.perturb && options.perturb_distance_px > 0;
    if (perturb) merger.pass_perturb();
    for (int round = 0; options.split_stars && round < options.max_rounds; ++round) {
        const std::size_t before = merger.faces();
        merger.pass_stars();
        if (merger.faces() == before) break;
        merger.pass_merge();
        if (perturb) merger.pass_perturb();
    }
    merger.pass_straight();
    merger.output(out, report);
    return Status::success();
}

}  // namespace ccm
