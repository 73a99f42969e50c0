// Hostile input and silent wrong answers, class by class (the defects found by trying the command line as an
// attacker and as a new user would): every case asserts the exit status, that the message names the file or the
// option in hsig's own words, and that no output is left behind.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "hsig/io/chain_files.hpp"
#include "hsig/kernel/generators.hpp"

namespace fs = std::filesystem;
using hsig::test::CliRun;
using hsig::test::run_cli;
using hsig::test::TempDir;
using nlohmann::json;

namespace {

const std::string kSearch = std::string(HSIG_SOURCE_DIR) + "/data/search/";

void write(const std::string& path, const std::string& content) {
  std::ofstream o(path, std::ios::binary);
  o << content;
}

// The run failed as bad input (exit 2) with a message that contains each of `words`, and printed no result.
void expect_refused(const CliRun& r, const std::vector<std::string>& words, const std::string& what) {
  EXPECT_EQ(r.status, 2) << what << "\n" << r.err;
  for (const auto& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << what << ": no '" << w << "' in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << what;
  // hsig's own words: no library's exception text reaches the user.
  for (const char* raw : {"json.exception", "basic_filebuf", "std::bad_alloc", "stol", "bad_any_cast", "boost::"})
    EXPECT_EQ(r.err.find(raw), std::string::npos) << what << ": raw library text '" << raw << "' in: " << r.err;
}

}  // namespace

// 1. Size arithmetic: products checked, integers never truncated.
TEST(Robustness, SizesAreCheckedWithoutOverflow) {
  TempDir d("hsig_robust_sizes");
  write(d / "huge.json", R"({"shape": [65536, 65536, 65536, 65536], "occupied": []})");
  expect_refused(run_cli("plan --map " + (d / "huge.json") + " --skeleton " + kSearch +
                         "ring_pillar_skeleton.json --start 0,0,0,0 --goal 1,1,1,1"),
                 {d / "huge.json", "cells"}, "4-D shape whose product wraps");
  write(d / "wide.json", R"({"shape": [4294967296, 2], "occupied": []})");
  expect_refused(run_cli("plan --map " + (d / "wide.json") + " --skeleton x.json --start 0,0 --goal 1,1"),
                 {d / "wide.json", "shape", "must be an integer"}, "a 2^32 axis (not truncated to 0)");
  write(d / "spacetime.time.json", R"({"space": [65536, 65536, 65536], "steps": 65536})");
  expect_refused(run_cli("plan --map " + (d / "spacetime.time.json") + " --skeleton x.json --start 0,0,0 --goal 1,1,1"),
                 {d / "spacetime.time.json", "cells"}, "space x steps beyond the limit");
  write(d / "deep.json", std::string(100, '[') + std::string(100, ']'));
  expect_refused(run_cli("plan --map " + (d / "deep.json") + " --skeleton x.json --start 0,0 --goal 1,1"),
                 {d / "deep.json", "nested"}, "JSON nested 100 deep");
  write(d / "big.json", R"({"dimension": 2, "components": [{"vertices": [[1e999, 0]], "simplices": [[0]]}]})");
  expect_refused(run_cli("signature -s " + (d / "big.json") + " -w " + (d / "big.json")),
                 {d / "big.json", "out of range"}, "1e999 in a chain file");
  expect_refused(run_cli("generate sphere -n 4194304 -m 4194304 -o " + (d / "s.json")), {"-n", "4194304"},
                 "n x m beyond the limit");
  EXPECT_FALSE(fs::exists(d / "s.json"));
}

// 2. Declared sizes are checked against the data that follows before anything is allocated.
TEST(Robustness, DeclaredSizesMustFitTheFile) {
  TempDir d("hsig_robust_declared");
  {
    // The fuzzer's find: 188 bytes whose tEXt chunk claims 1.9 GB (libpng allocated it before noticing the end).
    std::ifstream in(
        std::string(HSIG_SOURCE_DIR) + "/data/fuzz/png/regression-oom-51b4b655e6a2252d30fe35abbfca572345ff33e6",
        std::ios::binary);
    write(d / "chunk.png", std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
    expect_refused(run_cli("plan --map " + (d / "chunk.png") + " --start 0,0 --goal 1,1"),
                   {d / "chunk.png", "chunk 'tEXt'", "declares 1949171741 bytes"}, "PNG chunk longer than the file");
  }
  write(d / "short.pgm", "P5\n40000 40000\n255\n");  // 19 bytes claiming 1.6 GB of pixels
  expect_refused(run_cli("plan --map " + (d / "short.pgm") + " --start 0,0 --goal 1,1"), {d / "short.pgm", "bytes"},
                 "PGM header larger than the file");
  write(d / "short.map", "type octile\nheight 30000\nwidth 30000\nmap\n");
  expect_refused(run_cli("plan --map " + (d / "short.map") + " --start 0,0 --goal 1,1"), {d / "short.map", "bytes"},
                 "MovingAI header larger than the file");
  {
    // A PNG whose IHDR claims 10^6 x 10^6 pixels, with a few bytes of data.
    const unsigned char png[] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a, 0,    0,    0,    13,
                                 'I',  'H', 'D', 'R', 0x00, 0x0f, 0x42, 0x40, 0x00, 0x0f, 0x42, 0x40,
                                 8,    0,   0,   0,   0,    0x2d, 0x4a, 0x8c, 0x3b, 0,    0,    0,
                                 0,    'I', 'E', 'N', 'D',  0xae, 0x42, 0x60, 0x82};
    write(d / "huge.png", std::string(reinterpret_cast<const char*>(png), sizeof png));
    const CliRun r = run_cli("plan --map " + (d / "huge.png") + " --start 0,0 --goal 1,1");
    expect_refused(r, {d / "huge.png"}, "PNG claiming 10^12 pixels");
  }
  {
    std::string bcc(
        "BCC\x44"
        "C0\x03\x01",
        8);
    const std::uint64_t curves = 1, points = 83000000;
    bcc.append(reinterpret_cast<const char*>(&curves), 8);
    bcc.append(reinterpret_cast<const char*>(&points), 8);
    bcc.append(40, '\0');
    bcc.append(210, '\0');
    write(d / "claims.bcc", bcc);
    expect_refused(run_cli("signature -w " + (d / "claims.bcc")), {d / "claims.bcc", "83000000 points"},
                   "BCC header claiming 83 M points in 274 bytes");
  }
}

// 3. No read is unbounded: whitespace-free files, devices.
TEST(Robustness, ReadsAreBounded) {
  TempDir d("hsig_robust_unbounded");
  write(d / "x.pgm", std::string(3 << 20, 'x'));
  expect_refused(run_cli("plan --map " + (d / "x.pgm") + " --start 0,0 --goal 1,1"), {d / "x.pgm", "PGM"},
                 "a whitespace-free file as PGM");
  write(d / "x.map", std::string(3 << 20, 'x'));
  expect_refused(run_cli("plan --map " + (d / "x.map") + " --start 0,0 --goal 1,1"), {d / "x.map", "line 1"},
                 "a whitespace-free file as .map");
  // A ROS map whose image is /dev/zero (through a symlink with the right extension): refused, not read forever.
  fs::create_symlink("/dev/zero", d / "zero.pgm");
  write(d / "zero.yaml", "image: zero.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  expect_refused(run_cli("plan --map " + (d / "zero.yaml") + " --start 0,0 --goal 0.2,0.2"), {"zero.pgm", "PGM"},
                 "ROS image /dev/zero");
  expect_refused(run_cli("plan --map " + d.path.string() + "/.yaml --start 0,0 --goal 1,1"), {".yaml"},
                 "a map that does not exist");
  fs::create_directory(d / "dir.map");
  expect_refused(run_cli("plan --map " + (d / "dir.map") + " --start 0,0 --goal 1,1"),
                 {d / "dir.map", "is a directory"}, "a directory as the map");
}

// 4. Nesting that would overflow the stack of a recursive reader is refused first.
TEST(Robustness, DeepNestingIsRefusedBeforeParsing) {
  TempDir d("hsig_robust_nesting");
  std::string graphml = "<?xml version=\"1.0\"?><graphml><graph edgedefault=\"undirected\">";
  for (int i = 0; i < 50000; ++i) graphml += "<a>";
  write(d / "deep.graphml", graphml);
  expect_refused(run_cli("plan --map " + (d / "deep.graphml") + " --skeleton x.json --start 0,0 --goal 1,1"),
                 {d / "deep.graphml", "nested"}, "GraphML nested 50,000 deep");
  write(d / "deep.dot", "graph G { " + std::string(50000, '{') + std::string(50000, '}') + " }");
  expect_refused(run_cli("plan --map " + (d / "deep.dot") + " --skeleton x.json --start 0,0 --goal 1,1"),
                 {d / "deep.dot", "nested"}, "Graphviz nested 50,000 deep");
  write(d / "deep.yaml", "image: " + std::string(20000, '[') + "\n");
  expect_refused(run_cli("plan --map " + (d / "deep.yaml") + " --start 0,0 --goal 1,1"), {d / "deep.yaml", "nested"},
                 "YAML flow nested 20,000 deep");
}

// 5. Empty inputs.
TEST(Robustness, EmptyInputsAreRefused) {
  TempDir d("hsig_robust_empty");
  std::string bcc(
      "BCC\x44"
      "C0\x03\x01",
      8);
  bcc.append(56, '\0');  // zero curves, zero points
  write(d / "none.bcc", bcc);
  expect_refused(run_cli("signature -w " + (d / "none.bcc")), {d / "none.bcc", "no curves"}, "BCC with no curves");
  write(d / "empty.json", "");
  expect_refused(run_cli("signature -s " + (d / "empty.json") + " -w " + (d / "empty.json")), {d / "empty.json"},
                 "an empty chain file");
  write(d / "empty.graphml", "<?xml version=\"1.0\"?><graphml><graph edgedefault=\"undirected\"></graph></graphml>");
  expect_refused(run_cli("plan --map " + (d / "empty.graphml") + " --skeleton " + kSearch +
                         "roadmap_points.json --start 0,0 --goal 1,1"),
                 {d / "empty.graphml", "no vertices"}, "a roadmap without vertices");
}

// 6. Non-finite and out-of-range values, in options and in files.
TEST(Robustness, NonFiniteAndOutOfRangeValuesAreRefused) {
  TempDir d("hsig_robust_values");
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {"--weight nan", "--weight"},
           {"--weight inf", "--weight"},
           {"--weight 0.5", "--weight"},
           {"--max-cost-factor nan", "--max-cost-factor"},
           {"--max-cost -1", "--max-cost"},
           {"--max-seconds 0", "--max-seconds"},
           {"--target 1e300,0", "--target"},
           {"--target 1,2,3", "--target"},
           {"--block 5:1", "--block"},
           {"--start nan,nan", "--start"},
           {"--classes 0", "--classes"},
           {"--classes 1.5", "--classes"},
       }) {
    expect_refused(run_cli("plan " + args + " --json " + (d / "out.json")), {option}, args);
    EXPECT_FALSE(fs::exists(d / "out.json")) << args;
  }
  for (const char* tc : {"nan", "inf", "-1"})
    expect_refused(run_cli("plan --map " + kSearch + "xyt_crossing.time.json --skeleton " + kSearch +
                           "xyt_crossing_skeleton.json --start 5,1 --goal 5,7 --time-cost " + tc),
                   {"--time-cost"}, std::string("--time-cost ") + tc);
  expect_refused(run_cli("plan --map " + kSearch + "roadmap.graphml --skeleton " + kSearch +
                         "roadmap_points.json --start nan,nan --goal 12,6"),
                 {"--start"}, "roadmap start NaN (not silently vertex 0)");
  write(d / "nan.yaml", "image: img.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: .nan\n");
  write(d / "img.pgm", "P2\n2 2\n255\n255 255 255 255\n");
  expect_refused(run_cli("plan --map " + (d / "nan.yaml") + " --start 0.05,0.05 --goal 0.15,0.15"),
                 {d / "nan.yaml", "occupied_thresh"}, "YAML occupied_thresh .nan");
  write(d / "inf.graphml", R"(<?xml version="1.0"?><graphml><key id="x" for="node" attr.name="x" attr.type="double"/>
<key id="y" for="node" attr.name="y" attr.type="double"/><key id="w" for="edge" attr.name="weight" attr.type="double"/>
<graph edgedefault="undirected"><node id="a"><data key="x">0</data><data key="y">0</data></node>
<node id="b"><data key="x">1</data><data key="y">0</data></node>
<edge source="a" target="b"><data key="w">inf</data></edge></graph></graphml>)");
  expect_refused(run_cli("plan --map " + (d / "inf.graphml") + " --skeleton " + kSearch +
                         "roadmap_points.json --start '#0' --goal '#1'"),
                 {d / "inf.graphml", "weight"}, "roadmap weight=inf");
}

