#include "hsig/kernel/quadrature.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <queue>
#include <string>

#include "hsig/kernel/detail/avx2_clones.hpp"

namespace hsig::kernel {

// ---------------------------------------------------------------- rules
namespace {

double factorial(int n) {
  double f = 1;
  for (int i = 2; i <= n; ++i) f *= i;
  return f;
}

void compositions(int total, int parts, std::vector<int>& cur, std::vector<std::vector<int>>& out) {
  if (parts == 1) {
    cur.push_back(total);
    out.push_back(cur);
    cur.pop_back();
    return;
  }
  for (int first = total; first >= 0; --first) {
    cur.push_back(first);
    compositions(total - first, parts - 1, cur, out);
    cur.pop_back();
  }
}

SimplexRule gauss_legendre_segment(int points) {
  // Nodes/weights on [-1, 1] for 1..4 points.
  static const std::vector<std::vector<std::pair<double, double>>> table = {
      {{0.0, 2.0}},
      {{-0.57735026918962576451, 1.0}, {0.57735026918962576451, 1.0}},
      {{-0.77459666924148337704, 5.0 / 9}, {0.0, 8.0 / 9}, {0.77459666924148337704, 5.0 / 9}},
      {{-0.86113631159405257522, 0.34785484513745385737},
       {-0.33998104358485626480, 0.65214515486254614263},
       {0.33998104358485626480, 0.65214515486254614263},
       {0.86113631159405257522, 0.34785484513745385737}}};
  SimplexRule r;
  r.dim = 1;
  r.degree = 2 * points - 1;
  for (const auto& [x, w] : table[points - 1]) {
    const double t = 0.5 * (x + 1.0);
    r.barycentric.push_back(1.0 - t);
    r.barycentric.push_back(t);
    r.weights.push_back(0.5 * w);
  }
  return r;
}

SimplexRule radon_triangle() {
  SimplexRule r;
  r.dim = 2;
  r.degree = 5;
  const double s15 = std::sqrt(15.0);
  auto orbit = [&](double a, double b, double w) {
    const double pts[3][3] = {{a, a, b}, {a, b, a}, {b, a, a}};
    for (const auto& p : pts) {
      r.barycentric.insert(r.barycentric.end(), p, p + 3);
      r.weights.push_back(0.5 * w);
    }
  };
  r.barycentric.insert(r.barycentric.end(), {1.0 / 3, 1.0 / 3, 1.0 / 3});
  r.weights.push_back(0.5 * 9.0 / 40.0);
  orbit((6.0 - s15) / 21.0, (9.0 + 2.0 * s15) / 21.0, (155.0 - s15) / 1200.0);
  orbit((6.0 + s15) / 21.0, (9.0 - 2.0 * s15) / 21.0, (155.0 + s15) / 1200.0);
  return r;
}

}  // namespace

SimplexRule grundmann_moeller_rule(int n, int s) {
  SimplexRule r;
  r.dim = n;
  r.degree = 2 * s + 1;
  if (n == 0) {  // a point: exact for every degree
    r.barycentric = {1.0};
    r.weights = {1.0};
    return r;
  }
  const int d = 2 * s + 1;
  for (int i = 0; i <= s; ++i) {
    const double w = ((i % 2) ? -1.0 : 1.0) * std::pow(2.0, -2.0 * s) * std::pow(d + n - 2 * i, d) /
                     (factorial(i) * factorial(d + n - i));
    std::vector<std::vector<int>> betas;
    std::vector<int> cur;
    compositions(s - i, n + 1, cur, betas);
    for (const auto& beta : betas) {
      for (int j = 0; j <= n; ++j) r.barycentric.push_back((2.0 * beta[j] + 1.0) / (d + n - 2 * i));
      r.weights.push_back(w);
    }
  }
  return r;
}

const SimplexRule& simplex_rule(int dim, int level) {
  static std::mutex mutex;
  static std::map<std::pair<int, int>, SimplexRule> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto key = std::make_pair(dim, level);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  SimplexRule r;
  if (dim == 0)
    r = grundmann_moeller_rule(0, level);
  else if (dim == 1)
    r = gauss_legendre_segment(level + 1);
  else if (dim == 2 && level == 2)
    r = radon_triangle();
  else
    r = grundmann_moeller_rule(dim, level);
  return cache.emplace(key, std::move(r)).first->second;
}

// ---------------------------------------------------------------- integration
namespace {

constexpr int kMaxLevel = 3;

// One simplex pair (or a piece of one after bisection): vertices stored row-major, point after point.
struct Element {
  std::size_t offset = 0;  // into the vertex pool: (k1 + 1 + k2 + 1) * D doubles
  double C = 0.0;          // det[a0 - b0, E, F] of this piece
  double value = 0.0;
  double error = 0.0;         // estimate for the returned (higher) rule
  double conservative = 0.0;  // |Q_hi - Q_lo|, the lower rule's error
  double rho = 0.0;           // opening ratio
  int level = 0;              // lower rule level used (the higher is level + 1)
};

// sum_i sum_j w1_i w2_j |x_i - y_j|^{-D}: x points row-major, y points coordinate-major so the loop over j
// vectorizes (an AVX2 clone is picked at run time where the processor has it).
template <int D>
HSIG_AVX2_CLONES double pair_kernel(const double* __restrict xs, std::size_t n1, const double* __restrict w1,
                                    const double* __restrict ys, std::size_t n2, const double* __restrict w2) {
  double total = 0;
  for (std::size_t i = 0; i < n1; ++i) {
    const double* x = xs + i * D;
    double row = 0;
#pragma omp simd reduction(+ : row)
    for (std::size_t j = 0; j < n2; ++j) {
      double d2 = 0;
      for (int r = 0; r < D; ++r) {
        const double d = x[r] - ys[r * n2 + j];
        d2 += d * d;
      }
      const double ir = 1.0 / d2;
      double inv = (D % 2 == 0) ? ir : std::sqrt(ir);
      for (int h = (D % 2 == 0) ? 1 : 0; h < D / 2; ++h) inv *= ir;
      row += w2[j] * inv;
    }
    total += w1[i] * row;
  }
  return total;
}

double pair_kernel_dynamic(int D, const double* xs, std::size_t n1, const double* w1, const double* ys, std::size_t n2,
                           const double* w2) {
  double total = 0;
  for (std::size_t i = 0; i < n1; ++i) {
    double row = 0;
    for (std::size_t j = 0; j < n2; ++j) {
      double d2 = 0;
      for (int r = 0; r < D; ++r) {
        const double d = xs[i * D + r] - ys[r * n2 + j];
        d2 += d * d;
      }
      row += w2[j] * std::pow(d2, -0.5 * D);
    }
    total += w1[i] * row;
  }
  return total;
}

class Integrator {
 public:
  Integrator(int D, int k1, int k2, const QuadratureOptions& opt)
      : D_(D), k1_(k1), k2_(k2), opt_(opt), inv_area_(1.0 / unit_sphere_area(D)) {
    for (int l = 0; l <= kMaxLevel; ++l) {
      rules1_[l] = &simplex_rule(k1, l);
      rules2_[l] = &simplex_rule(k2, l);
    }
    const std::size_t maxpts = std::max(rules1_[kMaxLevel]->size(), rules2_[kMaxLevel]->size());
    xs_.resize(maxpts * D);
    ys_.resize(maxpts * D);
    dist2_.resize(maxpts);
  }

