// hsig plan: least-cost paths in the k best homology classes on every map kind, or a scenario batch
// (hsig::tasks::plan), with the reason on standard error when no class was found or a re-check failed.
#include <cmath>
#include <iostream>

#include "command.hpp"
#include "hsig/tasks/limits.hpp"
#include "hsig/tasks/parse.hpp"
#include "hsig/tasks/plan.hpp"

namespace hsig::cli {

namespace {

using tasks::OptionError;
using tasks::parse_integer;
using tasks::parse_number;

class PlanCommand : public Command {
 public:
  explicit PlanCommand(CLI::App& parent) {
    app = parent.add_subcommand("plan",
                                "least-cost paths in the k best homology classes (without --map: the "
                                "embedded 200 x 200 demo, start 10,100, goal 190,100)");
    map_options();
    search_options();
    output_options();
    app->footer(kExitStatuses);
  }

  int run(TerminalProgress& progress) override {
    map_request();
    search_request();
    progress.prefix = "hsig plan";
    q_.progress = progress.callback();
    const auto r = tasks::plan(q_);
    progress.finish();
    tasks::write_plan_outputs(q_, r);
    report(r);
    return r.status;
  }

 private:
  // The map, its start and goal, scenario batches and what changes the map (inflation, unknown cells, L).
  void map_options() {
    app->add_option("--map", q_.map,
                    "map: MovingAI .map, .pgm, .png, ROS .yaml, D-dimensional grid .json, moving obstacles "
                    ".time.json, a .graphml/.dot/.gv roadmap, or an OctoMap .bt/.ot (default: the embedded demo map)");
    app->add_option("--obstacles", q_.obstacles,
                    "mesh files to voxelize over --workspace (instead of --map); start and goal in world coordinates "
                    "(default: none)");
    workspace_ = app->add_option("--workspace", t_.workspace,
                                 "with --obstacles: the box xmin,ymin,zmin,xmax,ymax,zmax (required there)");
    resolution_ = app->add_option("--resolution", t_.resolution,
                                  "with --obstacles: the voxel side (default: the box's longest side / 64); OctoMaps: "
                                  "the cell side, a multiple of the tree's (default: the tree's)");
    app->add_option("--start", t_.start,
                    "X,Y[,Z...]: cells (2-D images, grids; time grids: the spatial cell at step 0), metres (ROS "
                    ".yaml), coordinates or #index (roadmaps); required with --map (default on the demo: 10,100)");
    app->add_option("--goal", t_.goal,
                    "as --start; on time grids a spatial cell reached at any step (required with --map; demo: "
                    "190,100)");
    app->add_option("--classes,-k", t_.classes,
                    "number of homology classes (with --scen also a list 'K1,K2,...', each run on every scenario)")
        ->capture_default_str();
    app->add_option("--scen", t_.scen,
                    "2-D maps: run the MovingAI scenarios of this .scen file instead of --start / --goal; each first "
                    "cost is checked against the scenario's optimum (exit 3 on a mismatch; default: none)");
    scenarios_ = app->add_option("--scenarios", t_.scenarios,
                                 "with --scen: FROM:TO[:STEP], 0-based, TO exclusive and either end may be "
                                 "empty ('::10': every 10th; default: all)");
    csv_ = app->add_option("--csv", t_.csv, "with --scen: also write one CSV row per scenario and k (default: none)")
               ->check(kOutputName);
    plot_ = app->add_option("--plot", t_.plot,
                            "with --scen: an SVG of search time and expansions against scenario bucket (default: "
                            "none)")
                ->check(kOutputName);
    inflate_ = app->add_option("--inflate", t_.inflate,
                               "2-D maps, grid JSON, OctoMaps: grow obstacles by this radius (metres on ROS maps "
                               "and OctoMaps, cells elsewhere), as nav2's inflation does for a robot (default 0: "
                               "none)");
    unknown_ = app->add_option("--unknown", t_.unknown,
                               "ROS maps, OctoMaps: the unknown cells are 'occupied' (the default) or 'free'");
    connectivity_ = app->add_option("--connectivity", t_.connectivity,
                                    "2-D maps: 4 or 8 (default 8); D-dimensional grids: 2D or 3^D - 1 (default)");
    app->add_option("--skeleton", q_.skeleton,
                    "skeleton chain file ((D-2)-cycles in cell units; 2-D maps: points), checked against the map "
                    "(exit 3 if wrong); default: extracted from the map (required for roadmaps)");
    app->add_option("--collapse", q_.collapse,
                    "collapse a region L of free space (paper sec. 7): a mask of the map's size (2-D maps: an image "
                    "or map, its occupied cells are L; grid JSON: a grid JSON of the same shape); roadmaps: "
                    "'collapse', the vertex key (1 = in L). The goal must lie in L (default: none)");
    collapse_cost_ = app->add_option("--collapse-cost", t_.collapse_cost,
                                     "with --collapse: cost of an edge inside L (default 0)");
    app->add_flag("--connected", q_.connected,
                  "with --collapse: keep each path's part outside L connected (the paper's two-phase search; "
                  "default: off)");
    min_cells_ = app->add_option("--min-obstacle-cells", t_.min_cells,
                                 "2-D maps: obstacles of fewer cells block paths but carry no class (speckle; default "
                                 "0)");
    max_cells_ = app->add_option("--max-skeleton-cells", t_.max_cells,
                                 "grids, time grids, meshes: bound on the cells of the skeleton's cubical "
                                 "complexes (default: 48 bytes a cell in half the memory the process can have, at "
                                 "most 2^28; beyond it: exit 2)");
  }

