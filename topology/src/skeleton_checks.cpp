#include "hsig/topology/skeleton_checks.hpp"

#include <algorithm>
#include <boost/multiprecision/cpp_int.hpp>
#include <climits>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>

#include "hsig/kernel/signature.hpp"

namespace hsig::topology {

namespace {

// Is the point in the closed union of the obstacle voxels (or the shell around the grid)?
bool in_obstacle(const kernel::GridND& g, const Eigen::VectorXd& x, bool shell) {
  const int D = g.dims();
  std::vector<int> lo(D), hi(D);
  for (int d = 0; d < D; ++d) {
    // The voxels whose closed cube contains x_d: floor(x_d), and floor(x_d) - 1 when x_d is an integer.
    const double f = std::floor(x(d));
    hi[d] = static_cast<int>(f);
    lo[d] = x(d) == f ? hi[d] - 1 : hi[d];
  }
  std::vector<int> v(lo);
  while (true) {
    bool outside = false;
    for (int d = 0; d < D; ++d) outside = outside || v[d] < 0 || v[d] >= g.shape[d];
    if (outside) {
      if (shell) return true;
    } else if (g.occupied[g.index(v)]) {
      return true;
    }
    int d = 0;
    while (d < D && v[d] == hi[d]) {
      v[d] = lo[d];
      ++d;
    }
    if (d == D) return false;
    ++v[d];
  }
}

// Connected components of a voxel set by union-find over the voxels (no cubical complex involved): `adjacent`
// says which offsets in {-1, 0, 1}^D join two voxels.  Returns the count and whether each root touches the border.
struct VoxelComponents {
  std::size_t count = 0;
  std::size_t touching_border = 0;
};

VoxelComponents voxel_components(const std::vector<int>& shape, const std::vector<std::uint8_t>& in,
                                 bool corner_adjacency) {
  const int D = static_cast<int>(shape.size());
  std::size_t n = 1;
  std::vector<std::size_t> stride(D);
  for (int d = 0; d < D; ++d) {
    stride[d] = n;
    n *= static_cast<std::size_t>(shape[d]);
  }
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  // The "earlier" half of the neighbourhood: offsets whose last non-zero entry is -1.
  std::vector<std::vector<int>> offsets;
  const int around = static_cast<int>(std::pow(3, D));
  for (int m = 0; m < around; ++m) {
    std::vector<int> o(D);
    int r = m, nonzero = 0, last = 0;
    for (int d = 0; d < D; ++d) {
      o[d] = r % 3 - 1;
      r /= 3;
      if (o[d]) {
        ++nonzero;
        last = o[d];
      }
    }
    if (nonzero == 0 || last != -1 || (!corner_adjacency && nonzero != 1)) continue;
    offsets.push_back(o);
  }
  std::vector<int> p(D, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i]) {
      for (const auto& o : offsets) {
        bool inside = true;
        std::size_t j = i;
        for (int d = 0; d < D && inside; ++d) {
          const int q = p[d] + o[d];
          inside = q >= 0 && q < shape[d];
          j = j + static_cast<std::size_t>(q) * stride[d] - static_cast<std::size_t>(p[d]) * stride[d];
        }
        if (inside && in[j]) parent[find(i)] = find(j);
      }
    }
    for (int d = 0; d < D && ++p[d] == shape[d]; ++d) p[d] = 0;
  }
  VoxelComponents c;
  std::vector<std::uint8_t> border(n, 0);
  std::fill(p.begin(), p.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i]) {
      bool b = false;
      for (int d = 0; d < D; ++d) b = b || p[d] == 0 || p[d] == shape[d] - 1;
      if (b) border[find(i)] = 1;
    }
    for (int d = 0; d < D && ++p[d] == shape[d]; ++d) p[d] = 0;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (in[i] && find(i) == i) {
      ++c.count;
      if (border[i]) ++c.touching_border;
    }
  return c;
}

