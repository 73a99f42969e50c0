#include "hsig/tasks/plan.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hsig/io/chain_files.hpp"
#include "hsig/io/grid_json.hpp"
#include "hsig/io/map2d.hpp"
#include "hsig/io/output_set.hpp"
#include "hsig/io/polylines.hpp"
#include "hsig/io/roadmap_graph.hpp"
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
  refuse(r.connectivity && !(kind == MapKind::Map2D || kind == MapKind::GridND || kind == MapKind::MeshScene),
         "--connectivity",
         kind == MapKind::TimeGrid ? "time grids move to every Chebyshev neighbour and may wait"
                                   : "a roadmap's edges are its moves");
  refuse(r.signatures && kind == MapKind::Map2D && *r.signatures != search::EdgeSignatureKind::Exact, "--signatures",
         "2-D maps use exact column-ray labels; give the map as a grid JSON with a point skeleton for phi labels");
  refuse(r.threads && kind == MapKind::Map2D, "--threads", "2-D maps label their moves in constant time, unthreaded");
  refuse(r.min_obstacle_cells.has_value() && kind != MapKind::Map2D, "--min-obstacle-cells",
         "it sorts the speckle of 2-D maps out of the skeleton");
  refuse(r.time_cost.has_value() && kind != MapKind::TimeGrid, "--time-cost", "only time grids have time steps");
  refuse(r.max_skeleton_cells.has_value() && (kind == MapKind::Map2D || kind == MapKind::Roadmap),
         "--max-skeleton-cells", "2-D maps and roadmaps build no cubical complex");
  refuse(!r.target_path.empty() && kind == MapKind::TimeGrid, "--target-path",
         "a time-grid path's class depends on its arrival time; give the class by --target");
  refuse(r.workspace.has_value() && kind != MapKind::MeshScene, "--workspace", "it is the box of --obstacles");
  refuse(r.resolution.has_value() && kind != MapKind::MeshScene, "--resolution",
         "it is the voxel size of --obstacles (maps have their own cells)");
  refuse(!r.target_path.empty() && kind == MapKind::MeshScene, "--target-path",
         "paths in world coordinates are not cells; give the class by --target");
  refuse(!r.skeleton.empty() && kind == MapKind::MeshScene, "--skeleton", "the skeleton is extracted from the meshes");
  refuse(!r.collapse.empty() && (kind == MapKind::TimeGrid || kind == MapKind::MeshScene), "--collapse",
         "collapsed regions are searched on 2-D maps, grid JSON and roadmaps");
  if (r.collapse.empty()) {
    if (r.collapse_cost) throw OptionError("--collapse-cost", "needs --collapse (the region whose edges it prices)");
    if (r.connected) throw OptionError("--connected", "needs --collapse (the region the paths end in)");
  } else if (r.heuristic != Heuristic::Exact) {
    throw OptionError("--heuristic",
                      "with --collapse only 'exact' (the geometric bounds overestimate once the "
                      "region's edges cost less than their length)");
  }
  refuse(!r.svg_out.empty() && kind != MapKind::Map2D, "--svg",
         "pictures are drawn for 2-D maps; write --polylines for 3-D viewers");
}

// Output paths checked before any work: a bad one must not cost a whole search.
void check_outputs(const PlanRequest& r) {
  if (!r.polylines_out.empty() && !io::has_extension(r.polylines_out, ".obj") &&
      !io::has_extension(r.polylines_out, ".ply"))
    throw OptionError("--polylines", "the file must end in .obj or .ply");
  io::OutputSet probe;  // refuses directories and a path given twice
  if (!r.json_out.empty()) probe.add(r.json_out, "");
  if (!r.svg_out.empty()) probe.add(r.svg_out, "");
  if (!r.polylines_out.empty()) probe.add(r.polylines_out, "");
}

