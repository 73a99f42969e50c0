// The paper's 5-D example (section 6.1): a torus S against the spheres omega(1), omega(2) and a shifted one;
// the paper reports -1, 0, 0.  Exact count and adaptive quadrature side by side.
#include <cmath>
#include <cstdio>
#include <hsig/kernel/generators.hpp>
#include <hsig/kernel/signature.hpp>

int main() {
  namespace k = hsig::kernel;
  const k::Chain S{5, {k::paper5d_torus(0.8, 1.6)}};
  const k::Chain W{5, {k::paper5d_sphere(1.0), k::paper5d_sphere(2.0), k::paper5d_sphere(std::sqrt(2.0), 1.0)}};
  const double expected[3] = {-1, 0, 0};
  bool ok = true;
  for (k::Method m : {k::Method::Exact, k::Method::Quadrature}) {
    k::SignatureOptions opt;
    opt.method = m;
    opt.tolerance = 1e-6;
    const auto r = k::signature(S, W, opt);
    std::printf("%-10s phi = %+.9f %+.9f %+.9f\n", k::to_string(m).c_str(), r.phi(0, 0), r.phi(1, 0), r.phi(2, 0));
    for (int i = 0; i < 3; ++i) ok = ok && std::abs(r.phi(i, 0) - expected[i]) < 1e-5;
  }
  return ok ? 0 : 1;
}
