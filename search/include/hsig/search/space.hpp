// The Space concept: what the lifted search needs of a base graph, written down once and checked at compile time.
//
// Required, for `const S& s`, `typename S::Vertex v, goal`:
//   typename S::Vertex                         an unsigned integer type of at most 32 bits (vertex ids)
//   s.for_each_neighbor(v, f)                  calls f(Vertex u, double cost, std::uint32_t increment) for every
//                                              edge v -> u; cost >= 0 and finite (0: inside a collapsed region);
//                                              increment is an id registered in s.table() (0: the edge crosses nothing)
//   s.heuristic(v, goal) -> double             admissible and consistent lower bound on the cost from v to goal;
//                                              +inf when the goal cannot be reached from v
//   s.table() -> SignatureTable&               the table the increments are registered in (the search interns
//                                              its signatures there too)
// Optional hooks (detected; each has the default given):
//   s.vertex_count() -> std::size_t            vertex ids are 0 .. n-1: enables dense per-vertex state storage and
//                                              the exact cost-to-go heuristic            (default: sparse storage)
//   s.for_each_move(v, f)                      f(Vertex u, double cost): the moves without their labels, cheaper
//                                              for heuristics                 (default: for_each_neighbor)
//   s.is_goal(v, goal) -> bool                 goal sets, e.g. a position at any time      (default: v == goal)
//   s.goal_increment(v) -> std::uint32_t       closes a goal state of a goal set to one reference point before
//                                              its signature is compared                         (default: 0)
//   s.symmetric_moves() -> bool                every move's reverse is a move of the same cost: the exact
//                                              heuristic runs in place                        (default: false)
//   s.prefetch_heuristic(v)                    a hint that heuristic(v, goal) is asked soon: a table heuristic
//                                              starts fetching v's entry                        (default: nothing)
//   s.prefetch_move_targets(v, table)          a hint that the moves of v read table[u] (a const double* indexed
//                                              by vertex) soon: the exact cost-to-go's backward Dijkstra fetches
//                                              its distances ahead                             (default: nothing)
//   s.set_cost_to_go(CostToGo)                 installs the exact cost-to-go as the heuristic
//   s.precompute_increments(int threads)       labels every edge up front
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "hsig/search/signature_table.hpp"

