// io/png.cpp — encode_png (ccm/io.hpp): a PNG encoder after the PNG specification (ISO/IEC
// 15948, W3C 2003): signature, IHDR, IDAT, IEND chunks with CRC-32 (section 5), colour types
// 0/2/4/6 at bit depth 8 or 16, no interlace, and the five row filters of section 9 chosen per
// row by the minimum sum of absolute differences (the heuristic section 12.8 recommends). The
// zlib stream comes from io/deflate.cpp.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/io.hpp"

#include "ccm/detail/parallel.hpp"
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

// Paeth's prediction (section 9.4) in 16-bit arithmetic, which the compiler vectorises eight
// bytes to a register (an int form: four; 5 against 14 instructions a byte): with
// p = b - c and q = a - c, the three distances are |p|, |q| and |p + q|, all within int16.
inline std::uint8_t paeth_residual(std::uint8_t x, std::uint8_t a8, std::uint8_t b8, std::uint8_t c8) {
    const std::int16_t a = a8, b = b8, c = c8;
    const std::int16_t p = static_cast<std::int16_t>(b - c), q = static_cast<std::int16_t>(a - c);
    const std::int16_t r = static_cast<std::int16_t>(p + q);
    const std::int16_t pa = static_cast<std::int16_t>(p < 0 ? -p : p);
    const std::int16_t pb = static_cast<std::int16_t>(q < 0 ? -q : q);
    const std::int16_t pc = static_cast<std::int16_t>(r < 0 ? -r : r);
    const std::int16_t b_or_c = pb <= pc ? b : c;
    const std::int16_t predicted = (pa <= pb && pa <= pc) ? a : b_or_c;
    return static_cast<std::uint8_t>(x - predicted);
}

// floor((a + b) / 2) without leaving 8 bits (the common bits, plus half the differing ones), so
// that the compiler vectorises the Average filter sixteen bytes to a register.
inline std::uint8_t floor_mean(std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>((a & b) + ((a ^ b) >> 1));
}

// |v| of a filtered byte read as signed, as min(v, -v) in 8 bits (for v = 128 both are 128):
// the form the compiler vectorises in the sampled scores below.
inline std::uint8_t score8(std::uint8_t v) {
    const std::uint8_t negated = static_cast<std::uint8_t>(0u - v);
    return v < negated ? v : negated;
}

// Adds the heuristic's score of byte x under each of the five filters (section 9.2) to s[0..4],
// by filter type; a, b and c are its left, upper and upper-left neighbours, 0 where the row has
// none (then Sub is x, Average x - b / 2 and Paeth's prediction b, as the filters define).
template <typename Sum>
inline void add_filter_scores(std::uint8_t x, std::uint8_t a, std::uint8_t b, std::uint8_t c, Sum (&s)[5]) {
    s[0] += score8(x);
    s[1] += score8(static_cast<std::uint8_t>(x - a));
    s[2] += score8(static_cast<std::uint8_t>(x - b));
    s[3] += score8(static_cast<std::uint8_t>(x - floor_mean(a, b)));
    s[4] += score8(paeth_residual(x, a, b, c));
}

// The heuristic's score of all five filters of one row in a single pass (section 9.2): cost[t]
// is the sum of |byte| of the row filtered with type t. Only the winner is then written
// (filter_row): storing five candidate rows and copying one was a third of the filter time.
// `up` is the previous row, zeros for the first one.
void filter_costs(const std::uint8_t* row, const std::uint8_t* up, std::size_t n, std::size_t bpp,
                  std::uint64_t cost[5]) {
    std::uint64_t s[5] = {0, 0, 0, 0, 0};
    // The first pixel has no left neighbour: a = c = 0.
    const std::size_t head = bpp < n ? bpp : n;
    for (std::size_t i = 0; i < head; ++i) add_filter_scores(row[i], 0, up[i], 0, s);
    for (std::size_t i = head; i < n; ++i) add_filter_scores(row[i], row[i - bpp], up[i], up[i - bpp], s);
    for (int t = 0; t < 5; ++t) cost[t] = s[t];
}

// Bytes of the sampled pixels gathered with their neighbours a (left), b (up), c (up-left),
// scored a chunk at a time in a loop without gaps, which the compiler vectorises: scoring the
// strided pixels in place cost 9 instructions per byte of the image at step 8.
struct SampleChunk {
    static constexpr std::size_t kSize = 256;
    std::uint8_t x[kSize], a[kSize], b[kSize], c[kSize];

