// A plan result as pictures — the SVG of a 2-D projection and the 3-D scene (OBJ/PLY) — and every output of a
// plan request written together (io::OutputSet).
#include "plan_parts.hpp"

namespace hsig::tasks::plan_detail {

std::string sparse_text(const search::SparseSignature& sig) {
  std::string t = "{";
  for (std::size_t i = 0; i < sig.size(); ++i)
    t += (i ? ", " : "") + std::to_string(sig[i].first) + ": " + std::to_string(sig[i].second);
  return t + "}";
}

// Picture units from a result's coordinates: cells + 0.5, or a roadmap's first two coordinates scaled into an
// 800-unit box with y up.
struct PictureFrame {
  bool roadmap = false;
  double x0 = 0, y1 = 0, scale = 1;
  std::pair<double, double> operator()(const std::vector<double>& p) const {
    if (roadmap) return {20 + (p[0] - x0) * scale, 20 + (y1 - p[1]) * scale};
    return {p[0] + 0.5, p[1] + 0.5};
  }
};

// A 2-D map's cells as layers (collapsed region, unknown, inflated, occupied) and its obstacles' numbered points.
void add_map2d_layers(io::SvgScene& sc, const PlanResult& r, std::size_t W, std::size_t H) {
  const auto& m = *r.map2d;
  const std::size_t n = m.grid.occupied.size();
  io::SvgCellLayer region{"collapsed region L (--collapse)", "#f7e08a", 1, {}},
      unknown{r.unknown == std::optional<std::string>("free") ? "unknown (free: --unknown free)" : "unknown (occupied)",
              "#aab6cf",
              1,
              {}},
      inflated{"", "#bdbdbd", 1, {}}, occupied{"occupied", "#444", 1, {}};
  if (r.collapse) region.cells = r.collapse->cells;
  if (!m.unknown.empty() && r.unknown_count) unknown.cells = m.unknown;
  if (!r.inflated_cells.empty()) {
    inflated.cells = r.inflated_cells;
    char t[96];
    std::snprintf(t, sizeof t, "closed by --inflate (%.3g cells)", *r.inflate_cells);
    inflated.name = t;
  }
  occupied.cells.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    occupied.cells[i] = m.grid.occupied[i] && (m.unknown.empty() || !m.unknown[i]) &&
                        (r.inflated_cells.empty() || !r.inflated_cells[i]);
  for (auto* l : {&region, &unknown, &inflated, &occupied})
    if (!l->cells.empty()) sc.layers.push_back(std::move(*l));
  for (std::size_t k = 0; k < r.obstacle_points.size(); ++k)
    sc.markers.push_back({r.obstacle_points[k][0] + 0.5, r.obstacle_points[k][1] + 0.5, k});
  char note[160];
  std::snprintf(note, sizeof note, "%zu x %zu cells%s", W, H,
                m.world_coordinates ? (", " + std::to_string(m.resolution) + " m each").c_str() : "");
  sc.notes.push_back(note);
}

// A grid's obstacles projected onto its first two axes: time grids coloured by the time step, the other grids
// darker where the obstacle fills more of the column over the other axes.
void add_grid_projection(io::SvgScene& sc, const PlanResult& r, std::size_t W, std::size_t H) {
  const auto& g = *r.grid;
  const bool time = r.kind == MapKind::TimeGrid;
  const int T = time ? g.shape.back() : 1;
  const std::size_t depth = g.size() / (W * H);
  constexpr int kBands = 6;
  std::vector<io::SvgCellLayer> bands(kBands);
  if (time) {
    // Time as colour: the obstacle cells of steps in each band of time, translucent, early light to late dark.
    const char* colours[kBands] = {"#fdd49e", "#fdbb84", "#fc8d59", "#e34a33", "#b30000", "#7f0000"};
    for (int b = 0; b < kBands; ++b) {
      const int t0 = b * T / kBands, t1 = (b + 1) * T / kBands - 1;
      bands[b] = {t1 >= t0 ? "obstacles at steps " + std::to_string(t0) + (t1 > t0 ? "-" + std::to_string(t1) : "") : "",
                  colours[b], 0.55, std::vector<std::uint8_t>(W * H, 0)};
    }
    const std::size_t per_step = g.size() / static_cast<std::size_t>(T);
    for (std::size_t i = 0; i < g.size(); ++i)
      if (g.occupied[i]) {
        const int t = static_cast<int>(i / per_step);
        bands[std::min(kBands - 1, t * kBands / T)].cells[(i % per_step) % (W * H)] = 1;
      }
    sc.notes.push_back("x-y projection; colour: the time step of the obstacle cells");
  } else {
    std::vector<std::uint32_t> count(W * H, 0);
    for (std::size_t i = 0; i < g.size(); ++i) count[i % (W * H)] += g.occupied[i];
    for (int b = 0; b < kBands; ++b)
      bands[b] = {"obstacles over " + (b ? std::to_string(100 * b / kBands + 1) : std::string("1")) + "-" +
                      std::to_string(100 * (b + 1) / kBands) + " % of the column",
                  "#333", (b + 1.0) / kBands, std::vector<std::uint8_t>(W * H, 0)};
    for (std::size_t c = 0; c < W * H; ++c)
      if (count[c]) bands[std::min<std::size_t>(kBands - 1, (count[c] * kBands - 1) / depth)].cells[c] = 1;
    sc.notes.push_back("projection of the " + std::to_string(g.dims()) + "-D grid onto its axes 0 (x) and 1 (y)");
  }
  for (auto& b : bands)
    if (!b.name.empty()) sc.layers.push_back(std::move(b));
}

// The skeleton of D-dimensional kinds: its edges projected (points where it is 0-dimensional), numbered at its
// first vertex.  Skeleton coordinates are cell units (grids) or the roadmap's.
void add_skeleton(io::SvgScene& sc, const PlanResult& r, const PictureFrame& at) {
  std::size_t k = 0;
  for (const auto& c : r.skeleton->components) {
    auto vp = [&](int i) {
      std::vector<double> p{c.vertices(0, i), c.vertices(1, i)};
      if (r.kind == MapKind::Roadmap) return at(p);
      return std::pair<double, double>{p[0], p[1]};  // cell units already (cell i spans [i, i + 1))
    };
    if (c.vertices.cols() > 0) {
      const auto p0 = vp(0);
      sc.markers.push_back({p0.first, p0.second, k});
    }
    const std::size_t order = static_cast<std::size_t>(c.simplex_order);
    for (std::size_t s = 0; s < c.simplex_count() && sc.skeleton.size() < 200000; ++s)
      for (std::size_t a = 0; a < order; ++a)
        for (std::size_t b = a + 1; b < order; ++b) {
          const auto p = vp(c.simplex(s)[a]), q = vp(c.simplex(s)[b]);
          sc.skeleton.push_back({p.first, p.second, q.first, q.second});
        }
    ++k;
  }
}

void add_class_paths(io::SvgScene& sc, const PlanResult& r, const PictureFrame& at) {
  for (const auto& c : r.classes) {
    io::SvgPath p;
    for (const auto& q : c.path) p.points.push_back(at(q));
    char cost[64];
    std::snprintf(cost, sizeof cost, "%.6g", c.cost);
    p.label = "class " + std::to_string(c.rank) + " · cost " + cost + " · " + sparse_text(c.signature);
    std::snprintf(cost, sizeof cost, "%.17g", c.cost);
    p.data = {{"cost", cost}, {"signature", sparse_json(c.signature).dump()}};
    p.in_region = c.in_collapse;
    sc.paths.push_back(std::move(p));
  }
}

// The picture of a result: cells (or a roadmap's edges) in picture units, the skeleton, numbered obstacles and the
// classes' paths.  2-D maps as they are; D-dimensional grids, time grids and mesh scenes projected onto their first
// two axes; roadmaps by their first two coordinates, scaled into an 800-unit box with y up.
io::SvgScene plan_scene(const PlanResult& r) {
  io::SvgScene sc;
  std::string name = r.map.empty() ? "demo" : r.map;
  if (const auto slash = name.find_last_of('/'); slash != std::string::npos && r.kind != MapKind::MeshScene)
    name = name.substr(slash + 1);
  sc.title = name + ": " + std::to_string(r.classes.size()) + " classes, " + std::to_string(r.obstacles) + " obstacles";
  PictureFrame at;
  if (r.kind == MapKind::Roadmap) {
    const auto& c = r.roadmap->coords;
    at.roadmap = true;
    at.x0 = c.row(0).minCoeff();
    at.y1 = c.row(1).maxCoeff();
    const double span = std::max(c.row(0).maxCoeff() - at.x0, at.y1 - c.row(1).minCoeff());
    at.scale = span > 0 ? 760.0 / span : 1.0;
    sc.width = static_cast<int>(std::ceil((c.row(0).maxCoeff() - at.x0) * at.scale)) + 40;
    sc.height = static_cast<int>(std::ceil((at.y1 - c.row(1).minCoeff()) * at.scale)) + 40;
    const auto& m = *r.roadmap;
    for (const auto& e : m.edges) {
      const auto a = at({m.coords(0, e.a), m.coords(1, e.a)}), b = at({m.coords(0, e.b), m.coords(1, e.b)});
      sc.segments.push_back({a.first, a.second, b.first, b.second});
    }
    sc.notes.push_back(std::to_string(m.vertex_count()) + " vertices, " + std::to_string(m.edges.size()) +
                       " edges (grey)" + (m.dimension > 2 ? ", projected onto x-y" : ""));
  } else {
    const auto W = static_cast<std::size_t>(r.shape[0]), H = static_cast<std::size_t>(r.shape[1]);
    sc.width = static_cast<int>(W);
    sc.height = static_cast<int>(H);
    if (r.kind == MapKind::Map2D)
      add_map2d_layers(sc, r, W, H);
    else
      add_grid_projection(sc, r, W, H);
  }
  if (r.skeleton && r.kind != MapKind::Map2D) add_skeleton(sc, r, at);
  add_class_paths(sc, r, at);
  sc.start = at(r.start);
  sc.goal = at(r.goal);
  return sc;
}

// The scene of a 3-D result for MeshLab: the obstacle voxels' surface, the skeleton's loops (dark red) and each
// class's path in its picture colour; cell units, or world coordinates in mesh scenes.  X-Y-T grids put time on z.
io::Scene3D plan_scene_3d(const PlanResult& r) {
  const auto& g = *r.grid;
  if (g.dims() != 3)
    throw OptionError("--scene", "needs a 3-D grid (this one is " + std::to_string(g.dims()) +
                                     "-dimensional); --svg draws its x-y projection");
  io::Scene3D sc;
  sc.shape = g.shape;
  sc.occupied = g.occupied.to_bytes();
  if (r.kind == MapKind::MeshScene || r.kind == MapKind::OctoMap) {
    sc.origin = {r.origin[0], r.origin[1], r.origin[2]};
    sc.voxel = r.resolution;
  }
  auto world = [&](double x, double y, double z) {
    return std::array<double, 3>{sc.origin[0] + x * sc.voxel, sc.origin[1] + y * sc.voxel, sc.origin[2] + z * sc.voxel};
  };
  // Each skeleton component's edges chained into polylines (a cycle becomes one closed polyline).
  for (std::size_t k = 0; k < r.skeleton->components.size(); ++k) {
    const auto& c = r.skeleton->components[k];
    if (c.simplex_order != 2) continue;
    const std::size_t m = c.simplex_count();
    std::vector<std::vector<std::size_t>> at(static_cast<std::size_t>(c.vertices.cols()));
    for (std::size_t e = 0; e < m; ++e)
      for (int end = 0; end < 2; ++end) at[static_cast<std::size_t>(c.simplex(e)[end])].push_back(e);
    std::vector<bool> used(m, false);
    for (std::size_t e0 = 0; e0 < m; ++e0) {
      if (used[e0]) continue;
      io::ScenePolyline line{"skeleton" + std::to_string(k), {}, {170, 20, 20}, false};
      int v = c.simplex(e0)[0];
      const int first = v;
      std::size_t e = e0;
      line.points.push_back(world(c.vertices(0, v), c.vertices(1, v), c.vertices(2, v)));
      while (true) {
        used[e] = true;
        v = c.simplex(e)[0] == v ? c.simplex(e)[1] : c.simplex(e)[0];
        if (v == first) {
          line.closed = true;
          break;
        }
        line.points.push_back(world(c.vertices(0, v), c.vertices(1, v), c.vertices(2, v)));
        std::size_t next = m;
        for (std::size_t f : at[static_cast<std::size_t>(v)])
          if (!used[f]) {
            next = f;
            break;
          }
        if (next == m) break;
        e = next;
      }
      sc.lines.push_back(std::move(line));
    }
  }
  for (const auto& c : r.classes) {
    io::ScenePolyline line{"class" + std::to_string(c.rank), {}, io::class_rgb(c.rank), false};
    for (const auto& p : c.path) line.points.push_back(world(p[0] + 0.5, p[1] + 0.5, p[2] + 0.5));
    sc.lines.push_back(std::move(line));
  }
  return sc;
}

}  // namespace hsig::tasks::plan_detail

