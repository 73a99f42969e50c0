// Skeleta of voxel obstacles in any dimension (paper section 2, Corollary 2): generators of H_{D-N} of the closed
// obstacle voxels together with a shell around the workspace, as integer (D-N)-cycles in cell units — loops around
// the holes of 3-D obstacles, the swept surfaces of moving rings in X-Y-Z-T, one point per obstacle when N = D —
// with the checks of skeleton_checks.hpp.
#pragma once

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"
#include "hsig/topology/skeleton_checks.hpp"

namespace hsig::topology {

/// What grid_skeleton() extracts.
struct GridSkeletonOptions {
  int N = 2;            ///< the skeleton is of dimension D - N (N = 2: paths are 1-chains; N = D: points)
  bool check = true;    ///< run check_grid_skeleton() on the result
  CheckOptions checks;  ///< the shell (on by default) and the checks' bounds
};

/// A skeleton with the report of its checks.
struct GridSkeleton {
  kernel::Chain skeleton;  ///< one component per generator, named "generator<i>"
  SkeletonReport report;   ///< empty when options.check is false
};

/// The skeleton of the obstacles of `grid` (2 <= N <= D).  With N = D, one point per obstacle component that does
/// not touch the shell (at the centre of its first voxel).  Throws kernel::InputError for N out of range,
/// kernel::LimitExceeded past the cubical bounds.
GridSkeleton grid_skeleton(const kernel::GridND& grid, const GridSkeletonOptions& options = {});

}  // namespace hsig::topology
