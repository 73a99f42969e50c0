// 3-D search at the scale of voxel maps: the lifted A* for 10 classes on 64^3, 128^3 and 256^3 scenes (two rings, a
// floor-to-ceiling pillar, an arch on the floor, a trefoil-knotted tube; 26-connected, the box rule) against plain
// A* on the same grid, with the same exact cost-to-go heuristic, move rule and radix open list, without
// whole-graph initialisation; measured in the same run, and each lifted run's ratio also against the plain A* timed
// right before and after it (`search_over_paired_plain`).  Edge labels by the shadow's cells (ShadowCells, the
// default) and by the per-edge shadow index (the earlier route): the costs of every class are
// compared between the routes, and every class path is checked: a chain of box-rule moves between free cells whose
// labels sum to the class's signature (`valid_paths`).  Also: the exact cost-to-go (one backward Dijkstra) on each
// grid, with its distances fetched ahead and without (CostToGo3D), and the skeleton.
// Run: build/bench/hsig_grid_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include "hsig/kernel/exact.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/kernel/large_array.hpp"
#include "hsig/kernel/path_frame.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/detail/open_list.hpp"
#include "hsig/search/grid_space_nd.hpp"
#include "hsig/search/lifted_astar.hpp"
#include "hsig/search/time_grid_space.hpp"
#include "hsig/topology/grid_skeleton.hpp"
#include "peak_memory.hpp"

using namespace hsig;
using namespace hsig::kernel;
using namespace hsig::search;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The scene of side n, its skeleton and its exact heuristic, built once per size.
struct Scene {
  std::shared_ptr<const GridND> grid;
  Chain skeleton;
  std::vector<int> start, goal;
  CostToGo cost_to_go;
  double skeleton_seconds = 0, cost_to_go_seconds = 0;
};

GridND make_grid(int n) {
  GridND g;
  g.shape = {n, n, n};
  g.occupied.assign(g.size(), 0);
  const double s = n / 64.0;  // the scene's features scale with the grid
  auto set = [&](int x, int y, int z) {
    if (x >= 0 && y >= 0 && z >= 0 && x < n && y < n && z < n) g.occupied[g.index({x, y, z})] = 1;
  };
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double px = x + 0.5, py = y + 0.5, pz = z + 0.5;
        // A horizontal ring about (16, 32, 32) s, R = 8 s, r = 2.2 s; a vertical one about (32, 14, 40) s.
        const double a = std::hypot(px - 16 * s, py - 32 * s) - 8 * s;
        const double b = std::hypot(px - 32 * s, pz - 40 * s) - 7 * s;
        const bool ring1 = a * a + (pz - 32 * s) * (pz - 32 * s) <= 4.84 * s * s;
        const bool ring2 = b * b + (py - 14 * s) * (py - 14 * s) <= 4.84 * s * s;
        // A pillar from floor to ceiling at (48, 32) s; an arch (half ring in the x-z plane) standing on the floor.
        const bool pillar = std::abs(px - 48 * s) <= 2.5 * s && std::abs(py - 32 * s) <= 2.5 * s;
        const double c = std::hypot(px - 32 * s, pz) - 10 * s;
        const bool arch = c * c + (py - 50 * s) * (py - 50 * s) <= 4.84 * s * s;
        if (ring1 || ring2 || pillar || arch) set(x, y, z);
      }
  // A trefoil tube about (44, 48, 24) s: the knot's curve sampled finely, every voxel within 2.2 s of it.
  const double r = 2.2 * s;
  for (int i = 0; i < 4000; ++i) {
    const double t = 2 * M_PI * i / 4000;
    const double kx = 44 * s + 3 * s * (std::sin(t) + 2 * std::sin(2 * t));
    const double ky = 48 * s + 3 * s * (std::cos(t) - 2 * std::cos(2 * t));
    const double kz = 24 * s + 3 * s * (-std::sin(3 * t));
    for (int z = static_cast<int>(kz - r) - 1; z <= kz + r + 1; ++z)
      for (int y = static_cast<int>(ky - r) - 1; y <= ky + r + 1; ++y)
        for (int x = static_cast<int>(kx - r) - 1; x <= kx + r + 1; ++x)
          if (std::pow(x + 0.5 - kx, 2) + std::pow(y + 0.5 - ky, 2) + std::pow(z + 0.5 - kz, 2) <= r * r) set(x, y, z);
  }
  return g;
}

