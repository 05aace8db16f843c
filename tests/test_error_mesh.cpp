// tests/test_error_mesh.cpp — the error objective of the merge (ccm/error_mesh.hpp,
// docs/error-mesh.md): known answers (an edge G does not have is found), properties over seeded
// random piecewise-smooth images (every guarantee validated, exact counts, no worse than the
// paper's merge at the same count, bit-identical runs), the curve, and hostile options.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/coverage.hpp"
#include "ccm/error_mesh.hpp"
#include "ccm/merge.hpp"
#include "ccm/pipeline.hpp"
#include "ccm/io.hpp"
#include "ccm/render.hpp"
#include "support/data_paths.hpp"
#include "support/rng.hpp"
#include "support/run_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <limits>
#include <vector>

namespace {

using ccm::testing::SplitMix64;

ccm::Image blank(int w, int h) {
    ccm::Image img;
    REQUIRE(img.resize(w, h, 1, ccm::SampleType::u8).ok());
    return img;
}

void put(ccm::Image& img, int x, int y, double v) {
    img.bytes[static_cast<std::size_t>(y) * img.width + x] =
        static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

// A vertical step at x = 23.4 (anti-aliased), 60 → 180.
ccm::Image step_image(int w, int h) {
    ccm::Image img = blank(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const double cover = std::clamp(x + 1 - 23.4, 0.0, 1.0);  // part of the pixel right of the step
            put(img, x, y, 60 + 120 * cover);
        }
    }
    return img;
}

// A piecewise-smooth image: a few rectangles and discs of constant or linearly varying gray
// on a gradient, plus a little noise.
ccm::Image random_image(SplitMix64& rng, int w, int h) {
    ccm::Image img = blank(w, h);
    std::vector<double> v(static_cast<std::size_t>(w) * h);
    const double gx = rng.uniform(-2, 2), gy = rng.uniform(-2, 2), base = rng.uniform(40, 200);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) v[static_cast<std::size_t>(y) * w + x] = base + gx * x + gy * y;
    const int shapes = 1 + static_cast<int>(rng.below(5));
    for (int s = 0; s < shapes; ++s) {
        const double cx = rng.uniform(0, w), cy = rng.uniform(0, h), r = rng.uniform(4, 0.5 * w);
        const double level = rng.uniform(0, 255), slope = rng.uniform(-3, 3);
        const bool disc = rng.below(2) == 0;
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
                const bool in = disc ? dx * dx + dy * dy < r * r : std::fabs(dx) < r && std::fabs(dy) < 0.6 * r;
                if (in) v[static_cast<std::size_t>(y) * w + x] = level + slope * dx;
            }
        }
    }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) put(img, x, y, v[static_cast<std::size_t>(y) * w + x] + rng.uniform(-2, 2));
    return img;
}

ccm::PipelineOptions error_options(std::vector<std::size_t> counts) {
    ccm::PipelineOptions opt;
    opt.validate = true;  // every mesh of the run is checked (convex, angles, tiling, G covered)
    opt.objective = ccm::MergeObjective::error;
    opt.face_counts = std::move(counts);
    return opt;
}

// RE with mean colours per face (Definition 1), from the exact moments of the faces.
double mean_colour_re(const ccm::PolygonMesh& mesh, ccm::PolygonMoments& moments) {
    double re = 0.0;
    for (const auto& f : mesh.faces) {
        std::vector<ccm::Vec2> pts;
        for (std::uint32_t v : f) pts.push_back(mesh.vertices[v]);
        double m[3] = {0, 0, 0};
        moments.add(pts.data(), pts.size(), m);
        if (m[0] > 0) re += m[2] - m[1] * m[1] / m[0];
    }
    return re;
}

ccm::PolygonMoments gray_moments(const ccm::Image& img) {
    std::vector<float> samples(img.bytes.begin(), img.bytes.end());
    ccm::PolygonMoments moments;
    REQUIRE(moments.reset(std::move(samples), 1, img.width, img.height).ok());
    return moments;
}

