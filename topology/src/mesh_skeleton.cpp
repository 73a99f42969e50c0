#include "hsig/topology/mesh_skeleton.hpp"

#include <cmath>
#include <functional>

#include "hsig/topology/grid_skeleton.hpp"

namespace hsig::topology {

namespace {

// Cell units of a voxelization to world units.
kernel::Component to_world(kernel::Component c, const Voxelization& vx) {
  for (Eigen::Index v = 0; v < c.vertices.cols(); ++v)
    c.vertices.col(v) = vx.origin + vx.size * c.vertices.col(v).head<3>();
  return c;
}

// Loops around a solid in the free space of its outer voxelization (none of their points meets the solid), at the
// coarsest voxel size from `size` down (halving, `refinements` times at most) where the voxelized free space has
// the solid's rank: a coarse outer voxelization can close thin gaps and add loops that the solid does not have.
std::vector<kernel::Component> free_test_loops(const kernel::ObstacleModel& solid,
                                               const std::function<Eigen::AlignedBox3d(double)>& box_at, double size,
                                               int rank, int refinements, const CubicalOptions& cubical) {
  std::vector<kernel::Component> loops;
  if (rank == 0) return loops;  // a solid without holes: no loop to link, nothing to compute
  for (int r = 0; r <= refinements; ++r, size /= 2) {
    const Voxelization outer = voxelize(solid, box_at(size), size, VoxelRule::Outer);
    HomologyGenerators h = voxel_homology(outer.grid, VoxelComplex::FreeSpace, 1, cubical);
    loops.clear();
    for (auto& c : h.cycles) loops.push_back(to_world(std::move(c), outer));
    if (static_cast<int>(loops.size()) == rank) break;
  }
  return loops;
}

// The three checks of one solid's loops: their number, that they lie inside, and a unimodular linking matrix
// against loops of the free space around it.
std::vector<SkeletonCheck> check_loops(const kernel::ObstacleModel& solid, int rank, const kernel::Chain& loops,
                                       const std::vector<kernel::Component>& tests) {
  std::vector<SkeletonCheck> checks;
  checks.push_back(
      {"rank-genus", static_cast<int>(loops.components.size()) == rank, false,
       std::to_string(loops.components.size()) + " loops; the sum of the shells' genera is " + std::to_string(rank)});
  std::vector<Eigen::Vector3d> samples;
  for (const auto& c : loops.components) {
    for (Eigen::Index v = 0; v < c.vertices.cols(); ++v) samples.push_back(c.vertices.col(v));
    for (std::size_t s = 0; s < c.simplex_count(); ++s)
      samples.push_back(0.5 * (c.vertices.col(c.simplex(s)[0]) + c.vertices.col(c.simplex(s)[1])));
  }
  const std::vector<bool> in = inside_solids(solid, samples);
  std::size_t outside = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < in.size(); ++i)
    if (!in[i] && outside++ == 0) first = i;
  SkeletonCheck inside{"inside", outside == 0, false, ""};
  if (outside)
    inside.detail = std::to_string(outside) + " of " + std::to_string(samples.size()) +
                    " loop points lie outside the solid, e.g. (" + std::to_string(samples[first].x()) + ", " +
                    std::to_string(samples[first].y()) + ", " + std::to_string(samples[first].z()) + ")";
  else
    inside.detail = std::to_string(samples.size()) + " loop points inside the solid";
  checks.push_back(inside);
  SkeletonCheck link{"linking-unimodular", false, false, ""};
  if (rank == 0 && loops.components.empty()) {
    link.passed = true;
    link.detail = "no loops (the solid has no holes: nothing to link)";
  } else if (static_cast<int>(tests.size()) != rank) {
    link.skipped = true;
    link.detail = "skipped: the voxelized free space has " + std::to_string(tests.size()) + " loops for rank " +
                  std::to_string(rank);
  } else if (tests.size() != loops.components.size()) {
    link.detail = std::to_string(tests.size()) + " free-space loops for " + std::to_string(loops.components.size()) +
                  " skeleton loops";
  } else if (tests.empty()) {
    link.passed = true;
    link.detail = "no loops (nothing to link)";
  } else {
    const long long det = integer_determinant(linking_numbers(tests, loops));
    link.passed = det == 1;
    link.detail = "|det| of the " + std::to_string(tests.size()) + " x " + std::to_string(tests.size()) +
                  " linking matrix against loops around the solid = " + std::to_string(det);
  }
  checks.push_back(link);
  return checks;
}

bool all_passed(const std::vector<SkeletonCheck>& checks) {
  for (const auto& c : checks)
    if (!c.skipped && !c.passed) return false;
  return true;
}

std::string failures(const std::vector<SkeletonCheck>& checks) {
  std::string s;
  for (const auto& c : checks)
    if (!c.skipped && !c.passed) s += (s.empty() ? "" : "; ") + c.name + ": " + c.detail;
  return s;
}

}  // namespace

