#include "hsig/search/time_grid.hpp"

#include "hsig/search/lifted_astar.hpp"

#include <algorithm>

namespace hsig::search {

TimeGridSpace::TimeGridSpace(const GridND& grid, const Chain& skeleton, SignatureTable& table, double time_cost,
                             int attempt, EdgeSignatureKind kind)
    : grid_(grid), table_(table), edges_(skeleton, kind, attempt), time_cost_(time_cost) {
  const int D = dims(), S = D - 1;
  if (S < 1) throw InputError("time grids need at least one spatial axis");
  if (skeleton.dimension != D)
    throw InputError("the skeleton is in R^" + std::to_string(skeleton.dimension) + " but the space-time grid is " +
                     std::to_string(D) + "-dimensional");
  moves_ = grid_moves(S, true, true, true);
  labels_.reset(grid.size() * moves_.offsets.size());
}

std::uint32_t TimeGridSpace::segment_increment(const std::vector<int>& a, const std::vector<int>& b) const {
  return table_.add_increment(cell_segment_increment(edges_, a, b));
}

void TimeGridSpace::precompute_increments(int threads) {
  precompute_edge_labels(grid_.size(), moves_.offsets.size(), threads, table_, labels_,
                         [&](std::size_t i, auto&& emit) {
                           const auto v = static_cast<Vertex>(i);
                           if (grid_.occupied[i]) return;
                           const std::vector<int> a = cell(v);
                           moves(v, [&](Vertex, double, std::size_t o, const std::vector<int>& b) {
                             emit(o, cell_segment_increment(edges_, a, b));
                           });
                         });
}

std::uint32_t TimeGridSpace::increment(Vertex v, std::size_t o, const std::vector<int>& b) const {
  const std::uint64_t key = static_cast<std::uint64_t>(v) * moves_.offsets.size() + o;
  const std::uint32_t known = labels_.find(key);
  if (known != EdgeLabelStore::kUnknown) return known;
  const std::uint32_t id = segment_increment(cell(v), b);
  labels_.set(key, id);
  return id;
}

std::uint32_t TimeGridSpace::goal_increment(Vertex v) const {
  std::vector<int> a = cell(v), b = a;
  b[dims() - 1] = grid_.shape[dims() - 1] - 1;
  if (a == b) return 0;
  return segment_increment(a, b);
}

SearchResult<std::uint32_t> lifted_astar_time(const GridND& grid, const Chain& skeleton, double time_cost,
                                              const std::vector<int>& start, const std::vector<int>& goal,
                                              const ClassQuery& query, const SearchBounds& bounds,
                                              SignatureTable& table, std::unique_ptr<TimeGridSpace>* space_out,
                                              const BaseGraphOptions& options) {
  if (start.size() != grid.shape.size() || !grid.free(start))
    throw InputError("the start is outside the space-time grid or inside an obstacle");
  return lifted_astar_attempts<TimeGridSpace>(
      [&](int attempt) {
        return std::make_unique<TimeGridSpace>(grid, skeleton, table, time_cost, attempt, options.signatures);
      },
      grid.index(start), grid.index(goal), query, bounds, table, options, "space-time grid", space_out);
}

}  // namespace hsig::search
