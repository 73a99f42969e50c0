#include "hsig/io/roadmap_graph.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "format_modules.hpp"
#include "hsig/io/detail/input_file.hpp"
#include "hsig/io/file_kind.hpp"
#include "hsig/kernel/errors.hpp"

namespace hsig::io {

using kernel::InputError;
using kernel::Roadmap;

namespace {

constexpr std::size_t kMaxRoadmapBytes = std::size_t{256} << 20;
constexpr std::size_t kMaxNesting = 64;

// The deepest nesting of XML elements (GraphML) or of braces and brackets (Graphviz), outside comments and quoted
// strings: Boost's readers recurse on it, so a deeply nested file would overflow the stack before they noticed
// anything wrong.
std::size_t nesting_depth(const std::string& t, bool xml) {
  std::size_t depth = 0, deepest = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (xml) {
      if (c != '<') continue;
      if (t.compare(i, 4, "<!--") == 0) {
        const auto e = t.find("-->", i + 4);
        if (e == std::string::npos) break;
        i = e + 2;
      } else if (t.compare(i, 9, "<![CDATA[") == 0) {
        const auto e = t.find("]]>", i + 9);
        if (e == std::string::npos) break;
        i = e + 2;
      } else if (i + 1 < t.size() && (t[i + 1] == '?' || t[i + 1] == '!')) {
        const auto e = t.find('>', i);
        if (e == std::string::npos) break;
        i = e;
      } else if (i + 1 < t.size() && t[i + 1] == '/') {
        if (depth) --depth;
      } else {
        // An opening tag: it closes itself when it ends with "/>" (quoted attribute values may hold '>').
        std::size_t j = i + 1;
        char quote = 0;
        while (j < t.size() && (quote || t[j] != '>')) {
          if (quote && t[j] == quote)
            quote = 0;
          else if (!quote && (t[j] == '"' || t[j] == '\''))
            quote = t[j];
          ++j;
        }
        if (j >= t.size()) break;
        if (t[j - 1] != '/') deepest = std::max(deepest, ++depth);
        i = j;
      }
    } else {
      if (c == '"') {
        for (++i; i < t.size() && t[i] != '"'; ++i)
          if (t[i] == '\\') ++i;
      } else if (c == '/' && i + 1 < t.size() && t[i + 1] == '*') {
        const auto e = t.find("*/", i + 2);
        if (e == std::string::npos) break;
        i = e + 1;
      } else if ((c == '/' && i + 1 < t.size() && t[i + 1] == '/') || c == '#') {
        const auto e = t.find('\n', i);
        if (e == std::string::npos) break;
        i = e;
      } else if (c == '{' || c == '[' || c == '(') {
        deepest = std::max(deepest, ++depth);
      } else if ((c == '}' || c == ']' || c == ')') && depth) {
        --depth;
      }
    }
  }
  return deepest;
}

// The line of offset i in t, for one message.
std::size_t line_of(const std::string& t, std::size_t i) {
  return 1 + static_cast<std::size_t>(std::count(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(i), '\n'));
}

// GraphML: each <node id="..."> once, and every <edge source="..." target="..."> naming a node the file defines.
// Boost's reader binds a repeated id to the later node, silently re-binding the edges that name it, and creates a node
// for an edge's unknown end (comments and CDATA skipped; the attributes' quotes may be either kind).  One pass; lines
// are counted as the scan goes.
void check_graphml_ids(const std::string& t, const std::string& path) {
  std::unordered_map<std::string, std::size_t> nodes;  // id -> line
  std::vector<std::pair<std::string, std::size_t>> ends;  // edge ends -> line
  std::size_t line = 1, counted = 0;
  auto line_at = [&](std::size_t i) {
    line += static_cast<std::size_t>(
        std::count(t.begin() + static_cast<std::ptrdiff_t>(counted), t.begin() + static_cast<std::ptrdiff_t>(i), '\n'));
    counted = i;
    return line;
  };
  // The value of attribute `name` in the tag t[from, end), or npos-marked absence.
  auto attribute = [&](std::size_t from, std::size_t end, const char* name, std::string& value) {
    const std::size_t len = std::strlen(name);
    for (std::size_t a = t.find(name, from); a != std::string::npos && a < end; a = t.find(name, a + len)) {
      if (!std::isspace(static_cast<unsigned char>(t[a - 1]))) continue;  // "xid", "myid": another attribute
      std::size_t q = a + len;
      while (q < end && std::isspace(static_cast<unsigned char>(t[q]))) ++q;
      if (q >= end || t[q] != '=') continue;
      ++q;
      while (q < end && std::isspace(static_cast<unsigned char>(t[q]))) ++q;
      if (q >= end || (t[q] != '"' && t[q] != '\'')) continue;
      const std::size_t close = t.find(t[q], q + 1);
      if (close == std::string::npos || close > end) continue;
      value = t.substr(q + 1, close - q - 1);
      return true;
    }
    return false;
  };
  for (std::size_t i = t.find('<'); i != std::string::npos; i = t.find('<', i + 1)) {
    if (t.compare(i, 4, "<!--") == 0) {
      i = t.find("-->", i + 4);
      if (i == std::string::npos) break;
      continue;
    }
    if (t.compare(i, 9, "<![CDATA[") == 0) {
      i = t.find("]]>", i + 9);
      if (i == std::string::npos) break;
      continue;
    }
    const bool node = t.compare(i, 5, "<node") == 0, edge = t.compare(i, 5, "<edge") == 0;
    if ((!node && !edge) || i + 5 >= t.size() || !std::isspace(static_cast<unsigned char>(t[i + 5]))) continue;
    const std::size_t end = t.find('>', i);
    if (end == std::string::npos) break;
    std::string value;
    if (node) {
      if (!attribute(i + 5, end, "id", value)) continue;
      const auto [it, fresh] = nodes.emplace(value, line_at(i));
      if (!fresh)
        throw InputError(path + ": line " + std::to_string(line) + ": node id '" + value +
                         "' is defined twice (first on line " + std::to_string(it->second) +
                         "): every node needs its own id");
    } else {
      for (const char* end_name : {"source", "target"})
        if (attribute(i + 5, end, end_name, value)) ends.emplace_back(value, line_at(i));
    }
    i = end;
  }
  for (const auto& [id, at] : ends)
    if (!nodes.count(id))
      throw InputError(path + ": line " + std::to_string(at) + ": an edge names node '" + id +
                       "', which the file does not define");
}

// Graphviz: a numeral outside quotes is [-](.digits | digits[.digits]) — Boost's reader stops an unquoted value at
// anything else, so x=2.5e1 would be read as 2.5.  An unquoted attribute value that starts like a number but is not
// such a numeral is refused (quoted, "2.5e1" is read whole).
void check_graphviz_numerals(const std::string& t, const std::string& path) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (c == '"') {
      for (++i; i < t.size() && t[i] != '"'; ++i)
        if (t[i] == '\\') ++i;
      continue;
    }
    if (c == '/' && i + 1 < t.size() && t[i + 1] == '*') {
      const auto e = t.find("*/", i + 2);
      if (e == std::string::npos) return;
      i = e + 1;
      continue;
    }
    if ((c == '/' && i + 1 < t.size() && t[i + 1] == '/') || (c == '#' && (i == 0 || t[i - 1] == '\n'))) {
      const auto e = t.find('\n', i);
      if (e == std::string::npos) return;
      i = e;
      continue;
    }
    if (c != '=') continue;
    std::size_t j = i + 1;
    while (j < t.size() && std::isspace(static_cast<unsigned char>(t[j]))) ++j;
    if (j >= t.size() || !(std::isdigit(static_cast<unsigned char>(t[j])) || t[j] == '-' || t[j] == '.')) continue;
    std::size_t k = j;
    while (k < t.size() && !std::isspace(static_cast<unsigned char>(t[k])) && std::string(",;]}\"").find(t[k]) ==
                                                                                 std::string::npos)
      ++k;
    const std::string value = t.substr(j, k - j);
    // -?(\.[0-9]+ | [0-9]+(\.[0-9]*)?), by hand: a regex per value would dominate the read of a large file.
    std::size_t p = value[0] == '-' ? 1 : 0;
    const std::size_t int_begin = p;
    while (p < value.size() && std::isdigit(static_cast<unsigned char>(value[p]))) ++p;
    const bool int_digits = p > int_begin;
    bool frac_digits = false;
    if (p < value.size() && value[p] == '.') {
      ++p;
      const std::size_t frac_begin = p;
      while (p < value.size() && std::isdigit(static_cast<unsigned char>(value[p]))) ++p;
      frac_digits = p > frac_begin;
    }
    if (p != value.size() || !(int_digits || frac_digits))
      throw InputError(path + ": line " + std::to_string(line_of(t, j)) + ": the unquoted value '" + value +
                       "' is not a Graphviz numeral (digits with an optional '.': write \"" + value +
                       "\" in quotes to give it whole)");
    i = k - 1;
  }
}

