// 2-D skeleta: one representative point per obstacle component of an occupancy grid that does not touch the
// border (components by full Chebyshev adjacency, DESIGN.md §4), as a 0-chain per component.
#pragma once

#include "hsig/kernel/chain.hpp"

#include <cstdint>
#include <vector>

namespace hsig::topology {

struct Grid2D {
  int width = 0, height = 0;
  std::vector<std::uint8_t> occupied;  // row-major, row 0 at the top
  bool at(int x, int y) const { return occupied[static_cast<std::size_t>(y) * width + x] != 0; }
};

// Labels obstacle components (8-adjacency); returns one label per cell (-1 free) and the component count.
std::vector<int> label_obstacles(const Grid2D& g, int* count);

// A skeleton chain in R^2 with one point component per interior obstacle; the point is an occupied cell centre
// (x = column + 0.5, y = row + 0.5) of that component, chosen deterministically (the first in row-major order).
Chain representative_points(const Grid2D& g);

}  // namespace hsig::topology
