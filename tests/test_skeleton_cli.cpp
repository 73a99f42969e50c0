// The obstacle-to-skeleton stage from the command line: `hsig skeleton` on meshes, maps and grids (the report's
// schema, the files it writes), `plan` extracting the skeleton itself (grids, space-time grids, mesh scenes) with
// the same classes as a hand-made skeleton, and wrong user skeleta refused with exit 3 naming the failed check.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "hsig/io/chain_files.hpp"
#include "hsig/io/mesh.hpp"
#include "hsig/io/output_set.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/kernel/mesh.hpp"

using hsig::test::CliRun;
using hsig::test::run_cli;
using hsig::test::TempDir;
using nlohmann::json;
namespace k = hsig::kernel;

namespace {

const std::string kSource = HSIG_SOURCE_DIR;
const std::string kSearch = kSource + "/data/search/";

void write(const std::string& path, const std::string& content) {
  std::ofstream o(path, std::ios::binary);
  o << content;
}

std::vector<double> costs(const json& j) {
  std::vector<double> c;
  for (const auto& x : j["classes"]) c.push_back(x["cost"].get<double>());
  return c;
}

}  // namespace

TEST(SkeletonCli, MeshesMapsAndGridsWithTheirReports) {
  TempDir d("hsig_skeleton_cli");
  const k::TriangleMesh torus = k::tube_mesh(k::polygon_circle(3, 48, 3, Eigen::Vector3d::Zero()), 1, 16);
  write(d / "torus.off", hsig::io::mesh_file_text(torus, d / "torus.off"));
  const CliRun r = run_cli("skeleton " + (d / "torus.off") + " --json " + (d / "torus.skel.json") + " --ply " +
                           (d / "torus.skel.ply") + " -o " + (d / "report.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::string report;
  EXPECT_EQ(hsig::test::validate_json("skeleton.schema.json", {d / "report.json"}, &report), 0) << report;
  const k::Chain sk = hsig::io::read_chain_any(d / "torus.skel.json");
  EXPECT_EQ(sk.components.size(), 1u);
  EXPECT_EQ(hsig::io::read_chain_any(d / "torus.skel.ply").components.size(), 1u);
  // The skeleton file feeds signature --singular: the meridian of the tube links it once.
  hsig::io::write_chain_any(d / "meridian.json",
                            k::Chain{3, {k::polygon_circle(3, 32, 1.6, Eigen::Vector3d(3, 0, 0), 0, 2)}});
  const CliRun s = run_cli("signature -s " + (d / "torus.skel.json") + " -w " + (d / "meridian.json"));
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(std::abs(json::parse(s.out)["integer"][0][0].get<int>()), 1);
  // Grids, space-time grids, 2-D maps: all checks run and pass.
  for (const std::string& input : {kSearch + "ring_pillar_16.json", kSearch + "xyt_crossing.time.json",
                                   kSource + "/data/external/movingai/den312d.map"}) {
    const std::string out = d / "grid-report.json";
    const CliRun g = run_cli("skeleton " + input + " -o " + out);
    ASSERT_EQ(g.status, 0) << input << "\n" << g.err;
    std::ifstream in(out);
    const json j = json::parse(in);
    for (const auto& c : j["checks"]) EXPECT_TRUE(c["passed"].get<bool>() || c["skipped"].get<bool>()) << input << c;
    report.clear();
    EXPECT_EQ(hsig::test::validate_json("skeleton.schema.json", {out}, &report), 0) << report;
  }
  // Options that do not apply are refused, naming them.
  CliRun bad = run_cli("skeleton " + kSearch + "ring_pillar_16.json --method mcf");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--method"), std::string::npos);
  bad = run_cli("skeleton " + (d / "torus.off") + " --min-obstacle-cells 4");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--min-obstacle-cells"), std::string::npos);
  // A broken mesh: exit 2 with the file and its defects, nothing written.
  const CliRun open = run_cli("skeleton " + kSource + "/data/external/meshes/halftunnel.off --json " + (d / "x.json"));
  EXPECT_EQ(open.status, 2);
  EXPECT_NE(open.err.find("halftunnel.off"), std::string::npos);
  EXPECT_NE(open.err.find("border edges"), std::string::npos) << open.err;
  EXPECT_FALSE(std::filesystem::exists(d / "x.json"));
}

TEST(SkeletonCli, SpeckleOfARealMapCarriesNoClass) {
  // The ROS depot map has single-pixel speckle: each speck is an obstacle of its own without a size limit.
  const std::string depot = kSource + "/data/external/ros/depot.yaml";
  const json all = json::parse(run_cli("skeleton " + depot).out);
  const json big = json::parse(run_cli("skeleton " + depot + " --min-obstacle-cells 20").out);
  EXPECT_GT(all["skeleton_components"].get<int>(), big["skeleton_components"].get<int>());
  EXPECT_GT(big["skeleton_components"].get<int>(), 0);
  EXPECT_TRUE(big["passed"].get<bool>());
  const CliRun p = run_cli("plan --map " + depot + " --start 2,2 --goal 12,4 -k 3 --min-obstacle-cells 20");
  ASSERT_EQ(p.status, 0) << p.err;
  const json j = json::parse(p.out);
  EXPECT_EQ(j["obstacles"], big["skeleton_components"]);
  EXPECT_GT(j["skeleton"]["speckle"].get<int>(), 0);
}

TEST(SkeletonCli, PlanExtractsTheSkeletonOfGridsItself) {
  const std::string grid = kSearch + "ring_pillar_16.json";
  const CliRun hand = run_cli("plan --map " + grid + " --skeleton " + kSearch +
                              "ring_pillar_skeleton.json --start 0,8,8 --goal 15,8,8 -k 4");
  const CliRun automatic = run_cli("plan --map " + grid + " --start 0,8,8 --goal 15,8,8 -k 4");
  ASSERT_EQ(hand.status, 0) << hand.err;
  ASSERT_EQ(automatic.status, 0) << automatic.err;
  const json jh = json::parse(hand.out), ja = json::parse(automatic.out);
  EXPECT_EQ(ja["skeleton"]["source"], "extracted");
  ASSERT_EQ(costs(jh).size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(costs(ja)[i], costs(jh)[i], 1e-9) << i;
  for (const auto& c : jh["skeleton"]["checks"]) EXPECT_TRUE(c["passed"].get<bool>()) << c;
  // And of space-time grids: a moving obstacle without a hand-made skeleton.
  const CliRun t = run_cli("plan --map " + kSearch + "xyt_crossing.time.json --start 5,1 --goal 5,7 -k 3");
  ASSERT_EQ(t.status, 0) << t.err;
  const CliRun th = run_cli("plan --map " + kSearch + "xyt_crossing.time.json --skeleton " + kSearch +
                            "xyt_crossing_skeleton.json --start 5,1 --goal 5,7 -k 3");
  ASSERT_EQ(th.status, 0) << th.err;
  const auto ct = costs(json::parse(t.out)), cth = costs(json::parse(th.out));
  ASSERT_EQ(ct.size(), cth.size());
  for (std::size_t i = 0; i < ct.size(); ++i) EXPECT_NEAR(ct[i], cth[i], 1e-9) << i;
}

TEST(SkeletonCli, FourDimensionalSpaceTimeSceneWithoutAHandMadeSkeleton) {
  // X-Y-Z-T: a ring moving along x, a static pillar, a ball for a few steps: b_2 = 2, planned without --skeleton.
  TempDir d("hsig_skeleton_xyzt");
  json m;
  m["space"] = {10, 10, 10};
  m["steps"] = 12;
  json ring = json::array(), pillar = json::array();
  for (int z = 0; z < 10; ++z)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x) {
        const double px = x + 0.5, py = y + 0.5, pz = z + 0.5;
        if (std::hypot(std::hypot(px - 3.5, py - 5) - 2.2, pz - 5) <= 0.9) ring.push_back({x, y, z});
        if (std::hypot(px - 8.5, py - 2) <= 1.1) pillar.push_back({x, y, z});
      }
  m["static"] = pillar;
  m["moving"] = json::array({json{{"cells", ring}, {"velocity", {0, 0, 0}}}});
  write(d / "scene.time.json", m.dump());
  const CliRun s = run_cli("skeleton " + (d / "scene.time.json") + " -o " + (d / "r.json"));
  ASSERT_EQ(s.status, 0) << s.err;
  std::ifstream in(d / "r.json");
  const json r = json::parse(in);
  EXPECT_EQ(r["skeleton_components"], 2);
  EXPECT_EQ(r["betti"][2], 2);
  const CliRun p = run_cli("plan --map " + (d / "scene.time.json") + " --start 0,5,5 --goal 9,5,5 -k 3");
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(json::parse(p.out)["obstacles"], 2);
}

TEST(SkeletonCli, WrongUserSkeletaExitThreeNamingTheCheck) {
  TempDir d("hsig_skeleton_wrong");
  const std::string grid = kSearch + "ring_pillar_16.json";
  const k::Chain right = hsig::io::read_chain_any(kSearch + "ring_pillar_skeleton.json");
  auto plan_with = [&](const k::Chain& sk, const std::string& name) {
    hsig::io::write_chain_any(d / (name + ".json"), sk);
    return run_cli("plan --map " + grid + " --skeleton " + (d / (name + ".json")) + " --start 0,8,8 --goal 15,8,8");
  };
  // A ring lying in free space.
  CliRun r = plan_with(
      k::Chain{3, {right.components[1], k::polygon_circle(3, 16, 1.0, Eigen::Vector3d(2.5, 3.5, 3.5))}}, "free");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("inside"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  // A loop inside the ring obstacle but not around its hole (a small circle within the tube).
  r = plan_with(k::Chain{3, {k::polygon_circle(3, 16, 0.4, Eigen::Vector3d(8.5, 8.5, 8.5), 0, 2), right.components[1]}},
                "tube");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("linking-unimodular"), std::string::npos) << r.err;
  // One of the two holes missing.
  r = plan_with(k::Chain{3, {right.components[0]}}, "missing");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("rank-gudhi"), std::string::npos) << r.err;
  // 2-D maps: two points in one obstacle.
  hsig::io::write_chain_any(
      d / "points.json",
      k::Chain{2, {k::point_cycle(Eigen::Vector2d(70.5, 100.5)), k::point_cycle(Eigen::Vector2d(75.5, 100.5))}});
  r = run_cli("plan --skeleton " + (d / "points.json"));
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("one-per-obstacle"), std::string::npos) << r.err;
}

