// metrics/metrics.cpp — benchmark metrics of a segmentation (ccm/metrics.hpp; the formulas and
// conventions are in docs/metrics.md).
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/metrics.hpp"

#include "ccm/colors.hpp"
#include "ccm/render.hpp"  // compute_labels

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

namespace ccm {

namespace {


Status invalid(std::string message) { return Status::error(StatusCode::invalid_argument, std::move(message)); }

std::string size_text(std::int32_t w, std::int32_t h) { return std::to_string(w) + "x" + std::to_string(h); }

Status check_same_size(const LabelImage& labels, const ImageView& image, const char* what) {
    if (labels.width != image.width || labels.height != image.height)
        return invalid(std::string(what) + " is " + size_text(labels.width, labels.height) +
                       " but the image is " + size_text(image.width, image.height));
    if (labels.labels.size() != static_cast<std::size_t>(labels.width) * static_cast<std::size_t>(labels.height))
        return invalid(std::string(what) + ": label count does not match its size");
    return Status::success();
}

// Σ_c Σ_p (I_c(p) − μ_c)² over the first `channels` channels, on the 0..255 scale of the colour
// fit (16-bit samples / 257, as colors.hpp).
double total_sum_of_squares(const ImageView& image, std::int32_t channels) {
    const double unit = image.type == SampleType::u16 ? 1.0 / 257.0 : 1.0;
    const double n = static_cast<double>(image.width) * image.height;
    double tss = 0.0;
    for (std::int32_t c = 0; c < channels; ++c) {
        double mean = 0.0, sum = 0.0;
        for (std::int32_t y = 0; y < image.height; ++y)
            for (std::int32_t x = 0; x < image.width; ++x) mean += image.at(x, y, c) * unit;
        mean /= n;
        for (std::int32_t y = 0; y < image.height; ++y) {
            for (std::int32_t x = 0; x < image.width; ++x) {
                const double d = image.at(x, y, c) * unit - mean;
                sum += d * d;
            }
        }
        tss += sum;
    }
    return tss;
}

// Explained variation (Moore et al. 2008; Stutz et al. 2018 §5.1) in the form that holds for
// exact fractional coverage: EV = 1 − RE / TSS, RE the least-squares reconstruction error of the
// CCM paper's Definition 1 (colors.hpp) and TSS = Σ_p ‖I(p) − μ‖². For hard labels the
// least-squares colours are the segment means and this is exactly Σ_j |S_j| ‖μ_j − μ‖² / TSS.
// A constant image has nothing to explain: EV = 1. Colour EV pools R, G, B (alpha ignored);
// gray EV uses the gray image (to_gray).
Status both_explained_variations(const Coverage& cov, const ImageView& image, SegmentationScores& out) {
    const bool colour = image.channels >= 3;
    Image gray;
    if (colour) {
        Status st = to_gray(image, gray);
        if (!st) return st;
    }
    const ImageView views[2] = {image, colour ? gray.view() : image};
    ColorFit fits[2];
    Status st = fit_colors(cov, views, colour ? 2 : 1, FitOptions{}, fits);
    if (!st) return st;
    const auto ev = [](double re, double tss) { return tss > 0.0 ? std::clamp(1.0 - re / tss, 0.0, 1.0) : 1.0; };
    out.explained_variation = ev(fits[0].re, total_sum_of_squares(image, colour ? 3 : 1));
    out.explained_variation_gray = colour ? ev(fits[1].re, total_sum_of_squares(views[1], 1)) : out.explained_variation;
    return Status::success();
}

// A label image (labels 0..count-1, row-major) as a coverage whose every pixel is whole
// (a_pj ∈ {0, 1}), so that explained variation runs through the same code as for a mesh.
Coverage whole_pixel_coverage(const std::vector<std::uint32_t>& labels, std::int32_t width, std::int32_t height,
                              std::size_t count) {
    Coverage cov;
    cov.width = width;
    cov.height = height;
    cov.face_count = static_cast<std::uint32_t>(count);
    cov.row_runs.push_back(0);
    for (std::int32_t y = 0; y < height; ++y) {
        const std::uint32_t* row = labels.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
        for (std::int32_t x = 0; x < width; ++x)
            if (x == 0 || row[x] != row[x - 1]) cov.runs.push_back({static_cast<std::uint32_t>(x), row[x]});
        cov.row_runs.push_back(cov.runs.size());
    }
    return cov;
}

// Labels renumbered 0..K-1 in increasing order of value; K = number of distinct labels.
std::vector<std::uint32_t> dense_labels(const std::vector<std::uint32_t>& labels, std::size_t& distinct) {
    std::vector<std::uint32_t> values(labels);
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    distinct = values.size();
    std::vector<std::uint32_t> dense(labels.size());
    for (std::size_t p = 0; p < labels.size(); ++p)
        dense[p] = static_cast<std::uint32_t>(std::lower_bound(values.begin(), values.end(), labels[p]) - values.begin());
    return dense;
}

// Schick et al. 2012: CO = Σ_j (A_j / N) · 4π A_j / P_j², the area-weighted isoperimetric
// quotient (1 for a disc, π/4 for a square).
double compactness(const std::vector<double>& areas, const std::vector<double>& perimeters, double n) {
    double co = 0.0;
    for (std::size_t j = 0; j < areas.size(); ++j) {
        if (areas[j] > 0.0 && perimeters[j] > 0.0)
            co += areas[j] / n * 4.0 * kPi * areas[j] / (perimeters[j] * perimeters[j]);
    }
    return co;
}

// Marks 1 in `mask` wherever the result of the Chebyshev dilation of `in` by r is set.
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& in, std::int32_t w, std::int32_t h, std::int32_t r) {
    std::vector<std::uint8_t> rows(in.size(), 0), out(in.size(), 0);
    for (std::int32_t y = 0; y < h; ++y) {
        std::int32_t last = -(r + 1) - 1;  // last set column seen (so far, left of or at x + r)
        for (std::int32_t x = 0; x < w + r; ++x) {
            if (x < w && in[static_cast<std::size_t>(y) * w + x]) last = x;
            const std::int32_t c = x - r;  // column whose window [c - r, c + r] ends at x
            if (c >= 0 && last >= c - r) rows[static_cast<std::size_t>(y) * w + c] = 1;
        }
    }
    for (std::int32_t x = 0; x < w; ++x) {
        std::int32_t last = -(r + 1) - 1;
        for (std::int32_t y = 0; y < h + r; ++y) {
            if (y < h && rows[static_cast<std::size_t>(y) * w + x]) last = y;
            const std::int32_t c = y - r;
            if (c >= 0 && last >= c - r) out[static_cast<std::size_t>(c) * w + x] = 1;
        }
    }
    return out;
}

// Fraction of the set pixels of `mask` that have a set pixel of `other` within r (1 when
// `mask` has none: nothing to find, nothing wrong).
double fraction_found(const std::vector<std::uint8_t>& mask, const std::vector<std::uint8_t>& other,
                      std::int32_t w, std::int32_t h, std::int32_t r) {
    const std::vector<std::uint8_t> near = dilate(other, w, h, r);
    std::size_t total = 0, found = 0;
    for (std::size_t p = 0; p < mask.size(); ++p) {
        if (!mask[p]) continue;
        ++total;
        if (near[p]) ++found;
    }
    return total == 0 ? 1.0 : static_cast<double>(found) / static_cast<double>(total);
}

// Region overlaps of S (segments) with G (ground truth), from the sorted (s, g) pixel pairs:
//   UE  = 1/N Σ_{i,j: S_j ∩ G_i ≠ ∅} min(|S_j ∩ G_i|, |S_j − G_i|)   (Neubert & Protzel 2012)
//   ASA = 1/N Σ_j max_i |S_j ∩ G_i|                                  (Liu et al. 2011)
void overlap_scores(const std::vector<std::uint32_t>& s, const std::vector<std::uint32_t>& g,
                    SegmentationScores& out) {
    std::vector<std::uint64_t> pairs(s.size());
    for (std::size_t p = 0; p < s.size(); ++p) pairs[p] = (std::uint64_t{s[p]} << 32) | g[p];
    std::sort(pairs.begin(), pairs.end());
    double leak = 0.0, best_sum = 0.0;
    std::vector<double> counts;  // |S_j ∩ G_i| for the G_i met by the current S_j
    for (std::size_t b = 0; b < pairs.size();) {
        const std::uint64_t seg = pairs[b] >> 32;
        std::size_t e = b;
        counts.clear();
        while (e < pairs.size() && (pairs[e] >> 32) == seg) {
            std::size_t f = e;
            while (f < pairs.size() && pairs[f] == pairs[e]) ++f;
            counts.push_back(static_cast<double>(f - e));
            e = f;
        }
        const double size = static_cast<double>(e - b);
        double best = 0.0;
        for (double c : counts) {
            leak += std::min(c, size - c);
            best = std::max(best, c);
        }
        best_sum += best;
        b = e;
    }
    const double n = static_cast<double>(s.size());
    out.undersegmentation_error = leak / n;
    out.achievable_segmentation_accuracy = best_sum / n;
}

void ground_truth_scores(const std::vector<std::uint32_t>& segment_labels,
                         const std::vector<std::uint8_t>& segment_boundary, const LabelImage& gt,
                         const MetricsOptions& options, SegmentationScores& out) {
    std::vector<std::uint8_t> gt_boundary;
    label_boundary_pixels(gt, gt_boundary);
    const std::int32_t r = options.boundary_tolerance_px;
    out.has_ground_truth = true;
    std::size_t distinct = 0;
    (void)dense_labels(gt.labels, distinct);
    out.ground_truth_segments = distinct;
    out.boundary_recall = fraction_found(gt_boundary, segment_boundary, gt.width, gt.height, r);
    out.boundary_precision = fraction_found(segment_boundary, gt_boundary, gt.width, gt.height, r);
    overlap_scores(segment_labels, gt.labels, out);
}

Status check_inputs(const ImageView& image, const LabelImage* gt, const MetricsOptions& options) {
    Status st = check_view(image, Limits{}, "image");
    if (!st) return st;
    if (image.type != SampleType::u8 && image.type != SampleType::u16 && image.type != SampleType::f32)
        return invalid("image: unknown sample type");
    if (options.boundary_tolerance_px < 0 || options.boundary_tolerance_px > 64)
        return invalid("boundary tolerance " + std::to_string(options.boundary_tolerance_px) +
                       " px is outside 0..64");
    return gt != nullptr ? check_same_size(*gt, image, "the ground truth") : Status::success();
}

// Marks the pixels [x, x+1) x [y, y+1) that the segment a-b passes through, column by column.
void mark_segment(Vec2 a, Vec2 b, std::int32_t w, std::int32_t h, std::vector<std::uint8_t>& mask) {
    if (a.x > b.x) std::swap(a, b);
    const auto mark_rows = [&](std::int64_t col, double y_lo, double y_hi) {
        if (y_lo > y_hi) std::swap(y_lo, y_hi);
        // Half-open pixels: a piece ending exactly on a row line does not enter the next row.
        std::int64_t r0 = static_cast<std::int64_t>(std::floor(y_lo));
        std::int64_t r1 = y_hi > y_lo ? static_cast<std::int64_t>(std::ceil(y_hi)) - 1 : r0;
        col = std::clamp<std::int64_t>(col, 0, w - 1);
        r0 = std::clamp<std::int64_t>(r0, 0, h - 1);
        r1 = std::clamp<std::int64_t>(r1, 0, h - 1);
        for (std::int64_t r = r0; r <= r1; ++r) mask[static_cast<std::size_t>(r) * w + col] = 1;
    };
    if (a.x == b.x) {
        mark_rows(static_cast<std::int64_t>(std::floor(a.x)), a.y, b.y);
        return;
    }
    const std::int64_t c0 = static_cast<std::int64_t>(std::floor(a.x));
    const std::int64_t c1 = static_cast<std::int64_t>(std::ceil(b.x)) - 1;
    const double slope = (b.y - a.y) / (b.x - a.x);
    for (std::int64_t c = std::max<std::int64_t>(c0, 0); c <= std::min<std::int64_t>(c1, w - 1); ++c) {
        const double xa = std::max(a.x, static_cast<double>(c));
        const double xb = std::min(b.x, static_cast<double>(c + 1));
        const double ya = xa == a.x ? a.y : a.y + slope * (xa - a.x);
        const double yb = xb == b.x ? b.y : a.y + slope * (xb - a.x);
        mark_rows(c, ya, yb);
    }
}

bool on_image_border(Vec2 a, Vec2 b, std::int32_t w, std::int32_t h) {
    return (a.x == b.x && (a.x <= 0.0 || a.x >= w)) || (a.y == b.y && (a.y <= 0.0 || a.y >= h));
}

}  // namespace

