// Every returned class is the class it claims: the ring scene whose --target and --block were once read in another
// frame than the listing, and a property test over seeded random scenes (3-D grids with rings, pillars and arches,
// X-Y-T and X-Y-Z-T grids with moving obstacles, 2-D maps) that runs every labelling route and every query kind
// through hsig::tasks::plan and holds each answer to its path's own re-computed class.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "hsig/tasks/plan.hpp"
#include "hsig/tasks/verify.hpp"

namespace fs = std::filesystem;
using hsig::search::SparseSignature;
using hsig::tasks::PlanRequest;
using hsig::tasks::PlanResult;
using nlohmann::json;

namespace {

hsig::tasks::SignatureSpec spec_of(const SparseSignature& s) {
  hsig::tasks::SignatureSpec sp;
  sp.entries = s;
  for (const auto& [k, v] : s) sp.max_obstacle = std::max<std::size_t>(sp.max_obstacle, k);
  return sp;
}

// The labelling routes of the skeleton-labelled kinds: labels on first use, up front on 1 and 2 threads, phi.
struct Route {
  const char* name;
  std::optional<int> threads;
  bool phi;
};
const Route kRoutes[] = {{"first use", std::nullopt, false}, {"up front, 1 thread", 1, false},
                         {"up front, 2 threads", 2, false}, {"phi", std::nullopt, true}};

PlanRequest with_route(PlanRequest r, const Route& route) {
  r.threads = route.threads;
  if (route.phi) r.signatures = hsig::search::EdgeSignatureKind::Phi;
  return r;
}

// Every class of a result was re-checked and agreed, and (with a target) is one of the targets by its path's own
// re-computed signature, not by its label alone.
void expect_verified(const PlanResult& r, const std::string& what) {
  EXPECT_TRUE(r.verification.done) << what;
  EXPECT_TRUE(r.verification.failure.empty()) << what << ": " << r.verification.failure;
  for (const auto& c : r.classes) {
    ASSERT_TRUE(c.verified.has_value()) << what;
    EXPECT_TRUE(*c.verified) << what << ": class " << c.rank;
    EXPECT_EQ(c.recomputed_signature, c.signature) << what << ": class " << c.rank;
  }
}

// As expect_verified, for a collapsed region: the re-check holds the raw signature (the class is its class modulo Q).
void expect_verified_collapsed(const PlanResult& r, const std::string& what) {
  EXPECT_TRUE(r.verification.done) << what;
  EXPECT_TRUE(r.verification.failure.empty()) << what << ": " << r.verification.failure;
  for (const auto& c : r.classes) {
    ASSERT_TRUE(c.verified.has_value()) << what;
    EXPECT_TRUE(*c.verified) << what << ": class " << c.rank;
    EXPECT_EQ(c.recomputed_signature, c.raw_signature) << what << ": class " << c.rank;
  }
}

bool same_cost(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

// The classes every correct k-best listing must contain: those cheaper than the k-th class (ties at the k-th cost
// may be broken either way), as signature -> cost.
std::map<SparseSignature, double> determined(const PlanResult& r) {
  std::map<SparseSignature, double> out;
  if (r.classes.empty()) return out;
  const double last = r.classes.back().cost;
  for (const auto& c : r.classes)
    if (!same_cost(c.cost, last)) out[c.signature] = c.cost;
  return out;
}

// Runs every query kind of one scene on every route, checking each answer against the listing of the first route
// and against the paths' own classes.  Returns the number of plan() calls.
int check_scene(const PlanRequest& base, const std::vector<Route>& routes, bool with_target_path,
                const std::string& what) {
  int calls = 0;
  std::optional<PlanResult> reference;
  for (const Route& route : routes) {
    const std::string tag = what + " [" + route.name + "]";
    PlanRequest req = with_route(base, route);
    const PlanResult list = hsig::tasks::plan(req);
    ++calls;
    expect_verified(list, tag + " k best");
    if (list.classes.empty()) continue;
    // The same classes with the same costs on every route (the determined part of the listing, and the k-th cost).
    if (!reference) {
      reference = list;
    } else {
      EXPECT_EQ(list.classes.size(), reference->classes.size()) << tag;
      const auto a = determined(list), b = determined(*reference);
      EXPECT_EQ(a.size(), b.size()) << tag;
      for (const auto& [sig, cost] : b) {
        const auto it = a.find(sig);
        if (it == a.end()) {
          ADD_FAILURE() << tag << ": a class of the first route is missing";
          continue;
        }
        EXPECT_TRUE(same_cost(it->second, cost)) << tag;
      }
      if (list.classes.size() == reference->classes.size()) {
        EXPECT_TRUE(same_cost(list.classes.back().cost, reference->classes.back().cost)) << tag;
      }
    }
    // Each listed class as the only target: that class, at that cost.
    for (const auto& c : list.classes) {
      PlanRequest t = req;
      t.classes = 1;
      t.target = {spec_of(c.signature)};
      const PlanResult one = hsig::tasks::plan(t);
      ++calls;
      expect_verified(one, tag + " --target class " + std::to_string(c.rank));
      if (one.classes.size() != 1) {
        ADD_FAILURE() << tag << " --target class " << c.rank << ": " << one.classes.size() << " classes";
        continue;
      }
      EXPECT_EQ(one.classes[0].recomputed_signature, c.signature) << tag << " --target class " << c.rank;
      EXPECT_TRUE(same_cost(one.classes[0].cost, c.cost)) << tag << " --target class " << c.rank;
    }
    // The first class blocked: never returned (by the path's own class), and the next class is the listing's
    // second, or one of the same cost.
    {
      PlanRequest b = req;
      b.classes = 1;
      b.block = {spec_of(list.classes[0].signature)};
      const PlanResult rest = hsig::tasks::plan(b);
      ++calls;
      expect_verified(rest, tag + " --block class 1");
      for (const auto& c : rest.classes)
        EXPECT_NE(c.recomputed_signature, list.classes[0].signature) << tag << " --block class 1";
      if (list.classes.size() > 1 && !rest.classes.empty()) {
        EXPECT_TRUE(same_cost(rest.classes[0].cost, list.classes[1].cost)) << tag << " --block class 1";
      }
    }
    // The last listed class's own path as --target-path: its class.
    if (with_target_path) {
      const auto& c = list.classes.back();
      PlanRequest p = req;
      p.classes = 1;
      for (const auto& cell : c.path) p.target_path.emplace_back(cell.begin(), cell.end());
      const PlanResult same = hsig::tasks::plan(p);
      ++calls;
      expect_verified(same, tag + " --target-path");
      if (same.classes.size() != 1) {
        ADD_FAILURE() << tag << " --target-path: " << same.classes.size() << " classes";
      } else {
        EXPECT_EQ(same.classes[0].signature, c.signature) << tag << " --target-path";
        EXPECT_TRUE(same_cost(same.classes[0].cost, c.cost)) << tag << " --target-path";
      }
    }
  }
  return calls;
}

// ---- scenes ------------------------------------------------------------------------------------------------------

// A grid JSON of `shape` with the given occupied cells.
void write_grid(const fs::path& file, const std::vector<int>& shape, const std::vector<std::vector<int>>& occupied) {
  std::ofstream(file) << json{{"shape", shape}, {"occupied", occupied}}.dump();
}

// A free cell of the grid, drawn from `rng` (the occupied set is small).
std::vector<int> free_cell(std::mt19937& rng, const std::vector<int>& lo, const std::vector<int>& hi,
                           const std::set<std::vector<int>>& occupied) {
  for (int tries = 0; tries < 1000; ++tries) {
    std::vector<int> c(lo.size());
    for (std::size_t d = 0; d < lo.size(); ++d) c[d] = std::uniform_int_distribution<int>(lo[d], hi[d])(rng);
    if (!occupied.count(c)) return c;
  }
  return lo;
}

// A 3-D grid of side 8 with one to three of: a horizontal ring (a 3 x 3 square with its centre open), a
// floor-to-ceiling pillar, an arch on the floor; start on the bottom layer, goal on the top one.
PlanRequest grid3d_scene(unsigned seed, const fs::path& dir) {
  std::mt19937 rng(seed);
  const int n = 8;
  std::set<std::vector<int>> occ;
  const int features = 1 + static_cast<int>(rng() % 3);
  for (int f = 0; f < features; ++f) {
    const int kind = static_cast<int>(rng() % 3);
    const int x = 1 + static_cast<int>(rng() % (n - 3)), y = 1 + static_cast<int>(rng() % (n - 3));
    if (kind == 0) {  // ring around (x + 1, y + 1) at height z
      const int z = 2 + static_cast<int>(rng() % (n - 4));
      for (int dx = 0; dx < 3; ++dx)
        for (int dy = 0; dy < 3; ++dy)
          if (dx != 1 || dy != 1) occ.insert({x + dx, y + dy, z});
    } else if (kind == 1) {  // pillar
      for (int z = 0; z < n; ++z) occ.insert({x, y, z});
    } else {  // arch: two legs and a bar in the plane y, over x .. x + 2
      for (int z = 0; z < 3; ++z) {
        occ.insert({x, y, z});
        occ.insert({x + 2, y, z});
      }
      occ.insert({x + 1, y, 2});
    }
  }
  const fs::path file = dir / ("grid3d_" + std::to_string(seed) + ".json");
  write_grid(file, {n, n, n}, {occ.begin(), occ.end()});
  PlanRequest r;
  r.map = file.string();
  const auto s = free_cell(rng, {0, 0, 0}, {n - 1, n - 1, 0}, occ), g = free_cell(rng, {0, 0, n - 1}, {n - 1, n - 1, n - 1}, occ);
  r.start = hsig::tasks::PointSpec{{double(s[0]), double(s[1]), double(s[2])}, {}};
  r.goal = hsig::tasks::PointSpec{{double(g[0]), double(g[1]), double(g[2])}, {}};
  r.classes = 3;
  if (rng() % 3 == 0) r.connectivity = 6;
  return r;
}

// A 2-D grid JSON (a plane with point obstacles) or a MovingAI map of 16 x 16 with two to four blocks.
std::vector<std::vector<int>> blocks2d(std::mt19937& rng, int n) {
  std::set<std::vector<int>> occ;
  const int blocks = 2 + static_cast<int>(rng() % 3);
  for (int b = 0; b < blocks; ++b) {
    const int x = 2 + static_cast<int>(rng() % (n - 5)), y = 2 + static_cast<int>(rng() % (n - 5));
    const int w = 1 + static_cast<int>(rng() % 2), h = 1 + static_cast<int>(rng() % 2);
    for (int dx = 0; dx < w; ++dx)
      for (int dy = 0; dy < h; ++dy) occ.insert({x + dx, y + dy});
  }
  return {occ.begin(), occ.end()};
}

PlanRequest map2d_scene(unsigned seed, const fs::path& dir) {
  std::mt19937 rng(seed);
  const int n = 16;
  const auto occ = blocks2d(rng, n);
  const std::set<std::vector<int>> occset(occ.begin(), occ.end());
  const fs::path file = dir / ("map_" + std::to_string(seed) + ".map");
  std::ofstream out(file);
  out << "type octile\nheight " << n << "\nwidth " << n << "\nmap\n";
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) out << (occset.count({x, y}) ? '@' : '.');
    out << "\n";
  }
  out.close();
  PlanRequest r;
  r.map = file.string();
  const auto s = free_cell(rng, {0, 0}, {1, n - 1}, occset), g = free_cell(rng, {n - 2, 0}, {n - 1, n - 1}, occset);
  r.start = hsig::tasks::PointSpec{{double(s[0]), double(s[1])}, {}};
  r.goal = hsig::tasks::PointSpec{{double(g[0]), double(g[1])}, {}};
  r.classes = 3;
  if (rng() % 2) r.heuristic = hsig::tasks::Heuristic::Geometric;
  return r;
}

