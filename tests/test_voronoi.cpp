// tests/test_voronoi.cpp — Voronoi superpixels (Duan & Lafarge, CVPR 2015; ccm/voronoi.hpp):
// known answers (a segment across a flat image, a square lattice), properties over seeded random
// segment soups (convex cells tiling the image, each point in the cell of its nearest centre,
// mirrored pairs whose shared edges lie on their segment, the face count), hostile input, and
// the pipeline's --method voronoi.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/merge.hpp"
#include "ccm/pipeline.hpp"
#include "ccm/predicates.hpp"
#include "ccm/voronoi.hpp"
#include "support/rng.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace {

using ccm::PolygonMesh;
using ccm::Segment;
using ccm::Vec2;
using ccm::VoronoiOptions;
using ccm::VoronoiResult;
using ccm::testing::SplitMix64;

std::vector<std::uint8_t> flat_image(int w, int h, std::uint8_t v = 128) {
    return std::vector<std::uint8_t>(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), v);
}

Segment seg(double ax, double ay, double bx, double by) {
    Segment s;
    s.a = {ax, ay};
    s.b = {bx, by};
    return s;
}

double distance_to_line(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    return std::fabs(ccm::cross(d, p - a)) / std::sqrt(ccm::dot(d, d));
}

bool inside_face(const PolygonMesh& m, std::size_t f, Vec2 p) {
    const auto& face = m.faces[f];
    for (std::size_t k = 0; k < face.size(); ++k) {
        if (ccm::orient2d(m.vertices[face[k]], m.vertices[face[(k + 1) % face.size()]], p) < 0) return false;
    }
    return true;
}

// Directed edge (a, b) → face, for finding the edges two faces share.
std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> edge_faces(const PolygonMesh& m) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> e;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        const auto& face = m.faces[f];
        for (std::size_t k = 0; k < face.size(); ++k) e[{face[k], face[(k + 1) % face.size()]}] = f;
    }
    return e;
}

// For every anchor pair: the length of the edges its two cells share, and the largest distance of
// those edges' ends from the pair's segment line.
struct PairEdges {
    double shared_length = 0.0;
    double max_off_line = 0.0;
};

std::map<std::uint32_t, PairEdges> pair_edges(const PolygonMesh& m, const VoronoiResult& r) {
    std::map<std::uint32_t, std::size_t> first_of_pair;
    std::map<std::size_t, std::size_t> partner;  // face → face of the other anchor
    for (std::size_t i = 0; i < r.centres.size(); ++i) {
        const auto& c = r.centres[i];
        if (c.kind != ccm::CentreKind::anchor) continue;
        auto it = first_of_pair.find(c.pair);
        if (it == first_of_pair.end()) first_of_pair[c.pair] = i;
        else {
            partner[i] = it->second;
            partner[it->second] = i;
        }
    }
    std::map<std::uint32_t, PairEdges> out;
    const auto edges = edge_faces(m);
    for (const auto& [e, f] : edges) {
        const auto back = edges.find({e.second, e.first});
        if (back == edges.end()) continue;
        const auto p = partner.find(f);
        if (p == partner.end() || p->second != back->second || f > back->second) continue;
        const auto& c = r.centres[f];
        const Segment& s = r.segments[c.segment];
        PairEdges& pe = out[c.pair];
        const Vec2 a = m.vertices[e.first], b = m.vertices[e.second];
        pe.shared_length += std::sqrt(ccm::dot(b - a, b - a));
        pe.max_off_line = std::max({pe.max_off_line, distance_to_line(a, s.a, s.b), distance_to_line(b, s.a, s.b)});
    }
    return out;
}

void require_valid_partition(const PolygonMesh& m, const VoronoiResult& r, int w, int h) {
    const ccm::ConvexMeshReport rep = ccm::validate_convex_mesh(m, w, h, nullptr, 0.0);
    INFO(rep.first_problem());
    REQUIRE(rep.ok());
    REQUIRE(rep.area_sum == Approx(static_cast<double>(w) * h).epsilon(1e-12));
    REQUIRE(m.faces.size() == r.centres.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f) REQUIRE(inside_face(m, f, r.centres[f].position));
}

}  // namespace

