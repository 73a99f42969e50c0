// The task layer's shared pieces: option parsers, exit statuses and messages, and the default resource bounds.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "hsig/tasks/errors.hpp"
#include "hsig/tasks/limits.hpp"
#include "hsig/tasks/parse.hpp"
#include "hsig/tasks/skeleton.hpp"

namespace hsig::tasks {

std::size_t default_memory_bound() {
  std::size_t avail = 0;
  if (std::FILE* f = std::fopen("/proc/meminfo", "r")) {
    char line[256];
    unsigned long long kb = 0;
    while (std::fgets(line, sizeof line, f))
      if (std::sscanf(line, "MemAvailable: %llu kB", &kb) == 1) {
        avail = static_cast<std::size_t>(kb) << 10;
        break;
      }
    std::fclose(f);
  }
  if (avail == 0) {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    avail = pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) : std::size_t{8}
                                                                                                        << 30;
  }
  for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    struct rlimit lim {};
    if (::getrlimit(resource, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
      avail = std::min<std::size_t>(avail, static_cast<std::size_t>(lim.rlim_cur));
  }
  return std::max<std::size_t>(avail / 4, std::size_t{64} << 20);
}

std::size_t default_skeleton_cells() {
  return std::min<std::size_t>(kDefaultMaxSkeletonCells, 2 * default_memory_bound() / 48);
}

int exit_status_of(const std::exception& e) {
  if (dynamic_cast<const kernel::CheckFailed*>(&e)) return kCheckFailed;
  return kBadInput;
}

std::string message_of(const std::exception& e) {
  if (dynamic_cast<const kernel::CheckFailed*>(&e)) return std::string("check failed: ") + e.what();
  if (dynamic_cast<const kernel::DegenerateGeometry*>(&e)) return std::string("degenerate geometry: ") + e.what();
  if (dynamic_cast<const std::bad_alloc*>(&e))
    return "error: out of memory (lower the bounds, e.g. --max-memory, or give a smaller input)";
  return std::string("error: ") + e.what();
}

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

double parse_double(const std::string& tok, const std::string& option) {
  const std::string t = trimmed(tok);
  if (t.empty()) throw OptionError(option, "an entry is empty");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) throw OptionError(option, "'" + t + "' is not a number");
  if (!std::isfinite(v) || errno == ERANGE) throw OptionError(option, "'" + t + "' is not a finite number");
  return v;
}

// An integer entry of a list (cells, signature entries): digits only, within lo .. hi.
long long parse_integer_entry(const std::string& tok, const std::string& option, long long lo, long long hi) {
  const std::string t = trimmed(tok);
  if (t.empty()) throw OptionError(option, "an entry is empty");
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (end != t.c_str() + t.size()) throw OptionError(option, "'" + t + "' is not an integer");
  if (errno == ERANGE || v < lo || v > hi)
    throw OptionError(option, "'" + t + "' is outside " + std::to_string(lo) + " .. " + std::to_string(hi));
  return v;
}

}  // namespace

double parse_number(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, option);
  if (v.size() != 1) throw OptionError(option, "expects one number");
  return v[0];
}

long long parse_integer(const std::string& text, const std::string& option, long long lo, long long hi) {
  const double v = parse_number(text, option);
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
    throw OptionError(option, "must be an integer in " + std::to_string(lo) + " .. " + std::to_string(hi));
  return static_cast<long long>(v);
}

Eigen::AlignedBox3d parse_box(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, option);
  if (v.size() != 6) throw OptionError(option, "needs xmin,ymin,zmin,xmax,ymax,zmax");
  const Eigen::Vector3d lo(v[0], v[1], v[2]), hi(v[3], v[4], v[5]);
  if (!(lo.array() < hi.array()).all()) throw OptionError(option, "needs xmin < xmax, ymin < ymax, zmin < zmax");
  // Finite corners can still span more than a double holds (-1e308 .. 1e308): the box's sides must be finite.
  if (!(hi - lo).allFinite()) throw OptionError(option, "the box's sides are larger than a double holds");
  return Eigen::AlignedBox3d(lo, hi);
}

std::vector<double> parse_numbers(const std::string& text, const std::string& option) {
  if (trimmed(text).empty()) throw OptionError(option, "needs a value");
  std::vector<double> v;
  for (const auto& tok : split(text, ',')) v.push_back(parse_double(tok, option));
  return v;
}

