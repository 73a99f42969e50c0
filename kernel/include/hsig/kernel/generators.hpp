// Parametric chains for tests, benchmarks and users: polygonal circles and loops, torus knots, Hopf, Whitehead
// and Borromean links, triangulated spheres and tori in any R^D, and the paper's 5-D sphere and torus (sec. 6.1).
#pragma once

#include <array>

#include "hsig/kernel/chain.hpp"

namespace hsig::kernel {

// Closed polygon through the columns of `points` (D x n), edges i -> i+1 and n-1 -> 0.
Component polygon_loop(const Eigen::MatrixXd& points, std::string name = "loop");
// Regular n-gon of the given radius in the plane of axes (a, b) through `center`, counter-clockwise from a to b.
Component polygon_circle(int D, int n, double radius, const Eigen::VectorXd& center, int a = 0, int b = 1,
                         std::string name = "circle");
// Torus knot T(p, q) on the torus of radii (R, r) around the z axis: p turns about z, q about the core circle.
Component torus_knot(int p, int q, int n, double R = 2.0, double r = 1.0);
// Hopf link: unit circles in the xy plane at 0 and in the xz plane at (1, 0, 0).
Chain hopf_link(int n);
// Whitehead link: a round circle and a loop that winds once each way around its rim, its ends hooked in a clasp.
Chain whitehead_link(int n);
// Borromean rings: three ellipses (semi-axes 1 and 0.5) in the three coordinate planes, cyclically placed.
Chain borromean_rings(int n);

// A chain of `rings` unit circles (n segments each) centred at (1.5 k, 0, 0), alternately in the xy and xz planes:
// neighbours link once, Lk(k, k+1) = -1 for even k and +1 for odd k; all other pairs are unlinked.
std::vector<Component> ring_chain(int rings, int n);

// 2-sphere {|x - c| = radius} in the coordinate 3-space of `axes` in R^D, triangulated on an
// n_theta x n_phi latitude–longitude grid (poles shared).  `parameter_order` orients triangles by (theta, phi),
// as the paper does; otherwise by (phi, theta), which is outward in R^3.
Component sphere_surface(int D, double radius, const Eigen::VectorXd& center, std::array<int, 3> axes, int n_theta,
                         int n_phi, bool parameter_order, std::string name = "sphere");
// Torus of revolution about the third axis of `axes` (radii R > r) in R^D, n_u x n_v grid; `outward` picks the
// orientation with outward normal in R^3 (otherwise parameter order (u, v)).
Component torus_surface(int D, double R, double r, const Eigen::VectorXd& center, std::array<int, 3> axes, int n_u,
                        int n_v, bool outward, std::string name = "torus");

// The paper's 5-D example: candidate sphere omega(R_C) (x4 = 0, x5 = shift) and the singular torus with r, R_T,
// both triangulated in parameter order.  Defaults give the paper's 960 and 1024 triangles.
Component paper5d_sphere(double R_C, double x5_shift = 0.0, int n_theta = 16, int n_phi = 32);
Component paper5d_torus(double r = 0.8, double R_T = 1.6, int n_theta = 32, int n_phi = 16);

// A 0-chain of points (one vertex each, coefficient 1): the skeleton of punctures in R^D, D = N.
Component point_cycle(const Eigen::VectorXd& p, std::string name = "point");
/// The boundary of the 3-dimensional parallelepiped {o + i a + j b + k c : i, j, k in [0, 1]} in R^D (D >= 3): a
/// closed 2-cycle of 12 triangles (six tetrahedra of the cube, their inner faces cancelled), oriented as the
/// boundary of (a, b, c).  In space-time (D = 4) it is the skeleton of a floor-to-ceiling pillar that exists
/// throughout: a = from a wall to the pillar's axis, b = floor to ceiling, c = the axis's motion over the time span,
/// each reaching past the grid, so that only the face along the axis meets it (see hsig_grid_bench SpaceTime4D).
Component parallelepiped_boundary(const Eigen::VectorXd& o, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                  const Eigen::VectorXd& c, std::string name = "parallelepiped");

}  // namespace hsig::kernel