TEST_CASE("voronoi: one segment across a flat image, the pair edges lie on it and cover it", "[voronoi]") {
    const int w = 64, h = 32;
    const auto px = flat_image(w, h);
    VoronoiOptions o;
    o.spacing_px = 8.0;
    o.anchor_spacing_ratio = 1.0;  // pairs 8 px apart along the segment
    PolygonMesh m;
    VoronoiResult r;
    REQUIRE(ccm::voronoi_partition(ccm::make_view_u8(px.data(), w, h, 1), {seg(4, 16, 60, 16)}, o, m, r));
    require_valid_partition(m, r, w, h);
    REQUIRE(r.report.anchor_pairs == 7);  // 56 px at spacing 8
    REQUIRE(r.report.anchored_segments == 1);
    const auto pairs = pair_edges(m, r);
    REQUIRE(pairs.size() == 7);
    double total = 0.0;
    for (const auto& [id, pe] : pairs) {
        CHECK(pe.max_off_line == 0.0);  // y = 16 exactly: the circumcentres of a mirrored rectangle
        total += pe.shared_length;
    }
    // The whole segment is a chain of pair edges; the end pairs' edges run on along its line
    // until the next free centres (at most a spacing beyond the ends).
    CHECK(total >= 56.0);
    CHECK(total <= 56.0 + 2 * 8.0);
    for (const auto& c : r.centres) {
        if (c.kind == ccm::CentreKind::anchor) CHECK(std::fabs(c.position.y - 16.0) == Approx(1.0));
    }
}

TEST_CASE("voronoi: a square lattice of centres gives square cells (cocircular vertices merged)", "[voronoi]") {
    std::vector<Vec2> centres;
    for (int y = 0; y < 5; ++y) {
        for (int x = 0; x < 6; ++x) centres.push_back({4.0 * x + 2.0, 4.0 * y + 2.0});
    }
    PolygonMesh m;
    std::size_t merged = 0;
    REQUIRE(ccm::voronoi_mesh(centres, 24, 20, VoronoiOptions{}, m, merged));
    REQUIRE(m.faces.size() == 30);
    REQUIRE(m.vertices.size() == 7 * 6);  // the grid lines' crossings, the border included
    REQUIRE(merged > 0);
    for (const auto& f : m.faces) REQUIRE(f.size() == 4);
    REQUIRE(ccm::validate_convex_mesh(m, 24, 20, nullptr, 89.999).ok());
}

TEST_CASE("voronoi: random segment soups give convex cells tiling the image, nearest-centre cells", "[voronoi]") {
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        SplitMix64 rng(seed);
        const int w = 8 + rng.below_int(150), h = 8 + rng.below_int(150);
        std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h);
        // A third of the images are flat: lattice points then move onto pixel centres, where
        // many quadruples are exactly cocircular.
        const bool flat = rng.below(3) == 0;
        for (auto& v : px) v = flat ? 100 : static_cast<std::uint8_t>(rng.below(256));
        std::vector<Segment> soup;
        const int k = rng.below_int(25);
        for (int i = 0; i < k; ++i) {
            // Some segments run along the border or leave the image.
            if (rng.below(6) == 0) soup.push_back(rng.below(2) == 0 ? seg(0, 0, w, 0) : seg(0, 0, 0, h));
            else soup.push_back(seg(rng.uniform(-5, w + 5), rng.uniform(-5, h + 5), rng.uniform(-5, w + 5),
                                    rng.uniform(-5, h + 5)));
        }
        VoronoiOptions o;
        o.avoid_edges = rng.below(2) == 0;
        if (rng.below(2) == 0) o.target_faces = 1 + rng.below(400);
        else o.spacing_px = rng.uniform(2.0, 30.0);
        INFO("seed " << seed << ", " << w << "x" << h << ", " << k << " segments, target " << o.target_faces);
        PolygonMesh m;
        VoronoiResult r;
        REQUIRE(ccm::voronoi_partition(ccm::make_view_u8(px.data(), w, h, 1), soup, o, m, r));
        require_valid_partition(m, r, w, h);

        // The diagram: a point lies in the cell of a nearest centre.
        for (int s = 0; s < 40; ++s) {
            const Vec2 p{rng.uniform(0, w), rng.uniform(0, h)};
            double best = std::numeric_limits<double>::infinity();
            for (const auto& c : r.centres) best = std::min(best, std::sqrt(ccm::dot(c.position - p, c.position - p)));
            bool found = false;
            for (std::size_t f = 0; f < m.faces.size() && !found; ++f) {
                if (!inside_face(m, f, p)) continue;
                const Vec2 d = r.centres[f].position - p;
                REQUIRE(std::sqrt(ccm::dot(d, d)) <= best + 1e-6);
                found = true;
            }
            REQUIRE(found);
        }
        // Mirrored pairs: the bisector of each pair is its segment's line, so an edge the pair's
        // cells share lies on it.
        std::map<std::uint32_t, std::vector<Vec2>> pairs;
        for (const auto& c : r.centres) {
            if (c.kind == ccm::CentreKind::anchor) pairs[c.pair].push_back(c.position);
        }
        for (const auto& c : r.centres) {
            if (c.kind != ccm::CentreKind::anchor) continue;
            REQUIRE(c.segment < r.segments.size());
        }
        for (const auto& [id, pts] : pairs) {
            if (pts.size() != 2) continue;
            std::uint32_t segment = ccm::kNoIndex;
            for (const auto& c : r.centres) {
                if (c.kind == ccm::CentreKind::anchor && c.pair == id) segment = c.segment;
            }
            const Segment& s = r.segments[segment];
            const Vec2 mid = 0.5 * (pts[0] + pts[1]);
            REQUIRE(distance_to_line(mid, s.a, s.b) < 1e-9);
            REQUIRE(std::fabs(ccm::dot(pts[1] - pts[0], s.b - s.a)) < 1e-9 * std::sqrt(ccm::dot(s.b - s.a, s.b - s.a)));
        }
        for (const auto& [id, pe] : pair_edges(m, r)) REQUIRE(pe.max_off_line < 1e-6);
        // The face count: exact unless the anchors alone exceed the target.
        if (o.target_faces > 0) {
            const std::size_t anchors = r.centres.size() - r.report.free_centres;
            if (anchors <= o.target_faces && !r.report.target_clamped) REQUIRE(m.faces.size() == o.target_faces);
        }
    }
}

