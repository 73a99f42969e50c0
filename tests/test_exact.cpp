// The exact evaluator: integers equal to the rounded closed forms on random inputs, robust in special position
// (axis-aligned grids, shadow rays through vertices), contact reported.
#include <CGAL/Gmpq.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>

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
  bool touching = false;  // rational_counts: a special pair whose system is regular (the segment touches the shadow)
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
// short ones, and crossings_among over the candidates of a point set that holds the edge — against the bare
// predicate over every simplex: equal counts on random short and long edges, and on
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
        std::vector<std::int64_t> got(skeleton.components.size(), 0), among(skeleton.components.size(), 0);
        const double* e[2] = {a.data(), b.data()};
        // The same edge over the candidates of a point set around it (its ends and two more points, as a grid
        // cell's neighbourhood): one query for several edges must give each edge's own answer.
        std::vector<double> c(D), f(D);
        for (int d = 0; d < D; ++d) c[d] = a[d] + unit(rng), f[d] = b[d] + unit(rng);
        const double* around[4] = {c.data(), a.data(), f.data(), b.data()};
        std::vector<std::uint32_t> cand;
        index.candidates(around, 4, cand);
        auto among_crossings = [&] { index.crossings_among(e, 1, cand.data(), cand.size(), among.data()); };
        if (want.meets || want.degenerate) {
          ++special;
          EXPECT_ANY_THROW(index.crossings(e, 1, got.data())) << "D " << D << " trial " << trial;
          EXPECT_ANY_THROW(among_crossings()) << "D " << D << " trial " << trial;
          continue;
        }
        ASSERT_NO_THROW(index.crossings(e, 1, got.data())) << "D " << D << " trial " << trial;
        ASSERT_NO_THROW(among_crossings()) << "D " << D << " trial " << trial;
        EXPECT_EQ(got, want.counts) << "D " << D << " direction " << direction << " trial " << trial;
        EXPECT_EQ(among, want.counts) << "D " << D << " direction " << direction << " trial " << trial;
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

namespace {

// The predicate by rational Gaussian elimination (GMP), written apart from the kernel's Cramer signs: solve
// E lambda - F mu - t v = b0 - a0 (E: sigma's edge vectors from a0, F: tau's from b0), then read the answer off the
// solution — the reference for shadow_crossing's own semantics: None when some coordinate (t, a barycentric
// coordinate of either simplex) is negative or the singular system has no solution, Meets when t = 0 and every
// other coordinate is positive, Degenerate for any other zero or a singular system with solutions, else the
// orientation sign of det[v, E, F].
CrossingKind rational_crossing(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b,
                               const std::vector<double>& v, bool* singular_system = nullptr) {
  using Q = CGAL::Gmpq;
  const int k1 = static_cast<int>(a.size()) - 1, k2 = static_cast<int>(b.size()) - 1, D = static_cast<int>(v.size());
  std::vector<std::vector<Q>> m(D, std::vector<Q>(D + 1));  // [M | r]
  for (int r = 0; r < D; ++r) {
    for (int i = 1; i <= k1; ++i) m[r][i - 1] = Q(a[i][r]) - Q(a[0][r]);
    for (int j = 1; j <= k2; ++j) m[r][k1 + j - 1] = Q(b[0][r]) - Q(b[j][r]);
    m[r][D - 1] = -Q(v[r]);
    m[r][D] = Q(b[0][r]) - Q(a[0][r]);
  }
  // Row echelon form, tracking det M through the pivots.
  Q det = 1;
  int rank = 0;
  std::vector<int> pivot_col;
  for (int c = 0; c <= D && rank < D; ++c) {
    int piv = -1;
    for (int r = rank; r < D; ++r)
      if (m[r][c] != 0) {
        piv = r;
        break;
      }
    if (piv < 0) {
      if (c < D) det = 0;
      continue;
    }
    if (piv != rank) {
      std::swap(m[piv], m[rank]);
      det = -det;
    }
    if (c < D) det *= m[rank][c];
    for (int r = 0; r < D; ++r)
      if (r != rank && m[r][c] != 0) {
        const Q f = m[r][c] / m[rank][c];
        for (int cc = c; cc <= D; ++cc) m[r][cc] -= f * m[rank][cc];
      }
    pivot_col.push_back(c);
    ++rank;
  }
  const bool singular = rank < D || pivot_col.back() == D || det == 0;
  if (singular_system) *singular_system = singular;
  if (singular) {
    const bool consistent = std::find(pivot_col.begin(), pivot_col.end(), D) == pivot_col.end();
    return consistent ? CrossingKind::Degenerate : CrossingKind::None;
  }
  std::vector<Q> x(D);  // reduced: row r has its pivot in column r
  for (int r = 0; r < D; ++r) x[r] = m[r][D] / m[r][r];
  std::vector<Q> coords(x.begin(), x.end());  // lambda_1.., mu_1.., t
  Q lambda0 = 1, mu0 = 1;
  for (int i = 0; i < k1; ++i) lambda0 -= x[i];
  for (int j = 0; j < k2; ++j) mu0 -= x[k1 + j];
  coords.push_back(lambda0);
  coords.push_back(mu0);
  for (const Q& c : coords)
    if (c < 0) return CrossingKind::None;
  bool other_zero = false;
  for (std::size_t i = 0; i < coords.size(); ++i)
    if (static_cast<int>(i) != D - 1 && coords[i] == 0) other_zero = true;
  if (x[D - 1] == 0) return other_zero ? CrossingKind::Degenerate : CrossingKind::Meets;
  if (other_zero) return CrossingKind::Degenerate;
  const int s0 = det > 0 ? 1 : -1;
  return ((k1 + 1) % 2 ? -s0 : s0) > 0 ? CrossingKind::Positive : CrossingKind::Negative;
}

}  // namespace

