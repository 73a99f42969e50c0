// Skeleton benchmark: the obstacle-to-skeleton stage against the least a user must compute on the same input,
// measured in the same run.
//  - Meshes: CGAL's mean-curvature-flow curve skeleton with its fundamental cycles alone (`mcf_alone`, the
//    baseline: what one gets from CGAL without hsig) against hsig's whole route (`auto`: MCF, the checks that
//    prove the loops — rank against the genus, inside, unimodular linking — and the exact fallback where a check
//    fails) and the exact route alone (`exact`: the cubical generators of an inner voxelization, with the same
//    checks).  Inputs: knotted tubes (a trefoil, genus 1) at 10^3, 10^4 and 10^5 faces; fertility (genus 4,
//    14k faces) and the decimated knight (genus 0) from data/external/meshes.
//  - Grids: GUDHI's Betti numbers of the obstacles (`gudhi_betti`, the baseline: the rank alone, no cycles)
//    against hsig's integer generators (`generators`) and its checked skeleton (`skeleton`: generators and every
//    check).  Inputs: 64^3 and 96^3 grids with rings and floor-to-ceiling pillars, and an X-Y-Z-T grid of two
//    rings moving for 24 and 32 steps (24^4 and 32^4, 2-cycles in R^4).
// Counters: faces or cells of the input, skeleton components, and peak_MB: the memory one run adds at its peak
// (measured in a forked child: its peak resident set, reset before the run, minus its resident set then).
// Run: build/bench/hsig_skeleton_bench
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>

#include "hsig/io/mesh.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/kernel/mesh.hpp"
#include "hsig/topology/cubical_homology.hpp"
#include "hsig/topology/grid_skeleton.hpp"
#include "hsig/topology/mesh_skeleton.hpp"
#include "peak_memory.hpp"

using namespace hsig;

namespace {

// A trefoil tube with about `faces` triangles (2 n m of them: n along the knot, m around it).
kernel::TriangleMesh trefoil_tube(int faces) {
  const int m = std::max(8, static_cast<int>(std::lround(std::sqrt(faces / 16.0))));
  const int n = std::max(24, faces / (2 * m));
  return kernel::tube_mesh(kernel::torus_knot(2, 3, n, 3.0, 1.2), 0.45, m);
}

const kernel::ObstacleModel& mesh_instance(int which) {
  static std::map<int, kernel::ObstacleModel> cache;
  auto it = cache.find(which);
  if (it != cache.end()) return it->second;
  kernel::ObstacleModel m;
  const std::string meshes = std::string(HSIG_SHARED_DATA) + "/meshes/";
  switch (which) {
    case 0: m = kernel::obstacle_model_of(trefoil_tube(1000), "trefoil-1k"); break;
    case 1: m = kernel::obstacle_model_of(trefoil_tube(10000), "trefoil-10k"); break;
    case 2: m = kernel::obstacle_model_of(trefoil_tube(100000), "trefoil-100k"); break;
    case 3: m = io::read_obstacle_model({meshes + "fertility.off"}); break;
    default: m = io::read_obstacle_model({meshes + "decimated-knight.off"}); break;
  }
  return cache.emplace(which, std::move(m)).first->second;
}

const char* mesh_names[] = {"trefoil_1k", "trefoil_10k", "trefoil_100k", "fertility", "knight"};
const char* mesh_methods[] = {"mcf_alone", "auto", "exact"};

// range(0): the instance; range(1): 0 MCF alone (baseline), 1 hsig auto, 2 hsig exact.
void BM_MeshSkeleton(benchmark::State& state) {
  const kernel::ObstacleModel& model = mesh_instance(static_cast<int>(state.range(0)));
  const int method = static_cast<int>(state.range(1));
  std::size_t loops = 0, faces = 0;
  bool passed = true;
  for (const auto& s : model.solids) faces += s.shells[0].mesh.faces.size();
  auto run = [&] {
    loops = 0;
    if (method == 0) {
      for (const auto& s : model.solids) loops += topology::mcf_loops(s.shells[0].mesh).size();
    } else {
      topology::MeshSkeletonOptions o;
      o.method = method == 1 ? topology::MeshSkeletonMethod::Auto : topology::MeshSkeletonMethod::Exact;
      const topology::MeshSkeleton sk = topology::mesh_skeleton(model, o);
      loops = sk.skeleton.components.size();
      passed = sk.passed();
    }
  };
  state.counters["peak_MB"] = hsig::bench::peak_extra_mb(run);
  for (auto _ : state) {
    run();
    benchmark::DoNotOptimize(loops);
  }
  state.SetLabel(std::string(mesh_names[state.range(0)]) + "/" + mesh_methods[method] + (passed ? "" : " (FAILED)"));
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["loops"] = static_cast<double>(loops);
}

// A cubic grid of side n with `rings` voxelized rings (random centres and axes) and two floor-to-ceiling pillars.
kernel::GridND rings_grid(int n, int rings) {
  kernel::GridND g;
  g.shape = {n, n, n};
  g.occupied.assign(g.size(), 0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const double R = n / 10.0, r = n / 40.0 + 0.8;
  for (int k = 0; k < rings; ++k) {
    // Centres on a jittered lattice so that rings do not touch.
    const int side = static_cast<int>(std::ceil(std::cbrt(rings)));
    const Eigen::Vector3d c((k % side + 0.5) * n / side, (k / side % side + 0.5) * n / side,
                            (k / (side * side) + 0.5) * n / side);
    Eigen::Vector3d axis(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    axis.normalize();
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const Eigen::Vector3d p = Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5) - c;
          const double h = p.dot(axis), rho = (p - h * axis).norm();
          if (std::hypot(rho - R, h) <= r) g.occupied[g.index({x, y, z})] = 1;
        }
  }
  for (int z = 0; z < n; ++z)
    for (const int px : {n / 7, 6 * n / 7})
      for (int y = n / 2 - 1; y <= n / 2 + 1; ++y)
        for (int x = px - 1; x <= px + 1; ++x) g.occupied[g.index({x, y, z})] = 1;
  return g;
}

// X-Y-Z-T: two rings moving along x for `n` steps in an n^3 box (time last).
kernel::GridND moving_rings(int n) {
  kernel::GridND g;
  g.shape = {n, n, n, n};
  g.occupied.assign(g.size(), 0);
  const double R = n / 6.0, r = 1.2;
  for (int t = 0; t < n; ++t)
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const double px = x + 0.5, py = y + 0.5, pz = z + 0.5;
          const double c1 = n * 0.3 + 0.2 * t, c2 = n * 0.7 - 0.2 * t;
          const bool a = std::hypot(std::hypot(px - c1, py - n * 0.3) - R, pz - n * 0.5) <= r;
          const bool b = std::hypot(std::hypot(px - c2, pz - n * 0.5) - R, py - n * 0.72) <= r;
          if (a || b) g.occupied[g.index({x, y, z, t})] = 1;
        }
  return g;
}

