// H-augmented A* (paper section 6.2) on a Space (space.hpp): states (vertex, homology signature), expanded in
// order of f = g + w h; the first expansion of the goal in each signature is the least-cost path of that class.
// A BGL-style visitor sees each class as it is found and may stop the search; SearchBounds end it; the result
// says which bound did.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hsig/kernel/large_array.hpp"
#include "hsig/search/detail/open_list.hpp"
#include "hsig/search/detail/state_index.hpp"
#include "hsig/search/problem.hpp"
#include "hsig/search/space.hpp"

namespace hsig::search {

/// The visitor interface, all of it optional (a visitor may define any subset):
///   class_found(const ClassPath<Vertex>&)    as each class is found; returning false stops the search
///   progress(const SearchProgress&)          every 2^16 expansions; returning false stops the search
struct NullSearchVisitor {};

namespace detail {
template <class Vis, class Arg, class = void>
struct has_class_found : std::false_type {};
template <class Vis, class Arg>
struct has_class_found<Vis, Arg, std::void_t<decltype(std::declval<Vis&>().class_found(std::declval<const Arg&>()))>>
    : std::true_type {};
template <class Vis, class = void>
struct has_progress : std::false_type {};
template <class Vis>
struct has_progress<Vis, std::void_t<decltype(std::declval<Vis&>().progress(std::declval<const SearchProgress&>()))>>
    : std::true_type {};

// Calls the hook if the visitor has it; false when it asked to stop.
template <class Vis, class Arg>
bool visit_class(Vis& vis, const Arg& c) {
  if constexpr (has_class_found<Vis, Arg>::value) {
    if constexpr (std::is_same_v<decltype(vis.class_found(c)), bool>)
      return vis.class_found(c);
    else
      vis.class_found(c);
  }
  return true;
}
template <class Vis>
bool visit_progress(Vis& vis, const SearchProgress& p) {
  if constexpr (has_progress<Vis>::value) {
    if constexpr (std::is_same_v<decltype(vis.progress(p)), bool>)
      return vis.progress(p);
    else
      vis.progress(p);
  }
  return true;
}
}  // namespace detail

/// The k best homology classes of paths from `start` to `goal` (or the target classes, avoiding the blocked ones)
/// in the lifted graph of `space`.  Signatures are interned in space.table().  Returns the classes found, the
/// search statistics and the reason it stopped.  Throws std::length_error past 2^31 distinct signatures.
template <class Space, class Visitor = NullSearchVisitor>
SearchResult<typename Space::Vertex> lifted_astar(const Space& space, typename Space::Vertex start,
                                                  typename Space::Vertex goal, const ClassQuery& query,
                                                  const SearchBounds& bounds = {}, Visitor&& visitor = Visitor{}) {
  static_assert(check_space<Space>());
  using Vertex = typename Space::Vertex;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  SignatureTable& table = space.table();
  // A state's data in two parallel arrays: the 8-byte links (signature, next state of the same vertex) are all a
  // chain walk reads, so they are kept apart from g, parent and vertex to make the walk's cache misses land in an
  // array a third of the size.  A closed state's g is -inf (its cost is not read again once it is expanded), so
  // that one comparison, g2 >= g, turns away the moves to closed states and to no cheaper ones alike.
  struct Node {
    double g;
    std::uint32_t parent;
    Vertex vertex;
  };
  struct Link {
    std::uint32_t sig;
    std::uint32_t next;  // next state of the same vertex (VertexChains)
  };
  constexpr double kClosed = -std::numeric_limits<double>::infinity();
  kernel::LargeArray<Node> nodes;
  kernel::LargeArray<Link> links;
  const std::size_t n_vertices = detail::vertex_count_or_zero(space);
  detail::VertexChains chains(n_vertices);
  detail::StateIndex index;
  const bool use_chains = n_vertices > 0;
  const double w = query.heuristic_weight;
  if (!(w >= 1.0) || !std::isfinite(w)) throw std::invalid_argument("heuristic weight must be finite and >= 1");
  detail::OpenList open(query.radix_queue && w == 1.0);
  std::size_t peak_open = 0;
  SearchResult<Vertex> result;
  std::set<std::uint32_t> found, target, blocked;
  for (const auto& t : query.target) target.insert(table.intern(normalized(t)));
  for (const auto& b : query.blocked) blocked.insert(table.intern(normalized(b)));
  const std::size_t wanted = target.empty() ? query.k : std::min(query.k, target.size());
  const std::size_t max_states = std::min<std::size_t>(bounds.max_states, std::size_t{1} << 31);
  double cost_bound = bounds.max_cost;  // tightened by max_cost_factor once the shortest cost is known
  auto memory = [&] {
    return nodes.capacity() * sizeof(Node) + links.capacity() * sizeof(Link) + (use_chains ? chains.bytes() : 0) +
           index.bytes() + peak_open * sizeof(detail::OpenEntry);
  };

  // The first state of each vertex's chain (VertexChains; the array never moves), or nullptr: the hash alone.
  std::uint32_t* const heads = use_chains ? chains.heads() : nullptr;
  // A new node for state (u, s), which the lookup did not find (chain_length: the chain it walked), with cost g2
  // and parent `from`.
  auto insert_state = [&](Vertex u, std::uint32_t s, double g2, std::uint32_t from, unsigned chain_length) {
    const auto id = static_cast<std::uint32_t>(nodes.size());
    nodes.push_back({g2, from, u});
    if (use_chains && chain_length < detail::VertexChains::kMaxChain) {
      std::uint32_t& h = chains.head(static_cast<std::uint32_t>(u));
      links.push_back({s, h});
      h = id;
      return id;
    }
    links.push_back({s, kNone});
    index.insert((static_cast<std::uint64_t>(s) << 32) | static_cast<std::uint32_t>(u), id);
    return id;
  };

  // A batch of moves out of the vertex being expanded (see the neighbour loop).
  struct Move {
    Vertex u;
    double cost;
    std::uint32_t inc;
  };
  constexpr unsigned kBatch = 32;
  Move batch[kBatch];
  unsigned batch_size = 0;

  result.stop = StopReason::Exhausted;
  const double h0 = space.heuristic(start, goal);
  if (!std::isfinite(h0) || h0 > cost_bound) {
    if (std::isfinite(h0)) result.pruned_by_cost = 1;
    result.stop = std::isfinite(h0) ? StopReason::MaxCost : StopReason::Exhausted;
    result.seconds = elapsed();
    return result;
  }
  insert_state(start, table.intern(normalized(query.start_signature)), 0.0, kNone, 0);
  open.push({w * h0, 0.0f, 0});
  result.generated = 1;
  while (!open.empty()) {
    const detail::OpenEntry top = open.top();
    open.pop();
    // A node's g only improves before it is closed, and its h is fixed, so a re-pushed node's newer entry has the
    // smaller f and is popped first: every other entry of it is met closed.
    const double g = nodes[top.node].g;
    if (g == kClosed) continue;
    const Vertex v = nodes[top.node].vertex;
    if (g + space.heuristic(v, goal) > cost_bound) {
      // With weight 1, f is non-decreasing: every state still open is beyond the bound as well.
      ++result.pruned_by_cost;
      if (w == 1.0) break;
      continue;
    }
    if (result.expanded >= bounds.max_expansions) {
      result.stop = StopReason::MaxExpansions;
      break;
    }
    if ((result.expanded & 0x3FF) == 0 && result.expanded) {
      if (elapsed() > bounds.max_seconds) {
        result.stop = StopReason::MaxTime;
        break;
      }
      if (memory() > bounds.max_memory_bytes) {
        result.stop = StopReason::MaxMemory;
        break;
      }
      if (bounds.stop_requested && bounds.stop_requested()) {
        result.stop = StopReason::Stopped;
        break;
      }
    }
    nodes[top.node].g = kClosed;
    ++result.expanded;
    if ((result.expanded & 0xFFFF) == 0 &&
        !detail::visit_progress(visitor, SearchProgress{result.expanded, nodes.size(), open.size(),
                                                        result.classes.size(), top.f, elapsed()})) {
      result.stop = StopReason::Stopped;
      break;
    }
    const std::uint32_t sig = links[top.node].sig;
    const std::uint32_t self = top.node;
    if (detail::is_goal(space, v, goal)) {
      if (!std::isfinite(result.shortest_cost)) {
        result.shortest_cost = g;
        cost_bound = std::min(cost_bound, bounds.max_cost_factor * g);
      }
      const std::uint32_t s = table.apply(sig, detail::goal_increment(space, v));
      const bool accept = !blocked.count(s) && (target.empty() || target.count(s)) && !found.count(s);
      if (accept) {
        found.insert(s);
        ClassPath<Vertex> cp;
        cp.rank = result.classes.size() + 1;
        cp.cost = g;
        cp.signature_id = s;
        cp.signature = table.get(s);
        for (std::uint32_t i = self; i != kNone; i = nodes[i].parent) cp.path.push_back(nodes[i].vertex);
        std::reverse(cp.path.begin(), cp.path.end());
        const bool go_on = detail::visit_class(visitor, cp);
        result.classes.push_back(std::move(cp));
        if (result.classes.size() >= wanted) {
          result.stop = StopReason::FoundAll;
          break;
        }
        if (!go_on) {
          result.stop = StopReason::Stopped;
          break;
        }
      }
      // Goal states are expanded too: a class may need paths through the goal (on a ring roadmap every class
      // but the two direct ones winds past it).
    }
    // The moves are gathered in batches before any is looked up, so that the heads, links and nodes of a batch's
    // states are fetched from memory together (prefetched in two rounds: the heads, then what they point to and the
    // heuristic's entries) instead of one dependent miss after another; they are then taken in the order the space gave
    // them, as if one at a time.
    bool full = false;
    std::uint32_t batch_increments = 0;  // the OR of the batch's increments: 0 when no move crosses anything
    // The batch's relaxation, instantiated for moves that may cross something or not (most batches: every move keeps
    // the signature, so s2 needs no table and no range check) and for states by vertex chains or by the hash alone.
    auto relax = [&](auto crossing, auto by_chains) {
      constexpr bool kCrossing = decltype(crossing)::value, kChains = decltype(by_chains)::value;
      // This expansion's values and the arrays' addresses as locals: the lambda's by-reference captures would
      // otherwise be re-read from memory after every store into the states' arrays (the compiler cannot rule out
      // that they alias).  The arrays move only when a state is added, after which the addresses are taken again.
      const double g0 = g, bound = cost_bound;
      const std::uint32_t sig0 = sig, from = self;
      Link* ls = links.data();
      Node* ns = nodes.data();
      std::size_t generated = 0, pruned = 0;
      for (unsigned i = 0; i < batch_size; ++i) {
        if constexpr (kChains) {
          const std::uint32_t h = heads[static_cast<std::uint32_t>(batch[i].u)];
          if (h != kNone) {
            kernel::prefetch(ls + h);
            kernel::prefetch(ns + h);
          }
        }
        detail::prefetch_heuristic(space, batch[i].u);
      }
      for (unsigned i = 0; i < batch_size; ++i) {
        const Move& m = batch[i];
        const Vertex u = m.u;
        std::uint32_t s2 = sig0;
        if constexpr (kCrossing) {
          if (m.inc) s2 = table.apply(sig0, m.inc);
          if (s2 >= 0x80000000u) throw std::length_error("too many homology signatures (2^31)");
        }
        const double g2 = g0 + m.cost;
        // An existing state first: most moves reach one that is closed or no cheaper, and need no heuristic.  The
        // state (u, s2) is in u's chain, or in the hash when the chain is full (chain_length: the states the walk
        // passed — the whole chain when (u, s2) is not in it — which tells insert_state whether the chain has room).
        unsigned chain_length = 0;
        std::uint32_t id = kNone;
        if constexpr (kChains) {
          for (id = heads[static_cast<std::uint32_t>(u)]; id != kNone && ls[id].sig != s2; id = ls[id].next)
            ++chain_length;
          if (id == kNone && chain_length >= detail::VertexChains::kMaxChain)
            id = index.find((static_cast<std::uint64_t>(s2) << 32) | static_cast<std::uint32_t>(u));
        } else {
          id = index.find((static_cast<std::uint64_t>(s2) << 32) | static_cast<std::uint32_t>(u));
        }
        if (id != kNone && g2 >= ns[id].g) continue;  // closed (g = -inf) or no cheaper
        const double hv = space.heuristic(u, goal);
        if (!std::isfinite(hv)) continue;  // the goal cannot be reached from u
        if (g2 + hv > bound) {
          ++pruned;
          continue;
        }
        if (id == kNone) {
          if (nodes.size() >= max_states) {
            full = true;
            break;
          }
          id = insert_state(u, s2, g2, from, chain_length);
          ls = links.data();
          ns = nodes.data();
        } else {
          ns[id].g = g2;
          ns[id].parent = from;
        }
        ++generated;
        open.push({g2 + w * hv, static_cast<float>(g2), id});
      }
      result.generated += generated;
      result.pruned_by_cost += pruned;
    };
    auto flush = [&] {
      // full: the states' bound was met earlier in this expansion, so its remaining moves are not taken
      if (!full) {
        using Yes = std::true_type;
        using No = std::false_type;
        if (batch_increments)
          heads ? relax(Yes{}, Yes{}) : relax(Yes{}, No{});
        else
          heads ? relax(No{}, Yes{}) : relax(No{}, No{});
      }
      batch_size = 0;
      batch_increments = 0;
    };
    space.for_each_neighbor(v, [&](Vertex u, double cost, std::uint32_t inc) {
      if (heads) kernel::prefetch(heads + static_cast<std::uint32_t>(u));
      batch[batch_size++] = Move{u, cost, inc};
      batch_increments |= inc;
      if (batch_size == kBatch) flush();
    });
    flush();
    // The open list only grows during an expansion (its one pop came before), so its peak is seen here.
    peak_open = std::max(peak_open, open.size());
    if (full) {
      result.stop = StopReason::MaxStates;
      break;
    }
  }
  if (result.stop == StopReason::Exhausted && result.pruned_by_cost > 0) result.stop = StopReason::MaxCost;
  result.states = nodes.size();
  result.memory_bytes = memory();
  result.seconds = elapsed();
  return result;
}

/// The signature of a path (a vertex sequence) in `space`: `start_signature` (a query's, ClassQuery) plus the sum of
/// its edges' increments, closed like a goal state at its last vertex.  Throws std::invalid_argument naming the step
/// when consecutive vertices are not joined by an edge.
template <class Space>
SparseSignature path_signature(const Space& space, const std::vector<typename Space::Vertex>& path,
                               const SparseSignature& start_signature = {}) {
  static_assert(check_space<Space>());
  using Vertex = typename Space::Vertex;
  SignatureTable& table = space.table();
  std::uint32_t sig = table.intern(normalized(start_signature));
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    bool found = false;
    std::uint32_t inc = 0;
    space.for_each_neighbor(path[i], [&](Vertex u, double, std::uint32_t id) {
      if (!found && u == path[i + 1]) {
        found = true;
        inc = id;
      }
    });
    if (!found) throw std::invalid_argument("step " + std::to_string(i + 1) + " of the path is not an edge");
    sig = table.apply(sig, inc);
  }
  if (!path.empty()) sig = table.apply(sig, detail::goal_increment(space, path.back()));
  return table.get(sig);
}

}  // namespace hsig::search
