#include "hsig/kernel/exact.hpp"

#include <CGAL/FPU.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "hsig/kernel/detail/box_tree.hpp"

namespace hsig::kernel {

using detail::BoxTree;

std::vector<double> shadow_direction(int D, int index) {
  std::vector<double> v(D, 0.0);
  v[D - 1] = 1.0;
  if (index == 0) return v;
  // Deterministic dyadic rationals in (-1, 1): exact doubles, so the predicates stay exact.  Denominator 2^20: grid
  // edges join half-integer points, and with q = odd / 2^k a shadow edge rising t cells passes a half-integer point
  // exactly when t is a multiple of 2^(k-1) — with k = 9 (the earlier choice) that happened on 256^3 grids for
  // every direction; with k = 20 only on grids of 2^19 cells a side.
  std::uint64_t state = 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(index) + 12345;
  for (int i = 0; i < D - 1; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const long long odd = static_cast<long long>((state >> 33) % 1048575) * 2 - 1048573;  // odd in (-2^20, 2^20)
    v[i] = static_cast<double>(odd) / 1048576.0;
  }
  return v;
}

namespace {

// A determinant column: p - q (q may be null, then p itself), optionally negated.
struct Column {
  const double* p;
  const double* q;
  bool negate;
};

using Interval = CGAL::Interval_nt<false>;

// Sign of det[cols] with interval Gaussian elimination; returns 2 when the filter cannot decide.
// Must run under CGAL::Protect_FPU_rounding.
int interval_sign(const Column* cols, int D) {
  Interval a[16][16];
  for (int c = 0; c < D; ++c)
    for (int r = 0; r < D; ++r) {
      Interval x = cols[c].q ? Interval(cols[c].p[r]) - Interval(cols[c].q[r]) : Interval(cols[c].p[r]);
      a[r][c] = cols[c].negate ? -x : x;
    }
  int sign = 1;
  for (int k = 0; k < D; ++k) {
    int piv = -1;
    double best = 0;
    for (int r = k; r < D; ++r) {
      const double lo = a[r][k].inf(), hi = a[r][k].sup();
      const double mag = lo > 0 ? lo : hi < 0 ? -hi : 0;
      if (mag > best) {
        best = mag;
        piv = r;
      }
    }
    if (piv < 0) return 2;
    if (piv != k) {
      for (int c = k; c < D; ++c) std::swap(a[k][c], a[piv][c]);
      sign = -sign;
    }
    if (a[k][k].inf() < 0) sign = -sign;
    for (int r = k + 1; r < D; ++r) {
      const Interval f = a[r][k] / a[k][k];
      for (int c = k + 1; c < D; ++c) a[r][c] -= f * a[k][c];
    }
  }
  return sign;
}

// The D x n matrix of the columns in rationals (exact differences of the doubles).
std::vector<std::vector<CGAL::Gmpq>> rational_matrix(const Column* cols, int n, int D) {
  std::vector<std::vector<CGAL::Gmpq>> a(D, std::vector<CGAL::Gmpq>(n));
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < D; ++r) {
      CGAL::Gmpq x = cols[c].q ? CGAL::Gmpq(cols[c].p[r]) - CGAL::Gmpq(cols[c].q[r]) : CGAL::Gmpq(cols[c].p[r]);
      a[r][c] = cols[c].negate ? -x : x;
    }
  return a;
}

int exact_sign(const Column* cols, int D) {
  std::vector<std::vector<CGAL::Gmpq>> a = rational_matrix(cols, D, D);
  int sign = 1;
  for (int k = 0; k < D; ++k) {
    int piv = -1;
    for (int r = k; r < D; ++r)
      if (CGAL::sign(a[r][k]) != CGAL::ZERO) {
        piv = r;
        break;
      }
    if (piv < 0) return 0;
    if (piv != k) {
      std::swap(a[k], a[piv]);
      sign = -sign;
    }
    if (CGAL::sign(a[k][k]) == CGAL::NEGATIVE) sign = -sign;
    for (int r = k + 1; r < D; ++r) {
      if (CGAL::sign(a[r][k]) == CGAL::ZERO) continue;
      const CGAL::Gmpq f = a[r][k] / a[k][k];
      for (int c = k + 1; c < D; ++c) a[r][c] -= f * a[k][c];
    }
  }
  return sign;
}

// Rank of the D x n matrix of columns, exactly (rational elimination): the rare singular systems only.
int exact_rank(const Column* cols, int n, int D) {
  std::vector<std::vector<CGAL::Gmpq>> a = rational_matrix(cols, n, D);
  int rank = 0;
  for (int c = 0; c < n && rank < D; ++c) {
    int piv = -1;
    for (int r = rank; r < D; ++r)
      if (CGAL::sign(a[r][c]) != CGAL::ZERO) {
        piv = r;
        break;
      }
    if (piv < 0) continue;
    std::swap(a[rank], a[piv]);
    for (int r = rank + 1; r < D; ++r) {
      if (CGAL::sign(a[r][c]) == CGAL::ZERO) continue;
      const CGAL::Gmpq f = a[r][c] / a[rank][c];
      for (int cc = c; cc < n; ++cc) a[r][cc] -= f * a[rank][cc];
    }
    ++rank;
  }
  return rank;
}

// Sign of det[cols] for D <= 4 in plain doubles (round to nearest) when it clears a static error bound; 2 when it
// does not (or D > 4).  Each entry is the rounded difference of two doubles (relative error <= u = 2^-53); the
// determinant is a Laplace expansion whose every term passes through at most 4 entry roundings and 9 operation
// roundings, so |computed - exact| <= gamma_13 * per(|A|) < 4e-15 * per(|A|), the permanent of the entries'
// moduli evaluated the same way (its own rounding is inside the margin).  Tiny or non-finite permanents (underflow,
// overflow) are left to the interval filter.
int float_sign(const Column* cols, int D) {
  if (D < 2 || D > 4) return 2;
  double a[4][4], m[4][4];
  for (int c = 0; c < D; ++c)
    for (int r = 0; r < D; ++r) {
      const double x = cols[c].q ? cols[c].p[r] - cols[c].q[r] : cols[c].p[r];
      a[r][c] = cols[c].negate ? -x : x;
      m[r][c] = std::abs(a[r][c]);
    }
  double det, per;
  if (D == 2) {
    det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    per = m[0][0] * m[1][1] + m[0][1] * m[1][0];
  } else if (D == 3) {
    det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
          a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    per = m[0][0] * (m[1][1] * m[2][2] + m[1][2] * m[2][1]) + m[0][1] * (m[1][0] * m[2][2] + m[1][2] * m[2][0]) +
          m[0][2] * (m[1][0] * m[2][1] + m[1][1] * m[2][0]);
  } else {
    // Laplace along rows 0 and 1: the 2 x 2 minors of those rows times the complementary minors of rows 2 and 3.
    auto minors = [](const double(*x)[4], bool plus, int r0, int r1, double* out) {
      const int pairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
      for (int k = 0; k < 6; ++k) {
        const int i = pairs[k][0], j = pairs[k][1];
        out[k] = plus ? x[r0][i] * x[r1][j] + x[r0][j] * x[r1][i] : x[r0][i] * x[r1][j] - x[r0][j] * x[r1][i];
      }
    };
    double s[6], t[6], ps[6], pt[6];
    minors(a, false, 0, 1, s);
    minors(a, false, 2, 3, t);
    minors(m, true, 0, 1, ps);
    minors(m, true, 2, 3, pt);
    det = s[0] * t[5] - s[1] * t[4] + s[2] * t[3] + s[3] * t[2] - s[4] * t[1] + s[5] * t[0];
    per = ps[0] * pt[5] + ps[1] * pt[4] + ps[2] * pt[3] + ps[3] * pt[2] + ps[4] * pt[1] + ps[5] * pt[0];
  }
  if (!(per > 1e-200 && per < 1e200)) return 2;
  const double bound = 4e-15 * per;
  return det > bound ? 1 : det < -bound ? -1 : 2;
}

// Sign of det[cols] for D <= 4, exactly, in 128-bit integers, when the coordinates are dyadic rationals of few bits
// (grids: half-integer cell centres; the shadow directions: odd / 2^20; cubical skeleta: integers and halves); 2 when
// they are not (or D > 4).  Each column is scaled by the power of two that makes its coordinates integers — exact,
// and it changes the determinant by a positive factor only — and the differences are taken in integers.  If column
// c's entries have at most b_c bits, the Laplace expansion's terms stay below 2^(b_1 + ... + b_D + 5) (six products
// of two 2 x 2 minors in D = 4), so a sum of bits up to 121 cannot overflow.  This decides the determinants that are
// exactly 0 — an edge parallel to a skeleton face, a vertex on a face's plane — without rationals: those are the
// ones the static filter always leaves, and the only ones in most grid scenes.
__extension__ typedef __int128 Int128;  // GCC's and Clang's 128-bit integers

int dyadic_sign(const Column* cols, int D) {
  if (D < 2 || D > 4) return 2;
  Int128 a[4][4];
  int total_bits = 0;
  for (int c = 0; c < D; ++c) {
    // The column's scale: the most fractional bits among the coordinates it reads.
    int frac = 0;
    for (int r = 0; r < D; ++r)
      for (const double* x : {cols[c].p, cols[c].q}) {
        if (!x || x[r] == 0) continue;
        if (!std::isfinite(x[r])) return 2;
        int e;
        const double m = std::frexp(x[r], &e);  // |m| in [0.5, 1): x = M 2^(e - 53), M = m 2^53 an integer
        const auto M = static_cast<std::int64_t>(std::ldexp(std::abs(m), 53));
        frac = std::max(frac, 53 - e - __builtin_ctzll(static_cast<unsigned long long>(M)));
      }
    if (frac > 200) return 2;
    int bits = 0;
    for (int r = 0; r < D; ++r) {
      const double p = std::ldexp(cols[c].p[r], frac), q = cols[c].q ? std::ldexp(cols[c].q[r], frac) : 0.0;
      if (!(std::abs(p) < 0x1p62 && std::abs(q) < 0x1p62)) return 2;
      std::int64_t d = static_cast<std::int64_t>(p) - static_cast<std::int64_t>(q);  // |d| < 2^63
      if (cols[c].negate) d = -d;
      a[r][c] = d;
      const auto mag = static_cast<unsigned long long>(d < 0 ? -d : d);
      bits = std::max(bits, mag ? 64 - __builtin_clzll(mag) : 0);
    }
    total_bits += bits;
  }
  if (total_bits > 121) return 2;
  Int128 det;
  if (D == 2) {
    det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
  } else if (D == 3) {
    det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
          a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  } else {
    const int pairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    Int128 s[6], t[6];
    for (int k = 0; k < 6; ++k) {
      const int i = pairs[k][0], j = pairs[k][1];
      s[k] = a[0][i] * a[1][j] - a[0][j] * a[1][i];
      t[k] = a[2][i] * a[3][j] - a[2][j] * a[3][i];
    }
    det = s[0] * t[5] - s[1] * t[4] + s[2] * t[3] + s[3] * t[2] - s[4] * t[1] + s[5] * t[0];
  }
  return det > 0 ? 1 : det < 0 ? -1 : 0;
}

int det_sign(const Column* cols, int D) {
  const int f = float_sign(cols, D);
  if (f != 2) return f;
  const int d = dyadic_sign(cols, D);
  if (d != 2) return d;
  int s;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    s = interval_sign(cols, D);
  }
  return s == 2 ? exact_sign(cols, D) : s;
}

}  // namespace

