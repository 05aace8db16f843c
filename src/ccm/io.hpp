// ccm/io.hpp — reading images (stb_image: PNG, JPEG, BMP, TGA, GIF first frame, PSD, HDR; our own
// PGM/PPM decoder), writing them (our own PGM/PPM and PNG encoders: zlib deflate with LZ77 +
// fixed or dynamic Huffman), and the small text writers the stages share: JSON for statistics
// and SVG for drawings.
//
// Every function returns a Status whose message names the file (or "<memory>") and the problem.
// Nothing here throws, prints or aborts.
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/image.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ccm {

// ---------------------------------------------------------------------------------------------
// Files
// ---------------------------------------------------------------------------------------------

/// Whole file into `bytes`. io_error names the path and the OS reason.
Status read_file(const std::string& path, std::vector<std::uint8_t>& bytes);
/// Write `size` bytes to `path`, replacing it. Written to "path.tmp" first, then the old `path` is
/// removed and "path.tmp" renamed to it, so a failed write never leaves a half file under the
/// real name and a reader sees the old file, for an instant no file, or the whole new one.
/// (Removing first is what makes replacing a file as fast as creating one on ext4,
/// docs/render-io.md#output-files.)
Status write_file(const std::string& path, const void* data, std::size_t size);
inline Status write_file(const std::string& path, const std::string& text) {
    return write_file(path, text.data(), text.size());
}

// ---------------------------------------------------------------------------------------------
// Reading images
// ---------------------------------------------------------------------------------------------

/// Decode an image file. 16-bit PNG/PGM/PSD stay 16-bit (SampleType::u16), HDR becomes f32 on the
/// 0..255 scale (radiance 1.0 → 255), the rest 8-bit; channels as stored (1..4; GIF always 4). Errors: io_error (missing, unreadable), decode_error (empty,
/// truncated, corrupt, unsupported format), limit_exceeded (larger than `limits`, checked from the
/// header before decoding). On error `out` is left empty.
Status load_image(const std::string& path, Image& out, const Limits& limits = {});
/// The same from bytes in memory; `name` is used in messages.
Status load_image_from_memory(const void* data, std::size_t size, Image& out,
                              const Limits& limits = {}, const char* name = "<memory>");

// ---------------------------------------------------------------------------------------------
// Writing images
// ---------------------------------------------------------------------------------------------

/// Binary PGM (1 channel) or PPM (3 channels), 8-bit or 16-bit (big-endian, maxval 65535).
/// 2 and 4 channels: alpha dropped. f32: converted with to_u8.
Status encode_pnm(const ImageView& image, std::vector<std::uint8_t>& out);
/// PNG: 8-bit gray, gray+alpha, RGB, RGBA and 16-bit of the same; f32 is converted with to_u8.
/// Real compression (per-row filter choice, LZ77 + fixed or dynamic Huffman deflate), CRC and
/// Adler-32. Deterministic: the same pixels always give the same bytes.
/// Written at kDefaultPngLevel.
Status encode_png(const ImageView& image, std::vector<std::uint8_t>& out);
/// PNG compression effort, 1..9. 1 (the default): two hash candidates per position and no chains,
/// the fastest, with files a few per cent larger than zlib -6's; 2..9: hash chains of growing
/// length with lazy matching (6 about zlib -6, 9 the smallest files).
/// The pixels decoded are the same at every level.
constexpr int kDefaultPngLevel = 1;
/// PNG at `level` (1..9; anything else is invalid_argument).
Status encode_png(const ImageView& image, int level, std::vector<std::uint8_t>& out);
/// Settings of the PNG encoder.
struct PngOptions {
    int level = kDefaultPngLevel;  ///< 1..9, as above
    /// Threads, >= 1 (else invalid_argument). The image is compressed in bands of rows of about
    /// 256 KiB, each on its own (docs/render-io.md#png), so the file is the same, byte for byte,
    /// for every count.
    int threads = 1;
};
Status encode_png(const ImageView& image, const PngOptions& options, std::vector<std::uint8_t>& out);
/// Rows [y0, y1) of an 8-bit image, tightly packed (width · channels bytes a row), written into
/// `dst`, for write_png_rows. It is called for a band of rows at a time, from up to
/// PngOptions::threads threads at once (so it must be safe to call concurrently), and the row
/// above each band but the first is asked for again with it; the same rows must always get the
/// same bytes. An error ends the file's writing with that Status.
using PngRowSource = std::function<Status(std::int32_t y0, std::int32_t y1, std::uint8_t* dst)>;
/// A PNG file of a width x height 8-bit image of 1..4 channels whose rows `rows` makes as the
/// encoder needs them, a band of about 256 KiB at a time: the bytes write_image gives for the
/// whole image, which is never held. For an image made only to be written, such as a mesh's
/// reconstruction (render.hpp, write_coverage_png). Written atomically, as write_image.
/// invalid_argument for a bad size, channel count, options or an empty source.
Status write_png_rows(std::int32_t width, std::int32_t height, std::int32_t channels, const PngRowSource& rows,
                      const std::string& path, const PngOptions& options);
/// Encode by the extension of `path` (.png, .pgm, .ppm, .pnm; case-insensitive) and write it.
/// invalid_argument for any other extension.
Status write_image(const ImageView& image, const std::string& path);
/// The same with the PNG level for .png paths (ignored for PNM).
Status write_image(const ImageView& image, const std::string& path, int png_level);
/// The same with the PNG encoder's settings for .png paths (ignored for PNM).
Status write_image(const ImageView& image, const std::string& path, const PngOptions& png);
/// Encode by a format name ("png", "pgm", "ppm", "pnm") into memory (used for "-" = stdout).
/// "pgm" always writes gray (colour input becomes to_gray luma), "ppm" always colour (gray input
/// is replicated into R, G, B), "pnm" and "png" keep the channels (PNM drops alpha). Case-insensitive.
Status encode_image(const ImageView& image, const std::string& format,
                    std::vector<std::uint8_t>& out);

// ---------------------------------------------------------------------------------------------
// JSON
// ---------------------------------------------------------------------------------------------

/// A streaming JSON writer into a string: correct escaping (quotes, backslash, control
/// characters as \u00XX, UTF-8 passed through), numbers in the shortest form that reads back to
/// the same double, independent of the C locale; NaN and infinities are written as null.
/// Commas are placed for you. Misuse (a value where a key is due) is a programming error that
/// `ok()` reports as false.
class JsonWriter {
public:
    JsonWriter& begin_object();
    JsonWriter& end_object();
    JsonWriter& begin_array();
    JsonWriter& end_array();
    JsonWriter& key(const std::string& name);
    JsonWriter& value(const std::string& text);
    JsonWriter& value(const char* text);
    JsonWriter& value(double number);
    JsonWriter& value(std::int64_t number);
    JsonWriter& value(int number) { return value(static_cast<std::int64_t>(number)); }
    JsonWriter& value(std::uint32_t number) { return value(static_cast<std::int64_t>(number)); }
    JsonWriter& value(bool flag);
    JsonWriter& null();
    /// The text so far, with a newline at the end when the top-level value is closed.
    const std::string& str() const { return text_; }
    bool ok() const { return ok_; }

private:
    void before_value();
    std::string text_;
    std::vector<char> stack_;  // '{' or '['
    std::vector<bool> has_items_;
    bool expect_value_ = false;  // a key was written, its value is due
    bool ok_ = true;
};

// ---------------------------------------------------------------------------------------------
// SVG
// ---------------------------------------------------------------------------------------------

/// A minimal SVG builder. The viewBox is [0, width] x [0, height] in image pixels (y down), so
/// the drawing lines up with the image at any display size.
class SvgWriter {
public:
    SvgWriter(double width, double height);
    /// The same, writing into `buffer`'s storage (its text is dropped, its capacity reused): a
    /// caller that writes several documents then takes no new memory for each.
    SvgWriter(double width, double height, std::string buffer);
    /// A filled polygon; `stroke_width` <= 0 draws no outline. `id` > = 0 adds id="f<id>".
    void polygon(const std::vector<Vec2>& points, Rgb8 fill, double stroke_width = 0.0,
                 Rgb8 stroke = {}, std::int64_t id = -1);
    void line(Vec2 a, Vec2 b, Rgb8 stroke, double stroke_width);
    void circle(Vec2 centre, double radius, Rgb8 fill);
    /// Embeds raw SVG markup (the caller is responsible for it being well-formed).
    void raw(const std::string& markup);
    /// The finished document (closes the root element; call once).
    std::string finish();
    /// The finished document moved out of the writer, which is left empty: no copy of the
    /// text, which for a mesh of 10,000 faces is megabytes.
    std::string release();

private:
    std::string text_;
};

}  // namespace ccm
