// tests/test_segment_selection.cpp — segment selection of the error objective
// (ErrorMeshOptions::min_contrast, segment_contrasts; docs/error-mesh.md#segment-selection):
// the contrast across a segment, and the pipeline leaving the faint segments out of G with the
// guarantees checked on the kept ones.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "support/data_paths.hpp"

#include "ccm/coverage.hpp"
#include "ccm/error_mesh.hpp"
#include "ccm/io.hpp"
#include "ccm/pipeline.hpp"

#include <cmath>
#include <limits>
#include <vector>

using namespace ccm;

namespace {

// A W x H image, `channels` channels: value lo[c] left of the vertical line x = edge_x and hi[c]
// right of it, the pixels it crosses anti-aliased by exact area.
Image step_image(int w, int h, int channels, double edge_x, const double* lo, const double* hi) {
    Image im;
    REQUIRE(im.resize(w, h, channels, SampleType::u8).ok());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double right = std::min(1.0, std::max(0.0, x + 1 - edge_x));
            for (int c = 0; c < channels; ++c)
                im.bytes[(static_cast<std::size_t>(y) * w + x) * channels + c] =
                    static_cast<std::uint8_t>(std::lround(lo[c] + right * (hi[c] - lo[c])));
        }
    return im;
}

Segment segment(double ax, double ay, double bx, double by) {  // LSD's centre-origin frame
    Segment s;
    s.a = {ax - 0.5, ay - 0.5};
    s.b = {bx - 0.5, by - 0.5};
    return s;
}

}  // namespace

TEST_CASE("segment_contrasts: the difference of the two sides, in gray levels", "[merge]") {
    const double lo[3] = {50, 80, 80}, hi[3] = {150, 80, 110};
    const Image gray = step_image(40, 30, 1, 20.4, lo, hi);
    std::vector<double> c;
    const std::vector<Segment> segs = {segment(20.4, 5, 20.4, 25),   // on the edge
                                       segment(8, 5, 8, 25),         // inside the flat left part
                                       segment(-10, 5, -10, 25),     // outside the image
                                       segment(20.4, 25, 20.4, 5)};  // reversed: same contrast
    REQUIRE(segment_contrasts(gray.view(), segs, c).ok());
    REQUIRE(c.size() == 4);
    CHECK(c[0] == Approx(100.0).margin(1e-9));
    CHECK(c[1] == Approx(0.0).margin(1e-9));
    CHECK(std::isinf(c[2]));
    CHECK(c[3] == c[0]);

    // RGB: the root mean square over the channels, sqrt((100² + 0² + 30²) / 3).
    const Image rgb = step_image(40, 30, 3, 20.4, lo, hi);
    REQUIRE(segment_contrasts(rgb.view(), segs, c).ok());
    CHECK(c[0] == Approx(std::sqrt((100.0 * 100.0 + 30.0 * 30.0) / 3.0)).margin(1e-9));

    std::vector<Segment> bad = {segment(std::numeric_limits<double>::quiet_NaN(), 0, 1, 1)};
    CHECK(segment_contrasts(gray.view(), bad, c).code == StatusCode::invalid_argument);
    CHECK(c.empty());
}

TEST_CASE("min_contrast: faint segments leave G, the kept ones are covered and validated", "[merge]") {
    Image img;
    REQUIRE(load_image(ccm::test_support::repo_data("camera.pgm"), img).ok());
    PipelineOptions o;
    o.objective = MergeObjective::error;
    o.merge.target_faces = 300;
    o.validate = true;
    PipelineResult all;
    REQUIRE(run_pipeline(img.view(), o, all).ok());
    CHECK(all.dropped_segments.empty());

    o.error.min_contrast = 20.0;
    PipelineResult sel;
    REQUIRE(run_pipeline(img.view(), o, sel).ok());
    REQUIRE(sel.validation.ok());  // G of the kept segments, within eps of the mesh
    CHECK(sel.dropped_segments.size() > 10);
    CHECK(sel.segments.size() + sel.dropped_segments.size() == all.segments.size());
    REQUIRE(sel.dropped_segment_indices.size() == sel.dropped_segments.size());
    std::vector<double> contrast;
    REQUIRE(segment_contrasts(img.view(), all.segments, contrast).ok());
    std::size_t kept = 0, dropped = 0;
    for (std::size_t i = 0; i < all.segments.size(); ++i) {
        const bool is_dropped = dropped < sel.dropped_segment_indices.size() &&
                                sel.dropped_segment_indices[dropped] == i;
        INFO("segment " << i << " contrast " << contrast[i]);
        if (is_dropped) {
            CHECK(contrast[i] < 20.0);
            CHECK(sel.dropped_segments[dropped].a == all.segments[i].a);
            ++dropped;
        } else {
            CHECK(contrast[i] >= 20.0);
            REQUIRE(kept < sel.segments.size());
            CHECK(sel.segments[kept].a == all.segments[i].a);
            ++kept;
        }
    }
    CHECK(dropped == sel.dropped_segments.size());
    CHECK(sel.polygons.faces.size() == 300);

    // Faithful mode ignores it (the paper's G); a negative or NaN threshold is an error.
    o.objective = MergeObjective::faithful;
    PipelineResult faithful;
    REQUIRE(run_pipeline(img.view(), o, faithful).ok());
    CHECK(faithful.dropped_segments.empty());
    o.error.min_contrast = -1.0;
    CHECK(run_pipeline(img.view(), o, faithful).code == StatusCode::invalid_argument);
    o.error.min_contrast = std::numeric_limits<double>::quiet_NaN();
    CHECK(run_pipeline(img.view(), o, faithful).code == StatusCode::invalid_argument);
}