// 7. Work is bounded by default and every bound says it stopped the search.
TEST(Robustness, HugeRequestsStopAtTheMemoryBound) {
  TempDir d("hsig_robust_memory");
  const CliRun r = run_cli("plan -k 1000000 --max-memory 16 --json " + (d / "out.json"));
  ASSERT_EQ(r.status, 0) << r.err;  // classes were found before the bound
  std::ifstream in(d / "out.json");
  const json j = json::parse(in);
  EXPECT_EQ(j["stopped_by"], "max-memory");
  EXPECT_LE(j["memory_bytes"].get<std::size_t>(), (std::size_t{16} << 20) + (std::size_t{8} << 20));
  expect_refused(run_cli("plan -k 2000000"), {"--classes"}, "more classes than any bound allows");
}

// 8. Outputs are committed together, through symlinks, directly to devices, or to standard output.
TEST(Robustness, OutputsAreWrittenTogetherAndOnlyOnSuccess) {
  TempDir d("hsig_robust_outputs");
  // The JSON cannot be written (its folder does not exist): neither the SVG nor the polylines appear.
  const CliRun r = run_cli("plan -k 2 --svg " + (d / "p.svg") + " --polylines " + (d / "p.obj") + " --json " +
                           (d / "missing/p.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing/p.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "p.svg"));
  EXPECT_FALSE(fs::exists(d / "p.obj"));
  for (const auto& e : fs::directory_iterator(d.path)) ADD_FAILURE() << "left behind: " << e.path();
  // A symlink is written through: the link stays, its target gets the content.
  write(d / "target.json", "old");
  fs::create_symlink("target.json", d / "link.json");
  ASSERT_EQ(run_cli("plan -k 1 --json " + (d / "link.json")).status, 0);
  EXPECT_TRUE(fs::is_symlink(d / "link.json"));
  std::ifstream t(d / "target.json");
  EXPECT_EQ(json::parse(t)["classes"].size(), 1u);
  // A device is written directly (as root, a rename would have replaced /dev/null).
  ASSERT_EQ(run_cli("plan -k 1 --json /dev/null").status, 0);
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  // "-" is standard output.
  const CliRun out = run_cli("generate circle -n 8 -o -");
  ASSERT_EQ(out.status, 0) << out.err;
  EXPECT_EQ(json::parse(out.out)["dimension"], 3);
  // The same file for two outputs is refused before any work.
  expect_refused(run_cli("plan --svg " + (d / "same.ply") + " --polylines " + (d / "same.ply")), {"same.ply"},
                 "two outputs, one file");
  // A directory as an output is refused before any work.
  expect_refused(run_cli("plan --json " + d.path.string()), {"is a directory"}, "a directory as the JSON output");
}

// 9. Messages name the file and the place, or the option.
TEST(Robustness, MessagesNameTheFileOrOption) {
  TempDir d("hsig_robust_messages");
  write(d / "s.json", R"({"dimension": 2, "components": [{"vertices": [[0, 0]], "simplices": [[0]]}]})");
  write(d / "w.json", R"({"dimension": 2, "components": [{"vertices": [[0, 0], [1, 0], [0, 1]],
                           "simplices": [[0, 1], [1, 2], [2, 0]]}]})");
  const CliRun meet = run_cli("signature -s " + (d / "s.json") + " -w " + (d / "w.json"));
  EXPECT_EQ(meet.status, 2);
  EXPECT_NE(meet.err.find("degenerate geometry"), std::string::npos) << meet.err;
  EXPECT_NE(meet.err.find(d / "s.json"), std::string::npos) << "W meets S without the file: " << meet.err;
  EXPECT_NE(meet.err.find(d / "w.json"), std::string::npos) << meet.err;
  write(d / "type.json", R"({"dimension": "three", "components": []})");
  expect_refused(run_cli("signature -s " + (d / "type.json") + " -w " + (d / "type.json")),
                 {d / "type.json", "\"dimension\""}, "a string where an integer is expected");
  expect_refused(run_cli("plan --map " + kSearch + "ring_pillar_16.json --skeleton " + kSearch +
                         "ring_pillar_skeleton.json --start 1,8,8 --goal 15,8,8"),
                 {"--start", "ring_pillar_16.json"}, "a grid start inside an obstacle names the map");
  expect_refused(run_cli("plan --map " + kSearch + "roadmap.graphml --skeleton " + kSearch +
                         "roadmap_points.json --start '#x' --goal '#1'"),
                 {"--start"}, "a roadmap vertex that is not a number");
  // A map whose path is not UTF-8 plans, and the JSON is still valid.
  const std::string odd = d / "m\xff.map";
  write(odd, "type octile\nheight 3\nwidth 5\nmap\n.....\n.....\n.....\n");
  const CliRun u = run_cli("plan --map '" + odd + "' --start 0,0 --goal 4,2");
  ASSERT_EQ(u.status, 0) << u.err;
  EXPECT_NO_THROW(json::parse(u.out));
}

