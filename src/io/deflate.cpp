// io/deflate.cpp — a zlib (RFC 1950) / deflate (RFC 1951) compressor for the PNG encoder,
// declared in io/io_internal.hpp.
//
// Three parts, as RFC 1951 section 3 lays the format out:
// 1. LZ77 matching (section 4): a hash of the next 4 bytes indexes chains of earlier positions in
//    the 32 KiB window; the longest match among the first `max_chain` candidates wins, with one
//    step of lazy evaluation (a match is deferred if the next position has a longer one).
//    Hashing 4 bytes rather than the format's minimum of 3 means length-3 matches are rarely
//    found; on filtered photo data they are worth little, and the chains stop filling up with
//    candidates that agree on 3 bytes only. Measured on camera/coffee/graffiti.png: 1.5-2.6 %
//    smaller PNGs and up to 2x faster than a 3-byte hash at the same chain length. A length-3
//    match further back than 4 KiB is dropped: its codes cost more than 3 literals.
// 2. Huffman coding (section 3.2.2, 3.2.6, 3.2.7): per block, code lengths from the symbol
//    frequencies (Huffman's algorithm by the two-queue method, then limited to 15 bits, 7 for the
//    code-length code, by the usual Kraft-sum repair), canonical codes, and the run-length coded
//    code-length header.
// 3. Block choice: every block of up to kBlockSymbols symbols is costed exactly as stored, fixed
//    Huffman and dynamic Huffman, and the smallest is written.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "io/io_internal.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <memory>

namespace ccm::detail {

namespace {

constexpr int kWindow = 1 << 15;
constexpr int kWindowMask = kWindow - 1;
constexpr int kHashBits = 15;
constexpr int kMinMatch = 3;
constexpr int kHashBytes = 4;
constexpr int kMaxMatch = 258;
constexpr int kTooFar = 4096;             // length-3 matches further back than this are not worth it
constexpr std::size_t kBlockSymbols = 1 << 15;
constexpr int kNumLitLen = 286;           // 0..255 literals, 256 end of block, 257..285 lengths
constexpr int kNumDist = 30;
constexpr int kNumCodeLen = 19;
constexpr int kMaxBits = 15;
constexpr int kMaxCodeLenBits = 7;
constexpr int kEndOfBlock = 256;

constexpr std::array<std::uint16_t, 29> kLengthBase = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,
                                                       15, 17, 19, 23, 27, 31, 35, 43, 51,  59,
                                                       67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<std::uint8_t, 29> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                       2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<std::uint16_t, 30> kDistBase = {1,    2,    3,    4,    5,    7,     9,     13,
                                                     17,   25,   33,   49,   65,   97,    129,   193,
                                                     257,  385,  513,  769,  1025, 1537,  2049,  3073,
                                                     4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::array<std::uint8_t, 30> kDistExtra = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                                     6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// Order in which the code-length code lengths are sent (section 3.2.7).
constexpr std::array<std::uint8_t, kNumCodeLen> kCodeLenOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                                 11, 4,  12, 3, 13, 2, 14, 1, 15};

// Length 3..258 → index into kLengthBase (code = 257 + index).
constexpr std::array<std::uint8_t, kMaxMatch + 1> make_length_index() {
    std::array<std::uint8_t, kMaxMatch + 1> t{};
    int code = 0;
    for (int len = kMinMatch; len <= kMaxMatch; ++len) {
        while (code + 1 < 29 && kLengthBase[code + 1] <= len) ++code;
        t[len] = static_cast<std::uint8_t>(code);
    }
    return t;
}
constexpr auto kLengthIndex = make_length_index();

// Distance 1..32768 -> distance code 0..29: direct up to 256; above, by 257 + (distance - 1)
// >> 7, which works because every base from 257 on is 1 + a multiple of 128.
constexpr std::array<std::uint8_t, 514> make_dist_slot() {
    std::array<std::uint8_t, 514> t{};
    for (int i = 1; i < 514; ++i) {
        const int d = i <= 256 ? i : ((i - 257) << 7) + 1;
        int code = 0;
        while (code + 1 < kNumDist && kDistBase[code + 1] <= d) ++code;
        t[i] = static_cast<std::uint8_t>(code);
    }
    return t;
}
constexpr auto kDistSlot = make_dist_slot();

// The index is selected by a mask (all ones above 256), not a branch (it mispredicted on photos).
inline int dist_slot(int dist) {
    const int big = (256 - dist) >> 31;
    return kDistSlot[(dist & ~big) | ((257 + ((dist - 1) >> 7)) & big)];
}

// A literal or a match, packed for the writer (write_symbols) so that it needs no branch and no
// distance look-up: bits 0..9 index its table of literal and length codes (the byte, or 256 +
// length), bits 10..14 are the distance code (kNoDistance, which writes nothing, for a
// literal), bits 15..27 the distance's extra-bits value (< 2^13).
using Symbol = std::uint32_t;
constexpr int kNoDistance = kNumDist;
constexpr int kSlotShift = 10;
constexpr int kExtraShift = 15;

// The symbols of the block being built and their frequencies, counted as the matcher emits
// them: counting them in a pass of their own mispredicted on every literal/match alternation.
// The buffer is not zeroed: every symbol is written before it is read.
struct SymbolBlock {
    std::unique_ptr<Symbol[]> symbols;
    std::size_t count = 0;
    std::array<std::uint32_t, kNumLitLen> lit_freq{};
    std::array<std::uint32_t, kNumDist> dist_freq{};

