#include "hsig/io/scenarios.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "hsig/io/detail/input_file.hpp"
#include "hsig/kernel/errors.hpp"

namespace hsig::io {

using kernel::InputError;

namespace {

constexpr long long kMaxSide = 1 << 20;  // as the map readers
constexpr std::size_t kMaxMapName = 4096;

// The nine fields: tab-separated when the map name holds spaces, else any whitespace.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  for (char c : line) {
    if (c == '\t') {
      f.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  f.push_back(cur);
  if (f.size() == 9) return f;
  f.clear();
  std::istringstream ss(line);
  std::string t;
  while (ss >> t && f.size() < 10) f.push_back(t);
  return f;
}

long long integer(const std::string& t, const std::string& where, const char* name, long long lo, long long hi) {
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE || v < lo || v > hi)
    throw InputError(where + name + " '" + t.substr(0, 40) + "' is not an integer in " + std::to_string(lo) + " .. " +
                     std::to_string(hi));
  return v;
}

}  // namespace

std::vector<Scenario> read_movingai_scenarios(const std::string& path) {
  detail::InputFile f(path, false);
  std::string line;
  while (f.next_line(line) && line.find_first_not_of(" \t\r") == std::string::npos) {
  }
  {
    std::istringstream ss(line);
    std::string word, number;
    ss >> word >> number;
    if (word != "version" || (number != "1" && number != "1.0"))
      throw InputError(f.where() + "expected 'version 1' (MovingAI scenario file), got '" + line.substr(0, 40) + "'");
  }
  std::vector<Scenario> out;
  while (f.next_line(line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (out.size() == kMaxScenarios)
      throw InputError(f.where() + "more than " + std::to_string(kMaxScenarios) + " scenarios (the limit)");
    const auto w = fields(line);
    if (w.size() != 9)
      throw InputError(f.where() +
                       "expected nine fields (bucket map width height start-x start-y goal-x goal-y optimal)");
    Scenario s;
    s.index = out.size();
    s.line = f.line_number();
    const std::string at = f.where();
    s.bucket = static_cast<int>(integer(w[0], at, "bucket", 0, 1 << 30));
    if (w[1].empty() || w[1].size() > kMaxMapName) throw InputError(at + "the map name is empty or too long");
    s.map = w[1];
    s.map_width = static_cast<int>(integer(w[2], at, "map width", 1, kMaxSide));
    s.map_height = static_cast<int>(integer(w[3], at, "map height", 1, kMaxSide));
    s.start_x = static_cast<int>(integer(w[4], at, "start x", 0, s.map_width - 1));
    s.start_y = static_cast<int>(integer(w[5], at, "start y", 0, s.map_height - 1));
    s.goal_x = static_cast<int>(integer(w[6], at, "goal x", 0, s.map_width - 1));
    s.goal_y = static_cast<int>(integer(w[7], at, "goal y", 0, s.map_height - 1));
    const std::string& t = w[8];
    errno = 0;
    char* end = nullptr;
    s.optimal = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(s.optimal) || s.optimal < 0)
      throw InputError(at + "optimal length '" + t.substr(0, 40) + "' is not a finite number >= 0");
    for (char c : t.substr(0, t.find_first_of("eE")))
      if (c >= '0' && c <= '9' && (s.optimal_digits > 0 || c != '0')) ++s.optimal_digits;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace hsig::io
