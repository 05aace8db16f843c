// ccm/pslg.hpp — segment refinement: from LSD segments to a planar straight-line graph G with no
// small angles (CCM paper, Forsythe–Kurlin–Fitzgibbon, ISVC 2016 / JEI 2017, Algorithm 3; the
// rules of docs/pslg.md#what-the-paper-says, redesigned so that every guarantee below holds).
//
// The method (details in src/pslg/pslg.cpp): the border rectangle is G's first four edges.
// Segments are inserted one by one, longest first (index tie-break). Before a segment S goes in,
// its ends are joined to G: extended along S to the nearest edge it almost meets (T-junction),
// or, with a dangling end of G, both moved along their lines to the lines' intersection
// (L-junction), or snapped onto a nearby vertex; and dangling ends of G that almost meet S are
// extended onto S (T-junctions the other way round). S then splits every edge it crosses at an
// angle >= phi. Every part of S that would come closer than the cut distance r (< epsilon) to G
// in any other way — a crossing at an angle below phi, a near-parallel neighbour, the border, a
// vertex — is left out: that part is covered by G within r. The rest of epsilon (epsilon - r)
// pays for the only other departures from S: turning S onto a snapped vertex, widening a grazing
// cut, dropping a leftover piece too short to keep. G only ever grows (edges are split or
// extended along their own line, never shortened or removed), so once a point of an input segment
// is within epsilon of G it stays so. That is the coverage proof; the angle and planarity
// guarantees hold because every new edge is checked, by exact orient2d, against everything near
// it, and every junction keeps a clearance delta from other features (robust to the rounding of
// constructed points).
//
// Frames: `build_pslg(const std::vector<Segment>&, ...)` takes LSD 1.6 output (origin at the
// centre of pixel (0,0)) and adds 0.5 to every coordinate, into ccm's pixel-corner frame
// (core.hpp). `build_pslg_corner_frame` takes segments already in the corner frame. Output is in
// the corner frame, inside [0,W] x [0,H].
//
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"
#include "ccm/lsd.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ccm {

/// Tolerances of segment refinement. All distances in pixels, angles in degrees.
struct PslgOptions {
    /// epsilon, the paper's Min Distance: the largest gap closed by an extension, and the bound
    /// on the distance from any input point to G. Must be > 0.
    double min_distance_px = 3.0;
    /// phi: no two edges of G meeting at a vertex make an angle below this (border included).
    /// Must be in (0, 90].
    double min_graph_angle_deg = 30.0;
    /// r = cut_fraction * epsilon: a part of a segment closer than r to G (other than at a
    /// clean crossing or junction) is left out. In (0, 1). The gap epsilon - r is what lets a
    /// short leftover piece be dropped (<= 2(epsilon - r) between two cuts, <= epsilon - r at a
    /// free end) and a grazing cut be widened without breaking coverage. 0.65 is set on the 13
    /// photos of tests/bench/bench_pipeline.cpp, on their reference gray images: final faces
    /// within ±15 % of the CCM authors' program and nRMS no worse on every one. Larger values
    /// leave more of G out where segments crowd: board, a circuit board, ends with 1366 faces
    /// and 16.83 % at 0.7, above the authors' 16.69 (0.9 gives 2-7 % fewer faces on most).
    double cut_fraction = 0.65;
    /// delta: the clearance kept between a vertex and any edge not incident to it (at least
    /// delta * sin(phi), usually delta: a junction is kept >= delta / sin(angle) from the ends of
    /// the edge it is on), and between junctions on one edge; closer features are joined or cut
    /// instead. Keeps vertices from crowding (tiny triangles downstream): 1.0 gave 1-3% fewer
    /// final faces than 0.5 on the reference images at the same nRMS. Must be in (0, r].
    double vertex_clearance_px = 1.0;
    /// Input segments shorter than this (after clipping to the image) are ignored: they are not
    /// inserted and coverage is not promised for them. 0 keeps all (coverage for every segment).
    double min_segment_length_px = 0.0;
    /// Fill PslgReport::max_distance_px (adds 1.5-3x the build time: 1 ms on camera, 40 ms on
    /// aloe.jpg; the pipeline turns it off, PipelineOptions::pslg).
    bool report_distances = true;
    /// Work budget, in neighbour-grid entries scanned (PslgReport::work): 0 = automatic,
    /// 256 x (segments + 64). Real LSD output needs 15-30 per segment; 200 lines through one
    /// point need about 270 each; a soup of long crossing segments can need thousands (each one
    /// meets hundreds of edges), and the budget bounds the time it takes. When it runs out, the
    /// remaining (shortest) segments are skipped, the graph is still valid, and build_pslg
    /// returns budget_exhausted.
    std::uint64_t max_work = 0;
    /// Input size bounds (max_segments is checked).
    Limits limits{};
};