// The Euler characteristic of the closed union of the obstacle voxels (with the shell: the grid padded by a layer
// of occupied voxels), counting each lattice cell once: a cell belongs when a voxel it bounds is occupied.  By cell
// type — the axes along which the cell spans an interval; along the others it is a point, between voxels j - 1 and
// j — the cells of one type that belong are the voxels dilated by one step along each point axis: 2^D passes over
// arrays of about the grid's size (a 258^3 grid: 8 types, 0.2 s), instead of a test per lattice cell.
long long euler_characteristic(const std::vector<int>& shape, const std::vector<std::uint8_t>& occ) {
  const int D = static_cast<int>(shape.size());
  long long chi = 0;
  for (unsigned type = 0; type < (1u << D); ++type) {
    std::vector<std::size_t> ext(shape.begin(), shape.end());
    std::vector<std::uint8_t> m = occ, next;
    for (int d = 0; d < D; ++d) {
      if (type >> d & 1u) continue;
      std::size_t inner = 1, outer = 1;
      for (int e = 0; e < d; ++e) inner *= ext[e];
      for (int e = d + 1; e < D; ++e) outer *= ext[e];
      const std::size_t n = ext[d];
      next.assign(outer * (n + 1) * inner, 0);
      for (std::size_t o = 0; o < outer; ++o)
        for (std::size_t j = 0; j <= n; ++j) {
          std::uint8_t* out = next.data() + (o * (n + 1) + j) * inner;
          if (j > 0) {
            const std::uint8_t* below = m.data() + (o * n + j - 1) * inner;
            for (std::size_t i = 0; i < inner; ++i) out[i] |= below[i];
          }
          if (j < n) {
            const std::uint8_t* above = m.data() + (o * n + j) * inner;
            for (std::size_t i = 0; i < inner; ++i) out[i] |= above[i];
          }
        }
      m.swap(next);
      ext[d] = n + 1;
    }
    const auto members = static_cast<long long>(std::count_if(m.begin(), m.end(), [](std::uint8_t x) { return x; }));
    chi += (__builtin_popcount(type) % 2) ? -members : members;
  }
  return chi;
}

// rank H_k of the closed obstacle voxels (+ shell) by elementary means — voxel components, the components of the
// free space, the Euler characteristic — where such a formula exists: k = 0, k = D - 1 (Alexander duality: the
// bounded components of the complement), and k = 1 in R^3 (b_1 = b_0 + b_2 - chi).  -1 otherwise.
long long elementary_rank(const kernel::GridND& g, int k, bool shell) {
  const int D = g.dims();
  std::vector<int> shape = g.shape;
  std::vector<std::uint8_t> occ;
  if (shell) {
    for (auto& s : shape) s += 2;
    std::size_t n = 1;
    for (int s : shape) n *= static_cast<std::size_t>(s);
    occ.assign(n, 1);
    // Each grid cell to its padded index: one more on every axis.
    std::size_t offset = 0, stride = 1;
    for (int d = 0; d < D; ++d) {
      offset += stride;
      stride *= static_cast<std::size_t>(shape[d]);
    }
    std::vector<int> p(D, 0);
    for (std::size_t i = 0, at = offset; i < g.size(); ++i) {
      occ[at] = g.occupied[i] ? 1 : 0;
      // The next grid cell: carry along the axes, a padded row / slab jumping the two shell layers it crosses.
      ++at;
      std::size_t padded_stride = 1;
      for (int d = 0; d < D; ++d) {
        if (++p[d] < g.shape[d]) break;
        p[d] = 0;
        at += 2 * padded_stride;
        padded_stride *= static_cast<std::size_t>(shape[d]);
      }
    }
  } else {
    occ = g.occupied.to_bytes();
  }
  std::vector<std::uint8_t> free(occ.size());
  for (std::size_t i = 0; i < occ.size(); ++i) free[i] = occ[i] ? 0 : 1;
  auto b0 = [&] { return static_cast<long long>(voxel_components(shape, occ, true).count); };
  // Bounded free components: open free voxels join through shared (D-1)-faces; with the shell all are bounded.
  auto bounded_free = [&] {
    const VoxelComponents f = voxel_components(shape, free, false);
    return static_cast<long long>(shell ? f.count : f.count - f.touching_border);
  };
  if (k == 0) return b0();
  if (k == D - 1) return bounded_free();
  if (D == 3 && k == 1) return b0() + bounded_free() - euler_characteristic(shape, occ);
  return -1;
}

std::string point_text(const Eigen::VectorXd& p) {
  std::ostringstream s;
  s << "(";
  for (Eigen::Index d = 0; d < p.size(); ++d) s << (d ? ", " : "") << p(d);
  s << ")";
  return s.str();
}

}  // namespace

bool SkeletonReport::passed() const {
  for (const auto& c : checks)
    if (!c.skipped && !c.passed) return false;
  return true;
}

std::string SkeletonReport::failures() const {
  std::string s;
  for (const auto& c : checks)
    if (!c.skipped && !c.passed) s += (s.empty() ? "" : "; ") + c.name + ": " + c.detail;
  return s;
}

Eigen::MatrixXd linking_numbers(const std::vector<kernel::Component>& tests, const kernel::Chain& skeleton) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(tests.size()), static_cast<Eigen::Index>(skeleton.components.size()));
  if (tests.empty() || skeleton.components.empty()) return m;
  kernel::Chain W;
  W.dimension = skeleton.dimension;
  W.components = tests;
  kernel::SignatureOptions opt;
  opt.method = kernel::Method::Exact;
  return kernel::signature(skeleton, W, opt, "skeleton", "free-space test cycles").phi;
}