TEST(SkeletonCli, MeshScenePlansAsTheSameSceneGivenAsAGrid) {
  // A square frame (a ring) and a floor-to-ceiling pillar, as meshes whose faces lie half a voxel off the grid:
  // the voxels they meet are known exactly (each fine cube [i + 0.5, i + 1.5] meets the voxels i and i + 1 per
  // axis), so the same scene is written as a grid JSON with a hand-made skeleton, independently.
  TempDir d("hsig_skeleton_scene");
  k::GridND fine;
  fine.shape = {16, 16, 16};
  fine.occupied.assign(fine.size(), 0);
  auto set = [&](int x, int y, int z) { fine.occupied[fine.index({x, y, z})] = 1; };
  for (int y = 4; y <= 11; ++y)
    for (int x = 3; x <= 8; ++x)
      if (!(x >= 5 && x <= 6 && y >= 6 && y <= 9)) set(x, y, 5);  // the frame, 2 wide, around a 2 x 4 hole
  k::TriangleMesh frame = k::voxel_boundary_mesh(fine, 1.0, Eigen::Vector3d(0.5, 0.5, 0.5));
  k::GridND pillar_cells;
  pillar_cells.shape = {1, 1, 1};
  pillar_cells.occupied = {1};
  // The pillar: [11.5, 13.5] x [7.5, 9.5] x [-2, 14], beyond the workspace's floor and ceiling.
  k::TriangleMesh pillar = k::voxel_boundary_mesh(pillar_cells, 1.0, Eigen::Vector3d::Zero());
  for (Eigen::Index v = 0; v < pillar.vertices.cols(); ++v) {
    Eigen::Vector3d p = pillar.vertices.col(v);
    pillar.vertices.col(v) = Eigen::Vector3d(11.5 + 2 * p.x(), 7.5 + 2 * p.y(), -2 + 16 * p.z());
  }
  write(d / "frame.obj", hsig::io::mesh_file_text(frame, d / "frame.obj"));
  write(d / "pillar.stl", hsig::io::mesh_file_text(pillar, d / "pillar.stl", true));
  // The grid: voxel j occupied when the solid meets [j, j + 1]^3 (workspace [0, 16]^2 x [0, 12], voxel 1).
  json g;
  g["shape"] = {16, 16, 12};
  json occ = json::array();
  for (int z = 0; z < 12; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        bool o = false;
        for (int dz = 0; dz <= 1 && !o; ++dz)
          for (int dy = 0; dy <= 1 && !o; ++dy)
            for (int dx = 0; dx <= 1 && !o; ++dx) {
              const int fx = x - dx, fy = y - dy, fz = z - dz;
              o = fx >= 0 && fy >= 0 && fz >= 0 && fx < 16 && fy < 16 && fz < 16 &&
                  fine.occupied[fine.index({fx, fy, fz})];
            }
        const bool in_pillar = x >= 11 && x <= 13 && y >= 7 && y <= 9;
        if (o || in_pillar) occ.push_back({x, y, z});
      }
  g["occupied"] = occ;
  write(d / "scene.json", g.dump());
  // Hand-made skeleton (cell units): the frame's core loop through the middle of its voxels, and the pillar's
  // axis closed outside the grid.
  k::Component core = k::make_component(3, 1, "frame core");
  for (const auto& p : std::vector<Eigen::Vector3d>{{4.9, 5.9, 6}, {7.1, 5.9, 6}, {7.1, 10.1, 6}, {4.9, 10.1, 6}})
    core.add_vertex(p);
  for (int i = 0; i < 4; ++i) core.add_simplex({i, (i + 1) % 4});
  k::Component axis = k::make_component(3, 1, "pillar axis");
  for (const auto& p : std::vector<Eigen::Vector3d>{{12.5, 8.5, -1}, {12.5, 8.5, 13}, {30, 30, 13}, {30, 30, -1}})
    axis.add_vertex(p);
  for (int i = 0; i < 4; ++i) axis.add_simplex({i, (i + 1) % 4});
  hsig::io::write_chain_any(d / "scene.skel.json", k::Chain{3, {core, axis}});
  const CliRun grid_run = run_cli("plan --map " + (d / "scene.json") + " --skeleton " + (d / "scene.skel.json") +
                                  " --start 1,8,6 --goal 15,8,6 -k 5");
  ASSERT_EQ(grid_run.status, 0) << grid_run.err;
  const CliRun mesh_run =
      run_cli("plan --obstacles " + (d / "frame.obj") + " " + (d / "pillar.stl") +
              " --workspace 0,0,0,16,16,12 --resolution 1 --start 1.5,8.5,6.5 --goal 15.5,8.5,6.5 -k 5" +
              " --polylines " + (d / "paths.obj") + " --json " + (d / "mesh.json"));
  ASSERT_EQ(mesh_run.status, 0) << mesh_run.err;
  const json jg = json::parse(grid_run.out);
  std::ifstream in(d / "mesh.json");
  const json jm = json::parse(in);
  EXPECT_EQ(jm["kind"], "mesh scene");
  EXPECT_EQ(jm["shape"], jg["shape"]);
  EXPECT_EQ(jm["obstacles"], 2);
  ASSERT_EQ(costs(jm).size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(costs(jm)[i], costs(jg)[i], 1e-9) << i;
  // Collision-free: every path cell is free in the grid, and the world path is the cells' centres.
  std::set<std::vector<int>> blocked;
  for (const auto& c : occ) blocked.insert(c.get<std::vector<int>>());
  for (const auto& cl : jm["classes"]) {
    for (const auto& c : cl["path"]) EXPECT_FALSE(blocked.count(c.get<std::vector<int>>())) << c;
    EXPECT_NEAR(cl["path_world"][0][0].get<double>(), 1.5, 1e-12);
  }
  std::string report;
  EXPECT_EQ(hsig::test::validate_json("plan.schema.json", {d / "mesh.json"}, &report), 0) << report;
  EXPECT_EQ(hsig::io::read_chain_any(d / "paths.obj").components.size(), 5u);
  // `skeleton` over the same workspace: the pillar closes through the floor and ceiling, which the solids alone
  // cannot see (a genus-0 solid has no loop), so the planning grid's own generators are taken, in world units.
  const CliRun sk =
      run_cli("skeleton " + (d / "frame.obj") + " " + (d / "pillar.stl") +
              " --workspace 0,0,0,16,16,12 --resolution 1 --json " + (d / "ws.json") + " -o " + (d / "ws-report.json"));
  ASSERT_EQ(sk.status, 0) << sk.err;
  std::ifstream wr(d / "ws-report.json");
  const json ws = json::parse(wr);
  EXPECT_EQ(ws["source"], "voxels");
  EXPECT_EQ(ws["skeleton_components"], 2);
  EXPECT_TRUE(ws["passed"].get<bool>());
  report.clear();
  EXPECT_EQ(hsig::test::validate_json("skeleton.schema.json", {d / "ws-report.json"}, &report), 0) << report;
  // World units: a loop around the frame's left bar (voxels x in [3, 6], z in [5, 7]; through the hole, voxel
  // x in [6, 7]) links exactly one component once.
  hsig::io::write_chain_any(d / "bar.json",
                            k::Chain{3, {k::polygon_circle(3, 24, 2.1, Eigen::Vector3d(4.5, 8.5, 6), 0, 2)}});
  const CliRun lk = run_cli("signature -s " + (d / "ws.json") + " -w " + (d / "bar.json"));
  ASSERT_EQ(lk.status, 0) << lk.err;
  const json li = json::parse(lk.out)["integer"][0];
  EXPECT_EQ(std::abs(li[0].get<int>()) + std::abs(li[1].get<int>()), 1) << li;
}

TEST(SkeletonCli, PillarAndArchMeshesCloseThroughTheWorkspaceWalls) {
  // Two genus-0 meshes in a workspace box: a pillar through floor and ceiling, and an arch whose feet go through
  // the floor.  Alone they have no loop; in the box each closes through the outside into one: two components,
  // each linked once by its own test loop (around the pillar; around the arch's bar) and not by the other's.
  TempDir d("hsig_skeleton_arch");
  k::GridND unit;
  unit.shape = {1, 1, 1};
  unit.occupied = {1};
  auto box_mesh = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    k::TriangleMesh m = k::voxel_boundary_mesh(unit, 1.0, Eigen::Vector3d::Zero());
    for (Eigen::Index v = 0; v < m.vertices.cols(); ++v)
      m.vertices.col(v) = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(m.vertices.col(v)));
    return m;
  };
  const k::TriangleMesh pillar = box_mesh({3, 7, -1}, {5, 9, 13});
  k::GridND arch;
  arch.shape = {7, 1, 5};
  arch.occupied.assign(arch.size(), 0);
  for (int z = 0; z < 5; ++z)
    for (int x = 0; x < 7; ++x)
      if (x == 0 || x == 6 || z == 4) arch.occupied[arch.index({x, 0, z})] = 1;
  // Voxel side 1.5 in x and z, 2 in y; feet from z = -1.5 (below the floor) to the bar at z in [4.5, 6].
  k::TriangleMesh arch_mesh = k::voxel_boundary_mesh(arch, 1.0, Eigen::Vector3d::Zero());
  for (Eigen::Index v = 0; v < arch_mesh.vertices.cols(); ++v) {
    const Eigen::Vector3d p = arch_mesh.vertices.col(v);
    arch_mesh.vertices.col(v) = Eigen::Vector3d(8 + 1.5 * p.x(), 7 + 2 * p.y(), -1.5 + 1.5 * p.z());
  }
  write(d / "pillar.obj", hsig::io::mesh_file_text(pillar, d / "pillar.obj"));
  write(d / "arch.ply", hsig::io::mesh_file_text(arch_mesh, d / "arch.ply", true));
  // Alone: genus 0 each, no loops.
  const CliRun alone = run_cli("skeleton " + (d / "pillar.obj") + " " + (d / "arch.ply") + " -o " + (d / "alone.json"));
  ASSERT_EQ(alone.status, 0) << alone.err;
  std::ifstream ain(d / "alone.json");
  EXPECT_EQ(json::parse(ain)["skeleton_components"], 0);
  // In the box [0, 20] x [0, 16] x [0, 12].
  const CliRun r =
      run_cli("skeleton " + (d / "pillar.obj") + " " + (d / "arch.ply") +
              " --workspace 0,0,0,20,16,12 --resolution 0.5 --json " + (d / "sk.json") + " -o " + (d / "report.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(d / "report.json");
  const json rep = json::parse(in);
  EXPECT_EQ(rep["skeleton_components"], 2);
  EXPECT_TRUE(rep["passed"].get<bool>());
  // Test loops: a horizontal circle around the pillar at mid-height; a circle around the arch's bar (x = 12.5,
  // y = 8, z = 5.25) in the y-z plane.
  hsig::io::write_chain_any(d / "tests.json",
                            k::Chain{3,
                                     {k::polygon_circle(3, 32, 2.5, Eigen::Vector3d(4, 8, 6)),
                                      k::polygon_circle(3, 32, 2.2, Eigen::Vector3d(12.5, 8, 5.25), 1, 2)}});
  const CliRun s = run_cli("signature -s " + (d / "sk.json") + " -w " + (d / "tests.json"));
  ASSERT_EQ(s.status, 0) << s.err;
  const json m = json::parse(s.out)["integer"];
  // A permutation matrix up to signs: each loop links exactly one component, once, and different ones.
  int ones = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) ones += std::abs(m[i][j].get<int>()) == 1;
  EXPECT_EQ(ones, 2) << m;
  EXPECT_EQ(std::abs(m[0][0].get<int>() * m[1][1].get<int>() - m[0][1].get<int>() * m[1][0].get<int>()), 1) << m;
}

