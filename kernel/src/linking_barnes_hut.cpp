// Barnes–Hut linking matrices: per loop a tree of segment clusters with multipole moments to third order; each loop
// pair is a dual-tree walk in which well-separated cluster pairs interact through the Taylor expansion of the Gauss
// kernel to second order and the third-order term is the error estimate; the rest is the exact closed form.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "hsig/kernel/closed_forms.hpp"
#include "hsig/kernel/detail/loops.hpp"
#include "hsig/kernel/detail/threads.hpp"
#include "hsig/kernel/linking.hpp"

namespace hsig::kernel {
namespace {

// The Gauss integral Lk(A, B) = (1/4 pi) sum over segment pairs of the integral of (dx x dy) . (x - y) / |x - y|^3.
// For clusters about centres c_A, c_B with x = c_A + u, y = c_B + v and r = c_A - c_B, expanding the kernel
// K(r + u - v), K = r / |r|^3 = -grad(1/|r|), in powers of u and v gives the order-n term
//   T_n = -(1/4 pi) sum_{k + l = n} (-1)^l / (k! l!) eps_pqs G^(n+1)_{s T W} A^(k)_{p T} B^(l)_{q W}
// with G^(m) the m-th derivative tensor of 1/|r| and the cluster moments A^(k)_{p t1..tk} = sum of the integral of
// dx_p u_t1 ... u_tk over the cluster's segments (B^(l) likewise).  |T_n| shrinks like ((rho_A + rho_B) / |r|)^n.
constexpr int pow3(int n) { return n == 0 ? 1 : 3 * pow3(n - 1); }
constexpr double kInv4Pi = 0.079577471545947667884441881686257;

// Moments of order 0..3, each flattened p * 3^k + (t1 ... tk) in base 3.
struct Moments {
  std::array<double, 3> m0{};
  std::array<double, 9> m1{};
  std::array<double, 27> m2{};
  std::array<double, 81> m3{};
};

// Adds the moments of the segment a -> b (relative to the centre): with u = m + s d, s in [-1/2, 1/2], dx = d ds,
// the integrals of s^2 are 1/12 and of odd powers 0.
void add_segment_moments(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Moments* M) {
  const Eigen::Vector3d d = b - a, m = 0.5 * (a + b);
  for (int p = 0; p < 3; ++p) {
    M->m0[p] += d[p];
    for (int t = 0; t < 3; ++t) {
      M->m1[p * 3 + t] += d[p] * m[t];
      for (int w = 0; w < 3; ++w) {
        M->m2[(p * 3 + t) * 3 + w] += d[p] * (m[t] * m[w] + d[t] * d[w] / 12.0);
        for (int z = 0; z < 3; ++z)
          M->m3[((p * 3 + t) * 3 + w) * 3 + z] +=
              d[p] * (m[t] * m[w] * m[z] + (m[t] * d[w] * d[z] + d[t] * m[w] * d[z] + d[t] * d[w] * m[z]) / 12.0);
      }
    }
  }
}

// Adds moments taken about a centre c to moments about c - delta: with u' = u + delta, each u_t1 ... u_tk expands
// binomially into the lower moments times components of delta.
void add_shifted_moments(const Moments& M, const Eigen::Vector3d& delta, Moments* out) {
  const double* e = delta.data();
  for (int p = 0; p < 3; ++p) {
    const double a0 = M.m0[p];
    out->m0[p] += a0;
    for (int t = 0; t < 3; ++t) {
      const double a1t = M.m1[p * 3 + t];
      out->m1[p * 3 + t] += a1t + a0 * e[t];
      for (int w = 0; w < 3; ++w) {
        const double a2tw = M.m2[(p * 3 + t) * 3 + w], a1w = M.m1[p * 3 + w];
        out->m2[(p * 3 + t) * 3 + w] += a2tw + a1t * e[w] + a1w * e[t] + a0 * e[t] * e[w];
        for (int z = 0; z < 3; ++z) {
          const double a1z = M.m1[p * 3 + z];
          out->m3[((p * 3 + t) * 3 + w) * 3 + z] += M.m3[((p * 3 + t) * 3 + w) * 3 + z] + a2tw * e[z] +
                                                    M.m2[(p * 3 + t) * 3 + z] * e[w] +
                                                    M.m2[(p * 3 + w) * 3 + z] * e[t] + a1t * e[w] * e[z] +
                                                    a1w * e[t] * e[z] + a1z * e[t] * e[w] + a0 * e[t] * e[w] * e[z];
        }
      }
    }
  }
}

// Index tuples up to order, for symmetric tensors (m indices, each 0..2, a full index being the digits in base 3):
// for each full index the distinct tuple it belongs to, and for each distinct tuple its digits in non-decreasing
// order, a full index with them and how many full indices share them.  G^(4) has 15 distinct entries among 81 and
// G^(3) 10 among 27, and the moments are symmetric in their u indices, so both the tensors and the contractions
// work on distinct tuples.  Built at compile time, so the loops over them unroll.
template <int m>
struct SymmetricIndex {
  int of[pow3(m)] = {};
  int digits[15][m > 0 ? m : 1] = {};
  int rep[15] = {}, mult[15] = {};
  int distinct = 0;
  constexpr SymmetricIndex() {
    for (int e = 0; e < pow3(m); ++e) {
      int d[m > 0 ? m : 1] = {};
      for (int k = 0, x = e; k < m; ++k, x /= 3) d[m - 1 - k] = x % 3;
      for (int i = 1; i < m; ++i)  // insertion sort
        for (int j = i; j > 0 && d[j] < d[j - 1]; --j) {
          const int t = d[j];
          d[j] = d[j - 1];
          d[j - 1] = t;
        }
      int u = 0;
      for (; u < distinct; ++u) {
        bool same = true;
        for (int k = 0; k < m; ++k) same = same && digits[u][k] == d[k];
        if (same) break;
      }
      if (u == distinct) {
        for (int k = 0; k < m; ++k) digits[u][k] = d[k];
        rep[u] = e;
        ++distinct;
      }
      ++mult[u];
      of[e] = u;
    }
  }
};

// The derivative tensors G^(2..4) of 1/|r| at r, full (3^m entries, index i1 ... im in base 3).
struct KernelDerivatives {
  std::array<double, 9> g2;
  std::array<double, 27> g3;
  std::array<double, 81> g4;
  explicit KernelDerivatives(const Eigen::Vector3d& x) {
    static constexpr SymmetricIndex<3> s3{};
    static constexpr SymmetricIndex<4> s4{};
    const double r2 = x.squaredNorm(), r = std::sqrt(r2);
    const double i3 = 1.0 / (r2 * r), i5 = i3 / r2, i7 = i5 / r2, i9 = i7 / r2;
    auto dl = [](int i, int j) { return i == j ? 1.0 : 0.0; };
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) g2[i * 3 + j] = 3 * x[i] * x[j] * i5 - dl(i, j) * i3;
    double u3[15], u4[15];
#pragma GCC unroll 15
    for (int u = 0; u < s3.distinct; ++u) {
      const int i = s3.digits[u][0], j = s3.digits[u][1], k = s3.digits[u][2];
      u3[u] = -15 * x[i] * x[j] * x[k] * i7 + 3 * (dl(i, j) * x[k] + dl(i, k) * x[j] + dl(j, k) * x[i]) * i5;
    }
#pragma GCC unroll 15
    for (int u = 0; u < s4.distinct; ++u) {
      const int i = s4.digits[u][0], j = s4.digits[u][1], k = s4.digits[u][2], l = s4.digits[u][3];
      u4[u] = 105 * x[i] * x[j] * x[k] * x[l] * i9 -
              15 *
                  (dl(i, j) * x[k] * x[l] + dl(i, k) * x[j] * x[l] + dl(i, l) * x[j] * x[k] + dl(j, k) * x[i] * x[l] +
                   dl(j, l) * x[i] * x[k] + dl(k, l) * x[i] * x[j]) *
                  i7 +
              3 * (dl(i, j) * dl(k, l) + dl(i, k) * dl(j, l) + dl(i, l) * dl(j, k)) * i5;
    }
    for (int e = 0; e < 27; ++e) g3[e] = u3[s3.of[e]];
    for (int e = 0; e < 81; ++e) g4[e] = u4[s4.of[e]];
  }
};

// sum over (p, q, s) of eps_pqs, over T (k indices) and W (l indices), of G[s T W] A[p T] B[q W]; G has k + l + 1
// indices.  eps vanishes unless p != s, so only those six (p, s) rows of the partial contraction are formed; A and
// B are symmetric in T and W, so T and W run over distinct tuples only.
template <int k, int l>
double contract(const double* G, const double* A, const double* B) {
  constexpr SymmetricIndex<k> tk{};
  constexpr SymmetricIndex<l> tl{};
  constexpr int nk = pow3(k), nl = pow3(l), n = nk * nl;
  constexpr int eps[6][4] = {{0, 1, 2, 1}, {1, 2, 0, 1}, {2, 0, 1, 1}, {0, 2, 1, -1}, {2, 1, 0, -1}, {1, 0, 2, -1}};
  double total = 0;
  for (const auto& e : eps) {
    const int p = e[0], q = e[1], s = e[2];
    double sum = 0;
#pragma GCC unroll 10
    for (int w = 0; w < tl.distinct; ++w) {
      const int W = tl.rep[w];
      double h = 0;
#pragma GCC unroll 10
      for (int t = 0; t < tk.distinct; ++t) {
        const int T = tk.rep[t];
        h += tk.mult[t] * G[s * n + T * nl + W] * A[p * nk + T];
      }
      sum += tl.mult[w] * h * B[q * nl + W];
    }
    total += e[3] * sum;
  }
  return total;
}

// The second-order value and the third-order term of the interaction of two clusters, centres r apart (A - B).
struct Interaction {
  double value, next;
};
Interaction interact(const Moments& A, const Moments& B, const Eigen::Vector3d& r) {
  const KernelDerivatives G(r);
  const double r2 = r.squaredNorm(), i3 = 1.0 / (r2 * std::sqrt(r2));
  // G^(1) = -r / |r|^3: the order-0 term is eps_pqs A_p B_q r_s / |r|^3.
  const Eigen::Vector3d a0(A.m0[0], A.m0[1], A.m0[2]), b0(B.m0[0], B.m0[1], B.m0[2]);
  const double t0 = a0.cross(b0).dot(r) * i3;
  const double t1 =
      -(contract<1, 0>(G.g2.data(), A.m1.data(), B.m0.data()) - contract<0, 1>(G.g2.data(), A.m0.data(), B.m1.data()));
  const double t2 = -(0.5 * contract<2, 0>(G.g3.data(), A.m2.data(), B.m0.data()) -
                      contract<1, 1>(G.g3.data(), A.m1.data(), B.m1.data()) +
                      0.5 * contract<0, 2>(G.g3.data(), A.m0.data(), B.m2.data()));
  const double t3 = -(contract<3, 0>(G.g4.data(), A.m3.data(), B.m0.data()) / 6.0 -
                      0.5 * contract<2, 1>(G.g4.data(), A.m2.data(), B.m1.data()) +
                      0.5 * contract<1, 2>(G.g4.data(), A.m1.data(), B.m2.data()) -
                      contract<0, 3>(G.g4.data(), A.m0.data(), B.m3.data()) / 6.0);
  return {kInv4Pi * (t0 + t1 + t2), kInv4Pi * t3};
}

// One loop's segments in tree order (a structure of arrays for the closed-form rows) and its cluster tree.
class ClusterTree {
 public:
  struct Node {
    Eigen::Vector3d centre;
    double radius = 0;
    std::size_t first = 0, count = 0;  // segments [first, first + count) in tree order
    std::size_t left = 0, right = 0;   // children (0: a leaf; the root is node 0)
    Moments moments;                   // about centre
  };

