#include "hsig/search/grid_space_2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hsig/search/cost_to_go.hpp"

namespace hsig::search {

GridSpace2D::GridSpace2D(std::shared_ptr<const kernel::Grid2D> grid, std::vector<std::pair<int, int>> points,
                         bool eight_connected, double resolution)
    : grid_(std::move(grid)), points_(std::move(points)), eight_(eight_connected), resolution_(resolution) {
  if (!grid_) throw kernel::InputError("GridSpace2D: no grid");
  if (static_cast<std::size_t>(grid_->width) * static_cast<std::size_t>(grid_->height) >= 0xFFFFFFFFull)
    throw kernel::LimitExceeded("GridSpace2D: the grid has too many cells for 32-bit vertex ids");
  if (!(resolution_ > 0) || !std::isfinite(resolution_))
    throw kernel::InputError("GridSpace2D: the resolution must be positive and finite");
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const auto [x, y] = points_[k];
    if (!grid_->inside(x, y) || !grid_->at(x, y))
      throw kernel::InputError("GridSpace2D: obstacle point " + std::to_string(k) + " (" + std::to_string(x) + ", " +
                               std::to_string(y) + ") is not an occupied cell");
  }
  const int width = grid_->width;
  SignatureTable& table = table_;
  columns_.resize(width);
  for (std::uint32_t k = 0; k < points_.size(); ++k) columns_[points_[k].first].emplace_back(points_[k].second, k);
  inc_right_.resize(width);
  inc_left_.resize(width);
  for (int c = 0; c < width; ++c) {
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

void GridSpace2D::use_exact_heuristic(Vertex goal) { cost_to_go_ = exact_cost_to_go(*this, goal); }

std::vector<std::pair<int, int>> point_cells(const kernel::Chain& points) {
  if (points.dimension != 2) throw kernel::InputError("a 2-D skeleton of points must be in R^2");
  std::vector<std::pair<int, int>> out;
  for (const auto& c : points.components) {
    if (c.simplex_order != 1 || c.simplex_count() != 1)
      throw kernel::InputError("skeleton component '" + c.name + "' is not a single point");
    const double x = c.vertices(0, c.simplex(0)[0]), y = c.vertices(1, c.simplex(0)[0]);
    if (!(std::abs(x) < 2e9 && std::abs(y) < 2e9))
      throw kernel::InputError("skeleton component '" + c.name + "' lies outside any grid");
    out.emplace_back(static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)));
  }
  return out;
}

}  // namespace hsig::search
