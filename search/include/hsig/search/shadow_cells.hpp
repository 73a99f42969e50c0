// The cells of a grid near a skeleton's shadow S + R_{>0} v (kernel/exact.hpp): every grid edge — a segment
// between the centres of two cells at Chebyshev distance 1 — that meets the closed shadow has both ends in the set,
// so every other edge's exact label is 0 by construction.  Built by walking each piece of the skeleton's shadow
// through the grid (a ray per piece, DDA), at a cost proportional to the shadow's surface in cells rather than to
// the number of edges; the exact predicates then decide only the edges at these cells.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hsig/kernel/chain.hpp"

namespace hsig::search {

/// A set of cells, a bit each, with ranks (the index of a cell among the set's cells in index order).
class ShadowCells {
 public:
  /// `shape`: the grid (first axis fastest); `skeleton`: (D-2)-simplices in cell units (cell i spans [i, i + 1),
  /// its centre is i + 0.5); `direction`: the shadow direction v, D numbers with v_D > 0 (kernel::shadow_direction).
  /// Throws kernel::InputError for a skeleton that does not fit or a grid of more than kernel::kMaxGridDimensions + 1
  /// axes, kernel::LimitExceeded past 2^26 pieces.
  ShadowCells(const std::vector<int>& shape, const kernel::Chain& skeleton, const std::vector<double>& direction);

  /// True when `cell` (an index of the grid) is in the set.
  bool contains(std::uint32_t cell) const { return (bits_[cell >> 6] >> (cell & 63)) & 1u; }
  /// The position of `cell` among the set's cells (`cell` must be in the set).
  std::size_t rank(std::uint32_t cell) const {
    const std::uint64_t below = bits_[cell >> 6] & ((std::uint64_t{1} << (cell & 63)) - 1);
    return prefix_[cell >> 6] + static_cast<std::size_t>(__builtin_popcountll(below));
  }
  /// The number of cells in the set.
  std::size_t count() const { return count_; }
  /// The number of pieces the skeleton was cut into (each of radius <= 1/2 about its centroid, 3/2 in D >= 4).
  std::size_t pieces() const { return pieces_; }
  /// The cells in index order, by f(cell).
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t w = 0; w < bits_.size(); ++w)
      for (std::uint64_t b = bits_[w]; b; b &= b - 1)
        f(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(b))));
  }

 private:
  std::vector<std::uint64_t> bits_;
  std::vector<std::uint32_t> prefix_;  // cells in the set before each word
  std::size_t count_ = 0;
  std::size_t pieces_ = 0;
};

}  // namespace hsig::search
