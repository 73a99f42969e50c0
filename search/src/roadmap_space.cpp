#include "hsig/search/graph_space.hpp"

namespace hsig::search {

namespace {
std::shared_ptr<const RoadmapGraph> roadmap_graph(const kernel::Roadmap& map) {
  auto g = std::make_shared<RoadmapGraph>(map.vertex_count());
  for (const auto& e : map.edges) {
    if (e.a >= map.vertex_count() || e.b >= map.vertex_count())
      throw kernel::InputError("roadmap edge " + std::to_string(e.a) + " - " + std::to_string(e.b) +
                               " names a vertex outside 0 .. " + std::to_string(map.vertex_count() - 1));
    boost::add_edge(e.a, e.b, e.cost, *g);
  }
  return g;
}
}  // namespace

RoadmapSpace::RoadmapSpace(std::shared_ptr<const kernel::Roadmap> map, const kernel::Chain& skeleton, int attempt,
                           EdgeSignatureKind kind, int threads)
    : RoadmapSpace(map, roadmap_graph(*map), skeleton, attempt, kind, threads) {}

RoadmapSpace::RoadmapSpace(std::shared_ptr<const kernel::Roadmap> map, std::shared_ptr<const RoadmapGraph> graph,
                           const kernel::Chain& skeleton, int attempt, EdgeSignatureKind kind, int threads)
    : RoadmapSpaceBase(graph, boost::get(boost::edge_weight, *graph), detail::RoadmapPositions{map}, map->dimension,
                       skeleton, attempt, kind, threads),
      map_(std::move(map)) {}

SpaceSearch<RoadmapSpace> lifted_astar_roadmap(std::shared_ptr<const kernel::Roadmap> map,
                                               const kernel::Chain& skeleton, std::uint32_t start, std::uint32_t goal,
                                               const ClassQuery& query, const SearchBounds& bounds,
                                               const BaseGraphOptions& options, FunctionVisitor visitor,
                                               const QueryPreparation<RoadmapSpace>& prepare) {
  if (start >= map->vertex_count() || goal >= map->vertex_count())
    throw kernel::InputError("start or goal is not a roadmap vertex");
  return lifted_astar_attempts<RoadmapSpace>(
      [&](int attempt) {
        return std::make_unique<RoadmapSpace>(map, skeleton, attempt, options.signatures,
                                              std::max(1, options.precompute_threads));
      },
      start, goal, query, bounds, options, "roadmap", visitor, prepare);
}

}  // namespace hsig::search
