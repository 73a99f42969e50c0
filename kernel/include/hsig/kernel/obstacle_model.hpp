// Obstacle models: solids bounded by closed triangle meshes, as plain values, and how a triangle soup becomes one —
// welded, repaired and oriented in CGAL (the polygon-soup path), split into connected closed surfaces and nested
// into solids (an outer surface with its cavities), every defect counted.  io reads the soups from mesh files
// (hsig/io/mesh.hpp); topology reduces the solids to skeleta.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "hsig/kernel/mesh.hpp"

namespace hsig::kernel {

/// What reading and repairing found.  Open, non-manifold or self-intersecting models are refused (they bound no
/// solid); the counts say why.
struct MeshDefects {
  std::size_t vertices_read = 0;          ///< vertices in the files (after assimp's own merging)
  std::size_t faces_read = 0;             ///< triangles in the files
  std::size_t other_primitives = 0;       ///< points and lines, which bound nothing: dropped
  std::size_t merged_vertices = 0;        ///< vertices welded into others (duplicates up to 1e-9 of the size)
  std::size_t removed_faces = 0;          ///< degenerate or duplicate triangles removed by the repair
  std::size_t border_edges = 0;           ///< edges of one triangle only: the model is open
  std::size_t non_manifold_edges = 0;     ///< edges of three or more triangles
  std::size_t non_manifold_vertices = 0;  ///< vertices whose triangles do not form one fan
  std::size_t self_intersections = 0;     ///< pairs of triangles that intersect (not along a shared edge)
  bool orientable = true;                 ///< the triangles can be oriented consistently
  /// True when nothing above stops the model from bounding solids.
  bool usable() const;
  /// The defects as words ("96 border edges (open)"), for messages.
  std::string summary() const;
};

/// One closed connected surface of a solid.
struct Shell {
  TriangleMesh mesh;          ///< oriented with normals out of the material
  int genus = 0;              ///< from its Euler characteristic: V - E + F = 2 - 2 genus
  bool cavity = false;        ///< a surface inside another (its normals point into the hole)
  double volume = 0;          ///< signed volume enclosed (negative for a cavity)
};

/// A solid: an outer surface and the cavities directly inside it.  rank H_1(solid) = the sum of its shells' genera.
struct Solid {
  std::vector<Shell> shells;  ///< shells[0] is the outer surface
  /// The sum of the genera of all its shells: rank H_1 of the solid.
  int h1_rank() const;
};

/// An obstacle model: the solids of one or more mesh files.
struct ObstacleModel {
  std::vector<std::string> sources;  ///< the files
  std::vector<Solid> solids;         ///< in file order, then by size
  MeshDefects defects;               ///< summed over the files
  Eigen::AlignedBox3d bounds;        ///< of all solids
};

/// Options of the repair.
struct MeshRepairOptions {
  bool check_self_intersections = true;  ///< costs an AABB tree per soup
};

/// Repairs `soup` (named `name` in messages; `other_primitives` points and lines it held, counted as dropped),
/// splits it into solids and adds them to `model`, its defects summed in and its bounds extended.  Throws
/// InputError naming `name` when the soup bounds no solid (MeshDefects::usable), with the defect counts.
void add_soup(ObstacleModel& model, const std::string& name, const TriangleMesh& soup, std::size_t other_primitives,
              const MeshRepairOptions& options = {});

/// The model of one triangle soup (`name` stands for its file in messages): checked (finite coordinates, indices
/// in range), welded, repaired, oriented, split into solids.
ObstacleModel obstacle_model_of(const TriangleMesh& soup, const std::string& name = "mesh",
                                const MeshRepairOptions& options = {});

}  // namespace hsig::kernel
