#include "hsig/search/grid_space_2d.hpp"

#include "hsig/search/cost_to_go.hpp"

#include <algorithm>
#include <limits>
#include <cmath>

namespace hsig::search {

GridSpace2D::GridSpace2D(const topology::Grid2D& grid, std::vector<std::pair<int, int>> points, SignatureTable& table,
                         bool eight_connected, double resolution)
    : grid_(grid), points_(std::move(points)), eight_(eight_connected), resolution_(resolution) {
  columns_.resize(grid.width);
  for (std::uint32_t k = 0; k < points_.size(); ++k) columns_[points_[k].first].emplace_back(points_[k].second, k);
  inc_right_.resize(grid.width);
  inc_left_.resize(grid.width);
  for (int c = 0; c < grid.width; ++c) {
    auto& col = columns_[c];
    std::sort(col.begin(), col.end());
    // Suffix [u, end) of the column: the points below a move whose row is smaller than col[u].first.
    for (std::size_t u = 0; u < col.size(); ++u) {
      SparseSignature plus, minus;
      for (std::size_t i = u; i < col.size(); ++i) {
        plus.emplace_back(col[i].second, 1);
        minus.emplace_back(col[i].second, -1);
      }
      std::sort(plus.begin(), plus.end());
      std::sort(minus.begin(), minus.end());
      inc_right_[c].push_back(table.add_increment(plus));
      inc_left_[c].push_back(table.add_increment(minus));
    }
  }
}

std::uint32_t GridSpace2D::move_increment(int x1, int y1, int x2, int y2) const {
  if (x1 == x2) return 0;
  const int c = std::min(x1, x2);
  const int row = x1 < x2 ? y1 : y2;  // the move's end in column c
  const auto& col = columns_[c];
  if (col.empty()) return 0;
  const auto it = std::upper_bound(col.begin(), col.end(), std::make_pair(row, ~0u));
  if (it == col.end()) return 0;
  const std::size_t u = static_cast<std::size_t>(it - col.begin());
  return x2 > x1 ? inc_right_[c][u] : inc_left_[c][u];
}

void GridSpace2D::use_exact_heuristic(Vertex goal) {
  cost_to_go_ = exact_cost_to_go(*this, goal);
}

std::vector<std::pair<int, int>> representative_cells(const topology::Grid2D& grid) {
  std::vector<std::pair<int, int>> out;
  for (const auto& c : topology::representative_points(grid).components)
    out.emplace_back(static_cast<int>(std::floor(c.vertices(0, 0))), static_cast<int>(std::floor(c.vertices(1, 0))));
  return out;
}

}  // namespace hsig::search
