// How the spaces labelled from a skeleton chain (D-dimensional grids, time grids, roadmaps, BGL graphs) set up a
// lifted search: which kernel evaluator labels the edges, which heuristic guides the search, whether edges are
// labelled up front in parallel — and the retry over shadow directions (or phi base points) until one is generic.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "hsig/kernel/errors.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/edge_increments.hpp"
#include "hsig/search/lifted_astar.hpp"
#include "hsig/search/signature_frame.hpp"

namespace hsig::search {

/// Edge labelling and heuristic of the skeleton-labelled spaces.
struct BaseGraphOptions {
  EdgeSignatureKind signatures = EdgeSignatureKind::Exact;  ///< how edges are labelled
  bool exact_heuristic = false;  ///< the base graph's exact cost-to-go instead of the geometric bound
  int precompute_threads = 0;    ///< 0: edge labels on first use; n > 0: all edges up front on n threads
  int max_attempts = 8;          ///< shadow directions (exact) or base points (phi) tried before giving up
  /// Grids and time grids, exact labels: decide only the edges near the shadow (ShadowCells), the others 0 by
  /// construction; false: every edge by the shadow index (the per-edge route, for comparison).
  bool shadow_cells = true;
};

/// A visitor made of functions, for searches behind a non-template interface; empty functions are skipped.
struct FunctionVisitor {
  std::function<bool(const ClassPath<std::uint32_t>&)> on_class;  ///< false stops the search
  std::function<bool(const SearchProgress&)> on_progress;         ///< false stops the search
  /// Visitor hook: calls on_class.
  bool class_found(const ClassPath<std::uint32_t>& c) { return on_class ? on_class(c) : true; }
  /// Visitor hook: calls on_progress.
  bool progress(const SearchProgress& p) { return on_progress ? on_progress(p) : true; }
};

/// A search together with the space it ran on (the space interprets the path's vertex ids and owns the
/// signature table the class ids refer to).
template <class Space>
struct SpaceSearch {
  std::unique_ptr<Space> space;                 ///< the space of the attempt that succeeded
  SearchResult<typename Space::Vertex> result;  ///< its search
  int attempt = 0;                              ///< the shadow direction or base point that was generic
  /// The frame the signatures are in (signature_frame.hpp), for spaces with the frame hooks; none otherwise.
  std::optional<kernel::PathFrame> frame;
  /// The start signature the search ran with (ClassQuery::start_signature): path_signature(*space, path,
  /// start_signature) gives any path's signature in the frame.
  SparseSignature start_signature;
};

/// Adds to a query what depends on the space (e.g. the signature of a given path, via path_signature); called for
/// each attempt's space before its search.
template <class Space>
using QueryPreparation = std::function<void(const Space&, ClassQuery&)>;

/// The lifted search on a space built afresh for each attempt until no edge is in special position for it.
/// make(attempt) builds the space and may itself throw kernel::DegenerateDirection; the exact heuristic, when
/// asked for, is computed once and shared, since it does not depend on the attempt.  A space with the frame hooks
/// (signature_frame.hpp) reports every signature in the frame of start and goal, and `query`'s target and blocked
/// classes are read in it: the same classes carry the same signatures whichever attempt succeeds.  `prepare` sees
/// the query with its start signature set.  After options.max_attempts failures, kernel::DegenerateGeometry names
/// `what`.
template <class Space, class Make, class Visitor = NullSearchVisitor>
SpaceSearch<Space> lifted_astar_attempts(Make&& make, typename Space::Vertex start, typename Space::Vertex goal,
                                         const ClassQuery& query, const SearchBounds& bounds,
                                         const BaseGraphOptions& options, const std::string& what,
                                         Visitor&& visitor = Visitor{}, const QueryPreparation<Space>& prepare = {}) {
  std::string last;
  CostToGo cost_to_go;
  std::optional<kernel::PathFrame> frame;  // depends on the ends and the skeleton only: computed once
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    try {
      SpaceSearch<Space> out;
      out.space = make(attempt);
      out.attempt = attempt;
      if (options.exact_heuristic && !cost_to_go) cost_to_go = exact_cost_to_go(*out.space, goal);
      out.space->set_cost_to_go(cost_to_go);
      if (options.precompute_threads > 0) {
        if constexpr (has_precompute_increments<Space>::value)
          out.space->precompute_increments(options.precompute_threads);
      }
      ClassQuery q = query;
      if constexpr (has_signature_frame_v<Space>) {
        if (!frame) {
          const auto [from, to] = out.space->frame_ends(start, goal);
          frame = kernel::path_frame(out.space->skeleton(), from, to);
        }
        q.start_signature = frame_correction(*frame, out.space->polyline_labels(frame->reference));
        out.frame = frame;
        out.start_signature = q.start_signature;
      }
      if (prepare) prepare(*out.space, q);
      out.result = lifted_astar(*out.space, start, goal, q, bounds, visitor);
      return out;
    } catch (const kernel::DegenerateDirection& e) {
      last = e.what();
    }
  }
  throw kernel::DegenerateGeometry("no attempt among " + std::to_string(options.max_attempts) + " (" +
                                   to_string(options.signatures) + " edge signatures) is generic for the " + what +
                                   "'s edges: " + last);
}

}  // namespace hsig::search
