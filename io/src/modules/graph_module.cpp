// The Boost.Graph module (format_modules.hpp): Boost's Graphviz and GraphML parsers.  Only this file links
// Boost.Graph's library (and with it Boost.Regex and ICU), so that programs load them when they first read a
// roadmap file, not at start.
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphml.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/property_map/dynamic_property_map.hpp>
#include <map>
#include <sstream>

#include "../format_modules.hpp"

namespace hsig::io::detail {

namespace {

bool parse(const std::string& text, bool dot, ParsedRoadmap& out, std::string& error) {
  // Boost's readers leave the properties a file does not give at their defaults: kRoadmapAbsent.
  struct V {
    double x = kRoadmapAbsent, y = kRoadmapAbsent, z = kRoadmapAbsent, t = kRoadmapAbsent, collapse = kRoadmapAbsent;
  };
  struct E {
    double weight = kRoadmapAbsent;
  };
  using G = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, V, E>;
  G g;
  boost::dynamic_properties dp(boost::ignore_other_properties);
  dp.property("x", boost::get(&V::x, g));
  dp.property("y", boost::get(&V::y, g));
  dp.property("z", boost::get(&V::z, g));
  dp.property("t", boost::get(&V::t, g));
  dp.property("collapse", boost::get(&V::collapse, g));
  dp.property("weight", boost::get(&E::weight, g));
  try {
    std::istringstream in(text);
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
    error = e.what();
    return false;
  }
  // The vertex count is checked by the caller (read_roadmap: LimitExceeded past 2^32 - 1).
  const std::size_t n = boost::num_vertices(g);
  out.vertices.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.vertices[i] = {g[i].x, g[i].y, g[i].z, g[i].t, g[i].collapse};
  out.edges.clear();
  out.edges.reserve(boost::num_edges(g));
  for (auto [it, end] = boost::edges(g); it != end; ++it)
    out.edges.push_back({static_cast<std::uint32_t>(boost::source(*it, g)),
                         static_cast<std::uint32_t>(boost::target(*it, g)), g[*it].weight});
  return true;
}

}  // namespace

}  // namespace hsig::io::detail

extern "C" __attribute__((visibility("default"))) const void* hsig_io_graph_module() {
  static const hsig::io::detail::GraphModule table{hsig::io::detail::kFormatModuleAbi, hsig::io::detail::parse};
  return &table;
}
