#include "hsig/kernel/grid.hpp"

#include <algorithm>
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
  n.occupied = BitVector::from_bytes(g.occupied);
  return n;
}

}  // namespace hsig::kernel

namespace hsig::kernel {

namespace {

// One axis of the squared Euclidean distance transform: f[i] <- min_j f[j] + (i - j)^2 over the n values at
// f[0], f[stride], ...  (the lower envelope of parabolas).  Distances are squared integers below 2^53, exact in
// doubles; infinity marks "no obstacle yet".
void distance_transform_1d(double* f, std::size_t n, std::size_t stride, std::vector<double>& d,
                           std::vector<std::size_t>& v, std::vector<double>& z) {
  const double inf = std::numeric_limits<double>::infinity();
  d.resize(n);
  v.resize(n);
  z.resize(n + 1);
  std::size_t k = 0;
  bool any = false;
  for (std::size_t q = 0; q < n; ++q) {
    const double fq = f[q * stride];
    if (fq == inf) continue;
    if (!any) {
      v[0] = q;
      z[0] = -inf;
      z[1] = inf;
      any = true;
      continue;
    }
    // Pop the parabolas the new one hides; z[0] = -inf stops the loop at the first.
    const double dq = static_cast<double>(q);
    auto meet = [&](std::size_t p_index) {
      const double p = static_cast<double>(p_index);
      return ((fq + dq * dq) - (f[p_index * stride] + p * p)) / (2 * (dq - p));
    };
    double s = meet(v[k]);
    while (s <= z[k]) s = meet(v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  if (!any) return;
  k = 0;
  for (std::size_t q = 0; q < n; ++q) {
    while (z[k + 1] < static_cast<double>(q)) ++k;
    const double dq = static_cast<double>(q) - static_cast<double>(v[k]);
    d[q] = dq * dq + f[v[k] * stride];
  }
  for (std::size_t q = 0; q < n; ++q) f[q * stride] = d[q];
}

}  // namespace

std::vector<std::uint8_t> inflate_cells(const std::vector<std::uint8_t>& occupied, const std::vector<int>& shape,
                                        double radius) {
  if (!(radius >= 0) || !std::isfinite(radius)) throw InputError("the inflation radius must be finite and >= 0");
  std::vector<long long> s(shape.begin(), shape.end());
  const std::size_t n = checked_cell_count(s, "the grid to inflate");
  if (occupied.size() != n) throw InputError("inflate_cells: the occupancy does not match the shape");
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> f(n);
  for (std::size_t i = 0; i < n; ++i) f[i] = occupied[i] ? 0.0 : inf;
  std::vector<double> d, z;
  std::vector<std::size_t> v;
  std::size_t stride = 1;
  for (std::size_t axis = 0; axis < shape.size(); ++axis) {
    const auto len = static_cast<std::size_t>(shape[axis]);
    // Every line along this axis: its first element at (below, above) with below < stride.
    for (std::size_t above = 0; above < n; above += stride * len)
      for (std::size_t below = 0; below < stride; ++below)
        distance_transform_1d(f.data() + above + below, len, stride, d, v, z);
    stride *= len;
  }
  // The squared distance is an integer: compare against r^2 with a relative margin for r^2's own rounding.
  const double r2 = radius * radius * (1 + 1e-12);
  std::vector<std::uint8_t> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = f[i] <= r2;
  return out;
}

}  // namespace hsig::kernel
