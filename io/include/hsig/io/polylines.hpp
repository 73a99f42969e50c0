// Polylines out as OBJ (`l` lines, one object per polyline) or PLY (vertices and edges), for MeshLab and other 3-D
// viewers: planned paths and skeleton loops.  A fourth coordinate (time) goes into a comment (OBJ) or a `t`
// property (PLY).
#pragma once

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

}  // namespace hsig::io
