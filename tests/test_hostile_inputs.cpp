// Inputs that once crashed the command, hung it or ran it out of memory, each now refused at once with a message
// that names the file (or option) and the reason: generator sizes past what a chain file can hold, read errors that
// repeat (/proc/self/mem), coincident loops for Barnes-Hut, a --target that every --block forbids, and a search
// for a class it cannot reach, which ends on its memory bound.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.hpp"
#include "hsig/io/chain_json.hpp"
#include "hsig/kernel/certified_linking.hpp"
#include "hsig/kernel/errors.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/tasks/limits.hpp"
#include "hsig/tasks/skeleton.hpp"

namespace fs = std::filesystem;
using hsig::test::run_cli;
using nlohmann::json;

namespace {

// A BCC file of Catmull-Rom curves (closed ones stored with a negative point count), as the format lays it out.
std::string bcc_file(const std::vector<std::pair<bool, std::vector<std::array<float, 3>>>>& curves) {
  std::string bcc("BCC\x44" "C0\x03\x01", 8);
  std::uint64_t points = 0;
  for (const auto& c : curves) points += c.second.size();
  const std::uint64_t count = curves.size();
  bcc.append(reinterpret_cast<const char*>(&count), 8);
  bcc.append(reinterpret_cast<const char*>(&points), 8);
  bcc.append(40, '\0');
  for (const auto& [closed, pts] : curves) {
    const auto n = static_cast<std::int32_t>(closed ? -static_cast<long>(pts.size()) : static_cast<long>(pts.size()));
    bcc.append(reinterpret_cast<const char*>(&n), 4);
    for (const auto& p : pts) bcc.append(reinterpret_cast<const char*>(p.data()), 12);
  }
  return bcc;
}

void expect_refused(const hsig::test::CliRun& r, const std::vector<std::string>& words, const std::string& what) {
  EXPECT_EQ(r.status, 2) << what << ": " << r.err;
  for (const auto& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << what << ": '" << w << "' in " << r.err;
  EXPECT_EQ(r.err.find("terminate"), std::string::npos) << what << ": " << r.err;
}

}  // namespace

// A 4096 x 4096 torus is 33 M triangles: its JSON would be about 1.8 GB.  Refused by size, naming the option, and
// no file is left.
TEST(HostileInputs, GeneratorSizesBeyondAChainFileAreRefused) {
  const hsig::test::TempDir scratch("hsig_hostile_generate");
  const fs::path& d = scratch.path;
  for (const std::string kind : {"torus", "sphere", "paper5d-torus", "paper5d-sphere"}) {
    expect_refused(run_cli("generate " + kind + " -n 4096 -m 4096 -o " + (d / "o.json").string()), {"-n", "MiB"},
                   kind);
    EXPECT_FALSE(fs::exists(d / "o.json")) << kind;
  }
}

// The chain JSON written without a DOM is the DOM's text, character for character: names that need escaping,
// coefficients, negative zero, integral, tiny and huge coordinates.
TEST(HostileInputs, StreamedChainJsonIsTheDomsText) {
  hsig::kernel::Chain c{3, {hsig::kernel::hopf_link(16).components[0]}};
  c.components[0].name = "quote \" backslash \\ tab \t unicode \xc3\xa9";
  c.components.push_back(hsig::kernel::negated(hsig::kernel::hopf_link(8).components[1]));
  c.components[1].vertices(0, 0) = -0.0;
  c.components[1].vertices(1, 0) = 1e-300;
  c.components[1].vertices(2, 0) = 1.7976931348623157e308;
  c.components[1].vertices(0, 1) = 3.0;
  c.components[1].vertices(1, 1) = 0.1;
  EXPECT_EQ(hsig::io::chain_json_text(c), hsig::io::chain_to_json(c).dump());
  const hsig::kernel::Chain sphere{5, {hsig::kernel::paper5d_sphere(1.0)}};
  EXPECT_EQ(hsig::io::chain_json_text(sphere), hsig::io::chain_to_json(sphere).dump());
}

// /proc/self/mem stats as a regular file and fails every read with EIO: each reader stops at the first error and
// names the file, instead of retrying forever.
TEST(HostileInputs, AReadErrorEndsTheReadNamingTheFile) {
  const hsig::test::TempDir scratch("hsig_hostile_eio");
  const fs::path& d = scratch.path;
  for (const std::string ext : {"map", "scen", "obj", "ply", "json", "txt", "yaml", "graphml", "dot", "bcc"})
    fs::create_symlink("/proc/self/mem", d / ("mem." + ext));
  const std::string m = (d / "mem.").string(), arena = std::string(HSIG_SHARED_DATA) + "/movingai/arena.map",
                    hopf = std::string(HSIG_SOURCE_DIR) + "/data/formats/hopf.obj";
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"plan --map " + m + "map --start 1,1 --goal 2,2", "mem.map"},
      {"plan --map " + arena + " --scen " + m + "scen", "mem.scen"},
      {"signature --cycle " + m + "obj", "mem.obj"},
      {"signature --cycle " + m + "ply", "mem.ply"},
      {"signature --cycle " + m + "json", "mem.json"},
      {"signature --cycle " + hopf + " --compare-with " + m + "txt", "mem.txt"},
      {"plan --map " + m + "yaml --start 1,1 --goal 2,2", "mem.yaml"},
      {"plan --map " + m + "graphml --start 1,1 --goal 2,2 --skeleton x.json", "mem.graphml"},
      {"plan --map " + m + "dot --start 1,1 --goal 2,2 --skeleton x.json", "mem.dot"},
      {"signature --cycle " + m + "bcc", "mem.bcc"}};
  for (const auto& [args, file] : runs) expect_refused(run_cli(args), {file, "read error"}, args);
}

