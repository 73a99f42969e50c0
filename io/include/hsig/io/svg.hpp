// SVG pictures of 2-D planning results: the occupancy grid, the obstacles' representative points and each
// homology class's path in its own colour; a collapsed region (quotient spaces) in its own fill, with the parts of
// paths inside it dashed.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hsig/kernel/grid.hpp"

namespace hsig::io {

/// One class's path for the picture.
struct SvgPath {
  std::vector<std::pair<int, int>> cells;  ///< (x, y) cells, start to goal
  std::string label;                       ///< shown as the path's tooltip
  std::vector<bool> in_region;             ///< per cell (optional): in the collapsed region; steps between two such
                                           ///< cells are drawn dashed
};

/// Returns the SVG text; one SVG pixel per cell scaled to fit about 800 px.  `region` (optional, one entry per cell,
/// row-major like the grid): the collapsed region L, drawn in pale yellow under the paths.
std::string grid_paths_svg(const kernel::Grid2D& grid, const std::vector<std::pair<int, int>>& points,
                           const std::vector<SvgPath>& paths, std::pair<int, int> start, std::pair<int, int> goal,
                           const std::vector<std::uint8_t>& region = {});

}  // namespace hsig::io
