// Planning on real maps as robotics users do: MovingAI scenario batches checked against the benchmark's optima,
// nav2-style inflation checked by clearance, unknown cells, the SVG's legend against the JSON, the classes' words
// against their paths' geometry, and the obstacles' documented order.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <set>
#include <sstream>

#include "cli_support.hpp"
#include "hsig/io/grid_json.hpp"
#include "hsig/io/map2d.hpp"
#include "hsig/io/scenarios.hpp"
#include "hsig/kernel/grid.hpp"

namespace {

using hsig::test::run_cli;
using hsig::test::slurp;
using hsig::test::TempDir;
using nlohmann::json;

const std::string kData = std::string(HSIG_SOURCE_DIR) + "/data/";
const std::string kMovingAi = kData + "external/movingai/";

// ---- inflation ------------------------------------------------------------------------------------------------

// The distance transform against the definition: a cell is inflated iff some occupied cell's centre lies within
// the radius, on random 2-D, 3-D and 4-D grids and radii (0, integers, sqrt(2), fractions).
TEST(Inflate, EqualsTheDefinitionOnRandomGrids) {
  std::mt19937 rng(7);
  for (const std::vector<int>& shape : std::vector<std::vector<int>>{{13, 9}, {1, 17}, {6, 5, 7}, {4, 3, 5, 3}}) {
    std::size_t n = 1;
    for (int s : shape) n *= static_cast<std::size_t>(s);
    for (double density : {0.0, 0.02, 0.1, 0.5})
      for (double radius : {0.0, 1.0, std::sqrt(2.0), 1.5, 2.0, 2.5, 3.7, 20.0}) {
        std::vector<std::uint8_t> occ(n);
        std::bernoulli_distribution b(density);
        for (auto& o : occ) o = b(rng);
        const auto got = hsig::kernel::inflate_cells(occ, shape, radius);
        auto coords = [&](std::size_t i) {
          std::vector<long long> c;
          for (int s : shape) {
            c.push_back(static_cast<long long>(i % s));
            i /= s;
          }
          return c;
        };
        for (std::size_t i = 0; i < n; ++i) {
          bool want = false;
          for (std::size_t j = 0; j < n && !want; ++j) {
            if (!occ[j]) continue;
            long long d2 = 0;
            const auto a = coords(i), c = coords(j);
            for (std::size_t k = 0; k < a.size(); ++k) d2 += (a[k] - c[k]) * (a[k] - c[k]);
            want = static_cast<double>(d2) <= radius * radius + 1e-9;
          }
          ASSERT_EQ(got[i] != 0, want) << "cell " << i << " radius " << radius << " density " << density;
        }
      }
  }
  EXPECT_THROW(hsig::kernel::inflate_cells({0}, {1}, std::nan("")), hsig::kernel::InputError);
}

// The ROS depot map at a robot radius of 0.2 m: obstacles merge (fewer classes to tell apart), and every cell of
// every path keeps the clearance — its centre is more than 0.2 m from every occupied cell's centre of the map as
// read (checked here by brute force).
TEST(Inflate, DepotPathsKeepTheClearance) {
  const std::string depot = kData + "external/ros/depot.yaml";
  const std::string args = "plan --map " + depot + " --start 2,2 --goal 28,12 -k 5";
  const auto plain = run_cli(args), inflated = run_cli(args + " --inflate 0.2");
  ASSERT_EQ(plain.status, 0) << plain.err;
  ASSERT_EQ(inflated.status, 0) << inflated.err;
  const json p = json::parse(plain.out), j = json::parse(inflated.out);
  EXPECT_LT(j["obstacles"].get<int>(), p["obstacles"].get<int>());
  EXPECT_DOUBLE_EQ(j["inflate"]["radius_cells"].get<double>(), 0.2 / 0.05);
  EXPECT_GT(j["inflate"]["cells_closed"].get<int>(), 0);
  const auto map = hsig::io::read_ros_yaml(depot);
  std::vector<std::pair<int, int>> occupied;
  for (int y = 0; y < map.grid.height; ++y)
    for (int x = 0; x < map.grid.width; ++x)
      if (map.grid.at(x, y)) occupied.emplace_back(x, y);
  ASSERT_EQ(j["classes"].size(), 5u);
  double closest = 1e9;
  for (const auto& c : j["classes"])
    for (const auto& cell : c["path"]) {
      const int x = cell[0].get<int>(), y = cell[1].get<int>();
      for (const auto& [ox, oy] : occupied)
        if (std::abs(ox - x) <= 6 && std::abs(oy - y) <= 6)
          closest = std::min(closest, 0.05 * std::hypot(double(ox - x), double(oy - y)));
    }
  EXPECT_GT(closest, 0.2);
  EXPECT_LT(closest, 0.3) << "the paths hug the inflated obstacles, as least-cost paths do";
  // Without inflation the same paths come closer.
  double closest_plain = 1e9;
  for (const auto& c : p["classes"])
    for (const auto& cell : c["path"])
      for (const auto& [ox, oy] : occupied)
        if (std::abs(ox - cell[0].get<int>()) <= 2 && std::abs(oy - cell[1].get<int>()) <= 2)
          closest_plain = std::min(closest_plain,
                                   0.05 * std::hypot(double(ox - cell[0].get<int>()), double(oy - cell[1].get<int>())));
  EXPECT_LE(closest_plain, 0.2);
  // A start within the radius is refused, naming the option.
  const auto near = run_cli("plan --map " + depot + " --start 0.3,0.3 --goal 28,12 --inflate 0.5");
  EXPECT_EQ(near.status, 2);
  EXPECT_NE(near.err.find("--inflate"), std::string::npos) << near.err;
}

// --unknown: recorded in the JSON for ROS maps, refused where a map has no unknown cells.
TEST(Unknown, RosMapsOnly) {
  TempDir d("hsig_unknown");
  // A 6 x 3 trinary map whose middle column is unknown (grey 205): free, the path crosses it; occupied, it
  // splits the map and the goal is unreachable.
  {
    std::ofstream pgm(d / "u.pgm", std::ios::binary);
    pgm << "P5\n6 3\n255\n";
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 6; ++x) pgm.put(static_cast<char>(x == 3 ? 205 : 254));
    std::ofstream yaml(d / "u.yaml");
    yaml << "image: u.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  }
  const std::string base = "plan --map " + (d / "u.yaml") + " --start 0.5,1.5 --goal 5.5,1.5";
  const auto free = run_cli(base + " --unknown free");
  ASSERT_EQ(free.status, 0) << free.err;
  const json j = json::parse(free.out);
  EXPECT_EQ(j["unknown"]["treated_as"], "free");
  EXPECT_EQ(j["unknown"]["cells"], 3);
  EXPECT_DOUBLE_EQ(j["classes"][0]["cost"].get<double>(), 5.0);
  const auto occupied = run_cli(base);
  EXPECT_EQ(occupied.status, 1) << "unknown cells block by default";
  const auto movingai = run_cli("plan --map " + kMovingAi + "arena.map --start 1,11 --goal 1,12 --unknown free");
  EXPECT_EQ(movingai.status, 2);
  EXPECT_NE(movingai.err.find("--unknown"), std::string::npos) << movingai.err;
}

// ---- scenario batches -----------------------------------------------------------------------------------------

// The acceptance batch: every 10th scenario of each of the five MovingAI maps, k = 1 and 10.  Every first cost
// equals the benchmark's optimum (octile moves without corner cutting: hsig's box rule on 8-connected maps) to the
// printed precision; with k = 10 every scenario has ten classes (these maps have many obstacles).
TEST(Scenarios, EveryTenthOfAllFiveMapsMatchesTheOptima) {
  TempDir d("hsig_scen");
  for (const std::string m : {"arena", "den312d", "ost003d", "lak303d", "brc202d"}) {
    const std::string map = kMovingAi + m + ".map";
    const std::string out = d / (m + ".json"), csv = d / (m + ".csv"), plot = d / (m + ".svg");
    const auto r = run_cli("plan --map " + map + " --scen " + map + ".scen --scenarios ::10 --classes 1,10 --json " +
                           out + " --csv " + csv + " --plot " + plot);
    ASSERT_EQ(r.status, 0) << m << "\n" << r.err;
    std::string report;
    EXPECT_EQ(hsig::test::validate_json("plan-batch.schema.json", {out}, &report), 0) << report;
    const json j = json::parse(slurp(out));
    const auto scenarios = hsig::io::read_movingai_scenarios(map + ".scen");
    const std::size_t selected = (scenarios.size() + 9) / 10;
    EXPECT_TRUE(j["comparable"].get<bool>());
    ASSERT_EQ(j["rows"].size(), 2 * selected) << m;
    for (const auto& row : j["rows"]) {
      const auto& sc = scenarios.at(row["index"].get<std::size_t>());
      EXPECT_EQ(row["index"].get<std::size_t>() % 10, 0u);
      EXPECT_EQ(row["check"], "equal") << m << " line " << sc.line;
      EXPECT_NEAR(row["first_cost"].get<double>(), sc.optimal, 1e-4 * std::max(1.0, sc.optimal)) << m;
      EXPECT_EQ(row["classes_found"].get<std::size_t>(), row["k"].get<std::size_t>()) << m << " line " << sc.line;
    }
    for (const auto& s : j["summary"]) {
      EXPECT_EQ(s["scenarios"].get<std::size_t>(), selected);
      EXPECT_EQ(s["mismatches"], 0);
      EXPECT_LE(s["seconds_percentiles"]["p50"].get<double>(), s["seconds_percentiles"]["max"].get<double>());
    }
    // The CSV: a header and one line per row; the plot: both panels, a series per k.
    std::istringstream lines(slurp(csv));
    std::size_t n = 0;
    for (std::string line; std::getline(lines, line);) ++n;
    EXPECT_EQ(n, 1 + 2 * selected);
    const std::string svg = slurp(plot);
    EXPECT_NE(svg.find("Expanded states"), std::string::npos);
    EXPECT_NE(svg.find("k = 10"), std::string::npos);
  }
}

// Where hsig's rule differs from the scenario's, the batch says so and checks the relation that holds: on
// 4-connected moves every first cost is at least the octile optimum.
TEST(Scenarios, DifferentRulesCheckTheRelation) {
  const std::string map = kMovingAi + "den312d.map";
  const auto r = run_cli("plan --map " + map + " --scen " + map + ".scen --scenarios 0:60:3 --connectivity 4");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j["comparable"].get<bool>());
  EXPECT_NE(j["rule_difference"].get<std::string>().find("4-connected"), std::string::npos);
  ASSERT_EQ(j["rows"].size(), 20u);
  std::size_t longer = 0;
  for (const auto& row : j["rows"]) {
    EXPECT_EQ(row["check"], "at-least");
    longer += row["first_cost"].get<double>() > row["optimal"].get<double>() + 1e-3;
  }
  EXPECT_GT(longer, 10u) << "Manhattan paths are longer than octile ones";
}