// The error merge without vertex optimisation on `img` at `count` faces, then optimize_vertices
// on its mesh: RE falls, every guarantee holds (validate_convex_mesh with G), topology stays,
// and a second run gives the same bits. Returns the number of moves.
std::size_t check_vertex_optimisation(const ccm::Image& img, std::size_t count) {
    ccm::PipelineOptions opt = error_options({count});
    opt.error.vertex_sweeps = 0;
    ccm::PipelineResult r;
    REQUIRE(ccm::run_pipeline(img.view(), opt, r).ok());
    REQUIRE(r.validation.ok());
    ccm::PolygonMoments moments = gray_moments(img);
    const double before = mean_colour_re(r.polygons, moments);
    ccm::PolygonMesh mesh = r.polygons, again = r.polygons;
    ccm::ErrorMeshOptions vopt;
    ccm::VertexOptimizationReport report, report2;
    REQUIRE(ccm::optimize_vertices(mesh, moments, img.width, img.height, opt.merge.min_angle_deg, vopt,
                                   report).ok());
    REQUIRE(ccm::optimize_vertices(again, moments, img.width, img.height, opt.merge.min_angle_deg, vopt,
                                   report2).ok());
    const double after = mean_colour_re(mesh, moments);
    INFO("RE before " << before << ", after " << after << ", moves " << report.moves);
    CHECK(after <= before * (1 + 1e-12));
    if (report.moves > 0) CHECK(after < before);
    const ccm::ConvexMeshReport v =
        ccm::validate_convex_mesh(mesh, img.width, img.height, &r.graph, opt.merge.min_angle_deg);
    INFO(v.first_problem());
    CHECK(v.ok());
    CHECK(mesh.faces == r.polygons.faces);
    CHECK(mesh.constrained_edges == r.polygons.constrained_edges);
    // No edge became shorter than min(3/16 px, its length before) (vertex_opt.cpp,
    // shortest_edge_at): a vertex that slid to an ulp from its neighbour made a face that a render
    // at another scale rounded to a repeated vertex.
    std::size_t short_edges = 0;
    for (const auto& f : mesh.faces) {
        for (std::size_t i = 0; i < f.size(); ++i) {
            const std::uint32_t a = f[i], b = f[(i + 1) % f.size()];
            const ccm::Vec2 now = mesh.vertices[a] - mesh.vertices[b];
            const ccm::Vec2 before = r.polygons.vertices[a] - r.polygons.vertices[b];
            if (dot(now, now) < std::min(0.1875 * 0.1875, dot(before, before))) ++short_edges;
        }
    }
    CHECK(short_edges == 0);
    REQUIRE(again.vertices.size() == mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        CHECK(again.vertices[i].x == mesh.vertices[i].x);
        CHECK(again.vertices[i].y == mesh.vertices[i].y);
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {  // G's vertices and the corners stay
        const ccm::Vec2 a = r.polygons.vertices[i], b = mesh.vertices[i];
        const bool corner = (a.x == 0 || a.x == img.width) && (a.y == 0 || a.y == img.height);
        if (corner) CHECK(a == b);
        if (a.x == 0 || a.x == img.width) CHECK(b.x == a.x);  // border vertices slide along it
        if (a.y == 0 || a.y == img.height) CHECK(b.y == a.y);
    }
    return report.moves;
}

}  // namespace

TEST_CASE("error mesh: vertex optimisation lowers RE and keeps every guarantee", "[error_mesh]") {
    SplitMix64 rng{20261221};
    std::size_t moves = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const int w = 40 + static_cast<int>(rng.below(30)), h = 32 + static_cast<int>(rng.below(30));
        const ccm::Image img = random_image(rng, w, h);
        INFO("trial " << trial);
        moves += check_vertex_optimisation(img, 10 + rng.below(60));
    }
    CHECK(moves > 0);
    ccm::Image camera;
    REQUIRE(ccm::load_image(ccm::test_support::repo_data("camera.pgm"), camera).ok());
    CHECK(check_vertex_optimisation(camera, 800) > 0);
}

