// lsd/lsd.cpp — LSD's driver (IPOL 2012 LSD paper, Algorithm 1 "LSD: line segment detector";
// docs/lsd.md#the-main-loop): validation of the inputs, the scaled image, and the loop over seeds
// in pseudo-order that grows, approximates, refines, improves and validates each candidate.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "lsd/lsd_internal.hpp"

#include "ccm/core.hpp"
#include "ccm/detail/parallel.hpp"

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace ccm {

// ---------------------------------------------------------------------------------------------
// Workspace
// ---------------------------------------------------------------------------------------------

LsdWorkspace::LsdWorkspace() : buffers_(new lsd::Buffers) {}
LsdWorkspace::~LsdWorkspace() = default;
LsdWorkspace::LsdWorkspace(LsdWorkspace&&) noexcept = default;
LsdWorkspace& LsdWorkspace::operator=(LsdWorkspace&&) noexcept = default;

std::size_t LsdWorkspace::reserved_bytes() const {
    return buffers_ ? buffers_->reserved_bytes() : 0;
}

std::size_t LsdWorkspace::peak_bytes() const { return buffers_ ? buffers_->peak : 0; }

void LsdWorkspace::clear() {
    if (buffers_) *buffers_ = lsd::Buffers{};
}

namespace {
template <typename T, typename A>
std::size_t bytes_of(const std::vector<T, A>& v) {
    return v.capacity() * sizeof(T);
}
}  // namespace

std::size_t lsd::Buffers::reserved_bytes() const {
    std::size_t total = bytes_of(row_caches) + bytes_of(plan_x.index) + bytes_of(plan_x.weight) +
                        bytes_of(plan_x.first) + bytes_of(plan_y.index) + bytes_of(plan_y.weight) +
                        bytes_of(plan_y.first) + bytes_of(gray_image) + bytes_of(image) + bytes_of(used) +
                        bytes_of(color_dir) + bytes_of(color_norm) +
                        bytes_of(bucket_start) + bytes_of(order) + bytes_of(seed_runs) +
                        bytes_of(region) +
                        bytes_of(log_gamma);
    for (const Image& im : gray_image) total += bytes_of(im.bytes);
    for (const RowCache& c : row_caches)
        total += bytes_of(c.src_row) + bytes_of(c.rows) + bytes_of(c.tag) + bytes_of(c.tap_rows);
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
    if (o.threads < 1) return bad_option("threads", o.threads, "[1, inf)");
    return Status::success();
}

// The size of the image LSD works on (ceil(size * scale) when resampling), checked against the
// limits before anything is allocated, with the Gaussian kernel the sub-sampling would need.
Status check_scaled_size(const ImageView& image, const LsdOptions& o, std::int32_t& w, std::int32_t& h) {
    const bool resample = o.scale != 1.0;
    const double dw = resample ? std::ceil(image.width * o.scale) : image.width;
    const double dh = resample ? std::ceil(image.height * o.scale) : image.height;
    // The seed list counts its entries with 32 bits (SeedRun): a cap of its own, whatever the
    // limits say.
    if (dw > o.limits.max_dimension || dh > o.limits.max_dimension ||
        dw * dh > static_cast<double>(o.limits.max_pixels) || dw * dh > 4294967295.0)
        return Status::error(StatusCode::limit_exceeded,
                             "lsd: the scaled image would be " + format_double(dw) + " x " +
                                 format_double(dh) + " pixels (scale " + format_double(o.scale) +
                                 "), more than the limits allow");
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
    w = static_cast<std::int32_t>(dw);
    h = static_cast<std::int32_t>(dh);
    return Status::success();
}

// The constants of one detection on a w x h scaled image.
struct Thresholds {
    double prec = 0;      // angle tolerance tau, radians
    double p = 0;         // tau / pi: probability that a random pixel is aligned
    double cos_prec = 0;  // cos(tau), for the dot-product alignment test
    double rho = 0;       // gradient norm threshold q / sin(tau) (paper §2.3)
    double log_nt = 0;    // log10 of the number of tests
    double min_reg_size = 0;
};

Thresholds thresholds_of(const LsdOptions& o, std::int32_t w, std::int32_t h) {
    Thresholds t;
    t.prec = kPi * o.angle_tolerance_deg / 180.0;
    t.p = o.angle_tolerance_deg / 180.0;
    t.cos_prec = std::cos(t.prec);
    t.rho = o.quant / std::sin(t.prec);
    // Number of tests: (w h)^(5/2) rectangles times 11 precisions (§2.6, §5.1), on the scaled
    // image (docs/lsd.md#number-of-tests). Regions smaller than min_reg_size cannot be meaningful
    // even if every pixel is aligned, so they are not approximated at all.
    t.log_nt = 5.0 * (std::log10(static_cast<double>(w)) + std::log10(static_cast<double>(h))) / 2.0 +
               std::log10(11.0);
    t.min_reg_size = static_cast<double>(static_cast<long long>(-t.log_nt / std::log10(t.p)));
    return t;
}

// One candidate from a free seed (Algorithm 1's loop body, before the validation): grow its
// region (§3), approximate it by a rectangle (§4) and refine the rectangle (§4.3). True when
// there is a rectangle to validate. Pixels of a rejected region stay used: they cannot seed
// again (docs/lsd.md#the-main-loop).
bool candidate_from_seed(const lsd::Field& f, lsd::Pixel seed, const Thresholds& t,
                         const LsdOptions& o, lsd::Region& reg, lsd::Rect& rect) {
    using namespace lsd;
    const Dir sum_dir = region_grow(f, seed, t.prec, t.cos_prec, reg);
    if (static_cast<double>(reg.size()) < t.min_reg_size) return false;
    const double region_angle = std::atan2(sum_dir.s, sum_dir.c);
    rect = region_to_rect(f, reg, region_angle, t.prec, t.p);
    return refine_rectangle(f, reg, t.prec, t.p, o.density_threshold, rect);
}

// A rectangle of the scaled image as a segment of the input image, in LSD's centre-origin frame:
// the gradient of pixel (x, y) sits at (x + 0.5, y + 0.5) of the scaled image.
Segment to_segment(const lsd::Rect& rect, double log_nfa, const LsdOptions& o) {
    Segment seg;
    seg.a = {rect.x1 + 0.5, rect.y1 + 0.5};
    seg.b = {rect.x2 + 0.5, rect.y2 + 0.5};
    seg.width = rect.width;
    if (o.scale != 1.0) {
        seg.a = {seg.a.x / o.scale, seg.a.y / o.scale};
        seg.b = {seg.b.x / o.scale, seg.b.y / o.scale};
        seg.width /= o.scale;
    }
    seg.p = rect.p;
    seg.log_nfa = log_nfa;
    return seg;
}

// The candidates of one detection (their refined rectangles, waiting for the validation, §5) in
// seed order, in chunks that never move once allocated: the seed loop appends while the
// validation works on the ones already handed over, and frees each chunk once all its candidates
// are validated, so that only a chunk or two are alive at a time. The table of chunks is sized
// once for the most candidates there can be (one per seed), so that it never moves either; the
// loop and the validation only ever touch different entries.
class CandidateList {
public:
    explicit CandidateList(std::size_t most) : chunks_(most / kChunk + 1) {}
    lsd::Rect& operator[](std::size_t i) { return chunks_[i / kChunk][i % kChunk]; }
    lsd::Rect& append() {
        if (size_ % kChunk == 0) chunks_[size_ / kChunk].reset(new lsd::Rect[kChunk]);
        return (*this)[size_++];
    }
    std::size_t size() const { return size_; }
    /// Candidate i is validated and no longer needed; frees its chunk after the chunk's last.
    void done_with(std::size_t i) {
        if (i % kChunk == kChunk - 1) chunks_[i / kChunk].reset();
    }

private:
    static constexpr std::size_t kChunk = 256;
    std::vector<std::unique_ptr<lsd::Rect[]>> chunks_;
    std::size_t size_ = 0;
};

// What the validation makes, in detection order: the segments of the meaningful candidates
// (-log10 NFA > log_eps), the first limits.max_segments of them, and each one's candidate number
// (for the labels).
struct Validated {
    std::vector<Segment> segments;
    std::vector<std::size_t> candidates;
    bool over_budget = false;  // a meaningful candidate beyond limits.max_segments was left out
};

// Candidate i validated (§5: its rectangle improved, its -log10 NFA) and, when meaningful, its
// segment appended to `out`.
void validate(const lsd::Field& f, const Thresholds& t, const LsdOptions& o, CandidateList& list,
              std::size_t i, std::vector<double>& log_gamma, Validated& out) {
    lsd::Rect& rect = list[i];
    const double log_nfa = lsd::rect_improve(f, rect, t.log_nt, o.log_eps, log_gamma);
    if (log_nfa > o.log_eps) {
        if (static_cast<std::int64_t>(out.segments.size()) < o.limits.max_segments) {
            out.segments.push_back(to_segment(rect, log_nfa, o));
            out.candidates.push_back(i);
        } else {
            out.over_budget = true;
        }
    }
    list.done_with(i);
}

// The validation of the candidates on a thread of its own while the seed loop goes on
// (LsdOptions::threads >= 2). It reads only the scaled image (the NFA counts the aligned pixels
// of a rectangle, taken or not: Field::dir_without_marks) and its own lnΓ table, never the marks
// the loop writes, so every candidate gets the result the loop would compute itself, whatever
// the timing, and the candidates are taken in their order (docs/lsd.md#the-main-loop). The loop
// publishes each candidate once it is complete; the thread sleeps only when it has validated
// every published one, and is woken kBatch candidates later, so that a wake-up (a system call)
// comes once per batch, not per candidate.
class ValidationThread {
public:
    ValidationThread(const lsd::Field& f, const Thresholds& t, const LsdOptions& o, CandidateList& list,
                     Validated& out)
        : f_(f), t_(t), o_(o), list_(list), out_(out) {
        detail::try_start_thread(thread_, [this] { run(); });  // last: once every member is constructed
    }
    ValidationThread(const ValidationThread&) = delete;
    ValidationThread& operator=(const ValidationThread&) = delete;
    ~ValidationThread() { stop(); }  // also when the seed loop throws (std::bad_alloc)

    /// Whether the thread is running: false when the system could not start one
    /// (detail::try_start_thread), and the loop then validates every candidate itself.
    bool started() const { return thread_.joinable(); }
    /// Candidates [0, count) are complete: the thread may validate them.
    void publish(std::size_t count) {
        published_.store(count);
        if (count >= wake_at_.load()) {
            std::lock_guard<std::mutex> lock(mutex_);
            wake_.notify_one();
        }
    }
    /// Every candidate published is validated once this returns. With exceptions, one thrown on
    /// the thread (std::bad_alloc) is rethrown here, after the join.
    void finish() {
        stop();
#if defined(__cpp_exceptions)
        if (failure_) std::rethrow_exception(failure_);
#endif
    }

private:
    static constexpr std::size_t kBatch = 32;

    void stop() {
        if (!thread_.joinable()) return;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            finished_ = true;
            wake_.notify_one();
        }
        thread_.join();
    }
    void run() {
#if defined(__cpp_exceptions)
        try {
            validate_all();
        } catch (...) {  // would end the program on this thread
            failure_ = std::current_exception();
        }
#else
        validate_all();
#endif
    }
    void validate_all() {
        std::vector<double> log_gamma;  // this thread's own memo of lnΓ
        std::size_t done = 0;
        for (;;) {
            for (const std::size_t ready = published_.load(); done < ready; ++done)
                validate(f_, t_, o_, list_, done, log_gamma, out_);
            std::unique_lock<std::mutex> lock(mutex_);
            // Sleep until kBatch more are published or the loop is over. wake_at_ is stored
            // before published_ is read again, and publish() stores published_ before it reads
            // wake_at_ (both sequentially consistent): one of the two sees the other's store, so
            // no wake-up is lost.
            wake_at_.store(done + kBatch);
            while (published_.load() < done + kBatch && !finished_) wake_.wait(lock);
            wake_at_.store(kNever);
            if (finished_ && published_.load() == done) return;
        }
    }

    static constexpr std::size_t kNever = ~std::size_t{0};
    const lsd::Field& f_;
    const Thresholds& t_;
    const LsdOptions& o_;
    CandidateList& list_;
    Validated& out_;  // the thread's own until the join
    std::atomic<std::size_t> published_{0};
    std::atomic<std::size_t> wake_at_{kNever};
    std::mutex mutex_;
    std::condition_variable wake_;
    bool finished_ = false;  // under mutex_
#if defined(__cpp_exceptions)
    std::exception_ptr failure_;
#endif
    std::thread thread_;  // started by the constructor once everything above is constructed
};

