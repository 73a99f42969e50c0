// The command line, driven by data/kernel/cases.json: expected values from mathematics, every listed evaluator;
// bad input exits 2 with a message naming the file, and writes nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_support.hpp"
#include "hsig/io/chain_files.hpp"
#include "hsig/kernel/generators.hpp"

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

using hsig::test::CliRun;
CliRun run(const std::string& args) { return hsig::test::run_cli(args); }

const std::string kData = std::string(HSIG_SOURCE_DIR) + "/data/kernel/";

json cases() {
  std::ifstream in(kData + "cases.json");
  return json::parse(in);
}

}  // namespace

// Exact linking matrices of many loops are sparse: a chain mail of 5000 rings (above the 4096-loop limit) gives
// its 4999 linked neighbours without a 5000 x 5000 matrix, writes and compares certificates in that form, and
// agrees with the dense result where both exist; --sparse is refused for the other methods.
TEST(Cli, SparseLinkingOfAChainMail) {
  const fs::path dir = fs::temp_directory_path() / ("hsig_cli_sparse_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string mail = (dir / "mail.json").string(), cert = (dir / "mail.txt").string();
  hsig::io::write_chain_any(mail, hsig::kernel::Chain{3, hsig::kernel::ring_chain(5000, 12)});
  const CliRun r = run("signature --cycle " + mail + " --certificate " + cert);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["sparse"].get<bool>());
  EXPECT_FALSE(j.contains("phi"));
  EXPECT_FALSE(j.contains("integer"));
  EXPECT_EQ(j["loops"], 5000);
  ASSERT_EQ(j["nonzero"].size(), 4999u);
  for (int a = 0; a < 4999; ++a) {  // the generator's signs: -1 after an even ring, +1 after an odd one
    EXPECT_EQ(j["nonzero"][a][0], a);
    EXPECT_EQ(j["nonzero"][a][1], a + 1);
    EXPECT_EQ(j["nonzero"][a][2], a % 2 ? 1 : -1) << a;
  }
  std::ifstream in(cert);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "5000");
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 4999u);
  const CliRun same = run("signature --cycle " + mail + " --compare-with " + cert);
  EXPECT_EQ(same.status, 0) << same.err;
  // A certificate with one sign flipped and one pair that is not linked: both listed, exit 3.
  {
    std::ofstream out(dir / "wrong.txt");
    out << "5000\n0,1,1\n0,2,1\n";
    for (int a = 1; a < 4999; ++a) out << a << "," << a + 1 << "," << (a % 2 ? 1 : -1) << "\n";
  }
  const CliRun wrong = run("signature --cycle " + mail + " --compare-with " + (dir / "wrong.txt").string());
  EXPECT_EQ(wrong.status, 3);
  const json w = json::parse(wrong.out);
  EXPECT_EQ(w["comparison"]["differences"], json::parse("[[0, 1, -1, 1], [0, 2, 0, 1]]"));
  // Small collections: dense by default, sparse when asked, the same pairs.
  const std::string few = (dir / "few.json").string();
  hsig::io::write_chain_any(few, hsig::kernel::Chain{3, hsig::kernel::ring_chain(40, 12)});
  const json dense = json::parse(run("signature --cycle " + few).out);
  const json sparse = json::parse(run("signature --cycle " + few + " --sparse").out);
  EXPECT_FALSE(dense["sparse"].get<bool>());
  EXPECT_TRUE(dense.contains("phi"));
  EXPECT_TRUE(sparse["sparse"].get<bool>());
  EXPECT_EQ(dense["nonzero"], sparse["nonzero"]);
  const CliRun bh = run("signature --cycle " + few + " --sparse --method barnes-hut");
  EXPECT_EQ(bh.status, 2);
  EXPECT_NE(bh.err.find("--sparse"), std::string::npos) << bh.err;
  fs::remove_all(dir);
}