// Every stage of the predicate's determinant signs (the static filter, the 128-bit dyadic stage, intervals,
// rationals) against rational elimination: lattice inputs of halves and quarters, where parallel simplices, vertices
// on planes and rays through vertices are common (exact zeros: the dyadic stage decides them), mixed with inputs of
// full 53-bit mantissas (which it leaves to the later stages), in D = 2, 3, 4 for every split k1 + k2 = D - 1.
TEST(Exact, ShadowCrossingAgreesWithRationalEliminationOnLatticeAndGenericInputs) {
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> lattice(-6, 6);
  std::uniform_real_distribution<double> generic(-3.0, 3.0);
  std::map<CrossingKind, int> seen;
  int compared = 0;
  for (const int D : {2, 3, 4})
    for (int k1 = 1; k1 <= D - 1; ++k1) {
      const int k2 = D - 1 - k1;
      for (int trial = 0; trial < 4000; ++trial) {
        const int direction = trial % 4;
        const std::vector<double> v = shadow_direction(D, direction);
        const bool full_bits = trial % 5 == 4;
        auto point = [&](bool dyadic) {
          std::vector<double> p(D);
          for (auto& x : p) x = dyadic ? lattice(rng) / (trial % 2 ? 2.0 : 4.0) : generic(rng);
          return p;
        };
        std::vector<std::vector<double>> a, b;
        for (int i = 0; i <= k1; ++i) a.push_back(point(!full_bits || i > 0));
        for (int j = 0; j <= k2; ++j) b.push_back(point(true));
        if (trial % 7 == 0 && k1 >= 1)  // sigma's edge parallel to tau's first edge (or to v when tau is a point)
          for (int d = 0; d < D; ++d) a[1][d] = a[0][d] + (k2 >= 1 ? b[1][d] - b[0][d] : 2 * v[d]);
        const CrossingKind want = rational_crossing(a, b, v);
        std::vector<const double*> pa, pb;
        for (const auto& p : a) pa.push_back(p.data());
        for (const auto& p : b) pb.push_back(p.data());
        const CrossingKind got = shadow_crossing(pa.data(), k1, pb.data(), k2, D, v.data());
        ASSERT_EQ(static_cast<int>(got), static_cast<int>(want))
            << "D " << D << " k1 " << k1 << " trial " << trial << (full_bits ? " (full mantissas)" : "");
        ++seen[want];
        ++compared;
      }
    }
  EXPECT_EQ(compared, 4000 * 6);
  // Every answer occurs often, the special ones included (the comparison is not only between "None"s).
  for (const CrossingKind k :
       {CrossingKind::None, CrossingKind::Positive, CrossingKind::Negative, CrossingKind::Degenerate})
    EXPECT_GT(seen[k], 100) << "kind " << static_cast<int>(k);
  EXPECT_GT(seen[CrossingKind::Meets], 10);
  std::cout << "None " << seen[CrossingKind::None] << ", positive " << seen[CrossingKind::Positive] << ", negative "
            << seen[CrossingKind::Negative] << ", meets " << seen[CrossingKind::Meets] << ", degenerate "
            << seen[CrossingKind::Degenerate] << "\n";
}

