// D-dimensional occupancy grids (any D >= 2) as base graphs for the lifted search: the 2D axis neighbours or all
// 3^D - 1 Chebyshev neighbours under the box rule (DESIGN.md §4), cost = Euclidean length x resolution, Euclidean
// heuristic, and exact integer edge signatures against a (D-2)-cycle skeleton from the kernel's ShadowIndex.
// Coordinates: cell i spans [i, i + 1) on each axis; edges join cell centres, the skeleton is in the same units.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"
#include "hsig/search/attempts.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/detail/edge_label_store.hpp"
#include "hsig/search/lifted_astar.hpp"
#include "hsig/search/signature_table.hpp"

namespace hsig::search {

/// The moves of an S-dimensional grid, offsets in {-1, 0, 1}^S, with the cells the box rule checks for each.
struct GridMoves {
  std::vector<std::vector<int>> offsets;             ///< one per move
  std::vector<std::vector<std::vector<int>>> boxes;  ///< boxes[o]: offsets of the cells that must be free for move o
  std::vector<double> lengths;                       ///< lengths[o]: Euclidean length of move o, in cells
};
/// Axis moves only, or all of them (Chebyshev, `chebyshev`); `with_wait` adds the zero move; `with_origin` puts
/// the origin cell into every box (time grids check it at the next step).
GridMoves grid_moves(int S, bool chebyshev, bool with_wait, bool with_origin);

/// The signature increment of the segment between the centres of cells a and b (cell i's centre is i + 0.5).
SparseSignature cell_segment_increment(const EdgeIncrements& edges, const std::vector<int>& a,
                                       const std::vector<int>& b);

/// A D-dimensional occupancy grid as a Space (space.hpp): vertex = cell index (first axis fastest); edge labels
/// from a (D-2)-cycle skeleton by the kernel (EdgeIncrements), computed on first use or up front.
class GridSpaceND {
 public:
  using Vertex = std::uint32_t;  ///< the cell index of kernel::GridND

  /// Edge signatures by `kind` with attempt `attempt` (shadow direction or base point); a search that meets an
  /// edge in special position for it throws kernel::DegenerateDirection, and the caller retries with the next
  /// attempt (lifted_astar_grid does).  The grid is shared, the skeleton copied.
  GridSpaceND(std::shared_ptr<const kernel::GridND> grid, const kernel::Chain& skeleton, bool chebyshev,
              double resolution, int attempt = 0, EdgeSignatureKind kind = EdgeSignatureKind::Exact);

  /// Space concept: the table the increment ids belong to.
  SignatureTable& table() const { return table_; }
  /// The grid the space searches.
  const kernel::GridND& grid() const { return *grid_; }
  /// Space concept: every move's reverse is a move of the same cost.
  bool symmetric_moves() const { return true; }
  /// Space concept: one vertex per cell.
  std::size_t vertex_count() const { return grid_->size(); }
  /// D, the number of axes.
  int dims() const { return static_cast<int>(grid_->shape.size()); }
  /// The vertex of a cell (inside the grid).
  Vertex vertex(const std::vector<int>& c) const { return grid_->index(c); }
  /// The cell of a vertex.
  std::vector<int> cell(Vertex v) const { return grid_->cell(v); }
  /// True when the cell is inside the grid and not an obstacle.
  bool free(const std::vector<int>& c) const { return grid_->free(c); }
  /// The number of skeleton components: the length of every signature.
  std::size_t obstacle_count() const { return edges_.components(); }
  /// Labels every edge now, on `threads` threads (the table is filled serially afterwards, so ids stay
  /// deterministic); only edges that cross something are stored.
  void precompute_increments(int threads);
  /// The number of labelled edges that cross the skeleton's shadow.
  std::size_t crossing_edges() const { return labels_.crossing(); }