// The exact cost-to-go heuristic (a backward Dijkstra over every cell) is given up for the octile distance on
// grids above 2^24 cells, and the JSON says so; below it the exact one is kept.  Empty grids (runs form): the
// heuristic is chosen before the search, whatever the obstacles.
TEST(Cli, ExactHeuristicGivesWayToOctileAbove2To24Cells) {
  const fs::path dir = fs::temp_directory_path() / ("hsig_cli_big_grid_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto plan = [&](int nx) {
    const fs::path grid = dir / ("g" + std::to_string(nx) + ".json");
    std::ofstream(grid) << "{\"shape\": [" << nx << ", 64, 64], \"runs\": [" << nx * 64 * 64 << "]}";
    const CliRun r = run("plan --map " + grid.string() + " --start 0,0,0 --goal 5,3,2 -k 1 --heuristic exact");
    EXPECT_EQ(r.status, 0) << r.err;
    return r.status == 0 ? json::parse(r.out) : json();
  };
  const json above = plan(4097);  // 2^24 + 4096 cells
  EXPECT_EQ(above["heuristic"], "octile");
  EXPECT_NE(above.value("heuristic_note", "").find("more than 2^24"), std::string::npos) << above.dump();
  const json below = plan(16);  // 2^16 cells
  EXPECT_EQ(below["heuristic"], "exact");
  EXPECT_FALSE(below.contains("heuristic_note"));
  for (const json* j : {&above, &below}) {  // the same straight path either way: 5 steps, 2 of them along 3 axes
    ASSERT_EQ((*j)["classes"].size(), 1u);
    EXPECT_NEAR((*j)["classes"][0]["cost"].get<double>(), 2 * std::sqrt(3.0) + std::sqrt(2.0) + 2, 1e-9);
  }
  fs::remove_all(dir);
}

TEST(Cli, PaperExampleIsTheDefaultJob) {
  const CliRun r = run("signature");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["dimension"], 5);
  EXPECT_EQ(j["N"], 3);
  EXPECT_EQ(j["integer"], json::parse("[[-1], [0], [0]]"));
  EXPECT_EQ(j["max_deviation"], 0.0);
}

TEST(Cli, DataDrivenCases) {
  const json c = cases();
  ASSERT_GE(c["cases"].size(), 10u);
  for (const auto& k : c["cases"]) {
    const std::string io =
        "-s " + kData + k["singular"].get<std::string>() + " -w " + kData + k["cycle"].get<std::string>();
    const double qtol = k.value("quadrature_tolerance", 1e-9);
    const bool sign_free = k.value("sign_free", false);
    json first_integer;
    for (const auto& m : k["methods"]) {
      const std::string method = m.get<std::string>();
      std::string args = "signature " + io + " -m " + method;
      if (method == "quadrature") {
        char t[32];
        std::snprintf(t, sizeof t, " -t %.3g", qtol / 4);
        args += t;
      }
      const CliRun r = run(args);
      ASSERT_EQ(r.status, 0) << k["name"] << " " << method << ": " << r.err;
      const json j = json::parse(r.out);
      EXPECT_EQ(j["method"], method) << k["name"];
      const json& phi = j["phi"];
      const json& expected = k["expected"];
      ASSERT_EQ(phi.size(), expected.size()) << k["name"];
      for (std::size_t i = 0; i < expected.size(); ++i)
        for (std::size_t col = 0; col < expected[i].size(); ++col) {
          const double v = phi[i][col].get<double>();
          const double e = expected[i][col].get<double>();
          const double got = sign_free ? std::abs(v) : v;
          EXPECT_NEAR(got, e, method == "quadrature" ? qtol : 1e-9) << k["name"] << " " << method;
        }
      if (first_integer.is_null())
        first_integer = j["integer"];
      else
        EXPECT_EQ(j["integer"], first_integer) << k["name"] << ": " << method << " disagrees with the first method";
    }
  }
}

TEST(Cli, BadInputExitsTwoNamingTheFileAndWritesNothing) {
  const json c = cases();
  const fs::path out = fs::temp_directory_path() / "hsig_cli_should_not_exist.json";
  fs::remove(out);
  for (const auto& k : c["errors"]) {
    const std::string s = kData + k["singular"].get<std::string>(), w = kData + k["cycle"].get<std::string>();
    const CliRun r = run("signature -s " + s + " -w " + w + " -o " + out.string());
    EXPECT_EQ(r.status, 2) << k["name"];
    EXPECT_NE(r.err.find(k["message"].get<std::string>()), std::string::npos) << k["name"] << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << k["name"];
    EXPECT_FALSE(fs::exists(out)) << k["name"];
  }
  const CliRun missing = run("signature -s /nonexistent/s.json -w " + kData + "circle2d_ccw.json");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("/nonexistent/s.json"), std::string::npos);
  const CliRun badopt = run("signature --method fancy -s " + kData + "points2d.json -w " + kData + "circle2d_ccw.json");
  EXPECT_EQ(badopt.status, 2);
  EXPECT_NE(badopt.err.find("fancy"), std::string::npos);
  // The file-naming rule covers the bad cycle too.
  const CliRun badw = run("signature -s " + kData + "points2d.json -w " + kData + "bad_index.json");
  EXPECT_NE(badw.err.find("bad_index.json"), std::string::npos);
}

