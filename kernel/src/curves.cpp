#include "hsig/kernel/curves.hpp"

#include <algorithm>

namespace hsig::kernel {

long spline_spans(SplineKind kind, long n, bool closed, const std::string& what) {
  if (n < 1) throw InputError(what + ": a curve needs at least one control point");
  switch (kind) {
    case SplineKind::CatmullRom:
    case SplineKind::BSpline:
    case SplineKind::Polyline:
      if (closed ? n < 3 : n < 2)
        throw InputError(what + ": a " + std::string(closed ? "closed" : "open") + " curve needs at least " +
                         (closed ? "3" : "2") + " control points, it has " + std::to_string(n));
      return closed ? n : n - 1;
    case SplineKind::Bezier:
      if (closed ? (n % 3 != 0 || n < 3) : (n % 3 != 1 || n < 4))
        throw InputError(what + ": a " + std::string(closed ? "closed" : "open") + " cubic Bezier curve needs " +
                         (closed ? "3k" : "3k + 1") + " control points, it has " + std::to_string(n));
      return closed ? n / 3 : (n - 1) / 3;
  }
  return 0;
}

std::vector<Component> sample_curves(const CurveSet& set, int samples, const std::string& source) {
  if (samples < 1) throw InputError(source + ": samples per span must be at least 1");
  std::vector<Component> out;
  out.reserve(set.curves.size());
  for (std::size_t c = 0; c < set.curves.size(); ++c) {
    const auto& P = set.curves[c].control;
    const long n = P.cols();
    const bool closed = set.curves[c].closed;
    const std::string what = source + ": curve " + std::to_string(c);
    const long spans = spline_spans(set.kind, n, closed, what);
    auto at = [&](long i) -> Eigen::Vector3d {
      if (closed) return P.col(((i % n) + n) % n);
      return P.col(std::clamp(i, 0L, n - 1));
    };
    const long per = set.kind == SplineKind::Polyline ? 1 : samples;
    Eigen::Matrix3Xd pts(3, spans * per + (closed ? 0 : 1));
    long k = 0;
    for (long i = 0; i < spans; ++i) {
      for (long s = 0; s < per; ++s) {
        const double t = static_cast<double>(s) / per, t2 = t * t, t3 = t2 * t, u = 1 - t;
        switch (set.kind) {
          case SplineKind::CatmullRom: {
            const Eigen::Vector3d p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
            pts.col(k++) = 0.5 * (2 * p1 + (p2 - p0) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 +
                                  (-p0 + 3 * p1 - 3 * p2 + p3) * t3);
            break;
          }
          case SplineKind::BSpline: {
            const Eigen::Vector3d p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
            pts.col(k++) =
                (u * u * u * p0 + (3 * t3 - 6 * t2 + 4) * p1 + (-3 * t3 + 3 * t2 + 3 * t + 1) * p2 + t3 * p3) / 6.0;
            break;
          }
          case SplineKind::Bezier: {
            const Eigen::Vector3d p0 = at(3 * i), p1 = at(3 * i + 1), p2 = at(3 * i + 2), p3 = at(3 * i + 3);
            pts.col(k++) = u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t2 * p2 + t3 * p3;
            break;
          }
          case SplineKind::Polyline: pts.col(k++) = at(i); break;
        }
      }
    }
    if (!closed) {
      // The end point of the last span.
      switch (set.kind) {
        case SplineKind::BSpline: pts.col(k++) = (at(n - 2) + 4 * at(n - 1) + at(n)) / 6.0; break;
        default: pts.col(k++) = at(n - 1); break;
      }
    }
    Component comp = make_component(3, 1, "curve" + std::to_string(c));
    comp.vertices = pts;
    const long m = pts.cols();
    for (long i = 0; i + 1 < m; ++i) comp.add_simplex({static_cast<int>(i), static_cast<int>(i + 1)});
    if (closed) comp.add_simplex({static_cast<int>(m - 1), 0});
    out.push_back(std::move(comp));
  }
  return out;
}

ConvergedLinking linking_at_converged_sampling(const CurveSet& set, const std::string& source, int max_samples) {
  ConvergedLinking out;
  auto loops = sample_curves(set, 1, source);
  LinkingResult current = linking_matrix_exact(loops);
  out.tried.push_back(1);
  if (set.kind == SplineKind::Polyline) {  // the curves are their own samples
    out.loops = std::move(loops);
    out.linking = std::move(current);
    out.samples = 1;
    return out;
  }
  for (int s = 1; 2 * s <= max_samples; s *= 2) {
    auto finer_loops = sample_curves(set, 2 * s, source);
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
  throw DegenerateGeometry(source + ": linking numbers still change between " + std::to_string(max_samples / 2) +
                           " and " + std::to_string(max_samples) + " samples per span (curves too close to resolve)");
}

}  // namespace hsig::kernel
