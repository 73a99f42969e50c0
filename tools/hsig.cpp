// The hsig command line: `signature` evaluates phi_S(W) (or linking matrices of loop collections), `generate`
// writes the parametric example chains.  Errors exit with status 2 and write nothing.
#include "hsig/io/atomic_file.hpp"
#include "hsig/io/bcc.hpp"
#include "hsig/io/chain_json.hpp"
#include "hsig/io/grid_map.hpp"
#include "hsig/io/grid_nd.hpp"
#include "hsig/io/svg.hpp"
#include "hsig/search/grid_space_2d.hpp"
#include "hsig/search/lifted_astar.hpp"
#include "hsig/search/roadmap.hpp"
#include "hsig/search/time_grid.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/kernel/linking.hpp"
#include "hsig/kernel/signature.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>
#include <unistd.h>

using nlohmann::json;

namespace {

json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json r = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) r.push_back(m(i, j));
    rows.push_back(r);
  }
  return rows;
}

void emit(const json& j, const std::string& out_path) {
  const std::string text = j.dump(2) + "\n";
  if (out_path.empty())
    std::cout << text;
  else
    hsig::io::write_file_atomic(out_path, text);
}

// The paper's section 6.1 example: S the 2-torus (r = 0.8, R_T = 1.6), W the spheres omega(1), omega(2), omega'(1).
void paper_example(hsig::Chain& S, hsig::Chain& W) {
  S.dimension = W.dimension = 5;
  S.components = {hsig::paper5d_torus()};
  W.components = {hsig::paper5d_sphere(1.0), hsig::paper5d_sphere(2.0), hsig::paper5d_sphere(std::sqrt(2.0), 1.0)};
  W.components[0].name = "omega(1)";
  W.components[1].name = "omega(2)";
  W.components[2].name = "omega'(1)";
}

int run_signature(const std::string& s_path, const std::string& w_path, const std::string& method, double tol,
                  std::size_t max_pieces, int bcc_samples, double theta, const std::string& out) {
  const auto t0 = std::chrono::steady_clock::now();
  json j;
  if (!w_path.empty() && s_path.empty()) {
    // A loop collection against itself: the linking matrix.
    const bool bcc = w_path.size() > 4 && w_path.compare(w_path.size() - 4, 4, ".bcc") == 0;
    hsig::Chain W;
    hsig::LinkingResult r;
    std::string used = method == "auto" ? "exact" : method;
    if (bcc && bcc_samples == 0) {
      // Sampling chosen so that doubling it changes no linking number (exact counts decide).
      auto conv = hsig::io::bcc_linking_converged(hsig::io::read_bcc(w_path), w_path);
      W.dimension = 3;
      W.components = std::move(conv.loops);
      j["bcc_samples"] = conv.samples;
      j["bcc_samples_tried"] = conv.tried;
      if (used == "exact") r = conv.linking;
    } else {
      W = hsig::io::read_chain_any(w_path, bcc_samples == 0 ? 4 : bcc_samples);
      if (bcc) j["bcc_samples"] = bcc_samples;
    }
    if (W.dimension != 3) throw hsig::InputError(w_path + ": linking matrices need loops in R^3");
    if (used == "exact") {
      if (r.matrix.size() == 0) r = hsig::linking_matrix_exact(W.components);
    } else if (used == "closed-form")
      r = hsig::linking_matrix_direct(W.components);
    else if (used == "barnes-hut")
      r = hsig::linking_matrix_barnes_hut(W.components, theta);
    else
      throw hsig::InputError("linking matrices take --method auto, exact, closed-form or barnes-hut, not '" + method + "'");
    std::size_t segments = 0;
    for (const auto& c : W.components) segments += c.simplex_count();
    j["dimension"] = 3;
    j["N"] = 2;
    j["method"] = used;
    j["loops"] = W.components.size();
    j["segments"] = segments;
    j["phi"] = matrix_json(r.matrix);
    Eigen::MatrixXd rounded = r.matrix.array().round();
    j["integer"] = matrix_json(rounded);
    j["max_deviation"] = (r.matrix - rounded).cwiseAbs().maxCoeff();
    if (used == "barnes-hut") j["error_bound"] = r.error_bound;
    json nz = json::array();
    for (Eigen::Index a = 0; a < rounded.rows(); ++a)
      for (Eigen::Index b = a + 1; b < rounded.cols(); ++b)
        if (rounded(a, b) != 0) nz.push_back({a, b, static_cast<long>(rounded(a, b))});
    j["nonzero"] = nz;
  } else {
    hsig::Chain S, W;
    std::string s_name = s_path, w_name = w_path;
    if (s_path.empty() && w_path.empty()) {
      paper_example(S, W);
      s_name = "paper torus";
      w_name = "paper spheres";
      j["example"] = "paper section 6.1: D = 5, N = 3, torus r = 0.8, R_T = 1.6";
    } else {
      if (s_path.empty() || w_path.empty()) throw hsig::InputError("give both --singular and --cycle (or neither)");
      S = hsig::io::read_chain_any(s_path, bcc_samples == 0 ? 4 : bcc_samples);
      W = hsig::io::read_chain_any(w_path, bcc_samples == 0 ? 4 : bcc_samples);
    }
    hsig::SignatureOptions opt;
    opt.method = hsig::method_from_string(method);
    opt.tolerance = tol;
    opt.max_pieces = max_pieces;
    if (::isatty(2)) opt.progress = [](const std::string& s) { std::fprintf(stderr, "\rhsig signature: %s   ", s.c_str()); };
    const hsig::SignatureResult r = hsig::signature(S, W, opt, s_name, w_name);
    if (opt.progress) std::fprintf(stderr, "\n");
    j["dimension"] = r.dimension;
    j["N"] = r.N;
    bool uniform = true;
    for (auto m : r.row_method) uniform = uniform && m == r.row_method.front();
    if (uniform) {
      j["method"] = hsig::to_string(r.row_method.front());
    } else {
      j["method"] = "mixed";
      json per = json::array();
      for (auto m : r.row_method) per.push_back(hsig::to_string(m));
      j["row_methods"] = per;
    }
    json rows = json::array(), cols = json::array();
    for (const auto& c : W.components) rows.push_back(c.name);
    for (const auto& c : S.components) cols.push_back(c.name);
    j["rows"] = rows;
    j["columns"] = cols;
    j["phi"] = matrix_json(r.phi);
    j["error_estimate"] = matrix_json(r.error_estimate);
    json integer = json::array();
    double max_dev = 0;
    bool any_closed = false;
    for (Eigen::Index i = 0; i < r.phi.rows(); ++i) {
      if (!r.closed[i]) {
        integer.push_back(nullptr);
        continue;
      }
      any_closed = true;
      json row = json::array();
      for (Eigen::Index k = 0; k < r.phi.cols(); ++k) {
        const double v = std::round(r.phi(i, k));
        row.push_back(static_cast<long long>(v));
        max_dev = std::max(max_dev, std::abs(r.phi(i, k) - v));
      }
      integer.push_back(row);
    }
    json closed = json::array();
    for (bool c : r.closed) closed.push_back(c);
    j["closed"] = closed;
    if (any_closed) {
      j["integer"] = integer;
      j["max_deviation"] = max_dev;
    }
    if (r.evaluations) j["evaluations"] = r.evaluations;
  }
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  emit(j, out);
  return 0;
}

