// merge/merge_error.cpp — the error objective of the convex merge (ccm/error_mesh.hpp,
// docs/error-mesh.md): the half-edge merger of Algorithm 4 (paper §3, merge.cpp,
// merge_passes.cpp) with its edge order replaced by the increase of the reconstruction error RE
// (Definition 1) that removing the edge causes, cheapest first.
//
// Faces carry moments (Σa, Σa·I_c, Σa·I_c²) over the exact coverage. With mean colours, merging
// faces A and B raises RE by Ward's |A||B|/(|A|+|B|)·Σ_c (μ_A,c − μ_B,c)², which needs only the
// moments, so each merge costs O(face size · log n). Faces are tracked by a union-find over
// regions; every half-edge names the region it started in, and half-edges never change face in a
// merge or a vertex removal. A cut vertex (a free degree-2 vertex removed off its chord) moves the
// triangle it spans from one face to the other: its moments are computed exactly from its pixel
// areas and moved too. Perturbations move vertices by at most ε; their effect on the moments is
// left out while a pass runs (the order is then approximate) and recompute_regions() makes the
// moments exact again afterwards.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "merge/merge_internal.hpp"

#include "merge/error_trade_internal.hpp"

#include "ccm/coverage.hpp"
#include "ccm/error_mesh.hpp"
#include "ccm/image.hpp"
#include "ccm/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace ccm::merge_detail {

void Merger::init_error(std::vector<double> triangle_moments, PolygonMoments& raster) {
    error_mode_ = true;
    raster_ = &raster;
    channels_ = raster.channels();
    stride_ = raster.stride();
    const std::size_t nt = origin_.size() / 3;
    region_m_ = std::move(triangle_moments);
    region_parent_.resize(nt);
    for (std::uint32_t t = 0; t < nt; ++t) region_parent_[t] = t;
    hregion_.resize(origin_.size());
    for (std::uint32_t h = 0; h < origin_.size(); ++h) hregion_[h] = h / 3;
    scratch_m_.assign(stride_, 0.0);
    cost_queued_.assign(origin_.size(), 0);
    queued_cost_.assign(origin_.size(), 0.0);
}

std::uint32_t Merger::region_of(std::uint32_t h) {
    std::uint32_t r = hregion_[h];
    while (region_parent_[r] != r) {
        region_parent_[r] = region_parent_[region_parent_[r]];  // path halving
        r = region_parent_[r];
    }
    hregion_[h] = r;
    return r;
}

double Merger::merge_cost(std::uint32_t h, double* cost_nrms) {
    const std::uint32_t ra = region_of(h);
    const std::uint32_t rb = region_of(twin_[h]);
    const double* A = &region_m_[ra * stride_];
    const double* B = &region_m_[rb * stride_];
    const double na = A[0], nb = B[0];
    double cost = 0.0;
    if (na > 0 && nb > 0) {
        double d2 = 0.0;
        for (std::int32_t c = 0; c < channels_; ++c) {
            const double d = A[1 + c] / na - B[1 + c] / nb;
            d2 += d * d;
        }
        cost = na * nb / (na + nb) * d2;  // Ward: the exact increase of RE with mean colours
    }
    if (cost_nrms != nullptr) {
        const double n = (na + nb) * channels_;
        *cost_nrms = n > 0 ? 100.0 * std::sqrt(cost / n) / 255.0 : 0.0;
    }
    return cost;
}

void Merger::push_cost(std::uint32_t h) {
    if (!mergeable_edge(h)) return;
    const std::uint32_t e = std::min(h, twin_[h]);
    const double cost = merge_cost(e, nullptr);
    // A merge pushes many edges again at an unchanged cost (the faces of its cuts are pushed and
    // then the merged face, which holds them; the faces around a moved vertex). The entry
    // already queued then has the very key (cost, edge) the new one would have, so it stays the
    // valid one: the valid entries, and with them the order of the merges, are the same, the
    // heap only holds fewer stale entries.
    if (cost_queued_[e] && queued_cost_[e] == cost) return;
    stamp_[e] = ++stamp_counter_;
    cost_queued_[e] = 1;
    queued_cost_[e] = cost;
    cost_heap_.push_back({cost, e, stamp_[e]});
    std::push_heap(cost_heap_.begin(), cost_heap_.end(), CostOrder());
}

