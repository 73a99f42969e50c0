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
  const std::size_t n = grid_.size();
  const std::size_t chunks = std::max<std::size_t>(1, std::min<std::size_t>(n, 64 * static_cast<std::size_t>(threads)));
  std::vector<std::vector<std::pair<std::uint64_t, SparseSignature>>> found(chunks);
  parallel_for_chunks(chunks, threads, [&](std::size_t c0, std::size_t c1) {
    for (std::size_t c = c0; c < c1; ++c)
      for (std::size_t i = n * c / chunks; i < n * (c + 1) / chunks; ++i) {
        const auto v = static_cast<Vertex>(i);
        if (grid_.occupied[i]) continue;
        const std::vector<int> a = cell(v);
        moves(v, [&](Vertex, double, std::size_t o, const std::vector<int>& b) {
          SparseSignature inc = cell_segment_increment(edges_, a, b);
          if (!inc.empty())
            found[c].emplace_back(static_cast<std::uint64_t>(v) * moves_.offsets.size() + o, std::move(inc));
        });
      }
  });
  // Serial and in vertex order: the table's ids do not depend on the thread count.
  labels_.reset(n * moves_.offsets.size());
  for (const auto& part : found)
    for (const auto& [key, inc] : part) labels_.set(key, table_.add_increment(inc));
  labels_.mark_all_labelled();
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
  std::string last;
  CostToGo cost_to_go;  // the same for every attempt: computed once
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    table = SignatureTable();
    auto space = std::make_unique<TimeGridSpace>(grid, skeleton, table, time_cost, attempt, options.signatures);
    if (!space->free(start)) throw InputError("the start is outside the space-time grid or inside an obstacle");
    if (options.exact_heuristic && !cost_to_go) cost_to_go = exact_cost_to_go(*space, space->vertex(goal));
    space->set_cost_to_go(cost_to_go);
    try {
      if (options.precompute_threads > 0) space->precompute_increments(options.precompute_threads);
      auto r = lifted_astar(*space, table, space->vertex(start), space->vertex(goal), query, bounds,
                            OptionsVisitor{&options});
      *space_out = std::move(space);
      return r;
    } catch (const DegenerateDirection& e) {
      last = e.what();
    }
  }
  throw DegenerateGeometry("no attempt among " + std::to_string(options.max_attempts) + " (" +
                           to_string(options.signatures) + " edge signatures) is generic for the space-time grid's "
                           "edges: " + last);
}

}  // namespace hsig::search