  // The search: heuristic, edge labels, classes asked for or refused, verification and bounds.
  void search_options() {
    app->add_option("--heuristic", t_.heuristic,
                    "exact (the base graph's cost-to-go, one backward Dijkstra) or octile / euclidean (the geometric "
                    "bound)")
        ->capture_default_str();
    signatures_ = app->add_option("--signatures", t_.signatures,
                                  "grid JSON, time and roadmap maps: exact (shadow crossings; default) or phi "
                                  "(kernel phi of edge triangles, rounded)");
    threads_ = app->add_option("--threads", t_.threads,
                               "grid JSON, time and roadmap maps: label all edges up front on this many "
                               "threads (0: on first use, the default)");
    app->add_option("--target", t_.target,
                    "only these classes: dense 's1,s2,...' or sparse 'i:s,j:t', ';' between (default: any class)");
    app->add_option("--block", t_.block, "never these classes (as --target; default: none)");
    app->add_option("--target-path", t_.target_path,
                    "only the class of this path: cells 'x,y;x,y;...' (roadmaps: vertex ids 'i;j;...'; default: "
                    "none)");
    app->add_flag("--phi", q_.phi,
                  "also report each class path's real-valued phi (closed forms or quadrature; default: off)");
    app->add_option("--classify-path", t_.classify,
                    "no search: the class of this path, by the same evaluator as the re-check (cells 'x,y;x,y;...', "
                    "time last on time grids; roadmaps: vertex ids 'i;j;...'; mesh scenes and OctoMaps: world "
                    "points; default: none, search)");
    app->add_flag("--no-verify", no_verify_,
                  "skip re-checking each returned class's signature from its path's geometry (default: every class "
                  "is re-checked; a mismatch exits 3)");
    app->add_option("--weight", t_.weight, "heuristic weight in [1, 100] (weighted A*; 1 is optimal)")
        ->capture_default_str();
    time_cost_ = app->add_option("--time-cost", t_.time_cost, "time grids: cost added to every step (default 0.1)");
    app->add_option("--max-expansions", t_.max_expansions, "bound on expanded states (default: none)");
    app->add_option("--max-states", t_.max_states, "bound on stored states (default 2^31)");
    app->add_option("--max-memory", t_.max_memory,
                    "bound on the search's memory in MiB (default: a quarter of the memory available to the process: "
                    "the machine's available memory or the address-space limit, the smaller)");
    app->add_option("--max-cost", t_.max_cost, "no class costing more than this (default: none)");
    app->add_option("--max-cost-factor", t_.max_cost_factor,
                    "no class costing more than this factor over the least cost (default: none)");
    app->add_option("--max-seconds", t_.max_seconds, "wall-clock bound on the search (default: none)");
  }

