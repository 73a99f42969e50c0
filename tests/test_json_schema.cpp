// Every subcommand's JSON output validated against its JSON Schema in docs/schema (python3-jsonschema), on every
// kind of input: the schemas are the documentation's promise, and these runs are what the program really prints.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_support.hpp"

namespace {

using hsig::test::run_cli;
using hsig::test::TempDir;

const std::string kSource = HSIG_SOURCE_DIR;
const std::string kSearch = kSource + "/data/search/";
const std::string kKernel = kSource + "/data/kernel/";

// The shared validator (cli_support.hpp).
using hsig::test::validate_json;

TEST(JsonSchema, PlanOutputsOfEveryMapKind) {
  TempDir dir("hsig_schema_plan");
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"demo.json", "plan -k 3 --phi"},
      {"demo_octile.json", "plan -k 2 --heuristic octile --connectivity 4"},
      {"movingai.json",
       "plan --map " + kSource + "/data/external/movingai/den312d.map --start 60,12 --goal 63,76 -k 2"},
      {"ros.json", "plan --map " + kSource + "/data/external/ros/depot.yaml --start 2,2 --goal 12,4 -k 2"},
      {"grid.json", "plan --map " + kSearch + "ring_pillar_16.json --skeleton " + kSearch +
                        "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8 -k 2 --phi"},
      {"time.json", "plan --map " + kSearch + "xyt_crossing.time.json --skeleton " + kSearch +
                        "xyt_crossing_skeleton.json --start 1,5 --goal 10,5 -k 2"},
      {"roadmap.json", "plan --map " + kSearch + "roadmap.graphml --skeleton " + kSearch +
                           "roadmap_points.json --start 0,6 --goal 12,6 -k 3 --phi"},
  };
  std::vector<std::string> files;
  for (const auto& [name, args] : runs) {
    const auto r = run_cli(args + " --json " + (dir / name));
    ASSERT_EQ(r.status, 0) << args << "\n" << r.err;
    files.push_back(dir / name);
  }
  // No class (an unreachable goal): exit 1, and the JSON is still a valid result that says so.
  {
    const std::string walled = dir / "walled.map";
    std::FILE* f = std::fopen(walled.c_str(), "w");
    std::fputs("type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n", f);
    std::fclose(f);
    const auto r = run_cli("plan --map " + walled + " --start 0,1 --goal 4,1 --json " + (dir / "none.json"));
    ASSERT_EQ(r.status, 1) << r.err;
    files.push_back(dir / "none.json");
  }
  std::string report;
  EXPECT_EQ(validate_json("plan.schema.json", files, &report), 0) << report;
}

TEST(JsonSchema, SignatureOutputsOfEveryMode) {
  TempDir dir("hsig_schema_signature");
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"paper.json", "signature"},
      {"pair.json", "signature -s " + kKernel + "core_R2.json -w " + kKernel + "trefoil_T23.json"},
      {"open.json", "signature -s " + kKernel + "centre2d.json -w " + kKernel + "circle2d_ccw.json -m quadrature"},
      {"links.json", "signature -w " + kSource + "/data/external/curves/knittubebroken.bcc"},
      {"links_bh.json", "signature -w " + kSource + "/data/external/curves/knittubeinit.bcc -m barnes-hut"},
      {"links_sparse.json", "signature -w " + kSource + "/data/external/curves/knittubeinit.bcc --sparse"},
  };
  std::vector<std::string> files;
  for (const auto& [name, args] : runs) {
    const auto r = run_cli(args + " -o " + (dir / name));
    ASSERT_EQ(r.status, 0) << args << "\n" << r.err;
    files.push_back(dir / name);
  }
  std::string report;
  EXPECT_EQ(validate_json("signature.schema.json", files, &report), 0) << report;
}

TEST(JsonSchema, TheValidatorRejectsWhatTheSchemaForbids) {
  // The check can fail: a plan result with a field the schema does not know, and one missing a required field.
  TempDir dir("hsig_schema_negative");
  const auto r = run_cli("plan -k 1 --json " + (dir / "good.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(dir / "good.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  {
    std::ofstream o(dir / "extra.json");
    o << "{\"surprise\": 1, " << text.substr(text.find('{') + 1);
  }
  {
    std::string t = text;
    const auto at = t.find("\"stopped_by\"");
    t.replace(at, 12, "\"stopped_because\"");
    std::ofstream o(dir / "renamed.json");
    o << t;
  }
  std::string report;
  EXPECT_EQ(validate_json("plan.schema.json", {dir / "good.json"}, &report), 0) << report;
  report.clear();
  EXPECT_EQ(validate_json("plan.schema.json", {dir / "extra.json"}, &report), 1);
  EXPECT_NE(report.find("surprise"), std::string::npos) << report;
  report.clear();
  EXPECT_EQ(validate_json("plan.schema.json", {dir / "renamed.json"}, &report), 1);
  EXPECT_NE(report.find("stopped_by"), std::string::npos) << report;
}

}  // namespace
