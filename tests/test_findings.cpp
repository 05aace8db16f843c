// tests/test_findings.cpp — regression tests for what fuzzing found in image decoding (issue 9,
// findings 1-5; the inputs are in tests/data/findings) and for what the fuzzing harnesses of
// tests/fuzz rely on: ccm refuses each input in its own checks with a clear decode_error, and the
// vendored stb_image refuses it on its own too (its patches, third_party/stb/PROVENANCE.txt).
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/image.hpp"
#include "ccm/io.hpp"
#include "support/stb_direct.hpp"

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

const std::string kFindings = std::string(CCM_SOURCE_DIR) + "/tests/data/findings/";

std::vector<std::uint8_t> read_bytes(const std::string& path) {
    std::vector<std::uint8_t> bytes;
    REQUIRE(ccm::read_file(path, bytes).ok());
    return bytes;
}

// ccm's verdict on the bytes: the status of load_image_from_memory.
ccm::Status load(const std::vector<std::uint8_t>& bytes) {
    ccm::Image img;
    return ccm::load_image_from_memory(bytes.data(), bytes.size(), img, ccm::Limits{}, "t");
}

ccm::Status load(const std::string& text) {
    return load(std::vector<std::uint8_t>(text.begin(), text.end()));
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

bool stb_refuses(const std::vector<std::uint8_t>& bytes, const std::string& expected_reason) {
    std::string reason;
    const bool decoded = ccm::testing::stb_decodes(bytes.data(), bytes.size(), reason);
    INFO("stb_image: " << reason);
    return !decoded && reason == expected_reason;
}

// A baseline 8x8 gray JPEG whose DC Huffman table has `dc_codes` 8-bit codes (values 0, 1, ...).
std::vector<std::uint8_t> jpeg_with_dc_codes(int dc_codes) {
    std::vector<std::uint8_t> j = {0xFF, 0xD8, 0xFF, 0xC0, 0, 11, 8, 0, 8, 0, 8, 1, 1, 0x11, 0};
    const int length = 2 + 17 + dc_codes;
    j.insert(j.end(), {0xFF, 0xC4, std::uint8_t(length >> 8), std::uint8_t(length & 255), 0x00});
    for (int i = 1; i <= 16; ++i) j.push_back(i == 8 ? std::uint8_t(dc_codes > 255 ? 255 : dc_codes) : 0);
    if (dc_codes > 255) j[j.size() - 1] = std::uint8_t(dc_codes - 255);  // the rest as 16-bit codes
    for (int i = 0; i < dc_codes; ++i) j.push_back(std::uint8_t(i));
    j.insert(j.end(), {0xFF, 0xD9});
    return j;
}

}  // namespace

TEST_CASE("finding 1: a JPEG Huffman table with more than 256 codes is refused", "[findings][io]") {
    const std::vector<std::uint8_t> file = read_bytes(kFindings + "jpeg-dht-overflow.jpg");
    const ccm::Status s = load(file);
    CHECK(s.code == ccm::StatusCode::decode_error);
    CHECK(contains(s.message, "Huffman table with"));
    CHECK(contains(s.message, "more than 256"));
    CHECK(stb_refuses(file, "bad DHT header"));  // patch 1, without ccm's check in front

    // The bound exactly: 256 codes pass the table check (the file then fails elsewhere: no
    // scan), 257 do not.
    CHECK_FALSE(contains(load(jpeg_with_dc_codes(256)).message, "Huffman table"));
    const ccm::Status over = load(jpeg_with_dc_codes(257));
    CHECK(contains(over.message, "257 codes, more than 256"));
    CHECK(stb_refuses(jpeg_with_dc_codes(257), "bad DHT header"));
}

TEST_CASE("finding 2: 'P5'/'P6' not followed by whitespace is refused by ccm's PNM reader", "[findings][io]") {
    const std::vector<std::uint8_t> file = read_bytes(kFindings + "pnm-integer-overflow.ppm");
    const ccm::Status s = load(file);
    CHECK(s.code == ccm::StatusCode::decode_error);
    CHECK(contains(s.message, "no whitespace after the magic number"));
    for (const char* text : {"P5", "P6", "P51 1 255\n\x01", "P6x 1 1 255\n...", "P5\n99999999999 1 255\n"}) {
        INFO(text);
        CHECK(load(std::string(text)).code == ccm::StatusCode::decode_error);
    }
    // Still read: a comment right after the magic number, and the plain forms.
    CHECK(load(std::string("P5#c\n1 1 255\n\x07")).ok());
    CHECK(load(std::string("P5 1 1 255\n\x07")).ok());
}