// Trades at a fixed count (docs/error-mesh.md#fixed-count-trades) run after the vertex
// optimisation, so the run without them is the mesh they start from: mean-colour RE never rises
// and falls with every trade, the count, the vertices and the constrained edges stay, every
// guarantee holds (the pipeline validates with G), and the bits do not depend on the run or on
// the number of threads. Returns the number of trades.
std::size_t check_trades(const ccm::Image& img, std::size_t count) {
    ccm::PipelineOptions opt = error_options({count});
    opt.error.trades = false;
    ccm::PipelineResult off, on, again;
    REQUIRE(ccm::run_pipeline(img.view(), opt, off).ok());
    REQUIRE(off.validation.ok());
    opt.error.trades = true;
    REQUIRE(ccm::run_pipeline(img.view(), opt, on).ok());
    INFO(on.validation.first_problem());
    REQUIRE(on.validation.ok());
    opt.threads = 3;
    REQUIRE(ccm::run_pipeline(img.view(), opt, again).ok());
    CHECK(on.polygons.faces.size() == off.polygons.faces.size());
    if (off.polygons.faces.size() == count) CHECK(on.polygons.faces.size() == count);
    CHECK(on.polygons.vertices == off.polygons.vertices);
    CHECK(on.polygons.constrained_edges == off.polygons.constrained_edges);
    CHECK(again.polygons.faces == on.polygons.faces);
    CHECK(again.polygons.vertices == on.polygons.vertices);
    CHECK(again.nrms == on.nrms);
    ccm::PolygonMoments moments = gray_moments(img);
    const double before = mean_colour_re(off.polygons, moments);
    const double after = mean_colour_re(on.polygons, moments);
    INFO("RE without trades " << before << ", with " << after << ", trades " << on.error_report.trades);
    CHECK(after <= before * (1 + 1e-12));
    if (on.error_report.trades > 0) CHECK(after < before);
    else CHECK(on.polygons.faces == off.polygons.faces);
    return on.error_report.trades;
}

TEST_CASE("error mesh: trades at a fixed count lower RE and keep every guarantee", "[error_mesh]") {
    SplitMix64 rng{20261222};
    std::size_t trades = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const int w = 40 + static_cast<int>(rng.below(40)), h = 32 + static_cast<int>(rng.below(40));
        const ccm::Image img = random_image(rng, w, h);
        INFO("trial " << trial);
        trades += check_trades(img, 10 + rng.below(80));
    }
    CHECK(trades > 0);
    ccm::Image camera;
    REQUIRE(ccm::load_image(ccm::test_support::repo_data("camera.pgm"), camera).ok());
    CHECK(check_trades(camera, 800) > 0);
}

TEST_CASE("error mesh: vertex optimisation refuses bad input and leaves the mesh alone", "[error_mesh]") {
    ccm::PolygonMesh mesh;
    mesh.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    mesh.faces = {{0, 3, 2, 1}};
    ccm::PolygonMoments empty;
    ccm::VertexOptimizationReport report;
    CHECK(ccm::optimize_vertices(mesh, empty, 4, 4, 20, {}, report).code == ccm::StatusCode::invalid_argument);
    ccm::PolygonMoments moments;
    CHECK(moments.reset(std::vector<float>(15, 1.0f), 1, 4, 4).code == ccm::StatusCode::invalid_argument);
    CHECK(moments.channels() == 0);
    REQUIRE(moments.reset(std::vector<float>(16, 1.0f), 1, 4, 4).ok());
    ccm::PolygonMesh bad = mesh;
    bad.faces[0][2] = 9;
    CHECK(ccm::optimize_vertices(bad, moments, 4, 4, 20, {}, report).code == ccm::StatusCode::invalid_argument);
    CHECK(bad.vertices == mesh.vertices);
    CHECK(ccm::optimize_vertices(mesh, moments, 4, 4, 20, {}, report).ok());  // nothing to move
    CHECK(report.moves == 0);
}

