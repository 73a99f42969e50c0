// The hsig command line: parses arguments into task requests (hsig::tasks) and reports their results.  Exit
// statuses: 0 success, 1 no path or class within the bounds, 2 bad input or option, 3 a failed correctness check.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <iostream>
#include <optional>
#include <string>
#include <utility>

#include "hsig/io/output_set.hpp"
#include "hsig/tasks/errors.hpp"
#include "hsig/tasks/generate.hpp"
#include "hsig/tasks/limits.hpp"
#include "hsig/tasks/parse.hpp"
#include "hsig/tasks/plan.hpp"
#include "hsig/tasks/signature.hpp"
#include "hsig/tasks/skeleton.hpp"

namespace {

using hsig::tasks::OptionError;

constexpr const char* kVersion = "0.2.0";

constexpr const char* kExitStatuses =
    "Exit status: 0 success; 1 no path or class found within the bounds; 2 bad input or option; 3 a correctness "
    "check failed.";

// Numeric options arrive as text and are converted by the task layer's parsers, so that NaN, infinity, trailing
// junk and out-of-range values are refused with the option's name (CLI11 would accept "nan" for a double).

// A status line on a terminal, overwritten in place; finished with a newline when the task ends.
struct TerminalProgress {
  bool tty = ::isatty(2) != 0;
  bool dirty = false;
  std::string prefix;
  std::function<void(const std::string&)> callback() {
    if (!tty) return {};
    return [this](const std::string& s) {
      std::fprintf(stderr, "\r%s: %s   ", prefix.c_str(), s.c_str());
      dirty = true;
    };
  }
  void finish() {
    if (dirty) std::fprintf(stderr, "\n");
    dirty = false;
  }
  ~TerminalProgress() { finish(); }
};

// The value a named choice stands for; anything else is an OptionError listing the names ("must be a, b or c").
template <class T>
T choice(const std::string& text, const std::string& option, std::initializer_list<std::pair<const char*, T>> values) {
  std::string names;
  std::size_t i = 0;
  for (const auto& [name, value] : values) {
    if (text == name) return value;
    names += std::string(i == 0 ? "" : i + 1 == values.size() ? " or " : ", ") + name;
    ++i;
  }
  throw OptionError(option, "must be " + names + ", not '" + text + "'");
}

// Output options: an empty name writes nothing, so it is refused (a path, or '-' for standard output).
const CLI::Validator kOutputName(
    [](std::string& name) {
      return name.empty() ? std::string("names no file (give a path, or '-' for standard output)") : std::string();
    },
    "");

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hsig: homology-class invariants of cycles in punctured Euclidean spaces, and topology-aware path "
      "search"};
  app.require_subcommand(0, 1);
  app.footer(kExitStatuses);
  bool version = false;
  app.add_flag("--version", version, "print the version and exit");

  // ---- signature ----
  auto* sig = app.add_subcommand("signature",
                                 "phi_S(W) for chain files; without inputs, the paper's 5-D example; "
                                 "with --cycle LOOPS only, the linking matrix of the loops");
  hsig::tasks::SignatureRequest sq;
  std::string s_tol, s_pieces, s_bcc, s_theta;
  sig->add_option("--singular,-s", sq.singular,
                  "skeleton chain S (.json, .obj, .ply; default: none, the paper's 5-D example without --cycle)");
  sig->add_option("--cycle,-w", sq.cycle, "cycle chain W (.json, .obj, .ply, .bcc loops; default: none)");
  sig->add_option("--method,-m", sq.method,
                  "auto | exact | closed-form | quadrature; linking matrices: exact | closed-form | barnes-hut")
      ->capture_default_str();
  auto* o_tol = sig->add_option(
      "--tolerance,-t", s_tol,
      "quadrature target for each entry's error estimate (default 1e-9); linking matrices by barnes-hut: the largest "
      "error estimate per entry, entries above it recomputed with theta halved (default: none, one pass)");
  auto* o_pieces =
      sig->add_option("--max-pieces", s_pieces, "quadrature budget of simplex-pair pieces per entry (default 4000000)");
  auto* o_bcc = sig->add_option("--bcc-samples", s_bcc,
                                "BCC curves: points per spline span (default 0: certified, every span refined until "
                                "no two curves' control hulls meet)");
  std::string s_threads;
  auto* o_sthreads =
      sig->add_option("--threads", s_threads, "linking matrices: threads (default 0: every core; same result)");
  auto* o_theta = sig->add_option("--theta", s_theta, "Barnes-Hut opening ratio in (0, 1) (default 0.5)");
  sig->add_option("--json,-o", sq.json_out, "write the JSON result here ('-': standard output, the default)")->check(kOutputName);
  sig->add_option(
      "--certificate", sq.certificate_out,
      "linking matrices: also write the certificate (loop count, then i,j,lk per linked pair; default: none)")->check(kOutputName);
  sig->add_option(
      "--compare-with", sq.compare_with,
      "linking matrices: compare with a certificate; the pairs that differ are listed, exit 3 (default: none)");
  sig->add_flag("--sparse", sq.sparse,
                "exact linking matrices: the linked pairs only ('nonzero'), no loops x loops matrix (default: off; "
                "on by itself above 4096 loops)");
  sig->footer(kExitStatuses);

  // ---- generate ----
  auto* gen = app.add_subcommand("generate", "write a parametric example chain (.json, .obj or .ply)");
  hsig::tasks::GenerateRequest gq;
  std::string g_n = "64", g_m = "32", g_radius = "1", g_R, g_r, g_p = "2", g_q = "3", g_D = "3", g_shift = "0",
              g_center, g_axes;
  std::string kinds;
  for (const auto& k : hsig::tasks::generate_kinds()) kinds += (kinds.empty() ? "" : ", ") + k;
  gen->add_option("kind", gq.kind, kinds)->required();
  gen->add_option("-o,--output", gq.output,
                  "output chain file: .json (any D), .obj or .ply (D = 3); '-' or a name without an extension (a "
                  "device, a pipe) is JSON unless --format says otherwise")
      ->required()
      ->check(kOutputName);
  gen->add_option("--format", gq.format,
                  "json, obj or ply, whatever the output's name (default: by its extension, JSON without one)");
  gen->add_option("-n", g_n, "segments (first grid resolution), 3 .. 4194304")->capture_default_str();
  gen->add_option("-m", g_m, "second grid resolution (surfaces), 3 .. 4194304, n x m at most 4194304")->capture_default_str();
  gen->add_option("--radius", g_radius, "radius (circle, sphere, paper5d-sphere R_C)")->capture_default_str();
  auto* o_R = gen->add_option("--R", g_R, "major radius (torus, torus knot: default 2; paper5d-torus R_T: 1.6)");
  auto* o_r = gen->add_option("--r", g_r, "minor radius (default 1; paper5d-torus: 0.8)");
  gen->add_option("--p", g_p, "torus knot: turns about the z axis")->capture_default_str();
  gen->add_option("--q", g_q, "torus knot: turns about the core circle")->capture_default_str();
  gen->add_option("--dimension,-D", g_D, "ambient dimension, 2 .. 16")->capture_default_str();
  gen->add_option("--center", g_center, "centre, comma separated (default: the origin)");
  gen->add_option("--axes", g_axes, "coordinate axes of the plane / 3-space, comma separated (default: 0,1 or 0,1,2)");
  gen->add_option("--shift", g_shift, "paper5d-sphere: x5 offset")->capture_default_str();
  gen->add_flag("--parameter-order", gq.parameter_order,
                "surfaces: orient by parameter order instead of outward (default: outward)");
  gen->add_flag("--reverse", gq.reverse, "reverse the orientation (default: as generated)");
  gen->footer(kExitStatuses);

  // ---- skeleton ----
  auto* skel = app.add_subcommand("skeleton",
                                  "reduce obstacles to skeleta that generate their homology, with the "
                                  "report of the checks that prove them");
  hsig::tasks::SkeletonRequest kq;
  std::string k_workspace, k_resolution, k_N, k_min_cells, k_max_cells;
  skel->add_option("INPUT", kq.inputs,
                   "mesh files (OBJ, STL, PLY, OFF, glTF/GLB, ... as assimp reads them), or one 2-D map, grid JSON or "
                   ".time.json")
      ->required();
  auto* o_kws = skel->add_option("--workspace", k_workspace,
                                 "meshes: the planning box xmin,ymin,zmin,xmax,ymax,zmax (obstacles touching it close "
                                 "through the outside; default: none, each solid alone)");
  skel->add_option("--method", kq.method,
                   "meshes: auto (exact voxel route, curve skeleton where its checks fail) | mcf | exact")
      ->capture_default_str();
  auto* o_kres = skel->add_option("--resolution", k_resolution,
                                  "meshes with --workspace: voxel side (default: longest side / 64)");
  auto* o_kN = skel->add_option("--N", k_N, "grids: the skeleton's dimension is D - N (default 2; N = D: points)");
  auto* o_kmin = skel->add_option("--min-obstacle-cells", k_min_cells,
                                  "2-D maps: smaller obstacles carry no class (default 0: every obstacle does)");
  auto* o_kmax =
      skel->add_option("--max-skeleton-cells", k_max_cells,
                       "bound on the cells of every cubical complex built (default: 48 bytes a cell in half the memory "
                       "the process can have, at most 2^28; beyond it: exit 2)");
  skel->add_option("--json", kq.json_out,
                   "write the skeleton as a chain file (.json), for plan --skeleton (default: none)")->check(kOutputName);
  skel->add_option("--ply", kq.polylines_out, "write the skeleton as .ply or .obj polylines (MeshLab; default: none)")->check(kOutputName);
  skel->add_option("--report,-o", kq.report_out, "write the report here ('-': standard output, the default)")->check(kOutputName);
  skel->footer(kExitStatuses);

  // ---- plan ----
  auto* plan = app.add_subcommand("plan",
                                  "least-cost paths in the k best homology classes (without --map: the "
                                  "embedded 200 x 200 demo, start 10,100, goal 190,100)");
  hsig::tasks::PlanRequest pq;
  std::string p_start, p_goal, p_classes = "1", p_conn, p_heur = "exact", p_sigs, p_threads, p_target, p_block, p_tpath,
                               p_weight = "1", p_time_cost, p_max_exp, p_max_states, p_max_mem, p_max_cost,
                               p_max_factor, p_max_seconds;
  plan->add_option("--map", pq.map,
                   "map: MovingAI .map, .pgm, .png, ROS .yaml, D-dimensional grid .json, moving obstacles "
                   ".time.json, a .graphml/.dot/.gv roadmap, or an OctoMap .bt/.ot (default: the embedded demo map)");
  std::string p_workspace, p_resolution;
  plan->add_option("--obstacles", pq.obstacles,
                   "mesh files to voxelize over --workspace (instead of --map); start and goal in world coordinates "
                   "(default: none)");
  auto* o_pws = plan->add_option("--workspace", p_workspace,
                                 "with --obstacles: the box xmin,ymin,zmin,xmax,ymax,zmax (required there)");
  auto* o_pres = plan->add_option("--resolution", p_resolution,
                                  "with --obstacles: the voxel side (default: the box's longest side / 64); OctoMaps: "
                                  "the cell side, a multiple of the tree's (default: the tree's)");
  plan->add_option("--start", p_start,
                   "X,Y[,Z...]: cells (2-D images, grids; time grids: the spatial cell at step 0), metres (ROS "
                   ".yaml), coordinates or #index (roadmaps); required with --map (default on the demo: 10,100)");
  plan->add_option("--goal", p_goal,
                   "as --start; on time grids a spatial cell reached at any step (required with --map; demo: 190,100)");
  plan->add_option("--classes,-k", p_classes,
                   "number of homology classes (with --scen also a list 'K1,K2,...', each run on every scenario)")
      ->capture_default_str();
  std::string p_scen, p_scenarios, p_csv, p_plot, p_inflate, p_unknown;
  plan->add_option("--scen", p_scen,
                   "2-D maps: run the MovingAI scenarios of this .scen file instead of --start / --goal; each first "
                   "cost is checked against the scenario's optimum (exit 3 on a mismatch; default: none)");
  auto* o_scenarios = plan->add_option("--scenarios", p_scenarios,
                                       "with --scen: FROM:TO[:STEP], 0-based, TO exclusive and either end may be "
                                       "empty ('::10': every 10th; default: all)");
  auto* o_csv =
      plan->add_option("--csv", p_csv, "with --scen: also write one CSV row per scenario and k (default: none)")->check(kOutputName);
  auto* o_plot = plan->add_option(
      "--plot", p_plot, "with --scen: an SVG of search time and expansions against scenario bucket (default: none)")->check(kOutputName);
  auto* o_inflate = plan->add_option("--inflate", p_inflate,
                                     "2-D maps, grid JSON, OctoMaps: grow obstacles by this radius (metres on ROS maps "
                                     "and OctoMaps, cells elsewhere), as nav2's inflation does for a robot (default 0: "
                                     "none)");
  auto* o_unknown = plan->add_option("--unknown", p_unknown,
                                     "ROS maps, OctoMaps: the unknown cells are 'occupied' (the default) or 'free'");
  auto* o_conn = plan->add_option("--connectivity", p_conn,
                                  "2-D maps: 4 or 8 (default 8); D-dimensional grids: 2D or 3^D - 1 (default)");
  plan->add_option("--skeleton", pq.skeleton,
                   "skeleton chain file ((D-2)-cycles in cell units; 2-D maps: points), checked against the map "
                   "(exit 3 if wrong); default: extracted from the map (required for roadmaps)");
  std::string p_collapse_cost;
  plan->add_option("--collapse", pq.collapse,
                   "collapse a region L of free space (paper sec. 7): a mask of the map's size (2-D maps: an image "
                   "or map, its occupied cells are L; grid JSON: a grid JSON of the same shape); roadmaps: "
                   "'collapse', the vertex key (1 = in L). The goal must lie in L (default: none)");
  auto* o_collapse_cost =
      plan->add_option("--collapse-cost", p_collapse_cost, "with --collapse: cost of an edge inside L (default 0)");
  plan->add_flag("--connected", pq.connected,
                 "with --collapse: keep each path's part outside L connected (the paper's two-phase search; "
                 "default: off)");
  std::string p_min_cells, p_max_cells;
  auto* o_min_cells =
      plan->add_option("--min-obstacle-cells", p_min_cells,
                       "2-D maps: obstacles of fewer cells block paths but carry no class (speckle; default 0)");
  auto* o_max_cells = plan->add_option("--max-skeleton-cells", p_max_cells,
                                       "grids, time grids, meshes: bound on the cells of the skeleton's cubical "
                                       "complexes (default: 48 bytes a cell in half the memory the process can have, at "
                                       "most 2^28; beyond it: exit 2)");
  plan->add_option("--heuristic", p_heur,
                   "exact (the base graph's cost-to-go, one backward Dijkstra) or octile / euclidean (the geometric "
                   "bound)")
      ->capture_default_str();
  auto* o_sigs = plan->add_option("--signatures", p_sigs,
                                  "grid JSON, time and roadmap maps: exact (shadow crossings; default) or phi "
                                  "(kernel phi of edge triangles, rounded)");
  auto* o_threads = plan->add_option("--threads", p_threads,
                                     "grid JSON, time and roadmap maps: label all edges up front on this many "
                                     "threads (0: on first use, the default)");
  plan->add_option("--target", p_target,
                   "only these classes: dense 's1,s2,...' or sparse 'i:s,j:t', ';' between (default: any class)");
  plan->add_option("--block", p_block, "never these classes (as --target; default: none)");
  plan->add_option("--target-path", p_tpath,
                   "only the class of this path: cells 'x,y;x,y;...' (roadmaps: vertex ids 'i;j;...'; default: none)");
  plan->add_flag("--phi", pq.phi,
                 "also report each class path's real-valued phi (closed forms or quadrature; default: off)");
  std::string p_classify;
  plan->add_option("--classify-path", p_classify,
                   "no search: the class of this path, by the same evaluator as the re-check (cells 'x,y;x,y;...', "
                   "time last on time grids; roadmaps: vertex ids 'i;j;...'; mesh scenes and OctoMaps: world points; default: none, search)");
  bool no_verify = false;
  plan->add_flag("--no-verify", no_verify,
                 "skip re-checking each returned class's signature from its path's geometry (default: every class "
                 "is re-checked; a mismatch exits 3)");
  plan->add_option("--weight", p_weight, "heuristic weight in [1, 100] (weighted A*; 1 is optimal)")
      ->capture_default_str();
  auto* o_time = plan->add_option("--time-cost", p_time_cost, "time grids: cost added to every step (default 0.1)");
  plan->add_option("--max-expansions", p_max_exp, "bound on expanded states (default: none)");
  plan->add_option("--max-states", p_max_states, "bound on stored states (default 2^31)");
  plan->add_option("--max-memory", p_max_mem,
                   "bound on the search's memory in MiB (default: a quarter of the memory available to the process: the "
                   "machine's available memory or the address-space limit, the smaller)");
  plan->add_option("--max-cost", p_max_cost, "no class costing more than this (default: none)");
  plan->add_option("--max-cost-factor", p_max_factor,
                   "no class costing more than this factor over the least cost (default: none)");
  plan->add_option("--max-seconds", p_max_seconds, "wall-clock bound on the search (default: none)");
  plan->add_option("--json", pq.json_out, "write the JSON result here ('-': standard output, the default)")->check(kOutputName);
  plan->add_option("--svg", pq.svg_out,
                   "write an SVG picture of the classes with a legend (grids, time grids, meshes: the x-y "
                   "projection; roadmaps: x-y; default: none)")->check(kOutputName);
  plan->add_flag("--crop", pq.svg_options.crop,
                 "with --svg: draw only the region the paths use (default: the whole map)");
  plan->add_flag("--panels", pq.svg_options.panels,
                 "with --svg: also one small panel per class, the first class greyed beneath (default: off)");
  plan->add_option("--polylines", pq.polylines_out, "write the class paths as .obj or .ply polylines (default: none)")->check(kOutputName);
  plan->add_option("--scene", pq.scene_out,
                   "3-D grids, mesh scenes, X-Y-T grids: write the obstacle voxels' surface, the skeleton and one "
                   "coloured path per class as .ply or .obj (MeshLab; default: none)")->check(kOutputName);
  plan->footer(kExitStatuses);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (version) {
    std::cout << "hsig " << kVersion << "\n";
    return 0;
  }
  if (app.get_subcommands().empty()) {
    std::cerr << app.help();
    return 2;
  }
  TerminalProgress progress;
  try {
    auto num = [](const std::string& text, const std::string& name) {
      const auto v = hsig::tasks::parse_numbers(text, name);
      if (v.size() != 1) throw OptionError(name, "expects one number");
      return v[0];
    };
    auto integer = [&](const std::string& text, const std::string& name, long long lo, long long hi) {
      const double v = num(text, name);
      if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
        throw OptionError(name, "must be an integer in " + std::to_string(lo) + " .. " + std::to_string(hi));
      return static_cast<long long>(v);
    };
    if (*sig) {
      if (o_tol->count()) sq.tolerance = num(s_tol, "--tolerance");
      if (o_pieces->count()) sq.max_pieces = static_cast<std::size_t>(integer(s_pieces, "--max-pieces", 1, 1LL << 40));
      if (o_bcc->count()) sq.bcc_samples = static_cast<int>(integer(s_bcc, "--bcc-samples", 0, 4096));
      if (o_theta->count()) sq.theta = num(s_theta, "--theta");
      if (o_sthreads->count()) sq.threads = static_cast<int>(integer(s_threads, "--threads", 0, 1024));
      progress.prefix = "hsig signature";
      sq.progress = progress.callback();
      const auto r = hsig::tasks::signature(sq);
      progress.finish();
      hsig::tasks::write_signature_outputs(sq, r);
      if (r.status != 0) {
        std::cerr << "hsig signature: the linking matrix differs from " << r.compared_with << " on "
                  << r.differences.size() << " pair(s):";
        for (std::size_t k = 0; k < r.differences.size() && k < 20; ++k)
          std::cerr << (k ? "," : "") << " (" << r.differences[k].i << ", " << r.differences[k].j
                    << "): " << r.differences[k].computed << " here, " << r.differences[k].certified << " certified";
        std::cerr << (r.differences.size() > 20 ? ", ..." : "") << "\n";
      }
      return r.status;
    }
    auto box = [&](const std::string& text, const std::string& name) {
      const auto v = hsig::tasks::parse_numbers(text, name);
      if (v.size() != 6) throw OptionError(name, "needs xmin,ymin,zmin,xmax,ymax,zmax");
      const Eigen::Vector3d lo(v[0], v[1], v[2]), hi(v[3], v[4], v[5]);
      if (!(lo.array() < hi.array()).all()) throw OptionError(name, "needs xmin < xmax, ymin < ymax, zmin < zmax");
      // Finite corners can still span more than a double holds (-1e308 .. 1e308): the box's sides must be finite.
      if (!(hi - lo).allFinite()) throw OptionError(name, "the box's sides are larger than a double holds");
      return Eigen::AlignedBox3d(lo, hi);
    };
    if (*skel) {
      if (o_kws->count()) kq.workspace = box(k_workspace, "--workspace");
      if (o_kres->count()) kq.resolution = num(k_resolution, "--resolution");
      if (o_kN->count()) kq.N = static_cast<int>(integer(k_N, "--N", 2, 8));
      if (o_kmin->count())
        kq.min_obstacle_cells = static_cast<std::size_t>(integer(k_min_cells, "--min-obstacle-cells", 0, 1LL << 31));
      kq.max_cells = o_kmax->count()
                         ? static_cast<std::size_t>(integer(k_max_cells, "--max-skeleton-cells", 1, 1LL << 40))
                         : hsig::tasks::default_skeleton_cells();
      progress.prefix = "hsig skeleton";
      kq.progress = progress.callback();
      const auto r = hsig::tasks::skeleton(kq);
      progress.finish();
      hsig::tasks::write_skeleton_outputs(kq, r);
      if (r.status != 0) std::cerr << "hsig skeleton: a check failed (see the report's checks); no skeleton written\n";
      return r.status;
    }
    if (*gen) {
      gq.n = static_cast<int>(integer(g_n, "-n", 3, 1 << 22));
      gq.m = static_cast<int>(integer(g_m, "-m", 3, 1 << 22));
      gq.radius = num(g_radius, "--radius");
      if (o_R->count()) gq.R = num(g_R, "--R");
      if (o_r->count()) gq.r = num(g_r, "--r");
      gq.p = static_cast<int>(integer(g_p, "--p", -1000, 1000));
      gq.q = static_cast<int>(integer(g_q, "--q", -1000, 1000));
      gq.dimension = static_cast<int>(integer(g_D, "--dimension", 2, 16));
      gq.shift = num(g_shift, "--shift");
      if (!g_center.empty()) gq.center = hsig::tasks::parse_numbers(g_center, "--center");
      if (!g_axes.empty())
        for (double a : hsig::tasks::parse_numbers(g_axes, "--axes")) {
          if (a != std::floor(a) || a < 0 || a > 15) throw OptionError("--axes", "entries are axis numbers 0 .. 15");
          gq.axes.push_back(static_cast<int>(a));
        }
      hsig::tasks::generate_to_file(gq);
      return 0;
    }
    // plan
    if (o_pws->count()) pq.workspace = box(p_workspace, "--workspace");
    if (o_pres->count()) pq.resolution = num(p_resolution, "--resolution");
    if (!p_start.empty()) pq.start = hsig::tasks::parse_point(p_start, "--start");
    if (!p_goal.empty()) pq.goal = hsig::tasks::parse_point(p_goal, "--goal");
    if (!p_scen.empty()) {
      hsig::tasks::ScenarioBatchRequest b;
      b.file = p_scen;
      for (double k : hsig::tasks::parse_numbers(p_classes, "--classes")) {
        if (k != std::floor(k) || k < 1 || k > 1000000)
          throw OptionError("--classes", "each k must be an integer in 1 .. 1000000");
        b.classes.push_back(static_cast<std::size_t>(k));
      }
      if (o_scenarios->count()) {
        const auto parts = hsig::tasks::split_range(p_scenarios, "--scenarios");
        b.from = parts[0].value_or(0);
        b.to = parts[1].value_or(b.to);
        b.step = parts[2].value_or(1);
      }
      b.csv_out = p_csv;
      b.plot_out = p_plot;
      pq.batch = b;
      pq.classes = b.classes.front();
    } else {
      for (auto [given, name] : {std::pair{o_scenarios->count() > 0, "--scenarios"},
                                 std::pair{o_csv->count() > 0, "--csv"}, std::pair{o_plot->count() > 0, "--plot"}})
        if (given) throw OptionError(name, "needs --scen (the scenario file it selects from or reports on)");
      pq.classes = static_cast<std::size_t>(integer(p_classes, "--classes", 1, 1000000));
    }
    if (o_inflate->count()) pq.inflate = num(p_inflate, "--inflate");
    using hsig::tasks::UnknownCells;
    if (o_unknown->count())
      pq.unknown = choice<UnknownCells>(p_unknown, "--unknown",
                                        {{"occupied", UnknownCells::Occupied}, {"free", UnknownCells::Free}});
    if (o_conn->count()) pq.connectivity = static_cast<int>(integer(p_conn, "--connectivity", 1, 6560));
    using hsig::tasks::Heuristic;
    pq.heuristic = choice<Heuristic>(
        p_heur, "--heuristic",
        {{"exact", Heuristic::Exact}, {"octile", Heuristic::Geometric}, {"euclidean", Heuristic::Geometric}});
    using hsig::search::EdgeSignatureKind;
    if (o_sigs->count())
      pq.signatures = choice<EdgeSignatureKind>(p_sigs, "--signatures",
                                                {{"exact", EdgeSignatureKind::Exact}, {"phi", EdgeSignatureKind::Phi}});
    if (o_min_cells->count())
      pq.min_obstacle_cells = static_cast<std::size_t>(integer(p_min_cells, "--min-obstacle-cells", 0, 1LL << 31));
    if (o_collapse_cost->count()) pq.collapse_cost = num(p_collapse_cost, "--collapse-cost");
    if (o_max_cells->count())
      pq.max_skeleton_cells = static_cast<std::size_t>(integer(p_max_cells, "--max-skeleton-cells", 1, 1LL << 40));
    if (o_threads->count()) pq.threads = static_cast<int>(integer(p_threads, "--threads", 0, 256));
    if (!p_target.empty()) pq.target = hsig::tasks::parse_signatures(p_target, "--target");
    if (!p_block.empty()) pq.block = hsig::tasks::parse_signatures(p_block, "--block");
    if (!p_tpath.empty()) pq.target_path = hsig::tasks::parse_cells(p_tpath, "--target-path");
    pq.weight = num(p_weight, "--weight");
    if (o_time->count()) pq.time_cost = num(p_time_cost, "--time-cost");
    if (!p_max_exp.empty())
      pq.bounds.max_expansions = static_cast<std::size_t>(integer(p_max_exp, "--max-expansions", 0, 1LL << 50));
    if (!p_max_states.empty())
      pq.bounds.max_states = static_cast<std::size_t>(integer(p_max_states, "--max-states", 1, 1LL << 31));
    pq.bounds.max_memory_bytes = p_max_mem.empty()
                                     ? hsig::tasks::default_memory_bound()
                                     : static_cast<std::size_t>(integer(p_max_mem, "--max-memory", 1, 1LL << 30)) << 20;
    if (!p_max_cost.empty()) pq.bounds.max_cost = num(p_max_cost, "--max-cost");
    if (!p_max_factor.empty()) pq.bounds.max_cost_factor = num(p_max_factor, "--max-cost-factor");
    if (!p_max_seconds.empty()) pq.bounds.max_seconds = num(p_max_seconds, "--max-seconds");
    pq.verify = !no_verify;
    if (!p_classify.empty()) pq.classify_path = hsig::tasks::parse_point_list(p_classify, "--classify-path");
    progress.prefix = "hsig plan";
    pq.progress = progress.callback();
    const auto r = hsig::tasks::plan(pq);
    progress.finish();
    hsig::tasks::write_plan_outputs(pq, r);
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
      if (!r.verification.failure.empty())
        std::cerr << "hsig plan: a returned class failed its re-check: " << r.verification.failure << "\n";
      return r.status;
    }
    if (!r.verification.failure.empty()) {
      std::cerr << "hsig plan: a returned class failed its re-check: " << r.verification.failure << "\n";
      return r.status;
    }
    if (r.status != 0) {
      progress.finish();
      std::string why = "no class found within the bounds (stopped by " + hsig::search::to_string(r.stop) + ")";
      if (r.unreachable) why = "the goal is unreachable from the start";
      if (!r.unreachable && r.stop == hsig::search::StopReason::Exhausted)
        why = "no class found: the classes asked for do not exist (every state was searched)";
      std::cerr << "hsig plan: " << why << "\n";
    }
    return r.status;
  } catch (const std::exception& e) {
    progress.finish();
    std::cerr << "hsig: " << hsig::tasks::message_of(e) << "\n";
    return hsig::tasks::exit_status_of(e);
  }
}
