// SVG pictures of 2-D planning results: the occupancy grid, the obstacles' representative points and each
// homology class's path in its own colour.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hsig/kernel/grid.hpp"

namespace hsig::io {

/// One class's path for the picture.
struct SvgPath {
  std::vector<std::pair<int, int>> cells;  ///< (x, y) cells, start to goal
  std::string label;                       ///< shown as the path's tooltip
};

// Returns the SVG text; one SVG pixel per cell scaled to fit about 800 px.
std::string grid_paths_svg(const kernel::Grid2D& grid, const std::vector<std::pair<int, int>>& points,
                           const std::vector<SvgPath>& paths, std::pair<int, int> start, std::pair<int, int> goal);

}  // namespace hsig::io
