// Simplex quadrature rules integrate monomials exactly up to their degree: int_T x^a = a! / (|a| + k)!.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "hsig/kernel/quadrature.hpp"

using namespace hsig;
using namespace hsig::kernel;

namespace {

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

// All exponent vectors of total degree <= d in k variables.
void exponents(int k, int d, std::vector<int>& cur, const std::function<void(const std::vector<int>&)>& f) {
  if (static_cast<int>(cur.size()) == k) {
    f(cur);
    return;
  }
  int used = 0;
  for (int x : cur) used += x;
  for (int e = 0; e + used <= d; ++e) {
    cur.push_back(e);
    exponents(k, d, cur, f);
    cur.pop_back();
  }
}

}  // namespace

TEST(Rules, ExactOnMonomials) {
  for (int k = 0; k <= 4; ++k)
    for (int level = 0; level <= 3; ++level) {
      const SimplexRule& r = simplex_rule(k, level);
      ASSERT_EQ(r.degree, 2 * level + 1);
      std::vector<int> cur;
      exponents(k, r.degree, cur, [&](const std::vector<int>& a) {
        double exact = 1;
        int total = 0;
        for (int x : a) {
          exact *= factorial(x);
          total += x;
        }
        exact /= factorial(total + k);
        double q = 0;
        for (std::size_t i = 0; i < r.size(); ++i) {
          double m = r.weights[i];
          // coordinates u_1..u_k are barycentric components 1..k
          for (int j = 0; j < k; ++j) m *= std::pow(r.barycentric[i * (k + 1) + j + 1], a[j]);
          q += m;
        }
        EXPECT_NEAR(q, exact, 1e-13 * std::max(1.0, exact)) << "k=" << k << " level=" << level;
      });
    }
}

TEST(Rules, DegreeIsSharp) {
  // The degree-1 rule (centroid) does not integrate x^2 exactly: the tests above could not pass by accident.
  const SimplexRule& r = simplex_rule(1, 0);
  const double q = r.weights[0] * std::pow(r.barycentric[1], 2);
  EXPECT_GT(std::abs(q - 1.0 / 3.0), 1e-3);
}