TEST(Cli, GenerateWritesChainFiles) {
  const fs::path out = fs::temp_directory_path() / "hsig_gen_knot.json";
  const CliRun r = run("generate torus-knot --p 3 --q 2 -n 300 -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(out);
  const json j = json::parse(in);
  EXPECT_EQ(j["dimension"], 3);
  EXPECT_EQ(j["components"][0]["simplices"].size(), 300u);
  fs::remove(out);
  const CliRun bad = run("generate nonsense -o " + out.string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, LinkingMatrixOfYarnLoops) {
  const std::string bcc = std::string(HSIG_SHARED_DATA) + "/curves/knittubebroken.bcc";
  if (!fs::exists(bcc)) GTEST_SKIP() << "shared data not present";
  const CliRun r = run("signature -w " + bcc);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["loops"], 39);
  EXPECT_EQ(j["nonzero"], json::parse("[[5, 6, -2]]"));  // the certificate knittubebroken.linking.txt
}

// Barnes–Hut with a tolerance from the command line: every entry's estimate within it, the integers the
// certificate's; --tolerance refused (exit 2, named) for the methods it does not apply to.
TEST(Cli, BarnesHutLinkingToATolerance) {
  const std::string bcc = std::string(HSIG_SHARED_DATA) + "/curves/knittubebroken.bcc";
  if (!fs::exists(bcc)) GTEST_SKIP() << "shared data not present";
  const CliRun r = run("signature -w " + bcc + " -m barnes-hut --tolerance 1e-3");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_LE(j["max_error_estimate"].get<double>(), 1e-3);
  EXPECT_EQ(j["tolerance"].get<double>(), 1e-3);
  EXPECT_GT(j["refined_pairs"].get<int>(), 0);
  EXPECT_TRUE(j["rounding_within_estimate"].get<bool>());
  EXPECT_EQ(j["nonzero"], json::parse("[[5, 6, -2]]"));
  EXPECT_LT(std::abs(j["phi"][5][6].get<double>() + 2), 5e-3);
  for (const std::string m : {"exact", "closed-form"}) {
    const CliRun bad = run("signature -w " + bcc + " -m " + m + " --tolerance 1e-3");
    EXPECT_EQ(bad.status, 2) << m;
    EXPECT_NE(bad.err.find("--tolerance"), std::string::npos) << bad.err;
  }
}

TEST(Cli, LinkingCertificatesOutAndCompared) {
  const std::string curves = std::string(HSIG_SHARED_DATA) + "/curves/";
  if (!fs::exists(curves + "knittubebroken.bcc")) GTEST_SKIP() << "shared data not present";
  const fs::path dir = fs::temp_directory_path() / "hsig_cli_certificate";
  fs::create_directories(dir);
  const std::string cert = (dir / "out.txt").string();
  // The certificate written is the model's own, byte for byte (the peer's format).
  const CliRun r =
      run("signature -w " + curves + "knittubebroken.bcc --certificate " + cert + " -o " + (dir / "out.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream a(cert), b(curves + "knittubebroken.linking.txt");
  const std::string ours((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string theirs((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  EXPECT_EQ(ours, theirs);
  // Compared with the model's certificate: it matches.
  const CliRun same =
      run("signature -w " + curves + "knittubebroken.bcc --compare-with " + curves + "knittubebroken.linking.txt");
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_TRUE(json::parse(same.out)["comparison"]["matches"].get<bool>());
  // With a wrong one (5,6 linking -1 and 1,2 linking 3): exit 3, both pairs named.
  {
    std::ofstream w(dir / "wrong.txt");
    w << "39\n5,6,-1\n2,1,3\n";
  }
  const CliRun differ =
      run("signature -w " + curves + "knittubebroken.bcc --compare-with " + (dir / "wrong.txt").string());
  EXPECT_EQ(differ.status, 3) << differ.err;
  const json j = json::parse(differ.out);
  EXPECT_FALSE(j["comparison"]["matches"].get<bool>());
  EXPECT_EQ(j["comparison"]["differences"], json::parse("[[1, 2, 0, 3], [5, 6, -2, -1]]"));
  EXPECT_NE(differ.err.find("(5, 6): -2 here, -1 certified"), std::string::npos) << differ.err;
  // A certificate for another number of loops, or a malformed one: exit 2 naming the file (and the line).
  {
    std::ofstream w(dir / "count.txt");
    w << "38\n";
  }
  const CliRun count =
      run("signature -w " + curves + "knittubebroken.bcc --compare-with " + (dir / "count.txt").string());
  EXPECT_EQ(count.status, 2);
  EXPECT_NE(count.err.find("count.txt"), std::string::npos) << count.err;
  {
    std::ofstream w(dir / "bad.txt");
    w << "39\n5;6;-2\n";
  }
  const CliRun bad = run("signature -w " + curves + "knittubebroken.bcc --compare-with " + (dir / "bad.txt").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("bad.txt: line 2"), std::string::npos) << bad.err;
  // Pairwise signatures have no certificate.
  const CliRun pairwise = run("signature --certificate " + cert);
  EXPECT_EQ(pairwise.status, 2);
  EXPECT_NE(pairwise.err.find("--certificate"), std::string::npos) << pairwise.err;
  fs::remove_all(dir);
}

TEST(CliPlan, AbsoluteCostBound) {
  // The demo's 10 classes cost 222.0 ... 521.6: an absolute bound of 300 keeps exactly those at most 300, and
  // says the cost bound stopped the search.
  const CliRun all = run("plan -k 10");
  ASSERT_EQ(all.status, 0) << all.err;
  const json ja = json::parse(all.out);
  std::size_t below = 0;
  for (const auto& c : ja["classes"]) below += c["cost"].get<double>() <= 300.0;
  ASSERT_GT(below, 0u);
  ASSERT_LT(below, 10u);
  const CliRun r = run("plan -k 10 --max-cost 300");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["classes"].size(), below);
  EXPECT_EQ(j["stopped_by"], "max-cost");
  EXPECT_EQ(run("plan --max-cost -1").status, 2);
}

TEST(CliPlan, DefaultDemoWritesJsonAndSvg) {
  const fs::path json_out = fs::temp_directory_path() / "hsig_plan_demo.json";
  const fs::path svg_out = fs::temp_directory_path() / "hsig_plan_demo.svg";
  const CliRun r = run("plan -k 10 --json " + json_out.string() + " --svg " + svg_out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(json_out);
  const json j = json::parse(in);
  ASSERT_EQ(j["classes"].size(), 10u);
  EXPECT_EQ(j["obstacles"], 2);
  EXPECT_EQ(j["stopped_by"], "found-all");
  std::ifstream svg(svg_out);
  const std::string text((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_NE(text.find("<svg"), std::string::npos);
  std::size_t polylines = 0;
  for (std::size_t p = text.find("<polyline"); p != std::string::npos; p = text.find("<polyline", p + 1)) ++polylines;
  EXPECT_EQ(polylines, 10u);
  fs::remove(json_out);
  fs::remove(svg_out);
}

TEST(CliPlan, SameOutputOnEveryRun) {
  // Ties and symmetric maps: a symmetric map with two identical obstacles, run twice.
  const std::string args = "plan --map " + std::string(HSIG_SOURCE_DIR) +
                           "/data/search/demo200.pgm --start 10,100 "
                           "--goal 190,100 -k 6";
  json a = json::parse(run(args).out), b = json::parse(run(args).out);
  for (json* j : {&a, &b}) {
    j->erase("seconds");
    (*j)["verification"].erase("seconds");
  }
  EXPECT_EQ(a, b);
}

TEST(CliPlan, ErrorsExitTwoAndWriteNothing) {
  const std::string map = std::string(HSIG_SOURCE_DIR) + "/data/search/demo200.pgm";
  const fs::path out = fs::temp_directory_path() / "hsig_plan_should_not_exist.json";
  fs::remove(out);
  for (const char* args : {"--start 70,100 --goal 190,100",  // start inside the rectangle obstacle
                           "--start 10,100 --goal 250,100",  // goal outside the map
                           "--start 10,100",                 // no goal
                           "--start 1.5,100 --goal 190,100"}) {
    const CliRun r = run("plan --map " + map + " " + std::string(args) + " --json " + out.string());
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const CliRun bad_map = run("plan --map " + kData + "bad_invalid.json --start 0,0 --goal 1,1");
  EXPECT_EQ(bad_map.status, 2);
  const CliRun bad_skel =
      run("plan --map " + map + " --start 10,100 --goal 190,100 --skeleton " + kData + "points3d.json");
  EXPECT_EQ(bad_skel.status, 2);
  EXPECT_NE(bad_skel.err.find("R^3"), std::string::npos) << bad_skel.err;
  // A malformed MovingAI map names the line.
  const fs::path broken = fs::temp_directory_path() / "hsig_broken.map";
  {
    std::ofstream o(broken);
    o << "type octile\nheight 3\nwidth 4\nmap\n....\n..X.\n....\n";
  }
  const CliRun m = run("plan --map " + broken.string() + " --start 0,0 --goal 3,2");
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("line 6"), std::string::npos) << m.err;
  fs::remove(broken);
}

TEST(CliPlan, UnreachableGoalGivesNoClassesAndSaysSo) {
  const fs::path walled = fs::temp_directory_path() / "hsig_walled.map";
  {
    std::ofstream o(walled);
    o << "type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n";
  }
  const CliRun r = run("plan --map " + walled.string() + " --start 0,1 --goal 4,1 -k 3");
  ASSERT_EQ(r.status, 1) << r.err;  // no class within the bounds: the JSON still says why
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["classes"].empty());
  EXPECT_EQ(j["unreachable"], true);
  EXPECT_NE(r.err.find("unreachable"), std::string::npos);
  fs::remove(walled);
}

TEST(CliPlan, ThreeDimensionalGridWithSkeletonFile) {
  const std::string dir = std::string(HSIG_SOURCE_DIR) + "/data/search/";
  const fs::path obj = fs::temp_directory_path() / "hsig_rp.obj";
  const CliRun r = run("plan --map " + dir + "ring_pillar_16.json --skeleton " + dir +
                       "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8 -k 3 --polylines " + obj.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["classes"].size(), 3u);
  std::set<std::string> sigs;
  for (const auto& c : j["classes"]) sigs.insert(c["signature"].dump());
  EXPECT_EQ(sigs.size(), 3u);
  std::ifstream in(obj);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  std::size_t objects = 0;
  for (std::size_t p = text.find("\no class"); p != std::string::npos; p = text.find("\no class", p + 1)) ++objects;
  EXPECT_EQ(objects, 3u);
  fs::remove(obj);
  // The default heuristic is the exact cost-to-go; the Euclidean one finds the same costs with more expansions.
  const CliRun eu = run("plan --map " + dir + "ring_pillar_16.json --skeleton " + dir +
                        "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8 -k 3 --heuristic euclidean");
  ASSERT_EQ(eu.status, 0) << eu.err;
  const json je = json::parse(eu.out);
  ASSERT_EQ(je["classes"].size(), 3u);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(je["classes"][i]["cost"].get<double>(), j["classes"][i]["cost"].get<double>(), 1e-9);
  EXPECT_GT(je["expanded"].get<double>(), j["expanded"].get<double>());
  // Phi edge signatures, labelled up front on two threads: the same costs.
  const CliRun ph = run("plan --map " + dir + "ring_pillar_16.json --skeleton " + dir +
                        "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8 -k 3 --signatures phi --threads 2");
  ASSERT_EQ(ph.status, 0) << ph.err;
  const json jp = json::parse(ph.out);
  ASSERT_EQ(jp["classes"].size(), 3u);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(jp["classes"][i]["cost"].get<double>(), j["classes"][i]["cost"].get<double>(), 1e-9);
  const CliRun bads = run("plan --map " + dir + "ring_pillar_16.json --skeleton " + dir +
                          "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8 --signatures fuzzy");
  EXPECT_EQ(bads.status, 2);
  EXPECT_NE(bads.err.find("--signatures"), std::string::npos) << bads.err;
  const CliRun badh = run("plan --map " + dir + "ring_pillar_16.json --skeleton " + dir +
                          "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8 --heuristic zero");
  EXPECT_EQ(badh.status, 2);
  EXPECT_NE(badh.err.find("--heuristic"), std::string::npos) << badh.err;
  // A skeleton of the wrong dimension is refused.
  const CliRun bad = run("plan --map " + dir + "ring_pillar_16.json --skeleton " + kData +
                         "points2d.json --start 0,8,8 --goal 15,8,8");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("R^2"), std::string::npos) << bad.err;
}

TEST(CliPlan, GraphMLRoadmap) {
  const std::string dir = std::string(HSIG_SOURCE_DIR) + "/data/search/";
  const CliRun r = run("plan --map " + dir + "roadmap.graphml --skeleton " + dir +
                       "roadmap_points.json --start 0,6 --goal 12,6 -k 4");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["classes"].size(), 4u);
  EXPECT_EQ(j["dimension"], 2);
  const CliRun bad = run("plan --map " + kData + "bad_invalid.json.graphml --skeleton " + dir +
                         "roadmap_points.json --start 0,6 --goal 12,6");
  EXPECT_EQ(bad.status, 2);
}

TEST(CliPlan, TargetClassOfAGivenPath) {
  // The third class's own path, given back as the target, returns exactly that class and cost.
  const json all = json::parse(run("plan -k 3").out);
  const auto& third = all["classes"][2];
  std::string cells;
  for (const auto& c : third["path"])
    cells += (cells.empty() ? "" : ";") + std::to_string(c[0].get<int>()) + "," + std::to_string(c[1].get<int>());
  const CliRun r = run("plan --target-path '" + cells + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["classes"].size(), 1u);
  EXPECT_EQ(j["classes"][0]["signature"], third["signature"]);
  EXPECT_NEAR(j["classes"][0]["cost"].get<double>(), third["cost"].get<double>(), 1e-9);
  EXPECT_EQ(run("plan --target-path '10,100;12,100'").status, 2);  // not adjacent
}

TEST(CliPlan, GraphvizRoadmap) {
  // A square ring of 8 vertices around one point obstacle at (1, 1): two classes from (0, 0) to (2, 2).
  const fs::path dot = fs::temp_directory_path() / "hsig_ring.dot";
  {
    std::ofstream o(dot);
    o << "graph G {\n";
    const double xy[8][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
    for (int i = 0; i < 8; ++i) o << "  v" << i << " [x=" << xy[i][0] << ", y=" << xy[i][1] << "];\n";
    for (int i = 0; i < 8; ++i) o << "  v" << i << " -- v" << (i + 1) % 8 << ";\n";
    o << "}\n";
  }
  const fs::path skel = fs::temp_directory_path() / "hsig_ring_point.json";
  {
    std::ofstream o(skel);
    o << R"({"dimension": 2, "components": [{"vertices": [[1, 1]], "simplices": [[0]]}]})";
  }
  const CliRun r = run("plan --map " + dot.string() + " --skeleton " + skel.string() + " --start 0,0 --goal 2,2 -k 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  // Both ways round cost 4; winding further round costs 12 more.
  ASSERT_EQ(j["classes"].size(), 3u);
  EXPECT_NEAR(j["classes"][0]["cost"].get<double>(), 4.0, 1e-12);
  EXPECT_NEAR(j["classes"][1]["cost"].get<double>(), 4.0, 1e-12);
  EXPECT_NEAR(j["classes"][2]["cost"].get<double>(), 12.0, 1e-12);
  fs::remove(dot);
  fs::remove(skel);
}

TEST(CliPlan, RealValuedPhiOfClassPaths) {
  // phi of each path is real-valued; the difference between two classes' phi is their loop's winding number,
  // an integer equal to the difference of the exact signatures.
  const json j = json::parse(run("plan -k 4 --phi").out);
  ASSERT_EQ(j["classes"].size(), 4u);
  const auto& c0 = j["classes"][0];
  for (const auto& c : j["classes"])
    for (int k = 0; k < 2; ++k) {
      const double d = c["phi"][k].get<double>() - c0["phi"][k].get<double>();
      const double e = c["signature"][k].get<double>() - c0["signature"][k].get<double>();
      EXPECT_NEAR(d, e, 1e-9);  // same sign: the grid rays follow the kernel's orientation convention
    }
}

TEST(CliPlan, MovingObstacleXYT) {
  // One cell moving right at one cell per step across the line from (5, 1) to (5, 7): cross before it arrives or
  // after it has passed; circling it is impossible at equal top speed, so a third class does not exist and the
  // search says it ran out of states.
  const std::string dir = std::string(HSIG_SOURCE_DIR) + "/data/search/";
  const CliRun r = run("plan --map " + dir + "xyt_crossing.time.json --skeleton " + dir +
                       "xyt_crossing_skeleton.json --start 5,1 --goal 5,7 -k 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["classes"].size(), 2u);
  EXPECT_EQ(j["stopped_by"], "exhausted");
  EXPECT_NE(j["classes"][0]["signature"], j["classes"][1]["signature"]);
  EXPECT_LT(j["classes"][0]["arrival_step"].get<int>(), 6 + 1);  // ahead of the obstacle (it reaches x = 5 at step 5)
  EXPECT_GT(j["classes"][1]["arrival_step"].get<int>(), 6);      // behind it
  for (const auto& c : j["classes"]) {
    const auto& p = c["path"];
    for (std::size_t i = 0; i + 1 < p.size(); ++i) EXPECT_EQ(p[i + 1][2].get<int>(), p[i][2].get<int>() + 1);
  }
  // Phi labels (closed forms in R^3 = X-Y-T), precomputed on two threads, with the Euclidean bound: the same two
  // classes, costs and signature difference.
  const CliRun ph = run("plan --map " + dir + "xyt_crossing.time.json --skeleton " + dir +
                        "xyt_crossing_skeleton.json --start 5,1 --goal 5,7 -k 3 --signatures phi --threads 2 "
                        "--heuristic euclidean");
  ASSERT_EQ(ph.status, 0) << ph.err;
  const json jp = json::parse(ph.out);
  ASSERT_EQ(jp["classes"].size(), 2u);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(jp["classes"][i]["cost"].get<double>(), j["classes"][i]["cost"].get<double>(), 1e-9);
  EXPECT_EQ(jp["classes"][1]["signature"][0].get<int>() - jp["classes"][0]["signature"][0].get<int>(),
            j["classes"][1]["signature"][0].get<int>() - j["classes"][0]["signature"][0].get<int>());
}

// Outputs as a shell user writes them: '-' is standard output; a name without an extension (a device, a pipe) takes
// its kind's default format (JSON chains, PLY polylines) unless --format names one; /dev/null takes any number of
// outputs; an unknown extension is refused, naming the file.
TEST(Cli, OutputsToStandardOutputDevicesAndPipes) {
  EXPECT_EQ(run("generate circle -n 8 -o /dev/null").status, 0);
  const CliRun to_stdout = run("generate circle -n 8 -o -");
  ASSERT_EQ(to_stdout.status, 0) << to_stdout.err;
  EXPECT_EQ(json::parse(to_stdout.out)["components"][0]["simplices"].size(), 8u);
  const CliRun ply = run("generate circle -n 8 -o /dev/stdout --format ply");
  ASSERT_EQ(ply.status, 0) << ply.err;
  EXPECT_EQ(ply.out.rfind("ply\n", 0), 0u) << ply.out.substr(0, 40);
  const CliRun obj = run("generate circle -n 8 -o - --format obj");
  ASSERT_EQ(obj.status, 0) << obj.err;
  EXPECT_NE(obj.out.find("\nl "), std::string::npos);
  const CliRun txt = run("generate circle -n 8 -o x.txt");
  EXPECT_EQ(txt.status, 2);
  EXPECT_NE(txt.err.find("x.txt"), std::string::npos) << txt.err;
  EXPECT_FALSE(fs::exists("x.txt"));
  EXPECT_EQ(run("generate circle -n 8 -o - --format xml").status, 2);
  // Several outputs of plan to /dev/null, and polylines to standard output as PLY.
  EXPECT_EQ(run("plan -k 2 --json /dev/null --svg /dev/null --polylines /dev/null").status, 0);
  const CliRun lines = run("plan -k 2 --json /dev/null --polylines -");
  ASSERT_EQ(lines.status, 0) << lines.err;
  EXPECT_EQ(lines.out.rfind("ply\n", 0), 0u);
  // A regular file named for two outputs is still refused.
  const fs::path twice = fs::temp_directory_path() / ("hsig_twice_" + std::to_string(::getpid()) + ".json");
  EXPECT_EQ(run("plan -k 1 --json " + twice.string() + " --svg " + twice.string()).status, 2);
  EXPECT_FALSE(fs::exists(twice));
}
