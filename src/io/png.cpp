// io/png.cpp — encode_png (ccm/io.hpp): a PNG encoder after the PNG specification (ISO/IEC
// 15948, W3C 2003): signature, IHDR, IDAT, IEND chunks with CRC-32 (section 5), colour types
// 0/2/4/6 at bit depth 8 or 16, no interlace, and the five row filters of section 9 chosen per
// row by the minimum sum of absolute differences (the heuristic section 12.8 recommends). The
// zlib stream comes from io/deflate.cpp.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/io.hpp"

#include "io/io_internal.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

namespace ccm {

namespace {

// Large IDAT chunks are split so that no chunk approaches the 2^31 - 1 byte limit and streaming
// decoders get data early; 1 MiB is far above any per-chunk overhead that would matter.
constexpr std::size_t kIdatChunk = std::size_t{1} << 20;

void put_be32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void write_chunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data, std::size_t size) {
    put_be32(out, static_cast<std::uint32_t>(size));
    const std::size_t type_at = out.size();
    out.insert(out.end(), type, type + 4);
    if (size) out.insert(out.end(), data, data + size);
    put_be32(out, detail::crc32(out.data() + type_at, size + 4));
}

// out[at, end) is a zlib stream: frames it in place as IDAT chunks of kIdatChunk bytes (the last
// one shorter), each with its length, type and CRC (section 5.3). The chunks are moved into
// place from the last one back, so no byte is overwritten before it has moved.
void split_into_idat_chunks(std::vector<std::uint8_t>& out, std::size_t at) {
    const std::size_t size = out.size() - at;
    const std::size_t chunks = (size + kIdatChunk - 1) / kIdatChunk;
    out.resize(out.size() + 12 * chunks);
    for (std::size_t k = chunks; k-- > 0;) {
        const std::size_t from = at + k * kIdatChunk;
        const std::size_t n = std::min(kIdatChunk, size - k * kIdatChunk);
        std::uint8_t* chunk = out.data() + at + k * (kIdatChunk + 12);
        std::memmove(chunk + 8, out.data() + from, n);
        for (int i = 0; i < 4; ++i) chunk[i] = static_cast<std::uint8_t>(n >> (24 - 8 * i));
        std::memcpy(chunk + 4, "IDAT", 4);
        const std::uint32_t crc = detail::crc32(chunk + 4, n + 4);
        for (int i = 0; i < 4; ++i) chunk[8 + n + i] = static_cast<std::uint8_t>(crc >> (24 - 8 * i));
    }
}

// Paeth predictor (section 9.4), in the form with the three distances written out.
// Both choices are computed and then selected, so the compiler can vectorise the row loops.
inline int paeth(int a, int b, int c) {
    const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
    const int b_or_c = pb <= pc ? b : c;
    return (pa <= pb && pa <= pc) ? a : b_or_c;
}

// |v| of a filtered byte read as signed: the heuristic's score.
inline std::uint32_t score(std::uint8_t v) { return v < 128 ? v : 256u - v; }

// The heuristic's score of all five filters of one row in a single pass (section 9.2): cost[t]
// is the sum of |byte| of the row filtered with type t. Only the winner is then written
// (filter_row): storing five candidate rows and copying one was a third of the filter time.
// `up` is the previous row, zeros for the first one.
void filter_costs(const std::uint8_t* row, const std::uint8_t* up, std::size_t n, std::size_t bpp,
                  std::uint64_t cost[5]) {
    std::uint64_t c0 = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0;
    // The first pixel has no left neighbour: a = c = 0, and paeth(0, b, 0) = b.
    const std::size_t head = bpp < n ? bpp : n;
    for (std::size_t i = 0; i < head; ++i) {
        const int x = row[i], b = up[i];
        c0 += score(static_cast<std::uint8_t>(x));
        c1 += score(static_cast<std::uint8_t>(x));
        c2 += score(static_cast<std::uint8_t>(x - b));
        c3 += score(static_cast<std::uint8_t>(x - (b >> 1)));
        c4 += score(static_cast<std::uint8_t>(x - b));
    }
    for (std::size_t i = head; i < n; ++i) {
        const int x = row[i], a = row[i - bpp], b = up[i], c = up[i - bpp];
        c0 += score(static_cast<std::uint8_t>(x));
        c1 += score(static_cast<std::uint8_t>(x - a));
        c2 += score(static_cast<std::uint8_t>(x - b));
        c3 += score(static_cast<std::uint8_t>(x - ((a + b) >> 1)));
        c4 += score(static_cast<std::uint8_t>(x - paeth(a, b, c)));
    }
    cost[0] = c0;
    cost[1] = c1;
    cost[2] = c2;
    cost[3] = c3;
    cost[4] = c4;
}

// The same scores from every `step`-th pixel only (step > 1): the fast level's cheap choice.
void sampled_filter_costs(const std::uint8_t* row, const std::uint8_t* up, std::size_t n, std::size_t bpp,
                          std::size_t step, std::uint64_t cost[5]) {
    std::uint64_t c[5] = {0, 0, 0, 0, 0};
    for (std::size_t at = 0; at < n; at += step * bpp) {
        const std::size_t end = std::min(n, at + bpp);
        for (std::size_t i = at; i < end; ++i) {
            const int x = row[i], b = up[i];
            const int a = at ? row[i - bpp] : 0, cc = at ? up[i - bpp] : 0;
            c[0] += score(static_cast<std::uint8_t>(x));
            c[1] += score(static_cast<std::uint8_t>(x - a));
            c[2] += score(static_cast<std::uint8_t>(x - b));
            c[3] += score(static_cast<std::uint8_t>(x - ((a + b) >> 1)));
            c[4] += score(static_cast<std::uint8_t>(x - paeth(a, b, cc)));
        }
    }
    for (int t = 0; t < 5; ++t) cost[t] = c[t];
}

// Row filtered with `type` into dst[0 .. n).
void filter_row(int type, const std::uint8_t* row, const std::uint8_t* up, std::size_t n, std::size_t bpp,
                std::uint8_t* dst) {
    const std::size_t head = bpp < n ? bpp : n;
    switch (type) {
    case 0:
        std::memcpy(dst, row, n);
        return;
    case 1:
        std::memcpy(dst, row, head);
        for (std::size_t i = head; i < n; ++i) dst[i] = static_cast<std::uint8_t>(row[i] - row[i - bpp]);
        return;
    case 2:
        for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<std::uint8_t>(row[i] - up[i]);
        return;
    case 3:
        for (std::size_t i = 0; i < head; ++i) dst[i] = static_cast<std::uint8_t>(row[i] - (up[i] >> 1));
        for (std::size_t i = head; i < n; ++i)
            dst[i] = static_cast<std::uint8_t>(row[i] - ((row[i - bpp] + up[i]) >> 1));
        return;
    default:
        for (std::size_t i = 0; i < head; ++i) dst[i] = static_cast<std::uint8_t>(row[i] - up[i]);
        for (std::size_t i = head; i < n; ++i)
            dst[i] = static_cast<std::uint8_t>(row[i] - paeth(row[i - bpp], up[i], up[i - bpp]));
        return;
    }
}

}  // namespace