// The seed list (Buffers::order, seed_runs) as plain pointers, so that the seed loop keeps them
// in registers.
struct SeedList {
    const std::uint16_t* order;
    std::size_t size;
    const lsd::SeedRun* runs;
    std::size_t run_count;
    lsd::SeedKeys keys;

    /// The pixel of entry k, which lies in run r or after it.
    lsd::Pixel pixel(std::size_t r, std::size_t k) const {
        while (k >= runs[r].end) ++r;
        return keys.pixel(runs[r].high, order[k]);
    }
};

// Asks for the data region growing reads first from seed p (its mark and the three rows around
// it), so that it is in cache when p's turn comes.
void prefetch_seed(const lsd::Field& f, lsd::Pixel p) {
#if defined(__GNUC__)
    const std::size_t sw = static_cast<std::size_t>(f.width);
    const std::size_t at = static_cast<std::size_t>(p.y) * sw + static_cast<std::size_t>(p.x);
    __builtin_prefetch(f.used.byte_of(at));
    if (f.image) {  // null for colour edges, whose field is stored
        __builtin_prefetch(f.image + at);
        if (p.y > 0) __builtin_prefetch(f.image + (at - sw));
        if (p.y + 1 < f.height) __builtin_prefetch(f.image + (at + sw));
    }
#else
    (void)f;
    (void)p;
#endif
}

