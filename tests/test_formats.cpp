// One example of every input format in data/ (data/formats/, written by scripts/make-format-examples.py from first
// principles; the rest of data/ for the formats it already held), each read by the command that takes it and
// checked against what the file is known to hold: a torus has genus 1, the Hopf link links once, and different
// formats of one map or roadmap give the same classes.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphml.hpp>
#include <regex>
#include <sstream>
#include <tuple>

#include "cli_support.hpp"
#include "hsig/io/octomap.hpp"
#include "hsig/io/roadmap_graph.hpp"
#include "hsig/kernel/errors.hpp"

namespace {

using hsig::test::CliRun;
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
const std::set<std::string> kExamples = {"torus.obj", "torus.stl", "torus.ply", "torus.off",   "torus.gltf",
                                         "torus.glb", "hopf.obj",  "hopf.ply",  "roadmap.dot", "rooms.map",
                                         "rooms.pgm", "rooms.png", "rings.bt"};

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

// The readers that need assimp, OctoMap or Boost.Graph are modules opened on the first file of their kind: the
// command links none of those libraries, reads each kind through its module, and refuses (exit 2, naming the
// module and the folder it looked in) a missing module or one of another build.
TEST(Formats, ModulesLoadOnDemandAndRefuseOtherBuilds) {
  std::string needed;
  if (FILE* p = ::popen((std::string("readelf -d ") + HSIG_BINARY).c_str(), "r")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) needed.append(buf, n);
    ::pclose(p);
  }
  ASSERT_NE(needed.find("libstdc++"), std::string::npos) << "readelf -d gave no dependencies:\n" << needed;
  for (const char* lib : {"assimp", "octomap", "boost_graph"}) EXPECT_EQ(needed.find(lib), std::string::npos) << lib;

  struct ModuleDir {  // HSIG_MODULE_DIR for the commands run while it lives (each test is its own process)
    explicit ModuleDir(const std::string& dir) { ::setenv("HSIG_MODULE_DIR", dir.c_str(), 1); }
    ~ModuleDir() { ::unsetenv("HSIG_MODULE_DIR"); }
  };
  const std::string roadmap = "plan --map " + use("roadmap.dot") + " --skeleton " + kData +
                              "search/roadmap_points.json --start 0,6 --goal 12,6 -k 1";
  const std::string mesh = "skeleton " + use("torus.obj");
  const std::string octomap = "plan --map " + use("rings.bt") + " --start 0,0,0 --goal 1,1,1";
  {
    const ModuleDir only(HSIG_MODULE_BUILD_DIR);  // this build's modules, and no other folder
    EXPECT_EQ(run_cli(roadmap).status, 0);
    EXPECT_EQ(run_cli(mesh).status, 0);
  }
  const fs::path empty = fs::temp_directory_path() / ("hsig_no_modules_" + std::to_string(::getpid()));
  fs::create_directories(empty);
  {
    const ModuleDir none(empty.string());
    for (const auto& [command, module] : std::vector<std::pair<std::string, std::string>>{
             {roadmap, "hsig_io_graph"}, {mesh, "hsig_io_assimp"}, {octomap, "hsig_io_octomap"}}) {
      const CliRun r = run_cli(command);
      EXPECT_EQ(r.status, 2) << command;
      EXPECT_NE(r.err.find("the " + module + " module"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find((empty / ("lib" + module + ".so")).string() + " (absent)"), std::string::npos) << r.err;
    }
  }
  fs::remove_all(empty);
  {
    const ModuleDir other(HSIG_FAKE_MODULE_DIR);  // a libhsig_io_graph.so whose table says ABI 0
    const CliRun r = run_cli(roadmap);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("from another hsig build: ABI 0"), std::string::npos) << r.err;
  }
}

// The OctoMap example is what tests/tools/make_octomap_example.cpp writes with OctoMap's API, byte for byte.
TEST(Formats, OctoMapExampleIsReproducible) {
  hsig::test::TempDir d("hsig_octomap_make");
  ASSERT_EQ(std::system((std::string(HSIG_MAKE_OCTOMAP) + " " + (d / "r.bt")).c_str()), 0);
  const std::string x = hsig::test::slurp(d / "r.bt"), y = hsig::test::slurp(use("rings.bt"));
  EXPECT_FALSE(x.empty());
  EXPECT_EQ(x, y);
}