PlanRequest grid2d_scene(unsigned seed, const fs::path& dir) {
  std::mt19937 rng(seed);
  const int n = 16;
  const auto occ = blocks2d(rng, n);
  const std::set<std::vector<int>> occset(occ.begin(), occ.end());
  const fs::path file = dir / ("grid2d_" + std::to_string(seed) + ".json");
  write_grid(file, {n, n}, occ);
  PlanRequest r;
  r.map = file.string();
  const auto s = free_cell(rng, {0, 0}, {1, n - 1}, occset), g = free_cell(rng, {n - 2, 0}, {n - 1, n - 1}, occset);
  r.start = hsig::tasks::PointSpec{{double(s[0]), double(s[1])}, {}};
  r.goal = hsig::tasks::PointSpec{{double(g[0]), double(g[1])}, {}};
  r.classes = 3;
  return r;
}

// A space-time grid: X-Y-T (8 x 8, 10 steps) or X-Y-Z-T (5 x 5 x 5, 8 steps) with a standing pillar and one moving
// one cell a step.
PlanRequest time_scene(unsigned seed, const fs::path& dir, bool xyzt) {
  std::mt19937 rng(seed);
  const int n = xyzt ? 5 : 8, steps = xyzt ? 8 : 10;
  json j;
  j["space"] = xyzt ? json{n, n, n} : json{n, n};
  j["steps"] = steps;
  auto column = [&](int x, int y) {
    json cells = json::array();
    if (xyzt)
      for (int z = 0; z < n; ++z) cells.push_back({x, y, z});
    else
      cells.push_back({x, y});
    return cells;
  };
  const int sx = 1 + static_cast<int>(rng() % (n - 2)), sy = 1 + static_cast<int>(rng() % (n - 2));
  j["static"] = column(sx, sy);
  const int my = static_cast<int>(rng() % n);
  const int v = 1;
  j["moving"] = json::array({json{{"cells", column(0, my)}, {"velocity", xyzt ? json{v, 0, 0} : json{v, 0}}}});
  const fs::path file = dir / ((xyzt ? "xyzt_" : "xyt_") + std::to_string(seed) + ".time.json");
  std::ofstream(file) << j.dump();
  PlanRequest r;
  r.map = file.string();
  // Start and goal on the far sides, away from the standing pillar.
  std::vector<double> s{0, double((sy + 2) % n)}, g{double(n - 1), double((sy + n - 2) % n)};
  if (xyzt) {
    s.push_back(double(rng() % n));
    g.push_back(double(rng() % n));
  }
  if (s[1] == my) s[1] = (my + 1) % n;
  r.start = hsig::tasks::PointSpec{s, {}};
  r.goal = hsig::tasks::PointSpec{g, {}};
  r.classes = 3;
  return r;
}

