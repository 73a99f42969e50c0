// The skeleton task: obstacles (meshes, 2-D maps, grid JSON, moving obstacles) reduced to skeleta that generate
// H_{D-N} of the obstacles, with the report of every check that proves them.  Also the scene of `plan
// --obstacles`: meshes voxelized into a planning grid over a workspace box, with the skeleton in the grid's units.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/errors.hpp"
#include "hsig/kernel/grid.hpp"
#include "hsig/topology/skeleton_checks.hpp"

namespace hsig::tasks {

/// The default bound on the cells of a skeleton's cubical complexes (`--max-skeleton-cells`).
inline constexpr std::size_t kDefaultMaxSkeletonCells = std::size_t{1} << 28;

/// Check options whose cubical computations stay within `max_cells` cells: the complexes themselves (beyond it,
/// kernel::LimitExceeded naming --max-skeleton-cells), the free-space checks and GUDHI's rank check (beyond it,
/// skipped and reported).
topology::CheckOptions bounded_checks(std::size_t max_cells, const std::function<void(const std::string&)>& progress);

/// Runs `compute` (a skeleton computation on the contents of `file`); a kernel::LimitExceeded it throws (a complex
/// beyond --max-skeleton-cells) comes out with the file named in front of its message.
template <class Compute>
auto naming_file(const std::string& file, Compute&& compute) -> decltype(compute()) {
  try {
    return compute();
  } catch (const kernel::LimitExceeded& e) {
    throw kernel::LimitExceeded(file + ": " + e.what());
  }
}

/// What to reduce and how.
struct SkeletonRequest {
  std::vector<std::string> inputs;  ///< mesh files (any format assimp reads), or one map / grid JSON / .time.json
  std::optional<Eigen::AlignedBox3d> workspace;  ///< meshes: the planning box; obstacles touching it close outside
  std::string method = "auto";                   ///< meshes: auto | mcf | exact
  std::optional<double> resolution;  ///< meshes with a workspace: the voxel side (default: longest side / 64)
  std::optional<int> N;              ///< grids: the skeleton is of dimension D - N (default 2)
  std::optional<std::size_t> min_obstacle_cells;     ///< 2-D maps: smaller obstacles carry no class
  std::size_t max_cells = kDefaultMaxSkeletonCells;  ///< bound on the cells of every cubical complex
  std::string json_out;                              ///< the skeleton as a chain file (.json)
  std::string polylines_out;  ///< the skeleton as .ply or .obj polylines (or points), for MeshLab
  std::string report_out;     ///< the report (default: standard output)
  std::function<void(const std::string&)> progress;  ///< optional status lines
};

/// One obstacle (a mesh solid) in the report.
struct ObstacleSkeleton {
  int shells = 0;                               ///< surfaces: outer + cavities
  int h1_rank = 0;                              ///< the sum of the shells' genera
  std::size_t loops = 0;                        ///< skeleton components of this solid
  std::string method;                           ///< "mcf" or "exact"
  std::string fallback;                         ///< why the curve skeleton was not kept
  std::vector<topology::SkeletonCheck> checks;  ///< rank-genus, inside, linking-unimodular
};

/// The skeleton and its report.
struct SkeletonResult {
  std::string kind;        ///< "meshes", "2-D map", "grid JSON", "space-time grid"
  int dimension = 3;       ///< D
  int N = 2;               ///< the skeleton is of dimension D - N
  kernel::Chain skeleton;  ///< world units for meshes, cell units for grids and maps
  std::vector<int> betti;  ///< grids: b_0 .. b_{D-1} of the obstacles (+ shell), by GUDHI (when it ran)
  std::vector<ObstacleSkeleton> obstacles;      ///< meshes: one per solid
  std::vector<topology::SkeletonCheck> checks;  ///< the checks of the whole skeleton (grids, or a workspace)
  std::string source;                           ///< meshes with a workspace: "meshes" (the solids' loops) or "voxels"
  std::size_t mesh_defects_merged = 0;          ///< meshes: vertices welded
  std::size_t mesh_faces_removed = 0;           ///< meshes: degenerate or duplicate triangles removed
  double seconds = 0;                           ///< wall-clock time of the task
  int status = 0;                               ///< 0, or 3 when a check failed and no fallback repaired it
};

/// Runs the request.  Throws OptionError / kernel::InputError for bad input (exit 2).  A failed check is not an
/// exception: the result's status is 3 and its checks say which.
SkeletonResult skeleton(const SkeletonRequest& request);

/// The report as JSON (docs/json-output.md, schema docs/schema/skeleton.schema.json).
nlohmann::json skeleton_json(const SkeletonResult& result);

/// Writes the report, and — when the status is 0 — the skeleton files, together.
void write_skeleton_outputs(const SkeletonRequest& request, const SkeletonResult& result);

/// A planning scene from meshes: the outer voxelization of the solids over the workspace at voxel side
/// `resolution` (a voxel is occupied when it meets a solid), and a checked skeleton in the grid's cell units —
/// the solids' loops when they pass the grid's checks, else the voxels' own generators (obstacles touching the
/// workspace close through the outside).
struct MeshScene {
  kernel::GridND grid;                          ///< the planning grid (occupied: meets a solid)
  Eigen::Vector3d origin;                       ///< world position of voxel (0, 0, 0)'s lower corner
  double resolution = 1;                        ///< the voxel side in world units
  kernel::Chain skeleton;                       ///< cell units
  std::string source;                           ///< "meshes" or "voxels"
  std::vector<topology::SkeletonCheck> checks;  ///< the grid checks the skeleton passed
};
MeshScene mesh_scene(const std::vector<std::string>& files, const Eigen::AlignedBox3d& workspace, double resolution,
                     const std::string& method, const std::function<void(const std::string&)>& progress,
                     std::size_t max_cells = kDefaultMaxSkeletonCells);

}  // namespace hsig::tasks
