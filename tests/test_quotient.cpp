// Quotient spaces (paper section 7): the lattice Q of cycles inside a collapsed region L and the search in the
// identified graph and in its connected variant, against an independent brute force whose states are reduced
// modulo Q by other means (Q's generator taken from an explicit loop in L, reduction by elimination of one
// coordinate), on the paper's example (a rectangle with two obstacles and L the band along its border), an L of
// two components, and slabs of a 3-D grid around a ring and a pillar.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <queue>
#include <random>
#include <set>

#include "hsig/io/chain_files.hpp"
#include "hsig/io/grid_json.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/search/collapsed_space.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/grid_space_2d.hpp"
#include "hsig/search/grid_space_nd.hpp"
#include "hsig/search/integer_lattice.hpp"
#include "hsig/search/lifted_astar.hpp"

namespace s = hsig::search;
using s::SparseSignature;

namespace {

const std::string kSearch = std::string(HSIG_SOURCE_DIR) + "/data/search/";

SparseSignature sig(std::initializer_list<std::pair<std::uint32_t, std::int32_t>> e) { return s::normalized(e); }

SparseSignature add(const SparseSignature& a, const SparseSignature& b, int sb = 1) {
  SparseSignature out = a;
  for (const auto& [k, v] : b) out.emplace_back(k, sb * v);
  return s::normalized(out);
}

// The test's own reduction modulo a lattice given by generators that are multiples of unit vectors or a single
// vector with a +-1 entry: each generator eliminates one coordinate (its first +-1 entry), which is a different
// method from the Hermite normal form under test and is exact for the lattices used here.
struct Elimination {
  std::vector<SparseSignature> generators;
  SparseSignature reduce(SparseSignature c) const {
    for (const auto& g : generators) {
      std::uint32_t col = 0;
      int unit = 0;
      for (const auto& [k, v] : g)
        if (v == 1 || v == -1) {
          col = k;
          unit = v;
          break;
        }
      EXPECT_NE(unit, 0) << "the test's generators need a +-1 entry";
      std::int32_t x = 0;
      for (const auto& [k, v] : c)
        if (k == col) x = v;
      if (x) c = add(c, g, -x * unit);
    }
    return c;
  }
};

// A class of the brute force: the component of L reached and the reduced signature.
using ClassKey = std::pair<std::size_t, SparseSignature>;

// Components of L by the test's own flood fill (4- or 8-neighbours as the space's moves), the given goal's
// component first, the others in order of their lowest vertex, whose goal that vertex is.
template <class Space>
std::vector<int> components(const Space& base, const std::vector<std::uint8_t>& in, std::uint32_t goal,
                            std::vector<std::uint32_t>* goals) {
  std::vector<int> comp(in.size(), -1);
  auto fill = [&](std::uint32_t root) {
    const int c = static_cast<int>(goals->size());
    goals->push_back(root);
    std::vector<std::uint32_t> stack{root};
    comp[root] = c;
    while (!stack.empty()) {
      const auto v = stack.back();
      stack.pop_back();
      base.for_each_move(v, [&](std::uint32_t u, double) {
        if (in[u] && comp[u] < 0) {
          comp[u] = c;
          stack.push_back(u);
        }
      });
    }
  };
  fill(goal);
  for (std::uint32_t v = 0; v < in.size(); ++v)
    if (in[v] && comp[v] < 0) fill(v);
  return comp;
}

// Brute-force lifted Dijkstra: the first k classes in cost order (identified or connected mode), with their costs.
template <class Space>
std::vector<std::pair<double, ClassKey>> brute_force(const Space& base, const std::vector<std::uint8_t>& in,
                                                     double collapse_cost, bool connected, std::uint32_t start,
                                                     std::uint32_t goal, const Elimination& q, std::size_t k) {
  std::vector<std::uint32_t> goals;
  const std::vector<int> comp = components(base, in, goal, &goals);
  // p(v): the signature of some path inside L from v's goal to v (breadth first).
  std::vector<SparseSignature> p(in.size());
  std::vector<bool> seen(in.size(), false);
  for (auto g : goals) {
    std::queue<std::uint32_t> bfs;
    bfs.push(g);
    seen[g] = true;
    while (!bfs.empty()) {
      const auto v = bfs.front();
      bfs.pop();
      base.for_each_neighbor(v, [&](std::uint32_t u, double, std::uint32_t inc) {
        if (in[u] && !seen[u]) {
          seen[u] = true;
          p[u] = add(p[v], base.table().increment(inc));
          bfs.push(u);
        }
      });
    }
  }
  struct Entry {
    double g;
    std::uint32_t v;
    SparseSignature c;
    bool terminal;  // connected mode: a class reached at L's boundary
    std::size_t component;
    bool operator>(const Entry& o) const { return g > o.g; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::set<std::pair<std::uint32_t, SparseSignature>> closed;
  std::vector<std::pair<double, ClassKey>> classes;
  std::set<ClassKey> found;
  open.push({0.0, start, {}, false, 0});
  while (!open.empty() && classes.size() < k) {
    Entry e = open.top();
    open.pop();
    if (e.terminal) {
      const ClassKey key{e.component, e.c};
      if (found.insert(key).second) classes.push_back({e.g, key});
      continue;
    }
    if (!closed.insert({e.v, e.c}).second) continue;
    if (!connected && comp[e.v] >= 0 && goals[comp[e.v]] == e.v) {
      const ClassKey key{static_cast<std::size_t>(comp[e.v]), e.c};
      if (found.insert(key).second) classes.push_back({e.g, key});
    }
    if (closed.size() > 2000000) break;
    base.for_each_neighbor(e.v, [&](std::uint32_t u, double cost, std::uint32_t inc) {
      const SparseSignature c = q.reduce(add(e.c, base.table().increment(inc)));
      if (connected) {
        if (in[u])  // reaching L closes the class through L back to the goal: c + inc - p(u)
          open.push({e.g + cost, u, q.reduce(add(c, p[u], -1)), true, static_cast<std::size_t>(comp[u])});
        else
          open.push({e.g + cost, u, c, false, 0});
      } else {
        open.push({e.g + ((in[e.v] && in[u]) ? collapse_cost : cost), u, c, false, 0});
      }
    });
  }
  return classes;
}

// The paper's figure: a rectangle with two obstacles, L the band of width 2 along the border, the start near the
// bottom one cell closer to the left obstacle than to the right one, the goal in a corner of L.
struct PaperScene {
  std::shared_ptr<hsig::kernel::Grid2D> grid = std::make_shared<hsig::kernel::Grid2D>();
  std::vector<std::pair<int, int>> points{{18, 20}, {41, 20}};
  std::vector<std::uint8_t> band;
  PaperScene() {
    grid->width = 60;
    grid->height = 40;
    grid->occupied.assign(60 * 40, 0);
    for (int y = 14; y < 26; ++y)
      for (int x = 0; x < 60; ++x)
        if ((x >= 13 && x < 24) || (x >= 36 && x < 47)) grid->occupied[y * 60 + x] = 1;
    band.assign(60 * 40, 0);
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 60; ++x)
        if (x < 2 || x >= 58 || y < 2 || y >= 38) band[y * 60 + x] = 1;
  }
  std::shared_ptr<s::GridSpace2D> space() const { return std::make_shared<s::GridSpace2D>(grid, points, true, 1.0); }
};

// A path of unit moves through the waypoints (straight or diagonal steps), as vertices of a 2-D grid space.
std::vector<std::uint32_t> walk(const s::GridSpace2D& sp, const std::vector<std::pair<int, int>>& waypoints) {
  std::vector<std::uint32_t> path{sp.vertex(waypoints[0].first, waypoints[0].second)};
  int x = waypoints[0].first, y = waypoints[0].second;
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    while (x != waypoints[i].first || y != waypoints[i].second) {
      x += (waypoints[i].first > x) - (waypoints[i].first < x);
      y += (waypoints[i].second > y) - (waypoints[i].second < y);
      EXPECT_TRUE(sp.free(x, y)) << x << "," << y;
      path.push_back(sp.vertex(x, y));
    }
  return path;
}

SparseSignature raw_signature(const s::GridSpace2D& sp, const std::vector<std::uint32_t>& path) {
  return s::path_signature(sp, path);
}

template <class Space>
s::SearchResult<std::uint32_t> search(const Space& space, std::uint32_t start, std::uint32_t goal, std::size_t k) {
  s::ClassQuery q;
  q.k = k;
  s::SearchBounds b;
  b.max_states = 4000000;
  return s::lifted_astar(space, start, goal, q, b);
}

}  // namespace

TEST(IntegerLattice, HermiteNormalFormIsCanonical) {
  s::IntegerLattice l;
  l.add(sig({{0, 4}, {1, 6}}));
  l.add(sig({{0, 6}, {1, 9}, {2, 3}}));
  l.add(sig({{0, 2}, {1, 3}}));  // 2 * this = the first: the lattice is spanned by (2,3,0) and (0,0,3)
  ASSERT_EQ(l.rank(), 2u);
  EXPECT_EQ(l.basis()[0].entries, sig({{0, 2}, {1, 3}}));
  EXPECT_EQ(l.basis()[1].entries, sig({{2, 3}}));
  // The same lattice from other generators has the same basis.
  s::IntegerLattice m;
  m.add(sig({{0, 2}, {1, 3}, {2, 3}}));
  m.add(sig({{0, 4}, {1, 6}, {2, 3}}));  // minus twice the first: (0, 0, -3)
  ASSERT_EQ(m.rank(), 2u);
  EXPECT_EQ(m.basis()[0].entries, l.basis()[0].entries);
  EXPECT_EQ(m.basis()[1].entries, l.basis()[1].entries);
  // reduce(a) == reduce(b) exactly when a - b lies in the lattice: random vectors and random lattice members.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> d(-9, 9);
  for (int t = 0; t < 500; ++t) {
    const SparseSignature a = sig({{0, d(rng)}, {1, d(rng)}, {2, d(rng)}, {3, d(rng)}});
    const int u = d(rng), v = d(rng);
    const SparseSignature member = sig({{0, 2 * u}, {1, 3 * u}, {2, 3 * v}});
    EXPECT_EQ(l.reduce(a), l.reduce(add(a, member))) << t;
    EXPECT_TRUE(l.contains(member));
    // (1, 0, 0) is not a member, nor is (0, 0, 1) or (2, 3, 1): a step off the lattice changes the class.
    for (const auto& off : {sig({{0, 1}}), sig({{2, 1}}), sig({{0, 2}, {1, 3}, {2, 1}}), sig({{3, 1}})}) {
      EXPECT_FALSE(l.contains(off));
      EXPECT_NE(l.reduce(a), l.reduce(add(a, off))) << t;
    }
  }
}

TEST(IntegerLattice, GcdStepsStayExact) {
  s::IntegerLattice l;
  l.add(sig({{5, 12}}));
  l.add(sig({{5, 18}}));
  ASSERT_EQ(l.rank(), 1u);
  EXPECT_EQ(l.basis()[0].entries, sig({{5, 6}}));
  EXPECT_EQ(l.reduce(sig({{5, -13}, {9, 2}})), sig({{5, 5}, {9, 2}}));
  l.add(sig({{5, 0}}));  // zero adds nothing
  l.add(sig({{1, 1}, {5, 4}}));
  ASSERT_EQ(l.rank(), 2u);
  EXPECT_EQ(l.basis()[0].entries, sig({{1, 1}, {5, 4}}));
  // 3 * (1, 4) - 2 * (0, 6) = (3, 0): reduce((3, 0)) is 0.
  EXPECT_TRUE(l.contains(sig({{1, 3}})));
}

TEST(CollapsedSpace, PaperExampleBothModesAgainstBruteForce) {
  const PaperScene scene;
  auto base = scene.space();
  const std::uint32_t start = base->vertex(29, 6), goal = base->vertex(0, 0);
  // Q from an explicit loop around the band: it encloses both obstacles.
  const auto band_loop = walk(*base, {{0, 0}, {59, 0}, {59, 39}, {0, 39}, {0, 0}});
  const SparseSignature q = raw_signature(*base, band_loop);
  ASSERT_EQ(q.size(), 2u);
  ASSERT_EQ(std::abs(q[0].second), 1);
  ASSERT_EQ(std::abs(q[1].second), 1);
  const Elimination elim{{q}};
  for (const bool connected : {false, true}) {
    SCOPED_TRACE(connected ? "connected" : "identified");
    s::CollapseOptions o;
    o.in_region = scene.band;
    o.mode = connected ? s::CollapseMode::Connected : s::CollapseMode::Identified;
    s::CollapsedSpace<s::GridSpace2D> space(base, o, goal);
    ASSERT_EQ(space.component_count(), 1u);
    ASSERT_EQ(space.lattice().rank(), 1u);
    EXPECT_TRUE(space.lattice().contains(q));
    space.set_cost_to_go(s::exact_cost_to_go(space, goal));
    const auto r = search(space, start, goal, 5);
    ASSERT_EQ(r.classes.size(), 5u);
    const auto brute = brute_force(*base, scene.band, 0.0, connected, start, goal, elim, 5);
    ASSERT_EQ(brute.size(), 5u);
    std::set<SparseSignature> reps;
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_NEAR(r.classes[i].cost, brute[i].first, 1e-9) << i;
      const auto split = s::split_collapsed(r.classes[i].signature);
      EXPECT_EQ(split.component, 0u);
      // The path's own signature, reduced by the test's elimination: the classes differ pairwise modulo Q.
      const auto& path = r.classes[i].path;
      ASSERT_EQ(path.front(), start);
      ASSERT_EQ(path.back(), goal);
      EXPECT_TRUE(reps.insert(elim.reduce(raw_signature(*base, path))).second) << i;
      EXPECT_EQ(space.lattice().reduce(raw_signature(*base, path)), split.signature) << i;
      if (connected) {
        // The part outside L is one piece: once in L, the path stays in L.
        std::size_t first = 0;
        while (!scene.band[path[first]]) ++first;
        for (std::size_t j = first; j < path.size(); ++j) EXPECT_TRUE(scene.band[path[j]]) << i << " step " << j;
      }
    }
  }
  // Once counter-clockwise around the left obstacle and once clockwise around the right one are one class; around
  // one obstacle or the other in the same sense, or around one obstacle and not at all, are not.
  s::CollapseOptions o;
  o.in_region = scene.band;
  s::CollapsedSpace<s::GridSpace2D> space(base, o, goal);
  const auto direct = walk(*base, {{29, 6}, {2, 6}, {0, 0}});
  const auto left_ccw = walk(*base, {{29, 6}, {29, 30}, {8, 30}, {8, 6}, {2, 6}, {0, 0}});
  const auto left_cw = walk(*base, {{29, 6}, {8, 6}, {8, 30}, {29, 30}, {29, 6}, {2, 6}, {0, 0}});
  const auto right_cw = walk(*base, {{29, 6}, {29, 30}, {52, 30}, {52, 6}, {29, 6}, {2, 6}, {0, 0}});
  const auto right_ccw = walk(*base, {{29, 6}, {52, 6}, {52, 30}, {29, 30}, {29, 6}, {2, 6}, {0, 0}});
  const auto& Q = space.lattice();
  auto cls = [&](const std::vector<std::uint32_t>& p) { return Q.reduce(raw_signature(*base, p)); };
  EXPECT_NE(raw_signature(*base, left_ccw), raw_signature(*base, right_cw));
  EXPECT_EQ(cls(left_ccw), cls(right_cw));
  EXPECT_EQ(cls(left_cw), cls(right_ccw));
  EXPECT_NE(cls(left_ccw), cls(right_ccw));
  EXPECT_NE(cls(left_ccw), cls(direct));
  EXPECT_NE(cls(right_cw), cls(direct));
}

