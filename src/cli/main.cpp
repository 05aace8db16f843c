// cli/main.cpp — the `ccm` command: dispatches to a subcommand, prints help and version.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/version.hpp"
#include "cli/cli.hpp"

#include <cstdio>
#include <cstring>
#include <new>

namespace {

using ccm::cli::Command;

const Command kCommands[] = {
    {"run", "image -> convex superpixel mesh, colours, error and renders", ccm::cli::kHelpRun,
     ccm::cli::cmd_run},
    {"lsd", "line segments (LSD 1.6 compatible options and output)", ccm::cli::kHelpLsd,
     ccm::cli::cmd_lsd},
    {"tri", "quality constrained Delaunay triangulation (Triangle-compatible files and switches)",
     ccm::cli::kHelpTri, ccm::cli::cmd_tri},
    {"eval", "colours, nRMS and renders of any polygon mesh on an image", ccm::cli::kHelpEval,
     ccm::cli::cmd_eval},
    {"convert", "convert an image to PNG / PGM / PPM", ccm::cli::kHelpConvert,
     ccm::cli::cmd_convert},
};

const Command* find_command(const char* name) {
    for (const Command& c : kCommands)
        if (std::strcmp(c.name, name) == 0) return &c;
    return nullptr;
}

void print_usage(std::FILE* out) {
    std::fprintf(out,
                 "ccm %s - resolution-independent superpixels: convex constrained meshes\n\n"
                 "usage: ccm COMMAND [options] ...\n"
                 "       ccm help COMMAND     full help of a command\n"
                 "       ccm --version\n\ncommands:\n",
                 CCM_VERSION_STRING);
    for (const Command& c : kCommands) std::fprintf(out, "  %-8s %s\n", c.name, c.summary);
    std::fprintf(out, "\nexit codes: 0 ok, 1 failure (message on stderr), 2 usage error\n");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        print_usage(stderr);
        return ccm::cli::kExitUsage;
    }
    const char* first = argv[1];
    if (ccm::cli::is_help(first)) {
        print_usage(stdout);
        return ccm::cli::kExitOk;
    }
    if (std::strcmp(first, "--version") == 0 || std::strcmp(first, "-v") == 0) {
        std::printf("ccm %s\n", CCM_VERSION_STRING);
        return ccm::cli::kExitOk;
    }
    if (std::strcmp(first, "help") == 0) {
        if (argc == 2) {
            print_usage(stdout);
            return ccm::cli::kExitOk;
        }
        const Command* c = find_command(argv[2]);
        if (!c) return ccm::cli::usage_error("help", std::string("unknown command '") + argv[2] + "'");
        return ccm::cli::print_help(c->help);
    }
    const Command* c = find_command(first);
    if (!c) {
        if (first[0] == '-')
            return ccm::cli::usage_error("", std::string("unknown option '") + first + "'");
        return ccm::cli::usage_error("", std::string("unknown command '") + first + "'");
    }
    ccm::cli::keep_freed_blocks_for_reuse();
#if defined(__cpp_exceptions)
    // Out of memory in any command: a message and the failure code instead of an abort.
    // (`ccm run` catches it per image first, so the other images of a directory still run.)
    try {
        return c->run(argc - 1, argv + 1);
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "ccm %s: out of memory\n", c->name);
        return ccm::cli::kExitFailure;
    }
#else
    return c->run(argc - 1, argv + 1);
#endif
}
