// Integer signature increments of straight graph edges against a skeleton, by either of two kernel evaluators:
//  - Exact: signed crossings with the skeleton's shadows (ShadowIndex; exact predicates, no tolerance);
//  - Phi:   the real-valued phi (closed forms in R^2 and R^3, quadrature beyond) of the closed triangle
//           b -> a -> c -> b through a base point b, rounded to the nearest integer.  The triangles of a path
//           telescope to the loop b -> start -> path -> goal -> b, so two paths' sums differ by the phi of the loop
//           they bound: the same class labels as Exact up to a constant.  Values farther than 1/4 from an integer
//           (a triangle too close to the skeleton for the evaluator) throw DegenerateDirection: the caller retries
//           with the next attempt, which moves b.  Phi has no special directions, so it also serves where the
//           exact count finds every shadow direction degenerate.
// Both are const and thread-safe, so spaces can precompute their edges in parallel.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "hsig/kernel/closed_forms.hpp"
#include "hsig/kernel/exact.hpp"
#include "hsig/search/signature_table.hpp"

namespace hsig::search {

/// The two edge labellings.
enum class EdgeSignatureKind {
  Exact,  ///< signed shadow crossings (exact predicates)
  Phi     ///< the rounded real-valued phi of the edge triangle through a base point
};
/// "exact" or "phi".
std::string to_string(EdgeSignatureKind k);

/// Labels straight segments (graph edges) against a skeleton by one of the two evaluators above.
class EdgeIncrements {
 public:
  /// `attempt` picks the shadow direction (Exact) or the base point (Phi).  The skeleton is copied: the labeller
  /// outlives its argument.  Throws kernel::InputError when the skeleton is not a (D-2)-cycle chain.
  EdgeIncrements(const kernel::Chain& skeleton, EdgeSignatureKind kind, int attempt);
  ~EdgeIncrements();
  EdgeIncrements(const EdgeIncrements&) = delete;
  EdgeIncrements& operator=(const EdgeIncrements&) = delete;

  /// The evaluator.
  EdgeSignatureKind kind() const { return kind_; }
  /// The number of skeleton components (obstacles).
  std::size_t components() const { return components_; }
  /// The increment of the segment a -> b (D coordinates each).  Throws kernel::DegenerateDirection when the
  /// segment is in special position for this attempt, kernel::DegenerateGeometry when it meets the skeleton.
  SparseSignature segment(const double* a, const double* b) const;
  /// The sum of segment() over the polyline through the columns of `points` (D x n; repeated points skipped).
  SparseSignature polyline(const Eigen::MatrixXd& points) const;
  /// The skeleton the increments count (the constructor's copy).
  const kernel::Chain& skeleton() const { return skeleton_; }
  /// segment(centre, targets[i]) into out[i] for i < count (a fan: a grid cell's moves): the same increments, with
  /// Exact from one index query for the whole fan (kernel::ShadowIndex::fan_crossings, which also says which
  /// exception a special pair raises).
  void fan(const double* centre, const double* const* targets, int count, std::vector<SparseSignature>& out) const;

 private:
  EdgeSignatureKind kind_;
  std::size_t components_;
  kernel::Chain skeleton_;
  std::unique_ptr<kernel::ShadowIndex> shadows_;  // Exact
  Eigen::VectorXd base_;                          // Phi: b
  std::vector<kernel::SegmentSoA> soa_;           // Phi in R^3: each component's segments, laid out once
};

}  // namespace hsig::search
