// The paper's own formula (partition sums of U^k_rho, psi_S) against the determinant form, and its 5-D example.
#include <gtest/gtest.h>

#include "hsig/kernel/generators.hpp"
#include "hsig/kernel/partition_sum.hpp"
#include "hsig/kernel/signature.hpp"
#include "test_support.hpp"

using namespace hsig;
using namespace hsig::kernel;

TEST(PaperFormula, PartitionSumIsTheDeterminantUpToTheStatedSign) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int D = 3; D <= 5; ++D)
    for (int N = 2; N <= D; ++N) {
      const double factor = ((D - N) * (N - 1)) % 2 ? -1.0 : 1.0;
      for (int trial = 0; trial < 20; ++trial) {
        Eigen::VectorXd s(D);
        Eigen::MatrixXd E(D, N - 1), F(D, D - N), M(D, D);
        for (int i = 0; i < D; ++i) s(i) = g(rng);
        for (int i = 0; i < D; ++i)
          for (int j = 0; j < N - 1; ++j) E(i, j) = g(rng);
        for (int i = 0; i < D; ++i)
          for (int j = 0; j < D - N; ++j) F(i, j) = g(rng);
        M << s, E, F;
        const double det_form = M.determinant() / (unit_sphere_area(D) * std::pow(s.norm(), D));
        const double paper = paper_partition_integrand(s, E, F);
        EXPECT_NEAR(paper, factor * det_form, 1e-12 * std::max(1.0, std::abs(det_form))) << "D=" << D << " N=" << N;
      }
    }
}

TEST(PaperFormula, NestedGslQuadratureOnOpenSimplicesMatches) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (auto [D, N] : {std::pair{3, 2}, std::pair{3, 3}, std::pair{4, 2}, std::pair{4, 3}, std::pair{5, 3}}) {
    const double factor = ((D - N) * (N - 1)) % 2 ? -1.0 : 1.0;
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::MatrixXd a(D, N), b(D, D - N + 1);
      for (int i = 0; i < D; ++i) {
        for (int j = 0; j < N; ++j) a(i, j) = u(rng);
        for (int j = 0; j <= D - N; ++j) b(i, j) = u(rng) + (i == 0 ? 1.5 : 0.0);
      }
      QuadratureOptions qo;
      qo.tolerance = 1e-12;
      const double ours = quadrature_pair(a, b, qo).value;
      const double paper = paper_nested_quadrature_pair(a, b, D == 5 ? 1e-6 : 1e-9);
      EXPECT_NEAR(paper, factor * ours, (D == 5 ? 1e-5 : 1e-8) * std::max(std::abs(ours), 1e-4))
          << "D=" << D << " N=" << N;
      EXPECT_GT(std::abs(ours), 1e-6);
    }
  }
}

TEST(PaperExample, FiveDimensionalValuesByExactAndQuadrature) {
  const Component S = paper5d_torus();
  ASSERT_EQ(S.simplex_count(), 1024u);
  const Component w1 = paper5d_sphere(1.0), w2 = paper5d_sphere(2.0), w3 = paper5d_sphere(std::sqrt(2.0), 1.0);
  ASSERT_EQ(w1.simplex_count(), 960u);
  EXPECT_EQ(exact_phi(w1, S).value, -1);
  EXPECT_EQ(exact_phi(w2, S).value, 0);
  EXPECT_EQ(exact_phi(w3, S).value, 0);
  EXPECT_EQ(exact_phi(negated(w1), S).value, 1);
  EXPECT_EQ(exact_phi(w1, negated(S)).value, 1);
  QuadratureOptions qo;
  qo.tolerance = 1e-6;
  EXPECT_NEAR(quadrature_phi(w1, S, qo).value, -1.0, 1e-6);
  EXPECT_NEAR(quadrature_phi(w2, S, qo).value, 0.0, 1e-6);
  EXPECT_NEAR(quadrature_phi(w3, S, qo).value, 0.0, 1e-6);
  EXPECT_NEAR(quadrature_phi(negated(w1), S, qo).value, 1.0, 1e-6);
}

// The paper's sphere as a naive latitude-longitude mesher writes it: a vertex per (latitude, meridian) including the
// two pole rows, every pole vertex a separate index at exactly the pole, each quad split into two triangles (those
// at the poles of zero area).  As indices it is open (the pole rows' edges appear once); as geometry it is the
// sphere, a cycle.  Welding the coincident vertices makes it closed, so the exact count applies, and `auto` takes it.
TEST(PaperExample, AnUnweldedLatitudeLongitudeSphereIsClosed) {
  const int n_theta = 12, n_phi = 24;
  Component w = make_component(5, 2, "unwelded omega(1)");
  for (int i = 0; i <= n_theta; ++i)
    for (int j = 0; j < n_phi; ++j) {
      const double th = -M_PI / 2 + M_PI * i / n_theta, ph = 2 * M_PI * j / n_phi;
      Eigen::VectorXd p = Eigen::VectorXd::Zero(5);
      if (i == 0 || i == n_theta) {
        p(2) = i == 0 ? -1.0 : 1.0;  // exactly the pole, for every meridian
      } else {
        p(0) = std::cos(th) * std::cos(ph);
        p(1) = std::cos(th) * std::sin(ph);
        p(2) = std::sin(th);
      }
      w.add_vertex(p);
    }
  auto at = [&](int i, int j) { return i * n_phi + (j % n_phi); };
  for (int i = 0; i < n_theta; ++i)
    for (int j = 0; j < n_phi; ++j) {  // the orientation of paper5d_sphere (parameter order)
      w.add_simplex({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      w.add_simplex({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  EXPECT_FALSE(is_closed(w));
  std::size_t merged = 0;
  const Component welded_w = welded(w, &merged);
  EXPECT_EQ(merged, static_cast<std::size_t>(2 * (n_phi - 1)));
  EXPECT_TRUE(is_closed(welded_w));
  EXPECT_EQ(welded_w.simplex_count(), static_cast<std::size_t>(2 * n_theta * n_phi - 2 * n_phi));  // pole slivers dropped
  const Component S = paper5d_torus();
  Chain SC{5, {S}}, WC{5, {w}};
  for (const Method m : {Method::Exact, Method::Auto}) {
    SignatureOptions o;
    o.method = m;
    const SignatureResult r = signature(SC, WC, o);
    EXPECT_EQ(r.phi(0, 0), -1.0);  // the paper's omega(1) against S
    EXPECT_EQ(r.row_method[0], Method::Exact);
    EXPECT_TRUE(r.closed[0]);
    EXPECT_EQ(r.welded_vertices, static_cast<std::size_t>(2 * (n_phi - 1)));
    EXPECT_EQ(r.evaluations, 0u);  // no quadrature
  }
  // Welding changes nothing where no two vertices coincide.
  std::size_t none = 7;
  const Component same = welded(paper5d_sphere(1.0), &none);
  EXPECT_EQ(none, 0u);
  EXPECT_EQ(same.simplex_count(), paper5d_sphere(1.0).simplex_count());
}