std::vector<double> parse_vector(const std::string& s, const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(tok, &used));
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw hsig::InputError(what + ": '" + tok + "' is not a number");
    }
  }
  return v;
}

int run_generate(const std::string& kind, int n, int m, double radius, double R, bool R_given, double r, bool r_given,
                 int p, int q, int D,
                 const std::string& center_s, const std::string& axes_s, double shift, bool parameter_order,
                 bool reverse, const std::string& out) {
  hsig::Chain ch;
  Eigen::VectorXd center;
  auto need_center = [&](int dim) {
    center = Eigen::VectorXd::Zero(dim);
    if (!center_s.empty()) {
      auto c = parse_vector(center_s, "--center");
      if (static_cast<int>(c.size()) != dim)
        throw hsig::InputError("--center needs " + std::to_string(dim) + " coordinates");
      for (int i = 0; i < dim; ++i) center(i) = c[i];
    }
  };
  std::vector<int> axes;
  if (!axes_s.empty())
    for (double a : parse_vector(axes_s, "--axes")) axes.push_back(static_cast<int>(a));
  auto axes_or = [&](std::vector<int> def, int dim) {
    auto a = axes.empty() ? def : axes;
    if (a.size() != def.size()) throw hsig::InputError("--axes needs " + std::to_string(def.size()) + " entries");
    for (int x : a)
      if (x < 0 || x >= dim) throw hsig::InputError("--axes entry " + std::to_string(x) + " outside 0.." + std::to_string(dim - 1));
    return a;
  };
  if (kind == "circle") {
    ch.dimension = D;
    need_center(D);
    auto a = axes_or({0, 1}, D);
    ch.components.push_back(hsig::polygon_circle(D, n, radius, center, a[0], a[1]));
  } else if (kind == "point") {
    ch.dimension = D;
    need_center(D);
    ch.components.push_back(hsig::point_cycle(center));
  } else if (kind == "torus-knot") {
    ch.dimension = 3;
    ch.components.push_back(hsig::torus_knot(p, q, n, R, r));
  } else if (kind == "hopf") {
    ch = hsig::hopf_link(n);
  } else if (kind == "whitehead") {
    ch = hsig::whitehead_link(n);
  } else if (kind == "borromean") {
    ch = hsig::borromean_rings(n);
  } else if (kind == "sphere") {
    ch.dimension = D;
    need_center(D);
    auto a = axes_or({0, 1, 2}, D);
    ch.components.push_back(hsig::sphere_surface(D, radius, center, {a[0], a[1], a[2]}, n, m, parameter_order));
  } else if (kind == "torus") {
    ch.dimension = D;
    need_center(D);
    auto a = axes_or({0, 1, 2}, D);
    ch.components.push_back(hsig::torus_surface(D, R, r, center, {a[0], a[1], a[2]}, n, m, !parameter_order));
  } else if (kind == "paper5d-sphere") {
    ch.dimension = 5;
    ch.components.push_back(hsig::paper5d_sphere(radius, shift, n, m));
  } else if (kind == "paper5d-torus") {
    ch.dimension = 5;
    // The paper's radii unless given: r = 0.8, R_T = 1.6.
    ch.components.push_back(hsig::paper5d_torus(r_given ? r : 0.8, R_given ? R : 1.6, n, m));
  } else {
    throw hsig::InputError("unknown kind '" + kind +
                           "' (circle, point, torus-knot, hopf, whitehead, borromean, sphere, torus, paper5d-sphere, "
                           "paper5d-torus)");
  }
  if (reverse)
    for (auto& c : ch.components) c = hsig::negated(c);
  hsig::validate(ch, "generated " + kind);
  hsig::io::write_chain_json(out, ch);
  return 0;
}


