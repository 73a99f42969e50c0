#include "hsig/tasks/plan.hpp"

#include "hsig/tasks/verify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <tuple>

#include "hsig/io/chain_files.hpp"
#include "hsig/io/grid_json.hpp"
#include "hsig/io/map2d.hpp"
#include "hsig/io/octomap.hpp"
#include "hsig/io/output_set.hpp"
#include "hsig/io/polylines.hpp"
#include "hsig/io/roadmap_graph.hpp"
#include "hsig/io/scenarios.hpp"
#include "hsig/io/svg.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/kernel/signature.hpp"
#include "hsig/search/collapsed_space.hpp"
#include "hsig/search/graph_space.hpp"
#include "hsig/search/grid_space_2d.hpp"
#include "hsig/search/grid_space_nd.hpp"
#include "hsig/search/time_grid_space.hpp"
#include "hsig/tasks/demo.hpp"
#include "hsig/tasks/errors.hpp"
#include "hsig/tasks/limits.hpp"
#include "hsig/tasks/skeleton.hpp"
#include "hsig/topology/grid_skeleton.hpp"
#include "hsig/topology/representative_points.hpp"

namespace hsig::tasks {

namespace {

using io::MapKind;
using kernel::InputError;
using nlohmann::json;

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

std::string option_map_name(const PlanRequest& r) { return r.map.empty() ? "the demo map" : r.map; }

// The visitor that reports progress lines.
search::FunctionVisitor progress_visitor(const PlanRequest& r) {
  search::FunctionVisitor v;
  if (!r.progress) return v;
  const auto report = r.progress;
  v.on_class = [report](const search::ClassPath<std::uint32_t>& c) {
    char line[128];
    std::snprintf(line, sizeof line, "class %zu found, cost %.3f", c.rank, c.cost);
    report(line);
    return true;
  };
  v.on_progress = [report](const search::SearchProgress& p) {
    char line[160];
    std::snprintf(line, sizeof line, "%zu expanded, %zu states, %zu classes, f %.3f, %.1f s", p.expanded, p.states,
                  p.classes, p.f, p.seconds);
    report(line);
    return true;
  };
  return v;
}

search::ClassQuery make_query(const PlanRequest& r, std::size_t obstacles) {
  search::ClassQuery q;
  q.k = r.classes;
  q.heuristic_weight = r.weight;
  for (const auto& t : r.target) q.target.push_back(signature_for(t, obstacles, "--target"));
  for (const auto& b : r.block) q.blocked.push_back(signature_for(b, obstacles, "--block"));
  // Every target blocked: no class can ever be accepted, and the lifted graph is infinite, so the search would end
  // only on a bound.  A contradiction in the request, refused before any work.
  if (!q.target.empty() &&
      std::all_of(q.target.begin(), q.target.end(), [&](const search::SparseSignature& t) {
        return std::find(q.blocked.begin(), q.blocked.end(), t) != q.blocked.end();
      }))
    throw OptionError("--block", "blocks every class --target asks for: no class could be returned");
  return q;
}

// Real-valued phi of a path (an open 1-chain) against each skeleton component, by the kernel's closed forms or
// quadrature: the paper's signature, next to the exact class labels.
std::vector<double> path_phi(const std::vector<std::vector<double>>& points, const kernel::Chain& skeleton) {
  if (points.size() < 2 || skeleton.components.empty()) return {};
  kernel::Component w = kernel::make_component(skeleton.dimension, 1, "path");
  for (const auto& p : points)
    w.add_vertex(Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size())));
  for (int i = 0; i + 1 < static_cast<int>(points.size()); ++i) w.add_simplex({i, i + 1});
  kernel::Chain W;
  W.dimension = skeleton.dimension;
  W.components = {w};
  kernel::SignatureOptions opt;
  opt.tolerance = 1e-9;
  opt.check_contact = false;  // the search's exact labels have already shown the path misses the skeleton
  const auto s = kernel::signature(skeleton, W, opt, "skeleton", "path");
  return std::vector<double>(s.phi.data(), s.phi.data() + s.phi.size());
}

void copy_stats(PlanResult& out, const search::SearchResult<std::uint32_t>& r) {
  out.expanded = r.expanded;
  out.generated = r.generated;
  out.states = r.states;
  out.memory_bytes = r.memory_bytes;
  out.pruned_by_cost = r.pruned_by_cost;
  out.stop = r.stop;
  out.seconds = r.seconds;
  // Unreachable: the search ran out of states without ever reaching the goal (in any class).
  out.unreachable = r.classes.empty() && r.stop == search::StopReason::Exhausted && !std::isfinite(r.shortest_cost);
  out.status = r.classes.empty() ? kNoResult : kSuccess;
}

// The frame a skeleton-labelled search reported its signatures in, and how it labelled the edges (for the re-check's
// messages).
template <class Space>
void copy_frame(PlanResult& out, const PlanRequest& r, const search::SpaceSearch<Space>& ss) {
  out.frame = ss.frame;
  const auto kind = r.signatures.value_or(search::EdgeSignatureKind::Exact);
  const bool up_front = r.threads.value_or(0) > 0 || out.kind == MapKind::Roadmap;
  out.labels_route = search::to_string(kind) + " labels " +
                     (up_front ? "up front on " + std::to_string(std::max(1, r.threads.value_or(1))) + " thread(s)"
                               : std::string("on first use")) +
                     (kind == search::EdgeSignatureKind::Exact ? ", shadow direction " : ", phi base point ") +
                     std::to_string(ss.attempt);
}

// The skeleton chain file of a D-dimensional map: (D-2)-cycles in R^D (cell units).
kernel::Chain read_skeleton_file(const PlanRequest& r, int D, const std::string& what) {
  kernel::Chain sk = io::read_chain_any(r.skeleton);
  if (sk.dimension != D)
    throw InputError(r.skeleton + ": the skeleton is in R^" + std::to_string(sk.dimension) + " but the " + what + " " +
                     r.map + " is in R^" + std::to_string(D));
  for (const auto& c : sk.components) {
    if (c.simplex_order != D - 1)
      throw InputError(r.skeleton + ": component '" + c.name + "' is not made of (D-2)-simplices");
    if (!kernel::is_closed(c))
      throw InputError(r.skeleton + ": component '" + c.name + "' is not a cycle (its boundary is non-zero)");
  }
  return sk;
}

// The skeleton of a grid-like map: the user's file, checked against the grid, or extracted from it (cubical
// generators of H_{D-2}(obstacles + shell)) and checked too.  A failed check is a kernel::CheckFailed (exit 3)
// before any search.
kernel::Chain grid_skeleton_for(const PlanRequest& r, const kernel::GridND& grid, const std::string& what,
                                PlanResult& out) {
  const int D = grid.dims();
  topology::SkeletonReport report;
  kernel::Chain sk;
  if (r.skeleton.empty()) {
    if (r.progress) r.progress("extracting the skeleton of " + r.map);
    topology::GridSkeletonOptions o;
    o.N = 2;
    o.checks = bounded_checks(r.max_skeleton_cells.value_or(default_skeleton_cells()), r.progress);
    auto g = naming_file(r.map, [&] { return topology::grid_skeleton(grid, o); });
    sk = std::move(g.skeleton);
    report = std::move(g.report);
    out.skeleton_source = "extracted";
  } else {
    sk = read_skeleton_file(r, D, what);
    if (r.progress) r.progress("checking the skeleton " + r.skeleton);
    report = naming_file(r.map, [&] {
      return topology::check_grid_skeleton(
          grid, sk, bounded_checks(r.max_skeleton_cells.value_or(default_skeleton_cells()), r.progress));
    });
    out.skeleton_source = r.skeleton;
  }
  out.skeleton_checks = report.checks;
  if (!report.passed())
    throw kernel::CheckFailed((r.skeleton.empty() ? "the skeleton extracted from " + r.map : r.skeleton) +
                              " fails its checks: " + report.failures());
  return sk;
}

std::vector<int> integer_cell(const PointSpec& p, std::size_t dims, const std::string& option, const std::string& map) {
  if (p.vertex) throw OptionError(option, "#vertex applies to roadmaps only");
  if (p.coords.size() != dims) throw OptionError(option, "needs " + std::to_string(dims) + " coordinates for " + map);
  std::vector<int> c;
  for (double x : p.coords) {
    if (x != std::floor(x) || std::abs(x) > 2e9) throw OptionError(option, "cell coordinates must be integers");
    c.push_back(static_cast<int>(x));
  }
  return c;
}

// ---- 2-D maps ------------------------------------------------------------------------------------------------