// The ring scene's grid and skeleton in `dir` (scene.json, skeleton.json), and its plan request: a square ring
// (10 x 10 cells, a 4 x 4 hole, layers 7 and 8) around the straight line from (8, 8, 1) to (8, 8, 14), a
// floor-to-ceiling pillar beside it, the skeleton given.
PlanRequest ring_scene(const fs::path& dir) {
  std::vector<std::vector<int>> occ;
  for (int z : {7, 8})
    for (int y = 3; y < 13; ++y)
      for (int x = 3; x < 13; ++x)
        if (!(x >= 6 && x <= 9 && y >= 6 && y <= 9)) occ.push_back({x, y, z});
  for (int z = 0; z < 16; ++z)
    for (int y : {1, 2})
      for (int x : {13, 14}) occ.push_back({x, y, z});
  write_grid(dir / "scene.json", {16, 16, 16}, occ);
  auto loop = [](const std::string& name, const std::vector<std::vector<double>>& v) {
    json s = json::array();
    for (std::size_t i = 0; i < v.size(); ++i) s.push_back({i, (i + 1) % v.size()});
    return json{{"name", name}, {"vertices", v}, {"simplices", s}};
  };
  std::ofstream(dir / "skeleton.json")
      << json{{"dimension", 3},
              {"components",
               {loop("ring", {{4.5, 4.5, 8}, {11.5, 4.5, 8}, {11.5, 11.5, 8}, {4.5, 11.5, 8}}),
                loop("pillar", {{14, 2, -1}, {14, 2, 17}, {14, -5, 17}, {14, -5, -1}})}}}
             .dump();
  PlanRequest base;
  base.map = (dir / "scene.json").string();
  base.skeleton = (dir / "skeleton.json").string();
  base.start = hsig::tasks::PointSpec{{8, 8, 1}, {}};
  base.goal = hsig::tasks::PointSpec{{8, 8, 14}, {}};
  base.connectivity = 26;
  base.classes = 4;
  return base;
}

}  // namespace

