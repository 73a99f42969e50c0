// A 3-D grid search with a skeleton: a 16^3 grid with a ring obstacle; its skeleton is the ring's core circle.
// Paths from below the ring to above it fall into classes by how they pass it.  A class's signature is the signed
// count of its path's crossings with the skeleton's shadow; between two classes the difference is the linking
// number of the loop the two paths make with the ring (the open paths' own labels depend on the shadow direction).
#include <cmath>
#include <cstdio>
#include <hsig/kernel/generators.hpp>
#include <hsig/search/grid_space_nd.hpp>
#include <memory>

int main() {
  namespace k = hsig::kernel;
  namespace s = hsig::search;
  k::GridND grid;
  grid.shape = {16, 16, 16};
  grid.occupied.assign(grid.size(), 0);
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        // A torus of radii 4 and 1.2 around the z axis through (8, 8, 8), in cell units (cell i spans [i, i+1)).
        const double px = x + 0.5 - 8, py = y + 0.5 - 8, pz = z + 0.5 - 8;
        grid.occupied[grid.index({x, y, z})] = std::hypot(std::hypot(px, py) - 4, pz) <= 1.2;
      }
  // The ring's core circle (radius 4, 48 segments), the generator of H_1 of the obstacle.
  const k::Chain skeleton{3, {k::polygon_circle(3, 48, 4.0, Eigen::Vector3d(8, 8, 8))}};
  s::ClassQuery query;
  query.k = 3;
  s::BaseGraphOptions options;
  options.exact_heuristic = true;
  const auto run = s::lifted_astar_grid(std::make_shared<const k::GridND>(grid), skeleton, /*chebyshev=*/true,
                                        /*resolution=*/1.0, {8, 8, 1}, {8, 8, 14}, query, s::SearchBounds{}, options);
  const auto& first = run.result.classes.front();
  for (const auto& c : run.result.classes) {
    const auto lk = s::to_dense(c.signature, 1)[0] - s::to_dense(first.signature, 1)[0];
    std::printf("class %zu: cost %.3f, %zu cells; with the first class's path it links the ring %lld times\n", c.rank,
                c.cost, c.path.size(), static_cast<long long>(lk));
  }
  // Straight through the hole first; around the ring (one more or one less turn) next.
  const auto& cl = run.result.classes;
  return cl.size() == 3 && cl[0].cost <= cl[1].cost && cl[1].cost <= cl[2].cost ? 0 : 1;
}
