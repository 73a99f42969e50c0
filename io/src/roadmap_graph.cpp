#include "hsig/search/roadmap.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphml.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/property_map/dynamic_property_map.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <limits>

namespace hsig::search {

Roadmap read_graphml_roadmap(const std::string& path) {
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
  const bool dot = path.size() > 4 && (path.compare(path.size() - 4, 4, ".dot") == 0 ||
                                       path.compare(path.size() - 3, 3, ".gv") == 0);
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

RoadmapSpace::RoadmapSpace(const Roadmap& map, const Chain& skeleton, SignatureTable& table, int attempt,
                           EdgeSignatureKind kind, int threads)
    : map_(map) {
  if (skeleton.dimension != map.dimension)
    throw InputError("the skeleton is in R^" + std::to_string(skeleton.dimension) + " but the roadmap is in R^" +
                     std::to_string(map.dimension));
  const EdgeIncrements labels(skeleton, kind, attempt);
  const std::size_t n = vertex_count();
  std::vector<SparseSignature> fwd(map.edges.size());
  parallel_for_chunks(map.edges.size(), threads, [&](std::size_t e0, std::size_t e1) {
    for (std::size_t e = e0; e < e1; ++e)
      fwd[e] = labels.segment(map.coords.col(map.edges[e].a).data(), map.coords.col(map.edges[e].b).data());
  });
  std::vector<std::vector<Arc>> out(n);
  scale_ = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < map.edges.size(); ++i) {
    const auto& e = map.edges[i];
    // The reversed edge crosses the same shadows with the opposite orientation.
    SparseSignature back = fwd[i];
    for (auto& kv : back) kv.second = -kv.second;
    out[e.a].push_back({e.b, e.cost, table.add_increment(fwd[i])});
    out[e.b].push_back({e.a, e.cost, table.add_increment(back)});
    const double len = (map.coords.col(e.a) - map.coords.col(e.b)).norm();
    if (len > 0) scale_ = std::min(scale_, e.cost / len);
  }
  if (!std::isfinite(scale_)) scale_ = 0;
  first_.assign(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) first_[v + 1] = first_[v] + out[v].size();
  for (auto& o : out) adj_.insert(adj_.end(), o.begin(), o.end());
}

SearchResult<std::uint32_t> lifted_astar_roadmap(const Roadmap& map, const Chain& skeleton, std::uint32_t start,
                                                 std::uint32_t goal, const ClassQuery& query,
                                                 const SearchBounds& bounds, SignatureTable& table,
                                                 const BaseGraphOptions& options) {
  if (start >= map.coords.cols() || goal >= map.coords.cols()) throw InputError("start or goal is not a roadmap vertex");
  return lifted_astar_attempts<RoadmapSpace>(
      [&](int attempt) {
        return std::make_unique<RoadmapSpace>(map, skeleton, table, attempt, options.signatures,
                                              std::max(1, options.precompute_threads));
      },
      start, goal, query, bounds, table, options, "roadmap");
}

}  // namespace hsig::search
