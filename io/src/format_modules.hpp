// The readers that need a large library — assimp (meshes), OctoMap (.bt / .ot) and Boost.Graph's parsers
// (Graphviz, GraphML) — live in loadable modules, opened on the first file of their kind, so that a program which
// never reads such a file does not load those libraries at start (about 10 ms of every command's start-up).
// Internal to io: the modules and the readers that call them include this; it is not installed.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hsig/io/octomap.hpp"

namespace hsig::io::detail {

/// Bumped whenever a table below changes, so that a module of another build is refused instead of misread.
constexpr int kFormatModuleAbi = 2;

/// The most vertices and triangles a mesh file may hold (checked by the child and again by the parent).
constexpr std::uint64_t kMaxMeshVertices = std::uint64_t{1} << 28;
constexpr std::uint64_t kMaxMeshFaces = std::uint64_t{1} << 28;

/// assimp: the mesh reader's child process (see mesh_assimp.cpp for what it writes down the pipe).
struct MeshModule {
  int abi;
  /// True when assimp has an importer for the extension ".obj", ".stl", ...
  bool (*extension_supported)(const char* extension);
  /// In the child: imports the mesh `path`, whose bytes the parent read (`bytes`), and writes status, counts,
  /// coordinates and indices to `fd`.
  void (*import_in_child)(const char* path, const std::string& bytes, int fd, std::size_t memory_limit_bytes);
};

/// What the OctoMap reader's child is given: the file's bytes, the header hsig checked, and the options.
struct OctoMapJob {
  const std::string* path;
  const std::string* bytes;
  std::size_t data_offset;  ///< where the binary data starts (after "data")
  double resolution;        ///< the header's "res"
  bool binary;              ///< .bt (an OcTree's binary data) or .ot (any tree, with its own header)
  const OctoMapOptions* options;
};
/// OctoMap: the reader's child process (see octomap.cpp for what it writes down the pipe).
struct OctoMapModule {
  int abi;
  /// In the child: reads the tree, grids it and writes status and grid (or a message) to `fd`.
  void (*read_in_child)(const OctoMapJob& job, int fd);
};

/// A roadmap file as Boost's parsers give it: per vertex x, y, z, t, collapse (kRoadmapAbsent where the file has
/// none), per edge its ends and weight.
constexpr double kRoadmapAbsent = -1.7976931348623157e308;
struct ParsedRoadmap {
  std::vector<std::array<double, 5>> vertices;
  struct Edge {
    std::uint32_t a, b;
    double weight;
  };
  std::vector<Edge> edges;
};
/// Boost.Graph: the Graphviz and GraphML parsers.
struct GraphModule {
  int abi;
  /// Parses `text` (Graphviz when `dot`, else GraphML) into `out`; false with Boost's message in `error`.
  bool (*parse)(const std::string& text, bool dot, ParsedRoadmap& out, std::string& error);
};

/// The tables, each module loaded on first use (thread-safe).  Throws std::runtime_error naming the module and
/// the places searched when it cannot be loaded: $HSIG_MODULE_DIR alone when set, else the build tree,
/// <exe>/../lib/hsig and the installed library folder.
const MeshModule& mesh_module();
const OctoMapModule& octomap_module();
const GraphModule& graph_module();

}  // namespace hsig::io::detail
