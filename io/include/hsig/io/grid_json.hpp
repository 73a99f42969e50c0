// Readers of D-dimensional grid files (JSON): {"shape": [n1, ...], "occupied": [[i1, ...], ...]} or, for large
// grids, the dense run-length form {"shape": [...], "runs": [free, occupied, free, ...]} over cells in
// first-axis-fastest order; and of moving-obstacle descriptions expanded into space-time grids.
#pragma once

#include <string>
#include <vector>

#include "hsig/kernel/grid.hpp"

namespace hsig::io {

/// Reads a grid file: 2 to kernel::kMaxGridDimensions axes, at most kernel::kMaxGridCells cells (checked before
/// anything is allocated).  Throws kernel::InputError naming the file and the JSON place.
kernel::GridND read_grid_json(const std::string& path);

// Moving-obstacle description (JSON) expanded into a space-time grid (spatial shape + {steps}, time last):
// {"space": [n1, n2(, n3)], "steps": T, "static": [[cell], ...],
//  "moving": [{"cells": [[cell], ...], "velocity": [v1, v2(, v3)]}, ...]}
// A moving obstacle occupies its cells shifted by t * velocity (integer cells per step) at step t.
kernel::GridND read_moving_obstacles_json(const std::string& path);

}  // namespace hsig::io
