// The frame of open-path signatures.  A path that is not closed crosses a skeleton's shadows a number of times that
// depends on the shadow direction, by an amount that depends only on the path's two ends; a frame fixes that amount
// once per pair of ends, so that a path's integer signature is the same whichever direction a search labelled it
// with.  The frame is a reference polyline R between the ends that avoids the skeleton, the first shadow direction
// generic for R, and R's crossings along it.  A path P between the same ends has in the frame the signature
//   sigma_j(P) = lk(P - R, S_j) + crossings_j(R)        (per skeleton component S_j),
// which is P's own crossing count along the frame's direction whenever that direction is generic for P.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hsig/kernel/chain.hpp"

namespace hsig::kernel {

/// A reference path and its crossings: the frame of the paths between its two ends (see the header comment).
struct PathFrame {
  Eigen::MatrixXd reference;                      ///< R's vertices, D x m, the first end first (m = 1: equal ends)
  int direction = 0;                              ///< the shadow direction (shadow_direction()) generic for R
  std::vector<std::int64_t> reference_crossings;  ///< per skeleton component: R's signed crossings along it
};

/// The frame of the paths from `from` to `to` against `skeleton`, a (D-2)-chain of cycles in R^D (points in R^2).
/// R is the segment from -> to when it avoids the skeleton and one of the first `max_directions` shadow directions
/// is generic for it; otherwise the first of a fixed sequence of two-segment polylines through a point beside the
/// segment's midpoint that does.  The same ends and skeleton always give the same frame.  Throws DegenerateGeometry
/// when no candidate works (an end on the skeleton).
PathFrame path_frame(const Chain& skeleton, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                     int max_directions = 8);

/// The signature in `frame` of the polyline `path` (D x n, n >= 1, from the frame's first end to its last): per
/// skeleton component, lk(P - R, S_j) by the exact evaluator (exact_phi) on the closed polygon P - R, plus R's
/// crossings.  Consecutive equal points are skipped.  Throws InputError when the path's ends are not the frame's,
/// DegenerateGeometry when the path meets the skeleton.
std::vector<std::int64_t> signature_in_frame(const Chain& skeleton, const PathFrame& frame,
                                             const Eigen::MatrixXd& path);

}  // namespace hsig::kernel
