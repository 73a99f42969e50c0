// The search library's API as a user meets it: bounds that bound what they say (max_cost bounds g whatever the
// weight), stop conditions (visitor, stop request, time, memory) reported as such, bounds composed with &, a BGL
// graph of the user's own searched as a Space, and the Space concept's compile-time message.
#include <gtest/gtest.h>

#include <array>
#include <boost/graph/adjacency_list.hpp>
#include <memory>

#include "hsig/io/chain_json.hpp"
#include "hsig/io/map2d.hpp"
#include "hsig/io/roadmap_graph.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/search/graph_space.hpp"
#include "hsig/search/grid_space_2d.hpp"
#include "hsig/search/lifted_astar.hpp"
#include "hsig/topology/representative_points.hpp"

using namespace hsig;
using namespace hsig::kernel;
using namespace hsig::search;

namespace {

GridSpace2D demo_space() {
  const GridMap2D map = io::read_pgm(std::string(HSIG_SOURCE_DIR) + "/data/search/demo200.pgm");
  return GridSpace2D(std::make_shared<Grid2D>(map.grid), point_cells(topology::representative_points(map.grid)), true);
}

}  // namespace

TEST(SearchBounds, MaxCostBoundsThePathCostWhateverTheWeight) {
  // Weighted A* (w = 2) orders states by g + 2h.  A cost bound M must keep every class of cost <= M: the states of
  // such a class's path all have g + h <= M (h is admissible), so pruning by g + h > M cannot lose them.  A bound
  // applied to the weighted f would stop early and drop them.
  const GridSpace2D space = demo_space();
  const auto s = space.vertex(10, 100), t = space.vertex(190, 100);
  ClassQuery q;
  q.k = 5;
  q.heuristic_weight = 2.0;
  const auto free_run = lifted_astar(space, s, t, q);
  ASSERT_EQ(free_run.classes.size(), 5u);
  double M = 0;
  for (int i = 0; i < 3; ++i) M = std::max(M, free_run.classes[i].cost);
  SearchBounds b;
  b.max_cost = M + 1e-9;
  const auto bounded = lifted_astar(space, s, t, q, b);
  std::size_t within = 0;
  for (const auto& c : free_run.classes) within += c.cost <= b.max_cost;
  ASSERT_EQ(bounded.classes.size(), within);
  for (std::size_t i = 0; i < bounded.classes.size(); ++i) {
    EXPECT_EQ(bounded.classes[i].signature, free_run.classes[i].signature) << i;
    EXPECT_EQ(bounded.classes[i].cost, free_run.classes[i].cost) << i;
    EXPECT_LE(bounded.classes[i].cost, b.max_cost);
  }
  EXPECT_EQ(bounded.stop, StopReason::MaxCost);
  EXPECT_GT(bounded.pruned_by_cost, 0u);
  EXPECT_LT(bounded.states, free_run.states);  // the bound also saves memory
}

TEST(SearchBounds, EachStopConditionIsReported) {
  const GridSpace2D space = demo_space();
  const auto s = space.vertex(10, 100), t = space.vertex(190, 100);
  ClassQuery q;
  q.k = 10;
  {
    SearchBounds b;
    b.max_seconds = 1e-9;  // checked every 1024 expansions; the demo needs ~160,000
    EXPECT_EQ(lifted_astar(space, s, t, q, b).stop, StopReason::MaxTime);
  }
  {
    SearchBounds b;
    b.max_memory_bytes = 1 << 20;
    const auto r = lifted_astar(space, s, t, q, b);
    EXPECT_EQ(r.stop, StopReason::MaxMemory);
    EXPECT_LT(r.classes.size(), 10u);
  }
  {
    int polls = 0;
    SearchBounds b;
    b.stop_requested = [&polls] { return ++polls == 3; };
    const auto r = lifted_astar(space, s, t, q, b);
    EXPECT_EQ(r.stop, StopReason::Stopped);
    EXPECT_EQ(polls, 3);
    EXPECT_LE(r.expanded, 3u * 1024u + 1u);
  }
  {
    // A visitor that has seen enough: it returns false from class_found after the second class.
    struct Enough {
      int seen = 0;
      bool class_found(const ClassPath<std::uint32_t>&) { return ++seen < 2; }
    } vis;
    const auto r = lifted_astar(space, s, t, q, SearchBounds{}, vis);
    EXPECT_EQ(r.classes.size(), 2u);
    EXPECT_EQ(vis.seen, 2);
    EXPECT_EQ(r.stop, StopReason::Stopped);
  }
}