void Merger::push_cost_face(std::uint32_t h) {
    std::uint32_t e = h;
    do {
        push_cost(e);
        e = next_[e];
    } while (e != h);
}

void Merger::triangle_moments_exact(Vec2 a, Vec2 b, Vec2 c, double* m) {
    std::fill(m, m + stride_, 0.0);
    const Vec2 tri[3] = {a, b, c};
    raster_->add(tri, 3, m);
}

void Merger::apply_cuts() {
    // Each record is one removed vertex w between a and b; face A ran a→w→b. A left turn at w
    // means the triangle a-w-b was inside A and now belongs to B (and the other way round).
    for (const CutRecord& cut : cuts_) {
        if (cut.kept_b == kNoIndex) continue;  // the border: only rounding-sized kinks are cut
        const double o = orient2d(cut.a, cut.w, cut.b);
        if (o == 0) continue;
        triangle_moments_exact(cut.a, cut.w, cut.b, scratch_m_.data());
        const std::uint32_t ra = region_of(cut.kept_a);
        const std::uint32_t rb = region_of(cut.kept_b);
        const double sign = o > 0 ? 1.0 : -1.0;  // A loses (o > 0) or gains (o < 0) the triangle
        for (std::size_t k = 0; k < stride_; ++k) {
            region_m_[ra * stride_ + k] -= sign * scratch_m_[k];
            region_m_[rb * stride_ + k] += sign * scratch_m_[k];
        }
        push_cost_face(cut.kept_a);
        push_cost_face(cut.kept_b);
    }
    cuts_.clear();
}

std::size_t Merger::pass_cost(std::size_t target, bool perturb_pass, double max_cost_nrms,
                              std::size_t& refused_by_cost) {
    cost_heap_.clear();
    cost_queued_.assign(origin_.size(), 0);
    for (std::uint32_t h = 0; h < origin_.size(); ++h) {
        if (alive_[h] && twin_[h] != kNoIndex && h < twin_[h]) push_cost(h);
    }
    record_cuts_ = true;
    std::size_t merges = 0;
    while (!cost_heap_.empty() && (target == 0 || faces_ > target)) {
        std::pop_heap(cost_heap_.begin(), cost_heap_.end(), CostOrder());
        const CostEntry top = cost_heap_.back();
        cost_heap_.pop_back();
        if (stamp_[top.edge] == top.stamp) cost_queued_[top.edge] = 0;  // the valid entry left
        if (!alive_[top.edge] || stamp_[top.edge] != top.stamp) continue;
        if (target == 0) {
            double cost_nrms = 0.0;
            merge_cost(top.edge, &cost_nrms);
            if (cost_nrms > max_cost_nrms) {
                ++refused_by_cost;  // pushed again if one of its faces changes
                continue;
            }
        }
        const std::uint32_t ra = region_of(top.edge);
        const std::uint32_t rb = region_of(twin_[top.edge]);
        cuts_.clear();
        if (!try_merge(top.edge, perturb_pass)) {
            cuts_.clear();
            continue;
        }
        ++merges;
        account_success();
        // The union keeps the smaller region index as its root (deterministic).
        const std::uint32_t root = std::min(ra, rb), other = std::max(ra, rb);
        region_parent_[other] = root;
        for (std::size_t k = 0; k < stride_; ++k) region_m_[root * stride_ + k] += region_m_[other * stride_ + k];
        const std::uint32_t merged = merged_face_edge_;
        const std::vector<std::uint32_t> moved = moved_;
        apply_cuts();
        push_cost_face(merged);
        for (std::uint32_t w : moved) {  // faces around a moved vertex changed shape
            out_edges(w, scratch_out_);
            const std::vector<std::uint32_t> around = scratch_out_;
            for (std::uint32_t e : around) push_cost_face(e);
        }
    }
    record_cuts_ = false;
    cuts_.clear();
    return merges;
}

