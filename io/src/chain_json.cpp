#include "hsig/io/chain_json.hpp"

#include <charconv>
#include <string_view>

#include "hsig/io/detail/json_read.hpp"

namespace hsig::io {

using kernel::Chain;
using kernel::Component;
using kernel::InputError;
using nlohmann::json;

Chain chain_from_json(const json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(source + ": top level: expected a JSON object");
  if (!j.contains("dimension")) throw InputError(source + ": \"dimension\": missing");
  Chain ch;
  ch.dimension = static_cast<int>(detail::json_integer(j["dimension"], source, "\"dimension\"", 1, 16));
  const json& comps = detail::json_array(j, "components", source, "top level");
  for (std::size_t ci = 0; ci < comps.size(); ++ci) {
    const auto& c = comps[ci];
    const std::string where = "components[" + std::to_string(ci) + "]";
    if (!c.is_object()) throw InputError(source + ": " + where + ": expected an object");
    Component comp;
    comp.name = "component" + std::to_string(ci);
    if (c.contains("name")) {
      if (!c["name"].is_string()) throw InputError(source + ": " + where + ".name: expected a string");
      comp.name = c["name"].get<std::string>();
    }
    const json& V = detail::json_array(c, "vertices", source, where);
    const json& S = detail::json_array(c, "simplices", source, where);
    if (S.empty()) throw InputError(source + ": " + where + ".simplices: empty");
    comp.vertices.resize(ch.dimension, static_cast<Eigen::Index>(V.size()));
    for (std::size_t vi = 0; vi < V.size(); ++vi) {
      const std::string vw = where + ".vertices[" + std::to_string(vi) + "]";
      if (!V[vi].is_array() || static_cast<int>(V[vi].size()) != ch.dimension)
        throw InputError(source + ": " + vw + ": expected " + std::to_string(ch.dimension) + " coordinates");
      for (int d = 0; d < ch.dimension; ++d)
        comp.vertices(d, static_cast<Eigen::Index>(vi)) =
            detail::json_number(V[vi][d], source, vw + "[" + std::to_string(d) + "]");
    }
    const long long max_index = V.empty() ? -1 : static_cast<long long>(V.size()) - 1;
    for (std::size_t si = 0; si < S.size(); ++si) {
      const std::string sw = where + ".simplices[" + std::to_string(si) + "]";
      if (!S[si].is_array() || S[si].empty())
        throw InputError(source + ": " + sw + ": expected a non-empty array of vertex indices");
      if (si == 0) {
        if (S[si].size() > static_cast<std::size_t>(ch.dimension) + 1)
          throw InputError(source + ": " + sw + ": " + std::to_string(S[si].size()) +
                           " vertices, more than a simplex in R^" + std::to_string(ch.dimension) + " can have");
        comp.simplex_order = static_cast<int>(S[si].size());
        comp.indices.reserve(S.size() * S[si].size());
      }
      if (static_cast<int>(S[si].size()) != comp.simplex_order)
        throw InputError(source + ": " + sw + ": has " + std::to_string(S[si].size()) +
                         " vertices but earlier simplices have " + std::to_string(comp.simplex_order) +
                         " (mixed simplex dimensions)");
      if (max_index < 0) throw InputError(source + ": " + sw + ": the component has no vertices");
      for (std::size_t k = 0; k < S[si].size(); ++k) {
        const long long idx =
            detail::json_integer(S[si][k], source, sw + "[" + std::to_string(k) + "]", -(1LL << 62), 1LL << 62);
        if (idx < 0 || idx > max_index)
          throw InputError(source + ": " + sw + ": vertex index " + std::to_string(idx) + " is outside 0.." +
                           std::to_string(max_index));
        comp.indices.push_back(static_cast<int>(idx));
      }
    }
    if (c.contains("coefficients")) {
      const json& C = c["coefficients"];
      if (!C.is_array() || C.size() != S.size())
        throw InputError(source + ": " + where + ".coefficients: must be an array with one integer per simplex");
      for (std::size_t k = 0; k < C.size(); ++k)
        comp.coefficients.push_back(detail::json_integer(
            C[k], source, where + ".coefficients[" + std::to_string(k) + "]", -(1LL << 31), 1LL << 31));
    } else {
      comp.coefficients.assign(S.size(), 1);
    }
    ch.components.push_back(std::move(comp));
  }
  kernel::validate(ch, source);
  return ch;
}

Chain read_chain_json(const std::string& path) { return chain_from_json(detail::parse_json_file(path), path); }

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

namespace {

// A double as nlohmann::json dumps it: the shortest form that reads back exactly, with ".0" on integral values.
void append_number(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string_view t(buf, static_cast<std::size_t>(r.ptr - buf));
  out += t;
  if (t.find_first_of(".eEn") == std::string_view::npos) out += ".0";
}

void append_integer(std::string& out, long long x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

}  // namespace

std::string chain_json_text(const Chain& chain) {
  std::string out = "{\"components\":[";
  for (std::size_t k = 0; k < chain.components.size(); ++k) {
    const auto& c = chain.components[k];
    if (k) out += ',';
    out += '{';
    bool unit = true;
    for (std::size_t s = 0; s < c.simplex_count(); ++s) unit = unit && c.coefficients[s] == 1;
    if (!unit) {
      out += "\"coefficients\":[";
      for (std::size_t s = 0; s < c.coefficients.size(); ++s) {
        if (s) out += ',';
        append_integer(out, c.coefficients[s]);
      }
      out += "],";
    }
    out += "\"name\":" + json(c.name).dump() + ",\"simplices\":[";
    for (std::size_t s = 0; s < c.simplex_count(); ++s) {
      out += s ? ",[" : "[";
      for (int i = 0; i < c.simplex_order; ++i) {
        if (i) out += ',';
        append_integer(out, c.simplex(s)[i]);
      }
      out += ']';
    }
    out += "],\"vertices\":[";
    for (Eigen::Index v = 0; v < c.vertices.cols(); ++v) {
      out += v ? ",[" : "[";
      for (Eigen::Index d = 0; d < c.vertices.rows(); ++d) {
        if (d) out += ',';
        append_number(out, c.vertices(d, v));
      }
      out += ']';
    }
    out += "]}";
  }
  out += "],\"dimension\":";
  append_integer(out, chain.dimension);
  out += '}';
  return out;
}

}  // namespace hsig::io
