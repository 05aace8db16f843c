// tests/test_goldens.cpp — the default pipeline on the bundled photo examples/data/camera.png,
// pinned: face count, gray nRMS, smallest face angle (the README's headline numbers), and the
// exact bytes of the OFF mesh (FNV-1a 64 of the bytes, and the bytes themselves in
// tests/data/camera.golden.off). The same bytes must come out of the library and the CLI, of
// every optimisation level and of the one-line build (.ci/goldens runs this test at -O0 and -O2
// and compares the one-line build's output with the golden file).
//
// The goldens pin this platform's C library: LSD uses exp, log and atan2, whose last bits may
// differ on another libm (README "Guarantees and non-guarantees"). A change that moves them on
// purpose regenerates them: `ccm run examples/data/camera.png -o X --no-images` and copy X.off
// to tests/data/camera.golden.off, then update the numbers below from X.json.
//
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/io.hpp"
#include "ccm/mesh_io.hpp"
#include "ccm/pipeline.hpp"
#include "support/run_command.hpp"
#include "support/data_paths.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace {

// The golden values of the default pipeline on examples/data/camera.png.
constexpr std::size_t kGoldenFaces = 373;
constexpr double kGoldenNrms = 5.886550996095379;       // percent, gray image
constexpr double kGoldenMinAngleDeg = 20.54133251963453;  // smallest angle over all faces
constexpr std::uint64_t kGoldenOffHash = 0x1be88907b91d1229;  // FNV-1a 64 of the OFF bytes

// FNV-1a, 64 bits (Fowler, Noll, Vo): xor each byte in, multiply by the FNV prime.
std::uint64_t fnv1a64(const std::string& bytes) {
    std::uint64_t h = 14695981039346656037ull;
    for (const unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::string read_text(const std::string& path) {
    std::vector<std::uint8_t> bytes;
    REQUIRE(ccm::read_file(path, bytes).ok());
    return std::string(bytes.begin(), bytes.end());
}

const std::string kPhoto = std::string(CCM_SOURCE_DIR) + "/examples/data/camera.png";

}  // namespace

TEST_CASE("goldens: the default pipeline on the bundled photo", "[goldens]") {
    ccm::Image image;
    REQUIRE(ccm::load_image(kPhoto, image).ok());
    ccm::PipelineResult r;
    REQUIRE(ccm::run_pipeline(image.view(), ccm::PipelineOptions{}, r).ok());
    std::string off;
    REQUIRE(ccm::write_off(r.polygons, off).ok());
    INFO("faces " << r.polygons.faces.size() << ", nRMS " << ccm::format_double(r.nrms)
                  << ", min angle " << ccm::format_double(r.min_angle_deg) << ", OFF hash "
                  << fnv1a64(off));
    CHECK(r.polygons.faces.size() == kGoldenFaces);
    CHECK(r.nrms == kGoldenNrms);  // same bits, not approximately
    CHECK(r.min_angle_deg == kGoldenMinAngleDeg);
    CHECK(fnv1a64(off) == kGoldenOffHash);
    CHECK(off == read_text(ccm::test_support::repo_data("camera.golden.off")));
}

TEST_CASE("goldens: the golden OFF file is the one the hash names", "[goldens]") {
    CHECK(fnv1a64(read_text(ccm::test_support::repo_data("camera.golden.off"))) == kGoldenOffHash);
}

#ifdef CCM_EXE
TEST_CASE("goldens: ccm run writes the golden OFF bytes", "[goldens]") {
    const std::string dir = ccm_test::make_temp_dir("goldens");
    const ccm_test::CommandResult run = ccm_test::run_command(
        ccm_test::shell_quote(CCM_EXE) + " run " + ccm_test::shell_quote(kPhoto) + " -o " +
        ccm_test::shell_quote(dir + "/camera") + " --no-images -Q");
    REQUIRE(run.exit_code == 0);
    CHECK(fnv1a64(read_text(dir + "/camera.off")) == kGoldenOffHash);
}
#endif
