// tests/support/rng.hpp — the one seeded random generator of the tests and benchmarks:
// SplitMix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014)
// with the small helpers the test files used to define each on their own. No <random>
// distributions: they give different numbers on different standard libraries, these do not.
// Every helper keeps the exact formula of the file it came from, so the property tests draw the
// same inputs as before for the same seeds. Header-only (the benchmarks link only the library).
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"

#include <cmath>
#include <cstdint>

namespace ccm::testing {

/// SplitMix64: a 64-bit state advanced by the golden-ratio increment, output mixed by two
/// multiply-xorshift rounds. `SplitMix64 rng{42}` and `SplitMix64 rng(42)` both seed it.
struct SplitMix64 {
    std::uint64_t state = 0;

    constexpr SplitMix64() = default;
    constexpr explicit SplitMix64(std::uint64_t seed) : state(seed) {}

    /// The next 64 random bits.
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    /// Uniform in [0, 1): the top 53 bits of next() over 2^53.
    double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
    /// The same number as uniform() (the name some tests use).
    double unit() { return uniform(); }
    /// lo + (hi - lo) * uniform(): uniform in [lo, hi) (up to rounding).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// The same number as uniform(lo, hi) (the name some tests use).
    double range(double lo, double hi) { return uniform(lo, hi); }

    /// next() % n as unsigned 32 bits, in [0, n) (n > 0; slightly biased, as before).
    std::uint32_t below(std::uint32_t n) { return static_cast<std::uint32_t>(next() % n); }
    /// next() % n as a signed int, in [0, n) (n > 0): the same value as below(n), but an int,
    /// so that `below_int(7) - 3` is -3..3 rather than a wrapped unsigned number.
    int below_int(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }

    /// A standard normal number by Box–Muller from two uniform() draws (1 - u1 keeps log finite).
    double gaussian() {
        const double u1 = 1.0 - uniform();
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * ccm::kPi * u2);
    }
};

}  // namespace ccm::testing
