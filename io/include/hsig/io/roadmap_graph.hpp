// Readers of roadmaps (geometric graphs) with BGL's GraphML and Graphviz readers: vertex keys x, y and optionally
// z, t (coordinates in R^2..R^4), optional edge key weight, into kernel::Roadmap.
#pragma once

#include <string>

#include "hsig/kernel/roadmap.hpp"

namespace hsig::io {

/// Reads GraphML, or Graphviz by extension (.dot / .gv: node attributes x, y[, z, t], edge attribute weight).
/// Throws kernel::InputError naming the file on malformed input, missing or non-finite coordinates, or bad weights.
kernel::Roadmap read_roadmap(const std::string& path);

}  // namespace hsig::io
