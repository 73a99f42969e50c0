// The readers under fuzzing, by name: each takes one input file and either reads it or throws kernel::InputError
// (or kernel::DegenerateGeometry for geometry a reader rejects).  Anything else — a crash, a hang, another
// exception, an allocation past the limits — is a defect.  Shared by the libFuzzer targets (fuzz/) and by the
// regression test that replays data/fuzz/ (tests/test_fuzz_regressions.cpp).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "hsig/io/bcc.hpp"
#include "hsig/io/chain_files.hpp"
#include "hsig/io/chain_json.hpp"
#include "hsig/io/grid_json.hpp"
#include "hsig/io/linking_certificate.hpp"
#include "hsig/io/map2d.hpp"
#include "hsig/io/mesh.hpp"
#include "hsig/io/octomap.hpp"
#include "hsig/io/roadmap_graph.hpp"
#include "hsig/io/scenarios.hpp"
#include "hsig/tasks/parse.hpp"

namespace hsig::fuzz {

/// A reader under test: `extension` is what the input file must end with for the reader to take it; `fixtures`
/// are files placed beside the input (name, content), e.g. the image a ROS YAML names.
struct ReaderTarget {
  std::string extension;
  std::function<void(const std::string& path)> read;
  std::vector<std::pair<std::string, std::string>> fixtures = {};
};

/// A 4 x 3 binary PGM: the image the ROS YAML inputs name ("img.pgm").
inline std::string fixture_pgm() {
  return std::string("P5\n4 3\n255\n") + std::string("\xff\x00\xff\xff\xff\x00\x00\xff\xff\xff\xff\xff", 12);
}

/// Mesh reading bounded for fuzzing: a hostile file may not hold the fuzzer for more than a few seconds.
inline io::MeshReadOptions fuzz_mesh_options() {
  io::MeshReadOptions o;
  o.time_limit_seconds = 5;
  o.memory_limit_bytes = std::size_t{1} << 30;
  return o;
}

/// OctoMap grids bounded for fuzzing: a hostile tree may span 2^16 voxels a side.
inline io::OctoMapOptions fuzz_octomap_options() {
  io::OctoMapOptions o;
  o.max_cells = std::size_t{1} << 22;
  o.time_limit_seconds = 5;
  o.memory_limit_bytes = std::size_t{1} << 30;
  return o;
}

/// A triangle soup decoded from a file's bytes: byte 0 gives 1 + b % 64 vertices, byte 1 gives 1 + b % 128
/// triangles; then three bytes per vertex (signed, a quarter unit each; -128 .. -123 stand for 1e300, -1e300,
/// 1e-300, NaN, infinity and 2^-30), then three bytes per triangle (vertex indices, modulo the vertex count
/// except 255, which is out of range).  Missing bytes read as 0: small coplanar, duplicate and degenerate
/// configurations are common, which is what exercises the repair.
inline kernel::TriangleMesh mesh_soup(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  std::string bytes;
  if (f) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0 && bytes.size() < (1u << 16)) bytes.append(buf, n);
    std::fclose(f);
  }
  std::size_t at = 0;
  auto next = [&]() -> std::uint8_t { return at < bytes.size() ? static_cast<std::uint8_t>(bytes[at++]) : 0; };
  const int nv = 1 + next() % 64, nf = 1 + next() % 128;
  kernel::TriangleMesh m;
  m.vertices.resize(3, nv);
  const double special[] = {1e300, -1e300, 1e-300, std::nan(""), HUGE_VAL, 0x1p-30};
  for (int v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c) {
      const int b = static_cast<std::int8_t>(next());
      m.vertices(c, v) = b <= -123 ? special[b + 128] : 0.25 * b;
    }
  for (int t = 0; t < nf; ++t) {
    std::array<std::uint32_t, 3> tri{};
    for (auto& i : tri) {
      const std::uint8_t b = next();
      i = b == 255 ? static_cast<std::uint32_t>(nv) : b % static_cast<std::uint32_t>(nv);
    }
    m.faces.push_back(tri);
  }
  return m;
}

