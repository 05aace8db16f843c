// cli/cli_util.cpp — the helpers declared in cli/cli.hpp.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/cli.hpp"

#include "ccm/io.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace ccm::cli {

int fail(const char* command, const Status& status) {
    std::fprintf(stderr, "ccm%s%s: %s\n", *command ? " " : "", command, status.message.c_str());
    return kExitFailure;
}

int usage_error(const char* command, const std::string& message) {
    std::fprintf(stderr, "ccm%s%s: %s\n", *command ? " " : "", command, message.c_str());
    if (*command)
        std::fprintf(stderr, "try 'ccm help %s'\n", command);
    else
        std::fprintf(stderr, "try 'ccm --help'\n");
    return kExitUsage;
}

bool is_help(const char* arg) { return std::strcmp(arg, "-h") == 0 || std::strcmp(arg, "--help") == 0; }

int print_help(const char* help) {
    std::fputs(help, stdout);
    return kExitOk;
}

bool parse_double(const char* text, double& out) {
    // strtod follows the C locale, which ccm never changes; from_chars for double is not in
    // every standard library we support, so strtod with a full-consumption check it is.
    if (!text || !*text) return false;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(v)) return false;
    out = v;
    return true;
}

bool parse_int(const char* text, std::int64_t& out) {
    if (!text || !*text) return false;
    const char* end = text + std::strlen(text);
    std::int64_t v = 0;
    const auto r = std::from_chars(text, end, v);
    if (r.ec != std::errc() || r.ptr != end) return false;
    out = v;
    return true;
}

Status read_input(const std::string& path, std::vector<std::uint8_t>& bytes) {
    if (path != "-") return read_file(path, bytes);
    bytes.clear();
    unsigned char buffer[1 << 16];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, stdin)) > 0) bytes.insert(bytes.end(), buffer, buffer + n);
    if (std::ferror(stdin)) return Status::error(StatusCode::io_error, "<stdin>: read error");
    return Status::success();
}

Status write_output(const std::string& path, const void* data, std::size_t size) {
    if (path != "-") return write_file(path, data, size);
    if (std::fwrite(data, 1, size, stdout) != size || std::fflush(stdout) != 0)
        return Status::error(StatusCode::io_error, "<stdout>: write error");
    return Status::success();
}

int default_threads() {
    const unsigned cores = std::thread::hardware_concurrency();  // 0 when unknown
    return cores == 0 ? 1 : static_cast<int>(std::min(cores, 256u));
}

}  // namespace ccm::cli
