// Skeleta of voxel obstacles (topology/grid_skeleton.hpp) against mathematics: the number of generators is the
// known rank of H_{D-N} (a ring 1, a ball 0, a thickened torus 2, a floor-to-ceiling pillar 1 through the shell, a
// 4-D scene b_2 = 2), every cycle lies in the obstacles, and the linking matrix against the free space's generators
// is unimodular; wrong skeleta fail the check that names their fault.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "hsig/kernel/exact.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/topology/cubical_homology.hpp"
#include "hsig/topology/grid_skeleton.hpp"
#include "hsig/topology/representative_points.hpp"

using namespace hsig;
using namespace hsig::kernel;
using namespace hsig::topology;

namespace {

// A grid whose voxel (x, y, z, ...) is occupied when inside(centre) holds.
GridND voxels(std::vector<int> shape, const std::function<bool(const Eigen::VectorXd&)>& inside) {
  GridND g;
  g.shape = shape;
  g.occupied.assign(g.size(), 0);
  for (std::uint32_t i = 0; i < g.size(); ++i) {
    const auto c = g.cell(i);
    Eigen::VectorXd p(c.size());
    for (std::size_t d = 0; d < c.size(); ++d) p(d) = c[d] + 0.5;
    g.occupied[i] = inside(p);
  }
  return g;
}

bool torus(const Eigen::VectorXd& p, Eigen::Vector3d c, double R, double r) {
  return std::hypot(std::hypot(p(0) - c(0), p(1) - c(1)) - R, p(2) - c(2)) <= r;
}

const SkeletonCheck& check(const SkeletonReport& r, const std::string& name) {
  for (const auto& c : r.checks)
    if (c.name == name) return c;
  throw std::runtime_error("no check " + name);
}

// Every check passed; rank-euler may be skipped only where no elementary formula exists (b_2 in R^4).
void expect_all_pass(const GridSkeleton& s, std::size_t rank) {
  EXPECT_EQ(s.skeleton.components.size(), rank);
  for (const auto& c : s.report.checks) {
    const bool no_formula = c.name == "rank-euler" && c.detail.find("no elementary formula") != std::string::npos;
    EXPECT_TRUE((c.passed && !c.skipped) || (c.skipped && no_formula)) << c.name << ": " << c.detail;
  }
  EXPECT_EQ(s.report.expected_rank, rank);
  EXPECT_EQ(s.report.free_rank, rank);
}

}  // namespace

TEST(GridSkeleton, RingHasOneLoopLinkingTheMeridianOnce) {
  const GridND g = voxels({16, 16, 16}, [](const Eigen::VectorXd& p) { return torus(p, {8, 8, 8}, 4, 1.3); });
  const GridSkeleton s = grid_skeleton(g);
  expect_all_pass(s, 1);
  // Independently: a meridian loop around the tube (in free space) links the generator once.
  Component meridian = polygon_circle(3, 32, 2.2, Eigen::Vector3d(12, 8, 8), 0, 2);
  EXPECT_EQ(std::abs(exact_phi(meridian, s.skeleton.components[0]).value), 1);
}

TEST(GridSkeleton, BallHasNoLoopAndAPoint) {
  const GridND g =
      voxels({12, 12, 12}, [](const Eigen::VectorXd& p) { return (p - Eigen::Vector3d(6, 6, 6)).norm() <= 3; });
  expect_all_pass(grid_skeleton(g), 0);
  GridSkeletonOptions points;
  points.N = 3;
  const GridSkeleton s = grid_skeleton(g, points);
  expect_all_pass(s, 1);
  EXPECT_EQ(s.skeleton.components[0].simplex_order, 1);
}

TEST(GridSkeleton, ThickenedTorusShellHasTwoLoops) {
  // A hollow torus (tube radius 2.6 minus 1.4): T^2 x I, rank H_1 = 2 — the case mean-curvature flow gets wrong.
  const GridND g = voxels({20, 20, 12}, [](const Eigen::VectorXd& p) {
    return torus(p, {10, 10, 6}, 6, 2.6) && !torus(p, {10, 10, 6}, 6, 1.4);
  });
  expect_all_pass(grid_skeleton(g), 2);
}

TEST(GridSkeleton, PillarAndArchCloseThroughTheOutside) {
  // A floor-to-ceiling pillar and an arch standing on the floor: each carries one loop, closed through the shell.
  const GridND g = voxels({16, 16, 12}, [](const Eigen::VectorXd& p) {
    const bool pillar = std::hypot(p(0) - 4, p(1) - 8) <= 1.5;
    const bool arch = std::abs(p(1) - 8) <= 1 && std::abs(std::hypot(p(0) - 11, p(2)) - 5) <= 1.2;
    return pillar || arch;
  });
  const GridSkeleton s = grid_skeleton(g);
  expect_all_pass(s, 2);
  GridSkeletonOptions no_shell;
  no_shell.checks.shell = false;
  EXPECT_EQ(grid_skeleton(g, no_shell).skeleton.components.size(), 0u);  // without the shell they are contractible
}

