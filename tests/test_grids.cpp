// Bit-packed occupancy (kernel::BitVector) and the grid spaces' moves read from it: every bit operation against a
// byte per bit, and every cell's moves against the box rule (docs/design.md §4) enumerated from coordinates alone; the
// grids' heuristics against the exact cost-to-go.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include "hsig/kernel/bit_vector.hpp"
#include "hsig/kernel/index_divider.hpp"
#include "hsig/kernel/large_array.hpp"
#include "hsig/search/cost_to_go.hpp"
#include "hsig/search/grid_space_nd.hpp"
#include "hsig/search/time_grid_space.hpp"

using namespace hsig;
using namespace hsig::kernel;
using namespace hsig::search;

namespace {

TEST(LargeArray, KeepsItsContentsAcrossTheThresholdAndAlignsLargeBuffers) {
  // Grown one element at a time from empty past 4 MiB (every reallocation below, at and above the threshold), then
  // shrunk and copied: each element keeps its value, and every buffer of the threshold or more starts on a huge page.
  using Alloc = LargeArrayAllocator<std::uint64_t>;
  constexpr std::size_t kLarge = Alloc::kThreshold / sizeof(std::uint64_t);
  LargeArray<std::uint64_t> a;
  std::size_t large_buffers = 0;
  const std::uint64_t* last = nullptr;
  for (std::size_t i = 0; i < 3 * kLarge; ++i) {
    a.push_back(i * 0x9E3779B97F4A7C15ull);
    if (a.data() != last && a.capacity() * sizeof(std::uint64_t) >= Alloc::kThreshold) {
      ++large_buffers;
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.data()) % Alloc::kHugePage, 0u) << a.capacity();
    }
    last = a.data();
  }
  EXPECT_GE(large_buffers, 2u);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], i * 0x9E3779B97F4A7C15ull) << i;
  LargeArray<std::uint64_t> b(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(kLarge / 2));  // a small copy
  a.resize(kLarge + 1);
  a.shrink_to_fit();
  EXPECT_EQ(a.back(), kLarge * 0x9E3779B97F4A7C15ull);
  for (std::size_t i = 0; i < b.size(); ++i) ASSERT_EQ(b[i], a[i]) << i;
  LargeArray<std::uint8_t> zeros(Alloc::kThreshold + 1, 0);  // a fill of the mapped pages
  EXPECT_EQ(std::count(zeros.begin(), zeros.end(), 0), static_cast<std::ptrdiff_t>(zeros.size()));
}

TEST(IndexDivider, AgreesWithTheHardwareDivisionForEvery32BitDividendItMeets) {
  // The divisors of real axes (1, powers of two, odd and prime lengths) and the extremes of the 32-bit range, each
  // against dividends at and around every multiple boundary that can round wrongly (q d - 1, q d, q d + 1 for the
  // largest quotients), the range's ends and random values: quotient and remainder equal / and %.
  std::vector<std::uint32_t> divisors = {1,        2,        3,           5,           7,           10,         63,
                                         64,       65,       100,         127,         128,         129,        255,
                                         256,      257,      1000,        4097,        65535,       65536,      65537,
                                         1u << 20, 3u << 20, 2147483647u, 2147483648u, 4294967291u, 4294967295u};
  std::mt19937_64 rng(20261221);
  for (int i = 0; i < 200; ++i) divisors.push_back(static_cast<std::uint32_t>(rng() >> 32) | 1u);
  for (int i = 0; i < 200; ++i) divisors.push_back(static_cast<std::uint32_t>(rng() % 5000) + 1);
  std::size_t checked = 0;
  for (const std::uint32_t d : divisors) {
    const IndexDivider div(d);
    ASSERT_EQ(div.divisor(), d);
    std::vector<std::uint32_t> as = {0, 1, d - 1, d, 4294967295u, 4294967294u, 2147483648u, 2147483647u};
    const std::uint32_t top = 4294967295u / d;
    for (std::uint32_t q : {top, top - (top > 0), top / 2, std::uint32_t{1}}) {
      const std::uint64_t base = std::uint64_t{q} * d;
      for (std::int64_t off : {-1, 0, 1})
        if (const std::int64_t a = static_cast<std::int64_t>(base) + off; a >= 0 && a <= 4294967295LL)
          as.push_back(static_cast<std::uint32_t>(a));
    }
    for (int i = 0; i < 300; ++i) as.push_back(static_cast<std::uint32_t>(rng()));
    for (const std::uint32_t a : as) {
      std::uint32_t q = 0, r = 0;
      div.divide(a, q, r);
      ASSERT_EQ(q, a / d) << a << " / " << d;
      ASSERT_EQ(r, a % d) << a << " % " << d;
      ASSERT_EQ(div.quotient(a), a / d);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100000u);
  EXPECT_THROW(IndexDivider(0), InputError);
}

TEST(BitVector, AgreesWithABytePerBit) {
  std::mt19937 rng(7);
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{63}, std::size_t{64}, std::size_t{65},
                              std::size_t{200}, std::size_t{1031}}) {
    std::vector<std::uint8_t> bytes(n);
    for (auto& b : bytes) b = rng() % 3 == 0;
    BitVector bits = BitVector::from_bytes(bytes);
    ASSERT_EQ(bits.size(), n);
    EXPECT_EQ(bits.to_bytes(), bytes);
    std::size_t ones = 0;
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(bits[i], bytes[i] != 0) << "bit " << i;
      ones += bytes[i];
    }
    EXPECT_EQ(bits.count(), ones);
    // bits_from(i): bit k of the result is bit i + k for the 57 bits after i (0 past the end).
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t w = bits.bits_from(i);
      for (std::size_t k = 0; k < 57; ++k)
        ASSERT_EQ((w >> k) & 1u, i + k < n ? bytes[i + k] : 0u) << "bits_from(" << i << ") bit " << k;
    }
    // Writes through the reference, and fills over word boundaries.
    for (std::size_t t = 0; t < 50 && n; ++t) {
      const std::size_t a = rng() % n, b = a + rng() % (n - a + 1);
      const bool v = rng() & 1u;
      bits.fill(a, b, v);
      for (std::size_t i = a; i < b; ++i) bytes[i] = v;
      const std::size_t j = rng() % n;
      bits[j] = !bits[j];
      bytes[j] = !bytes[j];
    }
    EXPECT_EQ(bits.to_bytes(), bytes);
  }
}