// Two identical 24-segment loops: Barnes-Hut's near-field refinement once recursed 2^64 times; now every method
// refuses them at once, naming both loops and the file.
TEST(HostileInputs, CoincidentLoopsAreRefusedByEveryLinkingMethod) {
  const hsig::test::TempDir scratch("hsig_hostile_coincident");
  const fs::path& d = scratch.path;
  json v = json::array(), s = json::array();
  for (int i = 0; i < 24; ++i) {
    v.push_back({std::cos(2 * M_PI * i / 24), std::sin(2 * M_PI * i / 24), 0.0});
    s.push_back({i, (i + 1) % 24});
  }
  std::ofstream(d / "twice.json") << json{{"dimension", 3},
                                          {"components",
                                           {json{{"name", "first"}, {"vertices", v}, {"simplices", s}},
                                            json{{"name", "second"}, {"vertices", v}, {"simplices", s}}}}}
                                         .dump();
  for (const std::string method : {"barnes-hut", "closed-form", "exact"}) {
    const auto r = run_cli("signature --cycle " + (d / "twice.json").string() + " --method " + method);
    expect_refused(r, {"twice.json", "'first'", "'second'"}, method);
  }
}

// --target X --block X can return nothing: refused before any work, naming --block.
TEST(HostileInputs, ATargetThatEveryBlockForbidsIsRefused) {
  expect_refused(run_cli("plan -k 1 --target 0,0 --block 0,0"), {"--block", "--target"}, "target = block");
  expect_refused(run_cli("plan -k 2 --target '0,0;1,1' --block '1,1;0,0'"), {"--block"}, "targets all blocked");
  EXPECT_EQ(run_cli("plan -k 1 --target '0,0;1,1' --block 0,0 --json /dev/null").status, 0);
}

// A class the search cannot reach (it would wind 300 times around the ring) ends on the memory bound, exit 1, and
// the JSON says which bound stopped it.
TEST(HostileInputs, AnUnreachableTargetEndsOnTheMemoryBound) {
  const std::string s = std::string(HSIG_SOURCE_DIR) + "/data/search/";
  const auto r = run_cli("plan --map " + s + "ring_pillar_16.json --skeleton " + s +
                         "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8 --target 300,0 --max-memory 64");
  EXPECT_EQ(r.status, 1) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["stopped_by"], "max-memory");
  EXPECT_TRUE(j["classes"].empty());
  EXPECT_NE(r.err.find("max-memory"), std::string::npos) << r.err;
}

