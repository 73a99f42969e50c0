#include "hsig/io/polylines.hpp"

#include <iomanip>
#include <sstream>

namespace hsig::io {

std::string polylines_text(const std::vector<Polyline>& lines, bool obj) {
  std::ostringstream s;
  s << std::setprecision(17);
  std::size_t vertices = 0, edges = 0;
  bool has_t = false;
  for (const auto& l : lines) {
    vertices += l.points.size();
    edges += l.points.size() < 2 ? 0 : l.points.size() - (l.closed ? 0 : 1);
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
    std::size_t base = 0;
    for (const auto& l : lines) {
      const std::size_t n = l.points.size();
      if (n >= 2) {
        for (std::size_t i = 0; i + 1 < n; ++i) s << base + i << " " << base + i + 1 << "\n";
        if (l.closed) s << base + n - 1 << " " << base << "\n";
      }
      base += n;
    }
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
    if (l.points.size() >= 2) {
      s << "l";
      for (std::size_t i = 0; i < l.points.size(); ++i) s << " " << base + i;
      if (l.closed) s << " " << base;
      s << "\n";
    }
    base += l.points.size();
  }
  return s.str();
}

}  // namespace hsig::io