TEST(SearchBounds, ComposeByTakingTheTighterBound) {
  SearchBounds a, b;
  a.max_expansions = 100;
  b.max_expansions = 50;
  a.max_cost = 3;
  b.max_seconds = 2;
  bool x = false, y = false;
  a.stop_requested = [&] { return x; };
  b.stop_requested = [&] { return y; };
  const SearchBounds c = a & b;
  EXPECT_EQ(c.max_expansions, 50u);
  EXPECT_EQ(c.max_cost, 3);
  EXPECT_EQ(c.max_seconds, 2);
  EXPECT_FALSE(c.stop_requested());
  y = true;
  EXPECT_TRUE(c.stop_requested());
}

TEST(GraphSpace, AnyBglGraphWithItsOwnVertexStorageIsASpace) {
  // The roadmap as a BGL graph with list storage (vertex descriptors are not indices; the index comes from the
  // graph's vertex_index property) and positions as a bundled array: the same class costs as RoadmapSpace.
  const std::string dir = std::string(HSIG_SOURCE_DIR) + "/data/search/";
  const auto map = std::make_shared<const Roadmap>(io::read_roadmap(dir + "roadmap.graphml"));
  const Chain skeleton = io::read_chain_json(dir + "roadmap_points.json");
  using Graph = boost::adjacency_list<
      boost::listS, boost::listS, boost::undirectedS,
      boost::property<boost::vertex_index_t, std::size_t, boost::property<boost::vertex_name_t, std::array<double, 2>>>,
      boost::property<boost::edge_weight_t, double>>;
  auto g = std::make_shared<Graph>();
  std::vector<Graph::vertex_descriptor> vs;
  for (std::size_t i = 0; i < map->vertex_count(); ++i) {
    vs.push_back(boost::add_vertex(*g));
    boost::put(boost::vertex_index, *g, vs.back(), i);
    boost::put(boost::vertex_name, *g, vs.back(), std::array<double, 2>{map->coords(0, i), map->coords(1, i)});
  }
  for (const auto& e : map->edges) boost::add_edge(vs[e.a], vs[e.b], e.cost, *g);
  using Space = GraphSpace<Graph, boost::property_map<Graph, boost::edge_weight_t>::type,
                           boost::property_map<Graph, boost::vertex_name_t>::type>;
  const Space space(g, boost::get(boost::edge_weight, *g), boost::get(boost::vertex_name, *g), 2, skeleton);
  const RoadmapSpace reference(map, skeleton);
  ClassQuery q;
  q.k = 6;
  const std::uint32_t s = 0, t = static_cast<std::uint32_t>(map->vertex_count() - 1);
  const auto a = lifted_astar(space, s, t, q), b = lifted_astar(reference, s, t, q);
  ASSERT_EQ(a.classes.size(), 6u);
  ASSERT_EQ(b.classes.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(a.classes[i].cost, b.classes[i].cost, 1e-9) << i;
    EXPECT_EQ(space.descriptor(a.classes[i].path.front()), vs[s]);
  }
  // Costs must be positive: a zero-weight edge is refused, naming the edge.
  auto bad = std::make_shared<Graph>(*g);
  boost::put(boost::edge_weight, *bad, *boost::edges(*bad).first, 0.0);
  EXPECT_THROW(Space(bad, boost::get(boost::edge_weight, *bad), boost::get(boost::vertex_name, *bad), 2, skeleton),
               InputError);
}

