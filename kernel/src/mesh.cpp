#include "hsig/kernel/mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <set>
#include <utility>

namespace hsig::kernel {

void append(TriangleMesh& a, const TriangleMesh& b) {
  const auto base = static_cast<std::uint32_t>(a.vertices.cols());
  a.vertices.conservativeResize(3, a.vertices.cols() + b.vertices.cols());
  a.vertices.rightCols(b.vertices.cols()) = b.vertices;
  for (const auto& f : b.faces) a.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
}

TriangleMesh tube_mesh(const Component& loop, double r, int m) {
  if (loop.dimension() != 3 || loop.simplex_order != 2 || !is_closed(loop))
    throw InputError("tube_mesh: the curve must be a closed 1-chain in R^3");
  if (!(r > 0) || m < 3) throw InputError("tube_mesh: the radius must be positive and m >= 3");
  // The polygon's vertices in order: follow the segments from the first.
  const std::size_t n = loop.simplex_count();
  std::vector<int> next(static_cast<std::size_t>(loop.vertices.cols()), -1);
  for (std::size_t s = 0; s < n; ++s) next[loop.simplex(s)[0]] = loop.simplex(s)[1];
  std::vector<Eigen::Vector3d> p;
  int v = loop.simplex(0)[0];
  for (std::size_t i = 0; i < n; ++i) {
    p.push_back(loop.vertices.col(v));
    v = next[v];
    if (v < 0) throw InputError("tube_mesh: the curve is not one loop");
  }
  if (v != loop.simplex(0)[0]) throw InputError("tube_mesh: the curve is not one loop");
  // Tangents at the vertices, and frames transported along the loop by parallel transport (the closing twist
  // spread evenly).
  std::vector<Eigen::Vector3d> t(n), u(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = (p[(i + 1) % n] - p[(i + n - 1) % n]).normalized();
  Eigen::Vector3d a = t[0].unitOrthogonal();
  u[0] = a;
  for (std::size_t i = 1; i <= n; ++i) {
    const Eigen::Vector3d& t0 = t[i - 1];
    const Eigen::Vector3d& t1 = t[i % n];
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(t0, t1);
    a = (q * a).normalized();
    a = (a - a.dot(t1) * t1).normalized();
    if (i < n) u[i] = a;
  }
  // Closing twist: the angle between the transported frame and the start, spread over the loop.
  const double twist = std::atan2(t[0].dot(u[0].cross(a)), u[0].dot(a));
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(n * m));
  for (std::size_t i = 0; i < n; ++i) {
    const double correction = -twist * static_cast<double>(i) / static_cast<double>(n);
    const Eigen::Vector3d ui = Eigen::AngleAxisd(correction, t[i]) * u[i];
    const Eigen::Vector3d wi = t[i].cross(ui);
    for (int j = 0; j < m; ++j) {
      const double phi = 2 * M_PI * j / m;
      mesh.vertices.col(static_cast<Eigen::Index>(i * m + j)) = p[i] + r * (std::cos(phi) * ui + std::sin(phi) * wi);
    }
  }
  auto id = [&](std::size_t i, int j) { return static_cast<std::uint32_t>((i % n) * m + ((j % m + m) % m)); };
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      // The cross-section turns counter-clockwise about t, so (i, j) (i+1, j) (i+1, j+1) would face inwards: the
      // reverse order faces out.
      mesh.faces.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
      mesh.faces.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
    }
  return mesh;
}

TriangleMesh sphere_mesh(const Eigen::Vector3d& c, double radius, int nt, int np) {
  if (!(radius > 0) || nt < 2 || np < 3) throw InputError("sphere_mesh: bad parameters");
  TriangleMesh mesh;
  std::vector<Eigen::Vector3d> pts{c + Eigen::Vector3d(0, 0, radius)};
  for (int i = 1; i < nt; ++i)
    for (int j = 0; j < np; ++j) {
      const double th = M_PI * i / nt, ph = 2 * M_PI * j / np;
      pts.push_back(c +
                    radius * Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  pts.push_back(c - Eigen::Vector3d(0, 0, radius));
  mesh.vertices.resize(3, static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) mesh.vertices.col(static_cast<Eigen::Index>(i)) = pts[i];
  auto ring = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * np + ((j % np) + np) % np); };
  const auto south = static_cast<std::uint32_t>(pts.size() - 1);
  for (int j = 0; j < np; ++j) {
    mesh.faces.push_back({0, ring(1, j), ring(1, j + 1)});
    mesh.faces.push_back({south, ring(nt - 1, j + 1), ring(nt - 1, j)});
  }
  for (int i = 1; i + 1 < nt; ++i)
    for (int j = 0; j < np; ++j) {
      mesh.faces.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      mesh.faces.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  return mesh;
}

TriangleMesh voxel_boundary_mesh(const GridND& g, double size, const Eigen::Vector3d& origin) {
  if (g.dims() != 3) throw InputError("voxel_boundary_mesh: the grid must be 3-D");
  TriangleMesh mesh;
  std::map<std::array<int, 3>, std::uint32_t> ids;
  std::vector<Eigen::Vector3d> pts;
  auto vertex = [&](std::array<int, 3> c) {
    auto [it, fresh] = ids.emplace(c, static_cast<std::uint32_t>(pts.size()));
    if (fresh) pts.push_back(origin + size * Eigen::Vector3d(c[0], c[1], c[2]));
    return it->second;
  };
  auto occ = [&](int x, int y, int z) {
    return x >= 0 && y >= 0 && z >= 0 && x < g.shape[0] && y < g.shape[1] && z < g.shape[2] &&
           g.occupied[g.index({x, y, z})];
  };
  for (int z = 0; z < g.shape[2]; ++z)
    for (int y = 0; y < g.shape[1]; ++y)
      for (int x = 0; x < g.shape[0]; ++x) {
        if (!occ(x, y, z)) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side < 2; ++side) {
            std::array<int, 3> n{x, y, z};
            n[axis] += side ? 1 : -1;
            if (occ(n[0], n[1], n[2])) continue;
            // The face at coordinate c[axis] = x_axis + side, spanned by the two other axes (b, c) in cyclic order,
            // counter-clockwise seen from outside (along +axis for side 1, -axis for side 0).
            const int b = (axis + 1) % 3, c = (axis + 2) % 3;
            std::array<int, 3> base{x, y, z};
            base[axis] += side;
            auto corner = [&](int db, int dc) {
              std::array<int, 3> q = base;
              q[b] += db;
              q[c] += dc;
              return vertex(q);
            };
            const std::uint32_t v00 = corner(0, 0), v10 = corner(1, 0), v11 = corner(1, 1), v01 = corner(0, 1);
            if (side) {
              mesh.faces.push_back({v00, v10, v11});
              mesh.faces.push_back({v00, v11, v01});
            } else {
              mesh.faces.push_back({v00, v11, v10});
              mesh.faces.push_back({v00, v01, v11});
            }
          }
      }
  mesh.vertices.resize(3, static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) mesh.vertices.col(static_cast<Eigen::Index>(i)) = pts[i];
  return mesh;
}

long long euler_characteristic(const TriangleMesh& mesh) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& f : mesh.faces)
    for (int i = 0; i < 3; ++i) {
      const auto a = f[i], b = f[(i + 1) % 3];
      edges.emplace(std::min(a, b), std::max(a, b));
    }
  return static_cast<long long>(mesh.vertex_count()) - static_cast<long long>(edges.size()) +
         static_cast<long long>(mesh.faces.size());
}

}  // namespace hsig::kernel
