// 2-D skeleta: one representative point per obstacle component of an occupancy grid that does not touch the
// border (components by full Chebyshev adjacency, docs/design.md §4), as a 0-chain per component.  Components smaller
// than a given number of cells (speckle in real maps) can be left without a point: they still block paths, but
// paths around them are not told apart.
#pragma once

#include <cstddef>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"

namespace hsig::topology {

/// The obstacle cells of a 2-D grid as maximal runs along its rows, each with its component's label (components by
/// 8-adjacency, labelled 0, 1, ... in the row-major order of their first cells).  Memory follows the runs, not the
/// cells: a 16384^2 map with a few obstacles takes kilobytes, where a label per cell would take 1 GiB.
struct ObstacleRuns {
  /// One run: cells [x0, x1) of a row, all of one component.
  struct Run {
    int x0;     ///< its first cell's column
    int x1;     ///< one past its last cell's column
    int label;  ///< its component
  };
  std::vector<std::size_t> row_begin;  ///< runs of row y: runs[row_begin[y] .. row_begin[y + 1])
  std::vector<Run> runs;               ///< row by row, top to bottom, each row left to right
  int count = 0;                       ///< number of components
  /// The component of cell (x, y), or -1 when it is free ((x, y) must be inside).
  int label_at(int x, int y) const;
};
ObstacleRuns obstacle_runs(const kernel::Grid2D& g);

/// Labels obstacle components (8-adjacency); returns one label per cell (-1 free) and the component count.  The
/// labels of obstacle_runs, spread over the cells.
std::vector<int> label_obstacles(const kernel::Grid2D& g, int* count);

/// One obstacle component of a 2-D grid.
struct Obstacle2D {
  std::size_t cells = 0;        ///< its number of cells
  bool touches_border = false;  ///< connected to the outside: carries no class
  int x = 0;                    ///< its representative cell's column: the first cell in row-major order
  int y = 0;                    ///< its representative cell's row
  bool has_point = false;       ///< interior and at least min_cells large: it has a skeleton point
};

/// The components in label order, and the skeleton: a point at the centre of the representative cell (x + 0.5,
/// y + 0.5) of every interior component of at least `min_cells` cells, in label order (the order signatures use).
struct Obstacles2D {
  std::vector<Obstacle2D> components;  ///< every component, in label order
  kernel::Chain points;                ///< the skeleton: one point per component with has_point
  std::size_t speckle = 0;             ///< interior components without a point because they are smaller than min_cells
};
Obstacles2D obstacles_2d(const kernel::Grid2D& g, std::size_t min_cells = 0);
/// The same from the grid's obstacle runs (obstacle_runs(g)), for a caller that needs the runs too.
Obstacles2D obstacles_2d(const kernel::Grid2D& g, const ObstacleRuns& runs, std::size_t min_cells = 0);

/// The points of obstacles_2d(g, 0): one per interior obstacle.
kernel::Chain representative_points(const kernel::Grid2D& g);

}  // namespace hsig::topology
