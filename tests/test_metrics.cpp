// tests/test_metrics.cpp — the benchmark metrics (ccm/metrics.hpp, docs/metrics.md): known
// answers on tiny label images computed by hand, synthetic images whose partition is known
// exactly, the mesh boundary rasterisation, hostile label inputs, and the `ccm eval` / `ccm run`
// options that report them.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/coverage.hpp"
#include "ccm/io.hpp"
#include "ccm/metrics.hpp"
#include "ccm/mesh_io.hpp"
#include "ccm/render.hpp"
#include "support/coverage_image.hpp"
#include "support/rng.hpp"
#include "support/run_command.hpp"

#include <cmath>
#include <string>
#include <vector>

using namespace ccm;

namespace {


LabelImage make_labels(std::int32_t w, std::int32_t h, std::vector<std::uint32_t> l) {
    LabelImage out;
    out.width = w;
    out.height = h;
    out.labels = std::move(l);
    return out;
}

// Four faces tiling [0, 64] x [0, 48] along slanted lines (no edge on a pixel line), so that
// every boundary pixel is a mixed pixel with exact fractional coverage.
PolygonMesh slanted_partition() {
    PolygonMesh m;
    m.vertices = {{0, 0}, {20.3, 0}, {30.5, 24}, {40.7, 48}, {0, 48}, {64, 0}, {64, 30.2}, {64, 48}, {0, 19.6}};
    m.faces = {{0, 1, 2, 8}, {8, 2, 3, 4}, {1, 5, 6, 2}, {2, 6, 7, 3}};
    return m;
}

}  // namespace

TEST_CASE("metrics: known answers on a 4x2 label image computed by hand", "[metrics]") {
    // S: two 2x2 squares; G: a 3-wide and a 1-wide strip.
    const LabelImage s = make_labels(4, 2, {0, 0, 1, 1, 0, 0, 1, 1});
    const LabelImage g = make_labels(4, 2, {0, 0, 0, 1, 0, 0, 0, 1});
    const std::vector<std::uint8_t> pixels = {10, 10, 30, 50, 10, 10, 30, 50};
    const ImageView img = make_view_u8(pixels.data(), 4, 2, 1);
    MetricsOptions opt;
    opt.boundary_tolerance_px = 0;
    SegmentationScores sc;
    REQUIRE(score_labels(s, img, &g, opt, sc).ok());
    CHECK(sc.segments == 2);
    CHECK(sc.ground_truth_segments == 2);
    // μ = 25; total = 4·15² + 2·5² + 2·25² = 2200; between = 4·15² + 4·15² = 1800.
    CHECK(sc.explained_variation == Approx(1800.0 / 2200.0).epsilon(1e-14));
    CHECK(sc.explained_variation_gray == sc.explained_variation);
    // Two 2x2 squares: 4π·4 / 8² = π/4 each, weights 1/2.
    CHECK(sc.compactness == Approx(kPi / 4).epsilon(1e-14));
    // Overlaps: |S0∩G0| = 4, |S1∩G0| = 2, |S1∩G1| = 2.
    CHECK(sc.achievable_segmentation_accuracy == Approx(6.0 / 8.0).epsilon(1e-14));
    CHECK(sc.undersegmentation_error == Approx(4.0 / 8.0).epsilon(1e-14));
    // Boundaries: S at column 2, G at column 3 — one pixel apart.
    CHECK(sc.boundary_recall == 0.0);
    CHECK(sc.boundary_precision == 0.0);
    opt.boundary_tolerance_px = 1;
    REQUIRE(score_labels(s, img, &g, opt, sc).ok());
    CHECK(sc.boundary_recall == 1.0);
    CHECK(sc.boundary_precision == 1.0);
}

