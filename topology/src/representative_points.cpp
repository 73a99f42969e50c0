#include "hsig/topology/representative_points.hpp"

#include <deque>

#include "hsig/kernel/generators.hpp"

namespace hsig::topology {

using kernel::Chain;
using kernel::Grid2D;

std::vector<int> label_obstacles(const Grid2D& g, int* count) {
  std::vector<int> label(g.occupied.size(), -1);
  int n = 0;
  std::deque<std::pair<int, int>> queue;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      if (!g.at(x, y) || label[y * g.width + x] >= 0) continue;
      label[y * g.width + x] = n;
      queue.emplace_back(x, y);
      while (!queue.empty()) {
        auto [cx, cy] = queue.front();
        queue.pop_front();
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if (nx < 0 || ny < 0 || nx >= g.width || ny >= g.height || !g.at(nx, ny)) continue;
            int& l = label[ny * g.width + nx];
            if (l < 0) {
              l = n;
              queue.emplace_back(nx, ny);
            }
          }
      }
      ++n;
    }
  if (count) *count = n;
  return label;
}

Obstacles2D obstacles_2d(const Grid2D& g, std::size_t min_cells) {
  int n = 0;
  const auto label = label_obstacles(g, &n);
  Obstacles2D out;
  out.components.resize(n);
  std::vector<bool> seen(n, false);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const int l = label[y * g.width + x];
      if (l < 0) continue;
      Obstacle2D& o = out.components[l];
      ++o.cells;
      if (x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1) o.touches_border = true;
      if (!seen[l]) {
        seen[l] = true;
        o.x = x;
        o.y = y;
      }
    }
  out.points.dimension = 2;
  for (std::size_t l = 0; l < out.components.size(); ++l) {
    Obstacle2D& o = out.components[l];
    if (o.touches_border) continue;
    if (o.cells < min_cells) {
      ++out.speckle;
      continue;
    }
    o.has_point = true;
    out.points.components.push_back(
        kernel::point_cycle(Eigen::Vector2d(o.x + 0.5, o.y + 0.5), "obstacle" + std::to_string(l)));
  }
  return out;
}

Chain representative_points(const Grid2D& g) { return obstacles_2d(g, 0).points; }

}  // namespace hsig::topology