  ClusterTree() = default;
  explicit ClusterTree(const Component& loop) {
    const std::size_t n = loop.simplex_count();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    a_.resize(n);
    b_.resize(n);
    for (std::size_t s = 0; s < n; ++s) {
      a_[s] = loop.vertices.col(loop.simplex(s)[0]);
      b_[s] = loop.vertices.col(loop.simplex(s)[1]);
    }
    nodes_.reserve(n ? 2 * (n / kLeaf + 1) : 0);
    if (n) build(order, 0, n);
    std::vector<Eigen::Vector3d> a(n), b(n);
    for (std::size_t k = 0; k < n; ++k) {
      a[k] = a_[order[k]];
      b[k] = b_[order[k]];
      const double pa[3] = {a[k][0], a[k][1], a[k][2]}, pb[3] = {b[k][0], b[k][1], b[k][2]};
      soa_.push(pa, pb, 1.0);
    }
    a_ = std::move(a);
    b_ = std::move(b);
  }

  const std::vector<Node>& nodes() const { return nodes_; }
  const SegmentSoA& segments() const { return soa_; }
  const Eigen::Vector3d& start(std::size_t k) const { return a_[k]; }
  const Eigen::Vector3d& end(std::size_t k) const { return b_[k]; }

 private:
  static constexpr std::size_t kLeaf = 8;

