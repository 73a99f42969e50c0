#include "hsig/tasks/demo.hpp"

namespace hsig::tasks {

kernel::GridMap2D demo_map() {
  kernel::GridMap2D m;
  m.source = "embedded demo map (200 x 200, two obstacles)";
  m.grid.width = m.grid.height = 200;
  m.grid.occupied.assign(200 * 200, 0);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const bool rect = x >= 60 && x < 90 && y >= 40 && y < 150;
      const bool disk = (x - 140) * (x - 140) + (y - 110) * (y - 110) < 25 * 25;
      m.grid.occupied[y * 200 + x] = rect || disk;
    }
  return m;
}

}  // namespace hsig::tasks
