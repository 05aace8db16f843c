// lsd/lsd_nfa.cpp — validation of LSD's candidates (IPOL 2012 LSD paper §2.6 "NFA", §5
// "Rectangle validation", §5.1 "NFA optimisation"; docs/lsd.md#nfa-and-log-gamma).
//
// NFA(r) = NT * B(n, k, p), with B the binomial tail: the expected number of rectangles at least
// as well aligned as r in an image of independent uniform angles. We return -log10 NFA.
//
// Speed: lnΓ is evaluated only at integers here, so values are memoised in a table owned by the
// workspace (filled lazily: most n never occur); the tail sum stops as soon as a geometric bound
// on the remaining terms is below 10 % of the result, as the reference does.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "lsd/lsd_internal.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <utility>

namespace ccm::lsd {

double log_gamma(double x) {
    if (x > 15.0) {
        // Windschitl's approximation, accurate to double precision in this range.
        return 0.918938533204673 + (x - 0.5) * std::log(x) - x +
               0.5 * x * std::log(x * std::sinh(1.0 / x) + 1.0 / (810.0 * std::pow(x, 6.0)));
    }
    // Lanczos' approximation with LSD 1.6's coefficients (docs/lsd.md#nfa-and-log-gamma).
    static constexpr double kQ[7] = {75122.6331530, 80916.6278952, 36308.2951477, 8687.24529705,
                                     1168.92649479, 83.8676043424, 2.50662827511};
    double a = (x + 0.5) * std::log(x + 5.5) - (x + 5.5);
    double b = 0.0;
    for (int n = 0; n < 7; ++n) {
        a -= std::log(x + n);
        b += kQ[n] * std::pow(x, static_cast<double>(n));
    }
    return a + std::log(b);
}

namespace {

double log_gamma_int(int i, std::vector<double>& table) {
    const std::size_t u = static_cast<std::size_t>(i);
    if (u >= table.size())
        table.resize(std::max<std::size_t>(u + 1, 2 * table.size()),
                     std::numeric_limits<double>::quiet_NaN());
    double& v = table[u];
    if (std::isnan(v)) v = log_gamma(static_cast<double>(i));
    return v;
}

}  // namespace

double log_nfa(int n, int k, double p, double log_nt, std::vector<double>& table) {
    if (n == 0 || k == 0) return -log_nt;
    if (n == k) return -log_nt - static_cast<double>(n) * std::log10(p);

    const double p_term = p / (1.0 - p);
    // First term of the tail, C(n, k) p^k (1 - p)^(n - k), in logarithms.
    const double log1term = log_gamma_int(n + 1, table) - log_gamma_int(k + 1, table) -
                            log_gamma_int(n - k + 1, table) + k * std::log(p) +
                            (n - k) * std::log(1.0 - p);
    double term = std::exp(log1term);
    // Underflow: the tail is too small for doubles; its first term then dominates it when k is
    // above the mean, and the NFA is huge (tail near 1) otherwise.
    if (term <= 100.0 * DBL_EPSILON * DBL_MIN) {
        if (k > n * p) return -log1term / kLn10 - log_nt;
        return -log_nt;
    }
    double bin_tail = term;
    const double tolerance = 0.1;
    for (int i = k + 1; i <= n; ++i) {
        // term_i / term_{i-1} = (n - i + 1) / i * p / (1 - p).
        const double bin_term = static_cast<double>(n - i + 1) / static_cast<double>(i);
        const double mult_term = bin_term * p_term;
        term *= mult_term;
        bin_tail += term;
        if (bin_term < 1.0) {
            // From here the ratios only decrease, so the rest is below a geometric series of
            // ratio mult_term: sum_{j>=1} term * mult_term^j, cut at the last term.
            const double err = term * ((1.0 - std::pow(mult_term, static_cast<double>(n - i + 1))) /
                                           (1.0 - mult_term) -
                                       1.0);
            if (err < tolerance * std::fabs(-std::log10(bin_tail) - log_nt) * bin_tail) break;
        }
    }
    return -std::log10(bin_tail) - log_nt;
}

namespace {

constexpr int kMaxLevels = 8;

// The span [ylo, yhi] of the rectangle (corners cxs, cys) on column xd; false if the column
// misses it.
inline bool rect_column_span(const double* cxs, const double* cys, double xd, double& ylo, double& yhi) {
    ylo = std::numeric_limits<double>::infinity();
    yhi = -ylo;
    for (int e = 0; e < 4; ++e) {
        const int e2 = (e + 1) & 3;
        // Each edge is interpolated from its left end: on the short sides, where the
        // region's extreme pixels lie exactly on the boundary, the rounding then decides as
        // LSD 1.6's does in more cases (measured on the reference photos).
        double px = cxs[e], py = cys[e], qx = cxs[e2], qy = cys[e2];
        if (px > qx) {
            std::swap(px, qx);
            std::swap(py, qy);
        }
        if (xd < px || xd > qx) continue;
        if (px == qx) {
            ylo = std::min(ylo, std::min(py, qy));
            yhi = std::max(yhi, std::max(py, qy));
        } else {
            const double y = py + (xd - px) * (qy - py) / (qx - px);
            ylo = std::min(ylo, y);
            yhi = std::max(yhi, y);
        }
    }
    return ylo <= yhi;
}

// Number n of the rectangle's pixels inside the image, and k[j] of them aligned with the
// rectangle at precision prec[j], for m <= kMaxLevels precisions at once: the stages of the
// improvement that only change the precision share one pass over the pixels.
int rect_count(const Field& f, const Rect& r, const double* prec, int m, int* k) {
    // The pixels counted are the integer points of the closed rectangle (centre line ± width/2)
    // that lie in the image, visited column by column.
    const double hw = r.width / 2.0;
    const double cxs[4] = {r.x1 - r.dy * hw, r.x2 - r.dy * hw, r.x2 + r.dy * hw, r.x1 + r.dy * hw};
    const double cys[4] = {r.y1 + r.dx * hw, r.y2 + r.dx * hw, r.y2 - r.dx * hw, r.y1 - r.dx * hw};
    double xmin = cxs[0], xmax = cxs[0];
    for (int i = 1; i < 4; ++i) {
        xmin = std::min(xmin, cxs[i]);
        xmax = std::max(xmax, cxs[i]);
    }
    const double x_lo = std::max(std::ceil(xmin), 0.0);
    const double x_hi = std::min(std::floor(xmax), static_cast<double>(f.width - 1));
    // Aligned: |angle - theta| <= prec, as a dot product with (dx, dy) = (cos, sin) theta; an
    // undefined direction (0, 0) never passes since cos(prec) > 0. Precisions of pi/2 or more
    // (angle_tolerance_deg >= 90) use LSD's angle test instead.
    double cos_prec[kMaxLevels];
    bool dot_test[kMaxLevels];
    bool all_dot = true;
    for (int j = 0; j < m; ++j) {
        cos_prec[j] = std::cos(prec[j]);
        dot_test[j] = prec[j] <= kDotTestMaxTol;
        all_dot = all_dot && dot_test[j];
        k[j] = 0;
    }
    int n = 0;
    const double y_limit = static_cast<double>(f.height - 1);
    for (double xd = x_lo; xd <= x_hi; xd += 1.0) {
        double ylo, yhi;
        if (!rect_column_span(cxs, cys, xd, ylo, yhi)) continue;
        const double y0 = std::max(std::ceil(ylo), 0.0);
        const double y1 = std::min(std::floor(yhi), y_limit);
        if (y0 > y1) continue;
        const std::size_t x = static_cast<std::size_t>(xd);
        const int ya = static_cast<int>(y0), yb = static_cast<int>(y1);
        n += yb - ya + 1;
        if (m == 1 && all_dot) {
            int kk = 0;
            for (int y = ya; y <= yb; ++y) {
                const Dir d = f.dir_without_marks(x, static_cast<std::size_t>(y));
                kk += (d.c * r.dx + d.s * r.dy >= cos_prec[0]) ? 1 : 0;
            }
            k[0] += kk;
        } else {
            for (int y = ya; y <= yb; ++y) {
                const Dir d = f.dir_without_marks(x, static_cast<std::size_t>(y));
                const double dot = d.c * r.dx + d.s * r.dy;
                for (int j = 0; j < m; ++j) {
                    if (dot_test[j])
                        k[j] += dot >= cos_prec[j] ? 1 : 0;
                    else
                        k[j] += is_aligned(dir_angle(d), r.theta, prec[j]) ? 1 : 0;
                }
            }
        }
    }
    return n;
}

// Stages 1 and 5 of the improvement: five halvings of p from `rec`, keeping the best.
void try_finer_precisions(const Field& f, Rect& rec, double& best, double log_nt,
                          std::vector<double>& table) {
    Rect levels[5];
    double precs[5];
    Rect r = rec;
    for (int i = 0; i < 5; ++i) {
        r.p /= 2.0;
        r.prec = r.p * kPi;
        levels[i] = r;
        precs[i] = r.prec;
    }
    int k[5];
    const int n = rect_count(f, rec, precs, 5, k);
    for (int i = 0; i < 5; ++i) {
        const double v = log_nfa(n, k[i], levels[i].p, log_nt, table);
        if (v > best) {
            best = v;
            rec = levels[i];
        }
    }
}

// Improvement steps 2-4 of the paper: five times, the rectangle gets kNarrowStep thinner while
// that leaves it at least half a pixel wide, and the best rectangle seen is kept. side = 0 keeps the
// centre line (both long sides move in), +1 / -1 moves only one long side in, by shifting the
// centre line half a step across.
constexpr double kNarrowStep = 0.5;

void try_narrower(const Field& f, Rect& rec, double& best, int side, double log_nt,
                  std::vector<double>& table) {
    Rect r = rec;
    for (int i = 0; i < 5; ++i) {
        if (r.width - kNarrowStep < 0.5) continue;
        if (side != 0) {
            const double sx = -r.dy * (kNarrowStep / 2.0), sy = r.dx * (kNarrowStep / 2.0);
            if (side > 0) {
                r.x1 += sx;
                r.y1 += sy;
                r.x2 += sx;
                r.y2 += sy;
            } else {
                r.x1 -= sx;
                r.y1 -= sy;
                r.x2 -= sx;
                r.y2 -= sy;
            }
        }
        r.width -= kNarrowStep;
        const double v = rect_log_nfa(f, r, log_nt, table);
        if (v > best) {
            best = v;
            rec = r;
        }
    }
}

}  // namespace

double rect_log_nfa(const Field& f, const Rect& r, double log_nt, std::vector<double>& table) {
    int k = 0;
    const int n = rect_count(f, r, &r.prec, 1, &k);
    return log_nfa(n, k, r.p, log_nt, table);
}

double rect_improve(const Field& f, Rect& rec, double log_nt, double log_eps,
                    std::vector<double>& table) {
    double best = rect_log_nfa(f, rec, log_nt, table);
    if (best > log_eps) return best;

    // 1. Finer precisions.
    try_finer_precisions(f, rec, best, log_nt, table);
    if (best > log_eps) return best;

    // 2. Thinner rectangle; 3. one long side moved inwards; 4. the other long side.
    try_narrower(f, rec, best, 0, log_nt, table);
    if (best > log_eps) return best;
    try_narrower(f, rec, best, +1, log_nt, table);
    if (best > log_eps) return best;
    try_narrower(f, rec, best, -1, log_nt, table);
    if (best > log_eps) return best;

    // 5. Even finer precisions.
    try_finer_precisions(f, rec, best, log_nt, table);
    return best;
}

}  // namespace ccm::lsd
