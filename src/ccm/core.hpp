// ccm/core.hpp — the vocabulary every stage shares: Vec2, π, polygon area and corner angles,
// Status, Limits, PolygonMesh, Pslg, Rgb8 and format_double.
//
// Frame (every stage but `ccm lsd`'s own text output): pixel (x, y) covers [x, x+1) x [y, y+1),
// its centre is (x + 0.5, y + 0.5), y grows downwards. A polygon is "positively oriented" when
// its shoelace area sum (x_i * y_{i+1} - x_{i+1} * y_i) / 2 is > 0 in these coordinates, which
// is orient2d(a, b, c) > 0 for every convex corner (on screen, with y down, that is clockwise).
//
// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#ifdef __FAST_MATH__
#error "ccm needs IEEE-754 arithmetic: do not build it with -ffast-math (exact predicates break)"
#endif
static_assert(std::numeric_limits<double>::is_iec559, "ccm needs IEEE-754 doubles");

namespace ccm {

/// A point or vector in pixel units (see the frame above).
struct Vec2 {
    double x = 0.0;
    double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(Vec2 a, Vec2 b) { return !(a == b); }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

/// π to double precision (one definition for every stage).
inline constexpr double kPi = 3.14159265358979323846;

/// The angle between u and v in radians, in [0, π]: atan2(|u × v|, u · v), which is accurate at
/// every angle (acos of the normalised dot product is not, near 0 and π).
double vector_angle(Vec2 u, Vec2 v);

/// The angle at the corner q of the path p → q → r, in radians, in [0, π].
double corner_angle(Vec2 p, Vec2 q, Vec2 r);

/// Twice the signed area of the polygon pts[0], ..., pts[n-1]: > 0 when positively oriented (see
/// the frame above), 0 for n < 3. The shoelace sum is taken as a fan about pts[0],
/// Σ_i cross(pts[i] - pts[0], pts[i+1] - pts[0]) in this order, which keeps the numbers small
/// and so the rounding small, and gives the same bits wherever it is used.
double twice_signed_area(const Vec2* pts, std::size_t n);
inline double twice_signed_area(const std::vector<Vec2>& pts) { return twice_signed_area(pts.data(), pts.size()); }

/// What went wrong, as a category a program can branch on.
enum class StatusCode : int {
    ok = 0,
    invalid_argument,  ///< the caller broke a documented precondition (NaN, negative size, ...)
    limit_exceeded,    ///< the input is larger than `Limits` allow
    /// A bounded loop stopped early. One policy everywhere: the outputs are filled and valid (every
    /// guarantee holds but the one the stage documents as weakened), so callers may go on; the
    /// pipeline does, and says so in its result (PipelineResult::*_budget_exhausted, the JSON).
    budget_exhausted,
    decode_error,      ///< bytes that are not a readable image / file format
    io_error,          ///< a file could not be opened, read or written
    internal_error,    ///< a validator found a broken invariant: a bug in ccm, please report it
};

/// Name of a code, e.g. "invalid_argument". Never null.
const char* to_string(StatusCode code) noexcept;

/// The result of every fallible library function: a code and a message for a human that names
/// the input and the problem ("camera.png: truncated PNG data"). Empty message when ok.
struct Status {
    StatusCode code = StatusCode::ok;
    std::string message;

    bool ok() const { return code == StatusCode::ok; }
    explicit operator bool() const { return ok(); }

    static Status success() { return {}; }
    static Status error(StatusCode code, std::string message) { return {code, std::move(message)}; }
};

/// What a validator found: the one report shape of every stage's validator (`validate_pslg`,
/// `validate_triangulation`, `validate_convex_mesh`; docs/README.md#validators). A validator only
/// reads a stage's output, never fails, and records every broken guarantee here; the stage's own
/// report type adds one count per kind of problem. `ok()` when no problem was found.
struct ValidationReport {
    /// The first kMaxProblems problems, in words, in the order found.
    std::vector<std::string> problems;
    /// How many problems were found in all (`problems` keeps only the first few).
    std::size_t problem_count = 0;
    static constexpr std::size_t kMaxProblems = 20;

    bool ok() const { return problem_count == 0; }
    /// The first problem found; empty when ok().
    std::string first_problem() const { return problems.empty() ? std::string() : problems.front(); }
    /// Records one problem.
    void add_problem(std::string what) {
        ++problem_count;
        if (problems.size() < kMaxProblems) problems.push_back(std::move(what));
    }
};

/// Bounds on input size that keep time and memory predictable. Every stage that allocates in
/// proportion to its input checks the relevant limit first and returns `limit_exceeded`.
struct Limits {
    std::int64_t max_pixels = std::int64_t{1} << 28;  ///< width * height
    std::int32_t max_dimension = 1 << 17;             ///< width and height each
    std::int64_t max_segments = std::int64_t{1} << 21;
};

/// Index value meaning "none" (no neighbour, no face, ...).
inline constexpr std::uint32_t kNoIndex = 0xFFFFFFFFu;

/// A planar mesh of simple polygons (the CCM's convex faces, or any superpixel mesh read from
/// OFF). Faces are lists of vertex indices, positively oriented (see the frame above), without
/// repeating the first vertex. `constrained_edges` optionally lists vertex pairs (a < b) of edges
/// that lie on image structure (graph G); renderers draw them in a second colour.
struct PolygonMesh {
    std::vector<Vec2> vertices;
    std::vector<std::vector<std::uint32_t>> faces;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> constrained_edges;
};

/// A planar straight-line graph: vertices, segments between them (index pairs), and hole seeds
/// (points inside regions to leave untriangulated; empty for the pipeline). Input to the
/// triangulator, output of the segment-refinement stage (pslg.hpp). Need not be clean for
/// `triangulate` (duplicates, crossings and overlaps are resolved and counted there).
struct Pslg {
    std::vector<Vec2> vertices;
    std::vector<std::array<std::uint32_t, 2>> segments;
    std::vector<Vec2> holes;
};

/// An RGB colour for drawings.
struct Rgb8 {
    std::uint8_t r = 0, g = 0, b = 0;
};

/// Shortest round-trip decimal form of `v` ("0.1", "1e+300", "-0"), locale-independent.
/// NaN → "nan", infinities → "inf" / "-inf" (callers writing JSON use JsonWriter instead).
std::string format_double(double v);

}  // namespace ccm
