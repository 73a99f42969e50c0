// Reading JSON input files (internal): bounded in size and nesting, and typed accessors that check type and
// range instead of truncating (a 2^32 where an int is expected is an error, not 0).  Messages name the file and
// the JSON place in hsig's own words.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace hsig::io::detail {

/// Parses the file (at most kMaxJsonBytes, nesting at most kMaxJsonDepth).  Throws kernel::InputError naming the
/// file and the byte offset.
nlohmann::json parse_json_file(const std::string& path);
/// Parses JSON text; `source` names it in messages.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

/// An integer in [lo, hi] at `where` of `source`; InputError otherwise ("must be an integer in lo .. hi").
long long json_integer(const nlohmann::json& j, const std::string& source, const std::string& where, long long lo,
                       long long hi);
/// A finite number at `where`; InputError for null (NaN or infinity written by some tools), strings, ...
double json_number(const nlohmann::json& j, const std::string& source, const std::string& where);
/// The array at key `key` of object `j`; InputError when missing or not an array.
const nlohmann::json& json_array(const nlohmann::json& j, const char* key, const std::string& source,
                                 const std::string& where);

}  // namespace hsig::io::detail