  std::size_t stride() const { return static_cast<std::size_t>(k1_ + 1 + k2_ + 1) * D_; }

  // Integrates one pair given by pointers to its vertex coordinates (each vertex D contiguous doubles).
  // The coefficient product multiplies C, so it scales both the value and the error estimate of the pair.
  void add_pair(const double* const* sigma, const double* const* tau, double coefficient = 1.0) {
    // Far pairs are integrated from a scratch copy and never stored; only pieces that may be refined enter the pool.
    scratch_.resize(stride());
    double* p = scratch_.data();
    for (int i = 0; i <= k1_; ++i) std::copy(sigma[i], sigma[i] + D_, p + i * D_);
    for (int j = 0; j <= k2_; ++j) std::copy(tau[j], tau[j] + D_, p + (k1_ + 1 + j) * D_);
    Element e;
    e.C = coefficient * join_determinant(p);
    ++npairs_;
    process(e, p, false);
  }

  // Per-simplex data shared by all pairs a simplex takes part in: centroid, radius, rule points of every level.
  struct SimplexData {
    double centroid[16];
    double radius = 0;
    std::vector<double> points[kMaxLevel + 1];
  };

  SimplexData prepare(const double* const* v, bool of_w) const {
    const int k = of_w ? k1_ : k2_;
    SimplexData d;
    std::vector<double> pts((k + 1) * D_);
    for (int i = 0; i <= k; ++i) std::copy(v[i], v[i] + D_, pts.data() + i * D_);
    for (int r = 0; r < D_ && r < 16; ++r) {
      d.centroid[r] = 0;
      for (int i = 0; i <= k; ++i) d.centroid[r] += pts[i * D_ + r] / (k + 1);
    }
    for (int i = 0; i <= k; ++i) {
      double s = 0;
      for (int r = 0; r < D_; ++r) s += (pts[i * D_ + r] - d.centroid[r]) * (pts[i * D_ + r] - d.centroid[r]);
      d.radius = std::max(d.radius, std::sqrt(s));
    }
    for (int l = 0; l <= kMaxLevel; ++l) {
      const SimplexRule& rule = of_w ? *rules1_[l] : *rules2_[l];
      d.points[l].resize(rule.size() * D_);
      rule_points(pts.data(), k, rule, of_w, d.points[l].data());
    }
    return d;
  }

