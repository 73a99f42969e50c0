// Chain types: boundary operator, closedness and validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/generators.hpp"

using namespace hsig;
using namespace hsig::kernel;

TEST(Chain, BoundaryOfTriangleIsItsEdges) {
  Component t = make_component(3, 2);
  for (int i = 0; i < 3; ++i) t.add_vertex(Eigen::Vector3d::Unit(i));
  t.add_simplex({0, 1, 2});
  const Component b = boundary(t);
  ASSERT_EQ(b.simplex_count(), 3u);
  // d[0,1,2] = [1,2] - [0,2] + [0,1]
  std::map<std::pair<int, int>, std::int64_t> got;
  for (std::size_t s = 0; s < b.simplex_count(); ++s) got[{b.simplex(s)[0], b.simplex(s)[1]}] = b.coefficients[s];
  EXPECT_EQ(got[std::make_pair(1, 2)], 1);
  EXPECT_EQ(got[std::make_pair(0, 2)], -1);
  EXPECT_EQ(got[std::make_pair(0, 1)], 1);
  EXPECT_TRUE(is_closed(b));
}

TEST(Chain, ClosedAndOpenComponents) {
  EXPECT_TRUE(is_closed(polygon_circle(3, 12, 1.0, Eigen::Vector3d::Zero())));
  EXPECT_TRUE(is_closed(sphere_surface(3, 1.0, Eigen::Vector3d::Zero(), {0, 1, 2}, 8, 12, false)));
  EXPECT_TRUE(is_closed(torus_surface(4, 2.0, 1.0, Eigen::Vector4d::Zero(), {0, 1, 2}, 12, 8, true)));
  EXPECT_TRUE(is_closed(paper5d_torus()));
  Component open = make_component(2, 1);
  open.add_vertex(Eigen::Vector2d(0, 0));
  open.add_vertex(Eigen::Vector2d(1, 0));
  open.add_simplex({0, 1});
  EXPECT_FALSE(is_closed(open));
  // Coefficient 2 on a closed loop stays closed; a loop with one edge reversed is open.
  Component twice = polygon_circle(2, 6, 1.0, Eigen::Vector2d::Zero());
  for (auto& c : twice.coefficients) c = 2;
  EXPECT_TRUE(is_closed(twice));
  Component broken = polygon_circle(2, 6, 1.0, Eigen::Vector2d::Zero());
  broken.coefficients[2] = -1;
  EXPECT_FALSE(is_closed(broken));
}

TEST(Chain, ValidationNamesTheProblem) {
  Chain ch;
  ch.dimension = 3;
  ch.components.push_back(polygon_circle(3, 8, 1.0, Eigen::Vector3d::Zero()));
  EXPECT_NO_THROW(validate(ch, "f.json"));
  {
    Chain bad = ch;
    bad.components[0].vertices(1, 3) = NAN;
    try {
      validate(bad, "f.json");
      FAIL();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("vertex 3"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("f.json"), std::string::npos);
    }
  }
  {
    Chain bad = ch;
    bad.components[0].indices[5] = 99;
    EXPECT_THROW(validate(bad, "f.json"), InputError);
  }
  {
    Chain bad = ch;
    bad.components[0].indices[1] = bad.components[0].indices[0];  // repeated vertex
    EXPECT_THROW(validate(bad, "f.json"), InputError);
  }
  {
    Chain bad;
    bad.dimension = 2;
    bad.components.push_back(polygon_circle(3, 8, 1.0, Eigen::Vector3d::Zero()));
    EXPECT_THROW(validate(bad, "f.json"), InputError);  // wrong dimension
  }
  {
    Component flat = make_component(3, 2);
    flat.add_vertex(Eigen::Vector3d(0, 0, 0));
    flat.add_vertex(Eigen::Vector3d(1, 0, 0));
    flat.add_vertex(Eigen::Vector3d(2, 0, 0));
    flat.add_simplex({0, 1, 2});
    // A collinear triangle has measure zero: valid, and counted.
    EXPECT_NO_THROW(validate(flat, 3, "f.json"));
    EXPECT_EQ(degenerate_simplices(flat), 1u);
    flat.add_vertex(Eigen::Vector3d(0, 1, 0));
    flat.add_simplex({0, 1, 3});
    EXPECT_EQ(degenerate_simplices(flat), 1u);
    Component repeated = flat;
    repeated.add_simplex({0, 1, 1});
    EXPECT_THROW(validate(repeated, 3, "f.json"), InputError);  // a repeated vertex is not a simplex
  }
  {
    // Segments: flat exactly when of length zero (two vertices at one place); a tiny one is not, nor a NaN-free
    // long one.  A NaN coordinate counts as flat too.
    Component path = make_component(3, 1);
    path.add_vertex(Eigen::Vector3d(0, 0, 0));
    path.add_vertex(Eigen::Vector3d(0, 0, 0));
    path.add_vertex(Eigen::Vector3d(1e-300, 0, 0));
    path.add_vertex(Eigen::Vector3d(5, 6, 7));
    path.add_simplex({0, 1});  // length 0
    path.add_simplex({1, 2});  // 1e-300
    path.add_simplex({2, 3});
    EXPECT_EQ(degenerate_simplices(path), 1u);
    path.vertices(0, 3) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(degenerate_simplices(path), 2u);
  }
}

TEST(Chain, UnitSphereAreas) {
  EXPECT_NEAR(unit_sphere_area(2), 2 * M_PI, 1e-14);
  EXPECT_NEAR(unit_sphere_area(3), 4 * M_PI, 1e-14);
  EXPECT_NEAR(unit_sphere_area(4), 2 * M_PI * M_PI, 1e-13);
  EXPECT_NEAR(unit_sphere_area(5), 8 * M_PI * M_PI / 3, 1e-13);
}