// The embedded default map: 200 x 200, a rectangle and a disk between start (10, 100) and goal (190, 100).
hsig::io::GridMap2D demo_map() {
  hsig::io::GridMap2D m;
  m.source = "embedded demo map (200 x 200, two obstacles)";
  m.grid.width = m.grid.height = 200;
  m.grid.occupied.assign(200 * 200, 0);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const bool rect = x >= 60 && x < 90 && y >= 40 && y < 150;
      const bool disk = (x - 140) * (x - 140) + (y - 110) * (y - 110) < 25 * 25;
      m.grid.occupied[y * 200 + x] = rect || disk;
    }
  return m;
}

std::pair<int, int> parse_point(const std::string& s, const hsig::io::GridMap2D& m, const std::string& what) {
  const auto v = parse_vector(s, what);
  if (v.size() != 2) throw hsig::InputError(what + ": expected X,Y");
  int x, y;
  if (m.world_coordinates) {
    if (!m.world_to_cell(v[0], v[1], &x, &y))
      throw hsig::InputError(what + " (" + s + ") is outside the map " + m.source);
  } else {
    if (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]))
      throw hsig::InputError(what + ": cell coordinates must be integers");
    x = static_cast<int>(v[0]);
    y = static_cast<int>(v[1]);
    if (x < 0 || y < 0 || x >= m.grid.width || y >= m.grid.height)
      throw hsig::InputError(what + " (" + s + ") is outside the " + std::to_string(m.grid.width) + " x " +
                             std::to_string(m.grid.height) + " map " + m.source);
  }
  if (m.grid.at(x, y))
    throw hsig::InputError(what + " (" + s + ") is inside an obstacle of " + m.source);
  return {x, y};
}

std::vector<std::int64_t> parse_signature(const std::string& s, std::size_t m, const std::string& what) {
  std::vector<std::int64_t> out;
  for (double d : parse_vector(s, what)) out.push_back(static_cast<std::int64_t>(d));
  if (out.size() != m)
    throw hsig::InputError(what + ": a signature needs " + std::to_string(m) + " entries (one per obstacle)");
  return out;
}

struct PlanArgs {
  std::string map, start, goal, skeleton, json_out, svg_out, target, blocked, heuristic = "exact", polylines,
      signatures = "exact", target_path;
  bool phi = false;
  double time_cost = 0.1;
  std::size_t classes = 1, max_expansions = 200000000, max_states = 200000000;
  int connectivity = 0;  // 0: the full Chebyshev neighbourhood (8 in 2-D, 26 in 3-D, ...)
  int threads = 0;       // 0: edge signatures on first use
  double max_cost_factor = INFINITY, max_cost = INFINITY, weight = 1.0;
};




// Real-valued phi of each class's path (an open 1-chain) against each skeleton component, from the kernel's
// closed forms or quadrature: the paper's signature, reported next to the exact integer class labels.
json path_phi(const std::vector<std::vector<double>>& points, const hsig::Chain& skeleton) {
  hsig::Component w = hsig::make_component(skeleton.dimension, 1, "path");
  for (const auto& p : points) w.add_vertex(Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size())));
  for (int i = 0; i + 1 < static_cast<int>(points.size()); ++i) w.add_simplex({i, i + 1});
  if (w.simplex_count() == 0) return json::array();
  hsig::Chain W;
  W.dimension = skeleton.dimension;
  W.components = {w};
  hsig::SignatureOptions opt;
  opt.tolerance = 1e-9;
  opt.check_contact = false;  // the search's exact signatures have already shown the path misses the skeleton
  const auto r = hsig::signature(skeleton, W, opt, "skeleton", "path");
  return std::vector<double>(r.phi.data(), r.phi.data() + r.phi.size());
}

// rank, cost and dense signature of one class: the start of every class object `plan` prints.
json class_json(const hsig::search::ClassPath<std::uint32_t>& c, const hsig::search::SignatureTable& table,
                std::size_t obstacles) {
  json jc;
  jc["rank"] = c.rank;
  jc["cost"] = c.cost;
  jc["signature"] = table.dense(c.signature, obstacles);
  return jc;
}

