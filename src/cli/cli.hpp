// cli/cli.hpp — what the subcommands of the `ccm` executable share: the command table, and the
// few helpers that turn arguments into values and a Status into a message and an exit code.
// Only src/cli prints. Exit codes: 0 ok, 1 runtime failure, 2 usage error.
// SPDX-License-Identifier: MIT
#pragma once

#include "ccm/core.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ccm::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

/// A subcommand: argv[0] is the subcommand's own name, argv[1..] its arguments.
struct Command {
    const char* name;
    const char* summary;  ///< one line for `ccm --help`
    const char* help;     ///< the full text for `ccm help NAME` and `ccm NAME --help`
    int (*run)(int argc, char** argv);
};

// Each subcommand lives in src/cli/cmd_<name>.cpp and defines these two.
int cmd_convert(int argc, char** argv);
int cmd_lsd(int argc, char** argv);
int cmd_tri(int argc, char** argv);
int cmd_eval(int argc, char** argv);
int cmd_run(int argc, char** argv);
extern const char* const kHelpConvert;
extern const char* const kHelpLsd;
extern const char* const kHelpTri;
extern const char* const kHelpEval;
extern const char* const kHelpRun;

/// Prints "ccm <command>: <message>" to stderr and returns kExitFailure.
int fail(const char* command, const Status& status);
/// Prints "ccm <command>: <message>" and a pointer to `ccm help <command>`; returns kExitUsage.
int usage_error(const char* command, const std::string& message);
/// True when `arg` is -h or --help.
bool is_help(const char* arg);
/// Prints the help text of `command` to stdout; returns kExitOk.
int print_help(const char* help);

/// Strict number parsing: the whole string must be a finite number (no trailing junk).
bool parse_double(const char* text, double& out);
bool parse_int(const char* text, std::int64_t& out);
/// The default of --threads: every core the system reports (at least 1).
int default_threads();
/// Has glibc's malloc keep the blocks of under 4 MiB it frees, for the next stage to reuse
/// (large_pages.cpp, docs/threads.md#memory-and-page-faults); called once, before a command
/// runs. Elsewhere (another C library, sanitizer builds) it does nothing.
void keep_freed_blocks_for_reuse();

/// Reads a file, or standard input when `path` is "-".
Status read_input(const std::string& path, std::vector<std::uint8_t>& bytes);
/// Writes a file (atomically, see ccm::write_file), or standard output when `path` is "-".
Status write_output(const std::string& path, const void* data, std::size_t size);
inline Status write_output(const std::string& path, const std::string& text) {
    return write_output(path, text.data(), text.size());
}

}  // namespace ccm::cli