Status labels_from_image(const ImageView& image, LabelImage& out) {
    out = LabelImage{};
    if (image.empty()) return invalid("label image is empty");
    if (image.channels != 1)
        return invalid("a label image must have one channel (gray), not " + std::to_string(image.channels));
    if (image.type == SampleType::f32) return invalid("a label image must have 8- or 16-bit integer samples, not float");
    out.width = image.width;
    out.height = image.height;
    out.labels.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
    for (std::int32_t y = 0; y < image.height; ++y) {
        for (std::int32_t x = 0; x < image.width; ++x)
            out.labels[static_cast<std::size_t>(y) * image.width + x] = static_cast<std::uint32_t>(image.at(x, y));
    }
    return Status::success();
}

namespace {

// The header fields of a BSDS .seg file that shape the label image.
struct SegHeader {
    std::int64_t width = -1, height = -1, segments = -1, flipflop = 0;
};

// The next line that is not blank (without its '\r'), counting every line in line_no; false
// at the end of the text.
bool next_seg_line(const std::string& text, std::size_t& pos, std::size_t& line_no, std::string& line) {
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        line = text.substr(pos, end - pos);
        pos = end + 1;
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") != std::string::npos) return true;
    }
    return false;
}

bool is_seg_data_line(const std::string& line) {
    return line.compare(0, 4, "data") == 0 && line.find_first_not_of(" \t", 4) == std::string::npos;
}