/// What segment refinement did (filled by build_pslg) and what a validation found (filled by
/// validate_pslg: the counts below and ValidationReport's problems). One type so that a test can
/// compare them side by side; a report of build_pslg alone has no problems, so it is ok().
struct PslgReport : ValidationReport {
    // --- build counts
    std::size_t input_segments = 0;       ///< segments given
    std::size_t ignored_segments = 0;     ///< zero-length, outside the image, or shorter than the option
    std::size_t t_junctions = 0;          ///< segment ends extended or cut onto an edge (incl. the border)
    std::size_t reverse_t_junctions = 0;  ///< dangling ends of G extended onto a later segment
    std::size_t l_junctions = 0;          ///< two near-meeting ends moved to their lines' intersection
    std::size_t vertex_joins = 0;         ///< segment ends snapped onto an existing vertex
    std::size_t crossings_split = 0;      ///< crossings at an angle >= phi, made a vertex of degree 4
    std::size_t crossings_cut = 0;        ///< crossings not split (angle < phi or too near a vertex)
    std::size_t segments_dropped = 0;     ///< segments left out entirely (covered by G within r)
    std::size_t segments_shortened = 0;   ///< segments of which some part was left out
    std::size_t pieces_dropped = 0;       ///< leftover pieces short enough to drop within epsilon
    std::uint64_t work = 0;               ///< neighbour-grid entries scanned (see max_work)
    std::size_t segments_skipped = 0;     ///< not inserted because the work budget ran out
    /// For each input segment, the largest distance from a point of it (clipped to the image) to
    /// an edge of G (within 1e-7 px; values above epsilon + 1 are reported as epsilon + 1); -1 for
    /// an ignored segment. Empty when not computed.
    std::vector<double> max_distance_px;

    // --- validation (validate_pslg); every count above 0 comes with its problems
    std::size_t crossing_edges = 0;       ///< pairs of edges meeting other than at a shared endpoint
    std::size_t vertices_on_edges = 0;    ///< vertices in the relative interior of another edge
    std::size_t duplicate_vertices = 0;   ///< vertex pairs with equal coordinates
    std::size_t bad_edges = 0;            ///< zero-length, duplicate, or with a bad index
    std::size_t small_angles = 0;         ///< consecutive edge pairs at a vertex below phi
    std::size_t outside_vertices = 0;     ///< vertices outside [0,W] x [0,H] or not finite
    std::size_t border_gaps = 0;          ///< missing corners / border pieces between border vertices
    std::size_t uncovered_segments = 0;   ///< input segments with a point farther than epsilon from G
    std::size_t isolated_vertices = 0;    ///< vertices without an edge (allowed, reported)
    double min_angle_deg = 360.0;         ///< smallest angle between consecutive edges at a vertex
    double worst_distance_px = 0.0;       ///< max of max_distance_px
};

/// A segment as two endpoints in the pixel-corner frame.
using SegmentEnds = std::array<Vec2, 2>;

/// Build G from LSD segments (LSD frame; shifted by +0.5 here, see above) in a width x height
/// image. On success `graph` holds G: vertices inside [0,W] x [0,H] (the four corners among them),
/// segments as index pairs (a < b), no holes; `report` holds the counts and, if asked, the
/// distances. Guarantees (checked by validate_pslg): planar (no two edges meet except at a shared
/// endpoint, no vertex inside another edge, no duplicate vertex, no zero-length edge — decided
/// by exact orient2d); every angle between edges at a vertex >= phi; the border is the chain of
/// edges through every vertex on it; every point of every input segment that is not ignored lies
/// within epsilon of an edge. Deterministic. O((k + m) log(k + m)) expected for k segments with m
/// junctions of bounded local density (a uniform grid answers all neighbour queries).
/// Errors (graph empty, report empty but for input_segments): invalid_argument for width or
/// height <= 0, bad options, or a non-finite endpoint ("segment 17 has a non-finite endpoint");
/// limit_exceeded for more than limits.max_segments segments or a dimension above
/// limits.max_dimension. budget_exhausted when options.max_work ran out: `graph` and `report`
/// are filled and every guarantee holds except coverage of the report.segments_skipped
/// segments that were not inserted.
Status build_pslg(const std::vector<Segment>& segments, int width, int height, const PslgOptions& options,
                  Pslg& graph, PslgReport& report);

/// The same for segments already in the pixel-corner frame (no shift).
Status build_pslg_corner_frame(const std::vector<SegmentEnds>& segments, int width, int height,
                               const PslgOptions& options, Pslg& graph, PslgReport& report);

/// Check every guarantee of build_pslg on `graph` against `segments` (LSD frame, shifted by
/// +0.5 as in build_pslg). Topological checks use exact orient2d; angle and distance checks use
/// doubles with a tolerance of 1e-9 rad and 1e-6 px. Coverage is decided exactly (up to that
/// tolerance) from the union of within-epsilon intervals; max_distance_px is as in build_pslg
/// when options.report_distances, else epsilon for a covered segment and epsilon + 1 for an
/// uncovered one. Never fails: problems are counted in the returned report, the first few
/// described in `problems` (isolated vertices are counted, not problems).
PslgReport validate_pslg(const Pslg& graph, int width, int height, const PslgOptions& options,
                         const std::vector<Segment>& segments);

/// The same with segments in the pixel-corner frame.
PslgReport validate_pslg_corner_frame(const Pslg& graph, int width, int height, const PslgOptions& options,
                                      const std::vector<SegmentEnds>& segments);

}  // namespace ccm
