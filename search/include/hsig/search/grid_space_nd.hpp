// D-dimensional occupancy grids (any D >= 2) as base graphs for the lifted search: the 2D axis neighbours or all
// 3^D - 1 Chebyshev neighbours under the box rule (docs/design.md §4), cost = Euclidean length x resolution, octile
// heuristic, and exact integer edge signatures against a (D-2)-cycle skeleton from the kernel's ShadowIndex.
// Coordinates: cell i spans [i, i + 1) on each axis; edges join cell centres, the skeleton is in the same units.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"
#include "hsig/kernel/index_divider.hpp"
#include "hsig/kernel/large_array.hpp"
#include "hsig/search/attempts.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/detail/box_rule_moves.hpp"
#include "hsig/search/detail/edge_label_store.hpp"
#include "hsig/search/lifted_astar.hpp"
#include "hsig/search/shadow_cells.hpp"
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

/// Moves as index offsets on a grid of `shape` (first axis fastest; its first S axes, S the moves' dimension).
struct MoveOffsets {
  std::vector<std::int64_t> target;    ///< target[o]: the index offset of move o's target
  std::vector<std::int64_t> box;       ///< the index offsets of the box cells of every move, one move after another
  std::vector<std::size_t> box_begin;  ///< move o's box cells: box[box_begin[o] .. box_begin[o + 1])
  /// Move o's box as a mask over the moves' targets (bit k: move k's target), for the one-load-per-neighbour test;
  /// empty unless every box cell is a target and there are at most 64 moves.
  std::vector<std::uint64_t> box_mask;
  /// With box_mask, the targets by rows along the first axis, for reading their occupancy three bits at a time: row r
  /// holds the targets whose offset off the first axis is row_offset[r], and row_masks[8 r + p] is the mask over the
  /// moves of those of its targets whose cells are set in p (bit j + 1 of p: the cell at row_offset[r] + j, j = -1,
  /// 0, 1).
  std::vector<std::int64_t> row_offset;
  std::vector<std::uint64_t> row_masks;  ///< 8 per row
};
/// The index offsets of `moves` on a grid of `shape`.
MoveOffsets move_offsets(const GridMoves& moves, const std::vector<int>& shape);

/// The length of the shortest path between two cells `diff` apart (absolute differences, one per axis; may be
/// reordered in place) on an obstacle-free grid of `D` axes: with all moves the D-dimensional octile distance — the
/// differences sorted d_1 >= ... >= d_D cost sum_k d_k (sqrt(k) - sqrt(k - 1)) — and with axis moves the Manhattan one.
/// Both are shortest-path metrics, so heuristics built on them are admissible and consistent.
inline double free_grid_distance(int* diff, int D, bool chebyshev) {
  // sqrt(k + 1) - sqrt(k): the octile distance's weights.
  static constexpr double kOctileStep[kernel::kMaxGridDimensions] = {1.0,
                                                                     0.41421356237309515,
                                                                     0.31783724519578205,
                                                                     0.2679491924311228,
                                                                     0.2360679774997898,
                                                                     0.21342176528338808,
                                                                     0.19626156828141283,
                                                                     0.18267581368159957};
  double h = 0;
  if (!chebyshev) {
    for (int d = 0; d < D; ++d) h += diff[d];
    return h;
  }
  if (D == 3) {
    // Sorted by min and max, without the sort's swaps: their 4-byte stores reloaded as 8-byte pairs stalled on store
    // forwarding (a third of plain A*'s time with this heuristic).  The same sum in the same order as below.
    const int hi = std::max({diff[0], diff[1], diff[2]}), lo = std::min({diff[0], diff[1], diff[2]});
    const int mid = diff[0] + diff[1] + diff[2] - hi - lo;
    h += hi * kOctileStep[0];
    h += mid * kOctileStep[1];
    h += lo * kOctileStep[2];
    return h;
  }
  for (int i = 1; i < D; ++i)  // insertion sort, largest first: D <= 8
    for (int j = i; j > 0 && diff[j] > diff[j - 1]; --j) std::swap(diff[j], diff[j - 1]);
  for (int k = 0; k < D; ++k) h += diff[k] * kOctileStep[k];
  return h;
}

/// The signature increment of the segment between the centres of cells a and b (cell i's centre is i + 0.5).
SparseSignature cell_segment_increment(const EdgeIncrements& edges, const std::vector<int>& a,
                                       const std::vector<int>& b);
/// The same for the cells of indices v and u of a grid of `shape` (first axis fastest, at most
/// kernel::kMaxGridDimensions + 1 axes: a time grid's), from the indices alone — no coordinate vectors, so an edge
/// that crosses nothing allocates nothing.
SparseSignature cell_segment_increment(const EdgeIncrements& edges, const std::vector<int>& shape, std::uint32_t v,
                                       std::uint32_t u);