// The loop over the seeds in pseudo-order (§2.5), run by run of the seed list: every free seed
// gives a candidate, validated on a thread of its own (ValidationThread) with two threads or
// more, else right away; the meaningful ones are appended to `segments` in detection order and
// labelled in `labels` when not null. budget_exhausted beyond limits.max_segments, with the
// first max_segments kept.
Status search_seeds(const lsd::Field& f, const Thresholds& t, const LsdOptions& o,
                    lsd::Buffers& ws, std::vector<Segment>& segments,
                    std::vector<std::int32_t>* labels) {
    using namespace lsd;
    const std::size_t sw = static_cast<std::size_t>(f.width);
    constexpr std::size_t kPrefetchAhead = 12;
    const SeedList list{ws.order.data(), ws.order.size(), ws.seed_runs.data(), ws.seed_runs.size(),
                        SeedKeys(f.height)};
    CandidateList candidates(list.size);
    Validated validated;
    // Labels only: every candidate's region, one after another, and where each one ends.
    std::vector<Pixel> region_pixels;
    std::vector<std::size_t> region_ends;
    std::unique_ptr<ValidationThread> validation;
    if (o.threads >= 2) validation.reset(new ValidationThread(f, t, o, candidates, validated));
    if (validation && !validation->started()) validation.reset();  // validated here, as on one thread
    Region reg(ws.region);
    Rect rect;
    std::size_t oi = 0;
    for (std::size_t r = 0; r < list.run_count; ++r) {
        const std::uint64_t high = list.runs[r].high;
        for (; oi < list.runs[r].end; ++oi) {
            const Pixel seed = list.keys.pixel(high, list.order[oi]);
            const std::size_t s = static_cast<std::size_t>(seed.y) * sw + static_cast<std::size_t>(seed.x);
            // Seeds come in gradient order, i.e. scattered over the image: fetch a seed's data a
            // little ahead.
            if (oi + kPrefetchAhead < list.size) prefetch_seed(f, list.pixel(r, oi + kPrefetchAhead));
            if (f.used.taken(s)) continue;
            if (!candidate_from_seed(f, seed, t, o, reg, rect)) continue;
            if (labels) {
                region_pixels.insert(region_pixels.end(), reg.begin(), reg.end());
                region_ends.push_back(region_pixels.size());
            }
            candidates.append() = rect;
            if (validation) validation->publish(candidates.size());
            else validate(f, t, o, candidates, candidates.size() - 1, ws.log_gamma, validated);
        }
    }
    if (validation) validation->finish();
    if (labels) {
        for (std::size_t k = 0; k < validated.candidates.size(); ++k) {
            const std::size_t c = validated.candidates[k];
            const std::int32_t label = static_cast<std::int32_t>(k + 1);
            for (std::size_t q = c == 0 ? 0 : region_ends[c - 1]; q < region_ends[c]; ++q)
                (*labels)[static_cast<std::size_t>(region_pixels[q].y) * sw +
                          static_cast<std::size_t>(region_pixels[q].x)] = label;
        }
    }
    // Copied, not moved: grown by push_back, the list holds up to twice its size, and a run keeps
    // the segments to its end (a busy 4 MP photo's 10,000: 0.36 MB of its peak).
    segments.assign(validated.segments.begin(), validated.segments.end());
    if (validated.over_budget)
        return Status::error(StatusCode::budget_exhausted, "lsd: stopped at " + std::to_string(segments.size()) +
                                                               " segments (limits.max_segments)");
    return Status::success();
}

}  // namespace