void Merger::snapshot(PolygonMesh& out, MergeReport& report) {
    // The final sweep of merge_convex (straight and free degree-2 vertices), with the moments of
    // cut triangles moved, so the merge can go on from here to a smaller count.
    record_cuts_ = true;
    pass_straight();
    record_cuts_ = false;
    apply_cuts();
    output(out, report);
}

void Merger::recompute_regions() {
    // One region per face, numbered in the order of the faces' first half-edges; exact moments of
    // each face from its polygon (O(perimeters) in all).
    std::vector<std::uint8_t> seen(origin_.size(), 0);
    std::uint32_t next_region = 0;
    region_m_.clear();
    region_parent_.clear();
    for (std::uint32_t h = 0; h < origin_.size(); ++h) {
        if (!alive_[h] || seen[h]) continue;
        scratch_pts_.clear();
        std::uint32_t e = h;
        do {
            seen[e] = 1;
            hregion_[e] = next_region;
            scratch_pts_.push_back(pos_[origin_[e]]);
            e = next_[e];
        } while (e != h);
        region_m_.resize(region_m_.size() + stride_, 0.0);
        raster_->add(scratch_pts_.data(), scratch_pts_.size(), &region_m_[next_region * stride_]);
        region_parent_.push_back(next_region);
        ++next_region;
    }
}

}  // namespace ccm::merge_detail