TEST_CASE("error mesh: an edge G does not have is found at a small count", "[error_mesh]") {
    const ccm::Image img = step_image(64, 48);
    ccm::PipelineOptions opt = error_options({});
    opt.lsd.log_eps = 1e9;  // no segment passes: G is the border alone
    opt.merge.target_faces = 12;
    ccm::PipelineResult err;
    REQUIRE(ccm::run_pipeline(img.view(), opt, err).ok());
    ccm::PipelineOptions faithful = opt;
    faithful.objective = ccm::MergeObjective::faithful;
    ccm::PipelineResult fai;
    REQUIRE(ccm::run_pipeline(img.view(), faithful, fai).ok());
    REQUIRE(err.segments.empty());
    CHECK(err.polygons.faces.size() == 12);
    // The step carries all of the error: a mesh with an edge near x = 23.4 leaves little of it.
    CHECK(err.nrms < 0.5 * fai.nrms);
    bool edge_near_step = false;
    for (const auto& f : err.polygons.faces) {
        for (std::size_t i = 0; i < f.size(); ++i) {
            const ccm::Vec2 a = err.polygons.vertices[f[i]], b = err.polygons.vertices[f[(i + 1) % f.size()]];
            if (std::fabs(a.x - 23.4) < 3 && std::fabs(b.x - 23.4) < 3 && std::fabs(a.y - b.y) > 8)
                edge_near_step = true;
        }
    }
    INFO("nRMS error " << err.nrms << ", faithful " << fai.nrms << ", faces " << err.polygons.faces.size());
    for (const auto& v : err.polygons.vertices) UNSCOPED_INFO(v.x << "," << v.y);
    CHECK(edge_near_step);
}

TEST_CASE("error mesh: seeded random images keep every guarantee and beat the paper's merge",
          "[error_mesh]") {
    SplitMix64 rng{20261216};
    int reached = 0, compared = 0, not_worse = 0;
    for (int trial = 0; trial < 120; ++trial) {
        const int w = 40 + static_cast<int>(rng.below(24)), h = 32 + static_cast<int>(rng.below(24));
        const ccm::Image img = random_image(rng, w, h);
        // The paper's merge first: its count is reachable, and a larger one must be reached exactly.
        ccm::PipelineOptions faithful;
        faithful.validate = true;
        ccm::PipelineResult f;
        REQUIRE(ccm::run_pipeline(img.view(), faithful, f).ok());
        const std::size_t n = f.polygons.faces.size();
        const std::size_t target = n + 1 + n / 2;
        ccm::PipelineResult e;
        const ccm::Status st = ccm::run_pipeline(img.view(), error_options({target}), e);
        INFO("trial " << trial << ": " << st.message);
        REQUIRE(st.ok());
        REQUIRE(e.validation.ok());
        if (e.polygons.faces.size() == target) ++reached;
        // The same count for both objectives: faithful stopped at `target` too.
        faithful.merge.target_faces = target;
        REQUIRE(ccm::run_pipeline(img.view(), faithful, f).ok());
        if (f.polygons.faces.size() == e.polygons.faces.size()) {
            ++compared;
            if (e.nrms <= f.nrms * (1 + 1e-9)) ++not_worse;
        }
    }
    INFO("reached " << reached << ", compared " << compared << ", not worse " << not_worse);
    CHECK(reached >= 114);  // exact count on (nearly) every image: above the paper's own count
    CHECK(compared >= 100);
    CHECK(not_worse >= compared * 9 / 10);
}