detail::DeflateOptions detail::png_deflate_options(int level) {
    // {max_chain, nice_length, lazy_length, good_length}; level 6 is DeflateOptions' defaults.
    static constexpr int kChainLevels[8][4] = {{4, 16, 0, 4},     {8, 32, 4, 4},      {16, 64, 8, 8},
                                               {24, 96, 16, 8},   {32, 128, 16, 8},   {64, 258, 32, 16},
                                               {256, 258, 128, 32}, {1024, 258, 258, 32}};
    DeflateOptions o;
    if (level <= 1) {
        // Filter scores from every 8th pixel: on the 13 photos' reconstructions and overlays the
        // files grow by under 0.2 % against scoring every pixel, for a third of the filter time.
        o.fast = true;
        o.filter_sample_step = 8;
        return o;
    }
    const int* k = kChainLevels[std::min(level, 9) - 2];
    o.max_chain = k[0];
    o.nice_length = k[1];
    o.lazy_length = k[2];
    o.good_length = k[3];
    return o;
}

Status encode_png(const ImageView& image, std::vector<std::uint8_t>& out) {
    return encode_png(image, kDefaultPngLevel, out);
}

Status encode_png(const ImageView& image, int level, std::vector<std::uint8_t>& out) {
    if (level < 1 || level > 9) {
        out.clear();
        return Status::error(StatusCode::invalid_argument,
                             "PNG encoder: level " + std::to_string(level) + " is outside 1..9");
    }
    return detail::encode_png_with(image, detail::png_deflate_options(level), out);
}

