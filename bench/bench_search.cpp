// Search benchmark: the lifted (H-augmented) A* for 10 classes against plain A* (BGL astar_search_no_init and
// astar_search, with the same heuristic) on the same base grid, measured in the same run: time per expanded state
// and its ratio, expansions, total time, peak memory
// per stored state (nodes, state index and open list), with the radix-queue and the heap open list, exact and
// octile heuristics.  Instances: the 200 x 200 demo, the hardest (last) scenario of MovingAI ost003d, lak303d,
// brc202d, and a 1000 x 1000 map with 20 disk obstacles.  Also: labelling all edges of a 3-D grid on 1 and 2
// threads.  Run: build/bench/hsig_search_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/astar_search.hpp>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "hsig/io/map2d.hpp"
#include "hsig/search/grid_space_2d.hpp"
#include "hsig/search/grid_space_nd.hpp"
#include "hsig/search/lifted_astar.hpp"
#include "hsig/topology/representative_points.hpp"

using namespace hsig;
using namespace hsig::kernel;
using namespace hsig::search;

namespace {

struct Instance {
  GridMap2D map;
  int sx, sy, gx, gy;
};

Instance demo() {
  Instance in;
  in.map = io::read_pgm(std::string(HSIG_SOURCE_DIR) + "/data/search/demo200.pgm");
  in.sx = 10, in.sy = 100, in.gx = 190, in.gy = 100;
  return in;
}

Instance movingai(const std::string& name) {
  const std::string base = std::string(HSIG_SHARED_DATA) + "/movingai/" + name + ".map";
  Instance in;
  in.map = io::read_movingai_map(base);
  std::ifstream scen(base + ".scen");
  std::string line, last;
  while (std::getline(scen, line))
    if (!line.empty()) last = line;
  std::stringstream ss(last);
  int bucket, w, h;
  std::string map;
  ss >> bucket >> map >> w >> h >> in.sx >> in.sy >> in.gx >> in.gy;
  return in;
}

Instance big() {
  Instance in;
  auto& g = in.map.grid;
  g.width = g.height = 1000;
  g.occupied.assign(1000000, 0);
  std::mt19937 rng(5);
  for (int k = 0; k < 20; ++k) {
    const int cx = 100 + rng() % 800, cy = 100 + rng() % 800, r = 20 + rng() % 40;
    for (int y = cy - r; y <= cy + r; ++y)
      for (int x = cx - r; x <= cx + r; ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) g.occupied[y * 1000 + x] = 1;
  }
  in.sx = 5, in.sy = 5, in.gx = 994, in.gy = 994;
  return in;
}

Instance load(int which) {
  switch (which) {
    case 0: return demo();
    case 1: return movingai("ost003d");
    case 2: return movingai("lak303d");
    case 3: return movingai("brc202d");
    default: return big();
  }
}

const char* names[] = {"demo200", "ost003d", "lak303d", "brc202d", "map1000_20obst"};

// Plain A* on the same grid with BGL (explicit adjacency list), stopped at the goal, with the same heuristic as
// the lifted search it is compared with (range(1): 0 octile, 1 the exact cost-to-go table).  range(2): 1 runs
// astar_search_no_init on maps initialised once, resetting after each run only the vertices the run touched (the
// lifted search, too, touches only the states it meets); 0 runs astar_search, which initialises every vertex per
// search (on the 10^6-cell map that is ~33 initialisations per expansion).
void BM_PlainAstar(benchmark::State& state) {
  const Instance in = load(static_cast<int>(state.range(0)));
  const bool exact = state.range(1) != 0, no_init = state.range(2) != 0;
  state.SetLabel(std::string(names[state.range(0)]) + (exact ? " exact-h" : " octile-h") +
                 (no_init ? " no-init" : " full-init"));
  GridSpace2D space(std::make_shared<Grid2D>(in.map.grid), {}, true);
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                      boost::property<boost::edge_weight_t, double>>;
  Graph g(static_cast<std::size_t>(space.width()) * space.height());
  for (int y = 0; y < space.height(); ++y)
    for (int x = 0; x < space.width(); ++x)
      if (space.free(x, y))
        space.for_each_neighbor(space.vertex(x, y), [&](std::uint32_t u, double c, std::uint32_t) {
          boost::add_edge(space.vertex(x, y), u, c, g);
        });
  const std::uint32_t s = space.vertex(in.sx, in.sy), t = space.vertex(in.gx, in.gy);
  if (exact) space.use_exact_heuristic(t);  // outside the timing: the search times are compared
  struct Found {};
  struct Visitor : boost::default_astar_visitor {
    std::uint32_t goal;
    std::size_t* expanded;
    std::vector<std::uint32_t>* touched;
    void discover_vertex(std::uint32_t v, const Graph&) { touched->push_back(v); }
    void examine_vertex(std::uint32_t v, const Graph&) {
      ++*expanded;
      if (v == goal) throw Found{};
    }
  };
  struct Heuristic : boost::astar_heuristic<Graph, double> {
    const GridSpace2D* space;
    std::uint32_t goal;
    double operator()(std::uint32_t v) const { return space->heuristic(v, goal); }
  };
  const std::size_t n = boost::num_vertices(g);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf), rank(n, inf);
  std::vector<boost::default_color_type> color(n, boost::white_color);
  std::vector<std::uint32_t> touched;
  std::size_t expanded = 0;
  double found_cost = 0;
  for (auto _ : state) {
    expanded = 0;
    touched.clear();
    Visitor vis;
    vis.goal = t;
    vis.expanded = &expanded;
    vis.touched = &touched;
    Heuristic h;
    h.space = &space;
    h.goal = t;
    try {
      if (no_init) {
        dist[s] = 0;
        rank[s] = h(s);
        boost::astar_search_no_init(
            g, s, h, boost::visitor(vis).distance_map(dist.data()).rank_map(rank.data()).color_map(color.data()));
      } else {
        boost::astar_search(g, s, h, boost::visitor(vis).distance_map(dist.data()).rank_map(rank.data()));
      }
    } catch (const Found&) {
    }
    found_cost = dist[t];
    if (no_init) {
      for (auto v : touched) {
        dist[v] = rank[v] = inf;
        color[v] = boost::white_color;
      }
      dist[s] = rank[s] = inf;
      color[s] = boost::white_color;
    }
  }
  state.counters["expanded"] = static_cast<double>(expanded);
  state.counters["cost"] = found_cost;
  state.counters["ns_per_expansion"] = benchmark::Counter(
      static_cast<double>(expanded), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Lifted(benchmark::State& state) {
  const Instance in = load(static_cast<int>(state.range(0)));
  const bool exact = state.range(1) != 0;
  const bool radix = state.range(2) != 0;
  state.SetLabel(std::string(names[state.range(0)]) + (exact ? " exact-h" : " octile-h") +
                 (radix ? " radix" : " heap"));
  GridSpace2D space(std::make_shared<Grid2D>(in.map.grid), point_cells(topology::representative_points(in.map.grid)),
                    true);
  const std::uint32_t s = space.vertex(in.sx, in.sy), t = space.vertex(in.gx, in.gy);
  ClassQuery q;
  q.k = 10;
  q.radix_queue = radix;
  SearchResult<std::uint32_t> r;
  SearchBounds bounds;
  bounds.max_states = 30000000;  // the octile runs on the large maps would otherwise fill the memory
  for (auto _ : state) {
    if (exact) space.use_exact_heuristic(t);  // its cost is part of the search's time
    r = lifted_astar(space, s, t, q, bounds);
  }
  state.counters["stopped_by_max_states"] = r.stop == StopReason::MaxStates;
  state.counters["classes"] = static_cast<double>(r.classes.size());
  state.counters["expanded"] = static_cast<double>(r.expanded);
  state.counters["obstacles"] = static_cast<double>(space.obstacle_count());
  state.counters["cost1"] = r.classes.empty() ? 0 : r.classes[0].cost;
  state.counters["cost10"] = r.classes.empty() ? 0 : r.classes.back().cost;
  state.counters["ns_per_expansion"] = benchmark::Counter(
      static_cast<double>(r.expanded), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["search_ns_per_expansion"] = 1e9 * r.seconds / std::max<std::size_t>(1, r.expanded);
  state.counters["bytes_per_state"] = static_cast<double>(r.memory_bytes) / std::max<std::size_t>(1, r.states);
}

// Labelling every edge of a 26-connected grid against a ring skeleton on 1 or 2 threads: exact shadow crossings
// on 32^3, phi (closed forms of edge triangles) on 12^3.  The parallel precomputation's speed-up is the ratio of
// the rows with 1 and 2 threads.
void BM_PrecomputeEdgesND(benchmark::State& state) {
  const bool phi = state.range(0) != 0;
  const int threads = static_cast<int>(state.range(1));
  state.SetLabel(phi ? "phi 12^3" : "exact 32^3");
  GridND g;
  const int side = phi ? 12 : 32;
  g.shape = {side, side, side};
  g.occupied.assign(g.size(), 0);
  Chain skeleton;
  skeleton.dimension = 3;
  Component ring = make_component(3, 1, "ring");
  const int n = 64;
  for (int i = 0; i < n; ++i)
    ring.add_vertex(Eigen::Vector3d(side / 2 + 0.2 + side / 4 * std::cos(2 * M_PI * i / n),
                                    side / 2 + 0.3 + side / 4 * std::sin(2 * M_PI * i / n), side / 2 + 0.1));
  for (int i = 0; i < n; ++i) ring.add_simplex({i, (i + 1) % n});
  skeleton.components.push_back(ring);
  const auto grid = std::make_shared<const GridND>(g);
  std::size_t stored = 0;
  for (auto _ : state) {
    GridSpaceND space(grid, skeleton, true, 1.0, 0, phi ? EdgeSignatureKind::Phi : EdgeSignatureKind::Exact);
    space.precompute_increments(threads);
    stored = space.crossing_edges();
  }
  state.counters["threads"] = threads;
  state.counters["edges"] = static_cast<double>(g.size()) * 26;
  state.counters["crossing_edges"] = static_cast<double>(stored);
}

}  // namespace

BENCHMARK(BM_PrecomputeEdgesND)->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PlainAstar)->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lifted)->ArgsProduct({{0, 1, 2, 3, 4}, {1}, {1, 0}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lifted)->ArgsProduct({{0, 1, 2, 3}, {0}, {1}})->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