// A header line "key value": width, height, segments and flipflop are kept; the other header
// lines (format, date, image, user, gray, invert) carry no labels.
void read_seg_header_line(const std::string& line, SegHeader& h) {
    char key[32] = {0};
    long long v = 0;
    if (std::sscanf(line.c_str(), "%31s %lld", key, &v) != 2) return;
    if (std::strcmp(key, "width") == 0) h.width = v;
    else if (std::strcmp(key, "height") == 0) h.height = v;
    else if (std::strcmp(key, "segments") == 0) h.segments = v;
    else if (std::strcmp(key, "flipflop") == 0) h.flipflop = v;
}

// One run of the data section, "label row first_col last_col", into `out` (each pixel once):
// empty when it fits, else why not.
std::string read_seg_run(const std::string& line, const SegHeader& h, std::vector<std::uint8_t>& seen,
                         LabelImage& out, std::size_t& covered) {
    long long s = 0, r = 0, c0 = 0, c1 = 0;
    char extra = 0;
    if (std::sscanf(line.c_str(), "%lld %lld %lld %lld %c", &s, &r, &c0, &c1, &extra) != 4)
        return "expected 'label row first_col last_col'";
    if (s < 0 || s > 0xFFFFFFFFLL || (h.segments >= 0 && s >= h.segments))
        return "label " + std::to_string(s) + " out of range";
    if (r < 0 || r >= h.height || c0 < 0 || c1 < c0 || c1 >= h.width)
        return "run outside the " + std::to_string(h.width) + "x" + std::to_string(h.height) + " image";
    for (long long c = c0; c <= c1; ++c) {
        const std::size_t p = static_cast<std::size_t>(r * h.width + c);
        if (seen[p]) return "pixel (" + std::to_string(c) + ", " + std::to_string(r) + ") labelled twice";
        seen[p] = 1;
        out.labels[p] = static_cast<std::uint32_t>(s);
    }
    covered += static_cast<std::size_t>(c1 - c0 + 1);
    return std::string();
}

}  // namespace