namespace ccm {
namespace {

Status check_error_options(const ErrorMeshOptions& o) {
    if (!(o.max_merge_cost >= 0) || std::isnan(o.max_merge_cost))
        return Status::error(StatusCode::invalid_argument, "error merge: max_merge_cost must be >= 0");
    if (!(o.triangles_per_face >= 0) || !std::isfinite(o.triangles_per_face) ||
        o.triangles_per_face > 1e3)
        return Status::error(StatusCode::invalid_argument,
                             "error merge: triangles_per_face must be in [0, 1000]");
    if (!(o.min_cell_px >= 0.5) || !std::isfinite(o.min_cell_px))
        return Status::error(StatusCode::invalid_argument, "error merge: min_cell_px must be >= 0.5");
    if (!(o.graph_clearance_px >= 0) || !std::isfinite(o.graph_clearance_px))
        return Status::error(StatusCode::invalid_argument,
                             "error merge: graph_clearance_px must be finite and >= 0");
    if (o.vertex_evaluations < 1)
        return Status::error(StatusCode::invalid_argument, "error merge: vertex_evaluations must be >= 1");
    if (!(o.vertex_fraction > 0 && o.vertex_fraction <= 1))
        return Status::error(StatusCode::invalid_argument, "error merge: vertex_fraction must be in (0, 1]");
    if (o.threads < 1) return Status::error(StatusCode::invalid_argument, "error merge: threads must be >= 1");
    return Status::success();
}

// The samples the cost is measured on, channels interleaved on the 0..255 scale: gray (channel 0
// of gray and gray+alpha) or RGB (the first three of RGB and RGBA).
Status cost_samples(const ImageView& image, std::vector<float>& pixels, std::int32_t& channels) {
    Image u8;
    Status st = to_u8(image, u8);
    if (!st) return st;
    channels = image.channels >= 3 ? 3 : 1;
    const ImageView v = u8.view();
    const std::size_t n = static_cast<std::size_t>(v.width) * static_cast<std::size_t>(v.height);
    pixels.resize(n * static_cast<std::size_t>(channels));
    for (std::int32_t y = 0; y < v.height; ++y) {
        const std::uint8_t* row = v.row(y);
        for (std::int32_t x = 0; x < v.width; ++x) {
            for (std::int32_t c = 0; c < channels; ++c)
                pixels[(static_cast<std::size_t>(y) * v.width + x) * channels + c] = row[x * v.channels + c];
        }
    }
    return Status::success();
}

// Σa, Σa·I_c, Σa·I_c² of every triangle, each rasterised exactly once, on `threads` threads.
void triangle_moments(const TriMesh& mesh, const PolygonMoments& raster, int threads,
                      std::vector<double>& moments) {
    moments.assign(mesh.triangles.size() * raster.stride(), 0.0);
    merge_detail::add_polygon_moments(raster, mesh.triangles.size(), threads, moments.data(),
                                      [&](std::size_t t, std::vector<Vec2>& pts) {
                                          for (std::uint32_t v : mesh.triangles[t]) pts.push_back(mesh.vertices[v]);
                                      });
}

// Vertex optimisation of one output mesh (the merger's own state is not touched, so the merge
// goes on to smaller counts from where it was).
Status improve_vertices(PolygonMesh& out, PolygonMoments& raster, const ImageView& image,
                        const MergeOptions& merge_options, const ErrorMeshOptions& options,
                        ErrorMergeReport& error_report) {
    VertexOptimizationReport vr;
    const Status st = optimize_vertices(out, raster, image.width, image.height,
                                        merge_options.min_angle_deg, options, vr);
    error_report.vertex_moves += vr.moves;
    return st;
}

// The state one error merge shares between its steps.
struct ErrorMergeRun {
    merge_detail::Merger& merger;
    PolygonMoments& raster;
    const ImageView& image;
    const MergeOptions& merge_options;
    const ErrorMeshOptions& options;
    bool perturb;
    ErrorMergeReport& report;
};

// The mesh must be consistent and lie inside the image its moments are measured on.
Status check_mesh_in_image(const TriMesh& mesh, const ImageView& image) {
    if (mesh.vertices.size() != mesh.kind.size() && !mesh.kind.empty())
        return Status::error(StatusCode::invalid_argument, "error merge: kind/vertices sizes differ");
    for (const Vec2& v : mesh.vertices) {
        if (!(v.x >= -1e-9 && v.y >= -1e-9 && v.x <= image.width + 1e-9 && v.y <= image.height + 1e-9))
            return Status::error(StatusCode::invalid_argument,
                                 "error merge: a mesh vertex lies outside the image");
    }
    return Status::success();
}

// Threshold mode: every merge whose cost is at most max_merge_cost, cheapest first.
Status merge_to_threshold(ErrorMergeRun& run, PolygonMesh& out, MergeReport& report) {
    merge_detail::Merger& merger = run.merger;
    ErrorMergeReport& error_report = run.report;
    merger.set_target(0);
    merger.stats.merges +=
        merger.pass_cost(0, false, run.options.max_merge_cost, error_report.refused_by_cost);
    merger.stats.faces_after_merge = merger.faces();
    if (run.perturb)
        merger.stats.perturb_merges +=
            merger.pass_cost(0, true, run.options.max_merge_cost, error_report.refused_by_cost);
    merger.snapshot(out, report);
    const Status st =
        improve_vertices(out, run.raster, run.image, run.merge_options, run.options, error_report);
    if (!st) return st;
    error_report.cost_merges = merger.stats.merges;
    error_report.perturbed_merges = merger.stats.perturb_merges;
    return Status::success();
}

// Merges down to target faces: cheapest merges first; stuck above the target, the paper's
// perturbations in cost order, then star splits.
void merge_down_to(ErrorMergeRun& run, std::size_t target, bool first) {
    merge_detail::Merger& merger = run.merger;
    const MergeOptions& merge_options = run.merge_options;
    std::size_t unused = 0;
    merger.set_target(target);
    merger.stats.merges += merger.pass_cost(target, run.perturb, 0.0, unused);
    if (first) merger.stats.faces_after_merge = merger.faces();
    if (merger.faces() > target && run.perturb)
        merger.stats.perturb_merges += merger.pass_cost(target, true, 0.0, unused);
    for (int round = 0; merger.faces() > target && merge_options.split_stars &&
                        round < merge_options.max_rounds;
         ++round) {
        const std::size_t before = merger.faces();
        merger.pass_stars();
        if (merger.faces() == before) break;
        merger.recompute_regions();
        merger.stats.merges += merger.pass_cost(target, false, 0.0, unused);
        if (run.perturb) merger.stats.perturb_merges += merger.pass_cost(target, true, 0.0, unused);
    }
    if (merger.faces() > target) run.report.stuck = true;
}

// One fixed-count output: the merger's faces, their vertices optimised, then the trades.
Status snapshot_count_output(ErrorMergeRun& run, PolygonMesh& out, MergeReport& report) {
    run.merger.snapshot(out, report);
    Status st =
        improve_vertices(out, run.raster, run.image, run.merge_options, run.options, run.report);
    if (!st) return st;
    if (run.options.trades) {
        std::size_t trades = 0;  // at most one per face (docs/error-mesh.md#fixed-count-trades)
        st = merge_detail::trade_merges_for_splits(out, run.raster, run.merge_options.min_angle_deg,
                                                   out.faces.size(), trades);
        if (!st) return st;
        run.report.trades += trades;
    }
    return Status::success();
}

// Fixed-count mode, largest count first: the merge goes down through every count once.
Status merge_to_counts(ErrorMergeRun& run, const std::vector<std::size_t>& counts,
                       std::vector<PolygonMesh>& outs, std::vector<MergeReport>& reports) {
    std::vector<std::size_t> order(counts.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return counts[x] > counts[y]; });
    outs.resize(counts.size());
    reports.resize(counts.size());
    bool first = true;
    for (std::size_t i : order) {
        merge_down_to(run, std::max<std::size_t>(counts[i], 1), first);
        first = false;
        const Status st = snapshot_count_output(run, outs[i], reports[i]);
        if (!st) return st;
    }
    const merge_detail::Merger& merger = run.merger;
    run.report.cost_merges = merger.stats.merges;
    run.report.perturbed_merges = merger.stats.perturb_merges;
    run.report.star_splits = merger.stats.star_splits;
    return Status::success();
}

}  // namespace

