// 2-D skeleta: one representative point per obstacle component of an occupancy grid that does not touch the
// border (components by full Chebyshev adjacency, DESIGN.md §4), as a 0-chain per component.
#pragma once

#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"

namespace hsig::topology {

/// Labels obstacle components (8-adjacency); returns one label per cell (-1 free) and the component count.
std::vector<int> label_obstacles(const kernel::Grid2D& g, int* count);

/// A skeleton chain in R^2 with one point component per interior obstacle; the point is an occupied cell centre
/// (x = column + 0.5, y = row + 0.5) of that component, chosen deterministically (the first in row-major order).
kernel::Chain representative_points(const kernel::Grid2D& g);

}  // namespace hsig::topology