TEST(GridSkeleton, TwoDimensionalPointsMatchTheRepresentativePoints) {
  const GridND g = voxels({30, 20}, [](const Eigen::VectorXd& p) {
    return (p - Eigen::Vector2d(8, 10)).norm() < 3 || (p - Eigen::Vector2d(20, 8)).norm() < 4 || p(1) < 2;
  });
  const GridSkeleton s = grid_skeleton(g);
  expect_all_pass(s, 2);  // the band along the border touches the shell: no class
  Grid2D g2;
  g2.width = 30;
  g2.height = 20;
  g2.occupied = g.occupied.to_bytes();
  EXPECT_EQ(representative_points(g2).components.size(), 2u);
}

TEST(GridSkeleton, FourDimensionalSceneHasTwoSurfaces) {
  // X-Y-Z-T, 10^3 x 12: a ring moving along x, a static pillar, and a ball that exists for a few steps only.
  // b_2(obstacles + shell) = 2: the ring's swept torus and the pillar's sheet closed through the shell; the
  // transient ball is a 4-ball and carries nothing.
  const GridND g = voxels({10, 10, 10, 12}, [](const Eigen::VectorXd& p) {
    const double t = p(3);
    const bool ring = std::hypot(std::hypot(p(0) - (3 + 0.25 * t), p(1) - 5) - 2.2, p(2) - 5) <= 0.9;
    const bool pillar = std::hypot(p(0) - 8.5, p(1) - 2) <= 1.1;
    const bool ball = t > 4 && t < 8 && (p.head<3>() - Eigen::Vector3d(8, 8, 8)).norm() <= 1.5;
    return ring || pillar || ball;
  });
  const GridSkeleton s = grid_skeleton(g);
  expect_all_pass(s, 2);
  for (const auto& c : s.skeleton.components) {
    EXPECT_EQ(c.simplex_order, 3);
    EXPECT_TRUE(is_closed(c));
  }
}

TEST(GridSkeleton, RandomGridsThreeIndependentRanksAgree) {
  // Random voxel sets (many loops, cavities, pieces touching the border): the number of generators found by the
  // collapsed PHAT reduction must equal GUDHI's Betti number and, where it exists, the elementary one (voxel
  // components, Euler characteristic), for every N, with and without the shell; and the linking check must pass.
  std::mt19937 rng(11);
  struct Case {
    std::vector<int> shape;
    double density;
  };
  const std::vector<Case> cases = {{{14, 11}, 0.45},   {{9, 8, 7}, 0.3},    {{9, 8, 7}, 0.5},
                                   {{10, 9, 8}, 0.62}, {{5, 5, 4, 4}, 0.4}, {{5, 4, 4, 5}, 0.55}};
  int grids = 0;
  for (const Case& cs : cases)
    for (int rep = 0; rep < 4; ++rep) {
      GridND g;
      g.shape = cs.shape;
      g.occupied.resize(g.size());
      std::bernoulli_distribution occupied(cs.density);
      for (std::size_t i = 0; i < g.size(); ++i) g.occupied[i] = occupied(rng);
      const int D = g.dims();
      for (int N = 2; N <= D; ++N)
        for (const bool shell : {true, false}) {
          GridSkeletonOptions o;
          o.N = N;
          o.checks.shell = shell;
          const GridSkeleton sk = grid_skeleton(g, o);
          const std::string what = "D " + std::to_string(D) + " N " + std::to_string(N) + (shell ? " shell" : "");
          EXPECT_TRUE(check(sk.report, "rank-gudhi").passed) << what << ": " << check(sk.report, "rank-gudhi").detail;
          const SkeletonCheck& euler = check(sk.report, "rank-euler");
          EXPECT_TRUE(euler.passed || euler.skipped) << what << ": " << euler.detail;
          const int k = D - N;
          EXPECT_EQ(euler.skipped, !(k == 0 || k == D - 1 || (D == 3 && k == 1))) << what;
          ASSERT_EQ(sk.report.betti.size(), static_cast<std::size_t>(D));
          EXPECT_TRUE(check(sk.report, "inside").passed) << what;
          EXPECT_TRUE(check(sk.report, "rank-duality").passed)
              << what << ": " << check(sk.report, "rank-duality").detail;
          EXPECT_TRUE(check(sk.report, "linking-unimodular").passed)
              << what << ": " << check(sk.report, "linking-unimodular").detail;
          ++grids;
        }
    }
  EXPECT_EQ(grids, 4 * (2 + 3 * 4 + 2 * 6));
}