TEST_CASE("metrics: a 3x3 label image with an L-shaped segment", "[metrics]") {
    // S: label 7 = an L of 5 pixels, label 2 = a 2x2 square; G: one segment (no boundary).
    const LabelImage s = make_labels(3, 3, {7, 7, 7, 7, 2, 2, 7, 2, 2});
    const LabelImage g = make_labels(3, 3, std::vector<std::uint32_t>(9, 5));
    const std::vector<std::uint8_t> rgb(27, 100);
    SegmentationScores sc;
    REQUIRE(score_labels(s, make_view_u8(rgb.data(), 3, 3, 3), &g, MetricsOptions{}, sc).ok());
    // L: area 5, perimeter 12 → 4π·5/144; square: 4π·4/64.
    CHECK(sc.compactness == Approx(5.0 / 9 * 4 * kPi * 5 / 144 + 4.0 / 9 * 4 * kPi * 4 / 64).epsilon(1e-14));
    CHECK(sc.explained_variation == 1.0);  // a constant image has nothing to explain
    CHECK(sc.achievable_segmentation_accuracy == 1.0);
    CHECK(sc.undersegmentation_error == 0.0);  // every S_j lies inside G
    CHECK(sc.boundary_recall == 1.0);          // no ground-truth boundary to find
    CHECK(sc.boundary_precision == 0.0);       // every segment boundary pixel is a false one
    // Labels against themselves: perfect.
    REQUIRE(score_labels(s, make_view_u8(rgb.data(), 3, 3, 3), &s, MetricsOptions{}, sc).ok());
    CHECK((sc.boundary_recall == 1.0 && sc.boundary_precision == 1.0));
    CHECK((sc.achievable_segmentation_accuracy == 1.0 && sc.undersegmentation_error == 0.0));
}

TEST_CASE("metrics: mesh boundary pixels are the pixels its edges cross", "[metrics]") {
    PolygonMesh m;
    m.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    m.faces = {{0, 1, 2}, {0, 2, 3}};  // the diagonal from (0,0) to (4,4)
    std::vector<std::uint8_t> mask;
    REQUIRE(mesh_boundary_pixels(m, 4, 4, mask).ok());
    std::vector<std::uint8_t> want(16, 0);
    for (int i = 0; i < 4; ++i) want[i * 4 + i] = 1;
    CHECK(mask == want);
    // A vertical edge on the pixel line x = 2 marks column 2 (pixels are [x, x+1)); the image
    // border is no boundary.
    m.vertices = {{0, 0}, {2, 0}, {4, 0}, {4, 4}, {2, 4}, {0, 4}};
    m.faces = {{0, 1, 4, 5}, {1, 2, 3, 4}};
    REQUIRE(mesh_boundary_pixels(m, 4, 4, mask).ok());
    want.assign(16, 0);
    for (int y = 0; y < 4; ++y) want[y * 4 + 2] = 1;
    CHECK(mask == want);
    // A shallow slanted edge from (0, 1.5) to (4, 2.5) crosses rows 1 and 2 only where it is in them.
    m.vertices = {{0, 0}, {4, 0}, {4, 2.5}, {0, 1.5}, {4, 4}, {0, 4}};
    m.faces = {{0, 1, 2, 3}, {3, 2, 4, 5}};
    REQUIRE(mesh_boundary_pixels(m, 4, 4, mask).ok());
    want.assign(16, 0);
    for (int x = 0; x < 4; ++x) want[(x < 2 ? 1 : 2) * 4 + x] = 1;
    CHECK(mask == want);
    m.faces[0][0] = 99;
    CHECK(mesh_boundary_pixels(m, 4, 4, mask).code == StatusCode::invalid_argument);
}