namespace {

// The signed per-component counts of the segment a -> b against every simplex of `skeleton` by rational elimination
// (rational_crossing, independent of the kernel's predicates and filters), or which failure it sees.
BruteCounts rational_counts(const Chain& skeleton, const std::vector<double>& a, const std::vector<double>& b,
                            const std::vector<double>& v) {
  const int D = skeleton.dimension;
  BruteCounts r;
  r.counts.assign(skeleton.components.size(), 0);
  for (std::size_t k = 0; k < skeleton.components.size(); ++k) {
    const Component& c = skeleton.components[k];
    for (std::size_t j = 0; j < c.simplex_count(); ++j) {
      std::vector<std::vector<double>> s;
      for (int l = 0; l < c.simplex_order; ++l) {
        const double* p = c.vertices.data() + c.simplex(j)[l] * D;
        s.emplace_back(p, p + D);
      }
      bool singular = false;
      const CrossingKind kind = rational_crossing({a, b}, s, v, &singular);
      switch (kind) {
        case CrossingKind::Positive: r.counts[k] += c.coefficients[j]; break;
        case CrossingKind::Negative: r.counts[k] -= c.coefficients[j]; break;
        case CrossingKind::Meets: r.meets = true; break;
        case CrossingKind::Degenerate: r.degenerate = true; break;
        case CrossingKind::None: break;
      }
      if ((kind == CrossingKind::Meets || kind == CrossingKind::Degenerate) && !singular) r.touching = true;
    }
  }
  return r;
}

}  // namespace

