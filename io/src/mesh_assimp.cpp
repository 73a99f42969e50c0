// Reading mesh files with assimp (its module, modules/assimp_module.cpp) in a child process, and writing OFF / OBJ /
// PLY / STL.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <vector>

#include "format_modules.hpp"
#include "hsig/io/detail/child_process.hpp"
#include "hsig/io/detail/input_file.hpp"
#include "hsig/io/file_kind.hpp"
#include "hsig/io/mesh.hpp"

namespace hsig::io {

using detail::read_all;
using kernel::InputError;

kernel::TriangleMesh read_triangle_soup(const std::string& path, std::size_t* other_primitives,
                                        const MeshReadOptions& opt) {
  const detail::MeshModule& assimp = detail::mesh_module();
  // Read once, here: the child imports these bytes, so that a FIFO or a process substitution is not opened twice.
  std::string bytes, import_name = path;
  {
    detail::InputFile in(path, true);  // exists, is not a directory, not beyond the size limit
    // A file is read by its extension's importer; a stream (a pipe, /dev/fd/N) has none and is recognised by
    // its first bytes, as assimp's importers check them.
    const auto dot = path.rfind('.');
    const bool known = dot != std::string::npos && path.find('/', dot) == std::string::npos &&
                       assimp.extension_supported(path.substr(dot).c_str());
    if (in.regular() && !known) throw InputError(path + ": not a mesh format assimp reads (by its extension)");
    const auto limit = static_cast<std::size_t>(std::min<std::uint64_t>(detail::kMaxFileBytes, opt.memory_limit_bytes));
    bytes = in.read_all(limit, [&](const std::string& first) {
      // A device that gives only NUL bytes (/dev/zero) is no mesh: refused at its first block, not at the limit.
      if (!in.regular() && first.find_first_not_of('\0') == std::string::npos)
        throw InputError(path + ": not a mesh (its first " + std::to_string(first.size()) + " bytes are all zero)");
    });
    // assimp's binary glTF importer recognises no content without the extension: a stream that starts with the
    // GLB magic is imported under the name "<path>.glb".
    if (!known && bytes.compare(0, 4, "glTF") == 0) import_name = path + ".glb";
    if (bytes.empty()) throw InputError(path + ": the file is empty");
  }
  kernel::TriangleMesh mesh;
  std::string error;
  std::uint8_t status = 2;
  const auto receive = [&](int fd) {
    if (!read_all(fd, &status, 1)) return false;
    if (status == 1) {
      std::uint64_t n = 0;
      if (!read_all(fd, &n, 8) || n >= 4096) return false;
      error.resize(static_cast<std::size_t>(n));
      return read_all(fd, error.data(), error.size());
    }
    if (status != 0) return false;
    std::uint64_t nv = 0, nf = 0, other = 0;
    if (!read_all(fd, &nv, 8) || !read_all(fd, &nf, 8) || !read_all(fd, &other, 8) || nv > detail::kMaxMeshVertices ||
        nf > detail::kMaxMeshFaces)
      return false;
    // Memory follows the data that arrives (chunks of 2^16 vertices), not the counts announced: a child that dies
    // after announcing 2^28 vertices costs nothing.
    std::vector<double> xyz;
    constexpr std::uint64_t kChunk = std::uint64_t{1} << 16;
    for (std::uint64_t done = 0; done < nv;) {
      const std::uint64_t n = std::min(kChunk, nv - done);
      xyz.resize(static_cast<std::size_t>((done + n) * 3));
      if (!read_all(fd, xyz.data() + done * 3, static_cast<std::size_t>(n) * 3 * sizeof(double))) return false;
      done += n;
    }
    mesh.vertices = Eigen::Map<const Eigen::Matrix3Xd>(xyz.data(), 3, static_cast<Eigen::Index>(nv));
    xyz = {};
    mesh.faces.reserve(static_cast<std::size_t>(std::min(nf, kChunk)));
    for (std::uint64_t f = 0; f < nf; ++f) {
      std::uint64_t idx[3];
      if (!read_all(fd, idx, sizeof idx)) return false;
      for (auto i : idx)
        if (i >= nv) return false;
      mesh.faces.push_back(
          {static_cast<std::uint32_t>(idx[0]), static_cast<std::uint32_t>(idx[1]), static_cast<std::uint32_t>(idx[2])});
    }
    if (other_primitives) *other_primitives = static_cast<std::size_t>(other);
    return true;
  };
  const double mib = static_cast<double>(bytes.size()) / 1048576.0;
  const double seconds = std::min(opt.time_limit_seconds, 10.0 + mib / 4);
  const std::string why = detail::run_in_child(
      [&](int fd) { assimp.import_in_child(import_name.c_str(), bytes, fd, opt.memory_limit_bytes); }, receive,
      {opt.memory_limit_bytes, seconds});
  if (!why.empty()) throw InputError(path + ": the mesh reader (assimp) " + why);
  if (status == 1) throw InputError(path + ": " + error);
  for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v)
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(mesh.vertices(d, v)))
        throw InputError(path + ": vertex " + std::to_string(v) + " has a coordinate beyond what assimp carries: it "
                         "reads meshes in 32-bit floats, which hold magnitudes from about 1.2e-38 to 3.4e38 with 7 "
                         "digits (rescale the model into that range)");
  if (mesh.faces.empty()) throw InputError(path + ": no triangles");
  return mesh;
}

