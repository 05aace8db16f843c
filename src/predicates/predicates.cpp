// predicates/predicates.cpp — adaptive exact orient2d and incircle (ccm/predicates.hpp).
//
// Written for ccm from J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast
// Robust Geometric Predicates", Discrete & Computational Geometry 18 (1997): §2 (error-free
// transformations Two-Sum and Two-Product with Dekker's splitting, nonoverlapping expansions,
// expansion sum and scale with zero elimination) and §4 (the forward error bounds of the
// floating-point filters, the "A" bounds of the paper).
//
// Scheme, for both predicates:
//   1. evaluate the determinant in doubles, from differences of the inputs, and accept its sign
//      when the magnitude exceeds the paper's a-priori error bound (almost every call);
//   2. otherwise evaluate the whole determinant exactly as a floating-point expansion. The input
//      differences are themselves made exact with Two-Diff, so the result is exact for any finite
//      inputs (barring overflow or underflow of intermediate products: coordinates are pixel
//      positions, far from either). The sign of a nonoverlapping expansion is the sign of its
//      largest-magnitude component, which zero elimination makes the last one.
// The paper's intermediate stages B and C are skipped: they only make step 2 cheaper, and step 2
// is rare and already small on the integer-like inputs where it happens (zero tails vanish).
//
// Requirements: IEEE-754 binary64 with round-to-nearest-even and no extended precision (core.hpp
// refuses -ffast-math). Fused multiply-add contraction, whatever the compiler flags, does not
// break exactness (docs/determinism.md):
//   - Two-Product uses the FMA itself where the target has one (err = fma(a, b, -a·b) is exact),
//     and Dekker's splitting only where it has none (then nothing can be contracted). The rounded
//     product is passed through an optimisation barrier so that clang -ffp-contract=fast, which
//     ignores the no-contraction pragma, cannot fuse it into a later Two-Sum.
//   - The floating-point filters stay valid: contracting a*b + c only removes the rounding of
//     a*b, i.e. sets one of the paper's error terms δ (|δ| <= ε) to 0, and the bounds hold for
//     every choice of those terms.
// Both Two-Product formulations give the same (exact) error term, so every result is the same
// bit for bit with and without FMA.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/predicates.hpp"

#include <cmath>
#include <cstddef>

// The target has a fused multiply-add instruction (then std::fma is one instruction, and the
// compiler may contract; otherwise it cannot).
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA) || defined(__FP_FAST_FMA) || defined(FP_FAST_FMA)
#define CCM_PREDICATES_USE_FMA 1
#else
#define CCM_PREDICATES_USE_FMA 0
#endif