// Per-class JSON for grid-like spaces: rank, cost, signature, path of cells (and phi on request); the cell-centre
// polylines go to *lines.
template <class CellOf>
json grid_classes_json(const hsig::search::SearchResult<std::uint32_t>& r, const hsig::search::SignatureTable& table,
                       const hsig::Chain& skeleton, CellOf cell_of, bool with_phi,
                       std::vector<std::vector<std::vector<double>>>* lines) {
  json classes = json::array();
  for (const auto& c : r.classes) {
    json jc = class_json(c, table, skeleton.components.size());
    json path = json::array();
    std::vector<std::vector<double>> line;
    for (auto v : c.path) {
      const std::vector<int> cell = cell_of(v);
      path.push_back(cell);
      std::vector<double> p(cell.begin(), cell.end());
      for (auto& x : p) x += 0.5;
      line.push_back(p);
    }
    jc["path"] = path;
    if (with_phi) jc["phi"] = path_phi(line, skeleton);
    classes.push_back(jc);
    lines->push_back(line);
  }
  return classes;
}

// The search statistics every `plan` result carries, and the unreachable-goal report.
void add_search_stats(json& j, const hsig::search::SearchResult<std::uint32_t>& r) {
  const bool unreachable = r.classes.empty() && r.stop == hsig::search::StopReason::Exhausted;
  if (r.classes.empty()) j["unreachable"] = unreachable;
  j["expanded"] = r.expanded;
  j["generated"] = r.generated;
  j["states"] = r.states;
  j["stopped_by"] = hsig::search::to_string(r.stop);
  j["seconds"] = r.seconds;
  if (::isatty(2) && r.expanded >= 0x10000) std::fprintf(stderr, "\n");  // ends the progress line
  if (unreachable) std::cerr << "hsig plan: the goal is unreachable from the start\n";
}

hsig::search::ClassQuery query_of(const PlanArgs& a) {
  hsig::search::ClassQuery query;
  query.k = a.classes;
  query.heuristic_weight = a.weight;
  return query;
}

// --heuristic: "exact" (the base graph's cost-to-go) or the geometric bound ("octile" on 2-D maps, "euclidean"
// elsewhere; either name is accepted for either).
bool exact_heuristic(const PlanArgs& a) {
  if (a.heuristic == "exact") return true;
  if (a.heuristic == "octile" || a.heuristic == "euclidean") return false;
  throw hsig::InputError("--heuristic must be exact, octile or euclidean, not '" + a.heuristic + "'");
}

// A status line for long searches on a terminal (bounded by --max-expansions, --max-states, --max-cost[-factor]).
void show_search_progress(bool tty, const hsig::search::SearchProgress& p) {
  if (tty)
    std::fprintf(stderr, "\rhsig plan: %zu expanded, %zu states, %zu classes, f %.3f   ", p.expanded, p.states,
                 p.classes, p.f);
}

// Options of the chain-file spaces (D-dimensional grids, time grids, roadmaps).
hsig::search::BaseGraphOptions base_options(const PlanArgs& a) {
  hsig::search::BaseGraphOptions o;
  o.exact_heuristic = exact_heuristic(a);
  o.signatures = hsig::search::edge_signature_kind_from_string(a.signatures);
  o.precompute_threads = a.threads;
  const bool tty = ::isatty(2);
  o.progress = [tty](const hsig::search::SearchProgress& p) { show_search_progress(tty, p); };
  return o;
}

hsig::search::SearchBounds bounds_of(const PlanArgs& a) {
  hsig::search::SearchBounds bounds;
  bounds.max_expansions = a.max_expansions;
  bounds.max_cost_factor = a.max_cost_factor;
  bounds.max_cost = a.max_cost;
  bounds.max_states = a.max_states;
  return bounds;
}

std::vector<int> parse_cell(const std::string& s, const hsig::search::GridND& g, const std::string& what) {
  std::vector<int> c;
  for (double d : parse_vector(s, what)) {
    if (d != std::floor(d)) throw hsig::InputError(what + ": cell coordinates must be integers");
    c.push_back(static_cast<int>(d));
  }
  if (c.size() != g.shape.size())
    throw hsig::InputError(what + ": the grid is " + std::to_string(g.shape.size()) + "-dimensional");
  return c;
}

// The skeleton chain of --skeleton for a map of dimension D; `what` names the map kind in the message.
hsig::Chain load_skeleton(const PlanArgs& a, int D, const std::string& what) {
  if (a.skeleton.empty()) throw hsig::InputError(a.map + ": " + what + " maps need --skeleton (a (D-2)-cycle chain file)");
  hsig::Chain skeleton = hsig::io::read_chain_any(a.skeleton);
  if (skeleton.dimension != D)
    throw hsig::InputError(a.skeleton + ": the skeleton is in R^" + std::to_string(skeleton.dimension) + " but the " +
                           what + " " + a.map + " is in R^" + std::to_string(D));
  return skeleton;
}

