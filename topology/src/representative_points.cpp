#include "hsig/topology/representative_points.hpp"

#include <algorithm>
#include <cstdint>

#include "hsig/kernel/generators.hpp"

namespace hsig::topology {

using kernel::Chain;
using kernel::Grid2D;

namespace {

// Union-find over run indices, with path halving.
std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

ObstacleRuns obstacle_runs(const Grid2D& g) {
  ObstacleRuns out;
  out.row_begin.reserve(static_cast<std::size_t>(g.height) + 1);
  std::vector<std::uint32_t> parent;
  for (int y = 0; y < g.height; ++y) {
    out.row_begin.push_back(out.runs.size());
    for (int x = 0; x < g.width;) {
      if (!g.at(x, y)) {
        ++x;
        continue;
      }
      int x1 = x;
      while (x1 < g.width && g.at(x1, y)) ++x1;
      out.runs.push_back({x, x1, 0});
      const auto id = static_cast<std::uint32_t>(parent.size());
      parent.push_back(id);
      x = x1;
    }
    if (y == 0) continue;
    // Join the row's runs with the row above's that touch them, diagonals included: [x0 - 1, x1 + 1) meets [u0, u1).
    std::size_t a = out.row_begin[static_cast<std::size_t>(y) - 1];
    const std::size_t a_end = out.row_begin[static_cast<std::size_t>(y)];
    for (std::size_t b = a_end; b < out.runs.size(); ++b) {
      const auto& rb = out.runs[b];
      while (a < a_end && out.runs[a].x1 < rb.x0) ++a;  // ends before the diagonal neighbour of rb's first cell
      for (std::size_t c = a; c < a_end && out.runs[c].x0 <= rb.x1; ++c) {
        const std::uint32_t ra = find_root(parent, static_cast<std::uint32_t>(c));
        const std::uint32_t rr = find_root(parent, static_cast<std::uint32_t>(b));
        if (ra != rr) parent[std::max(ra, rr)] = std::min(ra, rr);  // the root stays the component's first run
      }
    }
  }
  out.row_begin.push_back(out.runs.size());
  // Labels in the order of each component's first run, which is its first cell in row-major order.
  std::vector<int> label_of_root(parent.size(), -1);
  for (std::size_t i = 0; i < out.runs.size(); ++i) {
    const std::uint32_t r = find_root(parent, static_cast<std::uint32_t>(i));
    if (label_of_root[r] < 0) label_of_root[r] = out.count++;
    out.runs[i].label = label_of_root[r];
  }
  return out;
}

int ObstacleRuns::label_at(int x, int y) const {
  const auto first = runs.begin() + static_cast<std::ptrdiff_t>(row_begin[static_cast<std::size_t>(y)]);
  const auto last = runs.begin() + static_cast<std::ptrdiff_t>(row_begin[static_cast<std::size_t>(y) + 1]);
  const auto it = std::upper_bound(first, last, x, [](int v, const Run& r) { return v < r.x1; });
  return it != last && it->x0 <= x ? it->label : -1;
}

std::vector<int> label_obstacles(const Grid2D& g, int* count) {
  const ObstacleRuns runs = obstacle_runs(g);
  std::vector<int> label(g.occupied.size(), -1);
  for (int y = 0; y < g.height; ++y)
    for (std::size_t i = runs.row_begin[static_cast<std::size_t>(y)]; i < runs.row_begin[static_cast<std::size_t>(y) + 1];
         ++i)
      std::fill(label.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * g.width + runs.runs[i].x0),
                label.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * g.width + runs.runs[i].x1),
                runs.runs[i].label);
  if (count) *count = runs.count;
  return label;
}

Obstacles2D obstacles_2d(const Grid2D& g, std::size_t min_cells) { return obstacles_2d(g, obstacle_runs(g), min_cells); }

Obstacles2D obstacles_2d(const Grid2D& g, const ObstacleRuns& runs, std::size_t min_cells) {
  Obstacles2D out;
  out.components.resize(static_cast<std::size_t>(runs.count));
  std::vector<bool> seen(out.components.size(), false);
  for (int y = 0; y < g.height; ++y)
    for (std::size_t i = runs.row_begin[static_cast<std::size_t>(y)]; i < runs.row_begin[static_cast<std::size_t>(y) + 1];
         ++i) {
      const auto& run = runs.runs[i];
      Obstacle2D& o = out.components[static_cast<std::size_t>(run.label)];
      o.cells += static_cast<std::size_t>(run.x1 - run.x0);
      if (run.x0 == 0 || y == 0 || run.x1 == g.width || y == g.height - 1) o.touches_border = true;
      if (!seen[static_cast<std::size_t>(run.label)]) {
        seen[static_cast<std::size_t>(run.label)] = true;
        o.x = run.x0;
        o.y = y;
      }
    }
  out.points.dimension = 2;
  for (std::size_t l = 0; l < out.components.size(); ++l) {
    Obstacle2D& o = out.components[l];
    if (o.touches_border) continue;
    if (o.cells < min_cells) {
      ++out.speckle;
      continue;
    }
    o.has_point = true;
    out.points.components.push_back(
        kernel::point_cycle(Eigen::Vector2d(o.x + 0.5, o.y + 0.5), "obstacle" + std::to_string(l)));
  }
  return out;
}

Chain representative_points(const Grid2D& g) { return obstacles_2d(g, 0).points; }

}  // namespace hsig::topology