TEST_CASE("voronoi: the same input gives the same bits", "[voronoi]") {
    const int w = 97, h = 61;
    SplitMix64 rng(7);
    std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h);
    for (auto& v : px) v = static_cast<std::uint8_t>(rng.below(256));
    const std::vector<Segment> soup = {seg(3, 4, 90, 50), seg(10, 50, 80, 8), seg(20, 20, 60, 21)};
    VoronoiOptions o;
    o.target_faces = 120;
    PolygonMesh m1, m2;
    VoronoiResult r1, r2;
    REQUIRE(ccm::voronoi_partition(ccm::make_view_u8(px.data(), w, h, 1), soup, o, m1, r1));
    REQUIRE(ccm::voronoi_partition(ccm::make_view_u8(px.data(), w, h, 1), soup, o, m2, r2));
    REQUIRE(m1.faces == m2.faces);
    REQUIRE(m1.vertices.size() == m2.vertices.size());
    for (std::size_t i = 0; i < m1.vertices.size(); ++i) REQUIRE(m1.vertices[i] == m2.vertices[i]);
    REQUIRE(m1.faces.size() == 120);
}

TEST_CASE("voronoi: consolidation merges nearly collinear close segments", "[voronoi]") {
    std::vector<Segment> out;
    ccm::VoronoiReport rep;
    const std::vector<Segment> in = {seg(0, 10, 20, 10), seg(21, 10.5, 40, 10.8), seg(0, 30, 40, 30),
                                     seg(5, 10, 5, 30)};
    REQUIRE(ccm::consolidate_segments(in, VoronoiOptions{}, out, rep));
    REQUIRE(rep.merged_segments == 1);
    REQUIRE(out.size() == 3);
    // Longest first (ties in input order): y = 30 (40 px), then the merged one, which spans both
    // on the longer one's line (y = 10), then the vertical one.
    CHECK(out[0].a.y == 30.0);
    CHECK(out[1].a.y == 10.0);
    CHECK(out[1].b.y == 10.0);
    CHECK(std::fabs(out[1].b.x - out[1].a.x) == Approx(40.0));
    CHECK(out[2].a.x == 5.0);
}

