#include "hsig/search/time_grid_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hsig/kernel/exact.hpp"

namespace hsig::search {

TimeGridSpace::TimeGridSpace(std::shared_ptr<const kernel::GridND> grid, const kernel::Chain& skeleton,
                             double time_cost, int attempt, EdgeSignatureKind kind, bool shadow_cells)
    : grid_(std::move(grid)), edges_(skeleton, kind, attempt), time_cost_(time_cost) {
  if (!grid_) throw kernel::InputError("TimeGridSpace: no grid");
  if (!(time_cost >= 0) || !std::isfinite(time_cost))
    throw kernel::InputError("the time cost must be finite and non-negative");
  if (grid_->size() >= 0xFFFFFFFFull) throw kernel::LimitExceeded("space-time grid too large for 32-bit vertex ids");
  const int D = dims(), S = D - 1;
  if (S < 1) throw kernel::InputError("time grids need at least one spatial axis");
  if (S > kernel::kMaxGridDimensions)
    throw kernel::InputError("time grids have at most " + std::to_string(kernel::kMaxGridDimensions) +
                             " spatial axes, not " + std::to_string(S));
  if (skeleton.dimension != D)
    throw kernel::InputError("the skeleton is in R^" + std::to_string(skeleton.dimension) +
                             " but the space-time grid is " + std::to_string(D) + "-dimensional");
  moves_ = grid_moves(S, true, true, true);
  axis_ = kernel::AxisDividers(grid_->shape, "TimeGridSpace");
  layer_ = 1;
  for (int d = 0; d < S; ++d) layer_ *= static_cast<std::size_t>(grid_->shape[d]);
  layer_divider_ = kernel::IndexDivider(static_cast<std::uint32_t>(layer_));
  MoveOffsets offsets = move_offsets(moves_, grid_->shape);  // spatial offsets: the moves have S axes
  move_offset_ = std::move(offsets.target);
  for (auto& x : move_offset_) x += static_cast<std::int64_t>(layer_);  // every move advances one time step
  box_offsets_ = std::move(offsets.box);
  box_begin_ = std::move(offsets.box_begin);
  box_mask_ = std::move(offsets.box_mask);
  row_offset_ = std::move(offsets.row_offset);
  row_masks_ = std::move(offsets.row_masks);
  if (kind == EdgeSignatureKind::Exact && shadow_cells) {
    near_.emplace(ShadowCells(grid_->shape, skeleton, kernel::shadow_direction(D, attempt)), moves_.offsets.size());
  } else {
    labels_.reset(grid_->size() * moves_.offsets.size());
  }
}

template <class Wanted, class Emit>
void TimeGridSpace::label_near_steps(Vertex v, Wanted&& wanted, Emit&& emit) const {
  // Scratch kept per thread (the up-front labelling runs cells on several threads).
  thread_local std::vector<std::size_t> to_near;
  thread_local std::vector<int> offsets;
  thread_local std::vector<SparseSignature> increments;
  to_near.clear();
  offsets.clear();
  moves(v, [&](Vertex u, double, std::size_t o) {
    if (!wanted(o)) return;
    // A step to a cell away from the shadow crosses nothing (both ends of a crossing step are near).
    if (!near_->near(u)) return emit(o, SparseSignature{});
    to_near.push_back(o);
    offsets.insert(offsets.end(), moves_.offsets[o].begin(), moves_.offsets[o].end());
    offsets.push_back(1);  // every step advances one time step
  });
  if (to_near.empty()) return;
  cell_fan_increments(edges_, grid_->shape, v, offsets.data(), to_near.size(), increments);
  for (std::size_t i = 0; i < to_near.size(); ++i) emit(to_near[i], std::move(increments[i]));
}

std::uint32_t TimeGridSpace::segment_increment(Vertex a, Vertex b) const {
  return table_.add_increment(cell_segment_increment(edges_, grid_->shape, a, b));
}

void TimeGridSpace::precompute_increments(int threads) {
  if (near_) {
    // A step v -> u crossing the shadow has both ends near it: a step to a cell away from it crosses nothing.
    near_->precompute(threads, table_, [&](Vertex v, auto&& emit) {
      if (grid_->occupied[v]) return;
      label_near_steps(
          v, [](std::size_t) { return true; },
          [&](std::size_t o, SparseSignature&& inc) { emit(v, o, std::move(inc)); });
    });
    return;
  }
  detail::precompute_edge_labels(
      grid_->size(), moves_.offsets.size(), threads, table_, labels_, [&](std::size_t i, auto&& emit) {
        const auto v = static_cast<Vertex>(i);
        if (grid_->occupied[i]) return;
        moves(v, [&](Vertex u, double, std::size_t o) { emit(o, cell_segment_increment(edges_, grid_->shape, v, u)); });
      });
}

std::uint32_t TimeGridSpace::increment(Vertex v, std::size_t o, Vertex u) const {
  if (near_) {
    if (!near_->near(v)) return 0;  // far from the shadow: no crossing, by construction (ShadowCells)
    std::uint32_t& id = near_->slot(v, o);
    if (id == detail::EdgeLabelStore::kUnknown) {
      // All of v's undecided steps at once (the search asks for each of them in this expansion).
      std::uint32_t* ids = near_->slots(v);
      label_near_steps(
          v, [&](std::size_t m) { return ids[m] == detail::EdgeLabelStore::kUnknown; },
          [&](std::size_t m, SparseSignature&& inc) { ids[m] = table_.add_increment(inc); });
      if (id == detail::EdgeLabelStore::kUnknown)
        throw std::logic_error("TimeGridSpace: a step the cell does not list");
    }
    return id;
  }
  const std::uint64_t key = static_cast<std::uint64_t>(v) * moves_.offsets.size() + o;
  const std::uint32_t known = labels_.find(key);
  if (known != detail::EdgeLabelStore::kUnknown) return known;
  const std::uint32_t id = segment_increment(v, u);
  labels_.set(key, id);
  return id;
}

Eigen::VectorXd TimeGridSpace::point(Vertex v) const {
  const std::vector<int> c = grid_->cell(v);
  Eigen::VectorXd p(static_cast<Eigen::Index>(c.size()));
  for (std::size_t d = 0; d < c.size(); ++d) p(static_cast<Eigen::Index>(d)) = c[d] + 0.5;
  return p;
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> TimeGridSpace::frame_ends(Vertex start, Vertex goal) const {
  const auto last = static_cast<Vertex>(goal % layer_ + (grid_->shape[dims() - 1] - 1) * layer_);
  return {point(start), point(last)};
}

std::uint32_t TimeGridSpace::goal_increment(Vertex v) const {
  // The same position at the last time step.
  const auto last = static_cast<Vertex>(v % layer_ + (grid_->shape[dims() - 1] - 1) * layer_);
  if (last == v) return 0;
  return segment_increment(v, last);
}

SpaceSearch<TimeGridSpace> lifted_astar_time(std::shared_ptr<const kernel::GridND> grid, const kernel::Chain& skeleton,
                                             double time_cost, const std::vector<int>& start_cell,
                                             const std::vector<int>& goal_cell, const ClassQuery& query,
                                             const SearchBounds& bounds, const BaseGraphOptions& options,
                                             FunctionVisitor visitor) {
  const std::size_t S = grid->shape.size() - 1;
  if (start_cell.size() != S || goal_cell.size() != S)
    throw kernel::InputError("start and goal need " + std::to_string(S) + " spatial coordinates");
  std::vector<int> start = start_cell, goal = goal_cell;
  start.push_back(0);
  goal.push_back(0);
  if (!grid->free(start)) throw kernel::InputError("the start is outside the space or inside an obstacle at step 0");
  if (!grid->inside(goal)) throw kernel::InputError("the goal is outside the space");
  return lifted_astar_attempts<TimeGridSpace>(
      [&](int attempt) {
        return std::make_unique<TimeGridSpace>(grid, skeleton, time_cost, attempt, options.signatures,
                                               options.shadow_cells);
      },
      grid->index(start), grid->index(goal), query, bounds, options, "space-time grid", visitor);
}

}  // namespace hsig::search
