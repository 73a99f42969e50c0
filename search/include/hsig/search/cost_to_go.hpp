// The exact cost-to-go of a base graph: one backward Dijkstra from the goal — or from every goal vertex of a space
// whose goal is a set, such as a position at any time.  Spaces whose moves are symmetric (a move and its reverse,
// same cost) are searched in place over their moves (a radix-queue Dijkstra); the others by BGL's Dijkstra on a
// compressed-sparse-row copy of the reversed graph.
// As the lifted search's heuristic it is admissible and consistent, and it keeps the search near the least-cost
// paths of each class.  Unreachable vertices get +inf (the lifted search never pushes them).
#pragma once

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/dijkstra_shortest_paths_no_color_map.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/property_map/function_property_map.hpp>
#include <boost/property_map/property_map.hpp>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "hsig/kernel/large_array.hpp"
#include "hsig/search/detail/open_list.hpp"
#include "hsig/search/space.hpp"

namespace hsig::search {

/// A cost-to-go table: entry v is the least cost from vertex v to the goal (+inf: unreachable).
using CostToGo = std::shared_ptr<const kernel::LargeArray<double>>;

namespace detail {
// A Space's moves as a BGL IncidenceGraph + VertexListGraph (no copy): out_edges(v) runs for_each_move into a
// buffer, valid until the next out_edges call, which is how BGL's searches use it.
template <class Space>
class MoveGraph {
 public:
  using Vertex = std::uint32_t;
  struct Edge {
    Vertex from, to;
    double cost;
    bool operator==(const Edge& o) const { return from == o.from && to == o.to && cost == o.cost; }
    bool operator!=(const Edge& o) const { return !(*this == o); }
  };
  explicit MoveGraph(const Space& s) : space_(&s) {}
  std::size_t size() const { return space_->vertex_count(); }
  const std::vector<Edge>& out(Vertex v) const {
    buffer_.clear();
    detail::for_each_move(*space_, static_cast<typename Space::Vertex>(v), [&](typename Space::Vertex u, double cost) {
      buffer_.push_back({v, static_cast<Vertex>(u), cost});
    });
    return buffer_;
  }

