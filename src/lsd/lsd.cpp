// lsd/lsd.cpp — LSD's driver (IPOL 2012 LSD paper, Algorithm 1 "LSD: line segment detector";
// docs/lsd.md#the-main-loop): validation of the inputs, the scaled image, and the loop over seeds
// in pseudo-order that grows, approximates, refines, improves and validates each candidate.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "lsd/lsd_internal.hpp"

#include "ccm/core.hpp"

#include <cmath>
#include <string>
#include <utility>

namespace ccm {

// ---------------------------------------------------------------------------------------------
// Workspace
// ---------------------------------------------------------------------------------------------

LsdWorkspace::LsdWorkspace() : buffers_(new Buffers) {}
LsdWorkspace::~LsdWorkspace() = default;
LsdWorkspace::LsdWorkspace(LsdWorkspace&&) noexcept = default;
LsdWorkspace& LsdWorkspace::operator=(LsdWorkspace&&) noexcept = default;

std::size_t LsdWorkspace::reserved_bytes() const {
    return buffers_ ? buffers_->reserved_bytes() : 0;
}

void LsdWorkspace::clear() {
    if (buffers_) *buffers_ = Buffers{};
}

namespace {
template <typename T, typename A>
std::size_t bytes_of(const std::vector<T, A>& v) {
    return v.capacity() * sizeof(T);
}
}  // namespace

std::size_t LsdWorkspace::Buffers::reserved_bytes() const {
    std::size_t total = bytes_of(src_row) + bytes_of(row_cache) + bytes_of(cache_tag) +
                        bytes_of(rows) + bytes_of(plan_x.index) + bytes_of(plan_x.weight) +
                        bytes_of(plan_x.first) + bytes_of(plan_y.index) + bytes_of(plan_y.weight) +
                        bytes_of(gray_image) + bytes_of(dir) + bytes_of(modgrad) + bytes_of(used) +
                        bytes_of(bin_of) + bytes_of(bin_start) + bytes_of(order) +
                        bytes_of(region) + bytes_of(log_gamma);
    for (const Image& im : gray_image) total += bytes_of(im.bytes);
    return total;
}

// ---------------------------------------------------------------------------------------------
// Detection
// ---------------------------------------------------------------------------------------------

namespace {

Status bad_option(const char* name, double value, const char* domain) {
    return Status::error(StatusCode::invalid_argument, std::string("lsd: option ") + name + " = " +
                                                           format_double(value) +
                                                           " is outside its domain " + domain);
}

Status check_options(const LsdOptions& o) {
    if (!std::isfinite(o.scale) || o.scale <= 0.0) return bad_option("scale", o.scale, "(0, inf)");
    if (!std::isfinite(o.sigma_scale) || o.sigma_scale <= 0.0)
        return bad_option("sigma_scale", o.sigma_scale, "(0, inf)");
    if (!std::isfinite(o.quant) || o.quant < 0.0) return bad_option("quant", o.quant, "[0, inf)");
    if (!std::isfinite(o.angle_tolerance_deg) || o.angle_tolerance_deg <= 0.0 ||
        o.angle_tolerance_deg >= 180.0)
        return bad_option("angle_tolerance_deg", o.angle_tolerance_deg, "(0, 180)");
    if (!std::isfinite(o.log_eps)) return bad_option("log_eps", o.log_eps, "(finite)");
    if (!std::isfinite(o.density_threshold) || o.density_threshold < 0.0 ||
        o.density_threshold > 1.0)
        return bad_option("density_threshold", o.density_threshold, "[0, 1]");
    if (o.n_bins <= 0) return bad_option("n_bins", o.n_bins, "[1, inf)");
    return Status::success();
}

}  // namespace

Status detect_segments(const ImageView& image, const LsdOptions& options,
                       std::vector<Segment>& segments) {
    LsdWorkspace workspace;
    return detect_segments(image, options, segments, workspace, nullptr);
}

Status detect_segments(const ImageView& image, const LsdOptions& o, std::vector<Segment>& segments,
                       LsdWorkspace& workspace, LsdRegionImage* region) {
    using namespace lsd;
    segments.clear();
    if (region) {
        region->width = region->height = 0;
        region->labels.clear();
    }
    Status st = check_view(image, o.limits, "image");
    if (!st.ok()) return st;
    st = check_options(o);
    if (!st.ok()) return st;

    // Size of the image LSD works on, checked before anything is allocated.
    const bool resample = o.scale != 1.0;
    const double dw = resample ? std::ceil(image.width * o.scale) : image.width;
    const double dh = resample ? std::ceil(image.height * o.scale) : image.height;
    // Pixels are indexed with 32 bits (the pseudo-order list): a cap of its own, whatever the
    // limits say.
    if (dw > o.limits.max_dimension || dh > o.limits.max_dimension ||
        dw * dh > static_cast<double>(o.limits.max_pixels) || dw * dh > 4294967295.0)
        return Status::error(StatusCode::limit_exceeded,
                             "lsd: the scaled image would be " + format_double(dw) + " x " +
                                 format_double(dh) + " pixels (scale " + format_double(o.scale) +
                                 "), more than the limits allow");
    const std::int32_t w = static_cast<std::int32_t>(dw);
    const std::int32_t h = static_cast<std::int32_t>(dh);
    if (resample) {
        // The sampling plan holds one kernel per output column and row; a huge sigma (a tiny
        // scale, or a huge sigma_scale) would make it larger than the image itself.
        const double sigma = o.scale < 1.0 ? o.sigma_scale / o.scale : o.sigma_scale;
        const double taps = 1.0 + 2.0 * std::ceil(sigma * std::sqrt(2.0 * 3.0 * std::log(10.0)));
        if (!(taps * (dw + dh) <= static_cast<double>(o.limits.max_pixels)) || taps > 1e9)
            return Status::error(StatusCode::limit_exceeded,
                                 "lsd: Gaussian kernel of " + format_double(taps) +
                                     " taps (sigma " + format_double(sigma) +
                                     "), more than the limits allow");
    }

    LsdWorkspace::Buffers& ws = workspace.buffers();
    ScaledRows rows;
    st = rows.init(image, o, w, h, ws);
    if (!st.ok()) return st;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    if (region) {
        region->width = w;
        region->height = h;
        region->labels.assign(n, 0);
    }
    if (w < 2 || h < 2) return Status::success();  // no 2x2 gradient anywhere

    const double prec = kPi * o.angle_tolerance_deg / 180.0;
    const double p = o.angle_tolerance_deg / 180.0;
    const double cos_prec = std::cos(prec);
    const double rho = o.quant / std::sin(prec);
    compute_gradient_and_order(rows, w, h, rho, o.n_bins, ws);

    // Number of tests: (w h)^(5/2) rectangles times 11 precisions (§2.6, §5.1), on the scaled
    // image (docs/lsd.md#number-of-tests). Regions smaller than min_reg_size cannot be meaningful
    // even if every pixel is aligned, so they are not approximated at all.
    const double log_nt =
        5.0 * (std::log10(static_cast<double>(w)) + std::log10(static_cast<double>(h))) / 2.0 +
        std::log10(11.0);
    const double min_reg_size =
        static_cast<double>(static_cast<long long>(-log_nt / std::log10(p)));

    Field f;
    f.dir = ws.dir.data();
    f.modgrad = ws.modgrad.data();
    f.used = ws.used.data();
    f.width = w;
    f.height = h;
    const std::size_t sw = static_cast<std::size_t>(w);
    constexpr std::size_t kPrefetchAhead = 12;

    const std::size_t n_order = ws.order.size();
    const std::uint32_t* order = ws.order.data();
    Region reg(ws.region);
    for (std::size_t oi = 0; oi < n_order; ++oi) {
        const std::uint32_t s = order[oi];
#if defined(__GNUC__)
        // Seeds come in gradient order, i.e. scattered over the image: fetch the data of a seed
        // a little ahead (its mark and the three rows region growing reads first).
        if (oi + kPrefetchAhead < n_order) {
            const std::size_t t = order[oi + kPrefetchAhead];
            __builtin_prefetch(f.used + t);
            __builtin_prefetch(f.dir + t);
            if (t >= sw) __builtin_prefetch(f.dir + (t - sw));
            if (t + sw < n) __builtin_prefetch(f.dir + (t + sw));
        }
#endif
        if (ws.used[s]) continue;
        const Pixel seed{static_cast<std::int32_t>(s % static_cast<std::uint32_t>(w)),
                         static_cast<std::int32_t>(s / static_cast<std::uint32_t>(w))};
        const Dir sum_dir = region_grow(f, seed, prec, cos_prec, reg);
        // Pixels of a rejected region stay used: they cannot seed again (docs/lsd.md#the-main-loop).
        if (static_cast<double>(reg.size()) < min_reg_size) continue;
        const double region_angle = std::atan2(sum_dir.s, sum_dir.c);
        Rect rect = region_to_rect(f, reg, region_angle, prec, p);
        if (!refine(f, reg, prec, p, o.density_threshold, rect)) continue;
        const double lnfa = rect_improve(f, rect, log_nt, o.log_eps, ws.log_gamma);
        if (!(lnfa > o.log_eps)) continue;

        if (static_cast<std::int64_t>(segments.size()) >= o.limits.max_segments)
            return Status::error(StatusCode::budget_exhausted,
                                 "lsd: stopped at " + std::to_string(segments.size()) +
                                     " segments (limits.max_segments)");
        // The gradient of pixel (x, y) sits at (x + 0.5, y + 0.5) of the scaled image.
        Segment seg;
        seg.a = {rect.x1 + 0.5, rect.y1 + 0.5};
        seg.b = {rect.x2 + 0.5, rect.y2 + 0.5};
        seg.width = rect.width;
        if (resample) {
            seg.a = {seg.a.x / o.scale, seg.a.y / o.scale};
            seg.b = {seg.b.x / o.scale, seg.b.y / o.scale};
            seg.width /= o.scale;
        }
        seg.p = rect.p;
        seg.log_nfa = lnfa;
        segments.push_back(seg);
        if (region) {
            const std::int32_t label = static_cast<std::int32_t>(segments.size());
            for (const Pixel& q : reg)
                region->labels[static_cast<std::size_t>(q.y) * static_cast<std::size_t>(w) +
                               static_cast<std::size_t>(q.x)] = label;
        }
    }
    return Status::success();
}

}  // namespace ccm
