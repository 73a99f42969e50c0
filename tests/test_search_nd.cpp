// Lifted search on D-dimensional grids with chain-file skeleta: the 16^3 ring-and-pillar case, and a 4-D grid.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <type_traits>

#include "hsig/io/chain_json.hpp"
#include "hsig/io/map2d.hpp"
#include "hsig/io/roadmap_graph.hpp"
#include "hsig/kernel/exact.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/graph_space.hpp"
#include "hsig/search/grid_space_2d.hpp"
#include "hsig/search/grid_space_nd.hpp"
#include "hsig/search/lifted_astar.hpp"
#include "hsig/search/time_grid_space.hpp"
#include "hsig/topology/representative_points.hpp"

using namespace hsig;
using namespace hsig::kernel;
using namespace hsig::search;

namespace {

// The closed loop a + reverse(b) through cell centres.
Component loop_of(const GridSpaceND& space, const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
  const int D = space.dims();
  Component c = make_component(D, 1, "loop");
  std::vector<std::uint32_t> seq(a.begin(), a.end());
  for (auto it = b.rbegin() + 1; it != b.rend() - 1; ++it) seq.push_back(*it);
  for (auto v : seq) {
    const auto cell = space.cell(v);
    Eigen::VectorXd p(D);
    for (int d = 0; d < D; ++d) p(d) = cell[d] + 0.5;
    c.add_vertex(p);
  }
  const int n = static_cast<int>(seq.size());
  for (int i = 0; i < n; ++i) c.add_simplex({i, (i + 1) % n});
  return c;
}

void check_nd(const GridSpaceND& space, const Chain& skeleton, const SearchResult<std::uint32_t>& r) {
  double last = 0;
  for (const auto& c : r.classes) {
    EXPECT_GE(c.cost, last - 1e-12);
    last = c.cost;
    double cost = 0;
    for (std::size_t i = 0; i + 1 < c.path.size(); ++i) {
      const auto a = space.cell(c.path[i]), b = space.cell(c.path[i + 1]);
      int nz = 0;
      for (int d = 0; d < space.dims(); ++d) {
        EXPECT_LE(std::abs(a[d] - b[d]), 1);
        nz += a[d] != b[d];
      }
      EXPECT_TRUE(space.free(a) && space.free(b));
      cost += std::sqrt(static_cast<double>(nz));
    }
    EXPECT_NEAR(cost, c.cost, 1e-9);
  }
  for (std::size_t i = 0; i < r.classes.size(); ++i)
    for (std::size_t j = i + 1; j < r.classes.size(); ++j) {
      const Component loop = loop_of(space, r.classes[i].path, r.classes[j].path);
      const auto si = to_dense(r.classes[i].signature, skeleton.components.size());
      const auto sj = to_dense(r.classes[j].signature, skeleton.components.size());
      bool differs = false;
      for (std::size_t k = 0; k < skeleton.components.size(); ++k) {
        const std::int64_t lk = exact_phi(loop, skeleton.components[k]).value;
        EXPECT_EQ(lk, si[k] - sj[k]) << "signature difference is not the linking number";
        differs = differs || lk != 0;
      }
      EXPECT_TRUE(differs) << "classes " << i + 1 << " and " << j + 1 << " coincide";
    }
}

// The exact cost-to-go h solves Bellman's equations of the base graph: h = 0 on goal vertices, and elsewhere
// h(v) = min over moves v -> u of cost + h(u) (+inf without a finite one).  With positive costs on a finite graph
// the shortest distances are their only solution, so this checks h against the mathematics, not against itself.
template <class Space>
void expect_bellman(const Space& space, const CostToGo::element_type& h, std::uint32_t goal, std::size_t* finite) {
  ASSERT_EQ(h.size(), space.vertex_count());
  *finite = 0;
  for (std::uint32_t v = 0; v < h.size(); ++v) {
    bool is_goal = v == goal;
    if constexpr (std::is_same_v<Space, TimeGridSpace>) is_goal = space.is_goal(v, goal);
    double best = std::numeric_limits<double>::infinity();
    space.for_each_move(v, [&](std::uint32_t u, double cost) {
      EXPECT_GT(cost, 0.0);
      best = std::min(best, cost + h[u]);
    });
    if (is_goal) best = 0;
    if (std::isinf(best)) {
      EXPECT_TRUE(std::isinf(h[v])) << v;
    } else {
      ++*finite;
      EXPECT_NEAR(h[v], best, 1e-9 * (1 + best)) << v;
    }
  }
}

// Same cost rank by rank: two optimal searches may break ties between equal-cost classes differently, never costs.
void expect_same_costs(const SearchResult<std::uint32_t>& a, const SearchResult<std::uint32_t>& b) {
  ASSERT_EQ(a.classes.size(), b.classes.size());
  for (std::size_t i = 0; i < a.classes.size(); ++i) EXPECT_NEAR(a.classes[i].cost, b.classes[i].cost, 1e-9) << i;
}

}  // namespace

