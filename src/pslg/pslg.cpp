// pslg/pslg.cpp — segment refinement, CCM Algorithm 3 (Forsythe–Kurlin–Fitzgibbon; rules
// of docs/pslg.md#what-the-paper-says), redesigned as incremental insertion into a graph that only
// grows, so that the guarantees of ccm/pslg.hpp hold by construction.
//
// The reference runs its rules (border shortening, T-extension, L-extension, crossing split,
// clean-up) as separate all-pairs passes over a segment soup; a later pass can undo what an
// earlier one ensured (a split creates a small angle, a deletion uncovers a segment), and the
// pairs make it quadratic. Here G starts as the border rectangle and each input segment S
// (longest first) is inserted on its own:
//  1. Plans for S's two ends, tried in this order: T (extend S along its line, or cut a stub of
//     at most epsilon, to the nearest edge its ray meets, at an angle >= phi and >= delta/sin
//     from that edge's ends); L (a dangling end v of G such that both S's end and v reach the
//     intersection of their lines within epsilon, moving forward only, at a corner >= phi);
//     vertex (snap S's end onto a vertex within epsilon where S makes angles >= phi).
//  2. Reverse T: dangling ends of G whose forward ray meets S within epsilon at an angle >= phi
//     are extended onto S.
//  3. Along the planned S', every edge not involved in a plan either crosses S' cleanly (angle
//     >= phi, the crossing >= delta/sin(angle) from every end involved) and is split, or yields
//     the interval of S' within r of it, which is cut out (covered by that edge). Vertices
//     within delta cut out their neighbourhood too.
//  4. A plan whose end falls into a cut, or an event too close to one, is revoked and 3 redone;
//     each round revokes something, so this ends.
//  5. The pieces left are inserted; a piece short enough that all its points are within epsilon
//     of G anyway is dropped (no needless short edges).
// Every new vertex is then >= about delta from every edge not incident to it, which keeps later
// rounding harmless and triangles downstream large.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/pslg.hpp"
#include "pslg/pslg_internal.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ccm {

using namespace pslg_detail;

namespace {

Status check_inputs(std::size_t n, int width, int height, const PslgOptions& o) {
    if (width <= 0 || height <= 0)
        return Status::error(StatusCode::invalid_argument,
                             "image is " + std::to_string(width) + "x" + std::to_string(height) +
                                 ": width and height must be positive");
    if (width > o.limits.max_dimension || height > o.limits.max_dimension)
        return Status::error(StatusCode::limit_exceeded,
                             "image is " + std::to_string(width) + "x" + std::to_string(height) +
                                 ", above limits.max_dimension " + std::to_string(o.limits.max_dimension));
    if (static_cast<std::int64_t>(n) > o.limits.max_segments)
        return Status::error(StatusCode::limit_exceeded,
                             std::to_string(n) + " segments, above limits.max_segments " +
                                 std::to_string(o.limits.max_segments));
    if (!(o.min_distance_px > 0.0) || !std::isfinite(o.min_distance_px))
        return Status::error(StatusCode::invalid_argument, "min_distance_px must be finite and > 0");
    if (!(o.min_graph_angle_deg > 0.0 && o.min_graph_angle_deg <= 90.0))
        return Status::error(StatusCode::invalid_argument, "min_graph_angle_deg must be in (0, 90]");
    if (!(o.cut_fraction > 0.0 && o.cut_fraction < 1.0))
        return Status::error(StatusCode::invalid_argument, "cut_fraction must be in (0, 1)");
    if (!(o.vertex_clearance_px > 0.0 && o.vertex_clearance_px <= o.cut_fraction * o.min_distance_px))
        return Status::error(StatusCode::invalid_argument,
                             "vertex_clearance_px must be in (0, cut_fraction * min_distance_px]");
    if (!(o.min_segment_length_px >= 0.0) || !std::isfinite(o.min_segment_length_px))
        return Status::error(StatusCode::invalid_argument, "min_segment_length_px must be finite and >= 0");
    return Status::success();
}

}  // namespace

