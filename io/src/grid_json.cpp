#include "hsig/io/grid_json.hpp"

#include <algorithm>

#include "hsig/io/detail/json_read.hpp"

namespace hsig::io {

using kernel::InputError;
using nlohmann::json;

namespace {

// Axis lengths checked one by one and as a product (no wrap-around) before anything is allocated.
std::vector<int> read_shape(const json& a, const std::string& path, const std::string& key, std::size_t min_axes,
                            std::size_t max_axes) {
  if (a.size() < min_axes || a.size() > max_axes)
    throw InputError(path + ": \"" + key + "\" must list " + std::to_string(min_axes) + " to " +
                     std::to_string(max_axes) + " axis lengths");
  std::vector<int> shape;
  for (std::size_t d = 0; d < a.size(); ++d)
    shape.push_back(static_cast<int>(detail::json_integer(a[d], path, "\"" + key + "\"[" + std::to_string(d) + "]", 1,
                                                          static_cast<long long>(kernel::kMaxGridCells))));
  return shape;
}

std::size_t cell_count(const std::vector<int>& shape, const std::string& path) {
  return kernel::checked_cell_count(std::vector<long long>(shape.begin(), shape.end()), path);
}

// Integer cell coordinates at `where`, `S` of them; out-of-range values are returned as they are (callers decide).
std::vector<long long> read_cell(const json& c, std::size_t S, const std::string& path, const std::string& where) {
  if (!c.is_array() || c.size() != S)
    throw InputError(path + ": " + where + ": must have " + std::to_string(S) + " indices");
  std::vector<long long> v(S);
  for (std::size_t d = 0; d < S; ++d)
    v[d] = detail::json_integer(c[d], path, where + "[" + std::to_string(d) + "]", -(1LL << 31), (1LL << 31) - 1);
  return v;
}

}  // namespace

kernel::GridND read_grid_json(const std::string& path) {
  const json j = detail::parse_json_file(path);
  if (!j.is_object()) throw InputError(path + ": expected a JSON object with \"shape\"");
  kernel::GridND g;
  g.shape = read_shape(detail::json_array(j, "shape", path, "top level"), path, "shape", 2, kernel::kMaxGridDimensions);
  const std::size_t total = cell_count(g.shape, path);
  const std::size_t D = g.shape.size();
  const bool has_occ = j.contains("occupied"), has_runs = j.contains("runs");
  if (has_occ == has_runs) throw InputError(path + ": needs exactly one of \"occupied\" and \"runs\"");
  g.occupied.assign(total, 0);
  if (has_occ) {
    const json& occ = detail::json_array(j, "occupied", path, "top level");
    for (std::size_t k = 0; k < occ.size(); ++k) {
      const std::string where = "occupied[" + std::to_string(k) + "]";
      const auto c = read_cell(occ[k], D, path, where);
      std::size_t idx = 0, stride = 1;
      for (std::size_t d = 0; d < D; ++d) {
        if (c[d] < 0 || c[d] >= g.shape[d])
          throw InputError(path + ": " + where + " index " + std::to_string(d) + " is outside 0.." +
                           std::to_string(g.shape[d] - 1));
        idx += stride * static_cast<std::size_t>(c[d]);
        stride *= static_cast<std::size_t>(g.shape[d]);
      }
      g.occupied[idx] = 1;
    }
  } else {
    const json& runs = detail::json_array(j, "runs", path, "top level");
    std::size_t pos = 0;
    bool occupied = false;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const auto n = static_cast<std::size_t>(
          detail::json_integer(runs[k], path, "runs[" + std::to_string(k) + "]", 0, static_cast<long long>(total)));
      if (n > total - pos) throw InputError(path + ": \"runs\" cover more cells than the shape has");
      if (occupied) g.occupied.fill(pos, pos + n, true);
      pos += n;
      occupied = !occupied;
    }
    if (pos != total)
      throw InputError(path + ": \"runs\" cover " + std::to_string(pos) + " of " + std::to_string(total) + " cells");
  }
  return g;
}