TEST(CollapsedSpace, TwoComponentsAreSearchedTogether) {
  const PaperScene scene;
  auto base = scene.space();
  // Two strips that enclose nothing: Q = 0; the goal in the left one, the right one's goal its lowest vertex.
  std::vector<std::uint8_t> two(60 * 40, 0);
  for (int y = 10; y < 30; ++y) {
    two[y * 60 + 1] = two[y * 60 + 2] = 1;
    two[y * 60 + 56] = two[y * 60 + 57] = 1;
  }
  const std::uint32_t start = base->vertex(29, 6), goal = base->vertex(1, 20);
  s::CollapseOptions o;
  o.in_region = two;
  s::CollapsedSpace<s::GridSpace2D> space(base, o, goal);
  ASSERT_EQ(space.component_count(), 2u);
  EXPECT_EQ(space.component_goal(0), goal);
  EXPECT_EQ(space.component_goal(1), base->vertex(56, 10));
  EXPECT_EQ(space.lattice().rank(), 0u);
  space.set_cost_to_go(s::exact_cost_to_go(space, goal));
  const auto r = search(space, start, goal, 6);
  ASSERT_EQ(r.classes.size(), 6u);
  const auto brute = brute_force(*base, two, 0.0, false, start, goal, Elimination{}, 6);
  ASSERT_EQ(brute.size(), 6u);
  std::set<std::size_t> reached;
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(r.classes[i].cost, brute[i].first, 1e-9) << i;
    const auto split = s::split_collapsed(r.classes[i].signature);
    reached.insert(split.component);
    EXPECT_EQ(r.classes[i].path.back(), space.component_goal(split.component));
  }
  EXPECT_EQ(reached.size(), 2u) << "the classes of both components are merged in cost order";
  // A goal outside L is refused.
  EXPECT_THROW(s::CollapsedSpace<s::GridSpace2D>(base, o, start), hsig::kernel::InputError);
}

