// The 2-D occupancy grid as a base graph for the lifted search: 4- or 8-connected moves under the box rule
// (docs/design.md §4), cost = Euclidean length x resolution, octile/Manhattan heuristic, and exact integer edge
// signatures against one representative point per interior obstacle.
//
// Signatures: the shadow of obstacle k's point p_k (cell centre) is the ray p_k + t (q, -1), t > 0, going up
// (towards row 0) with an infinitesimal slant q > 0.  Cell centres share p_k's column exactly, so the slant decides
// every tie the same way: a move from column c to c + 1 (or c + 1 to c) crosses the rays of the points in column c
// lying below the move's end in column c, +1 when moving right, -1 when moving left.  Vertical moves cross
// nothing.  Summed around any closed loop this is its winding number about p_k (the tests check it against the
// kernel's exact evaluator), so equal signatures are equal homology classes.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/signature_table.hpp"

namespace hsig::search {

/// A 2-D occupancy grid as a Space (space.hpp): vertex y * width + x is cell (x, y); exact column-ray labels.
class GridSpace2D {
 public:
  using Vertex = std::uint32_t;  ///< y * width + x

  /// `points` are the representative cells (column, row) of the obstacles, in skeleton order: each must be an
  /// occupied cell (kernel::InputError otherwise).  The grid is shared, not copied.
  GridSpace2D(std::shared_ptr<const kernel::Grid2D> grid, std::vector<std::pair<int, int>> points,
              bool eight_connected = true, double resolution = 1.0);

  /// Space concept: the table the increment ids belong to.
  SignatureTable& table() const { return table_; }
  /// Space concept: every move's reverse is a move of the same cost.
  bool symmetric_moves() const { return true; }
  /// Space concept: width x height vertices.
  std::size_t vertex_count() const { return static_cast<std::size_t>(grid_->width) * grid_->height; }
  /// Columns of the grid.
  int width() const { return grid_->width; }
  /// Rows of the grid.
  int height() const { return grid_->height; }
  /// The vertex of cell (x, y).
  Vertex vertex(int x, int y) const { return static_cast<Vertex>(y) * grid_->width + x; }
  /// The column of vertex v.
  int x_of(Vertex v) const { return static_cast<int>(v % grid_->width); }
  /// The row of vertex v (counted from the top).
  int y_of(Vertex v) const { return static_cast<int>(v / grid_->width); }
  /// True when (x, y) is a cell of the grid and not an obstacle.
  bool free(int x, int y) const {
    return x >= 0 && y >= 0 && x < grid_->width && y < grid_->height && !grid_->at(x, y);
  }
  /// The number of obstacles (skeleton points): the length of every signature.
  std::size_t obstacle_count() const { return points_.size(); }
  /// The obstacles' representative cells, in signature order.
  const std::vector<std::pair<int, int>>& points() const { return points_; }
  /// Metres (or units) per cell: the cost of an axis move.
  double resolution() const { return resolution_; }
  /// True for 8-connected moves, false for 4-connected.
  bool eight_connected() const { return eight_; }

  /// Increment id (in table()) of the move (x1, y1) -> (x2, y2) between adjacent cells.
  std::uint32_t move_increment(int x1, int y1, int x2, int y2) const;

  /// Space concept: the allowed moves from v, f(u, cost), without signatures.
  template <class F>
  void for_each_move(Vertex v, F&& f) const {
    moves(v, [&](Vertex u, double cost, int, int) { f(u, cost); });
  }
  /// Space concept: f(u, cost, increment) for every move v -> u allowed by the box rule.
  template <class F>
  void for_each_neighbor(Vertex v, F&& f) const {
    const int x = x_of(v), y = y_of(v);
    moves(v, [&](Vertex u, double cost, int nx, int ny) { f(u, cost, move_increment(x, y, nx, ny)); });
  }

  /// Replaces the octile/Manhattan heuristic by the exact cost-to-go of the base grid (exact_cost_to_go: one
  /// backward Dijkstra from `goal`); set_cost_to_go installs one computed elsewhere (nullptr: octile again).
  void use_exact_heuristic(Vertex goal);
  /// Space concept: installs an exact cost-to-go table (nullptr: the octile / Manhattan bound).
  void set_cost_to_go(CostToGo h) { cost_to_go_ = std::move(h); }
  /// The grid the space searches.
  const kernel::Grid2D& grid() const { return *grid_; }

  /// Space concept: the exact cost-to-go when installed, else the octile (8-connected) or Manhattan distance.
  double heuristic(Vertex v, Vertex goal) const {
    if (cost_to_go_) return (*cost_to_go_)[v];
    const double dx = std::abs(x_of(v) - x_of(goal)), dy = std::abs(y_of(v) - y_of(goal));
    if (!eight_) return (dx + dy) * resolution_;
    return (std::max(dx, dy) + (M_SQRT2 - 1.0) * std::min(dx, dy)) * resolution_;
  }
  /// Space concept: starts fetching v's cost-to-go entry, when a table is installed.
  void prefetch_heuristic(Vertex v) const {
    if (cost_to_go_) kernel::prefetch(cost_to_go_->data() + v);
  }

 private:
  std::shared_ptr<const kernel::Grid2D> grid_;
  mutable SignatureTable table_;
  std::vector<std::pair<int, int>> points_;
  bool eight_;
  double resolution_;
  // Per column: points sorted by row (row, obstacle id), and the increment ids of each suffix for +1 and -1.
  std::vector<std::vector<std::pair<int, std::uint32_t>>> columns_;
  std::vector<std::vector<std::uint32_t>> inc_right_, inc_left_;
  CostToGo cost_to_go_;  // per cell, when the exact heuristic is on

  template <class F>
  void moves(Vertex v, F&& f) const {
    const int x = x_of(v), y = y_of(v);
    if (!free(x, y)) return;  // no moves out of an obstacle: the moves are symmetric between free cells
    static const int dx8[8] = {1, 1, 0, -1, -1, -1, 0, 1}, dy8[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    for (int d = 0; d < 8; ++d) {
      const int nx = x + dx8[d], ny = y + dy8[d];
      const bool diagonal = dx8[d] != 0 && dy8[d] != 0;
      if (diagonal && !eight_) continue;
      if (!free(nx, ny)) continue;
      if (diagonal && (!free(nx, y) || !free(x, ny))) continue;  // box rule: no corner cutting
      f(vertex(nx, ny), (diagonal ? M_SQRT2 : 1.0) * resolution_, nx, ny);
    }
  }
};

/// The cells of a 2-D skeleton of points (cell units: cell (x, y) spans [x, x + 1) x [y, y + 1)), in component
/// order, e.g. of topology::representative_points.  Throws kernel::InputError when a component is not one point.
std::vector<std::pair<int, int>> point_cells(const kernel::Chain& points);

}  // namespace hsig::search
