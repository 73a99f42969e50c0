#include "hsig/search/grid_space_nd.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hsig::search {

GridMoves grid_moves(int S, bool chebyshev, bool with_wait, bool with_origin) {
  GridMoves m;
  std::vector<int> o(S, -1);
  while (true) {
    int nz = 0;
    for (int x : o) nz += x != 0;
    if ((nz == 0 && with_wait) || nz == 1 || (chebyshev && nz > 1)) m.offsets.push_back(o);
    int d = 0;
    while (d < S && o[d] == 1) o[d++] = -1;
    if (d == S) break;
    ++o[d];
  }
  for (const auto& off : m.offsets) {
    std::vector<int> axes;
    for (int d = 0; d < S; ++d)
      if (off[d]) axes.push_back(d);
    std::vector<std::vector<int>> box;
    for (unsigned mask = with_origin ? 0 : 1; mask < (1u << axes.size()); ++mask) {
      std::vector<int> sub(S, 0);
      for (std::size_t i = 0; i < axes.size(); ++i)
        if (mask >> i & 1u) sub[axes[i]] = off[axes[i]];
      box.push_back(sub);
    }
    m.boxes.push_back(box);
    m.lengths.push_back(std::sqrt(static_cast<double>(axes.size())));
  }
  return m;
}

GridSpaceND::GridSpaceND(std::shared_ptr<const kernel::GridND> grid, const kernel::Chain& skeleton, bool chebyshev,
                         double resolution, int attempt, EdgeSignatureKind kind)
    : grid_(std::move(grid)), edges_(skeleton, kind, attempt), resolution_(resolution) {
  if (!grid_) throw kernel::InputError("GridSpaceND: no grid");
  const int D = dims();
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw kernel::InputError("GridSpaceND: the resolution must be positive and finite");
  if (D < 2) throw kernel::InputError("grids need at least 2 dimensions");
  if (skeleton.dimension != D)
    throw kernel::InputError("the skeleton is in R^" + std::to_string(skeleton.dimension) + " but the grid is " +
                             std::to_string(D) + "-dimensional");
  if (grid_->size() >= 0xFFFFFFFFull) throw kernel::LimitExceeded("grid too large for 32-bit vertex ids");
  if (grid_->occupied.size() != grid_->size())
    throw kernel::InputError("GridSpaceND: occupancy does not match the shape");
  moves_ = grid_moves(D, chebyshev, false, false);
  labels_.reset(grid_->size() * moves_.offsets.size());
}

std::uint32_t GridSpaceND::increment(Vertex v, std::size_t o, const std::vector<int>& a,
                                     const std::vector<int>& b) const {
  const std::uint64_t key = static_cast<std::uint64_t>(v) * moves_.offsets.size() + o;
  const std::uint32_t known = labels_.find(key);
  if (known != detail::EdgeLabelStore::kUnknown) return known;
  const std::uint32_t id = table_.add_increment(cell_segment_increment(edges_, a, b));
  labels_.set(key, id);
  return id;
}

void GridSpaceND::precompute_increments(int threads) {
  detail::precompute_edge_labels(
      grid_->size(), moves_.offsets.size(), threads, table_, labels_, [&](std::size_t i, auto&& emit) {
        moves(static_cast<Vertex>(i),
              [&](Vertex, double, std::size_t o, const std::vector<int>& a, const std::vector<int>& b) {
                emit(o, cell_segment_increment(edges_, a, b));
              });
      });
}

SparseSignature cell_segment_increment(const EdgeIncrements& edges, const std::vector<int>& a,
                                       const std::vector<int>& b) {
  const std::size_t D = a.size();
  std::vector<double> pa(D), pb(D);
  for (std::size_t d = 0; d < D; ++d) {
    pa[d] = a[d] + 0.5;
    pb[d] = b[d] + 0.5;
  }
  return edges.segment(pa.data(), pb.data());
}

}  // namespace hsig::search
