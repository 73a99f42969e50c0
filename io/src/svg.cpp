#include "hsig/io/svg.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hsig::io {

std::string grid_paths_svg(const kernel::Grid2D& grid, const std::vector<std::pair<int, int>>& points,
                           const std::vector<SvgPath>& paths, std::pair<int, int> start, std::pair<int, int> goal) {
  const double scale = std::max(1.0, 800.0 / std::max(grid.width, grid.height));
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << grid.width * scale << "\" height=\""
    << grid.height * scale << "\" viewBox=\"0 0 " << grid.width << " " << grid.height << "\">\n";
  s << "<rect width=\"" << grid.width << "\" height=\"" << grid.height << "\" fill=\"white\"/>\n";
  // Obstacles as horizontal runs of occupied cells (one rect per run keeps large maps small).
  s << "<g fill=\"#444\" shape-rendering=\"crispEdges\">\n";
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width;) {
      if (!grid.at(x, y)) {
        ++x;
        continue;
      }
      int e = x;
      while (e < grid.width && grid.at(e, y)) ++e;
      s << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << e - x << "\" height=\"1\"/>\n";
      x = e;
    }
  s << "</g>\n";
  for (const auto& [x, y] : points)
    s << "<circle cx=\"" << x + 0.5 << "\" cy=\"" << y + 0.5 << "\" r=\"0.6\" fill=\"#e33\"/>\n";
  for (std::size_t i = 0; i < paths.size(); ++i) {
    // Evenly spaced hues, one per class.
    const double hue = std::fmod(360.0 * i * 0.618034, 360.0);
    s << "<polyline fill=\"none\" stroke=\"hsl(" << hue << ",80%,40%)\" stroke-width=\"0.5\" stroke-opacity=\"0.85\""
      << " points=\"";
    for (const auto& [x, y] : paths[i].cells) s << x + 0.5 << "," << y + 0.5 << " ";
    s << "\"><title>" << paths[i].label << "</title></polyline>\n";
  }
  s << "<circle cx=\"" << start.first + 0.5 << "\" cy=\"" << start.second + 0.5 << "\" r=\"1\" fill=\"#2a2\"/>\n";
  s << "<circle cx=\"" << goal.first + 0.5 << "\" cy=\"" << goal.second + 0.5 << "\" r=\"1\" fill=\"#22a\"/>\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace hsig::io