// All outputs of a command or none: a device that fails (/dev/full) leaves no file, an immutable target leaves the
// other files as they were, and an empty output name is refused by name.
TEST(HostileInputs, OutputsAreAllOrNothing) {
  const hsig::test::TempDir scratch("hsig_hostile_outputs");
  const fs::path& d = scratch.path;
  const std::string ok = (d / "ok.json").string(), pic = (d / "p.svg").string();
  expect_refused(run_cli("plan -k 1 --svg /dev/full --json " + ok), {"/dev/full"}, "svg to /dev/full");
  EXPECT_FALSE(fs::exists(ok));
  expect_refused(run_cli("plan -k 1 --json /dev/full --svg " + pic), {"/dev/full"}, "json to /dev/full");
  EXPECT_FALSE(fs::exists(pic));
  const std::string arena = std::string(HSIG_SHARED_DATA) + "/movingai/arena.map";
  expect_refused(run_cli("plan --map " + arena + " --scen " + arena + ".scen --scenarios ::50 --csv /dev/full --plot " +
                         pic + " --json /dev/null"),
                 {"/dev/full"}, "csv to /dev/full");
  EXPECT_FALSE(fs::exists(pic));
  // An immutable target (where the file system has the flag): the other output keeps its old contents.
  std::ofstream(ok) << "old";
  std::ofstream(pic) << "old";
  if (std::system(("chattr +i " + pic + " 2>/dev/null").c_str()) == 0) {
    expect_refused(run_cli("plan -k 1 --json " + ok + " --svg " + pic), {"p.svg"}, "immutable svg");
    EXPECT_EQ(hsig::test::slurp(ok), "old");
    EXPECT_EQ(std::system(("chattr -i " + pic).c_str()), 0);
  }
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".hsig-"), std::string::npos) << "a temporary file is left: " << e.path();
  for (const std::string args : {"plan -k 1 --svg ''", "plan -k 1 --polylines ''", "plan -k 1 --scene ''",
                                 "plan -k 1 --json ''", "signature --cycle x.obj --certificate ''",
                                 "skeleton x.off --json ''", "skeleton x.off --ply ''", "generate circle -o ''"})
    expect_refused(run_cli(args), {"names no file"}, args);
}

// Inputs once read silently wrong (exit 0, a wrong answer), each now refused naming the file and the element.
TEST(HostileInputs, MisreadingsAreRefusedNamingTheElement) {
  const hsig::test::TempDir scratch("hsig_hostile_misread");
  const fs::path& d = scratch.path;
  const std::string data = std::string(HSIG_SOURCE_DIR) + "/data/", points = data + "search/roadmap_points.json";
  const std::string search = " --skeleton " + points + " --start 0,6 --goal 12,6 -k 1";
  // Graphviz numerals with exponents outside quotes (Boost's reader stopped at the 'e': 2.5e1 read as 2.5).
  const std::string dot = hsig::test::slurp(data + "formats/roadmap.dot");
  for (const std::string value : {"2.5e1", "1e999", "-1.797e308"}) {
    std::string t = dot;
    t.replace(t.find("x=-0.157221"), 11, "x=" + value);
    std::ofstream(d / "e.dot") << t;
    expect_refused(run_cli("plan --map " + (d / "e.dot").string() + search), {"e.dot", "line 2", value}, value);
    t = dot;
    t.replace(t.find("x=-0.157221"), 11, "x=\"" + value + "\"");
    std::ofstream(d / "q.dot") << t;
    // Quoted, the value is read whole: 1e999 does not fit a double and is refused, the others are numbers.
    const auto quoted = run_cli("plan --map " + (d / "q.dot").string() + search);
    EXPECT_EQ(quoted.err.find("numeral"), std::string::npos) << value << ": " << quoted.err;
    if (value == "1e999") expect_refused(quoted, {"q.dot"}, "quoted 1e999");
  }
  EXPECT_EQ(run_cli("plan --map " + data + "formats/roadmap.dot" + search + " --json /dev/null").status, 0);
  // A quoted coordinate of -1.797e308 is a number, but an edge from it has no finite length: refused by the reader.
  {
    std::string t = dot;
    t.replace(t.find("x=-0.157221"), 11, "x=\"-1.797e308\"");
    std::ofstream(d / "far.dot") << t;
    expect_refused(run_cli("plan --map " + (d / "far.dot").string() + search), {"far.dot", "edge", "finite"},
                   "an edge of infinite length");
  }
  // GraphML: a node id given twice, and an edge given twice.
  const std::string graphml = hsig::test::slurp(data + "search/roadmap.graphml");
  std::string dup = graphml;
  dup.replace(dup.find("<node id=\"n2\""), 13, "<node id=\"n1\"");
  std::ofstream(d / "dup.graphml") << dup;
  expect_refused(run_cli("plan --map " + (d / "dup.graphml").string() + search), {"dup.graphml", "'n1'", "twice"},
                 "a repeated node id");
  const std::size_t e0 = graphml.find("<edge"), e1 = graphml.find('>', e0) + 1;  // <edge .../>
  std::string twice = graphml;
  twice.insert(e1, graphml.substr(e0, e1 - e0));
  std::ofstream(d / "twice.graphml") << twice;
  expect_refused(run_cli("plan --map " + (d / "twice.graphml").string() + search), {"twice.graphml", "parallel"},
                 "a repeated edge");
  // An edge naming a node the file does not define (Boost's reader created one without coordinates).
  std::string dangling = graphml;
  dangling.insert(e1, "<edge id=\"dangling\" source=\"n0\" target=\"nowhere\"/>");
  std::ofstream(d / "dangling.graphml") << dangling;
  expect_refused(run_cli("plan --map " + (d / "dangling.graphml").string() + search),
                 {"dangling.graphml", "'nowhere'", "does not define"}, "an edge to an undefined node");
  // A standing obstacle outside a time grid's space.
  std::ofstream(d / "out.time.json") << R"({"space": [6, 6], "steps": 5, "static": [[2, 2], [6, 1]]})";
  expect_refused(run_cli("plan --map " + (d / "out.time.json").string() + " --start 0,0 --goal 5,5"),
                 {"out.time.json", "static[1]", "outside"}, "a static cell outside the space");
  // A scenario selection that selects nothing.
  const std::string arena = std::string(HSIG_SHARED_DATA) + "/movingai/arena.map";
  expect_refused(run_cli("plan --map " + arena + " --scen " + arena + ".scen --scenarios 5:1"), {"--scenarios"},
                 "FROM above TO");
  expect_refused(run_cli("plan --map " + arena + " --scen " + arena + ".scen --scenarios 100000:"),
                 {"--scenarios", "arena.map.scen"}, "FROM past the file");
}