TEST_CASE("metrics: a synthetic image whose partition is known exactly", "[metrics]") {
    const PolygonMesh mesh = slanted_partition();
    const std::int32_t w = 64, h = 48;
    Coverage cov;
    REQUIRE(compute_coverage(mesh, w, h, CoverageOptions{}, cov).ok());
    // The image: each face's colour with exact area anti-aliasing, plus uniform noise.
    const std::vector<double> colours = {40, 200, 120, 90};
    std::vector<float> img = testing::image_of_coverage(cov, colours);
    const std::vector<float> clean = img;
    testing::SplitMix64 rng(13);
    const double amplitude = 6.0;  // uniform in [-a, a]: variance a²/3
    for (float& v : img) v += static_cast<float>(rng.uniform(-amplitude, amplitude));
    // The ground truth is the partition itself, rasterised by largest coverage.
    LabelImage gt;
    gt.width = w;
    gt.height = h;
    REQUIRE(compute_labels(cov, gt.labels).ok());

    SegmentationScores sc;
    REQUIRE(score_mesh(mesh, cov, make_view_f32(img.data(), w, h, 1), &gt, MetricsOptions{}, sc).ok());
    CHECK(sc.segments == 4);
    CHECK(sc.boundary_recall == 1.0);
    CHECK(sc.boundary_precision == 1.0);
    CHECK(sc.achievable_segmentation_accuracy == 1.0);
    CHECK(sc.undersegmentation_error == 0.0);
    // EV = 1 − (noise variance) / (image variance), up to the sampling of the noise.
    double mean = 0, var = 0;
    for (float v : clean) mean += v;
    mean /= clean.size();
    for (float v : clean) var += (v - mean) * (v - mean);
    var /= clean.size();
    const double noise_var = amplitude * amplitude / 3;
    CHECK(sc.explained_variation == Approx(1.0 - noise_var / (var + noise_var)).margin(0.01));
    SegmentationScores noiseless;
    REQUIRE(score_mesh(mesh, cov, make_view_f32(clean.data(), w, h, 1), nullptr, MetricsOptions{}, noiseless).ok());
    // The image is in the mesh's model (I = Σ_j a_pj c_j): everything is explained, up to the
    // float rounding of the samples.
    CHECK(noiseless.explained_variation == Approx(1.0).margin(1e-9));
    CHECK_FALSE(noiseless.has_ground_truth);
    // Compactness from the exact polygons.
    double want = 0;
    for (const auto& f : mesh.faces) {
        double a = 0, p = 0;
        for (std::size_t k = 0; k < f.size(); ++k) {
            const Vec2 u = mesh.vertices[f[k]], v = mesh.vertices[f[(k + 1) % f.size()]];
            a += 0.5 * cross(u, v);
            p += std::hypot(v.x - u.x, v.y - u.y);
        }
        want += a / (w * h) * 4 * kPi * a / (p * p);
    }
    CHECK(sc.compactness == Approx(want).epsilon(1e-12));
    // The same partition scored as a label image agrees on the region metrics; its hard labels
    // cannot explain the anti-aliased boundary pixels, so its EV is lower.
    SegmentationScores as_labels;
    REQUIRE(score_labels(gt, make_view_f32(img.data(), w, h, 1), &gt, MetricsOptions{}, as_labels).ok());
    CHECK(as_labels.achievable_segmentation_accuracy == 1.0);
    CHECK(as_labels.explained_variation < sc.explained_variation);
    CHECK(as_labels.explained_variation > 0.97);
    // A ground truth shifted by 3 pixels loses boundary recall at tolerance 2 but not at 3.
    LabelImage shifted = gt;
    for (std::int32_t y = 0; y < h; ++y)
        for (std::int32_t x = 0; x < w; ++x) shifted.labels[y * w + x] = gt.labels[y * w + std::max(0, x - 3)];
    REQUIRE(score_mesh(mesh, cov, make_view_f32(img.data(), w, h, 1), &shifted, MetricsOptions{}, sc).ok());
    CHECK(sc.boundary_recall < 0.9);
    CHECK(sc.achievable_segmentation_accuracy < 1.0);
    CHECK(sc.undersegmentation_error > 0.0);
    MetricsOptions wide;
    wide.boundary_tolerance_px = 4;
    REQUIRE(score_mesh(mesh, cov, make_view_f32(img.data(), w, h, 1), &shifted, wide, sc).ok());
    CHECK(sc.boundary_recall == 1.0);
}

TEST_CASE("metrics: colour explained variation pools the channels", "[metrics]") {
    // Two halves, red and blue; S = the halves → EV 1 in colour. In gray, red (76) and blue (29)
    // differ too, so gray EV is 1 as well; one segment explains nothing.
    std::vector<std::uint8_t> rgb(4 * 2 * 3, 0);
    for (int p = 0; p < 8; ++p) rgb[p * 3 + ((p % 4) < 2 ? 0 : 2)] = 255;
    const ImageView img = make_view_u8(rgb.data(), 4, 2, 3);
    SegmentationScores sc;
    REQUIRE(score_labels(make_labels(4, 2, {0, 0, 1, 1, 0, 0, 1, 1}), img, nullptr, MetricsOptions{}, sc).ok());
    CHECK(sc.explained_variation == 1.0);
    CHECK(sc.explained_variation_gray == 1.0);
    REQUIRE(score_labels(make_labels(4, 2, std::vector<std::uint32_t>(8, 3)), img, nullptr, MetricsOptions{}, sc).ok());
    CHECK(sc.explained_variation == 0.0);
    CHECK(sc.explained_variation_gray == 0.0);
}