  std::size_t build(std::vector<std::size_t>& order, std::size_t first, std::size_t count) {
    const std::size_t id = nodes_.size();
    nodes_.emplace_back();
    Node n;
    n.first = first;
    n.count = count;
    Eigen::AlignedBox3d box;
    for (std::size_t k = first; k < first + count; ++k) {
      box.extend(a_[order[k]]);
      box.extend(b_[order[k]]);
    }
    n.centre = box.center();
    for (std::size_t k = first; k < first + count; ++k) {
      const Eigen::Vector3d a = a_[order[k]] - n.centre, b = b_[order[k]] - n.centre;
      n.radius = std::max({n.radius, a.norm(), b.norm()});  // a segment lies in the ball holding its ends
      if (count <= kLeaf) add_segment_moments(a, b, &n.moments);
    }
    if (count > kLeaf) {
      int axis;
      (box.max() - box.min()).maxCoeff(&axis);
      const std::size_t half = count / 2;
      std::nth_element(
          order.begin() + first, order.begin() + first + half, order.begin() + first + count,
          [&](std::size_t x, std::size_t y) { return a_[x][axis] + b_[x][axis] < a_[y][axis] + b_[y][axis]; });
      n.left = build(order, first, half);
      n.right = build(order, first + half, count - half);
      // A parent's moments are its children's, moved to its centre: linear in the segments, so no segment is
      // visited again for them.
      for (const std::size_t c : {n.left, n.right})
        add_shifted_moments(nodes_[c].moments, nodes_[c].centre - n.centre, &n.moments);
    }
    nodes_[id] = n;
    return id;
  }

