// Must not compile: a Space without table().  The test checks that the compiler's message names the missing part.
#include "hsig/search/lifted_astar.hpp"

struct NoTable {
  using Vertex = std::uint32_t;
  template <class F>
  void for_each_neighbor(Vertex, F&&) const {}
  double heuristic(Vertex, Vertex) const { return 0; }
};

int main() {
  hsig::search::ClassQuery q;
  hsig::search::lifted_astar(NoTable{}, 0, 1, q);
}
