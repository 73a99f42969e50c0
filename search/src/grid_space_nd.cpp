#include "hsig/search/grid_space_nd.hpp"

#include <stdexcept>

namespace hsig::search {

std::size_t GridND::size() const {
  std::size_t n = 1;
  for (int s : shape) n *= static_cast<std::size_t>(s);
  return n;
}

GridSpaceND::GridSpaceND(const GridND& grid, const Chain& skeleton, SignatureTable& table, bool chebyshev,
                         double resolution, int direction)
    : grid_(grid), table_(table), shadows_(skeleton, direction), resolution_(resolution) {
  const int D = dims();
  if (D < 2) throw InputError("grids need at least 2 dimensions");
  if (skeleton.dimension != D)
    throw InputError("the skeleton is in R^" + std::to_string(skeleton.dimension) + " but the grid is " +
                     std::to_string(D) + "-dimensional");
  if (grid.size() >= 0xFFFFFFFFull) throw InputError("grid too large for 32-bit vertex ids");
  // Offsets: axis moves, or every non-zero vector in {-1, 0, 1}^D.
  std::vector<int> o(D, -1);
  while (true) {
    int nz = 0;
    for (int x : o) nz += x != 0;
    if (nz == 1 || (chebyshev && nz > 0)) offsets_.push_back(o);
    int d = 0;
    while (d < D && o[d] == 1) o[d++] = -1;
    if (d == D) break;
    ++o[d];
  }
  for (const auto& off : offsets_) {
    std::vector<int> axes;
    for (int d = 0; d < D; ++d)
      if (off[d]) axes.push_back(d);
    std::vector<std::vector<int>> box;
    for (unsigned mask = 1; mask < (1u << axes.size()); ++mask) {
      std::vector<int> sub(D, 0);
      for (std::size_t i = 0; i < axes.size(); ++i)
        if (mask >> i & 1u) sub[axes[i]] = off[axes[i]];
      box.push_back(sub);
    }
    boxes_.push_back(box);
    lengths_.push_back(std::sqrt(static_cast<double>(axes.size())));
  }
}

GridSpaceND::Vertex GridSpaceND::vertex(const std::vector<int>& c) const {
  std::uint64_t idx = 0, stride = 1;
  for (int d = 0; d < dims(); ++d) {
    idx += stride * static_cast<std::uint64_t>(c[d]);
    stride *= static_cast<std::uint64_t>(grid_.shape[d]);
  }
  return static_cast<Vertex>(idx);
}

std::vector<int> GridSpaceND::cell(Vertex v) const {
  std::vector<int> c(dims());
  std::uint64_t r = v;
  for (int d = 0; d < dims(); ++d) {
    c[d] = static_cast<int>(r % static_cast<std::uint64_t>(grid_.shape[d]));
    r /= static_cast<std::uint64_t>(grid_.shape[d]);
  }
  return c;
}

bool GridSpaceND::free(const std::vector<int>& c) const {
  for (int d = 0; d < dims(); ++d)
    if (c[d] < 0 || c[d] >= grid_.shape[d]) return false;
  return !grid_.occupied[vertex(c)];
}

std::uint32_t GridSpaceND::increment(Vertex v, std::size_t o, const std::vector<int>& a,
                                     const std::vector<int>& b) const {
  const std::uint64_t key = static_cast<std::uint64_t>(v) * offsets_.size() + o;
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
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
  const std::uint32_t id = table_.add_increment(inc);
  cache_.emplace(key, id);
  return id;
}

}  // namespace hsig::search
