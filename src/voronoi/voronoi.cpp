// voronoi/voronoi.cpp — the Voronoi superpixels of Duan & Lafarge (CVPR 2015; ccm/voronoi.hpp):
// segment consolidation (their Sec. 3), the face-count search over the centre spacing, and
// voronoi_partition, the composition of consolidation, centres (voronoi_centres.cpp) and the
// clipped diagram (voronoi_mesh.cpp). docs/voronoi.md explains the choices.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "voronoi/voronoi_internal.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace ccm {
namespace voronoi_detail {

Status check_options(const VoronoiOptions& o) {
    const auto bad = [](const std::string& what) {
        return Status::error(StatusCode::invalid_argument, "voronoi: " + what);
    };
    if (!(o.spacing_px > 0.0) || !std::isfinite(o.spacing_px)) return bad("spacing_px must be > 0");
    if (!(o.anchor_offset_px > 0.0) || !std::isfinite(o.anchor_offset_px)) return bad("anchor_offset_px must be > 0");
    if (!(o.anchor_spacing_ratio > 0.0) || !std::isfinite(o.anchor_spacing_ratio))
        return bad("anchor_spacing_ratio must be > 0");
    if (!(o.merge_angle_deg >= 0.0 && o.merge_angle_deg < 90.0)) return bad("merge_angle_deg must be in [0, 90)");
    if (!(o.merge_distance_px >= 0.0) || !std::isfinite(o.merge_distance_px)) return bad("merge_distance_px must be >= 0");
    if (!(o.min_segment_length_px >= 0.0)) return bad("min_segment_length_px must be >= 0");
    if (!(o.min_centre_distance_px > 0.0) || !std::isfinite(o.min_centre_distance_px))
        return bad("min_centre_distance_px must be > 0");
    if (!(o.vertex_merge_tolerance_px >= 0.0) || !std::isfinite(o.vertex_merge_tolerance_px))
        return bad("vertex_merge_tolerance_px must be >= 0");
    if (o.max_faces < 1) return bad("max_faces must be >= 1");
    if (o.max_search_steps < 0) return bad("max_search_steps must be >= 0");
    return Status::success();
}

}  // namespace voronoi_detail

namespace {

using voronoi_detail::place_centres;

double length_of(const Segment& s) {
    const Vec2 d = s.b - s.a;
    return std::sqrt(dot(d, d));
}

// Merges `other` into `keep` when they are nearly collinear and close (Sec. 3's consolidation):
// directions within max_angle, both ends of `other` within max_distance of keep's line, and
// their extents along that line overlapping or less than max_distance apart. `keep` then spans
// both, on its own line.
bool merge_into(Segment& keep, const Segment& other, double cos_max_angle, double max_distance) {
    const Vec2 d = keep.b - keep.a, e = other.b - other.a;
    const double ld = std::sqrt(dot(d, d)), le = std::sqrt(dot(e, e));
    if (!(ld > 0.0) || !(le > 0.0)) return false;
    if (std::fabs(dot(d, e)) < cos_max_angle * ld * le) return false;
    const Vec2 u{d.x / ld, d.y / ld};
    const auto offset = [&](Vec2 p) { return std::fabs(cross(u, p - keep.a)); };
    if (offset(other.a) > max_distance || offset(other.b) > max_distance) return false;
    const double t0 = dot(other.a - keep.a, u), t1 = dot(other.b - keep.a, u);
    const double lo = std::min(t0, t1), hi = std::max(t0, t1);
    if (lo > ld + max_distance || hi < -max_distance) return false;
    const double new_lo = std::min(0.0, lo), new_hi = std::max(ld, hi);
    const Vec2 a = keep.a;
    keep.a = a + new_lo * u;
    keep.b = a + new_hi * u;
    return true;
}

// Indices of `segments` by decreasing length, ties by index.
std::vector<std::size_t> longest_first(const std::vector<Segment>& segments) {
    std::vector<double> len(segments.size());
    for (std::size_t i = 0; i < segments.size(); ++i) len[i] = length_of(segments[i]);
    std::vector<std::size_t> order(segments.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return len[a] > len[b]; });
    return order;
}