TEST(Scenarios, MalformedFilesAndOptionsAreRefused) {
  TempDir d("hsig_scen_bad");
  const std::string map = kMovingAi + "arena.map";
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(d / name) << text;
    return d / name;
  };
  struct Case {
    std::string text;
    std::vector<std::string> words;
  };
  const std::vector<Case> cases = {
      {"version 2\n", {"version 1"}},
      {"version 1\n0\tarena.map\t49\t49\t1\t11\t1\n", {"line 2", "nine fields"}},
      {"version 1\n0\tarena.map\t49\t49\t1\t11\t1\t60\t3.5\n", {"line 2", "goal y"}},
      {"version 1\n0\tarena.map\t49\t49\t1\t11\t1\t12\tnan\n", {"line 2", "optimal"}},
      {"version 1\n\n0\tarena.map\t50\t49\t1\t11\t1\t12\t1\n", {"line 3", "50 x 49", "arena.map"}},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string f = write("c" + std::to_string(i) + ".scen", cases[i].text);
    const auto r = run_cli("plan --map " + map + " --scen " + f);
    EXPECT_EQ(r.status, 2) << cases[i].text;
    EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
    for (const auto& w : cases[i].words) EXPECT_NE(r.err.find(w), std::string::npos) << "no '" << w << "' in " << r.err;
  }
  const std::string scen = " --scen " + map + ".scen";
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {"plan --map " + map + " --scenarios 0:5", "--scenarios"},
           {"plan --map " + map + " --plot x.svg", "--plot"},
           {"plan --map " + map + scen + " --start 1,11", "--start"},
           {"plan --map " + map + scen + " --svg x.svg", "--svg"},
           {"plan --map " + map + scen + " --scenarios 0:5:0", "--scenarios"},
           {"plan --map " + map + scen + " --scenarios 5", "--scenarios"},
           {"plan --map " + map + scen + " --plot x.png", "--plot"},
           {"plan --map " + map + scen + " --classes 1,0", "--classes"},
           {"plan --map " + kData + "search/ring_pillar_16.json --skeleton " + kData +
                "search/ring_pillar_skeleton.json" + scen,
            "--scen"},
       }) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(option), std::string::npos) << args << ": " << r.err;
  }
}

