#include "hsig/io/polylines.hpp"

#include <iomanip>
#include <sstream>
#include <unordered_map>

#include "hsig/kernel/errors.hpp"

namespace hsig::io {

namespace {

// What the polyline writers share, for Polyline and ScenePolyline alike (`points`, `closed`).
template <class Line>
std::size_t edge_count(const std::vector<Line>& lines) {
  std::size_t edges = 0;
  for (const auto& l : lines) edges += l.points.size() < 2 ? 0 : l.points.size() - (l.closed ? 0 : 1);
  return edges;
}

// The PLY edges of the lines, whose vertices are numbered from `base` in order.
template <class Line>
void ply_edges(std::ostream& s, const std::vector<Line>& lines, std::size_t base) {
  for (const auto& l : lines) {
    const std::size_t n = l.points.size();
    if (n >= 2) {
      for (std::size_t i = 0; i + 1 < n; ++i) s << base + i << " " << base + i + 1 << "\n";
      if (l.closed) s << base + n - 1 << " " << base << "\n";
    }
    base += n;
  }
}

// The OBJ `l` line of a polyline of n vertices numbered from `base` (nothing below two vertices).
void obj_line(std::ostream& s, std::size_t n, bool closed, std::size_t base) {
  if (n < 2) return;
  s << "l";
  for (std::size_t i = 0; i < n; ++i) s << " " << base + i;
  if (closed) s << " " << base;
  s << "\n";
}

}  // namespace

std::string polylines_text(const std::vector<Polyline>& lines, bool obj) {
  std::ostringstream s;
  s << std::setprecision(17);
  std::size_t vertices = 0;
  const std::size_t edges = edge_count(lines);
  bool has_t = false;
  for (const auto& l : lines) {
    vertices += l.points.size();
    for (const auto& p : l.points) has_t = has_t || p.size() >= 4;
  }
  auto coord = [](const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : 0.0; };
  if (!obj) {
    s << "ply\nformat ascii 1.0\ncomment hsig polylines\nelement vertex " << vertices
      << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (has_t) s << "property float t\n";
    s << "property int path\nelement edge " << edges << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
    for (std::size_t k = 0; k < lines.size(); ++k)
      for (const auto& v : lines[k].points) {
        s << coord(v, 0) << " " << coord(v, 1) << " " << coord(v, 2);
        if (has_t) s << " " << coord(v, 3);
        s << " " << k << "\n";
      }
    ply_edges(s, lines, 0);
    return s.str();
  }
  s << "# hsig polylines: one object per polyline" << (has_t ? "; t of each vertex in a comment" : "") << "\n";
  std::size_t base = 1;
  for (const auto& l : lines) {
    s << "o " << (l.name.empty() ? "polyline" : l.name) << "\n";
    for (const auto& v : l.points) {
      s << "v " << coord(v, 0) << " " << coord(v, 1) << " " << coord(v, 2);
      if (has_t) s << " # t " << coord(v, 3);
      s << "\n";
    }
    obj_line(s, l.points.size(), l.closed, base);
    base += l.points.size();
  }
  return s.str();
}

std::vector<std::array<std::array<int, 3>, 4>> voxel_boundary_quads(const std::vector<int>& shape,
                                                                    const std::vector<std::uint8_t>& occupied) {
  std::vector<std::array<std::array<int, 3>, 4>> quads;
  if (shape.size() != 3) throw kernel::InputError("voxel_boundary_quads: a scene is 3-dimensional");
  const int n[3] = {shape[0], shape[1], shape[2]};
  auto occ = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= n[0] || y >= n[1] || z >= n[2]) return false;
    return occupied[(static_cast<std::size_t>(z) * n[1] + y) * n[0] + x] != 0;
  };
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        if (!occ(x, y, z)) continue;
        const int c[3] = {x, y, z};
        for (int axis = 0; axis < 3; ++axis)
          for (int side : {-1, 1}) {
            int m[3] = {x, y, z};
            m[axis] += side;
            if (occ(m[0], m[1], m[2])) continue;
            if (quads.size() == kMaxSceneQuads)
              throw kernel::LimitExceeded("the obstacles' surface has more than " + std::to_string(kMaxSceneQuads) +
                                          " voxel faces (the limit of a scene file)");
            // The face at c[axis] + (side > 0); its corners in the plane of the other two axes, ordered so that
            // (u, v) then the normal make a right-handed frame for side +1, reversed for side -1.
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            std::array<std::array<int, 3>, 4> q;
            const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
            for (int k = 0; k < 4; ++k) {
              const int kk = side > 0 ? k : 3 - k;
              q[k][axis] = c[axis] + (side > 0);
              q[k][u] = c[u] + du[kk];
              q[k][v] = c[v] + dv[kk];
            }
            quads.push_back(q);
          }
      }
  return quads;
}

