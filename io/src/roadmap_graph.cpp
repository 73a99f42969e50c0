#include "hsig/io/roadmap_graph.hpp"

#include "hsig/io/file_kind.hpp"
#include "hsig/kernel/errors.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphml.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/property_map/dynamic_property_map.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <limits>

namespace hsig::io {

using kernel::InputError;
using kernel::Roadmap;

Roadmap read_roadmap(const std::string& path) {
  struct V {
    double x = NAN, y = NAN, z = NAN, t = NAN;
  };
  struct E {
    double weight = NAN;
  };
  using G = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, V, E>;
  G g;
  boost::dynamic_properties dp(boost::ignore_other_properties);
  dp.property("x", boost::get(&V::x, g));
  dp.property("y", boost::get(&V::y, g));
  dp.property("z", boost::get(&V::z, g));
  dp.property("t", boost::get(&V::t, g));
  dp.property("weight", boost::get(&E::weight, g));
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  const bool dot = has_extension(path, ".dot") || has_extension(path, ".gv");
  try {
    if (dot) {
      // Graphviz needs a node-id property; the ids are the file's names, the order is the file's order.
      std::map<G::vertex_descriptor, std::string> names;
      boost::associative_property_map<std::map<G::vertex_descriptor, std::string>> name_map(names);
      dp.property("node_id", name_map);
      boost::read_graphviz(in, g, dp, "node_id");
    } else {
      boost::read_graphml(in, g, dp);
    }
  } catch (const std::exception& e) {
    throw InputError(path + ": malformed " + std::string(dot ? "Graphviz" : "GraphML") + ": " + e.what());
  }
  Roadmap m;
  const std::size_t n = boost::num_vertices(g);
  if (n == 0) throw InputError(path + ": the roadmap has no vertices");
  auto all = [&](double V::*f) {
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(g[i].*f)) return false;
    return true;
  };
  if (!all(&V::x) || !all(&V::y)) throw InputError(path + ": every vertex needs finite x and y coordinates");
  m.dimension = all(&V::z) ? (all(&V::t) ? 4 : 3) : 2;
  m.coords.resize(m.dimension, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double c[4] = {g[i].x, g[i].y, g[i].z, g[i].t};
    for (int d = 0; d < m.dimension; ++d) m.coords(d, static_cast<Eigen::Index>(i)) = c[d];
  }
  for (auto [it, end] = boost::edges(g); it != end; ++it) {
    const auto a = static_cast<std::uint32_t>(boost::source(*it, g)), b = static_cast<std::uint32_t>(boost::target(*it, g));
    if (a == b) continue;
    const double len = (m.coords.col(a) - m.coords.col(b)).norm();
    const double w = g[*it].weight;
    if (!std::isnan(w) && !(w > 0)) throw InputError(path + ": edge weights must be positive");
    m.edges.push_back({a, b, std::isnan(w) ? len : w});
  }
  return m;
}

}  // namespace hsig::io