    explicit SymbolBlock(std::size_t capacity) : symbols(new Symbol[capacity]) {}
    void literal(std::uint8_t byte) {
        symbols[count++] = Symbol{byte} | (Symbol{kNoDistance} << kSlotShift);
        ++lit_freq[byte];
    }
    void match(int len, int dist) {
        const int slot = dist_slot(dist);
        symbols[count++] = static_cast<Symbol>(256 + len) | (static_cast<Symbol>(slot) << kSlotShift) |
                           (static_cast<Symbol>(dist - kDistBase[slot]) << kExtraShift);
        ++lit_freq[257 + kLengthIndex[len]];
        ++dist_freq[slot];
    }
    void clear() {
        count = 0;
        lit_freq.fill(0);
        dist_freq.fill(0);
    }
};

// Eight bytes stored little-endian on every host (one store where the host is little-endian).
inline void store64le(std::uint8_t* p, std::uint64_t v) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    v = __builtin_bswap64(v);
#endif
    std::memcpy(p, &v, 8);
}

// LSB-first bit packing (section 3.1.1) into reserved room. Bits collect in a 64-bit buffer;
// after every flush it holds fewer than 8 bits, and a flush stores all eight buffer bytes at
// once and advances by the whole bytes among them (the bytes past those are zeros, overwritten
// later): no branch on the bit count, one store per symbol instead of one per 32 bits behind a
// test. A value type so that the compiler keeps it in registers: the byte stores could alias
// the members of an object in memory, which made it reload them after every store.
struct BitSink {
    std::uint8_t* at;
    std::uint64_t buffer;
    int count;
    // count <= 56 bits in all between flushes (the buffer holds < 8 after one).
    void append(std::uint64_t bits, int n) {
        buffer |= bits << count;
        count += n;
    }
    void flush() {
        store64le(at, buffer);
        const int bytes = count >> 3;
        at += bytes;
        buffer >>= 8 * bytes;  // < 64: count <= 63
        count &= 7;
    }
};

// The output vector behind BitSinks: grows it, and carries the bits between them. The bytes are
// the same as with byte-wise output. Writers of many symbols open a sink with room for all of
// them at once; put opens one for its own few bits.
class BitWriter {
public:
    explicit BitWriter(std::vector<std::uint8_t>& out) : out_(out), pos_(out.size()) {}
    // A sink with room for `bytes` bytes and the 8-byte store of each flush; close it before
    // any other call.
    BitSink open(std::size_t bytes) {
        if (out_.size() - pos_ < bytes + 8) grow(bytes + 8);
        return BitSink{out_.data() + pos_, buffer_, count_};
    }
    void close(const BitSink& sink) {
        pos_ = static_cast<std::size_t>(sink.at - out_.data());
        buffer_ = sink.buffer;
        count_ = sink.count;
    }
    // count <= 32.
    void put(std::uint32_t bits, int count) {
        BitSink sink = open(8);
        sink.append(bits, count);
        sink.flush();
        close(sink);
    }
    // Pads to a byte boundary (zeros: the buffer's bits above count_ are zero).
    void align() {
        BitSink sink = open(8);
        sink.count = (sink.count + 7) & ~7;
        sink.flush();
        close(sink);
    }
    // Whole bytes on a byte boundary (call after align).
    void put_bytes(const std::uint8_t* data, std::size_t n) {
        BitSink sink = open(n);
        if (n) std::memcpy(sink.at, data, n);
        sink.at += n;
        close(sink);
    }
    // Aligns and gives `out` its final size (call once, at the end).
    void finish() {
        align();
        out_.resize(pos_);
    }

private:
    // By an eighth (at least 64 KiB, at least `need`): resize writes zeros into what it adds, so
    // growing by doubling made up to twice the stream resident; the vector's capacity still
    // grows geometrically, so the reallocations stay amortised.
    void grow(std::size_t need) { out_.resize(pos_ + std::max({std::size_t{1} << 16, pos_ / 8, need})); }
    std::vector<std::uint8_t>& out_;
    std::size_t pos_;
    std::uint64_t buffer_ = 0;
    int count_ = 0;
};

std::uint32_t reverse_bits(std::uint32_t code, int length) {
    std::uint32_t r = 0;
    for (int i = 0; i < length; ++i) {
        r = (r << 1) | (code & 1u);
        code >>= 1;
    }
    return r;
}

// Depths in the Huffman tree of the leaves, sorted by (frequency, symbol); the depths of the
// internal nodes follow them.
std::vector<int> huffman_depths(const std::uint32_t* freq, const std::vector<int>& leaves) {
    const int m = static_cast<int>(leaves.size());
    // Nodes 0..m-1 are the sorted leaves, m..2m-2 internal nodes in creation order (so their
    // weights come out sorted and two queues replace a heap).
    std::vector<std::uint64_t> weight(2 * m - 1);
    std::vector<int> parent(2 * m - 1, -1);
    for (int i = 0; i < m; ++i) weight[i] = freq[leaves[i]];
    int next_leaf = 0, next_internal = m;
    auto take = [&](int created) {
        // Ties prefer the leaf: any tie rule is optimal; this one is fixed.
        if (next_leaf < m && (next_internal >= created || weight[next_leaf] <= weight[next_internal]))
            return next_leaf++;
        return next_internal++;
    };
    for (int created = m; created < 2 * m - 1; ++created) {
        const int a = take(created);
        const int b = take(created);
        weight[created] = weight[a] + weight[b];
        parent[a] = parent[b] = created;
    }
    std::vector<int> depth(2 * m - 1, 0);
    for (int j = 2 * m - 3; j >= 0; --j) depth[j] = depth[parent[j]] + 1;
    return depth;
}

// Clamping shortened codes, so the Kraft sum of count[len] codes of each length is > 1. Each round
// removes one code of the maximum length and splits a shorter leaf into two one level deeper: the
// number of codes stays the same and the sum drops by exactly 2^-max_bits.
void restore_kraft_sum(std::array<int, 64>& count, int max_bits) {
    std::uint64_t total = 0;
    for (int len = 1; len <= max_bits; ++len) total += static_cast<std::uint64_t>(count[len]) << (max_bits - len);
    while (total > (std::uint64_t{1} << max_bits)) {
        --count[max_bits];
        for (int len = max_bits - 1; len >= 1; --len) {
            if (count[len] > 0) {
                --count[len];
                count[len + 1] += 2;
                break;
            }
        }
        --total;
    }
}

// Code lengths (0 = unused) for `n` symbols with frequencies `freq`, none longer than max_bits.
void huffman_lengths(const std::uint32_t* freq, int n, int max_bits, std::uint8_t* lengths) {
    std::fill(lengths, lengths + n, std::uint8_t{0});
    std::vector<int> leaves;
    for (int i = 0; i < n; ++i)
        if (freq[i] > 0) leaves.push_back(i);
    if (leaves.empty()) return;
    if (leaves.size() == 1) {
        lengths[leaves[0]] = 1;
        return;
    }
    // Total order (frequency, then symbol) so the code never depends on sort stability.
    std::sort(leaves.begin(), leaves.end(), [&](int a, int b) { return freq[a] != freq[b] ? freq[a] < freq[b] : a < b; });
    const int m = static_cast<int>(leaves.size());
    const std::vector<int> depth = huffman_depths(freq, leaves);
    std::array<int, 64> count{};
    bool overflow = false;
    for (int i = 0; i < m; ++i) {
        int d = depth[i];
        if (d > max_bits) {
            d = max_bits;
            overflow = true;
        }
        ++count[d];
    }
    if (overflow) restore_kraft_sum(count, max_bits);
    // Longest codes to the rarest symbols.
    int index = 0;
    for (int len = max_bits; len >= 1; --len)
        for (int k = 0; k < count[len]; ++k) lengths[leaves[index++]] = static_cast<std::uint8_t>(len);
}

// Canonical codes (section 3.2.2), stored bit-reversed for the LSB-first writer.
void canonical_codes(const std::uint8_t* lengths, int n, std::uint16_t* codes) {
    std::array<int, kMaxBits + 2> count{};
    for (int i = 0; i < n; ++i) ++count[lengths[i]];
    count[0] = 0;
    std::array<std::uint32_t, kMaxBits + 2> next{};
    std::uint32_t code = 0;
    for (int bits = 1; bits <= kMaxBits; ++bits) {
        code = (code + static_cast<std::uint32_t>(count[bits - 1])) << 1;
        next[bits] = code;
    }
    for (int i = 0; i < n; ++i) {
        codes[i] = 0;
        if (lengths[i]) codes[i] = static_cast<std::uint16_t>(reverse_bits(next[lengths[i]]++, lengths[i]));
    }
}

struct Codes {
    std::array<std::uint8_t, 288> lit_len{};
    std::array<std::uint16_t, 288> lit_code{};
    std::array<std::uint8_t, 32> dist_len{};
    std::array<std::uint16_t, 32> dist_code{};
};

Codes fixed_codes() {
    Codes c;
    for (int i = 0; i < 288; ++i) c.lit_len[i] = i < 144 ? 8 : i < 256 ? 9 : i < 280 ? 7 : 8;
    for (int i = 0; i < 32; ++i) c.dist_len[i] = 5;
    canonical_codes(c.lit_len.data(), 288, c.lit_code.data());
    canonical_codes(c.dist_len.data(), 32, c.dist_code.data());
    return c;
}

// The run-length coded code-length sequence of a dynamic header (section 3.2.7): each entry is
// a code-length symbol 0..18 and its extra-bit value.
struct RleItem {
    std::uint8_t symbol;
    std::uint8_t extra;
};

void rle_code_lengths(const std::uint8_t* seq, int n, std::vector<RleItem>& items) {
    items.clear();
    int i = 0;
    while (i < n) {
        const std::uint8_t v = seq[i];
        int run = 1;
        while (i + run < n && seq[i + run] == v) ++run;
        i += run;
        if (v == 0) {
            while (run >= 11) {
                const int r = std::min(run, 138);
                items.push_back({18, static_cast<std::uint8_t>(r - 11)});
                run -= r;
            }
            if (run >= 3) {
                items.push_back({17, static_cast<std::uint8_t>(run - 3)});
                run = 0;
            }
        } else {
            items.push_back({v, 0});
            --run;
            while (run >= 3) {
                const int r = std::min(run, 6);
                items.push_back({16, static_cast<std::uint8_t>(r - 3)});
                run -= r;
            }
        }
        for (; run > 0; --run) items.push_back({v, 0});
    }
}

// Everything needed to write one dynamic block, and its exact size in bits.
struct DynamicPlan {
    Codes codes;
    int hlit = 257, hdist = 1, hclen = 4;
    std::vector<RleItem> rle;
    std::array<std::uint8_t, kNumCodeLen> cl_len{};
    std::array<std::uint16_t, kNumCodeLen> cl_code{};
    std::uint64_t bits = 0;
};

std::uint64_t data_bits(const std::uint32_t* lit_freq, const std::uint32_t* dist_freq, const Codes& c) {
    std::uint64_t bits = 0;
    for (int i = 0; i < kNumLitLen; ++i) {
        const int extra = i > kEndOfBlock ? kLengthExtra[i - 257] : 0;
        bits += static_cast<std::uint64_t>(lit_freq[i]) * (c.lit_len[i] + extra);
    }
    for (int i = 0; i < kNumDist; ++i) bits += static_cast<std::uint64_t>(dist_freq[i]) * (c.dist_len[i] + kDistExtra[i]);
    return bits;
}

void plan_dynamic(const std::uint32_t* lit_freq, const std::uint32_t* dist_freq, DynamicPlan& plan) {
    huffman_lengths(lit_freq, kNumLitLen, kMaxBits, plan.codes.lit_len.data());
    huffman_lengths(dist_freq, kNumDist, kMaxBits, plan.codes.dist_len.data());
    // A block without matches still needs one distance code length (section 3.2.7: one distance
    // code of one bit); decoders differ in how they take an all-zero distance code.
    bool any_dist = false;
    for (int i = 0; i < kNumDist; ++i) any_dist = any_dist || plan.codes.dist_len[i] != 0;
    if (!any_dist) plan.codes.dist_len[0] = 1;
    canonical_codes(plan.codes.lit_len.data(), kNumLitLen, plan.codes.lit_code.data());
    canonical_codes(plan.codes.dist_len.data(), kNumDist, plan.codes.dist_code.data());

    plan.hlit = kNumLitLen;
    while (plan.hlit > 257 && plan.codes.lit_len[plan.hlit - 1] == 0) --plan.hlit;
    plan.hdist = kNumDist;
    while (plan.hdist > 1 && plan.codes.dist_len[plan.hdist - 1] == 0) --plan.hdist;
    std::array<std::uint8_t, kNumLitLen + kNumDist> seq{};
    std::copy(plan.codes.lit_len.begin(), plan.codes.lit_len.begin() + plan.hlit, seq.begin());
    std::copy(plan.codes.dist_len.begin(), plan.codes.dist_len.begin() + plan.hdist, seq.begin() + plan.hlit);
    rle_code_lengths(seq.data(), plan.hlit + plan.hdist, plan.rle);

    std::array<std::uint32_t, kNumCodeLen> cl_freq{};
    for (const RleItem& item : plan.rle) ++cl_freq[item.symbol];
    huffman_lengths(cl_freq.data(), kNumCodeLen, kMaxCodeLenBits, plan.cl_len.data());
    canonical_codes(plan.cl_len.data(), kNumCodeLen, plan.cl_code.data());
    plan.hclen = kNumCodeLen;
    while (plan.hclen > 4 && plan.cl_len[kCodeLenOrder[plan.hclen - 1]] == 0) --plan.hclen;

    std::uint64_t bits = 3 + 5 + 5 + 4 + 3 * static_cast<std::uint64_t>(plan.hclen);
    for (const RleItem& item : plan.rle) {
        bits += plan.cl_len[item.symbol];
        bits += item.symbol == 16 ? 2 : item.symbol == 17 ? 3 : item.symbol == 18 ? 7 : 0;
    }
    plan.bits = bits + data_bits(lit_freq, dist_freq, plan.codes);
}

// Every symbol's code as one bit string (section 3.2.5: a length's code, then its extra bits),
// by a Symbol's low bits: [0, 256) the literals, 256 + len the lengths 3..258; and each
// distance code, kNoDistance writing nothing. One table look-up per part.
struct SymbolCodes {
    std::array<std::uint32_t, 256 + kMaxMatch + 1> bits{};
    std::array<std::uint8_t, 256 + kMaxMatch + 1> count{};
    std::array<std::uint32_t, kNumDist + 1> dist_bits{};
    std::array<std::uint8_t, kNumDist + 1> dist_code_len{};
    std::array<std::uint8_t, kNumDist + 1> dist_count{};
};

void make_symbol_codes(const Codes& c, SymbolCodes& t) {
    for (int b = 0; b < 256; ++b) {
        t.bits[b] = c.lit_code[b];
        t.count[b] = c.lit_len[b];
    }
    for (int len = kMinMatch; len <= kMaxMatch; ++len) {
        const int li = kLengthIndex[len];
        const int code_len = c.lit_len[257 + li];
        t.bits[256 + len] = c.lit_code[257 + li] | (static_cast<std::uint32_t>(len - kLengthBase[li]) << code_len);
        t.count[256 + len] = static_cast<std::uint8_t>(code_len + kLengthExtra[li]);
    }
    for (int d = 0; d < kNumDist; ++d) {
        t.dist_bits[d] = c.dist_code[d];
        t.dist_code_len[d] = c.dist_len[d];
        t.dist_count[d] = static_cast<std::uint8_t>(c.dist_len[d] + kDistExtra[d]);
    }
}

// At most 15 + 5 bits of length and 15 + 13 of distance: 48 bits a symbol, so one flush each.
constexpr std::size_t kMaxSymbolBytes = 6;

// Without a branch on literal or match (it mispredicted on photos about every third symbol): a
// literal's distance part is kNoDistance's zero bits.
// Room is taken kWriteBatch symbols at a time: the vector's growth zero-fills what it adds, and
// room for a whole block at once (196 KiB) zero-filled five times the bytes the PNG bands end up
// with.
constexpr std::size_t kWriteBatch = 2048;

void write_symbols(BitWriter& w, const Symbol* symbols, std::size_t count, const Codes& c) {
    SymbolCodes t;
    make_symbol_codes(c, t);
    for (std::size_t from = 0; from < count; from += kWriteBatch) {
        const std::size_t to = std::min(count, from + kWriteBatch);
        BitSink sink = w.open((to - from) * kMaxSymbolBytes);
        for (std::size_t k = from; k < to; ++k) {
            const Symbol s = symbols[k];
            const std::size_t code = s & 1023u, slot = (s >> kSlotShift) & 31u;
            const std::uint64_t extra = s >> kExtraShift;
            sink.append(t.bits[code], t.count[code]);
            sink.append(t.dist_bits[slot] | (extra << t.dist_code_len[slot]), t.dist_count[slot]);
            sink.flush();
        }
        w.close(sink);
    }
    w.put(c.lit_code[kEndOfBlock], c.lit_len[kEndOfBlock]);
}

// Writes one block (possibly several stored blocks) for `symbols`, which encode raw[0..n).
void write_block(BitWriter& w, SymbolBlock& block, const std::uint8_t* raw, std::size_t n, bool final,
                 const Codes& fixed, bool try_dynamic) {
    const Symbol* symbols = block.symbols.get();
    const std::size_t count = block.count;
    std::array<std::uint32_t, kNumLitLen>& lit_freq = block.lit_freq;
    const std::array<std::uint32_t, kNumDist>& dist_freq = block.dist_freq;
    lit_freq[kEndOfBlock] = 1;

    const std::uint64_t fixed_bits = 3 + data_bits(lit_freq.data(), dist_freq.data(), fixed);
    const std::uint64_t stored_pieces = n == 0 ? 1 : (n + 65534) / 65535;
    const std::uint64_t stored_bits = stored_pieces * (3 + 7 + 32) + 8 * static_cast<std::uint64_t>(n);
    DynamicPlan plan;
    std::uint64_t dynamic_bits = ~std::uint64_t{0};
    if (try_dynamic) {
        plan_dynamic(lit_freq.data(), dist_freq.data(), plan);
        dynamic_bits = plan.bits;
    }

    if (stored_bits < fixed_bits && stored_bits < dynamic_bits) {
        std::size_t done = 0;
        do {
            const std::size_t len = std::min<std::size_t>(n - done, 65535);
            const bool last = done + len == n;
            w.put((final && last) ? 1u : 0u, 1);
            w.put(0, 2);
            w.align();
            w.put(static_cast<std::uint32_t>(len), 16);
            w.put(static_cast<std::uint32_t>(~len & 0xFFFFu), 16);
            w.put_bytes(raw + done, len);
            done += len;
        } while (done < n);
        return;
    }
    w.put(final ? 1u : 0u, 1);
    if (fixed_bits <= dynamic_bits) {
        w.put(1, 2);
        write_symbols(w, symbols, count, fixed);
        return;
    }
    w.put(2, 2);
    w.put(static_cast<std::uint32_t>(plan.hlit - 257), 5);
    w.put(static_cast<std::uint32_t>(plan.hdist - 1), 5);
    w.put(static_cast<std::uint32_t>(plan.hclen - 4), 4);
    for (int i = 0; i < plan.hclen; ++i) w.put(plan.cl_len[kCodeLenOrder[i]], 3);
    for (const RleItem& item : plan.rle) {
        w.put(plan.cl_code[item.symbol], plan.cl_len[item.symbol]);
        if (item.symbol == 16) w.put(item.extra, 2);
        if (item.symbol == 17) w.put(item.extra, 3);
        if (item.symbol == 18) w.put(item.extra, 7);
    }
    write_symbols(w, symbols, count, plan.codes);
}

// Hash chains over the window: head[h] is the latest position with hash h, prev[p & mask] the
// position before p with the same hash.
class MatchFinder {
public:
    MatchFinder(const std::uint8_t* data, std::size_t size, const DeflateOptions& o)
        : data_(data), size_(size), head_(std::size_t{1} << kHashBits, -1), prev_(kWindow, -1),
          max_chain_(std::max(1, o.max_chain)), nice_(std::clamp(o.nice_length, kMinMatch, kMaxMatch)),
          good_(std::max(kMinMatch, o.good_length)) {}

