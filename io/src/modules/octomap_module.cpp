// The OctoMap module (format_modules.hpp): OctoMap reads the tree in the reader's child process and hsig grids it.
// Only this file links OctoMap, so that programs load it when they first read a .bt / .ot file, not at start.
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <octomap/OcTreeStamped.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <new>
#include <sstream>

#include "../format_modules.hpp"
#include "hsig/io/detail/fd_io.hpp"
#include "hsig/kernel/errors.hpp"

namespace hsig::io::detail {

namespace {

using kernel::InputError;

// The grid of an occupancy tree.  Fine voxels are the tree's (keys); the grid's cells are `factor` fine voxels a
// side, aligned with the keys.
template <class Tree>
OctoMapGrid grid_of(const Tree& tree, const std::string& path, const OctoMapOptions& opt) {
  OctoMapGrid out;
  out.tree_resolution = tree.getResolution();
  int factor = 1;
  if (opt.resolution) {
    const double f = *opt.resolution / out.tree_resolution;
    if (!(f >= 1) || std::abs(f - std::round(f)) > 1e-6 * f || f > 65536)
      throw InputError(path + ": --resolution " + std::to_string(*opt.resolution) +
                       " is not an integer multiple of the tree's resolution " + std::to_string(out.tree_resolution));
    factor = static_cast<int>(std::round(f));
  }
  out.resolution = out.tree_resolution * factor;
  // Key bounds of the known leaves.
  long long lo[3] = {std::numeric_limits<long long>::max(), 0, 0}, hi[3] = {0, 0, 0};
  lo[1] = lo[2] = lo[0];
  const int depth = static_cast<int>(tree.getTreeDepth());
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const long long side = 1ll << (depth - static_cast<int>(it.getDepth()));
    const octomap::OcTreeKey k = it.getKey();
    for (int d = 0; d < 3; ++d) {
      // A leaf of size s holds the keys [key - key mod s, + s).
      const long long base = static_cast<long long>(k[d]) / side * side;
      lo[d] = std::min(lo[d], base);
      hi[d] = std::max(hi[d], base + side);
    }
    (tree.isNodeOccupied(*it) ? out.occupied_leaves : out.free_leaves) += 1;
  }
  if (out.occupied_leaves + out.free_leaves == 0) throw InputError(path + ": the tree has no known voxels");
  std::vector<long long> shape(3);
  for (int d = 0; d < 3; ++d) {
    lo[d] = lo[d] / factor * factor;
    shape[d] = (hi[d] - lo[d] + factor - 1) / factor;
  }
  const std::size_t cells = kernel::checked_cell_count(shape, path + ": the map's grid", opt.max_cells);
  out.grid.shape = {static_cast<int>(shape[0]), static_cast<int>(shape[1]), static_cast<int>(shape[2])};
  const double centre_key = static_cast<double>(tree.coordToKey(0.0));  // keys are offset: coordinate 0 is this key
  for (int d = 0; d < 3; ++d) out.origin[d] = (static_cast<double>(lo[d]) - centre_key) * out.tree_resolution;
  // Per cell: occupied flag, and the fine voxels known free (a cell is free when all factor^3 are).
  std::vector<std::uint8_t> occ(cells, 0);
  std::vector<std::uint32_t> known_free(cells, 0);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const long long side = 1ll << (depth - static_cast<int>(it.getDepth()));
    const octomap::OcTreeKey k = it.getKey();
    long long a[3], b[3];
    for (int d = 0; d < 3; ++d) {
      a[d] = static_cast<long long>(k[d]) / side * side - lo[d];
      b[d] = a[d] + side;
    }
    const bool occupied = tree.isNodeOccupied(*it);
    for (long long z = a[2] / factor; z * factor < b[2]; ++z)
      for (long long y = a[1] / factor; y * factor < b[1]; ++y)
        for (long long x = a[0] / factor; x * factor < b[0]; ++x) {
          const std::size_t i = static_cast<std::size_t>((z * shape[1] + y) * shape[0] + x);
          if (occupied) {
            occ[i] = 1;
            continue;
          }
          // The fine voxels of this free leaf inside cell (x, y, z).
          std::uint64_t n = 1;
          for (int d = 0; d < 3; ++d) {
            const long long c = d == 0 ? x : d == 1 ? y : z;
            n *= static_cast<std::uint64_t>(std::min(b[d], (c + 1) * factor) - std::max(a[d], c * factor));
          }
          known_free[i] += static_cast<std::uint32_t>(n);
        }
  }
  const std::uint64_t full = static_cast<std::uint64_t>(factor) * factor * factor;
  out.grid.occupied.assign(cells, 0);
  out.unknown.assign(cells, 0);
  for (std::size_t i = 0; i < cells; ++i) {
    const bool unknown = !occ[i] && known_free[i] < full;
    out.unknown[i] = unknown;
    out.grid.occupied[i] = occ[i] || (unknown && !opt.unknown_free);
  }
  return out;
}