// The OctoMap's grid against the scene's definition (as make_octomap_example builds it): every cell, at the tree's
// resolution and at twice it; the full .ot format gives the same grid as the binary .bt.
TEST(Formats, OctoMapGridEqualsTheScene) {
  auto inside = [](int i, int j, int k) {  // the fine voxel's content: 1 occupied, 0 free, -1 unknown
    const double x = (i + 0.5) * 0.1, y = (j + 0.5) * 0.1, z = (k + 0.5) * 0.1;
    if (i < 4 && j < 4 && k >= 12) return -1;
    const double a = std::hypot(x - 1.0, y - 1.6) - 0.6;
    return (a * a + (z - 0.8) * (z - 0.8) <= 0.15 * 0.15) || (std::abs(x - 2.3) <= 0.15 && std::abs(y - 1.6) <= 0.15)
               ? 1
               : 0;
  };
  const auto m = hsig::io::read_octomap(use("rings.bt"));
  ASSERT_EQ(m.grid.shape, (std::vector<int>{32, 32, 16}));
  EXPECT_NEAR(m.resolution, 0.1, 1e-9);
  for (double o : m.origin) EXPECT_NEAR(o, 0.0, 1e-9);
  std::size_t unknown = 0;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) {
        const auto c = m.grid.index({i, j, k});
        const int want = inside(i, j, k);
        EXPECT_EQ(m.unknown[c] != 0, want < 0) << i << "," << j << "," << k;
        EXPECT_EQ(m.grid.occupied[c] != 0, want != 0) << i << "," << j << "," << k;  // unknown blocks by default
        unknown += want < 0;
      }
  EXPECT_EQ(unknown, 64u);
  hsig::io::OctoMapOptions coarse;
  coarse.resolution = 0.2;
  coarse.unknown_free = true;
  const auto c = hsig::io::read_octomap(use("rings.bt"), coarse);
  ASSERT_EQ(c.grid.shape, (std::vector<int>{16, 16, 8}));
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i) {
        bool occ = false, unk = false;
        for (int dz = 0; dz < 2; ++dz)
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
              const int w = inside(2 * i + dx, 2 * j + dy, 2 * k + dz);
              occ = occ || w > 0;
              unk = unk || w < 0;
            }
        const auto idx = c.grid.index({i, j, k});
        EXPECT_EQ(c.grid.occupied[idx] != 0, occ) << "coarse " << i << "," << j << "," << k;
        EXPECT_EQ(c.unknown[idx] != 0, !occ && unk) << "coarse " << i << "," << j << "," << k;
      }
  hsig::io::OctoMapOptions odd;
  odd.resolution = 0.15;
  EXPECT_THROW(hsig::io::read_octomap(use("rings.bt"), odd), hsig::kernel::InputError);
  hsig::test::TempDir d("hsig_octomap_ot");
  ASSERT_EQ(std::system((std::string(HSIG_MAKE_OCTOMAP) + " " + (d / "r.ot")).c_str()), 0);
  const auto full = hsig::io::read_octomap(d / "r.ot");
  EXPECT_EQ(full.grid.shape, m.grid.shape);
  EXPECT_EQ(full.grid.occupied, m.grid.occupied);
  EXPECT_EQ(full.unknown, m.unknown);
}

// Planning on the OctoMap end to end: start and goal in metres, the skeleton extracted and checked (the ring and the
// pillar), paths in world coordinates through free cells; the unseen block blocks unless --unknown free.
TEST(Formats, OctoMapPlansEndToEnd) {
  const std::string base = "plan --map " + use("rings.bt") + " --start 0.25,1.6,0.25 --goal 3.0,1.6,0.8 -k 4";
  const json j = run_json(base);
  EXPECT_EQ(j["kind"], "octomap");
  EXPECT_EQ(j["obstacles"], 2);
  for (const auto& c : j["skeleton"]["checks"]) EXPECT_TRUE(c["passed"].get<bool>() || c["skipped"].get<bool>()) << c;
  ASSERT_EQ(j["classes"].size(), 4u);
  EXPECT_EQ(j["unknown"]["cells"], 64);
  const auto m = hsig::io::read_octomap(kFormats + "rings.bt");
  for (const auto& c : j["classes"]) {
    ASSERT_EQ(c["path_world"].size(), c["path"].size());
    for (const auto& cell : c["path"])
      EXPECT_FALSE(m.grid.occupied[m.grid.index({cell[0].get<int>(), cell[1].get<int>(), cell[2].get<int>()})]);
    const auto& w = c["path_world"].back();
    EXPECT_NEAR(w[0].get<double>(), 3.05, 1e-9);  // the goal cell's centre
  }
  const auto blocked = run_cli("plan --map " + kFormats + "rings.bt --start 0.15,0.15,1.45 --goal 3.0,1.6,0.8");
  EXPECT_EQ(blocked.status, 2);
  EXPECT_NE(blocked.err.find("unknown"), std::string::npos) << blocked.err;
  const json freed =
      run_json("plan --map " + kFormats + "rings.bt --start 0.15,0.15,1.45 --goal 3.0,1.6,0.8 --unknown free");
  EXPECT_EQ(freed["unknown"]["treated_as"], "free");
  EXPECT_EQ(freed["classes"].size(), 1u);
}

