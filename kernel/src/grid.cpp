#include "hsig/kernel/grid.hpp"

#include <cmath>
#include <limits>

namespace hsig::kernel {

std::size_t checked_cell_count(const std::vector<long long>& shape, const std::string& what, std::size_t limit) {
  std::size_t n = 1;
  for (std::size_t d = 0; d < shape.size(); ++d) {
    if (shape[d] < 1)
      throw InputError(what + ": axis " + std::to_string(d) + " has length " + std::to_string(shape[d]) +
                       " (must be at least 1)");
    const auto len = static_cast<unsigned long long>(shape[d]);
    if (len > limit || n > limit / len)
      throw LimitExceeded(what + ": more than " + std::to_string(limit) + " cells (the limit)");
    n *= static_cast<std::size_t>(len);
  }
  return n;
}

bool GridMap2D::world_to_cell(double wx, double wy, int* x, int* y) const {
  // Into the map frame: undo the origin's translation, then its rotation.
  const double dx = wx - origin_x, dy = wy - origin_y, c = std::cos(yaw), s = std::sin(yaw);
  const double cx = (c * dx + s * dy) / resolution, cy = (-s * dx + c * dy) / resolution;
  if (!std::isfinite(cx) || !std::isfinite(cy)) return false;
  if (cx < 0 || cy < 0 || cx >= grid.width || cy >= grid.height) return false;
  const int col = static_cast<int>(std::floor(cx));
  const int row_from_bottom = static_cast<int>(std::floor(cy));
  *x = col;
  *y = grid.height - 1 - row_from_bottom;
  return grid.inside(*x, *y);
}

void GridMap2D::cell_to_world(int x, int y, double* wx, double* wy) const {
  const double mx = (x + 0.5) * resolution, my = (grid.height - 1 - y + 0.5) * resolution;
  const double c = std::cos(yaw), s = std::sin(yaw);
  *wx = origin_x + c * mx - s * my;
  *wy = origin_y + s * mx + c * my;
}

std::size_t GridND::size() const {
  std::size_t n = shape.empty() ? 0 : 1;
  for (int s : shape) n *= static_cast<std::size_t>(s);
  return n;
}

std::uint32_t GridND::index(const std::vector<int>& c) const {
  std::uint64_t idx = 0, stride = 1;
  for (std::size_t d = 0; d < shape.size(); ++d) {
    idx += stride * static_cast<std::uint64_t>(c[d]);
    stride *= static_cast<std::uint64_t>(shape[d]);
  }
  return static_cast<std::uint32_t>(idx);
}

std::vector<int> GridND::cell(std::uint32_t v) const {
  std::vector<int> c(shape.size());
  std::uint64_t r = v;
  for (std::size_t d = 0; d < shape.size(); ++d) {
    c[d] = static_cast<int>(r % static_cast<std::uint64_t>(shape[d]));
    r /= static_cast<std::uint64_t>(shape[d]);
  }
  return c;
}

bool GridND::inside(const std::vector<int>& c) const {
  if (c.size() != shape.size()) return false;
  for (std::size_t d = 0; d < shape.size(); ++d)
    if (c[d] < 0 || c[d] >= shape[d]) return false;
  return true;
}

bool GridND::free(const std::vector<int>& c) const { return inside(c) && !occupied[index(c)]; }

GridND to_grid_nd(const Grid2D& g) {
  GridND n;
  n.shape = {g.width, g.height};
  n.occupied = g.occupied;
  return n;
}

}  // namespace hsig::kernel