kernel::GridND read_moving_obstacles_json(const std::string& path) {
  const json j = detail::parse_json_file(path);
  if (!j.is_object()) throw InputError(path + ": expected a JSON object with \"space\" and \"steps\"");
  kernel::GridND g;
  g.shape = read_shape(detail::json_array(j, "space", path, "top level"), path, "space", 1, 3);
  const std::size_t S = g.shape.size();
  if (!j.contains("steps")) throw InputError(path + ": \"steps\": missing");
  const int T = static_cast<int>(
      detail::json_integer(j["steps"], path, "\"steps\"", 2, static_cast<long long>(kernel::kMaxGridCells)));
  g.shape.push_back(T);
  const std::size_t total = cell_count(g.shape, path);
  g.occupied.assign(total, 0);
  auto mark = [&](const std::vector<long long>& c, int t) {
    std::size_t idx = 0, stride = 1;
    for (std::size_t d = 0; d < S; ++d) {
      if (c[d] < 0 || c[d] >= g.shape[d]) return;  // moved out of the space
      idx += stride * static_cast<std::size_t>(c[d]);
      stride *= static_cast<std::size_t>(g.shape[d]);
    }
    g.occupied[idx + stride * static_cast<std::size_t>(t)] = 1;
  };
  if (j.contains("static")) {
    const json& st = detail::json_array(j, "static", path, "top level");
    if (st.size() > total) throw InputError(path + ": \"static\" lists more cells than the space has");
    for (std::size_t k = 0; k < st.size(); ++k) {
      const std::string where = "static[" + std::to_string(k) + "]";
      const auto c = read_cell(st[k], S, path, where);
      // A standing obstacle outside the space is a mistake in the file (a moving one may enter or leave it).
      for (std::size_t d = 0; d < S; ++d)
        if (c[d] < 0 || c[d] >= g.shape[d])
          throw InputError(path + ": " + where + " index " + std::to_string(d) + " is outside 0.." +
                           std::to_string(g.shape[d] - 1) + " (a standing obstacle must lie in the space)");
      for (int t = 0; t < T; ++t) mark(c, t);
    }
  }
  std::size_t work = 0;
  if (j.contains("moving")) {
    const json& mv = detail::json_array(j, "moving", path, "top level");
    for (std::size_t m = 0; m < mv.size(); ++m) {
      const std::string where = "moving[" + std::to_string(m) + "]";
      const auto& o = mv[m];
      const json& cells = detail::json_array(o, "cells", path, where);
      if (!o.contains("velocity")) throw InputError(path + ": " + where + ": missing \"velocity\"");
      const auto vel = read_cell(o["velocity"], S, path, where + ".velocity");
      for (std::size_t d = 0; d < S; ++d)
        if (vel[d] < -(1LL << 20) || vel[d] > (1LL << 20))
          throw InputError(path + ": " + where + ".velocity: more than 2^20 cells per step");
      for (std::size_t k = 0; k < cells.size(); ++k) {
        // Each moving cell marks T cells: more marks than 8 per grid cell is no real scene, only work.
        work += static_cast<std::size_t>(T);
        if (work > 8 * total + (std::size_t{1} << 24))
          throw kernel::LimitExceeded(path + ": " + where +
                                      ": the moving obstacles mark more than 8 times the grid's " +
                                      std::to_string(total) + " cells");
        const auto c = read_cell(cells[k], S, path, where + ".cells[" + std::to_string(k) + "]");
        for (int t = 0; t < T; ++t) {
          std::vector<long long> p = c;
          for (std::size_t d = 0; d < S; ++d) p[d] += vel[d] * t;  // |c| < 2^31, |v t| < 2^51: no overflow
          mark(p, t);
        }
      }
    }
  }
  return g;
}

}  // namespace hsig::io
