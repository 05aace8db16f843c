// io/load_stb.cpp — load_image / load_image_from_memory (ccm/io.hpp, "Reading images") on top
// of stb_image 2.27 with five patches (third_party/stb/PROVENANCE.txt). The ONLY translation unit that defines
// STB_IMAGE_IMPLEMENTATION.
//
// How stb_image is configured, and why:
// - STB_IMAGE_STATIC: every stbi_* function is static to this file, so a program that links ccm
//   and its own copy of stb_image gets no duplicate symbols.
// - STBI_NO_STDIO: stb never touches files; ccm::read_file does, with messages naming the path.
// - STBI_ASSERT does nothing: an assertion must never abort on input. stb's asserts guard internal
//   invariants and are compiled out in every NDEBUG build of stb anyway.
// - Failure strings stay on: stbi_failure_reason() goes into our messages. stb keeps the last
//   reason in a file-static pointer; with STBI_THREAD_LOCAL = thread_local it is one per thread,
//   written only by a failing call and read right after it on the same thread, so concurrent
//   loads cannot see each other's reasons. It only ever points at string literals.
// - We never call stb's global setters (flip, unpremultiply, iPhone PNG, HDR gamma/scale), so the
//   remaining file-static settings in stb keep their defaults forever: no mutable global state in
//   effect.
// - Only the *_from_memory entry points are used. Dimensions are checked against Limits from the
//   header (stbi_info_from_memory, plus our own PNG/JPEG container walk) before decoding.
// - STBI_MALLOC is calloc: where stb_image 2.27 meets a truncated TGA it leaves the missing pixels
//   unwritten; zeroed memory makes that output deterministic instead of uninitialised.
// - Binary PGM/PPM bypass stb (io/load_pnm.cpp): 2.27 byte-swaps 16-bit samples and does not
//   notice truncation there. Every input starting with "P5"/"P6" goes there, so stb's PNM reader
//   is compiled out (STBI_NO_PNM).
// - Formats: the ones ccm promises (ccm/io.hpp, `ccm convert --help`, `ccm lsd --help`, the
//   extensions `ccm run` takes): PNG, JPEG, BMP, TGA, GIF, PSD, HDR. Softimage PIC is promised
//   nowhere and is compiled out (STBI_NO_PIC): less decoder code reachable from untrusted bytes.
//   HDR, PSD and GIF stay, because they are promised.
// - Before stb sees the data, io/load_check.cpp walks the PNG, JPEG and HDR structure
//   (truncation, corrupt Huffman tables, zero-length HDR runs); the stb patches are a second line.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/io.hpp"

#include "io/load_internal.hpp"
#include "io/io_internal.hpp"

#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_NO_STDIO
#define STBI_NO_PNM
#define STBI_NO_PIC
#define STBI_ASSERT(x) ((void)0)
#define STBI_THREAD_LOCAL thread_local
#define STBI_MALLOC(size) std::calloc(1, size)
#define STBI_REALLOC(p, size) std::realloc(p, size)
#define STBI_FREE(p) std::free(p)

#include "io/stb_image_quiet.hpp"

