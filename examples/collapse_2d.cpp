// A quotient space (paper section 7): two obstacles in a rectangle whose border band L is collapsed to a point.
// The search returns the k best classes of paths from the start to L; a winding around the left obstacle one way
// and around the right one the other way are one class there, since a cycle around the band encloses both.
// The example checks what the mathematics says: Q is spanned by (1, 1), and the classes differ modulo Q.
#include <cstdio>
#include <hsig/search/collapsed_space.hpp>
#include <hsig/search/cost_to_go.hpp>
#include <hsig/search/grid_space_2d.hpp>
#include <hsig/search/lifted_astar.hpp>
#include <memory>
#include <set>

int main() {
  namespace k = hsig::kernel;
  namespace s = hsig::search;
  const int W = 60, H = 40;
  auto grid = std::make_shared<k::Grid2D>();
  grid->width = W;
  grid->height = H;
  grid->occupied.assign(W * H, 0);
  for (int y = 14; y < 26; ++y)
    for (int x = 0; x < W; ++x)
      if ((x >= 13 && x < 24) || (x >= 36 && x < 47)) grid->occupied[y * W + x] = 1;
  // One skeleton point per obstacle, and the base space.
  auto base = std::make_shared<s::GridSpace2D>(grid, std::vector<std::pair<int, int>>{{18, 20}, {41, 20}});
  // L: the band of width 2 along the border; the goal lies in it.
  s::CollapseOptions L;
  L.in_region.assign(W * H, 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) L.in_region[y * W + x] = x < 2 || x >= W - 2 || y < 2 || y >= H - 2;
  L.mode = s::CollapseMode::Identified;  // or Connected: the part of each path outside L in one piece
  const auto start = base->vertex(29, 6), goal = base->vertex(0, 0);
  s::CollapsedSpace<s::GridSpace2D> space(base, L, goal);
  space.set_cost_to_go(s::exact_cost_to_go(space, goal));
  s::ClassQuery q;
  q.k = 5;
  const auto r = s::lifted_astar(space, start, goal, q);
  std::printf("Q: rank %zu, basis", space.lattice().rank());
  for (const auto& row : space.lattice().basis())
    for (auto x : s::to_dense(row.entries, 2)) std::printf(" %lld", static_cast<long long>(x));
  std::printf("\n");
  std::set<s::SparseSignature> classes;
  for (const auto& c : r.classes) {
    const auto split = s::split_collapsed(c.signature);  // canonical modulo Q, and the component of L reached
    const auto raw = s::path_signature(*base, c.path);   // the path's own signature
    std::printf("class %zu: cost %.1f, canonical (%lld, %lld), raw (%lld, %lld)\n", c.rank, c.cost,
                static_cast<long long>(s::to_dense(split.signature, 2)[0]),
                static_cast<long long>(s::to_dense(split.signature, 2)[1]),
                static_cast<long long>(s::to_dense(raw, 2)[0]), static_cast<long long>(s::to_dense(raw, 2)[1]));
    classes.insert(space.lattice().reduce(raw));
  }
  const bool q_ok = space.lattice().rank() == 1 && space.lattice().contains({{0, 1}, {1, 1}});
  return q_ok && r.classes.size() == 5 && classes.size() == 5 ? 0 : 1;
}
