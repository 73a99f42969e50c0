// The H-augmented search on 2-D grids: class order and validity, least cost per class against an independent
// brute-force lifted Dijkstra whose edge signatures come from the kernel's exact evaluator, many obstacles,
// target and blocked classes, MovingAI benchmark scenarios, determinism.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <queue>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "hsig/io/map2d.hpp"
#include "hsig/kernel/exact.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/search/grid_space_2d.hpp"
#include "hsig/search/lifted_astar.hpp"
#include "hsig/search/signature_table.hpp"
#include "hsig/topology/representative_points.hpp"
#include "test_support.hpp"

using namespace hsig;
using namespace hsig::kernel;
using namespace hsig::search;

namespace {

using Path = std::vector<std::uint32_t>;

std::vector<std::pair<int, int>> representative_cells(const Grid2D& g) {
  return point_cells(topology::representative_points(g));
}
std::shared_ptr<const Grid2D> shared(const Grid2D& g) { return std::make_shared<Grid2D>(g); }

double path_cost_and_check(const GridSpace2D& space, const Path& p) {
  double cost = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const int x1 = space.x_of(p[i]), y1 = space.y_of(p[i]), x2 = space.x_of(p[i + 1]), y2 = space.y_of(p[i + 1]);
    const int dx = x2 - x1, dy = y2 - y1;
    EXPECT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx || dy)) << "not a grid move";
    EXPECT_TRUE(space.free(x1, y1) && space.free(x2, y2)) << "path enters an obstacle";
    if (dx && dy) {
      EXPECT_TRUE(space.eight_connected());
      EXPECT_TRUE(space.free(x2, y1) && space.free(x1, y2)) << "diagonal move cuts a corner";
    }
    cost += (dx && dy ? std::sqrt(2.0) : 1.0) * space.resolution();
  }
  return cost;
}

// The closed loop a + reverse(b) as a kernel chain in cell-centre coordinates.
Component loop_of(const GridSpace2D& space, const Path& a, const Path& b) {
  Component c = make_component(2, 1, "loop");
  std::vector<std::uint32_t> seq(a.begin(), a.end());
  for (auto it = b.rbegin() + 1; it != b.rend() - 1; ++it) seq.push_back(*it);
  for (auto v : seq) c.add_vertex(Eigen::Vector2d(space.x_of(v) + 0.5, space.y_of(v) + 0.5));
  const int n = static_cast<int>(seq.size());
  for (int i = 0; i < n; ++i) c.add_simplex({i, (i + 1) % n});
  return c;
}

Grid2D grid_from(const std::vector<std::string>& rows) {
  Grid2D g;
  g.height = static_cast<int>(rows.size());
  g.width = static_cast<int>(rows[0].size());
  for (const auto& r : rows)
    for (char ch : r) g.occupied.push_back(ch == '#');
  return g;
}

void check_classes(const GridSpace2D& space, const SearchResult<std::uint32_t>& r) {
  std::set<std::uint32_t> sigs;
  double last = 0;
  for (const auto& c : r.classes) {
    EXPECT_TRUE(sigs.insert(c.signature_id).second) << "two classes share a signature";
    EXPECT_GE(c.cost, last - 1e-12) << "costs decrease";
    last = c.cost;
    EXPECT_NEAR(path_cost_and_check(space, c.path), c.cost, 1e-9);
  }
  // Independent distinctness: between any two returned paths the loop winds around some obstacle point
  // (the kernel's exact evaluator on the loop, not the search's own signatures).
  for (std::size_t i = 0; i < r.classes.size(); ++i)
    for (std::size_t j = i + 1; j < r.classes.size(); ++j) {
      const Component loop = loop_of(space, r.classes[i].path, r.classes[j].path);
      bool differs = false;
      for (std::size_t k = 0; k < space.obstacle_count() && !differs; ++k) {
        const auto [px, py] = space.points()[k];
        const std::int64_t wn = exact_phi(loop, point_cycle(Eigen::Vector2d(px + 0.5, py + 0.5))).value;
        const auto si = to_dense(r.classes[i].signature, space.obstacle_count());
        const auto sj = to_dense(r.classes[j].signature, space.obstacle_count());
        EXPECT_EQ(wn, si[k] - sj[k]) << "signature difference is not the winding number";
        differs = wn != 0;
      }
      EXPECT_TRUE(differs) << "classes " << i + 1 << " and " << j + 1 << " are the same homology class";
    }
}

}  // namespace

