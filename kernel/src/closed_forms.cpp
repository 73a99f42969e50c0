#include "hsig/kernel/closed_forms.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hsig/kernel/detail/avx2_clones.hpp"

namespace hsig::kernel {
namespace {

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm3(const double* a) { return std::sqrt(dot3(a, a)); }
inline double triple3(const double* a, const double* b, const double* c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
inline void sub3(const double* a, const double* b, double* r) {
  r[0] = a[0] - b[0];
  r[1] = a[1] - b[1];
  r[2] = a[2] - b[2];
}
constexpr double kInvTwoPi = 0.15915494309189533576888376337251;

}  // namespace

bool has_closed_form(int D, int N) { return (D == 2 && N == 2) || (D == 3 && (N == 2 || N == 3)); }

double winding_angle_2d(const double* a, const double* b, const double* p) {
  const double ux = a[0] - p[0], uy = a[1] - p[1], vx = b[0] - p[0], vy = b[1] - p[1];
  return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy) * kInvTwoPi;
}

namespace {

// Half solid angle atan2(det, den) of the triangle (a, b, c) seen from the origin, with the size of the terms of
// den: when |(det, den)| is small against them, rounding dominates and the caller subdivides.
inline double half_solid_angle(const double* a, const double* b, const double* c, double* conditioning) {
  const double la = norm3(a), lb = norm3(b), lc = norm3(c);
  const double t1 = la * lb * lc, t2 = dot3(a, b) * lc, t3 = dot3(b, c) * la, t4 = dot3(c, a) * lb;
  const double det = triple3(a, b, c);
  const double den = t1 + t2 + t3 + t4;
  const double scale = std::abs(t1) + std::abs(t2) + std::abs(t3) + std::abs(t4);
  *conditioning = std::hypot(det, den) / (scale > 0 ? scale : 1.0);
  return std::atan2(det, den);
}

// Below this ratio of |(det, den)| to the size of den's terms, more than three digits would be lost to rounding.
constexpr double kWellConditioned = 1e-3;

// Pieces one segment pair may be cut into.  Two segments that pass close but do not meet stay ill-conditioned only
// near their closest points, a few pieces per level (at most a few hundred over 64 levels); segments that overlap
// are ill-conditioned everywhere and would be cut into 2^64: past the budget they are reported as meeting.
constexpr int kSegmentPairBudget = 1 << 14;

double segment_pair_rec(const double* p1, const double* p2, const double* q1, const double* q2, int depth,
                        int& budget) {
  double a[3], b[3], c[3], d[3];
  sub3(q1, p1, a);
  sub3(q1, p2, b);
  sub3(q2, p2, c);
  sub3(q2, p1, d);
  double k1, k2;
  const double v = half_solid_angle(a, b, c, &k1) + half_solid_angle(a, c, d, &k2);
  if (k1 >= kWellConditioned && k2 >= kWellConditioned) return v * kInvTwoPi;
  // Still ill-conditioned on pieces 2^-64 of the original: the segments meet to within rounding, where the solid
  // angle jumps by a whole turn.  NaN says so (callers report DegenerateGeometry) rather than a value of either side.
  if (depth >= 64 || --budget < 0) return std::numeric_limits<double>::quiet_NaN();
  // The solid angle of the parallelogram q_j - p_i is additive when either segment is cut: cut the longer one.
  double e[3], f[3];
  sub3(p2, p1, e);
  sub3(q2, q1, f);
  if (dot3(e, e) >= dot3(f, f)) {
    const double m[3] = {0.5 * (p1[0] + p2[0]), 0.5 * (p1[1] + p2[1]), 0.5 * (p1[2] + p2[2])};
    return segment_pair_rec(p1, m, q1, q2, depth + 1, budget) + segment_pair_rec(m, p2, q1, q2, depth + 1, budget);
  }
  const double m[3] = {0.5 * (q1[0] + q2[0]), 0.5 * (q1[1] + q2[1]), 0.5 * (q1[2] + q2[2])};
  return segment_pair_rec(p1, p2, q1, m, depth + 1, budget) + segment_pair_rec(p1, p2, m, q2, depth + 1, budget);
}

double triangle_rec(const double* A, const double* B, const double* C, const double* P, int depth) {
  double a[3], b[3], c[3];
  sub3(A, P, a);
  sub3(B, P, b);
  sub3(C, P, c);
  double k;
  const double v = half_solid_angle(a, b, c, &k);
  if (k >= kWellConditioned || depth >= 40) return v * kInvTwoPi;
  // Midpoint subdivision into four triangles of the same orientation.
  double ab[3], bc[3], ca[3];
  for (int i = 0; i < 3; ++i) {
    ab[i] = 0.5 * (A[i] + B[i]);
    bc[i] = 0.5 * (B[i] + C[i]);
    ca[i] = 0.5 * (C[i] + A[i]);
  }
  return triangle_rec(A, ab, ca, P, depth + 1) + triangle_rec(ab, B, bc, P, depth + 1) +
         triangle_rec(ca, bc, C, P, depth + 1) + triangle_rec(ab, bc, ca, P, depth + 1);
}

}  // namespace

double segment_pair_3d(const double* p1, const double* p2, const double* q1, const double* q2) {
  int budget = kSegmentPairBudget;
  return segment_pair_rec(p1, p2, q1, q2, 0, budget);
}

double triangle_solid_angle_3d(const double* A, const double* B, const double* C, const double* P) {
  // 2 atan2(...) / (4 pi) = atan2(...) / (2 pi)
  return triangle_rec(A, B, C, P, 0);
}

void SegmentSoA::push(const double* a, const double* b, double c) {
  ax.push_back(a[0]);
  ay.push_back(a[1]);
  az.push_back(a[2]);
  bx.push_back(b[0]);
  by.push_back(b[1]);
  bz.push_back(b[2]);
  coef.push_back(c);
}

SegmentSoA segments_of(const Component& s) {
  SegmentSoA out;
  for (std::size_t j = 0; j < s.simplex_count(); ++j)
    out.push(s.vertices.data() + 3 * s.simplex(j)[0], s.vertices.data() + 3 * s.simplex(j)[1],
             static_cast<double>(s.coefficients[j]));
  return out;
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMoreBits = 6.123233995736765886130E-17;  // pi/2 - double(pi/2)

// atan2(y, x) in [-pi, pi] with Cephes' atan on a reduced argument chosen from |x| and |y| directly: two divisions
// (the reduction's and the rational function's) and no branch, so the loops calling it vectorize.
inline double atan2_vec(double y, double x) {
  const double ay = std::abs(y), ax = std::abs(x);
  const bool big = ay > 2.41421356237309504880 * ax;  // |y/x| > tan(3 pi / 8)
  const bool mid = !big & (ay > 0.66 * ax);
  const double num = big ? -ax : mid ? ay - ax : ay;
  const double den = big ? ay : mid ? ay + ax : ax;
  const double xr = num / den;
  const double y0 = big ? 0.5 * kPi : mid ? 0.25 * kPi : 0.0;
  const double corr = big ? kMoreBits : mid ? 0.5 * kMoreBits : 0.0;
  const double z = xr * xr;
  const double p =
      (((-8.750608600031904122785E-1 * z - 1.615753718733365076637E1) * z - 7.500855792314704667340E1) * z -
       1.228866684490136173410E2) *
          z -
      6.485021904942025371773E1;
  const double q =
      ((((z + 2.485846490142306297962E1) * z + 1.650270098316988542046E2) * z + 4.328810604912902668951E2) * z +
       4.853903996359136964868E2) *
          z +
      1.945506571482613964425E2;
  const double r = y0 + ((xr * z * p / q + xr) + corr);  // atan(|y| / |x|) in [0, pi/2]
  return std::copysign(x < 0 ? kPi - r : r, y);
}

// The pair term of segment p1 -> p2 against q1 -> q2 from the corner vectors a = q1 - p1, b = q1 - p2, c = q2 - p2,
// d = q2 - p1 and their lengths: the two half solid angles of the triangles (a, b, c) and (a, c, d), added as one
// atan2 of the angle-addition pair (both lie in (-pi/2, pi/2) when den > 0).  NaN where the half-angle formula
// would lose more than three digits to rounding (den small against its terms), for the caller's careful path.
inline double pair_term(double a0, double a1, double a2, double b0, double b1, double b2, double c0, double c1,
                        double c2, double d0, double d1, double d2, double la, double lb, double lc, double ld) {
  const double det = a0 * (b1 * c2 - b2 * c1) - a1 * (b0 * c2 - b2 * c0) + a2 * (b0 * c1 - b1 * c0);
  const double ab = a0 * b0 + a1 * b1 + a2 * b2, bc = b0 * c0 + b1 * c1 + b2 * c2, ca = c0 * a0 + c1 * a1 + c2 * a2;
  const double ad = a0 * d0 + a1 * d1 + a2 * d2, dc = d0 * c0 + d1 * c1 + d2 * c2;
  const double t1 = la * lb * lc, t2 = ab * lc, t3 = bc * la, t4 = ca * lb;
  const double u1 = la * ld * lc, u2 = ad * lc, u3 = dc * la, u4 = ca * ld;
  const double den1 = t1 + t2 + t3 + t4, den2 = u1 + u2 + u3 + u4;
  const double s1 = std::abs(t1) + std::abs(t2) + std::abs(t3) + std::abs(t4);
  const double s2 = std::abs(u1) + std::abs(u2) + std::abs(u3) + std::abs(u4);
  const double Y = det * (den1 + den2), X = den1 * den2 - det * det;
  const bool ok = (den1 > 1e-3 * s1) & (den2 > 1e-3 * s2) & (X != 0);
  return ok ? atan2_vec(Y, X) * (0.5 / kPi) : std::numeric_limits<double>::quiet_NaN();
}

// Vector part of segment_row_sum: the pair term of p1 -> p2 against each segment (NaN: take the careful path).
HSIG_AVX2_CLONES void segment_row_kernel(double p1x, double p1y, double p1z, double p2x, double p2y, double p2z,
                                         const double* __restrict ax, const double* __restrict ay,
                                         const double* __restrict az, const double* __restrict bx,
                                         const double* __restrict by, const double* __restrict bz, std::size_t n,
                                         double* __restrict out) {
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j) {
    const double a0 = ax[j] - p1x, a1 = ay[j] - p1y, a2 = az[j] - p1z;
    const double b0 = ax[j] - p2x, b1 = ay[j] - p2y, b2 = az[j] - p2z;
    const double c0 = bx[j] - p2x, c1 = by[j] - p2y, c2 = bz[j] - p2z;
    const double d0 = bx[j] - p1x, d1 = by[j] - p1y, d2 = bz[j] - p1z;
    out[j] = pair_term(a0, a1, a2, b0, b1, b2, c0, c1, c2, d0, d1, d2, std::sqrt(a0 * a0 + a1 * a1 + a2 * a2),
                       std::sqrt(b0 * b0 + b1 * b1 + b2 * b2), std::sqrt(c0 * c0 + c1 * c1 + c2 * c2),
                       std::sqrt(d0 * d0 + d1 * d1 + d2 * d2));
  }
}

// Distances from p to every vertex of a polyline set.
HSIG_AVX2_CLONES void distance_row(double px, double py, double pz, const double* __restrict x,
                                   const double* __restrict y, const double* __restrict z, std::size_t n,
                                   double* __restrict out) {
#pragma omp simd
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = x[k] - px, dy = y[k] - py, dz = z[k] - pz;
    out[k] = std::sqrt(dx * dx + dy * dy + dz * dz);
  }
}

