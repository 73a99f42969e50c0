// Closed forms against the determinant-form quadrature on open simplices (sign and value, 1e-10 relative), and the
// docs/design.md sign conventions.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "hsig/kernel/generators.hpp"
#include "test_support.hpp"

using namespace hsig;
using namespace hsig::kernel;

namespace {

Eigen::MatrixXd random_simplex(int D, int k, const Eigen::VectorXd& centre, double size, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-size, size);
  Eigen::MatrixXd m(D, k + 1);
  for (int j = 0; j <= k; ++j)
    for (int i = 0; i < D; ++i) m(i, j) = centre(i) + u(rng);
  return m;
}

double closed_pair(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const int D = static_cast<int>(a.rows());
  if (D == 2) return winding_angle_2d(a.col(0).data(), a.col(1).data(), b.col(0).data());
  if (a.cols() == 2) return segment_pair_3d(a.col(0).data(), a.col(1).data(), b.col(0).data(), b.col(1).data());
  return triangle_solid_angle_3d(a.col(0).data(), a.col(1).data(), a.col(2).data(), b.col(0).data());
}

}  // namespace

class ClosedFormVsQuadrature : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(ClosedFormVsQuadrature, OpenSimplicesAgree) {
  const auto [D, N] = GetParam();
  std::mt19937 rng(1234 + D * 10 + N);
  int nonzero = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd c1 = Eigen::VectorXd::Zero(D), c2 = Eigen::VectorXd::Zero(D);
    c2(0) = 0.6 + 0.05 * trial;  // from touching-close to well separated
    const Eigen::MatrixXd a = random_simplex(D, N - 1, c1, 0.5, rng);
    const Eigen::MatrixXd b = random_simplex(D, D - N, c2, 0.5, rng);
    const double cf = closed_pair(a, b);
    QuadratureOptions qo;
    qo.tolerance = 1e-12 * std::max(1e-3, std::abs(cf));
    qo.max_elements = 20000000;
    const double q = quadrature_pair(a, b, qo).value;
    EXPECT_NEAR(cf, q, 1e-10 * std::max(std::abs(cf), 1e-3)) << "trial " << trial;
    if (std::abs(cf) > 1e-3) ++nonzero;
  }
  EXPECT_GT(nonzero, 20);  // the comparison is not between zeros
}

INSTANTIATE_TEST_SUITE_P(AllClosedForms, ClosedFormVsQuadrature,
                         ::testing::Values(std::make_pair(2, 2), std::make_pair(3, 2), std::make_pair(3, 3)));

TEST(SignConventions, CounterClockwiseLoopAroundPointIsPlusOne) {
  const Component loop = polygon_circle(2, 17, 1.0, Eigen::Vector2d::Zero());
  const Component p = point_cycle(Eigen::Vector2d(0.1, -0.2));
  EXPECT_NEAR(closed_form_phi(loop, p), 1.0, 1e-13);
}

TEST(SignConventions, RightHandedLoopAroundWireIsPlusOne) {
  // Wire up the z axis through the loop (closing far away), loop counter-clockwise seen from +z.
  Eigen::MatrixXd wire(3, 4);
  wire << 0, 0, 50, 50, 0, 0, 0, 0, -50, 50, 50, -50;
  const Component s = polygon_loop(wire, "wire");
  const Component w = polygon_circle(3, 32, 1.0, Eigen::Vector3d::Zero(), 0, 1);
  EXPECT_NEAR(closed_form_phi(w, s), 1.0, 1e-12);  // both closed: an integer, whatever the far legs do
  EXPECT_EQ(exact_phi(w, s).value, 1);
}