  void output_options() {
    app->add_option("--json", q_.json_out, "write the JSON result here ('-': standard output, the default)")
        ->check(kOutputName);
    app->add_option("--svg", q_.svg_out,
                    "write an SVG picture of the classes with a legend (grids, time grids, meshes: the x-y "
                    "projection; roadmaps: x-y; default: none)")
        ->check(kOutputName);
    app->add_flag("--crop", q_.svg_options.crop,
                  "with --svg: draw only the region the paths use (default: the whole map)");
    app->add_flag("--panels", q_.svg_options.panels,
                  "with --svg: also one small panel per class, the first class greyed beneath (default: off)");
    app->add_option("--polylines", q_.polylines_out,
                    "write the class paths as .obj or .ply polylines (default: none)")
        ->check(kOutputName);
    app->add_option("--scene", q_.scene_out,
                    "3-D grids, mesh scenes, X-Y-T grids: write the obstacle voxels' surface, the skeleton and one "
                    "coloured path per class as .ply or .obj (MeshLab; default: none)")
        ->check(kOutputName);
  }

  void map_request() {
    if (workspace_->count()) q_.workspace = tasks::parse_box(t_.workspace, "--workspace");
    if (resolution_->count()) q_.resolution = parse_number(t_.resolution, "--resolution");
    if (!t_.start.empty()) q_.start = tasks::parse_point(t_.start, "--start");
    if (!t_.goal.empty()) q_.goal = tasks::parse_point(t_.goal, "--goal");
    if (!t_.scen.empty()) {
      tasks::ScenarioBatchRequest b;
      b.file = t_.scen;
      for (double k : tasks::parse_numbers(t_.classes, "--classes")) {
        if (k != std::floor(k) || k < 1 || k > 1000000)
          throw OptionError("--classes", "each k must be an integer in 1 .. 1000000");
        b.classes.push_back(static_cast<std::size_t>(k));
      }
      if (scenarios_->count()) {
        const auto parts = tasks::split_range(t_.scenarios, "--scenarios");
        b.from = parts[0].value_or(0);
        b.to = parts[1].value_or(b.to);
        b.step = parts[2].value_or(1);
      }
      b.csv_out = t_.csv;
      b.plot_out = t_.plot;
      q_.batch = b;
      q_.classes = b.classes.front();
    } else {
      for (auto [given, name] : {std::pair{scenarios_->count() > 0, "--scenarios"},
                                 std::pair{csv_->count() > 0, "--csv"}, std::pair{plot_->count() > 0, "--plot"}})
        if (given) throw OptionError(name, "needs --scen (the scenario file it selects from or reports on)");
      q_.classes = static_cast<std::size_t>(parse_integer(t_.classes, "--classes", 1, 1000000));
    }
    if (inflate_->count()) q_.inflate = parse_number(t_.inflate, "--inflate");
    using tasks::UnknownCells;
    if (unknown_->count())
      q_.unknown = choice<UnknownCells>(t_.unknown, "--unknown",
                                        {{"occupied", UnknownCells::Occupied}, {"free", UnknownCells::Free}});
    if (connectivity_->count())
      q_.connectivity = static_cast<int>(parse_integer(t_.connectivity, "--connectivity", 1, 6560));
    if (min_cells_->count())
      q_.min_obstacle_cells =
          static_cast<std::size_t>(parse_integer(t_.min_cells, "--min-obstacle-cells", 0, 1LL << 31));
    if (collapse_cost_->count()) q_.collapse_cost = parse_number(t_.collapse_cost, "--collapse-cost");
    if (max_cells_->count())
      q_.max_skeleton_cells =
          static_cast<std::size_t>(parse_integer(t_.max_cells, "--max-skeleton-cells", 1, 1LL << 40));
  }

