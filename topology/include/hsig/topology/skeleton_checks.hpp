// Checks that prove a skeleton right for a voxel scene (paper section 2, Corollary 2; docs/design.md §3): its cycles
// lie inside the obstacles, their number is the rank of H_{D-N}(obstacles + shell) computed independently (voxel
// components and the Euler characteristic where that suffices, GUDHI, and by Alexander duality b_{N-1} of the
// free space), and their linking matrix against generators of the free
// space's H_{N-1} is unimodular — so their linking numbers are a complete invariant over the integers.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"
#include "hsig/topology/cubical_homology.hpp"

namespace hsig::topology {

/// The outcome of one check.
struct SkeletonCheck {
  std::string name;      ///< "inside", "rank-euler", "rank-gudhi", "rank-duality", "linking-unimodular"
  bool passed = false;   ///< meaningful when not skipped
  bool skipped = false;  ///< not run (e.g. too large); `detail` says why
  std::string detail;    ///< the evidence, in words
};

/// All checks of one skeleton, and the free-space test cycles they used.
struct SkeletonReport {
  std::vector<SkeletonCheck> checks;  ///< in the order they ran
  std::size_t expected_rank = 0;      ///< rank H_{D-N}(obstacles + shell): elementary formula, else GUDHI
  std::vector<int> betti;             ///< b_0 .. b_{D-1}(obstacles + shell) by GUDHI, when it ran
  std::size_t free_rank = 0;          ///< b_{N-1} of the free space (the test cycles)
  Eigen::MatrixXd linking;            ///< test cycles (rows) x skeleton components (columns), exact integers
  /// True when every check that ran passed.
  bool passed() const;
  /// The names and details of the failed checks, for a message.
  std::string failures() const;
};

/// Options of check_grid_skeleton().
struct CheckOptions {
  bool shell = true;  ///< obstacles touching the grid's boundary close through the outside
  int N = 0;          ///< the skeleton is of dimension D - N; 0: from its simplices (an empty skeleton: N = 2)
  std::size_t max_free_cells = std::size_t{1} << 26;  ///< above this the free-space checks are skipped (reported)
  /// Above this many cells of GUDHI's bitmap complex ((2 n + 1) per axis) rank-gudhi is skipped (reported): GUDHI
  /// takes ~1 us per cell (2 s on a 64^3 grid), where the other checks take a tenth of that.
  std::size_t max_gudhi_cells = std::size_t{1} << 23;
  CubicalOptions cubical;  ///< bounds of the cubical computations
};

/// Runs every check of `skeleton` ((D-N)-cycles in cell units, one component per generator) against `grid`,
/// N = D - k where k is the skeleton's simplex dimension.  Never throws for a wrong skeleton: the report says what
/// failed.  Throws kernel::InputError when the skeleton is not a chain of cycles in R^D.
SkeletonReport check_grid_skeleton(const kernel::GridND& grid, const kernel::Chain& skeleton,
                                   const CheckOptions& options = {});

/// The exact linking numbers of every test cycle (rows) with every skeleton component (columns).
Eigen::MatrixXd linking_numbers(const std::vector<kernel::Component>& tests, const kernel::Chain& skeleton);

/// |det| of an integer matrix (Bareiss fraction-free elimination, exact for entries below 2^20 and sizes below 64):
/// 1 means unimodular.  Returns 0 for a singular or non-square matrix.
long long integer_determinant(const Eigen::MatrixXd& m);

}  // namespace hsig::topology
