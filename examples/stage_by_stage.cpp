// examples/stage_by_stage.cpp — the pipeline one stage at a time, the way run_pipeline composes
// it, with a picture of each stage: what each function takes and gives, and where the frames
// change. Writes OUT_DIR/1-segments.svg, 2-graph.svg, 3-triangles.svg, 4-faces.svg and prints
// the counts.
//
//   example_stage_by_stage examples/data/camera.png /tmp/stages
//
// SPDX-License-Identifier: MIT
#include "ccm/colors.hpp"
#include "ccm/coverage.hpp"
#include "ccm/io.hpp"
#include "ccm/lsd.hpp"
#include "ccm/merge.hpp"
#include "ccm/pslg.hpp"
#include "ccm/render.hpp"
#include "ccm/triangulation.hpp"

#include <cstdio>
#include <string>

namespace {

// Draws line pieces over a white page of the image's size.
std::string lines_svg(int width, int height, const std::vector<std::pair<ccm::Vec2, ccm::Vec2>>& lines) {
    ccm::SvgWriter svg(width, height);
    svg.polygon({{0, 0}, {double(width), 0}, {double(width), double(height)}, {0, double(height)}},
                {255, 255, 255});
    for (const auto& l : lines) svg.line(l.first, l.second, {200, 30, 30}, 1.0);
    return svg.finish();
}

int fail(const ccm::Status& s) {
    std::fprintf(stderr, "%s\n", s.message.c_str());
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s IMAGE OUT_DIR (the directory must exist)\n", argv[0]);
        return 2;
    }
    const std::string dir = argv[2];
    ccm::Image photo, gray;
    ccm::Status s = ccm::load_image(argv[1], photo);
    if (s.ok()) s = ccm::to_gray(photo.view(), gray);
    if (!s.ok()) return fail(s);
    const int w = gray.width, h = gray.height;

    // 1. LSD. Its output keeps LSD 1.6's frame (origin at the centre of pixel (0, 0)).
    std::vector<ccm::Segment> segments;
    if (!(s = ccm::detect_segments(gray.view(), ccm::LsdOptions{}, segments)).ok()) return fail(s);
    std::vector<std::pair<ccm::Vec2, ccm::Vec2>> lines;
    for (const ccm::Segment& g : segments)
        lines.push_back({{g.a.x + 0.5, g.a.y + 0.5}, {g.b.x + 0.5, g.b.y + 0.5}});
    if (!(s = ccm::write_file(dir + "/1-segments.svg", lines_svg(w, h, lines))).ok()) return fail(s);

    // 2. Segment refinement (Alg. 3): shifts into the pixel-corner frame, adds the border, joins,
    //    extends and splits until the graph is planar with no angle below 30 degrees.
    ccm::Pslg graph;
    ccm::PslgReport graph_report;
    if (!(s = ccm::build_pslg(segments, w, h, ccm::PslgOptions{}, graph, graph_report)).ok()) return fail(s);
    lines.clear();
    for (const auto& e : graph.segments) lines.push_back({graph.vertices[e[0]], graph.vertices[e[1]]});
    if (!(s = ccm::write_file(dir + "/2-graph.svg", lines_svg(w, h, lines))).ok()) return fail(s);

    // 3. Constrained Delaunay triangulation, then refinement to a 20 degree minimum angle.
    ccm::TriMesh triangles;
    ccm::TriangulateReport tri_report;
    ccm::RefineReport refine_report;
    if (!(s = ccm::triangulate(graph, ccm::TriangulateOptions{}, triangles, tri_report)).ok()) return fail(s);
    s = ccm::refine_delaunay(ccm::RefineOptions{}, triangles, refine_report);
    if (!s.ok() && s.code != ccm::StatusCode::budget_exhausted) return fail(s);  // still valid then
    lines.clear();
    for (const auto& t : triangles.triangles)
        for (int i = 0; i < 3; ++i)
            if (t[i] < t[(i + 1) % 3])  // each interior edge once (boundary ones drawn twice: fine)
                lines.push_back({triangles.vertices[t[i]], triangles.vertices[t[(i + 1) % 3]]});
    if (!(s = ccm::write_file(dir + "/3-triangles.svg", lines_svg(w, h, lines))).ok()) return fail(s);

    // 4. Convex merging (Alg. 4), then exact coverage and least-squares colours.
    ccm::PolygonMesh faces;
    ccm::MergeReport merge_report;
    ccm::Coverage coverage;
    ccm::ColorFit fit;
    if (!(s = ccm::merge_convex(triangles, ccm::MergeOptions{}, faces, merge_report)).ok()) return fail(s);
    if (!(s = ccm::compute_coverage(faces, w, h, ccm::CoverageOptions{}, coverage)).ok()) return fail(s);
    if (!(s = ccm::fit_colors(coverage, gray.view(), ccm::FitOptions{}, fit)).ok()) return fail(s);
    std::string svg;
    ccm::SvgOptions svg_options;
    svg_options.stroke_width_px = 0.5;
    if (!(s = ccm::render_svg(faces, w, h, fit.colors, fit.channels, svg_options, svg)).ok()) return fail(s);
    if (!(s = ccm::write_file(dir + "/4-faces.svg", svg)).ok()) return fail(s);

    std::printf("%zu segments -> graph of %zu edges -> %zu triangles -> %zu convex faces, nRMS %.3f %%\n",
                segments.size(), graph.segments.size(), triangles.triangles.size(), faces.faces.size(),
                fit.nrms);
    return 0;
}
