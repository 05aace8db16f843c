// tests/fuzz/fuzz_pipeline.cpp — libFuzzer harness: run_pipeline (ccm/pipeline.hpp) on small
// images with options varied inside their documented ranges, every stage's validator checked on
// every successful run. The first 16 bytes are options (see read_options); byte 16 picks the
// image: raw samples (size, channels and sample type from its bits, the rest of the input as the
// samples, repeated) or, with its top bit set, the rest decoded as an image file.
// SPDX-License-Identifier: MIT
#include "fuzz_common.hpp"

#include "ccm/io.hpp"
#include "ccm/pipeline.hpp"

#include <cmath>
#include <cstring>
#include <string>

namespace {

constexpr std::int32_t kMaxSide = 24;  // small images: ~10^5 runs in minutes

ccm::PipelineOptions read_options(ccm::fuzz::ByteReader& b) {
    ccm::PipelineOptions o;
    o.validate = true;
    o.lsd.scale = b.range(0.3, 1.5);
    o.lsd.sigma_scale = b.range(0.3, 1.0);
    o.lsd.quant = b.range(0.5, 4.0);
    o.lsd.angle_tolerance_deg = b.range(5.0, 60.0);
    o.lsd.log_eps = b.range(-2.0, 3.0);
    o.lsd.density_threshold = b.range(0.1, 1.0);
    o.lsd.n_bins = 16 + 8 * b.byte();
    const double eps = b.range(0.5, 8.0);  // Min Distance, shared by G and the merge as in `ccm run`
    o.pslg.min_distance_px = eps;
    o.pslg.min_graph_angle_deg = b.range(5.0, 90.0);
    o.pslg.cut_fraction = b.range(0.05, 0.95);
    o.pslg.vertex_clearance_px = b.range(0.01, 1.0) * o.pslg.cut_fraction * eps;  // in (0, r]
    const double angle = b.range(0.0, 34.0);
    o.min_angle_deg = angle;
    const std::uint8_t steiner = b.byte();
    o.refine.max_steiner_points = steiner == 255 ? 0 : 8u * steiner;  // 0: automatic
    const std::uint8_t flags = b.byte();
    o.merge.perturb = (flags & 1u) != 0;
    o.merge.perturb_distance_px = eps;
    o.merge.split_stars = (flags & 2u) != 0;
    o.refine.use_offcentres = (flags & 4u) != 0;
    o.refine.encroachment = (flags & 8u) != 0 ? ccm::Encroachment::diametral_circle : ccm::Encroachment::diametral_lens;
    o.fit_colors = (flags & 16u) == 0;
    o.merge.target_faces = (flags & 32u) != 0 ? b.byte() : 0;
    o.limits.max_dimension = kMaxSide;
    o.limits.max_pixels = kMaxSide * kMaxSide;
    return o;
}

// An image from raw samples: the rest of the input, repeated to fill it (zeros when empty).
ccm::Image raw_image(std::uint8_t shape, std::uint8_t dims, const std::uint8_t* data, std::size_t size) {
    static constexpr ccm::SampleType kTypes[3] = {ccm::SampleType::u8, ccm::SampleType::u16, ccm::SampleType::f32};
    ccm::Image img;
    const std::int32_t w = 1 + (dims & 15u) + (shape & 7u);      // 1..23
    const std::int32_t h = 1 + (dims >> 4) + ((shape >> 3) & 7u);  // 1..23
    const std::int32_t channels = 1 + ((shape >> 6) & 1u) * 2;    // gray or RGB
    const ccm::SampleType type = kTypes[(dims + shape) % 3];
    if (!img.resize(w, h, channels, type)) return {};
    for (std::size_t i = 0; i < img.bytes.size(); ++i) img.bytes[i] = size ? data[i % size] : 0;
    if (type == ccm::SampleType::f32) {
        // Any finite float is valid input; keep NaN and infinity out (they are refused, tested).
        float* f = img.f32_data();
        for (std::size_t i = 0; i < img.bytes.size() / 4; ++i)
            if (!std::isfinite(f[i])) f[i] = 0.0f;
    }
    return img;
}

void require_stage_guarantees(const ccm::PipelineOptions& o, const ccm::PipelineResult& r) {
    ccm::PslgOptions popt = o.pslg;
    popt.limits = o.limits;
    const ccm::PslgReport g = ccm::validate_pslg(r.graph, r.width, r.height, popt, r.segments);
    if (!g.ok()) std::fprintf(stderr, "fuzz: validate_pslg failed\n");
    FUZZ_REQUIRE(g.ok(), "pslg: G is planar, clean and covers the segments");
    const ccm::TriangulationReport t = ccm::validate_triangulation(r.triangles);
    if (!t.ok()) std::fprintf(stderr, "fuzz: %s\n", t.first_problem().c_str());
    FUZZ_REQUIRE(t.ok(), "refine: a valid constrained Delaunay triangulation");
    FUZZ_REQUIRE(r.validation.ok(), "merge: a valid convex mesh (validate_convex_mesh)");
    if (o.fit_colors) {
        FUZZ_REQUIRE(std::isfinite(r.nrms) && r.nrms >= 0.0, "nRMS finite");
        FUZZ_REQUIRE(r.fit.colors.size() == r.polygons.faces.size() * std::size_t(r.fit.channels), "a colour per face");
        for (double c : r.fit.colors) FUZZ_REQUIRE(std::isfinite(c), "finite colours");
    }
}

bool same_bits(const void* a, const void* b, std::size_t n) { return n == 0 || std::memcmp(a, b, n) == 0; }

bool same_result(const ccm::PipelineResult& a, const ccm::PipelineResult& b) {
    return a.polygons.faces == b.polygons.faces && a.polygons.vertices.size() == b.polygons.vertices.size() &&
           same_bits(a.polygons.vertices.data(), b.polygons.vertices.data(), a.polygons.vertices.size() * sizeof(ccm::Vec2)) &&
           a.fit.colors.size() == b.fit.colors.size() &&
           same_bits(a.fit.colors.data(), b.fit.colors.data(), a.fit.colors.size() * sizeof(double)) &&
           same_bits(&a.nrms, &b.nrms, sizeof(double));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    ccm::fuzz::ByteReader bytes(data, size);
    const ccm::PipelineOptions options = read_options(bytes);
    const std::uint8_t shape = bytes.byte();
    const std::uint8_t dims = bytes.byte();
    ccm::Image image;
    if ((shape & 0x80u) != 0) {
        if (!ccm::load_image_from_memory(bytes.rest(), bytes.rest_size(), image, options.limits, "fuzz")) return 0;
    } else {
        image = raw_image(shape, dims, bytes.rest(), bytes.rest_size());
    }
    ccm::PipelineResult result;
    const ccm::Status st = ccm::run_pipeline(image.view(), options, result);
    if (!st) {
        if (st.code == ccm::StatusCode::internal_error) std::fprintf(stderr, "fuzz: %s\n", st.message.c_str());
        FUZZ_REQUIRE(st.code != ccm::StatusCode::internal_error, "run_pipeline: no internal_error");
        return 0;
    }
    require_stage_guarantees(options, result);
    if ((dims & 0x0Fu) == 0x0Fu) {  // now and then: same input bits, same output bits
        ccm::PipelineResult again;
        FUZZ_REQUIRE(ccm::run_pipeline(image.view(), options, again).ok(), "a second run succeeds");
        FUZZ_REQUIRE(same_result(result, again), "run_pipeline is deterministic");
    }
    return 0;
}