// A truncated OctoMap .ot file (OctoMap's reader returned the nodes it had) is refused at every length past its
// header, as a truncated .bt is.
TEST(HostileInputs, TruncatedOtFilesAreRefused) {
  const hsig::test::TempDir scratch("hsig_hostile_ot");
  const fs::path& d = scratch.path;
  ASSERT_EQ(std::system((std::string(HSIG_MAKE_OCTOMAP) + " " + (d / "r.ot").string()).c_str()), 0);
  const std::string full = hsig::test::slurp(d / "r.ot");
  const std::size_t header = full.find("\ndata\n") + 6;
  ASSERT_LT(header, full.size());
  std::size_t refused = 0, tried = 0;
  for (std::size_t n = header + 1; n < full.size(); n += std::max<std::size_t>(1, (full.size() - header) / 40)) {
    std::ofstream(d / "cut.ot", std::ios::binary) << full.substr(0, n);
    const auto r = run_cli("plan --map " + (d / "cut.ot").string() + " --start 0.25,1.6,0.25 --goal 3.0,1.6,0.8");
    ++tried;
    refused += r.status == 2 && r.err.find("cut.ot") != std::string::npos;
  }
  std::ofstream(d / "cut.ot", std::ios::binary) << full.substr(0, full.size() - 1);
  const auto one_short = run_cli("plan --map " + (d / "cut.ot").string() + " --start 0.25,1.6,0.25 --goal 3.0,1.6,0.8");
  expect_refused(one_short, {"cut.ot", "truncated"}, "one byte short");
  EXPECT_EQ(refused, tried);
  EXPECT_GE(tried, 20u);
}