// ---- pictures and words ---------------------------------------------------------------------------------------

// The SVG's legend lists exactly the JSON's classes: rank, cost and sparse signature; with --panels one panel per
// class; --crop draws a smaller window when the paths use a part of the map.
TEST(Pictures, LegendMatchesTheJson) {
  TempDir d("hsig_svg");
  const auto r = run_cli("plan -k 10 --svg " + (d / "p.svg") + " --panels --json " + (d / "p.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(slurp(d / "p.json"));
  const std::string svg = slurp(d / "p.svg");
  const std::regex entry(
      "<g class=\"legend-class\" data-rank=\"([0-9]+)\" data-cost=\"([^\"]+)\" data-signature=\"([^\"]+)\">");
  std::size_t n = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), entry); it != std::sregex_iterator(); ++it, ++n) {
    ASSERT_LT(n, j["classes"].size());
    const auto& c = j["classes"][n];
    EXPECT_EQ(std::stoul((*it)[1]), c["rank"].get<std::size_t>());
    EXPECT_DOUBLE_EQ(std::stod((*it)[2]), c["cost"].get<double>());
    const std::string sig = std::regex_replace((*it)[3].str(), std::regex("&quot;"), "\"");
    EXPECT_EQ(json::parse(sig), c["signature_sparse"]);
  }
  EXPECT_EQ(n, j["classes"].size());
  std::size_t panels = 0;
  for (std::size_t at = svg.find(">class 1 in grey<"); at != std::string::npos;
       at = svg.find(">class 1 in grey<", at + 1))
    ++panels;
  EXPECT_EQ(panels, j["classes"].size() - 1);
  // Numbered obstacle markers: one number per obstacle.
  EXPECT_NE(svg.find(">0</text>"), std::string::npos);
  EXPECT_NE(svg.find(">1</text>"), std::string::npos);
  // --crop: a short path on a large map draws a small window.
  const auto c = run_cli("plan --map " + kMovingAi + "brc202d.map --start 100,117 --goal 120,119 --svg " +
                         (d / "c.svg") + " --crop");
  ASSERT_EQ(c.status, 0) << c.err;
  std::smatch vb;
  const std::string cs = slurp(d / "c.svg");
  ASSERT_TRUE(std::regex_search(cs, vb, std::regex("viewBox=\"([0-9.]+) ([0-9.]+) ([0-9.]+) ([0-9.]+)\"")));
  EXPECT_LT(std::stod(vb[3]), 100);
  EXPECT_LE(std::stod(vb[1]), 100);
  EXPECT_GE(std::stod(vb[1]) + std::stod(vb[3]), 121);
}