  // Same as add_pair, but far pairs reuse the simplices' precomputed rule points (D <= 16).
  void add_prepared_pair(const SimplexData& a, const SimplexData& b, const double* const* sigma,
                         const double* const* tau, double coefficient, std::uint64_t id) {
    double dist2 = 0;
    for (int r = 0; r < D_; ++r) dist2 += (a.centroid[r] - b.centroid[r]) * (a.centroid[r] - b.centroid[r]);
    const double rho = dist2 > 0 ? (a.radius + b.radius) / std::sqrt(dist2) : INFINITY;
    if (!(rho <= opt_.opening_ratio)) {
      add_pair(sigma, tau, coefficient);
      return;
    }
    scratch_.resize(stride());
    double* p = scratch_.data();
    for (int i = 0; i <= k1_; ++i) std::copy(sigma[i], sigma[i] + D_, p + i * D_);
    for (int j = 0; j <= k2_; ++j) std::copy(tau[j], tau[j] + D_, p + (k1_ + 1 + j) * D_);
    ++npairs_;
    ++elements_;
    Element e;
    e.C = coefficient * join_determinant(p);
    e.rho = rho;
    e.level = rho < 0.12 ? 0 : rho < 0.35 ? 1 : 2;
    const SimplexRule& r1lo = *rules1_[e.level];
    const SimplexRule& r2lo = *rules2_[e.level];
    const SimplexRule& r1hi = *rules1_[e.level + 1];
    const SimplexRule& r2hi = *rules2_[e.level + 1];
    const double qlo = kernel_sum(a.points[e.level].data(), b.points[e.level].data(), r1lo, r2lo);
    const double qhi = kernel_sum(a.points[e.level + 1].data(), b.points[e.level + 1].data(), r1hi, r2hi);
    record(e, qlo, qhi);
    // Refinement candidates are only noted here (no geometry copy, no heap): most runs meet the tolerance
    // without touching them, and the heap of a million pairs costs more than their integration.
    if (worth_refining(e.error)) deferred_.push_back({e, id});
  }

  // Rebuilds the vertices of a deferred pair from its id (given by the caller of add_prepared_pair).
  void set_rebuild(std::function<void(std::uint64_t, double*)> f) { rebuild_ = std::move(f); }

  // Refines globally until the summed estimate meets the tolerance.
  QuadratureResult finish() {
    const double tol = opt_.tolerance;
    if (error_ > tol && !deferred_.empty())
      std::sort(deferred_.begin(), deferred_.end(),
                [](const Deferred& a, const Deferred& b) { return a.e.error > b.e.error; });
    std::size_t next = 0;
    while (error_ > tol && (!heap_.empty() || next < deferred_.size())) {
      Element e;
      if (next < deferred_.size() && (heap_.empty() || deferred_[next].e.error >= heap_.top().error)) {
        e = deferred_[next].e;
        scratch_.resize(stride());
        rebuild_(deferred_[next].id, scratch_.data());
        e.offset = store(scratch_.data());
        ++next;
      } else {
        e = heap_.top();
        heap_.pop();
      }
      value_ -= e.value;
      error_ -= e.error;
      conservative_ -= e.conservative;
      refine(e);
    }
    QuadratureResult r;
    r.value = value_;
    r.error_estimate = std::max(0.0, error_);
    r.conservative_estimate = std::max(0.0, conservative_);
    r.evaluations = evaluations_;
    r.elements = elements_;
    if (error_ > tol) budget_exceeded();
    return r;
  }

