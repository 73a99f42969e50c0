// D-dimensional grid files (JSON): {"shape": [n1, ...], "occupied": [[i1, ...], ...]} or, for large grids, the
// dense run-length form {"shape": [...], "runs": [free, occupied, free, ...]} over cells in first-axis-fastest
// order; and polylines out as OBJ (`l`) or PLY (edges), with time or any extra coordinate as a vertex attribute.
#pragma once

#include "hsig/search/grid_space_nd.hpp"

#include <string>
#include <vector>

namespace hsig::io {

search::GridND read_grid_json(const std::string& path);

// Moving-obstacle description (JSON) expanded into a space-time grid (spatial shape + {steps}, time last):
// {"space": [n1, n2(, n3)], "steps": T, "static": [[cell], ...],
//  "moving": [{"cells": [[cell], ...], "velocity": [v1, v2(, v3)]}, ...]}
// A moving obstacle occupies its cells shifted by t * velocity (integer cells per step) at step t.
search::GridND read_moving_obstacles_json(const std::string& path);

// Writes paths (each a list of points in R^D, D >= 2) as OBJ polylines (first three coordinates; a fourth goes
// into a comment per vertex) or PLY (x, y, z and, for D = 4, a `t` property), atomically.
void write_polylines(const std::string& path, const std::vector<std::vector<std::vector<double>>>& paths);

}  // namespace hsig::io