// Pictures of the other map kinds: projections with a legend entry per class.
TEST(Pictures, ProjectionsOfEveryMapKind) {
  TempDir d("hsig_svg_kinds");
  const std::string s = kData + "search/";
  for (const std::string& base :
       {"plan --map " + s + "ring_pillar_16.json --skeleton " + s +
            "ring_pillar_skeleton.json --start 0,8,8 "
            "--goal 15,8,8",
        "plan --map " + s + "xyt_crossing.time.json --skeleton " + s +
            "xyt_crossing_skeleton.json --start 5,1 "
            "--goal 5,7",
        "plan --map " + s + "roadmap.graphml --skeleton " + s + "roadmap_points.json --start 0,6 --goal 12,6"}) {
    const auto r = run_cli(base + " -k 3 --svg " + (d / "p.svg"));
    ASSERT_EQ(r.status, 0) << base << "\n" << r.err;
    const json j = json::parse(r.out);
    const std::string svg = slurp(d / "p.svg");
    std::size_t n = 0;
    for (std::size_t at = svg.find("class=\"legend-class\""); at != std::string::npos;
         at = svg.find("class=\"legend-class\"", at + 1))
      ++n;
    EXPECT_EQ(n, j["classes"].size()) << base;
    EXPECT_NE(svg.find("<polyline"), std::string::npos) << base;
  }
}

