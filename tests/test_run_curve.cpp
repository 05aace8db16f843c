// tests/test_run_curve.cpp — `ccm run --faces A,B --peers CSV`: other methods' points in the curve
// plot (cli/run_curve.hpp, docs/data/README.md).
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "support/rng.hpp"
#include "support/run_command.hpp"

#include "ccm/io.hpp"

#include <fstream>
#include <sstream>
#include <string>

#ifdef CCM_EXE

namespace {

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE("ccm run --peers adds the rows of the image to the curve plot", "[cli]") {
    ccm::testing::SplitMix64 rng{9};
    ccm::Image img;
    REQUIRE(img.resize(64, 48, 1, ccm::SampleType::u8).ok());
    for (std::uint8_t& b : img.bytes) b = static_cast<std::uint8_t>(rng.below(256));
    const std::string dir = ccm_test::make_temp_dir("run_curve_peers");
    REQUIRE(ccm::write_image(img.view(), dir + "/in.pgm").ok());
    const std::string csv = "image,method,K,count,ms,nrms_gray,nrms_rgb\n"
                            "in,cv_slic,20,21,1.0,9.5,9.5\n"
                            "in,cv_slic,40,38,1.0,8.5,8.5\n"
                            "other,cv_slic,20,19,1.0,1.5,1.5\n"
                            "in,cv_lsc,20,22,1.0,7.5,7.5\n";
    REQUIRE(ccm::write_file(dir + "/peers.csv", csv.data(), csv.size()).ok());
    const std::string run = ccm_test::shell_quote(CCM_EXE) + " run " + ccm_test::shell_quote(dir + "/in.pgm") +
                            " -o " + ccm_test::shell_quote(dir + "/p") + " --faces 20,40 --no-images -Q --peers ";
    REQUIRE(ccm_test::run_command(run + ccm_test::shell_quote(dir + "/peers.csv")).exit_code == 0);
    std::ifstream in(dir + "/p-curve.svg");
    std::stringstream svg;
    svg << in.rdbuf();
    CHECK(count_of(svg.str(), ">cv_slic</text>") == 1);
    CHECK(count_of(svg.str(), ">cv_lsc</text>") == 1);
    // Background, frame, 3 points of this image and 2 legend markers; the other image's row is not drawn.
    CHECK(count_of(svg.str(), "<rect") == 7);

    const std::string bad = "image,method\nin,cv_slic\n";
    REQUIRE(ccm::write_file(dir + "/bad.csv", bad.data(), bad.size()).ok());
    const auto r = ccm_test::run_command(run + ccm_test::shell_quote(dir + "/bad.csv"), true);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("bad.csv") != std::string::npos);
}

#endif  // CCM_EXE