  /// Space concept: the allowed moves from v, f(u, cost), without signatures.
  template <class F>
  void for_each_move(Vertex v, F&& f) const {
    moves(v, [&](Vertex u, double cost, std::size_t, const std::vector<int>&, const std::vector<int>&) { f(u, cost); });
  }
  /// Space concept: f(u, cost, increment) for every move v -> u allowed by the box rule.
  template <class F>
  void for_each_neighbor(Vertex v, F&& f) const {
    moves(v, [&](Vertex u, double cost, std::size_t o, const std::vector<int>& c, const std::vector<int>& cu) {
      f(u, cost, increment(v, o, c, cu));
    });
  }
  /// Space concept: the exact cost-to-go (exact_cost_to_go) as heuristic; nullptr: Euclidean.
  void set_cost_to_go(CostToGo h) { cost_to_go_ = std::move(h); }

  /// Space concept: the exact cost-to-go when installed, else the Euclidean distance times the resolution.
  double heuristic(Vertex v, Vertex goal) const {
    if (cost_to_go_) return (*cost_to_go_)[v];
    const auto a = cell(v), b = cell(goal);
    double s = 0;
    for (int d = 0; d < dims(); ++d) s += double(a[d] - b[d]) * double(a[d] - b[d]);
    return std::sqrt(s) * resolution_;
  }

 private:
  // f(u, cost, move index, cell of v, cell of u) for every move allowed by the box rule, from a free cell.
  template <class F>
  void moves(Vertex v, F&& f) const {
    if (grid_->occupied[v]) return;  // no moves out of an obstacle: the moves are symmetric between free cells
    const std::vector<int> c = cell(v);
    std::vector<int> u(c.size());
    for (std::size_t o = 0; o < moves_.offsets.size(); ++o) {
      bool ok = true;
      // Box rule: every cell of the box spanned by c and c + offset is free (sub-offsets include the target).
      for (const auto& sub : moves_.boxes[o]) {
        std::int64_t idx = 0, stride = 1;
        for (int d = 0; d < dims() && ok; ++d) {
          const int x = c[d] + sub[d];
          if (x < 0 || x >= grid_->shape[d]) ok = false;
          idx += stride * x;
          stride *= grid_->shape[d];
        }
        if (!ok || grid_->occupied[static_cast<std::size_t>(idx)]) {
          ok = false;
          break;
        }
      }
      if (!ok) continue;
      for (int d = 0; d < dims(); ++d) u[d] = c[d] + moves_.offsets[o][d];
      f(vertex(u), moves_.lengths[o] * resolution_, o, c, u);
    }
  }

  std::uint32_t increment(Vertex v, std::size_t o, const std::vector<int>& a, const std::vector<int>& b) const;

  std::shared_ptr<const kernel::GridND> grid_;
  mutable SignatureTable table_;
  EdgeIncrements edges_;
  double resolution_;
  GridMoves moves_;
  mutable detail::EdgeLabelStore labels_;  // edge vertex * moves + offset
  CostToGo cost_to_go_;
};

/// The lifted search on a D-dimensional grid, retrying with the next shadow direction whenever an edge is in
/// special position for the current one (grid edges are axis-aligned, so e_D itself never serves), or with the
/// next base point for phi signatures.  Throws kernel::InputError when start or goal is not a free cell.
template <class Visitor = NullSearchVisitor>
SpaceSearch<GridSpaceND> lifted_astar_grid(std::shared_ptr<const kernel::GridND> grid, const kernel::Chain& skeleton,
                                           bool chebyshev, double resolution, const std::vector<int>& start,
                                           const std::vector<int>& goal, const ClassQuery& query,
                                           const SearchBounds& bounds, const BaseGraphOptions& options = {},
                                           Visitor&& visitor = Visitor{},
                                           const QueryPreparation<GridSpaceND>& prepare = {}) {
  if (!grid->free(start)) throw kernel::InputError("the start is outside the grid or inside an obstacle");
  if (!grid->free(goal)) throw kernel::InputError("the goal is outside the grid or inside an obstacle");
  return lifted_astar_attempts<GridSpaceND>(
      [&](int attempt) {
        return std::make_unique<GridSpaceND>(grid, skeleton, chebyshev, resolution, attempt, options.signatures);
      },
      grid->index(start), grid->index(goal), query, bounds, options, "grid", visitor, prepare);
}

}  // namespace hsig::search
