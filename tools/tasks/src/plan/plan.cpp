// The plan task's front: the checks every request passes (options that do not apply to the map kind, output
// names, number ranges) and the dispatch to the route of its map kind.  Uses the routes of this folder only.
#include "plan_parts.hpp"

namespace hsig::tasks::plan_detail {

// Options that apply to only some map kinds: refused, naming the option and the kind, everywhere else.
void refuse_inapplicable(const PlanRequest& r, MapKind kind) {
  const std::string what = io::to_string(kind);
  auto refuse = [&](bool given, const std::string& option, const std::string& why) {
    if (given) throw OptionError(option, "does not apply to a " + what + " (" + why + ")");
  };
  const bool world_grid = kind == MapKind::MeshScene || kind == MapKind::OctoMap;
  refuse(r.connectivity && !(kind == MapKind::Map2D || kind == MapKind::GridND || world_grid), "--connectivity",
         kind == MapKind::TimeGrid ? "time grids move to every Chebyshev neighbour and may wait"
                                   : "a roadmap's edges are its moves");
  refuse(r.signatures && kind == MapKind::Map2D && *r.signatures != search::EdgeSignatureKind::Exact, "--signatures",
         "2-D maps use exact column-ray labels; give the map as a grid JSON with a point skeleton for phi labels");
  refuse(r.threads && kind == MapKind::Map2D, "--threads", "2-D maps label their moves in constant time, unthreaded");
  refuse(r.min_obstacle_cells.has_value() && kind != MapKind::Map2D, "--min-obstacle-cells",
         "it sorts the speckle of 2-D maps out of the skeleton");
  refuse(r.inflate.has_value() && !(kind == MapKind::Map2D || kind == MapKind::GridND || kind == MapKind::OctoMap),
         "--inflate",
         kind == MapKind::TimeGrid  ? "growing moving obstacles in space-time is not a robot radius"
         : kind == MapKind::Roadmap ? "a roadmap has no cells to grow"
                                    : "grow the meshes instead; the voxels already cover every cell an obstacle meets");
  refuse(r.unknown.has_value() && kind != MapKind::Map2D && kind != MapKind::OctoMap, "--unknown",
         "only ROS map_server maps and OctoMaps have unknown cells");
  refuse(r.time_cost.has_value() && kind != MapKind::TimeGrid, "--time-cost", "only time grids have time steps");
  refuse(r.max_skeleton_cells.has_value() && (kind == MapKind::Map2D || kind == MapKind::Roadmap),
         "--max-skeleton-cells", "2-D maps and roadmaps build no cubical complex");
  refuse(!r.target_path.empty() && kind == MapKind::TimeGrid, "--target-path",
         "a time-grid path's class depends on its arrival time; give the class by --target");
  refuse(r.workspace.has_value() && kind != MapKind::MeshScene, "--workspace", "it is the box of --obstacles");
  if (!r.classify_path.empty()) {
    const std::string why = "--classify-path classifies the path it is given and runs no search";
    refuse(!r.target.empty(), "--target", why);
    refuse(!r.block.empty(), "--block", why);
    refuse(!r.target_path.empty(), "--target-path", why);
    refuse(!r.collapse.empty(), "--collapse", why);
    refuse(r.threads.has_value(), "--threads", why);
    refuse(r.signatures.has_value(), "--signatures", why);
    refuse(r.batch.has_value(), "--scen", why);
    refuse(r.phi, "--phi", why);
  }
  refuse(r.resolution.has_value() && !world_grid, "--resolution",
         "it is the voxel size of --obstacles or an OctoMap's grid (maps have their own cells)");
  refuse(!r.target_path.empty() && world_grid, "--target-path",
         "paths in world coordinates are not cells; give the class by --target");
  refuse(!r.skeleton.empty() && world_grid, "--skeleton", "the skeleton is extracted from the map");
  refuse(!r.collapse.empty() && (kind == MapKind::TimeGrid || world_grid), "--collapse",
         "collapsed regions are searched on 2-D maps, grid JSON and roadmaps");
  if (r.collapse.empty()) {
    if (r.collapse_cost) throw OptionError("--collapse-cost", "needs --collapse (the region whose edges it prices)");
    if (r.connected) throw OptionError("--connected", "needs --collapse (the region the paths end in)");
  } else if (r.heuristic != Heuristic::Exact) {
    throw OptionError("--heuristic",
                      "with --collapse only 'exact' (the geometric bounds overestimate once the "
                      "region's edges cost less than their length)");
  }
  if (r.batch) {
    refuse(kind != MapKind::Map2D, "--scen", "scenario batches run on 2-D maps");
    auto batch_refuse = [&](bool given, const std::string& option, const std::string& why) {
      if (given) throw OptionError(option, "does not apply to a scenario batch (" + why + ")");
    };
    batch_refuse(r.start.has_value(), "--start", "each scenario gives its start");
    batch_refuse(r.goal.has_value(), "--goal", "each scenario gives its goal");
    batch_refuse(!r.target_path.empty(), "--target-path", "a path runs between one start and goal");
    batch_refuse(!r.svg_out.empty(), "--svg", "pictures are of one problem; --plot draws the batch");
    batch_refuse(!r.polylines_out.empty(), "--polylines", "polylines are of one problem's paths");
    batch_refuse(!r.scene_out.empty(), "--scene", "a scene shows one problem's paths");
    batch_refuse(!r.collapse.empty(), "--collapse", "a collapsed region holds one goal");
    batch_refuse(r.phi, "--phi", "the batch reports costs and statistics, not paths");
    if (r.batch->step < 1) throw OptionError("--scenarios", "the step must be at least 1");
    if (r.batch->from >= r.batch->to)
      throw OptionError("--scenarios", "selects no scenario: FROM (" + std::to_string(r.batch->from) +
                                           ") must be below TO (" + std::to_string(r.batch->to) + ")");
    for (std::size_t k : r.batch->classes)
      if (k < 1) throw OptionError("--classes", "every k must be at least 1");
  }
  const bool three_d_cells = kind == MapKind::GridND || world_grid || kind == MapKind::TimeGrid;
  refuse(!r.scene_out.empty() && !three_d_cells, "--scene",
         "scenes are of 3-D voxel grids; 2-D maps are drawn by --svg, roadmap paths written by --polylines");
  if (r.svg_out.empty()) {
    if (r.svg_options.crop) throw OptionError("--crop", "needs --svg (the picture it crops)");
    if (r.svg_options.panels) throw OptionError("--panels", "needs --svg (the picture it adds panels to)");
  }
}

// Output paths checked before any work: a bad one must not cost a whole search.
void check_outputs(const PlanRequest& r) {
  if (!r.polylines_out.empty() && !io::has_extension(r.polylines_out, ".obj") &&
      !io::has_extension(r.polylines_out, ".ply") && !io::names_no_format(r.polylines_out))
    throw OptionError("--polylines", "the file must end in .obj or .ply (PLY without an extension)");
  io::OutputSet probe;  // refuses directories and a path given twice
  if (!r.json_out.empty()) probe.add(r.json_out, "");
  if (!r.svg_out.empty()) probe.add(r.svg_out, "");
  if (!r.polylines_out.empty()) probe.add(r.polylines_out, "");
  if (!r.scene_out.empty()) {
    if (!io::has_extension(r.scene_out, ".obj") && !io::has_extension(r.scene_out, ".ply") &&
        !io::names_no_format(r.scene_out))
      throw OptionError("--scene", "the file must end in .obj or .ply (PLY without an extension)");
    probe.add(r.scene_out, "");
  }
  if (r.batch && !r.batch->csv_out.empty()) probe.add(r.batch->csv_out, "");
  if (r.batch && !r.batch->plot_out.empty()) {
    if (!io::has_extension(r.batch->plot_out, ".svg")) throw OptionError("--plot", "the file must end in .svg");
    probe.add(r.batch->plot_out, "");
  }
}

void check_numbers(const PlanRequest& r) {
  if (r.classes < 1) throw OptionError("--classes", "must be at least 1");
  if (r.inflate && !(*r.inflate >= 0 && *r.inflate <= 1e9))
    throw OptionError("--inflate", "must be a number in [0, 1e9]");
  if (!(r.weight >= 1.0 && r.weight <= 100.0)) throw OptionError("--weight", "must be a number in [1, 100]");
  if (r.threads && (*r.threads < 0 || *r.threads > 256)) throw OptionError("--threads", "must be in 0 .. 256");
  if (r.time_cost && !(*r.time_cost >= 0 && std::isfinite(*r.time_cost)))
    throw OptionError("--time-cost", "must be a finite number >= 0");
  const auto& b = r.bounds;
  if (!(b.max_cost > 0)) throw OptionError("--max-cost", "must be a positive number");
  if (!(b.max_cost_factor >= 1)) throw OptionError("--max-cost-factor", "must be a number >= 1");
  if (!(b.max_seconds > 0)) throw OptionError("--max-seconds", "must be a positive number");
  if (b.max_memory_bytes < (std::size_t{1} << 20)) throw OptionError("--max-memory", "must be at least 1 MiB");
}

}  // namespace hsig::tasks::plan_detail

