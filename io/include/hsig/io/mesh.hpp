// Obstacle models from mesh files: read with assimp (OBJ, STL ascii and binary, PLY, OFF, glTF/GLB, and the other
// formats assimp reads; node transforms applied), in a sandboxed child process so that a malformed file cannot
// crash or hang the caller; then welded, repaired and oriented in CGAL (the polygon-soup path), split into
// connected closed surfaces, nested into solids (an outer surface with its cavities), with every defect counted.
// Mesh files out: OFF, OBJ, PLY and STL.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "hsig/kernel/mesh.hpp"

namespace hsig::io {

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
  kernel::TriangleMesh mesh;  ///< oriented with normals out of the material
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

/// Options of read_obstacle_model().
struct MeshReadOptions {
  bool check_self_intersections = true;  ///< costs an AABB tree per file
  /// For assimp, per file: the child process is killed after 10 s plus 1 s per 4 MiB of the file (assimp reads tens
  /// of MiB a second; a small malformed file that keeps it busy ends soon), and at most after this.
  double time_limit_seconds = 60;
  std::size_t memory_limit_bytes = std::size_t{4} << 30;  ///< for assimp, per file
};

/// The triangles of a mesh file as assimp reads them (node transforms applied), without repair: vertices and
/// faces, and the number of non-triangle primitives dropped.  Throws kernel::InputError naming the file and the
/// reason (unreadable, no triangles, a non-finite coordinate, the reader crashed or ran out of time or memory).
kernel::TriangleMesh read_triangle_soup(const std::string& path, std::size_t* other_primitives = nullptr,
                                        const MeshReadOptions& options = {});

/// Reads, repairs and splits the files into solids.  Throws kernel::InputError naming the file when a model is
/// unusable (MeshDefects::usable), with the defect counts.
ObstacleModel read_obstacle_model(const std::vector<std::string>& paths, const MeshReadOptions& options = {});

/// The same for a triangle soup already in memory (`name` stands for the file in messages): checked (finite
/// coordinates, indices in range), welded, repaired, oriented, split into solids.
ObstacleModel obstacle_model_of(const kernel::TriangleMesh& soup, const std::string& name = "mesh",
                                const MeshReadOptions& options = {});

/// The contents of a mesh file in the format of `path`'s extension: .off, .obj, .ply, .stl; `binary` writes
/// binary PLY (little endian) and binary STL.  Throws kernel::InputError for another extension.
std::string mesh_file_text(const kernel::TriangleMesh& mesh, const std::string& path, bool binary = false);

}  // namespace hsig::io
