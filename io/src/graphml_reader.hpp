// GraphML roadmaps read as a stream (internal to io): expat's event parser fed in blocks, each node and edge stored
// as it ends, so that memory follows the graph (about 100 bytes a node and 16 an edge) and not a document tree.
#pragma once

#include <string>

#include "format_modules.hpp"
#include "hsig/io/detail/input_file.hpp"

namespace hsig::io::detail {

/// Reads the GraphML file open in `in` (named `path` in messages) into `out`: vertices in the order of their
/// <node> elements, with the values of the keys named x, y, z, t and collapse (kRoadmapAbsent where neither the
/// node nor its key's <default> gives one), and edges with the key named weight.  Other keys are ignored.  Throws
/// InputError naming the file and the line: malformed XML, a directed graph or edge, a second graph, a hyperedge, a
/// node id given twice, an edge end the file does not define, a value that is not a number, nesting deeper than
/// `max_depth`, a file of more than `max_bytes` (refused as InputFile::read_all refuses it).
void read_graphml(InputFile& in, const std::string& path, ParsedRoadmap& out, std::size_t max_depth,
                  std::size_t max_bytes);

}  // namespace hsig::io::detail
