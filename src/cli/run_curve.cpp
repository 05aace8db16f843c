// cli/run_curve.cpp — the curve outputs of `ccm run --faces N1,N2,...` (run_curve.hpp).
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/run_curve.hpp"

#include "cli/cli.hpp"

#include "ccm/core.hpp"
#include "ccm/io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ccm::cli {

std::string curve_csv(const std::vector<CurveSeries>& series) {
    std::string out = "objective,target,faces,nrms,nrms_rgb\n";
    for (const CurveSeries& s : series) {
        for (const CurvePoint& p : s.points) {
            out += s.label + "," + std::to_string(p.target) + "," +
                   std::to_string(p.polygons.faces.size()) + "," + format_double(p.nrms) + "," +
                   (p.nrms_rgb >= 0 ? format_double(p.nrms_rgb) : std::string()) + "\n";
        }
    }
    return out;
}

namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

// "Nice" tick values covering [lo, hi]: 1, 2, 5 times powers of ten.
std::vector<double> ticks_125(double lo, double hi) {
    std::vector<double> t;
    for (double p = std::pow(10.0, std::floor(std::log10(lo))); p <= hi * 10; p *= 10) {
        for (double m : {1.0, 2.0, 5.0}) {
            if (m * p >= lo * 0.999 && m * p <= hi * 1.001) t.push_back(m * p);
        }
    }
    return t;
}

}  // namespace

bool parse_peer_points(const std::string& csv_text, const std::string& image, std::vector<PeerSeries>& out) {
    out.clear();
    std::vector<std::vector<std::string>> rows;
    std::size_t at = 0;
    while (at < csv_text.size()) {
        std::size_t end = csv_text.find('\n', at);
        if (end == std::string::npos) end = csv_text.size();
        std::string line = csv_text.substr(at, end - at);
        at = end + 1;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        rows.emplace_back();
        std::size_t from = 0;
        for (std::size_t comma; (comma = line.find(',', from)) != std::string::npos; from = comma + 1)
            rows.back().push_back(line.substr(from, comma - from));
        rows.back().push_back(line.substr(from));
    }
    if (rows.empty()) return false;
    const auto column = [&](const char* name) {
        const auto it = std::find(rows[0].begin(), rows[0].end(), name);
        return it == rows[0].end() ? rows[0].size() : static_cast<std::size_t>(it - rows[0].begin());
    };
    const std::size_t ci = column("image"), cm = column("method"), cc = column("count"), ce = column("nrms_gray");
    const std::size_t n = rows[0].size();
    if (ci == n || cm == n || cc == n || ce == n) return false;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const std::vector<std::string>& row = rows[r];
        if (row.size() != n) return false;
        if (row[ci] != image) continue;
        double faces = 0, nrms = 0;
        if (!parse_double(row[cc].c_str(), faces) || !parse_double(row[ce].c_str(), nrms)) return false;
        auto it = std::find_if(out.begin(), out.end(), [&](const PeerSeries& s) { return s.label == row[cm]; });
        if (it == out.end()) it = out.insert(out.end(), PeerSeries{row[cm], {}});
        it->points.push_back({faces, nrms});
    }
    return true;
}

