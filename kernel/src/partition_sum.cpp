#include "hsig/kernel/partition_sum.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <vector>

#include "hsig/kernel/chain.hpp"

namespace hsig::kernel {
namespace {

double minor_det(const Eigen::MatrixXd& M, const std::vector<int>& rows) {
  if (rows.empty()) return 1.0;
  Eigen::MatrixXd sub(rows.size(), M.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) sub.row(i) = M.row(rows[i]);
  return sub.determinant();
}

// Sign of the permutation that sorts `seq` (inversion count parity).
int permutation_sign(const std::vector<int>& seq) {
  int inv = 0;
  for (std::size_t i = 0; i < seq.size(); ++i)
    for (std::size_t j = i + 1; j < seq.size(); ++j)
      if (seq[i] > seq[j]) ++inv;
  return inv % 2 ? -1 : 1;
}

}  // namespace

double paper_partition_integrand(const Eigen::VectorXd& s, const Eigen::MatrixXd& E, const Eigen::MatrixXd& F) {
  const int D = static_cast<int>(s.size());
  const int left = static_cast<int>(F.cols());  // D - N primed differentials
  const double norm = std::pow(s.norm(), D);
  const double A = unit_sphere_area(D);
  double total = 0;
  for (int k = 0; k < D; ++k) {  // paper's k = k + 1
    std::vector<int> rest;
    for (int i = 0; i < D; ++i)
      if (i != k) rest.push_back(i);
    // Enumerate ordered 2-partitions: choose `left` positions of `rest` for rho_l (kept in order).
    const int m = static_cast<int>(rest.size());
    double inner = 0;
    for (unsigned mask = 0; mask < (1u << m); ++mask) {
      if (__builtin_popcount(mask) != left) continue;
      std::vector<int> rl, rr, positions;
      for (int i = 0; i < m; ++i) (mask >> i & 1u ? rl : rr).push_back(rest[i]);
      for (int i = 0; i < m; ++i)
        if (mask >> i & 1u) positions.push_back(i);
      for (int i = 0; i < m; ++i)
        if (!(mask >> i & 1u)) positions.push_back(i);
      inner += permutation_sign(positions) * minor_det(F, rl) * minor_det(E, rr);
    }
    total += ((k % 2 == 0) ? 1.0 : -1.0) * (s(k) / (A * norm)) * inner;
  }
  return total;
}

namespace {

// Nested integration over the standard k-simplex u_1 in [0,1], u_2 in [0, 1 - u_1], ...
struct Nested {
  int total_dims;
  double rel_tol;
  std::function<double(const std::vector<double>&)> f;
  std::vector<double> u;
  std::vector<int> dims_of;    // simplex id (0: sigma, 1: tau) of coordinate i
  std::vector<double> budget;  // remaining simplex length for each simplex
  std::vector<gsl_integration_workspace*> ws;
  long evals = 0;

  double level(int i) {
    if (i == total_dims) {
      ++evals;
      return f(u);
    }
    const int simplex = dims_of[i];
    const double upper = budget[simplex];
    if (upper <= 0) return 0.0;
    struct Ctx {
      Nested* self;
      int i;
    } ctx{this, i};
    gsl_function F;
    F.function = [](double x, void* p) {
      auto* c = static_cast<Ctx*>(p);
      Nested& n = *c->self;
      const int sid = n.dims_of[c->i];
      n.u[c->i] = x;
      n.budget[sid] -= x;
      const double r = n.level(c->i + 1);
      n.budget[sid] += x;
      return r;
    };
    F.params = &ctx;
    double result = 0, abserr = 0;
    gsl_integration_qag(&F, 0.0, upper, 0.0, rel_tol, 200, GSL_INTEG_GAUSS15, ws[i], &result, &abserr);
    return result;
  }
};

}  // namespace

double paper_nested_quadrature_pair(const Eigen::MatrixXd& sigma, const Eigen::MatrixXd& tau, double rel_tol,
                                    long* evaluations) {
  const int D = static_cast<int>(sigma.rows());
  const int k1 = static_cast<int>(sigma.cols()) - 1, k2 = static_cast<int>(tau.cols()) - 1;
  Eigen::MatrixXd E(D, k1), F(D, k2);
  for (int i = 0; i < k1; ++i) E.col(i) = sigma.col(i + 1) - sigma.col(0);
  for (int j = 0; j < k2; ++j) F.col(j) = tau.col(j + 1) - tau.col(0);
  Nested n;
  n.total_dims = k1 + k2;
  n.rel_tol = rel_tol;
  n.u.assign(k1 + k2, 0.0);
  for (int i = 0; i < k1; ++i) n.dims_of.push_back(0);
  for (int j = 0; j < k2; ++j) n.dims_of.push_back(1);
  n.budget = {1.0, 1.0};
  for (int i = 0; i < k1 + k2; ++i) n.ws.push_back(gsl_integration_workspace_alloc(200));
  n.f = [&](const std::vector<double>& u) {
    Eigen::VectorXd x = sigma.col(0), y = tau.col(0);
    for (int i = 0; i < k1; ++i) x += u[i] * E.col(i);
    for (int j = 0; j < k2; ++j) y += u[k1 + j] * F.col(j);
    return paper_partition_integrand(x - y, E, F);
  };
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  const double r = n.level(0);
  gsl_set_error_handler(old);
  for (auto* w : n.ws) gsl_integration_workspace_free(w);
  if (evaluations) *evaluations = n.evals;
  return r;
}

}  // namespace hsig::kernel