const Scene& scene(int n) {
  static std::map<int, std::unique_ptr<Scene>> cache;
  auto& slot = cache[n];
  if (slot) return *slot;
  slot = std::make_unique<Scene>();
  Scene& sc = *slot;
  sc.grid = std::make_shared<const GridND>(make_grid(n));
  auto t0 = std::chrono::steady_clock::now();
  topology::GridSkeletonOptions o;
  o.check = false;  // the checks are measured by hsig_skeleton_bench
  sc.skeleton = topology::grid_skeleton(*sc.grid, o).skeleton;
  sc.skeleton_seconds = seconds_since(t0);
  sc.start = {1, 1, 1};
  sc.goal = {n - 2, n - 2, n - 2};
  const GridSpaceND space(sc.grid, sc.skeleton, true, 1.0, 1);
  t0 = std::chrono::steady_clock::now();
  sc.cost_to_go = exact_cost_to_go(space, space.vertex(sc.goal));
  sc.cost_to_go_seconds = seconds_since(t0);
  return sc;
}

const int kSides[] = {64, 128, 256};

// Plain A* on a space's moves (no signatures) to the first state at_goal(v) accepts, with the space's heuristic and
// the radix open list, as the lifted search has them; g, the closed flags and the open list are allocated once, and
// after each run only the vertices it touched are reset (so a short run's time is its expansions', not set-up).
struct PlainAstar {
  explicit PlainAstar(std::size_t n) : g(n, std::numeric_limits<double>::infinity()), closed(n, 0) {}
  // The cost of the goal state reached (infinity if none); `expanded` counts this run's expansions.
  template <class Space, class AtGoal>
  double run(const Space& space, std::uint32_t s, std::uint32_t t, AtGoal at_goal) {
    return run(
        space, s, at_goal, [&](std::uint32_t u) { return space.heuristic(u, t); }, true);
  }
  // The same with another heuristic; space_heuristic: it is the space's (whose entries are then prefetched).
  template <class Space, class AtGoal, class Heuristic>
  double run(const Space& space, std::uint32_t s, AtGoal at_goal, Heuristic heuristic, bool space_heuristic = false) {
    expanded = 0;
    double cost = std::numeric_limits<double>::infinity();
    open.clear();  // its buckets' capacity kept from the last run: no allocation in a run's time
    g[s] = 0;
    touched.push_back(s);
    open.push({heuristic(s), 0.0f, s});
    while (!open.empty()) {
      const detail::OpenEntry e = open.top();
      open.pop();
      const std::uint32_t v = e.node;
      if (closed[v]) continue;
      closed[v] = 1;
      ++expanded;
      if (at_goal(v)) {
        cost = g[v];
        break;
      }
      // The moves gathered first and their g (and the heuristic's entry) prefetched, as the lifted search does
      // with its states, so that both searches overlap their memory accesses alike.
      std::size_t batch_size = 0;
      auto flush = [&] {
        for (std::size_t i = 0; i < batch_size; ++i) {
          const auto [u, c] = batch[i];
          const double gu = g[v] + c;
          if (gu < g[u]) {
            if (g[u] == std::numeric_limits<double>::infinity()) touched.push_back(u);
            g[u] = gu;
            open.push({gu + heuristic(u), static_cast<float>(gu), u});
          }
        }
        batch_size = 0;
      };
      space.for_each_move(v, [&](std::uint32_t u, double c) {
        kernel::prefetch(&g[u]);
        if (space_heuristic) detail::prefetch_heuristic(space, u);
        batch[batch_size++] = {u, c};
        if (batch_size == std::size(batch)) flush();
      });
      flush();
    }
    for (auto v : touched) g[v] = std::numeric_limits<double>::infinity(), closed[v] = 0;
    touched.clear();
    return cost;
  }
  std::vector<double> g;
  std::vector<std::uint8_t> closed;
  std::vector<std::uint32_t> touched;
  detail::RadixOpenList open;
  std::pair<std::uint32_t, double> batch[32];  // moves gathered before they are relaxed, as in the lifted search
  std::size_t expanded = 0;
};