/// The increments of the segments from the centre of cell v (an index of a grid of `shape`, as above) to the centres
/// of the cells v + offsets[i] (offsets: `count` cell differences of shape.size() entries each, one after another),
/// into out[0 .. count): the same as cell_segment_increment for each, as one fan (EdgeIncrements::fan: one
/// shadow-index query for all of them) — how the grid spaces label a near cell's moves.  Thread-safe.
void cell_fan_increments(const EdgeIncrements& edges, const std::vector<int>& shape, std::uint32_t v,
                         const int* offsets, std::size_t count, std::vector<SparseSignature>& out);

/// A D-dimensional occupancy grid as a Space (space.hpp): vertex = cell index (first axis fastest); edge labels
/// from a (D-2)-cycle skeleton by the kernel (EdgeIncrements), computed on first use or up front.
class GridSpaceND {
 public:
  using Vertex = std::uint32_t;  ///< the cell index of kernel::GridND

  /// Edge signatures by `kind` with attempt `attempt` (shadow direction or base point); a search that meets an
  /// edge in special position for it throws kernel::DegenerateDirection, and the caller retries with the next
  /// attempt (lifted_astar_grid does).  The grid is shared, the skeleton copied.
  /// `shadow_cells` (exact labels only): decide by the predicates only the edges at the cells near the shadow
  /// (ShadowCells), the others being 0 by construction; false queries the shadow index for every edge (the
  /// per-edge route, kept for comparison).
  GridSpaceND(std::shared_ptr<const kernel::GridND> grid, const kernel::Chain& skeleton, bool chebyshev,
              double resolution, int attempt = 0, EdgeSignatureKind kind = EdgeSignatureKind::Exact,
              bool shadow_cells = true);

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
  std::size_t crossing_edges() const;
  /// Exact labels: the cells near the shadow, the only ones whose edges are decided by the predicates (every other
  /// edge is 0 by construction); null for phi labels.
  const ShadowCells* shadow_cells() const { return near_ ? &near_->cells() : nullptr; }

  /// Frame hook (signature_frame.hpp): the skeleton the labels count.
  const kernel::Chain& skeleton() const { return edges_.skeleton(); }
  /// Frame hook: the centre of cell v (i + 0.5 on each axis), where its edges are labelled from.
  Eigen::VectorXd point(Vertex v) const;
  /// Frame hook: paths run between the centres of the start and goal cells.
  std::pair<Eigen::VectorXd, Eigen::VectorXd> frame_ends(Vertex start, Vertex goal) const {
    return {point(start), point(goal)};
  }
  /// Frame hook: this space's labels of the polyline's segments (any points, not only cell centres).
  SparseSignature polyline_labels(const Eigen::MatrixXd& points) const { return edges_.polyline(points); }

  /// Space concept: the allowed moves from v, f(u, cost), without signatures.
  template <class F>
  void for_each_move(Vertex v, F&& f) const {
    moves(v, [&](Vertex u, double cost, std::size_t) { f(u, cost); });
  }
  /// Space concept: f(u, cost, increment) for every move v -> u allowed by the box rule.
  template <class F>
  void for_each_neighbor(Vertex v, F&& f) const {
    if (near_)  // exact labels, looked up once per cell (NearShadowLabels::for_each_labelled)
      near_->for_each_labelled(
          v, [&](auto&& g) { moves(v, g); }, [&](std::size_t o, Vertex u) { return increment(v, o, u); }, f);
    else
      moves(v, [&](Vertex u, double cost, std::size_t o) { f(u, cost, increment(v, o, u)); });
  }
  /// Space concept: the exact cost-to-go (exact_cost_to_go) as heuristic; nullptr: Euclidean.
  void set_cost_to_go(CostToGo h) {
    cost_to_go_ = std::move(h);
    cost_to_go_data_ = cost_to_go_ ? cost_to_go_->data() : nullptr;
  }

  /// Space concept: the exact cost-to-go when installed, else the cost on the grid without obstacles (octile or
  /// Manhattan) times the resolution.
  double heuristic(Vertex v, Vertex goal) const {
    return cost_to_go_data_ ? cost_to_go_data_[v] : free_grid_cost(v, goal);
  }
  /// Space concept: starts fetching the entries of a table indexed by vertex (vertex_count() entries) that v's
  /// moves will read, the rows of its neighbours: the exact cost-to-go asks for it a dozen expansions ahead.  Nothing
  /// where the moves are not kept by rows (more than 64 moves: D > 3 with all moves).
  void prefetch_move_targets(Vertex v, const double* table) const {
    const auto n = static_cast<std::int64_t>(grid_->size());
    for (const std::int64_t r : row_offset_) {
      const std::int64_t i = static_cast<std::int64_t>(v) + r;
      if (i >= 0 && i < n) kernel::prefetch(table + i);
    }
  }
  /// Space concept: starts fetching v's entry of the cost-to-go (the search asks for it a few moves later).
  void prefetch_heuristic(Vertex v) const {
    if (cost_to_go_data_) kernel::prefetch(cost_to_go_data_ + v);
  }

