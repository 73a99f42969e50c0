// The signature matrix phi_{S_j}(W_i) of every component pair (the paper's phi_S, section 3, in the determinant
// form of docs/design.md §2), by a chosen or automatically picked evaluator.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"

namespace hsig::kernel {

/// The evaluators of phi_S(w).
enum class Method {
  Auto,        ///< resolve_method(): exact for closed W, closed form where one exists, quadrature otherwise
  Exact,       ///< the integer shadow-crossing count (exact.hpp); closed W only
  ClosedForm,  ///< D = 2, and D = 3 with N = 2 or 3 (closed_forms.hpp)
  Quadrature   ///< adaptive product rules, any D and N (quadrature.hpp)
};

/// "auto", "exact", "closed-form", "quadrature".
std::string to_string(Method m);
/// The inverse of to_string(Method); throws InputError for any other text.
Method method_from_string(const std::string& s);

/// How signature() evaluates.
struct SignatureOptions {
  Method method = Method::Auto;      ///< the evaluator (Auto: resolve_method())
  double tolerance = 1e-9;           ///< quadrature: absolute target for each matrix entry's error estimate
  std::size_t max_pieces = 4000000;  ///< quadrature: bound on simplex-pair pieces per entry
  bool check_contact = true;         ///< run the exact contact test (W meeting S) before floating-point evaluators
  std::function<void(const std::string&)> progress;  ///< optional: short status lines for long evaluations
};

/// The matrix phi_{S_j}(W_i) and how it was obtained.
struct SignatureResult {
  int dimension = 0;               ///< D
  int N = 0;                       ///< W is an (N-1)-chain, S a (D-N)-chain
  std::vector<Method> row_method;  ///< the evaluator used for each W component
  Eigen::MatrixXd phi;             ///< rows: W components, columns: S components
  Eigen::MatrixXd error_estimate;  ///< per entry: 0 for exact; rounding bound for closed forms; quadrature estimate
  std::vector<bool> closed;        ///< per W component: a cycle (phi is then an integer, Theorem 1)
  std::size_t evaluations = 0;     ///< quadrature integrand evaluations
  std::size_t degenerate_simplices = 0;  ///< flat simplices in S and W (valid; they contribute 0)
  /// Vertices of S and W welded into an earlier one at exactly the same point (kernel::welded) before evaluating.
  std::size_t welded_vertices = 0;
};

/// The evaluator `Auto` takes for an (N-1)-component of W in R^D: exact for closed components, a closed form for
/// open ones where one exists, quadrature otherwise.  Any other request is returned as it is.
Method resolve_method(Method requested, int D, int N, bool closed);

/// phi_{S_j}(W_i) for every pair: W an (N-1)-chain and S a closed (D-N)-chain in the same R^D, 2 <= N <= D.
/// Validates both chains (InputError naming `s_name` / `w_name` and the place: dimensions, simplex orders, an S
/// component that is not a cycle, the exact method on an open W); throws DegenerateGeometry when W meets S or
/// passes too close for the tolerance.  Exactly coincident vertices are welded first (welded()), so a component is
/// closed when its boundary is zero as a geometric chain.
SignatureResult signature(const Chain& S, const Chain& W, const SignatureOptions& opt = {},
                          const std::string& s_name = "S", const std::string& w_name = "W");

}  // namespace hsig::kernel