std::size_t centre_count(const std::vector<Segment>& segs, const std::vector<double>& gradient, std::int32_t w,
                         std::int32_t h, double spacing, const VoronoiOptions& o, std::size_t max_free,
                         VoronoiReport& report) {
    std::vector<VoronoiCentre> centres;
    place_centres(segs, gradient, w, h, spacing, o, max_free, false, centres, report);
    ++report.search_steps;
    return centres.size();
}

// Leaves out the shortest segments when even one pair per segment exceeds the target.
void fit_segments_to_target(std::vector<Segment>& segs, const std::vector<double>& gradient, std::int32_t w,
                            std::int32_t h, double coarse, const VoronoiOptions& o, std::size_t target,
                            VoronoiReport& report) {
    VoronoiReport scratch = report;
    if (centre_count(segs, gradient, w, h, coarse, o, 0, scratch) <= target) {
        report.search_steps = scratch.search_steps;
        return;
    }
    std::size_t lo = 0, hi = segs.size();  // anchors(lo) <= target < anchors(hi)
    while (hi - lo > 1) {
        const std::size_t mid = lo + (hi - lo) / 2;
        const std::vector<Segment> part(segs.begin(), segs.begin() + static_cast<std::ptrdiff_t>(mid));
        if (centre_count(part, gradient, w, h, coarse, o, 0, scratch) <= target) lo = mid;
        else hi = mid;
    }
    report.search_steps = scratch.search_steps;
    report.budget_dropped_segments = segs.size() - lo;
    segs.resize(lo);
}

// The largest spacing (to the search's resolution) whose centre count is at least the target;
// the lattice is then thinned to hit it.
double spacing_for_target(const std::vector<Segment>& segs, const std::vector<double>& gradient, std::int32_t w,
                          std::int32_t h, double coarse, const VoronoiOptions& o, std::size_t target,
                          VoronoiReport& report) {
    const std::size_t none = static_cast<std::size_t>(-1);
    VoronoiReport scratch = report;
    double lo = std::max(0.5, 0.25 * std::sqrt(static_cast<double>(w) * h / static_cast<double>(target)));
    double hi = coarse;
    if (centre_count(segs, gradient, w, h, hi, o, none, scratch) >= target) lo = hi;
    else if (centre_count(segs, gradient, w, h, lo, o, none, scratch) >= target) {
        // To a relative 1e-6: finer spacings change nothing the thinning does not absorb.
        for (int step = 0; step < o.max_search_steps && hi > lo * (1.0 + 1e-6); ++step) {
            const double mid = std::sqrt(lo * hi);
            if (centre_count(segs, gradient, w, h, mid, o, none, scratch) >= target) lo = mid;
            else hi = mid;
        }
    }
    report.search_steps = scratch.search_steps;
    return lo;
}

}  // namespace

Status consolidate_segments(const std::vector<Segment>& segments, const VoronoiOptions& options,
                            std::vector<Segment>& out, VoronoiReport& report) {
    out.clear();
    Status st = voronoi_detail::check_options(options);
    if (!st) return st;
    report.input_segments = segments.size();
    report.short_segments = report.merged_segments = 0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const Segment& s = segments[i];
        if (!std::isfinite(s.a.x) || !std::isfinite(s.a.y) || !std::isfinite(s.b.x) || !std::isfinite(s.b.y))
            return Status::error(StatusCode::invalid_argument,
                                 "segment " + std::to_string(i) + " has a non-finite endpoint");
    }
    std::vector<Segment> work;
    for (std::size_t i : longest_first(segments)) {
        const double len = length_of(segments[i]);
        if (len > 0.0 && len >= options.min_segment_length_px) work.push_back(segments[i]);
        else ++report.short_segments;
    }
    // Longest first, each segment absorbs the later ones it meets, again while it grows.
    const double cos_max = std::cos(options.merge_angle_deg * kPi / 180.0);
    std::vector<bool> alive(work.size(), true);
    for (std::size_t i = 0; i < work.size(); ++i) {
        if (!alive[i]) continue;
        for (bool grew = true; grew;) {
            grew = false;
            for (std::size_t j = i + 1; j < work.size(); ++j) {
                if (alive[j] && merge_into(work[i], work[j], cos_max, options.merge_distance_px)) {
                    alive[j] = false;
                    ++report.merged_segments;
                    grew = true;
                }
            }
        }
    }
    std::vector<Segment> kept;
    for (std::size_t i = 0; i < work.size(); ++i) {
        if (alive[i]) kept.push_back(work[i]);
    }
    for (std::size_t i : longest_first(kept)) out.push_back(kept[i]);
    return Status::success();
}