// The value of a property the file does not give: no real coordinate or weight is the most negative double.
constexpr double kAbsent = detail::kRoadmapAbsent;
static_assert(kAbsent == -std::numeric_limits<double>::max());

// Boost's messages in the project's words: the kind of error and, when Boost gives one, the line.
std::string reader_error(const std::string& path, const char* format, const std::string& boost_text) {
  std::smatch m;
  const std::regex line_re(R"(\((\d+)\))");
  std::string where;
  if (std::regex_search(boost_text, m, line_re)) where = " near line " + m[1].str();
  std::string why = "not a well-formed roadmap file";
  if (boost_text.find("parallel") != std::string::npos || boost_text.find("multigraph") != std::string::npos)
    why = "repeated edges are not allowed";
  else if (boost_text.find("directed") != std::string::npos)
    why = "the graph must be undirected";
  else if (boost_text.find("any_cast") != std::string::npos || boost_text.find("lexical_cast") != std::string::npos)
    why = "a vertex or edge attribute is not a number";
  return path + ": malformed " + format + where + " (" + why + ")";
}

}  // namespace

Roadmap read_roadmap(const std::string& path) {
  const bool dot = has_extension(path, ".dot") || has_extension(path, ".gv");
  const char* format = dot ? "Graphviz" : "GraphML";
  detail::InputFile file(path, false);
  const std::string text = file.read_all(kMaxRoadmapBytes);
  if (nesting_depth(text, !dot) > kMaxNesting)
    throw InputError(path + ": " + format + " nested deeper than " + std::to_string(kMaxNesting) +
                     " levels (not a roadmap file)");
  if (dot)
    check_graphviz_numerals(text, path);
  else
    check_graphml_ids(text, path);
  detail::ParsedRoadmap g;
  std::string boost_error;
  if (!detail::graph_module().parse(text, dot, g, boost_error))
    throw InputError(reader_error(path, format, boost_error));
  Roadmap m;
  const std::size_t n = g.vertices.size();
  if (n == 0) throw InputError(path + ": the roadmap has no vertices");
  if (n >= 0xFFFFFFFFull) throw kernel::LimitExceeded(path + ": too many vertices");
  // The dimension: 2 with x and y, 3 with z too, 4 with t; every vertex the same.
  m.dimension = g.vertices[0][2] != kAbsent ? (g.vertices[0][3] != kAbsent ? 4 : 3) : 2;
  m.coords.resize(m.dimension, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto& c = g.vertices[i];
    const char* names[4] = {"x", "y", "z", "t"};
    for (int d = 0; d < 4; ++d) {
      const bool present = c[d] != kAbsent;
      if (d < m.dimension) {
        if (!present)
          throw InputError(path + ": vertex " + std::to_string(i) + " has no '" + names[d] +
                           "' (the first vertex has " + std::to_string(m.dimension) + " coordinates)");
        if (!std::isfinite(c[d]))
          throw InputError(path + ": vertex " + std::to_string(i) + ": '" + names[d] + "' is not a finite number");
        m.coords(d, static_cast<Eigen::Index>(i)) = c[d];
      } else if (present) {
        throw InputError(path + ": vertex " + std::to_string(i) + " has '" + names[d] + "' but the first vertex has " +
                         std::to_string(m.dimension) + " coordinates");
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double c = g.vertices[i][4];
    if (c == kAbsent) continue;
    if (c != 0 && c != 1) throw InputError(path + ": vertex " + std::to_string(i) + ": 'collapse' must be 0 or 1");
    if (m.collapse.empty()) m.collapse.assign(n, 0);
    m.collapse[i] = static_cast<std::uint8_t>(c);
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> pairs;  // {a, b} -> the edge that joins them
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const auto& e = g.edges[k];
    const std::uint32_t a = e.a, b = e.b;
    if (a == b) continue;  // a loop edge carries no path
    const auto [it, fresh] = pairs.emplace(std::minmax(a, b), k);
    if (!fresh)
      throw InputError(path + ": edges " + std::to_string(it->second) + " and " + std::to_string(k) + " both join " +
                       "vertices " + std::to_string(a) + " and " + std::to_string(b) +
                       " (parallel edges: give each pair of vertices one edge, with the weight meant)");
    const double len = (m.coords.col(a) - m.coords.col(b)).norm();
    const double ws = e.weight;
    const double w = ws == kAbsent ? len : ws;
    if (ws != kAbsent && !(w > 0 && std::isfinite(w)))
      throw InputError(path + ": edge " + std::to_string(k) + " (" + std::to_string(a) + " - " + std::to_string(b) +
                       "): the weight must be a positive finite number");
    if (ws == kAbsent && !(len > 0))
      throw InputError(path + ": edge " + std::to_string(k) +
                       " joins two vertices at the same place and has no weight");
    if (ws == kAbsent && !std::isfinite(len))
      throw InputError(path + ": edge " + std::to_string(k) + " (" + std::to_string(a) + " - " + std::to_string(b) +
                       "): its vertices are too far apart for its length to be a finite number (give a weight)");
    m.edges.push_back({a, b, w});
  }
  return m;
}

}  // namespace hsig::io