Status parse_bsds_seg(const std::string& text, const std::string& what, LabelImage& out, const Limits& limits) {
    out = LabelImage{};
    const auto bad = [&](std::size_t line, const std::string& why) {
        out = LabelImage{};
        return Status::error(StatusCode::decode_error, what + ":" + std::to_string(line) + ": " + why);
    };
    SegHeader h;
    std::size_t pos = 0, line_no = 0, covered = 0;
    bool in_data = false;
    std::vector<std::uint8_t> seen;  // pixels labelled so far
    std::string line;
    while (next_seg_line(text, pos, line_no, line)) {
        if (in_data) {
            const std::string why = read_seg_run(line, h, seen, out, covered);
            if (!why.empty()) return bad(line_no, why);
        } else if (is_seg_data_line(line)) {
            if (h.width <= 0 || h.height <= 0) return bad(line_no, "'data' before a positive width and height");
            if (h.width > limits.max_dimension || h.height > limits.max_dimension || h.width * h.height > limits.max_pixels)
                return Status::error(StatusCode::limit_exceeded, what + ": " + std::to_string(h.width) + "x" +
                                                                   std::to_string(h.height) + " exceeds the limits");
            if (h.flipflop != 0) return bad(line_no, "flipflop images are not supported");
            seen.assign(static_cast<std::size_t>(h.width * h.height), 0);
            out.width = static_cast<std::int32_t>(h.width);
            out.height = static_cast<std::int32_t>(h.height);
            out.labels.assign(seen.size(), 0);
            in_data = true;
        } else {
            read_seg_header_line(line, h);
        }
    }
    if (!in_data) return bad(line_no, "no 'data' line (not a .seg file?)");
    if (covered != seen.size()) {
        const std::size_t missing = seen.size() - covered;
        return bad(line_no, std::to_string(missing) + " pixels have no label");
    }
    return Status::success();
}

