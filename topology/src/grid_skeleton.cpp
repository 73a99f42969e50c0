#include "hsig/topology/grid_skeleton.hpp"

#include <cmath>

namespace hsig::topology {

GridSkeleton grid_skeleton(const kernel::GridND& grid, const GridSkeletonOptions& opt) {
  const int D = grid.dims();
  if (opt.N < 2 || opt.N > D)
    throw kernel::InputError("grid_skeleton: N must lie in 2 .. D (D = " + std::to_string(D) + ")");
  const int degree = D - opt.N;
  const VoxelComplex which = opt.checks.shell ? VoxelComplex::ObstaclesWithShell : VoxelComplex::Obstacles;
  HomologyGenerators h = voxel_homology(grid, which, degree, opt.checks.cubical);
  GridSkeleton out;
  out.skeleton.dimension = D;
  for (std::size_t i = 0; i < h.cycles.size(); ++i) {
    if (degree == 0) {
      if (h.contains_shell[i]) continue;  // the outside carries no class
      // The component's essential vertex is a voxel corner; its skeleton point is the centre of a voxel of the
      // component touching that corner (the corner itself lies on the free cells' closure too).
      const Eigen::VectorXd corner = h.cycles[i].vertices.col(0);
      Eigen::VectorXd centre = corner;
      bool found = false;
      std::vector<int> v(D);
      for (unsigned m = 0; m < (1u << D) && !found; ++m) {
        for (int d = 0; d < D; ++d) v[d] = static_cast<int>(std::lround(corner(d))) - static_cast<int>((m >> d) & 1);
        if (grid.inside(v) && grid.occupied[grid.index(v)]) {
          for (int d = 0; d < D; ++d) centre(d) = v[d] + 0.5;
          found = true;
        }
      }
      if (!found) throw kernel::CheckFailed("grid_skeleton: a component's vertex touches no occupied voxel");
      kernel::Component p = kernel::make_component(D, 0, "generator" + std::to_string(out.skeleton.components.size()));
      p.add_vertex(centre);
      p.add_simplex({0});
      out.skeleton.components.push_back(std::move(p));
      continue;
    }
    h.cycles[i].name = "generator" + std::to_string(out.skeleton.components.size());
    out.skeleton.components.push_back(std::move(h.cycles[i]));
  }
  if (opt.check) {
    CheckOptions co = opt.checks;
    co.N = opt.N;  // the skeleton may be empty: say what it is of
    out.report = check_grid_skeleton(grid, out.skeleton, co);
  }
  return out;
}

}  // namespace hsig::topology