TEST(SearchND, RingAndPillar16Cubed) {
  GridND g;
  g.shape = {16, 16, 16};
  g.occupied.assign(g.size(), 0);
  const Eigen::Vector3d ring_centre(5.5, 8.5, 8.5);
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        const Eigen::Vector3d p(x + 0.5, y + 0.5, z + 0.5);
        const Eigen::Vector2d q(p.x() - ring_centre.x(), p.y() - ring_centre.y());
        const double tube = std::hypot(q.norm() - 3.0, p.z() - ring_centre.z());
        const bool ring = tube <= 1.1;
        const bool pillar = std::hypot(p.x() - 12.5, p.y() - 8.5) <= 1.2;
        g.occupied[x + 16 * (y + 16 * z)] = ring || pillar;
      }
  // Skeleton (a chain file in data/search/): the ring's core circle, and the pillar's axis closed outside the grid.
  const Chain skeleton = io::read_chain_json(std::string(HSIG_SOURCE_DIR) + "/data/search/ring_pillar_skeleton.json");
  ASSERT_EQ(skeleton.components.size(), 2u);
  const auto grid = std::make_shared<const GridND>(g);
  ClassQuery q;
  q.k = 3;
  const auto run = lifted_astar_grid(grid, skeleton, true, 1.0, {0, 8, 8}, {15, 8, 8}, q, SearchBounds{});
  const auto& r = run.result;
  const auto& space = run.space;
  ASSERT_EQ(r.classes.size(), 3u);
  check_nd(*space, skeleton, r);
  // The exact cost-to-go heuristic: Bellman's equations hold, and the search finds the same costs with fewer
  // expansions.
  const CostToGo h = exact_cost_to_go(*space, space->vertex({15, 8, 8}));
  std::size_t finite = 0;
  expect_bellman(*space, *h, space->vertex({15, 8, 8}), &finite);
  EXPECT_GT(finite, g.size() / 2);
  BaseGraphOptions exact_h;
  exact_h.exact_heuristic = true;
  const auto run2 = lifted_astar_grid(grid, skeleton, true, 1.0, {0, 8, 8}, {15, 8, 8}, q, SearchBounds{}, exact_h);
  const auto& r2 = run2.result;
  expect_same_costs(r, r2);
  check_nd(*run2.space, skeleton, r2);
  EXPECT_LT(r2.expanded, r.expanded);
  // Edge signatures precomputed on two threads: the same result as on first use, path by path.
  {
    BaseGraphOptions pre;
    pre.precompute_threads = 2;
    const auto r3 = lifted_astar_grid(grid, skeleton, true, 1.0, {0, 8, 8}, {15, 8, 8}, q, SearchBounds{}, pre).result;
    ASSERT_EQ(r3.classes.size(), r.classes.size());
    for (std::size_t i = 0; i < r.classes.size(); ++i) {
      EXPECT_EQ(r3.classes[i].path, r.classes[i].path);
      EXPECT_EQ(r3.classes[i].signature, r.classes[i].signature);
    }
    EXPECT_EQ(r3.expanded, r.expanded);
  }
  // Phi edge signatures (closed forms of edge triangles through a base point, rounded): class labels differ from
  // the exact ones by a constant, so check_nd's linking numbers of the loops between classes still hold, and the
  // costs are the same.
  {
    BaseGraphOptions phi;
    phi.signatures = EdgeSignatureKind::Phi;
    phi.exact_heuristic = true;
    phi.precompute_threads = 2;
    const auto run4 = lifted_astar_grid(grid, skeleton, true, 1.0, {0, 8, 8}, {15, 8, 8}, q, SearchBounds{}, phi);
    expect_same_costs(r, run4.result);
    check_nd(*run4.space, skeleton, run4.result);
  }
  EXPECT_THROW(lifted_astar_grid(grid, skeleton, true, 1.0, {1, 8, 8}, {15, 8, 8}, q, SearchBounds{}),
               InputError);  // (1, 8, 8) lies in the ring
}