TEST(BitVector, AssignResizeAndTheTailStayExact) {
  BitVector b(130, true);
  EXPECT_EQ(b.count(), 130u);  // the words past the end hold no stray ones
  EXPECT_EQ(b.bits_from(129), 1u);
  b.resize(70);
  EXPECT_EQ(b.count(), 70u);
  EXPECT_EQ(b.bits_from(64), 0x3Fu);  // bits 64..69, nothing past 70
  b.resize(140, false);
  EXPECT_EQ(b.count(), 70u);
  b.resize(150, true);
  EXPECT_EQ(b.count(), 80u);
  EXPECT_FALSE(b[139]);
  EXPECT_TRUE(b[140]);
  b.assign(5, false);
  EXPECT_EQ(b.count(), 0u);
  EXPECT_EQ(b, BitVector({0, 0, 0, 0, 0}));
  EXPECT_NE(b, BitVector({0, 0, 0, 0, 1}));
  const BitVector listed{1, 0, 2, 0};
  EXPECT_EQ(listed.to_bytes(), (std::vector<std::uint8_t>{1, 0, 1, 0}));
  EXPECT_LE(BitVector(256 * 256 * 256).bytes(), (256u * 256 * 256) / 8 + 16);  // a bit per cell: 2 MiB for 256^3
}

// A random grid of `shape`, a fraction `density` of its cells occupied.
std::shared_ptr<const GridND> random_grid(const std::vector<int>& shape, double density, unsigned seed) {
  auto g = std::make_shared<GridND>();
  g->shape = shape;
  g->occupied.assign(g->size(), false);
  std::mt19937 rng(seed);
  std::bernoulli_distribution b(density);
  for (std::size_t i = 0; i < g->size(); ++i) g->occupied[i] = b(rng);
  return g;
}

Chain no_skeleton(int D) {
  Chain c;
  c.dimension = D;
  return c;
}

using Move = std::tuple<std::uint32_t, long long>;  // target, cost in millionths

// The moves from cell c by the box rule alone: to c + o for every offset o in {-1, 0, 1}^S (o != 0, and with one
// non-zero entry unless `chebyshev`; o = 0 too when `with_wait`) whose box — c + s for every s that keeps a subset of
// o's non-zero entries, the empty one included when `origin` — has every cell inside and free in each of `layers`
// (0: the cell's own layer, 1: the next).  Space-time: the last axis is time, S = D - 1, `layer` its stride.
std::set<Move> box_rule_moves(const GridND& g, const std::vector<int>& c, int S, bool chebyshev, bool with_wait,
                              bool origin, const std::vector<int>& layers, double extra_cost) {
  std::set<Move> out;
  const int D = g.dims();
  std::vector<int> o(S, -1);
  while (true) {
    int nz = 0;
    for (int x : o) nz += x != 0;
    if ((nz == 0 && with_wait) || nz == 1 || (chebyshev && nz > 1)) {
      bool ok = true;
      std::vector<int> axes;
      for (int d = 0; d < S; ++d)
        if (o[d]) axes.push_back(d);
      for (unsigned m = origin ? 0 : 1; m < (1u << axes.size()) && ok; ++m)
        for (int l : layers) {
          std::vector<int> q = c;
          for (std::size_t i = 0; i < axes.size(); ++i)
            if (m >> i & 1u) q[axes[i]] += o[axes[i]];
          if (S < D) q[S] += l;
          ok = ok && g.free(q);
        }
      if (ok) {
        std::vector<int> t = c;
        for (int d = 0; d < S; ++d) t[d] += o[d];
        if (S < D) t[S] += 1;
        out.insert({g.index(t), std::llround(1e6 * (std::sqrt(static_cast<double>(nz)) + extra_cost))});
      }
    }
    int d = 0;
    while (d < S && o[d] == 1) o[d++] = -1;
    if (d == S) break;
    ++o[d];
  }
  return out;
}