Status detail::encode_png_with(const ImageView& image, const DeflateOptions& options, std::vector<std::uint8_t>& out) {
    out.clear();
    Limits any;
    any.max_pixels = std::numeric_limits<std::int64_t>::max();
    any.max_dimension = std::numeric_limits<std::int32_t>::max();
    Status s = check_view(image, any, "PNG encoder input");
    if (!s) return s;
    if (image.type == SampleType::f32) {
        Image u8;
        s = to_u8(image, u8);
        if (!s) return s;
        return encode_png_with(u8.view(), options, out);
    }
    const std::size_t w = static_cast<std::size_t>(image.width), h = static_cast<std::size_t>(image.height);
    const std::size_t nc = static_cast<std::size_t>(image.channels);
    const bool sixteen = image.type == SampleType::u16;
    const std::size_t bpp = nc * (sixteen ? 2 : 1);  // bytes per pixel, the filters' unit
    const std::size_t row_bytes = w * bpp;
    if (row_bytes + 1 > (std::numeric_limits<std::size_t>::max() - 1) / h)
        return Status::error(StatusCode::limit_exceeded, "PNG encoder input: image too large to encode");

    // Filtered scanlines: a filter-type byte, then the row (section 7.3). Every byte is written
    // below, so the buffer is not zeroed first (a pass over fresh memory saved).
    const std::size_t filtered_size = (row_bytes + 1) * h;
    std::unique_ptr<std::uint8_t[]> filtered(new std::uint8_t[filtered_size]);
    std::vector<std::uint8_t> raw(row_bytes), up(row_bytes, 0);
    for (std::size_t y = 0; y < h; ++y) {
        const std::uint8_t* src = image.row(static_cast<std::int32_t>(y));
        if (sixteen) {
            // PNG samples are big-endian (section 7.1).
            for (std::size_t i = 0; i < w * nc; ++i) {
                std::uint16_t v;
                std::memcpy(&v, src + 2 * i, 2);
                raw[2 * i] = static_cast<std::uint8_t>(v >> 8);
                raw[2 * i + 1] = static_cast<std::uint8_t>(v & 0xFFu);
            }
        } else {
            std::memcpy(raw.data(), src, row_bytes);
        }
        std::uint64_t cost[5];
        const std::size_t step = static_cast<std::size_t>(std::max(1, options.filter_sample_step));
        if (step == 1)
            filter_costs(raw.data(), up.data(), row_bytes, bpp, cost);
        else
            sampled_filter_costs(raw.data(), up.data(), row_bytes, bpp, step, cost);
        int best = 0;
        for (int t = 1; t < 5; ++t)
            if (cost[t] < cost[best]) best = t;  // strict: ties keep the lower filter type
        std::uint8_t* dst = filtered.get() + y * (row_bytes + 1);
        dst[0] = static_cast<std::uint8_t>(best);
        filter_row(best, raw.data(), up.data(), row_bytes, bpp, dst + 1);
        up.swap(raw);
    }

    static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    // Room for a stream of half the raw size with its chunk framing: enough for most pictures
    // (untouched capacity costs no memory), so neither the stream nor the framing reallocates.
    out.reserve(filtered_size / 2 + 64 + 12 * (filtered_size / 2 / kIdatChunk + 2));
    out.insert(out.end(), kSignature, kSignature + 8);
    std::uint8_t ihdr[13];
    for (int i = 0; i < 4; ++i) {
        ihdr[i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(image.width) >> (24 - 8 * i));
        ihdr[4 + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(image.height) >> (24 - 8 * i));
    }
    static constexpr std::uint8_t kColourType[5] = {0, 0, 4, 2, 6};  // by channel count
    ihdr[8] = sixteen ? 16 : 8;
    ihdr[9] = kColourType[nc];
    ihdr[10] = 0;  // deflate
    ihdr[11] = 0;  // adaptive filtering
    ihdr[12] = 0;  // no interlace
    write_chunk(out, "IHDR", ihdr, sizeof ihdr);

    // The zlib stream goes straight after IHDR and is then cut into IDAT chunks in place, so
    // the file is never held twice (a smaller peak).
    DeflateOptions deflate = options;
    deflate.row_distance = row_bytes + 1;
    const std::size_t zlib_at = out.size();
    detail::zlib_compress(filtered.get(), filtered_size, out, deflate);
    filtered.reset();
    split_into_idat_chunks(out, zlib_at);
    write_chunk(out, "IEND", nullptr, 0);
    return Status::success();
}

}  // namespace ccm
