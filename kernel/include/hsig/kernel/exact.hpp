// Exact integer evaluation of phi_S(w): signed crossings of w with the shadow S + R_{>0} v of S (docs/design.md §2),
// decided by exact determinant signs (CGAL interval filter, GMP rationals when the filter cannot decide).
#pragma once

#include <cstdint>
#include <vector>

#include "hsig/kernel/chain.hpp"

namespace hsig::kernel {

/// The shadow direction v = (q_1, ..., q_{D-1}, 1) number `index`.  Index 0 is e_D; later indices are fixed
/// dyadic-rational directions (exact in binary), used in turn when an input is degenerate for the earlier ones.
std::vector<double> shadow_direction(int D, int index);

/// Conservative box of a simplex (`count` vertices, D coordinates each) in the projected coordinates
/// P(x)_i = x_i - q_i x_D of direction v = (q, 1), plus the height x_D; with `shadow` the height interval is
/// [min, +inf), since the shadow rises without bound.  Widened by a few ulps: only the predicates decide.  `box`
/// receives 2 D numbers, [lo_0, hi_0, lo_1, hi_1, ...].
void shadow_box(const double* const* vertices, int count, int D, const double* v, bool shadow, double* box);

/// How an (N-1)-simplex meets the shadow of a (D-N)-simplex.
enum class CrossingKind {
  None,       ///< no crossing
  Positive,   ///< one crossing, positively oriented
  Negative,   ///< one crossing, negatively oriented
  Meets,      ///< the simplices themselves meet (W meets S)
  Degenerate  ///< the direction is in special position for the pair: try another
};

/// Does sigma (a k1-simplex, k1 + 1 vertex pointers) cross the shadow of tau (a k2-simplex) along v, with
/// k1 + k2 = D - 1?  Exact: decided by determinant signs.
CrossingKind shadow_crossing(const double* const* sigma, int k1, const double* const* tau, int k2, int D,
                             const double* v);

/// Options of exact_phi().
struct ExactOptions {
  int max_directions = 8;  ///< shadow directions tried before contact is reported
};

/// An exact count and its work.
struct ExactResult {
  std::int64_t value = 0;      ///< phi_s(w), an integer
  int direction = 0;           ///< index of the shadow direction that was generic for the input
  std::size_t candidates = 0;  ///< simplex pairs that passed the box cull (tested by the predicates)
  std::size_t crossings = 0;   ///< crossings found
};

/// Per-simplex signed crossing counts of w with the shadow of s along direction `index` (coefficients of s folded
/// in, those of w not).  Summed with w's coefficients over a closed w this is phi_s(w).  Throws
/// DegenerateDirection for a non-generic direction, DegenerateGeometry when w meets s.
std::vector<std::int64_t> shadow_crossings(const Component& w, const Component& s, int index,
                                           ExactResult* stats = nullptr);

/// shadow_crossings() along a given direction v = (q_1, ..., q_{D-1}, 1) (InputError for any other form); `index`
/// only names it in messages (-1: "the shadow direction").
std::vector<std::int64_t> shadow_crossings_along(const Component& w, const Component& s, const std::vector<double>& v,
                                                 ExactResult* stats = nullptr, int index = -1);

/// phi_s(w) for closed w (the degree of the Gauss map, an integer), trying directions until one is generic.
/// Throws InputError for an open w, DegenerateGeometry when w meets s.
ExactResult exact_phi(const Component& w, const Component& s, const ExactOptions& opt = {});

/// The shadows of a whole skeleton (all components) along one direction, indexed by a box tree: the per-component
/// signed crossing counts of any (N-1)-simplex, e.g. a graph edge as a search generates it.  The skeleton is
/// copied.  crossings() throws DegenerateDirection when the simplex is in special position for this direction,
/// DegenerateGeometry when it meets the skeleton.
class ShadowIndex {
 public:
  /// Indexes every simplex of every component; throws InputError when components mix simplex dimensions.
  ShadowIndex(const Chain& skeleton, int direction_index);
  ~ShadowIndex();
  ShadowIndex(const ShadowIndex&) = delete;
  ShadowIndex& operator=(const ShadowIndex&) = delete;
  /// The shadow direction's index (see shadow_direction()).
  int direction() const { return direction_; }
  /// The number of skeleton components (the length of `counts` below).
  std::size_t components() const { return components_; }
  /// `vertices`: k1 + 1 pointers to D coordinates each.  Adds the signed counts into counts[component].
  void crossings(const double* const* vertices, int k1, std::int64_t* counts) const;
  /// The skeleton simplices (indices in component order, then simplex order) whose shadows' boxes meet the box of
  /// `count` points (pointers to D coordinates each), appended to `out`: every simplex whose shadow a simplex
  /// spanned by some of the points can cross or meet is among them.  One query serves many short edges at once.
  void candidates(const double* const* points, int count, std::vector<std::uint32_t>& out) const;
  /// crossings() over the simplices in `candidates` only (n of them, from candidates() for points that include
  /// `vertices`): the same counts and the same exceptions, without the index's walk.
  void crossings_among(const double* const* vertices, int k1, const std::uint32_t* candidates, std::size_t n,
                       std::int64_t* counts) const;
  /// The crossings of the `count` segments from `centre` to each of `targets` (a fan, as a grid cell's moves), added
  /// into counts[i * components() + k] for segment i: what crossings_among() over candidates() of the fan's points
  /// gives for each segment in turn — the same counts as crossings(), and the same exception as crossings_among()
  /// at the first special pair in segment order — from one index query for the whole fan.
  void fan_crossings(const double* centre, const double* const* targets, int count, std::int64_t* counts) const;

 private:
  struct Impl;
  template <class Test>
  void edge_crossings_2d(const double* const* a, std::int64_t* counts, Test& test) const;
  Impl* impl_;
  int direction_;
  std::size_t components_;
};

/// Throws DegenerateGeometry when w meets s (open or closed w): contact makes every shadow direction non-generic
/// or shows up as a crossing at t = 0.  Costs one exact count.
void check_contact(const Component& w, const Component& s, const ExactOptions& opt = {});

}  // namespace hsig::kernel