  void set_pair_count_hint(std::size_t n) { pair_hint_ = std::max<std::size_t>(1, n); }

 private:
  // Pieces whose estimate is tiny are final; their estimates together stay below a quarter of the tolerance, so
  // the refinement loop can always reach the tolerance from the pieces it keeps.
  bool worth_refining(double err) {
    if (err > opt_.tolerance / (16.0 * pair_hint_) || unrefined_ + err > 0.25 * opt_.tolerance) return true;
    unrefined_ += err;
    return false;
  }

  [[noreturn]] void budget_exceeded() const {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "quadrature used its budget of %zu simplex-pair pieces before the error estimate (%.3g) met the "
                  "tolerance %.3g: W meets S or passes too close to it for this tolerance, or the tolerance is too "
                  "strict for this many pairs (raise the tolerance or the piece budget)",
                  opt_.max_elements, error_, opt_.tolerance);
    throw DegenerateGeometry(buf);
  }

  struct Deferred {
    Element e;
    std::uint64_t id;
  };
  struct ByError {
    bool operator()(const Element& a, const Element& b) const { return a.error < b.error; }
  };

  double join_determinant(const double* p) const {
    switch (D_) {
      case 2: return join_det<2>(p);
      case 3: return join_det<3>(p);
      case 4: return join_det<4>(p);
      case 5: return join_det<5>(p);
      case 6: return join_det<6>(p);
      default: break;
    }
    if (D_ <= 16) return join_det<0>(p);
    const double* a0 = p;
    const double* b0 = p + (k1_ + 1) * D_;
    Eigen::MatrixXd M(D_, D_);
    for (int r = 0; r < D_; ++r) M(r, 0) = a0[r] - b0[r];
    for (int i = 1; i <= k1_; ++i)
      for (int r = 0; r < D_; ++r) M(r, i) = p[i * D_ + r] - a0[r];
    for (int j = 1; j <= k2_; ++j)
      for (int r = 0; r < D_; ++r) M(r, k1_ + j) = b0[j * D_ + r] - b0[r];
    return M.determinant();
  }

  // det[a0 - b0, E, F] by Gaussian elimination with partial pivoting on the stack.
  template <int DT>
  double join_det(const double* p) const {
    const int D = DT ? DT : D_;
    const double* a0 = p;
    const double* b0 = p + (k1_ + 1) * D;
    double m[16][16];
    for (int r = 0; r < D; ++r) m[r][0] = a0[r] - b0[r];
    for (int i = 1; i <= k1_; ++i)
      for (int r = 0; r < D; ++r) m[r][i] = p[i * D + r] - a0[r];
    for (int j = 1; j <= k2_; ++j)
      for (int r = 0; r < D; ++r) m[r][k1_ + j] = b0[j * D + r] - b0[r];
    double det = 1.0;
    for (int k = 0; k < D; ++k) {
      int piv = k;
      for (int r = k + 1; r < D; ++r)
        if (std::abs(m[r][k]) > std::abs(m[piv][k])) piv = r;
      if (m[piv][k] == 0.0) return 0.0;
      if (piv != k) {
        for (int q = 0; q < D; ++q) std::swap(m[k][q], m[piv][q]);
        det = -det;
      }
      det *= m[k][k];
      const double inv = 1.0 / m[k][k];
      for (int r = k + 1; r < D; ++r) {
        const double f = m[r][k] * inv;
        for (int q = k + 1; q < D; ++q) m[r][q] -= f * m[k][q];
      }
    }
    return det;
  }