TEST(CollapsedSpace, SlabsOfAThreeDimensionalGrid) {
  auto grid = std::make_shared<const hsig::kernel::GridND>(hsig::io::read_grid_json(kSearch + "ring_pillar_16.json"));
  const hsig::kernel::Chain skeleton = hsig::io::read_chain_any(kSearch + "ring_pillar_skeleton.json");
  ASSERT_EQ(skeleton.components.size(), 2u);
  // The first shadow direction generic for every edge (all labelled up front, so no search meets a special one).
  std::shared_ptr<s::GridSpaceND> base;
  for (int attempt = 0; attempt < 8 && !base; ++attempt) {
    try {
      base = std::make_shared<s::GridSpaceND>(grid, skeleton, true, 1.0, attempt);
      base->precompute_increments(1);
    } catch (const hsig::kernel::DegenerateDirection&) {
      base.reset();
    }
  }
  ASSERT_TRUE(base);
  const std::uint32_t start = grid->index({0, 8, 8});
  auto slab = [&](int z0, int z1) {
    std::vector<std::uint8_t> in(grid->size(), 0);
    for (std::uint32_t v = 0; v < grid->size(); ++v) {
      const auto c = grid->cell(v);
      in[v] = c[2] >= z0 && c[2] <= z1 && grid->free(c);
    }
    return in;
  };
  // The bottom slab: loops in it go around the floor-to-ceiling pillar, not through the ring.
  {
    const auto in = slab(0, 1);
    const std::uint32_t goal = grid->index({0, 0, 0});
    s::CollapseOptions o;
    o.in_region = in;
    s::CollapsedSpace<s::GridSpaceND> space(base, o, goal);
    ASSERT_EQ(space.lattice().rank(), 1u);
    // The test's own generator: a square loop in the slab around the pillar.
    std::vector<std::uint32_t> loop;
    for (int x = 9; x <= 15; ++x) loop.push_back(grid->index({x, 4, 0}));
    for (int y = 5; y <= 12; ++y) loop.push_back(grid->index({15, y, 0}));
    for (int x = 14; x >= 9; --x) loop.push_back(grid->index({x, 12, 0}));
    for (int y = 11; y >= 4; --y) loop.push_back(grid->index({9, y, 0}));
    const SparseSignature around_pillar = s::path_signature(*base, loop);
    ASSERT_EQ(around_pillar.size(), 1u);
    ASSERT_EQ(std::abs(around_pillar[0].second), 1);
    EXPECT_TRUE(space.lattice().contains(around_pillar));
    space.set_cost_to_go(s::exact_cost_to_go(space, goal));
    const auto r = search(space, start, goal, 3);
    ASSERT_EQ(r.classes.size(), 3u);
    const auto brute = brute_force(*base, in, 0.0, false, start, goal, Elimination{{around_pillar}}, 3);
    ASSERT_EQ(brute.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(r.classes[i].cost, brute[i].first, 1e-9) << i;
      // Canonical signatures keep the ring's winding and no pillar entry (the pillar's is reduced to 0).
      const auto split = s::split_collapsed(r.classes[i].signature);
      for (const auto& [k, v] : split.signature) EXPECT_NE(k, around_pillar[0].first) << i;
    }
  }
  // A slab through the ring's plane: it holds loops around the ring's tube and around the pillar, Q is all of
  // Z^2, and every path to the goal is one class — the lifted graph is finite and the search exhausts it.
  {
    const auto in = slab(6, 10);
    const std::uint32_t goal = grid->index({0, 0, 8});
    s::CollapseOptions o;
    o.in_region = in;
    s::CollapsedSpace<s::GridSpaceND> space(base, o, goal);
    EXPECT_EQ(space.lattice().rank(), 2u);
    space.set_cost_to_go(s::exact_cost_to_go(space, goal));
    const auto r = search(space, start, goal, 3);
    EXPECT_EQ(r.classes.size(), 1u);
    EXPECT_EQ(r.stop, s::StopReason::Exhausted);
  }
}