namespace ccm {
namespace {

// ε = 2^-53: half an ulp of 1, the relative rounding error of one operation.
constexpr double kEpsilon = 1.0 / 9007199254740992.0;
// The filter bounds of the paper (§4.3 for orient2d, §4.4 for incircle).
constexpr double kOrientBoundA = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kIncircleBoundA = (10.0 + 96.0 * kEpsilon) * kEpsilon;

// --- error-free transformations (§2.4, §2.5) -----------------------------------------------------
// Each returns the rounded result and stores the exact rounding error in `err`, so that
// result + err equals the exact value.

inline double two_sum(double a, double b, double& err) {
    const double x = a + b;
    const double b_virtual = x - a;
    const double a_virtual = x - b_virtual;
    const double b_round = b - b_virtual;
    const double a_round = a - a_virtual;
    err = a_round + b_round;
    return x;
}

inline double two_diff(double a, double b, double& err) {
    const double x = a - b;
    const double b_virtual = a - x;
    const double a_virtual = x + b_virtual;
    const double b_round = b_virtual - b;
    const double a_round = a - a_virtual;
    err = a_round + b_round;
    return x;
}

#if CCM_PREDICATES_USE_FMA
/// Makes `v` opaque to the optimiser (no code): it must stay the rounded product, not be fused
/// into the sum it feeds.
inline void keep_rounded(double& v) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && defined(__SSE2__)
    __asm__("" : "+x"(v));
#elif defined(__GNUC__) && (defined(__aarch64__) || defined(__arm__))
    __asm__("" : "+w"(v));
#elif defined(__GNUC__)
    __asm__("" : "+m"(v));
#else
    volatile double barrier = v;
    v = barrier;
#endif
}

inline double two_product(double a, double b, double& err) {
    double x = a * b;
    keep_rounded(x);
    err = std::fma(a, b, -x);
    return x;
}
#else
// Dekker's splitter 2^27 + 1: splits a 53-bit significand into two halves of at most 26 bits, so
// their pairwise products are exact.
constexpr double kSplitter = 134217729.0;

inline void split(double a, double& hi, double& lo) {
    const double c = kSplitter * a;
    const double big = c - a;
    hi = c - big;
    lo = a - hi;
}

inline double two_product(double a, double b, double& err) {
    const double x = a * b;
    double a_hi, a_lo, b_hi, b_lo;
    split(a, a_hi, a_lo);
    split(b, b_hi, b_lo);
    const double err1 = x - a_hi * b_hi;
    const double err2 = err1 - a_lo * b_hi;
    const double err3 = err2 - a_hi * b_lo;
    err = a_lo * b_lo - err3;
    return x;
}
#endif

// --- expansions (§2.6–2.8) ------------------------------------------------------------------------
// An expansion is an array of doubles, nonoverlapping, sorted by increasing magnitude, without
// zeros; its value is the exact sum. Buffers are fixed-size arrays on the stack; the capacities
// below are the worst-case lengths of the products built here.

/// h = e + f. Merge both by magnitude, then run a Two-Sum chain (Fast-Expansion-Sum, Theorem 13;
/// Two-Sum in place of Fast-Two-Sum gives the same values). h must not alias e or f. Returns |h|.
std::size_t expansion_sum(const double* e, std::size_t ne, const double* f, std::size_t nf, double* h) {
    if (ne == 0) {
        for (std::size_t i = 0; i < nf; ++i) h[i] = f[i];
        return nf;
    }
    if (nf == 0) {
        for (std::size_t i = 0; i < ne; ++i) h[i] = e[i];
        return ne;
    }
    // Merge into h first (h has room for ne + nf), then sum in place: the chain only ever writes
    // at or below the index it has read.
    std::size_t i = 0, j = 0, k = 0;
    while (i < ne && j < nf) {
        const double ae = e[i] < 0 ? -e[i] : e[i];
        const double af = f[j] < 0 ? -f[j] : f[j];
        h[k++] = (af < ae) ? f[j++] : e[i++];
    }
    while (i < ne) h[k++] = e[i++];
    while (j < nf) h[k++] = f[j++];
    const std::size_t n = k;
    double q = h[0];
    std::size_t out = 0;
    for (std::size_t m = 1; m < n; ++m) {
        double err;
        q = two_sum(q, h[m], err);
        if (err != 0.0) h[out++] = err;
    }
    if (q != 0.0 || out == 0) h[out++] = q;
    if (out == 1 && h[0] == 0.0) return 0;
    return out;
}

/// h = b * e (Scale-Expansion, Theorem 19, with zero elimination). h must not alias e; it needs
/// room for 2 * ne components. Returns |h|.
std::size_t scale_expansion(const double* e, std::size_t ne, double b, double* h) {
    if (ne == 0 || b == 0.0) return 0;
    std::size_t out = 0;
    double err;
    double q = two_product(e[0], b, err);
    if (err != 0.0) h[out++] = err;
    for (std::size_t i = 1; i < ne; ++i) {
        double product_err;
        const double product = two_product(e[i], b, product_err);
        double sum_err;
        const double sum = two_sum(q, product_err, sum_err);
        if (sum_err != 0.0) h[out++] = sum_err;
        q = two_sum(product, sum, err);
        if (err != 0.0) h[out++] = err;
    }
    if (q != 0.0) h[out++] = q;
    return out;
}

/// h = e * f, as the sum of e scaled by each component of f. `scratch` needs room for 2 * ne and
/// `h` and `scratch2` for 2 * ne * nf components. Returns |h|.
std::size_t expansion_product(const double* e, std::size_t ne, const double* f, std::size_t nf, double* h,
                              double* scratch, double* scratch2) {
    std::size_t nh = 0;
    for (std::size_t j = 0; j < nf; ++j) {
        const std::size_t ns = scale_expansion(e, ne, f[j], scratch);
        // Alternate between h and scratch2 so the sum never aliases its inputs.
        const std::size_t n = expansion_sum(h, nh, scratch, ns, scratch2);
        for (std::size_t m = 0; m < n; ++m) h[m] = scratch2[m];
        nh = n;
    }
    return nh;
}

/// The exact value a - b as an expansion of at most two components.
std::size_t exact_diff(double a, double b, double* h) {
    double err;
    const double x = two_diff(a, b, err);
    std::size_t n = 0;
    if (err != 0.0) h[n++] = err;
    if (x != 0.0) h[n++] = x;
    return n;
}

/// The sign of an expansion (of its largest component), as -1, 0 or +1 times that component.
double expansion_sign_value(const double* e, std::size_t n) { return n == 0 ? 0.0 : e[n - 1]; }

/// Negates an expansion in place (still nonoverlapping and sorted).
void negate(double* e, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) e[i] = -e[i];
}