    // Adds the five sums of the first m samples to cost. Each sum is < 256 * 128: 32 bits hold it.
    void score_into(std::size_t m, std::uint64_t cost[5]) const {
        std::uint32_t s[5] = {0, 0, 0, 0, 0};
        for (std::size_t k = 0; k < m; ++k) add_filter_scores(x[k], a[k], b[k], c[k], s);
        for (int t = 0; t < 5; ++t) cost[t] += s[t];
    }
};

// The row's pixels every `stride` bytes (a multiple of Bpp), gathered into a chunk and scored
// into cost. n is a multiple of Bpp (whole pixels), a compile-time constant for every pixel
// size so that the gather is unrolled (with a run-time count the compiler called memcpy for
// each pixel's few bytes); the count m is a local, which the byte stores cannot alias.
template <std::size_t Bpp>
void score_samples(const std::uint8_t* row, const std::uint8_t* up, std::size_t n, std::size_t stride,
                   std::uint64_t cost[5]) {
    SampleChunk chunk;
    std::size_t m = 0;
    // The first pixel has no left neighbour: a = c = 0.
    for (std::size_t i = 0; i < Bpp; ++i, ++m) {
        chunk.x[m] = row[i];
        chunk.a[m] = 0;
        chunk.b[m] = up[i];
        chunk.c[m] = 0;
    }
    for (std::size_t at = stride; at < n; at += stride) {
        if (m + Bpp > SampleChunk::kSize) {
            chunk.score_into(m, cost);
            m = 0;
        }
        for (std::size_t i = at; i < at + Bpp; ++i, ++m) {
            chunk.x[m] = row[i];
            chunk.a[m] = row[i - Bpp];
            chunk.b[m] = up[i];
            chunk.c[m] = up[i - Bpp];
        }
    }
    chunk.score_into(m, cost);
}

// The scores of filter_costs from every `step`-th pixel only (step > 1): the fast level's cheap
// choice. The sums are the same as scoring each sampled pixel in turn.
void sampled_filter_costs(const std::uint8_t* row, const std::uint8_t* up, std::size_t n, std::size_t bpp,
                          std::size_t step, std::uint64_t cost[5]) {
    for (int t = 0; t < 5; ++t) cost[t] = 0;
    const std::size_t stride = step * bpp;
    switch (bpp) {  // 1..4 bytes at 8 bits, 2, 4, 6, 8 at 16
    case 1: score_samples<1>(row, up, n, stride, cost); break;
    case 2: score_samples<2>(row, up, n, stride, cost); break;
    case 3: score_samples<3>(row, up, n, stride, cost); break;
    case 4: score_samples<4>(row, up, n, stride, cost); break;
    case 6: score_samples<6>(row, up, n, stride, cost); break;
    default: score_samples<8>(row, up, n, stride, cost); break;
    }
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
        for (std::size_t i = head; i < n; ++i) dst[i] = static_cast<std::uint8_t>(row[i] - floor_mean(row[i - bpp], up[i]));
        return;
    default:
        for (std::size_t i = 0; i < head; ++i) dst[i] = static_cast<std::uint8_t>(row[i] - up[i]);
        for (std::size_t i = head; i < n; ++i) dst[i] = paeth_residual(row[i], row[i - bpp], up[i], up[i - bpp]);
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
    return detail::encode_png_with(image, detail::png_deflate_options(level), 1, out);
}

namespace {

Status check_png_options(const PngOptions& options) {
    if (options.level < 1 || options.level > 9 || options.threads < 1)
        return Status::error(StatusCode::invalid_argument,
                             "PNG encoder: level " + std::to_string(options.level) + " is outside 1..9 or threads " +
                                 std::to_string(options.threads) + " is below 1");
    return Status::success();
}

}  // namespace

Status encode_png(const ImageView& image, const PngOptions& options, std::vector<std::uint8_t>& out) {
    const Status s = check_png_options(options);
    if (!s) {
        out.clear();
        return s;
    }
    return detail::encode_png_with(image, detail::png_deflate_options(options.level), options.threads, out);
}