std::string scene_text(const Scene3D& sc, bool obj) {
  const auto quads = voxel_boundary_quads(sc.shape, sc.occupied);
  // Lattice corners once each: (nx + 1)(ny + 1) per layer.
  std::unordered_map<std::uint64_t, std::size_t> corner_index;
  std::vector<std::array<int, 3>> corners;
  std::vector<std::array<std::size_t, 4>> faces;
  faces.reserve(quads.size());
  for (const auto& q : quads) {
    std::array<std::size_t, 4> f;
    for (int k = 0; k < 4; ++k) {
      const std::uint64_t key = (static_cast<std::uint64_t>(q[k][2]) << 42) |
                                (static_cast<std::uint64_t>(q[k][1]) << 21) | static_cast<std::uint64_t>(q[k][0]);
      const auto [it, fresh] = corner_index.emplace(key, corners.size());
      if (fresh) corners.push_back(q[k]);
      f[k] = it->second;
    }
    faces.push_back(f);
  }
  std::size_t line_vertices = 0;
  for (const auto& l : sc.lines) line_vertices += l.points.size();
  const std::size_t line_edges = edge_count(sc.lines);
  std::ostringstream s;
  s << std::setprecision(10);
  auto world = [&](const std::array<int, 3>& c, int d) { return sc.origin[d] + c[d] * sc.voxel; };
  auto rgb = [](const std::array<std::uint8_t, 3>& c, double scale) {
    std::ostringstream t;
    t << c[0] * scale << " " << c[1] * scale << " " << c[2] * scale;
    return t.str();
  };
  if (!obj) {
    s << "ply\nformat ascii 1.0\ncomment hsig scene: obstacle voxels' surface, then polylines\nelement vertex "
      << corners.size() + line_vertices
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
         "property uchar blue\nelement face "
      << faces.size() << "\nproperty list uchar int vertex_indices\nelement edge " << line_edges
      << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
    for (const auto& c : corners)
      s << world(c, 0) << " " << world(c, 1) << " " << world(c, 2) << " " << rgb(sc.obstacle_colour, 1) << "\n";
    for (const auto& l : sc.lines)
      for (const auto& p : l.points) s << p[0] << " " << p[1] << " " << p[2] << " " << rgb(l.colour, 1) << "\n";
    for (const auto& f : faces) s << "4 " << f[0] << " " << f[1] << " " << f[2] << " " << f[3] << "\n";
    ply_edges(s, sc.lines, corners.size());
    return s.str();
  }
  s << "# hsig scene: vertex colours (r g b in [0, 1]) after the coordinates, as MeshLab reads them\no obstacles\n";
  for (const auto& c : corners)
    s << "v " << world(c, 0) << " " << world(c, 1) << " " << world(c, 2) << " " << rgb(sc.obstacle_colour, 1 / 255.0)
      << "\n";
  for (const auto& f : faces) s << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << " " << f[3] + 1 << "\n";
  std::size_t base = corners.size() + 1;
  for (const auto& l : sc.lines) {
    s << "o " << (l.name.empty() ? "polyline" : l.name) << "\n";
    for (const auto& p : l.points)
      s << "v " << p[0] << " " << p[1] << " " << p[2] << " " << rgb(l.colour, 1 / 255.0) << "\n";
    obj_line(s, l.points.size(), l.closed, base);
    base += l.points.size();
  }
  return s.str();
}

}  // namespace hsig::io
