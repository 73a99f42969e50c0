#include "hsig/search/time_grid.hpp"

#include "hsig/search/lifted_astar.hpp"

namespace hsig::search {

TimeGridSpace::TimeGridSpace(const GridND& grid, const Chain& skeleton, SignatureTable& table, double time_cost,
                             int direction)
    : grid_(grid), table_(table), shadows_(skeleton, direction), time_cost_(time_cost) {
  const int D = dims(), S = D - 1;
  if (S < 1) throw InputError("time grids need at least one spatial axis");
  if (skeleton.dimension != D)
    throw InputError("the skeleton is in R^" + std::to_string(skeleton.dimension) + " but the space-time grid is " +
                     std::to_string(D) + "-dimensional");
  moves_ = grid_moves(S, true, true, true);
}

std::uint32_t TimeGridSpace::segment_increment(const std::vector<int>& a, const std::vector<int>& b) const {
  return table_.add_increment(cell_segment_crossings(shadows_, a, b));
}

std::uint32_t TimeGridSpace::increment(Vertex v, const std::vector<int>& b) const {
  const Vertex u = vertex(b);
  const std::uint64_t key = (static_cast<std::uint64_t>(v) << 32) | u;
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  const std::uint32_t id = segment_increment(cell(v), b);
  cache_.emplace(key, id);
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
                                              bool exact_heuristic) {
  std::string last;
  CostToGo cost_to_go;  // the same for every shadow direction: computed once
  for (int dir = 0; dir < 8; ++dir) {
    table = SignatureTable();
    auto space = std::make_unique<TimeGridSpace>(grid, skeleton, table, time_cost, dir);
    if (!space->free(start)) throw InputError("the start is outside the space-time grid or inside an obstacle");
    if (exact_heuristic && !cost_to_go) cost_to_go = exact_cost_to_go(*space, space->vertex(goal));
    space->set_cost_to_go(cost_to_go);
    try {
      auto r = lifted_astar(*space, table, space->vertex(start), space->vertex(goal), query, bounds);
      *space_out = std::move(space);
      return r;
    } catch (const DegenerateDirection& e) {
      last = e.what();
    }
  }
  throw DegenerateGeometry("no shadow direction is generic for the space-time grid's edges: " + last);
}

}  // namespace hsig::search
