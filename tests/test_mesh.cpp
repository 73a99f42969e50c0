// Mesh obstacles: reading (assimp, in a sandbox) and repairing (CGAL) into solids, and their skeleta by either route,
// against mathematics — a solid torus has one loop linking its meridian once, a genus-g slab g loops with a
// unimodular linking matrix, a knotted tube one, a ball none, a thickened torus shell two (where the curve
// skeleton is wrong); the real meshes of the shared data; one solid in every format; broken files refused.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_support.hpp"
#include "hsig/io/mesh.hpp"
#include "hsig/io/output_set.hpp"
#include "hsig/kernel/exact.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/kernel/mesh.hpp"
#include "hsig/topology/grid_skeleton.hpp"
#include "hsig/topology/mesh_skeleton.hpp"

using namespace hsig;
using namespace hsig::kernel;
using hsig::test::TempDir;

namespace {

const std::string kMeshes = std::string(HSIG_SOURCE_DIR) + "/data/external/meshes/";

void write(const std::string& path, const std::string& content) {
  std::ofstream o(path, std::ios::binary);
  o << content;
}

// A model read back from a mesh written to `path`.
kernel::ObstacleModel roundtrip(const TriangleMesh& mesh, const std::string& path, bool binary = false) {
  write(path, io::mesh_file_text(mesh, path, binary));
  return io::read_obstacle_model({path});
}

TriangleMesh solid_torus(double R = 3, double r = 1, int n = 48, int m = 16) {
  return tube_mesh(polygon_circle(3, n, R, Eigen::Vector3d::Zero()), r, m);
}

// A slab with `holes` square through-holes, as the boundary of a voxel union (exact genus).
TriangleMesh slab_with_holes(int holes) {
  GridND g;
  g.shape = {4 * holes + 1, 5, 3};
  g.occupied.assign(g.size(), 1);
  for (int k = 0; k < holes; ++k)
    for (int z = 0; z < 3; ++z)
      for (int x = 4 * k + 1; x < 4 * k + 4; ++x)
        for (int y = 1; y < 4; ++y) g.occupied[g.index({x, y, z})] = 0;
  return voxel_boundary_mesh(g, 0.5);
}

void expect_passed(const topology::SolidSkeleton& s) {
  for (const auto& c : s.checks) EXPECT_TRUE(c.passed || c.skipped) << s.method << " " << c.name << ": " << c.detail;
  for (const auto& c : s.checks) EXPECT_FALSE(c.skipped) << c.name << ": " << c.detail;
}

}  // namespace

TEST(MeshRead, GeneratedSolidsHaveTheirGenusAndOrientation) {
  TempDir d("hsig_mesh_read");
  const kernel::ObstacleModel t = roundtrip(solid_torus(), d / "torus.off");
  ASSERT_EQ(t.solids.size(), 1u);
  EXPECT_EQ(t.solids[0].h1_rank(), 1);
  EXPECT_NEAR(t.solids[0].shells[0].volume, 2 * M_PI * M_PI * 3 * 1, 2.0);  // polygonal: a little less than exact
  EXPECT_GT(t.solids[0].shells[0].volume, 0);
  const kernel::ObstacleModel s = roundtrip(slab_with_holes(3), d / "slab.obj");
  ASSERT_EQ(s.solids.size(), 1u);
  EXPECT_EQ(s.solids[0].h1_rank(), 3);
  const kernel::ObstacleModel b = roundtrip(sphere_mesh(Eigen::Vector3d(1, 2, 3), 2, 12, 24), d / "ball.ply");
  EXPECT_EQ(b.solids[0].h1_rank(), 0);
  // A torus given inside-out is turned outward.
  TriangleMesh inverted = solid_torus();
  for (auto& f : inverted.faces) std::swap(f[1], f[2]);
  EXPECT_GT(roundtrip(inverted, d / "inverted.off").solids[0].shells[0].volume, 0);
}