// The scene of the defect.  Labels on first use met no degenerate edge for --target 0,0 and one for the k-best
// listing, so the two were in different frames and the straight path through the hole came back for the class that
// goes around the ring.  Now every query and route agree, and the straight path's class is the frame's reference: 0.
TEST(VerifiedClasses, TargetAndBlockReadInTheListingsFrameOnARingScene) {
  const hsig::test::TempDir scratch("hsig_verified_ring");
  const fs::path& dir = scratch.path;
  const PlanRequest base = ring_scene(dir);
  const PlanResult listing = hsig::tasks::plan(base);
  ASSERT_EQ(listing.classes.size(), 4u);
  expect_verified(listing, "listing");
  // The straight path (13 cells up) is the reference path itself, so its class is 0; going around the ring once
  // (17.14) differs from it by the ring's loop.
  EXPECT_EQ(listing.classes[0].cost, 13.0);
  EXPECT_TRUE(listing.classes[0].signature.empty());
  EXPECT_NEAR(listing.classes[1].cost, 17.1421356, 1e-6);
  ASSERT_EQ(listing.classes[1].signature.size(), 1u);
  EXPECT_EQ(listing.classes[1].signature[0].first, 0u);
  EXPECT_EQ(std::abs(listing.classes[1].signature[0].second), 1);
  PlanRequest around = base;
  around.classes = 1;
  around.target = {spec_of(listing.classes[1].signature)};
  PlanRequest not_through = base;
  not_through.classes = 1;
  not_through.block = {spec_of(listing.classes[0].signature)};
  for (const PlanRequest& q : {around, not_through}) {
    const PlanResult one = hsig::tasks::plan(q);
    ASSERT_EQ(one.classes.size(), 1u);
    expect_verified(one, "one class");
    EXPECT_NEAR(one.classes[0].cost, 17.1421356, 1e-6);
    EXPECT_EQ(one.classes[0].recomputed_signature, listing.classes[1].signature);
  }
  // And the same on every route, with every query kind.
  EXPECT_GT(check_scene(base, {std::begin(kRoutes), std::end(kRoutes)}, true, "ring scene"), 0);
}

