// tests/test_ccm_properties.cpp — the guarantees of the whole CCM, stage after stage, on
// thousands of seeded random segment soups: G validates (planar, angles >= phi, segments within
// epsilon), the refined CDT validates, the merged mesh is strictly convex with every angle >= the
// bound and covers G, the exact coverage tiles the image (each pixel's areas sum to 1, the face
// areas to W·H), and an image made from the mesh itself is reconstructed exactly.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/colors.hpp"
#include "ccm/coverage.hpp"
#include "ccm/merge.hpp"
#include "ccm/pslg.hpp"
#include "ccm/triangulation.hpp"
#include "support/coverage_image.hpp"
#include "support/polygon_meshes.hpp"

#include <cmath>
#include <vector>

namespace {

using ccm::testing::SplitMix64;

// Random segments in a w x h image, mixing the cases Alg. 3 has rules for: free segments,
// near-misses of a previous segment (T and L candidates), crossings at any angle, near-parallel
// neighbours, segments touching or leaving the border, and endpoints on the integer grid (where
// exact degeneracies are frequent).
std::vector<ccm::SegmentEnds> random_soup(SplitMix64& rng, double w, double h) {
    std::vector<ccm::SegmentEnds> soup;
    const std::uint32_t n = rng.below(26);
    for (std::uint32_t i = 0; i < n; ++i) {
        ccm::Vec2 a{rng.uniform(-2, w + 2), rng.uniform(-2, h + 2)};
        ccm::Vec2 b{rng.uniform(-2, w + 2), rng.uniform(-2, h + 2)};
        switch (rng.below(5)) {
            case 0:  // integer grid points: collinear and coincident ends happen
                a = {std::floor(a.x), std::floor(a.y)};
                b = {std::floor(b.x), std::floor(b.y)};
                break;
            case 1:  // an end just short of, or just past, an earlier segment
                if (!soup.empty()) {
                    const ccm::SegmentEnds& s = soup[rng.below(static_cast<std::uint32_t>(soup.size()))];
                    const double t = rng.uniform();
                    const ccm::Vec2 p = s[0] + t * (s[1] - s[0]);
                    b = {p.x + rng.uniform(-3.5, 3.5), p.y + rng.uniform(-3.5, 3.5)};
                }
                break;
            case 2:  // nearly parallel to an earlier segment, a pixel or two away
                if (!soup.empty()) {
                    const ccm::SegmentEnds& s = soup[rng.below(static_cast<std::uint32_t>(soup.size()))];
                    const ccm::Vec2 off{rng.uniform(-2, 2), rng.uniform(-2, 2)};
                    a = s[0] + off;
                    b = s[1] + ccm::Vec2{off.x + rng.uniform(-1, 1), off.y + rng.uniform(-1, 1)};
                }
                break;
            default:
                break;
        }
        soup.push_back({a, b});
    }
    return soup;
}

}  // namespace

TEST_CASE("ccm: every stage's guarantees on 2,000 random segment soups", "[ccm]") {
    constexpr double kBound = 20.0;
    std::size_t checked_angles = 0, faces_total = 0;
    for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
        SplitMix64 rng(seed * 7919);
        const int w = 4 + static_cast<int>(rng.below(60)), h = 4 + static_cast<int>(rng.below(60));
        const std::vector<ccm::SegmentEnds> soup = random_soup(rng, w, h);
        INFO("seed " << seed << ", " << w << "x" << h << ", " << soup.size() << " segments");

        ccm::PslgOptions graph_options;
        ccm::Pslg graph;
        ccm::PslgReport graph_report;
        REQUIRE(ccm::build_pslg_corner_frame(soup, w, h, graph_options, graph, graph_report).ok());
        const ccm::PslgReport graph_check = ccm::validate_pslg_corner_frame(graph, w, h, graph_options, soup);
        REQUIRE(graph_check.ok());

        ccm::TriMesh tri;
        ccm::TriangulateReport tri_report;
        REQUIRE(ccm::triangulate(graph, ccm::TriangulateOptions{}, tri, tri_report).ok());
        ccm::RefineOptions refine_options;
        refine_options.min_angle_deg = kBound;
        ccm::RefineReport refine_report;
        const ccm::Status refined = ccm::refine_delaunay(refine_options, tri, refine_report);
        REQUIRE((refined.ok() || refined.code == ccm::StatusCode::budget_exhausted));
        ccm::ValidateOptions tri_validate;
        tri_validate.expected_area_px2 = double(w) * h;
        const ccm::TriangulationReport tri_check = ccm::validate_triangulation(tri, tri_validate);
        INFO(tri_check.first_problem());
        REQUIRE(tri_check.ok());

        ccm::PolygonMesh mesh;
        ccm::MergeReport merge_report;
        REQUIRE(ccm::merge_convex(tri, ccm::MergeOptions{}, mesh, merge_report).ok());
        // G has no angle below phi = 30 degrees, so refinement reaches the bound everywhere
        // unless it stopped early; then merging keeps it (it only adds angles or checks them).
        const bool bound_holds = refined.ok() && refine_report.triangles_below_bound == 0;
        const ccm::ConvexMeshReport mesh_check =
            ccm::validate_convex_mesh(mesh, w, h, &graph, bound_holds ? kBound : 0.0);
        INFO(mesh_check.first_problem());
        REQUIRE(mesh_check.ok());
        if (bound_holds) {
            CHECK(mesh_check.min_angle_deg >= kBound);
            ++checked_angles;
        }
        faces_total += mesh.faces.size();

        ccm::Coverage cov;
        REQUIRE(ccm::compute_coverage(mesh, w, h, ccm::CoverageOptions{}, cov).ok());
        double area_sum = 0;
        for (std::size_t p = 0; p < cov.pixel_count(); ++p) {
            const ccm::PixelCoverage pc = cov.at(p);
            double pixel_sum = 0;
            for (std::uint32_t k = 0; k < pc.count; ++k) pixel_sum += pc.areas[k];
            REQUIRE(std::fabs(pixel_sum - 1.0) <= 1e-9);
            area_sum += pixel_sum;
        }
        CHECK(std::fabs(area_sum - double(w) * h) <= 1e-9 * w * h);

        std::vector<double> colors(mesh.faces.size());
        for (double& c : colors) c = rng.uniform(0, 255);
        const std::vector<float> img = ccm::testing::image_of_coverage(cov, colors);
        ccm::ColorFit fit;
        REQUIRE(ccm::fit_colors(cov, ccm::make_view_f32(img.data(), w, h, 1), ccm::FitOptions{}, fit).ok());
        CHECK(fit.nrms <= 1e-3);
    }
    // The soups must exercise the angle bound, not skip it.
    CHECK(checked_angles >= 1900);
    CHECK(faces_total > 2000);
}
