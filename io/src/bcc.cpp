#include "hsig/io/bcc.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "hsig/io/detail/input_file.hpp"

namespace hsig::io {

using kernel::Component;
using kernel::CurveSet;
using kernel::InputError;
using kernel::SplineCurve;
using kernel::SplineKind;

CurveSet read_bcc(const std::string& path) {
  detail::InputFile file(path, true);
  std::ifstream& in = file.stream();
  char header[64];
  if (!in.read(header, 64))
    throw InputError(path + (in.bad() ? ": read error" : ": shorter than the 64-byte BCC header"));
  if (std::memcmp(header, "BCC", 3) != 0) throw InputError(path + ": not a BCC file (no 'BCC' signature)");
  if (static_cast<unsigned char>(header[3]) != 0x44)
    throw InputError(path + ": byte 3: unsupported size byte (only 4-byte integers and floats are supported)");
  CurveSet f;
  const std::string type(header + 4, 2);
  if (type == "C0")
    f.kind = SplineKind::CatmullRom;
  else if (type == "BS")
    f.kind = SplineKind::BSpline;
  else if (type == "BZ")
    f.kind = SplineKind::Bezier;
  else if (type == "PL")
    f.kind = SplineKind::Polyline;
  else
    throw InputError(path + ": bytes 4-5: curve type '" + type + "' is not supported (C0, BS, BZ or PL)");
  if (header[6] != 3)
    throw InputError(path + ": byte 6: dimension " + std::to_string(int(header[6])) + " (expected 3)");
  std::uint64_t curve_count, point_count;
  std::memcpy(&curve_count, header + 8, 8);
  std::memcpy(&point_count, header + 16, 8);
  // The counts are checked against the bytes that really follow before anything is allocated for them: each curve
  // takes 4 bytes for its count and 12 per point.
  const std::uint64_t rest = file.remaining();
  if (curve_count > rest / 4 || point_count > rest / 12 || 4 * curve_count + 12 * point_count > rest)
    throw InputError(path + ": the header claims " + std::to_string(curve_count) + " curves and " +
                     std::to_string(point_count) + " points, more than the " + std::to_string(rest) +
                     " bytes that follow it hold");
  f.curves.reserve(static_cast<std::size_t>(curve_count));
  std::uint64_t read_points = 0;
  for (std::uint64_t c = 0; c < curve_count; ++c) {
    const auto offset = static_cast<long long>(in.tellg());
    std::int32_t n;
    if (!in.read(reinterpret_cast<char*>(&n), 4))
      throw InputError(path + ": byte " + std::to_string(offset) + ": file ends inside curve " + std::to_string(c));
    SplineCurve curve;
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
          throw InputError(path + ": curve " + std::to_string(c) + ", point " + std::to_string(i) +
                           ": non-finite coordinate");
        curve.control(d, i) = v;
      }
    read_points += count;
    f.curves.push_back(std::move(curve));
  }
  if (read_points != point_count)
    throw InputError(path + ": the curves hold " + std::to_string(read_points) + " points, the header says " +
                     std::to_string(point_count));
  return f;
}

std::vector<Component> read_bcc_loops(const std::string& path, int samples_per_span) {
  return kernel::sample_curves(read_bcc(path), samples_per_span, path);
}

}  // namespace hsig::io
