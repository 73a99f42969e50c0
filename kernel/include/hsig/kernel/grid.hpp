// Occupancy grids, the plain values every layer shares: 2-D maps (image convention, row 0 on top, with a world
// frame for ROS maps) and D-dimensional grids (first axis fastest).  Cell i spans [i, i + 1) on each axis.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hsig/kernel/bit_vector.hpp"
#include "hsig/kernel/errors.hpp"

namespace hsig::kernel {

/// Largest grid any hsig reader or space accepts: vertex ids are 32-bit, and a search's arrays per cell must fit in
/// memory.
constexpr std::size_t kMaxGridCells = std::size_t{1} << 31;
/// Most axes of a D-dimensional grid: its 3^D - 1 Chebyshev moves are enumerated (3^8 - 1 = 6560).
constexpr int kMaxGridDimensions = 8;

/// The product of `shape` (each entry >= 1), checked: throws LimitExceeded naming `what` when it overflows or
/// exceeds `limit`, InputError when an entry is < 1.  Every allocation from a declared size goes through this.
std::size_t checked_cell_count(const std::vector<long long>& shape, const std::string& what,
                               std::size_t limit = kMaxGridCells);

/// A 2-D occupancy grid: `occupied[y * width + x]` for column x and row y counted from the top.
struct Grid2D {
  int width = 0;                       ///< columns
  int height = 0;                      ///< rows
  std::vector<std::uint8_t> occupied;  ///< 1 = obstacle, row-major, row 0 at the top
  /// True when cell (x, y) is an obstacle; (x, y) must be inside.
  bool at(int x, int y) const { return occupied[static_cast<std::size_t>(y) * width + x] != 0; }
  /// True when (x, y) is a cell of the grid.
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

/// A 2-D map: the grid, its resolution and, for ROS maps, the world frame (metres, y up) in which start and goal
/// are given: map_server's origin (x, y, yaw) is the pose of the lower-left corner of the bottom-left cell.  `unknown`
/// marks cells the map calls unknown (ROS trinary maps); they are also in `grid.occupied` when the reader was asked to
/// treat unknown space as occupied.
struct GridMap2D {
  Grid2D grid;                        ///< the cells
  double resolution = 1.0;            ///< metres per cell (1 for images and MovingAI maps)
  double origin_x = 0;                ///< world x of the lower-left corner of the bottom-left cell
  double origin_y = 0;                ///< world y of the same corner
  double yaw = 0;                     ///< rotation of the map frame (counter-clockwise, radians) about the origin
  bool world_coordinates = false;     ///< true for ROS YAML maps: start/goal are given in metres
  std::vector<std::uint8_t> unknown;  ///< empty, or one flag per cell (ROS trinary maps)
  std::string source;                 ///< the file it came from, for messages

  /// ROS convention: world (wx, wy) -> cell (x, y) with y counted from the top row.  False when outside.
  bool world_to_cell(double wx, double wy, int* x, int* y) const;
  /// Centre of cell (x, y) in world coordinates.
  void cell_to_world(int x, int y, double* wx, double* wy) const;
};

/// A D-dimensional occupancy grid, D >= 1: `occupied[i_1 + n_1 (i_2 + n_2 (...))]`, a bit per cell.
struct GridND {
  std::vector<int> shape;  ///< n_1, ..., n_D
  BitVector occupied;      ///< 1 = obstacle, first axis fastest
  /// D, the number of axes.
  int dims() const { return static_cast<int>(shape.size()); }
  std::size_t size() const;                                 ///< number of cells
  std::uint32_t index(const std::vector<int>& cell) const;  ///< cell -> index (cell must be inside)
  std::vector<int> cell(std::uint32_t index) const;         ///< index -> cell
  bool inside(const std::vector<int>& cell) const;          ///< right length and within the shape
  bool free(const std::vector<int>& cell) const;            ///< inside and not occupied
};

/// The same cells as a D = 2 GridND (shape {width, height}; cell (x, y) has the same index in both).
GridND to_grid_nd(const Grid2D& g);

/// Obstacles grown by a ball, as a robot of radius `radius` (in cells) sees them: a cell is set in the result when its
/// centre lies within `radius` (Euclidean, inclusive) of the centre of a cell set in `occupied` (layout as GridND,
/// first axis fastest).  Exact squared distances by the separable distance transform of Felzenszwalb and
/// Huttenlocher, O(cells x axes) whatever the radius.  `radius` must be finite and >= 0.
std::vector<std::uint8_t> inflate_cells(const std::vector<std::uint8_t>& occupied, const std::vector<int>& shape,
                                        double radius);

}  // namespace hsig::kernel