// --- exact evaluations ----------------------------------------------------------------------------

struct Diffs {
    double x[2], y[2];
    std::size_t nx, ny;
};

/// The exact difference vector p − o.
Diffs exact_diffs(Vec2 p, Vec2 o) {
    Diffs d;
    d.nx = exact_diff(p.x, o.x, d.x);
    d.ny = exact_diff(p.y, o.y, d.y);
    return d;
}

/// a·b + c·d (or a·b − c·d when `subtract`) for expansions of at most two components each: at
/// most 2·(2·2·2) = 16 components in h.
std::size_t two_products_exact(const double* a, std::size_t na, const double* b, std::size_t nb, const double* c,
                               std::size_t nc, const double* d, std::size_t nd, bool subtract, double* h) {
    double left[8], right[8], scratch[8], scratch2[8];
    const std::size_t nl = expansion_product(a, na, b, nb, left, scratch, scratch2);
    const std::size_t nr = expansion_product(c, nc, d, nd, right, scratch, scratch2);
    if (subtract) negate(right, nr);
    return expansion_sum(left, nl, right, nr, h);
}

/// p.x·q.y − p.y·q.x for exact difference vectors p, q.
std::size_t cross_exact(const Diffs& p, const Diffs& q, double* h) {
    return two_products_exact(p.x, p.nx, q.y, q.ny, p.y, p.ny, q.x, q.nx, true, h);
}

/// p.x·q.x + p.y·q.y for exact difference vectors p, q.
std::size_t dot_exact(const Diffs& p, const Diffs& q, double* h) {
    return two_products_exact(p.x, p.nx, q.x, q.nx, p.y, p.ny, q.y, q.ny, false, h);
}

/// orient2d = (a−c)×(b−c), with exact differences.
double orient2d_exact(Vec2 a, Vec2 b, Vec2 c) {
    double det[16];
    const std::size_t nd = cross_exact(exact_diffs(a, c), exact_diffs(b, c), det);
    return expansion_sign_value(det, nd);
}

/// dot2d = (a−c)·(b−c), with exact differences.
double dot2d_exact(Vec2 a, Vec2 b, Vec2 c) {
    double det[16];
    const std::size_t nd = dot_exact(exact_diffs(a, c), exact_diffs(b, c), det);
    return expansion_sign_value(det, nd);
}

// Capacities for incircle: a difference has ≤ 2 components, a product of two ≤ 8, a 2×2
// determinant or a lift ≤ 16, lift × determinant ≤ 2·16·16 = 512, the sum of three ≤ 1536.
constexpr std::size_t kDetCap = 16;
constexpr std::size_t kTermCap = 2 * kDetCap * kDetCap;

