// The linking matrix of spline curves themselves, certified: every span is written in cubic Bézier form and split
// (de Casteljau, at t = 1/2) until the boxes around the control points of sub-spans of different curves are
// disjoint; then each curve is replaced by the chords of its sub-spans.  A sub-span and its chord lie in the convex
// hull of its control points, so the straight-line homotopy from each curve to its polygon stays inside that
// curve's hulls, which meet no other curve's: the polygons are link-homotopic to the splines and have their linking
// numbers, which the exact evaluator then counts.  Not a convergence test — a proof, under the stated rounding margin.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/curves.hpp"
#include "hsig/kernel/linking.hpp"

namespace hsig::kernel {

/// Bounds of the refinement.
struct CertifyOptions {
  int max_depth = 40;                   ///< halvings of one span; deeper means curves (nearly) meet
  std::size_t max_segments = 1u << 26;  ///< sub-spans in all; beyond it LimitExceeded
  /// The refinement's memory (sub-spans and the pairs of them still meeting); beyond it LimitExceeded naming the two
  /// curves with the most meeting sub-spans, which run along each other (or meet) over a stretch.
  std::size_t max_memory_bytes = std::size_t{2} << 30;
  /// Each box is widened by this fraction of the scene's extent before the disjointness test, so that rounding
  /// in the subdivision (about 1e-16 relative per level) cannot make two boxes look apart that are not.
  double margin = 1e-12;
  int threads = 1;    ///< for the overlap queries and the exact count (0: every core); the result does not depend on it
  bool count = true;  ///< count the polygons' exact linking matrix (false: only refine, for another method)
  bool sparse = false;  ///< with count: the linked pairs only, no L x L matrix (linking_matrix_exact)
};

/// What certified_linking found.
struct CertifiedLinking {
  std::vector<Component> loops;  ///< the certified polygons (chords of the sub-spans), one per curve, "curve<i>"
  LinkingResult linking;         ///< their exact linking matrix, the splines' own (empty without options.count)
  std::size_t spans = 0;         ///< spans of the input curves
  std::size_t segments = 0;      ///< sub-spans (polygon edges) after the refinement
  int rounds = 0;                ///< refinement rounds (each splits every sub-span whose box meets another curve's)
  int max_depth = 0;             ///< the deepest split of one span
};

/// The certified linking matrix of a curve set (see the header comment).  Polyline sets are their own polygons.
/// Throws InputError for curves that do not fit their kind (naming `source` and the curve), DegenerateGeometry
/// naming two curves with the same control points (they coincide) or whose sub-spans still overlap at
/// options.max_depth (the curves meet or nearly so), and LimitExceeded past options.max_segments or
/// options.max_memory_bytes.
CertifiedLinking certified_linking(const CurveSet& set, const std::string& source, const CertifyOptions& options = {});

}  // namespace hsig::kernel
