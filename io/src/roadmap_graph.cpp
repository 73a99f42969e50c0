#include "hsig/io/roadmap_graph.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <regex>
#include <sstream>
#include <vector>

#include "format_modules.hpp"
#include "graphml_reader.hpp"
#include "hsig/io/detail/input_file.hpp"
#include "hsig/io/file_kind.hpp"
#include "hsig/kernel/errors.hpp"

namespace hsig::io {

using kernel::InputError;
using kernel::Roadmap;

namespace {

constexpr std::size_t kMaxRoadmapBytes = std::size_t{256} << 20;
constexpr std::size_t kMaxNesting = 64;

// The deepest nesting of braces, brackets and parentheses of a Graphviz file, outside comments and quoted strings:
// Boost's reader recurses on it, so a deeply nested file would overflow the stack before it noticed anything wrong.
std::size_t nesting_depth(const std::string& t) {
  std::size_t depth = 0, deepest = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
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
  return deepest;
}

// The line of offset i in t, for one message.
std::size_t line_of(const std::string& t, std::size_t i) {
  return 1 + static_cast<std::size_t>(std::count(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(i), '\n'));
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
  detail::ParsedRoadmap g;
  if (dot) {
    const std::string text = file.read_all(kMaxRoadmapBytes);
    if (nesting_depth(text) > kMaxNesting)
      throw InputError(path + ": " + format + " nested deeper than " + std::to_string(kMaxNesting) +
                       " levels (not a roadmap file)");
    check_graphviz_numerals(text, path);
    std::string boost_error;
    if (!detail::graph_module().parse(text, dot, g, boost_error))
      throw InputError(reader_error(path, format, boost_error));
  } else {
    detail::read_graphml(file, path, g, kMaxNesting, kMaxRoadmapBytes);
  }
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
  // Parallel edges: the edges sorted by their pair of ends (16 bytes an edge), the first repeat in file order named.
  {
    std::vector<std::pair<std::uint64_t, std::uint64_t>> pairs;  // {min end << 32 | max end, edge}
    pairs.reserve(g.edges.size());
    for (std::size_t k = 0; k < g.edges.size(); ++k) {
      const auto [lo, hi] = std::minmax(g.edges[k].a, g.edges[k].b);
      if (lo != hi) pairs.push_back({std::uint64_t{lo} << 32 | hi, k});
    }
    std::sort(pairs.begin(), pairs.end());
    std::size_t first = 0, second = g.edges.size(), group = 0;
    for (std::size_t i = 1; i < pairs.size(); ++i) {
      if (pairs[i].first != pairs[i - 1].first) {
        group = i;
      } else if (pairs[i].second < second) {
        first = pairs[group].second;
        second = pairs[i].second;
      }
    }
    if (second < g.edges.size()) {
      const auto& e = g.edges[second];
      throw InputError(path + ": edges " + std::to_string(first) + " and " + std::to_string(second) + " both join " +
                       "vertices " + std::to_string(e.a) + " and " + std::to_string(e.b) +
                       " (parallel edges: give each pair of vertices one edge, with the weight meant)");
    }
  }
  m.edges.reserve(g.edges.size());
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const auto& e = g.edges[k];
    const std::uint32_t a = e.a, b = e.b;
    if (a == b) continue;  // a loop edge carries no path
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