namespace {

// The image is filtered and compressed in bands of whole rows, about kPngBandBytes of filtered
// scanlines each, every band on its own (its matches never reach into the band before), so
// bands can run on any thread and the file does not depend on the thread count. 256 KiB: on the
// 26 PNGs `ccm run` writes for the 13 photos the files grow by 0.5 % in all against one band for
// the whole image (1.1 % with 128 KiB), and a band's data stays in the core's cache between
// filtering and compressing.
constexpr std::size_t kPngBandBytes = std::size_t{1} << 18;

// Per-thread memory of the band encoder: the band's filtered scanlines and, for 16-bit images,
// the current and the previous row in PNG's big-endian byte order.
struct PngBandScratch {
    std::vector<std::uint8_t> filtered, row, up;
    std::vector<std::uint8_t> rows;  // a band's rows from a row source (write_png_rows)
};

// One band's part of the zlib stream, framed as IDAT chunks (all but the last band), with the
// Adler-32 and length of its filtered scanlines.
struct PngBand {
    std::vector<std::uint8_t> chunks;
    std::uint32_t adler = 1;
    std::size_t size = 0;
    Status status = Status::success();  // of its rows' source
};

// Row y as PNG stores it (section 7.1): 8-bit rows are the image's own bytes; 16-bit samples are
// written big-endian into `scratch` (row_bytes long).
const std::uint8_t* png_scanline(const ImageView& image, std::size_t y, std::size_t row_bytes,
                                 std::vector<std::uint8_t>& scratch) {
    const std::uint8_t* src = image.row(static_cast<std::int32_t>(y));
    if (image.type != SampleType::u16) return src;
    for (std::size_t i = 0; i < row_bytes; i += 2) {
        std::uint16_t v;
        std::memcpy(&v, src + i, 2);
        scratch[i] = static_cast<std::uint8_t>(v >> 8);
        scratch[i + 1] = static_cast<std::uint8_t>(v & 0xFFu);
    }
    return scratch.data();
}

// A band's rows filtered into dst: per row a filter-type byte, then the row filtered with the
// type of the lowest score (section 7.3, 12.8); ties keep the lower type. `rows` shows the
// band's rows, after the row above the band when `has_up` (every band but the first): that
// row is the first filter's `up`.
void filter_band(const ImageView& rows, bool has_up, std::size_t row_bytes, std::size_t bpp,
                 std::size_t sample_step, PngBandScratch& scratch, std::uint8_t* dst) {
    scratch.row.resize(row_bytes);
    scratch.up.assign(row_bytes, 0);
    const std::size_t n = static_cast<std::size_t>(rows.height);
    std::size_t y = 0;
    const std::uint8_t* up = has_up ? png_scanline(rows, y++, row_bytes, scratch.up) : scratch.up.data();
    for (; y < n; ++y, dst += row_bytes + 1) {
        const std::uint8_t* row = png_scanline(rows, y, row_bytes, scratch.row);
        std::uint64_t cost[5];
        if (sample_step == 1)
            filter_costs(row, up, row_bytes, bpp, cost);
        else
            sampled_filter_costs(row, up, row_bytes, bpp, sample_step, cost);
        int best = 0;
        for (int t = 1; t < 5; ++t)
            if (cost[t] < cost[best]) best = t;
        dst[0] = static_cast<std::uint8_t>(best);
        filter_row(best, row, up, row_bytes, bpp, dst + 1);
        if (rows.type == SampleType::u16) {
            // The converted row becomes the next row's `up`: swap the buffers, not the bytes.
            scratch.row.swap(scratch.up);
            up = scratch.up.data();
        } else {
            up = row;
        }
    }
}

// The signature and the IHDR chunk (section 11.2.2) of an 8- or 16-bit image.
void write_png_header(const ImageView& image, std::vector<std::uint8_t>& out) {
    static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    out.insert(out.end(), kSignature, kSignature + 8);
    std::uint8_t ihdr[13];
    for (int i = 0; i < 4; ++i) {
        ihdr[i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(image.width) >> (24 - 8 * i));
        ihdr[4 + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(image.height) >> (24 - 8 * i));
    }
    static constexpr std::uint8_t kColourType[5] = {0, 0, 4, 2, 6};  // by channel count
    ihdr[8] = image.type == SampleType::u16 ? 16 : 8;
    ihdr[9] = kColourType[image.channels];
    ihdr[10] = 0;  // deflate
    ihdr[11] = 0;  // adaptive filtering
    ihdr[12] = 0;  // no interlace
    write_chunk(out, "IHDR", ihdr, sizeof ihdr);
}

// Bands compressed at once, then handed on in order: fixed (the bytes never depend on it), 8
// bands of 256 KiB keep what is held to about 2 MiB of compressed data whatever the image
// size, and start the threads once per 2 MiB of scanlines.
constexpr std::size_t kBandsPerGroup = 8;

// The PNG of an image of the size, channels and sample type of `shape` (checked by the caller:
// 8- or 16-bit, of a size whose scanlines fit a size_t), its bytes handed in order to
// emit(const std::uint8_t*, std::size_t), which returns a Status. The image's rows come from
// rows(y0, y1, scratch, view), which returns a Status and sets `view` to rows [y0, y1) of the
// image (scratch: the calling worker's, for rows it makes). Bands of whole rows, compressed on
// their own and joined by sync flushes (deflate_piece) into one zlib stream: the first band
// carries the zlib header, the last the final block and the Adler-32 of the whole, combined
// from the bands' own. The bands are made kBandsPerGroup at a time on up to `threads` threads
// and emitted as soon as their group is done, so what is held is one group's compressed bands,
// never the whole file.
template <typename Rows, typename Emit>
Status encode_png_bands(const ImageView& shape, Rows&& rows, const detail::DeflateOptions& options, int threads,
                        Emit&& emit) {
    const std::size_t w = static_cast<std::size_t>(shape.width), h = static_cast<std::size_t>(shape.height);
    const std::size_t nc = static_cast<std::size_t>(shape.channels);
    const std::size_t bpp = nc * (shape.type == SampleType::u16 ? 2 : 1);  // bytes per pixel, the filters' unit
    const std::size_t row_bytes = w * bpp;

    std::vector<std::uint8_t> header;
    write_png_header(shape, header);
    Status st = emit(header.data(), header.size());
    if (!st) return st;

    const std::size_t band_rows = std::max<std::size_t>(1, kPngBandBytes / (row_bytes + 1));
    const std::size_t bands = (h + band_rows - 1) / band_rows;
    const std::size_t step = static_cast<std::size_t>(std::max(1, options.filter_sample_step));
    detail::DeflateOptions deflate = options;
    deflate.row_distance = row_bytes + 1;
    std::vector<PngBand> group(std::min(bands, kBandsPerGroup));
    std::vector<PngBandScratch> scratch(detail::worker_count(threads, group.size()));
    std::uint32_t adler = 1;
    for (std::size_t first = 0; first < bands; first += group.size()) {
        const std::size_t count = std::min(group.size(), bands - first);
        detail::parallel_for(threads, count, [&](std::size_t g, std::size_t worker) {
            const std::size_t b = first + g;
            const std::size_t y0 = b * band_rows, y1 = std::min(h, y0 + band_rows);
            PngBandScratch& sc = scratch[worker];
            PngBand& piece = group[g];
            piece.chunks.clear();  // keeps its room for the next group
            piece.size = (y1 - y0) * (row_bytes + 1);
            ImageView band;
            piece.status = rows(b == 0 ? 0 : y0 - 1, y1, sc, band);  // with the row above, for its filter
            if (!piece.status) return;
            // Every byte is written by filter_band, so resize's zeros are only paid once a thread.
            if (sc.filtered.size() < piece.size) sc.filtered.resize(piece.size);
            filter_band(band, b > 0, row_bytes, bpp, step, sc, sc.filtered.data());
            piece.adler = detail::adler32(sc.filtered.data(), piece.size);
            if (b == 0) {
                // CMF 0x78: deflate with a 32 KiB window; FLG 0x9C: default level, no dictionary,
                // and (CMF * 256 + FLG) % 31 == 0 (RFC 1950 section 2.2).
                piece.chunks.push_back(0x78);
                piece.chunks.push_back(0x9C);
            }
            const bool last = b + 1 == bands;
            detail::deflate_piece(sc.filtered.data(), piece.size, last, piece.chunks, deflate);
            if (!last) split_into_idat_chunks(piece.chunks, 0);
        });
        for (std::size_t g = 0; g < count; ++g) {
            PngBand& piece = group[g];
            if (!piece.status) return piece.status;
            adler = first + g == 0 ? piece.adler : detail::adler32_combine(adler, piece.adler, piece.size);
            if (first + g + 1 == bands) {  // the stream's end: the Adler-32 of the whole
                for (int shift = 24; shift >= 0; shift -= 8)
                    piece.chunks.push_back(static_cast<std::uint8_t>(adler >> shift));
                split_into_idat_chunks(piece.chunks, 0);
            }
            st = emit(piece.chunks.data(), piece.chunks.size());
            if (!st) return st;
        }
    }
    std::vector<std::uint8_t> end;
    write_chunk(end, "IEND", nullptr, 0);
    return emit(end.data(), end.size());
}

// The rows of a whole image, for encode_png_bands: a view into it, nothing copied.
auto rows_of(const ImageView& image) {
    return [image](std::size_t y0, std::size_t y1, PngBandScratch&, ImageView& band) {
        band = image;
        band.data = image.row(static_cast<std::int32_t>(y0));
        band.height = static_cast<std::int32_t>(y1 - y0);
        return Status::success();
    };
}

// Whether `height` scanlines of `row_bytes` bytes, each after its filter byte, fit a size_t.
bool scanlines_fit(std::size_t row_bytes, std::size_t height) {
    return row_bytes + 1 <= (std::numeric_limits<std::size_t>::max() - 1) / height;
}

// encode_png_bands into the file at `path`, written as a FileWriter: replaced only when complete.
template <typename Rows>
Status encode_png_file(const ImageView& shape, Rows&& rows, const PngOptions& options, const std::string& path) {
    detail::FileWriter file;
    Status s = file.open(path);
    if (s)
        s = encode_png_bands(shape, rows, detail::png_deflate_options(options.level), options.threads,
                             [&file](const std::uint8_t* data, std::size_t size) { return file.append(data, size); });
    if (s) s = file.commit();
    return s;
}

// The checks of encode_png_with and write_png_file; a float image is converted to 8 bits into
// `u8` and `view` then shows it.
Status check_png_input(const ImageView& image, int threads, Image& u8, ImageView& view) {
    if (threads < 1) return Status::error(StatusCode::invalid_argument, "PNG encoder: threads must be >= 1");
    Limits any;
    any.max_pixels = std::numeric_limits<std::int64_t>::max();
    any.max_dimension = std::numeric_limits<std::int32_t>::max();
    Status s = check_view(image, any, "PNG encoder input");
    if (!s) return s;
    view = image;
    if (image.type == SampleType::f32) {
        s = to_u8(image, u8);
        if (!s) return s;
        view = u8.view();
    }
    const std::size_t bpp = static_cast<std::size_t>(view.channels) * (view.type == SampleType::u16 ? 2 : 1);
    const std::size_t row_bytes = static_cast<std::size_t>(view.width) * bpp;
    if (!scanlines_fit(row_bytes, static_cast<std::size_t>(view.height)))
        return Status::error(StatusCode::limit_exceeded, "PNG encoder input: image too large to encode");
    return Status::success();
}

}  // namespace