bool MeshSkeleton::passed() const {
  for (const auto& s : solids)
    if (!all_passed(s.checks)) return false;
  return true;
}

MeshSkeleton mesh_skeleton(const kernel::ObstacleModel& model, const MeshSkeletonOptions& opt) {
  MeshSkeleton out;
  out.skeleton.dimension = 3;
  for (std::size_t i = 0; i < model.solids.size(); ++i) {
    const kernel::Solid& solid = model.solids[i];
    kernel::ObstacleModel alone;
    alone.sources = model.sources;
    alone.solids = {solid};
    for (const auto& sh : solid.shells)
      for (Eigen::Index v = 0; v < sh.mesh.vertices.cols(); ++v) alone.bounds.extend(sh.mesh.vertices.col(v));
    SolidSkeleton rep;
    rep.h1_rank = solid.h1_rank();
    rep.shells = static_cast<int>(solid.shells.size());
    const double side = alone.bounds.sizes().maxCoeff();
    double h = side / std::max(4, opt.voxels_across);
    auto box_at = [&](double size) {
      Eigen::AlignedBox3d b = alone.bounds;
      b.min() -= Eigen::Vector3d::Constant(2 * size);
      b.max() += Eigen::Vector3d::Constant(2 * size);
      return b;
    };
    auto say = [&](const std::string& s) {
      if (opt.progress) opt.progress("solid " + std::to_string(i) + ": " + s);
    };
    // One attempt: loops, the checks they passed or failed, the voxel size the checks used.
    struct Attempt {
      kernel::Chain loops{3, {}};
      std::vector<SkeletonCheck> checks;
      double voxel_size = 0;
      std::string error;  // the route could not produce loops at all
      bool passed() const { return error.empty() && all_passed(checks); }
      std::string why() const { return error.empty() ? failures(checks) : error; }
    };
    auto curve_skeleton = [&] {
      Attempt a;
      say("mean-curvature flow skeleton");
      try {
        a.loops.components = mcf_loops(solid.shells[0].mesh);
      } catch (const kernel::InputError& e) {
        a.error = e.what();
        return a;
      }
      say("checking " + std::to_string(a.loops.components.size()) + " loops");
      a.checks = check_loops(alone, rep.h1_rank, a.loops,
                             free_test_loops(alone, box_at, h, rep.h1_rank, opt.refinements, opt.cubical));
      a.voxel_size = h;
      return a;
    };
    // The exact route: cubical generators of an inner voxelization, refined until its rank is the solid's.
    auto exact_route = [&] {
      Attempt a;
      double size = h;
      for (int r = 0; r <= opt.refinements; ++r, size /= 2) {
        say("exact route, voxel size " + std::to_string(size));
        const Voxelization inner = voxelize(alone, box_at(size), size, VoxelRule::Inner);
        GridSkeletonOptions go;
        go.check = false;
        go.checks.shell = false;
        go.checks.cubical = opt.cubical;
        GridSkeleton gs = grid_skeleton(inner.grid, go);
        a.loops.components.clear();
        for (auto& c : gs.skeleton.components) a.loops.components.push_back(to_world(std::move(c), inner));
        if (static_cast<int>(a.loops.components.size()) != rep.h1_rank && r < opt.refinements) continue;
        a.checks = check_loops(alone, rep.h1_rank, a.loops,
                               free_test_loops(alone, box_at, size, rep.h1_rank, opt.refinements, opt.cubical));
        a.voxel_size = size;
        if (a.passed()) break;
      }
      return a;
    };
    // Auto takes the exact route first — always inside, never fooled by shells, and faster than the flow beyond a
    // few thousand faces (bench/bench_skeleton.cpp) — and the curve skeleton where the voxels cannot resolve the
    // solid (features thinner than the finest voxel).
    Attempt kept;
    if (opt.method == MeshSkeletonMethod::Mcf) {
      kept = curve_skeleton();
      if (!kept.error.empty()) throw kernel::InputError(kept.error);
      rep.method = "mcf";
    } else {
      kept = exact_route();
      rep.method = "exact";
      if (!kept.passed() && opt.method == MeshSkeletonMethod::Auto) {
        const std::string why = kept.why();
        Attempt flow = curve_skeleton();
        if (flow.passed()) {
          kept = std::move(flow);
          rep.method = "mcf";
          rep.fallback = "the exact route failed: " + why;
        }
      }
    }
    rep.checks = kept.checks;
    rep.voxel_size = kept.voxel_size;
    rep.loops = kept.loops.components.size();
    for (std::size_t j = 0; j < kept.loops.components.size(); ++j) {
      kept.loops.components[j].name = "solid" + std::to_string(i) + ".loop" + std::to_string(j);
      out.skeleton.components.push_back(std::move(kept.loops.components[j]));
    }
    out.solids.push_back(std::move(rep));
  }
  return out;
}

}  // namespace hsig::topology
