// Chains in every file format hsig reads and writes, chosen by extension: chain JSON (.json, any D), OBJ and PLY
// (.obj, .ply, D = 3: points, polylines or triangles) and BCC curves (.bcc, read only, sampled into loops).
// In OBJ and PLY the components are the connected pieces of each object (OBJ `o`/`g`, PLY edge property `path`
// or `component`): several loops in one file are several components.
#pragma once

#include <string>

#include "hsig/kernel/chain.hpp"

namespace hsig::io {

/// Reads a chain by extension; BCC curves are sampled with `bcc_samples_per_span` points per span.  Throws
/// kernel::InputError naming the file and the place.
kernel::Chain read_chain_any(const std::string& path, int bcc_samples_per_span = 4);

/// The text of the chain in `format` ("json", "obj", "ply"), or when that is empty in the format of `path`'s
/// extension (.json, .obj, .ply), JSON for a path that names no format (names_no_format: "-", /dev/null, a FIFO).
/// OBJ and PLY hold chains in R^3 with coefficients +-1 (a -1 simplex is written reversed); others are refused
/// with kernel::InputError naming the path.
std::string chain_file_text(const kernel::Chain& chain, const std::string& path, const std::string& format = {});

/// chain_file_text written to `path` (all or nothing, see OutputSet).
void write_chain_any(const std::string& path, const kernel::Chain& chain, const std::string& format = {});

/// OBJ and PLY readers and writers (also used through the functions above).
kernel::Chain read_chain_obj(const std::string& path);
kernel::Chain read_chain_ply(const std::string& path);
std::string chain_obj_text(const kernel::Chain& chain);
std::string chain_ply_text(const kernel::Chain& chain);

}  // namespace hsig::io
