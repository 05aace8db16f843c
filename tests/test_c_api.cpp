// tests/test_c_api.cpp — the C API (ccm/ccm.h): every function, against the C++ functions it wraps
// (same bits), and its error paths (NULL pointers, bad sizes, bad options, unreadable files).
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/ccm.h"
#include "ccm/io.hpp"
#include "ccm/mesh_io.hpp"
#include "ccm/pipeline.hpp"
#include "ccm/render.hpp"
#include "support/run_command.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace {

struct Deleter {
    void operator()(ccm_context* p) const { ccm_context_free(p); }
    void operator()(ccm_image* p) const { ccm_image_free(p); }
    void operator()(ccm_result* p) const { ccm_result_free(p); }
    void operator()(ccm_segments* p) const { ccm_segments_free(p); }
    void operator()(ccm_triangulation* p) const { ccm_triangulation_free(p); }
};
template <class T>
using Handle = std::unique_ptr<T, Deleter>;

std::string source_dir() {
#ifdef CCM_SOURCE_DIR
    return CCM_SOURCE_DIR;
#else
    return ".";
#endif
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// A small RGB scene LSD finds segments in: a gradient, a dark rectangle and a bright triangle.
ccm::Image scene(std::int32_t w, std::int32_t h) {
    ccm::Image img;
    REQUIRE(img.resize(w, h, 3, ccm::SampleType::u8).ok());
    for (std::int32_t y = 0; y < h; ++y) {
        for (std::int32_t x = 0; x < w; ++x) {
            std::uint8_t* p = img.u8_data() + (static_cast<std::size_t>(y) * w + x) * 3;
            int v = 60 + x + y / 2;
            if (x > w / 5 && x < w / 2 && y > h / 4 && y < 3 * h / 4) v = 20;
            if (y > h / 5 && 2 * (x - w / 2) > y && 2 * (w - x) > y) v = 230;
            p[0] = static_cast<std::uint8_t>(v);
            p[1] = static_cast<std::uint8_t>(255 - v);
            p[2] = static_cast<std::uint8_t>((v * 3) % 256);
        }
    }
    return img;
}

/// The scene as a C API image (copied through ccm_image_create).
Handle<ccm_image> c_image(const ccm::Image& img) {
    ccm_image* out = nullptr;
    REQUIRE(ccm_image_create(nullptr, img.bytes.data(), img.width, img.height, img.channels,
                             static_cast<std::ptrdiff_t>(img.width) * img.channels, CCM_U8, &out) == CCM_OK);
    return Handle<ccm_image>(out);
}

Handle<ccm_result> c_run(ccm_context* ctx, const ccm_image* image, const ccm_options* options) {
    ccm_result* out = nullptr;
    const ccm_status st = ccm_run(ctx, image, options, &out);
    INFO(ccm_context_message(ctx));
    REQUIRE(st == CCM_OK);
    return Handle<ccm_result>(out);
}

std::string read_text(const std::string& path) {
    std::vector<std::uint8_t> bytes;
    REQUIRE(ccm::read_file(path, bytes).ok());
    return std::string(bytes.begin(), bytes.end());
}

}  // namespace

TEST_CASE("c api: status names, version, contexts", "[c_api]") {
    CHECK(std::string(ccm_status_name(CCM_OK)) == "ok");
    CHECK(std::string(ccm_status_name(CCM_INVALID_ARGUMENT)) == "invalid_argument");
    CHECK(std::string(ccm_status_name(CCM_OUT_OF_MEMORY)) == "out_of_memory");
    CHECK(std::string(ccm_status_name(99)) == "unknown");
    CHECK(std::string(ccm_version()) == "0.1.0");
    CHECK(ccm_c_api_version() == CCM_C_API_VERSION);
    CHECK(std::string(ccm_context_message(nullptr)).empty());
    ccm_context_free(nullptr);  // accepted, as every *_free
    ccm_image_free(nullptr);
    ccm_result_free(nullptr);
    ccm_segments_free(nullptr);
    ccm_triangulation_free(nullptr);

    // A failing call leaves its message; the next successful call clears it.
    Handle<ccm_context> ctx(ccm_context_new());
    REQUIRE(ctx);
    ccm_image* image = nullptr;
    CHECK(ccm_image_load(ctx.get(), "/no/such/dir/photo.png", &image) == CCM_IO_ERROR);
    CHECK(image == nullptr);
    CHECK(contains(ccm_context_message(ctx.get()), "/no/such/dir/photo.png"));
    int32_t w = 0;
    const Handle<ccm_image> img = c_image(scene(20, 10));
    CHECK(ccm_image_info(ctx.get(), img.get(), &w, nullptr, nullptr, nullptr) == CCM_OK);
    CHECK(w == 20);
    CHECK(std::string(ccm_context_message(ctx.get())).empty());
}