    void insert(std::size_t pos) {
        if (pos + kHashBytes > size_) return;
        const std::uint32_t h = hash(pos);
        prev_[pos & kWindowMask] = head_[h];
        head_[h] = static_cast<std::int64_t>(pos);
    }

    // Longest match at `pos` with earlier positions (call before insert(pos)). Length 0 if none.
    // `deferred_len` is the length of a match waiting at pos - 1: if it is already good, a
    // shorter search suffices to see whether pos beats it.
    void find(std::size_t pos, int deferred_len, int& best_len, int& best_dist) const {
        best_len = 0;
        best_dist = 0;
        if (pos + kHashBytes > size_) return;
        const int max_len = static_cast<int>(std::min<std::size_t>(kMaxMatch, size_ - pos));
        const std::uint8_t* cur = data_ + pos;
        std::int64_t cand = head_[hash(pos)];
        const std::int64_t lowest = static_cast<std::int64_t>(pos) - kWindow;
        const int max_chain = deferred_len >= good_ ? std::max(1, max_chain_ / 4) : max_chain_;
        for (int chain = 0; chain < max_chain && cand >= 0 && cand > lowest; ++chain) {
            const std::uint8_t* c = data_ + cand;
            // Cheap rejection: a longer match must agree at the current best length.
            // (best_len < max_len here: the loop stops as soon as a match reaches max_len.)
            if (c[best_len] == cur[best_len] && c[0] == cur[0] && c[1] == cur[1]) {
                // Eight bytes at a time while they agree, then bytewise (endian-neutral).
                int len = 0;
                while (len + 8 <= max_len) {
                    std::uint64_t x, y;
                    std::memcpy(&x, c + len, 8);
                    std::memcpy(&y, cur + len, 8);
                    if (x != y) break;
                    len += 8;
                }
                while (len < max_len && c[len] == cur[len]) ++len;
                if (len > best_len) {
                    best_len = len;
                    best_dist = static_cast<int>(static_cast<std::int64_t>(pos) - cand);
                    if (len >= nice_ || len == max_len) break;
                }
            }
            const std::int64_t next = prev_[static_cast<std::size_t>(cand) & kWindowMask];
            if (next >= cand) break;  // the slot was reused by a newer position: chain ends
            cand = next;
        }
        if (best_len < kMinMatch || (best_len == kMinMatch && best_dist > kTooFar)) best_len = best_dist = 0;
    }

private:
    std::uint32_t hash(std::size_t pos) const {
        const std::uint32_t v = std::uint32_t{data_[pos]} | (std::uint32_t{data_[pos + 1]} << 8) |
                                (std::uint32_t{data_[pos + 2]} << 16) | (std::uint32_t{data_[pos + 3]} << 24);
        return (v * 0x9E3779B1u) >> (32 - kHashBits);
    }
    const std::uint8_t* data_;
    std::size_t size_;
    std::vector<std::int64_t> head_;
    std::vector<std::int64_t> prev_;
    int max_chain_;
    int nice_;
    int good_;
};

// The fast level's LZ77 (DeflateOptions::fast). Candidates at each position: the two latest
// positions with the same hash of the next 4 bytes (a bucket of two per hash, no chains), and
// the position `row_distance` back (the same place in the PNG row above, where a picture of flat
// faces repeats itself); the longest match of at least 4 bytes wins. One step of lazy
// evaluation: a match shorter than kFastLazy is dropped for a literal when the next position
// has a longer one. Inside a match only its first and last kFastInsert positions enter the
// table: they are the ones the next matches usually continue from (a run, a repeated row), and
// long runs of a flat reconstruction would otherwise cost a table store per byte. Writes every
// block, the last one with BFINAL when `last`.
// Measured on the 26 PNGs `ccm run` writes for the 13 photos (tests/bench/png_vs_zlib, in bands
// of 256 KiB): one greedy candidate plus the row gave 1.085x zlib -6's IDAT bytes in all, at
// worst 1.22x (brick's render) and 1.17x (china's overlay); the lazy step 1.054x (worst 1.16x),
// and the second candidate with it 1.042x (worst 1.14x), for about 1.25x the instructions of
// the matcher. Skipping ahead over long literal runs (LZ4's fast mode) gained nothing
// measurable here.
// The table stores positions modulo 2^16 (256 KiB for 2^16 buckets of two): a distance is
// recovered modulo 2^16 too, so an entry older than 64 KiB, or one never written, names some
// other position of the data, which is as good a candidate as any (its bytes are compared). Half
// the memory of 32-bit positions: on board's overlay 1.35x the speed, the table no longer
// crowding the band out of the core's cache (the files change by under 0.1 %).
constexpr int kFastHashBits = 16;
constexpr std::size_t kFastInsert = 8;
constexpr int kFastLazy = 32;

// Four bytes as a little-endian number on every host (one load where the host is little-endian).
inline std::uint32_t load32(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    v = __builtin_bswap32(v);
#endif
    return v;
}
inline std::uint32_t fast_hash(std::uint32_t v) { return (v * 0x9E3779B1u) >> (32 - kFastHashBits); }

// Length of the common prefix of a and b, at most max_len: eight bytes at a time while they
// agree; where they first differ, the lowest set bit of the XOR of the little-endian loads
// names the byte (GCC and Clang), else bytewise. The bytewise tail after an 8-byte mismatch
// was the matcher's most mispredicted branch.
inline int common_length(const std::uint8_t* a, const std::uint8_t* b, int start, int max_len) {
    int n = start;
    while (n + 8 <= max_len) {
        std::uint64_t x, y;
        std::memcpy(&x, a + n, 8);
        std::memcpy(&y, b + n, 8);
        if (x != y) {
#if defined(__GNUC__) && defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
            return n + (__builtin_ctzll(x ^ y) >> 3);
#else
            break;
#endif
        }
        n += 8;
    }
    while (n < max_len && a[n] == b[n]) ++n;
    return n;
}

// The fast level's candidates (see above) and the data they point into.
class FastMatcher {
public:
    FastMatcher(const std::uint8_t* data, std::size_t size, std::size_t row_distance)
        : data_(data), size_(size), row_(row_distance > static_cast<std::size_t>(kWindow) ? 0 : row_distance),
          bucket_(std::size_t{2} << kFastHashBits, 0) {}

