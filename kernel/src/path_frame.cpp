// path_frame() and signature_in_frame(): reference paths for open-path signatures (path_frame.hpp).
#include "hsig/kernel/path_frame.hpp"

#include <cmath>
#include <string>

#include "hsig/kernel/errors.hpp"
#include "hsig/kernel/exact.hpp"
#include "hsig/kernel/generators.hpp"

namespace hsig::kernel {

namespace {

// The open polyline through the columns of `points` as a 1-chain component.
Component open_polyline(const Eigen::MatrixXd& points, std::string name) {
  Component c = make_component(static_cast<int>(points.rows()), 1, std::move(name));
  c.vertices = points;
  for (int i = 0; i + 1 < static_cast<int>(points.cols()); ++i) c.add_simplex({i, i + 1});
  return c;
}

// Candidate k of the reference path from a to b: the segment (k = 0), else a -> m_k -> b with m_k the midpoint moved
// by a fixed pseudo-random dyadic offset of up to half the segment's length (at least half a unit).
Eigen::MatrixXd candidate(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int k) {
  const auto D = a.size();
  if (k == 0) {
    Eigen::MatrixXd r(D, 2);
    r << a, b;
    return r;
  }
  const double scale = std::max(0.5, 0.5 * (b - a).norm());
  std::uint64_t state = 0xD1B54A32D192ED03ull * static_cast<std::uint64_t>(k) + 99991;
  Eigen::VectorXd m = 0.5 * (a + b);
  for (Eigen::Index d = 0; d < D; ++d) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double unit = static_cast<double>(static_cast<long long>((state >> 33) % 2047) - 1023) / 1024.0;
    m(d) += scale * unit;
  }
  Eigen::MatrixXd r(D, 3);
  r << a, m, b;
  return r;
}

}  // namespace

PathFrame path_frame(const Chain& skeleton, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                     int max_directions) {
  const int D = skeleton.dimension;
  if (from.size() != D || to.size() != D)
    throw InputError("path_frame: the ends must be points of R^" + std::to_string(D));
  if (!from.allFinite() || !to.allFinite()) throw InputError("path_frame: the ends must be finite");
  PathFrame f;
  f.reference_crossings.assign(skeleton.components.size(), 0);
  if (from == to) {  // a closed path: its crossings are its linking numbers, in every direction
    f.reference = from;
    return f;
  }
  constexpr int kCandidates = 16;
  std::string last;
  for (int k = 0; k < kCandidates; ++k) {
    const Eigen::MatrixXd r = candidate(from, to, k);
    const Component rc = open_polyline(r, "the reference path");
    for (int dir = 0; dir < max_directions; ++dir) {
      try {
        std::vector<std::int64_t> counts(skeleton.components.size(), 0);
        for (std::size_t j = 0; j < skeleton.components.size(); ++j)
          for (const std::int64_t c : shadow_crossings(rc, skeleton.components[j], dir)) counts[j] += c;
        f.reference = r;
        f.direction = dir;
        f.reference_crossings = std::move(counts);
        return f;
      } catch (const DegenerateDirection& e) {
        last = e.what();
      } catch (const DegenerateGeometry& e) {
        last = e.what();
        break;  // this candidate meets the skeleton: the next one
      }
    }
  }
  throw DegenerateGeometry("no reference path between the path's ends avoids the skeleton (" +
                           std::to_string(kCandidates) + " tried; does an end lie on it?): " + last);
}

std::vector<std::int64_t> signature_in_frame(const Chain& skeleton, const PathFrame& frame,
                                             const Eigen::MatrixXd& path) {
  const int D = skeleton.dimension;
  if (path.rows() != D || path.cols() < 1) throw InputError("signature_in_frame: a path is a D x n matrix, n >= 1");
  const Eigen::MatrixXd& r = frame.reference;
  if (path.col(0) != r.col(0) || path.col(path.cols() - 1) != r.col(r.cols() - 1))
    throw InputError("signature_in_frame: the path does not run between the frame's ends");
  // The closed polygon P - R: P's points, then R's inner points backwards; consecutive equal points once.
  Eigen::MatrixXd loop(D, path.cols() + r.cols());
  Eigen::Index n = 0;
  auto add = [&](const Eigen::VectorXd& p) {
    if (n == 0 || loop.col(n - 1) != p) loop.col(n++) = p;
  };
  for (Eigen::Index i = 0; i < path.cols(); ++i) add(path.col(i));
  for (Eigen::Index i = r.cols() - 2; i >= 1; --i) add(r.col(i));
  if (n > 1 && loop.col(n - 1) == loop.col(0)) --n;
  std::vector<std::int64_t> out = frame.reference_crossings;
  if (n < 2) return out;  // P - R has no segment: P is R's one point
  const Component w = polygon_loop(loop.leftCols(n), "the path and the reference path");
  for (std::size_t j = 0; j < skeleton.components.size(); ++j)
    out[j] += exact_phi(w, skeleton.components[j]).value;
  return out;
}

}  // namespace hsig::kernel
