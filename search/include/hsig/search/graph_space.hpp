// Any Boost Graph Library graph as a Space: an IncidenceGraph + VertexListGraph with a vertex index map, an edge
// weight map and vertex positions in R^D, labelled against a skeleton (a (D-2)-cycle chain) by the kernel.
// Roadmaps (kernel::Roadmap) are searched through it too (RoadmapSpace).
#pragma once

#include <Eigen/Core>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graph_concepts.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/errors.hpp"
#include "hsig/kernel/roadmap.hpp"
#include "hsig/search/attempts.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/detail/parallel.hpp"
#include "hsig/search/edge_increments.hpp"
#include "hsig/search/signature_table.hpp"

namespace hsig::search {

/// A BGL graph as a Space.  Vertex ids are the graph's vertex indices (get(vertex_index, g), 0 .. n-1).  Every
/// out-edge v -> u is labelled once, at construction, by EdgeIncrements on the segment pos(v) -> pos(u), on
/// `threads` threads; ids are registered in edge order, whatever the thread count.  Costs come from `weight`
/// (positive and finite, else kernel::InputError).  The heuristic is the Euclidean distance scaled by the least
/// cost per unit length over all edges (admissible and consistent), or the exact cost-to-go once installed.
///
/// Graph: a model of boost::IncidenceGraph and boost::VertexListGraph with an internal vertex_index property.
/// WeightMap: a readable property map from edge descriptors to double.  PositionMap: a readable property map
/// from vertex descriptors to a point with operator[](int) (std::vector<double>, Eigen vectors, std::array, ...).
template <class Graph, class WeightMap, class PositionMap>
class GraphSpace {
  BOOST_CONCEPT_ASSERT((boost::IncidenceGraphConcept<Graph>));
  BOOST_CONCEPT_ASSERT((boost::VertexListGraphConcept<Graph>));
  using Traits = boost::graph_traits<Graph>;

 public:
  using Vertex = std::uint32_t;  ///< the graph's vertex index

  /// The graph is shared, not copied; it must not change while the space lives.  `dimension` is D, the number of
  /// coordinates read from each position; the skeleton must be in R^D.  Throws kernel::DegenerateDirection when
  /// an edge is in special position for `attempt` (the caller retries), kernel::DegenerateGeometry when an edge
  /// meets the skeleton.
  GraphSpace(std::shared_ptr<const Graph> graph, WeightMap weight, PositionMap position, int dimension,
             const kernel::Chain& skeleton, int attempt = 0, EdgeSignatureKind kind = EdgeSignatureKind::Exact,
             int threads = 1)
      : graph_(std::move(graph)) {
    if (!graph_) throw kernel::InputError("GraphSpace: no graph");
    if (skeleton.dimension != dimension)
      throw kernel::InputError("the skeleton is in R^" + std::to_string(skeleton.dimension) +
                               " but the graph is in R^" + std::to_string(dimension));
    const Graph& g = *graph_;
    const auto index = boost::get(boost::vertex_index, g);
    const std::size_t n = boost::num_vertices(g);
    if (n >= 0xFFFFFFFFull) throw kernel::LimitExceeded("GraphSpace: too many vertices for 32-bit ids");
    descriptors_.resize(n);
    coords_.resize(dimension, static_cast<Eigen::Index>(n));
    for (auto [it, end] = boost::vertices(g); it != end; ++it) {
      const std::size_t i = boost::get(index, *it);
      if (i >= n) throw kernel::InputError("GraphSpace: a vertex index is outside 0 .. num_vertices - 1");
      descriptors_[i] = *it;
      using boost::get;
      const auto& p = get(position, *it);
      for (int d = 0; d < dimension; ++d) {
        coords_(d, static_cast<Eigen::Index>(i)) = p[d];
        if (!std::isfinite(p[d]))
          throw kernel::InputError("GraphSpace: vertex " + std::to_string(i) + " has a non-finite coordinate");
      }
    }
    // Arcs in out-edge order, vertex by vertex: the labels are looked up by position, not by edge descriptor.
    first_.assign(n + 1, 0);
    for (std::size_t v = 0; v < n; ++v) {
      for (auto [e, end] = boost::out_edges(descriptors_[v], g); e != end; ++e) {
        using boost::get;
        const double cost = get(weight, *e);
        if (!(cost > 0) || !std::isfinite(cost))
          throw kernel::InputError("GraphSpace: the edge " + std::to_string(v) + " -> " +
                                   std::to_string(boost::get(index, boost::target(*e, g))) +
                                   " has a cost that is not positive and finite");
        arcs_.push_back({static_cast<Vertex>(boost::get(index, boost::target(*e, g))), cost, 0});
      }
      first_[v + 1] = arcs_.size();
    }
    labels_ = std::make_shared<const EdgeIncrements>(skeleton, kind, attempt);
    const EdgeIncrements& labels = *labels_;
    std::vector<SparseSignature> inc(arcs_.size());
    detail::parallel_for_chunks(n, threads, [&](std::size_t v0, std::size_t v1) {
      for (std::size_t v = v0; v < v1; ++v)
        for (std::size_t a = first_[v]; a < first_[v + 1]; ++a)
          if (arcs_[a].to != v)
            inc[a] = labels.segment(coords_.col(static_cast<Eigen::Index>(v)).data(),
                                    coords_.col(static_cast<Eigen::Index>(arcs_[a].to)).data());
    });
    scale_ = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < n; ++v)
      for (std::size_t a = first_[v]; a < first_[v + 1]; ++a) {
        arcs_[a].inc = table_.add_increment(inc[a]);
        const double len = (coords_.col(static_cast<Eigen::Index>(v)) - coords_.col(arcs_[a].to)).norm();
        if (len > 0) scale_ = std::min(scale_, arcs_[a].cost / len);
        if (len == 0) scale_ = 0;  // a zero-length edge of positive cost: only h = 0 is consistent for it
      }
    if (!std::isfinite(scale_)) scale_ = 0;
  }

