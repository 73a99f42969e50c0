// The paper's own formula for phi_S (its eqs. for U^k_rho and psi_S: partition sums over ordered 2-partitions),
// taken literally, and its evaluation by nested 1-D GSL quadrature.  Kept as an independent reference: the project
// evaluates the determinant form, and tests show the two agree up to (-1)^{(D-N)(N-1)} (docs/design.md §2).
#pragma once

#include <Eigen/Core>

namespace hsig::kernel {

// The paper's integrand at s = x - x' with tangent frames E (D x (N-1), of w) and F (D x (D-N), of S):
// sum_k (-1)^{k+1} G_k(s) sum_rho sgn(rho) det F[rho_l rows] det E[rho_r rows], G_k = s_k / (A_{D-1} |s|^D).
double paper_partition_integrand(const Eigen::VectorXd& s, const Eigen::MatrixXd& E, const Eigen::MatrixXd& F);

// The paper's method for one simplex pair (columns = vertices): its integrand integrated over the product of the
// two parameter simplices by nested adaptive 1-D GSL quadrature (QAG, 15-point Gauss–Kronrod) at relative
// tolerance `rel_tol`.  Counts integrand evaluations in *evaluations when given.
double paper_nested_quadrature_pair(const Eigen::MatrixXd& sigma, const Eigen::MatrixXd& tau, double rel_tol,
                                    long* evaluations = nullptr);

}  // namespace hsig::kernel
