// verify_classes(): each returned class re-checked from its path's geometry (verify.hpp).  May use the kernel and the
// search's plain types (SparseSignature, IntegerLattice), never a space or its labels.
#include "hsig/tasks/verify.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "hsig/kernel/errors.hpp"
#include "hsig/kernel/exact.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/search/integer_lattice.hpp"
#include "hsig/tasks/errors.hpp"

namespace hsig::tasks {

namespace {

search::SparseSignature sparse_of(const std::vector<std::int64_t>& dense) {
  search::SparseSignature s;
  for (std::size_t k = 0; k < dense.size(); ++k)
    if (dense[k]) {
      if (dense[k] > INT32_MAX || dense[k] < INT32_MIN) throw std::overflow_error("signature entry out of range");
      s.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::int32_t>(dense[k]));
    }
  return s;
}

Eigen::MatrixXd matrix_of(const std::vector<std::vector<double>>& points, int D) {
  Eigen::MatrixXd m(D, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (static_cast<int>(points[i].size()) != D) throw std::logic_error("verify: a path point of the wrong dimension");
    for (int d = 0; d < D; ++d) m(d, static_cast<Eigen::Index>(i)) = points[i][d];
  }
  return m;
}

std::string text_of(const search::SparseSignature& s) {
  if (s.empty()) return "{}";
  std::string t = "{";
  for (std::size_t i = 0; i < s.size(); ++i)
    t += (i ? ", " : "") + std::to_string(s[i].first) + ": " + std::to_string(s[i].second);
  return t + "}";
}

}  // namespace

std::vector<std::vector<double>> framed_points(const PlanResult& r, const PlanClass& c) {
  std::vector<std::vector<double>> pts = c.points;
  if (r.kind == io::MapKind::TimeGrid && !pts.empty()) {
    std::vector<double> end = pts.back();
    end.back() = r.shape.back() - 0.5;
    if (end != pts.back()) pts.push_back(end);
  }
  if (c.collapse_component && *c.collapse_component < r.component_closures.size()) {
    const Eigen::MatrixXd& closure = r.component_closures[*c.collapse_component];
    for (Eigen::Index i = 1; i < closure.cols(); ++i)
      pts.emplace_back(closure.col(i).data(), closure.col(i).data() + closure.rows());
  }
  return pts;
}

search::SparseSignature column_ray_signature(const std::vector<std::vector<double>>& points,
                                             const std::vector<std::vector<double>>& path) {
  std::vector<double> xy;
  xy.reserve(2 * path.size());
  for (const auto& c : path) {
    xy.push_back(c.at(0));
    xy.push_back(c.at(1));
  }
  return column_ray_signature(points, xy);
}

search::SparseSignature column_ray_signature(const std::vector<std::vector<double>>& points,
                                             const std::vector<double>& path_xy) {
  constexpr double kSlant = 1.0 / 1048576.0;
  const double v[2] = {kSlant, 1.0};
  // Coordinates (x + 1/2, -(y + 1/2)): rows upwards, so the rays rise along +y.
  auto up = [](const std::vector<double>& c) { return std::array<double, 2>{c.at(0) + 0.5, -(c.at(1) + 0.5)}; };
  // The points by x: a ray from p stays within [p_x, p_x + 2^-20 (height)) < p_x + 1/2 on maps of fewer than 2^19
  // rows, so a segment can only cross the rays of points with p_x in [x_lo - 1/2, x_hi]; those pairs go to the
  // kernel's exact predicate, the others cannot cross.
  std::vector<std::pair<double, std::size_t>> by_x;
  std::vector<std::array<double, 2>> pts;
  for (std::size_t k = 0; k < points.size(); ++k) {
    pts.push_back(up(points[k]));
    by_x.emplace_back(pts.back()[0], k);
  }
  std::sort(by_x.begin(), by_x.end());
  std::vector<std::int64_t> dense(points.size(), 0);
  const std::size_t n = path_xy.size() / 2;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::array<double, 2> a{path_xy[2 * i] + 0.5, -(path_xy[2 * i + 1] + 0.5)},
        b{path_xy[2 * i + 2] + 0.5, -(path_xy[2 * i + 3] + 0.5)};
    if (a == b) continue;
    const double lo = std::min(a[0], b[0]) - 0.5, hi = std::max(a[0], b[0]), top = std::max(a[1], b[1]);
    const double* seg[2] = {a.data(), b.data()};
    for (auto it = std::lower_bound(by_x.begin(), by_x.end(), std::make_pair(lo, std::size_t{0}));
         it != by_x.end() && it->first <= hi; ++it) {
      const std::size_t k = it->second;
      if (pts[k][1] > top) continue;  // the ray starts above the segment
      const double* point[1] = {pts[k].data()};
      // The reflection (x, y) -> (x, -y) reverses orientation: a crossing counted +1 in the map's own frame (x right,
      // rows down) is -1 in these coordinates.
      switch (kernel::shadow_crossing(seg, 1, point, 0, 2, v)) {
        case kernel::CrossingKind::None: break;
        case kernel::CrossingKind::Positive: --dense[k]; break;
        case kernel::CrossingKind::Negative: ++dense[k]; break;
        case kernel::CrossingKind::Meets:
          throw kernel::DegenerateGeometry("segment " + std::to_string(i + 1) + " of the path meets obstacle " +
                                           std::to_string(k) + "'s point");
        case kernel::CrossingKind::Degenerate:
          throw kernel::DegenerateGeometry("segment " + std::to_string(i + 1) + " of the path is in special position " +
                                           "for obstacle " + std::to_string(k) + "'s ray (a cell off the map's grid?)");
      }
    }
  }
  return sparse_of(dense);
}

