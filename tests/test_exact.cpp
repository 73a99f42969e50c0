// The exact evaluator: integers equal to the rounded closed forms on random inputs, robust in special position
// (axis-aligned grids, shadow rays through vertices), contact reported.
#include <gtest/gtest.h>

#include "hsig/kernel/generators.hpp"
#include "test_support.hpp"

using namespace hsig;
using namespace hsig::kernel;

TEST(Exact, MatchesRoundedClosedFormOnRandomPolygons) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 17;
    Eigen::MatrixXd pts(2, n);
    for (int i = 0; i < n; ++i) pts.col(i) << u(rng), u(rng);
    const Component loop = polygon_loop(pts);
    const Component p = point_cycle(Eigen::Vector2d(0.5 * u(rng), 0.5 * u(rng)));
    const double cf = closed_form_phi(loop, p);
    EXPECT_EQ(exact_phi(loop, p).value, std::llround(cf)) << trial;
  }
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::MatrixXd a(3, 7), b(3, 6);
    for (int i = 0; i < 7; ++i) a.col(i) << u(rng), u(rng), u(rng);
    for (int i = 0; i < 6; ++i) b.col(i) << u(rng), u(rng), u(rng);
    const Component wa = polygon_loop(a), sb = polygon_loop(b);
    EXPECT_EQ(exact_phi(wa, sb).value, std::llround(closed_form_phi(wa, sb))) << trial;
  }
}

TEST(Exact, SpecialPositionOnIntegerGrid) {
  // A square loop on grid points around a cell centre: the vertical shadow ray from the point meets the loop
  // exactly where the integer lattice puts vertices above it; the result is still exact.
  Eigen::MatrixXd sq(2, 8);
  sq << 0, 1, 2, 2, 2, 1, 0, 0, 0, 0, 0, 1, 2, 2, 2, 1;
  const Component loop = polygon_loop(sq);
  EXPECT_EQ(exact_phi(loop, point_cycle(Eigen::Vector2d(1, 1))).value, 1);  // ray x = 1 hits vertex (1, 2)
  EXPECT_EQ(exact_phi(loop, point_cycle(Eigen::Vector2d(1, 3))).value, 0);
  EXPECT_EQ(exact_phi(loop, point_cycle(Eigen::Vector2d(3, 1))).value, 0);
  // 3-D: a loop made of grid edges around a vertical (axis-aligned) pillar loop.
  Eigen::MatrixXd pillar(3, 4);
  pillar << 0.5, 0.5, 10, 10, 0.5, 0.5, 0.5, 0.5, -5, 5, 5, -5;
  Eigen::MatrixXd ring(3, 4);
  ring << 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0;
  EXPECT_EQ(exact_phi(polygon_loop(ring), polygon_loop(pillar)).value, 1);
}

TEST(Exact, EdgesParallelToTheSkeletonAreNotDegenerate) {
  // Two linked quadrilaterals whose first edges are parallel (direction (5, 2, 5)) and 0.5 apart, their projected
  // boxes overlapping: for every shadow direction this pair is a singular system.  Its hulls are disjoint, so it
  // crosses nothing; the count proceeds on the first direction and gives the closed form's linking number.
  Eigen::MatrixXd pa(3, 4), pb(3, 4), pt(3, 4);
  pa << 0, 5, 8, 0, -1, 1, 1, -1, 0, 5, -3, -4;
  pb << 0, 5, 4, 3, -0.9, 1.1, -4, 4, 0.5, 5.5, 1, 1;
  const Component a = polygon_loop(pa), b = polygon_loop(pb);
  for (int dir = 0; dir < 8; ++dir) {
    const auto v = shadow_direction(3, dir);
    const double* sigma[2] = {b.vertices.col(0).data(), b.vertices.col(1).data()};
    const double* tau[2] = {a.vertices.col(0).data(), a.vertices.col(1).data()};
    EXPECT_EQ(shadow_crossing(sigma, 1, tau, 1, 3, v.data()), CrossingKind::None) << dir;
  }
  const double cf = closed_form_phi(b, a);
  EXPECT_NEAR(std::abs(cf), 1.0, 1e-12);
  const ExactResult r = exact_phi(b, a);
  EXPECT_EQ(r.value, std::llround(cf));
  EXPECT_EQ(r.direction, 0);
  EXPECT_EQ(exact_phi(a, b).value, std::llround(closed_form_phi(a, b)));
  // A parallel pair in special position stays reported: an edge along a's first edge's line touches it.
  pt << -5, 10, 10, -5, -3, 3, 9, 9, -5, 10, 10, -5;
  EXPECT_THROW(exact_phi(polygon_loop(pt), a), DegenerateGeometry);
}

TEST(Exact, ContactIsReported) {
  const Component loop = polygon_circle(2, 8, 1.0, Eigen::Vector2d::Zero());
  const Component on_vertex = point_cycle(loop.vertices.col(3));
  EXPECT_THROW(exact_phi(loop, on_vertex), DegenerateGeometry);
  EXPECT_THROW(check_contact(loop, on_vertex), DegenerateGeometry);
  const Eigen::Vector2d mid = 0.5 * (Eigen::Vector2d(0, 0) + Eigen::Vector2d(2, 0));
  Eigen::MatrixXd tri(2, 3);
  tri << 0, 2, 1, 0, 0, 1;
  EXPECT_THROW(exact_phi(polygon_loop(tri), point_cycle(mid)), DegenerateGeometry);  // on an edge's interior
}

TEST(Exact, EdgeSignaturesSumToPhiOnEveryLoop) {
  // Open 1-chains (graph edges): per-edge crossing counts are not phi, but they sum to phi around closed loops.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  Chain skel;
  skel.dimension = 2;
  for (int k = 0; k < 5; ++k) skel.components.push_back(point_cycle(Eigen::Vector2d(u(rng), u(rng))));
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::MatrixXd pts(2, 9);
    for (int i = 0; i < 9; ++i) pts.col(i) << 1.2 * u(rng), 1.2 * u(rng);
    const Component loop = polygon_loop(pts);
    const auto sig = test::edge_crossings(loop, skel);
    for (std::size_t k = 0; k < skel.components.size(); ++k) {
      std::int64_t total = 0;
      for (const auto& e : sig.h) total += e[k];
      EXPECT_EQ(total, std::llround(closed_form_phi(loop, skel.components[k])));
    }
  }
}