// The words of each class against its path: on the demo map (start left, goal right, both paths running east past
// the tall obstacle 0), a class whose entry for obstacle 0 differs from class 1's by +1 has the obstacle on its
// right as drawn (it passes above it, class 1 below) and -1 on its left — checked at the obstacle's column.
TEST(Words, SidesMatchThePaths) {
  const auto r = run_cli("plan -k 10");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const int ox = j["representative_points"][0][0].get<int>(), oy = j["representative_points"][0][1].get<int>();
  auto crossing_row = [&](const json& path) {  // the row where the path crosses the obstacle's column, or -1
    int row = -1, crossings = 0;
    for (const auto& c : path)
      if (c[0].get<int>() == ox) row = c[1].get<int>(), ++crossings;
    return crossings == 1 ? row : -1;
  };
  const int first = crossing_row(j["classes"][0]["path"]);
  ASSERT_GT(first, oy) << "class 1 passes below obstacle 0";
  std::size_t checked = 0;
  for (const auto& c : j["classes"]) {
    if (c["rank"] == 1) continue;
    const auto& rel = c["relative_to_first"];
    const int row = crossing_row(c["path"]);
    if (row < 0 || !rel["difference"].contains("0")) continue;
    const int d = rel["difference"]["0"].get<int>();
    std::string words;
    for (const auto& w : rel["words"])
      if (w.get<std::string>().find("obstacle 0") != std::string::npos) words = w;
    if (d == 1) {
      EXPECT_LT(row, oy) << "passes above";
      EXPECT_NE(words.find("on its right"), std::string::npos) << words;
    } else if (d == -1) {
      EXPECT_NE(words.find("on its left"), std::string::npos) << words;
    }
    ++checked;
  }
  EXPECT_GE(checked, 2u);
}

// Obstacles are numbered by their first cell in row-major order (row 0 at the top first): the documented order of
// every signature.
TEST(Words, ObstaclesAreNumberedInRowMajorOrder) {
  const auto r = run_cli("plan --map " + kData + "external/ros/depot.yaml --start 2,2 --goal 28,12");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const auto& pts = j["representative_points"];
  ASSERT_GT(pts.size(), 10u);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const auto a = std::make_pair(pts[i - 1][1].get<int>(), pts[i - 1][0].get<int>());
    const auto b = std::make_pair(pts[i][1].get<int>(), pts[i][0].get<int>());
    EXPECT_LT(a, b) << i;
  }
}

}  // namespace