void check_numbers(const PlanRequest& r) {
  if (r.classes < 1) throw OptionError("--classes", "must be at least 1");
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
    o.checks = bounded_checks(r.max_skeleton_cells.value_or(kDefaultMaxSkeletonCells), r.progress);
    auto g = naming_file(r.map, [&] { return topology::grid_skeleton(grid, o); });
    sk = std::move(g.skeleton);
    report = std::move(g.report);
    out.skeleton_source = "extracted";
  } else {
    sk = read_skeleton_file(r, D, what);
    if (r.progress) r.progress("checking the skeleton " + r.skeleton);
    report = naming_file(r.map, [&] {
      return topology::check_grid_skeleton(
          grid, sk, bounded_checks(r.max_skeleton_cells.value_or(kDefaultMaxSkeletonCells), r.progress));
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
  int n = 0;
  const auto label = topology::label_obstacles(grid, &n);
  std::vector<int> used(n, -1);
  topology::SkeletonCheck inside{"inside", true, false, ""}, distinct{"one-per-obstacle", true, false, ""};
  for (std::size_t k = 0; k < points.size(); ++k) {
    const int l = label[static_cast<std::size_t>(points[k].second) * grid.width + points[k].first];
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

std::pair<int, int> map_cell(const PointSpec& p, const kernel::GridMap2D& m, const std::string& option) {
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
  if (m.grid.at(x, y))
    throw OptionError(
        option, "cell (" + std::to_string(x) + ", " + std::to_string(y) + ") is inside an obstacle of " + m.source);
  return {x, y};
}

search::BaseGraphOptions base_options(const PlanRequest& r) {
  search::BaseGraphOptions o;
  o.exact_heuristic = r.heuristic == Heuristic::Exact;
  o.signatures = r.signatures.value_or(search::EdgeSignatureKind::Exact);
  o.precompute_threads = r.threads.value_or(0);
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
        auto raw = search::path_signature(sp.base(), target_path);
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
                  const search::SearchResult<std::uint32_t>& sr,
                  const std::function<std::vector<double>(std::uint32_t)>& where) {
  for (std::size_t i = 0; i < out.classes.size(); ++i) {
    PlanClass& pc = out.classes[i];
    const auto split = search::split_collapsed(sr.classes[i].signature);
    pc.signature = split.signature;
    pc.collapse_component = split.component;
    pc.raw_signature = search::path_signature(space.base(), sr.classes[i].path);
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

PlanResult plan_2d(const PlanRequest& r) {
  const bool demo = r.map.empty();
  auto map = std::make_shared<kernel::GridMap2D>(demo ? demo_map() : io::read_map_any(r.map));
  const auto grid = std::shared_ptr<const kernel::Grid2D>(map, &map->grid);
  if (!demo && (!r.start || !r.goal)) throw OptionError(r.start ? "--goal" : "--start", "is required with --map");
  const auto start = map_cell(r.start ? *r.start : PointSpec{{10, 100}, {}}, *map, "--start");
  const auto goal = map_cell(r.goal ? *r.goal : PointSpec{{190, 100}, {}}, *map, "--goal");
  const int connectivity = r.connectivity.value_or(8);
  if (connectivity != 4 && connectivity != 8) throw OptionError("--connectivity", "must be 4 or 8 on 2-D maps");
  const topology::Obstacles2D obstacles = topology::obstacles_2d(map->grid, r.min_obstacle_cells.value_or(0));
  kernel::Chain skeleton;
  PlanResult out;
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
  std::vector<std::pair<int, int>> points;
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
  auto base = std::make_shared<search::GridSpace2D>(grid, points, connectivity == 8, map->resolution);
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
    auto ss = collapsed_search<search::GridSpace2D>(
        r, [&](int) { return base; }, co, vs, vg, query, path, "map");
    sr = std::move(ss.result);
    collapsed = std::move(ss.space);
  } else {
    if (r.heuristic == Heuristic::Exact) space.use_exact_heuristic(vg);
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

  out.kind = MapKind::Map2D;
  out.map = map->source;
  out.shape = {map->grid.width, map->grid.height};
  out.resolution = map->resolution;
  out.connectivity = connectivity;
  out.start = {double(start.first), double(start.second)};
  out.goal = {double(goal.first), double(goal.second)};
  out.obstacles = points.size();
  for (const auto& [x, y] : points) out.obstacle_points.push_back({double(x), double(y)});
  out.map2d = map;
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
    add_collapse(out, r, *collapsed, sr, [&](std::uint32_t v) {
      return std::vector<double>{double(space.x_of(v)), double(space.y_of(v))};
    });
    out.collapse->cells = collapsed->options().in_region;
  }
  copy_stats(out, sr);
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

PlanResult plan_nd(const PlanRequest& r) {
  auto grid = std::make_shared<const kernel::GridND>(io::read_grid_json(r.map));
  const int D = grid->dims();
  PlanResult out;
  const kernel::Chain skeleton = grid_skeleton_for(r, *grid, "grid", out);
  int full = 1;
  for (int d = 0; d < D; ++d) full *= 3;
  --full;
  if (r.connectivity && *r.connectivity != 2 * D && *r.connectivity != full)
    throw OptionError("--connectivity", "must be " + std::to_string(2 * D) + " or " + std::to_string(full) +
                                            " on this " + std::to_string(D) + "-dimensional grid JSON");
  const bool chebyshev = !r.connectivity || *r.connectivity == full;
  if (!r.start || !r.goal) throw OptionError(r.start ? "--goal" : "--start", "is required with --map");
  const auto start = integer_cell(*r.start, D, "--start", r.map), goal = integer_cell(*r.goal, D, "--goal", r.map);
  if (!grid->free(start)) throw OptionError("--start", "is outside the grid or inside an obstacle of " + r.map);
  if (!grid->free(goal)) throw OptionError("--goal", "is outside the grid or inside an obstacle of " + r.map);
  std::vector<std::uint32_t> target_path;
  for (const auto& c : r.target_path) {
    std::vector<int> cell(c.begin(), c.end());
    if (!grid->inside(cell)) throw OptionError("--target-path", "a cell is outside the grid");
    target_path.push_back(grid->index(cell));
  }
  if (!r.target_path.empty() &&
      (target_path.size() < 2 || target_path.front() != grid->index(start) || target_path.back() != grid->index(goal)))
    throw OptionError("--target-path", "must run from --start to --goal");
  out.kind = MapKind::GridND;
  out.map = r.map;
  out.shape = grid->shape;
  out.dimension = D;
  out.connectivity = chebyshev ? full : 2 * D;
  out.start.assign(start.begin(), start.end());
  out.goal.assign(goal.begin(), goal.end());
  out.obstacles = skeleton.components.size();
  if (!r.collapse.empty()) {
    const kernel::GridND mask = io::read_grid_json(r.collapse);
    if (mask.shape != grid->shape)
      throw InputError(r.collapse + ": the mask's shape differs from the shape of " + r.map);
    const auto co = collapse_options(
        r, mask.occupied, [&](std::size_t v) { return grid->occupied[v] == 0; },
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
    add_collapse(out, r, *cs.space, cs.result, [&](std::uint32_t v) {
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
        q.target.push_back(search::path_signature(s, target_path));
      } catch (const std::invalid_argument& e) {
        throw OptionError("--target-path", std::string(e.what()) + " (not a legal move on the grid)");
      }
    };
  const auto ss =
      search::lifted_astar_grid(grid, skeleton, chebyshev, 1.0, start, goal, make_query(r, skeleton.components.size()),
                                r.bounds, base_options(r), progress_visitor(r), prepare);
  grid_classes(out, ss.result, *ss.space, skeleton, r.phi);
  copy_stats(out, ss.result);
  return out;
}

PlanResult plan_time(const PlanRequest& r) {
  auto grid = std::make_shared<const kernel::GridND>(io::read_moving_obstacles_json(r.map));
  const int D = grid->dims();
  PlanResult out;
  const kernel::Chain skeleton = grid_skeleton_for(r, *grid, "space-time grid", out);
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
  out.kind = MapKind::TimeGrid;
  out.map = r.map;
  out.shape = grid->shape;
  out.dimension = D;
  out.time_cost = time_cost;
  out.start.assign(start.begin(), start.end());
  out.goal.assign(goal.begin(), goal.end());
  out.obstacles = skeleton.components.size();
  grid_classes(out, ss.result, *ss.space, skeleton, r.phi);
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
        q.target.push_back(search::path_signature(sp, target_path));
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
    collapsed = std::move(cs.space);
  } else {
    ss = search::lifted_astar_roadmap(map, skeleton, s, g, make_query(r, skeleton.components.size()), r.bounds,
                                      base_options(r), progress_visitor(r), prepare);
  }
  PlanResult out;
  out.kind = MapKind::Roadmap;
  out.map = r.map;
  out.dimension = map->dimension;
  out.start_vertex = s;
  out.goal_vertex = g;
  out.start = std::vector<double>(map->coords.col(s).data(), map->coords.col(s).data() + map->dimension);
  out.goal = std::vector<double>(map->coords.col(g).data(), map->coords.col(g).data() + map->dimension);
  out.roadmap_vertices = map->vertex_count();
  out.roadmap_edges = map->edges.size();
  out.obstacles = skeleton.components.size();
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
  if (collapsed)
    add_collapse(out, r, *collapsed, ss.result, [&](std::uint32_t v) {
      return std::vector<double>(map->coords.col(v).data(), map->coords.col(v).data() + map->dimension);
    });
  copy_stats(out, ss.result);
  return out;
}

// Mesh obstacles voxelized over a workspace box: a 3-D grid search in world coordinates.
PlanResult plan_meshes(const PlanRequest& r) {
  if (!r.workspace) throw OptionError("--workspace", "is required with --obstacles (xmin,ymin,zmin,xmax,ymax,zmax)");
  const double res = r.resolution.value_or(r.workspace->sizes().maxCoeff() / 64);
  const MeshScene scene = mesh_scene(r.obstacles, *r.workspace, res, "auto", r.progress,
                                     r.max_skeleton_cells.value_or(kDefaultMaxSkeletonCells));
  auto grid = std::make_shared<const kernel::GridND>(scene.grid);
  PlanResult out;
  out.skeleton_source = scene.source == "meshes" ? "extracted from the meshes" : "extracted from the voxels";
  out.skeleton_checks = scene.checks;
  const std::string what = "the workspace";
  auto cell_of = [&](const std::optional<PointSpec>& p, const std::string& option) {
    if (!p) throw OptionError(option, "is required with --obstacles");
    if (p->vertex || p->coords.size() != 3) throw OptionError(option, "needs x,y,z in world coordinates");
    std::vector<int> c(3);
    for (int d = 0; d < 3; ++d) {
      const double x = (p->coords[d] - scene.origin(d)) / scene.resolution;
      if (!(x >= 0) || x >= grid->shape[d]) throw OptionError(option, "lies outside " + what);
      c[d] = static_cast<int>(std::floor(x));
    }
    if (!grid->free(c)) throw OptionError(option, "lies in a voxel that meets an obstacle");
    return c;
  };
  const auto start = cell_of(r.start, "--start"), goal = cell_of(r.goal, "--goal");
  const int full = 26;
  if (r.connectivity && *r.connectivity != 6 && *r.connectivity != full)
    throw OptionError("--connectivity", "must be 6 or 26 in a mesh scene");
  const bool chebyshev = !r.connectivity || *r.connectivity == full;
  const auto ss = search::lifted_astar_grid(grid, scene.skeleton, chebyshev, scene.resolution, start, goal,
                                            make_query(r, scene.skeleton.components.size()), r.bounds, base_options(r),
                                            progress_visitor(r));
  out.kind = MapKind::MeshScene;
  out.map = "";
  for (const auto& f : r.obstacles) out.map += (out.map.empty() ? "" : " ") + f;
  out.shape = grid->shape;
  out.dimension = 3;
  out.resolution = scene.resolution;
  out.origin = {scene.origin.x(), scene.origin.y(), scene.origin.z()};
  out.connectivity = chebyshev ? full : 6;
  out.start.assign(start.begin(), start.end());
  out.goal.assign(goal.begin(), goal.end());
  out.obstacles = scene.skeleton.components.size();
  grid_classes(out, ss.result, *ss.space, scene.skeleton, r.phi);
  for (auto& c : out.classes)
    for (const auto& cell : c.path) {
      std::vector<double> w(3);
      for (int d = 0; d < 3; ++d) w[d] = scene.origin(d) + (cell[d] + 0.5) * scene.resolution;
      c.path_world.push_back(w);
    }
  copy_stats(out, ss.result);
  return out;
}

std::string heuristic_name(Heuristic h, MapKind kind) {
  if (h == Heuristic::Exact) return "exact";
  return kind == MapKind::Map2D ? "octile" : "euclidean";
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
    case MapKind::Map2D: out = plan_2d(r); break;
    case MapKind::GridND: out = plan_nd(r); break;
    case MapKind::TimeGrid: out = plan_time(r); break;
    case MapKind::Roadmap: out = plan_roadmap(r); break;
    case MapKind::MeshScene: out = plan_meshes(r); break;
  }
  out.heuristic = heuristic_name(r.heuristic, kind);
  out.signatures = search::to_string(r.signatures.value_or(search::EdgeSignatureKind::Exact));
  return out;
}

json plan_json(const PlanResult& r) {
  json j;
  j["map"] = r.map;
  j["kind"] = io::to_string(r.kind);
  j["dimension"] = r.dimension;
  j["heuristic"] = r.heuristic;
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
    if (!c.phi.empty()) jc["phi"] = c.phi;
    if (c.collapse_component) {
      jc["collapse_component"] = *c.collapse_component;
      jc["raw_signature"] = search::to_dense(c.raw_signature, r.obstacles);
      jc["raw_signature_sparse"] = sparse_json(c.raw_signature);
    }
    classes.push_back(jc);
  }
  j["classes"] = classes;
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

void write_plan_outputs(const PlanRequest& request, const PlanResult& result) {
  io::OutputSet out;
  // Strings that are not UTF-8 (a file name, say) are written with replacement characters rather than refused.
  out.add(request.json_out.empty() ? "-" : request.json_out,
          plan_json(result).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  if (!request.svg_out.empty()) {
    if (!result.map2d) throw OptionError("--svg", "pictures are drawn for 2-D maps only");
    std::vector<io::SvgPath> paths;
    for (const auto& c : result.classes) {
      io::SvgPath p;
      for (const auto& cell : c.path) p.cells.emplace_back(static_cast<int>(cell[0]), static_cast<int>(cell[1]));
      p.label = "class " + std::to_string(c.rank) + ", cost " + std::to_string(c.cost);
      p.in_region = c.in_collapse;
      paths.push_back(std::move(p));
    }
    std::vector<std::pair<int, int>> pts;
    for (const auto& p : result.obstacle_points) pts.emplace_back(static_cast<int>(p[0]), static_cast<int>(p[1]));
    out.add(request.svg_out,
            io::grid_paths_svg(result.map2d->grid, pts, paths,
                               {static_cast<int>(result.start[0]), static_cast<int>(result.start[1])},
                               {static_cast<int>(result.goal[0]), static_cast<int>(result.goal[1])},
                               result.collapse ? result.collapse->cells : std::vector<std::uint8_t>{}));
  }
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
