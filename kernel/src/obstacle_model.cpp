// Repairing mesh soups into solids with CGAL's Polygon Mesh Processing (one translation unit: CGAL is heavy).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "hsig/kernel/obstacle_model.hpp"

namespace hsig::kernel {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

TriangleMesh to_triangle_mesh(const Mesh& m) {
  TriangleMesh out;
  std::map<Mesh::Vertex_index, std::uint32_t> id;
  out.vertices.resize(3, static_cast<Eigen::Index>(m.number_of_vertices()));
  std::uint32_t n = 0;
  for (auto v : m.vertices()) {
    const Point& p = m.point(v);
    out.vertices.col(n) = Eigen::Vector3d(p.x(), p.y(), p.z());
    id[v] = n++;
  }
  for (auto f : m.faces()) {
    std::array<std::uint32_t, 3> tri{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) tri[k++] = id[v];
    out.faces.push_back(tri);
  }
  return out;
}

// The repaired, oriented soup of one file as one surface mesh; the defects counted into *d.
Mesh repair(const std::string& path, const TriangleMesh& soup, MeshDefects* d, const MeshRepairOptions& opt) {
  d->vertices_read += soup.vertex_count();
  d->faces_read += soup.faces.size();
  // Weld: coordinates rounded to 1e-9 of the model's size, so that vertices assimp kept apart by float noise (STL
  // facets carry their own copies) become one.  Units vary by orders of magnitude between files: the tolerance is
  // relative.
  Eigen::AlignedBox3d box;
  for (Eigen::Index v = 0; v < soup.vertices.cols(); ++v) box.extend(soup.vertices.col(v));
  const double eps = std::max(1e-300, 1e-9 * box.diagonal().norm());
  std::map<std::array<long long, 3>, std::size_t> welded;
  std::vector<Point> points;
  std::vector<std::size_t> remap(soup.vertex_count());
  for (Eigen::Index v = 0; v < soup.vertices.cols(); ++v) {
    std::array<long long, 3> key{};
    for (int c = 0; c < 3; ++c) key[c] = std::llround(soup.vertices(c, v) / eps);
    auto [it, fresh] = welded.emplace(key, points.size());
    if (fresh) points.emplace_back(soup.vertices(0, v), soup.vertices(1, v), soup.vertices(2, v));
    remap[static_cast<std::size_t>(v)] = it->second;
  }
  d->merged_vertices += soup.vertex_count() - points.size();
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(soup.faces.size());
  for (const auto& f : soup.faces) polygons.push_back({remap[f[0]], remap[f[1]], remap[f[2]]});
  const std::size_t before = polygons.size();
  PMP::repair_polygon_soup(points, polygons, CGAL::parameters::erase_all_duplicates(false));
  d->removed_faces += before - polygons.size();
  // Edges of one triangle (open) and of three or more (non-manifold), before orienting changes anything.
  std::map<std::pair<std::size_t, std::size_t>, int> edge_faces;
  for (const auto& p : polygons)
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::size_t a = p[i], b = p[(i + 1) % p.size()];
      ++edge_faces[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [e, n] : edge_faces) {
    if (n == 1) ++d->border_edges;
    if (n > 2) ++d->non_manifold_edges;
  }
  const std::size_t points_before = points.size();
  d->orientable = PMP::orient_polygon_soup(points, polygons) && d->orientable;
  d->non_manifold_vertices += points.size() - points_before;
  Mesh mesh;
  if (polygons.empty())
    throw InputError(path + ": no triangles left after removing degenerate ones (assimp reads meshes in 32-bit floats, "
                            "7 digits: a model far smaller than its distance from the origin, or below 1.2e-38, "
                            "collapses; rescale or recentre it)");
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (opt.check_self_intersections && d->border_edges == 0 && d->non_manifold_edges == 0 &&
      d->non_manifold_vertices == 0) {
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    PMP::self_intersections(mesh.faces(), mesh, std::back_inserter(pairs));
    d->self_intersections += pairs.size();
  }
  return mesh;
}

// The solids of one closed mesh: components nested by containment, outer shells outward, cavities inward.
std::vector<Solid> solids_of(Mesh mesh) {
  auto fcc = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:cc", 0).first;
  const std::size_t n = PMP::connected_components(mesh, fcc);
  std::vector<Mesh> parts(n);
  std::vector<std::map<Mesh::Vertex_index, Mesh::Vertex_index>> vmap(n);
  for (auto f : mesh.faces()) {
    const std::size_t c = fcc[f];
    std::vector<Mesh::Vertex_index> vs;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      auto it = vmap[c].find(v);
      if (it == vmap[c].end()) it = vmap[c].emplace(v, parts[c].add_vertex(mesh.point(v))).first;
      vs.push_back(it->second);
    }
    parts[c].add_face(vs);
  }
  std::vector<double> volume(n);
  for (std::size_t c = 0; c < n; ++c) volume[c] = PMP::volume(parts[c]);
  // depth[c]: how many other components contain it (a vertex of c inside them).
  std::vector<int> depth(n, 0);
  std::vector<std::vector<std::size_t>> inside_of(n);
  for (std::size_t b = 0; b < n; ++b) {
    Mesh oriented = parts[b];
    if (volume[b] < 0) PMP::reverse_face_orientations(oriented);
    const CGAL::Side_of_triangle_mesh<Mesh, K> side(oriented);
    for (std::size_t a = 0; a < n; ++a) {
      if (a == b) continue;
      const Point& p = parts[a].point(*parts[a].vertices().begin());
      if (side(p) == CGAL::ON_BOUNDED_SIDE) {
        ++depth[a];
        inside_of[a].push_back(b);
      }
    }
  }
  std::vector<Solid> solids;
  std::vector<long> solid_of(n, -1);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return depth[x] != depth[y] ? depth[x] < depth[y] : std::abs(volume[x]) > std::abs(volume[y]);
  });
  auto shell_of = [&](std::size_t c, bool cavity) {
    Shell s;
    Mesh m = parts[c];
    const bool outward = volume[c] > 0;
    if (outward == cavity) PMP::reverse_face_orientations(m);
    s.mesh = to_triangle_mesh(m);
    s.genus = static_cast<int>((2 - kernel::euler_characteristic(s.mesh)) / 2);
    s.cavity = cavity;
    s.volume = cavity ? -std::abs(volume[c]) : std::abs(volume[c]);
    return s;
  };
  for (std::size_t c : order) {
    if (depth[c] % 2 == 0) {
      solid_of[c] = static_cast<long>(solids.size());
      solids.push_back(Solid{{shell_of(c, false)}});
    } else {
      // The cavity belongs to the innermost outer shell containing it (depth one less).
      std::size_t host = n;
      for (std::size_t b : inside_of[c])
        if (depth[b] == depth[c] - 1) host = b;
      if (host == n || solid_of[host] < 0) throw std::logic_error("mesh nesting: a cavity without its solid");
      solids[static_cast<std::size_t>(solid_of[host])].shells.push_back(shell_of(c, true));
    }
  }
  return solids;
}

}  // namespace

