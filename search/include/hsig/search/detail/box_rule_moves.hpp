// The box rule's moves out of one cell (internal to search): the loop the D-dimensional grids and the time grids
// share.  A move is allowed when every cell of the box it spans is inside and free; what "free" means (free now,
// or free now and at the next time step) is the caller's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hsig::search::detail {

/// The move tables of a grid space, by index offsets (grid_space_nd.hpp's GridMoves and MoveOffsets).
struct BoxRuleTables {
  const std::vector<std::vector<std::vector<int>>>& boxes;  ///< per move: the box cells' coordinate offsets
  const std::vector<std::int64_t>& box_offsets;             ///< the box cells' index offsets, move after move
  const std::vector<std::size_t>& box_begin;                ///< move o's box cells: [box_begin[o], box_begin[o + 1])
  const std::vector<std::uint64_t>& box_mask;               ///< per move: its box as a mask over the targets, or empty
  const std::vector<std::int64_t>& row_offset;              ///< the targets by rows of three (MoveOffsets)
  const std::vector<std::uint64_t>& row_masks;              ///< per row and 3-bit pattern: the targets it blocks
};

/// Calls emit(o) for every move o allowed out of the cell with index `v` and coordinates c[0 .. S) on a grid of
/// `shape` (its first S axes are checked; `interior`: no coordinate on a face).  Away from the faces with at most
/// 64 moves the targets' occupancy is read as one mask, three cells of a row at a time: `row_bits(w)` gives the
/// blocked bits of cells w, w + 1, w + 2; elsewhere each box cell is tested by `blocked(w)`.
template <class RowBits, class Blocked, class Emit>
inline void for_each_box_rule_move(std::uint32_t v, const int* c, int S, const std::vector<int>& shape, bool interior,
                                   const BoxRuleTables& t, RowBits&& row_bits, Blocked&& blocked, Emit&& emit) {
  const std::size_t M = t.boxes.size();
  if (interior && !t.box_mask.empty()) {
    std::uint64_t mask = 0;
    for (std::size_t r = 0; r < t.row_offset.size(); ++r)
      mask |= t.row_masks[8 * r + (row_bits(static_cast<std::size_t>(static_cast<std::int64_t>(v) + t.row_offset[r] - 1)) & 7u)];
    for (std::size_t o = 0; o < M; ++o)
      if ((mask & t.box_mask[o]) == 0) emit(o);
    return;
  }
  for (std::size_t o = 0; o < M; ++o) {
    bool ok = true;
    if (!interior)
      for (const auto& sub : t.boxes[o]) {
        for (int d = 0; d < S && ok; ++d) ok = c[d] + sub[d] >= 0 && c[d] + sub[d] < shape[d];
        if (!ok) break;
      }
    for (std::size_t b = t.box_begin[o]; b < t.box_begin[o + 1] && ok; ++b)
      ok = !blocked(static_cast<std::size_t>(static_cast<std::int64_t>(v) + t.box_offsets[b]));
    if (ok) emit(o);
  }
}

}  // namespace hsig::search::detail