// Every cell's moves by space.for_each_move against want(v, cell), the box rule's; `what` names the grid in
// failures.  Expects some moves in all (the comparison is not between empty sets).
template <class Space, class Want>
void expect_moves(const Space& space, const GridND& g, Want&& want, const std::string& what) {
  std::size_t moves = 0;
  for (std::uint32_t v = 0; v < g.size(); ++v) {
    std::set<Move> got;
    space.for_each_move(v, [&](std::uint32_t u, double cost) { got.insert({u, std::llround(1e6 * cost)}); });
    ASSERT_EQ(got, want(v, g.cell(v))) << what << ", cell " << v;
    moves += got.size();
  }
  EXPECT_GT(moves, 0u) << what;
}

TEST(GridMoves, EveryCellsMovesFollowTheBoxRule) {
  // Shapes whose cells are mostly on faces or near them, in 2-D to 4-D; axis moves and all moves (4-D with all
  // moves has 80, past the 64-move masks: the per-box-cell route).
  const std::vector<std::vector<int>> shapes = {{9, 7}, {70, 3}, {6, 5, 4}, {67, 3, 3}, {4, 3, 5, 3}};
  unsigned seed = 1;
  for (const auto& shape : shapes)
    for (const bool chebyshev : {false, true})
      for (const double density : {0.15, 0.4}) {
        const auto g = random_grid(shape, density, seed++);
        const GridSpaceND space(g, no_skeleton(g->dims()), chebyshev, 1.0);
        expect_moves(
            space, *g,
            [&](std::uint32_t v, const std::vector<int>& c) {
              return g->occupied[v] ? std::set<Move>{}
                                    : box_rule_moves(*g, c, g->dims(), chebyshev, false, false, {0}, 0.0);
            },
            "grid " + std::to_string(g->dims()) + "-D" + (chebyshev ? ", all moves" : ", axis moves"));
      }
}

TEST(GridMoves, TimeGridsOfMoreThanEightSpatialAxesAreRefused) {
  // The heuristic and the moves keep per-axis arrays of kMaxGridDimensions spatial axes: a ninth is refused by
  // name, not written past them.
  GridND g;
  g.shape.assign(kMaxGridDimensions + 2, 2);  // 9 spatial axes and time
  g.occupied.assign(g.size(), 0);
  Chain skeleton;
  skeleton.dimension = kMaxGridDimensions + 2;
  try {
    TimeGridSpace(std::make_shared<const GridND>(g), skeleton, 0.1, 1);
    FAIL() << "a time grid of 9 spatial axes was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 8 spatial axes, not 9"), std::string::npos) << e.what();
  }
}

TEST(GridMoves, AnAxisOfNoCellsIsRefusedByName) {
  // The spaces divide cell indices by every axis length (IndexDivider): an empty axis is refused, naming it.
  for (const bool time_grid : {false, true}) {
    GridND g;
    g.shape = {4, 0, 3};
    g.occupied.assign(g.size(), 0);
    Chain skeleton;
    skeleton.dimension = 3;
    try {
      if (time_grid)
        TimeGridSpace(std::make_shared<const GridND>(g), skeleton, 0.1, 1);
      else
        GridSpaceND(std::make_shared<const GridND>(g), skeleton, true, 1.0, 1);
      FAIL() << "an axis of length 0 was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("axis 1 has length 0"), std::string::npos) << e.what();
    }
  }
}

TEST(GridMoves, EveryTimeStepFollowsTheBoxRuleAtBothTimes) {
  const std::vector<std::vector<int>> shapes = {{8, 6, 5}, {66, 3, 4}, {5, 4, 3, 4}};
  unsigned seed = 100;
  for (const auto& shape : shapes)
    for (const double density : {0.1, 0.3}) {
      const auto g = random_grid(shape, density, seed++);
      const double time_cost = 0.25;
      const TimeGridSpace space(g, no_skeleton(g->dims()), time_cost, 1);
      const int S = g->dims() - 1;
      expect_moves(
          space, *g,
          [&](std::uint32_t, const std::vector<int>& c) {
            return c[S] + 1 < shape[S] ? box_rule_moves(*g, c, S, true, true, true, {0, 1}, time_cost)
                                       : std::set<Move>{};
          },
          "space-time grid " + std::to_string(g->dims()) + "-D");
    }
}

}  // namespace