TEST(SignConventions, OutwardSurfaceAroundPointIsPlusOne) {
  const Component sphere = sphere_surface(3, 1.0, Eigen::Vector3d::Zero(), {0, 1, 2}, 10, 16, false);
  // Outwardness checked independently: the signed volume sum det[a, b, c] / 6 is positive.
  double vol = 0;
  for (std::size_t t = 0; t < sphere.simplex_count(); ++t) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i) m.col(i) = sphere.vertices.col(sphere.simplex(t)[i]);
    vol += m.determinant() / 6;
  }
  ASSERT_GT(vol, 0);
  EXPECT_NEAR(closed_form_phi(sphere, point_cycle(Eigen::Vector3d(0.1, 0.2, -0.3))), 1.0, 1e-12);
}

// The polyline route (one distance row per w vertex, runs of segments) against the pair-by-pair closed form on
// chains whose simplices are shuffled (many runs), carry coefficients -2..2 (zeros included), and include pairs
// meeting at a right angle a hair apart, which the vector kernel flags for the careful path.
TEST(PolylinePairSum, EqualsThePairByPairSum) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> coef(-2, 2);
  for (int trial = 0; trial < 30; ++trial) {
    Component w = make_component(3, 1), s = make_component(3, 1);
    for (int i = 0; i < 24; ++i) w.add_vertex(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    for (int i = 0; i < 31; ++i) s.add_vertex(Eigen::Vector3d(u(rng) + 0.3, u(rng), u(rng)));
    std::vector<int> order(23);
    std::iota(order.begin(), order.end(), 0);
    if (trial % 2) std::shuffle(order.begin(), order.end(), rng);  // even trials: one run; odd: many
    for (int i : order) w.add_simplex({i, i + 1}, coef(rng));
    for (int i = 0; i < 30; ++i) s.add_simplex({i, i + 1}, coef(rng));
    // A near-touching perpendicular pair: w's first segment and a new s segment 1e-9 above its midpoint.
    const Eigen::Vector3d m = 0.5 * (w.vertices.col(0) + w.vertices.col(1));
    const Eigen::Vector3d e = (w.vertices.col(1) - w.vertices.col(0)).normalized();
    const Eigen::Vector3d n = e.unitOrthogonal(), t = e.cross(n);
    const int a = s.add_vertex(m + 1e-9 * n - 0.1 * t), b = s.add_vertex(m + 1e-9 * n + 0.1 * t);
    s.add_simplex({a, b}, 1);
    double expected = 0, scale = 0;
    for (std::size_t i = 0; i < w.simplex_count(); ++i)
      for (std::size_t j = 0; j < s.simplex_count(); ++j) {
        const double v =
            segment_pair_3d(w.vertices.col(w.simplex(i)[0]).data(), w.vertices.col(w.simplex(i)[1]).data(),
                            s.vertices.col(s.simplex(j)[0]).data(), s.vertices.col(s.simplex(j)[1]).data());
        expected += static_cast<double>(w.coefficients[i] * s.coefficients[j]) * v;
        scale += std::abs(v);
      }
    const PolylineSoA pw = polylines_of(w), ps = polylines_of(s);
    if (trial % 2 == 0) {
      EXPECT_EQ(pw.size(), 24u);  // one run: every vertex once
    }
    EXPECT_NEAR(polyline_pair_sum(pw, ps), expected, 1e-14 * scale) << "trial " << trial;
    EXPECT_NEAR(closed_form_phi(w, s), expected, 1e-14 * scale) << "trial " << trial;
  }
}

TEST(PolylinePairSum, MeetingChainsAreSingular) {
  Component w = make_component(3, 1), s = make_component(3, 1);
  w.add_vertex(Eigen::Vector3d(-1, 0, 0));
  w.add_vertex(Eigen::Vector3d(1, 0, 0));
  w.add_simplex({0, 1});
  s.add_vertex(Eigen::Vector3d(0, -1, 0));
  s.add_vertex(Eigen::Vector3d(0, 1, 0));
  s.add_simplex({0, 1});
  EXPECT_FALSE(std::isfinite(polyline_pair_sum(polylines_of(w), polylines_of(s))));
  EXPECT_THROW(closed_form_phi(w, s), DegenerateGeometry);
}