namespace {

// The 3-D scene for MeshLab: its faces are exactly the voxel faces between an occupied voxel and a free one or the
// outside (counted here from the grid), outward and closed — every edge is used as often in one direction as in
// the other — and it holds one polyline per class and per skeleton loop.
TEST(Pictures, SceneIsTheObstaclesClosedSurface) {
  TempDir d("hsig_scene");
  const std::string s = kData + "search/";
  const auto r = run_cli("plan --map " + s + "ring_pillar_16.json --skeleton " + s +
                         "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8 -k 3 --scene " + (d / "s.ply"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json grid = json::parse(slurp(s + "ring_pillar_16.json"));
  const auto g = hsig::io::read_grid_json(s + "ring_pillar_16.json");
  std::size_t expected_faces = 0;
  auto occ = [&](int x, int y, int z) {
    return x >= 0 && y >= 0 && z >= 0 && x < g.shape[0] && y < g.shape[1] && z < g.shape[2] &&
           g.occupied[(static_cast<std::size_t>(z) * g.shape[1] + y) * g.shape[0] + x];
  };
  for (int z = 0; z < g.shape[2]; ++z)
    for (int y = 0; y < g.shape[1]; ++y)
      for (int x = 0; x < g.shape[0]; ++x)
        if (occ(x, y, z))
          expected_faces += !occ(x - 1, y, z) + !occ(x + 1, y, z) + !occ(x, y - 1, z) + !occ(x, y + 1, z) +
                            !occ(x, y, z - 1) + !occ(x, y, z + 1);
  std::istringstream in(slurp(d / "s.ply"));
  std::string line;
  std::size_t vertices = 0, faces = 0, edges = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream w(line);
    std::string a, b;
    std::size_t n = 0;
    w >> a >> b >> n;
    if (a == "element" && b == "vertex") vertices = n;
    if (a == "element" && b == "face") faces = n;
    if (a == "element" && b == "edge") edges = n;
  }
  EXPECT_EQ(faces, expected_faces);
  std::vector<std::array<double, 3>> xyz(vertices);
  for (auto& p : xyz) {
    std::getline(in, line);
    std::istringstream(line) >> p[0] >> p[1] >> p[2];
  }
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for (std::size_t f = 0; f < faces; ++f) {
    std::getline(in, line);
    std::istringstream w(line);
    int n;
    std::size_t v[4];
    w >> n >> v[0] >> v[1] >> v[2] >> v[3];
    ASSERT_EQ(n, 4);
    for (int k = 0; k < 4; ++k) ++directed[{v[k], v[(k + 1) % 4]}];
    // Outward: the normal (v1 - v0) x (v3 - v0) points from the quad's occupied voxel to its free side.
    const auto& a = xyz[v[0]];
    const auto& b = xyz[v[1]];
    const auto& c = xyz[v[3]];
    const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, t{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const std::array<double, 3> nrm{u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2], u[0] * t[1] - u[1] * t[0]};
    std::array<double, 3> centre{0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) centre[i] += xyz[v[k]][i] / 4;
    auto voxel = [&](double sign) {
      return occ(static_cast<int>(std::floor(centre[0] + 0.5 * sign * nrm[0])),
                 static_cast<int>(std::floor(centre[1] + 0.5 * sign * nrm[1])),
                 static_cast<int>(std::floor(centre[2] + 0.5 * sign * nrm[2])));
    };
    EXPECT_TRUE(voxel(-1) && !voxel(1)) << "face " << f;
  }
  for (const auto& [e, n] : directed) {
    const auto back = directed.find({e.second, e.first});
    ASSERT_NE(back, directed.end());
    EXPECT_EQ(back->second, n);
  }
  // Polylines: the three classes' paths and the skeleton's two loops (closed: as many edges as vertices).
  EXPECT_GT(edges, 0u);
  const auto o = run_cli("plan --map " + s + "ring_pillar_16.json --skeleton " + s +
                         "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8 -k 3 --scene " + (d / "s.obj"));
  ASSERT_EQ(o.status, 0) << o.err;
  const std::string obj = slurp(d / "s.obj");
  for (const char* name : {"o obstacles", "o class1", "o class3", "o skeleton0", "o skeleton1"})
    EXPECT_NE(obj.find(name), std::string::npos) << name;
  // Not for 2-D maps.
  const auto flat = run_cli("plan --scene " + (d / "m.ply"));
  EXPECT_EQ(flat.status, 2);
  EXPECT_NE(flat.err.find("--scene"), std::string::npos);
}

}  // namespace

namespace {

// Per subcommand, every option name (long and short forms) the first code block after `heading` in a Markdown file
// uses: a line "hsig SUB ..." starts subcommand SUB.
std::map<std::string, std::set<std::string>> options_in_block(const std::string& file, const std::string& heading) {
  const std::string text = slurp(std::string(HSIG_SOURCE_DIR) + "/" + file);
  const std::size_t section = text.find(heading);
  EXPECT_NE(section, std::string::npos) << file << ": " << heading;
  const std::size_t open = text.find("```", section), close = text.find("```", open + 3);
  EXPECT_NE(close, std::string::npos) << file;
  std::map<std::string, std::set<std::string>> options;
  if (section == std::string::npos || close == std::string::npos) return options;
  std::istringstream block(text.substr(open + 3, close - open - 3));
  const std::regex option_name("(^|[\\s\\[|])(--?[A-Za-z][A-Za-z0-9-]*)");
  std::string current, line;
  while (std::getline(block, line)) {
    if (line.rfind("hsig ", 0) == 0) {
      std::istringstream w(line.substr(5));
      w >> current;
      if (current.rfind("--", 0) == 0) current = "";  // hsig --version
    }
    const std::string code = line.substr(0, line.find('#'));
    for (auto it = std::sregex_iterator(code.begin(), code.end(), option_name); it != std::sregex_iterator(); ++it)
      options[current].insert((*it)[2].str());
  }
  return options;
}

// The command-line reference's synopsis (docs/cli.md) and `hsig SUB --help` name the same long options, so that
// the two cannot drift, and the README's examples use only options that exist; every option that takes a value
// says its default (or that it is required) in --help.
TEST(CommandLine, ReferenceSynopsisMatchesHelp) {
  auto synopsis = options_in_block("docs/cli.md", "# The hsig command line");
  auto examples = options_in_block("README.md", "## Command line");
  std::string line;
  for (const std::string sub : {"signature", "skeleton", "plan", "generate"}) {
    const auto h = run_cli(sub + " --help");
    ASSERT_EQ(h.status, 0) << sub;
    std::set<std::string> help_long;
    std::istringstream lines(h.out);
    while (std::getline(lines, line)) {
      if (line.rfind("  -", 0) != 0) continue;
      // "  -o,--json TEXT   description": the names, then the value's type if it takes one.
      std::istringstream w(line);
      std::string names, type;
      w >> names >> type;
      if (names == "-h,--help") continue;
      std::vector<std::string> aliases;
      for (std::size_t at = 0; at <= names.size();) {
        const std::size_t comma = std::min(names.find(',', at), names.size());
        aliases.push_back(names.substr(at, comma - at));
        at = comma + 1;
      }
      bool in_readme = false;
      for (const auto& a : aliases) {
        in_readme = in_readme || synopsis[sub].count(a);
        if (a.rfind("--", 0) == 0) help_long.insert(a);
      }
      EXPECT_TRUE(in_readme) << "hsig " << sub << " " << names << " is not in docs/cli.md's synopsis";
      // A value option says its default or that it is required.
      if (type.rfind("TEXT", 0) == 0 || type.rfind("INT", 0) == 0) {
        const bool said = line.find("default") != std::string::npos || line.find("required") != std::string::npos ||
                          line.find("REQUIRED") != std::string::npos || type.find('=') != std::string::npos;
        EXPECT_TRUE(said) << sub << ": " << line;
      }
    }
    for (const auto& o : synopsis[sub]) {
      if (o.rfind("--", 0) == 0) {
        EXPECT_TRUE(help_long.count(o)) << "docs/cli.md's hsig " << sub << " " << o << " does not exist";
      }
    }
    for (const auto& o : examples[sub]) {
      if (o.rfind("--", 0) == 0) {
        EXPECT_TRUE(help_long.count(o)) << "the README's example hsig " << sub << " " << o << " does not exist";
      }
    }
  }
  EXPECT_TRUE(synopsis[""].count("--version"));
  const auto v = run_cli("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("hsig ", 0), 0u) << v.out;
}

}  // namespace
