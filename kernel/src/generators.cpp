#include "hsig/kernel/generators.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hsig::kernel {

Component polygon_loop(const Eigen::MatrixXd& points, std::string name) {
  Component c = make_component(static_cast<int>(points.rows()), 1, std::move(name));
  c.vertices = points;
  const int n = static_cast<int>(points.cols());
  for (int i = 0; i < n; ++i) c.add_simplex({i, (i + 1) % n});
  return c;
}

Component polygon_circle(int D, int n, double radius, const Eigen::VectorXd& center, int a, int b, std::string name) {
  Eigen::MatrixXd pts(D, n);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    pts.col(i) = center;
    pts(a, i) += radius * std::cos(t);
    pts(b, i) += radius * std::sin(t);
  }
  return polygon_loop(pts, std::move(name));
}

Component torus_knot(int p, int q, int n, double R, double r) {
  Eigen::MatrixXd pts(3, n);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const double rr = R + r * std::cos(q * t);
    pts.col(i) << rr * std::cos(p * t), rr * std::sin(p * t), r * std::sin(q * t);
  }
  return polygon_loop(pts, "T(" + std::to_string(p) + "," + std::to_string(q) + ")");
}

Chain hopf_link(int n) {
  Chain ch;
  ch.dimension = 3;
  ch.components.push_back(polygon_circle(3, n, 1.0, Eigen::Vector3d(0, 0, 0), 0, 1, "A"));
  ch.components.push_back(polygon_circle(3, n, 1.0, Eigen::Vector3d(1, 0, 0), 0, 2, "B"));
  return ch;
}

Chain whitehead_link(int n) {
  Chain ch;
  ch.dimension = 3;
  // A: unit circle in the xy plane; its rim passes through (1, 0, 0) in direction +y.
  ch.components.push_back(polygon_circle(3, n, 1.0, Eigen::Vector3d(0, 0, 0), 0, 1, "A"));
  // B lives in a tube around A's rim point (1, 0, 0), in local coordinates (theta, rho, y):
  // x = 1 + rho cos theta, z = rho sin theta.  Outer strand (rho = 0.5) goes round once, inner strand
  // (rho = 0.3) comes back; at theta = 0 the two U-turns hook each other (a clasp), offset in y.
  std::vector<Eigen::Vector3d> local;  // (theta, rho, y)
  const double d = 0.35;
  const int m = std::max(8, n / 2);
  for (int i = 0; i <= m; ++i) local.emplace_back(d + (2 * M_PI - 2 * d) * i / m, 0.5, 0.0);  // outer, forward
  // U-turn 1 reaches past theta = 0 to -d/2 (over, y > 0), then comes back to the inner strand.
  local.emplace_back(2 * M_PI + 0.5 * d, 0.55, 0.12);
  local.emplace_back(2 * M_PI + 1.5 * d, 0.4, 0.12);
  local.emplace_back(2 * M_PI + 0.5 * d, 0.25, 0.12);
  local.emplace_back(2 * M_PI - d, 0.3, 0.0);
  for (int i = 1; i < m; ++i) local.emplace_back((2 * M_PI - d) - (2 * M_PI - 2 * d) * i / m, 0.3, 0.0);  // inner, back
  local.emplace_back(d, 0.3, 0.0);
  // U-turn 2 reaches the other way, under (y < 0), hooking U-turn 1.
  local.emplace_back(-0.5 * d, 0.25, -0.12);
  local.emplace_back(-1.5 * d, 0.4, -0.12);
  local.emplace_back(-0.5 * d, 0.55, -0.12);
  Eigen::MatrixXd pts(3, local.size());
  for (std::size_t i = 0; i < local.size(); ++i) {
    const double th = local[i](0), rho = local[i](1), y = local[i](2);
    pts.col(i) << 1 + rho * std::cos(th), y, rho * std::sin(th);
  }
  ch.components.push_back(polygon_loop(pts, "B"));
  return ch;
}

Chain borromean_rings(int n) {
  Chain ch;
  ch.dimension = 3;
  const double a = 1.0, b = 0.5;
  for (int k = 0; k < 3; ++k) {
    Eigen::MatrixXd pts(3, n);
    for (int i = 0; i < n; ++i) {
      const double t = 2 * M_PI * i / n;
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      p((k + 0) % 3) = a * std::cos(t);
      p((k + 1) % 3) = b * std::sin(t);
      pts.col(i) = p;
    }
    ch.components.push_back(polygon_loop(pts, "ring" + std::to_string(k)));
  }
  return ch;
}

std::vector<Component> ring_chain(int rings, int n) {
  std::vector<Component> out;
  out.reserve(rings);
  for (int k = 0; k < rings; ++k)
    out.push_back(
        polygon_circle(3, n, 1.0, Eigen::Vector3d(1.5 * k, 0, 0), 0, k % 2 ? 2 : 1, "ring" + std::to_string(k)));
  return out;
}

namespace {

// Triangulates a (u, v) grid; `vertex(i, j)` returns a vertex index (grids may share vertices at poles/seams).
template <class VertexFn>
void grid_triangles(Component& c, int nu, int nv, VertexFn vertex, bool parameter_order) {
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int v00 = vertex(i, j), v10 = vertex(i + 1, j), v11 = vertex(i + 1, j + 1), v01 = vertex(i, j + 1);
      const int tris[2][3] = {{v00, v10, v11}, {v00, v11, v01}};
      for (const auto& t : tris) {
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // collapsed at a pole
        if (parameter_order)
          c.add_simplex({t[0], t[1], t[2]});
        else
          c.add_simplex({t[0], t[2], t[1]});
      }
    }
}

}  // namespace

