// Closed forms against the determinant-form quadrature on open simplices (sign and value, 1e-10 relative), and the
// DESIGN.md sign conventions.
#include <gtest/gtest.h>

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