namespace ccm {

namespace {

// Frees stb's buffer on every return path.
struct StbBuffer {
    void* p = nullptr;
    ~StbBuffer() {
        if (p) stbi_image_free(p);
    }
};

std::string stb_reason() {
    const char* r = stbi_failure_reason();
    return r ? r : "unknown error";
}

// stb's terse reasons, turned into a Status with a message a user can act on.
Status stb_error(const std::string& name, const char* stage) {
    const std::string reason = stb_reason();
    if (reason == "unknown image type")
        return Status::error(StatusCode::decode_error, name + ": unsupported or unrecognised image format");
    if (reason == "too large" || reason == "outofmem")
        return Status::error(StatusCode::limit_exceeded,
                             name + ": image too large to decode (stb_image: " + reason + ")");
    return Status::error(StatusCode::decode_error,
                         name + ": cannot " + stage + " image (stb_image: " + reason + ")");
}

// Radiance (HDR) is linear with 1.0 = reference white; the pipeline reads floats on the
// 0..255 scale of 8-bit images, so 1.0 becomes 255. Clamped to the float range so every
// sample is finite.
void copy_hdr_samples(const float* src, Image& img) {
    float* dst = img.f32_data();
    const std::size_t n = img.bytes.size() / sizeof(float);
    constexpr double kMax = 3.4028234663852886e38;  // FLT_MAX
    for (std::size_t i = 0; i < n; ++i) {
        double v = static_cast<double>(src[i]) * 255.0;
        if (!(v >= 0.0)) v = 0.0;  // negatives and NaN (RGBE cannot encode either)
        if (v > kMax) v = kMax;
        dst[i] = static_cast<float>(v);
    }
}

}  // namespace

Status load_image_from_memory(const void* data, std::size_t size, Image& out, const Limits& limits,
                              const char* name_or_null) {
    out = Image{};
    const std::string name = name_or_null ? name_or_null : "<memory>";
    if (size == 0) return Status::error(StatusCode::decode_error, name + ": empty file");
    if (data == nullptr) return Status::error(StatusCode::invalid_argument, name + ": image data is null");
    if (size > static_cast<std::size_t>(INT_MAX))
        return Status::error(StatusCode::limit_exceeded, name + ": file of " + std::to_string(size) +
                                                             " bytes is larger than stb_image can read (2 GiB)");
    const auto* bytes = static_cast<const stbi_uc*>(data);
    const int len = static_cast<int>(size);

    if (detail::looks_like_pnm(bytes, size)) return detail::decode_pnm(bytes, size, limits, name, out);
    Status s = detail::check_container(bytes, size, limits, name);
    if (!s) return s;

    int w = 0, h = 0, comp = 0;
    if (!stbi_info_from_memory(bytes, len, &w, &h, &comp)) return stb_error(name, "read the header of");
    s = detail::check_dimensions(w, h, limits, name);
    if (!s) return s;

    SampleType type = SampleType::u8;
    StbBuffer pixels;
    int dw = 0, dh = 0, dc = 0;
    if (stbi_is_hdr_from_memory(bytes, len)) {
        type = SampleType::f32;
        pixels.p = stbi_loadf_from_memory(bytes, len, &dw, &dh, &dc, 0);
    } else if (stbi_is_16_bit_from_memory(bytes, len)) {
        type = SampleType::u16;
        pixels.p = stbi_load_16_from_memory(bytes, len, &dw, &dh, &dc, 0);
    } else {
        pixels.p = stbi_load_from_memory(bytes, len, &dw, &dh, &dc, 0);
    }
    if (!pixels.p) return stb_error(name, "decode");
    // The decoder may disagree with its own header pass (e.g. GIF reports 4 channels always).
    s = detail::check_dimensions(dw, dh, limits, name);
    if (!s) return s;
    if (dc < 1 || dc > 4)
        return Status::error(StatusCode::decode_error,
                             name + ": decoder returned " + std::to_string(dc) + " channels");

    Image img;
    s = img.resize(dw, dh, dc, type, limits);
    if (!s) return Status::error(s.code, name + ": " + s.message);
    if (type == SampleType::f32)
        copy_hdr_samples(static_cast<const float*>(pixels.p), img);
    else
        std::memcpy(img.bytes.data(), pixels.p, img.bytes.size());
    out = std::move(img);
    return Status::success();
}

bool detail::zlib_decompress(const std::uint8_t* data, std::size_t size, std::size_t max_size,
                             std::vector<std::uint8_t>& out) {
    out.clear();
    if (size > static_cast<std::size_t>(INT_MAX) || max_size > static_cast<std::size_t>(INT_MAX)) return false;
    // stb grows its buffer without bound; decoding into a fixed buffer of max_size + 1 bytes
    // tells "fits" from "too large" without that risk.
    std::vector<std::uint8_t> buffer(max_size + 1);
    const int n = stbi_zlib_decode_buffer(reinterpret_cast<char*>(buffer.data()), static_cast<int>(buffer.size()),
                                          reinterpret_cast<const char*>(data), static_cast<int>(size));
    if (n < 0 || static_cast<std::size_t>(n) > max_size) return false;
    buffer.resize(static_cast<std::size_t>(n));
    out.swap(buffer);
    return true;
}

Status load_image(const std::string& path, Image& out, const Limits& limits) {
    out = Image{};
    std::vector<std::uint8_t> bytes;
    Status s = read_file(path, bytes);
    if (!s) return s;
    if (detail::looks_like_pnm(bytes.data(), bytes.size())) return detail::decode_pnm_in_place(bytes, limits, path, out);
    return load_image_from_memory(bytes.data(), bytes.size(), out, limits, path.c_str());
}

}  // namespace ccm