  std::vector<Eigen::Vector3d> a_, b_;
  std::vector<Node> nodes_;
  SegmentSoA soa_;
};

// One loop pair's entry by the dual-tree walk at opening ratio theta: cluster pairs with rho_A + rho_B < theta |r|
// by the expansion, leaf pairs by the closed form.  Sums in the walk's fixed order.
struct PairResult {
  double value = 0, estimate = 0;
  std::size_t near = 0, far = 0;
};
PairResult walk(const ClusterTree& A, const ClusterTree& B, double theta) {
  PairResult out;
  // The third-order terms: their signed sum estimates the entry's truncation error where it dominates; where those
  // terms cancel, the fourth-order ones (each about theta times a third-order one, of varied sign) are left, for
  // which theta times the root of the sum of squares is the allowance.  On the yarn models at theta = 0.5 this
  // never fell below 0.53 of an entry's actual error (test BarnesHutEstimatesTrackTheActualError, README figures).
  double next = 0, next_squares = 0;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const auto& na = A.nodes()[i];
    const auto& nb = B.nodes()[j];
    const Eigen::Vector3d r = na.centre - nb.centre;
    if (na.radius + nb.radius < theta * r.norm()) {
      const Interaction x = interact(na.moments, nb.moments, r);
      out.value += x.value;
      next += x.next;
      next_squares += x.next * x.next;
      ++out.far;
    } else if (!na.left && !nb.left) {
      for (std::size_t k = na.first; k < na.first + na.count; ++k)
        out.value += segment_row_sum(A.start(k).data(), A.end(k).data(), B.segments(), nb.first, nb.first + nb.count);
      out.near += na.count * nb.count;
    } else if (nb.left == 0 || (na.left && na.radius >= nb.radius)) {
      stack.push_back({na.right, j});
      stack.push_back({na.left, j});
    } else {
      stack.push_back({i, nb.right});
      stack.push_back({i, nb.left});
    }
  }
  out.estimate = std::abs(next) + theta * std::sqrt(next_squares);
  return out;
}

}  // namespace