// Every option either works for a map kind or is refused naming the option and the kind: never ignored.
TEST(Robustness, EveryOptionWorksOrIsRefusedOnEveryMapKind) {
  TempDir d("hsig_robust_matrix");
  struct Kind {
    std::string name, base;
  };
  const std::vector<Kind> kinds = {
      {"2-D map", "plan"},
      {"grid JSON", "plan --map " + kSearch + "ring_pillar_16.json --skeleton " + kSearch +
                        "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8"},
      {"space-time grid", "plan --map " + kSearch + "xyt_crossing.time.json --skeleton " + kSearch +
                              "xyt_crossing_skeleton.json --start 5,1 --goal 5,7"},
      {"roadmap", "plan --map " + kSearch + "roadmap.graphml --skeleton " + kSearch +
                      "roadmap_points.json --start 0,6 --goal 12,6"},
  };
  // Which options each kind takes (true) or refuses (false).
  struct Option {
    std::string args;
    std::vector<bool> applies;  // per kind, in the order above
    std::string field;          // a field of the JSON that shows the option took effect ("" = none to check)
  };
  const std::vector<Option> options = {
      {"--connectivity 4", {true, false, false, false}, "connectivity"},
      {"--connectivity 6", {false, true, false, false}, "connectivity"},
      {"--threads 2", {false, true, true, true}, ""},
      {"--signatures phi", {false, true, true, true}, "signatures"},
      {"--time-cost 0.5", {false, false, true, false}, "time_cost"},
      {"--max-skeleton-cells 100000000", {false, true, true, false}, ""},
      {"--min-obstacle-cells 3", {true, false, false, false}, ""},
      {"--heuristic octile", {true, true, true, true}, "heuristic"},
      {"--phi", {true, true, true, true}, "phi"},
      {"--weight 1.5", {true, true, true, true}, ""},
      {"--max-expansions 5", {true, true, true, true}, "stopped_by"},
      {"--svg " + (d / "p.svg"), {true, true, true, true}, ""},
      {"--inflate 0.5", {true, true, false, false}, "inflate"},
      {"--unknown free", {false, false, false, false}, ""},
      {"--scene " + (d / "p.ply"), {false, true, true, false}, ""},
      {"--polylines " + (d / "p.ply"), {true, true, true, true}, ""},
  };
  for (std::size_t k = 0; k < kinds.size(); ++k)
    for (const auto& o : options) {
      const std::string what = kinds[k].name + " with " + o.args;
      const CliRun r = run_cli(kinds[k].base + " -k 2 " + o.args);
      if (!o.applies[k]) {
        expect_refused(r, {o.args.substr(0, o.args.find(' ')), kinds[k].name}, what);
        continue;
      }
      ASSERT_LE(r.status, 1) << what << "\n" << r.err;
      const json j = json::parse(r.out);
      if (o.field == "phi") {
        ASSERT_FALSE(j["classes"].empty()) << what;
        EXPECT_TRUE(j["classes"][0].contains("phi")) << what;
      } else if (o.field == "inflate") {
        EXPECT_DOUBLE_EQ(j["inflate"]["radius_cells"].get<double>(), 0.5) << what;
      } else if (o.field == "stopped_by") {
        EXPECT_EQ(j["stopped_by"], "max-expansions") << what;
      } else if (!o.field.empty()) {
        EXPECT_TRUE(j.contains(o.field)) << what;
        const std::string value = o.args.substr(o.args.find(' ') + 1);
        if (j[o.field].is_string()) {
          EXPECT_TRUE(j[o.field] == value || (value == "octile" && j[o.field] == "euclidean"))
              << what << ": " << j[o.field];
        } else {
          EXPECT_DOUBLE_EQ(j[o.field].get<double>(), std::stod(value)) << what;
        }
      }
      fs::remove(d / "p.svg");
      fs::remove(d / "p.ply");
    }
  // --target and --block on every kind (they were ignored off 2-D maps): the classes found are the ones asked for.
  for (const auto& kind : kinds) {
    const CliRun all = run_cli(kind.base + " -k 2");
    ASSERT_EQ(all.status, 0) << kind.name << all.err;
    const json ja = json::parse(all.out);
    ASSERT_EQ(ja["classes"].size(), 2u) << kind.name;
    const std::string second =
        ja["classes"][1]["signature"].dump().substr(1, ja["classes"][1]["signature"].dump().size() - 2);
    const json jt = json::parse(run_cli(kind.base + " -k 2 --target=" + second).out);
    ASSERT_EQ(jt["classes"].size(), 1u) << kind.name;
    EXPECT_EQ(jt["classes"][0]["signature"], ja["classes"][1]["signature"]) << kind.name;
    const json jb = json::parse(run_cli(kind.base + " -k 1 --block=" + second).out);
    ASSERT_EQ(jb["classes"].size(), 1u) << kind.name;
    EXPECT_NE(jb["classes"][0]["signature"], ja["classes"][1]["signature"]) << kind.name;
  }
}