Status load_label_image(const std::string& path, LabelImage& out, const Limits& limits) {
    out = LabelImage{};
    const std::size_t dot = path.find_last_of('.');
    if (dot != std::string::npos && path.compare(dot, std::string::npos, ".seg") == 0) {
        std::vector<std::uint8_t> bytes;
        Status st = read_file(path, bytes);
        if (!st) return st;
        return parse_bsds_seg(std::string(bytes.begin(), bytes.end()), path, out, limits);
    }
    Image img;
    Status st = load_image(path, img, limits);
    if (!st) return st;
    st = labels_from_image(img.view(), out);
    if (!st) return Status::error(st.code, path + ": " + st.message);
    return Status::success();
}

void label_boundary_pixels(const LabelImage& labels, std::vector<std::uint8_t>& mask) {
    const std::int32_t w = labels.width, h = labels.height;
    mask.assign(labels.labels.size(), 0);
    for (std::int32_t y = 0; y < h; ++y) {
        for (std::int32_t x = 0; x < w; ++x) {
            const std::size_t p = static_cast<std::size_t>(y) * w + x;
            const std::uint32_t l = labels.labels[p];
            if ((x > 0 && labels.labels[p - 1] != l) || (y > 0 && labels.labels[p - w] != l)) mask[p] = 1;
        }
    }
}

Status mesh_boundary_pixels(const PolygonMesh& mesh, std::int32_t width, std::int32_t height,
                            std::vector<std::uint8_t>& mask) {
    mask.clear();
    if (width <= 0 || height <= 0) return invalid("mesh boundary: empty image size");
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const auto& face = mesh.faces[f];
        for (std::size_t k = 0; k < face.size(); ++k) {
            std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
            if (a >= mesh.vertices.size() || b >= mesh.vertices.size())
                return invalid("face " + std::to_string(f) + " has a vertex index out of range");
            edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    mask.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    for (const auto& [i, j] : edges) {
        const Vec2 a = mesh.vertices[i], b = mesh.vertices[j];
        if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) {
            mask.clear();
            return invalid("vertex " + std::to_string(std::isfinite(a.x) && std::isfinite(a.y) ? j : i) +
                           " is not finite");
        }
        if (!on_image_border(a, b, width, height)) mark_segment(a, b, width, height, mask);
    }
    return Status::success();
}