// D-dimensional grid maps (grid JSON) with a skeleton chain file.
int run_plan_nd(const PlanArgs& a) {
  const hsig::search::GridND grid = hsig::io::read_grid_json(a.map);
  const int D = static_cast<int>(grid.shape.size());
  const hsig::Chain skeleton = load_skeleton(a, D, "grid");
  for (const auto& c : skeleton.components)
    if (c.simplex_order != D - 1)
      throw hsig::InputError(a.skeleton + ": component '" + c.name + "' is not made of (D-2)-simplices");
  int full = 1;
  for (int d = 0; d < D; ++d) full *= 3;
  --full;
  if (a.connectivity != 0 && a.connectivity != 2 * D && a.connectivity != full)
    throw hsig::InputError("--connectivity must be " + std::to_string(2 * D) + " or " + std::to_string(full) +
                           " on a " + std::to_string(D) + "-dimensional grid");
  const bool chebyshev = a.connectivity == 0 || a.connectivity == full;
  const auto start = parse_cell(a.start, grid, "--start"), goal = parse_cell(a.goal, grid, "--goal");
  const hsig::search::ClassQuery query = query_of(a);
  const hsig::search::SearchBounds bounds = bounds_of(a);
  hsig::search::SignatureTable table;
  std::unique_ptr<hsig::search::GridSpaceND> space;
  const auto r = hsig::search::lifted_astar_grid(grid, skeleton, chebyshev, 1.0, start, goal, query, bounds, table, &space,
                                                 base_options(a));
  json j;
  j["map"] = a.map;
  j["shape"] = grid.shape;
  j["start"] = start;
  j["goal"] = goal;
  j["obstacles"] = skeleton.components.size();
  std::vector<std::vector<std::vector<double>>> lines;
  j["classes"] = grid_classes_json(r, table, skeleton, [&](std::uint32_t v) { return space->cell(v); }, a.phi, &lines);
  add_search_stats(j, r);
  if (!a.polylines.empty()) hsig::io::write_polylines(a.polylines, lines);
  emit(j, a.json_out);
  return 0;
}

// GraphML roadmaps: start and goal are vertex coordinates (the nearest vertex is taken) or "#i" vertex indices.
int run_plan_roadmap(const PlanArgs& a) {
  const hsig::search::Roadmap map = hsig::search::read_graphml_roadmap(a.map);
  const hsig::Chain skeleton = load_skeleton(a, map.dimension, "roadmap");
  auto pick = [&](const std::string& s, const std::string& what) -> std::uint32_t {
    if (!s.empty() && s[0] == '#') {
      const long i = std::stol(s.substr(1));
      if (i < 0 || i >= map.coords.cols()) throw hsig::InputError(what + ": no vertex " + s);
      return static_cast<std::uint32_t>(i);
    }
    const auto v = parse_vector(s, what);
    if (static_cast<int>(v.size()) != map.dimension)
      throw hsig::InputError(what + ": the roadmap is in R^" + std::to_string(map.dimension));
    Eigen::VectorXd p(map.dimension);
    for (int d = 0; d < map.dimension; ++d) p(d) = v[d];
    std::uint32_t best = 0;
    for (Eigen::Index i = 1; i < map.coords.cols(); ++i)
      if ((map.coords.col(i) - p).squaredNorm() < (map.coords.col(best) - p).squaredNorm()) best = static_cast<std::uint32_t>(i);
    return best;
  };
  const std::uint32_t s = pick(a.start, "--start"), g = pick(a.goal, "--goal");
  const hsig::search::ClassQuery query = query_of(a);
  const hsig::search::SearchBounds bounds = bounds_of(a);
  hsig::search::SignatureTable table;
  const auto r = hsig::search::lifted_astar_roadmap(map, skeleton, s, g, query, bounds, table, base_options(a));
  json j;
  j["map"] = a.map;
  j["dimension"] = map.dimension;
  j["vertices"] = map.coords.cols();
  j["edges"] = map.edges.size();
  j["start_vertex"] = s;
  j["goal_vertex"] = g;
  json classes = json::array();
  for (const auto& c : r.classes) {
    json jc = class_json(c, table, skeleton.components.size());
    json path = json::array(), ids = json::array();
    for (auto v : c.path) {
      ids.push_back(v);
      path.push_back(std::vector<double>(map.coords.col(v).data(), map.coords.col(v).data() + map.dimension));
    }
    jc["path"] = path;
    jc["vertices"] = ids;
    classes.push_back(jc);
  }
  j["classes"] = classes;
  add_search_stats(j, r);
  emit(j, a.json_out);
  return 0;
}

