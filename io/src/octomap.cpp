#include "hsig/io/octomap.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <new>
#include <sstream>

#include "format_modules.hpp"
#include "hsig/io/detail/child_process.hpp"
#include "hsig/io/detail/input_file.hpp"
#include "hsig/io/file_kind.hpp"
#include "hsig/kernel/errors.hpp"

namespace hsig::io {

using kernel::InputError;

namespace {

constexpr std::size_t kMaxOctoMapBytes = std::size_t{1} << 30;

// The header OctoMap writes: a comment line, then "id", "size", "res" in some order, then "data".  Checked here
// with bounds before OctoMap's reader sees the rest.
struct Header {
  std::string id;
  double res = 0;
  std::size_t data_offset = 0;
};

Header parse_header(const std::string& bytes, const std::string& path, bool binary) {
  const std::string first = binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file";
  if (bytes.compare(0, first.size(), first) != 0)
    throw InputError(path + ": line 1: not an OctoMap " + (binary ? ".bt" : ".ot") + " file (expected '" + first +
                     "')");
  Header h;
  std::size_t at = 0;
  bool have_res = false;
  for (int line = 1; line <= 64; ++line) {
    const std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos || end - at > 1024)
      throw InputError(path + ": line " + std::to_string(line) + ": the header ends before 'data'");
    const std::string text = bytes.substr(at, end - at);
    at = end + 1;
    if (text.empty() || text[0] == '#') continue;
    std::istringstream w(text);
    std::string key;
    w >> key;
    if (key == "data") {
      if (h.id.empty() || !have_res)
        throw InputError(path + ": line " + std::to_string(line) + ": 'data' before 'id' and 'res'");
      h.data_offset = at;
      return h;
    }
    if (key == "id") {
      w >> h.id;
    } else if (key == "res") {
      w >> h.res;
      if (!w || !std::isfinite(h.res) || !(h.res > 1e-6) || h.res > 1e6)
        throw InputError(path + ": line " + std::to_string(line) + ": 'res' must be a number in (1e-6, 1e6]");
      have_res = true;
    } else if (key != "size") {
      throw InputError(path + ": line " + std::to_string(line) + ": unknown header entry '" + key.substr(0, 40) + "'");
    }
  }
  throw InputError(path + ": the header has no 'data' line");
}

}  // namespace

OctoMapGrid read_octomap(const std::string& path, const OctoMapOptions& opt) {
  const bool binary = has_extension(path, ".bt");
  if (!binary && !has_extension(path, ".ot")) throw InputError(path + ": not an OctoMap file (.bt or .ot)");
  detail::InputFile f(path, true);
  const std::string bytes = f.read_all(kMaxOctoMapBytes);
  const Header h = parse_header(bytes, path, binary);
  if (binary && h.id != "OcTree")
    throw InputError(path + ": a .bt file holds an OcTree, not '" + h.id.substr(0, 40) + "'");
  if (!binary && h.id != "OcTree" && h.id != "ColorOcTree" && h.id != "OcTreeStamped")
    throw InputError(path + ": the tree type '" + h.id.substr(0, 40) +
                     "' is not an occupancy map hsig reads (OcTree, ColorOcTree, OcTreeStamped)");
  // The child sends a status byte, then a message (status 1) or the grid: shape, origin, resolutions, leaf counts,
  // then a byte per cell (bit 0 occupied, bit 1 unknown).
  const detail::OctoMapModule& octomap = detail::octomap_module();
  const detail::OctoMapJob job{&path, &bytes, h.data_offset, h.res, binary, &opt};
  auto work = [&](int fd) { octomap.read_in_child(job, fd); };
  OctoMapGrid out;
  std::uint8_t status = 2;
  std::string error;
  auto receive = [&](int fd) {
    if (!detail::read_all(fd, &status, 1)) return false;
    if (status == 1) {
      std::uint64_t n = 0;
      if (!detail::read_all(fd, &n, 8) || n > 1024) return false;
      error.resize(static_cast<std::size_t>(n));
      return detail::read_all(fd, error.data(), error.size());
    }
    std::int64_t shape[3];
    double numbers[5];
    std::uint64_t leaves[2];
    if (status != 0 || !detail::read_all(fd, shape, sizeof shape) || !detail::read_all(fd, numbers, sizeof numbers) ||
        !detail::read_all(fd, leaves, sizeof leaves))
      return false;
    const std::size_t cells = kernel::checked_cell_count({shape[0], shape[1], shape[2]}, path, opt.max_cells);
    out.grid.shape = {static_cast<int>(shape[0]), static_cast<int>(shape[1]), static_cast<int>(shape[2])};
    out.origin = {numbers[0], numbers[1], numbers[2]};
    out.resolution = numbers[3];
    out.tree_resolution = numbers[4];
    out.occupied_leaves = leaves[0];
    out.free_leaves = leaves[1];
    std::vector<std::uint8_t> bytes_in(cells);
    if (!detail::read_all(fd, bytes_in.data(), cells)) return false;
    out.grid.occupied.resize(cells);
    out.unknown.resize(cells);
    for (std::size_t i = 0; i < cells; ++i) {
      out.grid.occupied[i] = bytes_in[i] & 1;
      out.unknown[i] = (bytes_in[i] >> 1) & 1;
    }
    return true;
  };
  const double seconds = std::min(opt.time_limit_seconds, 10.0 + static_cast<double>(bytes.size()) / 4194304.0);
  const std::string why = detail::run_in_child(work, receive, {opt.memory_limit_bytes, seconds});
  if (!why.empty()) throw InputError(path + ": the OctoMap reader " + why);
  if (status == 1) throw InputError(error);
  return out;
}

}  // namespace hsig::io
