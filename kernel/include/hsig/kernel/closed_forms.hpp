// Closed-form pair terms of phi_S(w) where elementary ones exist: D = 2 (angle), D = 3 with N = 2 (signed solid
// angle of a segment pair) and N = 3 (Van Oosterom–Strackee triangle solid angle).  Valid on open chains.
#pragma once

#include <vector>

#include "hsig/kernel/chain.hpp"

namespace hsig::kernel {

/// True for (D, N) in {(2, 2), (3, 2), (3, 3)}.
bool has_closed_form(int D, int N);

/// D = 2: w edge a -> b against point p, normalized (Delta theta / 2 pi); +1 for a counter-clockwise turn.
double winding_angle_2d(const double* a, const double* b, const double* p);
/// D = 3, N = 2: w segment p1 -> p2 against S segment q1 -> q2, normalized: the signed solid angle of the
/// quadrilateral q_j - p_i over 4 pi (docs/design.md §2; the paper's Biot–Savart form, its section 4).  NaN when the
/// segments meet (to within rounding), where the solid angle is undefined.
double segment_pair_3d(const double* p1, const double* p2, const double* q1, const double* q2);
/// D = 3, N = 3: w triangle [A, B, C] against point P, normalized (Van Oosterom–Strackee solid angle / 4 pi).
double triangle_solid_angle_3d(const double* A, const double* B, const double* C, const double* P);

/// Segments of a 1-chain in R^3 laid out for the vectorized segment-pair sum (structure of arrays).
struct SegmentSoA {
  std::vector<double> ax;    ///< start x
  std::vector<double> ay;    ///< start y
  std::vector<double> az;    ///< start z
  std::vector<double> bx;    ///< end x
  std::vector<double> by;    ///< end y
  std::vector<double> bz;    ///< end z
  std::vector<double> coef;  ///< coefficients
  /// Number of segments.
  std::size_t size() const { return ax.size(); }
  /// Appends the segment a -> b with coefficient c.
  void push(const double* a, const double* b, double c);
};
/// The segments of a 1-chain component in R^3.
SegmentSoA segments_of(const Component& s);

/// sum_j coef_j * segment_pair_3d(p1, p2, q1_j, q2_j), vectorized (AVX2 where available); pairs whose half-angle
/// formula would lose digits fall back to the subdividing scalar path.
double segment_row_sum(const double* p1, const double* p2, const SegmentSoA& s);
/// segment_row_sum over the segments [begin, end) of s only.
double segment_row_sum(const double* p1, const double* p2, const SegmentSoA& s, std::size_t begin, std::size_t end);

/// A 1-chain in R^3 as polylines (structure of arrays): maximal runs of segments each starting where the previous
/// ended, every vertex stored once per run, so a point's distances to the vertices serve two segments each.
struct PolylineSoA {
  std::vector<double> x;     ///< vertex x, the runs one after another
  std::vector<double> y;     ///< vertex y
  std::vector<double> z;     ///< vertex z
  std::vector<double> coef;  ///< coefficient of the segment from this vertex to the next; 0 at a run's last vertex
  /// Number of vertices (runs included: a run of m segments has m + 1).
  std::size_t size() const { return x.size(); }
  /// Appends vertex v; c is the coefficient of the segment from v to the vertex appended next (0: none).
  void push(const double* v, double c);
};
/// The polylines of a 1-chain component in R^3 (its simplices in their order; a new run where one does not start
/// at the previous end).
PolylineSoA polylines_of(const Component& s);

/// sum_i sum_j cw_i cs_j segment_pair_3d(w_i, s_j) over all segment pairs: the D = 3, N = 2 closed form of
/// phi_s(w).  Per w vertex one vectorized row of distances to s's vertices, so one square root per pair (four in
/// segment_row_sum); flagged pairs take the subdividing scalar path.  Non-finite when w meets s.
double polyline_pair_sum(const PolylineSoA& w, const PolylineSoA& s);

/// Sum over all simplex pairs with coefficients: phi_s(w) in closed form.  Throws DegenerateGeometry when a pair
/// meets (the closed form is singular there), InputError when no closed form exists for (D, N).
double closed_form_phi(const Component& w, const Component& s);

}  // namespace hsig::kernel
