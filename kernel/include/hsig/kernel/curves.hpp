// Spline curves (yarn models, knots) as plain values, their sampling into polygonal loops, and the linking matrix
// of a curve collection at a sampling fine enough that refining it changes no entry.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/linking.hpp"

namespace hsig::kernel {

/// How control points define a curve (the BCC file format's curve types).
enum class SplineKind {
  CatmullRom,  ///< "C0": uniform Catmull–Rom, interpolating
  BSpline,     ///< "BS": uniform cubic B-spline
  Bezier,      ///< "BZ": piecewise cubic Bézier (3 points per span; closed curves wrap to the first point)
  Polyline     ///< "PL": the control polygon itself
};

/// One curve: its control points and whether it closes on itself.
struct SplineCurve {
  bool closed = false;       ///< the curve closes on itself (a loop)
  Eigen::Matrix3Xd control;  ///< 3 x n control points
};

/// A collection of curves of one kind, as a BCC file holds them.
struct CurveSet {
  SplineKind kind = SplineKind::CatmullRom;  ///< how every curve of the set is interpolated
  std::vector<SplineCurve> curves;           ///< the curves
};

/// Number of spans (cubic pieces, or polyline edges) of a curve of `kind` with n control points; throws
/// InputError naming `what` when n does not fit the kind (e.g. a closed Bézier needs a multiple of 3).
long spline_spans(SplineKind kind, long n, bool closed, const std::string& what);

/// Samples every curve with `samples_per_span` >= 1 points per span: closed curves give closed polygons (1-cycles),
/// open ones open polylines; names are "curve<i>".  Throws InputError naming `source` on bad input.
std::vector<Component> sample_curves(const CurveSet& set, int samples_per_span, const std::string& source);

/// The linking matrix of the closed curves at the coarsest sampling 1, 2, 4, ... (up to `max_samples` per span)
/// whose doubling changes no exact linking number.  A convergence test, not a proof: see the README's weak points.
/// The result of linking_at_converged_sampling().
struct ConvergedLinking {
  std::vector<Component> loops;  ///< the loops at the accepted sampling
  LinkingResult linking;         ///< the exact linking matrix at that sampling
  int samples = 0;               ///< accepted samples per span
  std::vector<int> tried;        ///< the samplings computed on the way
};
ConvergedLinking linking_at_converged_sampling(const CurveSet& set, const std::string& source, int max_samples = 256);

}  // namespace hsig::kernel
