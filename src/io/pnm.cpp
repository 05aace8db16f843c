// io/pnm.cpp — encode_pnm (binary PGM "P5" / PPM "P6" of the Netpbm formats, 8-bit or 16-bit
// big-endian with maxval 65535), and the by-name dispatch write_image / encode_image
// (ccm/io.hpp, "Writing images").
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/io.hpp"
#include "io/io_internal.hpp"

#include <cstring>
#include <limits>

namespace ccm {

namespace {

std::string lower(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return s;
}

// "png", "pgm", ... from a path; empty when there is no extension in the last component.
std::string extension_of(const std::string& path) {
    const std::size_t slash = path.find_last_of("/\\");
    const std::size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
    return lower(path.substr(dot + 1));
}

}  // namespace

Status encode_pnm(const ImageView& image, std::vector<std::uint8_t>& out) {
    out.clear();
    Limits any;
    any.max_pixels = std::numeric_limits<std::int64_t>::max();
    any.max_dimension = std::numeric_limits<std::int32_t>::max();
    Status s = check_view(image, any, "PNM encoder input");
    if (!s) return s;
    if (image.type == SampleType::f32) {
        Image u8;
        s = to_u8(image, u8);
        if (!s) return s;
        return encode_pnm(u8.view(), out);
    }
    const bool gray = image.channels <= 2;
    const std::size_t out_channels = gray ? 1 : 3;  // alpha, if any, is dropped
    const std::size_t in_channels = static_cast<std::size_t>(image.channels);
    const bool sixteen = image.type == SampleType::u16;
    const std::size_t sample = sixteen ? 2 : 1;
    const std::size_t w = static_cast<std::size_t>(image.width);
    const std::string header = std::string(gray ? "P5" : "P6") + "\n" + std::to_string(image.width) + " " +
                               std::to_string(image.height) + "\n" + (sixteen ? "65535" : "255") + "\n";
    out.reserve(header.size() + w * static_cast<std::size_t>(image.height) * out_channels * sample);
    out.insert(out.end(), header.begin(), header.end());
    for (std::int32_t y = 0; y < image.height; ++y) {
        const std::uint8_t* row = image.row(y);
        for (std::size_t x = 0; x < w; ++x) {
            const std::uint8_t* px = row + x * in_channels * sample;
            for (std::size_t c = 0; c < out_channels; ++c) {
                if (sixteen) {
                    std::uint16_t v;
                    std::memcpy(&v, px + 2 * c, 2);
                    out.push_back(static_cast<std::uint8_t>(v >> 8));  // Netpbm: most significant first
                    out.push_back(static_cast<std::uint8_t>(v & 0xFFu));
                } else {
                    out.push_back(px[c]);
                }
            }
        }
    }
    return Status::success();
}

Status encode_image(const ImageView& image, const std::string& format, std::vector<std::uint8_t>& out) {
    out.clear();
    const std::string f = lower(format);
    if (f == "png") return encode_png(image, out);
    if (f == "pnm" || (f == "pgm" && image.channels <= 2) || (f == "ppm" && image.channels >= 3))
        return encode_pnm(image, out);
    if (f == "pgm") {
        // PGM is gray by definition: colour becomes BT.601 luma, as Netpbm's ppmtopgm does.
        Image gray;
        Status s = to_gray(image, gray);
        if (!s) return s;
        return encode_pnm(gray.view(), out);
    }
    if (f == "ppm") {
        // PPM is colour by definition: gray is replicated into R, G and B.
        Limits any;
        any.max_pixels = std::numeric_limits<std::int64_t>::max();
        any.max_dimension = std::numeric_limits<std::int32_t>::max();
        Status s = check_view(image, any, "PPM encoder input");
        if (!s) return s;
        Image rgb;
        s = rgb.resize(image.width, image.height, 3, image.type, any);
        if (!s) return s;
        const std::size_t sample = sample_bytes(image.type);
        const std::size_t in_px = static_cast<std::size_t>(image.channels) * sample;
        std::uint8_t* dst = rgb.bytes.data();
        for (std::int32_t y = 0; y < image.height; ++y) {
            const std::uint8_t* row = image.row(y);
            for (std::int32_t x = 0; x < image.width; ++x)
                for (int c = 0; c < 3; ++c, dst += sample) std::memcpy(dst, row + static_cast<std::size_t>(x) * in_px, sample);
        }
        return encode_pnm(rgb.view(), out);
    }
    return Status::error(StatusCode::invalid_argument,
                         "unknown image format '" + format + "' (known: png, pgm, ppm, pnm)");
}

Status write_image(const ImageView& image, const std::string& path) {
    return write_image(image, path, kDefaultPngLevel);
}

Status write_image(const ImageView& image, const std::string& path, int png_level) {
    PngOptions png;
    png.level = png_level;
    return write_image(image, path, png);
}

Status write_image(const ImageView& image, const std::string& path, const PngOptions& png) {
    const std::string ext = extension_of(path);
    if (ext != "png" && ext != "pgm" && ext != "ppm" && ext != "pnm")
        return Status::error(StatusCode::invalid_argument,
                             path + ": cannot tell the image format from the extension (use .png, .pgm, .ppm or .pnm)");
    if (ext == "png") return detail::write_png_file(image, png, path);
    std::vector<std::uint8_t> bytes;
    Status s = encode_image(image, ext, bytes);
    if (!s) return Status::error(s.code, path + ": " + s.message);
    return write_file(path, bytes.data(), bytes.size());
}

}  // namespace ccm