// OctoMap reports progress and warnings on std::cout / std::cerr: they are kept off the user's terminal (and off
// standard output, where the JSON goes) while it reads.
struct QuietStreams {
  std::ostringstream sink;
  std::streambuf* out = std::cout.rdbuf(sink.rdbuf());
  std::streambuf* err = std::cerr.rdbuf(sink.rdbuf());
  ~QuietStreams() {
    std::cout.rdbuf(out);
    std::cerr.rdbuf(err);
  }
};

// In the child: OctoMap reads the tree and hsig grids it.
OctoMapGrid read_tree(const std::string& path, const std::string& bytes, std::size_t data_offset, double res,
                      bool binary, const OctoMapOptions& opt) {
  std::istringstream data(bytes.substr(binary ? data_offset : 0));
  QuietStreams quiet;
  if (binary) {
    octomap::OcTree tree(res);
    if (!tree.readBinaryData(data) || (data.fail() && !data.eof()))
      throw InputError(path + ": the tree's data is truncated or malformed");
    return grid_of(tree, path, opt);
  }
  std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(data));
  if (!tree) throw InputError(path + ": OctoMap could not read the tree (malformed data)");
  // OctoMap's .ot reader returns the nodes it read before the data ran out, without a word: a read past the end
  // leaves the stream failed, so a truncated file is refused here, as a truncated .bt is.
  if (data.fail()) throw InputError(path + ": the tree's data is truncated (the file ends inside a node)");
  if (const auto* t = dynamic_cast<const octomap::OcTree*>(tree.get())) return grid_of(*t, path, opt);
  if (const auto* t = dynamic_cast<const octomap::ColorOcTree*>(tree.get())) return grid_of(*t, path, opt);
  if (const auto* t = dynamic_cast<const octomap::OcTreeStamped*>(tree.get())) return grid_of(*t, path, opt);
  throw InputError(path + ": the tree is not an occupancy map");
}

// The child sends a status byte, then a message (status 1) or the grid: shape, origin, resolutions, leaf counts,
// then a byte per cell (bit 0 occupied, bit 1 unknown).
void read_in_child(const OctoMapJob& job, int fd) {
  const std::string& path = *job.path;
  const std::string& bytes = *job.bytes;
  const OctoMapOptions& opt = *job.options;
  try {
    const OctoMapGrid g = read_tree(path, bytes, job.data_offset, job.resolution, job.binary, opt);
    const std::uint8_t ok = 0;
    std::int64_t shape[3];
    for (int d = 0; d < 3; ++d) shape[d] = g.grid.shape[d];
    const double numbers[5] = {g.origin[0], g.origin[1], g.origin[2], g.resolution, g.tree_resolution};
    const std::uint64_t leaves[2] = {g.occupied_leaves, g.free_leaves};
    std::vector<std::uint8_t> cells(g.grid.occupied.size());
    for (std::size_t i = 0; i < cells.size(); ++i)
      cells[i] = static_cast<std::uint8_t>((g.grid.occupied[i] ? 1 : 0) | (g.unknown[i] ? 2 : 0));
    write_all(fd, &ok, 1) && write_all(fd, shape, sizeof shape) && write_all(fd, numbers, sizeof numbers) &&
        write_all(fd, leaves, sizeof leaves) && write_all(fd, cells.data(), cells.size());
  } catch (const std::exception& e) {
    const std::string why = dynamic_cast<const std::bad_alloc*>(&e)
                                ? path + ": OctoMap's reader ran out of its memory limit (" +
                                      std::to_string(opt.memory_limit_bytes >> 20) +
                                      " MiB): the file declares more than it holds"
                                : std::string(e.what()).substr(0, 1024);
    const std::uint8_t failed = 1;
    const std::uint64_t n = why.size();
    write_all(fd, &failed, 1) && write_all(fd, &n, 8) && write_all(fd, why.data(), n);
  }
}

}  // namespace

}  // namespace hsig::io::detail

extern "C" __attribute__((visibility("default"))) const void* hsig_io_octomap_module() {
  static const hsig::io::detail::OctoMapModule table{hsig::io::detail::kFormatModuleAbi,
                                                     hsig::io::detail::read_in_child};
  return &table;
}
