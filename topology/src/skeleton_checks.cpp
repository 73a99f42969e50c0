#include "hsig/topology/skeleton_checks.hpp"

#include "hsig/kernel/signature.hpp"

#include <boost/multiprecision/cpp_int.hpp>

#include <climits>
#include <cmath>
#include <sstream>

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
  if (k < 0) k = D - 2;  // an empty skeleton: checked as the usual N = 2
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
  // 2. The number of cycles against the rank by GUDHI (an independent cubical implementation).
  {
    const std::vector<int> betti = gudhi_betti_numbers(grid, opt.shell);
    std::size_t rank = static_cast<std::size_t>(betti[k]);
    if (k == 0 && opt.shell && rank > 0) --rank;  // the shell's own component carries no class
    r.expected_rank = rank;
    SkeletonCheck c{"rank-gudhi", skeleton.components.size() == rank, false, ""};
    c.detail = std::to_string(skeleton.components.size()) + " cycles; GUDHI: b_" + std::to_string(k) +
               "(obstacles" + (opt.shell ? " + shell" : "") + ") = " + std::to_string(rank);
    r.checks.push_back(c);
  }
  // 3 and 4. Alexander duality: b_{N-1} of the free space equals that rank, and the linking matrix of the free
  // space's generators with the skeleton is unimodular.
  {
    HomologyGenerators tests;
    CubicalOptions co = opt.cubical;
    co.max_cells = std::min(co.max_cells, opt.max_free_cells);
    bool have = true;
    std::string why;
    try {
      tests = voxel_homology(grid, VoxelComplex::FreeSpace, N - 1, co);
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
    r.checks.push_back({"rank-duality", r.free_rank == r.expected_rank, false,
                        "b_" + std::to_string(N - 1) + "(free space) = " + std::to_string(r.free_rank) +
                            " against b_" + std::to_string(k) + "(obstacles) = " + std::to_string(r.expected_rank)});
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
