// merge/error_segments.cpp — segment selection of the error objective (ccm/error_mesh.hpp,
// docs/error-mesh.md#segment-selection): the contrast across each LSD segment, from which the
// pipeline leaves the faint ones out of G before the triangulation.
//
// A segment's two sides are two strips parallel to it, from 1 to 3 pixels off its line and as
// long as it: the pixels it crosses (within 1/√2 px of the line for a sharp edge) are left out,
// so an anti-aliased edge between two flat regions has the full difference of their values as
// its contrast. Means use the exact area of each pixel inside the strip (the coverage code's
// polygon_pixel_areas), so the value does not depend on how the strip sits on the pixel grid.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/coverage.hpp"
#include "ccm/error_mesh.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace ccm {
namespace {

constexpr double kStripGapPx = 1.0;    // strip starts this far from the segment's line
constexpr double kStripWidthPx = 2.0;  // and is this wide

// Mean of each of the first `channels` channels over `strip` (pixel-corner frame); false when
// no pixel of the image is inside it.
bool strip_means(const ImageView& image, const std::vector<Vec2>& strip, int channels, double gain,
                 std::vector<PixelArea>& areas, double* means) {
    areas.clear();
    if (!polygon_pixel_areas(strip, image.width, image.height, areas).ok()) return false;
    double total = 0.0;
    for (int c = 0; c < channels; ++c) means[c] = 0.0;
    const std::uint32_t w = static_cast<std::uint32_t>(image.width);
    for (const PixelArea& pa : areas) {
        const std::int32_t x = static_cast<std::int32_t>(pa.pixel % w);
        const std::int32_t y = static_cast<std::int32_t>(pa.pixel / w);
        for (int c = 0; c < channels; ++c) means[c] += pa.area * image.at(x, y, c) * gain;
        total += pa.area;
    }
    if (!(total > 0.0)) return false;
    for (int c = 0; c < channels; ++c) means[c] /= total;
    return true;
}

}  // namespace

Status segment_contrasts(const ImageView& image, const std::vector<Segment>& segments,
                         std::vector<double>& contrast) {
    contrast.clear();
    Status st = check_view(image, Limits{}, "image");
    if (!st) return st;
    for (const Segment& s : segments)
        if (!std::isfinite(s.a.x) || !std::isfinite(s.a.y) || !std::isfinite(s.b.x) || !std::isfinite(s.b.y))
            return Status::error(StatusCode::invalid_argument, "segment_contrasts: a segment is not finite");
    const int channels = image.channels >= 3 ? 3 : 1;  // gray+alpha: gray; RGBA: RGB
    const double gain = image.type == SampleType::u16 ? 1.0 / 257.0 : 1.0;
    std::vector<double> out;
    out.reserve(segments.size());
    std::vector<PixelArea> areas;
    for (const Segment& s : segments) {
        // LSD's centre-origin frame to the pixel-corner frame of the coverage (docs/frames.md).
        const Vec2 a{s.a.x + 0.5, s.a.y + 0.5}, b{s.b.x + 0.5, s.b.y + 0.5};
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        if (!(len > 0.0)) {
            out.push_back(std::numeric_limits<double>::infinity());
            continue;
        }
        const Vec2 n{-(b.y - a.y) / len, (b.x - a.x) / len};  // unit normal, left of a -> b
        double sides[2][3];
        bool inside = true;
        for (int side = 0; side < 2; ++side) {
            const double sign = side == 0 ? 1.0 : -1.0;
            const Vec2 near = (sign * kStripGapPx) * n, far = (sign * (kStripGapPx + kStripWidthPx)) * n;
            const std::vector<Vec2> strip = {a + near, b + near, b + far, a + far};
            inside = inside && strip_means(image, strip, channels, gain, areas, sides[side]);
        }
        if (!inside) {
            out.push_back(std::numeric_limits<double>::infinity());
            continue;
        }
        double sum = 0.0;
        for (int c = 0; c < channels; ++c) sum += (sides[0][c] - sides[1][c]) * (sides[0][c] - sides[1][c]);
        out.push_back(std::sqrt(sum / channels));
    }
    contrast.swap(out);
    return Status::success();
}

}  // namespace ccm
