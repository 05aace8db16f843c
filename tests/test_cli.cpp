// tests/test_cli.cpp — the `ccm` executable's dispatcher: help, version, exit codes.
// SPDX-License-Identifier: MIT
#include "catch2/catch.hpp"

#include "ccm/version.hpp"
#include "cli/sanitized.hpp"
#include "support/run_command.hpp"

#include <cstdio>
#include <string>

#ifdef CCM_EXE

using ccm_test::run_command;
using ccm_test::shell_quote;

namespace {
std::string ccm(const std::string& args) { return shell_quote(CCM_EXE) + " " + args; }
}  // namespace

TEST_CASE("ccm --version prints the version from version.hpp", "[cli]") {
    const auto r = run_command(ccm("--version"));
    CHECK(r.exit_code == 0);
    CHECK(r.output == std::string("ccm ") + CCM_VERSION_STRING + "\n");
}

TEST_CASE("ccm --help lists every subcommand and exits 0", "[cli]") {
    const auto r = run_command(ccm("--help"));
    CHECK(r.exit_code == 0);
    for (const char* name : {"run", "lsd", "tri", "eval", "convert"})
        CHECK(r.output.find(std::string("  ") + name + " ") != std::string::npos);
}

TEST_CASE("ccm help SUBCOMMAND prints that subcommand's help", "[cli]") {
    for (const char* name : {"run", "lsd", "tri", "eval", "convert"}) {
        const auto r = run_command(ccm(std::string("help ") + name));
        CHECK(r.exit_code == 0);
        CHECK(r.output.find(std::string("ccm ") + name) != std::string::npos);
    }
}

TEST_CASE("usage errors exit with code 2 and say what was wrong", "[cli]") {
    auto r = run_command(ccm(""), true);
    CHECK(r.exit_code == 2);
    r = run_command(ccm("--no-such-option"), true);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("--no-such-option") != std::string::npos);
    r = run_command(ccm("frobnicate"), true);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("frobnicate") != std::string::npos);
    r = run_command(ccm("help frobnicate"), true);
    CHECK(r.exit_code == 2);
    for (const char* name : {"run", "lsd", "tri", "eval", "convert"}) {
        r = run_command(ccm(std::string(name) + " --no-such-option"), true);
        INFO(name);
        CHECK(r.exit_code == 2);
    }
}


// Out of memory: an address-space limit (ulimit -v) below what a 64-megapixel run needs. The
// run fails with a message and exit code 1 instead of aborting, and the other image of the
// directory is still processed. Not in sanitizer builds, whose runtimes reserve far more address
// space than the limit; not without exceptions, where a failed allocation ends the program.
#if defined(__cpp_exceptions) && !defined(CCM_SANITIZED) && defined(__linux__)
TEST_CASE("ccm run: out of memory fails the image with a message, the others still run", "[cli]") {
    const std::string dir = ccm_test::make_temp_dir("cli_oom");
    const std::string in = dir + "/in";
    REQUIRE(run_command("mkdir -p " + shell_quote(in)).exit_code == 0);
    // An 8000 x 8000 black PGM (a header, then zeros from head -c), and a 64 x 64 one with a
    // vertical edge.
    REQUIRE(run_command("{ printf 'P5\\n8000 8000\\n255\\n'; head -c 64000000 /dev/zero; } > " +
                        shell_quote(in + "/b_big.pgm")).exit_code == 0);
    std::string small = "P5\n64 64\n255\n";
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) small += static_cast<char>(x < 32 ? 40 : 200);
    {
        std::FILE* f = std::fopen((in + "/a_small.pgm").c_str(), "wb");
        REQUIRE(f != nullptr);
        REQUIRE(std::fwrite(small.data(), 1, small.size(), f) == small.size());
        std::fclose(f);
    }
    const std::string limited = "ulimit -v 250000 && exec ";
    const auto one = run_command("sh -c " + shell_quote(limited + ccm("run " + shell_quote(in + "/b_big.pgm") +
                                                                     " -o " + shell_quote(dir + "/big") + " -Q")),
                                 true);
    CHECK(one.exit_code == 1);
    CHECK(one.output.find("out of memory") != std::string::npos);
    const auto all = run_command("sh -c " + shell_quote(limited + ccm("run " + shell_quote(in) + " -o " +
                                                                     shell_quote(dir + "/out") + " -Q --no-images")),
                                 true);
    CHECK(all.exit_code == 1);
    CHECK(all.output.find("b_big.pgm: out of memory") != std::string::npos);
    CHECK(run_command("test -s " + shell_quote(dir + "/out/a_small.off")).exit_code == 0);
    run_command("rm -rf " + shell_quote(dir));
}
#endif

#endif  // CCM_EXE
