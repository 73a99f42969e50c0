#include "hsig/kernel/closed_forms.hpp"

#include <cmath>
#include <string>

namespace hsig {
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

double segment_pair_rec(const double* p1, const double* p2, const double* q1, const double* q2, int depth) {
  double a[3], b[3], c[3], d[3];
  sub3(q1, p1, a);
  sub3(q1, p2, b);
  sub3(q2, p2, c);
  sub3(q2, p1, d);
  double k1, k2;
  const double v = half_solid_angle(a, b, c, &k1) + half_solid_angle(a, c, d, &k2);
  if ((k1 >= kWellConditioned && k2 >= kWellConditioned) || depth >= 64) return v * kInvTwoPi;
  // The solid angle of the parallelogram q_j - p_i is additive when either segment is cut: cut the longer one.
  double e[3], f[3];
  sub3(p2, p1, e);
  sub3(q2, q1, f);
  if (dot3(e, e) >= dot3(f, f)) {
    const double m[3] = {0.5 * (p1[0] + p2[0]), 0.5 * (p1[1] + p2[1]), 0.5 * (p1[2] + p2[2])};
    return segment_pair_rec(p1, m, q1, q2, depth + 1) + segment_pair_rec(m, p2, q1, q2, depth + 1);
  }
  const double m[3] = {0.5 * (q1[0] + q2[0]), 0.5 * (q1[1] + q2[1]), 0.5 * (q1[2] + q2[2])};
  return segment_pair_rec(p1, p2, q1, m, depth + 1) + segment_pair_rec(p1, p2, m, q2, depth + 1);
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
  return segment_pair_rec(p1, p2, q1, q2, 0);
}

double triangle_solid_angle_3d(const double* A, const double* B, const double* C, const double* P) {
  // 2 atan2(...) / (4 pi) = atan2(...) / (2 pi)
  return triangle_rec(A, B, C, P, 0);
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

}  // namespace hsig
