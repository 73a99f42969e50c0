// The linking number of two loops, and the linking matrix of a collection, with the kernel alone.
#include <cmath>
#include <cstdio>
#include <hsig/kernel/generators.hpp>
#include <hsig/kernel/linking.hpp>
#include <hsig/kernel/signature.hpp>

int main() {
  namespace k = hsig::kernel;
  // Two loops of a Hopf link: W is one, S the other (D = 3, N = 2: a 1-cycle against a 1-cycle).
  const k::Chain hopf = k::hopf_link(64);
  k::Chain W{3, {hopf.components[0]}}, S{3, {hopf.components[1]}};
  const k::SignatureResult r = k::signature(S, W);  // exact integer count for closed W
  std::printf("linking number of the Hopf link: %g (by %s)\n", r.phi(0, 0), k::to_string(r.row_method[0]).c_str());

  // The linking matrix of a chain of 6 rings, neighbours linked with alternating signs.
  const auto rings = k::ring_chain(6, 48);
  const k::LinkingResult m = k::linking_matrix(rings, {k::LinkingMethod::Exact});
  for (Eigen::Index i = 0; i < m.matrix.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.matrix.cols(); ++j) std::printf("%3g", m.matrix(i, j));
    std::printf("\n");
  }
  const bool ok =
      std::abs(std::abs(r.phi(0, 0)) - 1) < 1e-12 && m.matrix(0, 1) == -1 && m.matrix(1, 2) == 1 && m.matrix(0, 2) == 0;
  return ok ? 0 : 1;
}
