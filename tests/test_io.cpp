// tests/test_io.cpp — ccm/io.hpp: PNG and PNM encoders checked by decoding with stb_image
// (through load_image_from_memory), compression that compresses, hostile input to the loader,
// files, and `ccm convert` round trips of the bundled photo. JSON and SVG: test_json_svg.cpp.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/io.hpp"
#include "io/io_internal.hpp"
#include "support/rng.hpp"
#include "support/run_command.hpp"
#include "support/data_paths.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

using ccm::testing::SplitMix64;

std::string source_dir() {
#ifdef CCM_SOURCE_DIR
    return CCM_SOURCE_DIR;
#else
    return ".";
#endif
}

std::string camera_path() { return source_dir() + "/examples/data/camera.png"; }

std::vector<std::uint8_t> read_bytes(const std::string& path) {
    std::vector<std::uint8_t> bytes;
    const ccm::Status s = ccm::read_file(path, bytes);
    INFO(s.message);
    REQUIRE(s.ok());
    return bytes;
}

bool file_exists(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f) std::fclose(f);
    return f != nullptr;
}

// Content kinds for round trips: incompressible noise, and the structured data compression is for.
enum class Content { random, smooth, few_values, flat };

ccm::Image make_image(std::int32_t w, std::int32_t h, std::int32_t c, ccm::SampleType type, Content content,
                      std::uint64_t seed) {
    ccm::Image img;
    REQUIRE(img.resize(w, h, c, type).ok());
    SplitMix64 rng{seed};
    const std::size_t n = static_cast<std::size_t>(w) * h * c;
    const std::uint32_t max = type == ccm::SampleType::u16 ? 65536u : 256u;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t px = i / c, x = px % w, y = px / w;
        std::uint32_t v = 0;
        switch (content) {
            case Content::random: v = rng.below(max); break;
            case Content::smooth: v = static_cast<std::uint32_t>((x * 3 + y * 5 + (i % c) * 40) * (max / 256)) % max; break;
            case Content::few_values: v = (rng.below(4) * (max / 4)) % max; break;
            case Content::flat: v = (max / 3) % max; break;
        }
        if (type == ccm::SampleType::u16)
            img.u16_data()[i] = static_cast<std::uint16_t>(v);
        else
            img.u8_data()[i] = static_cast<std::uint8_t>(v);
    }
    return img;
}

// Whether two byte strings are equal; if not, their sizes and the first difference go into the
// report. (CHECK(a == b) would have Catch print both vectors in full: on a few megabytes of
// pixels that takes minutes.)
bool same_bytes(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    if (a == b) return true;
    const auto diff = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
    UNSCOPED_INFO("sizes " << a.size() << " and " << b.size() << ", first difference at byte "
                           << (diff.first - a.begin()));
    return false;
}

void require_same(const ccm::Image& a, const ccm::Image& b) {
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    REQUIRE(a.channels == b.channels);
    REQUIRE(a.type == b.type);
    REQUIRE(same_bytes(a.bytes, b.bytes));
}

ccm::Image decode(const std::vector<std::uint8_t>& bytes) {
    ccm::Image img;
    const ccm::Status s = ccm::load_image_from_memory(bytes.data(), bytes.size(), img);
    INFO(s.message);
    REQUIRE(s.ok());
    return img;
}