// Two coincident spline curves in a BCC file (closed Catmull-Rom, 8 control points each; the second started at another
// point): the certified refinement once doubled their sub-spans until the memory ran out.  Refused at once, naming
// the file and both curves.
TEST(HostileInputs, CoincidentBccCurvesAreRefusedAtOnce) {
  const hsig::test::TempDir scratch("hsig_hostile_bcc");
  const fs::path& d = scratch.path;
  std::vector<std::pair<bool, std::vector<std::array<float, 3>>>> curves(2);
  for (int c = 0; c < 2; ++c) {
    curves[c].first = true;
    for (int i = 0; i < 8; ++i) {
      const double t = 2 * M_PI * ((i + 3 * c) % 8) / 8;
      curves[c].second.push_back({static_cast<float>(std::cos(t)), static_cast<float>(std::sin(t)), 0.0f});
    }
  }
  std::ofstream(d / "twice.bcc", std::ios::binary) << bcc_file(curves);
  const auto r = run_cli("signature --cycle " + (d / "twice.bcc").string());
  expect_refused(r, {"twice.bcc", "curves 0 and 1", "coincide"}, "coincident BCC curves");
}

// Two curves that run along each other 1e-9 apart over their whole length: the refinement would need about 2^30
// sub-spans to separate them.  Its memory bound ends it, naming the source and the two curves.
TEST(HostileInputs, CurvesRunningAlongEachOtherEndOnTheRefinementsMemoryBound) {
  hsig::kernel::CurveSet set;
  set.kind = hsig::kernel::SplineKind::CatmullRom;
  for (int c = 0; c < 2; ++c) {
    hsig::kernel::SplineCurve curve;
    curve.closed = true;
    curve.control.resize(3, 8);
    for (int i = 0; i < 8; ++i) {
      const double t = 2 * M_PI * i / 8;
      curve.control.col(i) << std::cos(t) * (1 + 1e-9 * c), std::sin(t) * (1 + 1e-9 * c), 0.0;
    }
    set.curves.push_back(curve);
  }
  hsig::kernel::CertifyOptions o;
  o.max_memory_bytes = std::size_t{16} << 20;
  try {
    hsig::kernel::certified_linking(set, "parallel.bcc", o);
    ADD_FAILURE() << "no bound met";
  } catch (const hsig::kernel::LimitExceeded& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("parallel.bcc"), std::string::npos) << m;
    EXPECT_NE(m.find("16 MiB"), std::string::npos) << m;
    EXPECT_NE(m.find("curves 0 and 1"), std::string::npos) << m;
  }
}

// Messages in hsig's words, naming the file and the place: a BCC curve that is not closed, a ROS map whose image
// path holds a NUL, a PNG that libpng cannot read (its reason, without libpng's function names), a workspace wider
// than a double (once blamed on --resolution, which was not given).
TEST(HostileInputs, MessagesNameTheFileAndTheReason) {
  const hsig::test::TempDir scratch("hsig_hostile_messages");
  const fs::path& d = scratch.path;
  std::vector<std::pair<bool, std::vector<std::array<float, 3>>>> curves(2);
  for (int c = 0; c < 2; ++c) {
    curves[c].first = c == 0;  // the second is open
    for (int i = 0; i < 8; ++i) {
      const double t = 2 * M_PI * i / 8;
      curves[c].second.push_back({static_cast<float>(std::cos(t) + 3 * c), static_cast<float>(std::sin(t)), 0.5f * c});
    }
  }
  std::ofstream(d / "open.bcc", std::ios::binary) << bcc_file(curves);
  expect_refused(run_cli("signature --cycle " + (d / "open.bcc").string()), {"open.bcc", "loop 1", "not closed"},
                 "an open BCC curve");
  std::string yaml = "image: \"test\\0map.png\"\nresolution: 0.05\norigin: [0, 0, 0]\n";
  std::ofstream(d / "nul.yaml") << yaml;
  expect_refused(run_cli("plan --map " + (d / "nul.yaml").string() + " --start 0,0 --goal 1,1"), {"nul.yaml", "NUL"},
                 "a NUL in the image path");
  std::ofstream(d / "bad.png", std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8) << std::string(64, 'x');
  const auto png = run_cli("plan --map " + (d / "bad.png").string() + " --start 0,0 --goal 1,1");
  expect_refused(png, {"bad.png", "PNG"}, "a broken PNG");
  EXPECT_EQ(png.err.find("png_image_"), std::string::npos) << png.err;
  const std::string torus = std::string(HSIG_SOURCE_DIR) + "/data/formats/torus.obj";
  const auto wide = run_cli("plan --obstacles " + torus + " --workspace -1e308,-1,-1,1e308,1,1 --start 0,0,0 --goal 1,1,1");
  expect_refused(wide, {"--workspace"}, "a workspace wider than a double");
  EXPECT_EQ(wide.err.find("--resolution"), std::string::npos) << wide.err;
}

