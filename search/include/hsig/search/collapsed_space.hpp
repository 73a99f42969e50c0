// Quotient spaces (paper section 7, Proposition 7 and Corollary 3): homology classes of paths in (R^D - O) / L,
// where L, a region of free vertices, is collapsed to a point.  CollapsedSpace wraps any Space (2-D maps, grids,
// roadmaps, BGL graphs): Q, the signatures of the cycles inside L, is computed from a cycle basis of the subgraph in
// L as an integer lattice, and the search's signatures are interned modulo Q (IntegerLattice::reduce), so lifted
// states {v, c} and {v, c'} are one state exactly when c - c' lies in Q.  The goal lies in L (one per connected
// component of L); paths to different components are different classes.
//
// Two modes, as in the paper's "Search-based Implementation":
//  - Identified: the search in the identified graph; edges with both ends in L cost `collapse_cost` (default 0).
//    A path may leave and re-enter L.
//  - Connected: the two-phase variant that keeps the part of each path outside L connected.  Inside L only the
//    edges of a shortest-path tree towards the component's goal are moves (cost `collapse_cost` each), so a path
//    goes from the start to a vertex of L's boundary through the rest of the space and then along the tree to the
//    goal; with p(v) the signature of the tree path from the goal to v, the class of a path that meets L at v with
//    signature c is c - p(v) modulo Q — the paper's boundary identification.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hsig/kernel/errors.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/integer_lattice.hpp"
#include "hsig/search/signature_frame.hpp"
#include "hsig/search/signature_table.hpp"
#include "hsig/search/space.hpp"

namespace hsig::search {

/// How the collapsed region is searched (see the header comment).
enum class CollapseMode { Identified, Connected };

/// The collapsed region L and how to search with it: the problem's side of a quotient-space search.
struct CollapseOptions {
  std::vector<std::uint8_t> in_region;  ///< per base vertex: 1 = in L (must be free, i.e. a vertex of the graph)
  double collapse_cost = 0;             ///< cost of an edge with both ends in L (>= 0, finite)
  CollapseMode mode = CollapseMode::Identified;  ///< the paper's identified graph, or its connected variant
};

/// Signatures of classes in a collapsed space carry one extra entry naming the component of L the path ends in,
/// at obstacle index kComponentTag + component; these entries are never reduced (paths to different components
/// are different classes, relative cycles with boundary in two components of L).
inline constexpr std::uint32_t kComponentTag = 0x80000000u;

/// A class signature of a collapsed space split into the component of L reached and the canonical signature over
/// the real obstacles.
struct CollapsedSignature {
  std::size_t component = 0;  ///< which connected component of L the path ends in
  SparseSignature signature;  ///< canonical modulo Q
};

/// Splits a class signature of a CollapsedSpace (see kComponentTag).
inline CollapsedSignature split_collapsed(const SparseSignature& s) {
  CollapsedSignature out;
  for (const auto& [k, v] : s) {
    if (k >= kComponentTag)
      out.component = k - kComponentTag;
    else
      out.signature.emplace_back(k, v);
  }
  return out;
}

/// A Space whose region L is collapsed (see the header comment).  Base: a Space with vertex_count(); it is shared,
/// never changed (the collapsed space interns its signatures in its own table).
template <class Base>
class CollapsedSpace {
 public:
  /// The base space's vertex ids.
  using Vertex = typename Base::Vertex;

