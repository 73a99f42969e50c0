#include "hsig/io/grid_nd.hpp"

#include "hsig/io/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace hsig::io {

namespace {

nlohmann::json parse_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": invalid JSON at byte " + std::to_string(e.byte));
  }
}

}  // namespace

search::GridND read_grid_json(const std::string& path) {
  const nlohmann::json j = parse_json_file(path);
  search::GridND g;
  if (!j.contains("shape") || !j["shape"].is_array() || j["shape"].size() < 2)
    throw InputError(path + ": \"shape\" must list at least two axis lengths");
  for (const auto& n : j["shape"]) {
    if (!n.is_number_integer() || n.get<long long>() < 1) throw InputError(path + ": \"shape\" entries must be positive integers");
    g.shape.push_back(n.get<int>());
  }
  const std::size_t total = g.size();
  if (total > 400000000) throw InputError(path + ": grid has too many cells");
  g.occupied.assign(total, 0);
  const int D = static_cast<int>(g.shape.size());
  if (j.contains("occupied")) {
    const auto& occ = j["occupied"];
    if (!occ.is_array()) throw InputError(path + ": \"occupied\" must be an array of cells");
    for (std::size_t k = 0; k < occ.size(); ++k) {
      const auto& c = occ[k];
      if (!c.is_array() || static_cast<int>(c.size()) != D)
        throw InputError(path + ": occupied[" + std::to_string(k) + "] must have " + std::to_string(D) + " indices");
      std::size_t idx = 0, stride = 1;
      for (int d = 0; d < D; ++d) {
        if (!c[d].is_number_integer() || c[d].get<long long>() < 0 || c[d].get<long long>() >= g.shape[d])
          throw InputError(path + ": occupied[" + std::to_string(k) + "] index " + std::to_string(d) + " is outside 0.." +
                           std::to_string(g.shape[d] - 1));
        idx += stride * c[d].get<std::size_t>();
        stride *= static_cast<std::size_t>(g.shape[d]);
      }
      g.occupied[idx] = 1;
    }
  } else if (j.contains("runs")) {
    std::size_t pos = 0;
    bool occupied = false;
    for (const auto& r : j["runs"]) {
      if (!r.is_number_integer() || r.get<long long>() < 0) throw InputError(path + ": \"runs\" must be counts");
      const std::size_t n = r.get<std::size_t>();
      if (pos + n > total) throw InputError(path + ": \"runs\" cover more cells than the shape has");
      if (occupied) std::fill(g.occupied.begin() + pos, g.occupied.begin() + pos + n, 1);
      pos += n;
      occupied = !occupied;
    }
    if (pos != total) throw InputError(path + ": \"runs\" cover " + std::to_string(pos) + " of " + std::to_string(total) + " cells");
  } else {
    throw InputError(path + ": needs \"occupied\" or \"runs\"");
  }
  return g;
}

search::GridND read_moving_obstacles_json(const std::string& path) {
  const nlohmann::json j = parse_json_file(path);
  if (!j.contains("space") || !j["space"].is_array() || j["space"].size() < 1 || j["space"].size() > 3)
    throw InputError(path + ": \"space\" must list 1 to 3 axis lengths");
  if (!j.contains("steps") || !j["steps"].is_number_integer() || j["steps"].get<int>() < 2)
    throw InputError(path + ": \"steps\" must be an integer >= 2");
  search::GridND g;
  for (const auto& n : j["space"]) {
    if (!n.is_number_integer() || n.get<int>() < 1) throw InputError(path + ": \"space\" entries must be positive integers");
    g.shape.push_back(n.get<int>());
  }
  const int S = static_cast<int>(g.shape.size()), T = j["steps"].get<int>();
  g.shape.push_back(T);
  if (g.size() > 400000000) throw InputError(path + ": space-time grid has too many cells");
  g.occupied.assign(g.size(), 0);
  auto cell_of = [&](const nlohmann::json& c, const std::string& where) {
    if (!c.is_array() || static_cast<int>(c.size()) != S) throw InputError(path + ": " + where + " must have " + std::to_string(S) + " indices");
    std::vector<int> v;
    for (const auto& x : c) {
      if (!x.is_number_integer()) throw InputError(path + ": " + where + " indices must be integers");
      v.push_back(x.get<int>());
    }
    return v;
  };
  auto mark = [&](std::vector<int> c, int t) {
    for (int d = 0; d < S; ++d)
      if (c[d] < 0 || c[d] >= g.shape[d]) return;  // moved out of the space
    c.push_back(t);
    g.occupied[g.index(c)] = 1;
  };
  if (j.contains("static"))
    for (std::size_t k = 0; k < j["static"].size(); ++k) {
      const auto c = cell_of(j["static"][k], "static[" + std::to_string(k) + "]");
      for (int t = 0; t < T; ++t) mark(c, t);
    }
  if (j.contains("moving"))
    for (std::size_t m = 0; m < j["moving"].size(); ++m) {
      const auto& o = j["moving"][m];
      const std::string where = "moving[" + std::to_string(m) + "]";
      if (!o.contains("cells") || !o.contains("velocity")) throw InputError(path + ": " + where + " needs cells and velocity");
      const auto vel = cell_of(o["velocity"], where + ".velocity");
      for (std::size_t k = 0; k < o["cells"].size(); ++k) {
        const auto c = cell_of(o["cells"][k], where + ".cells[" + std::to_string(k) + "]");
        for (int t = 0; t < T; ++t) {
          std::vector<int> p = c;
          for (int d = 0; d < S; ++d) p[d] += vel[d] * t;
          mark(p, t);
        }
      }
    }
  return g;
}

void write_polylines(const std::string& path, const std::vector<std::vector<std::vector<double>>>& paths) {
  const bool ply = path.size() > 4 && path.compare(path.size() - 4, 4, ".ply") == 0;
  std::ostringstream s;
  std::size_t vertices = 0, edges = 0;
  for (const auto& p : paths) {
    vertices += p.size();
    edges += p.empty() ? 0 : p.size() - 1;
  }
  const bool has_t = !paths.empty() && !paths[0].empty() && paths[0][0].size() >= 4;
  auto coord = [](const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : 0.0; };
  if (ply) {
    s << "ply\nformat ascii 1.0\nelement vertex " << vertices << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (has_t) s << "property float t\n";
    s << "property int path\nelement edge " << edges << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
    for (std::size_t k = 0; k < paths.size(); ++k)
      for (const auto& v : paths[k]) {
        s << coord(v, 0) << " " << coord(v, 1) << " " << coord(v, 2);
        if (has_t) s << " " << coord(v, 3);
        s << " " << k << "\n";
      }
    std::size_t base = 0;
    for (const auto& p : paths) {
      for (std::size_t i = 0; i + 1 < p.size(); ++i) s << base + i << " " << base + i + 1 << "\n";
      base += p.size();
    }
  } else {
    s << "# hsig paths: one polyline (object) per homology class" << (has_t ? "; t of each vertex in a comment" : "")
      << "\n";
    std::size_t base = 1;
    for (std::size_t k = 0; k < paths.size(); ++k) {
      s << "o class" << k + 1 << "\n";
      for (const auto& v : paths[k]) {
        s << "v " << coord(v, 0) << " " << coord(v, 1) << " " << coord(v, 2);
        if (has_t) s << " # t " << coord(v, 3);
        s << "\n";
      }
      s << "l";
      for (std::size_t i = 0; i < paths[k].size(); ++i) s << " " << base + i;
      s << "\n";
      base += paths[k].size();
    }
  }
  write_file_atomic(path, s.str());
}

}  // namespace hsig::io