// Memory in proportion to the input: /dev/zero given as a JSON map is refused at its first block (it once read the
// whole 1 GiB input limit first), and a grid whose cubical complex would not fit half of this process's memory is
// refused before anything that size is allocated, naming --max-skeleton-cells.
TEST(HostileInputs, RequestsTooLargeForTheMachineAreRefusedBeforeTheyAllocate) {
  const hsig::test::TempDir scratch("hsig_hostile_memory");
  const fs::path& d = scratch.path;
  fs::create_symlink("/dev/zero", d / "zero.json");
  expect_refused(run_cli("plan --map " + (d / "zero.json").string() + " --start 0,0 --goal 1,1"),
                 {"zero.json", "not JSON"}, "/dev/zero as a map");
  // The default bound follows this machine: a 6-D grid whose subdivision has at least twice as many cells.
  const std::size_t bound = hsig::tasks::default_skeleton_cells();
  EXPECT_LE(bound, hsig::tasks::kDefaultMaxSkeletonCells);
  EXPECT_LE(bound, 2 * hsig::tasks::default_memory_bound() / 48 + 1);
  int n = 2;
  while (std::pow(2.0 * n + 1, 6) < 2.0 * static_cast<double>(bound)) ++n;
  const long long cells = static_cast<long long>(std::pow(n, 6));
  std::ofstream(d / "big6.json") << "{\"shape\": [" << n << "," << n << "," << n << "," << n << "," << n << "," << n
                                 << "], \"runs\": [" << cells / 2 << ", 1, " << cells - cells / 2 - 1 << "]}";
  for (const std::string& args : {"skeleton " + (d / "big6.json").string(),
                                 "plan --map " + (d / "big6.json").string() + " --start 0,0,0,0,0,0 --goal 1,1,1,1,1,1"})
    expect_refused(run_cli(args), {"big6.json", "--max-skeleton-cells"}, args);
}

// Meshes pass through assimp's 32-bit floats: a torus scaled by 1e150 (beyond them), by 1e-150 (below them) or moved
// by 1e15 (its 7 digits spent on the offset) is refused saying so, not as "non-finite" or "no triangles".
TEST(HostileInputs, MeshesBeyondAssimpsFloatsSaySo) {
  const hsig::test::TempDir scratch("hsig_hostile_floats");
  const fs::path& d = scratch.path;
  std::istringstream in(hsig::test::slurp(std::string(HSIG_SOURCE_DIR) + "/data/formats/torus.off"));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const int nv = std::stoi(lines[1]);
  auto write = [&](const std::string& name, double scale, double offset) {
    std::ofstream out(d / name);
    out.precision(17);
    out << lines[0] << "\n" << lines[1] << "\n";
    for (int v = 0; v < nv; ++v) {
      std::istringstream p(lines[2 + v]);
      double x, y, z;
      p >> x >> y >> z;
      out << x * scale + offset << " " << y * scale + offset << " " << z * scale + offset << "\n";
    }
    for (std::size_t i = 2 + nv; i < lines.size(); ++i) out << lines[i] << "\n";
  };
  write("big.off", 1e150, 0);
  write("tiny.off", 1e-150, 0);
  write("far.off", 1, 1e15);
  expect_refused(run_cli("skeleton " + (d / "big.off").string()), {"big.off", "32-bit floats", "3.4e38"}, "1e150");
  for (const std::string name : {"tiny.off", "far.off"})
    expect_refused(run_cli("skeleton " + (d / name).string()), {name, "32-bit floats"}, name);
}

