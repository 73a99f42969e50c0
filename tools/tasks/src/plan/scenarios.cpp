// The scenario-batch route: a MovingAI .scen file's selected scenarios planned on one 2-D map, each row checked
// against the file's optimal cost, with the batch's percentiles.  Uses the 2-D route's setup.
#include "plan_parts.hpp"

namespace hsig::tasks::plan_detail {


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

namespace {

// Why a scenario cannot be searched (its start or goal is an obstacle, or within --inflate of one), or "".
std::string blocked_reason(const io::Scenario& sc, const kernel::GridMap2D& map, const PlanResult& out) {
  for (const auto& [x, y, what] :
       {std::tuple{sc.start_x, sc.start_y, "start"}, std::tuple{sc.goal_x, sc.goal_y, "goal"}})
    if (map.grid.at(x, y))
      return std::string(what) + " (" + std::to_string(x) + ", " + std::to_string(y) + ") is " +
             (!out.inflated_cells.empty() && out.inflated_cells[static_cast<std::size_t>(y) * map.grid.width + x]
                  ? "within the --inflate radius of an obstacle"
                  : "an obstacle cell");
  return "";
}

// The classes of one scenario's search re-checked by the column-ray count (verify.hpp): how many agree; the first
// disagreement is recorded in `out`.
std::size_t verify_scenario(const search::SearchResult<std::uint32_t>& sr, const search::GridSpace2D& space,
                            const io::Scenario& sc, std::size_t k, PlanResult& out) {
  std::size_t agreed = 0;
  std::vector<double> cells;
  for (const auto& c : sr.classes) {
    cells.clear();
    for (auto v : c.path) {
      cells.push_back(space.x_of(v));
      cells.push_back(space.y_of(v));
    }
    if (column_ray_signature(out.obstacle_points, cells) == c.signature) {
      ++agreed;
    } else if (out.verification.failure.empty()) {
      out.verification.failure = "scenario " + std::to_string(sc.index) + " (line " + std::to_string(sc.line) +
                                 "), k " + std::to_string(k) + ": class " + std::to_string(c.rank) +
                                 " is labelled otherwise than its path's re-computed signature";
    }
  }
  return agreed;
}

// A scenario's row before its search: where it runs, its optimum and the tolerance the comparison allows.
ScenarioRow scenario_row(const io::Scenario& sc, std::size_t k) {
  ScenarioRow row;
  row.index = sc.index;
  row.line = sc.line;
  row.bucket = sc.bucket;
  row.start = {sc.start_x, sc.start_y};
  row.goal = {sc.goal_x, sc.goal_y};
  row.optimal = sc.optimal;
  // The printed optimum has max(6, printed) significant digits (hog2 prints %g's six, some files more).
  const int digits = std::max(6, sc.optimal_digits);
  row.tolerance = sc.optimal > 0 ? 0.5 * std::pow(10.0, std::floor(std::log10(sc.optimal)) - (digits - 1)) : 0.0;
  row.k = k;
  return row;
}

// One scenario searched for k classes: the row with its statistics, re-check and comparison with the optimum.
ScenarioRow run_scenario(const PlanRequest& r, search::GridSpace2D& space, const search::ClassQuery& base_query,
                         const io::Scenario& sc, std::size_t k, bool comparable, PlanResult& out) {
  ScenarioRow row = scenario_row(sc, k);
  search::ClassQuery q = base_query;
  q.k = k;
  const auto sr = search::lifted_astar(space, space.vertex(sc.start_x, sc.start_y),
                                       space.vertex(sc.goal_x, sc.goal_y), q, r.bounds);
  row.classes_found = sr.classes.size();
  row.expanded = sr.expanded;
  row.states = sr.states;
  row.seconds = sr.seconds;
  row.stopped_by = search::to_string(sr.stop);
  if (r.verify) {
    const auto t0 = std::chrono::steady_clock::now();
    row.verified = verify_scenario(sr, space, sc, k, out);
    row.verify_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (!sr.classes.empty()) {
    const double c = sr.classes[0].cost;
    row.first_cost = c;
    if (comparable)
      row.check = std::abs(c - sc.optimal) <= row.tolerance + 1e-9 ? "equal" : "mismatch";
    else if (r.weight != 1.0 || out.resolution != 1.0)
      row.check = "not compared";
    else
      row.check = c >= sc.optimal - row.tolerance - 1e-9 ? "at-least" : "mismatch";
  }
  return row;
}

// The batch's rows for one k summed up, with the percentiles of time and expansions.
ScenarioSummary summarise(const ScenarioBatchResult& batch, std::size_t k) {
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
  return sum;
}

// The scenarios --scenarios selects, each checked to be of this map.
std::vector<std::size_t> selected_scenarios(const ScenarioBatchResult& batch, const std::vector<io::Scenario>& all,
                                            const kernel::GridMap2D& map) {
  std::vector<std::size_t> selected;
  for (std::size_t i = batch.from; i < batch.to; i += batch.step) selected.push_back(i);
  if (selected.empty())
    throw OptionError("--scenarios", "selects none of the " + std::to_string(all.size()) + " scenarios of " +
                                         batch.file);
  for (std::size_t i : selected) {
    const io::Scenario& sc = all[i];
    if (sc.map_width != map.grid.width || sc.map_height != map.grid.height)
      throw InputError(batch.file + ": line " + std::to_string(sc.line) + ": the scenario's map is " +
                       std::to_string(sc.map_width) + " x " + std::to_string(sc.map_height) + " but " + map.source +
                       " is " + std::to_string(map.grid.width) + " x " + std::to_string(map.grid.height));
  }
  return selected;
}

}  // namespace

PlanResult plan_2d_batch(const PlanRequest& r) {
  const ScenarioBatchRequest& b = *r.batch;
  const auto scenarios = io::read_movingai_scenarios(b.file);
  PlanResult out;
  const Map2DSetup setup = setup_2d(r, out);
  search::GridSpace2D& space = *setup.space;
  const bool exact = exact_heuristic_for(r, space.vertex_count(), out);
  ScenarioBatchResult batch;
  batch.file = b.file;
  batch.total = scenarios.size();
  batch.from = std::min(b.from, scenarios.size());
  batch.to = std::min(b.to, scenarios.size());
  batch.step = b.step;
  batch.rule_difference = rule_difference(r, out);
  batch.comparable = batch.rule_difference.empty();
  const std::vector<std::size_t> ks = b.classes.empty() ? std::vector<std::size_t>{r.classes} : b.classes;
  const std::vector<std::size_t> selected = selected_scenarios(batch, scenarios, *setup.map);
  const search::ClassQuery base_query = make_query(r, setup.points.size());
  for (std::size_t n = 0; n < selected.size(); ++n) {
    const io::Scenario& sc = scenarios[selected[n]];
    const std::string blocked = blocked_reason(sc, *setup.map, out);
    double heuristic_seconds = 0;
    if (blocked.empty() && exact) {
      const auto t0 = std::chrono::steady_clock::now();
      space.use_exact_heuristic(space.vertex(sc.goal_x, sc.goal_y));
      heuristic_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    for (std::size_t k : ks) {
      if (r.progress) {
        char line[160];
        std::snprintf(line, sizeof line, "scenario %zu of %zu (line %zu, bucket %d, k %zu)", n + 1, selected.size(),
                      sc.line, sc.bucket, k);
        r.progress(line);
      }
      ScenarioRow row;
      if (blocked.empty()) {
        row = run_scenario(r, space, base_query, sc, k, batch.comparable, out);
        row.heuristic_seconds = heuristic_seconds;
      } else {
        row = scenario_row(sc, k);
        row.blocked = blocked;
      }
      batch.rows.push_back(std::move(row));
    }
  }
  for (std::size_t k : ks) batch.summary.push_back(summarise(batch, k));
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

}  // namespace hsig::tasks::plan_detail