  // Centroid distance and radii decide the rule level, or that the piece must be split before any rule is trusted.
  double opening_ratio(const double* p) const {
    double ca[16] = {0}, cb[16] = {0};
    double* c1 = D_ <= 16 ? ca : nullptr;
    double* c2 = D_ <= 16 ? cb : nullptr;
    std::vector<double> h1, h2;
    if (!c1) {
      h1.assign(D_, 0.0);
      h2.assign(D_, 0.0);
      c1 = h1.data();
      c2 = h2.data();
    }
    for (int i = 0; i <= k1_; ++i)
      for (int r = 0; r < D_; ++r) c1[r] += p[i * D_ + r] / (k1_ + 1);
    const double* q = p + (k1_ + 1) * D_;
    for (int j = 0; j <= k2_; ++j)
      for (int r = 0; r < D_; ++r) c2[r] += q[j * D_ + r] / (k2_ + 1);
    auto radius = [&](const double* pts, int k, const double* c) {
      double m = 0;
      for (int i = 0; i <= k; ++i) {
        double d2 = 0;
        for (int r = 0; r < D_; ++r) d2 += (pts[i * D_ + r] - c[r]) * (pts[i * D_ + r] - c[r]);
        m = std::max(m, d2);
      }
      return std::sqrt(m);
    };
    double dist2 = 0;
    for (int r = 0; r < D_; ++r) dist2 += (c1[r] - c2[r]) * (c1[r] - c2[r]);
    const double rad = radius(p, k1_, c1) + radius(q, k2_, c2);
    if (dist2 == 0.0) return INFINITY;
    return rad / std::sqrt(dist2);
  }

  // Quadrature points of simplex `pts` (k + 1 vertices, row-major) under `rule`; row-major when `by_point`,
  // coordinate-major otherwise (the inner loop of the kernel runs over the coordinate-major side).
  void rule_points(const double* pts, int k, const SimplexRule& rule, bool by_point, double* out) const {
    const std::size_t n = rule.size();
    for (std::size_t i = 0; i < n; ++i)
      for (int r = 0; r < D_; ++r) {
        double v = 0;
        for (int l = 0; l <= k; ++l) v += rule.barycentric[i * (k + 1) + l] * pts[l * D_ + r];
        (by_point ? out[i * D_ + r] : out[r * n + i]) = v;
      }
  }

  double rule_sum(const double* p, int level) {
    const SimplexRule& r1 = *rules1_[level];
    const SimplexRule& r2 = *rules2_[level];
    rule_points(p, k1_, r1, true, xs_.data());
    rule_points(p + (k1_ + 1) * D_, k2_, r2, false, ys_.data());
    return kernel_sum(xs_.data(), ys_.data(), r1, r2);
  }

  double kernel_sum(const double* xs, const double* ys, const SimplexRule& r1, const SimplexRule& r2) {
    evaluations_ += r1.size() * r2.size();
    switch (D_) {
      case 2: return sum_kernel<2>(xs, ys, r1, r2);
      case 3: return sum_kernel<3>(xs, ys, r1, r2);
      case 4: return sum_kernel<4>(xs, ys, r1, r2);
      case 5: return sum_kernel<5>(xs, ys, r1, r2);
      case 6: return sum_kernel<6>(xs, ys, r1, r2);
      default: return sum_kernel<0>(xs, ys, r1, r2);
    }
  }

  template <int DT>
  double sum_kernel(const double* xs, const double* ys, const SimplexRule& r1, const SimplexRule& r2) const {
    if (DT) return pair_kernel<DT>(xs, r1.size(), r1.weights.data(), ys, r2.size(), r2.weights.data());
    return pair_kernel_dynamic(D_, xs, r1.size(), r1.weights.data(), ys, r2.size(), r2.weights.data());
  }

  // Integrates a piece at the level its opening ratio asks for (never below `e.level`, so refinement never
  // switches to a cruder rule).  `p` points at its vertices; `stored` says whether they are already in the pool.
  void process(Element e, const double* p, bool stored) {
    ++elements_;
    if (elements_ > opt_.max_elements) budget_exceeded();
    const double rho = opening_ratio(p);
    if (!(rho <= opt_.opening_ratio)) {  // too close for any rule to be trusted: split first
      if (!stored) e.offset = store(p);
      split(e);
      return;
    }
    e.rho = rho;
    e.level = std::max(e.level, rho < 0.12 ? 0 : rho < 0.35 ? 1 : 2);
    evaluate(e, p);
    if (worth_refining(e.error)) {
      if (!stored) e.offset = store(p);
      heap_.push(e);
    }
  }

