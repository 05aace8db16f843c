// io/load_internal.hpp — the structural checks the loader runs on PNG and JPEG bytes before
// handing them to stb_image (io/load_check.cpp). Private to src/io.
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/image.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ccm::detail {

/// Walks the container structure of PNG (chunks, lengths, CRCs of critical chunks, IHDR, IEND)
/// and JPEG (marker segments up to EOI) data, so that a truncated or corrupted file is reported
/// as such: stb_image ignores PNG CRCs and pads a short JPEG with zeros, decoding garbage
/// "successfully". The header's dimensions are checked against `limits` here (limit_exceeded),
/// before anything is allocated. Other formats, and data too short to be recognised, pass
/// through (stb_image reports on them). Messages start with `name`.
Status check_container(const std::uint8_t* data, std::size_t size, const Limits& limits,
                       const std::string& name);

/// Checks decoded dimensions against `limits` (0x0 → decode_error, too large → limit_exceeded).
Status check_dimensions(std::int64_t width, std::int64_t height, const Limits& limits,
                        const std::string& name);

/// True when the data starts with the magic number of a binary PGM/PPM ("P5" / "P6"). All such
/// data goes to decode_pnm, malformed or not, so stb_image's PNM reader never sees any (it is
/// compiled out: STBI_NO_PNM in load_stb.cpp). No other format ccm reads can start so: TGA, the
/// one without a magic number, would need colour-map type '5' (0x35), which it does not have.
bool looks_like_pnm(const std::uint8_t* data, std::size_t size);

/// Decodes binary PGM (P5) and PPM (P6), 8-bit (maxval <= 255) or 16-bit (maxval <= 65535,
/// big-endian samples), with '#' comments in the header (Netpbm format specification). Samples
/// are kept as stored (not rescaled to the full range when maxval is smaller). Our own decoder,
/// because stb_image 2.27 returns 16-bit PNM samples byte-swapped, leaves the pixels of a
/// truncated file uninitialised, and overflows an int on absurd header numbers (issue 9, finding 2:
/// "P6" directly followed by digits). Refuses a magic number not followed by whitespace.
Status decode_pnm(const std::uint8_t* data, std::size_t size, const Limits& limits, const std::string& name,
                  Image& out);

/// decode_pnm of a whole file's bytes, which `file` gives up: the samples are moved to its front
/// and it becomes the image's buffer, so a load holds them once (not as the file's bytes and a
/// copy), and touches half the fresh memory. On error `file` is unchanged.
Status decode_pnm_in_place(std::vector<std::uint8_t>& file, const Limits& limits, const std::string& name,
                           Image& out);

}  // namespace ccm::detail
