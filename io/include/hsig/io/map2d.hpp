// 2-D occupancy maps for planning: MovingAI `.map` grids, PGM and PNG images (dark = occupied), and ROS map_server
// YAML + image (resolution, origin, thresholds, negate, trinary/scale modes).  Cells are (x, y): x the column,
// y the row counted from the top.
#pragma once

#include "hsig/topology/representative_points.hpp"

#include <string>

namespace hsig::io {

struct GridMap2D {
  topology::Grid2D grid;
  double resolution = 1.0;             // metres per cell (1 for images and MovingAI maps)
  double origin_x = 0, origin_y = 0;   // world position of the lower-left corner of the bottom-left cell (ROS)
  bool world_coordinates = false;      // true for ROS YAML maps: start/goal are given in metres
  std::string source;

  // ROS convention: world (wx, wy) -> cell (x, y) with y counted from the top row.
  bool world_to_cell(double wx, double wy, int* x, int* y) const;
  void cell_to_world(int x, int y, double* wx, double* wy) const;  // cell centre
};

GridMap2D read_movingai_map(const std::string& path);
// Plain images: a pixel is occupied when its grey value is below 128 (after alpha is folded in as white).
GridMap2D read_pgm(const std::string& path);
GridMap2D read_png(const std::string& path);
GridMap2D read_ros_yaml(const std::string& path);
// By extension: .map, .pgm, .png, .yaml/.yml.
GridMap2D read_map_any(const std::string& path);

// Grey image (0..255 per pixel, row 0 on top) of any PGM/PNG, for the YAML thresholds.
struct GreyImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;
  std::vector<std::uint8_t> alpha;  // empty when the image has none
};
GreyImage read_grey_image(const std::string& path);

}  // namespace hsig::io