TEST_CASE("finding 3: an HDR run of length zero (CVE-2021-42715) is refused, not looped on", "[findings][io]") {
    const std::vector<std::uint8_t> file = read_bytes(kFindings + "hdr-rle-endless.hdr");
    const ccm::Status s = load(file);
    CHECK(s.code == ccm::StatusCode::decode_error);
    CHECK(contains(s.message, "HDR"));
    CHECK(stb_refuses(file, "corrupt"));  // patch 3: stb alone ends too

    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 8\n";
    std::string line = header + std::string("\x02\x02\x00\x08", 4);
    std::string good = line;
    for (int k = 0; k < 4; ++k) good += std::string("\x88\x40", 2);  // a run of 8 per component
    CHECK(load(good).ok());
    std::string zero = line + std::string("\x00", 1);
    CHECK(contains(load(zero).message, "bad run length"));
    CHECK(contains(load(line + std::string("\x89\x40", 2)).message, "bad run length"));  // run past the end
    CHECK(contains(load(good.substr(0, good.size() - 1)).message, "truncated HDR"));
    // Flat (old-style) data must be complete too.
    CHECK(contains(load(header + "abc").message, "truncated HDR"));
}

TEST_CASE("findings 4 and 5: PSD white-matte removal stays in range; 16-bit PSD stays 16-bit", "[findings][io]") {
    // stb_image undoes PSD's white matte with c / a + 255 (1 - 1 / a). A black pixel at alpha 1
    // gives -64770, and converting that to an 8-bit sample is undefined behaviour (UBSan:
    // "outside the range of representable values"); g++ -O2 on x86-64 made it white. Patch 4
    // clamps it to 0.
    // The 16-bit file is also finding 5: stb's 16-bit test for PSD skipped the width and height
    // inside sizeof (so never read them) and took the height's high half for the depth: every
    // 16-bit PSD came out 8-bit. Patch 5 reads them.
    for (const char* name : {"psd-matte-range.psd", "psd-matte-range-16.psd"}) {
        INFO(name);
        const bool sixteen = std::strstr(name, "-16") != nullptr;
        ccm::Image img;
        REQUIRE(ccm::load_image(kFindings + name, img).ok());
        REQUIRE(img.width == 2);
        REQUIRE(img.channels == 4);
        CHECK(img.type == (sixteen ? ccm::SampleType::u16 : ccm::SampleType::u8));
        const ccm::ImageView v = img.view();
        const double white = sixteen ? 65535.0 : 255.0;
        for (int c = 0; c < 3; ++c) {
            CHECK(v.at(0, 0, c) == 0.0);    // black stays black
            CHECK(v.at(1, 0, c) == white);  // white stays white
        }
        CHECK(v.at(0, 0, 3) == 1.0);
    }
}

TEST_CASE("stb_image: the PNM patch refuses header numbers past INT_MAX", "[findings][io]") {
    // ccm never hands PNM to stb (STBI_NO_PNM in load_stb.cpp); the vendored copy is fixed anyway.
    for (const char* text : {"P5 1 99999999999 255\n\x01", "P6 99999999999 1 255\n\x01\x02\x03"}) {
        INFO(text);
        std::string reason;
        CHECK_FALSE(ccm::testing::stb_decodes(text, std::strlen(text), reason));
        CHECK(reason == "invalid width");  // the overflow stops the number; the header is refused
    }
}

TEST_CASE("every image seed of the fuzz corpus decodes", "[findings][io]") {
    // The seeds must reach the decoders (tests/fuzz/make_seeds.py writes one per format and variant).
    const std::string dir = std::string(CCM_SOURCE_DIR) + "/tests/fuzz/corpus/image";
    std::size_t seeds = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        INFO(entry.path().string());
        ccm::Image img;
        CHECK(ccm::load_image(entry.path().string(), img).ok());
        ++seeds;
    }
    CHECK(seeds >= 15);
}