// A mesh is read once, by the command, and handed to assimp as bytes: a valid OFF through a FIFO (as a process
// substitution gives it) reads like the file, and a side file that is not a regular file (an OBJ's mtllib, a glTF
// buffer that is a FIFO nobody writes) is refused at once, naming it, instead of blocking the import.
TEST(HostileInputs, MeshesThroughFifosAreReadOnceAndSideFilesMustBeRegular) {
  const hsig::test::TempDir scratch("hsig_hostile_fifo");
  const std::string formats = std::string(HSIG_SOURCE_DIR) + "/data/formats/";
  const auto direct = run_cli("skeleton " + formats + "torus.off --json " + scratch / "direct.json");
  ASSERT_EQ(direct.status, 0) << direct.err;
  ASSERT_EQ(::mkfifo((scratch / "torus.off").c_str(), 0600), 0);
  std::thread writer([&] {
    std::ofstream(scratch / "torus.off", std::ios::binary) << hsig::test::slurp(formats + "torus.off");
  });
  const auto piped = run_cli("skeleton " + scratch / "torus.off" + " --json " + scratch / "piped.json");
  writer.join();
  EXPECT_EQ(piped.status, 0) << piped.err;
  const json a = json::parse(hsig::test::slurp(scratch / "direct.json"));
  const json b = json::parse(hsig::test::slurp(scratch / "piped.json"));
  EXPECT_EQ(a["components"].size(), b["components"].size());
  EXPECT_EQ(a, b) << "the skeleton of the FIFO's bytes is the file's";

  ASSERT_EQ(::mkfifo((scratch / "side.mtl").c_str(), 0600), 0);
  std::ofstream(scratch / "m.obj") << "mtllib side.mtl\n" << hsig::test::slurp(formats + "torus.obj");
  expect_refused(run_cli("skeleton " + scratch / "m.obj"), {"m.obj", "side.mtl", "not a regular file"}, "mtllib");
  ASSERT_EQ(::mkfifo((scratch / "buf.bin").c_str(), 0600), 0);
  std::string gltf = hsig::test::slurp(formats + "torus.gltf");
  const auto uri = gltf.find("\"data:application/octet-stream;base64,");
  ASSERT_NE(uri, std::string::npos);
  gltf.replace(uri, gltf.find('"', uri + 1) + 1 - uri, "\"buf.bin\"");
  std::ofstream(scratch / "side.gltf") << gltf;
  expect_refused(run_cli("skeleton " + scratch / "side.gltf"), {"side.gltf", "buf.bin", "not a regular file"},
                 "glTF buffer");
}

// Memory checked before it is allocated, on 2-D maps: a search whose per-cell tables alone (4 bytes a cell, 12 with
// the exact heuristic) would not fit --max-memory is refused naming the map and the bound, and the skeleton's cubical
// check is bounded by --max-skeleton-cells before the map's obstacles are labelled.  The same map within the bounds
// plans and reduces.
TEST(HostileInputs, TwoDimensionalMapsCheckTheirPerCellMemoryFirst) {
  const hsig::test::TempDir scratch("hsig_hostile_percell");
  const int n = 600;  // 360,000 cells: 1.4 MB of chain heads, 4.3 MB with the exact heuristic
  std::string pgm = "P5\n" + std::to_string(n) + " " + std::to_string(n) + "\n255\n";
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) pgm += (std::abs(x - 300) < 20 && std::abs(y - 300) < 20) ? '\0' : '\xff';
  std::ofstream(scratch / "big.pgm", std::ios::binary) << pgm;
  const std::string plan = "plan --map " + scratch / "big.pgm" + " --start 10,10 --goal 590,590 ";
  expect_refused(run_cli(plan + "--max-memory 1 --heuristic octile"), {"big.pgm", "--max-memory", "4 bytes a cell"},
                 "octile, 1 MiB");
  expect_refused(run_cli(plan + "--max-memory 4"), {"big.pgm", "--max-memory", "12 bytes a cell"}, "exact, 4 MiB");
  const auto octile = run_cli(plan + "--max-memory 4 --heuristic octile -k 2");
  EXPECT_EQ(octile.status, 0) << octile.err;
  const auto exact = run_cli(plan + "--max-memory 64 -k 2");
  EXPECT_EQ(exact.status, 0) << exact.err;
  EXPECT_EQ(json::parse(octile.out)["classes"].size(), 2u);
  expect_refused(run_cli("skeleton " + scratch / "big.pgm" + " --max-skeleton-cells 1000000"),
                 {"big.pgm", "1442401 cells", "--max-skeleton-cells"}, "skeleton bound");
  const auto reduced = run_cli("skeleton " + scratch / "big.pgm");
  EXPECT_EQ(reduced.status, 0) << reduced.err;
}
