#include "hsig/kernel/signature.hpp"

#include <cmath>
#include <limits>

#include "hsig/kernel/closed_forms.hpp"
#include "hsig/kernel/exact.hpp"
#include "hsig/kernel/quadrature.hpp"

namespace hsig::kernel {

std::string to_string(Method m) {
  switch (m) {
    case Method::Auto: return "auto";
    case Method::Exact: return "exact";
    case Method::ClosedForm: return "closed-form";
    case Method::Quadrature: return "quadrature";
  }
  return "?";
}

Method method_from_string(const std::string& s) {
  if (s == "auto") return Method::Auto;
  if (s == "exact") return Method::Exact;
  if (s == "closed-form") return Method::ClosedForm;
  if (s == "quadrature") return Method::Quadrature;
  throw InputError("unknown method '" + s + "' (expected auto, exact, closed-form or quadrature)");
}

Method resolve_method(Method requested, int D, int N, bool closed) {
  if (requested != Method::Auto) return requested;
  if (closed) return Method::Exact;
  return has_closed_form(D, N) ? Method::ClosedForm : Method::Quadrature;
}

SignatureResult signature(const Chain& S_given, const Chain& W_given, const SignatureOptions& opt,
                          const std::string& s_name, const std::string& w_name) {
  validate(S_given, s_name);
  validate(W_given, w_name);
  // Closed is a property of the geometry: exactly coincident vertices are one point (welded), so boundary simplices
  // of zero measure cancel before closedness is decided.
  std::size_t welded_count = 0;
  auto weld_all = [&](const Chain& in) {
    Chain out{in.dimension, {}};
    for (const auto& c : in.components) {
      std::size_t m = 0;
      out.components.push_back(welded(c, &m));
      welded_count += m;
    }
    return out;
  };
  const Chain S = weld_all(S_given), W = weld_all(W_given);
  if (S.dimension != W.dimension)
    throw InputError(w_name + " is in R^" + std::to_string(W.dimension) + " but " + s_name + " is in R^" +
                     std::to_string(S.dimension));
  const int D = W.dimension;
  if (W.components.empty()) throw InputError(w_name + ": the chain has no components");
  const int N = W.components.front().simplex_order;
  for (const auto& c : W.components)
    if (c.simplex_order != N)
      throw InputError(w_name + ": components mix simplex dimensions (" + std::to_string(N - 1) + " and " +
                       std::to_string(c.simplex_order - 1) + ")");
  if (N < 2 || N > D)
    throw InputError(w_name + ": W must be an (N-1)-chain with 2 <= N <= D; it has simplices of dimension " +
                     std::to_string(N - 1));
  for (const auto& c : S.components)
    if (c.simplex_order != D - N + 1)
      throw InputError(s_name + ": component '" + c.name + "' has simplices of dimension " +
                       std::to_string(c.simplex_order - 1) + " but W's (N-1) = " + std::to_string(N - 1) +
                       " requires D - N = " + std::to_string(D - N));
  for (const auto& c : S.components)
    if (!is_closed(c))
      throw InputError(s_name + ": component '" + c.name + "' is not a cycle (its boundary is non-zero)");

  SignatureResult r;
  r.dimension = D;
  r.N = N;
  const std::size_t rows = W.components.size(), cols = S.components.size();
  r.phi = Eigen::MatrixXd::Zero(rows, cols);
  r.error_estimate = Eigen::MatrixXd::Zero(rows, cols);
  for (std::size_t i = 0; i < rows; ++i) {
    const Component& w = W.components[i];
    const bool closed = is_closed(w);
    r.closed.push_back(closed);
    const Method m = resolve_method(opt.method, D, N, closed);
    if (m == Method::Exact && !closed)
      throw InputError(w_name + ": component '" + w.name +
                       "' is open; the exact evaluator gives phi only for closed W (use closed-form or quadrature)");
    if (m == Method::ClosedForm && !has_closed_form(D, N))
      throw InputError("no closed form exists for D = " + std::to_string(D) + ", N = " + std::to_string(N) +
                       " (closed forms: D = 2; D = 3 with N = 2 or 3)");
    r.row_method.push_back(m);
    for (std::size_t j = 0; j < cols; ++j) {
      const Component& s = S.components[j];
      try {
        if (m == Method::Exact) {
          r.phi(i, j) = static_cast<double>(exact_phi(w, s).value);
          continue;
        }
        if (opt.check_contact) {
          // The exact shadow test sees every pair that touches, in any direction: it finds contact exactly.
          check_contact(w, s);
        }
        if (m == Method::ClosedForm) {
          r.phi(i, j) = closed_form_phi(w, s);
          const double pairs = static_cast<double>(w.simplex_count() * s.simplex_count());
          r.error_estimate(i, j) = 8 * std::numeric_limits<double>::epsilon() * pairs;
        } else {
          QuadratureOptions qo;
          qo.tolerance = opt.tolerance;
          qo.max_elements = opt.max_pieces;
          if (opt.progress)
            qo.progress = [&](double f) {
              opt.progress("quadrature, entry (" + std::to_string(i) + ", " + std::to_string(j) +
                           "): " + std::to_string(static_cast<int>(100 * f)) + "% of pairs");
            };
          const QuadratureResult q = quadrature_phi(w, s, qo);
          r.phi(i, j) = q.value;
          r.error_estimate(i, j) = q.error_estimate;
          r.evaluations += q.evaluations;
        }
      } catch (const DegenerateGeometry& e) {
        // Name the inputs: the evaluators know only components.
        throw DegenerateGeometry(w_name + ": component '" + w.name + "' against " + s_name + ": component '" + s.name +
                                 "': " + e.what());
      }
    }
  }
  r.degenerate_simplices = degenerate_simplices(S) + degenerate_simplices(W);
  r.welded_vertices = welded_count;
  return r;
}

}  // namespace hsig::kernel
