// Chain files (DESIGN.md §5): JSON {"dimension", "components": [{"name", "vertices", "simplices",
// "coefficients"}]} to and from hsig::Chain, with errors that name the file and the JSON path.
#pragma once

#include "hsig/kernel/chain.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace hsig::io {

// Parses a chain from JSON text; `source` names it in error messages (InputError).
Chain chain_from_json(const nlohmann::json& j, const std::string& source);
Chain read_chain_json(const std::string& path);
nlohmann::json chain_to_json(const Chain& chain);
void write_chain_json(const std::string& path, const Chain& chain);

// Reads a chain by file extension: .json (chain file), .bcc (closed loops, sampled), .obj (polylines `l` or
// triangles `f`, D = 3).
Chain read_chain_any(const std::string& path, int bcc_samples_per_segment = 4);

}  // namespace hsig::io