// Time-directed grids from a moving-obstacle description: start and goal are spatial cells (start at step 0, the
// goal at any step); the skeleton is a (D-2)-cycle in space-time (cell units, time last).
int run_plan_time(const PlanArgs& a) {
  const hsig::search::GridND grid = hsig::io::read_moving_obstacles_json(a.map);
  const int D = static_cast<int>(grid.shape.size());
  const hsig::Chain skeleton = load_skeleton(a, D, "space-time grid");
  hsig::search::GridND spatial;
  spatial.shape.assign(grid.shape.begin(), grid.shape.end() - 1);
  auto start = parse_cell(a.start, spatial, "--start"), goal = parse_cell(a.goal, spatial, "--goal");
  start.push_back(0);
  goal.push_back(0);
  hsig::search::SignatureTable table;
  std::unique_ptr<hsig::search::TimeGridSpace> space;
  const auto r = hsig::search::lifted_astar_time(grid, skeleton, a.time_cost, start, goal, query_of(a), bounds_of(a),
                                                 table, &space, base_options(a));
  json j;
  j["map"] = a.map;
  j["shape"] = grid.shape;
  j["time_cost"] = a.time_cost;
  j["obstacles"] = skeleton.components.size();
  std::vector<std::vector<std::vector<double>>> lines;
  // Paths are cells with the time step last.
  j["classes"] = grid_classes_json(r, table, skeleton, [&](std::uint32_t v) { return space->cell(v); }, a.phi, &lines);
  for (auto& jc : j["classes"]) jc["arrival_step"] = jc["path"].back().back();
  add_search_stats(j, r);
  if (!a.polylines.empty()) hsig::io::write_polylines(a.polylines, lines);
  emit(j, a.json_out);
  return 0;
}
int run_plan(const PlanArgs& a) {
  auto ends = [&](const char* s) {
    const std::string x(s);
    return a.map.size() > x.size() && a.map.compare(a.map.size() - x.size(), x.size(), x) == 0;
  };
  if (ends(".graphml") || ends(".dot") || ends(".gv")) return run_plan_roadmap(a);
  if (ends(".time.json")) return run_plan_time(a);
  if (a.map.size() > 5 && a.map.compare(a.map.size() - 5, 5, ".json") == 0) return run_plan_nd(a);
  const hsig::io::GridMap2D map = a.map.empty() ? demo_map() : hsig::io::read_map_any(a.map);
  const std::string start_s = a.start.empty() && a.map.empty() ? "10,100" : a.start;
  const std::string goal_s = a.goal.empty() && a.map.empty() ? "190,100" : a.goal;
  if (start_s.empty() || goal_s.empty()) throw hsig::InputError("--start and --goal are required with --map");
  const auto start = parse_point(start_s, map, "--start");
  const auto goal = parse_point(goal_s, map, "--goal");
  const int connectivity = a.connectivity == 0 ? 8 : a.connectivity;
  if (connectivity != 4 && connectivity != 8) throw hsig::InputError("--connectivity must be 4 or 8 on 2-D maps");
  std::vector<std::pair<int, int>> points;
  if (!a.skeleton.empty()) {
    const hsig::Chain sk = hsig::io::read_chain_any(a.skeleton);
    if (sk.dimension != 2)
      throw hsig::InputError(a.skeleton + ": the skeleton is in R^" + std::to_string(sk.dimension) +
                             " but the map is 2-D");
    for (const auto& c : sk.components) {
      if (c.simplex_order != 1) throw hsig::InputError(a.skeleton + ": 2-D skeleta are points (0-simplices)");
      const int x = static_cast<int>(std::floor(c.vertices(0, 0))), y = static_cast<int>(std::floor(c.vertices(1, 0)));
      if (x < 0 || y < 0 || x >= map.grid.width || y >= map.grid.height || !map.grid.at(x, y))
        throw hsig::InputError(a.skeleton + ": component '" + c.name + "' is not inside an obstacle cell");
      points.emplace_back(x, y);
    }
  } else {
    points = hsig::search::representative_cells(map.grid);
  }
  hsig::search::SignatureTable table;
  hsig::search::GridSpace2D space(map.grid, points, table, connectivity == 8, map.resolution);
  if (a.signatures != "exact")
    throw hsig::InputError("--signatures " + a.signatures + ": 2-D maps use the exact column-ray signatures; give the "
                           "map as a grid JSON with a --skeleton of points for phi signatures");
  if (exact_heuristic(a)) space.use_exact_heuristic(space.vertex(goal.first, goal.second));
  hsig::search::ClassQuery query = query_of(a);
  auto intern_dense = [&](const std::vector<std::int64_t>& d) {
    hsig::search::SparseSignature s;
    for (std::size_t k = 0; k < d.size(); ++k)
      if (d[k]) s.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::int32_t>(d[k]));
    return table.intern(s);
  };
  auto split = [](const std::string& s) {
    std::vector<std::string> parts;
    std::stringstream ss(s);
    std::string p;
    while (std::getline(ss, p, ';'))
      if (!p.empty()) parts.push_back(p);
    return parts;
  };
  for (const auto& p : split(a.target)) query.target.insert(intern_dense(parse_signature(p, points.size(), "--target")));
  if (!a.target_path.empty()) {
    // The class of a given path: its cells must be adjacent, free, start at --start and end at --goal.
    std::vector<std::pair<int, int>> cells;
    for (const auto& p : split(a.target_path)) {
      const auto v = parse_vector(p, "--target-path");
      if (v.size() != 2) throw hsig::InputError("--target-path: cells are X,Y");
      cells.emplace_back(static_cast<int>(v[0]), static_cast<int>(v[1]));
    }
    if (cells.size() < 2 || cells.front() != start || cells.back() != goal)
      throw hsig::InputError("--target-path must run from --start to --goal");
    std::uint32_t sig = hsig::search::SignatureTable::kZero;
    for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
      const auto [x1, y1] = cells[i];
      const auto [x2, y2] = cells[i + 1];
      bool adjacent = false;
      space.for_each_neighbor(space.vertex(x1, y1), [&](std::uint32_t u, double, std::uint32_t) {
        adjacent = adjacent || u == space.vertex(x2, y2);
      });
      if (!space.free(x1, y1) || !adjacent)
        throw hsig::InputError("--target-path: the move " + std::to_string(i + 1) + " is not a legal move on the map");
      sig = table.apply(sig, space.move_increment(x1, y1, x2, y2));
    }
    query.target.insert(sig);
  }
  for (const auto& p : split(a.blocked)) query.blocked.insert(intern_dense(parse_signature(p, points.size(), "--block")));
  const hsig::search::SearchBounds bounds = bounds_of(a);
  const bool tty = ::isatty(2);
  struct Progress {
    bool tty;
    void class_found(const hsig::search::ClassPath<std::uint32_t>& c) {
      if (tty) std::fprintf(stderr, "\rhsig plan: class %zu found, cost %.3f   ", c.rank, c.cost);
    }
    void progress(const hsig::search::SearchProgress& p) { show_search_progress(tty, p); }
  } progress{tty};
  const auto r = hsig::search::lifted_astar(space, table, space.vertex(start.first, start.second),
                                            space.vertex(goal.first, goal.second), query, bounds, progress);
  if (tty) std::fprintf(stderr, "\n");
  json j;
  j["map"] = map.source;
  j["width"] = map.grid.width;
  j["height"] = map.grid.height;
  j["resolution"] = map.resolution;
  j["connectivity"] = connectivity;
  j["heuristic"] = a.heuristic;
  j["start"] = {start.first, start.second};
  j["goal"] = {goal.first, goal.second};
  json pts = json::array();
  for (const auto& [x, y] : points) pts.push_back({x, y});
  j["representative_points"] = pts;
  j["obstacles"] = points.size();
  json classes = json::array();
  std::vector<hsig::io::SvgPath> svg_paths;
  for (const auto& c : r.classes) {
    json jc = class_json(c, table, points.size());
    json path = json::array(), world = json::array();
    hsig::io::SvgPath sp;
    for (auto v : c.path) {
      const int x = space.x_of(v), y = space.y_of(v);
      path.push_back({x, y});
      sp.cells.emplace_back(x, y);
      if (map.world_coordinates) {
        double wx, wy;
        map.cell_to_world(x, y, &wx, &wy);
        world.push_back({wx, wy});
      }
    }
    jc["path"] = path;
    if (map.world_coordinates) jc["path_world"] = world;
    if (a.phi) {
      hsig::Chain sk;
      sk.dimension = 2;
      for (const auto& [px, py] : points) sk.components.push_back(hsig::point_cycle(Eigen::Vector2d(px + 0.5, py + 0.5)));
      std::vector<std::vector<double>> centres;
      for (const auto& [x, y] : sp.cells) centres.push_back({x + 0.5, y + 0.5});
      if (!sk.components.empty()) jc["phi"] = path_phi(centres, sk);
    }
    sp.label = "class " + std::to_string(c.rank) + ", cost " + std::to_string(c.cost);
    svg_paths.push_back(std::move(sp));
    classes.push_back(jc);
  }
  j["classes"] = classes;
  add_search_stats(j, r);
  if (!a.svg_out.empty())
    hsig::io::write_file_atomic(a.svg_out, hsig::io::grid_paths_svg(map.grid, points, svg_paths, start, goal));
  emit(j, a.json_out);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hsig: homology-class invariants of cycles in punctured Euclidean spaces"};
  app.require_subcommand(1);

  auto* sig = app.add_subcommand("signature", "phi_S(W) for chain files; without inputs, the paper's 5-D example; "
                                              "with --cycle LOOPS only, the linking matrix of the loops");
  std::string s_path, w_path, method = "auto", out;
  double tol = 1e-9, theta = 0.5;
  int bcc_samples = 0;
  std::size_t max_pieces = 4000000;
  sig->add_option("--singular,-s", s_path, "skeleton chain S (JSON chain file, OBJ)");
  sig->add_option("--cycle,-w", w_path, "cycle chain W (JSON chain file, OBJ, BCC loops)");
  sig->add_option("--method,-m", method, "auto | exact | closed-form | quadrature (loops: barnes-hut too)");
  sig->add_option("--tolerance,-t", tol, "quadrature target for each entry's error estimate")->check(CLI::PositiveNumber);
  sig->add_option("--max-pieces", max_pieces, "quadrature budget of simplex-pair pieces per entry");
  sig->add_option("--bcc-samples", bcc_samples,
                  "points per spline span when sampling BCC curves (0: the coarsest whose doubling changes no "
                  "linking number)")->check(CLI::NonNegativeNumber);
  sig->add_option("--theta", theta, "Barnes–Hut opening ratio")->check(CLI::Range(1e-3, 0.99));
  sig->add_option("--json,-o", out, "write the JSON result here (atomically) instead of standard output");

  auto* gen = app.add_subcommand("generate", "write a parametric example chain");
  std::string kind, gout, center_s, axes_s;
  int n = 64, m = 32, p = 2, q = 3, D = 3;
  double radius = 1.0, R = 2.0, r = 1.0, shift = 0.0;
  bool parameter_order = false, reverse = false;
  gen->add_option("kind", kind, "circle, point, torus-knot, hopf, whitehead, borromean, sphere, torus, "
                                "paper5d-sphere, paper5d-torus")->required();
  gen->add_option("-o,--output", gout, "output chain file (JSON)")->required();
  gen->add_option("-n", n, "segments (first grid resolution)")->check(CLI::Range(3, 1 << 22));
  gen->add_option("-m", m, "second grid resolution (surfaces)")->check(CLI::Range(3, 1 << 22));
  gen->add_option("--radius", radius, "radius (circle, sphere, paper5d-sphere R_C)");
  auto* R_opt = gen->add_option("--R", R, "major radius (torus, torus knot: default 2; paper5d-torus R_T: 1.6)");
  auto* r_opt = gen->add_option("--r", r, "minor radius (default 1; paper5d-torus: 0.8)");
  gen->add_option("--p", p, "torus knot: turns about the z axis");
  gen->add_option("--q", q, "torus knot: turns about the core circle");
  gen->add_option("--dimension,-D", D, "ambient dimension")->check(CLI::Range(2, 16));
  gen->add_option("--center", center_s, "centre, comma separated");
  gen->add_option("--axes", axes_s, "coordinate axes of the plane / 3-space, comma separated");
  gen->add_option("--shift", shift, "paper5d-sphere: x5 offset");
  gen->add_flag("--parameter-order", parameter_order, "surfaces: orient by parameter order instead of outward");
  gen->add_flag("--reverse", reverse, "reverse the orientation");

  auto* plan = app.add_subcommand("plan", "least-cost paths in the k best homology classes on a 2-D map "
                                         "(without --map: the embedded 200 x 200 demo)");
  PlanArgs pa;
  plan->add_option("--map", pa.map, "map: MovingAI .map, .pgm, .png, ROS .yaml, a D-dimensional grid .json, moving obstacles .time.json, or a .graphml/.dot roadmap");
  plan->add_option("--start", pa.start, "X,Y (cells; world coordinates for YAML maps)");
  plan->add_option("--goal", pa.goal, "X,Y (cells; world coordinates for YAML maps)");
  plan->add_option("--classes,-k", pa.classes, "number of homology classes")->check(CLI::PositiveNumber);
  plan->add_option("--connectivity", pa.connectivity, "4 or 8 in 2-D; 2D or 3^D - 1 on D-dimensional grids");
  plan->add_option("--polylines", pa.polylines, "D-dimensional grids: write the paths as .obj or .ply polylines");
  plan->add_option("--skeleton", pa.skeleton, "chain file of representative points instead of automatic ones");
  plan->add_option("--json", pa.json_out, "write the JSON result here (atomically) instead of standard output");
  plan->add_option("--svg", pa.svg_out, "write an SVG picture of the classes");
  plan->add_option("--max-expansions", pa.max_expansions, "bound on expanded states");
  plan->add_option("--max-states", pa.max_states, "bound on stored states (memory)");
  plan->add_option("--max-cost-factor", pa.max_cost_factor, "stop beyond this factor over the shortest path's cost");
  plan->add_option("--max-cost", pa.max_cost, "stop beyond this path cost (absolute)")->check(CLI::PositiveNumber);
  plan->add_option("--weight", pa.weight, "heuristic weight (weighted A*; 1 is optimal)")->check(CLI::Range(1.0, 100.0));
  plan->add_option("--heuristic", pa.heuristic,
                   "exact (cost-to-go of the base graph, one backward Dijkstra; the default) or octile / euclidean "
                   "(the geometric bound: octile, Manhattan when 4-connected, on 2-D maps, Euclidean elsewhere)");
  plan->add_option("--signatures", pa.signatures,
                   "edge signatures of grid JSON, time and roadmap maps: exact (shadow crossings; the default) or phi "
                   "(real-valued phi of edge triangles from the kernel's closed forms / quadrature, rounded)");
  plan->add_option("--threads", pa.threads,
                   "label all edges up front on this many threads (grid JSON, time and roadmap maps; 0: on first use)")
      ->check(CLI::Range(0, 256));
  plan->add_option("--target", pa.target, "only these classes: signatures 's1,s2,...' separated by ';'");
  plan->add_option("--time-cost", pa.time_cost, "time-directed maps (.time.json): cost added to every step");
  plan->add_flag("--phi", pa.phi, "also report each class path's real-valued phi (closed forms or quadrature)");
  plan->add_option("--target-path", pa.target_path, "2-D maps: only the class of this path, cells 'x,y;x,y;...'");
  plan->add_option("--block", pa.blocked, "never these classes: signatures separated by ';'");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*sig) return run_signature(s_path, w_path, method, tol, max_pieces, bcc_samples, theta, out);
    if (*plan) return run_plan(pa);
    if (*gen)
      return run_generate(kind, n, m, radius, R, R_opt->count() > 0, r, r_opt->count() > 0, p, q, D, center_s, axes_s,
                          shift, parameter_order, reverse, gout);
  } catch (const hsig::InputError& e) {
    std::cerr << "hsig: error: " << e.what() << "\n";
    return 2;
  } catch (const hsig::DegenerateGeometry& e) {
    std::cerr << "hsig: degenerate geometry: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hsig: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