// The shadow index's fans (fan_crossings: one query for a cell's moves; in R^3 a doubles' predicate with static
// bounds before the exact one) and its single edges (crossings) against rational elimination, on grid fans — a
// lattice centre and its 3^D - 1 neighbours — around skeleta built to be special: loops on the half-integer lattice
// (grid edges parallel to skeleton edges, skeleton vertices at cell centres, shadow rays through grid points, edges
// through the skeleton), loops of full 53-bit coordinates, and in R^4 closed triangle surfaces on the lattice.  Every
// count must equal the reference's, and wherever the reference sees contact or special position the index must
// throw, as crossings() throws.
TEST(ShadowIndexFans, EqualRationalEliminationOnGridFansAroundSpecialSkeleta) {
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> lattice(-8, 8);
  std::uniform_real_distribution<double> generic(-4.0, 4.0);
  for (const int D : {3, 4}) {
    Chain skeleton;
    skeleton.dimension = D;
    auto lattice_point = [&](double step) {
      Eigen::VectorXd p(D);
      for (int d = 0; d < D; ++d) p(d) = step * lattice(rng);
      return p;
    };
    for (int k = 0; k < 6; ++k) {
      Component c = make_component(D, D - 2, "obstacle " + std::to_string(k));
      const bool full_bits = k == 5;
      if (D == 3) {
        // A closed polygon of 4-6 vertices: lattice halves (most), or full mantissas; one loop axis-aligned.
        const int n = 4 + k % 3;
        for (int i = 0; i < n; ++i) {
          Eigen::VectorXd p = full_bits ? Eigen::VectorXd(Eigen::Vector3d(generic(rng), generic(rng), generic(rng)))
                                        : lattice_point(0.5);
          if (k == 0) p = Eigen::Vector3d(i == 1 || i == 2 ? 2.5 : -1.5, i >= 2 ? 2.0 : -1.0, 0.5);  // a square
          c.add_vertex(p);
        }
        for (int i = 0; i < n; ++i) c.add_simplex({i, (i + 1) % n}, 1 + k % 2);
      } else {
        // The boundary of a tetrahedron with lattice vertices: a closed 2-cycle in R^4.
        for (int i = 0; i < 4; ++i)
          c.add_vertex(full_bits
                           ? Eigen::VectorXd(Eigen::Vector4d(generic(rng), generic(rng), generic(rng), generic(rng)))
                           : lattice_point(0.5));
        c.add_simplex({1, 2, 3});
        c.add_simplex({0, 3, 2});
        c.add_simplex({0, 1, 3});
        c.add_simplex({0, 2, 1}, 1 + k % 2);
      }
      skeleton.components.push_back(c);
    }
    std::vector<std::vector<int>> offsets;  // the 3^D - 1 moves
    for (int code = 0; code < static_cast<int>(std::pow(3, D)); ++code) {
      std::vector<int> o(D);
      int x = code;
      for (int d = 0; d < D; ++d, x /= 3) o[d] = x % 3 - 1;
      if (std::any_of(o.begin(), o.end(), [](int y) { return y != 0; })) offsets.push_back(o);
    }
    for (const int direction : {0, 1, 2}) {
      const ShadowIndex index(skeleton, direction);
      const std::vector<double> v = shadow_direction(D, direction);
      int fans = 0, throwing_fans = 0, nonzero = 0, special = 0;
      for (int trial = 0; trial < (D == 3 ? 120 : 60); ++trial) {
        // The centre: a cell centre (half-integers) or a lattice point of the skeleton's own lattice (so that moves
        // run along skeleton edges and through its vertices), now and then a skeleton vertex moved by -2 v (a move
        // ends right below it).
        std::vector<double> c(D);
        for (int d = 0; d < D; ++d) c[d] = 0.5 * lattice(rng) + (trial % 3 == 0 ? 0.0 : 0.25);
        if (trial % 11 == 0) {
          const Component& s = skeleton.components[trial % 5];
          const double* p = s.vertices.data() + s.simplex(0)[0] * D;
          for (int d = 0; d < D; ++d) c[d] = p[d] - 2 * v[d] - offsets[trial % offsets.size()][d];
        }
        std::vector<std::vector<double>> targets;
        std::vector<const double*> target_ptrs;
        for (const auto& o : offsets) {
          std::vector<double> t(D);
          for (int d = 0; d < D; ++d) t[d] = c[d] + o[d];
          targets.push_back(t);
        }
        for (const auto& t : targets) target_ptrs.push_back(t.data());
        const std::size_t K = skeleton.components.size();
        // Each move alone by crossings(): it must throw where the reference finds the segment touching the shadow
        // (contact, or an end or the crossing on the shadow's boundary), must not where the reference finds nothing
        // special, and may either way for a segment in a shadow's hyperplane (a singular system: only the pairs the
        // index's filters let through are tested).  When it does not throw, its counts are the reference's.
        std::vector<BruteCounts> want;
        bool some_move_throws = false;
        for (std::size_t i = 0; i < targets.size(); ++i) {
          want.push_back(rational_counts(skeleton, c, targets[i], v));
          const BruteCounts& w = want.back();
          const double* e[2] = {c.data(), targets[i].data()};
          std::vector<std::int64_t> one(K, 0);
          bool threw = false;
          try {
            index.crossings(e, 1, one.data());
          } catch (const std::exception&) {
            threw = true;
          }
          some_move_throws = some_move_throws || threw;
          if (w.touching) {
            ++special;
            EXPECT_TRUE(threw) << "D " << D << " direction " << direction << " trial " << trial << " move " << i;
          } else if (!w.meets && !w.degenerate) {
            EXPECT_FALSE(threw) << "D " << D << " direction " << direction << " trial " << trial << " move " << i;
          }
          if (!threw) {
            EXPECT_EQ(one, w.counts) << "D " << D << " direction " << direction << " trial " << trial;
          }
          for (const auto x : w.counts) nonzero += x != 0;
        }
        // The fan throws exactly when one of its moves does, and otherwise gives every move's counts.
        std::vector<std::int64_t> fan(targets.size() * K, 0);
        ++fans;
        bool fan_threw = false;
        try {
          index.fan_crossings(c.data(), target_ptrs.data(), static_cast<int>(targets.size()), fan.data());
        } catch (const std::exception&) {
          fan_threw = true;
        }
        EXPECT_EQ(fan_threw, some_move_throws) << "D " << D << " direction " << direction << " trial " << trial;
        if (fan_threw) {
          ++throwing_fans;
          continue;
        }
        for (std::size_t i = 0; i < targets.size(); ++i)
          EXPECT_EQ(std::vector<std::int64_t>(fan.begin() + i * K, fan.begin() + (i + 1) * K), want[i].counts)
              << "D " << D << " direction " << direction << " trial " << trial << " move " << i;
      }
      // Neither side of the comparison is trivial: crossings, special moves, and fans that do not throw all occur.
      std::cout << "D " << D << " direction " << direction << ": " << fans << " fans (" << throwing_fans << " throw), "
                << nonzero << " non-zero counts, " << special << " moves touching a shadow\n";
      EXPECT_GT(nonzero, D == 3 ? 300 : 40) << "D " << D << " direction " << direction;
      // (In R^4 only the axis direction e_4 puts many grid moves in special position.)
      EXPECT_GT(special, D == 3 || direction == 0 ? 20 : 0) << "D " << D << " direction " << direction;
      EXPECT_GT(fans - throwing_fans, D == 3 ? 30 : 10) << "D " << D << " direction " << direction;
    }
  }
}