TEST_CASE("metrics: hostile label inputs are refused with a clear message", "[metrics]") {
    const std::vector<std::uint8_t> pixels(12, 0);
    const ImageView img = make_view_u8(pixels.data(), 4, 3, 1);
    SegmentationScores sc;
    // Wrong size.
    const LabelImage small = make_labels(3, 3, std::vector<std::uint32_t>(9, 0));
    Status st = score_labels(small, img, nullptr, MetricsOptions{}, sc);
    CHECK(st.code == StatusCode::invalid_argument);
    CHECK(st.message.find("3x3") != std::string::npos);
    CHECK(st.message.find("4x3") != std::string::npos);
    const LabelImage right = make_labels(4, 3, std::vector<std::uint32_t>(12, 0));
    st = score_labels(right, img, &small, MetricsOptions{}, sc);
    CHECK(st.code == StatusCode::invalid_argument);
    CHECK(st.message.find("ground truth") != std::string::npos);
    // Empty and inconsistent.
    CHECK(score_labels(LabelImage{}, img, nullptr, MetricsOptions{}, sc).code == StatusCode::invalid_argument);
    LabelImage broken = right;
    broken.labels.pop_back();
    CHECK(score_labels(broken, img, nullptr, MetricsOptions{}, sc).code == StatusCode::invalid_argument);
    MetricsOptions bad;
    bad.boundary_tolerance_px = -1;
    CHECK(score_labels(right, img, nullptr, bad, sc).code == StatusCode::invalid_argument);
    // Images as labels: one channel, integer samples only.
    LabelImage out;
    CHECK(labels_from_image(ImageView{}, out).code == StatusCode::invalid_argument);
    const std::vector<std::uint8_t> rgb(12 * 3, 0);
    st = labels_from_image(make_view_u8(rgb.data(), 4, 3, 3), out);
    CHECK(st.code == StatusCode::invalid_argument);
    CHECK(st.message.find("one channel") != std::string::npos);
    const std::vector<float> f(12, 1.0f);
    CHECK(labels_from_image(make_view_f32(f.data(), 4, 3, 1), out).code == StatusCode::invalid_argument);
}

TEST_CASE("metrics: 16-bit PNG label images keep their labels", "[metrics]") {
    Image img16;
    REQUIRE(img16.resize(3, 2, 1, SampleType::u16).ok());
    const std::uint16_t values[6] = {0, 1000, 65535, 65535, 1000, 0};
    for (int i = 0; i < 6; ++i) img16.u16_data()[i] = values[i];
    const std::string dir = ccm_test::make_temp_dir("metrics16");
    REQUIRE(write_image(img16.view(), dir + "/l.png").ok());
    LabelImage l;
    REQUIRE(load_label_image(dir + "/l.png", l).ok());
    CHECK((l.width == 3 && l.height == 2));
    CHECK(l.labels == std::vector<std::uint32_t>(values, values + 6));
    CHECK(load_label_image(dir + "/missing.png", l).code == StatusCode::io_error);
    REQUIRE(write_file(dir + "/empty.png", "").ok());
    CHECK_FALSE(load_label_image(dir + "/empty.png", l).ok());
}

TEST_CASE("metrics: BSDS .seg files, valid and malformed", "[metrics]") {
    const std::string header =
        "format ascii cr\ndate Thu Feb 06 2003\nimage 12003\nuser 1130\nwidth 4\nheight 2\nsegments 3\n"
        "gray 0\ninvert 0\nflipflop 0\ndata\n";
    LabelImage l;
    REQUIRE(parse_bsds_seg(header + "0 0 0 1\n2 0 2 3\r\n1 1 0 3\n", "t.seg", l).ok());
    CHECK((l.width == 4 && l.height == 2));
    CHECK(l.labels == std::vector<std::uint32_t>{0, 0, 2, 2, 1, 1, 1, 1});
    const auto fails = [&](const std::string& text, const char* words) {
        LabelImage out;
        const Status st = parse_bsds_seg(text, "t.seg", out);
        INFO(text);
        CHECK(st.code == StatusCode::decode_error);
        CHECK(st.message.find(words) != std::string::npos);
        CHECK(out.labels.empty());
    };
    fails("", "no 'data'");
    fails("width 4\nheight 2\n", "no 'data'");
    fails("width 4\ndata\n", "width and height");
    fails(header + "0 0 0 1\n2 0 2 3\n", "4 pixels have no label");
    fails(header + "0 0 0 3\n1 1 0 3\n1 1 3 3\n", "labelled twice");
    fails(header + "0 0 0 4\n1 1 0 3\n", "outside");
    fails(header + "0 2 0 3\n", "outside");
    fails(header + "0 0 2 1\n", "outside");
    fails(header + "3 0 0 3\n1 1 0 3\n", "out of range");
    fails(header + "0 0 0\n", "expected");
    fails(header + "0 0 0 3 junk\n", "expected");
    fails("width 4\nheight 2\nflipflop 1\ndata\n0 0 0 3\n0 1 0 3\n", "flipflop");
    CHECK(parse_bsds_seg("width 100000000\nheight 100000000\ndata\n", "t.seg", l).code == StatusCode::limit_exceeded);
}