namespace hsig::tasks {

using namespace plan_detail;

void write_plan_outputs(const PlanRequest& request, const PlanResult& result) {
  io::OutputSet out;
  // Strings that are not UTF-8 (a file name, say) are written with replacement characters rather than refused.
  out.add(request.json_out.empty() ? "-" : request.json_out,
          plan_json(result).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  if (result.batch && request.batch) {
    const ScenarioBatchResult& b = *result.batch;
    if (!request.batch->csv_out.empty()) out.add(request.batch->csv_out, scenario_csv(b));
    if (!request.batch->plot_out.empty()) {
      io::PlotPanel time{"Search time per scenario (the lifted A*, after the heuristic)", "milliseconds", true, {}};
      io::PlotPanel expansions{"Expanded states per scenario", "expansions", true, {}};
      for (const auto& sum : b.summary) {
        io::PlotSeries ts{"k = " + std::to_string(sum.k), {}}, es{ts.label, {}};
        for (const auto& w : b.rows)
          if (w.k == sum.k && w.blocked.empty()) {
            ts.points.emplace_back(w.bucket, 1e3 * w.seconds);
            es.points.emplace_back(w.bucket, static_cast<double>(w.expanded));
          }
        time.series.push_back(std::move(ts));
        expansions.series.push_back(std::move(es));
      }
      std::string name = result.map;
      if (const auto slash = name.find_last_of('/'); slash != std::string::npos) name = name.substr(slash + 1);
      out.add(request.batch->plot_out,
              io::plot_svg(name + ": " + std::to_string(b.rows.size() / std::max<std::size_t>(1, b.summary.size())) +
                               " scenarios of " + b.file.substr(b.file.find_last_of('/') + 1),
                           "scenario bucket (optimal length / 4)", {time, expansions}));
    }
  }
  if (!request.svg_out.empty()) out.add(request.svg_out, io::scene_svg(plan_scene(result), request.svg_options));
  if (!request.scene_out.empty())
    out.add(request.scene_out, io::scene_text(plan_scene_3d(result), io::has_extension(request.scene_out, ".obj")));
  if (!request.polylines_out.empty()) {
    const bool obj = io::has_extension(request.polylines_out, ".obj");
    std::vector<io::Polyline> lines;
    // World coordinates where the map has them (ROS maps, mesh scenes), else cell centres.
    for (const auto& c : result.classes)
      lines.push_back({"class" + std::to_string(c.rank), c.path_world.empty() ? c.points : c.path_world, false});
    out.add(request.polylines_out, io::polylines_text(lines, obj));
  }
  out.commit();
}

}  // namespace hsig::tasks
