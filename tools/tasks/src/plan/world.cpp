// The world-frame routes: obstacle meshes and OctoMaps voxelised into a grid in metres, their skeleton from
// topology, and the k best classes on that grid with start and goal in world coordinates.
#include "plan_parts.hpp"

namespace hsig::tasks::plan_detail {

// A 3-D grid in world coordinates (mesh scenes, OctoMaps): start and goal in world units, 6- or 26-connected, each
// class also as `path_world`.  `why_blocked(cell)` explains a start or goal cell that is not free.
PlanResult world_grid_search(const PlanRequest& r, std::shared_ptr<const kernel::GridND> grid,
                             const kernel::Chain& skeleton, const std::array<double, 3>& origin, double resolution,
                             MapKind kind, PlanResult out, const std::function<std::string(std::size_t)>& why_blocked) {
  const std::string what = kind == MapKind::MeshScene ? "the workspace" : "the map " + r.map;
  out.kind = kind;
  out.shape = grid->shape;
  out.dimension = 3;
  out.resolution = resolution;
  out.origin = {origin[0], origin[1], origin[2]};
  out.obstacles = skeleton.components.size();
  out.grid = grid;
  out.skeleton = std::make_shared<const kernel::Chain>(skeleton);
  if (!r.classify_path.empty()) {
    std::vector<std::vector<double>> points;
    for (const auto& w : r.classify_path) {
      if (w.size() != 3) throw OptionError("--classify-path", "points of " + what + " are x,y,z in world coordinates");
      std::vector<double> c(3);
      for (int d = 0; d < 3; ++d) c[d] = (w[d] - origin[d]) / resolution;  // the skeleton's cell units
      points.push_back(std::move(c));
    }
    out.start = r.classify_path.front();
    out.goal = r.classify_path.back();
    classify_path(out, r.classify_path, points, resolution);
    out.classes[0].path_world = r.classify_path;
    return out;
  }
  auto cell_of = [&](const std::optional<PointSpec>& p, const std::string& option) {
    if (!p) throw OptionError(option, "is required (x,y,z in world coordinates)");
    if (p->vertex || p->coords.size() != 3) throw OptionError(option, "needs x,y,z in world coordinates");
    std::vector<int> c(3);
    for (int d = 0; d < 3; ++d) {
      const double x = (p->coords[d] - origin[d]) / resolution;
      if (!(x >= 0) || x >= grid->shape[d]) throw OptionError(option, "lies outside " + what);
      c[d] = static_cast<int>(std::floor(x));
    }
    if (!grid->free(c)) throw OptionError(option, "lies in a voxel that " + why_blocked(grid->index(c)));
    return c;
  };
  const auto start = cell_of(r.start, "--start"), goal = cell_of(r.goal, "--goal");
  const int full = 26;
  if (r.connectivity && *r.connectivity != 6 && *r.connectivity != full)
    throw OptionError("--connectivity", "must be 6 or 26 in a " + io::to_string(kind));
  const bool chebyshev = !r.connectivity || *r.connectivity == full;
  const auto ss = search::lifted_astar_grid(grid, skeleton, chebyshev, resolution, start, goal,
                                            make_query(r, skeleton.components.size()), r.bounds,
                                            grid_options(r, grid->size(), out), progress_visitor(r));
  out.connectivity = chebyshev ? full : 6;
  out.start.assign(start.begin(), start.end());
  out.goal.assign(goal.begin(), goal.end());
  grid_classes(out, ss.result, *ss.space, skeleton, r.phi);
  copy_frame(out, r, ss);
  for (auto& c : out.classes)
    for (const auto& cell : c.path) {
      std::vector<double> w(3);
      for (int d = 0; d < 3; ++d) w[d] = origin[d] + (cell[d] + 0.5) * resolution;
      c.path_world.push_back(w);
    }
  copy_stats(out, ss.result);
  return out;
}

// Mesh obstacles voxelized over a workspace box.
PlanResult plan_meshes(const PlanRequest& r) {
  if (!r.workspace) throw OptionError("--workspace", "is required with --obstacles (xmin,ymin,zmin,xmax,ymax,zmax)");
  const double res = r.resolution.value_or(r.workspace->sizes().maxCoeff() / 64);
  const MeshScene scene = mesh_scene(r.obstacles, *r.workspace, res, "auto", r.progress,
                                     r.max_skeleton_cells.value_or(default_skeleton_cells()));
  PlanResult out;
  out.skeleton_source = scene.source == "meshes" ? "extracted from the meshes" : "extracted from the voxels";
  out.skeleton_checks = scene.checks;
  for (const auto& f : r.obstacles) out.map += (out.map.empty() ? "" : " ") + f;
  return world_grid_search(r, std::make_shared<const kernel::GridND>(scene.grid), scene.skeleton,
                           {scene.origin.x(), scene.origin.y(), scene.origin.z()}, scene.resolution, MapKind::MeshScene,
                           std::move(out), [](std::size_t) { return "meets an obstacle"; });
}

// An OctoMap: its grid at the tree's resolution (or --resolution), unknown cells by --unknown, --inflate in metres,
// the skeleton extracted and checked as on grid JSON.
PlanResult plan_octomap(const PlanRequest& r) {
  io::OctoMapOptions o;
  o.resolution = r.resolution;
  o.unknown_free = r.unknown.value_or(UnknownCells::Occupied) == UnknownCells::Free;
  o.max_cells = r.max_skeleton_cells.value_or(default_skeleton_cells());
  if (r.progress) r.progress("reading " + r.map);
  io::OctoMapGrid m = io::read_octomap(r.map, o);
  PlanResult out;
  out.map = r.map;
  out.unknown = o.unknown_free ? "free" : "occupied";
  for (auto u : m.unknown) out.unknown_count += u;
  std::vector<std::uint8_t> inflated;
  if (r.inflate) inflated = inflate_grid(m.grid.occupied, m.grid.shape, m.unknown, *r.inflate / m.resolution, out);
  auto grid = std::make_shared<const kernel::GridND>(std::move(m.grid));
  const kernel::Chain skeleton = grid_skeleton_for(r, *grid, "octomap", out);
  const auto unknown = std::move(m.unknown);
  return world_grid_search(r, grid, skeleton, m.origin, m.resolution, MapKind::OctoMap, std::move(out),
                           [&](std::size_t i) -> std::string {
                             if (!inflated.empty() && inflated[i]) return "lies within the --inflate radius";
                             return unknown[i] ? "is unknown (--unknown free makes it free)" : "is occupied";
                           });
}

}  // namespace hsig::tasks::plan_detail
