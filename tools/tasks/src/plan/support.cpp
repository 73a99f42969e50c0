// What the plan routes share: progress reports, the class query, skeleton files (read and checked), start and
// goal cells, the heuristic and its memory check, collapsed regions (paper section 7), and --classify-path on
// grids.  Uses io's readers, topology's checks and search's query types.
#include "plan_parts.hpp"

namespace hsig::tasks::plan_detail {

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

// The options of a grid search, the heuristic chosen by the grid's size (the reason recorded in `out`).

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
void check_vertex_tables(const PlanRequest& r, std::size_t vertices, bool exact_heuristic) {
  const std::string map = option_map_name(r);
  const double bytes = static_cast<double>(vertices) * (exact_heuristic ? 12.0 : 4.0);
  if (bytes < static_cast<double>(r.bounds.max_memory_bytes)) return;
  const auto mib = [](double b) { return std::to_string(static_cast<long long>(std::ceil(b / 1048576.0))); };
  throw OptionError("--max-memory",
                    map + ": a search over its " + std::to_string(vertices) + " cells needs " + mib(bytes) +
                        " MiB for its per-cell tables alone (" + (exact_heuristic ? "12" : "4") +
                        " bytes a cell), not less than the bound of " +
                        mib(static_cast<double>(r.bounds.max_memory_bytes)) + " MiB (give more, or a smaller map)");
}

bool exact_heuristic_for(const PlanRequest& r, std::size_t cells, PlanResult& out) {
  bool exact = r.heuristic == Heuristic::Exact;
  if (exact && cells > kMaxExactHeuristicCells) {
    exact = false;
    out.heuristic_note = "octile instead of exact: the grid has " + std::to_string(cells) + " cells, more than 2^" +
                         std::to_string(kMaxExactHeuristicCellsLog2);
  }
  check_vertex_tables(r, cells, exact);
  return exact;
}

PlanClass plan_class(const search::ClassPath<std::uint32_t>& c) {
  PlanClass pc;
  pc.rank = c.rank;
  pc.cost = c.cost;
  pc.signature = c.signature;
  return pc;
}

search::BaseGraphOptions grid_options(const PlanRequest& r, std::size_t cells, PlanResult& out) {
  search::BaseGraphOptions o = base_options(r);
  o.exact_heuristic = exact_heuristic_for(r, cells, out);
  return o;
}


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

}  // namespace hsig::tasks::plan_detail