TEST_CASE("voronoi: hostile and degenerate input", "[voronoi]") {
    VoronoiOptions o;
    PolygonMesh m;
    VoronoiResult r;
    SECTION("no segments: a lattice, the face count hit") {
        const auto px = flat_image(120, 80);
        o.target_faces = 77;
        REQUIRE(ccm::voronoi_partition(ccm::make_view_u8(px.data(), 120, 80, 1), {}, o, m, r));
        require_valid_partition(m, r, 120, 80);
        REQUIRE(m.faces.size() == 77);
    }
    SECTION("a one-pixel image: one face, the pixel; a larger target is clamped") {
        const auto px = flat_image(1, 1);
        o.target_faces = 1000;
        REQUIRE(ccm::voronoi_partition(ccm::make_view_u8(px.data(), 1, 1, 1), {seg(0, 0, 1, 1)}, o, m, r));
        require_valid_partition(m, r, 1, 1);
        REQUIRE(m.faces.size() == 1);
        REQUIRE(r.report.target_clamped);
        REQUIRE(r.report.target_faces == 1);
    }
    SECTION("N = 1 with segments: the whole rectangle") {
        const auto px = flat_image(50, 40);
        o.target_faces = 1;
        REQUIRE(ccm::voronoi_partition(ccm::make_view_u8(px.data(), 50, 40, 1), {seg(5, 5, 45, 35), seg(5, 35, 45, 5)},
                                       o, m, r));
        require_valid_partition(m, r, 50, 40);
        REQUIRE(m.faces.size() == 1);
        REQUIRE(m.faces[0].size() == 4);
        REQUIRE(r.report.budget_dropped_segments == 2);
    }
    SECTION("huge N: clamped to max_faces, said so") {
        const auto px = flat_image(40, 30);
        o.target_faces = std::size_t{1} << 40;
        o.max_faces = 500;
        REQUIRE(ccm::voronoi_partition(ccm::make_view_u8(px.data(), 40, 30, 1), {seg(2, 2, 38, 28)}, o, m, r));
        require_valid_partition(m, r, 40, 30);
        REQUIRE(r.report.target_clamped);
        REQUIRE(r.report.target_faces == 500);
        REQUIRE(m.faces.size() == 500);
    }
    SECTION("segments on the border: their outer anchors would leave the image, the pairs are dropped") {
        const auto px = flat_image(40, 30);
        o.spacing_px = 6.0;
        REQUIRE(ccm::voronoi_partition(ccm::make_view_u8(px.data(), 40, 30, 1),
                                       {seg(0, 0, 40, 0), seg(40, 0, 40, 30), seg(0, 30, 0, 0)}, o, m, r));
        require_valid_partition(m, r, 40, 30);
        REQUIRE(r.report.anchor_pairs == 0);
        REQUIRE(r.report.dropped_pairs > 0);
    }
    SECTION("coincident centres are an error of voronoi_mesh; nearly coincident ones work") {
        std::size_t merged = 0;
        const ccm::Status st = ccm::voronoi_mesh({{5, 5}, {9, 7}, {5, 5}}, 20, 20, o, m, merged);
        REQUIRE(st.code == ccm::StatusCode::invalid_argument);
        REQUIRE(st.message.find("equals") != std::string::npos);
        REQUIRE(ccm::voronoi_mesh({{5, 5}, {5 + 1e-9, 5}, {9, 7}}, 20, 20, o, m, merged));
        REQUIRE(ccm::validate_convex_mesh(m, 20, 20, nullptr, 0.0).ok());
        REQUIRE(m.faces.size() == 3);
    }
    SECTION("one centre: the rectangle") {
        std::size_t merged = 0;
        REQUIRE(ccm::voronoi_mesh({{3, 2}}, 7, 5, o, m, merged));
        REQUIRE(m.faces.size() == 1);
        REQUIRE(m.faces[0].size() == 4);
    }
    SECTION("collinear centres: parallel strips") {
        std::size_t merged = 0;
        REQUIRE(ccm::voronoi_mesh({{1, 5}, {3, 5}, {5, 5}, {7, 5}}, 8, 10, o, m, merged));
        REQUIRE(ccm::validate_convex_mesh(m, 8, 10, nullptr, 0.0).ok());
        for (const auto& f : m.faces) REQUIRE(f.size() == 4);
    }
    SECTION("errors") {
        std::size_t merged = 0;
        REQUIRE(ccm::voronoi_mesh({}, 10, 10, o, m, merged).code == ccm::StatusCode::invalid_argument);
        REQUIRE(ccm::voronoi_mesh({{0, 5}}, 10, 10, o, m, merged).code == ccm::StatusCode::invalid_argument);
        REQUIRE(ccm::voronoi_mesh({{std::nan(""), 5}}, 10, 10, o, m, merged).code == ccm::StatusCode::invalid_argument);
        REQUIRE(ccm::voronoi_mesh({{5, 5}}, 0, 10, o, m, merged).code == ccm::StatusCode::invalid_argument);
        const auto px = flat_image(10, 10);
        const ccm::ImageView view = ccm::make_view_u8(px.data(), 10, 10, 1);
        REQUIRE(ccm::voronoi_partition(view, {seg(1, 1, std::nan(""), 3)}, o, m, r).code ==
                ccm::StatusCode::invalid_argument);
        VoronoiOptions bad;
        bad.spacing_px = 0.0;
        REQUIRE(ccm::voronoi_partition(view, {}, bad, m, r).code == ccm::StatusCode::invalid_argument);
        bad = VoronoiOptions{};
        bad.min_centre_distance_px = -1.0;
        REQUIRE(ccm::voronoi_partition(view, {}, bad, m, r).code == ccm::StatusCode::invalid_argument);
        REQUIRE(ccm::voronoi_partition(ccm::ImageView{}, {}, o, m, r).code == ccm::StatusCode::invalid_argument);
    }
}