  /// Builds L's components, their goals (`goal` for its own component, the lowest vertex of each other one), the
  /// shortest-path trees inside L from those goals (base costs) with the signatures p(v) of their paths, and Q from
  /// the non-tree edges inside L.  Throws kernel::InputError when the region's size is not the vertex count, the
  /// goal is not in L, or the collapse cost is negative or not finite; kernel::DegenerateDirection from the base's
  /// edge labels (a retry with another direction, as for any search).
  CollapsedSpace(std::shared_ptr<Base> base, CollapseOptions options, Vertex goal)
      : base_(std::move(base)), options_(std::move(options)) {
    static_assert(has_vertex_count<Base>::value, "a collapsed space needs a base Space with vertex_count()");
    const std::size_t n = base_->vertex_count();
    if (options_.in_region.size() != n)
      throw kernel::InputError("the collapsed region has " + std::to_string(options_.in_region.size()) +
                               " entries for " + std::to_string(n) + " vertices");
    if (!(options_.collapse_cost >= 0) || !std::isfinite(options_.collapse_cost))
      throw kernel::InputError("the collapse cost must be finite and >= 0");
    if (goal >= n || !options_.in_region[goal])
      throw kernel::InputError("the goal does not lie in the collapsed region");
    component_.assign(n, -1);
    parent_.assign(n, kNone);
    parent_increment_.assign(n, 0);
    std::vector<double> tree_cost(n, std::numeric_limits<double>::infinity());
    std::vector<std::uint32_t> p_from(n, 0);  // the base increment of the tree edge parent -> v
    SignatureTable scratch;                   // p(v), without any reduction
    std::vector<std::uint32_t> p(n, SignatureTable::kZero);
    auto grow = [&](Vertex root) {
      const int c = static_cast<int>(goals_.size());
      goals_.push_back(root);
      sizes_.push_back(0);
      using Item = std::pair<double, Vertex>;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
      tree_cost[root] = 0;
      heap.push({0.0, root});
      while (!heap.empty()) {
        const double d = heap.top().first;  // not a structured binding: C++17 lambdas cannot capture one
        const Vertex v = heap.top().second;
        heap.pop();
        if (component_[v] >= 0) continue;
        component_[v] = c;
        ++sizes_.back();
        base_->for_each_neighbor(v, [&](Vertex u, double cost, std::uint32_t inc) {
          if (u >= n || !options_.in_region[u] || component_[u] >= 0) return;
          if (d + cost < tree_cost[u]) {
            tree_cost[u] = d + cost;
            parent_[u] = v;  // the tree edge u -> v runs towards the goal
            p_from[u] = inc;
            heap.push({d + cost, u});
          }
        });
        if (v != root) p[v] = scratch.apply(p[parent_[v]], scratch.add_increment(base_->table().increment(p_from[v])));
      }
    };
    grow(goal);
    for (std::size_t v = 0; v < n; ++v)
      if (options_.in_region[v] && component_[v] < 0) grow(static_cast<Vertex>(v));
    // Q: every edge u -> w inside L closes the cycle goal ~> u -> w ~> goal, of signature p(u) + inc - p(w); the
    // tree edges close trivial ones, the others a cycle basis of each component.
    for (std::size_t v = 0; v < n; ++v) {
      if (!options_.in_region[v]) continue;
      base_->for_each_neighbor(static_cast<Vertex>(v), [&](Vertex u, double, std::uint32_t inc) {
        if (u >= n || !options_.in_region[u]) return;
        if (u == parent_[v]) parent_increment_[v] = own(inc);  // the tree edge v -> parent, for the connected mode
        const std::uint32_t through = scratch.apply(p[v], scratch.add_increment(base_->table().increment(inc)));
        if (through == p[u]) return;  // interned: equal ids, equal signatures — a cycle of signature 0
        // p(v) + inc(v -> u) - p(u), as a sparse sum.
        SparseSignature cyc = scratch.get(through);
        for (const auto& [k, x] : scratch.get(p[u])) cyc.emplace_back(k, -x);
        cyc = normalized(std::move(cyc));
        if (!lattice_.contains(cyc)) lattice_.add(cyc);
      });
    }
    const IntegerLattice* q = &lattice_;
    table_.set_canonical_form([q](const SparseSignature& s) { return q->reduce(s); });
    closures_.resize(goals_.size());
    for (std::size_t c = 0; c < goals_.size(); ++c) {
      SparseSignature tag{{kComponentTag + static_cast<std::uint32_t>(c), 1}};
      if constexpr (has_signature_frame_v<Base>) {
        // Another component's paths go on along the reference path from its goal to the goal (see the hooks).
        if (c > 0) {
          closures_[c] =
              kernel::path_frame(base_->skeleton(), base_->point(goals_[c]), base_->point(goals_[0])).reference;
          for (const auto& e : base_->polyline_labels(closures_[c])) tag.push_back(e);
        }
      }
      tags_.push_back(table_.add_increment(normalized(std::move(tag))));
    }
  }

  CollapsedSpace(const CollapsedSpace&) = delete;             ///< the table's canonical form refers to lattice_
  CollapsedSpace& operator=(const CollapsedSpace&) = delete;  ///< as the copy constructor

  /// Space concept: the table of this space's (reduced) signatures.
  SignatureTable& table() const { return table_; }
  /// Space concept: the base's vertices.
  std::size_t vertex_count() const { return base_->vertex_count(); }
  /// The base space.
  const Base& base() const { return *base_; }
  /// Q, the signatures of the cycles inside L.
  const IntegerLattice& lattice() const { return lattice_; }
  /// The number of connected components of L.
  std::size_t component_count() const { return goals_.size(); }
  /// The goal of component c (the given goal for its own component).
  Vertex component_goal(std::size_t c) const { return goals_[c]; }
  /// The number of vertices of component c.
  std::size_t component_size(std::size_t c) const { return sizes_[c]; }
  /// The component of L holding v, or -1 when v is not in L.
  int component_of(Vertex v) const { return component_[v]; }
  /// True when v is in L.
  bool in_region(Vertex v) const { return options_.in_region[v] != 0; }
  /// The options the space was built with.
  const CollapseOptions& options() const { return options_; }