const kernel::GridND& grid_instance(int which) {
  static std::map<int, kernel::GridND> cache;
  auto it = cache.find(which);
  if (it != cache.end()) return it->second;
  kernel::GridND g = which == 0   ? rings_grid(64, 8)
                     : which == 1 ? rings_grid(96, 27)
                     : which == 2 ? moving_rings(24)
                                  : moving_rings(32);
  return cache.emplace(which, std::move(g)).first->second;
}

const char* grid_names[] = {"rings_64^3", "rings_96^3", "xyzt_24^4", "xyzt_32^4"};
const char* grid_methods[] = {"gudhi_betti", "generators", "skeleton"};

// range(0): the instance; range(1): 0 GUDHI's Betti numbers (baseline), 1 hsig's generators, 2 hsig's checked
// skeleton.
void BM_GridSkeleton(benchmark::State& state) {
  const kernel::GridND& g = grid_instance(static_cast<int>(state.range(0)));
  const int method = static_cast<int>(state.range(1));
  std::size_t components = 0;
  bool passed = true;
  auto run = [&] {
    if (method == 0) {
      const std::vector<int> b = topology::gudhi_betti_numbers(g, true);
      components = static_cast<std::size_t>(b[g.dims() - 2]);
    } else if (method == 1) {
      const topology::HomologyGenerators h =
          topology::voxel_homology(g, topology::VoxelComplex::ObstaclesWithShell, g.dims() - 2);
      components = h.cycles.size();
      state.counters["complex_cells"] = static_cast<double>(h.complex_cells);
      state.counters["reduced_cells"] = static_cast<double>(h.cells);
    } else {
      const topology::GridSkeleton sk = topology::grid_skeleton(g);
      components = sk.skeleton.components.size();
      passed = sk.report.passed();
    }
  };
  state.counters["peak_MB"] = hsig::bench::peak_extra_mb(run);
  for (auto _ : state) {
    run();
    benchmark::DoNotOptimize(components);
  }
  state.SetLabel(std::string(grid_names[state.range(0)]) + "/" + grid_methods[method] + (passed ? "" : " (FAILED)"));
  state.counters["cells"] = static_cast<double>(g.size());
  state.counters["components"] = static_cast<double>(components);
}

}  // namespace

BENCHMARK(BM_MeshSkeleton)->ArgsProduct({{0, 1, 3, 4}, {0, 1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshSkeleton)->ArgsProduct({{2}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_GridSkeleton)->ArgsProduct({{0, 2}, {0, 1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridSkeleton)->ArgsProduct({{1, 3}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
