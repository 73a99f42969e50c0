// Chain files in JSON (docs/design.md §5): {"dimension", "components": [{"name", "vertices", "simplices",
// "coefficients"}]} to and from kernel::Chain, with errors that name the file and the JSON path.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hsig/kernel/chain.hpp"

namespace hsig::io {

/// Parses a chain from JSON; `source` names it in messages (kernel::InputError: types, ranges, indices, NaN).
kernel::Chain chain_from_json(const nlohmann::json& j, const std::string& source);
kernel::Chain read_chain_json(const std::string& path);
nlohmann::json chain_to_json(const kernel::Chain& chain);
/// chain_to_json(chain).dump() written directly, without the DOM (a tenth of its memory on large chains): the same
/// keys in the same order, numbers in their shortest round-trip form.
std::string chain_json_text(const kernel::Chain& chain);

}  // namespace hsig::io
