// cli/run_curve.hpp — `ccm run --faces N1,N2,...`: the error curve of one run (nRMS against the
// face count) as CSV and as an SVG plot with a log x axis (docs/error-mesh.md).
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/pipeline.hpp"

#include <string>
#include <utility>
#include <vector>

namespace ccm::cli {

/// One plotted curve: a label and the (faces, nRMS %) points of a run.
struct CurveSeries {
    std::string label;
    std::vector<CurvePoint> points;  ///< only faces (polygons.faces.size()) and nrms are read
};

/// Another method's (faces, nRMS %) points, drawn as markers with a thin dashed line (e.g. the
/// pixel superpixels of docs/data/superpixel_peers.csv).
struct PeerSeries {
    std::string label;
    std::vector<std::pair<double, double>> points;  ///< (faces, nRMS %)
};

/// The series of `csv_text` (the columns image,method,K,count,ms,nrms_gray,nrms_rgb of
/// docs/data/superpixel_peers.csv; other columns ignored) for rows whose image is `image`: one
/// series per method, (count, nrms_gray) points. False when a needed column is missing or a
/// number does not parse.
bool parse_peer_points(const std::string& csv_text, const std::string& image, std::vector<PeerSeries>& out);

/// CSV: objective,target,faces,nrms,nrms_rgb (one row per point, series after series).
std::string curve_csv(const std::vector<CurveSeries>& series);
/// A self-contained SVG line plot: nRMS % against faces, log x axis, one line per series.
std::string curve_svg(const std::vector<CurveSeries>& series, const std::string& title,
                      const std::vector<PeerSeries>& peers = {});

}  // namespace ccm::cli
