// The plan task's parts (internal to tools/tasks/src/plan/): what the routes share — option checks, queries,
// skeleton files, heuristics, collapsed regions and result copying — declared once, and the templates the
// routes instantiate.  Each route file defines its map kind's search; json.cpp and pictures.cpp turn a result
// into outputs; plan.cpp dispatches.
#pragma once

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

namespace hsig::tasks::plan_detail {

using io::MapKind;
using kernel::InputError;
using nlohmann::json;

// Grids above this many cells get the octile heuristic instead of the exact cost-to-go when the exact one is asked
// for: its backward Dijkstra costs 0.2-0.3 us a cell on 3-D grids with its distances fetched ahead (3.5-4.9 s on
// 256^3 = 2^24 cells in hsig_grid_bench CostToGo3D and Prepare3D) and 8 bytes a cell, so 512^3
// would take half a minute and 1 GB before the search starts; on the scenes of hsig_grid_bench the octile distance
// leads the search through as few states (9.36 M against 9.35 M on 256^3).
constexpr int kMaxExactHeuristicCellsLog2 = 24;

constexpr std::size_t kMaxExactHeuristicCells = std::size_t{1} << kMaxExactHeuristicCellsLog2;

// A 2-D map made ready for searches: read, --unknown and --inflate applied, its skeleton points (extracted or the
// user's, checked) and the lifted space over them; `out` receives the map's part of the result.
struct Map2DSetup {
  std::shared_ptr<kernel::GridMap2D> map;
  std::vector<std::pair<int, int>> points;
  std::shared_ptr<search::GridSpace2D> space;
};

// Options that apply to only some map kinds: refused, naming the option and the kind, everywhere else.
void refuse_inapplicable(const PlanRequest& r, MapKind kind);

// Output paths checked before any work: a bad one must not cost a whole search.
void check_outputs(const PlanRequest& r);

void check_numbers(const PlanRequest& r);

std::string option_map_name(const PlanRequest& r);

// The visitor that reports progress lines.
search::FunctionVisitor progress_visitor(const PlanRequest& r);

search::ClassQuery make_query(const PlanRequest& r, std::size_t obstacles);

// Real-valued phi of a path (an open 1-chain) against each skeleton component, by the kernel's closed forms or
// quadrature: the paper's signature, next to the exact class labels.
std::vector<double> path_phi(const std::vector<std::vector<double>>& points, const kernel::Chain& skeleton);

void copy_stats(PlanResult& out, const search::SearchResult<std::uint32_t>& r);

// The skeleton chain file of a D-dimensional map: (D-2)-cycles in R^D (cell units).
kernel::Chain read_skeleton_file(const PlanRequest& r, int D, const std::string& what);

// The skeleton of a grid-like map: the user's file, checked against the grid, or extracted from it (cubical
// generators of H_{D-2}(obstacles + shell)) and checked too.  A failed check is a kernel::CheckFailed (exit 3)
// before any search.
kernel::Chain grid_skeleton_for(const PlanRequest& r, const kernel::GridND& grid, const std::string& what,
                                PlanResult& out);

std::vector<int> integer_cell(const PointSpec& p, std::size_t dims, const std::string& option, const std::string& map);

// The options of a grid search, the heuristic chosen by the grid's size (the reason recorded in `out`).

search::BaseGraphOptions base_options(const PlanRequest& r);

// The search's tables of one entry per vertex, allocated before its first state: the heads of the state chains
// (4 bytes a vertex) and, with the exact heuristic, the cost-to-go (8 bytes).  Checked against --max-memory first,
// so that a map whose tables alone would not fit is refused naming it and the bound, before they are allocated.
void check_vertex_tables(const PlanRequest& r, std::size_t vertices, bool exact_heuristic);

// True when the exact heuristic is asked for and the map is small enough for it (else the note says why not); the
// search's per-cell tables for that choice are checked against --max-memory (check_vertex_tables).
bool exact_heuristic_for(const PlanRequest& r, std::size_t cells, PlanResult& out);

search::BaseGraphOptions grid_options(const PlanRequest& r, std::size_t cells, PlanResult& out);

// A class the search found, as the result holds it: its rank, cost and signature (each route adds its path).
PlanClass plan_class(const search::ClassPath<std::uint32_t>& c);


// The region L as search options; the cells of L that are not free are refused, naming the first few.
search::CollapseOptions collapse_options(const PlanRequest& r, std::vector<std::uint8_t> in,
                                         const std::function<bool(std::size_t)>& free,
                                         const std::function<std::string(std::size_t)>& name);

// Start and goal against L: the goal must lie in it; with --connected the start outside it.
void check_collapse_ends(const PlanRequest& r, const search::CollapseOptions& o, std::uint32_t start,
                         std::uint32_t goal);

// The query with every given class tagged with the goal's component (component 0): a class of a collapsed space
// names the component of L its paths end in.
search::ClassQuery tagged_query(search::ClassQuery q);

// --classify-path on a grid of `shape` (2-D maps: width, height; time grids: time last): the user's cells, each
// inside, as the path and as cell centres, classified with no search (verify.hpp).
void classify_cells(PlanResult& out, const PlanRequest& r, const std::vector<int>& shape, double unit);

std::string heuristic_name(Heuristic h, MapKind kind);

json sparse_json(const search::SparseSignature& s);


// The checks of a user's 2-D skeleton of points: each lies in an interior obstacle (inside), no two in the same one,
// and every interior obstacle (of at least --min-obstacle-cells cells) has one (rank): then the winding numbers
// around the points are a complete invariant.  A failure is a kernel::CheckFailed (exit 3).
std::vector<topology::SkeletonCheck> check_points_2d(const PlanRequest& r, const topology::ObstacleRuns& runs,
                                                     const kernel::Chain& skeleton,
                                                     const std::vector<std::pair<int, int>>& points,
                                                     const topology::Obstacles2D& obstacles);

// `inflated` (empty, or per cell): the cells --inflate closed, for the message.
std::pair<int, int> map_cell(const PointSpec& p, const kernel::GridMap2D& m, const std::string& option,
                             const std::vector<std::uint8_t>& inflated);

// --unknown and --inflate on a 2-D map, before anything else sees its cells: the unknown cells block or not, and the
// occupied ones (not the unknown ones) grow by the radius.
void apply_map_options(const PlanRequest& r, kernel::GridMap2D& map, PlanResult& out);

Map2DSetup setup_2d(const PlanRequest& r, PlanResult& out);

PlanResult plan_2d(const PlanRequest& r);


// Nearest-rank percentiles p50, p90, p99 and the maximum.
std::vector<double> percentiles(std::vector<double> v);

// Why a batch's first costs may differ from the .scen optima (empty: they must be equal).  The .scen optimum is
// the octile length with diagonal moves only where both side cells are free — hsig's box rule on 8-connected maps.
std::string rule_difference(const PlanRequest& r, const PlanResult& out);

PlanResult plan_2d_batch(const PlanRequest& r);

// What a grid-like result says of its map, whatever runs on it (a search, or --classify-path).
void describe_grid(PlanResult& out, MapKind kind, const PlanRequest& r, std::shared_ptr<const kernel::GridND> grid,
                   const kernel::Chain& skeleton);

PlanResult plan_nd(const PlanRequest& r);

PlanResult plan_time(const PlanRequest& r);

std::uint32_t roadmap_vertex(const PointSpec& p, const kernel::Roadmap& m, const std::string& option,
                             const std::string& path);

PlanResult plan_roadmap(const PlanRequest& r);

// A 3-D grid in world coordinates (mesh scenes, OctoMaps): start and goal in world units, 6- or 26-connected, each
// class also as `path_world`.  `why_blocked(cell)` explains a start or goal cell that is not free.
PlanResult world_grid_search(const PlanRequest& r, std::shared_ptr<const kernel::GridND> grid,
                             const kernel::Chain& skeleton, const std::array<double, 3>& origin, double resolution,
                             MapKind kind, PlanResult out, const std::function<std::string(std::size_t)>& why_blocked);

// Mesh obstacles voxelized over a workspace box.
PlanResult plan_meshes(const PlanRequest& r);

// An OctoMap: its grid at the tree's resolution (or --resolution), unknown cells by --unknown, --inflate in metres,
// the skeleton extracted and checked as on grid JSON.
PlanResult plan_octomap(const PlanRequest& r);

// The `inflate` object of both results, with --inflate.
void add_inflate_json(json& j, const PlanResult& r);

json verification_json(const ClassVerification& v);

json batch_json(const PlanResult& r);

// How class `c` differs from class 1, in words, per obstacle whose entry differs by d = c - first.  The difference
// is the winding (2-D) or linking number of the loop "class c, then class 1 backwards" with that obstacle; d > 0 is
// a counter-clockwise turn in the coordinates (x, y).  Maps and grids are drawn with y down (row 0 at the top), so
// there d = +1 is one clockwise turn as drawn; roadmaps are drawn with y up.  For simple paths a clockwise loop
// means class c has the obstacle on its right where class 1 has it on its left.
json relative_to_first(const search::SparseSignature& c, const search::SparseSignature& first, std::size_t obstacles,
                       bool planar, bool y_down);

std::string sparse_text(const search::SparseSignature& sig);

// The picture of a result: cells (or a roadmap's edges) in picture units, the skeleton, numbered obstacles and the
// classes' paths.  2-D maps as they are; D-dimensional grids, time grids and mesh scenes projected onto their first
// two axes; roadmaps by their first two coordinates, scaled into an 800-unit box with y up.
io::SvgScene plan_scene(const PlanResult& r);

// The scene of a 3-D result for MeshLab: the obstacle voxels' surface, the skeleton's loops (dark red) and each
// class's path in its picture colour; cell units, or world coordinates in mesh scenes.  X-Y-T grids put time on z.
io::Scene3D plan_scene_3d(const PlanResult& r);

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

// --target-path as a query preparation (search::QueryPreparation): the class of `path` in the frame of the
// attempt the search runs, made by `signature` from the space; a path that is not a chain of moves is refused,
// naming the option and `not_a_move` ("not a legal move on the grid").
template <class Space, class Signature>
search::QueryPreparation<Space> target_path_preparation(const std::vector<std::uint32_t>& path,
                                                        std::string not_a_move, Signature signature) {
  if (path.empty()) return {};
  return [&path, not_a_move, signature](const Space& sp, search::ClassQuery& q) {
    try {
      q.target.push_back(signature(sp, path, q.start_signature));
    } catch (const std::invalid_argument& e) {
      throw OptionError("--target-path", std::string(e.what()) + " (" + not_a_move + ")");
    }
  };
}

// The class of a path on a space's own moves.
template <class Space>
search::QueryPreparation<Space> target_path_preparation(const std::vector<std::uint32_t>& path,
                                                        const std::string& not_a_move) {
  return target_path_preparation<Space>(path, not_a_move,
                                        [](const Space& sp, const std::vector<std::uint32_t>& p,
                                           const search::SparseSignature& start) {
                                          return search::path_signature(sp, p, start);
                                        });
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
  // The path's base signature, tagged with the goal's component.
  const auto prepare = target_path_preparation<Space>(
      target_path, "not a move of the " + what,
      [](const Space& sp, const std::vector<std::uint32_t>& p, const search::SparseSignature& start) {
        auto raw = search::path_signature(sp.base(), p, start);
        raw.emplace_back(search::kComponentTag, 1);
        return raw;
      });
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


// Classes of a grid-like space: cells as paths, cell centres as points.
template <class Space>
void grid_classes(PlanResult& out, const search::SearchResult<std::uint32_t>& sr, const Space& space,
                  const kernel::Chain& skeleton, bool phi) {
  for (const auto& c : sr.classes) {
    PlanClass pc = plan_class(c);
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

}  // namespace hsig::tasks::plan_detail