// Vector part of polyline_pair_sum: the pair term of p1 -> p2 against the segment from vertex j to vertex j + 1 of
// the polyline set, for j < n, given the vertices' distances r1 from p1 and r2 from p2 (no square root here).
HSIG_AVX2_CLONES void polyline_row_kernel(double p1x, double p1y, double p1z, double p2x, double p2y, double p2z,
                                          const double* __restrict x, const double* __restrict y,
                                          const double* __restrict z, const double* __restrict r1,
                                          const double* __restrict r2, std::size_t n, double* __restrict out) {
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j) {
    const double a0 = x[j] - p1x, a1 = y[j] - p1y, a2 = z[j] - p1z;
    const double b0 = x[j] - p2x, b1 = y[j] - p2y, b2 = z[j] - p2z;
    const double c0 = x[j + 1] - p2x, c1 = y[j + 1] - p2y, c2 = z[j + 1] - p2z;
    const double d0 = x[j + 1] - p1x, d1 = y[j + 1] - p1y, d2 = z[j + 1] - p1z;
    out[j] = pair_term(a0, a1, a2, b0, b1, b2, c0, c1, c2, d0, d1, d2, r1[j], r2[j], r2[j + 1], r1[j + 1]);
  }
}

// sum_j coef_j * term_j in a fixed order (four interleaved partial sums: the same result on every CPU and clone),
// with the careful scalar path for the terms the vector kernel flagged (NaN) and zero coefficients skipped.
template <class Careful>
double weighted_sum(const double* term, const double* coef, std::size_t n, Careful careful) {
  double acc[4] = {0, 0, 0, 0};
  for (std::size_t j = 0; j < n; ++j) {
    if (coef[j] == 0) continue;
    double v = term[j];
    if (std::isnan(v)) v = careful(j);
    acc[j & 3] += coef[j] * v;
  }
  return (acc[0] + acc[1]) + (acc[2] + acc[3]);
}

}  // namespace