    // Enters p, a position inside a match, as the latest of its bucket without pushing the older
    // entry out: the older entries stay positions that were searched, which keeps more
    // different places in the table (1.2 % smaller files than shifting on the 26 PNGs).
    void insert(std::size_t p) {
        if (p + 4 > size_) return;
        bucket_[2 * fast_hash(load32(data_ + p))] = static_cast<std::uint16_t>(p);
    }

    // The longest match at p with its candidates (len 0 if none has 4 bytes), then enters p.
    // First, without branches, which candidates agree with p on 4 bytes, each loaded from at
    // most p bytes back so that the load is always inside the data whatever the distance: at
    // most positions that is none of them, and one well-predicted test settles it (testing the
    // candidates one by one mispredicted about once a position on photos). Only candidates that
    // agree are then checked against the window (a clamped one that agrees by chance fails it).
    void find(std::size_t p, int& len, std::size_t& dist) {
        len = 0;
        dist = 0;
        if (p + 4 > size_) return;
        const std::uint8_t* cur = data_ + p;
        const std::uint32_t v = load32(cur);
        std::uint16_t* slot = bucket_.data() + 2 * fast_hash(v);
        const std::size_t d0 = (p - slot[0]) & 0xFFFFu, d1 = (p - slot[1]) & 0xFFFFu;
        slot[1] = slot[0];
        slot[0] = static_cast<std::uint16_t>(p);
        // From 64 KiB on every distance below 2^16 (row_ too) is inside the data: no clamp.
        const bool far = p >= 0x10000u;
        const bool agree0 = load32(cur - (far ? d0 : std::min(d0, p))) == v;
        const bool agree1 = load32(cur - (far ? d1 : std::min(d1, p))) == v;
        // Without a row candidate (row_ == 0) the load would compare p with itself: `&`, not a
        // branch, keeps it out of the early return.
        const bool agree2 = (row_ != 0) & (load32(cur - (far ? row_ : std::min(row_, p))) == v);
        if (!(agree0 | agree1 | agree2)) return;
        const int max_len = static_cast<int>(std::min<std::size_t>(kMaxMatch, size_ - p));
        if (agree0 && in_window(d0) && d0 <= p) extend(cur, d0, max_len, len, dist);
        if (agree1 && in_window(d1) && d1 <= p) extend(cur, d1, max_len, len, dist);
        if (agree2 && p >= row_) extend(cur, row_, max_len, len, dist);
    }

private:
    static bool in_window(std::size_t d) { return d - 1 < static_cast<std::size_t>(kWindow); }

