// A plan result as JSON (the schema in docs/schema/) and a scenario batch as CSV.  Uses the result types only.
#include "plan_parts.hpp"

namespace hsig::tasks::plan_detail {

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

}  // namespace hsig::tasks::plan_detail

namespace hsig::tasks {

using namespace plan_detail;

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

// Coordinates as the map kind gives them: integers for cells, reals for roadmaps.
json coordinates(const PlanResult& r, const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) {
    if (r.kind == MapKind::Roadmap)
      a.push_back(x);
    else
      a.push_back(static_cast<long long>(x));
  }
  return a;
}

// What the map kind adds: its size (and resolution and origin where it has a world frame), a roadmap's ends.
void add_map_json(json& j, const PlanResult& r) {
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
}

json skeleton_json(const PlanResult& r) {
  json sk;
  sk["source"] = r.skeleton_source;
  json checks = json::array();
  for (const auto& c : r.skeleton_checks)
    checks.push_back(json{{"name", c.name}, {"passed", c.passed}, {"skipped", c.skipped}, {"detail", c.detail}});
  sk["checks"] = checks;
  if (r.kind == MapKind::Map2D) sk["speckle"] = r.speckle;
  return sk;
}

json class_json(const PlanResult& r, const PlanClass& c) {
  json jc;
  jc["rank"] = c.rank;
  jc["cost"] = c.cost;
  jc["signature"] = search::to_dense(c.signature, r.obstacles);
  jc["signature_sparse"] = sparse_json(c.signature);
  json path = json::array();
  for (const auto& p : c.path) path.push_back(coordinates(r, p));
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
  return jc;
}

json frame_json(const PlanResult& r) {
  json ref = json::array();
  for (Eigen::Index i = 0; i < r.frame->reference.cols(); ++i)
    ref.push_back(std::vector<double>(r.frame->reference.col(i).data(),
                                      r.frame->reference.col(i).data() + r.frame->reference.rows()));
  return json{{"reference_path", ref},
              {"shadow_direction", kernel::shadow_direction(r.dimension, r.frame->direction)},
              {"reference_crossings", r.frame->reference_crossings}};
}

json collapse_json(const PlanResult& r) {
  const CollapseSummary& c = *r.collapse;
  json comps = json::array();
  for (std::size_t k = 0; k < c.component_goals.size(); ++k)
    comps.push_back(json{{"goal", coordinates(r, c.component_goals[k])}, {"vertices", c.component_sizes[k]}});
  return json{{"region", c.source},  {"mode", c.mode},       {"cost", c.cost},          {"vertices", c.vertices},
              {"components", comps}, {"lattice", c.lattice}, {"rank", c.lattice.size()}};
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
  add_map_json(j, r);
  if (r.connectivity) j["connectivity"] = *r.connectivity;
  add_inflate_json(j, r);
  if (r.unknown) j["unknown"] = json{{"treated_as", *r.unknown}, {"cells", r.unknown_count}};
  if (r.time_cost) j["time_cost"] = *r.time_cost;
  j["start"] = coordinates(r, r.start);
  j["goal"] = coordinates(r, r.goal);
  j["obstacles"] = r.obstacles;
  j["skeleton"] = skeleton_json(r);
  if (r.kind == MapKind::Map2D) {
    json pts = json::array();
    for (const auto& p : r.obstacle_points) pts.push_back(coordinates(r, p));
    j["representative_points"] = pts;
  }
  json classes = json::array();
  for (const auto& c : r.classes) classes.push_back(class_json(r, c));
  j["classes"] = classes;
  if (r.frame) j["signature_frame"] = frame_json(r);
  j["verification"] = verification_json(r.verification);
  if (r.classified_path) j["classified_path"] = true;
  if (r.collapse) j["collapse"] = collapse_json(r);
  if (r.classes.empty()) j["unreachable"] = r.unreachable;
  j["expanded"] = r.expanded;
  j["generated"] = r.generated;
  j["states"] = r.states;
  j["memory_bytes"] = r.memory_bytes;
  j["stopped_by"] = search::to_string(r.stop);
  j["seconds"] = r.seconds;
  return j;
}

}  // namespace hsig::tasks
