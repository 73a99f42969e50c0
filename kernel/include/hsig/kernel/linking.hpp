// Linking matrices of many closed loops in R^3 (yarn models, knots): exact integers by shadow crossings with
// box-tree culling, the direct closed-form double sum, and a Barnes–Hut far-field path with a stated error bound.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"

namespace hsig::kernel {

/// A linking matrix and the work that produced it.
struct LinkingResult {
  Eigen::MatrixXd matrix;      ///< L x L, symmetric, zero diagonal: entry (a, b) is Lk(loop a, loop b)
  double error_bound = 0.0;    ///< Barnes–Hut: bound on |entry - exact| (the largest over entries)
  std::size_t near_pairs = 0;  ///< segment pairs evaluated in closed form
  std::size_t far_pairs = 0;   ///< segment-node interactions taken from the expansion
  std::size_t candidates = 0;  ///< exact: segment pairs that passed the box cull
  int direction = 0;           ///< exact: the shadow direction used
};

/// Exact integer linking numbers of every pair of loops (1-cycles in R^3, unit coefficients; the paper's
/// D = 3, N = 2 case), on `threads` threads (0: every core; the result does not depend on it).  Throws InputError
/// for a loop that is not one, DegenerateGeometry when loops meet.
LinkingResult linking_matrix_exact(const std::vector<Component>& loops, int threads = 1);
/// The double sum of the closed-form segment-pair term over all pairs of segments (the O(n^2) baseline), rows on
/// `threads` threads (each entry summed in a fixed order: the result does not depend on the thread count).
LinkingResult linking_matrix_direct(const std::vector<Component>& loops, int threads = 1);
/// Barnes–Hut: per loop a tree of segments with monopole + dipole moments; a node is used whole when
/// (node radius + half segment length) < theta * distance.  error_bound bounds the truncation and 2-point
/// Gauss–Legendre error of the far-field terms (Taylor remainder with |d^2 K| <= 6/r^4, |d^4 K| <= 120/r^6).
/// Entries on `threads` threads, each summed in a fixed order (the result does not depend on the thread count).
LinkingResult linking_matrix_barnes_hut(const std::vector<Component>& loops, double theta = 0.5, int threads = 1);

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
  int threads = 1;                              ///< threads (0: every core); the result does not depend on it
};
/// The linking matrix by the chosen method.  Throws InputError when there are no loops, a loop is not a closed
/// 1-chain in R^3 with unit coefficients, or theta is out of range; DegenerateGeometry when loops meet.
LinkingResult linking_matrix(const std::vector<Component>& loops, const LinkingOptions& options = {});

}  // namespace hsig::kernel
