// io/io_internal.hpp — checksums shared by the PNG encoder (io/png.cpp) and the container checks
// the loader runs before stb_image (io/load_check.cpp). Private: not installed, not public API.
// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>

namespace ccm::detail {

/// CRC-32 of ISO 3309 / ITU-T V.42 (polynomial 0xEDB88320 reflected), as PNG chunks use (PNG
/// spec, section 5.5). Pass the previous result as `crc` to continue a running checksum; start
/// with 0.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0) noexcept;

/// Adler-32 of RFC 1950 section 8.2 (the zlib stream trailer). Continue with the previous value;
/// start with 1.
std::uint32_t adler32(const std::uint8_t* data, std::size_t size, std::uint32_t adler = 1) noexcept;

/// The Adler-32 of A followed by B from adler32(A), adler32(B) and B's length, so that pieces
/// checked on their own (in parallel) give the checksum of the whole.
std::uint32_t adler32_combine(std::uint32_t adler_a, std::uint32_t adler_b, std::uint64_t size_b) noexcept;

}  // namespace ccm::detail

#include <vector>

namespace ccm::detail {

/// Effort settings of the deflate compressor (io/deflate.cpp). The defaults were picked on the
/// 13 reference photos (docs/render-io.md#png): max_chain 64 saves only 0.0-0.3 % of the PNG size
/// for 1.1-1.4x the time; 16 costs 0.1-0.4 %.
struct DeflateOptions {
    int max_chain = 32;      ///< hash-chain candidates examined per position
    int nice_length = 128;   ///< stop searching once a match is at least this long
    int lazy_length = 16;    ///< matches shorter than this are deferred by one byte (lazy matching)
    int good_length = 8;     ///< when the deferred match is this long, search a quarter of the chain
    bool dynamic_huffman = true;  ///< also try a dynamic-Huffman block (else fixed or stored only)
    /// The fast level: the two latest positions with the same hash and one step of lazy
    /// matching, no chains (max_chain, nice, lazy and good are then unused; io/deflate.cpp,
    /// compress_fast). See png_deflate_options for the levels.
    bool fast = false;
    /// PNG row filters (io/png.cpp) are chosen from the scores of every this-many-th pixel.
    int filter_sample_step = 1;
    /// The fast level also tries the match this many bytes back (0: none). The PNG encoder
    /// gives its filtered scanline length: the same place in the row above, where a picture of
    /// flat faces repeats itself more often than any single hash candidate finds.
    std::size_t row_distance = 0;
};

/// The compressor settings of PNG level 1..9 (ccm/io.hpp, PngOptions::level): 1 is `fast`,
/// 2..9 search hash chains of growing length; 6 is the chain search of the defaults above.
DeflateOptions png_deflate_options(int level);

/// Appends raw deflate blocks (RFC 1951) for data[0..size) to `out`, starting on a byte
/// boundary; no match reaches before `data`. With `last`, the final block has BFINAL set;
/// otherwise the piece ends with an empty stored block (a "sync flush"), so it ends on a byte
/// boundary and another piece compressed on its own can follow it in the same stream.
void deflate_piece(const std::uint8_t* data, std::size_t size, bool last, std::vector<std::uint8_t>& out,
                   const DeflateOptions& options);

/// Appends a complete zlib stream (RFC 1950: header, deflate data per RFC 1951, Adler-32) that
/// decompresses to `data[0..size)`. LZ77 with hash chains over a 32 KiB window, then each block
/// is written stored, with the fixed Huffman codes, or with its own dynamic codes, whichever is
/// smallest. Deterministic: the same bytes and options give the same stream.
void zlib_compress(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& out,
                   const DeflateOptions& options = {});

}  // namespace ccm::detail

#include "ccm/image.hpp"
#include "ccm/io.hpp"

#include <cstdio>
#include <string>

namespace ccm::detail {

/// Inflates a zlib stream with stb_image's decoder (defined in io/load_stb.cpp, where stb
/// lives): an independent check of zlib_compress for the tests. False on corrupt data or when
/// the output would exceed `max_size` bytes.
bool zlib_decompress(const std::uint8_t* data, std::size_t size, std::size_t max_size, std::vector<std::uint8_t>& out);

/// encode_png (ccm/io.hpp) with explicit compressor settings (benchmarks, tests) on `threads`
/// threads (>= 1).
Status encode_png_with(const ImageView& image, const DeflateOptions& options, int threads,
                       std::vector<std::uint8_t>& out);

/// A file written in pieces and replaced atomically, as write_file (ccm/io.hpp) does with its
/// one piece: the bytes go to PATH.tmp, and commit() puts the complete file in place. Until
/// then nothing at `path` changes; a writer destroyed without a successful commit (an error on
/// the way) removes its temporary file.
class FileWriter {
public:
    FileWriter() = default;
    ~FileWriter();
    FileWriter(const FileWriter&) = delete;
    FileWriter& operator=(const FileWriter&) = delete;

    /// Creates PATH.tmp.
    Status open(const std::string& path);
    /// Appends bytes; after an error, every later call returns it again.
    Status append(const void* data, std::size_t size);
    /// Flushes and closes the temporary file and renames it to the path.
    Status commit();

private:
    void discard();

    std::string path_, tmp_;
    std::FILE* file_ = nullptr;
    Status failure_ = Status::success();
};

/// write_image (ccm/io.hpp) of a .png path: encode_png's bytes, written to the file as they are
/// made, a few bands at a time, so that neither the whole file nor all of its compressed bands
/// are ever held (docs/render-io.md#png).
Status write_png_file(const ImageView& image, const PngOptions& options, const std::string& path);

}  // namespace ccm::detail
