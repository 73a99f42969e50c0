// What a homology-class search is asked and what it answers, apart from how it searches (OMPL's split of problem
// definition and planner): which classes (k best, given, avoided), the bounds that end it, and the result with
// the reason it stopped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hsig/search/signature_table.hpp"

namespace hsig::search {

/// Which homology classes a search returns.
struct ClassQuery {
  std::size_t k = 1;                     ///< how many classes: the k least-cost ones (at most |target| with one)
  std::vector<SparseSignature> target;   ///< if non-empty: only classes with these signatures are accepted
  std::vector<SparseSignature> blocked;  ///< classes never accepted
  double heuristic_weight = 1.0;         ///< weighted A*: > 1 is faster, each class cost within this factor of optimal
  /// Open list: a monotone radix queue when the weight is 1 (a consistent heuristic makes popped f non-decreasing;
  /// cheaper than a heap on the large open lists of multi-class searches), else a 4-ary heap.  false: always the
  /// heap (kept for comparison in the benchmark).
  bool radix_queue = true;
  /// The signature the start state carries (default zero): every class signature is the path's label sum plus it.
  /// lifted_astar_attempts sets it to the signature frame's correction (signature_frame.hpp), so that classes, targets
  /// and blocked classes are in one frame whichever shadow direction or base point labelled the edges.
  SparseSignature start_signature;
};

/// Conditions that end a search, all applied together (the first one met stops it).  The lifted graph is infinite,
/// so the defaults bound memory.  Combine two sets with `a & b` (each bound the tighter of the two), as OMPL
/// composes its PlannerTerminationConditions.
struct SearchBounds {
  std::size_t max_expansions = std::numeric_limits<std::size_t>::max();  ///< states expanded
  std::size_t max_states = std::size_t{1} << 31;                         ///< lifted states stored (31-bit node ids)
  std::size_t max_memory_bytes = std::size_t{4} << 30;  ///< nodes, index, per-vertex heads and open list
  /// Path cost bound: no class costing more is returned, and no state that cannot reach the goal within it
  /// (g + h > max_cost, h admissible) is stored.  It bounds g, whatever the heuristic weight.
  double max_cost = std::numeric_limits<double>::infinity();
  /// Relative bound: factor x the least path cost to the goal in any class (known once the goal is first reached).
  double max_cost_factor = std::numeric_limits<double>::infinity();
  double max_seconds = std::numeric_limits<double>::infinity();  ///< wall-clock bound
  /// Polled every 1024 expansions: true stops the search (e.g. a user's cancel button).
  std::function<bool()> stop_requested;
};

/// Both sets of bounds at once: each numeric bound the smaller of the two, either stop request.
SearchBounds operator&(const SearchBounds& a, const SearchBounds& b);

/// Why a search ended.
enum class StopReason {
  FoundAll,       ///< every class asked for was found
  Exhausted,      ///< no state left: fewer classes exist (or none, the goal being unreachable)
  MaxExpansions,  ///< SearchBounds::max_expansions
  MaxCost,        ///< SearchBounds::max_cost or max_cost_factor: the remaining classes cost more
  MaxStates,      ///< SearchBounds::max_states
  MaxMemory,      ///< SearchBounds::max_memory_bytes
  MaxTime,        ///< SearchBounds::max_seconds
  Stopped         ///< SearchBounds::stop_requested, or the visitor asked to stop
};
/// "found-all", "exhausted", "max-expansions", "max-cost", "max-states", "max-memory", "max-time", "stopped".
std::string to_string(StopReason r);

/// One homology class found: its rank (1 = least cost), cost, signature and a least-cost path in it.
template <class Vertex>
struct ClassPath {
  std::size_t rank = 0;            ///< 1 for the first class found
  double cost = 0;                 ///< the path's cost
  std::uint32_t signature_id = 0;  ///< id in the space's SignatureTable
  SparseSignature signature;       ///< obstacle -> winding / linking number, zeros left out
  std::vector<Vertex> path;        ///< start ... goal
};

/// Snapshot of a running search, for progress displays and stop conditions.
struct SearchProgress {
  std::size_t expanded = 0;  ///< states expanded so far
  std::size_t states = 0;    ///< states stored
  std::size_t open = 0;      ///< states waiting in the open list
  std::size_t classes = 0;   ///< classes found
  double f = 0;              ///< f of the state being expanded: with weight 1, a lower bound on every class to come
  double seconds = 0;        ///< wall-clock time so far
};

/// What a search found, its work, and why it stopped.
template <class Vertex>
struct SearchResult {
  std::vector<ClassPath<Vertex>> classes;  ///< in the order found (cost order when the weight is 1)
  std::size_t expanded = 0;                ///< states expanded
  std::size_t generated = 0;               ///< states generated (pushed on the open list)
  std::size_t states = 0;                  ///< states stored
  std::size_t pruned_by_cost = 0;          ///< states not stored because they cannot reach the goal within max_cost
  std::size_t memory_bytes = 0;            ///< nodes + state index + per-vertex heads + peak open list
  double shortest_cost = std::numeric_limits<double>::infinity();  ///< first goal state's cost, any class
  StopReason stop = StopReason::Exhausted;                         ///< why the search ended
  double seconds = 0;                                              ///< wall-clock time of the search
};

}  // namespace hsig::search
