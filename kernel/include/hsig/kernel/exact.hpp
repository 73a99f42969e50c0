// Exact integer evaluation of phi_S(w): signed crossings of w with the shadow S + R_{>0} v of S (DESIGN.md §2),
// decided by exact determinant signs (CGAL interval filter, GMP rationals when the filter cannot decide).
#pragma once

#include "hsig/kernel/chain.hpp"

#include <cstdint>
#include <vector>

namespace hsig {

// The shadow direction v = (q_1, ..., q_{D-1}, 1).  Index 0 is e_D; later indices are fixed dyadic-rational
// directions (exact in binary), used in turn when an input is degenerate for the earlier ones.
std::vector<double> shadow_direction(int D, int index);

// Thrown when the chosen shadow direction meets a boundary face of the input (a non-generic position).
class DegenerateDirection : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class CrossingKind { None, Positive, Negative, Meets, Degenerate };

// Does sigma (N-1 simplex, columns = vertices) cross the shadow of tau ((D-N) simplex) along v?
CrossingKind shadow_crossing(const double* const* sigma, int k1, const double* const* tau, int k2, int D,
                             const double* v);

struct ExactOptions {
  int max_directions = 8;
};

struct ExactResult {
  std::int64_t value = 0;
  int direction = 0;              // index of the shadow direction that was generic for the input
  std::size_t candidates = 0;     // pairs that passed the box cull
  std::size_t crossings = 0;
};

// Per-simplex signed crossing counts of w with the shadow of s along direction `index` (coefficients of s folded in,
// those of w not).  Summed with w's coefficients over a closed w this is phi_s(w).  Throws DegenerateDirection or
// DegenerateGeometry (W meets S).
std::vector<std::int64_t> shadow_crossings(const Component& w, const Component& s, int index,
                                           ExactResult* stats = nullptr);

// phi_s(w) for closed w, trying directions until one is generic.
ExactResult exact_phi(const Component& w, const Component& s, const ExactOptions& opt = {});

// Throws DegenerateGeometry when w meets s (open or closed w): contact makes every shadow direction non-generic
// or shows up as a crossing at t = 0.  Costs one exact count.
void check_contact(const Component& w, const Component& s, const ExactOptions& opt = {});

}  // namespace hsig