TEST(SearchND, FourDimensionalGridAroundATwoSphere) {
  // 8^4 grid, axis moves.  Obstacle: in the slice w = 3, the shell [2, 6)^3 minus [3, 5)^3; its H_2 generator is
  // a 2-sphere inside the shell: a triangulated sphere pushed onto the cube surface at L-infinity distance 1.5
  // from (4, 4, 4).  Loops link a 2-sphere in R^4, so paths from below the slice to the far corner fall into
  // classes that wind around it in w.
  GridND g;
  g.shape = {8, 8, 8, 8};
  g.occupied.assign(g.size(), 0);
  auto in_shell = [](const Eigen::Vector4d& p) {
    const bool inside = p.head<3>().minCoeff() >= 2 && p.head<3>().maxCoeff() < 6;
    const bool core = p.head<3>().minCoeff() >= 3 && p.head<3>().maxCoeff() < 5;
    return p(3) >= 3 && p(3) < 4 && inside && !core;
  };
  for (int w = 0; w < 8; ++w)
    for (int z = 0; z < 8; ++z)
      for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
          g.occupied[x + 8 * (y + 8 * (z + 8 * w))] = in_shell(Eigen::Vector4d(x + 0.5, y + 0.5, z + 0.5, w + 0.5));
  Chain skeleton;
  skeleton.dimension = 4;
  const Eigen::Vector4d c(4, 4, 4, 3.5);
  Component cube = sphere_surface(4, 1.0, Eigen::Vector4d::Zero(), {0, 1, 2}, 16, 24, false);
  for (Eigen::Index v = 0; v < cube.vertices.cols(); ++v) {
    Eigen::Vector4d p = cube.vertices.col(v);
    p *= 1.5 / p.head<3>().cwiseAbs().maxCoeff();
    cube.vertices.col(v) = p + c;
  }
  // The skeleton lies in the obstacle: every vertex and every triangle centroid is in an occupied cell.
  for (Eigen::Index v = 0; v < cube.vertices.cols(); ++v) ASSERT_TRUE(in_shell(cube.vertices.col(v)));
  for (std::size_t t = 0; t < cube.simplex_count(); ++t) {
    const Eigen::Vector4d m = (cube.vertices.col(cube.simplex(t)[0]) + cube.vertices.col(cube.simplex(t)[1]) +
                               cube.vertices.col(cube.simplex(t)[2])) /
                              3.0;
    ASSERT_TRUE(in_shell(m)) << t;
  }
  skeleton.components.push_back(cube);
  ClassQuery q;
  q.k = 2;
  const auto run = lifted_astar_grid(std::make_shared<const GridND>(g), skeleton, false, 1.0, {4, 4, 4, 2},
                                     {0, 0, 0, 0}, q, SearchBounds{});
  ASSERT_EQ(run.result.classes.size(), 2u);
  check_nd(*run.space, skeleton, run.result);
}

