// The 2-D map route: a map read, --unknown and --inflate applied, its representative points (extracted or the
// user's, checked), and the k best classes on the lifted grid (GridSpace2D), collapsed or not.
#include "plan_parts.hpp"

namespace hsig::tasks::plan_detail {


// The checks of a user's 2-D skeleton of points: each lies in an interior obstacle (inside), no two in the same one,
// and every interior obstacle (of at least --min-obstacle-cells cells) has one (rank): then the winding numbers
// around the points are a complete invariant.  A failure is a kernel::CheckFailed (exit 3).
std::vector<topology::SkeletonCheck> check_points_2d(const PlanRequest& r, const topology::ObstacleRuns& runs,
                                                     const kernel::Chain& skeleton,
                                                     const std::vector<std::pair<int, int>>& points,
                                                     const topology::Obstacles2D& obstacles) {
  std::vector<int> used(static_cast<std::size_t>(runs.count), -1);
  topology::SkeletonCheck inside{"inside", true, false, ""}, distinct{"one-per-obstacle", true, false, ""};
  for (std::size_t k = 0; k < points.size(); ++k) {
    const int l = runs.label_at(points[k].first, points[k].second);
    if (obstacles.components[l].touches_border && inside.passed) {
      inside.passed = false;
      inside.detail = "point '" + skeleton.components[k].name +
                      "' lies in an obstacle that touches the map's border (it carries no class)";
    }
    if (used[l] >= 0 && distinct.passed) {
      distinct.passed = false;
      distinct.detail = "points '" + skeleton.components[used[l]].name + "' and '" + skeleton.components[k].name +
                        "' lie in the same obstacle";
    }
    used[l] = static_cast<int>(k);
  }
  std::size_t expected = obstacles.points.components.size();
  topology::SkeletonCheck rank{"rank", points.size() == expected, false,
                               std::to_string(points.size()) + " points for " + std::to_string(expected) +
                                   " interior obstacles" +
                                   (obstacles.speckle ? " (of at least --min-obstacle-cells cells)" : "")};
  if (inside.passed) inside.detail = std::to_string(points.size()) + " points in interior obstacles";
  if (distinct.passed) distinct.detail = "no two points in one obstacle";
  std::vector<topology::SkeletonCheck> checks{inside, distinct, rank};
  std::string failed;
  for (const auto& c : checks)
    if (!c.passed) failed += (failed.empty() ? "" : "; ") + c.name + ": " + c.detail;
  if (!failed.empty()) throw kernel::CheckFailed(r.skeleton + " fails its checks: " + failed);
  return checks;
}

// `inflated` (empty, or per cell): the cells --inflate closed, for the message.
std::pair<int, int> map_cell(const PointSpec& p, const kernel::GridMap2D& m, const std::string& option,
                             const std::vector<std::uint8_t>& inflated) {
  if (p.vertex) throw OptionError(option, "#vertex applies to roadmaps only");
  if (p.coords.size() != 2) throw OptionError(option, "expected X,Y");
  int x, y;
  if (m.world_coordinates) {
    if (!m.world_to_cell(p.coords[0], p.coords[1], &x, &y))
      throw OptionError(option, "(" + std::to_string(p.coords[0]) + ", " + std::to_string(p.coords[1]) +
                                    ") is outside the map " + m.source);
  } else {
    const auto c = integer_cell(p, 2, option, m.source);
    x = c[0];
    y = c[1];
    if (!m.grid.inside(x, y))
      throw OptionError(option, "(" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                                    std::to_string(m.grid.width) + " x " + std::to_string(m.grid.height) + " map " +
                                    m.source);
  }
  if (!inflated.empty() && inflated[static_cast<std::size_t>(y) * m.grid.width + x])
    throw OptionError(option, "cell (" + std::to_string(x) + ", " + std::to_string(y) +
                                  ") lies within the --inflate radius of an obstacle of " + m.source);
  if (m.grid.at(x, y))
    throw OptionError(
        option, "cell (" + std::to_string(x) + ", " + std::to_string(y) + ") is inside an obstacle of " + m.source);
  return {x, y};
}

// --unknown and --inflate on a 2-D map, before anything else sees its cells: the unknown cells block or not, and the
// occupied ones (not the unknown ones) grow by the radius.
void apply_map_options(const PlanRequest& r, kernel::GridMap2D& map, PlanResult& out) {
  auto& occ = map.grid.occupied;
  if (!map.unknown.empty()) {
    const bool free = r.unknown.value_or(UnknownCells::Occupied) == UnknownCells::Free;
    out.unknown = free ? "free" : "occupied";
    for (std::size_t i = 0; i < occ.size(); ++i) {
      out.unknown_count += map.unknown[i];
      if (map.unknown[i]) occ[i] = !free;
    }
  } else if (r.unknown) {
    throw OptionError("--unknown", "does not apply to the 2-D map " + map.source +
                                       ": it has no unknown cells (ROS map_server maps, .yaml, have them)");
  }
  if (!r.inflate) return;
  out.inflated_cells = inflate_grid(occ, {map.grid.width, map.grid.height}, map.unknown,
                                    map.world_coordinates ? *r.inflate / map.resolution : *r.inflate, out);
}

Map2DSetup setup_2d(const PlanRequest& r, PlanResult& out) {
  const bool demo = r.map.empty();
  Map2DSetup m;
  m.map = std::make_shared<kernel::GridMap2D>(demo ? demo_map() : io::read_map_any(r.map));
  auto& map = m.map;
  apply_map_options(r, *map, out);
  const auto grid = std::shared_ptr<const kernel::Grid2D>(map, &map->grid);
  const int connectivity = r.connectivity.value_or(8);
  if (connectivity != 4 && connectivity != 8) throw OptionError("--connectivity", "must be 4 or 8 on 2-D maps");
  const topology::ObstacleRuns runs = topology::obstacle_runs(map->grid);
  const topology::Obstacles2D obstacles = topology::obstacles_2d(map->grid, runs, r.min_obstacle_cells.value_or(0));
  kernel::Chain skeleton;
  if (!r.skeleton.empty()) {
    skeleton = io::read_chain_any(r.skeleton);
    if (skeleton.dimension != 2)
      throw InputError(r.skeleton + ": the skeleton is in R^" + std::to_string(skeleton.dimension) +
                       " but the map is 2-D");
    out.skeleton_source = r.skeleton;
  } else {
    skeleton = obstacles.points;
    out.skeleton_source = "extracted";
  }
  out.speckle = obstacles.speckle;
  auto& points = m.points;
  try {
    points = search::point_cells(skeleton);
  } catch (const InputError& e) {
    throw InputError((r.skeleton.empty() ? std::string("skeleton") : r.skeleton) + ": " + e.what());
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto [x, y] = points[k];
    if (!map->grid.inside(x, y) || !map->grid.at(x, y))
      throw InputError(r.skeleton + ": component '" + skeleton.components[k].name +
                       "' is not inside an obstacle cell of " + option_map_name(r));
  }
  if (!r.skeleton.empty()) out.skeleton_checks = check_points_2d(r, runs, skeleton, points, obstacles);
  m.space = std::make_shared<search::GridSpace2D>(grid, points, connectivity == 8, map->resolution);
  out.kind = MapKind::Map2D;
  out.map = map->source;
  out.shape = {map->grid.width, map->grid.height};
  out.resolution = map->resolution;
  out.connectivity = connectivity;
  out.obstacles = points.size();
  for (const auto& [x, y] : points) out.obstacle_points.push_back({double(x), double(y)});
  out.map2d = map;
  return m;
}

namespace {

// --target-path on a 2-D map: its cells as vertices, each inside, running from start to goal.
std::vector<std::uint32_t> target_path_2d(const PlanRequest& r, const kernel::Grid2D& grid,
                                          const search::GridSpace2D& space, std::uint32_t vs, std::uint32_t vg) {
  std::vector<std::uint32_t> path;
  for (const auto& c : r.target_path) {
    if (c.size() != 2) throw OptionError("--target-path", "cells are X,Y");
    if (!grid.inside(static_cast<int>(c[0]), static_cast<int>(c[1])))
      throw OptionError("--target-path", "a cell is outside the map");
    path.push_back(space.vertex(static_cast<int>(c[0]), static_cast<int>(c[1])));
  }
  if (!r.target_path.empty() && (path.size() < 2 || path.front() != vs || path.back() != vg))
    throw OptionError("--target-path", "must run from --start to --goal");
  return path;
}

// The search with --collapse: the mask read and checked against the map, the region's options, the search.
search::SpaceSearch<search::CollapsedSpace<search::GridSpace2D>> collapsed_2d(
    const PlanRequest& r, const Map2DSetup& setup, std::uint32_t vs, std::uint32_t vg,
    const search::ClassQuery& query, const std::vector<std::uint32_t>& path) {
  const kernel::GridMap2D& map = *setup.map;
  const kernel::GridMap2D mask = io::read_map_any(r.collapse);
  if (mask.grid.width != map.grid.width || mask.grid.height != map.grid.height)
    throw InputError(r.collapse + ": the mask is " + std::to_string(mask.grid.width) + " x " +
                     std::to_string(mask.grid.height) + " but the map is " + std::to_string(map.grid.width) + " x " +
                     std::to_string(map.grid.height));
  const int w = map.grid.width;
  const auto co = collapse_options(
      r, mask.grid.occupied, [&](std::size_t v) { return map.grid.occupied[v] == 0; },
      [&](std::size_t v) { return "cell " + std::to_string(v % w) + "," + std::to_string(v / w); });
  check_collapse_ends(r, co, vs, vg);
  check_vertex_tables(r, setup.space->vertex_count(), false);
  return collapsed_search<search::GridSpace2D>(
      r, [&](int) { return setup.space; }, co, vs, vg, query, path, "map");
}

// The search without --collapse: the heuristic chosen and its memory checked, --target-path's class added.
search::SearchResult<std::uint32_t> search_2d(const PlanRequest& r, search::GridSpace2D& space, std::uint32_t vs,
                                              std::uint32_t vg, search::ClassQuery query,
                                              const std::vector<std::uint32_t>& path, PlanResult& out) {
  const bool exact = exact_heuristic_for(r, space.vertex_count(), out);
  if (exact) space.use_exact_heuristic(vg);
  if (!path.empty()) {
    try {
      query.target.push_back(search::path_signature(space, path));
    } catch (const std::invalid_argument& e) {
      throw OptionError("--target-path", std::string(e.what()) + " (not a legal move on the map)");
    }
  }
  auto visitor = progress_visitor(r);
  return search::lifted_astar(space, vs, vg, query, r.bounds, visitor);
}

// The classes found, as cells, cell centres and (ROS maps) world points, with phi when asked.
void classes_2d(PlanResult& out, const PlanRequest& r, const Map2DSetup& setup,
                const search::SearchResult<std::uint32_t>& sr) {
  const kernel::GridMap2D& map = *setup.map;
  const search::GridSpace2D& space = *setup.space;
  for (const auto& c : sr.classes) {
    PlanClass pc = plan_class(c);
    for (auto v : c.path) {
      const int x = space.x_of(v), y = space.y_of(v);
      pc.path.push_back({double(x), double(y)});
      pc.points.push_back({x + 0.5, y + 0.5});
      if (map.world_coordinates) {
        double wx, wy;
        map.cell_to_world(x, y, &wx, &wy);
        pc.path_world.push_back({wx, wy});
      }
    }
    if (r.phi) {
      kernel::Chain centres;  // the skeleton points in the cell-centre frame of the path points
      centres.dimension = 2;
      for (const auto& [px, py] : setup.points)
        centres.components.push_back(kernel::point_cycle(Eigen::Vector2d(px + 0.5, py + 0.5)));
      pc.phi = path_phi(pc.points, centres);
    }
    out.classes.push_back(std::move(pc));
  }
}

}  // namespace

PlanResult plan_2d(const PlanRequest& r) {
  const bool demo = r.map.empty();
  if (!demo && r.classify_path.empty() && (!r.start || !r.goal))
    throw OptionError(r.start ? "--goal" : "--start", "is required with --map");
  PlanResult out;
  const Map2DSetup setup = setup_2d(r, out);
  if (!r.classify_path.empty()) {
    classify_cells(out, r, out.shape, out.resolution);
    return out;
  }
  const auto& map = *setup.map;
  search::GridSpace2D& space = *setup.space;
  const auto start = map_cell(r.start ? *r.start : PointSpec{{10, 100}, {}}, map, "--start", out.inflated_cells);
  const auto goal = map_cell(r.goal ? *r.goal : PointSpec{{190, 100}, {}}, map, "--goal", out.inflated_cells);
  const auto vs = space.vertex(start.first, start.second), vg = space.vertex(goal.first, goal.second);
  const search::ClassQuery query = make_query(r, setup.points.size());
  const std::vector<std::uint32_t> path = target_path_2d(r, map.grid, space, vs, vg);
  out.start = {double(start.first), double(start.second)};
  out.goal = {double(goal.first), double(goal.second)};
  if (r.collapse.empty()) {
    const auto sr = search_2d(r, space, vs, vg, query, path, out);
    classes_2d(out, r, setup, sr);
    copy_stats(out, sr);
    return out;
  }
  const auto ss = collapsed_2d(r, setup, vs, vg, query, path);
  classes_2d(out, r, setup, ss.result);
  add_collapse(out, r, *ss.space, ss.result, {}, [&](std::uint32_t v) {
    return std::vector<double>{double(space.x_of(v)), double(space.y_of(v))};
  });
  out.collapse->cells = ss.space->options().in_region;
  copy_stats(out, ss.result);
  return out;
}

}  // namespace hsig::tasks::plan_detail
