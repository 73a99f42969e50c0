// CGAL's mean-curvature-flow curve skeleton, in a translation unit of its own (it compiles slowly).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <cmath>
#include <vector>

#include "hsig/topology/mesh_skeleton.hpp"

namespace hsig::topology {

std::vector<kernel::Component> mcf_loops(const kernel::TriangleMesh& surface) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<Mesh>;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vs;
  for (Eigen::Index v = 0; v < surface.vertices.cols(); ++v)
    vs.push_back(mesh.add_vertex(K::Point_3(surface.vertices(0, v), surface.vertices(1, v), surface.vertices(2, v))));
  for (const auto& f : surface.faces)
    if (mesh.add_face(vs[f[0]], vs[f[1]], vs[f[2]]) == Mesh::null_face())
      throw kernel::InputError("mcf_loops: the surface is not a manifold triangle mesh");
  // MCF needs one closed triangle component (it can crash otherwise): check first.
  if (!CGAL::is_closed(mesh)) throw kernel::InputError("mcf_loops: the surface is not closed");
  auto fcc = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:cc", 0).first;
  if (CGAL::Polygon_mesh_processing::connected_components(mesh, fcc) != 1)
    throw kernel::InputError("mcf_loops: the surface has several components");
  // The flow and its correspondence need a surface sampled finely enough: a coarse mesh (a box-shaped slab of a few
  // large faces) is remeshed isotropically first, to edges of at most 1/48 of its box's diagonal.
  {
    double longest = 0;
    for (const auto e : mesh.edges())
      longest = std::max(longest, std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(mesh.halfedge(e))),
                                                                   mesh.point(mesh.target(mesh.halfedge(e))))));
    const auto box = CGAL::Polygon_mesh_processing::bbox(mesh);
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
    const double target = diagonal / 48;
    if (longest > 2 * target) {
      CGAL::Polygon_mesh_processing::split_long_edges(edges(mesh), target, mesh);
      CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(mesh), target, mesh,
                                                         CGAL::parameters::number_of_iterations(3));
    }
  }
  Skeletonization::Skeleton skeleton;
  CGAL::extract_mean_curvature_flow_skeleton(mesh, skeleton);
  // Fundamental cycles of the skeleton graph: a BFS tree, and each non-tree edge closed through the tree.
  const std::size_t n = boost::num_vertices(skeleton);
  std::vector<std::size_t> parent(n, n), depth(n, 0);
  std::vector<bool> seen(n, false);
  std::vector<std::pair<std::size_t, std::size_t>> non_tree;
  for (std::size_t r = 0; r < n; ++r) {
    if (seen[r]) continue;
    seen[r] = true;
    std::vector<std::size_t> queue{r};
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const std::size_t x = queue[q];
      for (auto [e, end] = boost::out_edges(x, skeleton); e != end; ++e) {
        const std::size_t y = boost::target(*e, skeleton);
        if (!seen[y]) {
          seen[y] = true;
          parent[y] = x;
          depth[y] = depth[x] + 1;
          queue.push_back(y);
        } else if (parent[x] != y && x < y) {
          non_tree.emplace_back(x, y);
        }
      }
    }
  }
  // Where a skeleton vertex lies.  CGAL's contracted point can leave the solid: on a coarse mesh the flow shrinks
  // the whole surface before it collapses it (on the 128-vertex torus of data/formats all of them end in its hole).
  // The surface vertices that contracted into a skeleton vertex and its graph neighbours (CGAL's correspondence)
  // ring the tube's cross-section, and their centroid lies on the tube's core; near a corner of a hole the
  // vertex's own correspondents may do better, and on some solids the contracted point itself.  The first of these
  // three candidates strictly inside the surface is taken (the pooled centroid when none is: the checks then say
  // so).
  const CGAL::Side_of_triangle_mesh<Mesh, K> side(mesh);
  auto centroid = [&](std::size_t v, bool with_neighbours, Eigen::Vector3d& out) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    auto add = [&](std::size_t w) {
      for (const auto vd : skeleton[w].vertices) {
        const auto& p = mesh.point(vd);
        sum += Eigen::Vector3d(p.x(), p.y(), p.z());
        ++count;
      }
    };
    add(v);
    if (with_neighbours)
      for (auto [e, end] = boost::out_edges(v, skeleton); e != end; ++e) add(boost::target(*e, skeleton));
    if (count) out = sum / static_cast<double>(count);
    return count > 0;
  };
  auto position = [&](std::size_t v) -> Eigen::Vector3d {
    std::vector<Eigen::Vector3d> candidates;
    Eigen::Vector3d c;
    if (centroid(v, true, c)) candidates.push_back(c);
    if (centroid(v, false, c)) candidates.push_back(c);
    const auto& p = skeleton[v].point;
    candidates.emplace_back(p.x(), p.y(), p.z());
    for (const auto& q : candidates)
      if (side(K::Point_3(q.x(), q.y(), q.z())) == CGAL::ON_BOUNDED_SIDE) return q;
    return candidates.front();
  };
  std::vector<kernel::Component> loops;
  for (const auto& [a0, b0] : non_tree) {
    // The cycle a -> ... -> lca <- ... <- b, closed by the edge b -> a.
    std::vector<std::size_t> up_a{a0}, up_b{b0};
    std::size_t a = a0, b = b0;
    while (depth[a] > depth[b]) up_a.push_back(a = parent[a]);
    while (depth[b] > depth[a]) up_b.push_back(b = parent[b]);
    while (a != b) {
      up_a.push_back(a = parent[a]);
      up_b.push_back(b = parent[b]);
    }
    std::vector<std::size_t> cycle(up_a.begin(), up_a.end());
    for (auto it = up_b.rbegin() + 1; it != up_b.rend(); ++it) cycle.push_back(*it);
    kernel::Component loop = kernel::make_component(3, 1, "loop" + std::to_string(loops.size()));
    for (std::size_t v : cycle) loop.add_vertex(position(v));
    const int m = static_cast<int>(cycle.size());
    for (int i = 0; i < m; ++i) loop.add_simplex({i, (i + 1) % m});
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace hsig::topology