Status detail::encode_png_with(const ImageView& image, const DeflateOptions& options, int threads,
                               std::vector<std::uint8_t>& out) {
    out.clear();
    Image u8;
    ImageView view;
    Status s = check_png_input(image, threads, u8, view);
    if (!s) return s;
    return encode_png_bands(view, rows_of(view), options, threads, [&out](const std::uint8_t* data, std::size_t size) {
        out.insert(out.end(), data, data + size);
        return Status::success();
    });
}

Status detail::write_png_file(const ImageView& image, const PngOptions& options, const std::string& path) {
    Status s = check_png_options(options);
    Image u8;
    ImageView view;
    if (s) s = check_png_input(image, options.threads, u8, view);
    if (!s) return Status::error(s.code, path + ": " + s.message);
    return encode_png_file(view, rows_of(view), options, path);
}

Status write_png_rows(std::int32_t width, std::int32_t height, std::int32_t channels, const PngRowSource& rows,
                      const std::string& path, const PngOptions& options) {
    Status s = check_png_options(options);
    if (s && (width <= 0 || height <= 0 || channels < 1 || channels > 4 || !rows))
        s = Status::error(StatusCode::invalid_argument,
                          "PNG encoder: a " + std::to_string(width) + "x" + std::to_string(height) + " image of " +
                              std::to_string(channels) + " channels (needs a size >= 1, 1..4 channels and a row source)");
    const std::size_t row_bytes = static_cast<std::size_t>(std::max(width, 0)) * static_cast<std::size_t>(std::max(channels, 0));
    if (s && !scanlines_fit(row_bytes, static_cast<std::size_t>(height)))
        s = Status::error(StatusCode::limit_exceeded, "PNG encoder: image too large to encode");
    if (!s) return Status::error(s.code, path + ": " + s.message);
    ImageView shape;
    shape.width = width;
    shape.height = height;
    shape.channels = channels;
    shape.type = SampleType::u8;
    shape.stride_bytes = static_cast<std::ptrdiff_t>(row_bytes);
    auto made_rows = [&](std::size_t y0, std::size_t y1, PngBandScratch& sc, ImageView& band) {
        // Room for a row more than the first band asks for: the later bands come with the row
        // above them, and growing the buffer then would take fresh pages for all of it.
        if (sc.rows.capacity() < (y1 - y0) * row_bytes) sc.rows.reserve((y1 - y0 + 1) * row_bytes);
        sc.rows.resize((y1 - y0) * row_bytes);
        band = shape;
        band.data = sc.rows.data();
        band.height = static_cast<std::int32_t>(y1 - y0);
        return rows(static_cast<std::int32_t>(y0), static_cast<std::int32_t>(y1), sc.rows.data());
    };
    return encode_png_file(shape, made_rows, options, path);
}

}  // namespace ccm
