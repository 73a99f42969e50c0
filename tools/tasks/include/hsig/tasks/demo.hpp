// The embedded default data: the demo map the plan task uses without --map.
#pragma once

#include "hsig/kernel/grid.hpp"

namespace hsig::tasks {

/// 200 x 200 cells, a rectangle (columns 60..89, rows 40..149) and a disk (centre (140, 110), radius 25) between
/// the default start (10, 100) and goal (190, 100).
kernel::GridMap2D demo_map();

}  // namespace hsig::tasks
