// Edge labels of grid-like spaces (internal): two bits per edge plus a hash entry per crossing edge, and their
// parallel precomputation; or, for exact labels, an id per move of the cells near the skeleton's shadow only.
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hsig/kernel/large_array.hpp"
#include "hsig/search/detail/parallel.hpp"
#include "hsig/search/shadow_cells.hpp"
#include "hsig/search/signature_table.hpp"

namespace hsig::search::detail {

// Labels of a grid-like space's edges, numbered vertex * moves + move: two bits per edge (labelled; crosses
// something) and a hash map for the crossing ones only — most edges cross nothing and cost two bits.
class EdgeLabelStore {
 public:
  static constexpr std::uint32_t kUnknown = 0xFFFFFFFFu;
  void reset(std::size_t edges) {
    labelled_.assign((edges + 63) / 64, 0);
    crossing_.assign((edges + 63) / 64, 0);
    ids_.clear();
    all_ = false;
  }
  // The increment id of `edge` (0: crosses nothing), or kUnknown if it is not labelled yet.
  std::uint32_t find(std::uint64_t edge) const {
    const std::uint64_t bit = 1ull << (edge & 63);
    if (crossing_[edge >> 6] & bit) return ids_.at(edge);
    return all_ || (labelled_[edge >> 6] & bit) ? 0 : kUnknown;
  }
  void set(std::uint64_t edge, std::uint32_t id) {
    labelled_[edge >> 6] |= 1ull << (edge & 63);
    if (id) {
      crossing_[edge >> 6] |= 1ull << (edge & 63);
      ids_[edge] = id;
    }
  }
  void mark_all_labelled() { all_ = true; }  // after a precomputation: every edge not set crosses nothing
  std::size_t crossing() const { return ids_.size(); }
  std::size_t bytes() const { return (labelled_.size() + crossing_.size()) * 8 + ids_.size() * 32; }