// The checks of a user's 2-D skeleton of points: each lies in an interior obstacle (inside), no two in the same one,
// and every interior obstacle (of at least --min-obstacle-cells cells) has one (rank): then the winding numbers
// around the points are a complete invariant.  A failure is a kernel::CheckFailed (exit 3).
std::vector<topology::SkeletonCheck> check_points_2d(const PlanRequest& r, const kernel::Grid2D& grid,
                                                     const kernel::Chain& skeleton,
                                                     const std::vector<std::pair<int, int>>& points,
                                                     const topology::Obstacles2D& obstacles) {
  const topology::ObstacleRuns runs = topology::obstacle_runs(grid);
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

// Grids above this many cells get the octile heuristic instead of the exact cost-to-go when the exact one is asked
// for: its backward Dijkstra costs 0.2-0.3 us a cell on 3-D grids with its distances fetched ahead (3.5-4.9 s on
// 256^3 = 2^24 cells over stop 24's runs of hsig_grid_bench CostToGo3D and Prepare3D) and 8 bytes a cell, so 512^3
// would take half a minute and 1 GB before the search starts; on the scenes of hsig_grid_bench the octile distance
// leads the search through as few states (9.36 M against 9.35 M on 256^3).
constexpr int kMaxExactHeuristicCellsLog2 = 24;
constexpr std::size_t kMaxExactHeuristicCells = std::size_t{1} << kMaxExactHeuristicCellsLog2;

// The options of a grid search, the heuristic chosen by the grid's size (the reason recorded in `out`).
search::BaseGraphOptions grid_options(const PlanRequest& r, std::size_t cells, PlanResult& out);

search::BaseGraphOptions base_options(const PlanRequest& r) {
  search::BaseGraphOptions o;
  o.exact_heuristic = r.heuristic == Heuristic::Exact;
  o.signatures = r.signatures.value_or(search::EdgeSignatureKind::Exact);
  o.precompute_threads = r.threads.value_or(0);
  return o;
}

// The search's tables of one entry per vertex, allocated before its first state: the heads of the state chains
// (4 bytes a vertex) and, with the exact heuristic, the cost-to-go (8 bytes).  Checked against --max-memory first,
// so that a map whose tables alone would not fit is refused naming it and the bound, before they are allocated.
void check_vertex_tables(const PlanRequest& r, std::size_t vertices, bool exact_heuristic, const std::string& map) {
  const double bytes = static_cast<double>(vertices) * (exact_heuristic ? 12.0 : 4.0);
  if (bytes < static_cast<double>(r.bounds.max_memory_bytes)) return;
  const auto mib = [](double b) { return std::to_string(static_cast<long long>(std::ceil(b / 1048576.0))); };
  throw OptionError("--max-memory",
                    map + ": a search over its " + std::to_string(vertices) + " cells needs " + mib(bytes) +
                        " MiB for its per-cell tables alone (" + (exact_heuristic ? "12" : "4") +
                        " bytes a cell), not less than the bound of " +
                        mib(static_cast<double>(r.bounds.max_memory_bytes)) + " MiB (give more, or a smaller map)");
}

// True when the exact heuristic is asked for and the map is small enough for it (else the note says why not).
bool exact_heuristic_for(const PlanRequest& r, std::size_t cells, PlanResult& out) {
  if (r.heuristic != Heuristic::Exact) return false;
  if (cells <= kMaxExactHeuristicCells) return true;
  out.heuristic_note = "octile instead of exact: the grid has " + std::to_string(cells) + " cells, more than 2^" +
                       std::to_string(kMaxExactHeuristicCellsLog2);
  return false;
}

search::BaseGraphOptions grid_options(const PlanRequest& r, std::size_t cells, PlanResult& out) {
  search::BaseGraphOptions o = base_options(r);
  o.exact_heuristic = exact_heuristic_for(r, cells, out);
  check_vertex_tables(r, cells, o.exact_heuristic, option_map_name(r));
  return o;
}

// ---- collapsed regions (paper section 7) ------------------------------------------------------------------------

// The region L as search options; the cells of L that are not free are refused, naming the first few.
search::CollapseOptions collapse_options(const PlanRequest& r, std::vector<std::uint8_t> in,
                                         const std::function<bool(std::size_t)>& free,
                                         const std::function<std::string(std::size_t)>& name) {
  if (r.collapse_cost && (!(*r.collapse_cost >= 0) || !std::isfinite(*r.collapse_cost)))
    throw OptionError("--collapse-cost", "must be a finite number >= 0");
  std::string bad;
  std::size_t n_bad = 0, n_in = 0;
  for (std::size_t v = 0; v < in.size(); ++v) {
    if (!in[v]) continue;
    ++n_in;
    if (free(v)) continue;
    if (n_bad++ < 5) bad += (bad.empty() ? "" : ", ") + name(v);
  }
  if (n_bad)
    throw InputError(r.collapse + ": the collapsed region must lie in free space, but " + std::to_string(n_bad) +
                     " of its cells are obstacles of " + r.map + " (" + bad + (n_bad > 5 ? ", ..." : "") + ")");
  if (n_in == 0) throw InputError(r.collapse + ": the collapsed region is empty");
  search::CollapseOptions o;
  o.in_region = std::move(in);
  o.collapse_cost = r.collapse_cost.value_or(0.0);
  o.mode = r.connected ? search::CollapseMode::Connected : search::CollapseMode::Identified;
  return o;
}

// Start and goal against L: the goal must lie in it; with --connected the start outside it.
void check_collapse_ends(const PlanRequest& r, const search::CollapseOptions& o, std::uint32_t start,
                         std::uint32_t goal) {
  if (!o.in_region[goal])
    throw OptionError("--goal", "must lie in the collapsed region " + r.collapse +
                                    " (the classes are of paths to the collapsed region)");
  if (r.connected && o.in_region[start])
    throw OptionError(
        "--start", "lies in the collapsed region " + r.collapse + "; --connected searches the paths from outside it");
}

// The query with every given class tagged with the goal's component (component 0): a class of a collapsed space
// names the component of L its paths end in.
search::ClassQuery tagged_query(search::ClassQuery q) {
  for (auto* list : {&q.target, &q.blocked})
    for (auto& t : *list) t.emplace_back(search::kComponentTag, 1);
  return q;
}

// The lifted search on a collapsed space over a base built afresh for each attempt (as lifted_astar_attempts);
// a --target-path's class is the base signature of the path, tagged with the goal's component.
template <class Base, class MakeBase>
search::SpaceSearch<search::CollapsedSpace<Base>> collapsed_search(const PlanRequest& r, MakeBase&& make_base,
                                                                   const search::CollapseOptions& co,
                                                                   std::uint32_t start, std::uint32_t goal,
                                                                   const search::ClassQuery& query,
                                                                   const std::vector<std::uint32_t>& target_path,
                                                                   const std::string& what) {
  using Space = search::CollapsedSpace<Base>;
  search::QueryPreparation<Space> prepare;
  if (!target_path.empty())
    prepare = [&](const Space& sp, search::ClassQuery& q) {
      try {
        auto raw = search::path_signature(sp.base(), target_path, q.start_signature);
        raw.emplace_back(search::kComponentTag, 1);
        q.target.push_back(std::move(raw));
      } catch (const std::invalid_argument& e) {
        throw OptionError("--target-path", std::string(e.what()) + " (not a move of the " + what + ")");
      }
    };
  return search::lifted_astar_attempts<Space>(
      [&](int attempt) { return std::make_unique<Space>(make_base(attempt), co, goal); }, start, goal,
      tagged_query(query), r.bounds, base_options(r), what, progress_visitor(r), prepare);
}

// What the collapsed search adds to the result: per class the component reached, the canonical signature without
// its tag, the path's own signature and which of its vertices lie in L; the region's summary.
template <class Base>
void add_collapse(PlanResult& out, const PlanRequest& r, const search::CollapsedSpace<Base>& space,
                  const search::SearchResult<std::uint32_t>& sr, const search::SparseSignature& start_signature,
                  const std::function<std::vector<double>(std::uint32_t)>& where) {
  for (std::size_t i = 0; i < out.classes.size(); ++i) {
    PlanClass& pc = out.classes[i];
    const auto split = search::split_collapsed(sr.classes[i].signature);
    pc.signature = split.signature;
    pc.collapse_component = split.component;
    // The path's own signature in the frame, continued to the goal along its component's closure (collapsed_space.hpp).
    pc.raw_signature = search::path_signature(space.base(), sr.classes[i].path, start_signature);
    if constexpr (search::has_signature_frame_v<Base>) {
      const Eigen::MatrixXd& closure = space.component_closure(split.component);
      if (closure.cols() > 1) {
        auto raw = pc.raw_signature;
        for (const auto& e : space.base().polyline_labels(closure)) raw.push_back(e);
        pc.raw_signature = search::normalized(std::move(raw));
      }
    }
    for (auto v : sr.classes[i].path) pc.in_collapse.push_back(space.in_region(v));
  }
  CollapseSummary c;
  c.source = r.collapse;
  c.mode = r.connected ? "connected" : "identified";
  c.cost = space.options().collapse_cost;
  for (auto x : space.options().in_region) c.vertices += x;
  for (std::size_t k = 0; k < space.component_count(); ++k) {
    c.component_goals.push_back(where(space.component_goal(k)));
    c.component_sizes.push_back(space.component_size(k));
  }
  for (const auto& row : space.lattice().basis()) c.lattice.push_back(search::to_dense(row.entries, out.obstacles));
  out.collapse = std::move(c);
}

// --inflate on a grid's cells (a byte or a bit per cell: Grid2D's or GridND's): the occupied cells that are not
// unknown (`unknown` may be empty) grow by `radius` cells; the free cells that closes become occupied, and are
// returned (a flag per cell) and counted in `out`.
template <class Cells>
std::vector<std::uint8_t> inflate_grid(Cells& occupied, const std::vector<int>& shape,
                                       const std::vector<std::uint8_t>& unknown, double radius, PlanResult& out) {
  out.inflate_cells = radius;
  std::vector<std::uint8_t> sources(occupied.size());
  for (std::size_t i = 0; i < sources.size(); ++i) sources[i] = occupied[i] && !(i < unknown.size() && unknown[i]);
  const auto grown = kernel::inflate_cells(sources, shape, radius);
  std::vector<std::uint8_t> closed(occupied.size(), 0);
  for (std::size_t i = 0; i < occupied.size(); ++i)
    if (grown[i] && !occupied[i]) {
      occupied[i] = true;
      closed[i] = 1;
      ++out.inflated;
    }
  return closed;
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

// A 2-D map made ready for searches: read, --unknown and --inflate applied, its skeleton points (extracted or the
// user's, checked) and the lifted space over them; `out` receives the map's part of the result.
struct Map2DSetup {
  std::shared_ptr<kernel::GridMap2D> map;
  std::vector<std::pair<int, int>> points;
  std::shared_ptr<search::GridSpace2D> space;
};

Map2DSetup setup_2d(const PlanRequest& r, PlanResult& out) {
  const bool demo = r.map.empty();
  Map2DSetup m;
  m.map = std::make_shared<kernel::GridMap2D>(demo ? demo_map() : io::read_map_any(r.map));
  auto& map = m.map;
  apply_map_options(r, *map, out);
  const auto grid = std::shared_ptr<const kernel::Grid2D>(map, &map->grid);
  const int connectivity = r.connectivity.value_or(8);
  if (connectivity != 4 && connectivity != 8) throw OptionError("--connectivity", "must be 4 or 8 on 2-D maps");
  const topology::Obstacles2D obstacles = topology::obstacles_2d(map->grid, r.min_obstacle_cells.value_or(0));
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
  if (!r.skeleton.empty()) out.skeleton_checks = check_points_2d(r, map->grid, skeleton, points, obstacles);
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

// --classify-path on a grid of `shape` (2-D maps: width, height; time grids: time last): the user's cells, each
// inside, as the path and as cell centres, classified with no search (verify.hpp).
void classify_cells(PlanResult& out, const PlanRequest& r, const std::vector<int>& shape, double unit) {
  std::vector<std::vector<double>> path, points;
  const std::string name = r.map.empty() ? "the demo map" : r.map;
  for (const auto& c : r.classify_path) {
    if (c.size() != shape.size())
      throw OptionError("--classify-path", "a cell of " + name + " has " + std::to_string(shape.size()) + " coordinates");
    std::vector<double> centre;
    for (std::size_t d = 0; d < shape.size(); ++d) {
      if (c[d] != std::floor(c[d]) || c[d] < 0 || c[d] >= shape[d])
        throw OptionError("--classify-path", "the cell " + std::to_string(path.size() + 1) + " is not a cell of " + name);
      centre.push_back(c[d] + 0.5);
    }
    path.push_back(c);
    points.push_back(std::move(centre));
  }
  out.start = path.front();
  out.goal = path.back();
  classify_path(out, std::move(path), std::move(points), unit);
}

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
  const auto& map = setup.map;
  const auto& points = setup.points;
  const auto& base = setup.space;
  const auto start = map_cell(r.start ? *r.start : PointSpec{{10, 100}, {}}, *map, "--start", out.inflated_cells);
  const auto goal = map_cell(r.goal ? *r.goal : PointSpec{{190, 100}, {}}, *map, "--goal", out.inflated_cells);
  search::GridSpace2D& space = *base;
  const auto vs = space.vertex(start.first, start.second), vg = space.vertex(goal.first, goal.second);
  search::ClassQuery query = make_query(r, points.size());
  std::vector<std::uint32_t> path;
  for (const auto& c : r.target_path) {
    if (c.size() != 2) throw OptionError("--target-path", "cells are X,Y");
    if (!map->grid.inside(static_cast<int>(c[0]), static_cast<int>(c[1])))
      throw OptionError("--target-path", "a cell is outside the map");
    path.push_back(space.vertex(static_cast<int>(c[0]), static_cast<int>(c[1])));
  }
  if (!r.target_path.empty() && (path.size() < 2 || path.front() != vs || path.back() != vg))
    throw OptionError("--target-path", "must run from --start to --goal");
  search::SearchResult<std::uint32_t> sr;
  std::unique_ptr<search::CollapsedSpace<search::GridSpace2D>> collapsed;
  if (!r.collapse.empty()) {
    const kernel::GridMap2D mask = io::read_map_any(r.collapse);
    if (mask.grid.width != map->grid.width || mask.grid.height != map->grid.height)
      throw InputError(r.collapse + ": the mask is " + std::to_string(mask.grid.width) + " x " +
                       std::to_string(mask.grid.height) + " but the map is " + std::to_string(map->grid.width) + " x " +
                       std::to_string(map->grid.height));
    const int w = map->grid.width;
    const auto co = collapse_options(
        r, mask.grid.occupied, [&](std::size_t v) { return map->grid.occupied[v] == 0; },
        [&](std::size_t v) { return "cell " + std::to_string(v % w) + "," + std::to_string(v / w); });
    check_collapse_ends(r, co, vs, vg);
    check_vertex_tables(r, space.vertex_count(), false, option_map_name(r));
    auto ss = collapsed_search<search::GridSpace2D>(
        r, [&](int) { return base; }, co, vs, vg, query, path, "map");
    sr = std::move(ss.result);
    collapsed = std::move(ss.space);
  } else {
    const bool exact = exact_heuristic_for(r, space.vertex_count(), out);
    check_vertex_tables(r, space.vertex_count(), exact, option_map_name(r));
    if (exact) space.use_exact_heuristic(vg);
    if (!path.empty()) {
      try {
        query.target.push_back(search::path_signature(space, path));
      } catch (const std::invalid_argument& e) {
        throw OptionError("--target-path", std::string(e.what()) + " (not a legal move on the map)");
      }
    }
    auto visitor = progress_visitor(r);
    sr = search::lifted_astar(space, vs, vg, query, r.bounds, visitor);
  }

  out.start = {double(start.first), double(start.second)};
  out.goal = {double(goal.first), double(goal.second)};
  for (const auto& c : sr.classes) {
    PlanClass pc;
    pc.rank = c.rank;
    pc.cost = c.cost;
    pc.signature = c.signature;
    for (auto v : c.path) {
      const int x = space.x_of(v), y = space.y_of(v);
      pc.path.push_back({double(x), double(y)});
      pc.points.push_back({x + 0.5, y + 0.5});
      if (map->world_coordinates) {
        double wx, wy;
        map->cell_to_world(x, y, &wx, &wy);
        pc.path_world.push_back({wx, wy});
      }
    }
    if (r.phi) {
      kernel::Chain centres;  // the skeleton points in the cell-centre frame of the path points
      centres.dimension = 2;
      for (const auto& [px, py] : points)
        centres.components.push_back(kernel::point_cycle(Eigen::Vector2d(px + 0.5, py + 0.5)));
      pc.phi = path_phi(pc.points, centres);
    }
    out.classes.push_back(std::move(pc));
  }
  if (collapsed) {
    add_collapse(out, r, *collapsed, sr, {}, [&](std::uint32_t v) {
      return std::vector<double>{double(space.x_of(v)), double(space.y_of(v))};
    });
    out.collapse->cells = collapsed->options().in_region;
  }
  copy_stats(out, sr);
  return out;
}

// ---- scenario batches ---------------------------------------------------------------------------------------

// Nearest-rank percentiles p50, p90, p99 and the maximum.
std::vector<double> percentiles(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double q : {0.5, 0.9, 0.99}) {
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    out.push_back(v[std::max<std::size_t>(rank, 1) - 1]);
  }
  out.push_back(v.back());
  return out;
}

// Why a batch's first costs may differ from the .scen optima (empty: they must be equal).  The .scen optimum is
// the octile length with diagonal moves only where both side cells are free — hsig's box rule on 8-connected maps.
std::string rule_difference(const PlanRequest& r, const PlanResult& out) {
  std::string why;
  auto add = [&](const std::string& w) { why += (why.empty() ? "" : "; ") + w; };
  if (out.connectivity && *out.connectivity != 8) add("4-connected moves (the optimum allows diagonals)");
  if (r.weight != 1.0) add("weighted A* (the first cost is at most weight x optimum)");
  if (r.inflate) add("--inflate closes cells the optimum may use");
  if (!r.target.empty() || !r.block.empty()) add("--target / --block restrict the classes");
  if (out.resolution != 1.0) add("the map's resolution scales costs");
  return why;
}

PlanResult plan_2d_batch(const PlanRequest& r) {
  const ScenarioBatchRequest& b = *r.batch;
  const auto scenarios = io::read_movingai_scenarios(b.file);
  PlanResult out;
  const Map2DSetup setup = setup_2d(r, out);
  const auto& map = *setup.map;
  search::GridSpace2D& space = *setup.space;
  const bool exact = exact_heuristic_for(r, space.vertex_count(), out);
  check_vertex_tables(r, space.vertex_count(), exact, option_map_name(r));
  ScenarioBatchResult batch;
  batch.file = b.file;
  batch.total = scenarios.size();
  batch.from = std::min(b.from, scenarios.size());
  batch.to = std::min(b.to, scenarios.size());
  batch.step = b.step;
  batch.rule_difference = rule_difference(r, out);
  batch.comparable = batch.rule_difference.empty();
  std::vector<std::size_t> ks = b.classes.empty() ? std::vector<std::size_t>{r.classes} : b.classes;
  std::vector<std::size_t> selected;
  for (std::size_t i = batch.from; i < batch.to; i += batch.step) selected.push_back(i);
  if (selected.empty())
    throw OptionError("--scenarios", "selects none of the " + std::to_string(scenarios.size()) + " scenarios of " +
                                         b.file);
  const search::ClassQuery base_query = make_query(r, setup.points.size());
  for (std::size_t n = 0; n < selected.size(); ++n) {
    const io::Scenario& sc = scenarios[selected[n]];
    if (sc.map_width != map.grid.width || sc.map_height != map.grid.height)
      throw InputError(b.file + ": line " + std::to_string(sc.line) + ": the scenario's map is " +
                       std::to_string(sc.map_width) + " x " + std::to_string(sc.map_height) + " but " + map.source +
                       " is " + std::to_string(map.grid.width) + " x " + std::to_string(map.grid.height));
    // The printed optimum has max(6, printed) significant digits (hog2 prints %g's six, some files more).
    const int digits = std::max(6, sc.optimal_digits);
    const double tolerance =
        sc.optimal > 0 ? 0.5 * std::pow(10.0, std::floor(std::log10(sc.optimal)) - (digits - 1)) : 0.0;
    std::string blocked;
    for (const auto& [x, y, what] :
         {std::tuple{sc.start_x, sc.start_y, "start"}, std::tuple{sc.goal_x, sc.goal_y, "goal"}})
      if (blocked.empty() && map.grid.at(x, y))
        blocked = std::string(what) + " (" + std::to_string(x) + ", " + std::to_string(y) + ") is " +
                  (!out.inflated_cells.empty() && out.inflated_cells[static_cast<std::size_t>(y) * map.grid.width + x]
                       ? "within the --inflate radius of an obstacle"
                       : "an obstacle cell");
    const auto vs = space.vertex(sc.start_x, sc.start_y), vg = space.vertex(sc.goal_x, sc.goal_y);
    double heuristic_seconds = 0;
    if (blocked.empty() && exact) {
      const auto t0 = std::chrono::steady_clock::now();
      space.use_exact_heuristic(vg);
      heuristic_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    for (std::size_t k : ks) {
      ScenarioRow row;
      row.index = sc.index;
      row.line = sc.line;
      row.bucket = sc.bucket;
      row.start = {sc.start_x, sc.start_y};
      row.goal = {sc.goal_x, sc.goal_y};
      row.optimal = sc.optimal;
      row.tolerance = tolerance;
      row.k = k;
      row.blocked = blocked;
      if (r.progress) {
        char line[160];
        std::snprintf(line, sizeof line, "scenario %zu of %zu (line %zu, bucket %d, k %zu)", n + 1, selected.size(),
                      sc.line, sc.bucket, k);
        r.progress(line);
      }
      if (blocked.empty()) {
        search::ClassQuery q = base_query;
        q.k = k;
        const auto sr = search::lifted_astar(space, vs, vg, q, r.bounds);
        row.heuristic_seconds = heuristic_seconds;
        row.classes_found = sr.classes.size();
        row.expanded = sr.expanded;
        row.states = sr.states;
        row.seconds = sr.seconds;
        row.stopped_by = search::to_string(sr.stop);
        if (r.verify) {
          const auto t0 = std::chrono::steady_clock::now();
          std::size_t agreed = 0;
          std::vector<double> cells;
          for (const auto& c : sr.classes) {
            cells.clear();
            for (auto v : c.path) {
              cells.push_back(space.x_of(v));
              cells.push_back(space.y_of(v));
            }
            const auto recomputed = column_ray_signature(out.obstacle_points, cells);
            if (recomputed == c.signature) {
              ++agreed;
            } else if (out.verification.failure.empty()) {
              out.verification.failure = "scenario " + std::to_string(sc.index) + " (line " + std::to_string(sc.line) +
                                         "), k " + std::to_string(k) + ": class " + std::to_string(c.rank) +
                                         " is labelled otherwise than its path's re-computed signature";
            }
          }
          row.verified = agreed;
          row.verify_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        if (!sr.classes.empty()) {
          const double c = sr.classes[0].cost;
          row.first_cost = c;
          if (batch.comparable)
            row.check = std::abs(c - sc.optimal) <= tolerance + 1e-9 ? "equal" : "mismatch";
          else if (r.weight != 1.0 || out.resolution != 1.0)
            row.check = "not compared";
          else
            row.check = c >= sc.optimal - tolerance - 1e-9 ? "at-least" : "mismatch";
        }
      }
      batch.rows.push_back(std::move(row));
    }
  }
  for (std::size_t k : ks) {
    ScenarioSummary sum;
    sum.k = k;
    std::vector<double> secs, exps;
    for (const auto& row : batch.rows) {
      if (row.k != k) continue;
      ++sum.scenarios;
      if (!row.blocked.empty()) {
        ++sum.blocked;
        continue;
      }
      sum.solved += row.first_cost.has_value();
      sum.all_classes += row.classes_found == k;
      sum.mismatches += row.check == "mismatch";
      sum.seconds += row.seconds;
      sum.heuristic_seconds += row.heuristic_seconds;
      sum.expanded += row.expanded;
      sum.classes += row.classes_found;
      if (row.verified) sum.verified = sum.verified.value_or(0) + *row.verified;
      sum.verify_seconds += row.verify_seconds;
      secs.push_back(row.seconds);
      exps.push_back(static_cast<double>(row.expanded));
    }
    sum.seconds_percentiles = percentiles(secs);
    sum.expanded_percentiles = percentiles(exps);
    batch.summary.push_back(std::move(sum));
  }
  out.status = kSuccess;
  if (r.verify) {
    out.verification.done = true;
    out.verification.method = "column-ray crossings, exact";
    for (const auto& s : batch.summary) out.verification.seconds += s.verify_seconds;
  }
  for (const auto& s : batch.summary) {
    if (s.mismatches || (s.verified && *s.verified < s.classes)) out.status = kCheckFailed;
    if (out.status == kSuccess && s.solved + s.blocked < s.scenarios) out.status = kNoResult;
  }
  out.batch = std::move(batch);
  return out;
}

// ---- D-dimensional and time grids, roadmaps ------------------------------------------------------------------

// Classes of a grid-like space: cells as paths, cell centres as points.
template <class Space>
void grid_classes(PlanResult& out, const search::SearchResult<std::uint32_t>& sr, const Space& space,
                  const kernel::Chain& skeleton, bool phi) {
  for (const auto& c : sr.classes) {
    PlanClass pc;
    pc.rank = c.rank;
    pc.cost = c.cost;
    pc.signature = c.signature;
    for (auto v : c.path) {
      const std::vector<int> cell = space.cell(v);
      pc.path.emplace_back(cell.begin(), cell.end());
      std::vector<double> p(cell.begin(), cell.end());
      for (auto& x : p) x += 0.5;
      pc.points.push_back(std::move(p));
    }
    if (phi) pc.phi = path_phi(pc.points, skeleton);
    out.classes.push_back(std::move(pc));
  }
}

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
  std::vector<std::uint32_t> target_path;
  for (const auto& c : r.target_path) {
    std::vector<int> cell(c.begin(), c.end());
    if (!grid->inside(cell)) throw OptionError("--target-path", "a cell is outside the grid");
    target_path.push_back(grid->index(cell));
  }
  if (!r.target_path.empty() &&
      (target_path.size() < 2 || target_path.front() != grid->index(start) || target_path.back() != grid->index(goal)))
    throw OptionError("--target-path", "must run from --start to --goal");
  out.connectivity = chebyshev ? full : 2 * D;
  out.start.assign(start.begin(), start.end());
  out.goal.assign(goal.begin(), goal.end());
  if (!r.collapse.empty()) {
    const kernel::GridND mask = io::read_grid_json(r.collapse);
    if (mask.shape != grid->shape)
      throw InputError(r.collapse + ": the mask's shape differs from the shape of " + r.map);
    const auto co = collapse_options(
        r, mask.occupied.to_bytes(), [&](std::size_t v) { return !grid->occupied[v]; },
        [&](std::size_t v) {
          std::string c;
          for (int x : grid->cell(static_cast<std::uint32_t>(v))) c += (c.empty() ? "cell " : ",") + std::to_string(x);
          return c;
        });
    const std::uint32_t vs = grid->index(start), vg = grid->index(goal);
    check_collapse_ends(r, co, vs, vg);
    const auto kind = base_options(r).signatures;
    auto cs = collapsed_search<search::GridSpaceND>(
        r,
        [&](int attempt) {
          return std::make_shared<search::GridSpaceND>(grid, skeleton, chebyshev, 1.0, attempt, kind);
        },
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
    return out;
  }
  search::QueryPreparation<search::GridSpaceND> prepare;
  if (!target_path.empty())
    prepare = [&](const search::GridSpaceND& s, search::ClassQuery& q) {
      try {
        q.target.push_back(search::path_signature(s, target_path, q.start_signature));
      } catch (const std::invalid_argument& e) {
        throw OptionError("--target-path", std::string(e.what()) + " (not a legal move on the grid)");
      }
    };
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

std::uint32_t roadmap_vertex(const PointSpec& p, const kernel::Roadmap& m, const std::string& option,
                             const std::string& path) {
  if (p.vertex) {
    if (*p.vertex >= m.vertex_count())
      throw OptionError(option, "no vertex #" + std::to_string(*p.vertex) + " in " + path + " (it has " +
                                    std::to_string(m.vertex_count()) + ")");
    return *p.vertex;
  }
  if (static_cast<int>(p.coords.size()) != m.dimension)
    throw OptionError(option, "the roadmap " + path + " is in R^" + std::to_string(m.dimension) + ": give " +
                                  std::to_string(m.dimension) + " coordinates or #vertex");
  Eigen::VectorXd q(m.dimension);
  for (int d = 0; d < m.dimension; ++d) q(d) = p.coords[d];
  std::uint32_t best = 0;
  for (Eigen::Index i = 1; i < m.coords.cols(); ++i)
    if ((m.coords.col(i) - q).squaredNorm() < (m.coords.col(best) - q).squaredNorm())
      best = static_cast<std::uint32_t>(i);
  return best;
}

PlanResult plan_roadmap(const PlanRequest& r) {
  auto map = std::make_shared<const kernel::Roadmap>(io::read_roadmap(r.map));
  if (r.skeleton.empty())
    throw OptionError("--skeleton", r.map + ": a roadmap carries no obstacles to extract a skeleton from: give one");
  const kernel::Chain skeleton = read_skeleton_file(r, map->dimension, "roadmap");
  PlanResult out;
  out.kind = MapKind::Roadmap;
  out.map = r.map;
  out.dimension = map->dimension;
  out.roadmap_vertices = map->vertex_count();
  out.roadmap_edges = map->edges.size();
  out.obstacles = skeleton.components.size();
  out.roadmap = map;
  out.skeleton = std::make_shared<const kernel::Chain>(skeleton);
  if (!r.classify_path.empty()) {
    std::vector<std::vector<double>> points;
    std::vector<std::uint32_t> ids;
    for (const auto& c : r.classify_path) {
      if (c.size() != 1 || c[0] != std::floor(c[0]) || c[0] < 0 || c[0] >= map->vertex_count())
        throw OptionError("--classify-path", "on roadmaps, a path is vertex ids 'i;j;k;...' of " + r.map);
      const auto v = static_cast<Eigen::Index>(c[0]);
      ids.push_back(static_cast<std::uint32_t>(v));
      points.emplace_back(map->coords.col(v).data(), map->coords.col(v).data() + map->dimension);
    }
    out.start = points.front();
    out.goal = points.back();
    classify_path(out, points, points, 1.0);
    out.classes[0].vertices = ids;
    return out;
  }
  if (!r.start || !r.goal) throw OptionError(r.start ? "--goal" : "--start", "is required with --map");
  const std::uint32_t s = roadmap_vertex(*r.start, *map, "--start", r.map);
  const std::uint32_t g = roadmap_vertex(*r.goal, *map, "--goal", r.map);
  std::vector<std::uint32_t> target_path;
  for (const auto& c : r.target_path) {
    if (c.size() != 1 || c[0] < 0 || static_cast<std::size_t>(c[0]) >= map->vertex_count())
      throw OptionError("--target-path", "on roadmaps, a path is vertex ids 'i;j;k;...'");
    target_path.push_back(static_cast<std::uint32_t>(c[0]));
  }
  if (!r.target_path.empty() && (target_path.size() < 2 || target_path.front() != s || target_path.back() != g))
    throw OptionError("--target-path", "must run from the --start vertex to the --goal vertex");
  search::QueryPreparation<search::RoadmapSpace> prepare;
  if (!target_path.empty())
    prepare = [&](const search::RoadmapSpace& sp, search::ClassQuery& q) {
      try {
        q.target.push_back(search::path_signature(sp, target_path, q.start_signature));
      } catch (const std::invalid_argument& e) {
        throw OptionError("--target-path", std::string(e.what()) + " (not an edge of the roadmap)");
      }
    };
  std::unique_ptr<search::CollapsedSpace<search::RoadmapSpace>> collapsed;
  search::SpaceSearch<search::RoadmapSpace> ss;
  if (!r.collapse.empty()) {
    if (r.collapse != "collapse")
      throw OptionError("--collapse", "on roadmaps names the vertex key that marks the region: 'collapse' (1 = in L)");
    if (map->collapse.empty()) throw InputError(r.map + ": no vertex has the key 'collapse' that --collapse names");
    const auto co = collapse_options(
        r, map->collapse, [](std::size_t) { return true; },
        [](std::size_t v) { return "vertex " + std::to_string(v); });
    check_collapse_ends(r, co, s, g);
    const auto o = base_options(r);
    auto cs = collapsed_search<search::RoadmapSpace>(
        r,
        [&](int attempt) {
          return std::make_shared<search::RoadmapSpace>(map, skeleton, attempt, o.signatures,
                                                        std::max(1, o.precompute_threads));
        },
        co, s, g, make_query(r, skeleton.components.size()), target_path, "roadmap");
    ss.result = std::move(cs.result);
    ss.frame = cs.frame;
    ss.attempt = cs.attempt;
    ss.start_signature = cs.start_signature;
    collapsed = std::move(cs.space);
  } else {
    ss = search::lifted_astar_roadmap(map, skeleton, s, g, make_query(r, skeleton.components.size()), r.bounds,
                                      base_options(r), progress_visitor(r), prepare);
  }
  out.start_vertex = s;
  out.goal_vertex = g;
  out.start = std::vector<double>(map->coords.col(s).data(), map->coords.col(s).data() + map->dimension);
  out.goal = std::vector<double>(map->coords.col(g).data(), map->coords.col(g).data() + map->dimension);
  for (const auto& c : ss.result.classes) {
    PlanClass pc;
    pc.rank = c.rank;
    pc.cost = c.cost;
    pc.signature = c.signature;
    for (auto v : c.path) {
      pc.vertices.push_back(v);
      pc.path.emplace_back(map->coords.col(v).data(), map->coords.col(v).data() + map->dimension);
    }
    pc.points = pc.path;
    if (r.phi) pc.phi = path_phi(pc.points, skeleton);
    out.classes.push_back(std::move(pc));
  }
  copy_frame(out, r, ss);
  if (collapsed) {
    for (std::size_t c = 0; c < collapsed->component_count(); ++c)
      out.component_closures.push_back(collapsed->component_closure(c));
    add_collapse(out, r, *collapsed, ss.result, ss.start_signature, [&](std::uint32_t v) {
      return std::vector<double>(map->coords.col(v).data(), map->coords.col(v).data() + map->dimension);
    });
  }
  copy_stats(out, ss.result);
  return out;
}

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

std::string heuristic_name(Heuristic h, MapKind kind) {
  if (h == Heuristic::Exact) return "exact";
  // Grids of every dimension and time grids use the octile distance (the cost without obstacles; time grids add the
  // time cost of the fewest steps); roadmaps the Euclidean one.
  return kind == MapKind::Roadmap ? "euclidean" : "octile";
}

json sparse_json(const search::SparseSignature& s) {
  json j = json::object();
  for (const auto& [k, v] : s) j[std::to_string(k)] = v;
  return j;
}

}  // namespace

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

namespace {

// The `inflate` object of both results, with --inflate.
void add_inflate_json(json& j, const PlanResult& r) {
  if (r.inflate_cells) j["inflate"] = json{{"radius_cells", *r.inflate_cells}, {"cells_closed", r.inflated}};
}

json verification_json(const ClassVerification& v) {
  if (!v.done) return json{{"skipped", "--no-verify"}};
  json j{{"method", v.method}, {"seconds", v.seconds}, {"passed", v.failure.empty()}};
  if (!v.failure.empty()) j["failure"] = v.failure;
  return j;
}

json batch_json(const PlanResult& r) {
  const ScenarioBatchResult& b = *r.batch;
  json j;
  j["map"] = r.map;
  j["kind"] = "scenario batch";
  j["scenarios"] = b.file;
  j["selection"] = json{{"from", b.from}, {"to", b.to}, {"step", b.step}, {"total", b.total}};
  j["connectivity"] = *r.connectivity;
  j["heuristic"] = r.heuristic;
  j["obstacles"] = r.obstacles;
  add_inflate_json(j, r);
  j["comparable"] = b.comparable;
  if (!b.comparable) j["rule_difference"] = b.rule_difference;
  json rows = json::array();
  for (const auto& w : b.rows) {
    json jr{{"index", w.index},     {"line", w.line}, {"bucket", w.bucket}, {"start", w.start}, {"goal", w.goal},
            {"optimal", w.optimal}, {"k", w.k}};
    if (!w.blocked.empty()) {
      jr["blocked"] = w.blocked;
    } else {
      jr["first_cost"] = w.first_cost ? json(*w.first_cost) : json(nullptr);
      jr["check"] = w.first_cost ? json(w.check) : json(nullptr);
      jr["classes_found"] = w.classes_found;
      jr["expanded"] = w.expanded;
      jr["states"] = w.states;
      jr["seconds"] = w.seconds;
      jr["heuristic_seconds"] = w.heuristic_seconds;
      jr["stopped_by"] = w.stopped_by;
      if (w.verified) jr["verified"] = *w.verified;
    }
    rows.push_back(std::move(jr));
  }
  j["rows"] = rows;
  json summary = json::array();
  for (const auto& s : b.summary) {
    auto pct = [](const std::vector<double>& p) {
      return p.empty() ? json(nullptr) : json{{"p50", p[0]}, {"p90", p[1]}, {"p99", p[2]}, {"max", p[3]}};
    };
    summary.push_back(json{{"k", s.k},
                           {"scenarios", s.scenarios},
                           {"solved", s.solved},
                           {"all_classes", s.all_classes},
                           {"mismatches", s.mismatches},
                           {"blocked", s.blocked},
                           {"seconds", s.seconds},
                           {"heuristic_seconds", s.heuristic_seconds},
                           {"expanded", s.expanded},
                           {"seconds_percentiles", pct(s.seconds_percentiles)},
                           {"expanded_percentiles", pct(s.expanded_percentiles)},
                           {"classes", s.classes},
                           {"verified", s.verified ? json(*s.verified) : json(nullptr)},
                           {"verify_seconds", s.verify_seconds}});
  }
  j["summary"] = summary;
  j["verification"] = verification_json(r.verification);
  return j;
}

}  // namespace

std::string scenario_csv(const ScenarioBatchResult& b) {
  std::string s =
      "index,line,bucket,start_x,start_y,goal_x,goal_y,optimal,k,first_cost,check,classes_found,expanded,states,"
      "seconds,heuristic_seconds,stopped_by,blocked\n";
  char buf[512];
  for (const auto& w : b.rows) {
    std::snprintf(buf, sizeof buf, "%zu,%zu,%d,%d,%d,%d,%d,%.17g,%zu,", w.index, w.line, w.bucket, w.start[0],
                  w.start[1], w.goal[0], w.goal[1], w.optimal, w.k);
    s += buf;
    if (w.first_cost) {
      std::snprintf(buf, sizeof buf, "%.17g", *w.first_cost);
      s += buf;
    }
    std::snprintf(buf, sizeof buf, ",%s,%zu,%zu,%zu,%.9g,%.9g,%s,", w.check.c_str(), w.classes_found, w.expanded,
                  w.states, w.seconds, w.heuristic_seconds, w.stopped_by.c_str());
    s += buf;
    // The only free text: quoted as CSV asks.
    if (!w.blocked.empty()) s += "\"" + w.blocked + "\"";
    s += "\n";
  }
  return s;
}

namespace {

// How class `c` differs from class 1, in words, per obstacle whose entry differs by d = c - first.  The difference
// is the winding (2-D) or linking number of the loop "class c, then class 1 backwards" with that obstacle; d > 0 is
// a counter-clockwise turn in the coordinates (x, y).  Maps and grids are drawn with y down (row 0 at the top), so
// there d = +1 is one clockwise turn as drawn; roadmaps are drawn with y up.  For simple paths a clockwise loop
// means class c has the obstacle on its right where class 1 has it on its left.
json relative_to_first(const search::SparseSignature& c, const search::SparseSignature& first, std::size_t obstacles,
                       bool planar, bool y_down) {
  const auto a = search::to_dense(c, obstacles), b = search::to_dense(first, obstacles);
  json diff = json::object(), words = json::array();
  for (std::size_t i = 0; i < obstacles; ++i) {
    const long long d = static_cast<long long>(a[i]) - static_cast<long long>(b[i]);
    if (d == 0) continue;
    diff[std::to_string(i)] = d;
    const std::string o = "obstacle " + std::to_string(i);
    const bool clockwise = (d > 0) == y_down;  // as drawn
    const std::string turn = clockwise ? "clockwise" : "counter-clockwise";
    std::string w;
    if (planar && (d == 1 || d == -1))
      w = "passes " + o + " on the other side: on its " + (clockwise ? "right" : "left") +
          " where class 1 has it on its " + (clockwise ? "left" : "right") + " (the loop with class 1 turns once " +
          turn + " around it as drawn)";
    else if (planar)
      w = "winds around " + o + " " + std::to_string(d > 0 ? d : -d) + " times " + turn +
          " (as drawn) relative to class 1";
    else
      w = "links " + o + " " + std::to_string(d) + " times relative to class 1 (the linking number of the loop it " +
          "closes with class 1)";
    words.push_back(w);
  }
  return json{{"difference", diff}, {"words", words}};
}

}  // namespace

json plan_json(const PlanResult& r) {
  if (r.batch) return batch_json(r);
  json j;
  j["map"] = r.map;
  j["kind"] = io::to_string(r.kind);
  j["dimension"] = r.dimension;
  j["heuristic"] = r.heuristic;
  if (!r.heuristic_note.empty()) j["heuristic_note"] = r.heuristic_note;
  j["signatures"] = r.signatures;
  switch (r.kind) {
    case MapKind::Map2D:
      j["width"] = r.shape[0];
      j["height"] = r.shape[1];
      j["resolution"] = r.resolution;
      break;
    case MapKind::GridND:
    case MapKind::TimeGrid: j["shape"] = r.shape; break;
    case MapKind::MeshScene:
    case MapKind::OctoMap:
      j["shape"] = r.shape;
      j["resolution"] = r.resolution;
      j["origin"] = r.origin;
      break;
    case MapKind::Roadmap:
      j["vertices"] = r.roadmap_vertices;
      j["edges"] = r.roadmap_edges;
      j["start_vertex"] = *r.start_vertex;
      j["goal_vertex"] = *r.goal_vertex;
      break;
  }
  if (r.connectivity) j["connectivity"] = *r.connectivity;
  add_inflate_json(j, r);
  if (r.unknown) j["unknown"] = json{{"treated_as", *r.unknown}, {"cells", r.unknown_count}};
  if (r.time_cost) j["time_cost"] = *r.time_cost;
  auto numbers = [&](const std::vector<double>& v) {
    json a = json::array();
    for (double x : v) {
      if (r.kind == MapKind::Roadmap)
        a.push_back(x);
      else
        a.push_back(static_cast<long long>(x));
    }
    return a;
  };
  j["start"] = numbers(r.start);
  j["goal"] = numbers(r.goal);
  j["obstacles"] = r.obstacles;
  {
    json sk;
    sk["source"] = r.skeleton_source;
    json checks = json::array();
    for (const auto& c : r.skeleton_checks)
      checks.push_back(json{{"name", c.name}, {"passed", c.passed}, {"skipped", c.skipped}, {"detail", c.detail}});
    sk["checks"] = checks;
    if (r.kind == MapKind::Map2D) sk["speckle"] = r.speckle;
    j["skeleton"] = sk;
  }
  if (r.kind == MapKind::Map2D) {
    json pts = json::array();
    for (const auto& p : r.obstacle_points) pts.push_back(numbers(p));
    j["representative_points"] = pts;
  }
  json classes = json::array();
  for (const auto& c : r.classes) {
    json jc;
    jc["rank"] = c.rank;
    jc["cost"] = c.cost;
    jc["signature"] = search::to_dense(c.signature, r.obstacles);
    jc["signature_sparse"] = sparse_json(c.signature);
    json path = json::array();
    for (const auto& p : c.path) path.push_back(numbers(p));
    jc["path"] = path;
    if (!c.path_world.empty()) jc["path_world"] = c.path_world;
    if (!c.vertices.empty()) jc["vertices"] = c.vertices;
    if (c.arrival_step) jc["arrival_step"] = *c.arrival_step;
    if (c.rank > 1)
      jc["relative_to_first"] = relative_to_first(c.signature, r.classes.front().signature, r.obstacles,
                                                  r.dimension == 2, r.kind != MapKind::Roadmap);
    if (!c.phi.empty()) jc["phi"] = c.phi;
    if (c.collapse_component) {
      jc["collapse_component"] = *c.collapse_component;
      jc["raw_signature"] = search::to_dense(c.raw_signature, r.obstacles);
      jc["raw_signature_sparse"] = sparse_json(c.raw_signature);
    }
    if (c.verified) {
      jc["verified"] = *c.verified;
      if (!*c.verified) jc["recomputed_signature_sparse"] = sparse_json(c.recomputed_signature);
    }
    classes.push_back(jc);
  }
  j["classes"] = classes;
  if (r.frame) {
    json ref = json::array();
    for (Eigen::Index i = 0; i < r.frame->reference.cols(); ++i)
      ref.push_back(std::vector<double>(r.frame->reference.col(i).data(),
                                        r.frame->reference.col(i).data() + r.frame->reference.rows()));
    j["signature_frame"] = json{{"reference_path", ref},
                                {"shadow_direction", kernel::shadow_direction(r.dimension, r.frame->direction)},
                                {"reference_crossings", r.frame->reference_crossings}};
  }
  j["verification"] = verification_json(r.verification);
  if (r.classified_path) j["classified_path"] = true;
  if (r.collapse) {
    const CollapseSummary& c = *r.collapse;
    json comps = json::array();
    for (std::size_t k = 0; k < c.component_goals.size(); ++k)
      comps.push_back(json{{"goal", numbers(c.component_goals[k])}, {"vertices", c.component_sizes[k]}});
    j["collapse"] =
        json{{"region", c.source},  {"mode", c.mode},       {"cost", c.cost},          {"vertices", c.vertices},
             {"components", comps}, {"lattice", c.lattice}, {"rank", c.lattice.size()}};
  }
  if (r.classes.empty()) j["unreachable"] = r.unreachable;
  j["expanded"] = r.expanded;
  j["generated"] = r.generated;
  j["states"] = r.states;
  j["memory_bytes"] = r.memory_bytes;
  j["stopped_by"] = search::to_string(r.stop);
  j["seconds"] = r.seconds;
  return j;
}

namespace {

std::string sparse_text(const search::SparseSignature& sig) {
  std::string t = "{";
  for (std::size_t i = 0; i < sig.size(); ++i)
    t += (i ? ", " : "") + std::to_string(sig[i].first) + ": " + std::to_string(sig[i].second);
  return t + "}";
}

// The picture of a result: cells (or a roadmap's edges) in picture units, the skeleton, numbered obstacles and the
// classes' paths.  2-D maps as they are; D-dimensional grids, time grids and mesh scenes projected onto their first
// two axes; roadmaps by their first two coordinates, scaled into an 800-unit box with y up.
io::SvgScene plan_scene(const PlanResult& r) {
  io::SvgScene sc;
  std::string name = r.map.empty() ? "demo" : r.map;
  if (const auto slash = name.find_last_of('/'); slash != std::string::npos && r.kind != MapKind::MeshScene)
    name = name.substr(slash + 1);
  sc.title = name + ": " + std::to_string(r.classes.size()) + " classes, " + std::to_string(r.obstacles) + " obstacles";
  // Picture units from the result's coordinates: cells + 0.5, or the roadmap's scaled frame.
  double rx0 = 0, ry1 = 0, rscale = 1;
  if (r.kind == MapKind::Roadmap) {
    const auto& c = r.roadmap->coords;
    rx0 = c.row(0).minCoeff();
    ry1 = c.row(1).maxCoeff();
    const double span = std::max(c.row(0).maxCoeff() - rx0, ry1 - c.row(1).minCoeff());
    rscale = span > 0 ? 760.0 / span : 1.0;
    sc.width = static_cast<int>(std::ceil((c.row(0).maxCoeff() - rx0) * rscale)) + 40;
    sc.height = static_cast<int>(std::ceil((ry1 - c.row(1).minCoeff()) * rscale)) + 40;
  }
  auto at = [&](const std::vector<double>& p) -> std::pair<double, double> {
    if (r.kind == MapKind::Roadmap) return {20 + (p[0] - rx0) * rscale, 20 + (ry1 - p[1]) * rscale};
    return {p[0] + 0.5, p[1] + 0.5};
  };
  const std::size_t W = r.kind == MapKind::Roadmap ? 0 : static_cast<std::size_t>(r.shape[0]);
  const std::size_t H = r.kind == MapKind::Roadmap ? 0 : static_cast<std::size_t>(r.shape[1]);
  if (r.kind != MapKind::Roadmap) {
    sc.width = static_cast<int>(W);
    sc.height = static_cast<int>(H);
  }
  if (r.kind == MapKind::Map2D) {
    const auto& m = *r.map2d;
    const std::size_t n = m.grid.occupied.size();
    io::SvgCellLayer region{"collapsed region L (--collapse)", "#f7e08a", 1, {}},
        unknown{
            r.unknown == std::optional<std::string>("free") ? "unknown (free: --unknown free)" : "unknown (occupied)",
            "#aab6cf",
            1,
            {}},
        inflated{"", "#bdbdbd", 1, {}}, occupied{"occupied", "#444", 1, {}};
    if (r.collapse) region.cells = r.collapse->cells;
    if (!m.unknown.empty() && r.unknown_count) unknown.cells = m.unknown;
    if (!r.inflated_cells.empty()) {
      inflated.cells = r.inflated_cells;
      char t[96];
      std::snprintf(t, sizeof t, "closed by --inflate (%.3g cells)", *r.inflate_cells);
      inflated.name = t;
    }
    occupied.cells.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      occupied.cells[i] = m.grid.occupied[i] && (m.unknown.empty() || !m.unknown[i]) &&
                          (r.inflated_cells.empty() || !r.inflated_cells[i]);
    for (auto* l : {&region, &unknown, &inflated, &occupied})
      if (!l->cells.empty()) sc.layers.push_back(std::move(*l));
    for (std::size_t k = 0; k < r.obstacle_points.size(); ++k)
      sc.markers.push_back({r.obstacle_points[k][0] + 0.5, r.obstacle_points[k][1] + 0.5, k});
    char note[160];
    std::snprintf(note, sizeof note, "%zu x %zu cells%s", W, H,
                  m.world_coordinates ? (", " + std::to_string(m.resolution) + " m each").c_str() : "");
    sc.notes.push_back(note);
  } else if (r.kind != MapKind::Roadmap) {
    // Projections onto the first two axes.
    const auto& g = *r.grid;
    const bool time = r.kind == MapKind::TimeGrid;
    const int T = time ? g.shape.back() : 1;
    const std::size_t depth = g.size() / (W * H);
    constexpr int kBands = 6;
    std::vector<io::SvgCellLayer> bands(kBands);
    if (time) {
      // Time as colour: the obstacle cells of steps in each band of time, translucent, early light to late dark.
      const char* colours[kBands] = {"#fdd49e", "#fdbb84", "#fc8d59", "#e34a33", "#b30000", "#7f0000"};
      for (int b = 0; b < kBands; ++b) {
        const int t0 = b * T / kBands, t1 = (b + 1) * T / kBands - 1;
        bands[b] = {
            t1 >= t0 ? "obstacles at steps " + std::to_string(t0) + (t1 > t0 ? "-" + std::to_string(t1) : "") : "",
            colours[b], 0.55, std::vector<std::uint8_t>(W * H, 0)};
      }
      const std::size_t per_step = g.size() / static_cast<std::size_t>(T);
      for (std::size_t i = 0; i < g.size(); ++i)
        if (g.occupied[i]) {
          const int t = static_cast<int>(i / per_step);
          bands[std::min(kBands - 1, t * kBands / T)].cells[(i % per_step) % (W * H)] = 1;
        }
      sc.notes.push_back("x-y projection; colour: the time step of the obstacle cells");
    } else {
      // Darker where the obstacle fills more of the column over the other axes.
      std::vector<std::uint32_t> count(W * H, 0);
      for (std::size_t i = 0; i < g.size(); ++i) count[i % (W * H)] += g.occupied[i];
      for (int b = 0; b < kBands; ++b)
        bands[b] = {"obstacles over " + (b ? std::to_string(100 * b / kBands + 1) : std::string("1")) + "-" +
                        std::to_string(100 * (b + 1) / kBands) + " % of the column",
                    "#333", (b + 1.0) / kBands, std::vector<std::uint8_t>(W * H, 0)};
      for (std::size_t c = 0; c < W * H; ++c)
        if (count[c]) bands[std::min<std::size_t>(kBands - 1, (count[c] * kBands - 1) / depth)].cells[c] = 1;
      sc.notes.push_back("projection of the " + std::to_string(g.dims()) + "-D grid onto its axes 0 (x) and 1 (y)");
    }
    for (auto& b : bands)
      if (!b.name.empty()) sc.layers.push_back(std::move(b));
  } else {
    const auto& m = *r.roadmap;
    for (const auto& e : m.edges) {
      const auto a = at({m.coords(0, e.a), m.coords(1, e.a)}), b = at({m.coords(0, e.b), m.coords(1, e.b)});
      sc.segments.push_back({a.first, a.second, b.first, b.second});
    }
    sc.notes.push_back(std::to_string(m.vertex_count()) + " vertices, " + std::to_string(m.edges.size()) +
                       " edges (grey)" + (m.dimension > 2 ? ", projected onto x-y" : ""));
  }
  // The skeleton of D-dimensional kinds: its edges projected (points where it is 0-dimensional), numbered at its
  // first vertex.  Skeleton coordinates are cell units (grids) or the roadmap's.
  if (r.skeleton && r.kind != MapKind::Map2D) {
    std::size_t k = 0;
    for (const auto& c : r.skeleton->components) {
      auto vp = [&](int i) {
        std::vector<double> p{c.vertices(0, i), c.vertices(1, i)};
        if (r.kind == MapKind::Roadmap) return at(p);
        return std::pair<double, double>{p[0], p[1]};  // cell units already (cell i spans [i, i + 1))
      };
      if (c.vertices.cols() > 0) {
        const auto p0 = vp(0);
        sc.markers.push_back({p0.first, p0.second, k});
      }
      const std::size_t order = static_cast<std::size_t>(c.simplex_order);
      for (std::size_t s = 0; s < c.simplex_count() && sc.skeleton.size() < 200000; ++s)
        for (std::size_t a = 0; a < order; ++a)
          for (std::size_t b = a + 1; b < order; ++b) {
            const auto p = vp(c.simplex(s)[a]), q = vp(c.simplex(s)[b]);
            sc.skeleton.push_back({p.first, p.second, q.first, q.second});
          }
      ++k;
    }
  }
  for (const auto& c : r.classes) {
    io::SvgPath p;
    for (const auto& q : c.path) p.points.push_back(at(q));
    char cost[64];
    std::snprintf(cost, sizeof cost, "%.6g", c.cost);
    p.label = "class " + std::to_string(c.rank) + " · cost " + cost + " · " + sparse_text(c.signature);
    std::snprintf(cost, sizeof cost, "%.17g", c.cost);
    p.data = {{"cost", cost}, {"signature", sparse_json(c.signature).dump()}};
    p.in_region = c.in_collapse;
    sc.paths.push_back(std::move(p));
  }
  sc.start = at(r.start);
  sc.goal = at(r.goal);
  return sc;
}

// The scene of a 3-D result for MeshLab: the obstacle voxels' surface, the skeleton's loops (dark red) and each
// class's path in its picture colour; cell units, or world coordinates in mesh scenes.  X-Y-T grids put time on z.
io::Scene3D plan_scene_3d(const PlanResult& r) {
  const auto& g = *r.grid;
  if (g.dims() != 3)
    throw OptionError("--scene", "needs a 3-D grid (this one is " + std::to_string(g.dims()) +
                                     "-dimensional); --svg draws its x-y projection");
  io::Scene3D sc;
  sc.shape = g.shape;
  sc.occupied = g.occupied.to_bytes();
  if (r.kind == MapKind::MeshScene || r.kind == MapKind::OctoMap) {
    sc.origin = {r.origin[0], r.origin[1], r.origin[2]};
    sc.voxel = r.resolution;
  }
  auto world = [&](double x, double y, double z) {
    return std::array<double, 3>{sc.origin[0] + x * sc.voxel, sc.origin[1] + y * sc.voxel, sc.origin[2] + z * sc.voxel};
  };
  // Each skeleton component's edges chained into polylines (a cycle becomes one closed polyline).
  for (std::size_t k = 0; k < r.skeleton->components.size(); ++k) {
    const auto& c = r.skeleton->components[k];
    if (c.simplex_order != 2) continue;
    const std::size_t m = c.simplex_count();
    std::vector<std::vector<std::size_t>> at(static_cast<std::size_t>(c.vertices.cols()));
    for (std::size_t e = 0; e < m; ++e)
      for (int end = 0; end < 2; ++end) at[static_cast<std::size_t>(c.simplex(e)[end])].push_back(e);
    std::vector<bool> used(m, false);
    for (std::size_t e0 = 0; e0 < m; ++e0) {
      if (used[e0]) continue;
      io::ScenePolyline line{"skeleton" + std::to_string(k), {}, {170, 20, 20}, false};
      int v = c.simplex(e0)[0];
      const int first = v;
      std::size_t e = e0;
      line.points.push_back(world(c.vertices(0, v), c.vertices(1, v), c.vertices(2, v)));
      while (true) {
        used[e] = true;
        v = c.simplex(e)[0] == v ? c.simplex(e)[1] : c.simplex(e)[0];
        if (v == first) {
          line.closed = true;
          break;
        }
        line.points.push_back(world(c.vertices(0, v), c.vertices(1, v), c.vertices(2, v)));
        std::size_t next = m;
        for (std::size_t f : at[static_cast<std::size_t>(v)])
          if (!used[f]) {
            next = f;
            break;
          }
        if (next == m) break;
        e = next;
      }
      sc.lines.push_back(std::move(line));
    }
  }
  for (const auto& c : r.classes) {
    io::ScenePolyline line{"class" + std::to_string(c.rank), {}, io::class_rgb(c.rank), false};
    for (const auto& p : c.path) line.points.push_back(world(p[0] + 0.5, p[1] + 0.5, p[2] + 0.5));
    sc.lines.push_back(std::move(line));
  }
  return sc;
}

}  // namespace

void write_plan_outputs(const PlanRequest& request, const PlanResult& result) {
  io::OutputSet out;
  // Strings that are not UTF-8 (a file name, say) are written with replacement characters rather than refused.
  out.add(request.json_out.empty() ? "-" : request.json_out,
          plan_json(result).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  if (result.batch && request.batch) {
    const ScenarioBatchResult& b = *result.batch;
    if (!request.batch->csv_out.empty()) out.add(request.batch->csv_out, scenario_csv(b));
    if (!request.batch->plot_out.empty()) {
      io::PlotPanel time{"Search time per scenario (the lifted A*, after the heuristic)", "milliseconds", true, {}};
      io::PlotPanel expansions{"Expanded states per scenario", "expansions", true, {}};
      for (const auto& sum : b.summary) {
        io::PlotSeries ts{"k = " + std::to_string(sum.k), {}}, es{ts.label, {}};
        for (const auto& w : b.rows)
          if (w.k == sum.k && w.blocked.empty()) {
            ts.points.emplace_back(w.bucket, 1e3 * w.seconds);
            es.points.emplace_back(w.bucket, static_cast<double>(w.expanded));
          }
        time.series.push_back(std::move(ts));
        expansions.series.push_back(std::move(es));
      }
      std::string name = result.map;
      if (const auto slash = name.find_last_of('/'); slash != std::string::npos) name = name.substr(slash + 1);
      out.add(request.batch->plot_out,
              io::plot_svg(name + ": " + std::to_string(b.rows.size() / std::max<std::size_t>(1, b.summary.size())) +
                               " scenarios of " + b.file.substr(b.file.find_last_of('/') + 1),
                           "scenario bucket (optimal length / 4)", {time, expansions}));
    }
  }
  if (!request.svg_out.empty()) out.add(request.svg_out, io::scene_svg(plan_scene(result), request.svg_options));
  if (!request.scene_out.empty())
    out.add(request.scene_out, io::scene_text(plan_scene_3d(result), io::has_extension(request.scene_out, ".obj")));
  if (!request.polylines_out.empty()) {
    const bool obj = io::has_extension(request.polylines_out, ".obj");
    std::vector<io::Polyline> lines;
    // World coordinates where the map has them (ROS maps, mesh scenes), else cell centres.
    for (const auto& c : result.classes)
      lines.push_back({"class" + std::to_string(c.rank), c.path_world.empty() ? c.points : c.path_world, false});
    out.add(request.polylines_out, io::polylines_text(lines, obj));
  }
  out.commit();
}

}  // namespace hsig::tasks