 private:
  const Space* space_;
  mutable std::vector<Edge> buffer_;
};

template <class Space>
std::pair<typename std::vector<typename MoveGraph<Space>::Edge>::const_iterator,
          typename std::vector<typename MoveGraph<Space>::Edge>::const_iterator>
out_edges(std::uint32_t v, const MoveGraph<Space>& g) {
  const auto& e = g.out(v);
  return {e.begin(), e.end()};
}
template <class Space>
std::size_t out_degree(std::uint32_t v, const MoveGraph<Space>& g) {
  return g.out(v).size();
}
template <class Space>
std::uint32_t source(const typename MoveGraph<Space>::Edge& e, const MoveGraph<Space>&) {
  return e.from;
}
template <class Space>
std::uint32_t target(const typename MoveGraph<Space>::Edge& e, const MoveGraph<Space>&) {
  return e.to;
}
template <class Space>
std::pair<boost::counting_iterator<std::uint32_t>, boost::counting_iterator<std::uint32_t>> vertices(
    const MoveGraph<Space>& g) {
  return {boost::counting_iterator<std::uint32_t>(0),
          boost::counting_iterator<std::uint32_t>(static_cast<std::uint32_t>(g.size()))};
}
template <class Space>
std::size_t num_vertices(const MoveGraph<Space>& g) {
  return g.size();
}

// Dijkstra from `goal` over a space whose moves take a few distinct costs (a grid: 1, sqrt 2, sqrt 3 times its
// resolution), with one FIFO queue per cost instead of a priority queue: vertices leave in order of distance, so
// the entries pushed over moves of one cost arrive in order of distance too, and the least entry is at the head of
// one of the queues — O(1) a push or pop.  Same distances as any exact Dijkstra: each is the least of d[v] + cost
// over the neighbours v (rounded alike), every v with a smaller sum leaving first.  Fills d (d[goal] = 0 on entry,
// the rest +inf) and returns true; false as soon as a ninth distinct cost appears (d is then partial).
template <class Space>
bool dijkstra_by_move_costs(const Space& space, typename Space::Vertex goal, kernel::LargeArray<double>& d) {
  using Vertex = typename Space::Vertex;
  struct Entry {
    double key;
    std::uint32_t node;
  };
  // A ring buffer: the live entries are the search's frontier over one cost, far fewer than the pushes.
  struct Fifo {
    double cost = 0;
    std::vector<Entry> ring = std::vector<Entry>(1024);
    std::size_t head = 0, size = 0;
    void push(const Entry& e) {
      if (size == ring.size()) {
        std::vector<Entry> bigger(2 * ring.size());
        for (std::size_t i = 0; i < size; ++i) bigger[i] = ring[(head + i) & (ring.size() - 1)];
        ring.swap(bigger);
        head = 0;
      }
      ring[(head + size++) & (ring.size() - 1)] = e;
    }
    const Entry& front() const { return ring[head]; }
    void pop() {
      head = (head + 1) & (ring.size() - 1);
      --size;
    }
  };
  constexpr int kMaxCosts = 8;
  constexpr std::size_t kAhead = 12;  // 12 and 24 measured alike on 256^3 (hsig_grid_bench CostToGo3D)
  Fifo fifo[kMaxCosts + 1];           // fifo[0]: the goal; then one per distinct cost, in order of appearance
  int costs = 0;
  fifo[0].push({0.0, static_cast<std::uint32_t>(goal)});
  bool too_many = false;
  while (!too_many) {
    int best = -1;
    for (int q = 0; q <= costs; ++q) {
      Fifo& f = fifo[q];
      while (f.size && f.front().key > d[f.front().node]) f.pop();  // outdated entries
      if (f.size && (best < 0 || f.front().key < fifo[best].front().key)) best = q;
    }
    if (best < 0) return true;
    const std::uint32_t v = fifo[best].front().node;
    const double dv = d[v];
    fifo[best].pop();
    // The distances are read scattered over a table too large for the caches (134 MB on 256^3): the distances the
    // moves of the entry that leaves this queue kAhead pops later will read are fetched now, to have arrived by then.
    if constexpr (has_prefetch_move_targets<Space>::value) {
      const Fifo& f = fifo[best];
      if (f.size > kAhead) space.prefetch_move_targets(f.ring[(f.head + kAhead) & (f.ring.size() - 1)].node, d.data());
    }
    detail::for_each_move(space, static_cast<Vertex>(v), [&](Vertex u, double cost) {
      const double du = dv + cost;
      if (!(du < d[u]) || too_many) return;
      int q = 1;
      while (q <= costs && fifo[q].cost != cost) ++q;
      if (q > costs) {
        if (costs == kMaxCosts) {
          too_many = true;
          return;
        }
        fifo[++costs].cost = cost;
      }
      d[u] = du;
      fifo[q].push({du, static_cast<std::uint32_t>(u)});
    });
  }
  return false;
}
}  // namespace detail
}  // namespace hsig::search

namespace boost {
template <class Space>
struct graph_traits<hsig::search::detail::MoveGraph<Space>> {
  using vertex_descriptor = std::uint32_t;
  using edge_descriptor = typename hsig::search::detail::MoveGraph<Space>::Edge;
  using directed_category = directed_tag;
  using edge_parallel_category = allow_parallel_edge_tag;
  struct traversal_category : incidence_graph_tag, vertex_list_graph_tag {};
  using out_edge_iterator = typename std::vector<edge_descriptor>::const_iterator;
  using vertex_iterator = counting_iterator<std::uint32_t>;
  using degree_size_type = std::size_t;
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  static vertex_descriptor null_vertex() { return 0xFFFFFFFFu; }
};
}  // namespace boost