// ---- the command line --------------------------------------------------------------------------------------------

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

TEST(CollapseCli, PaperExampleBothModesWithLatticeAndPicture) {
  using nlohmann::json;
  hsig::test::TempDir d("hsig_collapse_cli");
  const std::string q = kSearch + "quotient/";
  const std::string base =
      "plan --map " + q + "two_obstacles.map --start 29,6 --goal 0,0 -k 5 --collapse " + q + "border_band.mask.map";
  std::vector<double> costs[2];
  json first_signature;  // of the identified graph's least-cost class
  for (int mode = 0; mode < 2; ++mode) {
    const std::string out = d / ("plan" + std::to_string(mode) + ".json"), svg = d / "plan.svg";
    const auto r = hsig::test::run_cli(base + (mode ? " --connected" : "") + " --json " + out + " --svg " + svg);
    ASSERT_EQ(r.status, 0) << r.err;
    std::string report;
    EXPECT_EQ(hsig::test::validate_json("plan.schema.json", {out}, &report), 0) << report;
    std::ifstream in(out);
    const json j = json::parse(in);
    EXPECT_EQ(j["collapse"]["mode"], mode ? "connected" : "identified");
    EXPECT_EQ(j["collapse"]["rank"], 1);
    // The band encloses both obstacles: Q is spanned by (1, 1) (both windings, same sense).
    EXPECT_EQ(j["collapse"]["lattice"], json::parse("[[1, 1]]"));
    EXPECT_EQ(j["collapse"]["vertices"], 2 * 60 + 2 * 60 + 2 * 36 + 2 * 36);
    ASSERT_EQ(j["classes"].size(), 5u);
    if (mode == 0) first_signature = j["classes"][0]["signature"];
    std::set<std::vector<long long>> canon;
    for (const auto& c : j["classes"]) {
      costs[mode].push_back(c["cost"].get<double>());
      canon.insert(c["signature"].get<std::vector<long long>>());
      // The canonical signature is the raw one modulo (1, 1): the pivot entry brought to 0.
      const auto raw = c["raw_signature"].get<std::vector<long long>>();
      const auto sig = c["signature"].get<std::vector<long long>>();
      EXPECT_EQ(sig[0], 0);
      EXPECT_EQ(sig[1], raw[1] - raw[0]);
    }
    EXPECT_EQ(canon.size(), 5u);
    std::ifstream sv(svg);
    const std::string text((std::istreambuf_iterator<char>(sv)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("#f7e08a"), std::string::npos) << "the region's fill";
    EXPECT_NE(text.find("stroke-dasharray"), std::string::npos) << "the paths' parts inside L";
  }
  // --target names a class by any of its signatures: (1, 3) is (0, 2) modulo (1, 1), the identified graph's class
  // of cost 42 above; --block removes it from the k best; --target-path names it by a path (once around the
  // band — right, up, left and down to the goal — which differs from the least-cost class's path, straight down
  // and left to the goal, by the loop around the band: one class, whatever the raw signatures).
  {
    const auto t = hsig::test::run_cli(base + " --target 1,3");
    ASSERT_EQ(t.status, 0) << t.err;
    const json j = json::parse(t.out);
    ASSERT_EQ(j["classes"].size(), 1u);
    EXPECT_EQ(j["classes"][0]["signature"], json::parse("[0, 2]"));
    EXPECT_NEAR(j["classes"][0]["cost"].get<double>(), costs[0][2], 1e-9);
    const auto b = hsig::test::run_cli(base + " --block '1,3'");
    ASSERT_EQ(b.status, 0) << b.err;
    const json jb = json::parse(b.out);  // kept: a range-for over a member of a temporary would dangle
    for (const auto& c : jb["classes"]) EXPECT_NE(c["signature"], json::parse("[0, 2]"));
    std::string around = "29,6";
    for (int y = 5; y >= 0; --y) around += ";29," + std::to_string(y);
    for (int x = 30; x <= 59; ++x) around += ";" + std::to_string(x) + ",0";
    for (int y = 1; y <= 39; ++y) around += ";59," + std::to_string(y);
    for (int x = 58; x >= 0; --x) around += ";" + std::to_string(x) + ",39";
    for (int y = 38; y >= 0; --y) around += ";0," + std::to_string(y);
    const auto tp = hsig::test::run_cli(base + " --target-path '" + around + "'");
    ASSERT_EQ(tp.status, 0) << tp.err;
    const json jp = json::parse(tp.out);
    ASSERT_EQ(jp["classes"].size(), 1u);
    EXPECT_EQ(jp["classes"][0]["signature"], first_signature);
    EXPECT_NEAR(jp["classes"][0]["cost"].get<double>(), costs[0][0], 1e-9);
  }
  // The connected variant's paths are at least as long, class by class in cost order, and its first two agree
  // (they reach L without re-entering it).
  for (std::size_t i = 0; i < 5; ++i) EXPECT_GE(costs[1][i] + 1e-9, costs[0][i]) << i;
  EXPECT_NEAR(costs[0][0], costs[1][0], 1e-9);
}

TEST(CollapseCli, TwoStripsAreTwoComponents) {
  using nlohmann::json;
  const std::string q = kSearch + "quotient/";
  const auto r = hsig::test::run_cli("plan --map " + q + "two_obstacles.map --start 29,6 --goal 1,20 -k 6 --collapse " +
                                     q + "two_strips.mask.map");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["collapse"]["components"].size(), 2u);
  EXPECT_EQ(j["collapse"]["components"][0]["goal"], json::parse("[1, 20]"));
  EXPECT_EQ(j["collapse"]["components"][1]["goal"], json::parse("[56, 10]"));  // the lowest vertex of the other
  EXPECT_EQ(j["collapse"]["rank"], 0);
  std::set<int> reached;
  for (const auto& c : j["classes"]) {
    reached.insert(c["collapse_component"].get<int>());
    EXPECT_EQ(c["signature"], c["raw_signature"]);  // Q = 0: nothing to reduce
    const auto goal = j["collapse"]["components"][c["collapse_component"].get<int>()]["goal"];
    EXPECT_EQ(c["path"].back(), goal);
  }
  EXPECT_EQ(reached.size(), 2u);
}