  /// Space concept: the table the increment ids belong to.
  SignatureTable& table() const { return table_; }
  /// The graph the space searches.
  const Graph& graph() const { return *graph_; }
  /// Space concept: the number of vertices.
  std::size_t vertex_count() const { return descriptors_.size(); }
  /// The graph's descriptor of vertex id v.
  typename Traits::vertex_descriptor descriptor(Vertex v) const { return descriptors_[v]; }
  /// The vertex positions the labels were computed from (D x n).
  const Eigen::MatrixXd& positions() const { return coords_; }
  /// Frame hook (signature_frame.hpp): the skeleton the labels count.
  const kernel::Chain& skeleton() const { return labels_->skeleton(); }
  /// Frame hook: vertex v's position.
  Eigen::VectorXd point(Vertex v) const { return coords_.col(static_cast<Eigen::Index>(v)); }
  /// Frame hook: paths run between the start's and the goal's positions.
  std::pair<Eigen::VectorXd, Eigen::VectorXd> frame_ends(Vertex start, Vertex goal) const {
    return {point(start), point(goal)};
  }
  /// Frame hook: this space's labels of the polyline's segments.
  SparseSignature polyline_labels(const Eigen::MatrixXd& points) const { return labels_->polyline(points); }
  /// Space concept: undirected graphs have symmetric moves.
  bool symmetric_moves() const { return std::is_same_v<typename Traits::directed_category, boost::undirected_tag>; }

