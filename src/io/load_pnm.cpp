// io/load_pnm.cpp — a decoder for binary PGM ("P5") and PPM ("P6") after the Netpbm format
// specification (netpbm.sourceforge.net/doc/pgm.html, ppm.html); see io/load_internal.hpp
// for why it replaces stb_image's for these two formats.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "io/load_internal.hpp"

#include <cstring>

namespace ccm::detail {

namespace {

bool is_space(std::uint8_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }

// Skips whitespace and comments ('#' to the end of the line); false at the end of the data.
bool skip_space(const std::uint8_t* data, std::size_t size, std::size_t& pos) {
    while (pos < size) {
        if (is_space(data[pos])) {
            ++pos;
        } else if (data[pos] == '#') {
            while (pos < size && data[pos] != '\n' && data[pos] != '\r') ++pos;
        } else {
            return true;
        }
    }
    return false;
}

// A decimal header number of at most 9 digits (so it fits an int32 without overflow checks);
// Netpbm's own limits are far below.
bool read_number(const std::uint8_t* data, std::size_t size, std::size_t& pos, std::int64_t& value) {
    if (!skip_space(data, size, pos)) return false;
    value = 0;
    int digits = 0;
    while (pos < size && data[pos] >= '0' && data[pos] <= '9') {
        if (++digits > 9) return false;
        value = value * 10 + (data[pos] - '0');
        ++pos;
    }
    return digits > 0;
}

}  // namespace

bool looks_like_pnm(const std::uint8_t* data, std::size_t size) {
    return size >= 2 && data[0] == 'P' && (data[1] == '5' || data[1] == '6');
}

namespace {

// Where a binary PGM/PPM's samples are and what they are, from its header.
struct PnmLayout {
    std::int32_t width = 0, height = 0, channels = 0;
    bool sixteen = false;    // maxval > 255: two big-endian bytes a sample
    std::size_t start = 0;   // the first sample byte
    std::size_t bytes = 0;   // the sample bytes, all present in the data
};

// The header of data[0 .. size), which looks_like_pnm, with every check: its numbers, maxval,
// the dimensions against `limits`, and that all the samples are there.
Status read_pnm_header(const std::uint8_t* data, std::size_t size, const Limits& limits, const std::string& name,
                       PnmLayout& layout) {
    const int channels = data[1] == '6' ? 3 : 1;
    std::size_t pos = 2;
    std::int64_t width = 0, height = 0, maxval = 0;
    // The magic number is followed by whitespace (or a comment); "P6123" is no PNM header.
    if (size < 3 || !(is_space(data[2]) || data[2] == '#'))
        return Status::error(StatusCode::decode_error,
                             name + ": corrupt PNM header (no whitespace after the magic number)");
    if (!read_number(data, size, pos, width) || !read_number(data, size, pos, height) ||
        !read_number(data, size, pos, maxval))
        return Status::error(StatusCode::decode_error, name + ": corrupt or truncated PNM header");
    // Exactly one whitespace byte separates the header from the samples.
    if (pos >= size || !is_space(data[pos]))
        return Status::error(StatusCode::decode_error, name + ": corrupt or truncated PNM header");
    ++pos;
    if (maxval < 1 || maxval > 65535)
        return Status::error(StatusCode::decode_error,
                             name + ": PNM maxval " + std::to_string(maxval) + " is not in 1..65535");
    Status s = check_dimensions(width, height, limits, name);
    if (!s) return s;
    layout.width = static_cast<std::int32_t>(width);
    layout.height = static_cast<std::int32_t>(height);
    layout.channels = channels;
    layout.sixteen = maxval > 255;
    layout.start = pos;
    layout.bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                   static_cast<std::size_t>(channels) * (layout.sixteen ? 2 : 1);
    if (size - pos < layout.bytes)
        return Status::error(StatusCode::decode_error,
                             name + ": truncated PNM data (" + std::to_string(size - pos) + " of " +
                                 std::to_string(layout.bytes) + " sample bytes)");
    return Status::success();
}

// The samples at src into dst in native byte order (16-bit ones swapped from big-endian). dst
// may be src itself or lie before it in the same buffer: every sample is read before its bytes
// or any later ones are written.
void move_pnm_samples(const std::uint8_t* src, const PnmLayout& layout, std::uint8_t* dst) {
    if (!layout.sixteen) {
        std::memmove(dst, src, layout.bytes);
        return;
    }
    for (std::size_t i = 0; i < layout.bytes; i += 2) {
        const std::uint16_t v = static_cast<std::uint16_t>((src[i] << 8) | src[i + 1]);
        std::memcpy(dst + i, &v, 2);
    }
}

}  // namespace

Status decode_pnm(const std::uint8_t* data, std::size_t size, const Limits& limits, const std::string& name,
                  Image& out) {
    out = Image{};
    PnmLayout layout;
    Status s = read_pnm_header(data, size, limits, name, layout);
    if (!s) return s;
    Image img;
    s = img.resize(layout.width, layout.height, layout.channels, layout.sixteen ? SampleType::u16 : SampleType::u8,
                   limits);
    if (!s) return Status::error(s.code, name + ": " + s.message);
    move_pnm_samples(data + layout.start, layout, img.bytes.data());
    out = std::move(img);
    return Status::success();
}

Status decode_pnm_in_place(std::vector<std::uint8_t>& file, const Limits& limits, const std::string& name,
                           Image& out) {
    out = Image{};
    PnmLayout layout;
    const Status s = read_pnm_header(file.data(), file.size(), limits, name, layout);
    if (!s) return s;
    move_pnm_samples(file.data() + layout.start, layout, file.data());
    file.resize(layout.bytes);
    out.width = layout.width;
    out.height = layout.height;
    out.channels = layout.channels;
    out.type = layout.sixteen ? SampleType::u16 : SampleType::u8;
    out.bytes = std::move(file);
    return Status::success();
}

}  // namespace ccm::detail