    // Takes the match at distance d (which agrees on 4 bytes) when it is longer than len (cheap
    // rejection first: it must agree at the current best length).
    static void extend(const std::uint8_t* cur, std::size_t d, int max_len, int& len, std::size_t& dist) {
        if (d == dist || len >= max_len) return;
        const std::uint8_t* c = cur - d;
        if (len != 0 && c[len] != cur[len]) return;
        const int n = common_length(c, cur, 4, max_len);
        if (n > len) {
            len = n;
            dist = d;
        }
    }

    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t row_;
    std::vector<std::uint16_t> bucket_;  // [2h] the latest position with hash h, [2h + 1] the one before
};

void compress_fast(const std::uint8_t* data, std::size_t size, bool last, BitWriter& w, const Codes& fixed,
                   bool dynamic, std::size_t row_distance, SymbolBlock& block) {
    FastMatcher matcher(data, size, row_distance);
    std::size_t block_start = 0, i = 0;
    while (i < size) {
        int len = 0;
        std::size_t dist = 0;
        matcher.find(i, len, dist);
        std::size_t entered = i + 1;  // positions from here on are not in the table yet
        if (len > 0 && len < kFastLazy && i + 1 < size) {
            int next_len = 0;
            std::size_t next_dist = 0;
            matcher.find(i + 1, next_len, next_dist);
            entered = i + 2;
            if (next_len > len) {
                block.literal(data[i]);
                ++i;
                len = next_len;
                dist = next_dist;
            }
        }
        if (len > 0) {
            block.match(len, static_cast<int>(dist));
            const std::size_t end = i + static_cast<std::size_t>(len);
            const std::size_t head_end = std::min(end, i + 1 + kFastInsert);
            for (std::size_t p = entered; p < head_end; ++p) matcher.insert(p);
            for (std::size_t p = std::max(head_end, end - kFastInsert); p < end; ++p) matcher.insert(p);
            i = end;
        } else {
            block.literal(data[i]);
            ++i;
        }
        // Room for the two symbols one step can add.
        if (block.count + 2 > kBlockSymbols) {
            write_block(w, block, data + block_start, i - block_start, false, fixed, dynamic);
            block.clear();
            block_start = i;
        }
    }
    write_block(w, block, data + block_start, size - block_start, last, fixed, dynamic);
}

// Levels 2..9: hash chains with lazy matching (the header of this file). Writes every block, the
// last one with BFINAL when `last`.
void compress_chained(const std::uint8_t* data, std::size_t size, bool last, BitWriter& w, const Codes& fixed,
                      const DeflateOptions& options, SymbolBlock& block) {
    MatchFinder finder(data, size, options);
    const int lazy = std::clamp(options.lazy_length, 0, kMaxMatch);

    std::size_t block_start = 0;
    std::size_t i = 0;
    bool deferred = false;  // a match found at i - 1 waits to see whether i has a longer one
    int prev_len = 0, prev_dist = 0;
    // Emits a match at `at` and inserts the positions it covers from `first_new` on (the ones
    // before were inserted when they were searched).
    auto emit_match = [&](std::size_t at, std::size_t first_new, int len, int dist) {
        block.match(len, static_cast<int>(dist));
        for (std::size_t p = first_new; p < at + static_cast<std::size_t>(len); ++p) finder.insert(p);
    };
    while (i < size) {
        int len = 0, dist = 0;
        finder.find(i, deferred ? prev_len : 0, len, dist);
        finder.insert(i);
        if (deferred) {
            if (len > prev_len) {
                block.literal(data[i - 1]);
                prev_len = len;
                prev_dist = dist;
                ++i;
            } else {
                emit_match(i - 1, i + 1, prev_len, prev_dist);
                i = i - 1 + static_cast<std::size_t>(prev_len);
                deferred = false;
            }
        } else if (len >= kMinMatch) {
            if (len >= lazy || i + 1 >= size) {
                emit_match(i, i + 1, len, dist);
                i += static_cast<std::size_t>(len);
            } else {
                deferred = true;
                prev_len = len;
                prev_dist = dist;
                ++i;
            }
        } else {
            block.literal(data[i]);
            ++i;
        }
        if (block.count >= kBlockSymbols) {
            // The symbols so far stand for data[block_start, covered): a deferred match starts
            // at i - 1 and goes into the next block.
            const std::size_t covered = deferred ? i - 1 : i;
            write_block(w, block, data + block_start, covered - block_start, false, fixed, options.dynamic_huffman);
            block.clear();
            block_start = covered;
        }
    }
    // No match can still be deferred here: one is deferred only with at least two bytes to go,
    // and a match found at the next position covers at least three.
    write_block(w, block, data + block_start, size - block_start, last, fixed, options.dynamic_huffman);
}

}  // namespace