Status score_mesh(const PolygonMesh& mesh, const Coverage& coverage, const ImageView& image,
                  const LabelImage* ground_truth, const MetricsOptions& options, SegmentationScores& out) {
    out = SegmentationScores{};
    Status st = check_inputs(image, ground_truth, options);
    if (!st) return st;
    if (coverage.width != image.width || coverage.height != image.height)
        return invalid("the coverage is " + size_text(coverage.width, coverage.height) + " but the image is " +
                       size_text(image.width, image.height));
    if (coverage.face_count != mesh.faces.size() || !coverage.has_rows())
        return invalid("the coverage was not computed from this mesh");
    st = both_explained_variations(coverage, image, out);
    if (!st) return st;
    std::vector<double> areas(mesh.faces.size(), 0.0), perimeters(mesh.faces.size(), 0.0);
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const auto& face = mesh.faces[f];
        for (std::size_t k = 0; k < face.size(); ++k) {
            const std::uint32_t i = face[k], i2 = face[(k + 1) % face.size()];
            if (i >= mesh.vertices.size() || i2 >= mesh.vertices.size())
                return invalid("face " + std::to_string(f) + " has a vertex index out of range");
            const Vec2 a = mesh.vertices[i], b = mesh.vertices[i2];
            areas[f] += 0.5 * cross(a, b);
            perimeters[f] += std::hypot(b.x - a.x, b.y - a.y);
        }
    }
    out.segments = mesh.faces.size();
    out.compactness = compactness(areas, perimeters, static_cast<double>(coverage.pixel_count()));
    if (ground_truth == nullptr) return Status::success();
    std::vector<std::uint32_t> labels;
    st = compute_labels(coverage, labels);
    if (!st) return st;
    std::vector<std::uint8_t> boundary;
    st = mesh_boundary_pixels(mesh, image.width, image.height, boundary);
    if (!st) return st;
    ground_truth_scores(labels, boundary, *ground_truth, options, out);
    return Status::success();
}

Status score_labels(const LabelImage& labels, const ImageView& image, const LabelImage* ground_truth,
                    const MetricsOptions& options, SegmentationScores& out) {
    out = SegmentationScores{};
    Status st = check_inputs(image, ground_truth, options);
    if (!st) return st;
    st = check_same_size(labels, image, "the label image");
    if (!st) return st;
    std::size_t distinct = 0;
    const std::vector<std::uint32_t> dense = dense_labels(labels.labels, distinct);
    st = both_explained_variations(whole_pixel_coverage(dense, labels.width, labels.height, distinct), image, out);
    if (!st) return st;
    // Areas are pixel counts; perimeters count the pixel sides between different labels or on
    // the image border (the exact perimeter of the union of the label's pixel squares).
    const std::int32_t w = labels.width, h = labels.height;
    std::vector<double> areas(distinct, 0.0), perimeters(distinct, 0.0);
    for (std::int32_t y = 0; y < h; ++y) {
        for (std::int32_t x = 0; x < w; ++x) {
            const std::size_t p = static_cast<std::size_t>(y) * w + x;
            const std::uint32_t l = dense[p];
            areas[l] += 1.0;
            perimeters[l] += (x == 0 || dense[p - 1] != l) + (x == w - 1 || dense[p + 1] != l) +
                             (y == 0 || dense[p - w] != l) + (y == h - 1 || dense[p + w] != l);
        }
    }
    out.segments = distinct;
    out.compactness = compactness(areas, perimeters, static_cast<double>(dense.size()));
    if (ground_truth == nullptr) return Status::success();
    std::vector<std::uint8_t> boundary;
    label_boundary_pixels(labels, boundary);
    ground_truth_scores(labels.labels, boundary, *ground_truth, options, out);
    return Status::success();
}

void write_scores_json(const SegmentationScores& s, const MetricsOptions& options, JsonWriter& j) {
    j.key("explained_variation").value(s.explained_variation);
    j.key("explained_variation_gray").value(s.explained_variation_gray);
    j.key("compactness").value(s.compactness);
    j.key("metric_segments").value(static_cast<std::int64_t>(s.segments));
    const auto gt_value = [&](const char* name, double v) {
        j.key(name);
        if (s.has_ground_truth) j.value(v);
        else j.null();
    };
    gt_value("boundary_recall", s.boundary_recall);
    gt_value("boundary_precision", s.boundary_precision);
    gt_value("undersegmentation_error", s.undersegmentation_error);
    gt_value("achievable_segmentation_accuracy", s.achievable_segmentation_accuracy);
    j.key("ground_truth_segments");
    if (s.has_ground_truth) j.value(static_cast<std::int64_t>(s.ground_truth_segments));
    else j.null();
    j.key("boundary_tolerance_px").value(options.boundary_tolerance_px);
}

}  // namespace ccm