TEST(Search, PaperDemoTenClasses) {
  const GridMap2D map = io::read_pgm(std::string(HSIG_SOURCE_DIR) + "/data/search/demo200.pgm");
  ASSERT_EQ(map.grid.width, 200);
  GridSpace2D space(shared(map.grid), representative_cells(map.grid), true);
  ASSERT_EQ(space.obstacle_count(), 2u);
  ClassQuery q;
  q.k = 10;
  const auto r = lifted_astar(space, space.vertex(10, 100), space.vertex(190, 100), q, SearchBounds{});
  ASSERT_EQ(r.classes.size(), 10u);
  EXPECT_EQ(r.stop, StopReason::FoundAll);
  check_classes(space, r);
}

TEST(Search, LeastCostPerClassAgainstBruteForce) {
  const Grid2D g = grid_from({
      "............",
      "..##........",
      "..##....#...",
      "........#...",
      ".....#......",
      "............",
      "...#.....##.",
      "............",
  });
  const auto cells = representative_cells(g);
  ASSERT_EQ(cells.size(), 5u);
  GridSpace2D space(shared(g), cells, true);
  const std::uint32_t s = space.vertex(0, 3), t = space.vertex(11, 4);
  ClassQuery q;
  q.k = 12;
  const auto r = lifted_astar(space, s, t, q, SearchBounds{});
  ASSERT_EQ(r.classes.size(), 12u);
  check_classes(space, r);

  // Brute force: Dijkstra on (vertex, signature) with edge signatures from the kernel (shadow direction search,
  // exact predicates), signatures bounded to |h_k| <= 3.
  Component edges = make_component(2, 1, "edges");
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_id;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      if (space.free(x, y)) edges.add_vertex(Eigen::Vector2d(x + 0.5, y + 0.5));
  std::map<std::uint32_t, int> vid;
  {
    int n = 0;
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        if (space.free(x, y)) vid[space.vertex(x, y)] = n++;
  }
  for (const auto& [v, i] : vid)
    space.for_each_neighbor(v, [&](std::uint32_t u, double, std::uint32_t) {
      edge_id[{v, u}] = static_cast<int>(edges.simplex_count());
      edges.add_simplex({i, vid[u]});
    });
  Chain skel;
  skel.dimension = 2;
  for (const auto& [x, y] : cells) skel.components.push_back(point_cycle(Eigen::Vector2d(x + 0.5, y + 0.5)));
  const auto es = test::edge_crossings(edges, skel);
  using Sig = std::vector<std::int64_t>;
  std::map<std::pair<std::uint32_t, Sig>, double> dist;
  using Item = std::pair<double, std::pair<std::uint32_t, Sig>>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  const Sig zero(cells.size(), 0);
  dist[{s, zero}] = 0;
  pq.push({0, {s, zero}});
  const double horizon = r.classes.back().cost + 1e-9;
  std::map<Sig, double> goal_costs;
  while (!pq.empty()) {
    auto [d, st] = pq.top();
    pq.pop();
    if (d > dist[st] + 1e-12 || d > horizon) continue;
    if (st.first == t) goal_costs.emplace(st.second, d);  // and keep going: classes may pass the goal
    space.for_each_neighbor(st.first, [&](std::uint32_t u, double c, std::uint32_t) {
      Sig s2 = st.second;
      const auto& h = es.h[edge_id[{st.first, u}]];
      bool ok = true;
      for (std::size_t k = 0; k < s2.size(); ++k) {
        s2[k] += h[k];
        ok = ok && std::abs(s2[k]) <= 3;
      }
      if (!ok) return;
      const auto key = std::make_pair(u, s2);
      auto it = dist.find(key);
      if (it == dist.end() || d + c < it->second - 1e-12) {
        dist[key] = d + c;
        pq.push({d + c, key});
      }
    });
  }
  // The brute force's cheapest classes, in cost order, must be the search's classes with the same costs; the two
  // signature systems differ by a constant offset (different shadow directions), fixed by the first class.
  std::vector<std::pair<double, Sig>> brute;
  for (const auto& [sig, c] : goal_costs) brute.emplace_back(c, sig);
  std::sort(brute.begin(), brute.end());
  ASSERT_GE(brute.size(), r.classes.size());
  for (std::size_t i = 0; i < r.classes.size(); ++i) EXPECT_NEAR(r.classes[i].cost, brute[i].first, 1e-9) << i;
  std::map<Sig, double> brute_by_sig(goal_costs.begin(), goal_costs.end());
  Sig offset(cells.size());
  {
    // Offset = brute signature of the first class's path - search signature.
    Sig b(cells.size(), 0);
    const auto& p = r.classes[0].path;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const auto& h = es.h[edge_id[{p[i], p[i + 1]}]];
      for (std::size_t k = 0; k < b.size(); ++k) b[k] += h[k];
    }
    const auto a = to_dense(r.classes[0].signature, cells.size());
    for (std::size_t k = 0; k < b.size(); ++k) offset[k] = b[k] - a[k];
  }
  for (const auto& c : r.classes) {
    Sig mapped = to_dense(c.signature, cells.size());
    for (std::size_t k = 0; k < mapped.size(); ++k) mapped[k] += offset[k];
    ASSERT_TRUE(brute_by_sig.count(mapped));
    EXPECT_NEAR(brute_by_sig[mapped], c.cost, 1e-9) << "not the least cost of its class";
  }
}