namespace hsig::tasks {

using namespace plan_detail;

PlanResult plan(const PlanRequest& r) {
  if (!r.obstacles.empty() && !r.map.empty()) throw OptionError("--obstacles", "give either --map or --obstacles");
  const MapKind kind = !r.obstacles.empty() ? MapKind::MeshScene
                       : r.map.empty()      ? MapKind::Map2D
                                            : io::map_kind_of(r.map);
  refuse_inapplicable(r, kind);
  check_numbers(r);
  check_outputs(r);
  PlanResult out;
  switch (kind) {
    case MapKind::Map2D: out = r.batch ? plan_2d_batch(r) : plan_2d(r); break;
    case MapKind::GridND: out = plan_nd(r); break;
    case MapKind::TimeGrid: out = plan_time(r); break;
    case MapKind::Roadmap: out = plan_roadmap(r); break;
    case MapKind::MeshScene: out = plan_meshes(r); break;
    case MapKind::OctoMap: out = plan_octomap(r); break;
  }
  out.heuristic = out.heuristic_note.empty() ? heuristic_name(r.heuristic, kind) : "octile";
  out.signatures = search::to_string(r.signatures.value_or(search::EdgeSignatureKind::Exact));
  if (kind == MapKind::Map2D) out.labels_route = "column-ray labels of the 2-D map";
  if (r.verify && !out.batch && !out.classified_path) verify_classes(out);
  return out;
}

}  // namespace hsig::tasks