/// Every fuzzed reader, by the name of its folder in data/fuzz/.
inline const std::map<std::string, ReaderTarget>& reader_targets() {
  static const std::map<std::string, ReaderTarget> targets = {
      {"chain_json", {".json", [](const std::string& p) { io::read_chain_json(p); }}},
      {"obj", {".obj", [](const std::string& p) { io::read_chain_any(p); }}},
      {"ply", {".ply", [](const std::string& p) { io::read_chain_any(p); }}},
      {"bcc", {".bcc", [](const std::string& p) { io::read_bcc(p); }}},
      {"certificate", {".txt", [](const std::string& p) { io::read_linking_certificate(p); }}},
      {"pgm", {".pgm", [](const std::string& p) { io::read_map_any(p); }}},
      {"png", {".png", [](const std::string& p) { io::read_map_any(p); }}},
      {"ros_yaml", {".yaml", [](const std::string& p) { io::read_map_any(p); }, {{"img.pgm", fixture_pgm()}}}},
      {"movingai", {".map", [](const std::string& p) { io::read_map_any(p); }}},
      {"scen", {".scen", [](const std::string& p) { io::read_movingai_scenarios(p); }}},
      // OctoMap maps: hsig's header checks in process, OctoMap's reader in its sandboxed child.  Replayed by the
      // tests only, as the mesh files: libFuzzer reports the child's own end (its alarm, a crash the sandbox
      // contains) as a finding.  The inputs kept here crashed OctoMap's readers when they still ran in process.
      {"octomap", {".bt", [](const std::string& p) { io::read_octomap(p, fuzz_octomap_options()); }}},
      {"octomap_ot", {".ot", [](const std::string& p) { io::read_octomap(p, fuzz_octomap_options()); }}},
      {"grid_json", {".json", [](const std::string& p) { io::read_grid_json(p); }}},
      {"time_json", {".time.json", [](const std::string& p) { io::read_moving_obstacles_json(p); }}},
      {"graphml", {".graphml", [](const std::string& p) { io::read_roadmap(p); }}},
      {"graphviz", {".dot", [](const std::string& p) { io::read_roadmap(p); }}},
      // Obstacle mesh files: assimp's importer in its sandboxed child, then the CGAL repair.  Replayed by the tests
      // only (regression corpora): libFuzzer sees no coverage in a forked child, and the child's own death (the
      // sandbox doing its job) would be reported as a crash.
      {"mesh_off", {".off", [](const std::string& p) { io::read_obstacle_model({p}, fuzz_mesh_options()); }}},
      {"mesh_stl", {".stl", [](const std::string& p) { io::read_obstacle_model({p}, fuzz_mesh_options()); }}},
      {"mesh_ply", {".ply", [](const std::string& p) { io::read_obstacle_model({p}, fuzz_mesh_options()); }}},
      // The CGAL repair, orientation, splitting and nesting of hostile triangle soups, in process (mesh_soup()).
      {"mesh_soup", {".soup", [](const std::string& p) { kernel::obstacle_model_of(mesh_soup(p), p); }}},
  };
  return targets;
}

/// Writes `content` to `path`; false when it cannot.
inline bool write_file(const std::string& path, const std::string& content) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  return std::fclose(f) == 0 && ok;
}

/// Runs one target on one file; true when it read the file or refused it with an InputError.  Other exceptions
/// propagate (to the fuzzer: a finding).
inline bool run_target(const ReaderTarget& t, const std::string& path) {
  try {
    t.read(path);
    return true;
  } catch (const kernel::InputError&) {
    return true;
  } catch (const kernel::DegenerateGeometry&) {
    return true;
  }
}

/// The option parsers of the task layer on one text (the command line's values), same contract.
inline void parse_options(const std::string& text) {
  try {
    tasks::parse_numbers(text, "--x");
  } catch (const kernel::InputError&) {
  }
  try {
    tasks::parse_point(text, "--x");
  } catch (const kernel::InputError&) {
  }
  try {
    tasks::split_range(text, "--x");
  } catch (const kernel::InputError&) {
  }
  try {
    tasks::parse_cells(text, "--x");
  } catch (const kernel::InputError&) {
  }
  try {
    for (const auto& s : tasks::parse_signatures(text, "--x")) tasks::signature_for(s, 8, "--x");
  } catch (const kernel::InputError&) {
  }
}

}  // namespace hsig::fuzz
