// io/checksum.cpp — CRC-32 (PNG spec section 5.5, table-driven) and Adler-32 (RFC 1950 section
// 8.2), declared in io/io_internal.hpp.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "io/io_internal.hpp"

#include <algorithm>
#include <array>

namespace ccm::detail {

namespace {

// The byte-at-a-time table, computed at compile time: immutable, so no mutable static state.
constexpr std::array<std::uint32_t, 256> make_crc_table() {
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t n = 0; n < 256; ++n) {
        std::uint32_t c = n;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        table[n] = c;
    }
    return table;
}

constexpr std::array<std::uint32_t, 256> kCrcTable = make_crc_table();

// Slicing by 8: table k maps a byte to the CRC of that byte followed by k zero bytes, so eight
// bytes are folded in with eight independent lookups instead of a chain of eight (the same
// result as the byte-wise loop, several times faster on large IDAT chunks).
constexpr std::array<std::array<std::uint32_t, 256>, 8> make_slice_tables() {
    std::array<std::array<std::uint32_t, 256>, 8> t{};
    t[0] = make_crc_table();
    for (int k = 1; k < 8; ++k)
        for (std::uint32_t n = 0; n < 256; ++n) t[k][n] = (t[k - 1][n] >> 8) ^ t[0][t[k - 1][n] & 0xFFu];
    return t;
}

constexpr std::array<std::array<std::uint32_t, 256>, 8> kCrcSlices = make_slice_tables();

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) noexcept {
    std::uint32_t c = crc ^ 0xFFFFFFFFu;
    const auto& t = kCrcSlices;
    for (; size >= 8; data += 8, size -= 8) {
        const std::uint32_t lo = c ^ (std::uint32_t{data[0]} | (std::uint32_t{data[1]} << 8) |
                                      (std::uint32_t{data[2]} << 16) | (std::uint32_t{data[3]} << 24));
        c = t[7][lo & 0xFFu] ^ t[6][(lo >> 8) & 0xFFu] ^ t[5][(lo >> 16) & 0xFFu] ^ t[4][lo >> 24] ^
            t[3][data[4]] ^ t[2][data[5]] ^ t[1][data[6]] ^ t[0][data[7]];
    }
    for (std::size_t i = 0; i < size; ++i) c = kCrcTable[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

namespace {

// Adler-32's sums over J chunks of 16 bytes x[j][k] from a, b (RFC 1950 section 8.2): each byte
// adds to a once and to b once for every byte from it to the end, so with N = 16 J
//   a' = a + sum x,   b' = b + N a + sum_k sum_j (16 (J - j) - k) x[j][k].
// Per lane k, sum[k] = sum_j x[j][k] and prefix[k] = sum_j (J - j) x[j][k], the latter by
// adding sum[k] after each chunk; the lanes have no dependence on one another, so the loop
// vectorises (5.5 instructions a byte before, about 1 after). For J <= 347 (5552 bytes)
// prefix[k] < 255 * 347 * 348 / 2 fits 32 bits; the end sums are taken in 64 bits.
void adler_chunks(const std::uint8_t* data, std::size_t chunks, std::uint32_t& a, std::uint32_t& b) {
    std::uint32_t sum[16] = {}, prefix[16] = {};
    for (std::size_t j = 0; j < chunks; ++j, data += 16) {
        for (int k = 0; k < 16; ++k) {
            sum[k] += data[k];
            prefix[k] += sum[k];
        }
    }
    std::uint64_t total = 0, weighted = 0, prefixes = 0;
    for (int k = 0; k < 16; ++k) {
        total += sum[k];
        weighted += static_cast<std::uint64_t>(k) * sum[k];
        prefixes += prefix[k];
    }
    constexpr std::uint64_t kMod = 65521;
    const std::uint64_t n = 16 * static_cast<std::uint64_t>(chunks);
    // 16 prefix[k] >= 16 sum[k] > k sum[k]: the difference is never negative.
    b = static_cast<std::uint32_t>((b + n * a + 16 * prefixes - weighted) % kMod);
    a = static_cast<std::uint32_t>((a + total) % kMod);
}

}  // namespace

std::uint32_t adler32(const std::uint8_t* data, std::size_t size, std::uint32_t adler) noexcept {
    constexpr std::uint32_t kMod = 65521;
    // Blocks of at most 5552 bytes, so that adler_chunks' lanes stay within 32 bits.
    constexpr std::size_t kBlockChunks = 5552 / 16;
    std::uint32_t a = adler & 0xFFFFu, b = adler >> 16;
    while (size >= 16) {
        const std::size_t chunks = std::min(size / 16, kBlockChunks);
        adler_chunks(data, chunks, a, b);
        data += 16 * chunks;
        size -= 16 * chunks;
    }
    for (std::size_t i = 0; i < size; ++i) {
        a += data[i];
        b += a;
    }
    return ((b % kMod) << 16) | (a % kMod);
}

std::uint32_t adler32_combine(std::uint32_t adler_a, std::uint32_t adler_b, std::uint64_t size_b) noexcept {
    // adler32 keeps a = 1 + the byte sum and b = the sum of the running a after each byte. For
    // A followed by B (n = |B| bytes): a = a_A + a_B - 1, and the bytes of A, which sum to
    // a_A - 1, are also in the n running sums of B's bytes: b = b_A + b_B + n (a_A - 1), mod 65521.
    constexpr std::uint64_t kMod = 65521;
    const std::uint64_t a_a = adler_a & 0xFFFFu, b_a = adler_a >> 16;
    const std::uint64_t a_b = adler_b & 0xFFFFu, b_b = adler_b >> 16;
    const std::uint64_t a = (a_a + a_b + kMod - 1) % kMod;
    const std::uint64_t b = (b_a + b_b + (size_b % kMod) * ((a_a + kMod - 1) % kMod)) % kMod;
    return static_cast<std::uint32_t>((b << 16) | a);
}

}  // namespace ccm::detail