TEST(SearchRoadmap, GraphMLRoadmapClasses) {
  const std::string dir = std::string(HSIG_SOURCE_DIR) + "/data/search/";
  const auto shared_map = std::make_shared<const Roadmap>(io::read_roadmap(dir + "roadmap.graphml"));
  const Roadmap& map = *shared_map;
  ASSERT_EQ(map.dimension, 2);
  const Chain skeleton = io::read_chain_json(dir + "roadmap_points.json");
  // Start and goal: the vertices nearest (0, 6) and (12, 6).
  auto nearest = [&](double x, double y) {
    std::uint32_t best = 0;
    for (Eigen::Index i = 0; i < map.coords.cols(); ++i)
      if ((map.coords.col(i) - Eigen::Vector2d(x, y)).norm() < (map.coords.col(best) - Eigen::Vector2d(x, y)).norm())
        best = static_cast<std::uint32_t>(i);
    return best;
  };
  const std::uint32_t s = nearest(0, 6), t = nearest(12, 6);
  ClassQuery q;
  q.k = 6;
  const auto r = lifted_astar_roadmap(shared_map, skeleton, s, t, q, SearchBounds{}).result;
  ASSERT_EQ(r.classes.size(), 6u);
  {
    const RoadmapSpace space(shared_map, skeleton, 0);
    std::size_t finite = 0;
    expect_bellman(space, *exact_cost_to_go(space, t), t, &finite);
    EXPECT_EQ(finite, space.vertex_count());  // the roadmap is connected
    BaseGraphOptions exact_h;
    exact_h.exact_heuristic = true;
    expect_same_costs(r, lifted_astar_roadmap(shared_map, skeleton, s, t, q, SearchBounds{}, exact_h).result);
  }
  // Phi edge signatures on two threads: the same costs, and the same signature differences between classes.
  {
    BaseGraphOptions phi;
    phi.signatures = EdgeSignatureKind::Phi;
    phi.precompute_threads = 2;
    const auto r5 = lifted_astar_roadmap(shared_map, skeleton, s, t, q, SearchBounds{}, phi).result;
    expect_same_costs(r, r5);
    // Unique costs pick out the same classes in both runs.
    for (std::size_t i = 1; i < r.classes.size(); ++i) {
      if (std::abs(r.classes[i].cost - r.classes[i - 1].cost) < 1e-9) continue;
      if (i + 1 < r.classes.size() && std::abs(r.classes[i + 1].cost - r.classes[i].cost) < 1e-9) continue;
      const auto e0 = to_dense(r.classes[0].signature, 2), ei = to_dense(r.classes[i].signature, 2);
      const auto p0 = to_dense(r5.classes[0].signature, 2), pi = to_dense(r5.classes[i].signature, 2);
      for (int k = 0; k < 2; ++k) EXPECT_EQ(ei[k] - e0[k], pi[k] - p0[k]) << i;
    }
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> cost;
  for (const auto& e : map.edges) cost[{e.a, e.b}] = cost[{e.b, e.a}] = e.cost;
  double last = 0;
  for (const auto& c : r.classes) {
    double sum = 0;
    for (std::size_t i = 0; i + 1 < c.path.size(); ++i) {
      ASSERT_TRUE(cost.count({c.path[i], c.path[i + 1]})) << "path uses a non-edge";
      sum += cost[{c.path[i], c.path[i + 1]}];
    }
    EXPECT_NEAR(sum, c.cost, 1e-9);
    EXPECT_GE(c.cost, last - 1e-12);
    last = c.cost;
  }
  // Distinct classes, independently: the loop between two returned paths winds around some obstacle point.
  for (std::size_t i = 0; i < r.classes.size(); ++i)
    for (std::size_t j = i + 1; j < r.classes.size(); ++j) {
      Component loop = make_component(2, 1);
      std::vector<std::uint32_t> seq(r.classes[i].path.begin(), r.classes[i].path.end());
      for (auto it = r.classes[j].path.rbegin() + 1; it != r.classes[j].path.rend() - 1; ++it) seq.push_back(*it);
      for (auto v : seq) loop.add_vertex(map.coords.col(v));
      for (int k = 0; k < static_cast<int>(seq.size()); ++k)
        loop.add_simplex({k, (k + 1) % static_cast<int>(seq.size())});
      const auto si = to_dense(r.classes[i].signature, 2), sj = to_dense(r.classes[j].signature, 2);
      bool differs = false;
      for (int k = 0; k < 2; ++k) {
        const auto wn = exact_phi(loop, skeleton.components[k]).value;
        EXPECT_EQ(wn, si[k] - sj[k]);
        differs = differs || wn != 0;
      }
      EXPECT_TRUE(differs);
    }
}

TEST(SearchTime, RotatingLoopXYZT) {
  // 12^3 space over T = 24 steps; a loop of radius 3 in a vertical plane through (6, 6, 6) turns about the z axis
  // by half a turn over the run.  Cells within 0.9 of the loop at their time are occupied.
  const int T = 24;
  const double omega = M_PI / 48.0, radius = 3.0;
  const Eigen::Vector3d c(6, 6, 6);
  GridND g;
  g.shape = {12, 12, 12, T};
  g.occupied.assign(g.size(), 0);
  auto tube = [&](const Eigen::Vector3d& p, double s) {
    const Eigen::Vector3d q = p - c;
    const double a = -omega * s;
    const Eigen::Vector3d r(std::cos(a) * q.x() - std::sin(a) * q.y(), std::sin(a) * q.x() + std::cos(a) * q.y(),
                            q.z());
    return std::hypot(std::hypot(r.x(), r.z()) - radius, r.y());
  };
  for (int t = 0; t < T; ++t)
    for (int z = 0; z < 12; ++z)
      for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 12; ++x)
          g.occupied[x + 12 * (y + 12 * (z + 12 * t))] =
              tube(Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5), t + 0.5) < 0.9;
  // Skeleton: the loop swept over time s in [-1, T + 1], capped by disks beyond the time range (outside the
  // workspace), a closed oriented 2-cycle in R^4.
  Component S = make_component(4, 2, "swept loop");
  const int n = 24, m = 2 * (T + 2);
  auto at = [&](double th, double s) {
    const double a = omega * s;
    const Eigen::Vector3d loc(radius * std::cos(th), 0, radius * std::sin(th));
    const Eigen::Vector3d p = c + Eigen::Vector3d(std::cos(a) * loc.x() - std::sin(a) * loc.y(),
                                                  std::sin(a) * loc.x() + std::cos(a) * loc.y(), loc.z());
    return Eigen::Vector4d(p.x(), p.y(), p.z(), s);
  };
  for (int j = 0; j <= m; ++j)
    // theta offset by half a step: no skeleton vertex sits on the rotation axis, where consecutive time samples
    // would coincide in space and make skeleton edges exactly parallel to waiting moves.
    for (int i = 0; i < n; ++i) S.add_vertex(at(2 * M_PI * (i + 0.5) / n, -1.0 + (T + 2.0) * j / m));
  const int bottom = S.add_vertex(Eigen::Vector4d(c.x(), c.y(), c.z(), -1.0));
  const int top = S.add_vertex(Eigen::Vector4d(c.x(), c.y(), c.z(), T + 1.0));
  auto id = [&](int i, int j) { return j * n + (i % n); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      S.add_simplex({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      S.add_simplex({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  for (int i = 0; i < n; ++i) {
    S.add_simplex({bottom, id(i + 1, 0), id(i, 0)});
    S.add_simplex({top, id(i, m), id(i + 1, m)});
  }
  ASSERT_TRUE(is_closed(S));
  Chain skeleton;
  skeleton.dimension = 4;
  skeleton.components.push_back(S);
  const auto grid = std::make_shared<const GridND>(g);
  ClassQuery q;
  q.k = 3;
  const auto run = lifted_astar_time(grid, skeleton, 0.1, {1, 6, 6}, {10, 6, 6}, q, SearchBounds{});
  const auto& r = run.result;
  const auto& space = run.space;
  ASSERT_EQ(r.classes.size(), 3u);
  {
    // The exact cost-to-go to the goal position at any time (it sees the moving loop): Bellman's equations, and
    // the same class costs with fewer expansions.
    const auto goal = space->vertex({10, 6, 6, 0});
    std::size_t finite = 0;
    expect_bellman(*space, *exact_cost_to_go(*space, goal), goal, &finite);
    EXPECT_GT(finite, g.size() / 2);
    BaseGraphOptions exact_h;
    exact_h.exact_heuristic = true;
    const auto r2 = lifted_astar_time(grid, skeleton, 0.1, {1, 6, 6}, {10, 6, 6}, q, SearchBounds{}, exact_h).result;
    expect_same_costs(r, r2);
    EXPECT_LT(r2.expanded, r.expanded);
  }
  auto closed_path = [&](const std::vector<std::uint32_t>& p) {
    std::vector<std::vector<int>> cells;
    for (auto v : p) cells.push_back(space->cell(v));
    auto last = cells.back();
    for (int t = last[3] + 1; t < T; ++t) {
      last[3] = t;
      cells.push_back(last);
    }
    return cells;
  };
  for (const auto& cl : r.classes) {
    const auto cells = closed_path(cl.path);
    for (std::size_t i = 0; i + 1 < cl.path.size(); ++i) {
      EXPECT_EQ(cells[i + 1][3], cells[i][3] + 1) << "every move advances time by one step";
      for (int d = 0; d < 3; ++d) EXPECT_LE(std::abs(cells[i + 1][d] - cells[i][d]), 1);
      EXPECT_TRUE(space->free(cells[i]) && space->free(cells[i + 1]));
    }
  }
  for (std::size_t i = 0; i < r.classes.size(); ++i)
    for (std::size_t j = i + 1; j < r.classes.size(); ++j) {
      auto a = closed_path(r.classes[i].path), b = closed_path(r.classes[j].path);
      Component loop = make_component(4, 1, "loop");
      std::vector<std::vector<int>> seq(a.begin(), a.end());
      for (auto it = b.rbegin() + 1; it != b.rend() - 1; ++it) seq.push_back(*it);
      for (const auto& cc : seq) loop.add_vertex(Eigen::Vector4d(cc[0] + 0.5, cc[1] + 0.5, cc[2] + 0.5, cc[3] + 0.5));
      for (int k = 0; k < static_cast<int>(seq.size()); ++k)
        loop.add_simplex({k, (k + 1) % static_cast<int>(seq.size())});
      const std::int64_t lk = exact_phi(loop, S).value;
      EXPECT_EQ(lk, to_dense(r.classes[i].signature, 1)[0] - to_dense(r.classes[j].signature, 1)[0]);
      EXPECT_NE(lk, 0) << "classes " << i + 1 << " and " << j + 1 << " coincide";
    }
}

TEST(CostToGo, BellmanOnTheTwoDimensionalDemo) {
  // The 2-D grid is searched in place through MoveGraph (its moves are symmetric): Bellman's equations hold, and
  // cells inside the obstacles, which have no moves, get +inf.
  const GridMap2D map = io::read_pgm(std::string(HSIG_SOURCE_DIR) + "/data/search/demo200.pgm");
  const GridSpace2D space(std::make_shared<Grid2D>(map.grid), point_cells(topology::representative_points(map.grid)),
                          true);
  const auto goal = space.vertex(190, 100);
  const CostToGo h = exact_cost_to_go(space, goal);
  std::size_t finite = 0, occupied = 0;
  expect_bellman(space, *h, goal, &finite);
  for (int y = 0; y < space.height(); ++y)
    for (int x = 0; x < space.width(); ++x)
      if (!space.free(x, y)) {
        ++occupied;
        EXPECT_TRUE(std::isinf((*h)[space.vertex(x, y)]));
      }
  EXPECT_EQ(finite + occupied, space.vertex_count());  // the free space of the demo is connected
  // The straight run along row 100 to the goal's left is unobstructed near the goal: h = distance there.
  EXPECT_NEAR((*h)[space.vertex(185, 100)], 5.0, 1e-12);
}

TEST(EdgeIncrements, PhiAndExactLabelsSumToTheSameLinkingNumberInR4) {
  // A 2-sphere in R^4 (the boundary of a tetrahedron in the hyperplane w = 0) and a rectangle in an x-w plane
  // that pierces the tetrahedron: both labellings summed around the loop give the linking number (nonzero here), the
  // phi labels by quadrature of the edge triangles.
  Component s = make_component(4, 2, "tetrahedron boundary");
  s.add_vertex(Eigen::Vector4d(2, -1, -1, 0));
  s.add_vertex(Eigen::Vector4d(-1, 2, -1, 0));
  s.add_vertex(Eigen::Vector4d(-1, -1, 2, 0));
  s.add_vertex(Eigen::Vector4d(0.1, 0.2, 0.3, 0) - Eigen::Vector4d(1, 1, 1, 0) * 1.5);
  s.add_simplex({0, 1, 2});
  s.add_simplex({0, 3, 1});
  s.add_simplex({1, 3, 2});
  s.add_simplex({2, 3, 0});
  ASSERT_TRUE(is_closed(s));
  Chain skeleton;
  skeleton.dimension = 4;
  skeleton.components.push_back(s);
  // Its first edge crosses w = 0 near the tetrahedron's centroid (-0.35, -0.325, -0.3); the rest runs outside.
  const std::vector<Eigen::Vector4d> loop = {
      {-0.35, -0.32, -0.31, 1}, {-0.35, -0.32, -0.31, -1}, {5, -0.32, -0.31, -1}, {5, -0.32, -0.31, 1}};
  std::int64_t exact_sum = 0, phi_sum = 0;
  const EdgeIncrements exact(skeleton, EdgeSignatureKind::Exact, 1), phi(skeleton, EdgeSignatureKind::Phi, 0);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Eigen::Vector4d& a = loop[i];
    const Eigen::Vector4d& b = loop[(i + 1) % loop.size()];
    for (const auto& [k, v] : exact.segment(a.data(), b.data())) exact_sum += v;
    for (const auto& [k, v] : phi.segment(a.data(), b.data())) phi_sum += v;
  }
  EXPECT_NE(exact_sum, 0);
  EXPECT_EQ(phi_sum, exact_sum);
}

// X-Y-Z-T with a given skeleton: a floor-to-ceiling pillar standing through all steps, its skeleton the boundary of
// the parallelepiped from the wall y = -1 to the pillar's axis, reaching past the floor, the ceiling and both ends
// of time (kernel::parallelepiped_boundary).  The 2-cycle is closed and links a loop around the pillar once and a
// loop beside it not at all; the two cheapest classes from one side of the pillar to the other pass it on opposite
// sides — their winding numbers about the axis, summed from the paths' own cells, differ by one turn.
TEST(TimeGrid, GivenPillarSkeletonInSpaceTimeSeparatesTheTwoSides) {
  const Component pillar = parallelepiped_boundary(Eigen::Vector4d(5, -1, -1, -1), Eigen::Vector4d(0, 6, 0, 0),
                                                   Eigen::Vector4d(0, 0, 6, 0), Eigen::Vector4d(0, 0, 0, 14), "pillar");
  EXPECT_TRUE(is_closed(pillar));
  EXPECT_EQ(pillar.simplex_count(), 12u);
  auto loop_at = [](double cx, double cy) {
    Component loop = make_component(4, 1, "loop");
    for (int i = 0; i < 32; ++i)
      loop.add_vertex(Eigen::Vector4d(cx + 1.5 * std::cos(2 * M_PI * (i + 0.3) / 32),
                                      cy + 1.5 * std::sin(2 * M_PI * (i + 0.3) / 32), 2.25, 6.25));
    for (int i = 0; i < 32; ++i) loop.add_simplex({i, (i + 1) % 32});
    return loop;
  };
  EXPECT_EQ(std::abs(exact_phi(loop_at(5, 5), pillar).value), 1);
  EXPECT_EQ(exact_phi(loop_at(8.5, 8.5), pillar).value, 0);
  GridND g;
  g.shape = {10, 10, 4, 12};
  g.occupied.assign(g.size(), 0);
  for (int t = 0; t < 12; ++t)
    for (int z = 0; z < 4; ++z)
      for (int y = 4; y < 6; ++y)
        for (int x = 4; x < 6; ++x) g.occupied[g.index({x, y, z, t})] = 1;
  Chain skeleton;
  skeleton.dimension = 4;
  skeleton.components.push_back(pillar);
  ClassQuery q;
  q.k = 2;
  const auto run =
      lifted_astar_time(std::make_shared<const GridND>(g), skeleton, 0.1, {1, 8, 2}, {8, 1, 2}, q, SearchBounds{});
  ASSERT_EQ(run.result.classes.size(), 2u);
  double winding[2];
  for (int k = 0; k < 2; ++k) {
    double turn = 0;
    const auto& path = run.result.classes[k].path;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const auto a = run.space->cell(path[i]), b = run.space->cell(path[i + 1]);
      const double ax = a[0] + 0.5 - 5, ay = a[1] + 0.5 - 5, bx = b[0] + 0.5 - 5, by = b[1] + 0.5 - 5;
      turn += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
    }
    winding[k] = turn / (2 * M_PI);
  }
  EXPECT_NEAR(std::abs(winding[0] - winding[1]), 1.0, 1e-9);
  EXPECT_NE(run.result.classes[0].signature, run.result.classes[1].signature);
}