namespace pslg_detail {

bool clip_or_ignore(Vec2& a, Vec2& b, int width, int height, const PslgOptions& options) {
    if (!clip_to_box(a, b, width, height)) return false;
    return length(b - a) >= options.min_segment_length_px;
}

}  // namespace pslg_detail

namespace {

Status check_segment_ends(const std::vector<SegmentEnds>& segments) {
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const SegmentEnds& s = segments[i];
        if (!std::isfinite(s[0].x) || !std::isfinite(s[0].y) || !std::isfinite(s[1].x) || !std::isfinite(s[1].y))
            return Status::error(StatusCode::invalid_argument,
                                 "segment " + std::to_string(i) + " has a non-finite endpoint");
    }
    return Status::success();
}

struct ClippedSegment {
    Vec2 a, b;
    double len;
    std::uint32_t index;
};

// Clip, then order longest first (index tie-break): long segments are the reliable image
// structure, and short ones then attach to them rather than the other way round.
std::vector<ClippedSegment> clip_longest_first(const std::vector<SegmentEnds>& segments, int width, int height,
                                               const PslgOptions& options, PslgReport& report) {
    std::vector<ClippedSegment> items;
    items.reserve(segments.size());
    for (std::size_t i = 0; i < segments.size(); ++i) {
        Vec2 a = segments[i][0];
        Vec2 b = segments[i][1];
        if (!clip_or_ignore(a, b, width, height, options)) {
            ++report.ignored_segments;
            continue;
        }
        items.push_back({a, b, length(b - a), static_cast<std::uint32_t>(i)});
    }
    std::sort(items.begin(), items.end(), [](const ClippedSegment& x, const ClippedSegment& y) {
        if (x.len != y.len) return x.len > y.len;
        return x.index < y.index;
    });
    return items;
}

}  // namespace

// The steps: check, clip and order longest first, insert one by one within the work budget,
// output G, the distance report.
Status build_pslg_corner_frame(const std::vector<SegmentEnds>& segments, int width, int height,
                               const PslgOptions& options, Pslg& graph, PslgReport& report) {
    graph = Pslg{};
    report = PslgReport{};
    report.input_segments = segments.size();
    Status st = check_inputs(segments.size(), width, height, options);
    if (!st) return st;
    st = check_segment_ends(segments);
    if (!st) return st;
    const std::vector<ClippedSegment> items = clip_longest_first(segments, width, height, options, report);
    Inserter ins(width, height, options, items.size());
    const std::uint64_t budget =
        options.max_work > 0 ? options.max_work : 256u * (static_cast<std::uint64_t>(segments.size()) + 64u);
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (ins.work() > budget) {
            report.segments_skipped = items.size() - i;
            break;
        }
        ins.insert(items[i].a, items[i].b, report);
    }
    report.work = ins.work();
    ins.output(graph);

    if (options.report_distances) {
        std::size_t uncovered = 0;
        double worst = 0.0;
        segment_distances(graph, width, height, options, segments, report.max_distance_px, uncovered, worst);
        report.worst_distance_px = worst;
    }
    if (report.segments_skipped > 0)
        return Status::error(StatusCode::budget_exhausted,
                             "segment refinement: work budget of " + std::to_string(budget) +
                                 " exhausted; the " + std::to_string(report.segments_skipped) + " shortest of " +
                                 std::to_string(items.size()) + " segments were not inserted");
    return Status::success();
}

Status build_pslg(const std::vector<Segment>& segments, int width, int height, const PslgOptions& options,
                  Pslg& graph, PslgReport& report) {
    // LSD 1.6 puts the origin at the centre of pixel (0,0); ccm at its corner (core.hpp).
    std::vector<SegmentEnds> shifted(segments.size());
    for (std::size_t i = 0; i < segments.size(); ++i) {
        shifted[i][0] = {segments[i].a.x + 0.5, segments[i].a.y + 0.5};
        shifted[i][1] = {segments[i].b.x + 0.5, segments[i].b.y + 0.5};
    }
    return build_pslg_corner_frame(shifted, width, height, options, graph, report);
}

}  // namespace ccm