// The plain A*'s time per expansion, repeated for at least 0.1 s, for a lifted run's ratio to a baseline timed right
// beside it (before and after, the two averaged): this VM's speed drifts by up to 1.5x between benchmarks of one
// run, so a ratio of two benchmarks timed minutes apart says more about the drift than about the searches.  `plain`
// is the one search object of both timings (its arrays allocated once, for the space's vertices).
template <class Space, class AtGoal>
double plain_ns_per_expansion(PlainAstar& plain, const Space& space, std::uint32_t s, std::uint32_t t, AtGoal at_goal) {
  std::size_t expanded = 0;
  const auto t0 = std::chrono::steady_clock::now();
  double elapsed = 0;
  do {
    plain.run(space, s, t, at_goal);
    expanded += plain.expanded;
    elapsed = seconds_since(t0);
  } while (elapsed < 0.1);
  return 1e9 * elapsed / static_cast<double>(expanded);
}

// The ratio counters of a lifted run: the plain A* timed before and after it (paired_plain_ns_per_expansion, their
// mean; plain_after_over_before, their drift) and the lifted search's time per expansion over it.
void set_paired_ratio(benchmark::State& state, double lifted_ns, double before_ns, double after_ns) {
  const double plain_ns = 0.5 * (before_ns + after_ns);
  state.counters["paired_plain_ns_per_expansion"] = plain_ns;
  state.counters["plain_after_over_before"] = after_ns / before_ns;
  state.counters["search_over_paired_plain"] = lifted_ns / plain_ns;
}

// Plain A* on the grid's moves, the same heuristic and open list as the lifted search.
// range(1): 0 the exact cost-to-go (it leads straight to the goal: a few dozen expansions, all in cache), 1 the
// octile distance (the heuristic of the lifted route 3 below, which it is compared with; on these scenes it too
// leads straight there), 2 none (Dijkstra to the goal: about as many expansions as the 10-class lifted search,
// spread over as much of the grid — the per-expansion cost of a plain search whose states do not fit in cache).
void BM_PlainAstar3D(benchmark::State& state) {
  const Scene& sc = scene(kSides[state.range(0)]);
  const bool octile = state.range(1) == 1, dijkstra = state.range(1) == 2;
  GridSpaceND space(sc.grid, sc.skeleton, true, 1.0, 1);
  if (!octile) space.set_cost_to_go(sc.cost_to_go);
  const std::uint32_t s = space.vertex(sc.start), t = space.vertex(sc.goal);
  PlainAstar plain(space.vertex_count());
  double cost = 0;
  const auto at_goal = [&](std::uint32_t v) { return v == t; };
  for (auto _ : state)
    cost = dijkstra ? plain.run(space, s, at_goal, [](std::uint32_t) { return 0.0; }) : plain.run(space, s, t, at_goal);
  const std::size_t expanded = plain.expanded;
  state.SetLabel(std::to_string(kSides[state.range(0)]) + "^3 plain " +
                 (dijkstra ? "Dijkstra"
                  : octile ? "A*, octile"
                           : "A*"));
  state.counters["expanded"] = static_cast<double>(expanded);
  state.counters["cost"] = cost;
  state.counters["ns_per_expansion"] = benchmark::Counter(
      static_cast<double>(expanded), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The lifted search for 10 classes; range(1): 1 edge labels by the shadow's cells, 0 by the per-edge index, both on
// first use; 2 by the shadow's cells, all up front on one thread (timed apart: `label_ms`, and the search alone in
// `search_ns_per_expansion`); 3 by the shadow's cells on first use with the octile heuristic instead of the exact
// cost-to-go (the cheaper admissible heuristic, for grids where the cost-to-go is too slow).  The space (and its
// labels) is built afresh in each iteration: labelling is part of the search's cost.  Every route's class costs are
// compared with route 1's (`costs_equal_route1`, run before the others of its size): the same labels by another
// route, or another admissible heuristic, leave the k least costs the same (to rounding, 1e-9 relative: equal-cost
// paths of another order sum their moves in another order).
std::map<int, std::vector<double>> costs_by_route[4];

bool same_costs(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::abs(a[i] - b[i]) <= 1e-9 * std::max(1.0, std::abs(b[i])))) return false;
  return true;
}

