// cli/cmd_convert.cpp — `ccm convert [--gray] [--format FMT] IN OUT`: any image stb_image reads
// to PNG, PGM, PPM or PNM, with "-" for standard input / output.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/cli.hpp"

#include "ccm/image.hpp"
#include "ccm/io.hpp"

#include <cstring>
#include <string>
#include <vector>

namespace ccm::cli {

const char* const kHelpConvert =
    "usage: ccm convert [--gray] [--format png|pgm|ppm|pnm] IN OUT\n"
    "\n"
    "Reads any image stb_image can (PNG, JPEG, PGM/PPM, BMP, TGA, GIF first frame, PSD, HDR; 8 or\n"
    "16 bits) and writes it as PNG, PGM, PPM or PNM. The output format comes from --format, else\n"
    "from the extension of OUT (.png .pgm .ppm .pnm, any case). OUT '-' writes to standard output,\n"
    "as PNG unless --format says otherwise; IN '-' reads standard input. 16-bit input stays 16-bit;\n"
    "HDR is written as 8-bit (radiance 1.0 = 255, clamped).\n"
    "\n"
    "  --gray           convert to one gray channel first: 0.299 R + 0.587 G + 0.114 B (BT.601),\n"
    "                   rounded to nearest; alpha is dropped\n"
    "  --format FMT     output format: png, pgm (always gray), ppm (always colour), pnm (as is)\n"
    "  -h, --help       this text\n"
    "\n"
    "PNG keeps gray, gray+alpha, RGB and RGBA as they are; PGM/PPM drop alpha.\n"
    "Exit codes: 0 ok, 1 the image could not be read or written, 2 usage error.\n";

namespace {

std::string lower(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return s;
}

bool known_format(const std::string& f) { return f == "png" || f == "pgm" || f == "ppm" || f == "pnm"; }

std::string extension_of(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
    return lower(path.substr(dot + 1));
}

// The command line of `ccm convert`.
struct ConvertArgs {
    bool gray = false;
    std::string format;              ///< lower case; empty: from OUT's extension
    std::vector<std::string> paths;  ///< IN OUT
};

// The command line into `a`: -1 when it parses, else the exit code (help included).
int parse_convert_args(int argc, char** argv, ConvertArgs& a) {
    const char* const name = "convert";
    bool options_done = false;
    for (int i = 1; i < argc; ++i) {
        const char* arg = argv[i];
        if (options_done || arg[0] != '-' || std::strcmp(arg, "-") == 0) {
            a.paths.emplace_back(arg);
        } else if (std::strcmp(arg, "--") == 0) {
            options_done = true;
        } else if (is_help(arg)) {
            return print_help(kHelpConvert);
        } else if (std::strcmp(arg, "--gray") == 0) {
            a.gray = true;
        } else if (std::strcmp(arg, "--format") == 0 || std::strncmp(arg, "--format=", 9) == 0) {
            if (arg[8] == '=') {
                a.format = lower(arg + 9);
            } else {
                if (i + 1 >= argc) return usage_error(name, "--format needs a value (png, pgm, ppm or pnm)");
                a.format = lower(argv[++i]);
            }
            if (!known_format(a.format))
                return usage_error(name, "unknown format '" + a.format + "' (use png, pgm, ppm or pnm)");
        } else {
            return usage_error(name, std::string("unknown option '") + arg + "'");
        }
    }
    if (a.paths.size() != 2)
        return usage_error(name, "expected an input and an output file, got " + std::to_string(a.paths.size()) +
                                     " file argument(s)");
    return -1;
}

// Without --format: PNG for standard output, else OUT's extension. -1 when known, else the
// exit code.
int resolve_format(ConvertArgs& a) {
    const std::string& out = a.paths[1];
    if (!a.format.empty()) return -1;
    if (out == "-") {
        a.format = "png";
        return -1;
    }
    a.format = extension_of(out);
    if (!known_format(a.format))
        return usage_error("convert", out + ": cannot tell the output format from the extension "
                                            "(use .png, .pgm, .ppm, .pnm or --format)");
    return -1;
}

}  // namespace

int cmd_convert(int argc, char** argv) {
    const char* const name = "convert";
    ConvertArgs a;
    if (const int rc = parse_convert_args(argc, argv, a); rc != -1) return rc;
    if (const int rc = resolve_format(a); rc != -1) return rc;
    const std::string& in = a.paths[0];
    const std::string& out = a.paths[1];

    std::vector<std::uint8_t> bytes;
    Status s = read_input(in, bytes);
    if (!s) return fail(name, s);
    Image image;
    s = load_image_from_memory(bytes.data(), bytes.size(), image, Limits{}, in == "-" ? "<stdin>" : in.c_str());
    if (!s) return fail(name, s);
    bytes.clear();
    bytes.shrink_to_fit();
    if (a.gray && image.channels != 1) {
        Image g;
        s = to_gray(image.view(), g);
        if (!s) return fail(name, s);
        image = std::move(g);
    }
    std::vector<std::uint8_t> encoded;
    s = encode_image(image.view(), a.format, encoded);
    if (!s) return fail(name, Status::error(s.code, (out == "-" ? std::string("<stdout>") : out) + ": " + s.message));
    s = write_output(out, encoded.data(), encoded.size());
    if (!s) return fail(name, s);
    return kExitOk;
}

}  // namespace ccm::cli