  /// Space concept: the moves, with this space's costs (see the header comment).
  template <class F>
  void for_each_move(Vertex v, F&& f) const {
    moves(
        v, [&](Vertex u, double cost, std::uint32_t) { f(u, cost); }, false);
  }
  /// Space concept: the moves with their increments in this space's table.
  template <class F>
  void for_each_neighbor(Vertex v, F&& f) const {
    moves(v, std::forward<F>(f), true);
  }
  /// Frame hooks (signature_frame.hpp), when the base has them: the base's skeleton, points and labels, and the ends
  /// of the base's paths from start to goal.  A path to another component c of L is labelled as if it went on from
  /// that component's goal along component_closure(c) to the goal, so that every class is in the frame of start and
  /// goal.
  template <class B = Base, class = std::enable_if_t<has_signature_frame_v<B>>>
  const kernel::Chain& skeleton() const {
    return base_->skeleton();
  }
  /// Frame hook: the base's point of v.
  template <class B = Base, class = std::enable_if_t<has_signature_frame_v<B>>>
  Eigen::VectorXd point(Vertex v) const {
    return base_->point(v);
  }
  /// Frame hook: the base's ends of the paths from start to goal.
  template <class B = Base, class = std::enable_if_t<has_signature_frame_v<B>>>
  std::pair<Eigen::VectorXd, Eigen::VectorXd> frame_ends(Vertex start, Vertex goal) const {
    return base_->frame_ends(start, goal);
  }
  /// Frame hook: the base's labels of a polyline.
  template <class B = Base, class = std::enable_if_t<has_signature_frame_v<B>>>
  SparseSignature polyline_labels(const Eigen::MatrixXd& points) const {
    return base_->polyline_labels(points);
  }
  /// The polyline (D x m, the base's coordinates) from component c's goal to the goal that its paths are labelled
  /// as continuing along: the frame's reference path between the two goals; empty for the goal's own component and
  /// for bases without the frame hooks.
  const Eigen::MatrixXd& component_closure(std::size_t c) const { return closures_.at(c); }

  /// Space concept: the goals are one vertex per component of L (the `goal` argument is not needed).
  bool is_goal(Vertex v, Vertex) const { return component_[v] >= 0 && goals_[component_[v]] == v; }
  /// Space concept: a goal's tag entry (kComponentTag + its component).
  std::uint32_t goal_increment(Vertex v) const { return tags_[static_cast<std::size_t>(component_[v])]; }
  /// Space concept: the exact cost-to-go of this space (to its goal set) as the heuristic; nullptr: 0 (Dijkstra),
  /// since the base's heuristics overestimate once L's edges are cheaper.
  void set_cost_to_go(CostToGo h) { cost_to_go_ = std::move(h); }
  /// Space concept: the cost-to-go table's entry, or 0 without one.
  double heuristic(Vertex v, Vertex) const { return cost_to_go_ ? (*cost_to_go_)[v] : 0.0; }
  /// Space concept: starts fetching v's cost-to-go entry, when a table is installed.
  void prefetch_heuristic(Vertex v) const {
    if (cost_to_go_) kernel::prefetch(cost_to_go_->data() + v);
  }
  /// Space concept: labels every edge of the base now (when the base can).
  void precompute_increments(int threads) {
    if constexpr (has_precompute_increments<Base>::value) base_->precompute_increments(threads);
  }

 private:
  static constexpr Vertex kNone = std::numeric_limits<Vertex>::max();

  // f(u, cost, increment in this space's table) for the moves from v; with_labels false: the increment is not asked
  // of the base (and passed as 0).
  template <class F>
  void moves(Vertex v, F&& f, bool with_labels) const {
    const bool inside = options_.in_region[v] != 0;
    if (inside && options_.mode == CollapseMode::Connected) {
      if (parent_[v] != kNone) f(parent_[v], options_.collapse_cost, with_labels ? parent_increment_[v] : 0u);
      return;
    }
    auto cost_of = [&](Vertex u, double cost) {
      return inside && options_.in_region[u] ? options_.collapse_cost : cost;
    };
    if (with_labels)
      base_->for_each_neighbor(v, [&](Vertex u, double cost, std::uint32_t inc) { f(u, cost_of(u, cost), own(inc)); });
    else
      detail::for_each_move(*base_, v, [&](Vertex u, double cost) { f(u, cost_of(u, cost), 0u); });
  }

  // This table's id of a base increment id (registered on first use).
  std::uint32_t own(std::uint32_t inc) const {
    if (inc == 0) return 0;
    if (inc >= own_.size()) own_.resize(base_->table().increment_count(), kUnmapped);
    std::uint32_t& id = own_[inc];
    if (id == kUnmapped) id = table_.add_increment(base_->table().increment(inc));
    return id;
  }
  static constexpr std::uint32_t kUnmapped = 0xFFFFFFFFu;

  std::shared_ptr<Base> base_;
  CollapseOptions options_;
  IntegerLattice lattice_;
  mutable SignatureTable table_;
  mutable std::vector<std::uint32_t> own_;
  std::vector<int> component_;
  std::vector<Vertex> goals_;
  std::vector<std::size_t> sizes_;
  std::vector<Vertex> parent_;
  std::vector<std::uint32_t> parent_increment_;  // own ids
  std::vector<std::uint32_t> tags_;
  std::vector<Eigen::MatrixXd> closures_;  // per component: component_closure()
  CostToGo cost_to_go_;
};

}  // namespace hsig::search