// A wrong label exits 3: the re-check compares with the path's geometry, so a class whose label is altered after the
// search is caught (here through verify_classes on a result whose first class is given another signature).
TEST(VerifiedClasses, AWrongLabelIsACheckFailureNamingTheClassAndTheRoute) {
  PlanRequest r;  // the embedded demo map
  r.classes = 3;
  PlanResult res = hsig::tasks::plan(r);
  ASSERT_EQ(res.classes.size(), 3u);
  expect_verified(res, "demo");
  res.classes[1].signature = {{0, 7}};
  res.verification = {};
  hsig::tasks::verify_classes(res);
  EXPECT_EQ(res.status, 3);
  EXPECT_FALSE(*res.classes[1].verified);
  EXPECT_TRUE(*res.classes[0].verified);
  EXPECT_NE(res.verification.failure.find("class 2"), std::string::npos) << res.verification.failure;
  EXPECT_NE(res.verification.failure.find("{0: 7}"), std::string::npos) << res.verification.failure;
  EXPECT_NE(res.verification.failure.find("route: column-ray labels"), std::string::npos) << res.verification.failure;
  const json j = hsig::tasks::plan_json(res);
  EXPECT_FALSE(j["verification"]["passed"].get<bool>());
  EXPECT_FALSE(j["classes"][1]["verified"].get<bool>());
}