Status detect_segments(const ImageView& image, const LsdOptions& options,
                       std::vector<Segment>& segments) {
    LsdWorkspace workspace;
    return detect_segments(image, options, segments, workspace, nullptr);
}

// Algorithm 1 of the LSD paper: check the request, scale the image (§2.1), gradient and
// pseudo-order (§2.2-2.5), then the search over seeds. The results are built in locals and
// moved into `segments` and `region` at the end (also for budget_exhausted, which keeps the
// first max_segments segments as documented).
Status detect_segments(const ImageView& image, const LsdOptions& o, std::vector<Segment>& segments,
                       LsdWorkspace& workspace, LsdRegionImage* region) {
    using namespace lsd;
    segments.clear();
    if (region) *region = LsdRegionImage{};
    Status st = check_view(image, o.limits, "image");
    if (st) st = check_options(o);
    std::int32_t w = 0, h = 0;
    if (st) st = check_scaled_size(image, o, w, h);
    if (!st) return st;

    Buffers& ws = WorkspaceAccess::buffers(workspace);
    ws.peak = 0;
    const bool color = o.color_gradient && image.channels >= 3;
    ScaledRows rows;
    ColorScaledRows color_rows;
    st = color ? color_rows.init(image, o, w, h) : rows.init(image, o, w, h, ws);
    if (!st) return st;
    if (!color) {  // a reused workspace keeps no colour field from an earlier call
        release_buffer(ws.color_dir);
        release_buffer(ws.color_norm);
    }
    LsdRegionImage labels;
    if (region) {
        labels.width = w;
        labels.height = h;
        labels.labels.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    }
    std::vector<Segment> found;
    if (w >= 2 && h >= 2) {  // else no 2x2 gradient anywhere: nothing to find
        const Thresholds t = thresholds_of(o, w, h);
        if (color) compute_color_gradient_and_order(color_rows, w, h, t.rho, o.n_bins, ws);
        else compute_gradient_and_order(rows, w, h, t.rho, o.n_bins, o.threads, ws);
        Field f;
        f.image = color ? nullptr : ws.image.data();
        f.used = lsd::Marks(ws.used.data());
        f.width = w;
        f.height = h;
        f.rho = t.rho;
        if (color) {
            f.stored_dir = ws.color_dir.data();
            f.stored_norm = ws.color_norm.data();
        }
        st = search_seeds(f, t, o, ws, found, region ? &labels.labels : nullptr);
    }
    ws.note_peak();
    // The next call makes its seed list again, after its sub-sampling: given back now, so that a
    // reused workspace does not hold it through that step, which a fresh one would not.
    release_buffer(ws.order);
    release_buffer(ws.seed_runs);
    if (!st && st.code != StatusCode::budget_exhausted) return st;
    segments = std::move(found);
    if (region) *region = std::move(labels);
    return st;
}

}  // namespace ccm
