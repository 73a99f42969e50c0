#include "hsig/search/time_grid_space.hpp"

#include <algorithm>
#include <cmath>

#include "hsig/kernel/exact.hpp"
#include "hsig/search/detail/parallel.hpp"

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
  if (skeleton.dimension != D)
    throw kernel::InputError("the skeleton is in R^" + std::to_string(skeleton.dimension) +
                             " but the space-time grid is " + std::to_string(D) + "-dimensional");
  moves_ = grid_moves(S, true, true, true);
  if (kind == EdgeSignatureKind::Exact && shadow_cells) {
    near_ = std::make_unique<ShadowCells>(grid_->shape, skeleton, kernel::shadow_direction(D, attempt));
    near_labels_.assign(near_->count() * moves_.offsets.size(), detail::EdgeLabelStore::kUnknown);
  } else {
    labels_.reset(grid_->size() * moves_.offsets.size());
  }
}

std::uint32_t TimeGridSpace::segment_increment(const std::vector<int>& a, const std::vector<int>& b) const {
  return table_.add_increment(cell_segment_increment(edges_, a, b));
}

void TimeGridSpace::precompute_increments(int threads) {
  if (near_) {
    // Only the cells near the shadow (a step v -> u crossing it has both ends there): their steps in parallel, the
    // ids registered serially in cell order.
    std::vector<std::uint32_t> cells;
    cells.reserve(near_->count());
    near_->for_each([&](std::uint32_t c) { cells.push_back(c); });
    const std::size_t M = moves_.offsets.size();
    const std::size_t chunks = std::max<std::size_t>(1, std::min<std::size_t>(cells.size(), 64 * std::max(1, threads)));
    std::vector<std::vector<std::pair<std::size_t, SparseSignature>>> found(chunks);
    detail::parallel_for_chunks(chunks, threads, [&](std::size_t k0, std::size_t k1) {
      for (std::size_t k = k0; k < k1; ++k)
        for (std::size_t i = cells.size() * k / chunks; i < cells.size() * (k + 1) / chunks; ++i) {
          if (grid_->occupied[cells[i]]) continue;
          const std::vector<int> a = cell(cells[i]);
          moves(cells[i], [&](Vertex, double, std::size_t o, const std::vector<int>& b) {
            SparseSignature inc = cell_segment_increment(edges_, a, b);
            if (inc.empty())
              near_labels_[i * M + o] = 0;
            else
              found[k].emplace_back(i * M + o, std::move(inc));
          });
        }
    });
    for (const auto& part : found)
      for (const auto& [j, inc] : part) near_labels_[j] = table_.add_increment(inc);
    return;
  }
  detail::precompute_edge_labels(grid_->size(), moves_.offsets.size(), threads, table_, labels_,
                                 [&](std::size_t i, auto&& emit) {
                                   const auto v = static_cast<Vertex>(i);
                                   if (grid_->occupied[i]) return;
                                   const std::vector<int> a = cell(v);
                                   moves(v, [&](Vertex, double, std::size_t o, const std::vector<int>& b) {
                                     emit(o, cell_segment_increment(edges_, a, b));
                                   });
                                 });
}

std::uint32_t TimeGridSpace::increment(Vertex v, std::size_t o, const std::vector<int>& b) const {
  if (near_) {
    if (!near_->contains(v)) return 0;  // far from the shadow: no crossing, by construction (ShadowCells)
    std::uint32_t& id = near_labels_[near_->rank(v) * moves_.offsets.size() + o];
    if (id == detail::EdgeLabelStore::kUnknown) id = segment_increment(cell(v), b);
    return id;
  }
  const std::uint64_t key = static_cast<std::uint64_t>(v) * moves_.offsets.size() + o;
  const std::uint32_t known = labels_.find(key);
  if (known != detail::EdgeLabelStore::kUnknown) return known;
  const std::uint32_t id = segment_increment(cell(v), b);
  labels_.set(key, id);
  return id;
}

std::uint32_t TimeGridSpace::goal_increment(Vertex v) const {
  std::vector<int> a = cell(v), b = a;
  b[dims() - 1] = grid_->shape[dims() - 1] - 1;
  if (a == b) return 0;
  return segment_increment(a, b);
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