TEST_CASE("error mesh: two runs are bit-identical, one run gives the whole curve", "[error_mesh]") {
    SplitMix64 rng{7};
    const ccm::Image img = random_image(rng, 72, 56);
    const ccm::PipelineOptions opt = error_options({60, 30, 90});
    ccm::PipelineResult a, b;
    REQUIRE(ccm::run_pipeline(img.view(), opt, a).ok());
    REQUIRE(ccm::run_pipeline(img.view(), opt, b).ok());
    REQUIRE(a.curve.size() == 3);
    REQUIRE(b.curve.size() == 3);
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(a.curve[i].target == opt.face_counts[i]);
        CHECK(a.curve[i].polygons.faces == b.curve[i].polygons.faces);
        REQUIRE(a.curve[i].polygons.vertices.size() == b.curve[i].polygons.vertices.size());
        for (std::size_t v = 0; v < a.curve[i].polygons.vertices.size(); ++v) {
            CHECK(a.curve[i].polygons.vertices[v].x == b.curve[i].polygons.vertices[v].x);
            CHECK(a.curve[i].polygons.vertices[v].y == b.curve[i].polygons.vertices[v].y);
        }
        CHECK(a.curve[i].nrms == b.curve[i].nrms);
    }
    CHECK(a.polygons.faces == a.curve[0].polygons.faces);
    // More faces, less error (the merge is one hierarchy): 90 ≤ 60 ≤ 30 in nRMS.
    CHECK(a.curve[2].nrms <= a.curve[0].nrms);
    CHECK(a.curve[0].nrms <= a.curve[1].nrms);
    CHECK(a.curve[2].polygons.faces.size() == 90);
}

TEST_CASE("error mesh: hostile counts and options", "[error_mesh]") {
    SplitMix64 rng{99};
    const ccm::Image img = random_image(rng, 48, 40);
    ccm::PipelineResult r;
    // N = 0: threshold mode; N = 1: as far as the merge goes (reported as stuck); N huge: no merge.
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{1} << 40}) {
        ccm::PipelineOptions opt = error_options({});
        opt.merge.target_faces = n;
        const ccm::Status st = ccm::run_pipeline(img.view(), opt, r);
        INFO("N = " << n << ": " << st.message);
        REQUIRE(st.ok());
        CHECK(r.validation.ok());
        if (n == 1) CHECK(r.error_report.stuck == (r.polygons.faces.size() > 1));
        if (n > 1000) CHECK(r.polygons.faces.size() == r.triangles.triangles.size());
    }
    ccm::PipelineOptions bad = error_options({10});
    bad.error.max_merge_cost = -1;
    CHECK(ccm::run_pipeline(img.view(), bad, r).code == ccm::StatusCode::invalid_argument);
    bad = error_options({10});
    bad.error.triangles_per_face = std::numeric_limits<double>::quiet_NaN();
    CHECK(ccm::run_pipeline(img.view(), bad, r).code == ccm::StatusCode::invalid_argument);
    bad = error_options({10});
    bad.error.min_cell_px = 0;
    CHECK(ccm::run_pipeline(img.view(), bad, r).code == ccm::StatusCode::invalid_argument);
    // Colour input: the cost is summed over the RGB channels; the guarantees are the same.
    ccm::Image rgb;
    REQUIRE(rgb.resize(40, 30, 3, ccm::SampleType::u8).ok());
    for (std::size_t i = 0; i < rgb.bytes.size(); ++i)
        rgb.bytes[i] = static_cast<std::uint8_t>((i % 3) * 80 + ((i / 3) % 40 > 20 ? 60 : 0));
    REQUIRE(ccm::run_pipeline(rgb.view(), error_options({12}), r).ok());
    CHECK(r.nrms_rgb >= 0);
}

