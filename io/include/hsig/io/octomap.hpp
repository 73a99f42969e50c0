// Reader of OctoMap occupancy trees (`.bt` binary, `.ot` full: OcTree, ColorOcTree, OcTreeStamped, by OctoMap's own
// library) into a 3-D occupancy grid in world coordinates, at the tree's resolution or an integer multiple of it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hsig/kernel/grid.hpp"

namespace hsig::io {

/// An OctoMap as a voxel grid: cell (i, j, k) spans origin + [i, i + 1) x resolution (and so on) in metres.
struct OctoMapGrid {
  kernel::GridND grid;                    ///< 3-D, occupied = occupied or (policy) unknown
  std::vector<std::uint8_t> unknown;      ///< per cell: no leaf of the tree knows all of it, and none is occupied
  std::array<double, 3> origin{0, 0, 0};  ///< world position of cell (0, 0, 0)'s lower corner
  double resolution = 0;                  ///< the cell's side (metres)
  double tree_resolution = 0;             ///< the tree's finest voxel
  std::size_t occupied_leaves = 0;        ///< leaves of the tree above its occupancy threshold
  std::size_t free_leaves = 0;            ///< the others
};

/// Reading options.
struct OctoMapOptions {
  std::optional<double> resolution;  ///< the cell side: an integer multiple of the tree's (default: the tree's)
  bool unknown_free = false;         ///< cells no leaf knows are free (default: occupied, as for ROS maps)
  std::size_t max_cells = std::size_t{1} << 28;  ///< bound on the grid's cells, checked before allocating
  /// For OctoMap's reader (a child process): killed after 10 s plus 1 s per 4 MiB of the file, at most after this.
  double time_limit_seconds = 60;
  std::size_t memory_limit_bytes = std::size_t{4} << 30;  ///< for OctoMap's reader
};

/// Reads a `.bt` or `.ot` file: hsig checks the header, OctoMap reads the tree in a sandboxed child process (its
/// readers are not safe on hostile files: a fuzzer found a stack overflow in the `.ot` reader at once), and the grid
/// comes back through a pipe.  A coarse cell is occupied when any occupied leaf meets it, free when free leaves
/// cover all of it, unknown otherwise.  Throws kernel::InputError naming the file and the reason (header, data,
/// tree type, a resolution that is not a multiple), kernel::LimitExceeded past `max_cells`.
OctoMapGrid read_octomap(const std::string& path, const OctoMapOptions& options = {});

}  // namespace hsig::io
