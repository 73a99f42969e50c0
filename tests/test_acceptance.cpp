// The evaluators against one another: every evaluator gives the same integers (sign included) on closed cycles,
// quadrature within 1e-9 of them, in D = 2 .. 5; linearity, orientation, rigid-motion invariance.
#include <gtest/gtest.h>

#include "hsig/kernel/generators.hpp"
#include "hsig/kernel/signature.hpp"
#include "test_support.hpp"

using namespace hsig;
using namespace hsig::kernel;
using hsig::test::all_evaluators;

namespace {

void expect_all(const Component& w, const Component& s, std::int64_t expected, const char* what) {
  const auto v = all_evaluators(w, s, 1e-10);
  EXPECT_EQ(v.exact, expected) << what << " (exact)";
  EXPECT_NEAR(v.quadrature, static_cast<double>(expected), 1e-9) << what << " (quadrature)";
  if (!std::isnan(v.closed)) {
    EXPECT_NEAR(v.closed, static_cast<double>(expected), 1e-11) << what << " (closed form)";
  }
}

// The star polygon {7/2}: every second vertex of a regular heptagon; it winds twice around its centre.
Component heptagram() {
  Eigen::MatrixXd pts(2, 7);
  for (int k = 0; k < 7; ++k) pts.col(k) << std::cos(4 * M_PI * k / 7), std::sin(4 * M_PI * k / 7);
  return polygon_loop(pts, "{7/2}");
}

}  // namespace

TEST(Acceptance2D, WindingNumbers) {
  const Component ccw = polygon_circle(2, 24, 1.0, Eigen::Vector2d::Zero());
  const Component p = point_cycle(Eigen::Vector2d(0.2, 0.1));
  expect_all(ccw, p, 1, "ccw");
  expect_all(negated(ccw), p, -1, "cw");
  expect_all(heptagram(), point_cycle(Eigen::Vector2d(0.01, 0.02)), 2, "heptagram");
  expect_all(negated(heptagram()), point_cycle(Eigen::Vector2d(0.01, 0.02)), -2, "reversed heptagram");
  expect_all(ccw, point_cycle(Eigen::Vector2d(1.5, 0.3)), 0, "outside");
}

TEST(Acceptance3D, HopfWhiteheadBorromean) {
  const Chain hopf = hopf_link(48);
  const auto h = all_evaluators(hopf.components[0], hopf.components[1]);
  EXPECT_EQ(std::abs(h.exact), 1);
  expect_all(hopf.components[0], hopf.components[1], h.exact, "hopf");
  expect_all(negated(hopf.components[0]), hopf.components[1], -h.exact, "hopf reversed");
  const Chain wh = whitehead_link(64);
  expect_all(wh.components[0], wh.components[1], 0, "whitehead");
  expect_all(wh.components[1], wh.components[0], 0, "whitehead swapped");
  const Chain b = borromean_rings(64);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) expect_all(b.components[i], b.components[j], 0, "borromean");
}

TEST(Acceptance3D, TorusKnotAgainstCore) {
  // T(p, q) winds q times about the core circle; it moves from e_r towards e_z, and e_r x e_z = -e_phi points
  // against the core's direction, so with the right-hand convention the linking number is -q.
  const Component core = polygon_circle(3, 64, 2.0, Eigen::Vector3d::Zero(), 0, 1, "core");
  for (auto [p, q] : {std::pair{2, 3}, std::pair{3, 2}, std::pair{3, 5}}) {
    const Component k = torus_knot(p, q, 400, 2.0, 0.7);
    expect_all(k, core, -q, "torus knot");
  }
}

TEST(Acceptance3D, TinyRingAroundWire) {
  Eigen::MatrixXd wire(3, 4);
  wire << 0, 0, 5, 5, 0, 0, 0, 0, -10, 10, 10, -10;
  const Component s = polygon_loop(wire, "wire");
  const Component ring = polygon_circle(3, 64, 1e-6, Eigen::Vector3d::Zero(), 0, 1, "ring");
  expect_all(ring, s, 1, "tiny ring");
  expect_all(negated(ring), s, -1, "tiny ring reversed");
}

