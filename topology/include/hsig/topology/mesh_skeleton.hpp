// Skeleta of mesh obstacles in R^3 (paper section 2, Corollary 2; docs/design.md §3): loops inside each solid that
// generate its H_1.  Two routes: CGAL's mean-curvature-flow curve skeleton of the outer surface with the
// fundamental cycles of its graph (smooth, but wrong for shells and not always inside), and the exact route
// — the cubical H_1 generators of an inner voxelization of the solid, refined until the voxels have the solid's
// topology.  Every solid's loops are checked (their number against the sum of its surfaces' genera, inside the
// solid, a unimodular linking matrix against loops in the free space around it).  By default the exact route
// comes first (it is also the faster beyond a few thousand faces), the curve skeleton where its checks fail.
// Also the voxelizations themselves.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "hsig/kernel/obstacle_model.hpp"
#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"
#include "hsig/topology/skeleton_checks.hpp"

namespace hsig::topology {

/// A voxel grid over a box of the world: voxel (i, j, k) is the cube origin + size * [i, i+1) x [j, j+1) x [k, k+1).
struct Voxelization {
  kernel::GridND grid;     ///< 3-D
  Eigen::Vector3d origin;  ///< world position of voxel (0, 0, 0)'s lower corner
  double size = 1;         ///< voxel side, world units
};

/// Which voxels of a solid count as occupied.
enum class VoxelRule {
  Outer,  ///< its closed cube meets the solid (conservative: a planner that avoids them never touches the solid)
  Inner   ///< its closed cube lies inside the solid (then skeleton loops on its edges lie inside too)
};

/// The voxelization of the model's solids over `box` at voxel side `size`.  Throws kernel::LimitExceeded past
/// kernel::kMaxGridCells voxels.
Voxelization voxelize(const kernel::ObstacleModel& model, const Eigen::AlignedBox3d& box, double size, VoxelRule rule);

/// How mesh_skeleton() works.
enum class MeshSkeletonMethod {
  Auto,  ///< the exact route, the mean-curvature flow where its checks fail (features thinner than the voxels)
  Mcf,   ///< mean-curvature flow only (a failed check is reported, exit status 3 on the command line)
  Exact  ///< the exact route only
};

/// Options of mesh_skeleton().
struct MeshSkeletonOptions {
  MeshSkeletonMethod method = MeshSkeletonMethod::Auto;  ///< the route
  int voxels_across = 48;  ///< the exact route's first voxel size: the solid's longest side / this
  int refinements = 2;     ///< halvings of the voxel size while the voxels' topology differs from the solid's
  std::function<void(const std::string&)> progress;  ///< optional status lines
  CubicalOptions cubical;  ///< bounds of the cubical computations (the exact route's and the checks' voxel complexes)
};

/// What happened to one solid.
struct SolidSkeleton {
  int h1_rank = 0;                    ///< the sum of its shells' genera (from their Euler characteristics)
  int shells = 0;                     ///< its surfaces (outer + cavities)
  std::size_t loops = 0;              ///< skeleton components produced for it
  std::string method;                 ///< "mcf" or "exact"
  std::string fallback;               ///< why the curve skeleton was not kept (empty if it was, or not tried)
  std::vector<SkeletonCheck> checks;  ///< the checks of the kept loops
  double voxel_size = 0;              ///< the exact route's (and the checks') voxel side
};

/// The skeleton of a model: loops in world units, one component per generator, and a report per solid.
struct MeshSkeleton {
  kernel::Chain skeleton;             ///< 1-cycles in R^3, named "solid<i>.loop<j>"
  std::vector<SolidSkeleton> solids;  ///< one report per solid of the model
  /// True when every solid's checks passed.
  bool passed() const;
};

/// The skeleton of every solid of the model.
MeshSkeleton mesh_skeleton(const kernel::ObstacleModel& model, const MeshSkeletonOptions& options = {});

/// The curve-skeleton loops of one closed surface by CGAL's mean-curvature flow (the fundamental cycles of the
/// skeleton graph), as polylines.  Throws kernel::InputError when the surface is not one closed triangle mesh.
std::vector<kernel::Component> mcf_loops(const kernel::TriangleMesh& surface);

/// Which of `points` lie strictly inside the model's solids (inside an outer surface and outside its cavities).
std::vector<bool> inside_solids(const kernel::ObstacleModel& model, const std::vector<Eigen::Vector3d>& points);

}  // namespace hsig::topology