Component sphere_surface(int D, double radius, const Eigen::VectorXd& center, std::array<int, 3> axes, int n_theta,
                         int n_phi, bool parameter_order, std::string name) {
  Component c = make_component(D, 2, std::move(name));
  auto point = [&](double th, double ph) {
    Eigen::VectorXd p = center;
    p(axes[0]) += radius * std::cos(th) * std::cos(ph);
    p(axes[1]) += radius * std::cos(th) * std::sin(ph);
    p(axes[2]) += radius * std::sin(th);
    return p;
  };
  const int south = c.add_vertex(point(-M_PI / 2, 0));
  std::vector<int> ring;  // interior latitude rows 1..n_theta-1
  for (int i = 1; i < n_theta; ++i)
    for (int j = 0; j < n_phi; ++j)
      ring.push_back(c.add_vertex(point(-M_PI / 2 + M_PI * i / n_theta, 2 * M_PI * j / n_phi)));
  const int north = c.add_vertex(point(M_PI / 2, 0));
  grid_triangles(
      c, n_theta, n_phi,
      [&](int i, int j) {
        if (i == 0) return south;
        if (i == n_theta) return north;
        return ring[(i - 1) * n_phi + (j % n_phi)];
      },
      parameter_order);
  return c;
}

Component torus_surface(int D, double R, double r, const Eigen::VectorXd& center, std::array<int, 3> axes, int n_u,
                        int n_v, bool outward, std::string name) {
  Component c = make_component(D, 2, std::move(name));
  for (int i = 0; i < n_u; ++i)
    for (int j = 0; j < n_v; ++j) {
      const double u = 2 * M_PI * i / n_u, v = 2 * M_PI * j / n_v;
      Eigen::VectorXd p = center;
      p(axes[0]) += (R + r * std::cos(v)) * std::cos(u);
      p(axes[1]) += (R + r * std::cos(v)) * std::sin(u);
      p(axes[2]) += r * std::sin(v);
      c.add_vertex(p);
    }
  // With u about the axis and v about the tube, d/du x d/dv points outward (at u = v = 0: e_y x e_z = e_x).
  grid_triangles(
      c, n_u, n_v, [&](int i, int j) { return (i % n_u) * n_v + (j % n_v); }, outward);
  return c;
}

Component paper5d_sphere(double R_C, double x5_shift, int n_theta, int n_phi) {
  Eigen::VectorXd centre = Eigen::VectorXd::Zero(5);
  centre(4) = x5_shift;
  return sphere_surface(5, R_C, centre, {0, 1, 2}, n_theta, n_phi, true, "omega");
}

Component paper5d_torus(double r, double R_T, int n_theta, int n_phi) {
  Component c = make_component(5, 2, "S");
  for (int i = 0; i < n_theta; ++i)
    for (int j = 0; j < n_phi; ++j) {
      const double th = 2 * M_PI * i / n_theta, ph = 2 * M_PI * j / n_phi;
      Eigen::VectorXd p(5);
      // docs/design.md §2: the paper's x5 = r sin(phi) is a typo for r sin(phi').
      p << 0, 0, (R_T + r * std::cos(ph)) * std::cos(th) - (R_T + r), (R_T + r * std::cos(ph)) * std::sin(th),
          r * std::sin(ph);
      c.add_vertex(p);
    }
  grid_triangles(
      c, n_theta, n_phi, [&](int i, int j) { return (i % n_theta) * n_phi + (j % n_phi); }, true);
  return c;
}

Component point_cycle(const Eigen::VectorXd& p, std::string name) {
  Component c = make_component(static_cast<int>(p.size()), 0, std::move(name));
  c.add_vertex(p);
  c.add_simplex({0});
  return c;
}

Component parallelepiped_boundary(const Eigen::VectorXd& o, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                  const Eigen::VectorXd& c, std::string name) {
  const auto D = static_cast<int>(o.size());
  if (D < 3 || a.size() != D || b.size() != D || c.size() != D)
    throw InputError("parallelepiped_boundary: four vectors of one dimension >= 3");
  Component solid = make_component(D, 3, name);
  for (int m = 0; m < 8; ++m) {
    Eigen::VectorXd x = o;
    if (m & 1) x += a;
    if (m & 2) x += b;
    if (m & 4) x += c;
    solid.add_vertex(x);
  }
  // The cube [0, 1]^3 as the six tetrahedra 0 -> e_p -> e_p + e_q -> (1, 1, 1), one per order (p, q, r) of the
  // axes, each signed by the order's parity so that all six are oriented alike.
  int order[3] = {0, 1, 2};
  do {
    const int inversions = (order[0] > order[1]) + (order[0] > order[2]) + (order[1] > order[2]);
    const int v1 = 1 << order[0], v2 = v1 | (1 << order[1]);
    solid.add_simplex({0, v1, v2, 7}, inversions % 2 ? -1 : 1);
  } while (std::next_permutation(order, order + 3));
  Component surface = boundary(solid);
  surface.name = std::move(name);
  return surface;
}

}  // namespace hsig::kernel
