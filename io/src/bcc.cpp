#include "hsig/io/bcc.hpp"

#include <cmath>
#include <cstdint>
#include <algorithm>
#include <cstring>
#include <fstream>

namespace hsig::io {

BccFile read_bcc(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  char header[64];
  if (!in.read(header, 64)) throw InputError(path + ": shorter than the 64-byte BCC header");
  if (std::memcmp(header, "BCC", 3) != 0) throw InputError(path + ": not a BCC file (no 'BCC' signature)");
  if (static_cast<unsigned char>(header[3]) != 0x44)
    throw InputError(path + ": byte 3: unsupported size byte (only 4-byte integers and floats are supported)");
  BccFile f;
  f.curve_type.assign(header + 4, 2);
  if (header[6] != 3) throw InputError(path + ": byte 6: dimension " + std::to_string(int(header[6])) + " (expected 3)");
  std::uint64_t curve_count, point_count;
  std::memcpy(&curve_count, header + 8, 8);
  std::memcpy(&point_count, header + 16, 8);
  std::uint64_t read_points = 0;
  for (std::uint64_t c = 0; c < curve_count; ++c) {
    const auto offset = static_cast<long long>(in.tellg());
    std::int32_t n;
    if (!in.read(reinterpret_cast<char*>(&n), 4))
      throw InputError(path + ": byte " + std::to_string(offset) + ": file ends inside curve " + std::to_string(c));
    BccCurve curve;
    curve.closed = n < 0;
    const std::int64_t count = n < 0 ? -static_cast<std::int64_t>(n) : n;
    if (count == 0 || read_points + count > point_count)
      throw InputError(path + ": byte " + std::to_string(offset) + ": curve " + std::to_string(c) + " has " +
                       std::to_string(count) + " points, inconsistent with the header's total " +
                       std::to_string(point_count));
    std::vector<float> xyz(3 * count);
    if (!in.read(reinterpret_cast<char*>(xyz.data()), static_cast<std::streamsize>(12 * count)))
      throw InputError(path + ": byte " + std::to_string(offset) + ": file ends inside curve " + std::to_string(c));
    curve.control.resize(3, count);
    for (std::int64_t i = 0; i < count; ++i)
      for (int d = 0; d < 3; ++d) {
        const float v = xyz[3 * i + d];
        if (!std::isfinite(v))
          throw InputError(path + ": curve " + std::to_string(c) + ", point " + std::to_string(i) + ": non-finite coordinate");
        curve.control(d, i) = v;
      }
    read_points += count;
    f.curves.push_back(std::move(curve));
  }
  return f;
}

std::vector<Component> sample_bcc(const BccFile& file, int samples, const std::string& source) {
  if (samples < 1) throw InputError(source + ": samples per segment must be at least 1");
  const bool catmull = file.curve_type == "C0";
  const bool bspline = file.curve_type == "BS";
  if (!catmull && !bspline)
    throw InputError(source + ": curve type '" + file.curve_type + "' is not supported (C0 or BS)");
  std::vector<Component> out;
  for (std::size_t c = 0; c < file.curves.size(); ++c) {
    const auto& P = file.curves[c].control;
    const long n = P.cols();
    const bool closed = file.curves[c].closed;
    auto at = [&](long i) -> Eigen::Vector3d {
      if (closed) return P.col(((i % n) + n) % n);
      return P.col(std::clamp(i, 0L, n - 1));
    };
    const long spans = closed ? n : n - 1;
    Eigen::Matrix3Xd pts(3, spans * samples + (closed ? 0 : 1));
    long k = 0;
    for (long i = 0; i < spans; ++i) {
      const Eigen::Vector3d p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
      for (int s = 0; s < samples; ++s) {
        const double t = static_cast<double>(s) / samples, t2 = t * t, t3 = t2 * t;
        if (catmull)
          pts.col(k++) = 0.5 * (2 * p1 + (p2 - p0) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 +
                                (-p0 + 3 * p1 - 3 * p2 + p3) * t3);
        else
          pts.col(k++) = ((1 - t) * (1 - t) * (1 - t) * p0 + (3 * t3 - 6 * t2 + 4) * p1 +
                          (-3 * t3 + 3 * t2 + 3 * t + 1) * p2 + t3 * p3) / 6.0;
      }
    }
    if (!closed) pts.col(k++) = catmull ? at(n - 1) : ((at(n - 2) + 4 * at(n - 1) + at(n)) / 6.0);
    Component comp = make_component(3, 1, "curve" + std::to_string(c));
    comp.vertices = pts;
    const long m = pts.cols();
    for (long i = 0; i + 1 < m; ++i) comp.add_simplex({static_cast<int>(i), static_cast<int>(i + 1)});
    if (closed) comp.add_simplex({static_cast<int>(m - 1), 0});
    out.push_back(std::move(comp));
  }
  return out;
}

std::vector<Component> read_bcc_loops(const std::string& path, int samples_per_segment) {
  return sample_bcc(read_bcc(path), samples_per_segment, path);
}

ConvergedLinking bcc_linking_converged(const BccFile& file, const std::string& source, int max_samples) {
  ConvergedLinking out;
  auto loops = sample_bcc(file, 1, source);
  LinkingResult current = linking_matrix_exact(loops);
  out.tried.push_back(1);
  for (int s = 1; 2 * s <= max_samples; s *= 2) {
    auto finer_loops = sample_bcc(file, 2 * s, source);
    LinkingResult finer = linking_matrix_exact(finer_loops);
    out.tried.push_back(2 * s);
    if (finer.matrix == current.matrix) {
      out.loops = std::move(loops);
      out.linking = std::move(current);
      out.samples = s;
      return out;
    }
    loops = std::move(finer_loops);
    current = std::move(finer);
  }
  throw InputError(source + ": linking numbers still change between " + std::to_string(max_samples / 2) + " and " +
                   std::to_string(max_samples) + " samples per span (loops too close to resolve)");
}

}  // namespace hsig::io