TEST(SkeletonCli, SkeletonComplexesAreBoundedByAnOption) {
  TempDir d("hsig_skeleton_bound");
  // ring_pillar_16 is 16^3 voxels: with the shell its cubical subdivision has (2 * 19 - 1)^3 = 50653 cells.
  const std::string grid = kSearch + "ring_pillar_16.json";
  for (const std::string& cmd :
       {"skeleton " + grid + " --json " + (d / "s.json"), "plan --map " + grid + " --start 0,8,8 --goal 15,8,8"}) {
    const CliRun small = run_cli(cmd + " --max-skeleton-cells 50652");
    EXPECT_EQ(small.status, 2) << cmd;
    EXPECT_NE(small.err.find("--max-skeleton-cells"), std::string::npos) << small.err;
    EXPECT_NE(small.err.find("ring_pillar_16.json"), std::string::npos) << small.err;
    EXPECT_NE(small.err.find("50653"), std::string::npos) << small.err;
    EXPECT_FALSE(std::filesystem::exists(d / "s.json"));
    // At the complex's size exactly the bound holds; the free-space checks (a smaller subdivision) still run.
    const CliRun exact = run_cli(cmd + " --max-skeleton-cells 50653");
    EXPECT_EQ(exact.status, 0) << cmd << "\n" << exact.err;
    EXPECT_EQ(std::filesystem::exists(d / "s.json"), cmd.rfind("skeleton", 0) == 0) << cmd;
    std::filesystem::remove(d / "s.json");
  }
  // A mesh workspace too fine for the bound is refused before any file is read (the file does not exist).
  const CliRun mesh = run_cli("skeleton " + (d / "absent.off") +
                              " --workspace 0,0,0,10,10,10 --resolution 0.01 --max-skeleton-cells 1000000");
  EXPECT_EQ(mesh.status, 2);
  EXPECT_NE(mesh.err.find("--max-skeleton-cells"), std::string::npos) << mesh.err;
  // Planning on a 2-D map builds no cubical complex: the option is refused, naming it.
  const CliRun map = run_cli("plan --max-skeleton-cells 1000");
  EXPECT_EQ(map.status, 2);
  EXPECT_NE(map.err.find("--max-skeleton-cells"), std::string::npos) << map.err;
}