Status merge_by_error(const TriMesh& mesh, const ImageView& image, const MergeOptions& merge_options,
                      const ErrorMeshOptions& options, const std::vector<std::size_t>& counts,
                      std::vector<PolygonMesh>& outs, std::vector<MergeReport>& reports,
                      ErrorMergeReport& error_report) {
    outs.clear();
    reports.clear();
    const std::size_t added_points = error_report.added_points;  // the caller's densification
    error_report = ErrorMergeReport{};
    error_report.added_points = added_points;
    Status st = check_error_options(options);
    if (!st) return st;
    st = merge_detail::check_merge_options(merge_options);
    if (!st) return st;
    st = check_view(image, Limits{}, "error merge: image");
    if (!st) return st;
    std::vector<float> pixels;
    std::int32_t channels = 1;
    st = cost_samples(image, pixels, channels);
    if (!st) return st;
    const double bound_rad = merge_options.min_angle_deg * (kPi / 180.0);
    merge_detail::Merger merger(merge_options, bound_rad);
    st = merger.build(mesh);
    if (!st) return st;
    st = check_mesh_in_image(mesh, image);
    if (!st) return st;
    PolygonMoments raster;
    st = raster.reset(std::move(pixels), channels, image.width, image.height);
    if (!st) return st;
    std::vector<double> moments;
    triangle_moments(mesh, raster, options.threads, moments);
    merger.init_error(std::move(moments), raster);

    const bool perturb = merge_options.perturb && merge_options.perturb_distance_px > 0;
    ErrorMergeRun run{merger, raster, image, merge_options, options, perturb, error_report};
    if (!counts.empty()) return merge_to_counts(run, counts, outs, reports);
    outs.resize(1);
    reports.resize(1);
    return merge_to_threshold(run, outs[0], reports[0]);
}

}  // namespace ccm