Status place_voronoi_centres(const std::vector<Segment>& segments, const ImageView& gray,
                             std::int32_t width, std::int32_t height, double spacing_px,
                             const VoronoiOptions& options, std::vector<VoronoiCentre>& centres,
                             VoronoiReport& report) {
    centres.clear();
    Status st = voronoi_detail::check_options(options);
    if (!st) return st;
    if (width < 1 || height < 1)
        return Status::error(StatusCode::invalid_argument,
                             "image is " + std::to_string(width) + "x" + std::to_string(height));
    if (!(spacing_px > 0.0) || !std::isfinite(spacing_px))
        return Status::error(StatusCode::invalid_argument, "voronoi: the spacing must be > 0");
    if (!gray.empty() && (gray.width != width || gray.height != height))
        return Status::error(StatusCode::invalid_argument, "voronoi: the gray image is not width x height");
    const std::vector<double> gradient =
        options.avoid_edges ? voronoi_detail::gradient_magnitude(gray) : std::vector<double>{};
    place_centres(segments, gradient, width, height, spacing_px, options, static_cast<std::size_t>(-1), true,
                  centres, report);
    return Status::success();
}

Status voronoi_partition(const ImageView& image, const std::vector<Segment>& segments,
                         const VoronoiOptions& options, PolygonMesh& mesh, VoronoiResult& result) {
    mesh = PolygonMesh{};
    result = VoronoiResult{};
    VoronoiReport& report = result.report;
    Status st = check_view(image, options.limits, "image");
    if (!st) return st;
    if (static_cast<std::int64_t>(segments.size()) > options.limits.max_segments)
        return Status::error(StatusCode::limit_exceeded, "voronoi: " + std::to_string(segments.size()) +
                                                             " segments, more than the limit");
    st = consolidate_segments(segments, options, result.segments, report);
    if (!st) return st;
    const std::int32_t w = image.width, h = image.height;
    Image gray;
    ImageView gray_view = image;
    if (image.channels != 1) {
        st = to_gray(image, gray);
        if (!st) return Status::error(st.code, "voronoi: gray: " + st.message);
        gray_view = gray.view();
    }
    const std::vector<double> gradient =
        options.avoid_edges ? voronoi_detail::gradient_magnitude(gray_view) : std::vector<double>{};

    std::vector<Segment> segs = result.segments;
    double spacing = options.spacing_px;
    std::size_t max_free = static_cast<std::size_t>(-1);
    if (options.target_faces > 0) {
        const std::size_t cap =
            std::min<std::size_t>(options.max_faces, static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
        report.target_faces = std::min(options.target_faces, cap);
        report.target_clamped = options.target_faces > cap;
        const double coarse = 2.0 * std::max(w, h) + 2.0;  // one lattice point, one pair per segment
        fit_segments_to_target(segs, gradient, w, h, coarse, options, report.target_faces, report);
        spacing = spacing_for_target(segs, gradient, w, h, coarse, options, report.target_faces, report);
        VoronoiReport probe = report;
        const std::size_t all = centre_count(segs, gradient, w, h, spacing, options, max_free, probe);
        const std::size_t anchors = all - probe.free_centres;
        max_free = report.target_faces > anchors ? report.target_faces - anchors : 0;
        report.search_steps = probe.search_steps;
    }
    place_centres(segs, gradient, w, h, spacing, options, max_free, true, result.centres, report);
    result.segments = segs;

    std::vector<Vec2> positions(result.centres.size());
    for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = result.centres[i].position;
    st = voronoi_mesh(positions, w, h, options, mesh, report.merged_vertices);
    if (!st) return Status::error(st.code, "voronoi: " + st.message);
    report.faces = mesh.faces.size();
    return Status::success();
}

}  // namespace ccm