CrossingKind shadow_crossing(const double* const* a, int k1, const double* const* b, int k2, int D, const double* v) {
  if (D > 16) throw InputError("the exact evaluator supports D <= 16");
  // System: E lambda - F mu - t v = b0 - a0 with M = [E, -F, -v]; Cramer signs against det M.
  Column M[17];
  auto base_matrix = [&](Column* m, int abase, int bbase) {
    int c = 0;
    for (int i = 0; i <= k1; ++i)
      if (i != abase) m[c++] = {a[i], a[abase], false};
    for (int j = 0; j <= k2; ++j)
      if (j != bbase) m[c++] = {b[j], b[bbase], true};
    m[c++] = {v, nullptr, true};
  };
  base_matrix(M, 0, 0);
  const int s0 = det_sign(M, D);
  if (s0 == 0) {
    // Singular system: sigma is parallel to the shadow of tau (say a grid edge parallel to a skeleton edge, for
    // every direction).  If b0 - a0 is outside the column span, the affine hulls are disjoint and so are the
    // simplices: no crossing, and none under any small perturbation.  Otherwise the position is truly special.
    // Outside the span for certain when a column replaced by b0 - a0 gives a non-zero determinant (then
    // rank [M, b0 - a0] = D > rank M); the ranks decide the rest.
    for (int col = 0; col < D; ++col) {
      Column m[16];
      std::copy(M, M + D, m);
      m[col] = {b[0], a[0], false};
      if (det_sign(m, D) != 0) return CrossingKind::None;
    }
    M[D] = {b[0], a[0], false};
    return exact_rank(M, D + 1, D) > exact_rank(M, D, D) ? CrossingKind::None : CrossingKind::Degenerate;
  }
  bool zero = false;
  bool t_zero = false;
  // Replace column `col` of the matrix built on bases (abase, bbase) by r = b[bbase] - a[abase]; return the sign of
  // the corresponding Cramer coordinate given the sign of that matrix's determinant.
  auto coord_sign = [&](int abase, int bbase, int col, int den_sign) {
    Column m[16];
    base_matrix(m, abase, bbase);
    m[col] = {b[bbase], a[abase], false};
    return det_sign(m, D) * den_sign;
  };
  // t (last column): it alone does not involve v, and t = 0 means sigma meets tau.
  const int st = coord_sign(0, 0, D - 1, s0);
  if (st < 0) return CrossingKind::None;
  if (st == 0) t_zero = true;
  for (int i = 0; i < k1; ++i) {
    const int si = coord_sign(0, 0, i, s0);
    if (si < 0) return CrossingKind::None;
    if (si == 0) zero = true;
  }
  for (int j = 0; j < k2; ++j) {
    const int sj = coord_sign(0, 0, k1 + j, s0);
    if (sj < 0) return CrossingKind::None;
    if (sj == 0) zero = true;
  }
  // lambda_0 = 1 - sum lambda: rebase sigma at a1 (det flips sign), lambda_0 is then column 0.
  {
    const int s = coord_sign(1, 0, 0, -s0);
    if (s < 0) return CrossingKind::None;
    if (s == 0) zero = true;
  }
  if (k2 >= 1) {  // mu_0 = 1 - sum mu: rebase tau at b1, mu_0 is then column k1
    const int s = coord_sign(0, 1, k1, -s0);
    if (s < 0) return CrossingKind::None;
    if (s == 0) zero = true;
  }
  if (t_zero) return zero ? CrossingKind::Degenerate : CrossingKind::Meets;
  if (zero) return CrossingKind::Degenerate;
  // det[v, E, F] = (-1)^N det M: the sign of the integrand at the crossing.
  const int N = k1 + 1;
  return ((N % 2 ? -s0 : s0) > 0) ? CrossingKind::Positive : CrossingKind::Negative;
}