/// incircle = lift(a−d)·cross(b−d, c−d) + lift(b−d)·cross(c−d, a−d) + lift(c−d)·cross(a−d, b−d).
double incircle_exact(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const Diffs ad = exact_diffs(a, d), bd = exact_diffs(b, d), cd = exact_diffs(c, d);

    const Diffs* const lifted[3] = {&ad, &bd, &cd};
    const Diffs* const first[3] = {&bd, &cd, &ad};
    const Diffs* const second[3] = {&cd, &ad, &bd};

    double total[3 * kTermCap];
    double next[3 * kTermCap];
    std::size_t ntotal = 0;
    for (int k = 0; k < 3; ++k) {
        double lift[kDetCap], det[kDetCap];
        const std::size_t nlift = dot_exact(*lifted[k], *lifted[k], lift);
        const std::size_t ndet = cross_exact(*first[k], *second[k], det);
        double term[kTermCap], scratch[2 * kDetCap], scratch2[kTermCap];
        const std::size_t nterm = expansion_product(lift, nlift, det, ndet, term, scratch, scratch2);
        const std::size_t n = expansion_sum(total, ntotal, term, nterm, next);
        for (std::size_t m = 0; m < n; ++m) total[m] = next[m];
        ntotal = n;
    }
    return expansion_sign_value(total, ntotal);
}

inline double abs_value(double v) { return v < 0 ? -v : v; }

/// Is the sign of the rounded left − right certain (left, right: rounded products of rounded
/// differences)? When the two have opposite signs (or one is zero) the subtraction cannot cancel;
/// otherwise the paper's bound for orient2d (§4.3) decides.
inline bool difference_sign_certain(double left, double right, double det) {
    double magnitude;
    if (left > 0.0) {
        if (right <= 0.0) return true;
        magnitude = left + right;
    } else if (left < 0.0) {
        if (right >= 0.0) return true;
        magnitude = -left - right;
    } else {
        return true;
    }
    const double bound = kOrientBoundA * magnitude;
    return det >= bound || -det >= bound;
}

}  // namespace

double orient2d(Vec2 a, Vec2 b, Vec2 c) noexcept {
    const double det_left = (a.x - c.x) * (b.y - c.y);
    const double det_right = (a.y - c.y) * (b.x - c.x);
    const double det = det_left - det_right;
    if (difference_sign_certain(det_left, det_right, det)) return det;
    return orient2d_exact(a, b, c);
}

double dot2d(Vec2 a, Vec2 b, Vec2 c) noexcept {
    // The same error analysis as orient2d's, with the second product negated.
    const double dot_left = (a.x - c.x) * (b.x - c.x);
    const double dot_right = -((a.y - c.y) * (b.y - c.y));
    const double dot = dot_left - dot_right;
    if (difference_sign_certain(dot_left, dot_right, dot)) return dot;
    return dot2d_exact(a, b, c);
}

double incircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d) noexcept {
    const double adx = a.x - d.x, ady = a.y - d.y;
    const double bdx = b.x - d.x, bdy = b.y - d.y;
    const double cdx = c.x - d.x, cdy = c.y - d.y;

    const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
    const double alift = adx * adx + ady * ady;
    const double cdxady = cdx * ady, adxcdy = adx * cdy;
    const double blift = bdx * bdx + bdy * bdy;
    const double adxbdy = adx * bdy, bdxady = bdx * ady;
    const double clift = cdx * cdx + cdy * cdy;

    const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    const double permanent = (abs_value(bdxcdy) + abs_value(cdxbdy)) * alift +
                             (abs_value(cdxady) + abs_value(adxcdy)) * blift +
                             (abs_value(adxbdy) + abs_value(bdxady)) * clift;
    const double bound = kIncircleBoundA * permanent;
    if (det > bound || -det > bound) return det;
    return incircle_exact(a, b, c, d);
}

}  // namespace ccm
