// A user's own graph searched for homology classes, two ways: (1) a Boost Graph Library graph with positions and
// weights, through GraphSpace; (2) a hand-written Space with its own edge labels.
#include <array>
#include <boost/graph/adjacency_list.hpp>
#include <cmath>
#include <cstdio>
#include <hsig/kernel/generators.hpp>
#include <hsig/search/graph_space.hpp>
#include <hsig/search/lifted_astar.hpp>
#include <memory>
#include <vector>

namespace k = hsig::kernel;
namespace s = hsig::search;

// (2) A ring of n vertices around the origin; the only obstacle is a point at the origin.  Going once around
// counter-clockwise adds +1 to its winding number: the edge n-1 -> 0 carries the label, as a ray along +x would.
struct RingSpace {
  using Vertex = std::uint32_t;
  std::uint32_t n = 12;
  mutable s::SignatureTable labels;
  std::uint32_t plus = labels.add_increment({{0, +1}}), minus = labels.add_increment({{0, -1}});
  s::SignatureTable& table() const { return labels; }
  template <class F>
  void for_each_neighbor(Vertex v, F&& f) const {
    const Vertex next = (v + 1) % n, prev = (v + n - 1) % n;
    f(next, 1.0, v == n - 1 ? plus : 0u);  // crossing the ray from below
    f(prev, 1.0, v == 0 ? minus : 0u);
  }
  double heuristic(Vertex, Vertex) const { return 0.0; }  // admissible and consistent
};

int main() {
  // (1) A square lattice graph, 9 x 9, vertex i at (i % 9, i / 9), one point obstacle in the middle cell.
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                      boost::property<boost::vertex_name_t, std::array<double, 2>>,
                                      boost::property<boost::edge_weight_t, double>>;
  auto g = std::make_shared<Graph>(81);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x) {
      boost::put(boost::vertex_name, *g, y * 9 + x, std::array<double, 2>{double(x), double(y)});
      if (x + 1 < 9) boost::add_edge(y * 9 + x, y * 9 + x + 1, 1.0, *g);
      if (y + 1 < 9) boost::add_edge(y * 9 + x, (y + 1) * 9 + x, 1.0, *g);
    }
  const k::Chain obstacle{2, {k::point_cycle(Eigen::Vector2d(4.5, 4.5), "post")}};
  using Space = s::GraphSpace<Graph, boost::property_map<Graph, boost::edge_weight_t>::type,
                              boost::property_map<Graph, boost::vertex_name_t>::type>;
  const Space space(g, boost::get(boost::edge_weight, *g), boost::get(boost::vertex_name, *g), 2, obstacle);
  s::ClassQuery q;
  q.k = 3;
  const auto r = s::lifted_astar(space, 0, 80, q);
  for (const auto& c : r.classes)
    std::printf("lattice class %zu: cost %g, signature %lld\n", c.rank, c.cost,
                static_cast<long long>(s::to_dense(c.signature, 1)[0]));

  // (2) From vertex 0 back to vertex 0: the classes are the winding numbers 0, then +-1, ...
  const RingSpace ring;
  q.k = 3;
  const auto rr = s::lifted_astar(ring, 0, 0, q);
  for (const auto& c : rr.classes)
    std::printf("ring class %zu: cost %g, winding %lld\n", c.rank, c.cost,
                static_cast<long long>(s::to_dense(c.signature, 1)[0]));
  const bool ok = r.classes.size() == 3 && r.classes[0].cost == 16 && r.classes[1].cost == 16 &&
                  rr.classes.size() == 3 && rr.classes[0].cost == 0 && rr.classes[1].cost == 12;
  return ok ? 0 : 1;
}