double segment_row_sum(const double* p1, const double* p2, const SegmentSoA& s, std::size_t begin,
                       std::size_t end) {
  const std::size_t n = end - begin;
  thread_local std::vector<double> vals;
  if (vals.size() < n) vals.resize(n);
  segment_row_kernel(p1[0], p1[1], p1[2], p2[0], p2[1], p2[2], s.ax.data() + begin, s.ay.data() + begin,
                     s.az.data() + begin, s.bx.data() + begin, s.by.data() + begin, s.bz.data() + begin, n,
                     vals.data());
  return weighted_sum(vals.data(), s.coef.data() + begin, n, [&](std::size_t k) {
    const std::size_t j = begin + k;
    const double q1[3] = {s.ax[j], s.ay[j], s.az[j]}, q2[3] = {s.bx[j], s.by[j], s.bz[j]};
    return segment_pair_3d(p1, p2, q1, q2);
  });
}

double segment_row_sum(const double* p1, const double* p2, const SegmentSoA& s) {
  return segment_row_sum(p1, p2, s, 0, s.size());
}

void PolylineSoA::push(const double* v, double c) {
  x.push_back(v[0]);
  y.push_back(v[1]);
  z.push_back(v[2]);
  coef.push_back(c);
}

PolylineSoA polylines_of(const Component& s) {
  PolylineSoA out;
  int last_end = -1;
  for (std::size_t j = 0; j < s.simplex_count(); ++j) {
    const int a = s.simplex(j)[0], b = s.simplex(j)[1];
    if (out.size() == 0 || a != last_end) out.push(s.vertices.data() + 3 * a, 0.0);  // a new run
    out.coef.back() = static_cast<double>(s.coefficients[j]);
    out.push(s.vertices.data() + 3 * b, 0.0);
    last_end = b;
  }
  return out;
}