namespace {

// The plot's frame: the page size, the margins around the axes, the ranges shown (log10 of
// faces on x, nRMS % on y), and the map from data to page coordinates.
struct CurvePlot {
    double W = 640, H = 420, L = 70, R = 20, T = 40, B = 60;
    double lx0 = 0, lx1 = 1, y0 = 0, y1 = 1;
    double X(double f) const { return L + (std::log10(f) - lx0) / (lx1 - lx0) * (W - L - R); }
    double Y(double e) const { return H - B - (e - y0) / (y1 - y0) * (H - T - B); }
};

// The ranges that hold every point of the series and the peers.
CurvePlot curve_plot(const std::vector<CurveSeries>& series, const std::vector<PeerSeries>& peers) {
    double fmin = 1e300, fmax = 0, emin = 1e300, emax = 0;
    const auto extend = [&](double f, double e) {
        fmin = std::min(fmin, f);
        fmax = std::max(fmax, f);
        emin = std::min(emin, e);
        emax = std::max(emax, e);
    };
    for (const CurveSeries& s : series)
        for (const CurvePoint& p : s.points)
            extend(static_cast<double>(std::max<std::size_t>(1, p.polygons.faces.size())), p.nrms);
    for (const PeerSeries& s : peers)
        for (const auto& p : s.points) extend(std::max(1.0, p.first), p.second);
    if (fmax == 0) fmin = 1, fmax = 10, emin = 0, emax = 1;
    // Pad the ranges so single points and flat curves still get an axis.
    CurvePlot plot;
    plot.lx0 = std::log10(fmin) - 0.1, plot.lx1 = std::log10(fmax) + 0.1;
    plot.y0 = std::max(0.0, emin - 0.1 * (emax - emin) - 0.2), plot.y1 = emax + 0.1 * (emax - emin) + 0.2;
    return plot;
}

// The SVG header, title, grid, tick labels, axis titles and the frame.
void draw_axes(const CurvePlot& p, const std::string& title, std::string& o) {
    const double W = p.W, H = p.H, L = p.L, R = p.R, T = p.T, B = p.B, y0 = p.y0, y1 = p.y1;
    o = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(W) + "\" height=\"" + num(H) +
        "\" viewBox=\"0 0 " + num(W) + " " + num(H) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    o += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    o += "<text x=\"" + num(W / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" + title +
         "</text>\n";
    o += "<g stroke=\"#ddd\">\n";
    const std::vector<double> xticks = ticks_125(std::pow(10.0, p.lx0), std::pow(10.0, p.lx1));
    for (double f : xticks)
        o += "<line x1=\"" + num(p.X(f)) + "\" y1=\"" + num(T) + "\" x2=\"" + num(p.X(f)) + "\" y2=\"" +
             num(H - B) + "\"/>\n";
    const double step = std::pow(10.0, std::floor(std::log10(std::max(1e-9, (y1 - y0) / 4))));
    const double ystep = (y1 - y0) / step > 8 ? 2 * step : step;
    for (double e = std::ceil(y0 / ystep) * ystep; e <= y1; e += ystep)
        o += "<line x1=\"" + num(L) + "\" y1=\"" + num(p.Y(e)) + "\" x2=\"" + num(W - R) + "\" y2=\"" +
             num(p.Y(e)) + "\"/>\n";
    o += "</g>\n<g fill=\"#333\">\n";
    for (double f : xticks)
        o += "<text x=\"" + num(p.X(f)) + "\" y=\"" + num(H - B + 18) + "\" text-anchor=\"middle\">" +
             std::to_string(static_cast<long long>(f)) + "</text>\n";
    for (double e = std::ceil(y0 / ystep) * ystep; e <= y1; e += ystep) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", std::round(e * 1000) / 1000);
        o += "<text x=\"" + num(L - 8) + "\" y=\"" + num(p.Y(e) + 4) + "\" text-anchor=\"end\">" + buf +
             "</text>\n";
    }
    o += "<text x=\"" + num((L + W - R) / 2) + "\" y=\"" + num(H - 18) +
         "\" text-anchor=\"middle\">faces (log scale)</text>\n";
    o += "<text transform=\"translate(18," + num((T + H - B) / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">nRMS % (gray, least-squares colours)</text>\n</g>\n";
    o += "<rect x=\"" + num(L) + "\" y=\"" + num(T) + "\" width=\"" + num(W - L - R) + "\" height=\"" +
         num(H - T - B) + "\" fill=\"none\" stroke=\"#333\"/>\n";
}

// Each series: filled markers joined by a line, in order of faces, and its legend entry.
void draw_series(const CurvePlot& p, const std::vector<CurveSeries>& series, std::string& o) {
    const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
    for (std::size_t k = 0; k < series.size(); ++k) {
        const std::string c = colours[k % 5];
        std::vector<const CurvePoint*> pts;
        for (const CurvePoint& q : series[k].points) pts.push_back(&q);
        std::sort(pts.begin(), pts.end(), [](const CurvePoint* a, const CurvePoint* b) {
            return a->polygons.faces.size() < b->polygons.faces.size();
        });
        std::string path;
        for (const CurvePoint* q : pts) {
            const double f = static_cast<double>(std::max<std::size_t>(1, q->polygons.faces.size()));
            path += (path.empty() ? "M" : " L") + num(p.X(f)) + " " + num(p.Y(q->nrms));
            o += "<circle cx=\"" + num(p.X(f)) + "\" cy=\"" + num(p.Y(q->nrms)) + "\" r=\"3.5\" fill=\"" + c +
                 "\"/>\n";
        }
        o += "<path d=\"" + path + "\" fill=\"none\" stroke=\"" + c + "\" stroke-width=\"2\"/>\n";
        const double ly = p.T + 18 + 18 * static_cast<double>(k);
        o += "<line x1=\"" + num(p.W - p.R - 130) + "\" y1=\"" + num(ly - 4) + "\" x2=\"" + num(p.W - p.R - 105) +
             "\" y2=\"" + num(ly - 4) + "\" stroke=\"" + c + "\" stroke-width=\"2\"/>\n";
        o += "<text x=\"" + num(p.W - p.R - 98) + "\" y=\"" + num(ly) + "\">" + series[k].label + "</text>\n";
    }
}

// The peers: hollow markers and a thin dashed line each, listed below the `listed` series.
void draw_peers(const CurvePlot& p, const std::vector<PeerSeries>& peers, std::size_t listed, std::string& o) {
    const char* peer_colours[] = {"#7f7f7f", "#bcbd22", "#17becf", "#8c564b", "#e377c2"};
    for (std::size_t k = 0; k < peers.size(); ++k) {
        const std::string c = peer_colours[k % 5];
        std::vector<std::pair<double, double>> pts = peers[k].points;
        std::sort(pts.begin(), pts.end());
        std::string path;
        for (const auto& q : pts) {
            const double f = std::max(1.0, q.first);
            path += (path.empty() ? "M" : " L") + num(p.X(f)) + " " + num(p.Y(q.second));
            o += "<rect x=\"" + num(p.X(f) - 3) + "\" y=\"" + num(p.Y(q.second) - 3) +
                 "\" width=\"6\" height=\"6\" fill=\"white\" stroke=\"" + c + "\" stroke-width=\"1.5\"/>\n";
        }
        o += "<path d=\"" + path + "\" fill=\"none\" stroke=\"" + c +
             "\" stroke-width=\"1\" stroke-dasharray=\"4 3\"/>\n";
        const double ly = p.T + 18 + 18 * static_cast<double>(listed + k);
        o += "<rect x=\"" + num(p.W - p.R - 120) + "\" y=\"" + num(ly - 7) +
             "\" width=\"6\" height=\"6\" fill=\"white\" stroke=\"" + c + "\" stroke-width=\"1.5\"/>\n";
        o += "<text x=\"" + num(p.W - p.R - 98) + "\" y=\"" + num(ly) + "\">" + peers[k].label + "</text>\n";
    }
}

}  // namespace

std::string curve_svg(const std::vector<CurveSeries>& series, const std::string& title,
                      const std::vector<PeerSeries>& peers) {
    const CurvePlot plot = curve_plot(series, peers);
    std::string o;
    draw_axes(plot, title, o);
    draw_series(plot, series, o);
    draw_peers(plot, peers, series.size(), o);
    o += "</svg>\n";
    return o;
}

}  // namespace ccm::cli
