// The D-dimensional grid and time-grid routes: a grid JSON or .time.json read, its skeleton (computed by topology
// or the user's, checked), and the k best classes on the lifted grid (GridSpaceND, TimeGridSpace).
#include "plan_parts.hpp"

namespace hsig::tasks::plan_detail {

// What a grid-like result says of its map, whatever runs on it (a search, or --classify-path).
void describe_grid(PlanResult& out, MapKind kind, const PlanRequest& r, std::shared_ptr<const kernel::GridND> grid,
                   const kernel::Chain& skeleton) {
  out.kind = kind;
  out.map = r.map;
  out.shape = grid->shape;
  out.dimension = grid->dims();
  out.obstacles = skeleton.components.size();
  out.grid = std::move(grid);
  out.skeleton = std::make_shared<const kernel::Chain>(skeleton);
}

namespace {

// --target-path on a D-dimensional grid: its cells as indices, each inside, running from start to goal.
std::vector<std::uint32_t> grid_target_path(const PlanRequest& r, const kernel::GridND& grid, std::uint32_t vs,
                                            std::uint32_t vg) {
  std::vector<std::uint32_t> path;
  for (const auto& c : r.target_path) {
    std::vector<int> cell(c.begin(), c.end());
    if (!grid.inside(cell)) throw OptionError("--target-path", "a cell is outside the grid");
    path.push_back(grid.index(cell));
  }
  if (!r.target_path.empty() && (path.size() < 2 || path.front() != vs || path.back() != vg))
    throw OptionError("--target-path", "must run from --start to --goal");
  return path;
}

// The search with --collapse on a grid JSON: the mask (a grid JSON of the same shape) and the lifted search over it.
void collapsed_grid(PlanResult& out, const PlanRequest& r, const std::shared_ptr<const kernel::GridND>& grid,
                    const kernel::Chain& skeleton, bool chebyshev, std::uint32_t vs, std::uint32_t vg,
                    const std::vector<std::uint32_t>& target_path) {
  const kernel::GridND mask = io::read_grid_json(r.collapse);
  if (mask.shape != grid->shape) throw InputError(r.collapse + ": the mask's shape differs from the shape of " + r.map);
  const auto co = collapse_options(
      r, mask.occupied.to_bytes(), [&](std::size_t v) { return !grid->occupied[v]; },
      [&](std::size_t v) {
        std::string c;
        for (int x : grid->cell(static_cast<std::uint32_t>(v))) c += (c.empty() ? "cell " : ",") + std::to_string(x);
        return c;
      });
  check_collapse_ends(r, co, vs, vg);
  const auto kind = base_options(r).signatures;
  auto cs = collapsed_search<search::GridSpaceND>(
      r,
      [&](int attempt) { return std::make_shared<search::GridSpaceND>(grid, skeleton, chebyshev, 1.0, attempt, kind); },
      co, vs, vg, make_query(r, skeleton.components.size()), target_path, "grid");
  grid_classes(out, cs.result, cs.space->base(), skeleton, r.phi);
  copy_frame(out, r, cs);
  for (std::size_t c = 0; c < cs.space->component_count(); ++c)
    out.component_closures.push_back(cs.space->component_closure(c));
  add_collapse(out, r, *cs.space, cs.result, cs.start_signature, [&](std::uint32_t v) {
    const auto c = grid->cell(v);
    return std::vector<double>(c.begin(), c.end());
  });
  copy_stats(out, cs.result);
}

}  // namespace

PlanResult plan_nd(const PlanRequest& r) {
  kernel::GridND read = io::read_grid_json(r.map);
  PlanResult out;
  std::vector<std::uint8_t> inflated;  // the cells --inflate closed, for the start and goal messages
  if (r.inflate) inflated = inflate_grid(read.occupied, read.shape, {}, *r.inflate, out);
  auto grid = std::make_shared<const kernel::GridND>(std::move(read));
  const int D = grid->dims();
  const kernel::Chain skeleton = grid_skeleton_for(r, *grid, "grid", out);
  describe_grid(out, MapKind::GridND, r, grid, skeleton);
  if (!r.classify_path.empty()) {
    classify_cells(out, r, grid->shape, 1.0);
    return out;
  }
  int full = 1;
  for (int d = 0; d < D; ++d) full *= 3;
  --full;
  if (r.connectivity && *r.connectivity != 2 * D && *r.connectivity != full)
    throw OptionError("--connectivity", "must be " + std::to_string(2 * D) + " or " + std::to_string(full) +
                                            " on this " + std::to_string(D) + "-dimensional grid JSON");
  const bool chebyshev = !r.connectivity || *r.connectivity == full;
  if (!r.start || !r.goal) throw OptionError(r.start ? "--goal" : "--start", "is required with --map");
  const auto start = integer_cell(*r.start, D, "--start", r.map), goal = integer_cell(*r.goal, D, "--goal", r.map);
  for (const auto& [cell, option] : {std::pair{&start, "--start"}, std::pair{&goal, "--goal"}}) {
    if (!inflated.empty() && grid->inside(*cell) && inflated[grid->index(*cell)])
      throw OptionError(option, "lies within the --inflate radius of an obstacle of " + r.map);
    if (!grid->free(*cell)) throw OptionError(option, "is outside the grid or inside an obstacle of " + r.map);
  }
  const std::uint32_t vs = grid->index(start), vg = grid->index(goal);
  const std::vector<std::uint32_t> target_path = grid_target_path(r, *grid, vs, vg);
  out.connectivity = chebyshev ? full : 2 * D;
  out.start.assign(start.begin(), start.end());
  out.goal.assign(goal.begin(), goal.end());
  if (!r.collapse.empty()) {
    collapsed_grid(out, r, grid, skeleton, chebyshev, vs, vg, target_path);
    return out;
  }
  const auto prepare = target_path_preparation<search::GridSpaceND>(target_path, "not a legal move on the grid");
  const auto ss =
      search::lifted_astar_grid(grid, skeleton, chebyshev, 1.0, start, goal, make_query(r, skeleton.components.size()),
                                r.bounds, grid_options(r, grid->size(), out), progress_visitor(r), prepare);
  grid_classes(out, ss.result, *ss.space, skeleton, r.phi);
  copy_frame(out, r, ss);
  copy_stats(out, ss.result);
  return out;
}

PlanResult plan_time(const PlanRequest& r) {
  auto grid = std::make_shared<const kernel::GridND>(io::read_moving_obstacles_json(r.map));
  const int D = grid->dims();
  PlanResult out;
  const kernel::Chain skeleton = grid_skeleton_for(r, *grid, "space-time grid", out);
  describe_grid(out, MapKind::TimeGrid, r, grid, skeleton);
  if (!r.classify_path.empty()) {
    for (std::size_t i = 0; i + 1 < r.classify_path.size(); ++i)
      if (r.classify_path[i].size() == static_cast<std::size_t>(D) &&
          r.classify_path[i + 1].back() != r.classify_path[i].back() + 1)
        throw OptionError("--classify-path", "cells of a time grid are x,y[,z],t with t rising by one step each");
    classify_cells(out, r, grid->shape, 1.0);
    out.classes[0].arrival_step = static_cast<int>(out.classes[0].path.back().back());
    return out;
  }
  if (!r.start || !r.goal) throw OptionError(r.start ? "--goal" : "--start", "is required with --map");
  const auto start = integer_cell(*r.start, D - 1, "--start", r.map);
  const auto goal = integer_cell(*r.goal, D - 1, "--goal", r.map);
  auto s0 = start, g0 = goal;
  s0.push_back(0);
  g0.push_back(0);
  if (!grid->free(s0)) throw OptionError("--start", "is outside the space or inside an obstacle at step 0 of " + r.map);
  if (!grid->inside(g0)) throw OptionError("--goal", "is outside the space of " + r.map);
  const double time_cost = r.time_cost.value_or(0.1);
  check_vertex_tables(r, grid->size(), false);
  const auto ss =
      search::lifted_astar_time(grid, skeleton, time_cost, start, goal, make_query(r, skeleton.components.size()),
                                r.bounds, base_options(r), progress_visitor(r));
  out.time_cost = time_cost;
  out.start.assign(start.begin(), start.end());
  out.goal.assign(goal.begin(), goal.end());
  grid_classes(out, ss.result, *ss.space, skeleton, r.phi);
  copy_frame(out, r, ss);
  for (auto& c : out.classes) c.arrival_step = static_cast<int>(c.path.back().back());
  copy_stats(out, ss.result);
  return out;
}

}  // namespace hsig::tasks::plan_detail