#ifdef CCM_EXE
TEST_CASE("metrics: ccm eval --labels / --gt and ccm run --gt write the metric keys", "[metrics][cli]") {
    using ccm_test::run_command;
    using ccm_test::shell_quote;
    const std::string dir = ccm_test::make_temp_dir("metrics_cli");
    const std::string exe = shell_quote(CCM_EXE);
    // An 8x6 image of two halves; labels = the halves; ground truth as a .seg file.
    Image photo;
    REQUIRE(photo.resize(8, 6, 1, SampleType::u8).ok());
    Image lab;
    REQUIRE(lab.resize(8, 6, 1, SampleType::u8).ok());
    std::string seg = "width 8\nheight 6\nsegments 2\ndata\n";
    for (int y = 0; y < 6; ++y) {
        for (int x = 0; x < 8; ++x) {
            photo.u8_data()[y * 8 + x] = x < 4 ? 30 : 220;
            lab.u8_data()[y * 8 + x] = x < 4 ? 0 : 1;
        }
        seg += "0 " + std::to_string(y) + " 0 3\n1 " + std::to_string(y) + " 4 7\n";
    }
    REQUIRE(write_image(photo.view(), dir + "/img.png").ok());
    REQUIRE(write_image(lab.view(), dir + "/lab.png").ok());
    REQUIRE(write_file(dir + "/gt.seg", seg).ok());
    const std::string img = shell_quote(dir + "/img.png");
    auto r = run_command(exe + " eval " + img + " --labels " + shell_quote(dir + "/lab.png") + " --gt " +
                             shell_quote(dir + "/gt.seg") + " --json " + shell_quote(dir + "/l.json"),
                         true);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    std::vector<std::uint8_t> bytes;
    REQUIRE(read_file(dir + "/l.json", bytes).ok());
    std::string json(bytes.begin(), bytes.end());
    for (const char* key : {"\"explained_variation\":1,", "\"compactness\":", "\"boundary_recall\":1,",
                            "\"boundary_precision\":1,", "\"undersegmentation_error\":0,",
                            "\"achievable_segmentation_accuracy\":1,"})
        CHECK(json.find(key) != std::string::npos);
    // The same two halves as a mesh.
    PolygonMesh m;
    m.vertices = {{0, 0}, {4, 0}, {8, 0}, {8, 6}, {4, 6}, {0, 6}};
    m.faces = {{0, 1, 4, 5}, {1, 2, 3, 4}};
    std::string off;
    REQUIRE(write_off(m, off).ok());
    REQUIRE(write_file(dir + "/m.off", off).ok());
    r = run_command(exe + " eval " + img + " " + shell_quote(dir + "/m.off") + " --gt " + shell_quote(dir + "/lab.png"),
                    true);
    REQUIRE(r.exit_code == 0);
    REQUIRE(read_file(dir + "/m.json", bytes).ok());
    json.assign(bytes.begin(), bytes.end());
    CHECK(json.find("\"boundary_recall\":1,") != std::string::npos);
    CHECK(json.find("\"achievable_segmentation_accuracy\":1,") != std::string::npos);
    // Hostile: a ground truth of the wrong size is a failure naming both sizes; a bare --labels
    // before the mesh still asks for label files.
    Image wrong;
    REQUIRE(wrong.resize(5, 6, 1, SampleType::u8).ok());
    REQUIRE(write_image(wrong.view(), dir + "/wrong.png").ok());
    r = run_command(exe + " eval " + img + " " + shell_quote(dir + "/m.off") + " --gt " +
                        shell_quote(dir + "/wrong.png"), true);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("5x6") != std::string::npos);
    r = run_command(exe + " eval " + img + " --labels " + shell_quote(dir + "/m.off"), true);
    CHECK(r.exit_code == 0);
    CHECK(read_file(dir + "/m-labels.png", bytes).ok());
    // ccm run --gt puts the metrics into the run's JSON.
    r = run_command(exe + " run " + img + " -o " + shell_quote(dir + "/run") + " --no-images -Q --gt " +
                        shell_quote(dir + "/gt.seg"), true);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    REQUIRE(read_file(dir + "/run.json", bytes).ok());
    json.assign(bytes.begin(), bytes.end());
    for (const char* key : {"\"explained_variation\":", "\"compactness\":", "\"boundary_recall\":",
                            "\"boundary_precision\":", "\"undersegmentation_error\":",
                            "\"achievable_segmentation_accuracy\":"})
        CHECK(json.find(key) != std::string::npos);
}
#endif  // CCM_EXE