long long integer_determinant(const Eigen::MatrixXd& m) {
  using boost::multiprecision::cpp_int;
  if (m.rows() != m.cols()) return 0;
  const Eigen::Index n = m.rows();
  if (n == 0) return 1;
  std::vector<std::vector<cpp_int>> a(n, std::vector<cpp_int>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) a[i][j] = static_cast<long long>(std::llround(m(i, j)));
  // Bareiss: every division is exact, so the last pivot is the determinant.
  cpp_int prev = 1;
  int sign = 1;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (a[k][k] == 0) {
      Eigen::Index r = k + 1;
      while (r < n && a[r][k] == 0) ++r;
      if (r == n) return 0;
      std::swap(a[k], a[r]);
      sign = -sign;
    }
    for (Eigen::Index i = k + 1; i < n; ++i)
      for (Eigen::Index j = k + 1; j < n; ++j) a[i][j] = (a[i][j] * a[k][k] - a[i][k] * a[k][j]) / prev;
    prev = a[k][k];
  }
  cpp_int det = abs(a[n - 1][n - 1]);
  return det > LLONG_MAX ? LLONG_MAX : static_cast<long long>(det);
}

SkeletonReport check_grid_skeleton(const kernel::GridND& grid, const kernel::Chain& skeleton, const CheckOptions& opt) {
  const int D = grid.dims();
  if (skeleton.dimension != D)
    throw kernel::InputError("the skeleton is in R^" + std::to_string(skeleton.dimension) + " but the grid has " +
                             std::to_string(D) + " axes");
  int k = -1;
  for (const auto& c : skeleton.components) {
    if (k >= 0 && c.simplex_dimension() != k) throw kernel::InputError("the skeleton's components mix dimensions");
    k = c.simplex_dimension();
    if (!kernel::is_closed(c)) throw kernel::InputError("skeleton component '" + c.name + "' is not a cycle");
  }
  if (opt.N != 0) {
    if (opt.N < 2 || opt.N > D) throw kernel::InputError("check_grid_skeleton: N must lie in 2 .. D");
    if (k >= 0 && k != D - opt.N)
      throw kernel::InputError("the skeleton's simplices are of dimension " + std::to_string(k) +
                               ", not D - N = " + std::to_string(D - opt.N));
    k = D - opt.N;
  }
  if (k < 0) k = D - 2;  // an empty skeleton of unknown N: checked as the usual N = 2
  const int N = D - k;
  SkeletonReport r;
  // 1. Every vertex and every simplex's centroid lies in the closed obstacle voxels (or the shell).
  {
    SkeletonCheck c{"inside", true, false, ""};
    std::size_t tested = 0;
    for (const auto& comp : skeleton.components) {
      auto test = [&](const Eigen::VectorXd& p, const char* what) {
        ++tested;
        if (c.passed && !in_obstacle(grid, p, opt.shell)) {
          c.passed = false;
          c.detail = "component '" + comp.name + "': " + what + " " + point_text(p) + " lies in free space";
        }
      };
      for (Eigen::Index v = 0; v < comp.vertices.cols(); ++v) test(comp.vertices.col(v), "vertex");
      for (std::size_t s = 0; s < comp.simplex_count(); ++s) {
        Eigen::VectorXd m = Eigen::VectorXd::Zero(D);
        for (int i = 0; i < comp.simplex_order; ++i) m += comp.vertices.col(comp.simplex(s)[i]);
        test(m / comp.simplex_order, "simplex centroid");
      }
    }
    if (c.passed) c.detail = std::to_string(tested) + " points in the obstacles";
    r.checks.push_back(c);
  }
  // 2. The number of cycles against the rank computed independently of the cubical code that made the skeleton:
  // by elementary formulas where they exist, and by GUDHI (another cubical implementation) within its bound.
  const std::string of = "(obstacles" + std::string(opt.shell ? " + shell" : "") + ")";
  const std::string cycles = std::to_string(skeleton.components.size()) + " cycles; ";
  bool have_rank = false;
  {
    long long rank = elementary_rank(grid, k, opt.shell);
    SkeletonCheck c{"rank-euler", false, rank < 0, ""};
    if (rank < 0) {
      c.detail = "skipped: no elementary formula for b_" + std::to_string(k) + " in R^" + std::to_string(D);
    } else {
      if (k == 0 && opt.shell && rank > 0) --rank;  // the shell's own component carries no class
      r.expected_rank = static_cast<std::size_t>(rank);
      have_rank = true;
      c.passed = skeleton.components.size() == r.expected_rank;
      c.detail = cycles + "b_" + std::to_string(k) + of + " = " + std::to_string(rank) +
                 (k == 0       ? " (voxel components)"
                  : k == D - 1 ? " (bounded components of the free space)"
                               : " (b_0 + b_2 - Euler characteristic)");
    }
    r.checks.push_back(c);
  }
  {
    std::size_t bitmap = 1;
    for (int d = 0; d < D; ++d) bitmap *= static_cast<std::size_t>(2 * (grid.shape[d] + (opt.shell ? 2 : 0)) + 1);
    SkeletonCheck c{"rank-gudhi", false, bitmap > opt.max_gudhi_cells, ""};
    if (c.skipped) {
      c.detail = "skipped: GUDHI's complex would have " + std::to_string(bitmap) + " cells, beyond " +
                 std::to_string(opt.max_gudhi_cells);
    } else {
      r.betti = gudhi_betti_numbers(grid, opt.shell);
      std::size_t rank = static_cast<std::size_t>(r.betti[k]);
      if (k == 0 && opt.shell && rank > 0) --rank;
      if (!have_rank) r.expected_rank = rank;
      have_rank = true;
      c.passed = skeleton.components.size() == rank;
      c.detail = cycles + "GUDHI: b_" + std::to_string(k) + of + " = " + std::to_string(rank);
    }
    r.checks.push_back(c);
  }
  // 3 and 4. Alexander duality: b_{N-1} of the free space equals that rank, and the linking matrix of the free
  // space's generators with the skeleton is unimodular.
  {
    HomologyGenerators tests;
    CubicalOptions co = opt.cubical;
    if (opt.max_free_cells < co.max_cells) {
      co.max_cells = opt.max_free_cells;
      co.bound_name = "the free-space checks' bound";
    }
    bool have = true;
    std::string why;
    try {
      // With the shell the obstacles' complement in S^D is the free space inside the grid (and a ball around
      // infinity); without it, R^D minus the obstacles, whose border-touching parts the outside surrounds.
      tests = voxel_homology(grid, opt.shell ? VoxelComplex::FreeSpace : VoxelComplex::FreeSpaceUnbounded, N - 1, co);
    } catch (const kernel::LimitExceeded& e) {
      have = false;
      why = e.what();
    }
    if (!have) {
      r.checks.push_back({"rank-duality", false, true, "skipped: " + why});
      r.checks.push_back({"linking-unimodular", false, true, "skipped: " + why});
      return r;
    }
    if (N - 1 == 0) {
      // Points of the free space: drop nothing (the free space has no shell).
    }
    r.free_rank = tests.cycles.size();
    // The free space's generators are the test cycles of the linking check: their number must be the rank, or a
    // unimodular matrix against too few of them would prove nothing.
    if (have_rank)
      r.checks.push_back({"rank-duality", r.free_rank == r.expected_rank, false,
                          "b_" + std::to_string(N - 1) + "(free space) = " + std::to_string(r.free_rank) +
                              " against b_" + std::to_string(k) + of + " = " + std::to_string(r.expected_rank)});
    else
      r.checks.push_back({"rank-duality", false, true,
                          "skipped: no independent rank to compare b_" + std::to_string(N - 1) +
                              "(free space) = " + std::to_string(r.free_rank) + " with"});
    SkeletonCheck c{"linking-unimodular", false, false, ""};
    if (tests.cycles.size() != skeleton.components.size()) {
      c.detail = std::to_string(tests.cycles.size()) + " free-space test cycles for " +
                 std::to_string(skeleton.components.size()) + " skeleton cycles: the linking matrix is not square";
      if (!tests.cycles.empty() && !skeleton.components.empty()) r.linking = linking_numbers(tests.cycles, skeleton);
    } else if (tests.cycles.empty()) {
      c.passed = true;
      c.detail = "no cycles (nothing to link)";
    } else {
      r.linking = linking_numbers(tests.cycles, skeleton);
      const long long det = integer_determinant(r.linking);
      c.passed = det == 1;
      c.detail = "|det| of the " + std::to_string(r.linking.rows()) + " x " + std::to_string(r.linking.cols()) +
                 " linking matrix against the free space's generators = " + std::to_string(det);
      if (det == 0) {
        for (Eigen::Index j = 0; j < r.linking.cols(); ++j)
          if (r.linking.col(j).cwiseAbs().maxCoeff() == 0)
            c.detail += "; component '" + skeleton.components[j].name + "' links no free-space cycle";
      }
    }
    r.checks.push_back(c);
  }
  return r;
}

}  // namespace hsig::topology
