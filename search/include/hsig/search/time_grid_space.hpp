// Time-directed grids (X-Y-T, X-Y-Z-T): a spatial grid over T time steps with moving obstacles.  Every move
// advances time by one step (staying put is waiting); a move is allowed when the spatial box it spans is free at
// both its times.  The goal is a position reached at any time: goal states are closed along time to the last step
// at the goal position, so signatures of paths arriving at different times compare as homology classes.
// Coordinates: cell centres (i + 0.5) on every axis, time last; the skeleton (a (D-2)-cycle in R^D, D = S + 1) is
// in the same units and closes outside the time range (docs/design.md §3).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"
#include "hsig/kernel/index_divider.hpp"
#include "hsig/search/attempts.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/detail/box_rule_moves.hpp"
#include "hsig/search/detail/edge_label_store.hpp"
#include "hsig/search/grid_space_nd.hpp"
#include "hsig/search/shadow_cells.hpp"
#include "hsig/search/signature_table.hpp"

namespace hsig::search {

/// A space-time grid (time last) as a Space (space.hpp): moves advance time by one step, the goal is a position
/// at any time (a goal set), edge labels from a (D-2)-cycle skeleton in space-time.
class TimeGridSpace {
 public:
  using Vertex = std::uint32_t;  ///< the cell index of kernel::GridND (time the last axis)

  /// grid.shape = spatial shape + {T}; time_cost >= 0 (finite) is added to every step (waiting included).
  /// `attempt`: shadow direction (exact signatures) or base point (phi), as for GridSpaceND.  The grid is shared,
  /// the skeleton copied.
  /// `shadow_cells`: as for GridSpaceND.
  TimeGridSpace(std::shared_ptr<const kernel::GridND> grid, const kernel::Chain& skeleton, double time_cost,
                int attempt, EdgeSignatureKind kind = EdgeSignatureKind::Exact, bool shadow_cells = true);

  /// Space concept: the table the increment ids belong to.
  SignatureTable& table() const { return table_; }
  /// The space-time grid the space searches.
  const kernel::GridND& grid() const { return *grid_; }
  /// Space concept: one vertex per space-time cell.
  std::size_t vertex_count() const { return grid_->size(); }
  /// D = spatial axes + 1.
  int dims() const { return static_cast<int>(grid_->shape.size()); }
  /// The vertex of a space-time cell (inside the grid).
  Vertex vertex(const std::vector<int>& c) const { return grid_->index(c); }
  /// The space-time cell of a vertex.
  std::vector<int> cell(Vertex v) const { return grid_->cell(v); }
  /// True when the space-time cell is inside the grid and not an obstacle.
  bool free(const std::vector<int>& c) const { return grid_->free(c); }
  /// Labels every step now, on `threads` threads; only steps that cross something are stored.
  void precompute_increments(int threads);
  /// Exact labels: the space-time cells near the shadow (every other cell's steps are 0 by construction); null for
  /// phi labels.
  const ShadowCells* shadow_cells() const { return near_ ? &near_->cells() : nullptr; }

  /// Frame hook (signature_frame.hpp): the space-time skeleton the labels count.
  const kernel::Chain& skeleton() const { return edges_.skeleton(); }
  /// Frame hook: the centre of space-time cell v (i + 0.5 on each axis, time last).
  Eigen::VectorXd point(Vertex v) const;
  /// Frame hook: paths run from the start cell's centre to the goal position's centre at the last step, where
  /// goal_increment closes every goal state to.
  std::pair<Eigen::VectorXd, Eigen::VectorXd> frame_ends(Vertex start, Vertex goal) const;
  /// Frame hook: this space's labels of the polyline's segments.
  SparseSignature polyline_labels(const Eigen::MatrixXd& points) const { return edges_.polyline(points); }

  /// Space concept: the allowed steps from v, f(u, cost), without signatures.
  template <class F>
  void for_each_move(Vertex v, F&& f) const {
    moves(v, [&](Vertex u, double cost, std::size_t) { f(u, cost); });
  }
  /// Space concept: f(u, cost, increment) for every allowed step v -> u (waiting included).
  template <class F>
  void for_each_neighbor(Vertex v, F&& f) const {
    if (near_)  // exact labels, looked up once per cell, as in GridSpaceND (NearShadowLabels::for_each_labelled)
      near_->for_each_labelled(
          v, [&](auto&& g) { moves(v, g); }, [&](std::size_t o, Vertex u) { return increment(v, o, u); }, f);
    else
      moves(v, [&](Vertex u, double cost, std::size_t o) { f(u, cost, increment(v, o, u)); });
  }
  /// Space concept: the exact cost-to-go to the goal position at any time (exact_cost_to_go; it sees the moving
  /// obstacles) as heuristic; nullptr: the lower bound of heuristic().
  void set_cost_to_go(CostToGo h) { cost_to_go_ = std::move(h); }

