// CGAL's mean-curvature-flow curve skeleton, in a translation unit of its own (it compiles slowly).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <boost/graph/adjacency_list.hpp>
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
    for (std::size_t v : cycle) {
      const auto& p = skeleton[v].point;
      loop.add_vertex(Eigen::Vector3d(p.x(), p.y(), p.z()));
    }
    const int m = static_cast<int>(cycle.size());
    for (int i = 0; i < m; ++i) loop.add_simplex({i, (i + 1) % m});
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace hsig::topology
