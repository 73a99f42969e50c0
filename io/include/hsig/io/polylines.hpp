// Polylines out as OBJ (`l` lines, one object per polyline) or PLY (vertices and edges), for MeshLab and other 3-D
// viewers: planned paths and skeleton loops.  A fourth coordinate (time) goes into a comment (OBJ) or a `t`
// property (PLY).  Scenes: obstacle voxels as their boundary surface, with coloured polylines, in one file.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hsig::io {

/// One polyline: points in R^D (D >= 2; missing coordinates are written as 0) and a name for its OBJ object.
struct Polyline {
  std::string name;                         ///< the OBJ object's name
  std::vector<std::vector<double>> points;  ///< the vertices in order
  bool closed = false;                      ///< joins the last point to the first
};

/// The text of an OBJ (`obj` true) or ASCII PLY file holding the polylines.
std::string polylines_text(const std::vector<Polyline>& lines, bool obj);

/// A coloured polyline of a scene.
struct ScenePolyline {
  std::string name;                             ///< its OBJ object
  std::vector<std::array<double, 3>> points;    ///< the vertices in order
  std::array<std::uint8_t, 3> colour{0, 0, 0};  ///< RGB of its vertices
  bool closed = false;                          ///< joins the last point to the first
};

/// A scene for 3-D viewers: the boundary of a set of voxels (the faces between an occupied voxel and a free one or
/// the outside, as quads) and coloured polylines.
struct Scene3D {
  std::vector<int> shape;                                      ///< voxels per axis (3)
  std::vector<std::uint8_t> occupied;                          ///< first axis fastest
  std::array<double, 3> origin{0, 0, 0};                       ///< world position of voxel (0, 0, 0)'s lower corner
  double voxel = 1;                                            ///< the voxel's side in world units
  std::array<std::uint8_t, 3> obstacle_colour{150, 150, 150};  ///< RGB of the obstacle surface
  std::vector<ScenePolyline> lines;                            ///< skeleton loops, paths
};

/// Most boundary quads a scene may hold (a larger one is refused rather than written).
constexpr std::size_t kMaxSceneQuads = std::size_t{1} << 24;

/// The boundary quads of the occupied voxels, each as its four corners in lattice units, counter-clockwise seen
/// from the free side (outward normals).  Throws kernel::LimitExceeded past kMaxSceneQuads.
std::vector<std::array<std::array<int, 3>, 4>> voxel_boundary_quads(const std::vector<int>& shape,
                                                                    const std::vector<std::uint8_t>& occupied);

/// The text of an OBJ (`obj`: vertex colours after the coordinates, `f` quads, `l` lines, an object per part) or
/// ASCII PLY (vertex colours, faces and edges) file of the scene; shared lattice corners are written once.
std::string scene_text(const Scene3D& scene, bool obj);

}  // namespace hsig::io
