// Time-directed grids (X-Y-T, X-Y-Z-T): a spatial grid over T time steps with moving obstacles.  Every move
// advances time by one step (staying put is waiting); a move is allowed when the spatial box it spans is free at
// both its times.  The goal is a position reached at any time: goal states are closed along time to the last step
// at the goal position, so signatures of paths arriving at different times compare as homology classes.
// Coordinates: cell centres (i + 0.5) on every axis, time last; the skeleton (a (D-2)-cycle in R^D, D = S + 1) is
// in the same units and closes outside the time range (DESIGN.md §3).
#pragma once

#include <cmath>
#include <optional>
#include <unordered_map>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"
#include "hsig/search/attempts.hpp"
#include "hsig/search/cost_to_go.hpp"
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

  /// Space concept: the allowed steps from v, f(u, cost), without signatures.
  template <class F>
  void for_each_move(Vertex v, F&& f) const {
    moves(v, [&](Vertex u, double cost, std::size_t, const std::vector<int>&) { f(u, cost); });
  }
  /// Space concept: f(u, cost, increment) for every allowed step v -> u (waiting included).
  template <class F>
  void for_each_neighbor(Vertex v, F&& f) const {
    moves(v,
          [&](Vertex u, double cost, std::size_t o, const std::vector<int>& cu) { f(u, cost, increment(v, o, cu)); });
  }
  /// Space concept: the exact cost-to-go to the goal position at any time (exact_cost_to_go; it sees the moving
  /// obstacles) as heuristic; nullptr: the lower bound of heuristic().
  void set_cost_to_go(CostToGo h) { cost_to_go_ = std::move(h); }

  /// Space concept: the exact cost-to-go when installed, else the spatial distance plus the time cost of the
  /// fewest steps.
  double heuristic(Vertex v, Vertex goal) const {
    if (cost_to_go_) return (*cost_to_go_)[v];
    const auto a = cell(v), b = cell(goal);
    double s = 0;
    int cheb = 0;
    for (int d = 0; d + 1 < dims(); ++d) {
      s += double(a[d] - b[d]) * double(a[d] - b[d]);
      cheb = std::max(cheb, std::abs(a[d] - b[d]));
    }
    return std::sqrt(s) + time_cost_ * cheb;
  }
  /// Space concept (goal set): v is at the goal's spatial cell, at any time.
  bool is_goal(Vertex v, Vertex goal) const {
    const auto a = cell(v), b = cell(goal);
    for (int d = 0; d + 1 < dims(); ++d)
      if (a[d] != b[d]) return false;
    return true;
  }
  /// Space concept: the increment of the closing segment from a goal state's time to the last time step at the
  /// same position, so that paths arriving at different times compare as homology classes.
  std::uint32_t goal_increment(Vertex v) const;

 private:
  // f(u, cost, move index, cell of u) for every allowed step (waiting included).
  template <class F>
  void moves(Vertex v, F&& f) const {
    const std::vector<int> c = cell(v);
    const int S = dims() - 1;
    if (c[S] + 1 >= grid_->shape[S]) return;
    std::vector<int> p(c.size()), u(c.size());
    for (std::size_t o = 0; o < moves_.offsets.size(); ++o) {
      bool ok = true;
      for (const auto& sub : moves_.boxes[o]) {
        p = c;
        for (int d = 0; d < S; ++d) p[d] += sub[d];
        if (!free(p)) ok = false;  // at time t
        p[S] += 1;
        if (!free(p)) ok = false;  // at time t + 1
        if (!ok) break;
      }
      if (!ok) continue;
      u = c;
      for (int d = 0; d < S; ++d) u[d] += moves_.offsets[o][d];
      u[S] += 1;
      f(vertex(u), moves_.lengths[o] + time_cost_, o, u);
    }
  }
  std::uint32_t segment_increment(const std::vector<int>& a, const std::vector<int>& b) const;
  std::uint32_t increment(Vertex v, std::size_t o, const std::vector<int>& b) const;

  std::shared_ptr<const kernel::GridND> grid_;
  mutable SignatureTable table_;
  EdgeIncrements edges_;
  double time_cost_;
  GridMoves moves_;  // spatial moves, waiting (all zero) included; boxes include the origin (checked at t + 1)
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