// The property test, 112 seeded scenes in all: every labelling route x every query kind (k best; each listed class as
// the only target; the first class blocked; a listed path as --target-path where the kind takes one).
class RouteAgreement : public ::testing::Test {
 protected:
  const hsig::test::TempDir scratch_{std::string("hsig_verified_") +
                                     ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  const fs::path& dir_ = scratch_.path;
  const std::vector<Route> all_{std::begin(kRoutes), std::end(kRoutes)};
};

TEST_F(RouteAgreement, ThreeDimensionalGridsWithRingsPillarsAndArches) {
  int calls = 0;
  for (unsigned seed = 1; seed <= 40; ++seed)
    calls += check_scene(grid3d_scene(seed, dir_), all_, true, "3-D grid seed " + std::to_string(seed));
  EXPECT_GT(calls, 40 * 4 * 5);
}

TEST_F(RouteAgreement, XytGridsWithMovingObstacles) {
  int calls = 0;
  for (unsigned seed = 1; seed <= 24; ++seed)
    calls += check_scene(time_scene(seed, dir_, false), all_, false, "X-Y-T seed " + std::to_string(seed));
  EXPECT_GT(calls, 24 * 4 * 2);
}

// Phi labels in R^4 are integrated by quadrature (about 10 s a search here), so X-Y-Z-T runs the three exact routes;
// the phi route is held to them on the 3-D, X-Y-T and 2-D grids.
TEST_F(RouteAgreement, XyztGridsWithMovingObstacles) {
  int calls = 0;
  const std::vector<Route> exact{kRoutes[0], kRoutes[1], kRoutes[2]};
  for (unsigned seed = 1; seed <= 8; ++seed)
    calls += check_scene(time_scene(seed, dir_, true), exact, false, "X-Y-Z-T seed " + std::to_string(seed));
  EXPECT_GT(calls, 8 * 3 * 2);
}

TEST_F(RouteAgreement, TwoDimensionalMaps) {
  int calls = 0;
  for (unsigned seed = 1; seed <= 20; ++seed)
    calls += check_scene(map2d_scene(seed, dir_), {kRoutes[0]}, true, "2-D map seed " + std::to_string(seed));
  EXPECT_GT(calls, 20 * 4);
}

TEST_F(RouteAgreement, TwoDimensionalGridJsonWithPointSkeleta) {
  int calls = 0;
  for (unsigned seed = 1; seed <= 20; ++seed)
    calls += check_scene(grid2d_scene(seed, dir_), all_, true, "2-D grid JSON seed " + std::to_string(seed));
  EXPECT_GT(calls, 20 * 4 * 4);
}

// A path's class on its own (--classify-path, no search), on every map kind: each class a search lists, given back
// as a path (cells; roadmap vertex ids; world points on mesh scenes and OctoMaps), has the listed signature and cost.
TEST(ClassifyPath, EveryListedPathHasItsClassOnEveryMapKind) {
  const std::string data = std::string(HSIG_SOURCE_DIR) + "/data/", search = data + "search/",
                    formats = data + "formats/";
  struct Case {
    std::string name, plan, path_key;
  };
  const std::vector<Case> cases = {
      {"2-D map", "plan -k 4", "path"},
      {"MovingAI map", "plan --map " + data + "external/movingai/den312d.map --start 60,12 --goal 63,76 -k 3", "path"},
      {"grid JSON", "plan --map " + search + "ring_pillar_16.json --skeleton " + search +
                        "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8 -k 3",
       "path"},
      {"time grid", "plan --map " + search + "xyt_crossing.time.json --skeleton " + search +
                        "xyt_crossing_skeleton.json --start 1,5 --goal 10,5 -k 2",
       "path"},
      {"roadmap", "plan --map " + search + "roadmap.graphml --skeleton " + search +
                      "roadmap_points.json --start 0,6 --goal 12,6 -k 3",
       "vertices"},
      {"mesh scene", "plan --obstacles " + formats + "torus.obj --workspace -4,-4,-2,4,4,2 --resolution 0.25 " +
                         "--start -3.5,0,0 --goal 0,0,0 -k 2",
       "path_world"},
      {"OctoMap", "plan --map " + formats + "rings.bt --start 0,0,0 --goal 1,1,1 -k 2", "path_world"},
  };
  for (const Case& c : cases) {
    const auto listed = hsig::test::run_cli(c.plan);
    ASSERT_EQ(listed.status, 0) << c.name << ": " << listed.err;
    const json list = json::parse(listed.out);
    ASSERT_GE(list["classes"].size(), 1u) << c.name;
    for (const auto& cls : list["classes"]) {
      EXPECT_TRUE(cls["verified"].get<bool>()) << c.name;
      std::string path;
      for (const auto& p : cls[c.path_key]) {
        std::string point;
        if (p.is_array())
          for (const auto& x : p) point += (point.empty() ? "" : ",") + x.dump();
        else
          point = p.dump();
        path += (path.empty() ? "" : ";") + point;
      }
      // The map and skeleton of the plan, without its search options.
      std::string args = c.plan.substr(0, c.plan.find(" --start"));
      if (c.name == "2-D map") args = "plan";
      const auto run = hsig::test::run_cli(args + " --classify-path '" + path + "'");
      ASSERT_EQ(run.status, 0) << c.name << ": " << run.err;
      const json one = json::parse(run.out);
      EXPECT_TRUE(one["classified_path"].get<bool>()) << c.name;
      ASSERT_EQ(one["classes"].size(), 1u) << c.name;
      EXPECT_EQ(one["classes"][0]["signature"], cls["signature"]) << c.name << " class " << cls["rank"];
      // Grid paths' costs are their lengths; roadmap edges may carry weights, and time grids add the time cost.
      if (c.name != "roadmap" && c.name != "time grid") {
        EXPECT_NEAR(one["classes"][0]["cost"].get<double>(), cls["cost"].get<double>(), 1e-6) << c.name;
      }
    }
  }
  // No search, so no search options: each is refused by name.
  for (const std::string option : {"--target 0,0", "--block 0,0", "--phi"}) {
    const auto r = hsig::test::run_cli("plan --classify-path '10,100;190,100' " + option);
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_NE(r.err.find(option.substr(0, option.find(' '))), std::string::npos) << r.err;
  }
  // A path through an obstacle's point has no class: refused, naming the reason.
  const auto through = hsig::test::run_cli("plan --classify-path '10,40;110,40'");
  EXPECT_EQ(through.status, 2) << through.err;
}

// A collapsed region of two components (two boxes near the ceiling, one holding the goal) on the ring scene: the
// classes to the other component are labelled as going on along the frame's reference path between the two goals,
// so every route gives the same classes, and each is re-checked (raw signature from the path and that closure,
// class modulo Q).
TEST(VerifiedClasses, CollapsedRegionOfTwoComponentsAgreesOnEveryRoute) {
  const hsig::test::TempDir scratch("hsig_verified_collapse");
  const fs::path& dir = scratch.path;
  PlanRequest base = ring_scene(dir);
  std::vector<std::vector<int>> in;
  for (int z : {14, 15}) {
    for (int y = 6; y < 11; ++y)
      for (int x = 6; x < 11; ++x) in.push_back({x, y, z});
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) in.push_back({x, y, z});
  }
  write_grid(dir / "mask.json", {16, 16, 16}, in);
  base.collapse = (dir / "mask.json").string();
  base.classes = 6;
  std::optional<PlanResult> first;
  for (const Route& route : kRoutes) {
    for (const bool connected : {false, true}) {
      PlanRequest q = with_route(base, route);
      q.connected = connected;
      const PlanResult r = hsig::tasks::plan(q);
      const std::string tag = std::string(route.name) + (connected ? ", connected" : "");
      expect_verified_collapsed(r, tag);
      ASSERT_EQ(r.classes.size(), 6u) << tag;
      std::set<std::size_t> components;
      for (const auto& c : r.classes) components.insert(*c.collapse_component);
      EXPECT_EQ(components.size(), 2u) << tag << ": classes to both components";
      if (!first) {
        first = r;
        continue;
      }
      for (std::size_t i = 0; i < r.classes.size(); ++i) {
        EXPECT_TRUE(same_cost(r.classes[i].cost, first->classes[i].cost)) << tag << " class " << i + 1;
      }
      EXPECT_EQ(determined(r), determined(*first)) << tag;
    }
  }
}