TEST(Search, HundredSingleCellObstacles) {
  std::mt19937 rng(21);
  Grid2D g;
  g.width = g.height = 40;
  g.occupied.assign(1600, 0);
  int placed = 0;
  while (placed < 110) {
    const int x = 2 + rng() % 36, y = 2 + rng() % 36;
    bool clear = true;  // keep obstacles apart so that each is its own component
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) clear = clear && !g.at(x + dx, y + dy);
    if (!clear || (x == 1 && y == 20) || (x == 38 && y == 20)) continue;
    g.occupied[y * 40 + x] = 1;
    ++placed;
  }
  GridSpace2D space(shared(g), representative_cells(g), true);
  ASSERT_EQ(space.obstacle_count(), 110u);
  ClassQuery q;
  q.k = 10;
  const auto r = lifted_astar(space, space.vertex(0, 20), space.vertex(39, 20), q, SearchBounds{});
  ASSERT_EQ(r.classes.size(), 10u);
  check_classes(space, r);
}

TEST(Search, TargetAndBlockedClasses) {
  const GridMap2D map = io::read_pgm(std::string(HSIG_SOURCE_DIR) + "/data/search/demo200.pgm");
  GridSpace2D space(shared(map.grid), representative_cells(map.grid), true);
  const auto s = space.vertex(10, 100), t = space.vertex(190, 100);
  ClassQuery all;
  all.k = 5;
  const auto ref = lifted_astar(space, s, t, all, SearchBounds{});
  ASSERT_EQ(ref.classes.size(), 5u);
  ClassQuery target;
  target.target = {ref.classes[3].signature};
  const auto rt = lifted_astar(space, s, t, target, SearchBounds{});
  ASSERT_EQ(rt.classes.size(), 1u);
  EXPECT_EQ(rt.classes[0].signature, ref.classes[3].signature);
  EXPECT_NEAR(rt.classes[0].cost, ref.classes[3].cost, 1e-9);
  ClassQuery blocked;
  blocked.k = 2;
  blocked.blocked = {ref.classes[0].signature, ref.classes[2].signature};
  const auto rb = lifted_astar(space, s, t, blocked, SearchBounds{});
  ASSERT_EQ(rb.classes.size(), 2u);
  EXPECT_EQ(rb.classes[0].signature, ref.classes[1].signature);
  EXPECT_EQ(rb.classes[1].signature, ref.classes[3].signature);
  // Bounds report what stopped the search.
  SearchBounds tight;
  tight.max_expansions = 100;
  EXPECT_EQ(lifted_astar(space, s, t, all, tight).stop, StopReason::MaxExpansions);
  SearchBounds factor;
  factor.max_cost_factor = 1.05;
  const auto rf = lifted_astar(space, s, t, all, factor);
  EXPECT_EQ(rf.stop, StopReason::MaxCost);
  for (const auto& c : rf.classes) EXPECT_LE(c.cost, 1.05 * ref.classes[0].cost + 1e-9);
}