namespace {
// Point x's image in the shadow boxes' coordinates along v = (q, 1): img_d = x_d - q_d x_D for d < D - 1 and
// img_{D-1} = x_D, with slack_d the allowance for img_d's rounding (0 for the height, which is not rounded); returns
// x's scale, max(|x_d| + |q_d x_D|, |x_D|).  shadow_box, the slab test's images (edge_images) and fan_crossings all
// take their numbers from here, so they agree to the bit.
inline double box_image(const double* x, int D, const double* v, double* img, double* slack) {
  const double eps = 8 * std::numeric_limits<double>::epsilon();
  double scale = std::abs(x[D - 1]);
  for (int d = 0; d < D - 1; ++d) {
    img[d] = x[d] - v[d] * x[D - 1];
    const double size = std::abs(x[d]) + std::abs(v[d] * x[D - 1]);
    slack[d] = eps * size + std::numeric_limits<double>::denorm_min();
    scale = std::max(scale, size);
  }
  img[D - 1] = x[D - 1];
  slack[D - 1] = 0;
  return scale;
}
}  // namespace

void shadow_box(const double* const* vertices, int count, int D, const double* v, bool shadow, double* box) {
  if (D > 16) throw InputError("the exact evaluator supports D <= 16");  // box_image's scratch below
  for (int d = 0; d < D; ++d) {
    box[2 * d] = INFINITY;
    box[2 * d + 1] = -INFINITY;
  }
  double img[16], slack[16];
  for (int l = 0; l < count; ++l) {
    box_image(vertices[l], D, v, img, slack);
    for (int d = 0; d < D; ++d) {
      box[2 * d] = std::min(box[2 * d], img[d] - slack[d]);
      box[2 * d + 1] = std::max(box[2 * d + 1], img[d] + slack[d]);
    }
  }
  if (shadow) box[2 * (D - 1) + 1] = INFINITY;
}

