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
  std::vector<int> o(S, -1);
  while (true) {
    offsets_.push_back(o);
    int d = 0;
    while (d < S && o[d] == 1) o[d++] = -1;
    if (d == S) break;
    ++o[d];
  }
  for (const auto& off : offsets_) {
    std::vector<int> axes;
    for (int d = 0; d < S; ++d)
      if (off[d]) axes.push_back(d);
    std::vector<std::vector<int>> box;
    for (unsigned mask = 0; mask < (1u << axes.size()); ++mask) {
      std::vector<int> sub(S, 0);
      for (std::size_t i = 0; i < axes.size(); ++i)
        if (mask >> i & 1u) sub[axes[i]] = off[axes[i]];
      box.push_back(sub);
    }
    boxes_.push_back(box);
    lengths_.push_back(std::sqrt(static_cast<double>(axes.size())));
  }
}

TimeGridSpace::Vertex TimeGridSpace::vertex(const std::vector<int>& c) const {
  std::uint64_t idx = 0, stride = 1;
  for (int d = 0; d < dims(); ++d) {
    idx += stride * static_cast<std::uint64_t>(c[d]);
    stride *= static_cast<std::uint64_t>(grid_.shape[d]);
  }
  return static_cast<Vertex>(idx);
}

std::vector<int> TimeGridSpace::cell(Vertex v) const {
  std::vector<int> c(dims());
  std::uint64_t r = v;
  for (int d = 0; d < dims(); ++d) {
    c[d] = static_cast<int>(r % static_cast<std::uint64_t>(grid_.shape[d]));
    r /= static_cast<std::uint64_t>(grid_.shape[d]);
  }
  return c;
}

bool TimeGridSpace::free(const std::vector<int>& c) const {
  for (int d = 0; d < dims(); ++d)
    if (c[d] < 0 || c[d] >= grid_.shape[d]) return false;
  return !grid_.occupied[vertex(c)];
}

std::uint32_t TimeGridSpace::segment_increment(const std::vector<int>& a, const std::vector<int>& b) const {
  const int D = dims();
  std::vector<double> pa(D), pb(D);
  for (int d = 0; d < D; ++d) {
    pa[d] = a[d] + 0.5;
    pb[d] = b[d] + 0.5;
  }
  const double* ends[2] = {pa.data(), pb.data()};
  std::vector<std::int64_t> counts(shadows_.components(), 0);
  shadows_.crossings(ends, 1, counts.data());
  SparseSignature inc;
  for (std::size_t k = 0; k < counts.size(); ++k)
    if (counts[k]) inc.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::int32_t>(counts[k]));
  return table_.add_increment(inc);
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
                                              SignatureTable& table, std::unique_ptr<TimeGridSpace>* space_out) {
  std::string last;
  for (int dir = 0; dir < 8; ++dir) {
    table = SignatureTable();
    auto space = std::make_unique<TimeGridSpace>(grid, skeleton, table, time_cost, dir);
    if (!space->free(start)) throw InputError("the start is outside the space-time grid or inside an obstacle");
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
