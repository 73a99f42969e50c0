// Helpers shared by the tests: random geometry and evaluating one component pair with each evaluator.
#pragma once

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/closed_forms.hpp"
#include "hsig/kernel/exact.hpp"
#include "hsig/kernel/quadrature.hpp"

namespace hsig::test {

using namespace hsig::kernel;

inline Eigen::MatrixXd random_rotation(int D, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd A(D, D);
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) A(i, j) = g(rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  Eigen::MatrixXd Q = qr.householderQ();
  if (Q.determinant() < 0) Q.col(0) *= -1;  // proper rotation
  return Q;
}

inline Chain single(const Component& c) {
  Chain ch;
  ch.dimension = c.dimension();
  ch.components.push_back(c);
  return ch;
}

struct AllValues {
  std::int64_t exact = 0;
  double quadrature = 0;
  double closed = NAN;  // NaN where no closed form exists
};

// Evaluates phi_s(w) for a closed w with every evaluator that applies.
inline AllValues all_evaluators(const Component& w, const Component& s, double tol = 1e-10) {
  AllValues v;
  v.exact = exact_phi(w, s).value;
  QuadratureOptions qo;
  qo.tolerance = tol;
  v.quadrature = quadrature_phi(w, s, qo).value;
  if (has_closed_form(w.dimension(), w.simplex_order)) v.closed = closed_form_phi(w, s);
  return v;
}

// Per-edge signed shadow crossings of a 1-chain against each skeleton component, straight from the kernel's
// exact count (the search's labels are checked against this independent route): h[e][k], the first shadow
// direction generic for every edge.
struct EdgeCrossings {
  int direction = 0;
  std::vector<std::vector<std::int64_t>> h;
};
inline EdgeCrossings edge_crossings(const Component& edges, const Chain& skeleton) {
  for (int dir = 0; dir < 8; ++dir) {
    try {
      EdgeCrossings r;
      r.direction = dir;
      r.h.assign(edges.simplex_count(), std::vector<std::int64_t>(skeleton.components.size(), 0));
      for (std::size_t k = 0; k < skeleton.components.size(); ++k) {
        const auto per = shadow_crossings(edges, skeleton.components[k], dir);
        for (std::size_t e = 0; e < per.size(); ++e) r.h[e][k] = per[e];
      }
      return r;
    } catch (const DegenerateDirection&) {
    }
  }
  throw DegenerateGeometry("no generic shadow direction for the test's edges");
}

}  // namespace hsig::test