namespace {

void projected_box(const Component& c, std::size_t s, const std::vector<double>& v, bool shadow, double* box) {
  if (c.dimension() > 16) throw InputError("the exact evaluator supports D <= 16");
  const double* verts[17];  // simplex_order <= D + 1
  for (int l = 0; l < c.simplex_order; ++l)
    verts[l] = c.vertices.data() + static_cast<std::size_t>(c.simplex(s)[l]) * c.dimension();
  shadow_box(verts, c.simplex_order, c.dimension(), v.data(), shadow, box);
}

}  // namespace

std::vector<std::int64_t> shadow_crossings(const Component& w, const Component& s, int index, ExactResult* stats) {
  return shadow_crossings_along(w, s, shadow_direction(w.dimension(), index), stats, index);
}

std::vector<std::int64_t> shadow_crossings_along(const Component& w, const Component& s, const std::vector<double>& v,
                                                 ExactResult* stats, int index) {
  const int D = w.dimension();
  const int k1 = w.simplex_order - 1, k2 = s.simplex_order - 1;
  if (k1 + k2 != D - 1) throw InputError("simplex dimensions do not add up to D - 1");
  if (static_cast<int>(v.size()) != D || v[D - 1] != 1.0)
    throw InputError("a shadow direction has D entries and the last one 1");
  std::vector<double> sboxes(s.simplex_count() * 2 * D);
  for (std::size_t j = 0; j < s.simplex_count(); ++j) projected_box(s, j, v, true, &sboxes[j * 2 * D]);
  std::vector<std::int64_t> out(w.simplex_count(), 0);
  std::vector<const double*> ap(k1 + 1), bp(k2 + 1);
  std::vector<double> wbox(2 * D);
  std::size_t candidates = 0, crossings = 0;
  auto test = [&](std::size_t i, std::size_t j) {
    ++candidates;
    const int* bi = s.simplex(j);
    for (int l = 0; l <= k2; ++l) bp[l] = s.vertices.data() + static_cast<std::size_t>(bi[l]) * D;
    switch (shadow_crossing(ap.data(), k1, bp.data(), k2, D, v.data())) {
      case CrossingKind::None: break;
      case CrossingKind::Positive:
        out[i] += s.coefficients[j];
        ++crossings;
        break;
      case CrossingKind::Negative:
        out[i] -= s.coefficients[j];
        ++crossings;
        break;
      case CrossingKind::Meets:
        throw DegenerateGeometry("W meets S: simplex " + std::to_string(i) + " of '" + w.name + "' meets simplex " +
                                 std::to_string(j) + " of '" + s.name + "'");
      case CrossingKind::Degenerate:
        throw DegenerateDirection((index >= 0 ? "shadow direction " + std::to_string(index) : std::string("the shadow direction")) + " is not generic for simplex " +
                                  std::to_string(i) + " of '" + w.name + "' and simplex " + std::to_string(j) +
                                  " of '" + s.name + "'");
    }
  };
  const bool brute = w.simplex_count() * s.simplex_count() <= 4096 || s.simplex_count() < 16;
  std::unique_ptr<BoxTree> tree;
  if (!brute) tree = std::make_unique<BoxTree>(D, sboxes);
  for (std::size_t i = 0; i < w.simplex_count(); ++i) {
    projected_box(w, i, v, false, wbox.data());
    const int* ai = w.simplex(i);
    for (int l = 0; l <= k1; ++l) ap[l] = w.vertices.data() + static_cast<std::size_t>(ai[l]) * D;
    if (brute) {
      for (std::size_t j = 0; j < s.simplex_count(); ++j) {
        const double* sb = &sboxes[j * 2 * D];
        bool overlap = true;
        for (int d = 0; d < D && overlap; ++d) overlap = !(wbox[2 * d] > sb[2 * d + 1] || sb[2 * d] > wbox[2 * d + 1]);
        if (overlap) test(i, j);
      }
    } else {
      tree->query_fast(wbox.data(), [&](std::size_t j) { test(i, j); });
    }
  }
  if (stats) {
    stats->direction = index;
    stats->candidates += candidates;
    stats->crossings += crossings;
  }
  return out;
}

struct ShadowIndex::Impl {
  int D = 0, k2 = 0;
  std::vector<double> v;
  std::vector<const double*> verts;  // k2 + 1 pointers per skeleton simplex
  std::vector<std::uint32_t> component;
  std::vector<std::int64_t> coefficient;
  std::unique_ptr<BoxTree> tree;
  Chain skeleton;  // owns the coordinates the pointers refer to
  // D = 2 (point skeleta): the points by their projection P(p) = p_0 - v_0 p_1 along v, for edge queries.
  std::vector<std::pair<double, std::size_t>> by_projection;
  // D = 3 (segment skeleta): per segment b0 -> b1, F = b1 - b0, n = F x v and n's rounding bounds, 9 numbers, for
  // segment_crossing_3d.
  std::vector<double> segments_3d;
  // D = 4 (triangle skeleta): per triangle b0 b1 b2, F1 = b1 - b0, F2 = b2 - b0, G = b1 - b2, n = X(F1, F2, v) and
  // n's rounding bounds, 20 numbers, for triangle_crossing_4d.
  std::vector<double> triangles_4d;
};