search::SparseSignature frame_signature(const kernel::Chain& skeleton, const kernel::PathFrame& frame,
                                        const std::vector<std::vector<double>>& path) {
  return sparse_of(kernel::signature_in_frame(skeleton, frame, matrix_of(path, skeleton.dimension)));
}

void verify_classes(PlanResult& r) {
  const auto t0 = std::chrono::steady_clock::now();
  ClassVerification& v = r.verification;
  const bool rays = r.kind == io::MapKind::Map2D;
  if (!rays && (!r.frame || !r.skeleton))
    throw std::logic_error("verify: a " + io::to_string(r.kind) + " result without its signature frame");
  v.method = rays ? "column-ray crossings, exact" : "exact linking with the frame's reference path";
  std::optional<search::IntegerLattice> lattice;
  if (r.collapse) {
    lattice.emplace();
    for (const auto& row : r.collapse->lattice) {
      std::vector<std::int64_t> d(row.begin(), row.end());
      lattice->add(sparse_of(d));
    }
  }
  for (PlanClass& c : r.classes) {
    const search::SparseSignature recomputed =
        rays ? column_ray_signature(r.obstacle_points, c.path) : frame_signature(*r.skeleton, *r.frame, framed_points(r, c));
    // A collapsed region's class is its path's own signature modulo the lattice Q: the raw one must be the path's,
    // and the class the raw one's class.
    bool ok = false;
    if (r.collapse) {
      search::SparseSignature diff = c.signature;
      for (const auto& [k, x] : recomputed) diff.emplace_back(k, -x);
      ok = recomputed == c.raw_signature && lattice->contains(search::normalized(std::move(diff)));
    } else {
      ok = recomputed == c.signature;
    }
    c.verified = ok;
    c.recomputed_signature = recomputed;
    if (!ok && v.failure.empty()) {
      v.failure = "class " + std::to_string(c.rank) + " (cost " + std::to_string(c.cost) + ") is labelled " +
                  text_of(r.collapse ? c.raw_signature : c.signature) + " but its path's signature, re-computed from " +
                  "its geometry (" + v.method + "), is " + text_of(recomputed) + " (route: " + r.labels_route + ")";
      r.status = kCheckFailed;
    }
  }
  v.done = true;
  v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void classify_path(PlanResult& r, std::vector<std::vector<double>> path, std::vector<std::vector<double>> points,
                   double unit) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanClass c;
  c.rank = 1;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    double d2 = 0;
    for (std::size_t k = 0; k < points[i].size(); ++k) d2 += (points[i + 1][k] - points[i][k]) * (points[i + 1][k] - points[i][k]);
    c.cost += std::sqrt(d2) * unit;
  }
  c.path = std::move(path);
  c.points = std::move(points);
  try {
    if (r.kind == io::MapKind::Map2D) {
      c.signature = column_ray_signature(r.obstacle_points, c.path);
      r.verification.method = "column-ray crossings, exact";
    } else {
      if (!r.skeleton) throw std::logic_error("classify_path: no skeleton");
      const auto ends = framed_points(r, c);
      const int D = r.skeleton->dimension;
      r.frame = kernel::path_frame(*r.skeleton, Eigen::Map<const Eigen::VectorXd>(ends.front().data(), D),
                                   Eigen::Map<const Eigen::VectorXd>(ends.back().data(), D));
      c.signature = frame_signature(*r.skeleton, *r.frame, ends);
      r.verification.method = "exact linking with the frame's reference path";
    }
  } catch (const kernel::DegenerateGeometry& e) {
    throw OptionError("--classify-path", std::string("the path has no class: it meets the skeleton (") + e.what() + ")");
  }
  c.recomputed_signature = c.signature;
  c.verified = true;
  r.classes = {std::move(c)};
  r.classified_path = true;
  r.stop = search::StopReason::FoundAll;
  r.status = kSuccess;
  r.labels_route = "no search: the path's own geometry";
  r.verification.done = true;
  r.verification.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace hsig::tasks
