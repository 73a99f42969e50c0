#include "hsig/io/detail/json_read.hpp"

#include <cctype>
#include <cmath>

#include "hsig/io/detail/input_file.hpp"
#include "hsig/kernel/errors.hpp"

namespace hsig::io::detail {

using kernel::InputError;
using nlohmann::json;

json parse_json_text(const std::string& text, const std::string& source) {
  // The callback sees every value as it is parsed: deep nesting is refused before it is built.
  const json::parser_callback_t bound_depth = [&](int depth, json::parse_event_t, json&) {
    if (depth > static_cast<int>(kMaxJsonDepth))
      throw InputError(source + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return true;
  };
  try {
    return json::parse(text, bound_depth);
  } catch (const json::parse_error& e) {
    std::string why = "invalid JSON";
    if (e.id == 101) why = "invalid JSON (syntax error)";
    if (e.id == 406) why = "a number out of range";
    if (e.id == 316 || e.id == 101) {
      const std::string w = e.what();
      if (w.find("UTF-8") != std::string::npos) why = "invalid UTF-8 in JSON text";
    }
    throw InputError(source + ": byte " + std::to_string(e.byte) + ": " + why);
  } catch (const json::out_of_range& e) {
    if (e.id == 406) throw InputError(source + ": invalid JSON: a number out of range");
    throw InputError(source + ": invalid JSON");
  } catch (const json::exception&) {
    throw InputError(source + ": invalid JSON");
  }
}

json parse_json_file(const std::string& path) {
  InputFile f(path, true);
  // hsig's JSON inputs are objects or arrays: a text that starts otherwise (/dev/zero's NULs) is refused at its first
  // block, before up to kMaxJsonBytes are read.
  return parse_json_text(f.read_all(kMaxJsonBytes,
                                    [&](const std::string& head) {
                                      const auto at = head.find_first_not_of(" \t\r\n");
                                      if (at != std::string::npos && head[at] != '{' && head[at] != '[')
                                        throw InputError(path + ": not JSON of hsig's kinds (the text starts with " +
                                                         (std::isprint(static_cast<unsigned char>(head[at]))
                                                              ? "'" + std::string(1, head[at]) + "'"
                                                              : "byte " + std::to_string(static_cast<unsigned char>(head[at]))) +
                                                         ", not '{' or '[')");
                                    }),
                         path);
}

long long json_integer(const json& j, const std::string& source, const std::string& where, long long lo, long long hi) {
  auto fail = [&] {
    throw InputError(source + ": " + where + ": must be an integer in " + std::to_string(lo) + " .. " +
                     std::to_string(hi));
  };
  if (j.is_number_unsigned()) {
    const auto v = j.get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(hi) || (lo > 0 && v < static_cast<std::uint64_t>(lo))) fail();
    return static_cast<long long>(v);
  }
  if (j.is_number_integer()) {
    const auto v = j.get<std::int64_t>();
    if (v < lo || v > hi) fail();
    return v;
  }
  if (j.is_number_float()) {
    const double d = j.get<double>();
    if (d == std::floor(d) && d >= static_cast<double>(lo) && d <= static_cast<double>(hi))
      return static_cast<long long>(d);
  }
  fail();
  return 0;
}

double json_number(const json& j, const std::string& source, const std::string& where) {
  if (j.is_null()) throw InputError(source + ": " + where + ": null where a number is expected (NaN or infinity?)");
  if (!j.is_number()) throw InputError(source + ": " + where + ": not a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(source + ": " + where + ": not a finite number");
  return v;
}

const json& json_array(const json& j, const char* key, const std::string& source, const std::string& where) {
  if (!j.is_object()) throw InputError(source + ": " + where + ": expected a JSON object");
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(source + ": " + where + ": missing \"" + key + "\"");
  if (!it->is_array()) throw InputError(source + ": " + where + ".\"" + key + "\": expected an array");
  return *it;
}

}  // namespace hsig::io::detail