namespace {
// c = a x b in R^3 and mag_d = |a_x b_y| + |a_y b_x|, the bound on c_d's rounding (x, y the other two axes).
inline void cross3(const double* a, const double* b, double* c, double* mag) {
  for (int d = 0; d < 3; ++d) {
    const int x = (d + 1) % 3, y = (d + 2) % 3;
    c[d] = a[x] * b[y] - a[y] * b[x];
    mag[d] = std::abs(a[x] * b[y]) + std::abs(a[y] * b[x]);
  }
}

// The 4-D cross product X(a, b, c) of three vectors, det[x, a, b, c] = x . X, its entries the signed 3 x 3 minors of
// [a, b, c], and `mag` the same minors' permanents of absolute values (their rounding bounds).
void cross4(const double* a, const double* b, const double* c, double* X, double* mag) {
  for (int i = 0; i < 4; ++i) {
    int r[3];
    for (int k = 0, row = 0; row < 4; ++row)
      if (row != i) r[k++] = row;
    const double m0 = b[r[1]] * c[r[2]] - b[r[2]] * c[r[1]], m1 = b[r[0]] * c[r[2]] - b[r[2]] * c[r[0]],
                 m2 = b[r[0]] * c[r[1]] - b[r[1]] * c[r[0]];
    const double p0 = std::abs(b[r[1]] * c[r[2]]) + std::abs(b[r[2]] * c[r[1]]),
                 p1 = std::abs(b[r[0]] * c[r[2]]) + std::abs(b[r[2]] * c[r[0]]),
                 p2 = std::abs(b[r[0]] * c[r[1]]) + std::abs(b[r[1]] * c[r[0]]);
    const double det = a[r[0]] * m0 - a[r[1]] * m1 + a[r[2]] * m2;
    X[i] = i % 2 ? -det : det;
    mag[i] = std::abs(a[r[0]]) * p0 + std::abs(a[r[1]]) * p1 + std::abs(a[r[2]]) * p2;
  }
}
}  // namespace

ShadowIndex::ShadowIndex(const Chain& skeleton, int direction_index)
    : impl_(new Impl), direction_(direction_index), components_(skeleton.components.size()) {
  Impl& m = *impl_;
  m.skeleton = skeleton;
  m.D = skeleton.dimension;
  m.k2 = skeleton.components.empty() ? 0 : skeleton.components.front().simplex_order - 1;
  m.v = shadow_direction(m.D, direction_index);
  std::vector<double> boxes;
  for (std::size_t k = 0; k < m.skeleton.components.size(); ++k) {
    const Component& c = m.skeleton.components[k];
    if (c.simplex_order - 1 != m.k2) throw InputError("skeleton components mix simplex dimensions");
    for (std::size_t j = 0; j < c.simplex_count(); ++j) {
      for (int l = 0; l < c.simplex_order; ++l)
        m.verts.push_back(c.vertices.data() + static_cast<std::size_t>(c.simplex(j)[l]) * m.D);
      m.component.push_back(static_cast<std::uint32_t>(k));
      m.coefficient.push_back(c.coefficients[j]);
      boxes.resize(boxes.size() + 2 * m.D);
      projected_box(c, j, m.v, true, boxes.data() + boxes.size() - 2 * m.D);
    }
  }
  m.tree = std::make_unique<BoxTree>(m.D, std::move(boxes));
  if (m.D == 3 && m.k2 == 1) {
    m.segments_3d.resize(m.component.size() * 9);
    for (std::size_t j = 0; j < m.component.size(); ++j) {
      const double *b0 = m.verts[2 * j], *b1 = m.verts[2 * j + 1], *v = m.v.data();
      double* F = &m.segments_3d[9 * j];
      for (int d = 0; d < 3; ++d) F[d] = b1[d] - b0[d];
      cross3(F, v, F + 3, F + 6);  // n = F x v and its bounds
    }
  }
  if (m.D == 4 && m.k2 == 2) {
    m.triangles_4d.resize(m.component.size() * 20);
    for (std::size_t j = 0; j < m.component.size(); ++j) {
      const double *b0 = m.verts[3 * j], *b1 = m.verts[3 * j + 1], *b2 = m.verts[3 * j + 2];
      double* F1 = &m.triangles_4d[20 * j];
      double *F2 = F1 + 4, *G = F1 + 8, *n = F1 + 12, *mag = F1 + 16;
      for (int d = 0; d < 4; ++d) {
        F1[d] = b1[d] - b0[d];
        F2[d] = b2[d] - b0[d];
        G[d] = b1[d] - b2[d];
      }
      cross4(F1, F2, m.v.data(), n, mag);
    }
  }
  if (m.D == 2 && m.k2 == 0) {
    for (std::size_t j = 0; j < m.component.size(); ++j)
      m.by_projection.emplace_back(m.verts[j][0] - m.v[0] * m.verts[j][1], j);
    std::sort(m.by_projection.begin(), m.by_projection.end());
  }
}

ShadowIndex::~ShadowIndex() { delete impl_; }

// D = 2, an edge a0 -> a1 against the skeleton's points: with E = a1 - a0 and P(x) = x_0 - v_0 x_1, the ray from p
// along v meets the edge at lambda = (P(p) - P(a0)) / (P(a1) - P(a0)) and t = -det[E, p - a0] / det[E, v], and
// det[E, v] = P(a1) - P(a0).  Only the points with P(p) in the edge's range (a binary search) can cross.  A point
// more than `pad` inside the range has 0 < lambda < 1 for certain (P is rounded by ~1e-16 of the scale, pad is 1e-9
// of it); its t sign comes from det[E, p - a0] in doubles, decided when it clears the static bound 4e-15 times the
// sum of its terms' moduli (gamma_5: two entry roundings, two products, one difference).  Every other point in the
// range takes the general predicates (`test`), which also report contact and special position.
template <class Test>
void ShadowIndex::edge_crossings_2d(const double* const* a, std::int64_t* counts, Test& test) const {
  const Impl& m = *impl_;
  const double q = m.v[0];
  const double pa = a[0][0] - q * a[0][1], pb = a[1][0] - q * a[1][1];
  const double scale = std::max(
      {std::abs(a[0][0]) + std::abs(q * a[0][1]), std::abs(a[1][0]) + std::abs(q * a[1][1]), m.tree->finite_extent()});
  const double pad = 1e-9 * (scale + 1.0);
  const double lo = std::min(pa, pb), hi = std::max(pa, pb);
  const int s = pb > pa ? 1 : -1;  // sign det[E, v], certain when the range is wider than 2 pad
  const double e0 = a[1][0] - a[0][0], e1 = a[1][1] - a[0][1];
  auto first =
      std::lower_bound(m.by_projection.begin(), m.by_projection.end(), std::make_pair(lo - pad, std::size_t{0}));
  for (auto it = first; it != m.by_projection.end() && it->first <= hi + pad; ++it) {
    const std::size_t j = it->second;
    if (hi - lo > 2 * pad && it->first > lo + pad && it->first < hi - pad) {
      const double* p = m.verts[j];
      const double x0 = p[0] - a[0][0], x1 = p[1] - a[0][1];
      const double det = e0 * x1 - e1 * x0;
      const double bound = 4e-15 * (std::abs(e0 * x1) + std::abs(e1 * x0));
      if (det > bound || det < -bound) {
        // t > 0: a crossing, of the sign of det M = det[E, -v] (N = 2), that is -s.
        if ((det > 0 ? 1 : -1) == -s) counts[m.component[j]] -= s * m.coefficient[j];
        continue;
      }
    }
    test(j);
  }
}

