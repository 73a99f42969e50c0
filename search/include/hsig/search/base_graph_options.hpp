// How the chain-file spaces (D-dimensional grids, time grids, roadmaps) set up a lifted search: which kernel
// evaluator labels the edges, which heuristic guides the search, whether edges are labelled up front in parallel.
#pragma once

#include "hsig/search/edge_increments.hpp"
#include "hsig/search/lifted_astar.hpp"

#include <functional>

namespace hsig::search {

struct BaseGraphOptions {
  EdgeSignatureKind signatures = EdgeSignatureKind::Exact;
  bool exact_heuristic = false;  // the base graph's exact cost-to-go instead of the Euclidean bound
  int precompute_threads = 0;    // 0: edge signatures on first use; n > 0: all edges up front on n threads
  int max_attempts = 8;          // shadow directions (exact) or base points (phi) tried before giving up
  std::function<void(const SearchProgress&)> progress;  // optional: called every 2^16 expansions
};

// The visitor the chain-file searches run with: forwards progress to BaseGraphOptions::progress.
struct OptionsVisitor {
  const BaseGraphOptions* options;
  template <class C>
  void class_found(const C&) {}
  void progress(const SearchProgress& p) {
    if (options->progress) options->progress(p);
  }
};

}  // namespace hsig::search
