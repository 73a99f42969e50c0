// Obstacle models from mesh files: read with assimp (OBJ, STL ascii and binary, PLY, OFF, glTF/GLB, and the other
// formats assimp reads; node transforms applied), in a sandboxed child process so that a malformed file cannot
// crash or hang the caller; then made into solids by the kernel (hsig/kernel/obstacle_model.hpp).  Mesh files
// out: OFF, OBJ, PLY and STL.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "hsig/kernel/mesh.hpp"
#include "hsig/kernel/obstacle_model.hpp"

namespace hsig::io {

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

/// Reads, repairs and splits the files into solids (kernel::add_soup per file).  Throws kernel::InputError naming the
/// file when a model is unusable (kernel::MeshDefects::usable), with the defect counts.
kernel::ObstacleModel read_obstacle_model(const std::vector<std::string>& paths, const MeshReadOptions& options = {});

/// The contents of a mesh file in the format of `path`'s extension: .off, .obj, .ply, .stl; `binary` writes
/// binary PLY (little endian) and binary STL.  Throws kernel::InputError for another extension.
std::string mesh_file_text(const kernel::TriangleMesh& mesh, const std::string& path, bool binary = false);

}  // namespace hsig::io