TEST(MeshRead, SoupsInMemoryAreCheckedAndRepairedLikeFiles) {
  // A slab with two holes and a ball with a cavity (a smaller ball inside it, oriented as given: the nesting
  // decides which way its normals must point), as one soup.
  TriangleMesh soup = slab_with_holes(2);
  const TriangleMesh outer = sphere_mesh(Eigen::Vector3d(20, 0, 0), 3, 12, 24);
  TriangleMesh inner = sphere_mesh(Eigen::Vector3d(20, 0, 0), 1, 12, 24);
  for (const TriangleMesh* part : std::vector<const TriangleMesh*>{&outer, &inner}) {
    const auto base = static_cast<std::uint32_t>(soup.vertex_count());
    soup.vertices.conservativeResize(3, soup.vertices.cols() + part->vertices.cols());
    soup.vertices.rightCols(part->vertices.cols()) = part->vertices;
    for (auto f : part->faces) soup.faces.push_back({base + f[0], base + f[1], base + f[2]});
  }
  const kernel::ObstacleModel m = kernel::obstacle_model_of(soup, "scene");
  ASSERT_EQ(m.solids.size(), 2u);
  EXPECT_EQ(m.solids[0].h1_rank() + m.solids[1].h1_rank(), 2);
  const kernel::Solid& ball = m.solids[0].shells.size() == 2 ? m.solids[0] : m.solids[1];
  ASSERT_EQ(ball.shells.size(), 2u);
  EXPECT_TRUE(ball.shells[1].cavity);
  EXPECT_NEAR(ball.shells[0].volume + ball.shells[1].volume, 4 * M_PI / 3 * (27 - 1), 4.0);
  TriangleMesh bad = outer;
  bad.faces[5][1] = 100000;
  EXPECT_THROW(kernel::obstacle_model_of(bad, "bad"), InputError);
  bad = outer;
  bad.vertices(2, 7) = std::nan("");
  EXPECT_THROW(kernel::obstacle_model_of(bad, "bad"), InputError);
}

TEST(MeshRead, OneSolidInEveryFormatLoadsToTheSameSolid) {
  TempDir d("hsig_mesh_formats");
  const TriangleMesh mesh = solid_torus(2.5, 0.8, 36, 12);
  const kernel::ObstacleModel ref = roundtrip(mesh, d / "ref.off");
  std::vector<std::pair<std::string, bool>> files = {{"t.off", false}, {"t.obj", false}, {"t.ply", false},
                                                     {"tb.ply", true}, {"t.stl", false}, {"tb.stl", true}};
  for (const auto& [name, binary] : files) write(d / name, io::mesh_file_text(mesh, d / name, binary));
  // glTF and GLB written by assimp's own exporter, from the OBJ.
  {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(d / "t.obj", aiProcess_Triangulate);
    ASSERT_NE(scene, nullptr);
    Assimp::Exporter exporter;
    ASSERT_EQ(exporter.Export(scene, "gltf2", d / "t.gltf"), AI_SUCCESS) << exporter.GetErrorString();
    ASSERT_EQ(exporter.Export(scene, "glb2", d / "t.glb"), AI_SUCCESS) << exporter.GetErrorString();
    files.push_back({"t.gltf", false});
    files.push_back({"t.glb", false});
  }
  for (const auto& [name, binary] : files) {
    const kernel::ObstacleModel m = io::read_obstacle_model({d / name});
    ASSERT_EQ(m.solids.size(), 1u) << name;
    EXPECT_EQ(m.solids[0].h1_rank(), 1) << name;
    EXPECT_EQ(m.solids[0].shells[0].mesh.faces.size(), ref.solids[0].shells[0].mesh.faces.size()) << name;
    EXPECT_NEAR(m.solids[0].shells[0].volume, ref.solids[0].shells[0].volume, 1e-4 * ref.solids[0].shells[0].volume)
        << name;
    EXPECT_LT((m.bounds.min() - ref.bounds.min()).norm() + (m.bounds.max() - ref.bounds.max()).norm(), 1e-5) << name;
  }
}

