// io/load_check.cpp — container-level validation of PNG (PNG spec, ISO/IEC 15948 sections
// 5.2-5.6 and 11.2.2), JPEG (ITU-T T.81 annex B, marker segments; B.2.4.2, Huffman tables) and
// Radiance HDR (Greg Ward's RGBE format, "Real Pixels", Graphics Gems II; run-length scanlines)
// data before decoding; see io/load_internal.hpp for why.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "io/load_internal.hpp"

#include "io/io_internal.hpp"

#include <cstring>

namespace ccm::detail {

namespace {

std::uint32_t be32(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}
std::uint32_t be16(const std::uint8_t* p) { return (std::uint32_t{p[0]} << 8) | p[1]; }

std::string chunk_name(const std::uint8_t* p) {
    std::string s;
    for (int i = 0; i < 4; ++i) {
        const char c = static_cast<char>(p[i]);
        s += (c >= 33 && c <= 126) ? c : '?';
    }
    return s;
}

Status decode_error(const std::string& name, const std::string& what) {
    return Status::error(StatusCode::decode_error, name + ": " + what);
}

Status check_png(const std::uint8_t* data, std::size_t size, const Limits& limits, const std::string& name) {
    std::size_t pos = 8;  // after the signature
    bool seen_ihdr = false, seen_idat = false;
    for (std::size_t index = 0;; ++index) {
        if (size - pos < 12)
            return decode_error(name, "truncated PNG data (ends at byte " + std::to_string(size) +
                                          " before the IEND chunk)");
        const std::uint32_t length = be32(data + pos);
        const std::uint8_t* type = data + pos + 4;
        const std::string tname = chunk_name(type);
        if (length > 0x7FFFFFFFu)
            return decode_error(name, "corrupt PNG data (chunk '" + tname + "' at byte " + std::to_string(pos) +
                                          " claims " + std::to_string(length) + " bytes)");
        if (size - pos - 12 < length)
            return decode_error(name, "truncated PNG data (chunk '" + tname + "' at byte " + std::to_string(pos) +
                                          " needs " + std::to_string(length + 12) + " bytes, " +
                                          std::to_string(size - pos) + " left)");
        const std::uint8_t* body = type + 4;
        // Critical chunks (upper-case first letter) must be intact; a bad CRC in an ancillary
        // chunk is tolerated, as libpng does by default.
        const bool critical = (type[0] & 0x20u) == 0;
        if (critical && crc32(type, std::size_t{length} + 4) != be32(body + length))
            return decode_error(name, "corrupt PNG data (CRC mismatch in chunk '" + tname + "' at byte " +
                                          std::to_string(pos) + ")");
        if (index == 0) {
            if (tname != "IHDR" || length != 13)
                return decode_error(name, "corrupt PNG data (the first chunk is not a 13-byte IHDR)");
            seen_ihdr = true;
            Status s = check_dimensions(be32(body), be32(body + 4), limits, name);
            if (!s) return s;
        }
        if (tname == "IDAT") seen_idat = true;
        if (tname == "IEND") break;
        pos += std::size_t{length} + 12;
    }
    if (!seen_ihdr || !seen_idat) return decode_error(name, "corrupt PNG data (no image data chunk)");
    return Status::success();
}

// A DHT segment (T.81 B.2.4.2): tables of a class/destination byte, 16 code counts L_1..L_16 and
// sum(L_i) symbol values. The counts may not sum past 256 (there are only 256 symbols; stb_image
// 2.27 wrote past its arrays on such a table: issue 9, finding 1), and the tables must fill the
// segment exactly.
Status check_jpeg_dht(const std::uint8_t* segment, std::size_t length, std::size_t at, const std::string& name) {
    std::size_t pos = 2;  // after the length field
    while (pos < length) {
        const std::string where = " at byte " + std::to_string(at + pos) + ")";
        if (length - pos < 17) return decode_error(name, "corrupt JPEG data (short Huffman table" + where);
        const std::uint8_t table_class = segment[pos] >> 4, destination = segment[pos] & 15u;
        if (table_class > 1 || destination > 3)
            return decode_error(name, "corrupt JPEG data (bad Huffman table class or destination" + where);
        std::size_t codes = 0;
        for (int i = 1; i <= 16; ++i) codes += segment[pos + i];
        if (codes > 256)
            return decode_error(name, "corrupt JPEG data (Huffman table with " + std::to_string(codes) +
                                          " codes, more than 256" + where);
        if (length - pos - 17 < codes) return decode_error(name, "corrupt JPEG data (short Huffman table" + where);
        pos += 17 + codes;
    }
    return Status::success();
}

Status check_jpeg(const std::uint8_t* data, std::size_t size, const Limits& limits, const std::string& name) {
    const std::string truncated = "truncated JPEG data (no end-of-image marker)";
    std::size_t pos = 2;  // after SOI
    bool seen_frame = false;
    for (;;) {
        // A marker: one or more 0xFF fill bytes, then the code. Stray bytes before it are
        // skipped, as libjpeg ("extraneous bytes before marker") and stb_image do.
        while (pos < size && data[pos] != 0xFF) ++pos;
        if (pos >= size) return decode_error(name, truncated);
        while (pos < size && data[pos] == 0xFF) ++pos;
        if (pos >= size) return decode_error(name, truncated);
        const std::uint8_t code = data[pos++];
        if (code == 0xD9) break;                                    // EOI
        if (code == 0x01 || (code >= 0xD0 && code <= 0xD7)) continue;  // no length field
        if (code == 0xD8 || code == 0x00)
            return decode_error(name, "corrupt JPEG data (unexpected marker at byte " + std::to_string(pos - 1) + ")");
        if (size - pos < 2) return decode_error(name, truncated);
        const std::uint32_t length = be16(data + pos);
        if (length < 2) return decode_error(name, "corrupt JPEG data (bad segment length at byte " + std::to_string(pos) + ")");
        if (size - pos < length) return decode_error(name, truncated);
        const bool sof = code >= 0xC0 && code <= 0xCF && code != 0xC4 && code != 0xC8 && code != 0xCC;
        if (sof && !seen_frame) {
            if (length < 8) return decode_error(name, "corrupt JPEG data (short frame header)");
            seen_frame = true;
            const std::uint32_t height = be16(data + pos + 3), width = be16(data + pos + 5);
            // Height 0 means "defined later by a DNL marker"; stb_image rejects that itself.
            if (height != 0) {
                Status s = check_dimensions(width, height, limits, name);
                if (!s) return s;
            }
        }
        if (code == 0xC4) {
            Status s = check_jpeg_dht(data + pos, length, pos, name);
            if (!s) return s;
        }
        pos += length;
        if (code == 0xDA) {
            // Entropy-coded data follows the scan header. In it 0xFF is always followed by 0x00
            // (stuffing) or a restart marker; anything else is the next marker.
            while (pos + 1 < size) {
                if (data[pos] == 0xFF && data[pos + 1] != 0x00 && (data[pos + 1] < 0xD0 || data[pos + 1] > 0xD7)) break;
                ++pos;
            }
            if (pos + 1 >= size) return decode_error(name, truncated);
        }
    }
    if (!seen_frame) return decode_error(name, "corrupt JPEG data (no frame header)");
    return Status::success();
}

// --- Radiance HDR (RGBE). Header: a "#?RADIANCE" or "#?RGBE" line, variable lines up to an empty
// one, then the resolution line "-Y H +X W" (the only orientation stb_image reads). Pixels: H
// scanlines of W RGBE quadruples, flat, or for 8 <= W < 32768 each scanline run-length encoded:
// the bytes 2, 2, W >> 8, W & 255, then the four components one after another, each as packets
// of a count byte c and either a run (c > 128: one value repeated c - 128 times) or a dump
// (c <= 128: c values). A scanline not starting with 2, 2 and a high byte < 128 means old-style
// data from there on, which stb_image then reads flat, from that position, for the whole image.

// The header line starting at `pos` (without its '\n'); false at the end of the data.
bool hdr_line(const std::uint8_t* data, std::size_t size, std::size_t& pos, std::string& line) {
    if (pos >= size) return false;
    const std::size_t start = pos;
    while (pos < size && data[pos] != '\n') ++pos;
    line.assign(reinterpret_cast<const char*>(data + start), pos - start);
    if (pos < size) ++pos;
    return true;
}

// A decimal number after optional spaces (as strtol reads the resolution line's numbers).
bool hdr_number(const std::string& line, std::size_t& i, std::int64_t& value) {
    while (i < line.size() && line[i] == ' ') ++i;
    if (i < line.size() && line[i] == '+') ++i;
    value = 0;
    std::size_t digits = 0;
    for (; i < line.size() && line[i] >= '0' && line[i] <= '9' && digits < 10; ++i, ++digits)
        value = value * 10 + (line[i] - '0');
    return digits > 0 && digits < 10;
}

Status check_hdr_scanlines(const std::uint8_t* data, std::size_t size, std::size_t pos, std::int64_t width,
                           std::int64_t height, const std::string& name) {
    const auto flat_from = [&](std::size_t at) {
        if ((size - at) / 4 / static_cast<std::size_t>(width) < static_cast<std::size_t>(height))
            return decode_error(name, "truncated HDR data (" + std::to_string(size - at) + " bytes of pixels, " +
                                          std::to_string(width * height * 4) + " needed)");
        return Status::success();
    };
    if (width < 8 || width >= 32768) return flat_from(pos);
    const auto truncated = [&](std::int64_t row) {
        return decode_error(name, "truncated HDR data (scanline " + std::to_string(row) + " of " +
                                      std::to_string(height) + " ends at byte " + std::to_string(size) + ")");
    };
    for (std::int64_t row = 0; row < height; ++row) {
        if (size - pos < 4) return truncated(row);
        if (data[pos] != 2 || data[pos + 1] != 2 || (data[pos + 2] & 0x80u) != 0) return flat_from(pos);
        if (static_cast<std::int64_t>(be16(data + pos + 2)) != width)
            return decode_error(name, "corrupt HDR data (scanline " + std::to_string(row) + " has the wrong length)");
        pos += 4;
        for (int component = 0; component < 4; ++component) {
            for (std::int64_t x = 0; x < width;) {
                if (pos >= size) return truncated(row);
                const std::uint32_t count = data[pos++];
                const bool run = count > 128;
                const std::int64_t n = run ? count - 128 : count;
                // A zero-length dump never advances: stb_image 2.27 looped forever on one
                // (CVE-2021-42715; issue 9, finding 3).
                if (n == 0 || n > width - x)
                    return decode_error(name, "corrupt HDR data (bad run length in scanline " + std::to_string(row) + ")");
                const std::size_t value_bytes = run ? 1 : static_cast<std::size_t>(n);
                if (size - pos < value_bytes) return truncated(row);
                pos += value_bytes;
                x += n;
            }
        }
    }
    return Status::success();
}

Status check_hdr(const std::uint8_t* data, std::size_t size, const Limits& limits, const std::string& name) {
    std::size_t pos = 0;
    std::string line;
    bool rgbe = false;
    hdr_line(data, size, pos, line);  // the magic line, already recognised
    for (;;) {
        if (!hdr_line(data, size, pos, line)) return decode_error(name, "truncated HDR header");
        if (line.empty()) break;
        if (line == "FORMAT=32-bit_rle_rgbe") rgbe = true;
    }
    if (!rgbe) return Status::success();  // stb_image refuses other formats itself
    if (!hdr_line(data, size, pos, line)) return decode_error(name, "truncated HDR header (no resolution line)");
    std::size_t i = 3;
    std::int64_t width = 0, height = 0;
    if (line.compare(0, 3, "-Y ") != 0 || !hdr_number(line, i, height)) return Status::success();  // stb refuses
    while (i < line.size() && line[i] == ' ') ++i;
    if (line.compare(i, 3, "+X ") != 0) return Status::success();
    i += 3;
    if (!hdr_number(line, i, width)) return decode_error(name, "corrupt HDR resolution line '" + line + "'");
    Status s = check_dimensions(width, height, limits, name);
    if (!s) return s;
    return check_hdr_scanlines(data, size, pos, width, height, name);
}

bool starts_with(const std::uint8_t* data, std::size_t size, const char* prefix) {
    const std::size_t n = std::strlen(prefix);
    return size >= n && std::memcmp(data, prefix, n) == 0;
}

}  // namespace

Status check_dimensions(std::int64_t width, std::int64_t height, const Limits& limits, const std::string& name) {
    if (width <= 0 || height <= 0)
        return decode_error(name, "image is " + std::to_string(width) + "x" + std::to_string(height) + " (empty)");
    if (width > limits.max_dimension || height > limits.max_dimension)
        return Status::error(StatusCode::limit_exceeded,
                             name + ": image is " + std::to_string(width) + "x" + std::to_string(height) +
                                 ", larger than the limit of " + std::to_string(limits.max_dimension) +
                                 " pixels a side");
    // Both are below 2^32 here (header fields), so the product fits in int64.
    const std::int64_t pixels = width * height;
    if (pixels > limits.max_pixels)
        return Status::error(StatusCode::limit_exceeded,
                             name + ": image is " + std::to_string(width) + "x" + std::to_string(height) + " = " +
                                 std::to_string(pixels) + " pixels, more than the limit of " +
                                 std::to_string(limits.max_pixels));
    return Status::success();
}

Status check_container(const std::uint8_t* data, std::size_t size, const Limits& limits, const std::string& name) {
    static constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (size >= 8) {
        bool png = true;
        for (int i = 0; i < 8; ++i) png = png && data[i] == kPngSignature[i];
        if (png) return check_png(data, size, limits, name);
    }
    if (size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF) return check_jpeg(data, size, limits, name);
    // The two signatures stb_image accepts for HDR.
    if (starts_with(data, size, "#?RADIANCE\n") || starts_with(data, size, "#?RGBE\n"))
        return check_hdr(data, size, limits, name);
    return Status::success();
}

}  // namespace ccm::detail
