// Readers of 2-D occupancy maps: MovingAI `.map` grids, PGM and PNG images (dark = occupied), and ROS map_server
// YAML + image (resolution, origin, thresholds, negate, trinary/scale/raw modes), into kernel::GridMap2D.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hsig/kernel/grid.hpp"

namespace hsig::io {

kernel::GridMap2D read_movingai_map(const std::string& path);
/// Plain images: a pixel is occupied when its grey value is below 128 (alpha folded in as white).
kernel::GridMap2D read_pgm(const std::string& path);
kernel::GridMap2D read_png(const std::string& path);
kernel::GridMap2D read_ros_yaml(const std::string& path);
/// By extension: .map, .pgm, .png, .yaml/.yml.
kernel::GridMap2D read_map_any(const std::string& path);

/// A grey image (0..255 per pixel, row 0 on top) of any PGM or PNG, as the YAML thresholds read it.
struct GreyImage {
  int width = 0;                     ///< columns
  int height = 0;                    ///< rows
  std::vector<std::uint8_t> pixels;  ///< row-major, row 0 on top
  std::vector<std::uint8_t> alpha;   ///< empty when the image has none
};
GreyImage read_grey_image(const std::string& path);

}  // namespace hsig::io