  /// Space concept: the exact cost-to-go when installed, else the shortest spatial path without obstacles (the
  /// octile distance of the 3^S - 1 moves) plus the time cost of the fewest steps (the Chebyshev distance): each a
  /// shortest-path metric of the moves, so the sum is admissible and consistent.
  double heuristic(Vertex v, Vertex goal) const {
    if (cost_to_go_) return (*cost_to_go_)[v];
    int diff[kernel::kMaxGridDimensions];
    std::uint32_t a = v, b = goal;
    const int S = dims() - 1;
    int cheb = 0;
    for (int d = 0; d < S; ++d) {
      std::uint32_t ca, cb;
      axis_[d].divide(a, a, ca);
      axis_[d].divide(b, b, cb);
      diff[d] = std::abs(static_cast<int>(ca) - static_cast<int>(cb));
      cheb = std::max(cheb, diff[d]);
    }
    return free_grid_distance(diff, S, true) + time_cost_ * cheb;
  }
  /// Space concept: starts fetching v's cost-to-go entry, when a table is installed.
  void prefetch_heuristic(Vertex v) const {
    if (cost_to_go_) kernel::prefetch(cost_to_go_->data() + v);
  }
  /// Space concept (goal set): v is at the goal's spatial cell, at any time.
  bool is_goal(Vertex v, Vertex goal) const { return layer_divider_.remainder(v) == layer_divider_.remainder(goal); }
  /// Space concept: the increment of the closing segment from a goal state's time to the last time step at the
  /// same position, so that paths arriving at different times compare as homology classes.
  std::uint32_t goal_increment(Vertex v) const;

 private:
  // f(u, cost, move index) for every allowed step (waiting included): the spatial box the move spans must be free
  // at t and at t + 1.  By index offsets (a step in time is one spatial layer on); cells on the space's faces also
  // check each box cell's coordinates.
  template <class F>
  void moves(Vertex v, F&& f) const {
    const int D = dims(), S = D - 1;
    int c[kernel::kMaxGridDimensions + 1] = {};
    bool interior = true;
    std::uint32_t r = v;
    for (int d = 0; d < D; ++d) {
      std::uint32_t cd;
      axis_[d].divide(r, r, cd);
      c[d] = static_cast<int>(cd);
      if (d < S) interior = interior && c[d] > 0 && c[d] + 1 < grid_->shape[d];
    }
    if (c[S] + 1 >= grid_->shape[S]) return;
    const kernel::BitVector& occ = grid_->occupied;
    // A box cell blocks the step when it is occupied at t or at t + 1 (one spatial layer on).
    const detail::BoxRuleTables tables{moves_.boxes, box_offsets_, box_begin_, box_mask_, row_offset_, row_masks_};
    detail::for_each_box_rule_move(
        v, c, S, grid_->shape, interior, tables,
        [&](std::size_t w) { return occ.bits_from(w) | occ.bits_from(w + layer_); },
        [&](std::size_t w) { return occ[w] || occ[w + layer_]; },
        [&](std::size_t o) {
          f(static_cast<Vertex>(static_cast<std::int64_t>(v) + move_offset_[o]), moves_.lengths[o] + time_cost_, o);
        });
  }
  std::uint32_t segment_increment(Vertex a, Vertex b) const;  // the id of the segment between cell centres
  std::uint32_t increment(Vertex v, std::size_t o, Vertex u) const;
  // Exact labels, near cell v: emit(o, increment) for its steps o with wanted(o) (0 for steps to cells away from
  // the shadow), by cell_fan_increments.
  template <class Wanted, class Emit>
  void label_near_steps(Vertex v, Wanted&& wanted, Emit&& emit) const;

  std::shared_ptr<const kernel::GridND> grid_;
  mutable SignatureTable table_;
  EdgeIncrements edges_;
  double time_cost_;
  GridMoves moves_;        // spatial moves, waiting (all zero) included; boxes include the origin (checked at t + 1)
  std::size_t layer_ = 1;  // cells per time step (the spatial grid's size)
  kernel::IndexDivider layer_divider_;     // division by layer_ (a vertex's position)
  kernel::AxisDividers axis_;              // per axis, time last: division by its length
  std::vector<std::int64_t> move_offset_;  // index offset of move o: its spatial offset plus one layer
  std::vector<std::int64_t> box_offsets_;  // index offsets of the box cells of every move, at time t
  std::vector<std::size_t> box_begin_;     // move o's box cells: box_offsets_[box_begin_[o] .. box_begin_[o + 1])
  std::vector<std::uint64_t> box_mask_;    // move o's box cells as a mask over the moves' targets (<= 64 moves)
  std::vector<std::int64_t> row_offset_;   // MoveOffsets::row_offset and row_masks: the spatial targets by rows
  std::vector<std::uint64_t> row_masks_;
  mutable detail::EdgeLabelStore labels_;                 // phi labels: step vertex * moves + move
  mutable std::optional<detail::NearShadowLabels> near_;  // exact labels: the steps of the cells near the shadow
  CostToGo cost_to_go_;
};

/// The lifted search on a time-directed grid with shadow-direction retry: start is a spatial cell at step 0, the
/// goal a spatial cell reached at any step.  Throws kernel::InputError when the start is not free at step 0 or
/// the goal is outside the space.
SpaceSearch<TimeGridSpace> lifted_astar_time(std::shared_ptr<const kernel::GridND> grid, const kernel::Chain& skeleton,
                                             double time_cost, const std::vector<int>& start_cell,
                                             const std::vector<int>& goal_cell, const ClassQuery& query,
                                             const SearchBounds& bounds, const BaseGraphOptions& options = {},
                                             FunctionVisitor visitor = {});

}  // namespace hsig::search