  /// Space concept: the out-edges of v, f(u, cost).
  template <class F>
  void for_each_move(Vertex v, F&& f) const {
    for (std::size_t i = first_[v]; i < first_[v + 1]; ++i) f(arcs_[i].to, arcs_[i].cost);
  }
  /// Space concept: f(u, cost, increment) for every out-edge v -> u.
  template <class F>
  void for_each_neighbor(Vertex v, F&& f) const {
    for (std::size_t i = first_[v]; i < first_[v + 1]; ++i) f(arcs_[i].to, arcs_[i].cost, arcs_[i].inc);
  }
  /// Space concept: the exact cost-to-go (exact_cost_to_go) as heuristic; nullptr: the scaled Euclidean distance.
  void set_cost_to_go(CostToGo h) { cost_to_go_ = std::move(h); }
  /// Space concept: the exact cost-to-go when installed, else the scaled Euclidean distance.
  double heuristic(Vertex v, Vertex goal) const {
    if (cost_to_go_) return (*cost_to_go_)[v];
    return scale_ * (coords_.col(v) - coords_.col(goal)).norm();
  }
  /// Space concept: starts fetching v's cost-to-go entry, when a table is installed.
  void prefetch_heuristic(Vertex v) const {
    if (cost_to_go_) kernel::prefetch(cost_to_go_->data() + v);
  }

 private:
  struct Arc {
    Vertex to;
    double cost;
    std::uint32_t inc;
  };
  std::shared_ptr<const Graph> graph_;
  std::vector<typename Traits::vertex_descriptor> descriptors_;
  Eigen::MatrixXd coords_;
  std::vector<std::size_t> first_;
  std::vector<Arc> arcs_;
  mutable SignatureTable table_;
  std::shared_ptr<const EdgeIncrements> labels_;  // kept for the frame hooks
  double scale_ = 0;
  CostToGo cost_to_go_;
};

/// The BGL graph a roadmap is searched on: vertex i is roadmap vertex i, edges carry their cost as edge_weight.
using RoadmapGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                           boost::property<boost::edge_weight_t, double>>;

namespace detail {
// Roadmap vertex positions as a property map over RoadmapGraph's vertices (column i of the coordinates).
struct RoadmapPositions {
  using key_type = std::size_t;
  using value_type = Eigen::VectorXd;
  using reference = value_type;
  using category = boost::readable_property_map_tag;
  std::shared_ptr<const kernel::Roadmap> map;
  friend value_type get(const RoadmapPositions& p, std::size_t v) {
    return p.map->coords.col(static_cast<Eigen::Index>(v));
  }
};
}  // namespace detail

/// The GraphSpace a RoadmapSpace is.
using RoadmapSpaceBase = GraphSpace<RoadmapGraph, boost::property_map<RoadmapGraph, boost::edge_weight_t>::const_type,
                                    detail::RoadmapPositions>;

/// A roadmap as a Space: GraphSpace over the roadmap's own BGL graph, which it owns.
class RoadmapSpace : public RoadmapSpaceBase {
 public:
  /// Labels the roadmap's edges against the skeleton (see GraphSpace); the roadmap is shared.  Throws
  /// kernel::InputError for an edge naming a missing vertex, and as GraphSpace does.
  RoadmapSpace(std::shared_ptr<const kernel::Roadmap> map, const kernel::Chain& skeleton, int attempt = 0,
               EdgeSignatureKind kind = EdgeSignatureKind::Exact, int threads = 1);
  /// The roadmap the space searches.
  const kernel::Roadmap& roadmap() const { return *map_; }

 private:
  RoadmapSpace(std::shared_ptr<const kernel::Roadmap> map, std::shared_ptr<const RoadmapGraph> graph,
               const kernel::Chain& skeleton, int attempt, EdgeSignatureKind kind, int threads);
  std::shared_ptr<const kernel::Roadmap> map_;
};

/// The lifted search on a roadmap with retry over attempts (as lifted_astar_grid); edges are labelled up front, on
/// options.precompute_threads threads (at least one).  Throws kernel::InputError when start or goal is not a
/// vertex.
SpaceSearch<RoadmapSpace> lifted_astar_roadmap(std::shared_ptr<const kernel::Roadmap> map,
                                               const kernel::Chain& skeleton, std::uint32_t start, std::uint32_t goal,
                                               const ClassQuery& query, const SearchBounds& bounds,
                                               const BaseGraphOptions& options = {}, FunctionVisitor visitor = {},
                                               const QueryPreparation<RoadmapSpace>& prepare = {});

}  // namespace hsig::search