kernel::ObstacleModel read_obstacle_model(const std::vector<std::string>& paths, const MeshReadOptions& opt) {
  if (paths.empty()) throw InputError("no mesh files given");
  kernel::ObstacleModel model;
  model.sources = paths;
  for (const auto& path : paths) {
    std::size_t other = 0;
    const kernel::TriangleMesh soup = read_triangle_soup(path, &other, opt);
    kernel::add_soup(model, path, soup, other, {opt.check_self_intersections});
  }
  return model;
}

std::string mesh_file_text(const kernel::TriangleMesh& mesh, const std::string& path, bool binary) {
  std::ostringstream s;
  s << std::setprecision(17);
  const auto& V = mesh.vertices;
  if (has_extension(path, ".off")) {
    s << "OFF\n" << V.cols() << " " << mesh.faces.size() << " 0\n";
    for (Eigen::Index v = 0; v < V.cols(); ++v) s << V(0, v) << " " << V(1, v) << " " << V(2, v) << "\n";
    for (const auto& f : mesh.faces) s << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  } else if (has_extension(path, ".obj")) {
    s << "# hsig mesh\n";
    for (Eigen::Index v = 0; v < V.cols(); ++v) s << "v " << V(0, v) << " " << V(1, v) << " " << V(2, v) << "\n";
    for (const auto& f : mesh.faces) s << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  } else if (has_extension(path, ".ply")) {
    s << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\nelement vertex " << V.cols()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << mesh.faces.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
    if (!binary) {
      for (Eigen::Index v = 0; v < V.cols(); ++v) s << V(0, v) << " " << V(1, v) << " " << V(2, v) << "\n";
      for (const auto& f : mesh.faces) s << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
    } else {
      for (Eigen::Index v = 0; v < V.cols(); ++v) s.write(reinterpret_cast<const char*>(V.col(v).data()), 24);
      for (const auto& f : mesh.faces) {
        const std::uint8_t three = 3;
        const std::int32_t idx[3] = {static_cast<std::int32_t>(f[0]), static_cast<std::int32_t>(f[1]),
                                     static_cast<std::int32_t>(f[2])};
        s.write(reinterpret_cast<const char*>(&three), 1);
        s.write(reinterpret_cast<const char*>(idx), 12);
      }
    }
  } else if (has_extension(path, ".stl")) {
    auto normal = [&](const std::array<std::uint32_t, 3>& f) {
      const Eigen::Vector3d a = V.col(f[0]), b = V.col(f[1]), c = V.col(f[2]);
      const Eigen::Vector3d n = (b - a).cross(c - a);
      return n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    };
    if (!binary) {
      s << "solid hsig\n";
      for (const auto& f : mesh.faces) {
        const Eigen::Vector3d n = normal(f);
        s << "facet normal " << n(0) << " " << n(1) << " " << n(2) << "\n outer loop\n";
        for (auto i : f) s << "  vertex " << V(0, i) << " " << V(1, i) << " " << V(2, i) << "\n";
        s << " endloop\nendfacet\n";
      }
      s << "endsolid hsig\n";
    } else {
      s << std::string(80, '\0');
      const auto n = static_cast<std::uint32_t>(mesh.faces.size());
      s.write(reinterpret_cast<const char*>(&n), 4);
      for (const auto& f : mesh.faces) {
        const Eigen::Vector3d nn = normal(f);
        float rec[12];
        for (int d = 0; d < 3; ++d) rec[d] = static_cast<float>(nn(d));
        for (int k = 0; k < 3; ++k)
          for (int d = 0; d < 3; ++d) rec[3 + 3 * k + d] = static_cast<float>(V(d, f[k]));
        s.write(reinterpret_cast<const char*>(rec), 48);
        s.write("\0\0", 2);
      }
    }
  } else {
    throw InputError(path + ": unknown mesh format to write (.off, .obj, .ply or .stl)");
  }
  return s.str();
}

}  // namespace hsig::io
