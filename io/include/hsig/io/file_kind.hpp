// What kind of file a path names, by its extension: the one place where hsig decides which reader a path gets.
#pragma once

#include <string>

namespace hsig::io {

/// True when `path` ends with `extension` (e.g. ".json"), compared without regard to ASCII case.
bool has_extension(const std::string& path, const std::string& extension);
/// True when `path` names no format: standard output ("-"), or a last path component without a '.' (a device such as
/// /dev/null or /dev/stdout, a FIFO).  Such an output takes the default format of its kind.
bool names_no_format(const std::string& path);

/// The planning maps hsig reads.
enum class MapKind {
  Map2D,     ///< .map (MovingAI), .pgm, .png, .yaml/.yml (ROS map_server)
  GridND,    ///< .json: a D-dimensional occupancy grid
  TimeGrid,  ///< .time.json: moving obstacles, expanded into a space-time grid
  Roadmap,   ///< .graphml, .dot, .gv: a geometric graph
  MeshScene,  ///< mesh files voxelized over a workspace box (not chosen by extension: plan --obstacles)
  OctoMap     ///< .bt, .ot: an OctoMap occupancy tree, as a 3-D grid in world coordinates
};
std::string to_string(MapKind k);

/// The kind of map `path` holds, by extension; throws kernel::InputError naming the path when none fits.
MapKind map_kind_of(const std::string& path);

}  // namespace hsig::io