TEST_CASE("c api: messages live in the context, one per thread", "[c_api]") {
    // Two threads fail on different files at the same time; each context keeps its own message.
    std::string messages[2];
    std::thread threads[2];
    for (int t = 0; t < 2; ++t) {
        threads[t] = std::thread([t, &messages] {
            Handle<ccm_context> ctx(ccm_context_new());
            const std::string path = "/no/such/file" + std::to_string(t) + ".png";
            for (int i = 0; i < 50; ++i) {
                ccm_image* image = nullptr;
                if (ccm_image_load(ctx.get(), path.c_str(), &image) != CCM_IO_ERROR) return;
                if (!contains(ccm_context_message(ctx.get()), path)) return;
            }
            messages[t] = ccm_context_message(ctx.get());
        });
    }
    for (std::thread& t : threads) t.join();
    CHECK(contains(messages[0], "file0.png"));
    CHECK(contains(messages[1], "file1.png"));
}

TEST_CASE("c api: images from a caller's buffer (stride, channels, u8/u16/f32) and from files", "[c_api]") {
    Handle<ccm_context> ctx(ccm_context_new());
    // A padded 16-bit buffer: 5 x 3 pixels of 2 channels, rows 32 bytes apart.
    std::vector<std::uint16_t> u16(16 * 3, 0xDEAD);
    for (int y = 0; y < 3; ++y)
        for (int i = 0; i < 10; ++i) u16[y * 16 + i] = static_cast<std::uint16_t>(1000 * y + i);
    ccm_image* raw = nullptr;
    REQUIRE(ccm_image_create(ctx.get(), u16.data(), 5, 3, 2, 32, CCM_U16, &raw) == CCM_OK);
    Handle<ccm_image> image(raw);
    u16.assign(u16.size(), 0);  // the image is a copy
    int32_t w = 0, h = 0, c = 0;
    ccm_sample_type type = CCM_U8;
    REQUIRE(ccm_image_info(ctx.get(), image.get(), &w, &h, &c, &type) == CCM_OK);
    CHECK((w == 5 && h == 3 && c == 2 && type == CCM_U16));

    const std::string dir = ccm_test::make_temp_dir("c_api_image");
    REQUIRE(ccm_image_write(ctx.get(), image.get(), (dir + "/gray16.png").c_str()) == CCM_OK);
    ccm::Image back;
    REQUIRE(ccm::load_image(dir + "/gray16.png", back).ok());
    REQUIRE((back.width == 5 && back.height == 3 && back.channels == 2 && back.type == ccm::SampleType::u16));
    CHECK(back.u16_data()[2 * 5 + 3] == 1003);  // row 1, sample 3: the copy kept the stride right

    const float f32[4] = {0.0f, 64.0f, 128.0f, 255.0f};
    REQUIRE(ccm_image_create(ctx.get(), f32, 2, 2, 1, 8, CCM_F32, &raw) == CCM_OK);
    image.reset(raw);
    REQUIRE(ccm_image_info(ctx.get(), image.get(), nullptr, nullptr, nullptr, &type) == CCM_OK);
    CHECK(type == CCM_F32);

    ccm_image* loaded = nullptr;
    REQUIRE(ccm_image_load(ctx.get(), (source_dir() + "/examples/data/camera.png").c_str(), &loaded) == CCM_OK);
    image.reset(loaded);
    REQUIRE(ccm_image_info(ctx.get(), image.get(), &w, &h, &c, nullptr) == CCM_OK);
    CHECK((w == 512 && h == 512));

    SECTION("error paths") {
        const std::uint8_t px[64] = {};
        ccm_image* out = nullptr;
        CHECK(ccm_image_create(ctx.get(), nullptr, 4, 4, 1, 4, CCM_U8, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_create(ctx.get(), px, 4, 4, 1, 4, CCM_U8, nullptr) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_create(ctx.get(), px, 0, 4, 1, 4, CCM_U8, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_create(ctx.get(), px, 4, -1, 1, 4, CCM_U8, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_create(ctx.get(), px, 4, 4, 5, 20, CCM_U8, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_create(ctx.get(), px, 4, 4, 1, 3, CCM_U8, &out) == CCM_INVALID_ARGUMENT);
        CHECK(contains(ccm_context_message(ctx.get()), "stride"));
        CHECK(ccm_image_create(ctx.get(), px, 4, 4, 1, 4, 7, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_create(ctx.get(), px, 4, 4, 1, 4, -1, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_create(ctx.get(), px, 1 << 20, 1 << 20, 1, 1 << 20, CCM_U8, &out) == CCM_LIMIT_EXCEEDED);
        CHECK(out == nullptr);

        CHECK(ccm_image_load(ctx.get(), nullptr, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_load(ctx.get(), "x.png", nullptr) == CCM_INVALID_ARGUMENT);
        const std::string junk = dir + "/junk.png";
        REQUIRE(ccm::write_file(junk, std::string("not an image at all")).ok());
        CHECK(ccm_image_load(ctx.get(), junk.c_str(), &out) == CCM_DECODE_ERROR);
        CHECK(out == nullptr);

        CHECK(ccm_image_info(ctx.get(), nullptr, &w, &h, &c, &type) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_write(ctx.get(), nullptr, "a.png") == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_write(ctx.get(), image.get(), nullptr) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_write(ctx.get(), image.get(), (dir + "/a.jpeg").c_str()) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_image_write(ctx.get(), image.get(), "/no/such/dir/a.png") == CCM_IO_ERROR);
    }
}

TEST_CASE("c api: options init gives the C++ defaults; bad options are refused", "[c_api]") {
    ccm_options o;
    REQUIRE(ccm_options_init(&o, sizeof o) == CCM_OK);
    const ccm::PipelineOptions p;
    CHECK(o.struct_size == sizeof o);
    CHECK(o.lsd_scale == p.lsd.scale);
    CHECK(o.lsd_n_bins == p.lsd.n_bins);
    CHECK(o.min_distance_px == p.pslg.min_distance_px);
    CHECK(o.min_graph_angle_deg == p.pslg.min_graph_angle_deg);
    CHECK(o.cut_fraction == p.pslg.cut_fraction);
    CHECK(o.min_angle_deg == p.min_angle_deg);
    CHECK(o.target_faces == 0);
    CHECK(o.fit_colors == 1);
    CHECK(o.validate == (p.validate ? 1 : 0));
    CHECK(o.max_pixels == p.limits.max_pixels);
    CHECK(ccm_options_init(nullptr, sizeof o) == CCM_INVALID_ARGUMENT);
    CHECK(ccm_options_init(&o, sizeof o + 8) == CCM_INVALID_ARGUMENT);  // a newer ccm.h
    CHECK(ccm_options_init(&o, 0) == CCM_INVALID_ARGUMENT);

    // An older, shorter struct: only its prefix is written.
    unsigned char buffer[sizeof(ccm_options) + 16];
    std::memset(buffer, 0xAB, sizeof buffer);
    const std::size_t old_size = offsetof(ccm_options, lsd_quant);
    REQUIRE(ccm_options_init(reinterpret_cast<ccm_options*>(buffer), old_size) == CCM_OK);
    CHECK(buffer[old_size] == 0xAB);

    Handle<ccm_context> ctx(ccm_context_new());
    const Handle<ccm_image> image = c_image(scene(48, 32));
    ccm_result* out = nullptr;
    const auto refused = [&](const ccm_options& bad, const char* words) {
        const ccm_status st = ccm_run(ctx.get(), image.get(), &bad, &out);
        INFO(ccm_context_message(ctx.get()));
        CHECK(st == CCM_INVALID_ARGUMENT);
        CHECK(contains(ccm_context_message(ctx.get()), words));
        CHECK(out == nullptr);
    };
    ccm_options bad = o;
    bad.struct_size = 0;
    refused(bad, "struct_size");
    bad = o;
    bad.struct_size = sizeof o + 1;
    refused(bad, "struct_size");
    bad = o;
    bad.perturb = 2;
    refused(bad, "0 or 1");
    bad = o;
    bad.max_pixels = 0;
    refused(bad, "max_pixels");
    bad = o;
    bad.lsd_scale = -1.0;
    refused(bad, "lsd");
    bad = o;
    bad.min_distance_px = std::numeric_limits<double>::quiet_NaN();
    refused(bad, "pslg");
    bad = o;
    bad.max_pixels = 100;  // smaller than the image
    CHECK(ccm_run(ctx.get(), image.get(), &bad, &out) == CCM_LIMIT_EXCEEDED);

    // A caller with an older ccm.h (struct_size covering only the LSD fields) gets the defaults
    // for the rest: the same result as with the full struct.
    ccm_options prefix = o;
    prefix.struct_size = offsetof(ccm_options, min_distance_px);
    prefix.min_distance_px = 99.0;  // beyond its struct_size: not read
    const Handle<ccm_result> a = c_run(ctx.get(), image.get(), &prefix);
    const Handle<ccm_result> b = c_run(ctx.get(), image.get(), nullptr);
    ccm_mesh ma, mb;
    REQUIRE(ccm_result_mesh(ctx.get(), a.get(), &ma) == CCM_OK);
    REQUIRE(ccm_result_mesh(ctx.get(), b.get(), &mb) == CCM_OK);
    CHECK(ma.face_count == mb.face_count);
    CHECK(std::memcmp(ma.vertices, mb.vertices, 2 * ma.vertex_count * sizeof(double)) == 0);
}

TEST_CASE("c api: ccm_run gives what run_pipeline gives, bit for bit", "[c_api]") {
    Handle<ccm_context> ctx(ccm_context_new());
    const ccm::Image img = scene(96, 64);
    const Handle<ccm_image> image = c_image(img);
    ccm_options o;
    REQUIRE(ccm_options_init(&o, sizeof o) == CCM_OK);
    o.min_angle_deg = 25.0;
    o.target_faces = 0;
    o.validate = 1;
    const Handle<ccm_result> result = c_run(ctx.get(), image.get(), &o);

    ccm::PipelineOptions p;
    p.min_angle_deg = 25.0;
    p.validate = true;
    ccm::PipelineResult want;
    REQUIRE(ccm::run_pipeline(img.view(), p, want).ok());

    ccm_mesh mesh;
    REQUIRE(ccm_result_mesh(ctx.get(), result.get(), &mesh) == CCM_OK);
    REQUIRE(mesh.vertex_count == want.polygons.vertices.size());
    REQUIRE(mesh.face_count == want.polygons.faces.size());
    REQUIRE(mesh.face_count > 1);
    for (std::size_t v = 0; v < mesh.vertex_count; ++v) {
        CHECK(mesh.vertices[2 * v] == want.polygons.vertices[v].x);
        CHECK(mesh.vertices[2 * v + 1] == want.polygons.vertices[v].y);
    }
    CHECK(mesh.face_offsets[0] == 0);
    for (std::size_t f = 0; f < mesh.face_count; ++f) {
        const std::vector<std::uint32_t> face(mesh.face_vertices + mesh.face_offsets[f],
                                              mesh.face_vertices + mesh.face_offsets[f + 1]);
        CHECK(face == want.polygons.faces[f]);
    }
    REQUIRE(mesh.constrained_edge_count == want.polygons.constrained_edges.size());
    for (std::size_t e = 0; e < mesh.constrained_edge_count; ++e) {
        CHECK(mesh.constrained_edges[2 * e] == want.polygons.constrained_edges[e].first);
        CHECK(mesh.constrained_edges[2 * e + 1] == want.polygons.constrained_edges[e].second);
    }

    const double* colors = nullptr;
    std::size_t count = 0;
    int32_t channels = 0;
    REQUIRE(ccm_result_colors(ctx.get(), result.get(), &colors, &count, &channels) == CCM_OK);
    CHECK(channels == 3);
    REQUIRE(count == want.fit.colors.size());
    CHECK(std::vector<double>(colors, colors + count) == want.fit.colors);

    ccm_stats s;
    REQUIRE(ccm_result_stats(ctx.get(), result.get(), &s, sizeof s) == CCM_OK);
    CHECK((s.width == 96 && s.height == 64 && s.channels == 3));
    CHECK(s.segments == want.segments.size());
    CHECK(s.graph_vertices == want.graph.vertices.size());
    CHECK(s.graph_edges == want.graph.segments.size());
    CHECK(s.triangles == want.triangles.triangles.size());
    CHECK(s.steiner_points == want.refine_report.steiner_points);
    CHECK(s.faces == mesh.face_count);
    CHECK(s.vertices == mesh.vertex_count);
    CHECK(s.min_angle_deg == want.min_angle_deg);
    CHECK(s.min_angle_deg >= 25.0 - 1e-9);
    CHECK(s.nrms == want.nrms);
    CHECK(s.nrms_rgb == want.nrms_rgb);
    CHECK(s.refine_budget_exhausted == 0);
    CHECK(s.time_total_ms >= s.time_lsd_ms);
    CHECK(s.time_triangulate_ms >= s.time_refine_ms);

    // A shorter ccm_stats (an older ccm.h) gets its prefix only.
    unsigned char buffer[sizeof(ccm_stats) + 8];
    std::memset(buffer, 0xCD, sizeof buffer);
    REQUIRE(ccm_result_stats(ctx.get(), result.get(), reinterpret_cast<ccm_stats*>(buffer),
                             offsetof(ccm_stats, segments)) == CCM_OK);
    CHECK(buffer[offsetof(ccm_stats, segments)] == 0xCD);

    SECTION("target_faces stops the merge at exactly that many faces") {
        o.target_faces = mesh.face_count + 7;
        const Handle<ccm_result> larger = c_run(ctx.get(), image.get(), &o);
        REQUIRE(ccm_result_stats(ctx.get(), larger.get(), &s, sizeof s) == CCM_OK);
        CHECK(s.faces == mesh.face_count + 7);
    }
    SECTION("error paths") {
        ccm_result* out = nullptr;
        CHECK(ccm_run(ctx.get(), nullptr, &o, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_run(ctx.get(), image.get(), &o, nullptr) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_run(nullptr, nullptr, &o, &out) == CCM_INVALID_ARGUMENT);  // no context: code only
        CHECK(ccm_result_mesh(ctx.get(), nullptr, &mesh) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_mesh(ctx.get(), result.get(), nullptr) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_colors(ctx.get(), nullptr, &colors, &count, &channels) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_colors(ctx.get(), result.get(), nullptr, &count, &channels) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_colors(ctx.get(), result.get(), &colors, nullptr, &channels) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_colors(ctx.get(), result.get(), &colors, &count, nullptr) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_stats(ctx.get(), nullptr, &s, sizeof s) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_stats(ctx.get(), result.get(), nullptr, sizeof s) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_stats(ctx.get(), result.get(), &s, 0) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_stats(ctx.get(), result.get(), &s, sizeof s + 8) == CCM_INVALID_ARGUMENT);
    }
}

TEST_CASE("c api: rendering into a caller's buffer and writing OFF, SVG, PNG", "[c_api]") {
    Handle<ccm_context> ctx(ccm_context_new());
    const ccm::Image img = scene(64, 40);
    const Handle<ccm_image> image = c_image(img);
    const Handle<ccm_result> result = c_run(ctx.get(), image.get(), nullptr);
    ccm::PipelineResult want;
    REQUIRE(ccm::run_pipeline(img.view(), ccm::PipelineOptions{}, want).ok());

    int32_t w = 0, h = 0;
    REQUIRE(ccm_result_render_size(ctx.get(), result.get(), 1.5, &w, &h) == CCM_OK);
    CHECK((w == 96 && h == 60));
    ccm::Image rendered;
    REQUIRE(ccm::render_mesh(want.polygons, 64, 40, want.fit.colors, 3, w, h, ccm::RenderOptions{}, rendered).ok());
    // Rows padded to 300 bytes; the padding must stay untouched.
    const std::ptrdiff_t stride = 300;
    std::vector<std::uint8_t> buffer(static_cast<std::size_t>(stride) * h, 0x77);
    REQUIRE(ccm_result_render(ctx.get(), result.get(), w, h, buffer.data(), stride, buffer.size()) == CCM_OK);
    bool same = true, padding_kept = true;
    for (int32_t y = 0; y < h; ++y) {
        same = same && std::memcmp(&buffer[y * stride], &rendered.bytes[static_cast<std::size_t>(y) * w * 3], w * 3) == 0;
        for (std::ptrdiff_t x = w * 3; x < stride; ++x) padding_kept = padding_kept && buffer[y * stride + x] == 0x77;
    }
    CHECK(same);
    CHECK(padding_kept);
    // The smallest buffer that holds the image: the last row without its padding.
    const std::size_t tight = static_cast<std::size_t>(stride) * (h - 1) + w * 3;
    CHECK(ccm_result_render(ctx.get(), result.get(), w, h, buffer.data(), stride, tight) == CCM_OK);

    const std::string dir = ccm_test::make_temp_dir("c_api_files");
    REQUIRE(ccm_result_write_off(ctx.get(), result.get(), (dir + "/m.off").c_str()) == CCM_OK);
    std::string off;
    REQUIRE(ccm::write_off(want.polygons, off).ok());
    CHECK(read_text(dir + "/m.off") == off);
    REQUIRE(ccm_result_write_svg(ctx.get(), result.get(), (dir + "/m.svg").c_str()) == CCM_OK);
    std::string svg;
    REQUIRE(ccm::render_svg(want.polygons, 64, 40, want.fit.colors, 3, ccm::SvgOptions{}, svg).ok());
    CHECK(read_text(dir + "/m.svg") == svg);
    // PNG whatever the name says; it decodes to the rendering at that scale.
    REQUIRE(ccm_result_write_png(ctx.get(), result.get(), (dir + "/m.data").c_str(), 1.5) == CCM_OK);
    ccm::Image png;
    REQUIRE(ccm::load_image(dir + "/m.data", png).ok());
    CHECK(png.bytes == rendered.bytes);

    SECTION("error paths") {
        CHECK(ccm_result_render_size(ctx.get(), result.get(), 0.0, &w, &h) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_render_size(ctx.get(), result.get(), 100.0, &w, &h) == CCM_INVALID_ARGUMENT);
        CHECK((w == 96 && h == 60));  // outputs are written only on success
        CHECK(ccm_result_render_size(ctx.get(), nullptr, 1.0, &w, &h) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_render_size(ctx.get(), result.get(), 1.0, nullptr, &h) == CCM_INVALID_ARGUMENT);
        std::uint8_t* px = buffer.data();
        CHECK(ccm_result_render(ctx.get(), nullptr, w, h, px, stride, buffer.size()) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_render(ctx.get(), result.get(), w, h, nullptr, stride, buffer.size()) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_render(ctx.get(), result.get(), 0, h, px, stride, buffer.size()) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_render(ctx.get(), result.get(), w, -3, px, stride, buffer.size()) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_render(ctx.get(), result.get(), w, h, px, w * 3 - 1, buffer.size()) == CCM_INVALID_ARGUMENT);
        CHECK(contains(ccm_context_message(ctx.get()), "stride"));
        CHECK(ccm_result_render(ctx.get(), result.get(), w, h, px, -stride, buffer.size()) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_render(ctx.get(), result.get(), w, h, px, stride, tight - 1) == CCM_INVALID_ARGUMENT);
        CHECK(contains(ccm_context_message(ctx.get()), "buffer_size"));
        CHECK(ccm_result_render(ctx.get(), result.get(), 1 << 30, 1 << 30, px, std::ptrdiff_t{3} << 30,
                                buffer.size()) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_write_off(ctx.get(), nullptr, "a.off") == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_write_off(ctx.get(), result.get(), nullptr) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_write_off(ctx.get(), result.get(), "/no/such/dir/a.off") == CCM_IO_ERROR);
        CHECK(ccm_result_write_svg(ctx.get(), nullptr, "a.svg") == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_write_svg(ctx.get(), result.get(), nullptr) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_write_svg(ctx.get(), result.get(), "/no/such/dir/a.svg") == CCM_IO_ERROR);
        CHECK(ccm_result_write_png(ctx.get(), nullptr, "a.png", 1.0) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_write_png(ctx.get(), result.get(), nullptr, 1.0) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_write_png(ctx.get(), result.get(), (dir + "/b.png").c_str(), -1.0) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_write_png(ctx.get(), result.get(), "/no/such/dir/a.png", 1.0) == CCM_IO_ERROR);
    }
    SECTION("a run without colours has a mesh but nothing to render") {
        ccm_options o;
        REQUIRE(ccm_options_init(&o, sizeof o) == CCM_OK);
        o.fit_colors = 0;
        const Handle<ccm_result> bare = c_run(ctx.get(), image.get(), &o);
        ccm_mesh mesh;
        REQUIRE(ccm_result_mesh(ctx.get(), bare.get(), &mesh) == CCM_OK);
        CHECK(mesh.face_count == want.polygons.faces.size());
        const double* colors = nullptr;
        std::size_t count = 0;
        int32_t channels = 0;
        CHECK(ccm_result_colors(ctx.get(), bare.get(), &colors, &count, &channels) == CCM_INVALID_ARGUMENT);
        CHECK(contains(ccm_context_message(ctx.get()), "fit_colors"));
        CHECK(ccm_result_render(ctx.get(), bare.get(), w, h, buffer.data(), stride, buffer.size()) ==
              CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_write_svg(ctx.get(), bare.get(), (dir + "/c.svg").c_str()) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_write_png(ctx.get(), bare.get(), (dir + "/c.png").c_str(), 1.0) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_result_write_off(ctx.get(), bare.get(), (dir + "/c.off").c_str()) == CCM_OK);
    }
}

TEST_CASE("c api: LSD alone gives detect_segments' segments as LSD 1.6's 7 columns", "[c_api]") {
    Handle<ccm_context> ctx(ccm_context_new());
    const ccm::Image img = scene(80, 60);
    const Handle<ccm_image> image = c_image(img);
    std::vector<ccm::Segment> want;
    REQUIRE(ccm::detect_segments(img.view(), ccm::LsdOptions{}, want).ok());
    REQUIRE(want.size() >= 3);
    for (ccm_context* context : {ctx.get(), static_cast<ccm_context*>(nullptr), ctx.get()}) {
        ccm_segments* raw = nullptr;
        REQUIRE(ccm_lsd(context, image.get(), nullptr, &raw) == CCM_OK);
        const Handle<ccm_segments> segments(raw);
        const double* rows = nullptr;
        std::size_t count = 0;
        REQUIRE(ccm_segments_data(ctx.get(), segments.get(), &rows, &count) == CCM_OK);
        REQUIRE(count == want.size());
        for (std::size_t i = 0; i < count; ++i) {
            const ccm::Segment& s = want[i];
            const double expected[7] = {s.a.x, s.a.y, s.b.x, s.b.y, s.width, s.p, s.log_nfa};
            CHECK(std::memcmp(rows + 7 * i, expected, sizeof expected) == 0);
        }
    }
    ccm_options o;
    REQUIRE(ccm_options_init(&o, sizeof o) == CCM_OK);
    o.lsd_scale = 1.0;
    ccm::LsdOptions lsd;
    lsd.scale = 1.0;
    REQUIRE(ccm::detect_segments(img.view(), lsd, want).ok());
    ccm_segments* raw = nullptr;
    REQUIRE(ccm_lsd(ctx.get(), image.get(), &o, &raw) == CCM_OK);
    const Handle<ccm_segments> scaled(raw);
    const double* rows = nullptr;
    std::size_t count = 0;
    REQUIRE(ccm_segments_data(ctx.get(), scaled.get(), &rows, &count) == CCM_OK);
    CHECK(count == want.size());

    ccm_segments* out = nullptr;
    CHECK(ccm_lsd(ctx.get(), nullptr, &o, &out) == CCM_INVALID_ARGUMENT);
    CHECK(ccm_lsd(ctx.get(), image.get(), &o, nullptr) == CCM_INVALID_ARGUMENT);
    o.lsd_angle_tolerance_deg = 200.0;
    CHECK(ccm_lsd(ctx.get(), image.get(), &o, &out) == CCM_INVALID_ARGUMENT);
    o.lsd_angle_tolerance_deg = 22.5;
    o.lsd_n_bins = 0;
    CHECK(ccm_lsd(ctx.get(), image.get(), &o, &out) == CCM_INVALID_ARGUMENT);
    o.struct_size = 3;
    CHECK(ccm_lsd(ctx.get(), image.get(), &o, &out) == CCM_INVALID_ARGUMENT);
    CHECK(out == nullptr);
    CHECK(ccm_segments_data(ctx.get(), nullptr, &rows, &count) == CCM_INVALID_ARGUMENT);
    CHECK(ccm_segments_data(ctx.get(), scaled.get(), nullptr, &count) == CCM_INVALID_ARGUMENT);
    CHECK(ccm_segments_data(ctx.get(), scaled.get(), &rows, nullptr) == CCM_INVALID_ARGUMENT);
}

TEST_CASE("c api: the triangulator alone", "[c_api]") {
    Handle<ccm_context> ctx(ccm_context_new());
    // A square with a hole square inside and a crossing pair of segments in the ring between.
    const double vertices[] = {0, 0, 12, 0, 12, 12, 0, 12, 4, 4, 8, 4, 8, 8, 4, 8, 1, 2, 3, 1, 1, 1, 3, 2};
    const std::uint32_t segments[] = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 8, 9, 10, 11};
    const double holes[] = {6, 6};
    ccm_tri_options o;
    REQUIRE(ccm_tri_options_init(&o, sizeof o) == CCM_OK);
    CHECK((o.convex_hull == 1 && o.use_holes == 1 && o.quality == 1 && o.min_angle_deg == 20.0));
    o.min_angle_deg = 28.0;
    o.max_area_px2 = 2.0;
    ccm_triangulation* raw = nullptr;
    REQUIRE(ccm_triangulate(ctx.get(), vertices, 12, segments, 10, holes, 1, &o, &raw) == CCM_OK);
    const Handle<ccm_triangulation> tri(raw);
    ccm_tri_mesh m;
    REQUIRE(ccm_triangulation_mesh(ctx.get(), tri.get(), &m) == CCM_OK);

    // The same through the C++ functions.
    ccm::Pslg pslg;
    for (int i = 0; i < 12; ++i) pslg.vertices.push_back({vertices[2 * i], vertices[2 * i + 1]});
    for (int i = 0; i < 10; ++i) pslg.segments.push_back({segments[2 * i], segments[2 * i + 1]});
    pslg.holes.push_back({6, 6});
    ccm::TriMesh want;
    ccm::TriangulateReport report;
    REQUIRE(ccm::triangulate(pslg, ccm::TriangulateOptions{}, want, report).ok());
    ccm::RefineOptions refine;
    refine.min_angle_deg = 28.0;
    refine.max_area_px2 = 2.0;
    ccm::RefineReport refined;
    REQUIRE(ccm::refine_delaunay(refine, want, refined).ok());
    REQUIRE(m.vertex_count == want.vertices.size());
    REQUIRE(m.triangle_count == want.triangles.size());
    CHECK(m.crossing_vertices == 1);
    CHECK(m.steiner_points == refined.steiner_points);
    CHECK(m.budget_exhausted == 0);
    CHECK(m.min_angle_deg >= 28.0 - 1e-9);
    double area = 0.0;
    for (std::size_t t = 0; t < m.triangle_count; ++t) {
        for (int k = 0; k < 3; ++k) {
            CHECK(m.triangles[3 * t + k] == want.triangles[t][k]);
            CHECK(m.neighbours[3 * t + k] == want.neighbours[t][k]);
            CHECK(m.constrained[3 * t + k] == (want.constrained[t][k] ? 1 : 0));
        }
        const double* a = m.vertices + 2 * m.triangles[3 * t];
        const double* b = m.vertices + 2 * m.triangles[3 * t + 1];
        const double* c = m.vertices + 2 * m.triangles[3 * t + 2];
        area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
    }
    CHECK(area == Approx(144.0 - 16.0));  // the hole is left out

    SECTION("the CDT alone, and the region enclosed by segments") {
        ccm_tri_options cdt = o;
        cdt.quality = 0;
        cdt.use_holes = 0;
        REQUIRE(ccm_triangulate(ctx.get(), vertices, 12, segments, 10, nullptr, 0, &cdt, &raw) == CCM_OK);
        const Handle<ccm_triangulation> plain(raw);
        REQUIRE(ccm_triangulation_mesh(ctx.get(), plain.get(), &m) == CCM_OK);
        CHECK(m.vertex_count == 13);  // 12 input vertices and one crossing
        CHECK(m.steiner_points == 0);
        // A closed triangle among stray vertices: only it is enclosed by segments.
        const double open[] = {0, 0, 4, 0, 4, 4, 0, 4, 2, 6};
        const std::uint32_t closed[] = {0, 1, 1, 2, 2, 0};
        cdt.convex_hull = 0;
        REQUIRE(ccm_triangulate(ctx.get(), open, 5, closed, 3, nullptr, 0, &cdt, &raw) == CCM_OK);
        const Handle<ccm_triangulation> enclosed(raw);
        REQUIRE(ccm_triangulation_mesh(ctx.get(), enclosed.get(), &m) == CCM_OK);
        CHECK(m.triangle_count == 1);
    }
    SECTION("error paths") {
        ccm_triangulation* out = nullptr;
        CHECK(ccm_triangulate(ctx.get(), nullptr, 12, segments, 10, holes, 1, &o, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_triangulate(ctx.get(), vertices, 12, nullptr, 10, holes, 1, &o, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_triangulate(ctx.get(), vertices, 12, segments, 10, nullptr, 1, &o, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_triangulate(ctx.get(), vertices, 12, segments, 10, holes, 1, &o, nullptr) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_triangulate(ctx.get(), vertices, std::size_t{1} << 40, segments, 10, holes, 1, &o, &out) ==
              CCM_LIMIT_EXCEEDED);
        const std::uint32_t out_of_range[] = {0, 12};
        CHECK(ccm_triangulate(ctx.get(), vertices, 12, out_of_range, 1, nullptr, 0, &o, &out) == CCM_INVALID_ARGUMENT);
        const double collinear[] = {0, 0, 1, 1, 2, 2, 3, 3};
        CHECK(ccm_triangulate(ctx.get(), collinear, 4, nullptr, 0, nullptr, 0, &o, &out) == CCM_INVALID_ARGUMENT);
        const double nan[] = {0, 0, 1, 0, 0, std::numeric_limits<double>::quiet_NaN()};
        CHECK(ccm_triangulate(ctx.get(), nan, 3, nullptr, 0, nullptr, 0, &o, &out) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_triangulate(ctx.get(), vertices, 2, nullptr, 0, nullptr, 0, &o, &out) == CCM_INVALID_ARGUMENT);
        ccm_tri_options bad = o;
        bad.quality = 3;
        CHECK(ccm_triangulate(ctx.get(), vertices, 12, segments, 10, holes, 1, &bad, &out) == CCM_INVALID_ARGUMENT);
        bad = o;
        bad.min_angle_deg = 70.0;
        CHECK(ccm_triangulate(ctx.get(), vertices, 12, segments, 10, holes, 1, &bad, &out) == CCM_INVALID_ARGUMENT);
        bad = o;
        bad.struct_size = sizeof o * 2;
        CHECK(ccm_triangulate(ctx.get(), vertices, 12, segments, 10, holes, 1, &bad, &out) == CCM_INVALID_ARGUMENT);
        CHECK(contains(ccm_context_message(ctx.get()), "struct_size"));
        CHECK(out == nullptr);
        CHECK(ccm_tri_options_init(nullptr, sizeof o) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_tri_options_init(&o, sizeof o + 1) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_triangulation_mesh(ctx.get(), nullptr, &m) == CCM_INVALID_ARGUMENT);
        CHECK(ccm_triangulation_mesh(ctx.get(), tri.get(), nullptr) == CCM_INVALID_ARGUMENT);
    }
}
