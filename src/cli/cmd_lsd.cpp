// cli/cmd_lsd.cpp — `ccm lsd`: the line segment detector as a drop-in for LSD 1.6's command
// (same option letters, defaults and text output, so the two can be diffed), on any image
// ccm::load_image reads.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/cli.hpp"

#include "ccm/io.hpp"
#include "ccm/lsd.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace ccm::cli {

const char* const kHelpLsd =
    "usage: ccm lsd [options] IMAGE OUT.txt\n"
    "\n"
    "Line Segment Detector (Grompone von Gioi et al., IPOL 2012), compatible with LSD 1.6:\n"
    "same options, defaults and output. IMAGE is any image ccm reads (PNG, JPEG, PGM/PPM, BMP,\n"
    "TGA, GIF, PSD, HDR); colour is converted to gray (BT.601 luma), 16-bit is read on the\n"
    "8-bit scale. '-' reads IMAGE from standard input / writes OUT.txt to standard output.\n"
    "\n"
    "OUT.txt has one segment per line, 'x1 y1 x2 y2 width p -log10(NFA)', in pixels of IMAGE\n"
    "with the origin at the centre of pixel (0,0) (LSD 1.6's convention; add 0.5 for pixel\n"
    "corners).\n"
    "\n"
    "options:\n"
    "  -s scale      scale the image by Gaussian sub-sampling first            (0.8)\n"
    "  -c sigma_coef Gaussian sigma = sigma_coef / scale                        (0.6)\n"
    "  -q quant      bound to the quantisation error on the gradient norm       (2.0)\n"
    "  -a ang_th     gradient angle tolerance, degrees                          (22.5)\n"
    "  -e log_eps    detection threshold: -log10(NFA) > log_eps                 (0.0)\n"
    "  -d density_th minimal density of region points in a rectangle            (0.7)\n"
    "  -b n_bins     bins of the pseudo-ordering of gradient norms              (1024)\n"
    "  -R reg.pgm    region image: pixel value i = pixel used by segment i, 0 =\n"
    "                none; ASCII PGM (P2) of the scaled image's size\n"
    "  -P out.eps    draw the segments as Encapsulated PostScript\n"
    "  -S out.svg    draw the segments as SVG\n"
    "  -W width      line width in the EPS and SVG drawings                    (1.5)\n"
    "  --threads N   threads for the sub-sampling and the gradient; same output\n"
    "                for any N (not in LSD 1.6)                      (every core)\n"
    "  -h, --help    this text\n"
    "\n"
    "exit codes: 0 ok, 1 failure (message on stderr), 2 usage error\n";