TEST(Acceptance3D, SurfacesAroundPoints) {
  const Component sphere = sphere_surface(3, 1.0, Eigen::Vector3d::Zero(), {0, 1, 2}, 12, 16, false);
  expect_all(sphere, point_cycle(Eigen::Vector3d(0.3, -0.2, 0.1)), 1, "sphere, inside");
  expect_all(sphere, point_cycle(Eigen::Vector3d(1.3, 0.2, 0.1)), 0, "sphere, outside");
  // A torus is not convex: a point in the tube is enclosed, the centre of the hole is not.
  const Component torus = torus_surface(3, 2.0, 0.6, Eigen::Vector3d::Zero(), {0, 1, 2}, 32, 16, true);
  expect_all(torus, point_cycle(Eigen::Vector3d(2.0, 0.1, 0.05)), 1, "torus, in the tube");
  expect_all(torus, point_cycle(Eigen::Vector3d(0.05, 0.02, 0.01)), 0, "torus, in the hole");
  expect_all(negated(torus), point_cycle(Eigen::Vector3d(-1.9, 0.2, 0.1)), -1, "torus reversed");
}

TEST(Acceptance4D, CircleLinksTwoSphere) {
  // W: 2-sphere {x1^2 + x2^2 + x3^2 = 1, x4 = 0}; S: circle in the (x1, x4) plane around (1, 0, 0, 0).  The disk
  // bounded by S meets the sphere once, transversally: the linking number is +-1, and 0 for a circle beside it.
  const Component sphere = sphere_surface(4, 1.0, Eigen::Vector4d::Zero(), {0, 1, 2}, 10, 16, true);
  const Component circle = polygon_circle(4, 40, 0.4, Eigen::Vector4d(1, 0, 0, 0), 0, 3, "circle");
  const auto v = all_evaluators(sphere, circle);
  EXPECT_EQ(std::abs(v.exact), 1);
  expect_all(sphere, circle, v.exact, "4-D sphere/circle");
  expect_all(sphere, negated(circle), -v.exact, "4-D sphere/reversed circle");
  expect_all(sphere, polygon_circle(4, 40, 0.4, Eigen::Vector4d(3, 0, 0, 0), 0, 3), 0, "4-D circle away");
}

TEST(Acceptance4D, LoopLinksTwoTorus) {
  // S: torus surface in x4 = 0; W: a small loop in the (x1, x4) plane around the torus point (R + r, 0, 0, 0).
  const Component torus = torus_surface(4, 2.0, 0.5, Eigen::Vector4d::Zero(), {0, 1, 2}, 24, 12, true);
  const Component loop = polygon_circle(4, 24, 0.2, Eigen::Vector4d(2.5, 0, 0, 0), 0, 3, "loop");
  const auto v = all_evaluators(loop, torus);
  EXPECT_EQ(std::abs(v.exact), 1);
  expect_all(loop, torus, v.exact, "4-D loop/torus");
  expect_all(negated(loop), torus, -v.exact, "4-D reversed loop/torus");
  // A loop in the (x1, x2) plane around the x3 axis does not link the torus surface.
  expect_all(polygon_circle(4, 24, 0.5, Eigen::Vector4d::Zero(), 0, 1), torus, 0, "4-D loop in the hole");
}

TEST(Properties, LinearityOrientationAndRigidMotion) {
  std::mt19937 rng(7);
  const Chain hopf = hopf_link(32);
  const Component& a = hopf.components[0];
  const Component& s = hopf.components[1];
  const Component b =
      polygon_circle(3, 20, 0.7, Eigen::Vector3d(1.1, 0.05, 0.02), 0, 2, "b");  // links s? (it is near s)
  QuadratureOptions qo;
  qo.tolerance = 1e-11;
  const double pa = quadrature_phi(a, s, qo).value, pb = quadrature_phi(b, s, qo).value;
  EXPECT_NEAR(quadrature_phi(sum(a, b), s, qo).value, pa + pb, 1e-10);
  EXPECT_NEAR(quadrature_phi(negated(a), s, qo).value, -pa, 1e-10);
  EXPECT_EQ(exact_phi(sum(a, b), s).value, exact_phi(a, s).value + exact_phi(b, s).value);
  // Open chains too: an arc of a (first half of its edges) under linearity and rigid motion.
  Component arc = a;
  arc.indices.resize(arc.indices.size() / 2);
  arc.coefficients.resize(arc.coefficients.size() / 2);
  const double parc = quadrature_phi(arc, s, qo).value;
  EXPECT_NEAR(closed_form_phi(arc, s), parc, 1e-10);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::MatrixXd R = test::random_rotation(3, rng);
    const Eigen::Vector3d t(0.3 * trial, -1.0, 2.0);
    EXPECT_NEAR(closed_form_phi(transformed(arc, R, t), transformed(s, R, t)), parc, 1e-10);
    EXPECT_EQ(exact_phi(transformed(a, R, t), transformed(s, R, t)).value, exact_phi(a, s).value);
  }
  // A reflection reverses the orientation of R^3: linking numbers change sign.
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(2, 2) = -1;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  EXPECT_EQ(exact_phi(transformed(a, M, zero), transformed(s, M, zero)).value, -exact_phi(a, s).value);
}

