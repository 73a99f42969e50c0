#include "hsig/search/shadow_cells.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "hsig/kernel/errors.hpp"
#include "hsig/kernel/grid.hpp"

namespace hsig::search {

namespace {

constexpr std::size_t kMaxPieces = std::size_t{1} << 26;
// Dual cubes (corners at cell centres) are indexed k in [-kPad, n + kPad - 1) per axis: the rays are walked a little
// beyond the grid, since a point just outside it is near cells inside it.
constexpr int kPad = 3;

// Cuts a simplex (columns of `p`) by longest-edge bisection into pieces whose vertices lie within `rho` of the
// centroid, and calls f(centroid) for each.
template <class F>
void pieces_of(const Eigen::MatrixXd& p, double rho, std::size_t* count, F&& f) {
  std::vector<Eigen::MatrixXd> stack{p};
  while (!stack.empty()) {
    Eigen::MatrixXd s = std::move(stack.back());
    stack.pop_back();
    const Eigen::VectorXd c = s.rowwise().mean();
    double radius = 0;
    for (Eigen::Index i = 0; i < s.cols(); ++i) radius = std::max(radius, (s.col(i) - c).norm());
    if (radius <= rho) {
      if (++*count > kMaxPieces)
        throw kernel::LimitExceeded("the skeleton's shadow: more than " + std::to_string(kMaxPieces) +
                                    " pieces (the skeleton's simplices are too large for the grid)");
      f(c);
      continue;
    }
    Eigen::Index bi = 0, bj = 1;
    double longest = -1;
    for (Eigen::Index i = 0; i < s.cols(); ++i)
      for (Eigen::Index j = i + 1; j < s.cols(); ++j)
        if (const double l = (s.col(i) - s.col(j)).squaredNorm(); l > longest) longest = l, bi = i, bj = j;
    const Eigen::VectorXd mid = 0.5 * (s.col(bi) + s.col(bj));
    Eigen::MatrixXd a = s, b = s;
    a.col(bi) = mid;
    b.col(bj) = mid;
    stack.push_back(std::move(a));
    stack.push_back(std::move(b));
  }
}

}  // namespace

ShadowCells::ShadowCells(const std::vector<int>& shape, const kernel::Chain& skeleton, const std::vector<double>& v) {
  const int D = static_cast<int>(shape.size());
  if (D < 2 || D > kernel::kMaxGridDimensions + 1)
    throw kernel::InputError("ShadowCells: grids of 2 to " + std::to_string(kernel::kMaxGridDimensions + 1) +
                             " axes (a time grid's), not " + std::to_string(D));
  if (static_cast<int>(v.size()) != D || !(v[D - 1] > 0))
    throw kernel::InputError("ShadowCells: the direction must have D entries and a positive last one");
  if (skeleton.dimension != D)
    throw kernel::InputError("ShadowCells: the skeleton is in R^" + std::to_string(skeleton.dimension) +
                             " but the grid is " + std::to_string(D) + "-dimensional");
  std::size_t cells = 1;
  for (int n : shape) cells *= static_cast<std::size_t>(n);
  // A shadow point z = x + t v (x in a piece, t >= 0) lies within rho of y = m + t v on the piece's central ray,
  // and an edge through z has both ends within its length, at most sqrt(D), of z: so both ends are cells whose
  // centres lie within R = sqrt(D) + rho of the ray.  rho = 1/2 up to D = 3; in D >= 4 the (D-2)-dimensional
  // pieces are many (their count grows like rho^-(D-2)) and neighbouring pieces mark nearly the same cells, so
  // pieces of radius 3/2 walk a ninth as many rays with a somewhat wider reach.  Each cube the ray walks through holds
  // such a y, and the cells within R of a point of cube k are among k - floor(R) .. k + 1 + floor(R) per axis: those
  // are tested against the ray (a small margin covers rounding).  The work is proportional to the rays' lengths in
  // cubes: the shadow's surface in cells.
  bits_.assign((cells + 63) / 64, 0);
  const double rho = D >= 4 ? 1.5 : 0.5;
  const double reach = std::sqrt(static_cast<double>(D)) + rho;
  const double reach2 = (reach + 1e-6) * (reach + 1e-6);
  const int span = static_cast<int>(std::floor(reach));
  double vv = 0;
  for (double x : v) vv += x * x;
  std::vector<std::size_t> cell_stride(D, 1);
  for (int d = 1; d < D; ++d) cell_stride[d] = cell_stride[d - 1] * static_cast<std::size_t>(shape[d - 1]);
  std::vector<int> cell(D);
  std::vector<double> p(D);
  // The cells around cube kw; after a step of the walk along `axis` (>= 0) only the new face of the box, the rest
  // having been tested against this ray at the cube before.  The box is clipped to the grid first, then its cells
  // are counted through by an odometer over its other axes, the index kept along (no division per cell: this is
  // the walk's inner loop).
  int odometer_axes[kernel::kMaxGridDimensions + 1], lo[kernel::kMaxGridDimensions + 1],
      hi[kernel::kMaxGridDimensions + 1];
  auto mark_near = [&](const std::vector<int>& kw, const Eigen::VectorXd& m, int axis, int dir) {
    int free_axes = 0;
    std::size_t idx = 0;
    for (int d = 0; d < D; ++d) {
      if (d == axis) {
        lo[d] = hi[d] = dir > 0 ? kw[d] + span + 1 : kw[d] - span;
      } else {
        lo[d] = std::max(0, kw[d] - span);
        hi[d] = std::min(shape[d] - 1, kw[d] + span + 1);
        odometer_axes[free_axes++] = d;
      }
      if (lo[d] > hi[d] || lo[d] < 0 || hi[d] >= shape[d]) return;  // the box misses the grid
      cell[d] = lo[d];
      idx += static_cast<std::size_t>(lo[d]) * cell_stride[d];
    }
    while (true) {
      if (!((bits_[idx >> 6] >> (idx & 63)) & 1u)) {
        // Distance from the cell's centre to the ray m + t v, t >= 0.
        double pv = 0;
        for (int d = 0; d < D; ++d) {
          p[d] = cell[d] + 0.5 - m(d);
          pv += p[d] * v[d];
        }
        const double t = pv > 0 ? pv / vv : 0;
        double d2 = 0;
        for (int d = 0; d < D; ++d) d2 += (p[d] - t * v[d]) * (p[d] - t * v[d]);
        if (d2 <= reach2) bits_[idx >> 6] |= std::uint64_t{1} << (idx & 63);
      }
      int i = 0;
      for (; i < free_axes; ++i) {
        const int d = odometer_axes[i];
        if (cell[d] < hi[d]) {
          ++cell[d];
          idx += cell_stride[d];
          break;
        }
        idx -= static_cast<std::size_t>(cell[d] - lo[d]) * cell_stride[d];
        cell[d] = lo[d];
      }
      if (i == free_axes) break;
    }
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<int> k(D), step(D);
  std::vector<double> t_max(D), t_delta(D);
  // Walks the ray w0 + t v (dual coordinates: cell centre i + 0.5 at w = i), t >= 0, through the padded cubes,
  // marking each.
  auto walk = [&](const Eigen::VectorXd& centroid) {
    double t0 = 0, t1 = inf;
    Eigen::VectorXd w0 = centroid.array() - 0.5;
    for (int d = 0; d < D; ++d) {
      const double lo = -kPad, hi = shape[d] + kPad - 1e-9;
      if (v[d] == 0) {
        if (w0(d) < lo || w0(d) >= hi) return;
        continue;
      }
      double a = (lo - w0(d)) / v[d], b = (hi - w0(d)) / v[d];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (t0 > t1) return;
    for (int d = 0; d < D; ++d) {
      const double x = w0(d) + t0 * v[d];
      k[d] = std::clamp(static_cast<int>(std::floor(x)), -kPad, shape[d] + kPad - 1);
      if (v[d] > 0) {
        step[d] = 1;
        t_max[d] = (k[d] + 1 - w0(d)) / v[d];
        t_delta[d] = 1 / v[d];
      } else if (v[d] < 0) {
        step[d] = -1;
        t_max[d] = (k[d] - w0(d)) / v[d];
        t_delta[d] = -1 / v[d];
      } else {
        step[d] = 0;
        t_max[d] = inf;
        t_delta[d] = inf;
      }
    }
    int moved = -1;
    while (true) {
      mark_near(k, centroid, moved, moved < 0 ? 0 : step[moved]);
      int axis = 0;
      for (int d = 1; d < D; ++d)
        if (t_max[d] < t_max[axis]) axis = d;
      if (t_max[axis] > t1) break;
      k[axis] += step[axis];
      if (k[axis] < -kPad || k[axis] >= shape[axis] + kPad) break;
      t_max[axis] += t_delta[axis];
      moved = axis;
    }
  };
  for (const auto& c : skeleton.components) {
    if (c.simplex_order != D - 1)
      throw kernel::InputError("ShadowCells: skeleton component '" + c.name + "' is not made of (D-2)-simplices");
    Eigen::MatrixXd p(D, D - 1);
    for (std::size_t s = 0; s < c.simplex_count(); ++s) {
      for (int i = 0; i < D - 1; ++i) p.col(i) = c.vertices.col(c.simplex(s)[i]);
      if (!p.allFinite()) throw kernel::InputError("ShadowCells: skeleton component '" + c.name + "' is not finite");
      pieces_of(p, rho, &pieces_, walk);
    }
  }
  prefix_.resize(bits_.size());
  for (std::size_t w = 0; w < bits_.size(); ++w) {
    prefix_[w] = static_cast<std::uint32_t>(count_);
    count_ += static_cast<std::size_t>(__builtin_popcountll(bits_[w]));
  }
}

}  // namespace hsig::search
