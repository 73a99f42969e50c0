// The exact cost-to-go of a base graph: one backward Dijkstra (BGL, on a compressed-sparse-row copy of the reversed
// graph) from the goal — or from every goal vertex of a space whose goal is a set, such as a position at any time.
// As the lifted search's heuristic it is admissible and consistent, and it keeps the search near the least-cost
// paths of each class.  Unreachable vertices get +inf (the lifted search never pushes them).
#pragma once

#include "hsig/search/lifted_astar.hpp"

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace hsig::search {

using CostToGo = std::shared_ptr<const std::vector<double>>;

namespace detail {
// Spaces may offer for_each_move(v, f(u, cost)): the moves without their signatures (cheaper, and it never meets a
// degenerate shadow direction).  Otherwise the signature increments of for_each_neighbor are ignored.
template <class S, class V, class F>
auto for_each_move(const S& s, V v, F&& f, int) -> decltype(s.for_each_move(v, f)) {
  return s.for_each_move(v, f);
}
template <class S, class V, class F>
void for_each_move(const S& s, V v, F&& f, long) {
  s.for_each_neighbor(v, [&](V u, double cost, std::uint32_t) { f(u, cost); });
}
}  // namespace detail

// Space: the lifted search's Space concept with vertex_count(); goal states are those with is_goal(v, goal) (the
// optional hook, default v == goal).
template <class Space>
CostToGo exact_cost_to_go(const Space& space, typename Space::Vertex goal) {
  using Vertex = typename Space::Vertex;
  const std::size_t n = space.vertex_count();
  if (n >= 0xFFFFFFFEull) throw std::length_error("base graph too large for the exact heuristic");
  const auto source = static_cast<std::uint32_t>(n);  // a virtual vertex joined to every goal vertex at cost 0
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
  std::vector<double> weights;
  // Counted first: growing these vectors would copy them and fault in their pages twice.
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = static_cast<Vertex>(i);
    count += detail::is_goal(space, v, goal, 0) ? 1 : 0;
    detail::for_each_move(space, v, [&](Vertex, double) { ++count; }, 0);
  }
  arcs.reserve(count);
  weights.reserve(count);
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = static_cast<Vertex>(i);
    if (detail::is_goal(space, v, goal, 0)) {
      arcs.emplace_back(source, static_cast<std::uint32_t>(i));
      weights.push_back(0.0);
    }
    // The forward move v -> u is the backward arc u -> v.
    detail::for_each_move(space, v, [&](Vertex u, double cost) {
      arcs.emplace_back(static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(i));
      weights.push_back(cost);
    }, 0);
  }
  using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property,
                                                   boost::property<boost::edge_weight_t, double>, boost::no_property,
                                                   std::uint32_t, std::uint32_t>;
  const Graph g(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(), weights.begin(), n + 1);
  arcs = {};
  weights = {};
  auto dist = std::make_shared<std::vector<double>>(n + 1, std::numeric_limits<double>::infinity());
  boost::dijkstra_shortest_paths(
      g, source,
      boost::distance_map(boost::make_iterator_property_map(dist->begin(), boost::get(boost::vertex_index, g)))
          .distance_inf(std::numeric_limits<double>::infinity()));
  dist->pop_back();
  return dist;
}

}  // namespace hsig::search