  void evaluate(Element& e, const double* p) { record(e, rule_sum(p, e.level), rule_sum(p, e.level + 1)); }

  void record(Element& e, double qlo, double qhi) {
    const double scale = e.C * inv_area_;
    e.value = scale * qhi;
    // |Q_hi - Q_lo| estimates the error of the lower rule.  Both errors scale like rho^(degree + 1) with the pair's
    // opening ratio, and the degrees differ by 2, so rho^2 |Q_hi - Q_lo| estimates the error of the returned Q_hi.
    e.conservative = std::abs(scale * (qhi - qlo));
    e.error = e.conservative * e.rho * e.rho;
    value_ += e.value;
    error_ += e.error;
    conservative_ += e.conservative;
  }

  std::size_t store(const double* p) {
    const std::size_t off = pool_.size();
    pool_.insert(pool_.end(), p, p + stride());
    return off;
  }

  // Raises the rule degree while that is cheap (p-refinement), then bisects (h-refinement).
  void refine(Element e) {
    if (e.level + 1 < kMaxLevel && e.rho <= 0.35) {
      ++e.level;
      ++elements_;
      evaluate(e, pool_.data() + e.offset);
      if (worth_refining(e.error)) heap_.push(e);
      return;
    }
    split(e);
  }

  // Bisects the longer-radius simplex of the piece along its longest edge; both halves keep the orientation.
  void split(const Element& e) {
    const double* p = pool_.data() + e.offset;
    auto longest = [&](const double* pts, int k, int& ia, int& ib) {
      double best = -1;
      for (int i = 0; i <= k; ++i)
        for (int j = i + 1; j <= k; ++j) {
          double d2 = 0;
          for (int r = 0; r < D_; ++r) d2 += (pts[i * D_ + r] - pts[j * D_ + r]) * (pts[i * D_ + r] - pts[j * D_ + r]);
          if (d2 > best) {
            best = d2;
            ia = i;
            ib = j;
          }
        }
      return best;
    };
    int a1 = 0, b1 = 0, a2 = 0, b2 = 0;
    const double l1 = k1_ > 0 ? longest(p, k1_, a1, b1) : -1;
    const double l2 = k2_ > 0 ? longest(p + (k1_ + 1) * D_, k2_, a2, b2) : -1;
    const bool first = l1 >= l2;
    const int base = first ? 0 : (k1_ + 1);
    const int ia = base + (first ? a1 : a2), ib = base + (first ? b1 : b2);
    for (int child = 0; child < 2; ++child) {
      const std::size_t off = pool_.size();
      pool_.resize(off + stride());
      double* c = pool_.data() + off;
      const double* src = pool_.data() + e.offset;  // re-read: resize may move the pool
      std::copy(src, src + stride(), c);
      const int replaced = child == 0 ? ib : ia;
      for (int r = 0; r < D_; ++r) c[replaced * D_ + r] = 0.5 * (src[ia * D_ + r] + src[ib * D_ + r]);
      Element ce;
      ce.offset = off;
      ce.level = e.level;
      ce.C = 0.5 * e.C;  // C is multilinear and alternating: half the simplex, half the join volume
      pending_.push_back(ce);
    }
    // Children are processed by the outermost split in a loop, not by recursion: close pairs can need very
    // many nested splits before the piece budget stops them.
    if (splitting_) return;
    splitting_ = true;
    while (!pending_.empty()) {
      Element c = pending_.back();
      pending_.pop_back();
      process(c, pool_.data() + c.offset, true);
    }
    splitting_ = false;
  }

  int D_, k1_, k2_;
  QuadratureOptions opt_;
  double inv_area_;
  const SimplexRule* rules1_[kMaxLevel + 1];
  const SimplexRule* rules2_[kMaxLevel + 1];
  std::vector<double> xs_, ys_, dist2_, pool_, scratch_;
  std::vector<Deferred> deferred_;
  std::vector<Element> pending_;  // split children not yet processed
  bool splitting_ = false;
  std::function<void(std::uint64_t, double*)> rebuild_;
  std::priority_queue<Element, std::vector<Element>, ByError> heap_;
  double value_ = 0, error_ = 0, conservative_ = 0, unrefined_ = 0;
  std::size_t evaluations_ = 0, elements_ = 0, npairs_ = 0, pair_hint_ = 1;
};

}  // namespace