  void search_request() {
    using tasks::Heuristic;
    q_.heuristic = choice<Heuristic>(
        t_.heuristic, "--heuristic",
        {{"exact", Heuristic::Exact}, {"octile", Heuristic::Geometric}, {"euclidean", Heuristic::Geometric}});
    using search::EdgeSignatureKind;
    if (signatures_->count())
      q_.signatures = choice<EdgeSignatureKind>(
          t_.signatures, "--signatures", {{"exact", EdgeSignatureKind::Exact}, {"phi", EdgeSignatureKind::Phi}});
    if (threads_->count()) q_.threads = static_cast<int>(parse_integer(t_.threads, "--threads", 0, 256));
    if (!t_.target.empty()) q_.target = tasks::parse_signatures(t_.target, "--target");
    if (!t_.block.empty()) q_.block = tasks::parse_signatures(t_.block, "--block");
    if (!t_.target_path.empty()) q_.target_path = tasks::parse_cells(t_.target_path, "--target-path");
    q_.weight = parse_number(t_.weight, "--weight");
    if (time_cost_->count()) q_.time_cost = parse_number(t_.time_cost, "--time-cost");
    auto& b = q_.bounds;
    if (!t_.max_expansions.empty())
      b.max_expansions = static_cast<std::size_t>(parse_integer(t_.max_expansions, "--max-expansions", 0, 1LL << 50));
    if (!t_.max_states.empty())
      b.max_states = static_cast<std::size_t>(parse_integer(t_.max_states, "--max-states", 1, 1LL << 31));
    b.max_memory_bytes = t_.max_memory.empty()
                             ? tasks::default_memory_bound()
                             : static_cast<std::size_t>(parse_integer(t_.max_memory, "--max-memory", 1, 1LL << 30))
                                   << 20;
    if (!t_.max_cost.empty()) b.max_cost = parse_number(t_.max_cost, "--max-cost");
    if (!t_.max_cost_factor.empty()) b.max_cost_factor = parse_number(t_.max_cost_factor, "--max-cost-factor");
    if (!t_.max_seconds.empty()) b.max_seconds = parse_number(t_.max_seconds, "--max-seconds");
    q_.verify = !no_verify_;
    if (!t_.classify.empty()) q_.classify_path = tasks::parse_point_list(t_.classify, "--classify-path");
  }

  // What the JSON does not say on standard error: a batch's summary, a failed re-check, why no class was found.
  static void report(const tasks::PlanResult& r) {
    const std::string failure = "hsig plan: a returned class failed its re-check: " + r.verification.failure + "\n";
    if (r.batch) {
      for (const auto& sum : r.batch->summary)
        std::cerr << "hsig plan: k " << sum.k << ": " << sum.solved << " of " << sum.scenarios << " scenarios solved, "
                  << sum.mismatches << " first cost(s) differ from the optimum"
                  << (r.batch->comparable ? "" : " (" + r.batch->rule_difference + ")") << ", " << sum.blocked
                  << " blocked"
                  << (sum.verified ? ", " + std::to_string(*sum.verified) + " of " + std::to_string(sum.classes) +
                                         " classes re-checked and agreeing"
                                   : std::string(", classes not re-checked (--no-verify)"))
                  << "\n";
      if (!r.verification.failure.empty()) std::cerr << failure;
      return;
    }
    if (!r.verification.failure.empty()) {
      std::cerr << failure;
      return;
    }
    if (r.status == 0) return;
    std::string why = "no class found within the bounds (stopped by " + search::to_string(r.stop) + ")";
    if (r.unreachable) why = "the goal is unreachable from the start";
    if (!r.unreachable && r.stop == search::StopReason::Exhausted)
      why = "no class found: the classes asked for do not exist (every state was searched)";
    std::cerr << "hsig plan: " << why << "\n";
  }

  // The options' texts, converted by map_request() and search_request().
  struct Texts {
    std::string workspace, resolution, start, goal, classes = "1", scen, scenarios, csv, plot, inflate, unknown,
        connectivity, collapse_cost, min_cells, max_cells, heuristic = "exact", signatures, threads, target, block,
        target_path, classify, weight = "1", time_cost, max_expansions, max_states, max_memory, max_cost,
        max_cost_factor, max_seconds;
  };
  tasks::PlanRequest q_;
  Texts t_;
  bool no_verify_ = false;
  CLI::Option *workspace_, *resolution_, *scenarios_, *csv_, *plot_, *inflate_, *unknown_, *connectivity_,
      *collapse_cost_, *min_cells_, *max_cells_, *signatures_, *threads_, *time_cost_;
};

}  // namespace

std::unique_ptr<Command> plan_command(CLI::App& parent) { return std::make_unique<PlanCommand>(parent); }

}  // namespace hsig::cli
