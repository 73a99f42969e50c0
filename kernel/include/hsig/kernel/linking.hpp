// Linking matrices of many closed loops in R^3 (yarn models, knots): exact integers by shadow crossings with
// box-tree culling, the direct closed-form double sum, and a Barnes–Hut far-field path with an error estimate per
// entry and refinement to a tolerance.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"

namespace hsig::kernel {

/// A pair of linked loops: a < b and Lk(a, b) != 0.
struct LinkedPair {
  std::uint32_t a = 0;  ///< the lower loop index
  std::uint32_t b = 0;  ///< the higher one
  std::int64_t lk = 0;  ///< their linking number (never 0)
};

/// A linking matrix and the work that produced it.
struct LinkingResult {
  /// L x L, symmetric, zero diagonal: entry (a, b) is Lk(loop a, loop b).  Empty (0 x 0) for a sparse exact result.
  Eigen::MatrixXd matrix;
  /// Exact: the linked pairs in increasing (a, b) — the whole result of a sparse count, beside the matrix
  /// otherwise (empty for the other methods).
  std::vector<LinkedPair> linked;
  Eigen::MatrixXd error_estimate;   ///< Barnes–Hut: per entry, the estimated |entry - exact| (empty otherwise)
  double max_error_estimate = 0.0;  ///< Barnes–Hut: the largest entry of error_estimate
  std::size_t near_pairs = 0;       ///< segment pairs evaluated in closed form
  std::size_t far_pairs = 0;        ///< Barnes–Hut: cluster pairs taken from the expansion
  std::size_t refined_pairs = 0;    ///< Barnes–Hut with a tolerance: loop-pair walks repeated with theta halved
  std::size_t candidates = 0;       ///< exact: segment pairs that passed the box cull
  int direction = 0;                ///< exact: the shadow direction used
};

/// Exact integer linking numbers of every pair of loops (1-cycles in R^3, unit coefficients; the paper's
/// D = 3, N = 2 case), on `threads` threads (0: every core; the result does not depend on it): the matrix and the
/// linked pairs, or with `sparse` the linked pairs only (no L x L matrix: for many loops, e.g. chain mail).  Throws
/// InputError for a loop that is not one, DegenerateGeometry when loops meet.
LinkingResult linking_matrix_exact(const std::vector<Component>& loops, int threads = 1, bool sparse = false);
/// The double sum of the closed-form segment-pair term over all pairs of segments (the O(n^2) baseline), rows on
/// `threads` threads (each entry summed in a fixed order: the result does not depend on the thread count).
LinkingResult linking_matrix_direct(const std::vector<Component>& loops, int threads = 1);
/// Barnes–Hut: per loop a tree of segment clusters with multipole moments to third order; each loop pair is a
/// dual-tree walk in which cluster pairs with (radius_A + radius_B) < theta * distance interact through the
/// second-order Taylor expansion of the Gauss kernel and the rest in closed form.  The entry's error estimate is
/// |sum of the third-order terms| + theta * (sum of their squares)^(1/2): the next term of the expansion and an
/// allowance for the ones after it where it cancels (an estimate, not a bound).  With
/// tolerance > 0, every entry whose estimate exceeds it is walked again with theta halved until it does not; below
/// theta = 1/64 the entry is the closed form over all its segment pairs.  Loops in disjoint balls are not walked
/// (their entry is exactly 0).  Entries on `threads` threads, each summed in a fixed order (the result does not
/// depend on the thread count).  Throws InputError for theta outside (0, 1) or a negative tolerance.
LinkingResult linking_matrix_barnes_hut(const std::vector<Component>& loops, double theta = 0.5, int threads = 1,
                                        double tolerance = 0.0);

/// The three ways to compute a linking matrix.
enum class LinkingMethod {
  Exact,     ///< linking_matrix_exact: integers by shadow crossings
  Direct,    ///< linking_matrix_direct: the closed-form double sum
  BarnesHut  ///< linking_matrix_barnes_hut: far field by moments
};
/// "exact", "closed-form", "barnes-hut" (the names of the command line's --method).
std::string to_string(LinkingMethod m);

/// How linking_matrix() computes.
struct LinkingOptions {
  LinkingMethod method = LinkingMethod::Exact;  ///< the algorithm
  double theta = 0.5;                           ///< Barnes–Hut opening ratio, in (0, 1)
  double tolerance = 0.0;                       ///< Barnes–Hut: largest error estimate per entry (0: one pass)
  int threads = 1;                              ///< threads (0: every core); the result does not depend on it
  bool sparse = false;                          ///< exact only: the linked pairs without the L x L matrix
};
/// The linking matrix by the chosen method.  Throws InputError when there are no loops, a loop is not a closed
/// 1-chain in R^3 with unit coefficients, theta is out of range, or a sparse result is asked of another method than
/// the exact one; DegenerateGeometry when loops meet.
LinkingResult linking_matrix(const std::vector<Component>& loops, const LinkingOptions& options = {});

}  // namespace hsig::kernel