QuadratureResult quadrature_phi(const Component& w, const Component& s, const QuadratureOptions& opt) {
  const int D = w.dimension();
  const int k1 = w.simplex_order - 1, k2 = s.simplex_order - 1;
  if (k1 + k2 != D - 1)
    throw InputError("simplex dimensions " + std::to_string(k1) + " and " + std::to_string(k2) +
                     " do not add up to D - 1 = " + std::to_string(D - 1));
  Integrator integ(D, k1, k2, opt);
  integ.set_pair_count_hint(w.simplex_count() * s.simplex_count());
  std::vector<const double*> sp(k1 + 1), tp(k2 + 1);
  auto vertex_ptrs = [&](const Component& c, std::size_t s, std::vector<const double*>& out) {
    for (int l = 0; l < c.simplex_order; ++l)
      out[l] = c.vertices.data() + static_cast<std::size_t>(c.simplex(s)[l]) * D;
  };
  if (D <= 16) {
    integ.set_rebuild([&](std::uint64_t id, double* p) {
      const std::size_t i = id / s.simplex_count(), j = id % s.simplex_count();
      for (int l = 0; l <= k1; ++l) {
        const double* v = w.vertices.data() + static_cast<std::size_t>(w.simplex(i)[l]) * D;
        std::copy(v, v + D, p + l * D);
      }
      for (int l = 0; l <= k2; ++l) {
        const double* v = s.vertices.data() + static_cast<std::size_t>(s.simplex(j)[l]) * D;
        std::copy(v, v + D, p + (k1 + 1 + l) * D);
      }
    });
    std::vector<Integrator::SimplexData> sdata;
    sdata.reserve(s.simplex_count());
    for (std::size_t j = 0; j < s.simplex_count(); ++j) {
      vertex_ptrs(s, j, tp);
      sdata.push_back(integ.prepare(tp.data(), false));
    }
    for (std::size_t i = 0; i < w.simplex_count(); ++i) {
      if (opt.progress && i % 64 == 0) opt.progress(static_cast<double>(i) / w.simplex_count());
      vertex_ptrs(w, i, sp);
      const Integrator::SimplexData wd = integ.prepare(sp.data(), true);
      for (std::size_t j = 0; j < s.simplex_count(); ++j) {
        const std::int64_t c = w.coefficients[i] * s.coefficients[j];
        if (c == 0) continue;
        vertex_ptrs(s, j, tp);
        integ.add_prepared_pair(wd, sdata[j], sp.data(), tp.data(), static_cast<double>(c),
                                static_cast<std::uint64_t>(i) * s.simplex_count() + j);
      }
    }
    return integ.finish();
  }
  for (std::size_t i = 0; i < w.simplex_count(); ++i) {
    vertex_ptrs(w, i, sp);
    for (std::size_t j = 0; j < s.simplex_count(); ++j) {
      const std::int64_t c = w.coefficients[i] * s.coefficients[j];
      if (c == 0) continue;
      vertex_ptrs(s, j, tp);
      integ.add_pair(sp.data(), tp.data(), static_cast<double>(c));
    }
  }
  return integ.finish();
}

QuadratureResult quadrature_pair(const Eigen::MatrixXd& sigma, const Eigen::MatrixXd& tau,
                                 const QuadratureOptions& opt) {
  const int D = static_cast<int>(sigma.rows());
  const int k1 = static_cast<int>(sigma.cols()) - 1, k2 = static_cast<int>(tau.cols()) - 1;
  if (k1 + k2 != D - 1) throw InputError("simplex dimensions do not add up to D - 1");
  Integrator integ(D, k1, k2, opt);
  std::vector<const double*> sp(k1 + 1), tp(k2 + 1);
  for (int l = 0; l <= k1; ++l) sp[l] = sigma.data() + l * D;
  for (int l = 0; l <= k2; ++l) tp[l] = tau.data() + l * D;
  integ.add_pair(sp.data(), tp.data());
  return integ.finish();
}

}  // namespace hsig::kernel