 private:
  // The cost on the grid without obstacles (free_grid_distance) times the resolution; apart from heuristic() so that
  // the table lookup inlines into the search's loop.
  double free_grid_cost(Vertex v, Vertex goal) const {
    int diff[kernel::kMaxGridDimensions];
    std::uint32_t a = v, b = goal;
    const int D = dims();
    for (int d = 0; d < D; ++d) {
      std::uint32_t ca, cb;
      axis_[d].divide(a, a, ca);
      axis_[d].divide(b, b, cb);
      diff[d] = std::abs(static_cast<int>(ca) - static_cast<int>(cb));
    }
    return free_grid_distance(diff, D, chebyshev_) * resolution_;
  }

  // f(u, cost, move index) for every move allowed by the box rule, from a free cell.  Cells away from the grid's
  // faces (the usual case) test the box by index offsets alone; the others check each box cell's coordinates.
  template <class F>
  void moves(Vertex v, F&& f) const {
    if (grid_->occupied[v]) return;  // no moves out of an obstacle: the moves are symmetric between free cells
    const int D = dims();
    int c[kernel::kMaxGridDimensions];
    bool interior = true;
    {
      std::uint32_t r = v;
      for (int d = 0; d < D; ++d) {
        std::uint32_t cd;
        axis_[d].divide(r, r, cd);
        c[d] = static_cast<int>(cd);
        interior = interior && c[d] > 0 && c[d] + 1 < grid_->shape[d];
      }
    }
    const kernel::BitVector& occ = grid_->occupied;
    const detail::BoxRuleTables tables{moves_.boxes, box_offsets_, box_begin_, box_mask_, row_offset_, row_masks_};
    detail::for_each_box_rule_move(
        v, c, D, grid_->shape, interior, tables, [&](std::size_t w) { return occ.bits_from(w); },
        [&](std::size_t w) { return static_cast<bool>(occ[w]); },
        [&](std::size_t o) {
          f(static_cast<Vertex>(static_cast<std::int64_t>(v) + move_offset_[o]), moves_.lengths[o] * resolution_, o);
        });
  }

  std::uint32_t increment(Vertex v, std::size_t o, Vertex u) const;
  // Exact labels, near cell v: emit(o, u, increment) for its moves to near cells for which wanted(o, u) holds, by
  // cell_fan_increments.
  template <class Wanted, class Emit>
  void label_near_moves(Vertex v, Wanted&& wanted, Emit&& emit) const;

  std::shared_ptr<const kernel::GridND> grid_;
  bool chebyshev_ = true;
  mutable SignatureTable table_;
  EdgeIncrements edges_;
  double resolution_;
  GridMoves moves_;
  std::vector<std::int64_t> move_offset_;  // per move: the index difference u - v
  std::vector<std::int64_t> box_offsets_;  // the box cells' index differences, move after move
  std::vector<std::size_t> box_begin_;     // move o's box cells: box_offsets_[box_begin_[o] .. box_begin_[o + 1])
  std::vector<std::size_t> reverse_;       // per move: the index of the opposite move
  std::vector<std::uint64_t> box_mask_;    // per move: its box cells as a mask over the move targets (<= 64 moves)
  std::vector<std::int64_t> row_offset_;   // MoveOffsets::row_offset and row_masks: the targets by rows
  std::vector<std::uint64_t> row_masks_;
  kernel::AxisDividers axis_;                             // per axis: division by its length (cell coordinates)
  mutable detail::EdgeLabelStore labels_;                 // phi labels: edge vertex * moves + offset
  mutable std::optional<detail::NearShadowLabels> near_;  // exact labels: the moves of the cells near the shadow
  CostToGo cost_to_go_;
  const double* cost_to_go_data_ = nullptr;  // cost_to_go_'s entries, read once per neighbour by the search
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
        return std::make_unique<GridSpaceND>(grid, skeleton, chebyshev, resolution, attempt, options.signatures,
                                             options.shadow_cells);
      },
      grid->index(start), grid->index(goal), query, bounds, options, "grid", visitor, prepare);
}

}  // namespace hsig::search
