// Homology generators of voxel sets as integer cycles: the cubical complex of the closed obstacle voxels (with an
// optional shell of voxels around the grid, so that obstacles touching the workspace's boundary close through the
// outside, docs/design.md §3), or the complex of the free voxels' centres (the open free space).  Shrunk by elementary
// collapses (the same homology, a fraction of the cells), then paired by PHAT's boundary-matrix reduction;
// representatives as fundamental cycles of the pairing's spanning forest (degree 1) or by an integer reduction that
// tracks its column operations (degree >= 2).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"

namespace hsig::topology {

/// Which complex of a voxel grid (cell units: voxel i spans [i, i + 1) on each axis).
enum class VoxelComplex {
  Obstacles,           ///< all faces of the occupied voxels: the closed union of obstacle cubes
  ObstaclesWithShell,  ///< the same with a layer of occupied voxels around the grid (index -1 and n on each axis)
  FreeSpace,           ///< cubes between free voxel centres (a k-cube where all 2^k voxels are free): the open free set
              ///< inside the grid, the complement of the obstacles with the shell (S^D minus them, up to a ball)
  FreeSpaceUnbounded  ///< the same with a layer of free voxels around the grid: R^D minus the obstacles alone
};

/// Bounds of a computation.
struct CubicalOptions {
  /// Bound on the cells of the cubical subdivision of the (padded) grid that the complex is built in (every
  /// dimension; one byte each is enumerated): beyond it kernel::LimitExceeded, before anything that size is allocated.
  std::size_t max_cells = std::size_t{1} << 28;
  std::string bound_name = "max_cells";              ///< how the LimitExceeded message names the bound (e.g. an option)
  std::function<void(const std::string&)> progress;  ///< optional status lines
};

/// A basis of H_degree of a voxel complex, as integer cycles.
struct HomologyGenerators {
  int degree = 0;  ///< the k of H_k
  /// One cycle per generator, in R^D (cell units): cube faces split into oriented simplices (Kuhn's
  /// triangulation), coefficient +-1.  Degree 0: one point per connected component.
  std::vector<kernel::Component> cycles;
  /// Degree 0 with a shell: which component contains the shell (it carries no class).
  std::vector<bool> contains_shell;
  std::size_t complex_cells = 0;           ///< cells of the complex, every dimension
  std::size_t cells = 0;                   ///< cells left after the collapses, dimensions <= degree + 1 (those reduced)
  std::size_t cells_by_dimension[9] = {};  ///< of those, by dimension
};

/// H_degree of the chosen complex of `grid`, 0 <= degree < D.  A basis over Z/2 (PHAT) lifted to integer cycles;
/// a pivot that is not +-1 in the integer reduction (torsion) throws kernel::CheckFailed, and a complex larger than
/// options.max_cells kernel::LimitExceeded.
HomologyGenerators voxel_homology(const kernel::GridND& grid, VoxelComplex complex, int degree,
                                  const CubicalOptions& options = {});

/// The Betti numbers b_0 .. b_{D-1} of the obstacles (with the shell when asked) by GUDHI's bitmap cubical complex:
/// an implementation independent of voxel_homology, for the checks.
std::vector<int> gudhi_betti_numbers(const kernel::GridND& grid, bool shell);

}  // namespace hsig::topology