void BM_Lifted3D(benchmark::State& state) {
  const int n = kSides[state.range(0)];
  const bool cells = state.range(1) != 0, up_front = state.range(1) == 2, octile = state.range(1) == 3;
  const Scene& sc = scene(n);
  ClassQuery q;
  q.k = 10;
  SearchResult<std::uint32_t> r;
  std::size_t near = 0, crossing = 0, valid_paths = 0, verified = 0;
  double build = 0, label = 0, verify_seconds = 0;
  int attempt = 0;
  // The paired baseline: plain A* on the same grid with the route's heuristic (exact cost-to-go, or octile).
  GridSpaceND plain_space(sc.grid, sc.skeleton, true, 1.0, 1);
  if (!octile) plain_space.set_cost_to_go(sc.cost_to_go);
  const std::uint32_t plain_s = plain_space.vertex(sc.start), plain_t = plain_space.vertex(sc.goal);
  const auto at_goal = [&](std::uint32_t v) { return v == plain_t; };
  PlainAstar plain(plain_space.vertex_count());
  const double plain_before = plain_ns_per_expansion(plain, plain_space, plain_s, plain_t, at_goal);
  for (auto _ : state) {
    // Shadow directions in turn from 1 (e_3, attempt 0, is in special position for every vertical grid edge that
    // meets a skeleton vertex) until one is generic for every edge the search meets, as lifted_astar_grid does.
    for (attempt = 1; attempt < 8; ++attempt) {
      try {
        const auto t0 = std::chrono::steady_clock::now();
        GridSpaceND space(sc.grid, sc.skeleton, true, 1.0, attempt, EdgeSignatureKind::Exact, cells);
        build = seconds_since(t0);
        if (up_front) {
          const auto t1 = std::chrono::steady_clock::now();
          space.precompute_increments(1);
          label = seconds_since(t1);
        }
        if (!octile) space.set_cost_to_go(sc.cost_to_go);
        r = lifted_astar(space, space.vertex(sc.start), space.vertex(sc.goal), q, SearchBounds{});
        // Every class path is a chain of box-rule moves between free cells (path_signature throws otherwise)
        // whose labels add up to the class's signature.
        valid_paths = 0;
        for (const auto& c : r.classes) valid_paths += path_signature(space, c.path) == c.signature;
        // The re-check hsig plan makes of every class (tasks/verify.hpp), timed: each path's signature from its
        // geometry alone by the kernel's exact evaluator, in the frame of start and goal (the search's labels put
        // into that frame by the frame correction).
        const auto t2 = std::chrono::steady_clock::now();
        const PathFrame frame =
            path_frame(sc.skeleton, space.point(space.vertex(sc.start)), space.point(space.vertex(sc.goal)));
        const SparseSignature correction = frame_correction(frame, space.polyline_labels(frame.reference));
        verified = 0;
        for (const auto& c : r.classes) {
          Eigen::MatrixXd pts(3, static_cast<Eigen::Index>(c.path.size()));
          for (std::size_t i = 0; i < c.path.size(); ++i) pts.col(static_cast<Eigen::Index>(i)) = space.point(c.path[i]);
          const auto independent = signature_in_frame(sc.skeleton, frame, pts);
          SparseSignature framed = c.signature;
          framed.insert(framed.end(), correction.begin(), correction.end());
          verified += to_dense(normalized(framed), sc.skeleton.components.size()) == independent;
        }
        verify_seconds = seconds_since(t2);
        near = space.shadow_cells() ? space.shadow_cells()->count() : 0;
        crossing = space.crossing_edges();
        break;
      } catch (const DegenerateDirection&) {
      }
    }
  }
  state.counters["direction"] = attempt;
  state.counters["verified"] = static_cast<double>(verified);
  state.counters["verify_ms"] = 1e3 * verify_seconds;
  state.counters["verify_over_search"] = verify_seconds / std::max(1e-12, r.seconds);
  const double search_ns = 1e9 * r.seconds / std::max<std::size_t>(1, r.expanded);
  set_paired_ratio(state, search_ns, plain_before,
                   plain_ns_per_expansion(plain, plain_space, plain_s, plain_t, at_goal));
  std::vector<double> costs;
  for (const auto& c : r.classes) costs.push_back(c.cost);
  const auto route = static_cast<int>(state.range(1));
  costs_by_route[route][n] = costs;
  if (route != 1 && !costs_by_route[1][n].empty())
    state.counters["costs_equal_route1"] = same_costs(costs, costs_by_route[1][n]);
  state.SetLabel(std::to_string(n) + "^3 lifted, " +
                 (up_front ? "shadow cells, labelled up front"
                  : cells  ? "shadow cells"
                           : "per-edge index"));
  state.counters["label_ms"] = 1e3 * label;
  state.counters["search_ns_per_expansion"] = search_ns;
  state.counters["classes"] = static_cast<double>(r.classes.size());
  state.counters["valid_paths"] = static_cast<double>(valid_paths);
  state.counters["obstacles"] = static_cast<double>(sc.skeleton.components.size());
  state.counters["expanded"] = static_cast<double>(r.expanded);
  state.counters["cost1"] = r.classes.empty() ? 0 : r.classes.front().cost;
  state.counters["cost10"] = r.classes.empty() ? 0 : r.classes.back().cost;
  state.counters["ns_per_expansion"] = benchmark::Counter(
      static_cast<double>(r.expanded), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["space_build_ms"] = 1e3 * build;
  state.counters["shadow_cells"] = static_cast<double>(near);
  state.counters["crossing_edges"] = static_cast<double>(crossing);
  state.counters["bytes_per_state"] = static_cast<double>(r.memory_bytes) / std::max<std::size_t>(1, r.states);
  state.counters["search_MB"] = static_cast<double>(r.memory_bytes) / 1e6;
}

// The scene's preparation: the skeleton (cubical generators, unchecked) and the exact cost-to-go, and the peak
// memory of a whole 10-class search (space, labels, search) in a forked child.
void BM_Prepare3D(benchmark::State& state) {
  const int n = kSides[state.range(0)];
  for (auto _ : state) benchmark::DoNotOptimize(&scene(n));
  const Scene& sc = scene(n);
  state.SetLabel(std::to_string(n) + "^3 skeleton + cost-to-go");
  state.counters["skeleton_s"] = sc.skeleton_seconds;
  state.counters["cost_to_go_s"] = sc.cost_to_go_seconds;
  state.counters["cells"] = static_cast<double>(sc.grid->size());
  state.counters["search_peak_MB"] = bench::peak_extra_mb([&] {
    for (int attempt = 1; attempt < 8; ++attempt) try {
        GridSpaceND space(sc.grid, sc.skeleton, true, 1.0, attempt);
        space.set_cost_to_go(sc.cost_to_go);
        ClassQuery q;
        q.k = 10;
        benchmark::DoNotOptimize(lifted_astar(space, space.vertex(sc.start), space.vertex(sc.goal), q, SearchBounds{}));
        return;
      } catch (const DegenerateDirection&) {
      }
  });
}

// The grid's moves without the prefetch hook (prefetch_move_targets): the exact cost-to-go's baseline, the same
// backward Dijkstra on the same moves, only without fetching its distances ahead.
struct WithoutPrefetch {
  using Vertex = GridSpaceND::Vertex;
  const GridSpaceND* s;
  std::size_t vertex_count() const { return s->vertex_count(); }
  bool symmetric_moves() const { return s->symmetric_moves(); }
  template <class F>
  void for_each_move(Vertex v, F&& f) const {
    s->for_each_move(v, f);
  }
  template <class F>
  void for_each_neighbor(Vertex v, F&& f) const {
    s->for_each_neighbor(v, f);
  }
  double heuristic(Vertex v, Vertex g) const { return s->heuristic(v, g); }
  SignatureTable& table() const { return s->table(); }
};
static_assert(has_prefetch_move_targets<GridSpaceND>::value && !has_prefetch_move_targets<WithoutPrefetch>::value);

// The exact cost-to-go (exact_cost_to_go: one backward Dijkstra from the goal over every cell) on each scene;
// range(1): 1 with the distances fetched ahead (the library's route), 0 without (the baseline, run just before it).
void BM_CostToGo3D(benchmark::State& state) {
  const int n = kSides[state.range(0)];
  const bool ahead = state.range(1) == 1;
  const Scene& sc = scene(n);
  const GridSpaceND space(sc.grid, sc.skeleton, true, 1.0, 1);
  const WithoutPrefetch plain{&space};
  CostToGo d;
  for (auto _ : state)
    d = ahead ? exact_cost_to_go(space, space.vertex(sc.goal)) : exact_cost_to_go(plain, space.vertex(sc.goal));
  state.SetLabel(std::to_string(n) + "^3 exact cost-to-go, " + (ahead ? "distances fetched ahead" : "baseline"));
  // The baseline's table against the scene's, which the library's route computed when the scene was built: the
  // prefetch is a hint, so they are equal entry for entry.
  if (!ahead) state.counters["equal_to_fetched_ahead"] = *d == *sc.cost_to_go;
  state.counters["cells"] = static_cast<double>(d->size());
  state.counters["ns_per_cell"] = benchmark::Counter(
      static_cast<double>(d->size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// X-Y-Z-T at scale: 64^3 space x 64 time steps, two floor-to-ceiling pillars, one moving along x at half a cell
// per step and one standing; 26 spatial moves and waiting per step (time cost 0.1), 10 classes from (8, 56, 32) to
// (56, 8, 32) at any step.  The skeleton is given, not extracted (the cubical complex of 129^4 cells would exceed the
// 2^28 bound): per pillar the boundary of the 3-D parallelepiped {(x_c(t), y, z, t): -1 <= y <= y_axis, -1 <= z, t
// <= 65}, whose only face meeting the grid runs along the pillar's axis inside its cells (the other five lie
// outside the grid in y, z or t).  Checked before timing: a loop around each pillar links its own component once
// and the other not at all (exact_phi).  The plain A* baseline runs on the same space-time moves with the same
// geometric heuristic (octile distance plus the time cost of the fewest steps) and the same radix open list.
struct SpaceTimeScene {
  std::shared_ptr<const GridND> grid;
  Chain skeleton;
  std::vector<int> start{8, 56, 32}, goal{56, 8, 32};
  std::int64_t lk_own[2] = {0, 0}, lk_other[2] = {0, 0};
};

double moving_axis_x(double t) { return 16.5 + 0.5 * t; }

const SpaceTimeScene& space_time_scene() {
  static SpaceTimeScene sc = [] {
    SpaceTimeScene s;
    GridND g;
    g.shape = {64, 64, 64, 64};
    g.occupied.assign(g.size(), 0);
    for (int t = 0; t < 64; ++t)
      for (int z = 0; z < 64; ++z) {
        const int xm = static_cast<int>(std::floor(moving_axis_x(t)));
        for (int y = 30; y < 34; ++y)
          for (int x = xm - 2; x <= xm + 2; ++x) g.occupied[g.index({x, y, z, t})] = 1;
        for (int y = 14; y < 18; ++y)
          for (int x = 42; x < 46; ++x) g.occupied[g.index({x, y, z, t})] = 1;
      }
    s.grid = std::make_shared<const GridND>(std::move(g));
    s.skeleton.dimension = 4;
    // The moving pillar's axis (x_c(t), 32), x_c(t) = 16.5 + t / 2; the standing one's (44, 16).
    s.skeleton.components.push_back(parallelepiped_boundary(Eigen::Vector4d(moving_axis_x(-1), -1, -1, -1),
                                                            Eigen::Vector4d(0, 33, 0, 0), Eigen::Vector4d(0, 0, 66, 0),
                                                            Eigen::Vector4d(0.5 * 66, 0, 0, 66), "moving pillar"));
    s.skeleton.components.push_back(parallelepiped_boundary(Eigen::Vector4d(44, -1, -1, -1),
                                                            Eigen::Vector4d(0, 17, 0, 0), Eigen::Vector4d(0, 0, 66, 0),
                                                            Eigen::Vector4d(0, 0, 0, 66), "standing pillar"));
    // Loops of radius 4 about each axis at t = 10.25, z = 32.25 (the moving axis is then at x = 21.625).
    const double centres[2][2] = {{moving_axis_x(10.25), 32}, {44, 16}};
    for (int k = 0; k < 2; ++k) {
      Component loop = make_component(4, 1, "loop");
      const int n = 64;
      for (int i = 0; i < n; ++i)
        loop.add_vertex(Eigen::Vector4d(centres[k][0] + 4 * std::cos(2 * M_PI * (i + 0.3) / n),
                                        centres[k][1] + 4 * std::sin(2 * M_PI * (i + 0.3) / n), 32.25, 10.25));
      for (int i = 0; i < n; ++i) loop.add_simplex({i, (i + 1) % n});
      s.lk_own[k] = exact_phi(loop, s.skeleton.components[k]).value;
      s.lk_other[k] = exact_phi(loop, s.skeleton.components[1 - k]).value;
    }
    return s;
  }();
  return sc;
}

// range(0): 0 plain A*, 1 lifted (labels on first use), 2 lifted with every step labelled up front on one thread
// (timed apart: `label_s`; `search_ns_per_expansion` is then the search alone).
void BM_SpaceTime4D(benchmark::State& state) {
  const SpaceTimeScene& sc = space_time_scene();
  for (int k = 0; k < 2; ++k)
    if (std::abs(sc.lk_own[k]) != 1 || sc.lk_other[k] != 0)
      return state.SkipWithError("the given skeleton does not link its pillars as it should");
  const double time_cost = 0.1;
  std::size_t expanded = 0, states = 0, classes = 0, memory = 0;
  double cost1 = 0, cost_last = 0;
  if (state.range(0) == 0) {
    TimeGridSpace space(sc.grid, sc.skeleton, time_cost, 1);
    std::vector<int> s0 = sc.start, g0 = sc.goal;
    s0.push_back(0);
    g0.push_back(0);
    const std::uint32_t s = space.vertex(s0), t = space.vertex(g0);
    PlainAstar plain(space.vertex_count());
    for (auto _ : state) cost1 = plain.run(space, s, t, [&](std::uint32_t v) { return space.is_goal(v, t); });
    expanded = plain.expanded;
    state.SetLabel("64^3 x 64 plain A*");
  } else {
    ClassQuery q;
    q.k = 10;
    std::vector<int> s0 = sc.start, g0 = sc.goal;
    s0.push_back(0);
    g0.push_back(0);
    const bool up_front = state.range(0) == 2;
    double build = 0, label = 0, search = 0;
    std::size_t near = 0, pieces = 0;
    // The paired baseline: plain A* on the same space-time moves and heuristic.
    const TimeGridSpace plain_space(sc.grid, sc.skeleton, time_cost, 1);
    const std::uint32_t plain_s = plain_space.vertex(s0), plain_t = plain_space.vertex(g0);
    const auto at_goal = [&](std::uint32_t v) { return plain_space.is_goal(v, plain_t); };
    PlainAstar plain(plain_space.vertex_count());
    const double plain_before = plain_ns_per_expansion(plain, plain_space, plain_s, plain_t, at_goal);
    for (auto _ : state) {
      // Shadow directions from 1 on until one is generic for every step the search meets, as lifted_astar_time does.
      for (int attempt = 1; attempt < 8; ++attempt) {
        try {
          const auto t0 = std::chrono::steady_clock::now();
          TimeGridSpace space(sc.grid, sc.skeleton, time_cost, attempt);
          build = seconds_since(t0);
          if (up_front) {
            const auto t1 = std::chrono::steady_clock::now();
            space.precompute_increments(1);
            label = seconds_since(t1);
          }
          const auto r = lifted_astar(space, space.vertex(s0), space.vertex(g0), q, SearchBounds{});
          search = r.seconds;
          expanded = r.expanded;
          states = r.states;
          classes = r.classes.size();
          memory = r.memory_bytes;
          cost1 = classes ? r.classes.front().cost : 0;
          cost_last = classes ? r.classes.back().cost : 0;
          near = space.shadow_cells()->count();
          pieces = space.shadow_cells()->pieces();
          break;
        } catch (const DegenerateDirection&) {
        }
      }
    }
    const double search_ns = 1e9 * search / std::max<std::size_t>(1, expanded);
    set_paired_ratio(state, search_ns, plain_before,
                     plain_ns_per_expansion(plain, plain_space, plain_s, plain_t, at_goal));
    state.SetLabel(up_front ? "64^3 x 64 lifted, shadow cells, labelled up front" : "64^3 x 64 lifted, shadow cells");
    state.counters["space_build_s"] = build;
    state.counters["label_s"] = label;
    state.counters["search_ns_per_expansion"] = search_ns;
    state.counters["shadow_cells"] = static_cast<double>(near);
    state.counters["pieces"] = static_cast<double>(pieces);
    state.counters["classes"] = static_cast<double>(classes);
    state.counters["cost_last"] = cost_last;
    state.counters["bytes_per_state"] = static_cast<double>(memory) / std::max<std::size_t>(1, states);
    state.counters["search_MB"] = static_cast<double>(memory) / 1e6;
  }
  state.counters["expanded"] = static_cast<double>(expanded);
  state.counters["cost1"] = cost1;
  state.counters["ns_per_expansion"] = benchmark::Counter(
      static_cast<double>(expanded), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_Prepare3D)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kMillisecond);
// Each size's baseline, then the library's route, in turn.
BENCHMARK(BM_CostToGo3D)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlainAstar3D)->ArgsProduct({{0, 1, 2}, {0, 1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lifted3D)->ArgsProduct({{0, 1, 2}, {1, 2}})->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lifted3D)->ArgsProduct({{0, 1, 2}, {0}})->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lifted3D)->ArgsProduct({{0, 1, 2}, {3}})->Iterations(1)->Unit(benchmark::kMillisecond);

// The plain search is short (a few hundred expansions): repeated like the 3-D plain runs, not timed once.
BENCHMARK(BM_SpaceTime4D)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SpaceTime4D)->DenseRange(1, 2)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