namespace {

constexpr const char* kName = "lsd";

std::string format_segments(const std::vector<Segment>& segs) {
    std::string out;
    out.reserve(segs.size() * 72);
    char line[256];
    for (const Segment& s : segs) {
        const int n = std::snprintf(line, sizeof line, "%f %f %f %f %f %f %f\n", s.a.x, s.a.y,
                                    s.b.x, s.b.y, s.width, s.p, s.log_nfa);
        if (n > 0) out.append(line, static_cast<std::size_t>(std::min<int>(n, sizeof line - 1)));
    }
    return out;
}

std::string format_region_pgm(const LsdRegionImage& r) {
    std::int32_t max_label = 1;
    for (std::int32_t v : r.labels) max_label = std::max(max_label, v);
    max_label = std::min<std::int32_t>(max_label, 65535);  // PGM's largest maxval
    std::string out = "P2\n" + std::to_string(r.width) + " " + std::to_string(r.height) + "\n" +
                      std::to_string(max_label) + "\n";
    for (std::int32_t y = 0; y < r.height; ++y) {
        for (std::int32_t x = 0; x < r.width; ++x) {
            const std::int32_t v =
                std::min(r.labels[static_cast<std::size_t>(y) * r.width + x], max_label);
            out += std::to_string(v);
            out += (x + 1 == r.width) ? '\n' : ' ';
        }
    }
    return out;
}

std::string format_eps(const std::vector<Segment>& segs, std::int32_t w, std::int32_t h,
                       double line_width) {
    std::string out = "%!PS-Adobe-3.0 EPSF-3.0\n%%BoundingBox: 0 0 " + std::to_string(w) + " " +
                      std::to_string(h) + "\n%%Creator: ccm lsd\n%%EndComments\n";
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.3f setlinewidth\n1 setlinecap\n", line_width);
    out += buf;
    // PostScript's y goes up; the drawing is in pixel-corner coordinates (+0.5).
    for (const Segment& s : segs) {
        std::snprintf(buf, sizeof buf, "newpath %f %f moveto %f %f lineto stroke\n", s.a.x + 0.5,
                      h - (s.a.y + 0.5), s.b.x + 0.5, h - (s.b.y + 0.5));
        out += buf;
    }
    out += "showpage\n%%EOF\n";
    return out;
}

std::string format_svg(const std::vector<Segment>& segs, std::int32_t w, std::int32_t h,
                       double line_width) {
    SvgWriter svg(w, h);
    for (const Segment& s : segs)
        svg.line({s.a.x + 0.5, s.a.y + 0.5}, {s.b.x + 0.5, s.b.y + 0.5}, Rgb8{0, 0, 0}, line_width);
    return svg.finish();
}

// The command line of `ccm lsd`.
struct LsdArgs {
    LsdOptions opt;
    std::vector<std::string> positional;  ///< IMAGE OUT.txt
    std::string reg_path, eps_path, svg_path;
    double line_width = 1.5;
};

// --threads N (argv[i] is "--threads"): -1 when it parses, else the exit code.
int parse_threads(int argc, char** argv, int& i, LsdArgs& a) {
    std::int64_t t = 0;
    if (i + 1 >= argc || !parse_int(argv[i + 1], t) || t < 1 || t > 256)
        return usage_error(kName, "--threads needs an integer in [1, 256]");
    a.opt.threads = static_cast<int>(t);
    ++i;
    return -1;
}

// LSD 1.6's one-letter option ("-s") with its value `v`: -1 when it parses, else the exit code.
int parse_letter_option(const char* option, const char* v, LsdArgs& args) {
    const char letter = option[1];
    if (letter == 'R' || letter == 'P' || letter == 'S') {
        (letter == 'R' ? args.reg_path : letter == 'P' ? args.eps_path : args.svg_path) = v;
        return -1;
    }
    if (letter == 'b') {
        std::int64_t bins = 0;
        if (!parse_int(v, bins) || bins <= 0 || bins > (std::int64_t{1} << 30))
            return usage_error(kName, std::string("-b needs a positive integer, not '") + v + "'");
        args.opt.n_bins = static_cast<int>(bins);
        return -1;
    }
    double d = 0.0;
    if (!parse_double(v, d))
        return usage_error(kName, std::string("option ") + option + " needs a number, not '" + v + "'");
    LsdOptions& opt = args.opt;
    switch (letter) {
        case 's': opt.scale = d; break;
        case 'c': opt.sigma_scale = d; break;
        case 'q': opt.quant = d; break;
        case 'a': opt.angle_tolerance_deg = d; break;
        case 'e': opt.log_eps = d; break;
        case 'd': opt.density_threshold = d; break;
        case 'W': args.line_width = d; break;
        default: break;
    }
    return -1;
}

// The command line into `args`: -1 when it parses, else the exit code (help included).
int parse_lsd_args(int argc, char** argv, LsdArgs& args) {
    for (int i = 1; i < argc; ++i) {
        const char* a = argv[i];
        if (is_help(a)) return print_help(kHelpLsd);
        if (a[0] != '-' || a[1] == '\0') {
            args.positional.push_back(a);
            continue;
        }
        if (std::strcmp(a, "--threads") == 0) {
            if (const int rc = parse_threads(argc, argv, i, args); rc != -1) return rc;
            continue;
        }
        if (a[2] != '\0' || !std::strchr("scqaedbRPSW", a[1]))
            return usage_error(kName, std::string("unknown option '") + a + "'");
        if (i + 1 >= argc) return usage_error(kName, std::string("option ") + a + " needs a value");
        const char* v = argv[++i];
        if (const int rc = parse_letter_option(a, v, args); rc != -1) return rc;
    }
    if (args.positional.size() != 2)
        return usage_error(kName, "expected IMAGE and OUT.txt, got " + std::to_string(args.positional.size()) +
                                      " file argument(s)");
    if (!(args.line_width > 0.0)) return usage_error(kName, "-W needs a positive width");
    return -1;
}

// OUT.txt, and the region image, EPS and SVG drawings when asked.
Status write_lsd_outputs(const LsdArgs& a, const std::vector<Segment>& segs, const LsdRegionImage& region,
                         const Image& image) {
    Status st = write_output(a.positional[1], format_segments(segs));
    if (!st.ok()) return st;
    if (!a.reg_path.empty()) {
        st = write_output(a.reg_path, format_region_pgm(region));
        if (!st.ok()) return st;
    }
    if (!a.eps_path.empty()) {
        st = write_output(a.eps_path, format_eps(segs, image.width, image.height, a.line_width));
        if (!st.ok()) return st;
    }
    if (!a.svg_path.empty()) st = write_output(a.svg_path, format_svg(segs, image.width, image.height, a.line_width));
    return st;
}

}  // namespace

int cmd_lsd(int argc, char** argv) {
    LsdArgs a;
    a.opt.threads = default_threads();
    if (const int rc = parse_lsd_args(argc, argv, a); rc != -1) return rc;
    const std::string& in_path = a.positional[0];

    std::vector<std::uint8_t> bytes;
    Status st = read_input(in_path, bytes);
    if (!st.ok()) return fail(kName, st);
    Image image;
    const std::string name = in_path == "-" ? std::string("<stdin>") : in_path;
    st = load_image_from_memory(bytes.data(), bytes.size(), image, a.opt.limits, name.c_str());
    if (!st.ok()) return fail(kName, st);
    bytes = std::vector<std::uint8_t>{};  // released (assigning {} would keep the capacity)

    std::vector<Segment> segs;
    LsdWorkspace ws;
    LsdRegionImage region;
    st = detect_segments(image.view(), a.opt, segs, ws, a.reg_path.empty() ? nullptr : &region);
    if (!st.ok()) return fail(kName, Status::error(st.code, name + ": " + st.message));
    st = write_lsd_outputs(a, segs, region, image);
    if (!st.ok()) return fail(kName, st);
    return kExitOk;
}

}  // namespace ccm::cli