void deflate_piece(const std::uint8_t* data, std::size_t size, bool last, std::vector<std::uint8_t>& out,
                   const DeflateOptions& options) {
    const Codes fixed = fixed_codes();
    BitWriter w(out);
    // A fixed buffer with a count: push_back's capacity check is measurable in this loop. Not
    // zeroed: a piece is only 256 KiB in the PNG encoder's bands, so zeroing 128 KiB each time
    // would show.
    SymbolBlock block(kBlockSymbols + 2);
    if (options.fast)
        compress_fast(data, size, last, w, fixed, options.dynamic_huffman, options.row_distance, block);
    else
        compress_chained(data, size, last, w, fixed, options, block);
    if (!last) {
        // The sync flush: an empty stored block (BFINAL 0, BTYPE 00, then LEN 0 and NLEN
        // 0xFFFF on a byte boundary, RFC 1951 section 3.2.4) ends the piece on a byte boundary.
        w.put(0, 3);
        w.align();
        w.put(0x0000, 16);
        w.put(0xFFFF, 16);
    }
    w.finish();
}

void zlib_compress(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& out,
                   const DeflateOptions& options) {
    // CMF 0x78: deflate with a 32 KiB window; FLG 0x9C: default level, no dictionary, and
    // (CMF * 256 + FLG) % 31 == 0.
    out.push_back(0x78);
    out.push_back(0x9C);
    deflate_piece(data, size, true, out, options);
    const std::uint32_t adler = adler32(data, size);
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(adler >> shift));
}

}  // namespace ccm::detail
