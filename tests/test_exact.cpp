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

namespace {

// The signed per-component counts of an edge against every skeleton simplex by the bare predicate (no index), or
// the kind of failure the predicate reports (Meets / Degenerate), for the index to agree with.
struct BruteCounts {
  std::vector<std::int64_t> counts;
  bool meets = false, degenerate = false;
};
BruteCounts brute_counts(const Chain& skeleton, const double* a, const double* b, int direction) {
  const int D = skeleton.dimension;
  const std::vector<double> v = shadow_direction(D, direction);
  BruteCounts r;
  r.counts.assign(skeleton.components.size(), 0);
  const double* e[2] = {a, b};
  for (std::size_t k = 0; k < skeleton.components.size(); ++k) {
    const Component& c = skeleton.components[k];
    for (std::size_t j = 0; j < c.simplex_count(); ++j) {
      const double* s[17];
      for (int l = 0; l < c.simplex_order; ++l) s[l] = c.vertices.data() + c.simplex(j)[l] * D;
      switch (shadow_crossing(e, 1, s, c.simplex_order - 1, D, v.data())) {
        case CrossingKind::Positive: r.counts[k] += c.coefficients[j]; break;
        case CrossingKind::Negative: r.counts[k] -= c.coefficients[j]; break;
        case CrossingKind::Meets: r.meets = true; break;
        case CrossingKind::Degenerate: r.degenerate = true; break;
        case CrossingKind::None: break;
      }
    }
  }
  return r;
}

}  // namespace

// The shadow index's edge queries — the sorted 2-D path, the slab test for long edges in 3-D, the box query for
// short ones — against the bare predicate over every simplex: equal counts on random short and long edges, and on
// edges built to be hard: ends directly below or above a point along v (lambda at 0 or 1), edges through a point.
TEST(ShadowIndexEdges, EqualTheBarePredicateOnShortLongAndSpecialEdges) {
  std::mt19937 rng(2024);
  for (const int D : {2, 3}) {
    std::uniform_real_distribution<double> u(0.0, D == 2 ? 100.0 : 20.0), unit(-1.0, 1.0);
    Chain skeleton;
    skeleton.dimension = D;
    for (int k = 0; k < (D == 2 ? 60 : 12); ++k) {
      if (D == 2) {
        Component c = point_cycle(Eigen::Vector2d(std::round(u(rng)), std::round(u(rng))));  // integer points
        c.coefficients[0] = 1 + k % 3;
        skeleton.components.push_back(c);
      } else {
        skeleton.components.push_back(polygon_circle(3, 8, 1.5, Eigen::Vector3d(u(rng), u(rng), u(rng))));
      }
    }
    for (const int direction : {0, 1}) {
      const ShadowIndex index(skeleton, direction);
      const std::vector<double> v = shadow_direction(D, direction);
      int checked = 0, nonzero = 0, special = 0;
      for (int trial = 0; trial < 3000; ++trial) {
        std::vector<double> a(D), b(D);
        const int kind = trial % 5;  // 0 short, 1-2 long, 3 an end right below a skeleton vertex, 4 through one
        for (int d = 0; d < D; ++d) {
          a[d] = u(rng);
          b[d] = kind == 0 ? a[d] + unit(rng) : u(rng);
        }
        if (kind >= 3) {
          const Component& c = skeleton.components[trial % skeleton.components.size()];
          const double* p = c.vertices.data() + c.simplex(0)[0] * D;
          if (kind == 3)  // a = p - 2 v: the ray from p... and p's vertical line through a, lambda = 0 exactly
            for (int d = 0; d < D; ++d) a[d] = p[d] - 2 * v[d];
          else  // the edge passes through p: a and b symmetric about it
            for (int d = 0; d < D; ++d) b[d] = 2 * p[d] - a[d];
        }
        const BruteCounts want = brute_counts(skeleton, a.data(), b.data(), direction);
        std::vector<std::int64_t> got(skeleton.components.size(), 0);
        const double* e[2] = {a.data(), b.data()};
        if (want.meets || want.degenerate) {
          ++special;
          EXPECT_ANY_THROW(index.crossings(e, 1, got.data())) << "D " << D << " trial " << trial;
          continue;
        }
        ASSERT_NO_THROW(index.crossings(e, 1, got.data())) << "D " << D << " trial " << trial;
        EXPECT_EQ(got, want.counts) << "D " << D << " direction " << direction << " trial " << trial;
        ++checked;
        for (const auto x : want.counts) nonzero += x != 0;
      }
      EXPECT_GT(checked, 1500);
      EXPECT_GT(nonzero, D == 2 ? 1000 : 300) << "D " << D;  // the comparison is not between zeros
      if (D == 2) {
        EXPECT_GT(special, 100);  // the edges through points are refused, as the predicate refuses them
      }
    }
  }
}
