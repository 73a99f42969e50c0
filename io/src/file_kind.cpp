#include "hsig/io/file_kind.hpp"

#include <cctype>

#include "hsig/kernel/errors.hpp"

namespace hsig::io {

bool names_no_format(const std::string& path) {
  if (path == "-") return true;
  const auto slash = path.find_last_of('/');
  const std::string last = slash == std::string::npos ? path : path.substr(slash + 1);
  return !last.empty() && last.find('.') == std::string::npos;
}

bool has_extension(const std::string& path, const std::string& extension) {
  if (path.size() < extension.size()) return false;
  const std::size_t off = path.size() - extension.size();
  for (std::size_t i = 0; i < extension.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(path[off + i])) !=
        std::tolower(static_cast<unsigned char>(extension[i])))
      return false;
  return true;
}

std::string to_string(MapKind k) {
  switch (k) {
    case MapKind::Map2D: return "2-D map";
    case MapKind::GridND: return "grid JSON";
    case MapKind::TimeGrid: return "space-time grid";
    case MapKind::Roadmap: return "roadmap";
    case MapKind::MeshScene: return "mesh scene";
    case MapKind::OctoMap: return "octomap";
  }
  return "?";
}

MapKind map_kind_of(const std::string& path) {
  if (has_extension(path, ".graphml") || has_extension(path, ".dot") || has_extension(path, ".gv"))
    return MapKind::Roadmap;
  if (has_extension(path, ".time.json")) return MapKind::TimeGrid;
  if (has_extension(path, ".bt") || has_extension(path, ".ot")) return MapKind::OctoMap;
  if (has_extension(path, ".json")) return MapKind::GridND;
  for (const char* e : {".map", ".pgm", ".png", ".yaml", ".yml"})
    if (has_extension(path, e)) return MapKind::Map2D;
  throw kernel::InputError(path +
                           ": unknown map format (expected .map, .pgm, .png, .yaml/.yml, .json, .time.json, "
                           ".graphml, .dot, .gv, .bt or .ot)");
}

}  // namespace hsig::io