TEST(Properties, RigidMotionInvarianceIn5D) {
  std::mt19937 rng(11);
  const Component S = paper5d_torus(0.8, 1.6, 16, 8);
  const Component W = paper5d_sphere(1.0, 0.0, 8, 16);
  const std::int64_t base = exact_phi(W, S).value;
  EXPECT_EQ(base, -1);
  const Eigen::MatrixXd R = test::random_rotation(5, rng);
  Eigen::VectorXd t(5);
  t << 0.1, 0.2, 0.3, 0.4, 0.5;
  EXPECT_EQ(exact_phi(transformed(W, R, t), transformed(S, R, t)).value, base);
  QuadratureOptions qo;
  qo.tolerance = 1e-7;
  EXPECT_NEAR(quadrature_phi(transformed(W, R, t), transformed(S, R, t), qo).value, -1.0, 1e-6);
}

TEST(Signature, AutoPicksExactForClosedAndReportsOpenRows) {
  Chain S, W;
  S.dimension = W.dimension = 3;
  const Chain hopf = hopf_link(24);
  S.components = {hopf.components[1]};
  Component arc = hopf.components[0];
  arc.indices.resize(arc.indices.size() / 2);
  arc.coefficients.resize(arc.coefficients.size() / 2);
  W.components = {hopf.components[0], arc};
  const SignatureResult r = signature(S, W);
  ASSERT_EQ(r.row_method.size(), 2u);
  EXPECT_EQ(r.row_method[0], Method::Exact);
  EXPECT_EQ(r.row_method[1], Method::ClosedForm);
  EXPECT_TRUE(r.closed[0]);
  EXPECT_FALSE(r.closed[1]);
  EXPECT_EQ(std::abs(r.phi(0, 0)), 1.0);
  EXPECT_GT(std::abs(r.phi(1, 0)), 0.05);
  EXPECT_LT(std::abs(r.phi(1, 0)), 0.95);
  SignatureOptions exact;
  exact.method = Method::Exact;
  EXPECT_THROW(signature(S, W, exact), InputError);  // exact refuses the open row
}

TEST(Signature, DetectsContactAndTooClose) {
  Chain S, W;
  S.dimension = W.dimension = 3;
  // The loop passes through a vertex of the wire loop.
  Eigen::MatrixXd wire(3, 4);
  wire << 0, 0, 5, 5, 0, 0, 0, 0, -10, 10, 10, -10;
  S.components = {polygon_loop(wire)};
  Eigen::MatrixXd touching(3, 4);
  touching << 0, 1, 2, 1, 0, -0.5, 0, 0.5, 0, 0, 0, 0;  // vertex (0, 0, 0) lies on the wire
  W.components = {polygon_loop(touching)};
  for (Method m : {Method::Auto, Method::Exact, Method::ClosedForm, Method::Quadrature}) {
    SignatureOptions o;
    o.method = m;
    EXPECT_THROW(signature(S, W, o), DegenerateGeometry) << to_string(m);
  }
  // A ring so close to the wire that the quadrature budget cannot meet the tolerance.
  W.components = {polygon_circle(3, 16, 1.0, Eigen::Vector3d(1.0 + 1e-13, 0, 0), 0, 1)};
  SignatureOptions q;
  q.method = Method::Quadrature;
  q.tolerance = 1e-12;
  q.max_pieces = 20000;
  q.check_contact = false;
  EXPECT_THROW(signature(S, W, q), DegenerateGeometry);
}
