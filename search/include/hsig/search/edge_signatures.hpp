// Integer homology signatures of graph edges (open 1-chains, N = 2): signed crossings of each edge with the shadow
// of each skeleton component, the additive labels the H-augmented search sums along paths (DESIGN.md §2, §4).
#pragma once

#include "hsig/kernel/chain.hpp"

#include <cstdint>
#include <vector>

namespace hsig::search {

struct EdgeSignatures {
  int direction = 0;                          // shadow direction generic for every edge
  std::vector<std::vector<std::int64_t>> h;   // h[e][k]: edge e against skeleton component k
};

// `edges` is a 1-chain (one component) in R^D, `skeleton` a (D-2)-cycle chain.  Tries shadow directions until one
// is generic for all edges; throws DegenerateGeometry when an edge meets the skeleton.
EdgeSignatures edge_signatures(const Component& edges, const Chain& skeleton, int max_directions = 8);

}  // namespace hsig::search