double polyline_pair_sum(const PolylineSoA& w, const PolylineSoA& s) {
  const std::size_t n = s.size();
  if (n < 2 || w.size() < 2) return 0.0;
  thread_local std::vector<double> prev, cur, vals;
  if (vals.size() < n) {
    prev.resize(n);
    cur.resize(n);
    vals.resize(n);
  }
  double total = 0;
  distance_row(w.x[0], w.y[0], w.z[0], s.x.data(), s.y.data(), s.z.data(), n, prev.data());
  for (std::size_t k = 1; k < w.size(); ++k) {
    distance_row(w.x[k], w.y[k], w.z[k], s.x.data(), s.y.data(), s.z.data(), n, cur.data());
    if (w.coef[k - 1] != 0) {
      const double p1[3] = {w.x[k - 1], w.y[k - 1], w.z[k - 1]}, p2[3] = {w.x[k], w.y[k], w.z[k]};
      polyline_row_kernel(p1[0], p1[1], p1[2], p2[0], p2[1], p2[2], s.x.data(), s.y.data(), s.z.data(), prev.data(),
                          cur.data(), n - 1, vals.data());
      total += w.coef[k - 1] * weighted_sum(vals.data(), s.coef.data(), n - 1, [&](std::size_t j) {
                 const double q1[3] = {s.x[j], s.y[j], s.z[j]}, q2[3] = {s.x[j + 1], s.y[j + 1], s.z[j + 1]};
                 return segment_pair_3d(p1, p2, q1, q2);
               });
    }
    std::swap(prev, cur);
  }
  return total;
}

double closed_form_phi(const Component& w, const Component& s) {
  const int D = w.dimension();
  const int N = w.simplex_order;
  if (!has_closed_form(D, N) || s.simplex_order != D - N + 1)
    throw InputError("no closed form for D = " + std::to_string(D) + ", N = " + std::to_string(N));
  const double* X = w.vertices.data();
  const double* Y = s.vertices.data();
  double total = 0.0;
  bool singular = false;
  if (D == 3 && N == 2) {
    const double v = polyline_pair_sum(polylines_of(w), polylines_of(s));
    if (!std::isfinite(v)) throw DegenerateGeometry("W meets S: the closed form is singular");
    return v;
  }
  for (std::size_t i = 0; i < w.simplex_count(); ++i) {
    const int* a = w.simplex(i);
    double row = 0.0;
    for (std::size_t j = 0; j < s.simplex_count(); ++j) {
      const int* b = s.simplex(j);
      double v;
      if (D == 2)
        v = winding_angle_2d(X + 2 * a[0], X + 2 * a[1], Y + 2 * b[0]);
      else if (N == 2)
        v = segment_pair_3d(X + 3 * a[0], X + 3 * a[1], Y + 3 * b[0], Y + 3 * b[1]);
      else
        v = triangle_solid_angle_3d(X + 3 * a[0], X + 3 * a[1], X + 3 * a[2], Y + 3 * b[0]);
      row += static_cast<double>(s.coefficients[j]) * v;
    }
    if (!std::isfinite(row)) singular = true;
    total += static_cast<double>(w.coefficients[i]) * row;
  }
  if (singular) throw DegenerateGeometry("W meets S: the closed form is singular");
  return total;
}

}  // namespace hsig::kernel