TEST(LiftedSearch, VerticesOfHighDegreeRelaxEveryMove) {
  // The search gathers a vertex's moves in batches before it looks their states up; a vertex with more moves than
  // a batch must still have every one relaxed.  A star in the plane: start (-2, 0) and goal (2, 0) each joined to
  // 100 middle vertices (0, y) on both sides of a point obstacle at the origin.  The three best classes, by
  // elementary geometry: over y = 1 (2 sqrt 5), under y = -1.5 (2 x 2.5), and once around the obstacle: over,
  // back under through the goal and the start, over again (4 sqrt 5 + 5; going under twice costs 2 sqrt 5 + 10).
  // The moves that make them are the start's first and last and the goal's 51st: the first batch, the last
  // (partial) one and one in between.
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, std::array<double, 2>,
                                      boost::property<boost::edge_weight_t, double>>;
  auto g = std::make_shared<Graph>();
  const auto start = boost::add_vertex({-2.0, 0.0}, *g), goal = boost::add_vertex({2.0, 0.0}, *g);
  std::vector<Graph::vertex_descriptor> over, under;  // y = 1, 2, ..., 50 and y = -1.5, -2.5, ..., -50.5
  for (int i = 0; i < 50; ++i) over.push_back(boost::add_vertex({0.0, 1.0 + i}, *g));
  for (int i = 0; i < 50; ++i) under.push_back(boost::add_vertex({0.0, -1.5 - i}, *g));
  auto join = [&](Graph::vertex_descriptor a, Graph::vertex_descriptor m) {
    boost::add_edge(a, m, std::hypot(2.0, (*g)[m][1]), *g);
  };
  join(start, over[0]);  // the start's moves: over y = 1 first, under y = -1.5 last
  for (int i = 1; i < 50; ++i) join(start, over[i]), join(start, under[i]);
  join(start, under[0]);
  for (int i = 49; i >= 0; --i) join(goal, over[i]);  // the goal's: under y = -1.5 51st
  for (int i = 0; i < 50; ++i) join(goal, under[i]);
  ASSERT_EQ(boost::out_degree(start, *g), 100u);
  ASSERT_EQ(boost::out_degree(goal, *g), 100u);
  Chain skeleton;
  skeleton.dimension = 2;
  skeleton.components.push_back(point_cycle(Eigen::Vector2d(0, 0)));
  using Space = GraphSpace<Graph, boost::property_map<Graph, boost::edge_weight_t>::type,
                           boost::property_map<Graph, boost::vertex_bundle_t>::type>;
  // Shadow direction 1: direction 0 runs along the middles' line x = 0 through the obstacle.
  const Space space(g, boost::get(boost::edge_weight, *g), boost::get(boost::vertex_bundle, *g), 2, skeleton, 1);
  ClassQuery q;
  q.k = 3;
  const auto r = lifted_astar(space, static_cast<std::uint32_t>(start), static_cast<std::uint32_t>(goal), q);
  ASSERT_EQ(r.classes.size(), 3u);
  const double over_cost = 2 * std::sqrt(5.0), under_cost = 5.0;
  EXPECT_NEAR(r.classes[0].cost, over_cost, 1e-12);
  EXPECT_NEAR(r.classes[1].cost, under_cost, 1e-12);
  EXPECT_NEAR(r.classes[2].cost, 2 * over_cost + under_cost, 1e-12);
  const auto s = static_cast<std::uint32_t>(start), t = static_cast<std::uint32_t>(goal);
  const auto a = static_cast<std::uint32_t>(over[0]), b = static_cast<std::uint32_t>(under[0]);
  EXPECT_EQ(r.classes[0].path, (std::vector<std::uint32_t>{s, a, t}));
  EXPECT_EQ(r.classes[1].path, (std::vector<std::uint32_t>{s, b, t}));
  EXPECT_EQ(r.classes[2].path, (std::vector<std::uint32_t>{s, a, t, b, s, a, t}));
}