TEST(MeshRead, BrokenFilesAreRefusedWithTheirDefects) {
  TempDir d("hsig_mesh_broken");
  auto refused = [&](const std::string& path, const std::string& words) {
    try {
      io::read_obstacle_model({path});
      ADD_FAILURE() << path << " was accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find(words), std::string::npos) << path << ": " << m;
    }
  };
  refused(kMeshes + "halftunnel.off", "border edges");
  // Three triangles on one edge (a fin on a tetrahedron).
  write(d / "fin.off",
        "OFF\n5 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 -1 0.5\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n3 0 1 4\n");
  refused(d / "fin.off", "non-manifold");
  write(d / "nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
  refused(d / "nan.obj", "");  // assimp refuses it or it has a non-finite vertex: either way named
  // A face index past the vertices, which assimp would clamp to the last vertex (closing this tetrahedron by luck).
  write(d / "index.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 9\n");
  refused(d / "index.off", "index is out of range");
  write(d / "index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 40\n");
  refused(d / "index.obj", "index.obj");
  write(d / "empty.stl", "");
  refused(d / "empty.stl", "empty");
  write(d / "mesh.hsigx", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  refused(d / "mesh.hsigx", "extension");
  write(d / "garbage.ply", std::string(5000, '\x07'));
  refused(d / "garbage.ply", "garbage.ply");
  refused(d / "missing.off", "missing.off");
}

TEST(MeshSkeleton, SolidTorusHasOneLoopLinkingItsMeridianOnce) {
  TempDir d("hsig_mesh_torus");
  const kernel::ObstacleModel m = roundtrip(solid_torus(), d / "torus.off");
  for (auto method :
       {topology::MeshSkeletonMethod::Auto, topology::MeshSkeletonMethod::Exact, topology::MeshSkeletonMethod::Mcf}) {
    topology::MeshSkeletonOptions o;
    o.method = method;
    const topology::MeshSkeleton s = topology::mesh_skeleton(m, o);
    ASSERT_EQ(s.skeleton.components.size(), 1u);
    expect_passed(s.solids[0]);
    const Component meridian = polygon_circle(3, 32, 1.6, Eigen::Vector3d(3, 0, 0), 0, 2);
    EXPECT_EQ(std::abs(exact_phi(meridian, s.skeleton.components[0]).value), 1);
    EXPECT_EQ(s.solids[0].method, method == topology::MeshSkeletonMethod::Mcf ? "mcf" : "exact");
    EXPECT_EQ(s.solids[0].fallback, "");
  }
}

TEST(MeshSkeleton, ThinRingTheVoxelsCannotResolveTakesTheCurveSkeleton) {
  // A ring of radius 40 with a tube of radius 0.3: the finest voxels of the exact route (the solid's side / 192,
  // 0.42) fit no connected loop inside the tube, so auto falls back to the mean-curvature flow, whose loop passes.
  TempDir d("hsig_mesh_thin");
  const kernel::ObstacleModel m = roundtrip(solid_torus(40, 0.3, 400, 8), d / "thin.off");
  const topology::MeshSkeleton s = topology::mesh_skeleton(m);
  ASSERT_EQ(s.skeleton.components.size(), 1u);
  EXPECT_EQ(s.solids[0].method, "mcf");
  EXPECT_NE(s.solids[0].fallback.find("the exact route failed"), std::string::npos) << s.solids[0].fallback;
  expect_passed(s.solids[0]);
  const Component meridian = polygon_circle(3, 16, 0.8, Eigen::Vector3d(40, 0, 0), 0, 2);
  EXPECT_EQ(std::abs(exact_phi(meridian, s.skeleton.components[0]).value), 1);
}

TEST(MeshSkeleton, GenusTwoAndThreeSlabsHaveUnimodularLoops) {
  TempDir d("hsig_mesh_slabs");
  for (int g : {2, 3}) {
    const kernel::ObstacleModel m = roundtrip(slab_with_holes(g), d / ("slab" + std::to_string(g) + ".off"));
    const topology::MeshSkeleton s = topology::mesh_skeleton(m);
    EXPECT_EQ(s.skeleton.components.size(), static_cast<std::size_t>(g));
    expect_passed(s.solids[0]);
  }
}

TEST(MeshSkeleton, KnottedTubeBallAndSeveralSolidsInOneFile) {
  TempDir d("hsig_mesh_mixed");
  TriangleMesh all = tube_mesh(torus_knot(2, 3, 120, 3.0, 1.2), 0.35, 10);  // a trefoil tube
  append(all, sphere_mesh(Eigen::Vector3d(10, 0, 0), 1.5, 10, 20));
  TriangleMesh slab = slab_with_holes(2);
  for (Eigen::Index v = 0; v < slab.vertices.cols(); ++v) slab.vertices.col(v) += Eigen::Vector3d(0, 8, 0);
  append(all, slab);
  const kernel::ObstacleModel m = roundtrip(all, d / "scene.off");
  ASSERT_EQ(m.solids.size(), 3u);
  const topology::MeshSkeleton s = topology::mesh_skeleton(m);
  std::vector<int> ranks;
  for (std::size_t i = 0; i < m.solids.size(); ++i) {
    ranks.push_back(m.solids[i].h1_rank());
    EXPECT_EQ(s.solids[i].loops, static_cast<std::size_t>(m.solids[i].h1_rank())) << i;
    expect_passed(s.solids[i]);
  }
  std::sort(ranks.begin(), ranks.end());
  EXPECT_EQ(ranks, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(s.skeleton.components.size(), 3u);
}

TEST(MeshSkeleton, ThickenedTorusShellDefeatsTheCurveSkeletonNotTheExactRoute) {
  // An outer torus with a torus-shaped cavity: T^2 x I, rank H_1 = 2.  The curve skeleton of the outer surface has
  // one loop: its rank check fails (reported); the exact route gives two.
  TempDir d("hsig_mesh_shell");
  TriangleMesh shell = solid_torus(4, 1.6, 64, 20);
  TriangleMesh inner = solid_torus(4, 0.8, 64, 20);
  append(shell, inner);  // read_obstacle_model nests and orients it as a cavity
  const kernel::ObstacleModel m = roundtrip(shell, d / "shell.off");
  ASSERT_EQ(m.solids.size(), 1u);
  ASSERT_EQ(m.solids[0].shells.size(), 2u);
  EXPECT_TRUE(m.solids[0].shells[1].cavity);
  EXPECT_EQ(m.solids[0].h1_rank(), 2);
  topology::MeshSkeletonOptions flow;
  flow.method = topology::MeshSkeletonMethod::Mcf;
  const topology::MeshSkeleton f = topology::mesh_skeleton(m, flow);
  EXPECT_FALSE(f.passed());
  EXPECT_EQ(f.solids[0].method, "mcf");
  bool rank_failed = false;
  for (const auto& c : f.solids[0].checks) rank_failed = rank_failed || (c.name == "rank-genus" && !c.passed);
  EXPECT_TRUE(rank_failed);
  const topology::MeshSkeleton s = topology::mesh_skeleton(m);
  EXPECT_EQ(s.skeleton.components.size(), 2u);
  EXPECT_EQ(s.solids[0].method, "exact");
  expect_passed(s.solids[0]);
}

TEST(MeshSkeleton, RealMeshes) {
  for (const auto& [name, genus] :
       std::vector<std::pair<std::string, int>>{{"3holes.off", 3}, {"fertility.off", 4}, {"decimated-knight.off", 0}}) {
    const kernel::ObstacleModel m = io::read_obstacle_model({kMeshes + name});
    ASSERT_EQ(m.solids.size(), 1u) << name;
    EXPECT_EQ(m.solids[0].h1_rank(), genus) << name;
    const topology::MeshSkeleton s = topology::mesh_skeleton(m);
    EXPECT_EQ(s.skeleton.components.size(), static_cast<std::size_t>(genus)) << name;
    expect_passed(s.solids[0]);
    std::cout << name << ": method " << s.solids[0].method << (s.solids[0].fallback.empty() ? "" : ", fallback: ")
              << s.solids[0].fallback << "\n";
  }
}

// The mean-curvature-flow route alone (--method mcf) passes every check on the solids of genus >= 1 here: the
// shipped 128-vertex torus, the genus-2 and genus-3 slabs, the trefoil tube, 3holes and fertility.  CGAL's
// contracted points leave the coarse torus (into its hole) and fertility; each skeleton vertex is placed at the
// centroid of the surface vertices that contracted into it and its neighbours, which lies on the tube's core.
TEST(MeshSkeleton, TheCurveSkeletonAlonePassesOnEverySolidOfPositiveGenus) {
  TempDir d("hsig_mesh_mcf");
  std::vector<std::pair<std::string, kernel::ObstacleModel>> models;
  models.emplace_back("data/formats/torus.off",
                      io::read_obstacle_model({std::string(HSIG_SOURCE_DIR) + "/data/formats/torus.off"}));
  for (int g : {2, 3})
    models.emplace_back("slab " + std::to_string(g),
                        roundtrip(slab_with_holes(g), d / ("slab" + std::to_string(g) + ".off")));
  models.emplace_back("trefoil tube",
                      roundtrip(tube_mesh(torus_knot(2, 3, 120, 3.0, 1.2), 0.35, 10), d / "trefoil.off"));
  for (const std::string name : {"3holes.off", "fertility.off"})
    models.emplace_back(name, io::read_obstacle_model({kMeshes + name}));
  topology::MeshSkeletonOptions flow;
  flow.method = topology::MeshSkeletonMethod::Mcf;
  for (const auto& [name, m] : models) {
    ASSERT_EQ(m.solids.size(), 1u) << name;
    const topology::MeshSkeleton f = topology::mesh_skeleton(m, flow);
    EXPECT_EQ(f.solids[0].method, "mcf") << name;
    EXPECT_EQ(f.skeleton.components.size(), static_cast<std::size_t>(m.solids[0].h1_rank())) << name;
    EXPECT_GE(m.solids[0].h1_rank(), 1) << name;
    for (const auto& c : f.solids[0].checks) EXPECT_TRUE(c.passed) << name << " " << c.name << ": " << c.detail;
  }
}

TEST(MeshSkeleton, VoxelizedSolidsHaveTheSameRankAsTheSolids) {
  // The generated solids voxelized (a voxel is occupied when it meets the solid) into grids: the grid skeleton
  // has as many cycles as the solid's rank, and all its checks pass.
  TempDir d("hsig_mesh_voxelized");
  TriangleMesh shell = solid_torus(4, 1.6, 64, 20);
  append(shell, solid_torus(4, 0.8, 64, 20));
  const std::vector<std::pair<std::string, TriangleMesh>> solids = {
      {"torus", solid_torus()},
      {"slab2", slab_with_holes(2)},
      {"slab3", slab_with_holes(3)},
      {"trefoil", tube_mesh(torus_knot(2, 3, 120, 3.0, 1.2), 0.35, 10)},
      {"ball", sphere_mesh(Eigen::Vector3d(1, 2, 3), 2, 12, 24)},
      {"shell", shell}};
  for (const auto& [name, mesh] : solids) {
    const kernel::ObstacleModel m = roundtrip(mesh, d / (name + ".off"));
    ASSERT_EQ(m.solids.size(), 1u) << name;
    Eigen::AlignedBox3d box = m.bounds;
    const double h = box.sizes().maxCoeff() / 40;
    box.min() -= Eigen::Vector3d::Constant(2 * h);
    box.max() += Eigen::Vector3d::Constant(2 * h);
    const topology::Voxelization v = topology::voxelize(m, box, h, topology::VoxelRule::Outer);
    const topology::GridSkeleton g = topology::grid_skeleton(v.grid);
    EXPECT_EQ(g.skeleton.components.size(), static_cast<std::size_t>(m.solids[0].h1_rank())) << name;
    for (const auto& c : g.report.checks)
      EXPECT_TRUE(c.passed && !c.skipped) << name << " " << c.name << ": " << c.detail;
  }
}
