// The k best homology classes on a 2-D map read from a file, with the libraries directly: read the map, put one
// skeleton point in each obstacle, search.  Usage: plan_2d [MAP.pgm|.png|.map|.yaml]; without an argument, a map
// drawn here.
#include <cstdio>
#include <hsig/io/map2d.hpp>
#include <hsig/search/grid_space_2d.hpp>
#include <hsig/search/lifted_astar.hpp>
#include <hsig/topology/representative_points.hpp>
#include <memory>

int main(int argc, char** argv) {
  namespace k = hsig::kernel;
  namespace s = hsig::search;
  auto map = std::make_shared<k::GridMap2D>();
  int sx = 1, sy = 10, gx = 38, gy = 10;
  if (argc > 1) {
    *map = hsig::io::read_map_any(argv[1]);
    sx = sy = 0;
    gx = map->grid.width - 1;
    gy = map->grid.height - 1;
  } else {
    map->grid.width = 40;
    map->grid.height = 20;
    map->grid.occupied.assign(800, 0);
    for (int y = 6; y < 14; ++y)
      for (int x = 12; x < 16; ++x) map->grid.occupied[y * 40 + x] = map->grid.occupied[y * 40 + x + 12] = 1;
  }
  const k::Chain points = hsig::topology::representative_points(map->grid);
  const s::GridSpace2D space(std::shared_ptr<const k::Grid2D>(map, &map->grid), s::point_cells(points));
  s::ClassQuery q;
  q.k = 5;
  s::SearchBounds bounds;
  bounds.max_seconds = 10;
  const auto r = s::lifted_astar(space, space.vertex(sx, sy), space.vertex(gx, gy), q, bounds);
  for (const auto& c : r.classes) {
    std::printf("class %zu: cost %.3f, signature", c.rank, c.cost);
    for (auto x : s::to_dense(c.signature, space.obstacle_count())) std::printf(" %lld", static_cast<long long>(x));
    std::printf("\n");
  }
  std::printf("stopped by %s after %zu expansions\n", s::to_string(r.stop).c_str(), r.expanded);
  return argc > 1 || (r.classes.size() == 5 && space.obstacle_count() == 2) ? 0 : 1;
}