void put_be32(std::vector<std::uint8_t>& out, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out[at + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}

// A PNG chunk with a correct CRC (so the loader's own CRC check passes and the data reaches stb).
std::uint32_t crc32(const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xFFFFFFFFu;
}

void append_chunk(std::vector<std::uint8_t>& out, const char* type, const std::vector<std::uint8_t>& data) {
    const std::size_t at = out.size();
    out.resize(at + 8);
    put_be32(out, at, static_cast<std::uint32_t>(data.size()));
    std::memcpy(out.data() + at + 4, type, 4);
    out.insert(out.end(), data.begin(), data.end());
    const std::uint32_t crc = crc32(out.data() + at + 4, data.size() + 4);
    const std::size_t end = out.size();
    out.resize(end + 4);
    put_be32(out, end, crc);
}

// A PNG with the given IHDR dimensions and whatever IDAT data `idat` holds.
std::vector<std::uint8_t> crafted_png(std::uint32_t w, std::uint32_t h, const std::vector<std::uint8_t>& idat) {
    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<std::uint8_t> ihdr(13, 0);
    put_be32(ihdr, 0, w);
    put_be32(ihdr, 4, h);
    ihdr[8] = 8;  // 8-bit gray
    append_chunk(png, "IHDR", ihdr);
    append_chunk(png, "IDAT", idat);
    append_chunk(png, "IEND", {});
    return png;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// PNG encoder
// ---------------------------------------------------------------------------------------------

TEST_CASE("PNG round trips of seeded images, 8 and 16 bit, 1..4 channels, odd sizes", "[io][png]") {
    const std::int32_t sizes[][2] = {{1, 1}, {1, 9}, {9, 1}, {2, 3}, {17, 13}, {64, 33}, {101, 7}};
    std::uint64_t seed = 1;
    for (const ccm::SampleType type : {ccm::SampleType::u8, ccm::SampleType::u16})
        for (std::int32_t c = 1; c <= 4; ++c)
            for (const auto& wh : sizes)
                for (const Content content : {Content::random, Content::smooth, Content::few_values, Content::flat}) {
                    const ccm::Image img = make_image(wh[0], wh[1], c, type, content, seed++);
                    std::vector<std::uint8_t> png;
                    REQUIRE(ccm::encode_png(img.view(), png).ok());
                    INFO("size " << wh[0] << "x" << wh[1] << " channels " << c << " 16-bit "
                                 << (type == ccm::SampleType::u16) << " content " << static_cast<int>(content));
                    require_same(decode(png), img);
                }
}

TEST_CASE("PNG round trip of larger random and structured images (multi-block deflate)", "[io][png]") {
    for (std::uint64_t seed = 100; seed < 104; ++seed) {
        const ccm::Image noisy = make_image(300, 211, 3, ccm::SampleType::u8, Content::random, seed);
        const ccm::Image smooth = make_image(300, 211, 4, ccm::SampleType::u16, Content::smooth, seed);
        const ccm::Image few = make_image(511, 257, 1, ccm::SampleType::u8, Content::few_values, seed);
        for (const ccm::Image* img : {&noisy, &smooth, &few}) {
            std::vector<std::uint8_t> png;
            REQUIRE(ccm::encode_png(img->view(), png).ok());
            require_same(decode(png), *img);
        }
    }
}

TEST_CASE("PNG of several IDAT chunks: each at most 1 MiB with its length and CRC right", "[io][png]") {
    // Random samples do not compress: about 3.3 MB of zlib stream, in IDAT chunks of at most
    // 1 MiB (io/png.cpp); stb does not check CRCs, so they are checked here.
    const ccm::Image noisy = make_image(1100, 1000, 3, ccm::SampleType::u8, Content::random, 4242);
    for (const int level : {1, 6}) {
        std::vector<std::uint8_t> png;
        REQUIRE(ccm::encode_png(noisy.view(), level, png).ok());
        require_same(decode(png), noisy);
        const auto be32 = [&](std::size_t at) {
            return (std::uint32_t{png[at]} << 24) | (std::uint32_t{png[at + 1]} << 16) |
                   (std::uint32_t{png[at + 2]} << 8) | png[at + 3];
        };
        std::size_t at = 8, idat_chunks = 0;
        std::string last;
        while (at + 12 <= png.size()) {
            const std::uint32_t n = be32(at);
            REQUIRE(at + 12 + n <= png.size());
            last.assign(reinterpret_cast<const char*>(png.data() + at + 4), 4);
            CHECK(be32(at + 8 + n) == ccm::detail::crc32(png.data() + at + 4, n + 4));
            if (last == "IDAT") {
                ++idat_chunks;
                CHECK(n <= (1u << 20));
            }
            at += 12 + n;
        }
        CHECK(at == png.size());
        CHECK(last == "IEND");
        CHECK(idat_chunks >= 3);
    }
}

TEST_CASE("PNG round trips under every compressor setting (LZ77 and block edge cases)", "[io][png][deflate]") {
    // Settings from "one candidate, no lazy matching" to "everything", and content that makes
    // long runs of deferred matches, matches across block boundaries and all-literal blocks.
    struct Setting {
        int chain, nice, lazy, good;
        bool dynamic;
    };
    const Setting settings[] = {{1, 3, 0, 3, true},      {1, 258, 258, 258, false}, {4, 16, 4, 4, true},
                                {32, 128, 16, 8, false}, {128, 258, 258, 32, true}, {1000, 258, 3, 3, true}};
    std::uint64_t seed = 900;
    for (const Setting& st : settings) {
        ccm::detail::DeflateOptions o;
        o.max_chain = st.chain;
        o.nice_length = st.nice;
        o.lazy_length = st.lazy;
        o.good_length = st.good;
        o.dynamic_huffman = st.dynamic;
        for (const Content content : {Content::random, Content::smooth, Content::few_values, Content::flat}) {
            const ccm::Image img = make_image(211, 173, 3, ccm::SampleType::u8, content, seed++);
            std::vector<std::uint8_t> png;
            REQUIRE(ccm::detail::encode_png_with(img.view(), o, 1, png).ok());
            INFO("chain " << st.chain << " lazy " << st.lazy << " content " << static_cast<int>(content));
            require_same(decode(png), img);
        }
        // Repeating period-p patterns with p around the window size and the match length limit.
        for (const std::int32_t period : {1, 2, 3, 257, 258, 259, 32767, 32768, 32769}) {
            ccm::Image img;
            REQUIRE(img.resize(4099, 23, 1, ccm::SampleType::u8).ok());
            SplitMix64 rng{seed++};
            std::vector<std::uint8_t> pattern(static_cast<std::size_t>(period));
            for (auto& b : pattern) b = static_cast<std::uint8_t>(rng.below(7));
            for (std::size_t i = 0; i < img.bytes.size(); ++i) img.bytes[i] = pattern[i % pattern.size()];
            std::vector<std::uint8_t> png;
            REQUIRE(ccm::detail::encode_png_with(img.view(), o, 1, png).ok());
            INFO("chain " << st.chain << " lazy " << st.lazy << " period " << period);
            require_same(decode(png), img);
        }
    }
}

TEST_CASE("zlib stream round trips, including long runs of deferred matches", "[io][deflate]") {
    // "Staircases": earlier copies r[k, k + 3 + k) of a random string r, then r itself, so every
    // next position of r has a longer match than the last and lazy matching keeps deferring.
    // Thousands of them put block boundaries inside such runs.
    SplitMix64 rng{31337};
    std::vector<std::uint8_t> data;
    while (data.size() < 1200000) {
        std::uint8_t r[48];
        for (auto& b : r) b = static_cast<std::uint8_t>(rng.next());
        for (int k = 0; k < 20; ++k) {
            data.insert(data.end(), r + k, r + k + 3 + k);
            data.push_back(static_cast<std::uint8_t>(rng.next()));
        }
        data.insert(data.end(), r, r + 40);
    }
    const std::vector<std::uint8_t>& staircases = data;
    const std::vector<std::uint8_t> empty;
    const std::vector<std::uint8_t> one = {42};
    const std::vector<std::uint8_t> zeros(100000, 0);
    std::vector<std::uint8_t> noise_bytes(70000);
    for (auto& b : noise_bytes) b = static_cast<std::uint8_t>(rng.next());
    const std::vector<std::uint8_t>& noise = noise_bytes;
    for (const int lazy : {0, 16, 258})
        for (const int chain : {1, 32, 256}) {
            ccm::detail::DeflateOptions o;
            o.lazy_length = lazy;
            o.max_chain = chain;
            o.nice_length = 258;
            for (const std::vector<std::uint8_t>* input : {&staircases, &empty, &one, &zeros, &noise}) {
                std::vector<std::uint8_t> z, back;
                ccm::detail::zlib_compress(input->data(), input->size(), z, o);
                INFO("lazy " << lazy << " chain " << chain << " size " << input->size());
                REQUIRE(ccm::detail::zlib_decompress(z.data(), z.size(), input->size(), back));
                REQUIRE(same_bytes(back, *input));
                // The Adler-32 trailer (stb does not check it).
                const std::uint32_t adler = ccm::detail::adler32(input->data(), input->size());
                REQUIRE(z.size() >= 6);
                const std::uint32_t trailer = (std::uint32_t{z[z.size() - 4]} << 24) | (std::uint32_t{z[z.size() - 3]} << 16) |
                                              (std::uint32_t{z[z.size() - 2]} << 8) | z[z.size() - 1];
                CHECK(trailer == adler);
                CHECK((z[0] * 256 + z[1]) % 31 == 0);
            }
        }
    // The fast level with a row candidate at every kind of distance: none, 1, a short row, the
    // largest the window allows, one past it (ignored), and longer than the data.
    for (const std::size_t row : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{32768},
                                  std::size_t{32769}, std::size_t{2000000}}) {
        ccm::detail::DeflateOptions o;
        o.fast = true;
        o.row_distance = row;
        for (const std::vector<std::uint8_t>* input : {&staircases, &empty, &one, &zeros, &noise}) {
            std::vector<std::uint8_t> z, back;
            ccm::detail::zlib_compress(input->data(), input->size(), z, o);
            INFO("fast, row distance " << row << " size " << input->size());
            REQUIRE(ccm::detail::zlib_decompress(z.data(), z.size(), input->size(), back));
            REQUIRE(same_bytes(back, *input));
        }
    }
    // Known checksums: RFC 1950 / PNG examples.
    const std::string wiki = "Wikipedia";
    CHECK(ccm::detail::adler32(reinterpret_cast<const std::uint8_t*>(wiki.data()), wiki.size()) == 0x11E60398u);
    const std::string digits = "123456789";
    CHECK(ccm::detail::crc32(reinterpret_cast<const std::uint8_t*>(digits.data()), digits.size()) == 0xCBF43926u);
    // Running checksums equal one-shot ones.
    const std::uint32_t part = ccm::detail::crc32(noise.data(), 1000);
    CHECK(ccm::detail::crc32(noise.data() + 1000, noise.size() - 1000, part) == ccm::detail::crc32(noise.data(), noise.size()));
    // Adler-32 of pieces combined equals the one-shot checksum, for every way to cut.
    for (const std::size_t cut : {std::size_t{0}, std::size_t{1}, std::size_t{5551}, std::size_t{5552},
                                  std::size_t{65521}, noise.size() - 1, noise.size()}) {
        const std::uint32_t head = ccm::detail::adler32(noise.data(), cut);
        const std::uint32_t tail = ccm::detail::adler32(noise.data() + cut, noise.size() - cut);
        INFO("cut at " << cut);
        CHECK(ccm::detail::adler32_combine(head, tail, noise.size() - cut) ==
              ccm::detail::adler32(noise.data(), noise.size()));
    }
    const std::uint32_t big = ccm::detail::adler32(staircases.data(), staircases.size());
    CHECK(ccm::detail::adler32_combine(big, big, staircases.size()) ==
          ccm::detail::adler32(staircases.data(), staircases.size(), big));
    const std::uint32_t apart = ccm::detail::adler32(noise.data(), 12345);
    CHECK(ccm::detail::adler32(noise.data() + 12345, noise.size() - 12345, apart) ==
          ccm::detail::adler32(noise.data(), noise.size()));
    // Adler-32 against its definition (RFC 1950 section 8.2, reduced after every byte), on
    // all-0xFF bytes (the largest sums) and noise, at lengths around the 16-byte chunks and the
    // 5552-byte blocks of the fast loop, from 1 and from a running value.
    const auto by_definition = [](const std::uint8_t* data, std::size_t size, std::uint32_t adler) {
        std::uint32_t a = adler & 0xFFFFu, b = adler >> 16;
        for (std::size_t i = 0; i < size; ++i) {
            a = (a + data[i]) % 65521u;
            b = (b + a) % 65521u;
        }
        return (b << 16) | a;
    };
    const std::vector<std::uint8_t> ones(3 * 5552 + 40, 0xFF);
    const std::uint32_t running = by_definition(ones.data(), 4000, 1);  // large a and b
    for (const std::vector<std::uint8_t>* bytes : {&ones, &noise}) {
        for (std::size_t size = 0; size < 3 * 5552 + 40; size += size < 40 ? 1 : size % 5552 < 40 ? 1 : 97) {
            INFO("size " << size);
            CHECK(ccm::detail::adler32(bytes->data(), size) == by_definition(bytes->data(), size, 1));
            CHECK(ccm::detail::adler32(bytes->data(), size, running) == by_definition(bytes->data(), size, running));
        }
    }
    CHECK(ccm::detail::adler32(staircases.data(), staircases.size()) ==
          by_definition(staircases.data(), staircases.size(), 1));
}

TEST_CASE("PNG encoder compresses", "[io][png]") {
    SECTION("flat 512x512 is a small fraction of raw") {
        const ccm::Image flat = make_image(512, 512, 1, ccm::SampleType::u8, Content::flat, 1);
        std::vector<std::uint8_t> png;
        REQUIRE(ccm::encode_png(flat.view(), png).ok());
        CHECK(png.size() < flat.bytes.size() / 200);
        require_same(decode(png), flat);
    }
    SECTION("a gradient compresses well, noise expands by at most a little") {
        const ccm::Image smooth = make_image(256, 256, 3, ccm::SampleType::u8, Content::smooth, 2);
        const ccm::Image noisy = make_image(256, 256, 3, ccm::SampleType::u8, Content::random, 3);
        std::vector<std::uint8_t> a, b;
        REQUIRE(ccm::encode_png(smooth.view(), a).ok());
        REQUIRE(ccm::encode_png(noisy.view(), b).ok());
        CHECK(a.size() < smooth.bytes.size() / 20);
        // Stored blocks bound the expansion: filter bytes, block headers, chunk framing.
        CHECK(b.size() < noisy.bytes.size() + noisy.bytes.size() / 100 + 256);
    }
    SECTION("the bundled photo compresses about as well as its original PNG") {
        const std::vector<std::uint8_t> original = read_bytes(camera_path());
        const ccm::Image camera = decode(original);
        std::vector<std::uint8_t> png;
        REQUIRE(ccm::encode_png(camera.view(), png).ok());
        CHECK(png.size() < camera.bytes.size() * 7 / 10);
        CHECK(png.size() < original.size() * 12 / 10);
        require_same(decode(png), camera);
    }
}

TEST_CASE("PNG levels 1..9 give the same pixels; higher levels are not larger on a photo", "[io][png]") {
    const ccm::Image camera = decode(read_bytes(camera_path()));
    std::uint64_t seed = 4242;
    std::size_t level1 = 0, level9 = 0;
    for (int level = 1; level <= 9; ++level) {
        INFO("level " << level);
        std::vector<std::uint8_t> png;
        REQUIRE(ccm::encode_png(camera.view(), level, png).ok());
        require_same(decode(png), camera);
        if (level == 1) level1 = png.size();
        if (level == 9) level9 = png.size();
        for (const Content content : {Content::random, Content::smooth, Content::few_values, Content::flat}) {
            const ccm::Image img = make_image(173, 61, 1 + level % 4, ccm::SampleType::u8, content, seed++);
            REQUIRE(ccm::encode_png(img.view(), level, png).ok());
            require_same(decode(png), img);
        }
    }
    CHECK(level9 <= level1);
    std::vector<std::uint8_t> png{1, 2, 3};
    for (const int bad : {0, 10, -1}) {
        CHECK(ccm::encode_png(camera.view(), bad, png).code == ccm::StatusCode::invalid_argument);
        CHECK(png.empty());
    }
}

// Rows of the four contents in seeded order, so that the encoder's bands (about 256 KiB of
// scanlines each, io/png.cpp) see different data and band edges fall inside runs and matches.
ccm::Image make_mixed_image(std::int32_t w, std::int32_t h, std::int32_t c, ccm::SampleType type, std::uint64_t seed) {
    ccm::Image img;
    REQUIRE(img.resize(w, h, c, type).ok());
    SplitMix64 rng{seed};
    const Content kinds[] = {Content::random, Content::smooth, Content::few_values, Content::flat};
    const std::size_t row_bytes = static_cast<std::size_t>(w) * c * ccm::sample_bytes(type);
    for (std::int32_t y = 0; y < h;) {
        const std::int32_t run = std::min<std::int32_t>(h - y, 1 + static_cast<std::int32_t>(rng.below(97)));
        const ccm::Image part = make_image(w, run, c, type, kinds[rng.below(4)], rng.next());
        std::memcpy(img.bytes.data() + static_cast<std::size_t>(y) * row_bytes, part.bytes.data(), part.bytes.size());
        y += run;
    }
    return img;
}

TEST_CASE("PNG bytes are the same for every thread count at every level, and the pixels round-trip", "[io][png][threads]") {
    std::uint64_t seed = 777;
    struct Shape {
        std::int32_t w, h, c;
        ccm::SampleType type;
    };
    // Several bands of 8-bit gray and 16-bit RGBA rows, rows of 3 bytes (tens of thousands of
    // rows a band), and one wide row (a single band).
    const Shape shapes[] = {{1000, 700, 1, ccm::SampleType::u8}, {150, 500, 4, ccm::SampleType::u16},
                            {2, 120000, 1, ccm::SampleType::u8}, {70000, 1, 3, ccm::SampleType::u8}};
    for (int level = 1; level <= 9; ++level)
        for (const Shape& shape : shapes) {
            const ccm::Image img = make_mixed_image(shape.w, shape.h, shape.c, shape.type, seed++);
            std::vector<std::uint8_t> one;
            ccm::PngOptions options;
            options.level = level;
            REQUIRE(ccm::encode_png(img.view(), options, one).ok());
            INFO("level " << level << ", " << shape.w << "x" << shape.h << "x" << shape.c);
            require_same(decode(one), img);
            for (const int threads : {2, 3, 7}) {
                options.threads = threads;
                std::vector<std::uint8_t> many;
                REQUIRE(ccm::encode_png(img.view(), options, many).ok());
                INFO("threads " << threads);
                CHECK(same_bytes(many, one));
            }
        }
    ccm::PngOptions no_threads;
    no_threads.threads = 0;
    const ccm::Image img = make_image(5, 5, 1, ccm::SampleType::u8, Content::random, 1);
    std::vector<std::uint8_t> png{1, 2, 3};
    CHECK(ccm::encode_png(img.view(), no_threads, png).code == ccm::StatusCode::invalid_argument);
    CHECK(png.empty());
}

// write_image of a .png path writes the file as it is encoded, a group of bands at a time: the
// file must be encode_png's bytes exactly, also across several groups (18 bands here: three
// groups of 8, 8 and 2), for any thread count; options it refuses leave no file.
TEST_CASE("write_image streams a PNG: the file has encode_png's bytes", "[io][png][file]") {
    const std::string dir = ccm_test::make_temp_dir("io_stream");
    std::uint64_t seed = 4242;
    struct Shape {
        std::int32_t w, h, c;
        ccm::SampleType type;
    };
    const Shape shapes[] = {{3000, 1500, 1, ccm::SampleType::u8}, {301, 700, 4, ccm::SampleType::u16},
                            {9, 5, 3, ccm::SampleType::u8}};
    for (const Shape& shape : shapes) {
        const ccm::Image img = make_mixed_image(shape.w, shape.h, shape.c, shape.type, seed++);
        for (const int level : {1, 6})
            for (const int threads : {1, 2, 3}) {
                ccm::PngOptions options;
                options.level = level;
                options.threads = threads;
                std::vector<std::uint8_t> encoded, written;
                REQUIRE(ccm::encode_png(img.view(), options, encoded).ok());
                const std::string path = dir + "/s.png";
                REQUIRE(ccm::write_image(img.view(), path, options).ok());
                REQUIRE(ccm::read_file(path, written).ok());
                INFO(shape.w << "x" << shape.h << "x" << shape.c << ", level " << level << ", threads " << threads);
                CHECK(same_bytes(written, encoded));
                CHECK_FALSE(file_exists(path + ".tmp"));
            }
    }
    const ccm::Image img = make_image(5, 5, 1, ccm::SampleType::u8, Content::random, 1);
    ccm::PngOptions no_threads;
    no_threads.threads = 0;
    const ccm::Status s = ccm::write_image(img.view(), dir + "/refused.png", no_threads);
    CHECK(s.code == ccm::StatusCode::invalid_argument);
    CHECK(contains(s.message, "refused.png"));
    CHECK_FALSE(file_exists(dir + "/refused.png"));
    CHECK_FALSE(file_exists(dir + "/refused.png.tmp"));
    ccm_test::run_command("rm -rf " + ccm_test::shell_quote(dir));
}

TEST_CASE("write_png_rows: rows made band by band give write_image's file; errors leave no file", "[io][png][file]") {
    const std::string dir = ccm_test::make_temp_dir("io_rows");
    std::uint64_t seed = 777;
    struct Shape {
        std::int32_t w, h, c;
    };
    // Several bands (3000 x 1500 is 18 of them), every channel count, and a tiny image.
    const Shape shapes[] = {{3000, 1500, 1}, {301, 700, 2}, {640, 480, 3}, {250, 1100, 4}, {9, 5, 3}};
    for (const Shape& shape : shapes) {
        const ccm::Image img = make_mixed_image(shape.w, shape.h, shape.c, ccm::SampleType::u8, seed++);
        const std::size_t row_bytes = static_cast<std::size_t>(shape.w) * shape.c;
        std::atomic<int> calls{0};
        const ccm::PngRowSource rows = [&](std::int32_t y0, std::int32_t y1, std::uint8_t* dst) {
            ++calls;
            if (y0 < 0 || y1 > shape.h || y0 >= y1)
                return ccm::Status::error(ccm::StatusCode::internal_error, "rows out of range");
            std::memcpy(dst, img.bytes.data() + static_cast<std::size_t>(y0) * row_bytes,
                        static_cast<std::size_t>(y1 - y0) * row_bytes);
            return ccm::Status::success();
        };
        for (const int level : {1, 6})
            for (const int threads : {1, 2, 3}) {
                ccm::PngOptions options;
                options.level = level;
                options.threads = threads;
                const std::string whole = dir + "/whole.png", made = dir + "/rows.png";
                REQUIRE(ccm::write_image(img.view(), whole, options).ok());
                calls = 0;
                const ccm::Status st = ccm::write_png_rows(shape.w, shape.h, shape.c, rows, made, options);
                INFO(shape.w << "x" << shape.h << "x" << shape.c << ", level " << level << ", threads " << threads
                             << ": " << st.message);
                REQUIRE(st.ok());
                CHECK(calls > 0);
                CHECK(same_bytes(read_bytes(made), read_bytes(whole)));
                CHECK_FALSE(file_exists(made + ".tmp"));
            }
    }
    const std::string path = dir + "/bad.png";
    const ccm::PngRowSource zeros = [](std::int32_t y0, std::int32_t y1, std::uint8_t* dst) {
        std::memset(dst, 0, static_cast<std::size_t>(y1 - y0) * 10);
        return ccm::Status::success();
    };
    CHECK(ccm::write_png_rows(0, 5, 1, zeros, path, {}).code == ccm::StatusCode::invalid_argument);
    CHECK(ccm::write_png_rows(10, 5, 5, zeros, path, {}).code == ccm::StatusCode::invalid_argument);
    CHECK(ccm::write_png_rows(10, 5, 1, ccm::PngRowSource{}, path, {}).code == ccm::StatusCode::invalid_argument);
    ccm::PngOptions no_threads;
    no_threads.threads = 0;
    CHECK(ccm::write_png_rows(10, 5, 1, zeros, path, no_threads).code == ccm::StatusCode::invalid_argument);
    // A source that fails in the third band of 18: its Status, and nothing left at the path.
    const ccm::PngRowSource failing = [](std::int32_t y0, std::int32_t y1, std::uint8_t* dst) {
        if (y0 >= 200) return ccm::Status::error(ccm::StatusCode::io_error, "the source ran dry");
        std::memset(dst, 7, static_cast<std::size_t>(y1 - y0) * 3000);
        return ccm::Status::success();
    };
    for (const int threads : {1, 3}) {
        ccm::PngOptions options;
        options.threads = threads;
        const ccm::Status st = ccm::write_png_rows(3000, 1500, 1, failing, path, options);
        CHECK(st.code == ccm::StatusCode::io_error);
        CHECK(contains(st.message, "ran dry"));
        CHECK_FALSE(file_exists(path));
        CHECK_FALSE(file_exists(path + ".tmp"));
    }
    ccm_test::run_command("rm -rf " + ccm_test::shell_quote(dir));
}

TEST_CASE("PNG encoder is deterministic and respects strides; floats go through to_u8", "[io][png]") {
    const ccm::Image img = make_image(37, 21, 3, ccm::SampleType::u8, Content::random, 9);
    std::vector<std::uint8_t> a, b;
    REQUIRE(ccm::encode_png(img.view(), a).ok());
    REQUIRE(ccm::encode_png(img.view(), b).ok());
    CHECK(a == b);

    // The same pixels in rows padded to 128 bytes.
    std::vector<std::uint8_t> padded(128 * 21, 0xEE);
    for (int y = 0; y < 21; ++y) std::memcpy(padded.data() + 128 * y, img.bytes.data() + 37 * 3 * y, 37 * 3);
    ccm::ImageView v = ccm::make_view_u8(padded.data(), 37, 21, 3);
    v.stride_bytes = 128;
    std::vector<std::uint8_t> c;
    REQUIRE(ccm::encode_png(v, c).ok());
    CHECK(c == a);

    const float f[4] = {-3.0f, 127.5f, 300.0f, std::numeric_limits<float>::quiet_NaN()};
    std::vector<std::uint8_t> png;
    REQUIRE(ccm::encode_png(ccm::make_view_f32(f, 2, 2, 1), png).ok());
    const ccm::Image back = decode(png);
    REQUIRE(back.type == ccm::SampleType::u8);
    CHECK(back.bytes == std::vector<std::uint8_t>{0, 128, 255, 0});
}

TEST_CASE("PNG encoder rejects invalid views", "[io][png]") {
    std::vector<std::uint8_t> out;
    CHECK(ccm::encode_png(ccm::ImageView{}, out).code == ccm::StatusCode::invalid_argument);
    const std::uint8_t px[4] = {1, 2, 3, 4};
    CHECK(ccm::encode_png(ccm::make_view_u8(px, 1, 1, 5), out).code == ccm::StatusCode::invalid_argument);
    CHECK(ccm::encode_png(ccm::make_view_u8(nullptr, 1, 1, 1), out).code == ccm::StatusCode::invalid_argument);
    ccm::ImageView short_stride = ccm::make_view_u8(px, 2, 2, 1);
    short_stride.stride_bytes = 1;
    CHECK(ccm::encode_png(short_stride, out).code == ccm::StatusCode::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// PNM encoder and format dispatch
// ---------------------------------------------------------------------------------------------

TEST_CASE("PNM round trips, 8 and 16 bit, gray and colour", "[io][pnm]") {
    std::uint64_t seed = 500;
    for (const ccm::SampleType type : {ccm::SampleType::u8, ccm::SampleType::u16})
        for (const std::int32_t c : {1, 3})
            for (const auto content : {Content::random, Content::smooth}) {
                const ccm::Image img = make_image(23, 11, c, type, content, seed++);
                std::vector<std::uint8_t> pnm;
                REQUIRE(ccm::encode_pnm(img.view(), pnm).ok());
                CHECK(pnm[0] == 'P');
                CHECK(pnm[1] == (c == 1 ? '5' : '6'));
                require_same(decode(pnm), img);
            }
}

// load_image reads a PGM/PPM file's samples in place in the file's buffer (decode_pnm_in_place):
// the same image, or the same error, as decoding the bytes from memory, on seeded files of 8 and
// 16 bits, gray and colour, with header comments, bytes after the samples, truncated samples, a
// truncated header and a bad maxval.
TEST_CASE("PNM files load as their bytes decode from memory", "[io][pnm]") {
    const std::string dir = ccm_test::make_temp_dir("io_pnm_file");
    ccm::testing::SplitMix64 rng{20261225};
    for (int trial = 0; trial < 60; ++trial) {
        const ccm::SampleType type = trial % 2 ? ccm::SampleType::u16 : ccm::SampleType::u8;
        const std::int32_t c = trial % 4 < 2 ? 1 : 3;
        const ccm::Image img = make_image(1 + static_cast<std::int32_t>(rng.below(40)), 1 + static_cast<std::int32_t>(rng.below(30)), c,
                                          type, Content::random, rng.next());
        std::vector<std::uint8_t> pnm;
        REQUIRE(ccm::encode_pnm(img.view(), pnm).ok());
        const int variant = trial % 6;
        if (variant == 1) pnm.insert(pnm.begin() + 3, {'#', ' ', 'n', 'o', 't', 'e', '\n'});  // a comment
        if (variant == 2) pnm.insert(pnm.end(), {1, 2, 3});                          // bytes after the samples
        if (variant == 3) pnm.resize(pnm.size() - 1 - rng.below(static_cast<std::uint32_t>(img.bytes.size())));
        if (variant == 4) pnm.resize(6);                                             // inside the header
        if (variant == 5) {                                                          // maxval 0
            const std::string header = "P5\n2 2\n0\n";
            pnm.assign(header.begin(), header.end());
            pnm.insert(pnm.end(), 4, 7);
        }
        const std::string path = dir + "/t.pnm";
        REQUIRE(ccm::write_file(path, pnm.data(), pnm.size()).ok());
        ccm::Image from_file, from_memory;
        const ccm::Status a = ccm::load_image(path, from_file);
        const ccm::Status b = ccm::load_image_from_memory(pnm.data(), pnm.size(), from_memory, ccm::Limits{}, path.c_str());
        INFO("trial " << trial << ": " << b.message);
        CHECK(a.code == b.code);
        CHECK(a.message == b.message);
        CHECK(b.ok() == (variant <= 2));
        if (!b.ok()) {
            CHECK(from_file.empty());
            continue;
        }
        require_same(from_file, img);
        require_same(from_memory, img);
    }
    ccm_test::run_command("rm -rf " + ccm_test::shell_quote(dir));
}

TEST_CASE("PNM known answer and alpha dropping", "[io][pnm]") {
    const std::uint8_t ga[4] = {10, 255, 20, 0};  // two gray+alpha pixels
    std::vector<std::uint8_t> out;
    REQUIRE(ccm::encode_pnm(ccm::make_view_u8(ga, 2, 1, 2), out).ok());
    const std::string expected = std::string("P5\n2 1\n255\n") + '\x0a' + '\x14';
    CHECK(std::string(out.begin(), out.end()) == expected);

    ccm::Image sixteen;
    REQUIRE(sixteen.resize(1, 1, 1, ccm::SampleType::u16).ok());
    sixteen.u16_data()[0] = 0x1234;
    REQUIRE(ccm::encode_pnm(sixteen.view(), out).ok());
    CHECK(std::string(out.begin(), out.end()) == std::string("P5\n1 1\n65535\n\x12\x34"));

    const ccm::Image rgba = make_image(5, 4, 4, ccm::SampleType::u8, Content::random, 7);
    REQUIRE(ccm::encode_pnm(rgba.view(), out).ok());
    const ccm::Image back = decode(out);
    REQUIRE(back.channels == 3);
    for (std::size_t i = 0; i < 20; ++i)
        for (std::size_t k = 0; k < 3; ++k) REQUIRE(back.bytes[i * 3 + k] == rgba.bytes[i * 4 + k]);
}

TEST_CASE("encode_image by format name: pgm is gray, ppm is colour, unknown is rejected", "[io][pnm]") {
    const ccm::Image rgb = make_image(9, 8, 3, ccm::SampleType::u8, Content::random, 11);
    std::vector<std::uint8_t> out;
    REQUIRE(ccm::encode_image(rgb.view(), "PGM", out).ok());
    ccm::Image gray;
    REQUIRE(ccm::to_gray(rgb.view(), gray).ok());
    require_same(decode(out), gray);

    REQUIRE(ccm::encode_image(gray.view(), "ppm", out).ok());
    const ccm::Image expanded = decode(out);
    REQUIRE(expanded.channels == 3);
    for (std::size_t i = 0; i < gray.bytes.size(); ++i)
        for (int k = 0; k < 3; ++k) REQUIRE(expanded.bytes[i * 3 + k] == gray.bytes[i]);

    REQUIRE(ccm::encode_image(rgb.view(), "pnm", out).ok());
    require_same(decode(out), rgb);
    REQUIRE(ccm::encode_image(rgb.view(), "png", out).ok());
    require_same(decode(out), rgb);

    const ccm::Status s = ccm::encode_image(rgb.view(), "jpeg", out);
    CHECK(s.code == ccm::StatusCode::invalid_argument);
    CHECK(contains(s.message, "jpeg"));
}

TEST_CASE("write_image by extension, atomically, and load_image reads it back", "[io][file]") {
    const std::string dir = ccm_test::make_temp_dir("io_write");
    const ccm::Image img = make_image(31, 17, 3, ccm::SampleType::u8, Content::smooth, 21);
    for (const char* name : {"a.png", "b.PPM", "c.pnm"}) {
        const std::string path = dir + "/" + name;
        REQUIRE(ccm::write_image(img.view(), path).ok());
        CHECK_FALSE(file_exists(path + ".tmp"));
        ccm::Image back;
        REQUIRE(ccm::load_image(path, back).ok());
        require_same(back, img);
    }
    const ccm::Status s = ccm::write_image(img.view(), dir + "/d.tiff");
    CHECK(s.code == ccm::StatusCode::invalid_argument);
    CHECK(contains(s.message, "d.tiff"));
    CHECK_FALSE(file_exists(dir + "/d.tiff"));
    const ccm::Status t = ccm::write_image(img.view(), dir + "/no_such_dir/e.png");
    CHECK(t.code == ccm::StatusCode::io_error);
    CHECK(contains(t.message, "no_such_dir"));

    // write_file replaces an existing file.
    REQUIRE(ccm::write_file(dir + "/t.txt", std::string("first version, longer")).ok());
    REQUIRE(ccm::write_file(dir + "/t.txt", std::string("second")).ok());
    std::vector<std::uint8_t> bytes;
    REQUIRE(ccm::read_file(dir + "/t.txt", bytes).ok());
    CHECK(std::string(bytes.begin(), bytes.end()) == "second");
    CHECK_FALSE(file_exists(dir + "/t.txt.tmp"));
    // A directory in the way (not empty, so nothing removes it) is an io_error naming the path,
    // and the temporary file does not stay behind.
    REQUIRE(ccm_test::run_command("mkdir -p " + ccm_test::shell_quote(dir + "/busy.png/inside")).exit_code == 0);
    const ccm::Status u = ccm::write_image(img.view(), dir + "/busy.png");
    CHECK(u.code == ccm::StatusCode::io_error);
    CHECK(contains(u.message, "busy.png"));
    CHECK_FALSE(file_exists(dir + "/busy.png.tmp"));
    CHECK(file_exists(dir + "/busy.png/inside"));
    REQUIRE(ccm::write_file(dir + "/empty", nullptr, 0).ok());
    REQUIRE(ccm::read_file(dir + "/empty", bytes).ok());
    CHECK(bytes.empty());
    ccm_test::run_command("rm -rf " + ccm_test::shell_quote(dir));
}

// ---------------------------------------------------------------------------------------------
// Hostile input to the loader
// ---------------------------------------------------------------------------------------------

TEST_CASE("loader: missing, empty, unsupported and directory inputs", "[io][hostile]") {
    const std::string dir = ccm_test::make_temp_dir("io_hostile");
    ccm::Image img;
    ccm::Status s = ccm::load_image(dir + "/missing.png", img);
    CHECK(s.code == ccm::StatusCode::io_error);
    CHECK(contains(s.message, "missing.png"));
    CHECK(img.empty());

    REQUIRE(ccm::write_file(dir + "/empty.png", nullptr, 0).ok());
    s = ccm::load_image(dir + "/empty.png", img);
    CHECK(s.code == ccm::StatusCode::decode_error);
    CHECK(contains(s.message, "empty.png"));
    CHECK(contains(s.message, "empty"));

    REQUIRE(ccm::write_file(dir + "/notes.png", std::string("these are not the pixels you are looking for\n")).ok());
    s = ccm::load_image(dir + "/notes.png", img);
    CHECK(s.code == ccm::StatusCode::decode_error);
    CHECK(contains(s.message, "notes.png"));
    CHECK(contains(s.message, "unsupported"));

    s = ccm::load_image(dir, img);
    CHECK(s.code == ccm::StatusCode::io_error);
    CHECK(contains(s.message, dir));
    CHECK(img.empty());
    ccm_test::run_command("rm -rf " + ccm_test::shell_quote(dir));
}

TEST_CASE("loader: truncated and corrupted PNG", "[io][hostile]") {
    const std::string dir = ccm_test::make_temp_dir("io_trunc");
    const std::vector<std::uint8_t> good = read_bytes(camera_path());
    for (const std::size_t cut : {std::size_t{4}, std::size_t{8}, std::size_t{20}, std::size_t{33}, std::size_t{100},
                                  good.size() / 2, good.size() - 13, good.size() - 1}) {
        const std::string path = dir + "/cut" + std::to_string(cut) + ".png";
        REQUIRE(ccm::write_file(path, good.data(), cut).ok());
        ccm::Image img;
        const ccm::Status s = ccm::load_image(path, img);
        INFO("cut at " << cut << ": " << s.message);
        CHECK(s.code == ccm::StatusCode::decode_error);
        CHECK(contains(s.message, path));
        CHECK(img.empty());
    }
    // Flipped bits in the image data: the chunk CRC catches them.
    std::vector<std::uint8_t> bad = good;
    bad[bad.size() / 2] ^= 0x40;
    ccm::Image img;
    ccm::Status s = ccm::load_image_from_memory(bad.data(), bad.size(), img, {}, "flipped.png");
    CHECK(s.code == ccm::StatusCode::decode_error);
    CHECK(contains(s.message, "flipped.png"));
    CHECK(contains(s.message, "CRC"));
    ccm_test::run_command("rm -rf " + ccm_test::shell_quote(dir));
}

TEST_CASE("loader: 0x0 and oversized headers are rejected before decoding", "[io][hostile]") {
    const std::vector<std::uint8_t> idat = {0x78, 0x9C, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01};
    ccm::Image img;
    std::vector<std::uint8_t> png = crafted_png(0, 0, idat);
    ccm::Status s = ccm::load_image_from_memory(png.data(), png.size(), img, {}, "zero.png");
    CHECK(s.code == ccm::StatusCode::decode_error);
    CHECK(contains(s.message, "zero.png"));
    CHECK(contains(s.message, "0x0"));

    png = crafted_png(100000, 100000, idat);
    s = ccm::load_image_from_memory(png.data(), png.size(), img, {}, "huge.png");
    CHECK(s.code == ccm::StatusCode::limit_exceeded);
    CHECK(contains(s.message, "huge.png"));
    CHECK(contains(s.message, "100000x100000"));

    png = crafted_png(200000, 1, idat);  // over max_dimension, under max_pixels
    s = ccm::load_image_from_memory(png.data(), png.size(), img, {}, "wide.png");
    CHECK(s.code == ccm::StatusCode::limit_exceeded);

    // A real file against tighter limits.
    ccm::Limits small;
    small.max_pixels = 1000;
    s = ccm::load_image(camera_path(), img, small);
    CHECK(s.code == ccm::StatusCode::limit_exceeded);
    CHECK(contains(s.message, "camera.png"));
    CHECK(img.empty());
}

TEST_CASE("loader: JPEG structure check catches truncation", "[io][hostile]") {
    // A syntactically plausible JPEG skeleton: SOI, SOF0 (8x8, 1 component), SOS, scan bytes.
    std::vector<std::uint8_t> jpg = {0xFF, 0xD8, 0xFF, 0xC0, 0x00, 0x0B, 0x08, 0x00, 0x08, 0x00, 0x08,
                                     0x01, 0x01, 0x11, 0x00, 0xFF, 0xDA, 0x00, 0x08, 0x01, 0x01, 0x00,
                                     0x00, 0x3F, 0x00, 0x12, 0x34, 0xFF, 0x00, 0x56};
    ccm::Image img;
    ccm::Status s = ccm::load_image_from_memory(jpg.data(), jpg.size(), img, {}, "short.jpg");
    CHECK(s.code == ccm::StatusCode::decode_error);
    CHECK(contains(s.message, "short.jpg"));
    CHECK(contains(s.message, "truncated"));
    for (std::size_t cut = 3; cut < jpg.size(); ++cut) {
        s = ccm::load_image_from_memory(jpg.data(), cut, img, {}, "cut.jpg");
        CHECK(s.code == ccm::StatusCode::decode_error);
    }
}

// A real photo of the reference set (data outside the repository: skipped without it).
TEST_CASE("loader: a truncated real JPEG is a decode error at every cut", "[io][hostile][shared]") {
    const std::string photo = ccm::test_support::shared_data_dir() + "/images/china.jpg";
    if (ccm::test_support::skip_if_missing(photo)) return;
    ccm::Image img;
    const std::vector<std::uint8_t> good = read_bytes(photo);
    REQUIRE(ccm::load_image_from_memory(good.data(), good.size(), img, {}, "china.jpg").ok());
    CHECK(img.width == 640);
    for (const std::size_t cut : {std::size_t{2}, std::size_t{200}, good.size() / 3, good.size() - 2}) {
        const ccm::Status s = ccm::load_image_from_memory(good.data(), cut, img, {}, "china.jpg");
        INFO("cut at " << cut << ": " << s.message);
        CHECK(s.code == ccm::StatusCode::decode_error);
    }
}

TEST_CASE("loader: a truncated uncompressed TGA decodes deterministically", "[io][hostile]") {
    // stb_image accepts a short TGA and leaves the missing pixels unwritten; the loader hands it
    // zeroed memory, so they come out as 0 rather than whatever the heap held.
    std::vector<std::uint8_t> tga(18, 0);
    tga[2] = 3;   // uncompressed gray
    tga[12] = 4;  // width 4
    tga[14] = 4;  // height 4
    tga[16] = 8;  // bits per pixel
    tga[17] = 0x20;  // top-left origin
    for (std::uint8_t v = 1; v <= 5; ++v) tga.push_back(v);
    for (int run = 0; run < 2; ++run) {
        ccm::Image img;
        const ccm::Status s = ccm::load_image_from_memory(tga.data(), tga.size(), img, {}, "short.tga");
        if (!s.ok()) {
            CHECK(s.code == ccm::StatusCode::decode_error);
            CHECK(contains(s.message, "short.tga"));
            continue;
        }
        REQUIRE(img.width == 4);
        REQUIRE(img.bytes.size() == 16);
        // stb reads whole rows: the complete first row is there, the rest is zero (or the one
        // byte of the second row, were a later stb to copy partial rows).
        for (std::size_t i = 0; i < 4; ++i) CHECK(img.bytes[i] == i + 1);
        CHECK((img.bytes[4] == 0 || img.bytes[4] == 5));
        for (std::size_t i = 5; i < 16; ++i) CHECK(img.bytes[i] == 0);
    }
}

TEST_CASE("loader: random bytes and mutated PNGs never crash", "[io][hostile]") {
    SplitMix64 rng{77};
    ccm::Image img;
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<std::uint8_t> junk(rng.below(300));
        for (auto& b : junk) b = static_cast<std::uint8_t>(rng.next());
        const ccm::Status s = ccm::load_image_from_memory(junk.data(), junk.size(), img);
        // Random bytes that decode (e.g. as a TGA, whose header has no magic) are fine too.
        CHECK((s.ok() || s.code == ccm::StatusCode::decode_error || s.code == ccm::StatusCode::limit_exceeded));
    }
    // Mutations inside the zlib data of a valid PNG, with CRCs fixed so they reach the decoder.
    const ccm::Image small = make_image(24, 16, 3, ccm::SampleType::u8, Content::smooth, 5);
    std::vector<std::uint8_t> png;
    REQUIRE(ccm::encode_png(small.view(), png).ok());
    const std::size_t idat_at = 8 + 25;  // after the signature and IHDR
    const std::uint32_t idat_len = (std::uint32_t{png[idat_at]} << 24) | (std::uint32_t{png[idat_at + 1]} << 16) |
                                   (std::uint32_t{png[idat_at + 2]} << 8) | png[idat_at + 3];
    REQUIRE(std::memcmp(png.data() + idat_at + 4, "IDAT", 4) == 0);
    int failures = 0;
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<std::uint8_t> m = png;
        for (int k = 0; k < 3; ++k) m[idat_at + 8 + rng.below(idat_len)] ^= static_cast<std::uint8_t>(1 + rng.below(255));
        put_be32(m, idat_at + 8 + idat_len, crc32(m.data() + idat_at + 4, idat_len + 4));
        const ccm::Status s = ccm::load_image_from_memory(m.data(), m.size(), img, {}, "mutant.png");
        CHECK((s.ok() || s.code == ccm::StatusCode::decode_error));
        if (!s.ok()) {
            ++failures;
            CHECK(contains(s.message, "mutant.png"));
            CHECK(img.empty());
        }
    }
    CHECK(failures > 0);  // most mutations break the zlib stream
}

// ---------------------------------------------------------------------------------------------
// `ccm convert` round trips of the bundled photo (the "done means")
// ---------------------------------------------------------------------------------------------

TEST_CASE("bundled photo round-trips pixel-exactly through PNG and PGM", "[io][convert]") {
    ccm::Image camera;
    REQUIRE(ccm::load_image(camera_path(), camera).ok());
    REQUIRE(camera.width == 512);
    REQUIRE(camera.channels == 1);
    std::vector<std::uint8_t> png, pgm;
    REQUIRE(ccm::encode_image(camera.view(), "png", png).ok());
    REQUIRE(ccm::encode_image(decode(png).view(), "pgm", pgm).ok());
    require_same(decode(pgm), camera);
    ccm::Image colour;
    REQUIRE(ccm::encode_image(camera.view(), "ppm", pgm).ok());
    REQUIRE(ccm::load_image_from_memory(pgm.data(), pgm.size(), colour).ok());
    ccm::Image gray;
    REQUIRE(ccm::to_gray(colour.view(), gray).ok());
    require_same(gray, camera);  // gray → RGB → gray is exact (the weights sum to 1)
}

#ifdef CCM_EXE
TEST_CASE("ccm convert: PNG and PGM/PPM round trips, stdin/stdout, exit codes", "[io][convert][cli]") {
    using ccm_test::run_command;
    using ccm_test::shell_quote;
    const std::string exe = shell_quote(CCM_EXE);
    const std::string dir = ccm_test::make_temp_dir("io_convert");
    const std::string in = shell_quote(camera_path());
    ccm::Image camera, back;
    REQUIRE(ccm::load_image(camera_path(), camera).ok());

    REQUIRE(run_command(exe + " convert " + in + " " + shell_quote(dir + "/a.png")).exit_code == 0);
    REQUIRE(run_command(exe + " convert " + shell_quote(dir + "/a.png") + " " + shell_quote(dir + "/b.pgm")).exit_code == 0);
    REQUIRE(run_command(exe + " convert " + shell_quote(dir + "/b.pgm") + " " + shell_quote(dir + "/c.png")).exit_code == 0);
    for (const char* name : {"a.png", "b.pgm", "c.png"}) {
        REQUIRE(ccm::load_image(dir + "/" + name, back).ok());
        require_same(back, camera);
    }
    REQUIRE(run_command(exe + " convert " + in + " " + shell_quote(dir + "/d.ppm")).exit_code == 0);
    REQUIRE(run_command(exe + " convert --gray " + shell_quote(dir + "/d.ppm") + " " + shell_quote(dir + "/e.png")).exit_code == 0);
    REQUIRE(ccm::load_image(dir + "/e.png", back).ok());
    require_same(back, camera);

    // stdin → stdout: PNG unless --format says otherwise.
    REQUIRE(run_command(exe + " convert - - < " + in + " > " + shell_quote(dir + "/f.png")).exit_code == 0);
    REQUIRE(ccm::load_image(dir + "/f.png", back).ok());
    require_same(back, camera);
    REQUIRE(run_command(exe + " convert --format pgm - - < " + in + " > " + shell_quote(dir + "/g.out")).exit_code == 0);
    std::vector<std::uint8_t> bytes;
    REQUIRE(ccm::read_file(dir + "/g.out", bytes).ok());
    REQUIRE(bytes.size() > 2);
    CHECK(bytes[0] == 'P');
    CHECK(bytes[1] == '5');

    // Usage errors exit 2, runtime failures exit 1 with the file named on stderr.
    CHECK(run_command(exe + " convert --frobnicate " + in + " x.png 2>/dev/null").exit_code == 2);
    CHECK(run_command(exe + " convert " + in + " 2>/dev/null").exit_code == 2);
    CHECK(run_command(exe + " convert --format gif - - < " + in + " 2>/dev/null").exit_code == 2);
    const auto missing = run_command(exe + " convert " + shell_quote(dir + "/nope.png") + " " +
                                         shell_quote(dir + "/x.png") + " 2>&1");
    CHECK(missing.exit_code == 1);
    CHECK(contains(missing.output, "nope.png"));
    CHECK(run_command(exe + " convert " + in + " " + shell_quote(dir + "/x.gif") + " 2>/dev/null").exit_code == 2);
    CHECK(run_command(exe + " convert " + in + " " + shell_quote(dir + "/no_dir/x.png") + " 2>/dev/null").exit_code == 1);
    CHECK(run_command(exe + " convert --help").exit_code == 0);
    ccm_test::run_command("rm -rf " + shell_quote(dir));
}
#endif