namespace {
// The images of edge a's ends in the boxes' coordinates (the projection along v, then the height) into pa and pb
// (D each), and the pad for the slab test: 1e-9 of the scale, far above the rounding of the images (about 1e-16 of
// it).
template <class Impl>
double edge_images(const Impl& m, const double* const* a, double* pa, double* pb) {
  double slack[16];
  const double scale = std::max({m.tree->finite_extent(), box_image(a[0], m.D, m.v.data(), pa, slack),
                                 box_image(a[1], m.D, m.v.data(), pb, slack)});
  return 1e-9 * (scale + 1.0);
}

// The sign of a 3 x 3 determinant computed as x . c in doubles, c a cross product, given the sum `size` of the
// moduli of its six terms: +1 or -1 when certain, 0 when the doubles cannot tell.  About eight roundings of that
// size at most separate the value from the exact determinant of the exact differences (the entries' differences,
// the cross product's products and difference, the dot product), so 1e-14 size bounds the error with a wide margin;
// underflow, overflow and NaN are left undecided.
inline int certain_sign(double value, double size) {
  if (!(size > 1e-200 && size < 1e200)) return 0;
  const double bound = 1e-14 * size;
  return value > bound ? 1 : value < -bound ? -1 : 0;
}

// shadow_crossing for an edge a0 -> a1 against skeleton segment j in R^3, in doubles where the static bounds decide:
// the six Cramer signs of shadow_crossing's system written as triple products with the segment's n = F x v (kept),
// w = E x v and u = E x F (E = a1 - a0, F = b1 - b0, r = b0 - a0): det M = E.n, lambda ~ r.n, 1 - lambda ~
// (b0 - a1).n, mu ~ r.w, 1 - mu ~ (b1 - a0).w, t ~ -r.u.  Any certainly negative coordinate means None (as in
// shadow_crossing, whatever the others are); all certainly positive means a crossing of the sign of det M; anything
// else (a sign the doubles cannot certify, det M near 0) returns std::nullopt and the caller takes shadow_crossing.
template <class Impl>
std::optional<CrossingKind> segment_crossing_3d(const Impl& m, const double* const* a, std::size_t j) {
  const double* F = &m.segments_3d[9 * j];
  const double *n = F + 3, *nmag = F + 6, *b0 = m.verts[2 * j], *b1 = m.verts[2 * j + 1], *v = m.v.data();
  const double *a0 = a[0], *a1 = a[1];
  double E[3], r[3];
  for (int d = 0; d < 3; ++d) {
    E[d] = a1[d] - a0[d];
    r[d] = b0[d] - a0[d];
  }
  auto dot_sign = [](const double* x, const double* c, const double* cmag) {
    return certain_sign(x[0] * c[0] + x[1] * c[1] + x[2] * c[2],
                        std::abs(x[0]) * cmag[0] + std::abs(x[1]) * cmag[1] + std::abs(x[2]) * cmag[2]);
  };
  const int s0 = dot_sign(E, n, nmag);
  if (s0 == 0) return std::nullopt;
  bool undecided = false;
  // One coordinate's sign: true when it is certainly negative (None).
  auto negative = [&](int sign) {
    if (sign == 0) undecided = true;
    return sign < 0;
  };
  if (negative(s0 * dot_sign(r, n, nmag))) return CrossingKind::None;  // lambda
  {
    const double q[3] = {b0[0] - a1[0], b0[1] - a1[1], b0[2] - a1[2]};
    if (negative(-s0 * dot_sign(q, n, nmag))) return CrossingKind::None;  // 1 - lambda
  }
  double w[3], wmag[3], u[3], umag[3];
  cross3(E, v, w, wmag);
  if (negative(s0 * dot_sign(r, w, wmag))) return CrossingKind::None;  // mu
  {
    const double p[3] = {b1[0] - a0[0], b1[1] - a0[1], b1[2] - a0[2]};
    if (negative(-s0 * dot_sign(p, w, wmag))) return CrossingKind::None;  // 1 - mu
  }
  cross3(E, F, u, umag);
  if (negative(-s0 * dot_sign(r, u, umag))) return CrossingKind::None;  // t
  if (undecided) return std::nullopt;
  return s0 > 0 ? CrossingKind::Positive : CrossingKind::Negative;  // N = 2: the sign of det M
}

// The same for an edge a0 -> a1 against skeleton triangle j in R^4 (the time grids' skeleta), with the 4-D cross
// products X (cross4): det M = -E.n (n = X(F1, F2, v), kept), lambda ~ -r.n, 1 - lambda ~ (b0 - a1).n,
// mu_1 ~ -r.X(E, F2, v), mu_2 ~ r.X(E, F1, v), mu_0 ~ (b1 - a0).X(E, b1 - b2, v), t ~ -r.X(E, F1, F2), each times
// sign det M (the 1 - lambda and mu_0 ones of their rebased systems, -det M); about fourteen roundings of each sum's
// size bound its error.
template <class Impl>
std::optional<CrossingKind> triangle_crossing_4d(const Impl& m, const double* const* a, std::size_t j) {
  const double* F1 = &m.triangles_4d[20 * j];
  const double *F2 = F1 + 4, *G = F1 + 8, *n = F1 + 12, *nmag = F1 + 16, *v = m.v.data();
  const double *b0 = m.verts[3 * j], *b1 = m.verts[3 * j + 1], *a0 = a[0], *a1 = a[1];
  double E[4], r[4];
  for (int d = 0; d < 4; ++d) {
    E[d] = a1[d] - a0[d];
    r[d] = b0[d] - a0[d];
  }
  auto dot_sign = [](const double* x, const double* c, const double* cmag) {
    double value = 0, size = 0;
    for (int d = 0; d < 4; ++d) {
      value += x[d] * c[d];
      size += std::abs(x[d]) * cmag[d];
    }
    return certain_sign(value, size);
  };
  const int s0 = -dot_sign(E, n, nmag);
  if (s0 == 0) return std::nullopt;
  bool undecided = false;
  auto negative = [&](int sign) {  // true when the coordinate is certainly negative (None)
    if (sign == 0) undecided = true;
    return sign < 0;
  };
  if (negative(-s0 * dot_sign(r, n, nmag))) return CrossingKind::None;  // lambda
  {
    const double q[4] = {b0[0] - a1[0], b0[1] - a1[1], b0[2] - a1[2], b0[3] - a1[3]};
    if (negative(s0 * dot_sign(q, n, nmag))) return CrossingKind::None;  // 1 - lambda
  }
  double X[4], Xmag[4];
  cross4(E, F2, v, X, Xmag);
  if (negative(-s0 * dot_sign(r, X, Xmag))) return CrossingKind::None;  // mu_1
  cross4(E, F1, v, X, Xmag);
  if (negative(s0 * dot_sign(r, X, Xmag))) return CrossingKind::None;  // mu_2
  cross4(E, G, v, X, Xmag);
  {
    const double p[4] = {b1[0] - a0[0], b1[1] - a0[1], b1[2] - a0[2], b1[3] - a0[3]};
    if (negative(-s0 * dot_sign(p, X, Xmag))) return CrossingKind::None;  // mu_0
  }
  cross4(E, F1, F2, X, Xmag);
  if (negative(-s0 * dot_sign(r, X, Xmag))) return CrossingKind::None;  // t
  if (undecided) return std::nullopt;
  return s0 > 0 ? CrossingKind::Positive : CrossingKind::Negative;  // N = 2: the sign of det M
}

// The crossing of the k1-simplex a with skeleton simplex j's shadow, added into counts (ShadowIndex::crossings): the
// doubles' predicate first where there is one (R^3 segments, R^4 triangles), the general one where it cannot tell.
template <class Impl>
void add_crossing(const Impl& m, int direction, const double* const* a, int k1, std::size_t j, std::int64_t* counts) {
  const int D = m.D;
  const double* const* b = m.verts.data() + j * (m.k2 + 1);
  std::optional<CrossingKind> fast;
  if (k1 == 1 && !m.segments_3d.empty()) fast = segment_crossing_3d(m, a, j);
  if (k1 == 1 && !m.triangles_4d.empty()) fast = triangle_crossing_4d(m, a, j);
  switch (fast ? *fast : shadow_crossing(a, k1, b, m.k2, D, m.v.data())) {
    case CrossingKind::None: break;
    case CrossingKind::Positive: counts[m.component[j]] += m.coefficient[j]; break;
    case CrossingKind::Negative: counts[m.component[j]] -= m.coefficient[j]; break;
    case CrossingKind::Meets: throw DegenerateGeometry("the edge meets the skeleton");
    case CrossingKind::Degenerate: {
      std::string msg = "shadow direction " + std::to_string(direction) + " not generic for the edge (";
      for (int l = 0; l <= k1; ++l)
        for (int d = 0; d < D; ++d) msg += std::to_string(a[l][d]) + (d + 1 < D ? "," : l < k1 ? ")-(" : ")");
      msg += " and skeleton simplex " + std::to_string(j);
      throw DegenerateDirection(msg);
    }
  }
}
}  // namespace