// Silent wrong answers found by using the tool.
TEST(Robustness, ObjWithSeveralLoopsIsSeveralComponents) {
  TempDir d("hsig_robust_obj");
  hsig::io::write_chain_any(d / "hopf.obj", hsig::kernel::hopf_link(32));
  const CliRun r = run_cli("signature -w " + (d / "hopf.obj"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["loops"], 2);
  EXPECT_EQ(std::abs(j["integer"][0][1].get<int>()), 1);
  EXPECT_EQ(j["nonzero"].size(), 1u);
  ASSERT_EQ(j["rows"].size(), 2u);
  // One segment per `l` line, two objects: still two loops, named by their objects.
  write(d / "segments.obj",
        "o first\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nl 1 2\nl 2 3\nl 3 4\nl 4 1\n"
        "o second\nv 0 0 0\nv 2 0 0\nv 1 0 1\nv 1 0 -1\nl 5 7\nl 7 6\nl 6 8\nl 8 5\n");
  const json s = json::parse(run_cli("signature -w " + (d / "segments.obj")).out);
  EXPECT_EQ(s["rows"], json::parse(R"(["first", "second"])"));
  EXPECT_EQ(std::abs(s["integer"][0][1].get<int>()), 1);
}

TEST(Robustness, EveryFileHsigWritesItReadsBack) {
  TempDir d("hsig_robust_roundtrip");
  for (const char* ext : {".json", ".obj", ".ply"}) {
    const std::string f = d / (std::string("knot") + ext);
    ASSERT_EQ(run_cli("generate torus-knot -n 90 -o " + f).status, 0) << ext;
    const hsig::kernel::Chain c = hsig::io::read_chain_any(f);
    const hsig::kernel::Chain ref = {3, {hsig::kernel::torus_knot(2, 3, 90)}};
    ASSERT_EQ(c.components.size(), 1u) << ext;
    EXPECT_EQ(c.components[0].simplex_count(), 90u) << ext;
    EXPECT_LT((c.components[0].vertices - ref.components[0].vertices).cwiseAbs().maxCoeff(), 1e-12) << ext;
  }
  // The plan command's polylines read back as one open polyline per class.
  ASSERT_EQ(run_cli("plan -k 3 --polylines " + (d / "paths.ply") + " --json " + (d / "p.json")).status, 0);
  EXPECT_EQ(hsig::io::read_chain_any(d / "paths.ply").components.size(), 3u);
  expect_refused(run_cli("generate circle -o " + (d / "c.txt")), {"c.txt", "format"}, "an unknown output format");
}

TEST(Robustness, FlatSimplicesAreCountedNotRejected) {
  // A closed sphere plus flat triangles (collinear vertices; and two vertices 1e-17 apart, as the pole triangles of
  // a latitude-longitude sphere whose pole copies differ by rounding), each with its reverse so the chain stays a
  // cycle: accepted, counted, and the Gauss integral around an inner point is still exactly 1.
  TempDir d("hsig_robust_flat");
  hsig::kernel::Component s = hsig::kernel::sphere_surface(3, 1.0, Eigen::Vector3d::Zero(), {0, 1, 2}, 8, 12, false);
  const int a = s.add_vertex(Eigen::Vector3d(3, 0, 0)), b = s.add_vertex(Eigen::Vector3d(4, 0, 0)),
            c = s.add_vertex(Eigen::Vector3d(5, 0, 0)), e = s.add_vertex(Eigen::Vector3d(3, 1e-17, 0));
  s.add_simplex({a, b, c});
  s.add_simplex({a, c, b});
  s.add_simplex({a, b, e});
  s.add_simplex({a, e, b});
  ASSERT_TRUE(hsig::kernel::is_closed(s));
  hsig::io::write_chain_any(d / "w.json", hsig::kernel::Chain{3, {s}});
  hsig::io::write_chain_any(d / "p.json",
                            hsig::kernel::Chain{3, {hsig::kernel::point_cycle(Eigen::Vector3d(0.1, 0.2, 0.3))}});
  for (const char* method : {"exact", "closed-form", "quadrature"}) {
    const CliRun r = run_cli("signature -s " + (d / "p.json") + " -w " + (d / "w.json") + " -m " + method);
    ASSERT_EQ(r.status, 0) << method << ": " << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["integer"][0][0], 1) << method;
    EXPECT_EQ(j["degenerate_simplices"], 4) << method;
  }
}
