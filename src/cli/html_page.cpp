// cli/html_page.cpp — the stage explorer page (html_page.hpp): every stage of the pipeline as an
// SVG layer over the photo, face details on hover, the run's JSON as a table, no network.
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "cli/html_page.hpp"

#include "ccm/io.hpp"
#include "ccm/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ccm::cli {

namespace {


std::string base64(const std::vector<std::uint8_t>& bytes) {
    static const char* const digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t b0 = bytes[i], b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0,
                            b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
        out += digits[(v >> 18) & 63];
        out += digits[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[v & 63] : '=';
    }
    return out;
}

Status png_data_uri(const ImageView& view, std::string& out) {
    Image u8;
    Status st = to_u8(view, u8);
    if (!st) return st;
    std::vector<std::uint8_t> png;
    st = encode_png(u8.view(), png);
    if (st) out = "data:image/png;base64," + base64(png);
    return st;
}

// Coordinates with 3 decimals (a thousandth of a pixel), locale-independent.
std::string num(double v, double unit = 1000.0) { return format_double(std::round(v * unit) / unit); }

std::string escape_html(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

// JSON inside <script>: "</" would end the element.
std::string script_safe(const std::string& json) {
    std::string out;
    for (std::size_t i = 0; i < json.size(); ++i) {
        out += json[i];
        if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += '\\';
    }
    return out;
}

std::string line_path(const std::vector<std::pair<Vec2, Vec2>>& lines) {
    std::string d;
    for (const auto& [a, b] : lines) d += "M" + num(a.x) + " " + num(a.y) + "L" + num(b.x) + " " + num(b.y);
    return d;
}

std::string hex_colour(const ColorFit& fit, std::size_t j) {
    const auto byte = [&](std::int32_t c) {
        const double v = fit.colors[j * fit.channels + (fit.channels == 3 ? c : 0)];
        return static_cast<int>(std::lround(std::clamp(v, 0.0, 255.0)));
    };
    static const char* const hex = "0123456789abcdef";
    std::string s = "#";
    for (std::int32_t c = 0; c < 3; ++c) {
        s += hex[byte(c) >> 4];
        s += hex[byte(c) & 15];
    }
    return s;
}

// Per face: the RMS of photo − reconstruction over its pixels, weighted by a_pj (0..255 scale).
std::vector<double> face_rms_errors(const ImageView& photo, const PipelineResult& r) {
    const ColorFit& fit = r.fit;
    const Coverage& cov = r.coverage;
    std::vector<double> sq(cov.face_count, 0.0), area(cov.face_count, 0.0);
    const double unit = photo.type == SampleType::u16 ? 1.0 / 257.0 : 1.0;
    const std::int32_t channels = fit.channels;
    for (std::int32_t y = 0; y < photo.height; ++y) {
        cov.for_each_pixel(y, [&](std::uint32_t ux, const PixelCoverage& pc) {
            const std::int32_t x = static_cast<std::int32_t>(ux);
            double e2 = 0.0;
            for (std::int32_t c = 0; c < channels; ++c) {
                double rec = 0.0;
                for (std::uint32_t k = 0; k < pc.count; ++k) rec += pc.areas[k] * fit.colors[pc.faces[k] * channels + c];
                const double sample = channels == 1 && photo.channels >= 3
                                          ? kLumaR * photo.at(x, y, 0) + kLumaG * photo.at(x, y, 1) + kLumaB * photo.at(x, y, 2)
                                          : photo.at(x, y, c);
                const double d = sample * unit - rec;
                e2 += d * d / channels;
            }
            for (std::uint32_t k = 0; k < pc.count; ++k) {
                sq[pc.faces[k]] += pc.areas[k] * e2;
                area[pc.faces[k]] += pc.areas[k];
            }
        });
    }
    for (std::size_t j = 0; j < sq.size(); ++j) sq[j] = area[j] > 0 ? std::sqrt(sq[j] / area[j]) : 0.0;
    return sq;
}

// [[area, "#rrggbb", [angles...], rms], ...] for the hover read-out.
std::string face_data_json(const ImageView& photo, const PipelineResult& r) {
    const std::vector<double> rms = face_rms_errors(photo, r);
    const PolygonMesh& m = r.polygons;
    std::string out = "[";
    for (std::size_t j = 0; j < m.faces.size(); ++j) {
        const auto& f = m.faces[j];
        std::string angles;
        for (std::size_t k = 0; k < f.size(); ++k) {
            const Vec2 v = m.vertices[f[k]];
            const Vec2 a = m.vertices[f[(k + f.size() - 1) % f.size()]] - v, b = m.vertices[f[(k + 1) % f.size()]] - v;
            angles += (k ? "," : "") + num(vector_angle(a, b) * 180.0 / kPi, 10.0);
        }
        out += (j ? ",[" : "[") + num(r.fit.face_areas[j], 100.0) + ",\"" + hex_colour(r.fit, j) + "\",[" + angles +
               "]," + num(rms[j], 100.0) + "]";
    }
    return out + "]";
}

std::string svg_layers(const PipelineResult& r, const PipelineOptions& options, const std::string& photo_uri,
                       const std::string& recon_uri) {
    const std::string w = std::to_string(r.width), h = std::to_string(r.height);
    std::string s = "<svg id=\"view\" viewBox=\"0 0 " + w + " " + h + "\" width=\"" + w + "\" height=\"" + h + "\">\n";
    s += "<image id=\"layer-photo\" href=\"" + photo_uri + "\" x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h +
         "\" style=\"image-rendering:pixelated\"/>\n";
    s += "<image id=\"layer-recon\" href=\"" + recon_uri + "\" x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h +
         "\" style=\"image-rendering:pixelated\"/>\n";
    s += "<g id=\"layer-faces\">\n";
    const PolygonMesh& m = r.polygons;
    for (std::size_t j = 0; j < m.faces.size(); ++j) {
        std::string pts;
        for (std::uint32_t v : m.faces[j]) pts += num(m.vertices[v].x) + "," + num(m.vertices[v].y) + " ";
        s += "<polygon data-i=\"" + std::to_string(j) + "\" points=\"" + pts + "\"/>\n";
    }
    s += "</g>\n";
    // Faces first, so the lines of G (a subset of the face edges) show on top of them; lines
    // let the mouse through to the faces (pointer-events: none).
    std::vector<std::pair<Vec2, Vec2>> lines;
    for (const Segment& seg : r.segments)  // LSD's frame has its origin at the centre of pixel (0, 0)
        lines.push_back({{seg.a.x + 0.5, seg.a.y + 0.5}, {seg.b.x + 0.5, seg.b.y + 0.5}});
    s += "<path id=\"layer-lsd\" class=\"ln\" stroke=\"#ffd400\" d=\"" + line_path(lines) + "\"/>\n";
    lines.clear();
    for (const auto& e : r.graph.segments) lines.push_back({r.graph.vertices[e[0]], r.graph.vertices[e[1]]});
    const std::string graph_d = line_path(lines);
    // The ε band: every point within Min Distance ε of G (a round-capped stroke of width 2ε).
    s += "<path id=\"layer-band\" fill=\"none\" stroke=\"#30c8ff\" stroke-opacity=\"0.3\" stroke-linecap=\"round\" "
         "stroke-linejoin=\"round\" stroke-width=\"" + num(2 * options.pslg.min_distance_px) + "\" d=\"" + graph_d + "\"/>\n";
    s += "<path id=\"layer-graph\" class=\"ln\" stroke=\"#30c8ff\" d=\"" + graph_d + "\"/>\n";
    lines.clear();
    const TriMesh& t = r.triangles;
    for (std::size_t i = 0; i < t.triangles.size(); ++i) {
        for (int k = 0; k < 3; ++k) {  // each edge once: from the triangle with the larger index, or the boundary
            const std::uint32_t n = t.neighbours[i][k];
            if (n != kNoIndex && n < i) continue;
            lines.push_back({t.vertices[t.triangles[i][(k + 1) % 3]], t.vertices[t.triangles[i][(k + 2) % 3]]});
        }
    }
    s += "<path id=\"layer-tri\" class=\"ln\" stroke=\"#7dff7d\" d=\"" + line_path(lines) + "\"/>\n";
    return s + "</svg>\n";
}

const char* const kStyle = R"(<style>
body{font:14px system-ui,sans-serif;margin:12px;background:#fafafa;color:#222}
#view{max-width:100%;height:auto;background:#000;display:block}
.ln{fill:none;stroke-width:1.5;vector-effect:non-scaling-stroke;pointer-events:none}
#layer-band{pointer-events:none}
#layer-faces polygon{fill:rgba(0,0,0,0);stroke:#ff3030;stroke-width:1;vector-effect:non-scaling-stroke;pointer-events:all}
#layer-faces polygon.hot{fill:rgba(255,255,255,0.35);stroke:#fff;stroke-width:2}
#controls label{margin-right:14px;white-space:nowrap}
#info{min-height:1.4em;font-family:monospace;margin:6px 0}
#status{font-family:monospace;color:#666}
table{border-collapse:collapse;font-family:monospace;font-size:12px}
td{border:1px solid #ccc;padding:1px 6px;vertical-align:top}
</style>
)";

const char* const kScript = R"(<script>
(function () {
  var status = document.getElementById('status');
  window.onerror = function (m) { status.textContent = 'error: ' + m; };
  var faces = JSON.parse(document.getElementById('face-data').textContent);
  var run = JSON.parse(document.getElementById('run-json').textContent);
  var info = document.getElementById('info');
  var faceLayer = document.getElementById('layer-faces');
  function show(i) {
    var f = faces[i];
    info.textContent = 'face ' + i + ': area ' + f[0] + ' px\u00b2, colour ' + f[1] + ', angles ' +
        f[2].join('\u00b0 ') + '\u00b0, rms error ' + f[3];
  }
  faceLayer.addEventListener('mouseover', function (e) {
    var i = e.target.getAttribute('data-i');
    if (i !== null) { show(+i); e.target.classList.add('hot'); }
  });
  faceLayer.addEventListener('mouseout', function (e) { e.target.classList.remove('hot'); });
  var boxes = Array.prototype.slice.call(document.querySelectorAll('input[data-layer]'));
  boxes.forEach(function (b) {
    var g = document.getElementById(b.getAttribute('data-layer'));
    function apply() { g.style.display = b.checked ? '' : 'none'; }
    b.addEventListener('change', apply);
    apply();
  });
  function table(obj) {
    var t = document.createElement('table');
    Object.keys(obj).forEach(function (k) {
      var tr = t.insertRow(), v = obj[k];
      tr.insertCell().textContent = k;
      var td = tr.insertCell();
      if (v !== null && typeof v === 'object') td.appendChild(table(v)); else td.textContent = String(v);
    });
    return t;
  }
  document.getElementById('json').appendChild(table(run));
  status.textContent = 'ready';
  if (location.hash !== '#selftest') return;
  var bad = [];
  boxes.forEach(function (b) {
    var g = document.getElementById(b.getAttribute('data-layer'));
    var before = getComputedStyle(g).display;
    b.click();
    var after = getComputedStyle(g).display;
    b.click();
    if (before === after || getComputedStyle(g).display !== before) bad.push(b.getAttribute('data-layer'));
  });
  var first = faceLayer.querySelector('[data-i]');
  first.dispatchEvent(new MouseEvent('mouseover', {bubbles: true}));
  if (info.textContent.indexOf('face 0: area') !== 0) bad.push('hover');
  if (document.querySelectorAll('#json td').length < 2) bad.push('json-table');
  status.textContent = bad.length ? 'selftest FAIL: ' + bad.join(' ')
      : 'selftest ok: ' + boxes.length + ' layers toggled, hover and table work';
})();
</script>
)";

}  // namespace

Status stage_explorer_html(const std::string& title, const Image& photo, const PipelineResult& r,
                           const PipelineOptions& options, const std::string& json, std::string& out) {
    out.clear();
    if (r.fit.colors.empty() || r.coverage.face_count != r.polygons.faces.size())
        return Status::error(StatusCode::invalid_argument, "the stage explorer needs the fitted colours");
    std::string photo_uri, recon_uri;
    Status st = png_data_uri(photo.view(), photo_uri);
    if (!st) return st;
    Image recon;
    st = render_mesh(r.polygons, r.width, r.height, r.fit.colors, r.fit.channels, r.width, r.height,
                     RenderOptions{}, recon);
    if (!st) return st;
    st = png_data_uri(recon.view(), recon_uri);
    if (!st) return st;
    const struct { const char* id; const char* label; bool on; } layers[] = {
        {"layer-photo", "photo", true},          {"layer-recon", "reconstruction", false},
        {"layer-lsd", "LSD segments", false},    {"layer-band", "\u03b5 band of G", false},
        {"layer-graph", "graph G", true},        {"layer-tri", "refined triangulation", false},
        {"layer-faces", "CCM faces", true},
    };
    out = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>ccm: " + escape_html(title) +
          "</title>\n" + kStyle + "</head><body>\n<h3>ccm stage explorer: " + escape_html(title) + "</h3>\n";
    out += "<div id=\"controls\">";
    for (const auto& l : layers)
        out += std::string("<label><input type=\"checkbox\" data-layer=\"") + l.id + "\"" + (l.on ? " checked" : "") +
               "> " + l.label + "</label>";
    out += "</div>\n<div id=\"info\">hover a face</div>\n";
    out += svg_layers(r, options, photo_uri, recon_uri);
    out += "<p id=\"status\">loading</p>\n<h4>run summary</h4>\n<div id=\"json\"></div>\n";
    out += "<script type=\"application/json\" id=\"run-json\">" + script_safe(json) + "</script>\n";
    out += "<script type=\"application/json\" id=\"face-data\">" + face_data_json(photo.view(), r) + "</script>\n";
    out += kScript;
    out += "</body></html>\n";
    return Status::success();
}

}  // namespace ccm::cli