 private:
  std::vector<std::uint64_t> labelled_, crossing_;
  std::unordered_map<std::uint64_t, std::uint32_t> ids_;
  bool all_ = false;
};

// Labels every edge of a grid-like space up front into `store`: label_moves(v, emit) calls emit(move, increment)
// for each move of vertex v (edge number v * moves + move).  Vertices are split over `threads` threads; the
// crossing labels are registered in the table serially and in vertex order, so ids do not depend on the thread
// count.
template <class LabelMoves>
void precompute_edge_labels(std::size_t vertices, std::size_t moves, int threads, SignatureTable& table,
                            EdgeLabelStore& store, LabelMoves&& label_moves) {
  const std::size_t chunks =
      std::max<std::size_t>(1, std::min<std::size_t>(vertices, 64 * static_cast<std::size_t>(std::max(1, threads))));
  std::vector<std::vector<std::pair<std::uint64_t, SparseSignature>>> found(chunks);
  parallel_for_chunks(chunks, threads, [&](std::size_t c0, std::size_t c1) {
    for (std::size_t c = c0; c < c1; ++c)
      for (std::size_t v = vertices * c / chunks; v < vertices * (c + 1) / chunks; ++v)
        label_moves(v, [&](std::size_t o, SparseSignature&& inc) {
          if (!inc.empty()) found[c].emplace_back(static_cast<std::uint64_t>(v) * moves + o, std::move(inc));
        });
  });
  store.reset(vertices * moves);
  for (const auto& part : found)
    for (const auto& [edge, inc] : part) store.set(edge, table.add_increment(inc));
  store.mark_all_labelled();
}

// Exact labels of a grid-like space whose crossing edges all have both ends among the cells near the skeleton's
// shadow (ShadowCells): an id per (near cell, move), kUnknown until decided; every move from another cell crosses
// nothing (0) by construction.
class NearShadowLabels {
 public:
  NearShadowLabels(ShadowCells cells, std::size_t moves)
      : cells_(std::move(cells)), moves_(moves), ids_(cells_.count() * moves, EdgeLabelStore::kUnknown) {}
  const ShadowCells& cells() const { return cells_; }
  bool near(std::uint32_t v) const { return cells_.contains(v); }
  // The id of move o from near cell v (kUnknown: not decided yet).
  std::uint32_t& slot(std::uint32_t v, std::size_t o) { return ids_[cells_.rank(v) * moves_ + o]; }
  // All of near cell v's move ids, indexed by move (one rank for all the moves of an expansion).
  std::uint32_t* slots(std::uint32_t v) { return ids_.data() + cells_.rank(v) * moves_; }
  // f(u, cost, id) for the moves from v that moves(g) lists as g(u, cost, o): a cell away from the shadow has only
  // moves labelled 0, a near one its row of ids (one rank for all its moves); decide(o, u) labels a move not
  // decided yet (and stores it).
  template <class Moves, class Decide, class F>
  void for_each_labelled(std::uint32_t v, Moves&& moves, Decide&& decide, F&& f) {
    if (!near(v)) {
      moves([&](auto u, double cost, std::size_t) { f(u, cost, std::uint32_t{0}); });
      return;
    }
    const std::uint32_t* ids = slots(v);
    moves([&](auto u, double cost, std::size_t o) {
      const std::uint32_t id = ids[o];
      f(u, cost, id != EdgeLabelStore::kUnknown ? id : decide(o, u));
    });
  }
  // Decided moves that cross something.
  std::size_t crossing() const {
    return static_cast<std::size_t>(std::count_if(
        ids_.begin(), ids_.end(), [](std::uint32_t id) { return id != 0 && id != EdgeLabelStore::kUnknown; }));
  }
  // Decides every move of the near cells up front: label_cell(v, emit) calls emit(w, o, increment) for the moves it
  // decides (w a near cell; each (w, o) from one call only), or emit(w, o, increment, w2, o2) when move o2 of w2 is
  // the same edge reversed, whose id is then the increment's negation (SignatureTable::negation, not a negated copy
  // interned again).  Cells run in parallel on `threads` threads; the crossing increments are registered in `table`
  // serially in cell order, so ids do not depend on the thread count.
  template <class LabelCell>
  void precompute(int threads, SignatureTable& table, LabelCell&& label_cell) {
    std::vector<std::uint32_t> cells;
    cells.reserve(cells_.count());
    cells_.for_each([&](std::uint32_t c) { cells.push_back(c); });
    // Chunks in cell order; each keeps its crossing moves (most cross nothing: those are set to 0 at once).
    const std::size_t chunks = std::max<std::size_t>(
        1, std::min<std::size_t>(cells.size(), 64 * static_cast<std::size_t>(std::max(1, threads))));
    struct Found {
      std::size_t slot, reverse;  // reverse: the reversed edge's slot, or kNoReverse
      SparseSignature increment;
    };
    std::vector<std::vector<Found>> found(chunks);
    parallel_for_chunks(chunks, threads, [&](std::size_t k0, std::size_t k1) {
      for (std::size_t k = k0; k < k1; ++k)
        for (std::size_t i = cells.size() * k / chunks; i < cells.size() * (k + 1) / chunks; ++i)
          label_cell(cells[i], [&](std::uint32_t w, std::size_t o, SparseSignature&& inc, std::uint32_t w2 = 0,
                                   std::size_t o2 = kNoReverse) {
            const std::size_t j = cells_.rank(w) * moves_ + o;
            const std::size_t j2 = o2 == kNoReverse ? kNoReverse : cells_.rank(w2) * moves_ + o2;
            if (inc.empty()) {
              ids_[j] = 0;
              if (j2 != kNoReverse) ids_[j2] = 0;
            } else {
              found[k].push_back({j, j2, std::move(inc)});
            }
          });
    });
    for (const auto& part : found)
      for (const auto& f : part) {
        ids_[f.slot] = table.add_increment(f.increment);
        if (f.reverse != kNoReverse) ids_[f.reverse] = table.negation(ids_[f.slot]);
      }
  }

 private:
  static constexpr std::size_t kNoReverse = ~std::size_t{0};  // precompute's emit without a reversed edge
  ShadowCells cells_;
  std::size_t moves_;
  kernel::LargeArray<std::uint32_t> ids_;
};

}  // namespace hsig::search::detail
