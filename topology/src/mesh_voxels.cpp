// Voxelizations of mesh solids and inside tests, with CGAL's exact predicates and its AABB tree (inside
// Side_of_triangle_mesh), in one translation unit.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>

#include "hsig/topology/mesh_skeleton.hpp"

namespace hsig::topology {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

// All shells of the model as one closed mesh (cavities reversed already): ray parity tells inside the material.
Mesh model_mesh(const kernel::ObstacleModel& model) {
  Mesh mesh;
  for (const auto& solid : model.solids)
    for (const auto& shell : solid.shells) {
      std::vector<Mesh::Vertex_index> vs;
      for (Eigen::Index v = 0; v < shell.mesh.vertices.cols(); ++v)
        vs.push_back(mesh.add_vertex(
            K::Point_3(shell.mesh.vertices(0, v), shell.mesh.vertices(1, v), shell.mesh.vertices(2, v))));
      for (const auto& f : shell.mesh.faces) mesh.add_face(vs[f[0]], vs[f[1]], vs[f[2]]);
    }
  return mesh;
}

}  // namespace

std::vector<bool> inside_solids(const kernel::ObstacleModel& model, const std::vector<Eigen::Vector3d>& points) {
  const Mesh mesh = model_mesh(model);
  const CGAL::Side_of_triangle_mesh<Mesh, K> side(mesh);
  std::vector<bool> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(side(K::Point_3(p.x(), p.y(), p.z())) == CGAL::ON_BOUNDED_SIDE);
  return out;
}

Voxelization voxelize(const kernel::ObstacleModel& model, const Eigen::AlignedBox3d& box, double size, VoxelRule rule) {
  if (!(size > 0) || !std::isfinite(size)) throw kernel::InputError("voxelize: the voxel size must be positive");
  Voxelization vx;
  vx.origin = box.min();
  vx.size = size;
  std::vector<long long> shape(3);
  for (int d = 0; d < 3; ++d) {
    const double cells = std::ceil((box.max()(d) - box.min()(d)) / size - 1e-9);
    if (!(cells >= 1) || cells > 1e9) throw kernel::LimitExceeded("voxelize: the box is empty or too large");
    shape[d] = static_cast<long long>(cells);
  }
  const std::size_t n = kernel::checked_cell_count(shape, "voxelization");
  vx.grid.shape = {static_cast<int>(shape[0]), static_cast<int>(shape[1]), static_cast<int>(shape[2])};
  vx.grid.occupied.assign(n, 0);
  const Mesh mesh = model_mesh(model);
  const CGAL::Side_of_triangle_mesh<Mesh, K> side(mesh);
  // The voxels each triangle meets: the cubes of its bounding box, each tested exactly.  Cost in proportion to the
  // surface, not the volume.
  std::vector<std::uint8_t> meets(n, 0);
  const auto& nx = vx.grid.shape;
  for (auto f : mesh.faces()) {
    std::array<K::Point_3, 3> p;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) p[k++] = mesh.point(v);
    const K::Triangle_3 tri(p[0], p[1], p[2]);
    const CGAL::Bbox_3 bb = tri.bbox();
    int lo[3], hi[3];
    const double blo[3] = {bb.xmin(), bb.ymin(), bb.zmin()}, bhi[3] = {bb.xmax(), bb.ymax(), bb.zmax()};
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::max(0, static_cast<int>(std::floor((blo[d] - vx.origin(d)) / size)) - 1);
      hi[d] = std::min(nx[d] - 1, static_cast<int>(std::floor((bhi[d] - vx.origin(d)) / size)) + 1);
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const std::size_t i = vx.grid.index({x, y, z});
          if (meets[i]) continue;
          const Eigen::Vector3d a = vx.origin + size * Eigen::Vector3d(x, y, z),
                                b = a + Eigen::Vector3d::Constant(size);
          if (CGAL::do_intersect(tri,
                                 K::Iso_cuboid_3(K::Point_3(a.x(), a.y(), a.z()), K::Point_3(b.x(), b.y(), b.z()))))
            meets[i] = 1;
        }
  }
  // Along each row the inside status of voxels that meet no triangle is constant between voxels that do: one point
  // test per run instead of one per voxel.
  for (int z = 0; z < nx[2]; ++z)
    for (int y = 0; y < nx[1]; ++y) {
      int status = -1;  // unknown, 0 outside, 1 inside
      for (int x = 0; x < nx[0]; ++x) {
        const std::size_t i = vx.grid.index({x, y, z});
        bool occ;
        if (meets[i]) {
          occ = rule == VoxelRule::Outer;
          status = -1;
        } else {
          if (status < 0) {
            const Eigen::Vector3d c = vx.origin + size * (Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5));
            status = side(K::Point_3(c.x(), c.y(), c.z())) == CGAL::ON_BOUNDED_SIDE ? 1 : 0;
          }
          occ = status == 1;
        }
        vx.grid.occupied[i] = occ;
      }
    }
  return vx;
}

}  // namespace hsig::topology