class MovingAi : public ::testing::TestWithParam<std::string> {};

TEST_P(MovingAi, FirstClassIsOptimalAndTenValidClasses) {
  const std::string base = std::string(HSIG_SHARED_DATA) + "/movingai/" + GetParam() + ".map";
  if (!std::filesystem::exists(base)) GTEST_SKIP() << "shared data not present";
  const GridMap2D map = io::read_movingai_map(base);
  GridSpace2D space(shared(map.grid), representative_cells(map.grid), true);
  std::ifstream scen(base + ".scen");
  std::string line;
  std::getline(scen, line);  // version
  std::vector<std::string> lines;
  while (std::getline(scen, line)) lines.push_back(line);
  ASSERT_GT(lines.size(), 100u);
  for (std::size_t i : {lines.size() / 10, lines.size() / 3, lines.size() / 2}) {
    std::stringstream ss(lines[i]);
    int bucket, w, h, sx, sy, gx, gy;
    std::string name;
    double optimal;
    ss >> bucket >> name >> w >> h >> sx >> sy >> gx >> gy >> optimal;
    ClassQuery q;
    q.k = 10;
    space.use_exact_heuristic(space.vertex(gx, gy));
    const auto r = lifted_astar(space, space.vertex(sx, sy), space.vertex(gx, gy), q, SearchBounds{});
    ASSERT_EQ(r.classes.size(), 10u) << lines[i];
    // The .scen files print six significant digits.
    const double printed = 0.5 * std::pow(10.0, std::floor(std::log10(optimal)) - 5);
    EXPECT_NEAR(r.classes[0].cost, optimal, printed + 1e-9) << lines[i];
    double last = 0;
    std::set<std::uint32_t> sigs;
    for (const auto& c : r.classes) {
      EXPECT_NEAR(path_cost_and_check(space, c.path), c.cost, 1e-9);
      EXPECT_GE(c.cost, last - 1e-12);
      last = c.cost;
      EXPECT_TRUE(sigs.insert(c.signature_id).second);
      EXPECT_EQ(c.path.front(), space.vertex(sx, sy));
      EXPECT_EQ(c.path.back(), space.vertex(gx, gy));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Benchmark, MovingAi, ::testing::Values("den312d", "ost003d", "lak303d", "brc202d"));

TEST(Maps, RosTestmapMatchesMapServer) {
  const std::string dir = std::string(HSIG_SHARED_DATA) + "/ros/";
  if (!std::filesystem::exists(dir + "testmap.yaml")) GTEST_SKIP() << "shared data not present";
  const GridMap2D m = io::read_ros_yaml(dir + "testmap.yaml");
  std::ifstream in(dir + "testmap.expected.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(m.grid.width, j["width"].get<int>());
  ASSERT_EQ(m.grid.height, j["height"].get<int>());
  // map_server stores the bottom row first; unknown (-1) is an obstacle for planning.
  const auto& occ = j["occupancy"];
  for (int y = 0; y < m.grid.height; ++y)
    for (int x = 0; x < m.grid.width; ++x) {
      const int v = occ[(m.grid.height - 1 - y) * m.grid.width + x].get<int>();
      EXPECT_EQ(m.grid.at(x, y), v != 0) << x << "," << y;
    }
  EXPECT_DOUBLE_EQ(m.resolution, 0.1);
  // The origin [2, 3, yaw 1] is the pose of the bottom-left corner: the point 0.05 m along both map axes from it
  // (rotated by the yaw into the world) is in the bottom-left cell; cell centres map back to themselves.
  int cx, cy;
  const double c = std::cos(1.0), s = std::sin(1.0);
  ASSERT_TRUE(m.world_to_cell(2.0 + c * 0.05 - s * 0.05, 3.0 + s * 0.05 + c * 0.05, &cx, &cy));
  EXPECT_EQ(cx, 0);
  EXPECT_EQ(cy, m.grid.height - 1);
  for (int y = 0; y < m.grid.height; ++y)
    for (int x = 0; x < m.grid.width; ++x) {
      double wx, wy;
      m.cell_to_world(x, y, &wx, &wy);
      ASSERT_TRUE(m.world_to_cell(wx, wy, &cx, &cy));
      EXPECT_EQ(cx, x);
      EXPECT_EQ(cy, y);
    }
  EXPECT_FALSE(m.world_to_cell(2.05, 3.05 - 0.2, &cx, &cy));  // below the rotated map
}

TEST(SignatureTable, NegationIsTheNegatedIncrementRegisteredOnceBothWays) {
  // The reverse of a crossing grid move takes negation(id) instead of interning the negated vector again: it must be
  // the id add_increment gives that vector, whether the negation was registered before or not, and undo itself.
  SignatureTable t;
  EXPECT_EQ(t.negation(0), 0u);
  const SparseSignature a{{1, 2}, {4, -1}}, minus_a{{1, -2}, {4, 1}}, b{{0, 1}}, minus_b{{0, -1}};
  const std::uint32_t ia = t.add_increment(a);
  const std::size_t before = t.increment_count();
  const std::uint32_t na = t.negation(ia);  // not registered yet: added
  EXPECT_EQ(t.increment_count(), before + 1);
  EXPECT_EQ(t.increment(na), minus_a);
  EXPECT_EQ(t.add_increment(minus_a), na);
  EXPECT_EQ(t.negation(na), ia);
  EXPECT_EQ(t.negation(ia), na);                                               // remembered
  const std::uint32_t nb = t.add_increment(minus_b), ib = t.add_increment(b);  // the negation first this time
  const std::size_t count = t.increment_count();
  EXPECT_EQ(t.negation(ib), nb);
  EXPECT_EQ(t.negation(nb), ib);
  EXPECT_EQ(t.increment_count(), count);  // nothing new registered
  // Applying an increment and its negation returns to the start.
  const std::uint32_t s = t.intern(SparseSignature{{1, 5}});
  EXPECT_EQ(t.apply(t.apply(s, ia), na), s);
  EXPECT_THROW(t.negation(static_cast<std::uint32_t>(count)), std::out_of_range);
}

TEST(OpenLists, RadixQueuePopsInOrderOfF) {
  // Best-first usage: every push is at least the last popped f (monotone), as with a consistent heuristic.  The
  // radix queue must pop the same non-decreasing sequence of f as a sorted reference.
  std::mt19937_64 rng(7);
  detail::RadixOpenList q;
  std::multiset<double> ref;
  double last = 0;
  std::uint32_t id = 0;
  for (int step = 0; step < 20000; ++step) {
    const int pushes = static_cast<int>(rng() % 3);
    for (int i = 0; i < pushes; ++i) {
      // Keys just above the last popped one, some equal, some far: all bucket levels are used.
      const double f =
          last + (rng() % 4 == 0 ? 0.0 : std::ldexp(static_cast<double>(rng() % 1000), -static_cast<int>(rng() % 40)));
      q.push({f, 0.0f, id++});
      ref.insert(f);
    }
    if (!ref.empty() && rng() % 2) {
      const double f = q.top().f;
      EXPECT_EQ(f, *ref.begin());
      EXPECT_GE(f, last);
      last = f;
      ref.erase(ref.begin());
      q.pop();
    }
    ASSERT_EQ(q.size(), ref.size());
  }
}

TEST(OpenLists, RadixQueueAndHeapFindTheSameClasses) {
  const auto map = io::read_pgm(std::string(HSIG_SOURCE_DIR) + "/data/search/demo200.pgm");
  GridSpace2D s1(shared(map.grid), representative_cells(map.grid), true),
      s2(shared(map.grid), representative_cells(map.grid), true);
  s1.use_exact_heuristic(s1.vertex(190, 100));
  s2.use_exact_heuristic(s2.vertex(190, 100));
  ClassQuery q;
  q.k = 10;
  const auto radix = lifted_astar(s1, s1.vertex(10, 100), s1.vertex(190, 100), q, SearchBounds{});
  q.radix_queue = false;
  const auto heap = lifted_astar(s2, s2.vertex(10, 100), s2.vertex(190, 100), q, SearchBounds{});
  ASSERT_EQ(radix.classes.size(), 10u);
  ASSERT_EQ(heap.classes.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_NEAR(radix.classes[i].cost, heap.classes[i].cost, 1e-9) << i;
    EXPECT_EQ(radix.classes[i].signature, heap.classes[i].signature) << i;
  }
}

// The same space without vertex_count(): the lifted search then keys states by the hash alone.
struct HashOnlySpace {
  using Vertex = std::uint32_t;
  const GridSpace2D* s;
  template <class F>
  void for_each_neighbor(Vertex v, F&& f) const {
    s->for_each_neighbor(v, f);
  }
  double heuristic(Vertex v, Vertex g) const { return s->heuristic(v, g); }
  SignatureTable& table() const { return s->table(); }
};

TEST(StateStorage, VertexChainsAndHashGiveTheSameSearch) {
  // Per-vertex chains (overflowing into the hash beyond detail::VertexChains::kMaxChain states) against the hash alone.
  // 30 classes around one obstacle on a small map store more than kMaxChain states per cell on average, so by
  // pigeonhole the overflow path runs.
  const Grid2D g = grid_from({
      "..........",
      "..........",
      "....##....",
      "....##....",
      "..........",
      "..........",
  });
  const GridSpace2D space(shared(g), representative_cells(g), true);
  const GridSpace2D space2(shared(g), representative_cells(g), true);
  ClassQuery q;
  q.k = 30;
  const auto a = lifted_astar(space, space.vertex(0, 3), space.vertex(9, 3), q, SearchBounds{});
  const auto b = lifted_astar(HashOnlySpace{&space2}, space2.vertex(0, 3), space2.vertex(9, 3), q, SearchBounds{});
  ASSERT_EQ(a.classes.size(), 30u);
  ASSERT_EQ(b.classes.size(), 30u);
  EXPECT_GT(a.states, (detail::VertexChains::kMaxChain + 1u) * space.vertex_count());
  EXPECT_EQ(a.expanded, b.expanded);
  EXPECT_EQ(a.generated, b.generated);
  for (std::size_t i = 0; i < 30; ++i) {
    EXPECT_EQ(a.classes[i].path, b.classes[i].path) << i;
    EXPECT_EQ(a.classes[i].signature, b.classes[i].signature) << i;
  }
}

TEST(Search, ProgressVisitorSeesLongSearches) {
  // The visitor's optional progress hook runs every 2^16 expansions with growing counts and a non-decreasing f
  // (the lower bound on the classes still to come).
  const auto map = io::read_pgm(std::string(HSIG_SOURCE_DIR) + "/data/search/demo200.pgm");
  GridSpace2D space(shared(map.grid), representative_cells(map.grid), true);
  struct Recorder {
    std::vector<SearchProgress> seen;
    std::size_t classes = 0;
    void class_found(const ClassPath<std::uint32_t>&) { ++classes; }
    void progress(const SearchProgress& p) { seen.push_back(p); }
  } rec;
  ClassQuery q;
  q.k = 10;
  const auto r = lifted_astar(space, space.vertex(10, 100), space.vertex(190, 100), q, SearchBounds{}, rec);
  EXPECT_EQ(rec.classes, 10u);
  ASSERT_EQ(rec.seen.size(), r.expanded / 0x10000);
  ASSERT_GE(rec.seen.size(), 1u);
  for (std::size_t i = 0; i < rec.seen.size(); ++i) {
    EXPECT_EQ(rec.seen[i].expanded, (i + 1) * 0x10000);
    EXPECT_LE(rec.seen[i].states, r.states);
    if (i) {
      EXPECT_GE(rec.seen[i].f, rec.seen[i - 1].f);
    }
  }
}
