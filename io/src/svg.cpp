#include "hsig/io/svg.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hsig::io {

std::string grid_paths_svg(const kernel::Grid2D& grid, const std::vector<std::pair<int, int>>& points,
                           const std::vector<SvgPath>& paths, std::pair<int, int> start, std::pair<int, int> goal,
                           const std::vector<std::uint8_t>& region) {
  const double scale = std::max(1.0, 800.0 / std::max(grid.width, grid.height));
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << grid.width * scale << "\" height=\""
    << grid.height * scale << "\" viewBox=\"0 0 " << grid.width << " " << grid.height << "\">\n";
  s << "<rect width=\"" << grid.width << "\" height=\"" << grid.height << "\" fill=\"white\"/>\n";
  // Cells as horizontal runs (one rect per run keeps large maps small): the collapsed region, then the obstacles.
  auto runs = [&](const char* fill, auto&& member) {
    s << "<g fill=\"" << fill << "\" shape-rendering=\"crispEdges\">\n";
    for (int y = 0; y < grid.height; ++y)
      for (int x = 0; x < grid.width;) {
        if (!member(x, y)) {
          ++x;
          continue;
        }
        int e = x;
        while (e < grid.width && member(e, y)) ++e;
        s << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << e - x << "\" height=\"1\"/>\n";
        x = e;
      }
    s << "</g>\n";
  };
  const bool has_region = region.size() == grid.occupied.size();
  if (has_region)
    runs("#f7e08a", [&](int x, int y) { return region[static_cast<std::size_t>(y) * grid.width + x] != 0; });
  runs("#444", [&](int x, int y) { return grid.at(x, y); });
  for (const auto& [x, y] : points)
    s << "<circle cx=\"" << x + 0.5 << "\" cy=\"" << y + 0.5 << "\" r=\"0.6\" fill=\"#e33\"/>\n";
  for (std::size_t i = 0; i < paths.size(); ++i) {
    // Evenly spaced hues, one per class.
    const double hue = std::fmod(360.0 * i * 0.618034, 360.0);
    const auto& cells = paths[i].cells;
    const auto& in = paths[i].in_region;
    // Points [a, b) as one polyline, dashed or not.
    auto polyline = [&](std::size_t a, std::size_t b, bool dashed) {
      s << "<polyline fill=\"none\" stroke=\"hsl(" << hue << ",80%,40%)\" stroke-width=\"0.5\" stroke-opacity=\"0.85\""
        << (dashed ? " stroke-dasharray=\"1,0.7\"" : "") << " points=\"";
      for (std::size_t k = a; k < b; ++k) s << cells[k].first + 0.5 << "," << cells[k].second + 0.5 << " ";
      s << "\"><title>" << paths[i].label << "</title></polyline>\n";
    };
    if (cells.size() < 2) {
      polyline(0, cells.size(), false);
      continue;
    }
    // Step k (cells k -> k + 1) is dashed when both cells lie in the collapsed region; each run of steps of one
    // style is a polyline.
    auto dashed = [&](std::size_t k) { return in.size() == cells.size() && in[k] && in[k + 1]; };
    for (std::size_t a = 0; a + 1 < cells.size();) {
      const bool d = dashed(a);
      std::size_t b = a + 1;  // steps a .. b - 1 share the style
      while (b + 1 < cells.size() && dashed(b) == d) ++b;
      polyline(a, b + 1, d);
      a = b;
    }
  }
  s << "<circle cx=\"" << start.first + 0.5 << "\" cy=\"" << start.second + 0.5 << "\" r=\"1\" fill=\"#2a2\"/>\n";
  s << "<circle cx=\"" << goal.first + 0.5 << "\" cy=\"" << goal.second + 0.5 << "\" r=\"1\" fill=\"#22a\"/>\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace hsig::io
