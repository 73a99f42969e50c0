// How the chain-file spaces (D-dimensional grids, time grids, roadmaps) set up a lifted search: which kernel
// evaluator labels the edges, which heuristic guides the search, whether edges are labelled up front in parallel.
#pragma once

#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/edge_increments.hpp"
#include "hsig/search/lifted_astar.hpp"

#include <functional>
#include <memory>
#include <string>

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

namespace detail {
template <class S>
auto precompute_increments(S& s, int threads, int) -> decltype(s.precompute_increments(threads)) {
  return s.precompute_increments(threads);
}
template <class S>
void precompute_increments(S&, int, long) {}  // spaces that label every edge when they are built
}  // namespace detail

// The lifted search on a space built afresh for each attempt (shadow direction or phi base point) until no edge is
// in special position for it.  make(attempt) builds the space on `table`, which is reset before each attempt, and
// may itself throw DegenerateDirection; the exact heuristic, when asked for, is computed once and shared, since it
// does not depend on the attempt.  The space of the successful attempt goes to *space_out when given; after
// options.max_attempts failures DegenerateGeometry names `what`.
template <class Space, class Make>
SearchResult<typename Space::Vertex> lifted_astar_attempts(Make&& make, typename Space::Vertex start,
                                                           typename Space::Vertex goal, const ClassQuery& query,
                                                           const SearchBounds& bounds, SignatureTable& table,
                                                           const BaseGraphOptions& options, const std::string& what,
                                                           std::unique_ptr<Space>* space_out = nullptr) {
  std::string last;
  CostToGo cost_to_go;
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    table = SignatureTable();
    try {
      std::unique_ptr<Space> space = make(attempt);
      if (options.exact_heuristic && !cost_to_go) cost_to_go = exact_cost_to_go(*space, goal);
      space->set_cost_to_go(cost_to_go);
      if (options.precompute_threads > 0) detail::precompute_increments(*space, options.precompute_threads, 0);
      auto r = lifted_astar(*space, table, start, goal, query, bounds, OptionsVisitor{&options});
      if (space_out) *space_out = std::move(space);
      return r;
    } catch (const DegenerateDirection& e) {
      last = e.what();
    }
  }
  throw DegenerateGeometry("no attempt among " + std::to_string(options.max_attempts) + " (" +
                           to_string(options.signatures) + " edge signatures) is generic for the " + what +
                           "'s edges: " + last);
}

}  // namespace hsig::search
