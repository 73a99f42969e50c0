// Roadmaps (general geometric graphs) as plain values: vertex coordinates in R^D and weighted undirected edges.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hsig::kernel {

/// An undirected geometric graph: vertex i at `coords.col(i)` in R^D (D = 2..4), edges with positive finite costs.
struct Roadmap {
  int dimension = 2;       ///< D
  Eigen::MatrixXd coords;  ///< D x n
  /// An undirected edge.
  struct Edge {
    std::uint32_t a;  ///< one end (a vertex index)
    std::uint32_t b;  ///< the other end, != a
    double cost;      ///< > 0: the file's weight, or the Euclidean length
  };
  std::vector<Edge> edges;  ///< the edges, each once
  /// Per vertex: the file's vertex key `collapse` (1 = in the collapsed region of a quotient-space search, 0 or
  /// absent = not); empty when no vertex has the key.
  std::vector<std::uint8_t> collapse;
  /// n, the number of vertices.
  std::size_t vertex_count() const { return static_cast<std::size_t>(coords.cols()); }
};

}  // namespace hsig::kernel