namespace hsig::search {

namespace detail {
struct NeighborProbe {
  template <class V>
  void operator()(V, double, std::uint32_t) const {}
};
struct MoveProbe {
  template <class V>
  void operator()(V, double) const {}
};
template <class S, class = void>
struct has_vertex_type : std::false_type {};
template <class S>
struct has_vertex_type<S, std::void_t<typename S::Vertex>> : std::true_type {};
}  // namespace detail

/// Which parts of the Space concept S provides (see the header comment).
template <class S, class = void>
struct has_for_each_neighbor : std::false_type {};
template <class S>
struct has_for_each_neighbor<S, std::void_t<decltype(std::declval<const S&>().for_each_neighbor(
                                    std::declval<typename S::Vertex>(), detail::NeighborProbe{}))>> : std::true_type {};
template <class S, class = void>
struct has_heuristic : std::false_type {};
template <class S>
struct has_heuristic<
    S,
    std::enable_if_t<std::is_convertible_v<decltype(std::declval<const S&>().heuristic(
                                               std::declval<typename S::Vertex>(), std::declval<typename S::Vertex>())),
                                           double>>> : std::true_type {};
template <class S, class = void>
struct has_table : std::false_type {};
template <class S>
struct has_table<S, std::enable_if_t<std::is_same_v<decltype(std::declval<const S&>().table()), SignatureTable&>>>
    : std::true_type {};
template <class S, class = void>
struct has_vertex_count : std::false_type {};
template <class S>
struct has_vertex_count<S, std::void_t<decltype(static_cast<std::size_t>(std::declval<const S&>().vertex_count()))>>
    : std::true_type {};
template <class S, class = void>
struct has_for_each_move : std::false_type {};
template <class S>
struct has_for_each_move<S, std::void_t<decltype(std::declval<const S&>().for_each_move(
                                std::declval<typename S::Vertex>(), detail::MoveProbe{}))>> : std::true_type {};
template <class S, class = void>
struct has_goal_set : std::false_type {};
template <class S>
struct has_goal_set<S, std::void_t<decltype(static_cast<bool>(std::declval<const S&>().is_goal(
                           std::declval<typename S::Vertex>(), std::declval<typename S::Vertex>())))>>
    : std::true_type {};
template <class S, class = void>
struct has_goal_increment : std::false_type {};
template <class S>
struct has_goal_increment<S, std::void_t<decltype(static_cast<std::uint32_t>(std::declval<const S&>().goal_increment(
                                 std::declval<typename S::Vertex>())))>> : std::true_type {};
template <class S, class = void>
struct has_symmetric_moves : std::false_type {};
template <class S>
struct has_symmetric_moves<S, std::void_t<decltype(static_cast<bool>(std::declval<const S&>().symmetric_moves()))>>
    : std::true_type {};
template <class S, class = void>
struct has_prefetch_heuristic : std::false_type {};
template <class S>
struct has_prefetch_heuristic<
    S, std::void_t<decltype(std::declval<const S&>().prefetch_heuristic(std::declval<typename S::Vertex>()))>>
    : std::true_type {};
template <class S, class = void>
struct has_prefetch_move_targets : std::false_type {};
template <class S>
struct has_prefetch_move_targets<S, std::void_t<decltype(std::declval<const S&>().prefetch_move_targets(
                                        std::declval<typename S::Vertex>(), std::declval<const double*>()))>>
    : std::true_type {};
template <class S, class = void>
struct has_precompute_increments : std::false_type {};
template <class S>
struct has_precompute_increments<S, std::void_t<decltype(std::declval<S&>().precompute_increments(1))>>
    : std::true_type {};

/// Fails compilation with a message naming the missing part when S is not a Space.  Called by every search.
template <class S>
constexpr bool check_space() {
  static_assert(detail::has_vertex_type<S>::value, "a Space needs a nested type `Vertex` (an unsigned integer)");
  if constexpr (detail::has_vertex_type<S>::value) {
    using V = typename S::Vertex;
    static_assert(std::is_integral_v<V> && std::is_unsigned_v<V> && sizeof(V) <= 4,
                  "Space::Vertex must be an unsigned integer type of at most 32 bits");
    static_assert(has_for_each_neighbor<S>::value,
                  "a Space needs `for_each_neighbor(Vertex v, F f) const` calling f(Vertex u, double cost, "
                  "std::uint32_t increment) for every edge v -> u");
    static_assert(has_heuristic<S>::value,
                  "a Space needs `double heuristic(Vertex v, Vertex goal) const` (admissible and consistent)");
    static_assert(has_table<S>::value,
                  "a Space needs `SignatureTable& table() const`, the table its increment ids belong to");
  }
  return true;
}

namespace detail {
template <class S>
std::size_t vertex_count_or_zero(const S& s) {
  if constexpr (has_vertex_count<S>::value)
    return static_cast<std::size_t>(s.vertex_count());
  else
    return 0;
}
template <class S, class V, class F>
void for_each_move(const S& s, V v, F&& f) {
  if constexpr (has_for_each_move<S>::value)
    s.for_each_move(v, f);
  else
    s.for_each_neighbor(v, [&](V u, double cost, std::uint32_t) { f(u, cost); });
}
template <class S, class V>
bool is_goal(const S& s, V v, V goal) {
  if constexpr (has_goal_set<S>::value)
    return s.is_goal(v, goal);
  else
    return v == goal;
}
template <class S, class V>
std::uint32_t goal_increment(const S& s, V v) {
  if constexpr (has_goal_increment<S>::value)
    return s.goal_increment(v);
  else
    return 0;
}
template <class S, class V>
void prefetch_heuristic(const S& s, V v) {
  if constexpr (has_prefetch_heuristic<S>::value) s.prefetch_heuristic(v);
}
template <class S>
bool symmetric_moves(const S& s) {
  if constexpr (has_symmetric_moves<S>::value)
    return s.symmetric_moves();
  else
    return false;
}
}  // namespace detail

}  // namespace hsig::search
