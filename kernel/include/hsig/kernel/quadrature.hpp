// Globally adaptive quadrature of the determinant form of phi_S(w) (docs/design.md §2) for any D and N:
// product simplex rules on each simplex pair, error estimates from nested rules, bisection of close pairs.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "hsig/kernel/chain.hpp"

namespace hsig::kernel {

/// A quadrature rule on the standard k-simplex {u >= 0, sum u <= 1}: barycentric points, weights summing to 1/k!.
struct SimplexRule {
  int dim = 0;                      ///< k
  int degree = 0;                   ///< polynomials of this degree are integrated exactly
  std::vector<double> barycentric;  ///< (dim + 1) numbers per point
  std::vector<double> weights;      ///< one per point
  /// Number of points.
  std::size_t size() const { return weights.size(); }
};

/// Rule of level 0..3 (polynomial degree 1, 3, 5, 7): Gauss–Legendre on segments, Radon's 7-point rule for degree
/// 5 on triangles, Grundmann–Möller otherwise.  Cached; thread-safe.
const SimplexRule& simplex_rule(int dim, int level);
/// Grundmann–Möller rule of degree 2s + 1 on the standard k-simplex (exposed for tests).
SimplexRule grundmann_moeller_rule(int dim, int s);

/// How quadrature_phi() integrates.
struct QuadratureOptions {
  double tolerance = 1e-9;             ///< target for the summed error estimate (absolute, per matrix entry)
  std::size_t max_elements = 4000000;  ///< bound on subdivided simplex pairs; exceeding it: W too close to S
  double opening_ratio = 0.7;          ///< (radius sum) / (centroid distance) above which a pair is always split
  /// Called now and then with the fraction of simplex pairs integrated (0..1), for progress displays.
  std::function<void(double)> progress;
};

/// A quadrature value with its error estimates and work.
struct QuadratureResult {
  double value = 0.0;                  ///< phi_s(w)
  double error_estimate = 0.0;         ///< sum over leaves of rho^2 |Q_high - Q_low|: the returned rule's error
  double conservative_estimate = 0.0;  ///< sum over leaves of |Q_high - Q_low|: the lower rule's error
  std::size_t evaluations = 0;         ///< integrand evaluations
  std::size_t elements = 0;            ///< simplex pairs integrated (initial + subdivided)
};

/// phi_s(w) by adaptive quadrature of the determinant form (docs/design.md §2; the paper's pulled-back integral, its
/// section 3) over every simplex pair, open or closed w, any D and N.  Throws DegenerateGeometry when the tolerance
/// cannot be met within max_elements (W meets S or passes closer than the tolerance allows).
QuadratureResult quadrature_phi(const Component& w, const Component& s, const QuadratureOptions& opt = {});

/// The determinant-form integral of one simplex pair (sigma from w, tau from s; columns are vertices), unit
/// coefficients.
QuadratureResult quadrature_pair(const Eigen::MatrixXd& sigma, const Eigen::MatrixXd& tau,
                                 const QuadratureOptions& opt = {});

}  // namespace hsig::kernel
