#include "hsig/search/edge_signatures.hpp"

#include "hsig/kernel/exact.hpp"

namespace hsig::search {

EdgeSignatures edge_signatures(const Component& edges, const Chain& skeleton, int max_directions) {
  std::string last;
  for (int dir = 0; dir < max_directions; ++dir) {
    try {
      EdgeSignatures r;
      r.direction = dir;
      r.h.assign(edges.simplex_count(), std::vector<std::int64_t>(skeleton.components.size(), 0));
      for (std::size_t k = 0; k < skeleton.components.size(); ++k) {
        const auto per = shadow_crossings(edges, skeleton.components[k], dir);
        for (std::size_t e = 0; e < per.size(); ++e) r.h[e][k] = per[e];
      }
      return r;
    } catch (const DegenerateDirection& e) {
      last = e.what();
    }
  }
  throw DegenerateGeometry("no generic shadow direction for the graph edges: " + last);
}

}  // namespace hsig::search
