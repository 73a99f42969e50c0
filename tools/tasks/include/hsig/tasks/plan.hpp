// The plan task: least-cost paths in the k best homology classes (or given ones, or avoiding some) on any map kind
// hsig reads — a problem in (PlanRequest), a result with its status out (PlanResult), in the spirit of OMPL's
// SimpleSetup.  The command line, the examples and the tests all call plan().
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hsig/io/file_kind.hpp"
#include "hsig/io/svg.hpp"
#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/grid.hpp"
#include "hsig/kernel/path_frame.hpp"
#include "hsig/kernel/roadmap.hpp"
#include "hsig/search/edge_increments.hpp"
#include "hsig/search/problem.hpp"
#include "hsig/tasks/parse.hpp"
#include "hsig/topology/skeleton_checks.hpp"

namespace hsig::tasks {

/// What the unknown cells of a map (ROS map_server's unknown value) are for the search.
enum class UnknownCells { Occupied, Free };

/// How the search is guided: the base graph's exact cost-to-go (one backward Dijkstra) or the geometric bound
/// (octile or Manhattan on 2-D maps, Euclidean elsewhere).
enum class Heuristic { Exact, Geometric };

/// A batch of MovingAI scenarios (`.scen`) on one 2-D map: every selected scenario is planned for each k asked.
struct ScenarioBatchRequest {
  std::string file;                               ///< the .scen file
  std::size_t from = 0;                           ///< first scenario (0-based)
  std::size_t to = static_cast<std::size_t>(-1);  ///< one past the last (clamped to the file)
  std::size_t step = 1;                           ///< every step-th from `from`
  std::vector<std::size_t> classes;               ///< each k to run (empty: PlanRequest::classes)
  std::string csv_out;                            ///< one CSV row per scenario and k
  std::string plot_out;                           ///< SVG: time and expansions against bucket
};

/// A planning problem.  Fields left empty take their default; an option set for a map kind it does not apply to is
/// refused (OptionError), never ignored.  The option names in messages are the command line's.
struct PlanRequest {
  std::string map;                               ///< path; empty: the embedded 200 x 200 demo map
  std::vector<std::string> obstacles;            ///< mesh files (instead of --map): voxelized over `workspace`
  std::optional<Eigen::AlignedBox3d> workspace;  ///< with obstacles: the planning box (world units)
  std::optional<double> resolution;  ///< with obstacles: the voxel side (default: the box's longest side / 64)
  std::optional<PointSpec> start;    ///< cells (x, y[, ...]); metres on ROS maps; coordinates or a vertex on roadmaps
  std::optional<PointSpec> goal;     ///< as start; on time grids a spatial cell reached at any step
  std::string skeleton;              ///< chain file (checked against the map); empty: extracted from the map
  std::optional<std::size_t> min_obstacle_cells;  ///< 2-D maps: smaller components block but carry no class
  /// 2-D maps and grid JSON: obstacles grown by a disc (ball) of this radius, as nav2's inflation does for a robot's
  /// radius — metres on ROS maps, cells elsewhere.  A free cell's centre is then farther than the radius from every
  /// occupied cell's centre.  Unknown cells are not grown.
  std::optional<double> inflate;
  std::optional<UnknownCells> unknown;            ///< ROS maps: unknown cells block (Occupied, the default) or are free
  std::optional<std::size_t> max_skeleton_cells;  ///< grids, time grids, meshes: bound on the skeleton's complexes
  /// The collapsed region L (paper section 7): a mask of the map's size (2-D maps: an image or map file, cells the
  /// map reader calls occupied are in L; grid JSON: a grid JSON of the same shape); roadmaps: "collapse", the
  /// vertex key (1 = in L).  Empty: no collapse.
  std::string collapse;
  std::optional<double> collapse_cost;  ///< with collapse: the cost of an edge with both ends in L (default 0)
  bool connected = false;   ///< with collapse: the two-phase search that keeps each path's part outside L connected
  std::size_t classes = 1;  ///< k
  std::optional<int> connectivity;         ///< 2-D: 4 or 8; D-dimensional grids: 2D or 3^D - 1 (default: the latter)
  Heuristic heuristic = Heuristic::Exact;  ///< what guides the search
  std::optional<search::EdgeSignatureKind> signatures;  ///< grid JSON, time grids, roadmaps (default exact)
  std::optional<int> threads;         ///< grid JSON, time grids, roadmaps: label edges up front on this many
  std::vector<SignatureSpec> target;  ///< only these classes
  std::vector<SignatureSpec> block;   ///< never these classes
  std::vector<std::vector<long long>> target_path;  ///< only the class of this path (cells; roadmaps: vertex ids)
  bool phi = false;                                 ///< also the real-valued phi of each class path
  /// Re-check every returned class from its path's geometry alone (verify.hpp); false skips it (--no-verify), and
  /// the result says so.
  bool verify = true;
  /// --classify-path: no search; the class of this path (cells; roadmaps: vertex ids; mesh scenes and OctoMaps:
  /// world points), by the re-check's evaluator in the frame of the path's ends.
  std::vector<std::vector<double>> classify_path;
  double weight = 1.0;                              ///< heuristic weight (weighted A*), >= 1
  std::optional<double> time_cost;                  ///< time grids: cost added to every step (default 0.1)
  search::SearchBounds bounds;                      ///< expansions, states, memory, cost, time
  std::string json_out;                             ///< the JSON result (empty or "-": standard output)
  std::string svg_out;                              ///< an SVG picture (other than 2-D maps: the x-y projection)
  io::SvgOptions svg_options;                       ///< --crop, --panels
  std::string polylines_out;                        ///< the class paths as .obj or .ply polylines
  std::string scene_out;  ///< 3-D kinds: obstacle voxels' surface, skeleton and coloured paths (.ply or .obj)
  std::optional<ScenarioBatchRequest> batch;  ///< 2-D maps: scenarios instead of --start / --goal
  /// Optional: status lines for a terminal (classes found, search progress).
  std::function<void(const std::string&)> progress;
};

/// One homology class of the result.
struct PlanClass {
  std::size_t rank = 0;                           ///< 1 = least cost
  double cost = 0;                                ///< the path's cost
  search::SparseSignature signature;              ///< obstacle -> winding / linking number
  std::vector<std::vector<double>> path;          ///< cells (2-D maps, grids; time last on time grids) or coordinates
  std::vector<std::vector<double>> path_world;    ///< ROS maps: cell centres in metres
  std::vector<std::uint32_t> vertices;            ///< roadmaps: the vertex ids
  std::vector<std::vector<double>> points;        ///< the path as points in R^D (cell centres), for phi and outputs
  std::vector<double> phi;                        ///< with PlanRequest::phi: one value per obstacle
  std::optional<int> arrival_step;                ///< time grids
  std::optional<std::size_t> collapse_component;  ///< with a collapsed region: the component of L the path ends in
  search::SparseSignature raw_signature;  ///< with a collapsed region: the path's own signature (`signature` is its
                                          ///< canonical form modulo Q)
  std::vector<bool> in_collapse;          ///< with a collapsed region: per path vertex, whether it lies in L
  /// The re-check (verify.hpp): true when the path's signature re-computed from its geometry alone equals the
  /// class's (collapsed regions: equals raw_signature, whose class modulo Q is `signature`); none when not re-checked.
  std::optional<bool> verified;
  search::SparseSignature recomputed_signature;  ///< the re-check's signature of the path
};

/// How a result's classes were re-checked (verify.hpp).
struct ClassVerification {
  bool done = false;    ///< every class was re-checked (false: PlanRequest::verify was off)
  std::string method;   ///< the independent evaluator
  double seconds = 0;   ///< the re-checks' wall-clock time
  std::string failure;  ///< the first mismatch (class, both signatures, labelling route); empty when all agree
};

/// The collapsed region of a quotient-space search and what was computed from it.
struct CollapseSummary {
  std::string source;                                ///< the mask file (or the roadmap's vertex key)
  std::string mode;                                  ///< "identified" or "connected"
  double cost = 0;                                   ///< cost of an edge inside L
  std::size_t vertices = 0;                          ///< vertices (cells) in L
  std::vector<std::vector<double>> component_goals;  ///< per component of L: its goal (cells or coordinates)
  std::vector<std::size_t> component_sizes;          ///< per component of L: its vertices
  std::vector<std::vector<std::int64_t>> lattice;    ///< Q's basis (Hermite normal form), dense over the obstacles
  std::vector<std::uint8_t> cells;                   ///< 2-D maps: the region per cell, for the SVG
};

/// One scenario of a batch, run for one k.
struct ScenarioRow {
  std::size_t index = 0;             ///< 0-based in the .scen file
  std::size_t line = 0;              ///< its line
  int bucket = 0;                    ///< the benchmark's bucket
  std::vector<int> start;            ///< cell
  std::vector<int> goal;             ///< cell
  double optimal = 0;                ///< the .scen optimum
  double tolerance = 0;              ///< half a unit of the optimum's last printed digit
  std::size_t k = 1;                 ///< classes asked
  std::optional<double> first_cost;  ///< the least cost found (none: no class)
  std::string check;                 ///< "equal", "mismatch", or "at-least" / "below" when the rules differ
  std::size_t classes_found = 0;     ///< classes found
  std::size_t expanded = 0;          ///< search statistics
  std::size_t states = 0;            ///< search statistics
  double seconds = 0;                ///< the lifted search
  double heuristic_seconds = 0;      ///< the exact heuristic's backward Dijkstra (0 with a geometric one)
  std::string stopped_by;            ///< why the search ended
  std::string blocked;               ///< non-empty: why the scenario could not run (start or goal blocked)
  std::optional<std::size_t> verified;  ///< classes whose re-check agreed (none: not re-checked)
  double verify_seconds = 0;            ///< the re-checks' time
};

/// Totals and percentiles over a batch's rows for one k.
struct ScenarioSummary {
  std::size_t k = 1;                         ///< classes asked
  std::size_t scenarios = 0;                 ///< rows
  std::size_t solved = 0;                    ///< rows with at least one class
  std::size_t all_classes = 0;               ///< rows with k classes
  std::size_t mismatches = 0;                ///< rows whose first cost fails the check
  std::size_t blocked = 0;                   ///< rows that could not run
  double seconds = 0;                        ///< total search seconds
  double heuristic_seconds = 0;              ///< total heuristic seconds
  std::size_t expanded = 0;                  ///< total expansions
  std::size_t classes = 0;                   ///< classes found in all rows
  std::optional<std::size_t> verified;       ///< of them, re-checked and agreeing (none: not re-checked)
  double verify_seconds = 0;                 ///< total time of the re-checks
  std::vector<double> seconds_percentiles;   ///< p50, p90, p99, max of the search seconds
  std::vector<double> expanded_percentiles;  ///< p50, p90, p99, max of the expansions
};

/// What a scenario batch found.
struct ScenarioBatchResult {
  std::string file;       ///< the .scen file
  std::size_t from = 0;   ///< the selection, clamped: first
  std::size_t to = 0;     ///< one past the last
  std::size_t step = 1;   ///< every step-th
  std::size_t total = 0;  ///< scenarios in the file
  /// Whether the first cost must equal the optimum: 8-connected moves without corner cutting (the .scen rule),
  /// weight 1, no --inflate, --target or --block.  Otherwise `rule_difference` says why the costs may differ.
  bool comparable = true;
  std::string rule_difference;           ///< empty when comparable
  std::vector<ScenarioRow> rows;         ///< per scenario, per k (scenario order, then k)
  std::vector<ScenarioSummary> summary;  ///< per k
};

/// What plan() found, with everything its outputs need.
struct PlanResult {
  io::MapKind kind = io::MapKind::Map2D;  ///< the map's kind
  std::string map;                        ///< the file, or the demo's description
  std::vector<int> shape;                 ///< 2-D: {width, height}; grids: the shape (time last)
  int dimension = 2;                      ///< D of the skeleton and the paths' points
  double resolution = 1.0;                ///< metres (or units) per cell
  std::vector<double> origin;             ///< mesh scenes: world position of cell (0, 0, 0)'s lower corner
  std::optional<int> connectivity;        ///< grids: the moves per cell
  std::string heuristic;                  ///< "exact", "octile" or "euclidean"
  std::string heuristic_note;             ///< why the heuristic differs from the one asked for (large grids), or empty
  std::string signatures;                 ///< "exact" or "phi"
  std::optional<double> time_cost;        ///< time grids
  std::vector<double> start;              ///< as cells / coordinates
  std::vector<double> goal;               ///< as cells / coordinates
  std::optional<std::uint32_t> start_vertex;                ///< roadmaps
  std::optional<std::uint32_t> goal_vertex;                 ///< roadmaps
  std::size_t roadmap_vertices = 0;                         ///< roadmaps
  std::size_t roadmap_edges = 0;                            ///< roadmaps
  std::size_t obstacles = 0;                                ///< skeleton components: the length of every signature
  std::vector<std::vector<double>> obstacle_points;         ///< 2-D maps: representative cells (x, y)
  std::string skeleton_source;                              ///< "extracted", or the skeleton file
  std::vector<topology::SkeletonCheck> skeleton_checks;     ///< the checks the skeleton passed (or skipped)
  std::size_t speckle = 0;                                  ///< 2-D maps: interior obstacles below --min-obstacle-cells
  std::optional<double> inflate_cells;                      ///< with --inflate: the radius in cells
  std::size_t inflated = 0;                                 ///< with --inflate: free cells made occupied
  std::vector<std::uint8_t> inflated_cells;                 ///< 2-D maps with --inflate: per cell, added by it
  std::optional<std::string> unknown;                       ///< maps with unknown cells: "occupied" or "free"
  std::size_t unknown_count = 0;                            ///< maps with unknown cells: how many
  std::vector<PlanClass> classes;                           ///< in cost order
  std::size_t expanded = 0;                                 ///< search statistics (search::SearchResult)
  std::size_t generated = 0;                                ///< search statistics
  std::size_t states = 0;                                   ///< search statistics
  std::size_t memory_bytes = 0;                             ///< search statistics
  std::size_t pruned_by_cost = 0;                           ///< search statistics
  search::StopReason stop = search::StopReason::Exhausted;  ///< why the search ended
  double seconds = 0;                                       ///< search time (after the heuristic's precomputation)
  bool unreachable = false;                                 ///< the goal cannot be reached at all
  int status = 0;                                           ///< exit status: 0 classes found, 1 none within the bounds
  std::shared_ptr<const kernel::GridMap2D> map2d;           ///< 2-D maps: for the SVG
  std::shared_ptr<const kernel::GridND> grid;               ///< grids, time grids, mesh scenes: for the SVG
  std::shared_ptr<const kernel::Roadmap> roadmap;           ///< roadmaps: for the SVG
  std::shared_ptr<const kernel::Chain> skeleton;            ///< D-dimensional kinds: the skeleton, for the SVG
  std::optional<CollapseSummary> collapse;                  ///< with a collapsed region
  std::optional<ScenarioBatchResult> batch;                 ///< with a scenario batch (no classes then)
  /// Skeleton-labelled kinds: the frame every signature is in (search/signature_frame.hpp), from the search.
  std::optional<kernel::PathFrame> frame;
  /// Collapsed regions over skeleton-labelled kinds: per component of L, the polyline its paths are labelled as
  /// continuing along to the goal (CollapsedSpace::component_closure).
  std::vector<Eigen::MatrixXd> component_closures;
  std::string labels_route;        ///< how the search labelled the edges, for messages ("exact labels on first use, ...")
  ClassVerification verification;  ///< the classes' re-check
  bool classified_path = false;     ///< --classify-path: the one class is the user's path, no search ran
};

/// Runs the request.  Throws OptionError / kernel::InputError for bad input or options (exit 2),
/// kernel::DegenerateGeometry when paths cannot be labelled, kernel::CheckFailed when a check fails (exit 3).
PlanResult plan(const PlanRequest& request);

/// The result as the JSON the command line prints (docs/json-output.md, schema docs/schema/plan.schema.json).
nlohmann::json plan_json(const PlanResult& result);

/// A scenario batch as CSV: a header, then one row per scenario and k.
std::string scenario_csv(const ScenarioBatchResult& batch);

/// Writes the request's outputs (JSON to json_out or standard output, SVG, polylines; a batch's CSV and plot)
/// together, all or nothing.
void write_plan_outputs(const PlanRequest& request, const PlanResult& result);

}  // namespace hsig::tasks
