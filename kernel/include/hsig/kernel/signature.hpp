// The signature matrix phi_{S_j}(W_i) of every component pair, by a chosen or automatically picked evaluator.
#pragma once

#include "hsig/kernel/chain.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace hsig::kernel {

enum class Method { Auto, Exact, ClosedForm, Quadrature };

std::string to_string(Method m);
Method method_from_string(const std::string& s);  // throws InputError

struct SignatureOptions {
  Method method = Method::Auto;
  double tolerance = 1e-9;   // quadrature: absolute target per matrix entry
  std::size_t max_pieces = 4000000;  // quadrature: bound on simplex-pair pieces per entry
  bool check_contact = true;  // run the exact contact test (W meeting S) before floating-point evaluators
  std::function<void(const std::string&)> progress;  // optional: short status lines for long evaluations
};

struct SignatureResult {
  int dimension = 0;
  int N = 0;                          // w is an (N-1)-chain, S a (D-N)-chain
  std::vector<Method> row_method;     // evaluator used for each W component
  Eigen::MatrixXd phi;                // rows: W components, columns: S components
  Eigen::MatrixXd error_estimate;     // per entry (0 for exact; rounding bound for closed forms)
  std::vector<bool> closed;           // per W component
  std::size_t evaluations = 0;        // quadrature integrand evaluations
};

// Which evaluator `Auto` takes: exact for closed components, a closed form for open ones where one exists,
// quadrature otherwise.
Method resolve_method(Method requested, int D, int N, bool closed);

// Validates both chains (throws InputError naming `s_name`/`w_name`) and evaluates.  Throws DegenerateGeometry
// when W meets S or is too close to it for the tolerance.
SignatureResult signature(const Chain& S, const Chain& W, const SignatureOptions& opt = {},
                          const std::string& s_name = "S", const std::string& w_name = "W");

}  // namespace hsig::kernel