void ShadowIndex::crossings(const double* const* a, int k1, std::int64_t* counts) const {
  const Impl& m = *impl_;
  const int D = m.D;
  if (k1 + m.k2 != D - 1) throw InputError("simplex dimensions do not add up to D - 1");
  auto test = [&](std::size_t j) { add_crossing(m, direction_, a, k1, j, counts); };
  if (k1 == 1 && D == 2 && m.k2 == 0) return edge_crossings_2d(a, counts, test);
  double box[32];
  shadow_box(a, k1 + 1, D, m.v.data(), false, box);
  double length = 0;
  for (int d = 0; d < D; ++d) length = std::max(length, box[2 * d + 1] - box[2 * d]);
  if (k1 == 1 && length > m.tree->finite_extent() / 64) {
    // A long edge: in the boxes' coordinates (the projection along v, then the height) it is the segment between
    // its ends' images, and it can meet a shadow only where that segment meets the shadow's box — the slab test
    // drops the boxes it passes by, most of those its own box overlaps.  (A short edge's own box is tight already.)
    double pa[16], pb[16];
    const double pad = edge_images(m, a, pa, pb);
    m.tree->query_segment(pa, pb, pad, test);
    return;
  }
  m.tree->query_fast(box, test);
}

void ShadowIndex::candidates(const double* const* points, int count, std::vector<std::uint32_t>& out) const {
  const Impl& m = *impl_;
  if (count <= 0) return;
  double box[32];
  shadow_box(points, count, m.D, m.v.data(), false, box);
  m.tree->query_fast(box, [&](std::size_t j) { out.push_back(static_cast<std::uint32_t>(j)); });
}