TEST_CASE("voronoi: run_pipeline --method voronoi fills the partition, coverage and colours", "[voronoi][pipeline]") {
    // Two flat rectangles: LSD finds their edges, the Voronoi faces follow them.
    const int w = 120, h = 90;
    std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h, 40);
    for (int y = 20; y < 70; ++y) {
        for (int x = 30; x < 100; ++x) px[static_cast<std::size_t>(y) * w + x] = 210;
    }
    ccm::PipelineOptions opt;
    opt.method = ccm::Method::voronoi;
    opt.voronoi.target_faces = 60;
    opt.validate = true;
    ccm::PipelineResult res;
    REQUIRE(ccm::run_pipeline(ccm::make_view_u8(px.data(), w, h, 1), opt, res));
    REQUIRE(!res.segments.empty());
    REQUIRE(res.voronoi.report.anchored_segments > 0);
    REQUIRE(res.polygons.faces.size() == 60);
    REQUIRE(res.validation.ok());
    REQUIRE(res.graph.vertices.empty());
    REQUIRE(res.triangles.triangles.empty());
    REQUIRE(res.fit.colors.size() == 60);
    REQUIRE(res.nrms >= 0.0);
    REQUIRE(res.nrms < 10.0);
    // The rectangle's edges are pair edges, so the reconstruction is close to exact.
    ccm::PipelineResult again;
    REQUIRE(ccm::run_pipeline(ccm::make_view_u8(px.data(), w, h, 1), opt, again));
    REQUIRE(again.nrms == res.nrms);
}

#ifdef CCM_EXE
#include "support/run_command.hpp"

#include <filesystem>

TEST_CASE("voronoi: ccm run --method voronoi writes a mesh that ccm eval scores alike", "[voronoi][cli]") {
    using ccm_test::run_command;
    using ccm_test::shell_quote;
    const std::string exe = shell_quote(CCM_EXE);
    const std::string image = shell_quote(std::string(CCM_SOURCE_DIR) + "/examples/data/camera.png");
    const std::string dir = ccm_test::make_temp_dir("voronoi_cli");
    const std::string prefix = dir + "/cam";
    const auto run = run_command(exe + " run " + image + " --method voronoi --faces 150 --validate -o " +
                                 shell_quote(prefix), true);
    INFO(run.output);
    REQUIRE(run.exit_code == 0);
    REQUIRE(run.output.find(" 150 faces") != std::string::npos);
    for (const char* ext : {".off", ".json", ".svg", ".png", "-overlay.png"})
        REQUIRE(std::filesystem::exists(prefix + ext));
    const auto eval = run_command(exe + " eval " + image + " " + shell_quote(prefix + ".off") + " -o " +
                                  shell_quote(dir + "/eval"), true);
    INFO(eval.output);
    REQUIRE(eval.exit_code == 0);
    REQUIRE(eval.output.find("faces 150") != std::string::npos);
    const auto bad = run_command(exe + " run " + image + " --method delaunay", true);
    REQUIRE(bad.exit_code == 2);
    REQUIRE(bad.output.find("ccm or voronoi") != std::string::npos);
}
#endif
