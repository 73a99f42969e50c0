// Triangle meshes as plain values (obstacle surfaces), and generators of closed meshes for tests and examples: a
// tube around a closed polyline (a solid torus around a circle, a knotted tube around a torus knot), a sphere, and
// the boundary surface of a union of voxels (slabs with holes of any genus, frames, pillars).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"

namespace hsig::kernel {

/// A triangle mesh: vertices in R^3 and triangles by vertex index (counter-clockwise seen from outside when the
/// mesh bounds a solid).
struct TriangleMesh {
  Eigen::Matrix3Xd vertices;                        ///< 3 x n
  std::vector<std::array<std::uint32_t, 3>> faces;  ///< vertex indices
  /// Number of vertices.
  std::size_t vertex_count() const { return static_cast<std::size_t>(vertices.cols()); }
};

/// Appends b to a (vertex indices of b shifted).
void append(TriangleMesh& a, const TriangleMesh& b);

/// The closed tube of radius r around a closed polyline (a 1-cycle component in R^3 of n segments), with m
/// vertices per cross-section (rotation-minimising frames, so the tube does not twist); outward oriented.  Throws
/// InputError when the polyline is not one closed loop.
TriangleMesh tube_mesh(const Component& loop, double r, int m);

/// A latitude–longitude sphere (poles shared), outward oriented.
TriangleMesh sphere_mesh(const Eigen::Vector3d& centre, double radius, int n_theta, int n_phi);

/// The boundary of the union of the occupied voxels of a 3-D grid (voxel i spans [i, i + 1) in cell units, scaled
/// by `size` and shifted by `origin`), each face split into two triangles, outward oriented.  The union must be a
/// 3-manifold with boundary (no two voxels meeting only along an edge or a corner).
TriangleMesh voxel_boundary_mesh(const GridND& grid, double size = 1.0,
                                 const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

/// Euler characteristic V - E + F of a mesh (edges counted once per unordered vertex pair).
long long euler_characteristic(const TriangleMesh& mesh);

}  // namespace hsig::kernel
