#include "hsig/io/chain_json.hpp"

#include "hsig/io/atomic_file.hpp"
#include "hsig/io/bcc.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace hsig::io {

using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& why) {
  throw InputError(source + ": " + where + ": " + why);
}

}  // namespace

Chain chain_from_json(const json& j, const std::string& source) {
  if (!j.is_object()) fail(source, "top level", "expected a JSON object");
  if (!j.contains("dimension") || !j["dimension"].is_number_integer())
    fail(source, "\"dimension\"", "missing or not an integer");
  Chain ch;
  ch.dimension = j["dimension"].get<int>();
  if (ch.dimension < 1 || ch.dimension > 16) fail(source, "\"dimension\"", "must be between 1 and 16");
  if (!j.contains("components") || !j["components"].is_array() || j["components"].empty())
    fail(source, "\"components\"", "missing, not an array, or empty");
  const auto& comps = j["components"];
  for (std::size_t ci = 0; ci < comps.size(); ++ci) {
    const auto& c = comps[ci];
    const std::string where = "components[" + std::to_string(ci) + "]";
    if (!c.is_object()) fail(source, where, "expected an object");
    Component comp;
    comp.name = c.value("name", "component" + std::to_string(ci));
    if (!c.contains("vertices") || !c["vertices"].is_array()) fail(source, where + ".vertices", "missing or not an array");
    if (!c.contains("simplices") || !c["simplices"].is_array() || c["simplices"].empty())
      fail(source, where + ".simplices", "missing, not an array, or empty");
    const auto& V = c["vertices"];
    comp.vertices.resize(ch.dimension, static_cast<Eigen::Index>(V.size()));
    for (std::size_t vi = 0; vi < V.size(); ++vi) {
      const std::string vw = where + ".vertices[" + std::to_string(vi) + "]";
      if (!V[vi].is_array() || static_cast<int>(V[vi].size()) != ch.dimension)
        fail(source, vw, "expected " + std::to_string(ch.dimension) + " coordinates");
      for (int d = 0; d < ch.dimension; ++d) {
        const auto& x = V[vi][d];
        if (x.is_null()) fail(source, vw, "coordinate " + std::to_string(d) + " is null (NaN or infinity?)");
        if (!x.is_number()) fail(source, vw, "coordinate " + std::to_string(d) + " is not a number");
        const double value = x.get<double>();
        if (!std::isfinite(value)) fail(source, vw, "coordinate " + std::to_string(d) + " is not finite");
        comp.vertices(d, static_cast<Eigen::Index>(vi)) = value;
      }
    }
    const auto& S = c["simplices"];
    for (std::size_t si = 0; si < S.size(); ++si) {
      const std::string sw = where + ".simplices[" + std::to_string(si) + "]";
      if (!S[si].is_array() || S[si].empty()) fail(source, sw, "expected a non-empty array of vertex indices");
      if (si == 0) comp.simplex_order = static_cast<int>(S[si].size());
      if (static_cast<int>(S[si].size()) != comp.simplex_order)
        fail(source, sw, "has " + std::to_string(S[si].size()) + " vertices but earlier simplices have " +
                             std::to_string(comp.simplex_order) + " (mixed simplex dimensions)");
      for (const auto& idx : S[si]) {
        if (!idx.is_number_integer()) fail(source, sw, "vertex index is not an integer");
        const long long k = idx.get<long long>();
        if (k < 0 || k >= static_cast<long long>(V.size()))
          fail(source, sw, "vertex index " + std::to_string(k) + " is outside 0.." + std::to_string(V.size() - 1));
        comp.indices.push_back(static_cast<int>(k));
      }
    }
    if (c.contains("coefficients")) {
      const auto& C = c["coefficients"];
      if (!C.is_array() || C.size() != S.size())
        fail(source, where + ".coefficients", "must be an array with one integer per simplex");
      for (const auto& x : C) {
        if (!x.is_number_integer()) fail(source, where + ".coefficients", "coefficients must be integers");
        comp.coefficients.push_back(x.get<std::int64_t>());
      }
    } else {
      comp.coefficients.assign(S.size(), 1);
    }
    ch.components.push_back(std::move(comp));
  }
  validate(ch, source);
  return ch;
}

Chain read_chain_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(path + ": invalid JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  }
  return chain_from_json(j, path);
}

json chain_to_json(const Chain& chain) {
  json j;
  j["dimension"] = chain.dimension;
  j["components"] = json::array();
  for (const auto& c : chain.components) {
    json jc;
    jc["name"] = c.name;
    jc["vertices"] = json::array();
    for (Eigen::Index v = 0; v < c.vertices.cols(); ++v) {
      json p = json::array();
      for (Eigen::Index d = 0; d < c.vertices.rows(); ++d) p.push_back(c.vertices(d, v));
      jc["vertices"].push_back(p);
    }
    jc["simplices"] = json::array();
    bool unit = true;
    for (std::size_t s = 0; s < c.simplex_count(); ++s) {
      jc["simplices"].push_back(std::vector<int>(c.simplex(s), c.simplex(s) + c.simplex_order));
      unit = unit && c.coefficients[s] == 1;
    }
    if (!unit) jc["coefficients"] = c.coefficients;
    j["components"].push_back(jc);
  }
  return j;
}

void write_chain_json(const std::string& path, const Chain& chain) {
  write_file_atomic(path, chain_to_json(chain).dump() + "\n");
}

namespace {

Chain read_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  Component lines = make_component(3, 1, "lines"), faces = make_component(3, 2, "faces");
  std::vector<Eigen::Vector3d> verts;
  std::string line;
  int lineno = 0;
  auto index = [&](const std::string& tok) {
    const long k = std::stol(tok.substr(0, tok.find('/')));
    const long n = static_cast<long>(verts.size());
    const long i = k < 0 ? n + k : k - 1;
    if (i < 0 || i >= n) throw InputError(path + ":" + std::to_string(lineno) + ": vertex index " + tok + " out of range");
    return static_cast<int>(i);
  };
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      if (!(ss >> p(0) >> p(1) >> p(2))) throw InputError(path + ":" + std::to_string(lineno) + ": bad vertex");
      verts.push_back(p);
    } else if (tag == "l" || tag == "f") {
      std::vector<int> idx;
      std::string tok;
      while (ss >> tok) idx.push_back(index(tok));
      if (tag == "l")
        for (std::size_t i = 0; i + 1 < idx.size(); ++i) lines.add_simplex({idx[i], idx[i + 1]});
      else
        for (std::size_t i = 1; i + 1 < idx.size(); ++i) faces.add_simplex({idx[0], idx[i], idx[i + 1]});
    }
  }
  Chain ch;
  ch.dimension = 3;
  for (Component* c : {&lines, &faces}) {
    if (!c->simplex_count()) continue;
    c->vertices.resize(3, static_cast<Eigen::Index>(verts.size()));
    for (std::size_t i = 0; i < verts.size(); ++i) c->vertices.col(static_cast<Eigen::Index>(i)) = verts[i];
    ch.components.push_back(*c);
  }
  if (ch.components.size() != 1)
    throw InputError(path + ": expected either polylines (l) or faces (f), found " +
                     std::to_string(ch.components.size()) + " kinds");
  validate(ch, path);
  return ch;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Chain read_chain_any(const std::string& path, int bcc_samples_per_segment) {
  if (ends_with(path, ".bcc")) {
    Chain ch;
    ch.dimension = 3;
    ch.components = read_bcc_loops(path, bcc_samples_per_segment);
    return ch;
  }
  if (ends_with(path, ".obj")) return read_obj(path);
  return read_chain_json(path);
}

}  // namespace hsig::io
