#include "hsig/tasks/skeleton.hpp"

#include <chrono>
#include <cmath>

#include "hsig/io/chain_files.hpp"
#include "hsig/io/chain_json.hpp"
#include "hsig/io/file_kind.hpp"
#include "hsig/io/grid_json.hpp"
#include "hsig/io/map2d.hpp"
#include "hsig/io/mesh.hpp"
#include "hsig/io/output_set.hpp"
#include "hsig/io/polylines.hpp"
#include "hsig/tasks/errors.hpp"
#include "hsig/topology/grid_skeleton.hpp"
#include "hsig/topology/mesh_skeleton.hpp"
#include "hsig/topology/representative_points.hpp"

namespace hsig::tasks {

namespace {

using nlohmann::json;

topology::MeshSkeletonMethod mesh_method(const std::string& m) {
  if (m == "auto") return topology::MeshSkeletonMethod::Auto;
  if (m == "mcf") return topology::MeshSkeletonMethod::Mcf;
  if (m == "exact") return topology::MeshSkeletonMethod::Exact;
  throw OptionError("--method", "must be auto, mcf or exact, not '" + m + "'");
}

bool is_map_path(const std::string& p) {
  try {
    io::map_kind_of(p);
    return true;
  } catch (const kernel::InputError&) {
    return false;
  }
}

ObstacleSkeleton obstacle_report(const topology::SolidSkeleton& s) {
  return ObstacleSkeleton{s.shells, s.h1_rank, s.loops, s.method, s.fallback, s.checks};
}

bool all_passed(const std::vector<topology::SkeletonCheck>& checks) {
  for (const auto& c : checks)
    if (!c.skipped && !c.passed) return false;
  return true;
}

json checks_json(const std::vector<topology::SkeletonCheck>& checks) {
  json a = json::array();
  for (const auto& c : checks)
    a.push_back(json{{"name", c.name}, {"passed", c.passed}, {"skipped", c.skipped}, {"detail", c.detail}});
  return a;
}

kernel::Chain cells_to_world(kernel::Chain c, const Eigen::Vector3d& origin, double size) {
  for (auto& comp : c.components)
    for (Eigen::Index v = 0; v < comp.vertices.cols(); ++v)
      comp.vertices.col(v) = origin + size * comp.vertices.col(v).head<3>();
  return c;
}

// The file names, comma-separated (for messages about several mesh files).
std::string joined(const std::vector<std::string>& files) {
  std::string s;
  for (const auto& f : files) s += (s.empty() ? "" : ", ") + f;
  return s;
}

}  // namespace

topology::CheckOptions bounded_checks(std::size_t max_cells, const std::function<void(const std::string&)>& progress) {
  topology::CheckOptions co;
  co.cubical.max_cells = max_cells;
  co.cubical.bound_name = "--max-skeleton-cells";
  co.cubical.progress = progress;
  co.max_free_cells = std::min(co.max_free_cells, max_cells);
  co.max_gudhi_cells = std::min(co.max_gudhi_cells, max_cells);
  return co;
}

MeshScene mesh_scene(const std::vector<std::string>& files, const Eigen::AlignedBox3d& workspace, double resolution,
                     const std::string& method, const std::function<void(const std::string&)>& progress,
                     std::size_t max_cells) {
  const topology::CheckOptions co = bounded_checks(max_cells, progress);
  if (!(resolution > 0) || !std::isfinite(resolution)) throw OptionError("--resolution", "must be a positive number");
  if (workspace.isEmpty() || !(workspace.sizes().minCoeff() > 0))
    throw OptionError("--workspace", "the box must have positive extent on every axis (xmin < xmax, ...)");
  const auto m = mesh_method(method);
  {
    // The planning grid's cubical subdivision (with its shell) must fit the bound: refuse before reading anything.
    double lattice = 1;
    for (int d = 0; d < 3; ++d) lattice *= 2 * std::ceil(workspace.sizes()[d] / resolution) + 5;
    if (!(lattice <= static_cast<double>(max_cells)))
      throw OptionError("--max-skeleton-cells", "the workspace at --resolution " + std::to_string(resolution) +
                                                    " needs a cubical complex of about " +
                                                    std::to_string(static_cast<long long>(std::min(lattice, 9e18))) +
                                                    " cells, more than the bound " + std::to_string(max_cells));
  }
  if (progress) progress("reading " + std::to_string(files.size()) + " mesh file(s)");
  const kernel::ObstacleModel model = io::read_obstacle_model(files);
  MeshScene scene;
  if (progress) progress("voxelizing the workspace");
  const topology::Voxelization vx = topology::voxelize(model, workspace, resolution, topology::VoxelRule::Outer);
  scene.grid = vx.grid;
  scene.origin = vx.origin;
  scene.resolution = vx.size;
  // The solids' own loops, in cell units, kept when they pass the grid's checks too (the voxelization can join
  // solids, and obstacles touching the workspace close through the outside: the grid decides).
  topology::MeshSkeletonOptions mo;
  mo.method = m;
  mo.progress = progress;
  mo.cubical = co.cubical;
  const topology::MeshSkeleton ms = naming_file(joined(files), [&] { return topology::mesh_skeleton(model, mo); });
  kernel::Chain cells;
  cells.dimension = 3;
  for (auto c : ms.skeleton.components) {
    for (Eigen::Index v = 0; v < c.vertices.cols(); ++v) c.vertices.col(v) = (c.vertices.col(v) - vx.origin) / vx.size;
    cells.components.push_back(std::move(c));
  }
  if (progress) progress("checking the skeleton against the planning grid");
  topology::SkeletonReport report = topology::check_grid_skeleton(scene.grid, cells, co);
  if (ms.passed() && report.passed()) {
    scene.skeleton = std::move(cells);
    scene.source = "meshes";
    scene.checks = report.checks;
    return scene;
  }
  if (progress) progress("the solids' loops do not fit the grid: the voxels' own generators");
  topology::GridSkeletonOptions go;
  go.checks = co;
  topology::GridSkeleton gs = topology::grid_skeleton(scene.grid, go);
  if (!gs.report.passed())
    throw kernel::CheckFailed("the planning grid's skeleton fails its checks: " + gs.report.failures());
  scene.skeleton = std::move(gs.skeleton);
  scene.source = "voxels";
  scene.checks = gs.report.checks;
  return scene;
}

namespace {

void refuse(bool given, const std::string& option, const std::string& why) {
  if (given) throw OptionError(option, why);
}

// Meshes: each solid's loops (exact voxel route or curve skeleton), or with --workspace the skeleton of the
// planning box's voxel grid, closing through the outside.
void mesh_skeleton_route(const SkeletonRequest& q, SkeletonResult& r) {
  refuse(q.N.has_value() && *q.N != 2, "--N", "meshes in R^3 have loop skeleta (N = 2)");
  refuse(q.min_obstacle_cells.has_value(), "--min-obstacle-cells", "applies to 2-D maps only");
  refuse(q.resolution.has_value() && !q.workspace, "--resolution", "needs --workspace (the voxels of the planning box)");
  r.kind = "meshes";
  r.dimension = 3;
  r.N = 2;
  if (q.workspace) {
    const double res = q.resolution.value_or(q.workspace->sizes().maxCoeff() / 64);
    const MeshScene scene = mesh_scene(q.inputs, *q.workspace, res, q.method, q.progress, q.max_cells);
    r.skeleton = cells_to_world(scene.skeleton, scene.origin, scene.resolution);
    r.checks = scene.checks;
    r.source = scene.source;
    return;
  }
  if (q.progress) q.progress("reading " + std::to_string(q.inputs.size()) + " mesh file(s)");
  const kernel::ObstacleModel model = io::read_obstacle_model(q.inputs);
  r.mesh_defects_merged = model.defects.merged_vertices;
  r.mesh_faces_removed = model.defects.removed_faces;
  topology::MeshSkeletonOptions mo;
  mo.method = mesh_method(q.method);
  mo.progress = q.progress;
  mo.cubical = bounded_checks(q.max_cells, q.progress).cubical;
  const topology::MeshSkeleton ms = naming_file(joined(q.inputs), [&] { return topology::mesh_skeleton(model, mo); });
  r.skeleton = ms.skeleton;
  for (const auto& s : ms.solids) r.obstacles.push_back(obstacle_report(s));
  r.status = ms.passed() ? kSuccess : kCheckFailed;
}

// 2-D maps: one point per interior obstacle, checked on the grid without the speckle (which blocks paths but is
// not meant to carry classes).
void map2d_skeleton_route(const SkeletonRequest& q, const std::string& path, SkeletonResult& r) {
  refuse(q.N.has_value() && *q.N != 2, "--N", "2-D maps have point skeleta (N = 2)");
  const kernel::GridMap2D map = io::read_map_any(path);
  // The checks' cubical complex has (2w + 1)(2h + 1) cells: refused by its bound before anything per cell.
  const double subdivision = (2.0 * map.grid.width + 1) * (2.0 * map.grid.height + 1);
  if (subdivision > static_cast<double>(q.max_cells))
    throw kernel::LimitExceeded(path + ": the cubical subdivision of this " + std::to_string(map.grid.width) + " x " +
                                std::to_string(map.grid.height) + " map has " +
                                std::to_string(static_cast<long long>(subdivision)) +
                                " cells, more than --max-skeleton-cells = " + std::to_string(q.max_cells));
  const topology::ObstacleRuns runs = topology::obstacle_runs(map.grid);
  const topology::Obstacles2D obs = topology::obstacles_2d(map.grid, runs, q.min_obstacle_cells.value_or(0));
  r.skeleton = obs.points;
  kernel::GridND grid = kernel::to_grid_nd(map.grid);
  for (int y = 0; y < map.grid.height; ++y)
    for (std::size_t i = runs.row_begin[static_cast<std::size_t>(y)]; i < runs.row_begin[static_cast<std::size_t>(y) + 1];
         ++i) {
      const auto& run = runs.runs[i];
      const auto& o = obs.components[static_cast<std::size_t>(run.label)];
      if (o.touches_border || o.has_point) continue;
      for (int x = run.x0; x < run.x1; ++x) grid.occupied[static_cast<std::size_t>(y) * map.grid.width + x] = 0;
    }
  r.dimension = 2;
  r.N = 2;
  const topology::SkeletonReport report = naming_file(path, [&] {
    return topology::check_grid_skeleton(grid, r.skeleton, bounded_checks(q.max_cells, q.progress));
  });
  r.checks = report.checks;
  r.betti = report.betti;
}

// Grid JSON and time grids: the (D - N)-cycles of the cubical complex.
void grid_skeleton_route(const SkeletonRequest& q, const std::string& path, io::MapKind kind, SkeletonResult& r) {
  const kernel::GridND grid =
      kind == io::MapKind::GridND ? io::read_grid_json(path) : io::read_moving_obstacles_json(path);
  r.dimension = grid.dims();
  r.N = q.N.value_or(2);
  if (r.N < 2 || r.N > r.dimension)
    throw OptionError("--N", "must lie in 2 .. " + std::to_string(r.dimension) + " for this grid");
  topology::GridSkeletonOptions go;
  go.N = r.N;
  go.checks = bounded_checks(q.max_cells, q.progress);
  topology::GridSkeleton gs = naming_file(path, [&] { return topology::grid_skeleton(grid, go); });
  r.skeleton = std::move(gs.skeleton);
  r.checks = gs.report.checks;
  r.betti = gs.report.betti;
}

}  // namespace

SkeletonResult skeleton(const SkeletonRequest& q) {
  const auto t0 = std::chrono::steady_clock::now();
  if (q.inputs.empty()) throw OptionError("INPUT", "give at least one input file");
  SkeletonResult r;
  bool meshes = true;
  for (const auto& p : q.inputs) meshes = meshes && !is_map_path(p);
  if (!meshes && q.inputs.size() > 1)
    throw OptionError("INPUT", "one map, grid JSON or .time.json at a time (several files are meshes only)");
  if (meshes) {
    mesh_skeleton_route(q, r);
  } else {
    const std::string& path = q.inputs[0];
    refuse(q.workspace.has_value(), "--workspace", "applies to meshes (maps and grids are their own workspace)");
    refuse(q.resolution.has_value(), "--resolution", "applies to meshes (maps and grids have their cells)");
    refuse(q.method != "auto", "--method", "applies to meshes (grids always take the exact cubical route)");
    const io::MapKind kind = io::map_kind_of(path);
    refuse(kind == io::MapKind::Roadmap, "INPUT", "a roadmap carries no obstacles to reduce");
    refuse(q.min_obstacle_cells.has_value() && kind != io::MapKind::Map2D, "--min-obstacle-cells",
           "applies to 2-D maps only");
    r.kind = io::to_string(kind);
    if (kind == io::MapKind::Map2D)
      map2d_skeleton_route(q, path, r);
    else
      grid_skeleton_route(q, path, kind, r);
    r.status = all_passed(r.checks) ? kSuccess : kCheckFailed;
  }
  if (q.workspace && !all_passed(r.checks)) r.status = kCheckFailed;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

json skeleton_json(const SkeletonResult& r) {
  json j;
  j["kind"] = r.kind;
  j["dimension"] = r.dimension;
  j["N"] = r.N;
  j["skeleton_components"] = r.skeleton.components.size();
  json names = json::array();
  for (const auto& c : r.skeleton.components) names.push_back(c.name);
  j["components"] = names;
  if (!r.betti.empty()) j["betti"] = r.betti;
  if (!r.source.empty()) j["source"] = r.source;
  if (r.kind == "meshes" && r.source.empty()) {
    json obs = json::array();
    for (const auto& o : r.obstacles)
      obs.push_back(json{{"shells", o.shells},
                         {"genus", o.h1_rank},
                         {"loops", o.loops},
                         {"method", o.method},
                         {"fallback", o.fallback},
                         {"checks", checks_json(o.checks)}});
    j["obstacles"] = obs;
    j["welded_vertices"] = r.mesh_defects_merged;
    j["removed_faces"] = r.mesh_faces_removed;
  }
  j["checks"] = checks_json(r.checks);
  j["passed"] = r.status == kSuccess;
  j["seconds"] = r.seconds;
  return j;
}

void write_skeleton_outputs(const SkeletonRequest& q, const SkeletonResult& r) {
  io::OutputSet out;
  out.add(q.report_out.empty() ? "-" : q.report_out,
          skeleton_json(r).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  if (r.status == kSuccess) {
    if (!q.json_out.empty()) out.add(q.json_out, io::chain_to_json(r.skeleton).dump() + "\n");
    if (!q.polylines_out.empty()) {
      if (!io::has_extension(q.polylines_out, ".obj") && !io::has_extension(q.polylines_out, ".ply") &&
          !io::names_no_format(q.polylines_out))
        throw OptionError("--ply", "the file must end in .ply or .obj (PLY without an extension)");
      if (r.skeleton.dimension > 3)
        throw OptionError("--ply", "PLY and OBJ hold skeleta in R^2 and R^3; write this one with --json");
      // OBJ and PLY hold R^3: a 2-D skeleton is lifted to z = 0.
      kernel::Chain lifted = r.skeleton;
      if (lifted.dimension == 2) {
        lifted.dimension = 3;
        for (auto& c : lifted.components) {
          c.vertices.conservativeResize(3, c.vertices.cols());
          c.vertices.row(2).setZero();
        }
      }
      out.add(q.polylines_out, io::chain_file_text(lifted, q.polylines_out,
                                                   io::names_no_format(q.polylines_out) ? "ply" : ""));
    }
  }
  out.commit();
}

}  // namespace hsig::tasks
