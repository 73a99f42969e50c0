// The roadmap route: a GraphML or Graphviz roadmap read, its vertices named by index or nearest point, and the k
// best classes on the lifted graph (GraphSpace), collapsed or not.
#include "plan_parts.hpp"

namespace hsig::tasks::plan_detail {

std::uint32_t roadmap_vertex(const PointSpec& p, const kernel::Roadmap& m, const std::string& option,
                             const std::string& path) {
  if (p.vertex) {
    if (*p.vertex >= m.vertex_count())
      throw OptionError(option, "no vertex #" + std::to_string(*p.vertex) + " in " + path + " (it has " +
                                    std::to_string(m.vertex_count()) + ")");
    return *p.vertex;
  }
  if (static_cast<int>(p.coords.size()) != m.dimension)
    throw OptionError(option, "the roadmap " + path + " is in R^" + std::to_string(m.dimension) + ": give " +
                                  std::to_string(m.dimension) + " coordinates or #vertex");
  Eigen::VectorXd q(m.dimension);
  for (int d = 0; d < m.dimension; ++d) q(d) = p.coords[d];
  std::uint32_t best = 0;
  for (Eigen::Index i = 1; i < m.coords.cols(); ++i)
    if ((m.coords.col(i) - q).squaredNorm() < (m.coords.col(best) - q).squaredNorm())
      best = static_cast<std::uint32_t>(i);
  return best;
}

namespace {

// --classify-path on a roadmap: the vertex ids, each a vertex of the map, classified with no search.
void classify_roadmap_path(PlanResult& out, const PlanRequest& r, const kernel::Roadmap& map) {
  std::vector<std::vector<double>> points;
  std::vector<std::uint32_t> ids;
  for (const auto& c : r.classify_path) {
    if (c.size() != 1 || c[0] != std::floor(c[0]) || c[0] < 0 || c[0] >= map.vertex_count())
      throw OptionError("--classify-path", "on roadmaps, a path is vertex ids 'i;j;k;...' of " + r.map);
    const auto v = static_cast<Eigen::Index>(c[0]);
    ids.push_back(static_cast<std::uint32_t>(v));
    points.emplace_back(map.coords.col(v).data(), map.coords.col(v).data() + map.dimension);
  }
  out.start = points.front();
  out.goal = points.back();
  classify_path(out, points, points, 1.0);
  out.classes[0].vertices = ids;
}

// --target-path on a roadmap: vertex ids from the start vertex to the goal vertex.
std::vector<std::uint32_t> roadmap_target_path(const PlanRequest& r, const kernel::Roadmap& map, std::uint32_t s,
                                               std::uint32_t g) {
  std::vector<std::uint32_t> path;
  for (const auto& c : r.target_path) {
    if (c.size() != 1 || c[0] < 0 || static_cast<std::size_t>(c[0]) >= map.vertex_count())
      throw OptionError("--target-path", "on roadmaps, a path is vertex ids 'i;j;k;...'");
    path.push_back(static_cast<std::uint32_t>(c[0]));
  }
  if (!r.target_path.empty() && (path.size() < 2 || path.front() != s || path.back() != g))
    throw OptionError("--target-path", "must run from the --start vertex to the --goal vertex");
  return path;
}

// The search with --collapse: the region is the vertices whose key 'collapse' is 1.
search::SpaceSearch<search::CollapsedSpace<search::RoadmapSpace>> collapsed_roadmap(
    const PlanRequest& r, const std::shared_ptr<const kernel::Roadmap>& map, const kernel::Chain& skeleton,
    std::uint32_t s, std::uint32_t g, const std::vector<std::uint32_t>& target_path) {
  if (r.collapse != "collapse")
    throw OptionError("--collapse", "on roadmaps names the vertex key that marks the region: 'collapse' (1 = in L)");
  if (map->collapse.empty()) throw InputError(r.map + ": no vertex has the key 'collapse' that --collapse names");
  const auto co = collapse_options(
      r, map->collapse, [](std::size_t) { return true; }, [](std::size_t v) { return "vertex " + std::to_string(v); });
  check_collapse_ends(r, co, s, g);
  const auto o = base_options(r);
  return collapsed_search<search::RoadmapSpace>(
      r,
      [&](int attempt) {
        return std::make_shared<search::RoadmapSpace>(map, skeleton, attempt, o.signatures,
                                                      std::max(1, o.precompute_threads));
      },
      co, s, g, make_query(r, skeleton.components.size()), target_path, "roadmap");
}

// The classes found, as vertex ids and their coordinates, with phi when asked.
void roadmap_classes(PlanResult& out, const PlanRequest& r, const kernel::Roadmap& map, const kernel::Chain& skeleton,
                     const search::SearchResult<std::uint32_t>& sr) {
  for (const auto& c : sr.classes) {
    PlanClass pc = plan_class(c);
    for (auto v : c.path) {
      pc.vertices.push_back(v);
      pc.path.emplace_back(map.coords.col(v).data(), map.coords.col(v).data() + map.dimension);
    }
    pc.points = pc.path;
    if (r.phi) pc.phi = path_phi(pc.points, skeleton);
    out.classes.push_back(std::move(pc));
  }
}

}  // namespace

PlanResult plan_roadmap(const PlanRequest& r) {
  auto map = std::make_shared<const kernel::Roadmap>(io::read_roadmap(r.map));
  if (r.skeleton.empty())
    throw OptionError("--skeleton", r.map + ": a roadmap carries no obstacles to extract a skeleton from: give one");
  const kernel::Chain skeleton = read_skeleton_file(r, map->dimension, "roadmap");
  PlanResult out;
  out.kind = MapKind::Roadmap;
  out.map = r.map;
  out.dimension = map->dimension;
  out.roadmap_vertices = map->vertex_count();
  out.roadmap_edges = map->edges.size();
  out.obstacles = skeleton.components.size();
  out.roadmap = map;
  out.skeleton = std::make_shared<const kernel::Chain>(skeleton);
  if (!r.classify_path.empty()) {
    classify_roadmap_path(out, r, *map);
    return out;
  }
  if (!r.start || !r.goal) throw OptionError(r.start ? "--goal" : "--start", "is required with --map");
  const std::uint32_t s = roadmap_vertex(*r.start, *map, "--start", r.map);
  const std::uint32_t g = roadmap_vertex(*r.goal, *map, "--goal", r.map);
  const std::vector<std::uint32_t> target_path = roadmap_target_path(r, *map, s, g);
  out.start_vertex = s;
  out.goal_vertex = g;
  out.start = std::vector<double>(map->coords.col(s).data(), map->coords.col(s).data() + map->dimension);
  out.goal = std::vector<double>(map->coords.col(g).data(), map->coords.col(g).data() + map->dimension);
  const auto at = [&](std::uint32_t v) {
    return std::vector<double>(map->coords.col(v).data(), map->coords.col(v).data() + map->dimension);
  };
  if (r.collapse.empty()) {
    const auto ss = search::lifted_astar_roadmap(
        map, skeleton, s, g, make_query(r, skeleton.components.size()), r.bounds, base_options(r),
        progress_visitor(r), target_path_preparation<search::RoadmapSpace>(target_path, "not an edge of the roadmap"));
    roadmap_classes(out, r, *map, skeleton, ss.result);
    copy_frame(out, r, ss);
    copy_stats(out, ss.result);
    return out;
  }
  const auto cs = collapsed_roadmap(r, map, skeleton, s, g, target_path);
  roadmap_classes(out, r, *map, skeleton, cs.result);
  copy_frame(out, r, cs);
  for (std::size_t c = 0; c < cs.space->component_count(); ++c)
    out.component_closures.push_back(cs.space->component_closure(c));
  add_collapse(out, r, *cs.space, cs.result, cs.start_signature, at);
  copy_stats(out, cs.result);
  return out;
}

}  // namespace hsig::tasks::plan_detail