TEST(CollapseCli, BadRegionsAndOptionsAreRefused) {
  hsig::test::TempDir d("hsig_collapse_bad");
  const std::string q = kSearch + "quotient/";
  const std::string map = "plan --map " + q + "two_obstacles.map --start 29,6 ";
  auto refused = [](const hsig::test::CliRun& r, const std::vector<std::string>& words) {
    EXPECT_EQ(r.status, 2) << r.err;
    for (const auto& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << w << " not in: " << r.err;
  };
  refused(hsig::test::run_cli(map + "--goal 5,5 --collapse " + q + "border_band.mask.map"), {"--goal"});
  refused(hsig::test::run_cli("plan --map " + q + "two_obstacles.map --start 1,1 --goal 0,0 --connected --collapse " +
                              q + "border_band.mask.map"),
          {"--start", "--connected"});
  // A region over an obstacle: the mask is the map itself.
  refused(hsig::test::run_cli(map + "--goal 0,0 --collapse " + q + "two_obstacles.map"),
          {"two_obstacles.map", "free space", "cell 13,14"});
  refused(hsig::test::run_cli(map + "--goal 0,0 --collapse-cost 1"), {"--collapse-cost"});
  refused(hsig::test::run_cli(map + "--goal 0,0 --connected"), {"--connected"});
  refused(hsig::test::run_cli(map + "--goal 0,0 --heuristic octile --collapse " + q + "border_band.mask.map"),
          {"--heuristic"});
  refused(hsig::test::run_cli(map + "--goal 0,0 --collapse-cost -1 --collapse " + q + "border_band.mask.map"),
          {"--collapse-cost"});
  refused(hsig::test::run_cli("plan --map " + kSearch + "xyt_crossing.time.json --start 5,1 --goal 5,7 --collapse " +
                              q + "border_band.mask.map"),
          {"--collapse"});
  // A mask of another size.
  refused(hsig::test::run_cli("plan --collapse " + q + "border_band.mask.map"), {"border_band.mask.map", "60 x 40"});
}

TEST(CollapseCli, GridJsonAndRoadmapRegions) {
  using nlohmann::json;
  hsig::test::TempDir d("hsig_collapse_kinds");
  // Grid JSON: the bottom slab of ring_pillar_16 (free cells with z <= 1) as a mask; loops in it go around the
  // pillar, so Q has rank 1 and no class differs by a winding about the pillar alone.
  const auto grid = hsig::io::read_grid_json(kSearch + "ring_pillar_16.json");
  json mask;
  mask["shape"] = grid.shape;
  mask["occupied"] = json::array();
  for (std::uint32_t v = 0; v < grid.size(); ++v) {
    const auto c = grid.cell(v);
    if (c[2] <= 1 && grid.free(c)) mask["occupied"].push_back(c);
  }
  {
    std::ofstream o(d / "slab.json");
    o << mask.dump();
  }
  const auto r =
      hsig::test::run_cli("plan --map " + kSearch + "ring_pillar_16.json --skeleton " + kSearch +
                          "ring_pillar_skeleton.json --start 0,8,8 --goal 0,0,0 -k 3 --collapse " + (d / "slab.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["collapse"]["rank"], 1);
  ASSERT_EQ(j["classes"].size(), 3u);
  std::set<std::vector<long long>> canon;
  for (const auto& c : j["classes"]) canon.insert(c["signature"].get<std::vector<long long>>());
  EXPECT_EQ(canon.size(), 3u);
  // Roadmaps: the vertex key 'collapse'.  A 3 x 3 lattice of vertices around one obstacle at its centre, the
  // left column collapsed: no cycle of L encloses the obstacle, so Q = 0 and the two sides are two classes.
  std::ofstream g(d / "ring.graphml");
  g << "<?xml version=\"1.0\"?>\n<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">\n"
       "<key id=\"x\" for=\"node\" attr.name=\"x\" attr.type=\"double\"/>\n"
       "<key id=\"y\" for=\"node\" attr.name=\"y\" attr.type=\"double\"/>\n"
       "<key id=\"c\" for=\"node\" attr.name=\"collapse\" attr.type=\"double\"/>\n"
       "<graph edgedefault=\"undirected\">\n";
  for (int i = 0; i < 9; ++i)
    g << "<node id=\"n" << i << "\"><data key=\"x\">" << i % 3 << "</data><data key=\"y\">" << i / 3
      << "</data><data key=\"c\">" << (i % 3 == 0 ? 1 : 0) << "</data></node>\n";
  const int edges[][2] = {{0, 1}, {1, 2}, {3, 4}, {4, 5}, {6, 7}, {7, 8},
                          {0, 3}, {3, 6}, {1, 4}, {4, 7}, {2, 5}, {5, 8}};
  for (const auto& e : edges) g << "<edge source=\"n" << e[0] << "\" target=\"n" << e[1] << "\"/>\n";
  g << "</graph>\n</graphml>\n";
  g.close();
  hsig::io::write_chain_any(d / "centre.json",
                            hsig::kernel::Chain{2, {hsig::kernel::point_cycle(Eigen::Vector2d(1.5, 1.5))}});
  // Vertex 4 is at (1, 1); the obstacle at (1.5, 1.5) sits inside the square 4-5-8-7.
  const auto rm = hsig::test::run_cli("plan --map " + (d / "ring.graphml") + " --skeleton " + (d / "centre.json") +
                                      " --start '#5' --goal '#3' -k 2 --collapse collapse");
  ASSERT_EQ(rm.status, 0) << rm.err;
  const json jr = json::parse(rm.out);
  EXPECT_EQ(jr["collapse"]["rank"], 0);
  EXPECT_EQ(jr["collapse"]["components"].size(), 1u);
  EXPECT_EQ(jr["classes"].size(), 2u);
  const auto bad = hsig::test::run_cli("plan --map " + (d / "ring.graphml") + " --skeleton " + (d / "centre.json") +
                                       " --start '#5' --goal '#3' --collapse other");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--collapse"), std::string::npos) << bad.err;
  // A key value other than 0 or 1 is refused by the reader, naming the file and the vertex.
  {
    std::ifstream in(d / "ring.graphml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("<data key=\"c\">1</data>"), 22, "<data key=\"c\">2</data>");
    std::ofstream(d / "bad.graphml") << text;
  }
  const auto two = hsig::test::run_cli("plan --map " + (d / "bad.graphml") + " --skeleton " + (d / "centre.json") +
                                       " --start '#5' --goal '#3' --collapse collapse");
  EXPECT_EQ(two.status, 2);
  EXPECT_NE(two.err.find("bad.graphml"), std::string::npos) << two.err;
  EXPECT_NE(two.err.find("vertex 0"), std::string::npos) << two.err;
}