PointSpec parse_point(const std::string& text, const std::string& option) {
  PointSpec p;
  const std::string t = trimmed(text);
  if (!t.empty() && t[0] == '#') {
    p.vertex = static_cast<std::uint32_t>(parse_integer_entry(t.substr(1), option, 0, 0xFFFFFFFEll));
    return p;
  }
  p.coords = parse_numbers(t, option);
  return p;
}

std::vector<std::optional<std::size_t>> split_range(const std::string& text, const std::string& option) {
  const auto parts = split(text, ':');
  if (parts.size() < 2 || parts.size() > 3) throw OptionError(option, "expected FROM:TO or FROM:TO:STEP");
  std::vector<std::optional<std::size_t>> out(3);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& t = parts[i];
    if (t.empty()) continue;
    if (t.size() > 12 || t.find_first_not_of("0123456789") != std::string::npos)
      throw OptionError(option, "'" + t.substr(0, 20) + "' is not a non-negative integer below 10^12");
    out[i] = static_cast<std::size_t>(std::stoull(t));
  }
  if (out[2] && *out[2] == 0) throw OptionError(option, "the step must be at least 1");
  return out;
}

std::vector<std::vector<long long>> parse_cells(const std::string& text, const std::string& option) {
  std::vector<std::vector<long long>> cells;
  for (const auto& part : split(text, ';')) {
    if (trimmed(part).empty()) continue;
    std::vector<long long> c;
    for (const auto& tok : split(part, ',')) c.push_back(parse_integer_entry(tok, option, INT_MIN, INT_MAX));
    cells.push_back(std::move(c));
  }
  if (cells.empty()) throw OptionError(option, "needs at least one cell");
  return cells;
}

std::vector<std::vector<double>> parse_point_list(const std::string& text, const std::string& option) {
  std::vector<std::vector<double>> points;
  for (const auto& part : split(text, ';')) {
    if (trimmed(part).empty()) continue;
    points.push_back(parse_numbers(part, option));
  }
  if (points.empty()) throw OptionError(option, "needs at least one point");
  return points;
}

std::vector<SignatureSpec> parse_signatures(const std::string& text, const std::string& option) {
  std::vector<SignatureSpec> out;
  for (const auto& part : split(text, ';')) {
    if (trimmed(part).empty()) continue;
    SignatureSpec s;
    const auto toks = split(part, ',');
    const bool sparse = part.find(':') != std::string::npos;
    search::SparseSignature e;
    for (std::size_t i = 0; i < toks.size(); ++i) {
      if (sparse) {
        const auto kv = split(toks[i], ':');
        if (kv.size() != 2) throw OptionError(option, "'" + trimmed(toks[i]) + "' is not obstacle:value");
        const auto k = parse_integer_entry(kv[0], option, 0, INT32_MAX);
        const auto v = parse_integer_entry(kv[1], option, INT32_MIN, INT32_MAX);
        for (const auto& [k0, v0] : e)
          if (k0 == static_cast<std::uint32_t>(k))
            throw OptionError(option, "obstacle " + std::to_string(k) + " is given twice");
        e.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::int32_t>(v));
        s.max_obstacle = std::max<std::size_t>(s.max_obstacle, static_cast<std::size_t>(k));
      } else {
        const auto v = parse_integer_entry(toks[i], option, INT32_MIN, INT32_MAX);
        if (v) e.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::int32_t>(v));
      }
    }
    s.entries = search::normalized(std::move(e));
    if (!sparse) s.dense_length = toks.size();
    out.push_back(std::move(s));
  }
  if (out.empty()) throw OptionError(option, "needs at least one signature");
  return out;
}

search::SparseSignature signature_for(const SignatureSpec& s, std::size_t obstacles, const std::string& option) {
  if (s.dense_length && *s.dense_length != obstacles)
    throw OptionError(option, "a dense signature needs " + std::to_string(obstacles) +
                                  " entries (one per obstacle), "
                                  "this one has " +
                                  std::to_string(*s.dense_length));
  if (!s.dense_length && !s.entries.empty() && s.max_obstacle >= obstacles)
    throw OptionError(option, "obstacle " + std::to_string(s.max_obstacle) + " does not exist (the map has " +
                                  std::to_string(obstacles) + ", numbered from 0)");
  return s.entries;
}

}  // namespace hsig::tasks