TEST(GridSkeleton, WrongSkeletaFailTheCheckThatNamesTheirFault) {
  const GridND g = voxels({24, 16, 16}, [](const Eigen::VectorXd& p) {
    return torus(p, {7, 8, 8}, 4, 1.3) || torus(p, {17, 8, 8}, 4, 1.3);
  });
  const GridSkeleton right = grid_skeleton(g);
  expect_all_pass(right, 2);
  // A loop in free space.
  {
    Chain wrong{3, {polygon_circle(3, 24, 1.5, Eigen::Vector3d(7, 8, 8)), right.skeleton.components[1]}};
    const SkeletonReport r = check_grid_skeleton(g, wrong);
    EXPECT_FALSE(r.passed());
    EXPECT_FALSE(check(r, "inside").passed);
  }
  // A loop inside the obstacle but not around its hole: a small circle inside the tube.
  {
    Chain wrong{3, {polygon_circle(3, 24, 0.6, Eigen::Vector3d(11, 8, 8), 0, 2), right.skeleton.components[1]}};
    const SkeletonReport r = check_grid_skeleton(g, wrong);
    EXPECT_TRUE(check(r, "inside").passed) << check(r, "inside").detail;
    EXPECT_FALSE(check(r, "linking-unimodular").passed);
    EXPECT_NE(check(r, "linking-unimodular").detail.find("links no free-space cycle"), std::string::npos);
  }
  // One of the two holes missing.
  {
    Chain wrong{3, {right.skeleton.components[0]}};
    const SkeletonReport r = check_grid_skeleton(g, wrong);
    EXPECT_FALSE(check(r, "rank-gudhi").passed);
    EXPECT_NE(r.failures().find("rank-gudhi"), std::string::npos);
  }
  // Twice the same hole: square, but not unimodular.
  {
    Chain wrong{3, {right.skeleton.components[0], right.skeleton.components[0]}};
    EXPECT_FALSE(check(check_grid_skeleton(g, wrong), "linking-unimodular").passed);
  }
}

TEST(CubicalHomology, IntegerDeterminantIsExact) {
  Eigen::MatrixXd m(3, 3);
  m << 2, -1, 0, -1, 2, -1, 0, -1, 2;
  EXPECT_EQ(integer_determinant(m), 4);
  Eigen::MatrixXd u(2, 2);
  u << 0, 1, 1, 0;
  EXPECT_EQ(integer_determinant(u), 1);
  Eigen::MatrixXd s(2, 2);
  s << 1, 2, 2, 4;
  EXPECT_EQ(integer_determinant(s), 0);
}

// Obstacle components by runs against a flood fill written here (8-adjacency, labels in the row-major order of the
// components' first cells): the same label on every cell of random grids of every density, speckle and all, and
// label_at agrees with the cell labels; the component table (size, border, first cell) follows from them.
TEST(RepresentativePoints, RunLabelsAreTheFloodFillsOnRandomGrids) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    Grid2D g;
    g.width = 1 + static_cast<int>(rng() % 40);
    g.height = 1 + static_cast<int>(rng() % 40);
    const double density = (trial % 10) / 10.0 + 0.05;
    g.occupied.resize(static_cast<std::size_t>(g.width) * g.height);
    for (auto& c : g.occupied) c = std::uniform_real_distribution<double>(0, 1)(rng) < density;
    std::vector<int> flood(g.occupied.size(), -1);
    int n = 0;
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        if (!g.at(x, y) || flood[static_cast<std::size_t>(y) * g.width + x] >= 0) continue;
        std::vector<std::pair<int, int>> stack{{x, y}};
        flood[static_cast<std::size_t>(y) * g.width + x] = n;
        while (!stack.empty()) {
          const auto [cx, cy] = stack.back();
          stack.pop_back();
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              if (g.inside(cx + dx, cy + dy) && g.at(cx + dx, cy + dy) &&
                  flood[static_cast<std::size_t>(cy + dy) * g.width + cx + dx] < 0) {
                flood[static_cast<std::size_t>(cy + dy) * g.width + cx + dx] = n;
                stack.push_back({cx + dx, cy + dy});
              }
        }
        ++n;
      }
    int count = -1;
    EXPECT_EQ(label_obstacles(g, &count), flood) << "trial " << trial;
    EXPECT_EQ(count, n);
    const ObstacleRuns runs = obstacle_runs(g);
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        ASSERT_EQ(runs.label_at(x, y), flood[static_cast<std::size_t>(y) * g.width + x]) << x << "," << y;
    const Obstacles2D obs = obstacles_2d(g, 3);
    ASSERT_EQ(obs.components.size(), static_cast<std::size_t>(n));
    std::vector<std::size_t> cells(n, 0);
    std::vector<bool> border(n, false);
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        if (const int l = flood[static_cast<std::size_t>(y) * g.width + x]; l >= 0) {
          ++cells[l];
          if (x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1) border[l] = true;
        }
    for (int l = 0; l < n; ++l) {
      EXPECT_EQ(obs.components[l].cells, cells[l]);
      EXPECT_EQ(obs.components[l].touches_border, border[l]);
      EXPECT_EQ(flood[static_cast<std::size_t>(obs.components[l].y) * g.width + obs.components[l].x], l);
      EXPECT_EQ(obs.components[l].has_point, !border[l] && cells[l] >= 3);
    }
  }
}
