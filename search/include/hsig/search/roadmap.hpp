// General geometric graphs (roadmaps) as base graphs for the lifted search: read with BGL's GraphML reader
// (vertex keys x, y and optionally z, t for coordinates in R^2..R^4; optional edge key weight), edge costs =
// weight or Euclidean length, a consistent Euclidean heuristic, and exact edge signatures from the kernel.
#pragma once

#include "hsig/kernel/exact.hpp"
#include "hsig/search/base_graph_options.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/lifted_astar.hpp"
#include "hsig/search/signature_table.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace hsig::search {

struct Roadmap {
  int dimension = 2;
  Eigen::MatrixXd coords;  // D x n
  struct Edge {
    std::uint32_t a, b;
    double cost;
  };
  std::vector<Edge> edges;  // undirected
};

// Reads GraphML, or Graphviz (.dot / .gv, node attributes x, y[, z, t], edge attribute weight).  Throws
// InputError naming the file on malformed input or missing coordinates.
Roadmap read_graphml_roadmap(const std::string& path);

class RoadmapSpace {
 public:
  using Vertex = std::uint32_t;
  // Precomputes every edge's signature (shadow direction or phi base point `attempt`; throws
  // DegenerateDirection) on `threads` threads; the table is filled in edge order, whatever the thread count.
  RoadmapSpace(const Roadmap& map, const Chain& skeleton, SignatureTable& table, int attempt,
               EdgeSignatureKind kind = EdgeSignatureKind::Exact, int threads = 1);

  template <class F>
  void for_each_move(Vertex v, F&& f) const {
    for (std::size_t i = first_[v]; i < first_[v + 1]; ++i) f(adj_[i].to, adj_[i].cost);
  }
  template <class F>
  void for_each_neighbor(Vertex v, F&& f) const {
    for (std::size_t i = first_[v]; i < first_[v + 1]; ++i) f(adj_[i].to, adj_[i].cost, adj_[i].inc);
  }
  // The exact cost-to-go (exact_cost_to_go) as heuristic; nullptr: the scaled Euclidean distance.
  void set_cost_to_go(CostToGo h) { cost_to_go_ = std::move(h); }
  double heuristic(Vertex v, Vertex goal) const {
    if (cost_to_go_) return (*cost_to_go_)[v];
    return scale_ * (map_.coords.col(v) - map_.coords.col(goal)).norm();
  }
  bool symmetric_moves() const { return true; }  // every move's reverse is a move of the same cost
  std::size_t vertex_count() const { return static_cast<std::size_t>(map_.coords.cols()); }

 private:
  struct Arc {
    Vertex to;
    double cost;
    std::uint32_t inc;
  };
  const Roadmap& map_;
  std::vector<std::size_t> first_;
  std::vector<Arc> adj_;
  double scale_ = 1.0;  // min cost / length over edges: keeps the Euclidean heuristic admissible and consistent
  CostToGo cost_to_go_;
};

// The lifted search on a roadmap with retry over attempts (as lifted_astar_grid); edges are always labelled up
// front, on options.precompute_threads threads (at least one).
SearchResult<std::uint32_t> lifted_astar_roadmap(const Roadmap& map, const Chain& skeleton, std::uint32_t start,
                                                 std::uint32_t goal, const ClassQuery& query,
                                                 const SearchBounds& bounds, SignatureTable& table,
                                                 const BaseGraphOptions& options = {});

}  // namespace hsig::search