bool MeshDefects::usable() const {
  return border_edges == 0 && non_manifold_edges == 0 && non_manifold_vertices == 0 && self_intersections == 0 &&
         orientable;
}

std::string MeshDefects::summary() const {
  std::string s;
  auto add = [&](std::size_t n, const std::string& what) {
    if (n) s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + what;
  };
  add(border_edges, "border edges (the mesh is open)");
  add(non_manifold_edges, "non-manifold edges (three or more triangles)");
  add(non_manifold_vertices, "non-manifold vertices");
  add(self_intersections, "pairs of self-intersecting triangles");
  if (!orientable) s += std::string(s.empty() ? "" : ", ") + "not orientable";
  return s.empty() ? "no defects" : s;
}

int Solid::h1_rank() const {
  int g = 0;
  for (const auto& s : shells) g += s.genus;
  return g;
}

void add_soup(ObstacleModel& model, const std::string& name, const TriangleMesh& soup, std::size_t other,
              const MeshRepairOptions& opt) {
  MeshDefects d;
  d.other_primitives = other;
  const Mesh mesh = repair(name, soup, &d, opt);
  if (!d.usable()) throw InputError(name + ": not a closed solid: " + d.summary());
  for (auto& s : solids_of(mesh)) {
    for (const auto& shell : s.shells)
      for (Eigen::Index v = 0; v < shell.mesh.vertices.cols(); ++v) model.bounds.extend(shell.mesh.vertices.col(v));
    model.solids.push_back(std::move(s));
  }
  model.defects.vertices_read += d.vertices_read;
  model.defects.faces_read += d.faces_read;
  model.defects.other_primitives += d.other_primitives;
  model.defects.merged_vertices += d.merged_vertices;
  model.defects.removed_faces += d.removed_faces;
}

ObstacleModel obstacle_model_of(const TriangleMesh& soup, const std::string& name, const MeshRepairOptions& opt) {
  if (soup.faces.empty()) throw InputError(name + ": no triangles");
  for (Eigen::Index v = 0; v < soup.vertices.cols(); ++v)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(soup.vertices(c, v)))
        throw InputError(name + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    for (const auto i : soup.faces[f])
      if (i >= soup.vertex_count())
        throw InputError(name + ": triangle " + std::to_string(f) + " names vertex " + std::to_string(i) + " of " +
                         std::to_string(soup.vertex_count()));
  ObstacleModel model;
  model.sources = {name};
  add_soup(model, name, soup, 0, opt);
  return model;
}

}  // namespace hsig::kernel