// A finding of this project: `ccm run chelsea.png --objective error --faces 409,818` failed
// ("face 111 repeats vertex 0"). The vertex optimisation had slid a vertex to within an ulp of a
// neighbour (four steps of a quarter of an edge measured once), and the render of a curve's mesh,
// which scales the vertices by out / in, rounded the two to one point.
TEST_CASE("error mesh: every mesh of a colour photo's curve renders, no edge an ulp long",
          "[error_mesh][shared]") {
    const std::string path = ccm::test_support::shared_data_dir() + "/images/chelsea.png";
    if (ccm::test_support::skip_if_missing(path)) return;
    ccm::Image img;
    REQUIRE(ccm::load_image(path, img).ok());
    ccm::PipelineOptions opt = error_options({409, 818});
    ccm::PipelineResult r;
    REQUIRE(ccm::run_pipeline(img.view(), opt, r).ok());
    REQUIRE(r.curve.size() == 2);
    for (const ccm::CurvePoint& c : r.curve) {
        INFO("count " << c.target);
        double shortest = std::numeric_limits<double>::infinity();
        for (const auto& f : c.polygons.faces)
            for (std::size_t i = 0; i < f.size(); ++i) {
                const ccm::Vec2 d = c.polygons.vertices[f[i]] - c.polygons.vertices[f[(i + 1) % f.size()]];
                shortest = std::min(shortest, std::sqrt(dot(d, d)));
            }
        CHECK(shortest >= 0.1875);
        ccm::Image out;
        const ccm::Status st = ccm::render_mesh(c.polygons, img.width, img.height, c.fit.colors, c.fit.channels,
                                                img.width, img.height, ccm::RenderOptions{}, out);
        INFO(st.message);
        CHECK(st.ok());
    }
}

#ifdef CCM_EXE
TEST_CASE("ccm run --objective both --faces A,B,C writes a mesh per count and the curve", "[error_mesh]") {
    SplitMix64 rng{5};
    const ccm::Image img = random_image(rng, 64, 48);
    const std::string dir = ccm_test::make_temp_dir("error_mesh_cli");
    REQUIRE(ccm::write_image(img.view(), dir + "/in.pgm").ok());
    const auto r = ccm_test::run_command(ccm_test::shell_quote(CCM_EXE) + " run " +
                                         ccm_test::shell_quote(dir + "/in.pgm") + " -o " +
                                         ccm_test::shell_quote(dir + "/p") +
                                         " --objective both --faces 40,20,80 --no-images -Q --validate");
    REQUIRE(r.exit_code == 0);
    for (const char* name : {"/p.off", "/p-40.off", "/p-20.off", "/p-80.off", "/p-curve.svg"})
        CHECK(std::ifstream(dir + name).good());
    std::ifstream csv(dir + "/p-curve.csv");
    std::stringstream text;
    text << csv.rdbuf();
    CHECK(text.str().rfind("objective,target,faces,nrms,nrms_rgb\n", 0) == 0);
    CHECK(text.str().find("faithful,40,") != std::string::npos);
    CHECK(text.str().find("error,80,80,") != std::string::npos);
    // --no-trades turns the fixed-count trades off (docs/error-mesh.md#fixed-count-trades).
    const auto nt = ccm_test::run_command(ccm_test::shell_quote(CCM_EXE) + " run " +
                                          ccm_test::shell_quote(dir + "/in.pgm") + " -o " +
                                          ccm_test::shell_quote(dir + "/t") +
                                          " --objective error --faces 40 --no-trades --no-images -Q");
    REQUIRE(nt.exit_code == 0);
    std::ifstream json(dir + "/t.json");
    std::stringstream jtext;
    jtext << json.rdbuf();
    CHECK(jtext.str().find("\"trades\":0") != std::string::npos);
    // Hostile values are usage errors (exit 2), not crashes.
    for (const char* bad : {"--faces 10,,20", "--faces -3", "--objective best", "--max-merge-cost -1"}) {
        const auto b = ccm_test::run_command(ccm_test::shell_quote(CCM_EXE) + " run " +
                                             ccm_test::shell_quote(dir + "/in.pgm") + " -o " +
                                             ccm_test::shell_quote(dir + "/q") + " " + bad, true);
        CHECK(b.exit_code == 2);
    }
}
#endif  // CCM_EXE