namespace {

// The geometric heuristics of grid and time-grid spaces against the moves and the exact cost-to-go: consistent on
// every move (h(v) <= cost + h(u)), zero at the goal, and never above the true cost (admissible) — on random grids,
// where the bound is tight along obstacle-free stretches.
template <class Space>
void expect_consistent_and_admissible(const Space& space, std::uint32_t goal, const char* what) {
  const CostToGo exact = exact_cost_to_go(space, goal);
  std::size_t tight = 0, reachable = 0;
  for (std::uint32_t v = 0; v < space.vertex_count(); ++v) {
    const double h = space.heuristic(v, goal);
    space.for_each_move(v, [&](std::uint32_t u, double cost) {
      ASSERT_LE(h, cost + space.heuristic(u, goal) + 1e-12) << what << ": move " << v << " -> " << u;
    });
    if (!std::isfinite((*exact)[v])) continue;
    ++reachable;
    ASSERT_LE(h, (*exact)[v] + 1e-12) << what << ": vertex " << v;
    tight += h > (*exact)[v] - 1e-9;
  }
  EXPECT_GT(reachable, space.vertex_count() / 4) << what;
  EXPECT_GT(tight, 10u) << what;  // the comparison is not with a heuristic of 0
}

TEST(GridHeuristics, OctileAndTimeCostAreConsistentAndBelowTheCostToGo) {
  const auto g3 = random_grid({9, 8, 7}, 0.12, 5);
  std::vector<int> goal3 = {4, 4, 3};
  auto* cells = const_cast<GridND*>(g3.get());
  cells->occupied[cells->index(goal3)] = false;
  for (const bool chebyshev : {true, false}) {
    GridSpaceND space(g3, no_skeleton(3), chebyshev, 0.5);
    expect_consistent_and_admissible(space, space.vertex(goal3), chebyshev ? "3-D grid, all moves" : "3-D, axis");
  }
  const auto gt = random_grid({7, 6, 5, 9}, 0.1, 6);  // x, y, z, t
  for (int t = 0; t < 9; ++t) const_cast<GridND*>(gt.get())->occupied[gt->index({3, 3, 2, t})] = false;
  for (const double time_cost : {0.0, 0.1, 2.0}) {
    TimeGridSpace space(gt, no_skeleton(4), time_cost, 1);
    expect_consistent_and_admissible(space, space.vertex({3, 3, 2, 0}), "space-time grid");
  }
}

TEST(GridHeuristics, EqualTheCostToGoWithoutObstacles) {
  // On a grid without obstacles the octile (all moves) and Manhattan (axis moves) distances are the shortest path
  // lengths themselves, and on a time grid the shortest spatial path also takes the fewest steps: each heuristic
  // must equal the exact cost-to-go (a Dijkstra) wherever the goal is reachable, in 2 to 4 dimensions.
  auto check = [](const auto& space, std::uint32_t goal, const std::string& what) {
    const CostToGo exact = exact_cost_to_go(space, goal);
    std::size_t reachable = 0;
    for (std::uint32_t v = 0; v < space.vertex_count(); ++v) {
      if (!std::isfinite((*exact)[v])) continue;
      ++reachable;
      ASSERT_NEAR(space.heuristic(v, goal), (*exact)[v], 1e-9) << what << ": vertex " << v;
    }
    EXPECT_GT(reachable, space.vertex_count() / 2) << what;
  };
  for (const std::vector<int>& shape : {std::vector<int>{7, 5}, {6, 5, 4}, {5, 4, 3, 4}}) {
    auto g = std::make_shared<GridND>();
    g->shape = shape;
    g->occupied.assign(g->size(), false);
    const int D = static_cast<int>(shape.size());
    std::vector<int> goal(shape.size());
    for (int d = 0; d < D; ++d) goal[d] = shape[d] / 3;
    for (const bool chebyshev : {true, false}) {
      GridSpaceND space(g, no_skeleton(D), chebyshev, 0.5);
      check(space, space.vertex(goal), std::to_string(D) + "-D, " + (chebyshev ? "all moves" : "axis moves"));
    }
  }
  auto gt = std::make_shared<GridND>();
  gt->shape = {6, 5, 4, 8};  // x, y, z, t
  gt->occupied.assign(gt->size(), false);
  for (const double time_cost : {0.0, 0.1, 2.0}) {
    TimeGridSpace space(gt, no_skeleton(4), time_cost, 1);
    check(space, space.vertex({1, 3, 2, 0}), "space-time grid, time cost " + std::to_string(time_cost));
  }
}

}  // namespace