LinkingResult linking_matrix_barnes_hut(const std::vector<Component>& loops, double theta, int threads,
                                        double tolerance) {
  if (!(theta > 0 && theta < 1)) throw InputError("the Barnes-Hut opening ratio theta must lie in (0, 1)");
  if (!(tolerance >= 0) || !std::isfinite(tolerance))
    throw InputError("the Barnes-Hut tolerance must be a finite number >= 0");
  const int T = detail::resolve_threads(threads);
  const std::size_t L = loops.size();
  detail::check_loops(loops, T);
  std::vector<ClusterTree> trees(L);
  detail::for_each_chunk(L, 1, T, [&](std::size_t l, std::size_t, std::size_t) { trees[l] = ClusterTree(loops[l]); });
  LinkingResult r;
  r.matrix = Eigen::MatrixXd::Zero(L, L);
  r.error_estimate = Eigen::MatrixXd::Zero(L, L);
  std::vector<std::size_t> near(L, 0), far(L, 0), refined(L, 0);
  // Each entry is computed by one thread in a fixed order: independent of the thread count.
  detail::for_each_chunk(L, 1, T, [&](std::size_t a, std::size_t, std::size_t) {
    for (std::size_t b = a + 1; b < L; ++b) {
      if (trees[a].nodes().empty() || trees[b].nodes().empty()) continue;
      const auto& ra = trees[a].nodes()[0];
      const auto& rb = trees[b].nodes()[0];
      // Loops in disjoint balls are separated by a plane: not linked, the entry is exactly 0 (the loop-pair cull).
      if ((ra.centre - rb.centre).norm() > ra.radius + rb.radius) continue;
      PairResult p = walk(trees[a], trees[b], theta);
      // With a tolerance, the entries whose estimate exceeds it are walked again with theta halved; below 1/64
      // the closed form over every pair (no expansion) serves.
      for (double t = theta / 2; tolerance > 0 && p.estimate > tolerance; t /= 2) {
        ++refined[a];
        near[a] += p.near;
        far[a] += p.far;
        if (t < 1.0 / 64) {
          p = walk(trees[a], trees[b], 0.0);
          break;
        }
        p = walk(trees[a], trees[b], t);
      }
      if (!std::isfinite(p.value)) throw DegenerateGeometry(detail::loop_pair(loops, a, b) + " meet");
      near[a] += p.near;
      far[a] += p.far;
      r.matrix(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = p.value;
      r.error_estimate(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = p.estimate;
    }
  });
  for (std::size_t a = 0; a < L; ++a) {
    r.near_pairs += near[a];
    r.far_pairs += far[a];
    r.refined_pairs += refined[a];
    for (std::size_t b = 0; b < a; ++b) {
      r.matrix(a, b) = r.matrix(b, a);
      r.error_estimate(a, b) = r.error_estimate(b, a);
    }
  }
  r.max_error_estimate = L ? r.error_estimate.maxCoeff() : 0.0;
  return r;
}

}  // namespace hsig::kernel