void ShadowIndex::crossings_among(const double* const* a, int k1, const std::uint32_t* candidates, std::size_t n,
                                  std::int64_t* counts) const {
  const Impl& m = *impl_;
  if (k1 + m.k2 != m.D - 1) throw InputError("simplex dimensions do not add up to D - 1");
  // The filters of the edge's own query, candidate by candidate: its box meets the shadow's and, for an edge, the
  // slab test of the long-edge walk (conservative for any length).  Every simplex the index would test for this
  // edge reaches the exact predicate, and the others let through are decided by the predicate as well (no
  // crossing, no contact), so the counts and exceptions are the same.
  double box[32], pa[16], pb[16], pad = 0;
  shadow_box(a, k1 + 1, m.D, m.v.data(), false, box);
  const bool slab = k1 == 1;
  if (slab) pad = edge_images(m, a, pa, pb);
  for (std::size_t i = 0; i < n; ++i) {
    if (candidates[i] >= m.component.size())
      throw InputError("crossings_among: candidate " + std::to_string(candidates[i]) + " is not a skeleton simplex");
    const double* x = m.tree->box(candidates[i]);
    if (m.tree->overlap(x, box) && (!slab || m.tree->segment_meets(x, pa, pb, pad)))
      add_crossing(m, direction_, a, k1, candidates[i], counts);
  }
}

void ShadowIndex::fan_crossings(const double* centre, const double* const* targets, int count,
                                std::int64_t* counts) const {
  const Impl& m = *impl_;
  const int D = m.D;
  if (1 + m.k2 != D - 1) throw InputError("simplex dimensions do not add up to D - 1");
  if (count <= 0) return;
  thread_local std::vector<const double*> points;
  thread_local std::vector<std::uint32_t> found;
  points.assign(1, centre);
  points.insert(points.end(), targets, targets + count);
  found.clear();
  // Each point's image in the boxes' coordinates (the projection along v, then the height), its rounding slack and
  // its scale, once for the fan: a segment's box and slab test are then those of shadow_box and edge_images for its
  // two ends (box_image: the same doubles).
  thread_local std::vector<double> images;  // per point: D images, D slacks, the scale
  const std::size_t stride = 2 * static_cast<std::size_t>(D) + 1;
  images.resize(stride * points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    double* img = &images[p * stride];
    img[2 * D] = box_image(points[p], D, m.v.data(), img, img + D);
  }
  // One index query for the fan's box (the union of its points' boxes, as shadow_box would make it).
  double box[32];
  for (int d = 0; d < D; ++d) {
    box[2 * d] = INFINITY;
    box[2 * d + 1] = -INFINITY;
    for (std::size_t p = 0; p < points.size(); ++p) {
      const double* img = &images[p * stride];
      box[2 * d] = std::min(box[2 * d], img[d] - img[D + d]);
      box[2 * d + 1] = std::max(box[2 * d + 1], img[d] + img[D + d]);
    }
  }
  m.tree->query_fast(box, [&](std::size_t j) { found.push_back(static_cast<std::uint32_t>(j)); });
  if (found.empty()) return;  // the usual case away from the skeleton's shadow: nothing to test
  // Segment by segment, candidate by candidate in the index's order, so that the first special pair (and the
  // exception) is the one crossings() would meet first; each pair takes the filters of the segment's own query (its
  // box meets the shadow's, the slab test) and then the predicate, as in crossings_among.
  const double* c = images.data();
  for (int i = 0; i < count; ++i) {
    const double* e[2] = {centre, targets[i]};
    std::int64_t* out = counts + static_cast<std::size_t>(i) * components_;
    const double* t = &images[(static_cast<std::size_t>(i) + 1) * stride];
    for (int d = 0; d < D; ++d) {
      box[2 * d] = std::min(c[d] - c[D + d], t[d] - t[D + d]);
      box[2 * d + 1] = std::max(c[d] + c[D + d], t[d] + t[D + d]);
    }
    const double pad = 1e-9 * (std::max({m.tree->finite_extent(), c[2 * D], t[2 * D]}) + 1.0);
    for (const std::uint32_t j : found) {
      const double* x = m.tree->box(j);
      if (m.tree->overlap(x, box) && m.tree->segment_meets(x, c, t, pad)) add_crossing(m, direction_, e, 1, j, out);
    }
  }
}

ExactResult exact_phi(const Component& w, const Component& s, const ExactOptions& opt) {
  if (!is_closed(w))
    throw InputError("component '" + w.name + "' is open: the crossing count is phi only for closed W");
  std::string last;
  for (int dir = 0; dir < opt.max_directions; ++dir) {
    try {
      ExactResult r;
      const auto per = shadow_crossings(w, s, dir, &r);
      for (std::size_t i = 0; i < per.size(); ++i) r.value += w.coefficients[i] * per[i];
      return r;
    } catch (const DegenerateDirection& e) {
      last = e.what();
    }
  }
  throw DegenerateGeometry("W meets S (no generic shadow direction among " + std::to_string(opt.max_directions) +
                           " tried; the cycle touches the skeleton): " + last);
}

void check_contact(const Component& w, const Component& s, const ExactOptions& opt) {
  std::string last;
  for (int dir = 0; dir < opt.max_directions; ++dir) {
    try {
      shadow_crossings(w, s, dir);
      return;
    } catch (const DegenerateDirection& e) {
      last = e.what();
    }
  }
  throw DegenerateGeometry("W meets S (no generic shadow direction among " + std::to_string(opt.max_directions) +
                           " tried; the chain touches the skeleton): " + last);
}

}  // namespace hsig::kernel
