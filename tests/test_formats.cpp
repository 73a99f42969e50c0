// One example of every input format in data/ (data/formats/, written by scripts/make-format-examples.py from first
// principles; the rest of data/ for the formats it already held), each read by the command that takes it and
// checked against what the file is known to hold: a torus has genus 1, the Hopf link links once, and different
// formats of one map or roadmap give the same classes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_support.hpp"

namespace {

using hsig::test::run_cli;
using nlohmann::json;
namespace fs = std::filesystem;

const std::string kData = std::string(HSIG_SOURCE_DIR) + "/data/";
const std::string kFormats = kData + "formats/";

json run_json(const std::string& args) {
  const auto r = run_cli(args);
  EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
  return r.status == 0 ? json::parse(r.out) : json();
}

// Costs and sparse signatures of a plan's classes.
std::vector<std::pair<double, json>> classes_of(const json& j) {
  std::vector<std::pair<double, json>> out;
  for (const auto& c : j["classes"]) out.emplace_back(c["cost"].get<double>(), c["signature_sparse"]);
  return out;
}

// The data/formats files the tests below read (each test runs in its own process under CTest, so the list is
// written out rather than collected).
const std::set<std::string> kExamples = {"torus.obj",   "torus.stl", "torus.ply", "torus.off",
                                         "torus.gltf",  "torus.glb", "hopf.obj",  "hopf.ply",
                                         "roadmap.dot", "rooms.map", "rooms.pgm", "rooms.png"};

std::string use(const std::string& name) {
  EXPECT_TRUE(kExamples.count(name)) << name;
  return kFormats + name;
}

TEST(Formats, EveryMeshFormatReadsTheTorus) {
  for (const std::string ext : {"obj", "stl", "ply", "off", "gltf", "glb"}) {
    const json j = run_json("skeleton " + use("torus." + ext));
    ASSERT_EQ(j["obstacles"].size(), 1u) << ext;
    const auto& o = j["obstacles"][0];
    EXPECT_EQ(o["shells"], 1) << ext;
    EXPECT_EQ(o["genus"], 1) << ext;
    EXPECT_EQ(o["loops"], 1) << ext;
    for (const auto& c : o["checks"]) EXPECT_TRUE(c["passed"].get<bool>() || c["skipped"].get<bool>()) << ext << c;
  }
  // And as planning obstacles: around the torus's tube or through its hole, two classes at least.
  const json p = run_json("plan --obstacles " + kFormats + "torus.obj --workspace -4,-4,-2,4,4,2 --resolution 0.25 " +
                          "--start -3.5,0,0 --goal 0,0,0 -k 2");
  EXPECT_EQ(p["classes"].size(), 2u);
  EXPECT_EQ(p["obstacles"], 1);
}

TEST(Formats, ChainFilesHoldTheHopfLink) {
  for (const std::string ext : {"obj", "ply"}) {
    const json j = run_json("signature --cycle " + use("hopf." + ext));
    ASSERT_EQ(j["nonzero"].size(), 1u) << ext;
    EXPECT_EQ(std::abs(j["nonzero"][0][2].get<int>()), 1) << ext;
  }
}

TEST(Formats, GraphvizAndGraphmlRoadmapsAgree) {
  const std::string rest = " --skeleton " + kData + "search/roadmap_points.json --start 0,6 --goal 12,6 -k 5";
  const json dot = run_json("plan --map " + use("roadmap.dot") + rest);
  const json graphml = run_json("plan --map " + kData + "search/roadmap.graphml" + rest);
  EXPECT_EQ(dot["vertices"], graphml["vertices"]);
  EXPECT_EQ(dot["edges"], graphml["edges"]);
  const auto a = classes_of(dot), b = classes_of(graphml);
  ASSERT_EQ(a.size(), 5u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].first, b[i].first, 1e-9);
    EXPECT_EQ(a[i].second, b[i].second);
  }
}

TEST(Formats, MapFormatsAgree) {
  const std::string rest = " --start 2,2 --goal 21,9 -k 4";
  const json m = run_json("plan --map " + use("rooms.map") + rest);
  EXPECT_EQ(m["obstacles"], 2);
  for (const std::string other : {"rooms.pgm", "rooms.png"}) {
    const json j = run_json("plan --map " + use(other) + rest);
    EXPECT_EQ(classes_of(j), classes_of(m)) << other;
  }
}

// Every file of data/formats/ is read by a test above and listed in its README.
TEST(Formats, EveryExampleIsUsedAndListed) {
  std::ifstream in(kFormats + "README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(kFormats)) {
    const std::string name = e.path().filename().string();
    if (name == "README.md") continue;
    ++files;
    EXPECT_TRUE(kExamples.count(name)) << name << " is read by no test";
    EXPECT_NE(readme.find(name), std::string::npos) << name << " is not listed in data/formats/README.md";
  }
  EXPECT_EQ(files, kExamples.size());
}

}  // namespace