// Options an OctoMap has no use for are refused naming the option and the kind; the ones it takes change the result.
TEST(Formats, OctoMapOptionsWorkOrAreRefused) {
  const std::string base = "plan --map " + kFormats + "rings.bt --start 0.25,1.6,0.25 --goal 3.0,1.6,0.8";
  for (const std::string option :
       {"--min-obstacle-cells 3", "--time-cost 1", "--target-path '0,0,0;1,1,1'", "--skeleton x.json",
        "--workspace 0,0,0,1,1,1", "--collapse x.json", "--connectivity 4"}) {
    const auto r = run_cli(base + " " + option);
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_NE(r.err.find(option.substr(0, option.find(' '))), std::string::npos) << option << ": " << r.err;
    EXPECT_NE(r.err.find("octomap"), std::string::npos) << option << ": " << r.err;
  }
  const json coarse = run_json(base + " --resolution 0.2 --connectivity 6");
  EXPECT_EQ(coarse["shape"], json::parse("[16, 16, 8]"));
  EXPECT_EQ(coarse["connectivity"], 6);
  const json grown = run_json(base + " --inflate 0.1");
  EXPECT_GT(grown["inflate"]["cells_closed"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(grown["inflate"]["radius_cells"].get<double>(), 1.0);
}

// Every file of data/formats/ is read by a test above and listed in its README.
TEST(Formats, EveryExampleIsUsedAndListed) {
  const std::string readme = hsig::test::slurp(kFormats + "README.md");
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

// The streaming GraphML reader against Boost's document reader (an independent parser): the shipped roadmaps and a
// file that uses what GraphML allows — key defaults, for="all" keys, a namespace prefix, an edge that names a node
// defined after it, a comment — give the same vertices, coordinates and edges.  What a roadmap cannot be is
// refused, naming the file and the line.
TEST(Formats, StreamedGraphmlIsBoostsReading) {
  struct V {
    double x = -1, y = -1, collapse = -1;
  };
  struct E {
    double weight = -1;
  };
  using G = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, V, E>;
  auto boost_read = [](const std::string& text) {
    G g;
    boost::dynamic_properties dp(boost::ignore_other_properties);
    dp.property("x", boost::get(&V::x, g));
    dp.property("y", boost::get(&V::y, g));
    dp.property("collapse", boost::get(&V::collapse, g));
    dp.property("weight", boost::get(&E::weight, g));
    std::istringstream in(text);
    boost::read_graphml(in, g, dp);
    return g;
  };
  const hsig::test::TempDir d("hsig_graphml_stream");
  const std::string general = R"(<?xml version="1.0"?>
<g:graphml xmlns:g="http://graphml.graphdrawing.org/xmlns">
<g:key id="kx" for="all" attr.name="x" attr.type="double"/>
<g:key id="ky" for="node" attr.name="y" attr.type="double"><g:default>7.5</g:default></g:key>
<g:key id="kw" for="edge" attr.name="weight" attr.type="double"><g:default>2</g:default></g:key>
<g:key id="kc" for="node" attr.name="label" attr.type="string"/>
<g:graph edgedefault="undirected">
<!-- <g:node id="commented"/> -->
<g:node id="a"><g:data key="kx">0</g:data><g:data key="ky">1</g:data><g:data key="kc">start</g:data></g:node>
<g:edge source="a" target="c"><g:data key="kw">+3.25</g:data></g:edge>
<g:node id="b"><g:data key="kx">1e0</g:data></g:node>
<g:edge source="a" target="b"/>
<g:node id="c"><g:data key="kx"> 2.5 </g:data><g:data key="ky">-4</g:data></g:node>
</g:graph></g:graphml>
)";
  std::ofstream(d / "general.graphml") << general;
  for (const std::string& path : {kData + "search/roadmap.graphml", kData + "fuzz/graphml/seed-collapse.graphml",
                                  d / "general.graphml"}) {
    SCOPED_TRACE(path);
    std::string text = hsig::test::slurp(path);
    ASSERT_FALSE(text.empty());
    const hsig::kernel::Roadmap ours = hsig::io::read_roadmap(path);
    // Boost reads the prefixed file only without the prefix, and the edge to a later node only after it.
    if (path == d / "general.graphml") {
      text = std::regex_replace(text, std::regex("g:"), "");
      text = std::regex_replace(text, std::regex(R"(\+3\.25)"), "3.25");
      text = std::regex_replace(text, std::regex(R"( 2\.5 )"), "2.5");
    }
    const G g = boost_read(text);
    ASSERT_EQ(static_cast<std::size_t>(ours.coords.cols()), boost::num_vertices(g));
    for (std::size_t v = 0; v < boost::num_vertices(g); ++v) {
      EXPECT_EQ(ours.coords(0, static_cast<Eigen::Index>(v)), g[v].x) << v;
      EXPECT_EQ(ours.coords(1, static_cast<Eigen::Index>(v)), g[v].y) << v;
      if (!ours.collapse.empty()) {
        EXPECT_EQ(ours.collapse[v], g[v].collapse < 0 ? 0 : g[v].collapse) << v;
      }
    }
    std::set<std::tuple<std::uint32_t, std::uint32_t, double>> a, b;
    for (const auto& e : ours.edges) a.insert({std::min(e.a, e.b), std::max(e.a, e.b), e.cost});
    for (auto [it, end] = boost::edges(g); it != end; ++it) {
      const auto s = static_cast<std::uint32_t>(boost::source(*it, g)), t = static_cast<std::uint32_t>(boost::target(*it, g));
      const double len = (ours.coords.col(s) - ours.coords.col(t)).norm();
      b.insert({std::min(s, t), std::max(s, t), g[*it].weight < 0 ? len : g[*it].weight});
    }
    EXPECT_EQ(a, b);
  }
  const auto general_map = hsig::io::read_roadmap(d / "general.graphml");
  EXPECT_EQ(general_map.coords(1, 1), 7.5) << "the key's default";
  EXPECT_EQ(general_map.edges.size(), 2u);

  const std::string head = R"(<?xml version="1.0"?><graphml><key id="x" for="node" attr.name="x"/>)"
                           R"(<key id="y" for="node" attr.name="y"/>)";
  const std::string nodes = R"(<node id="a"><data key="x">0</data><data key="y">0</data></node>)"
                            R"(<node id="b"><data key="x">1</data><data key="y">0</data></node>)";
  for (const auto& [body, words] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"<graph edgedefault=\"directed\">" + nodes + "</graph>", {"directed"}},
           {"<graph>" + nodes + "<edge source=\"a\" target=\"b\" directed=\"true\"/></graph>", {"directed"}},
           {"<graph>" + nodes + "</graph><graph/>", {"second <graph>"}},
           {"<graph>" + nodes + "<hyperedge/></graph>", {"hyperedge"}},
           {"<graph>" + nodes + "<edge source=\"a\" target=\"z\"/></graph>", {"'z'", "does not define"}},
           {"<graph>" + nodes + "<node id=\"a\"/></graph>", {"'a'", "defined twice"}},
           {"<graph><node id=\"a\"><data key=\"x\">1.5.2</data></node></graph>", {"'1.5.2'", "not a number"}},
           {"<graph><node id=\"a\"><data key=\"q\">1</data></node></graph>", {"'q'", "no <key>"}},
           {"<graph>" + nodes + "<edge source=\"a\" target=\"b\">", {"malformed GraphML"}},
       }) {
    // The last case ends inside an open edge: the file stops there.
    std::ofstream(d / "bad.graphml") << head << body << (body.find("</graph>") == std::string::npos ? "" : "</graphml>");
    try {
      hsig::io::read_roadmap(d / "bad.graphml");
      ADD_FAILURE() << body << ": accepted";
    } catch (const hsig::kernel::InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("bad.graphml: line "), std::string::npos) << m;
      for (const auto& w : words) EXPECT_NE(m.find(w), std::string::npos) << body << ": '" << w << "' in " << m;
    }
  }
}
