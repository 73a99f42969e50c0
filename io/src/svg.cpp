#include "hsig/io/svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

namespace hsig::io {

namespace {
double class_hue(std::size_t rank) { return std::fmod(360.0 * static_cast<double>(rank - 1) * 0.618034, 360.0); }
}  // namespace

std::string class_colour(std::size_t rank) {
  std::ostringstream s;
  s << "hsl(" << class_hue(rank) << ",80%,40%)";
  return s.str();
}

std::array<std::uint8_t, 3> class_rgb(std::size_t rank) {
  // HSL (h, 80 %, 40 %) to RGB, as CSS defines it.
  const double h = class_hue(rank) / 30.0, sat = 0.8, light = 0.4;
  const double a = sat * std::min(light, 1 - light);
  std::array<std::uint8_t, 3> out;
  const int n[3] = {0, 8, 4};
  for (int i = 0; i < 3; ++i) {
    const double k = std::fmod(n[i] + h, 12.0);
    const double v = light - a * std::max(-1.0, std::min({k - 3, 9 - k, 1.0}));
    out[i] = static_cast<std::uint8_t>(std::lround(255 * v));
  }
  return out;
}

namespace {

// `text` cut to at most `chars` characters (UTF-8 sequences kept whole), "..." marking the cut.
std::string shortened(const std::string& text, std::size_t chars) {
  std::size_t count = 0, at = 0;
  for (; at < text.size(); ++at)
    if ((static_cast<unsigned char>(text[at]) & 0xC0) != 0x80 && ++count > chars) break;
  if (at >= text.size()) return text;
  std::size_t cut = at;
  for (std::size_t back = 0; back < 3 && cut > 0; ++back) do
      --cut;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80);
  return text.substr(0, cut) + "...";
}

// The window of the picture that is drawn: all of it, or (cropped) the box of the paths, start and goal with a
// margin of 5 % of the picture's size (at least 3 units), within the picture.
struct Window {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

Window window_of(const SvgScene& sc, bool crop) {
  Window w{0, 0, double(sc.width), double(sc.height)};
  if (!crop) return w;
  double x0 = std::min(sc.start.first, sc.goal.first), x1 = std::max(sc.start.first, sc.goal.first);
  double y0 = std::min(sc.start.second, sc.goal.second), y1 = std::max(sc.start.second, sc.goal.second);
  for (const auto& p : sc.paths)
    for (const auto& [x, y] : p.points) {
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  const double margin = std::max(3.0, 0.05 * std::max(sc.width, sc.height));
  w.x0 = std::max(0.0, std::floor(x0 - margin));
  w.y0 = std::max(0.0, std::floor(y0 - margin));
  w.x1 = std::min(double(sc.width), std::ceil(x1 + margin));
  w.y1 = std::min(double(sc.height), std::ceil(y1 + margin));
  return w;
}

// The cells of the window: each layer as horizontal runs (one rect per run keeps large maps small).
void cell_layers(std::ostringstream& s, const SvgScene& sc, const Window& w) {
  const int cx0 = static_cast<int>(w.x0), cx1 = static_cast<int>(std::ceil(w.x1));
  const int cy0 = static_cast<int>(w.y0), cy1 = static_cast<int>(std::ceil(w.y1));
  for (const auto& layer : sc.layers) {
    if (layer.cells.size() != static_cast<std::size_t>(sc.width) * sc.height) continue;
    s << "<g fill=\"" << layer.fill << "\"" << (layer.opacity < 1 ? " fill-opacity=\"" : "");
    if (layer.opacity < 1) s << layer.opacity << "\"";
    s << " shape-rendering=\"crispEdges\">\n";
    for (int y = cy0; y < cy1; ++y)
      for (int x = cx0; x < cx1;) {
        auto on = [&](int xx) { return layer.cells[static_cast<std::size_t>(y) * sc.width + xx] != 0; };
        if (!on(x)) {
          ++x;
          continue;
        }
        int e = x;
        while (e < cx1 && on(e)) ++e;
        s << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << e - x << "\" height=\"1\"/>\n";
        x = e;
      }
    s << "</g>\n";
  }
}

// One path as polylines: runs of steps of one style (dashed where both ends lie in the collapsed region).
void path_lines(std::ostringstream& s, const SvgPath& p, const std::string& colour, double width, double opacity) {
  const auto& pts = p.points;
  const auto& in = p.in_region;
  auto polyline = [&](std::size_t a, std::size_t b, bool dashed) {
    s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << width << "\" stroke-opacity=\""
      << opacity << "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
    if (dashed) s << " stroke-dasharray=\"" << 2 * width << "," << 1.4 * width << "\"";
    s << " points=\"";
    for (std::size_t k = a; k < b; ++k) s << pts[k].first << "," << pts[k].second << " ";
    s << "\"><title>" << xml_escape(p.label) << "</title></polyline>\n";
  };
  if (pts.size() < 2) {
    polyline(0, pts.size(), false);
    return;
  }
  auto dashed = [&](std::size_t k) { return in.size() == pts.size() && in[k] && in[k + 1]; };
  for (std::size_t a = 0; a + 1 < pts.size();) {
    const bool d = dashed(a);
    std::size_t b = a + 1;  // steps a .. b - 1 share the style
    while (b + 1 < pts.size() && dashed(b) == d) ++b;
    polyline(a, b + 1, d);
    a = b;
  }
}

// The picture of the window at `px` pixels per unit, placed at (ox, oy) pixels: cells, segments, markers, the paths
// (`only`: one class over the first in grey; npos: all), start and goal.  Widths and sizes are in pixels, divided
// by the scale.
void picture(std::ostringstream& s, const SvgScene& sc, const Window& w, double px, double ox, double oy,
             const std::string& cells_id, std::size_t only) {
  s << "<svg x=\"" << ox << "\" y=\"" << oy << "\" width=\"" << w.width() * px << "\" height=\"" << w.height() * px
    << "\" viewBox=\"" << w.x0 << " " << w.y0 << " " << w.width() << " " << w.height() << "\">\n";
  s << "<rect x=\"" << w.x0 << "\" y=\"" << w.y0 << "\" width=\"" << w.width() << "\" height=\"" << w.height()
    << "\" fill=\"white\" stroke=\"#999\" stroke-width=\"" << 1 / px << "\"/>\n";
  s << "<use href=\"#" << cells_id << "\" xlink:href=\"#" << cells_id << "\"/>\n";
  const double u = 1 / px;  // one pixel in units
  if (only == static_cast<std::size_t>(-1)) {
    for (std::size_t i = 0; i < sc.paths.size(); ++i) path_lines(s, sc.paths[i], class_colour(i + 1), 2.2 * u, 0.85);
  } else {
    if (only != 0 && !sc.paths.empty()) path_lines(s, sc.paths[0], "#9a9a9a", 3.5 * u, 0.9);
    path_lines(s, sc.paths[only], class_colour(only + 1), 2.4 * u, 0.95);
  }
  const double r = (only == static_cast<std::size_t>(-1) ? 3.2 : 2.4) * u;
  s << "<g fill=\"#d22\" stroke=\"white\" stroke-width=\"" << 0.6 * u << "\">\n";
  for (const auto& m : sc.markers) s << "<circle cx=\"" << m.x << "\" cy=\"" << m.y << "\" r=\"" << r << "\"/>\n";
  s << "</g>\n";
  if (only == static_cast<std::size_t>(-1) && !sc.markers.empty()) {
    s << "<g font-family=\"sans-serif\" font-size=\"" << 9 * u << "\" fill=\"#a00\" stroke=\"white\" stroke-width=\""
      << 2.2 * u << "\" paint-order=\"stroke\">\n";
    for (const auto& m : sc.markers)
      s << "<text x=\"" << m.x + 1.4 * r << "\" y=\"" << m.y - 1.2 * r << "\">" << m.number << "</text>\n";
    s << "</g>\n";
  }
  const double er = 5 * u;
  s << "<g font-family=\"sans-serif\" font-size=\"" << 11 * u << "\" font-weight=\"bold\" stroke=\"white\" "
    << "stroke-width=\"" << 2.5 * u << "\" paint-order=\"stroke\">\n";
  for (const auto& [p, name, colour] : {std::tuple{sc.start, "start", "#1a1"}, std::tuple{sc.goal, "goal", "#22b"}}) {
    // The label inside the window: to the left of a marker near the right edge.
    const bool left = p.first > w.x0 + 0.8 * w.width();
    s << "<circle cx=\"" << p.first << "\" cy=\"" << p.second << "\" r=\"" << er << "\" fill=\"" << colour
      << "\"/>\n<text x=\"" << p.first + (left ? -1.3 : 1.3) * er << "\" y=\"" << p.second + 1.6 * er << "\" fill=\""
      << colour << "\"" << (left ? " text-anchor=\"end\"" : "") << ">" << name << "</text>\n";
  }
  s << "</g>\n</svg>\n";
}

}  // namespace

std::string scene_svg(const SvgScene& sc, const SvgOptions& options) {
  const Window w = window_of(sc, options.crop);
  const double px = 800.0 / std::max(w.width(), w.height());  // pixels per unit
  const double map_w = w.width() * px, map_h = w.height() * px;
  const double legend_x = map_w + 24, legend_w = 360;
  // The legend: classes, then layers, markers, start/goal and notes, one line each.
  // The title wrapped at spaces to about 44 characters a line.
  std::vector<std::string> title_lines{""};
  {
    std::istringstream words(sc.title);
    std::string word;
    while (words >> word) {
      if (!title_lines.back().empty() && title_lines.back().size() + 1 + word.size() > 44) title_lines.emplace_back();
      title_lines.back() += (title_lines.back().empty() ? "" : " ") + word;
    }
  }
  const std::size_t legend_lines = 1 + title_lines.size() + sc.paths.size() + sc.layers.size() + 4 + sc.notes.size();
  const double legend_h = 20.0 * legend_lines + 30;
  double height = std::max(map_h, legend_h) + 20;
  // Panels: small multiples in a grid of about 300 px each.
  const std::size_t n = options.panels ? sc.paths.size() : 0;
  const std::size_t cols = n ? static_cast<std::size_t>(std::ceil(std::sqrt(double(n)))) : 0;
  const double pp = 300.0 / std::max(w.width(), w.height());
  const double pw = w.width() * pp, ph = w.height() * pp, panels_top = height + 10;
  if (n) height = panels_top + std::ceil(double(n) / cols) * (ph + 48);
  const double width = std::max(legend_x + legend_w, cols * (pw + 16) + 16);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"" << width
    << "\" height=\"" << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<defs>\n<g id=\"cells\">\n";
  cell_layers(s, sc, w);
  if (!sc.segments.empty()) {
    s << "<g stroke=\"#c4c4c4\" stroke-width=\"" << 0.8 / px << "\">\n";
    for (const auto& g : sc.segments)
      s << "<line x1=\"" << g[0] << "\" y1=\"" << g[1] << "\" x2=\"" << g[2] << "\" y2=\"" << g[3] << "\"/>\n";
    s << "</g>\n";
  }
  if (!sc.skeleton.empty()) {
    s << "<g stroke=\"#111\" stroke-width=\"" << 1.2 / px << "\" stroke-dasharray=\"" << 4 / px << "," << 2.5 / px
      << "\" stroke-linecap=\"round\">\n";
    for (const auto& g : sc.skeleton)
      s << "<line x1=\"" << g[0] << "\" y1=\"" << g[1] << "\" x2=\"" << g[2] << "\" y2=\"" << g[3] << "\"/>\n";
    s << "</g>\n";
  }
  s << "</g>\n</defs>\n";
  picture(s, sc, w, px, 10, 10, "cells", static_cast<std::size_t>(-1));
  // Legend.
  double y = 28;
  const double lx = legend_x + 10;
  s << "<g class=\"legend\">\n";
  for (const auto& line : title_lines) {
    s << "<text x=\"" << lx << "\" y=\"" << y << "\" font-size=\"14\" font-weight=\"bold\">" << xml_escape(line)
      << "</text>\n";
    y += 18;
  }
  y += 4;
  for (std::size_t i = 0; i < sc.paths.size(); ++i, y += 20) {
    s << "<g class=\"legend-class\" data-rank=\"" << i + 1 << "\"";
    for (const auto& [k, v] : sc.paths[i].data) s << " data-" << k << "=\"" << xml_escape(v) << "\"";
    s << ">\n<line x1=\"" << lx << "\" x2=\"" << lx + 26 << "\" y1=\"" << y - 4 << "\" y2=\"" << y - 4 << "\" stroke=\""
      << class_colour(i + 1) << "\" stroke-width=\"3\"/>\n<text x=\"" << lx + 32 << "\" y=\"" << y << "\">"
      << xml_escape(shortened(sc.paths[i].label, 52)) << "<title>" << xml_escape(sc.paths[i].label)
      << "</title></text>\n</g>\n";
  }
  y += 6;
  for (const auto& layer : sc.layers) {
    if (layer.name.empty()) continue;
    s << "<rect x=\"" << lx << "\" y=\"" << y - 11 << "\" width=\"26\" height=\"12\" fill=\"" << layer.fill
      << "\" fill-opacity=\"" << layer.opacity << "\" stroke=\"#999\"/>\n<text x=\"" << lx + 32 << "\" y=\"" << y
      << "\">" << xml_escape(layer.name) << "</text>\n";
    y += 20;
  }
  if (!sc.markers.empty()) {
    s << "<circle cx=\"" << lx + 13 << "\" cy=\"" << y - 5 << "\" r=\"4\" fill=\"#d22\"/>\n<text x=\"" << lx + 32
      << "\" y=\"" << y << "\">obstacle i (its entry in the signatures)</text>\n";
    y += 20;
  }
  if (!sc.skeleton.empty()) {
    s << "<line x1=\"" << lx << "\" x2=\"" << lx + 26 << "\" y1=\"" << y - 4 << "\" y2=\"" << y - 4
      << "\" stroke=\"#111\" stroke-width=\"1.2\" stroke-dasharray=\"4,2.5\"/>\n<text x=\"" << lx + 32 << "\" y=\"" << y
      << "\">the skeleton (projected)</text>\n";
    y += 20;
  }
  s << "<circle cx=\"" << lx + 7 << "\" cy=\"" << y - 5 << "\" r=\"5\" fill=\"#1a1\"/><circle cx=\"" << lx + 21
    << "\" cy=\"" << y - 5 << "\" r=\"5\" fill=\"#22b\"/>\n<text x=\"" << lx + 32 << "\" y=\"" << y
    << "\">start, goal</text>\n";
  y += 20;
  for (const auto& note : sc.notes) {
    s << "<text x=\"" << lx << "\" y=\"" << y << "\" fill=\"#555\" font-size=\"11\">" << xml_escape(note)
      << "</text>\n";
    y += 18;
  }
  s << "</g>\n";
  for (std::size_t i = 0; i < n; ++i) {
    const double ox = 16 + (i % cols) * (pw + 16), oy = panels_top + (i / cols) * (ph + 48);
    // Two lines above the panel, each cut to the panel's width (about 6 px a character at 10 px).
    const std::size_t chars = static_cast<std::size_t>(std::max(12.0, pw / 6.0));
    const std::string first = i ? "class 1 in grey" : "", text = sc.paths[i].label;
    for (const auto& [line, dy] : {std::pair{text, 12.0}, std::pair{first, 25.0}})
      s << "<text x=\"" << ox << "\" y=\"" << oy + dy << "\" font-size=\"10\" fill=\""
        << (dy < 20 ? class_colour(i + 1) : std::string("#777")) << "\">" << xml_escape(shortened(line, chars))
        << "</text>\n";
    picture(s, sc, w, pp, ox, oy + 32, "cells", i);
  }
  s << "</svg>\n";
  return s.str();
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  return out;
}

namespace {

// A step of 1, 2 or 5 x 10^n giving at most `most` intervals over `span`.
double nice_step(double span, int most) {
  if (!(span > 0)) return 1;
  const double raw = span / most, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string tick_label(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

constexpr const char* kSeriesColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

}  // namespace

std::string plot_svg(const std::string& title, const std::string& x_label, const std::vector<PlotPanel>& panels) {
  const double left = 90, right = 170, top = 50, panel_h = 250, gap = 70, plot_w = 560;
  const double width = left + plot_w + right;
  const double height = top + panels.size() * (panel_h + gap) + 10;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  for (const auto& p : panels)
    for (const auto& ser : p.series)
      for (const auto& [x, y] : ser.points) {
        x_lo = std::min(x_lo, x);
        x_hi = std::max(x_hi, x);
      }
  if (!(x_lo <= x_hi)) x_lo = 0, x_hi = 1;
  if (x_hi - x_lo < 1) x_lo -= 0.5, x_hi += 0.5;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << left << "\" y=\"24\" font-size=\"15\" font-weight=\"bold\">" << xml_escape(title) << "</text>\n";
  const double x_step = nice_step(x_hi - x_lo, 10);
  for (std::size_t pi = 0; pi < panels.size(); ++pi) {
    const PlotPanel& p = panels[pi];
    const double y0 = top + pi * (panel_h + gap);  // the panel's top edge
    // The y range: decades on a log axis, a nice linear range otherwise.
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, floor_positive = lo;
    for (const auto& ser : p.series)
      for (const auto& [x, y] : ser.points) {
        lo = std::min(lo, y);
        hi = std::max(hi, y);
        if (y > 0) floor_positive = std::min(floor_positive, y);
      }
    if (!(lo <= hi)) lo = 0, hi = 1;
    double y_lo, y_hi;
    if (p.log_y) {
      if (!std::isfinite(floor_positive)) floor_positive = 1;
      y_lo = std::floor(std::log10(floor_positive));
      y_hi = std::max(y_lo + 1, std::ceil(std::log10(std::max(hi, floor_positive))));
    } else {
      const double st = nice_step(hi - std::min(lo, 0.0), 6);
      y_lo = std::floor(std::min(lo, 0.0) / st) * st;
      y_hi = std::max(y_lo + st, std::ceil(hi / st) * st);
    }
    auto Y = [&](double y) {
      const double v = p.log_y ? std::log10(std::max(y, std::pow(10.0, y_lo))) : y;
      return y0 + panel_h - (v - y_lo) / (y_hi - y_lo) * panel_h;
    };
    auto X = [&](double x) { return left + (x - x_lo) / (x_hi - x_lo) * plot_w; };
    s << "<text x=\"" << left << "\" y=\"" << y0 - 10 << "\" font-size=\"13\">" << xml_escape(p.title) << "</text>\n";
    s << "<rect x=\"" << left << "\" y=\"" << y0 << "\" width=\"" << plot_w << "\" height=\"" << panel_h
      << "\" fill=\"none\" stroke=\"#888\"/>\n";
    // Grid lines and tick labels.
    s << "<g stroke=\"#ddd\">\n";
    if (p.log_y)
      for (double d = y_lo; d <= y_hi + 1e-9; d += 1) {
        const double yy = y0 + panel_h - (d - y_lo) / (y_hi - y_lo) * panel_h;
        s << "<line x1=\"" << left << "\" x2=\"" << left + plot_w << "\" y1=\"" << yy << "\" y2=\"" << yy << "\"/>\n";
      }
    else
      for (double v = y_lo, st = nice_step(y_hi - y_lo, 6); v <= y_hi + 1e-9 * st; v += st)
        s << "<line x1=\"" << left << "\" x2=\"" << left + plot_w << "\" y1=\"" << Y(v) << "\" y2=\"" << Y(v)
          << "\"/>\n";
    for (double x = std::ceil(x_lo / x_step) * x_step; x <= x_hi + 1e-9; x += x_step)
      s << "<line y1=\"" << y0 << "\" y2=\"" << y0 + panel_h << "\" x1=\"" << X(x) << "\" x2=\"" << X(x) << "\"/>\n";
    s << "</g>\n<g fill=\"#333\">\n";
    if (p.log_y)
      for (double d = y_lo; d <= y_hi + 1e-9; d += 1)
        s << "<text x=\"" << left - 6 << "\" y=\"" << y0 + panel_h - (d - y_lo) / (y_hi - y_lo) * panel_h + 4
          << "\" text-anchor=\"end\">1e" << static_cast<int>(d) << "</text>\n";
    else
      for (double v = y_lo, st = nice_step(y_hi - y_lo, 6); v <= y_hi + 1e-9 * st; v += st)
        s << "<text x=\"" << left - 6 << "\" y=\"" << Y(v) + 4 << "\" text-anchor=\"end\">" << tick_label(v)
          << "</text>\n";
    for (double x = std::ceil(x_lo / x_step) * x_step; x <= x_hi + 1e-9; x += x_step)
      s << "<text x=\"" << X(x) << "\" y=\"" << y0 + panel_h + 16 << "\" text-anchor=\"middle\">" << tick_label(x)
        << "</text>\n";
    s << "<text x=\"" << left + plot_w / 2 << "\" y=\"" << y0 + panel_h + 34 << "\" text-anchor=\"middle\">"
      << xml_escape(x_label) << "</text>\n";
    s << "<text transform=\"translate(" << left - 62 << "," << y0 + panel_h / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(p.y_label) << "</text>\n</g>\n";
    // The series: points, then the median line per x, then the legend entry.
    for (std::size_t si = 0; si < p.series.size(); ++si) {
      const auto& ser = p.series[si];
      const char* colour = kSeriesColours[si % (sizeof kSeriesColours / sizeof *kSeriesColours)];
      std::map<double, std::vector<double>> by_x;
      s << "<g fill=\"" << colour << "\" fill-opacity=\"0.35\">\n";
      for (const auto& [x, y] : ser.points) {
        by_x[x].push_back(y);
        s << "<circle cx=\"" << X(x) << "\" cy=\"" << Y(y) << "\" r=\"2.2\"/>\n";
      }
      s << "</g>\n<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
      for (auto& [x, ys] : by_x) {
        std::sort(ys.begin(), ys.end());
        const std::size_t n = ys.size();
        const double median = n % 2 ? ys[n / 2] : 0.5 * (ys[n / 2 - 1] + ys[n / 2]);
        s << X(x) << "," << Y(median) << " ";
      }
      s << "\"/>\n";
      const double ly = y0 + 16 + 20 * si;
      s << "<line x1=\"" << left + plot_w + 14 << "\" x2=\"" << left + plot_w + 38 << "\" y1=\"" << ly - 4 << "\" y2=\""
        << ly - 4 << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n<text x=\"" << left + plot_w + 44
        << "\" y=\"" << ly << "\">" << xml_escape(ser.label) << "</text>\n";
    }
    if (!p.series.empty())
      s << "<text x=\"" << left + plot_w + 14 << "\" y=\"" << y0 + 16 + 20 * p.series.size() + 6
        << "\" fill=\"#666\" font-size=\"10\">line: median per x</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace hsig::io