namespace hsig::search {

/// The least cost from every vertex of `space` to `goal` (to any vertex with is_goal(v, goal) for goal sets); +inf
/// where the goal cannot be reached.  Space: a Space with vertex_count().  Throws std::length_error past 2^32 - 2
/// vertices.
template <class Space>
CostToGo exact_cost_to_go(const Space& space, typename Space::Vertex goal) {
  static_assert(has_vertex_count<Space>::value, "the exact cost-to-go needs a Space with vertex_count()");
  using Vertex = typename Space::Vertex;
  const std::size_t n = space.vertex_count();
  if (n >= 0xFFFFFFFEull) throw std::length_error("base graph too large for the exact heuristic");
  if (detail::symmetric_moves(space) && !has_goal_set<Space>::value) {
    // The reversed graph is the graph itself: Dijkstra from the goal on the moves, in place — by hand rather than
    // BGL's Dijkstra over MoveGraph: the moves then inline into the loop (no edge buffer, no property-map calls),
    // 65 -> ~10 ns per relaxed edge on a 26-connected grid on the radix queue (hsig_grid_bench), less with a FIFO
    // per move cost where the costs are few (dijkstra_by_move_costs).
    auto dist = std::make_shared<kernel::LargeArray<double>>(n, std::numeric_limits<double>::infinity());
    kernel::LargeArray<double>& d = *dist;
    d[goal] = 0;
    if (detail::dijkstra_by_move_costs(space, goal, d)) return dist;
    // More distinct move costs than FIFO queues: the radix queue.
    std::fill(d.begin(), d.end(), std::numeric_limits<double>::infinity());
    d[goal] = 0;
    detail::RadixOpenList open;
    open.push({0.0, 0.0f, static_cast<std::uint32_t>(goal)});
    while (!open.empty()) {
      const detail::OpenEntry e = open.top();
      open.pop();
      const std::uint32_t v = e.node;
      if (e.f > d[v]) continue;  // an outdated entry
      const double dv = d[v];
      detail::for_each_move(space, static_cast<Vertex>(v), [&](Vertex u, double cost) {
        const double du = dv + cost;
        if (du < d[u]) {
          d[u] = du;
          open.push({du, 0.0f, static_cast<std::uint32_t>(u)});
        }
      });
    }
    return dist;
  }
  const auto source = static_cast<std::uint32_t>(n);  // a virtual vertex joined to every goal vertex at cost 0
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
  std::vector<double> weights;
  // Counted first: growing these vectors would copy them and fault in their pages twice.
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = static_cast<Vertex>(i);
    count += detail::is_goal(space, v, goal) ? 1 : 0;
    detail::for_each_move(space, v, [&](Vertex, double) { ++count; });
  }
  arcs.reserve(count);
  weights.reserve(count);
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = static_cast<Vertex>(i);
    if (detail::is_goal(space, v, goal)) {
      arcs.emplace_back(source, static_cast<std::uint32_t>(i));
      weights.push_back(0.0);
    }
    // The forward move v -> u is the backward arc u -> v.
    detail::for_each_move(space, v, [&](Vertex u, double cost) {
      arcs.emplace_back(static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(i));
      weights.push_back(cost);
    });
  }
  using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property,
                                                   boost::property<boost::edge_weight_t, double>, boost::no_property,
                                                   std::uint32_t, std::uint32_t>;
  const Graph g(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(), weights.begin(), n + 1);
  arcs = {};
  weights = {};
  auto dist = std::make_shared<kernel::LargeArray<double>>(n + 1, std::numeric_limits<double>::infinity());
  boost::dijkstra_shortest_paths(
      g, source,
      boost::distance_map(boost::make_iterator_property_map(dist->begin(), boost::get(boost::vertex_index, g)))
          .distance_inf(std::numeric_limits<double>::infinity()));
  dist->pop_back();
  return dist;
}

}  // namespace hsig::search
