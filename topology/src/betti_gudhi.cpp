// GUDHI's bitmap cubical complex in a translation unit of its own (its headers are heavy): the independent Betti
// numbers of the checks.
#include <gudhi/Bitmap_cubical_complex.h>
#include <gudhi/Persistent_cohomology.h>

#include "hsig/topology/cubical_homology.hpp"

namespace hsig::topology {

std::vector<int> gudhi_betti_numbers(const kernel::GridND& g, bool shell) {
  using Base = Gudhi::cubical_complex::Bitmap_cubical_complex_base<double>;
  using Complex = Gudhi::cubical_complex::Bitmap_cubical_complex<Base>;
  using Field = Gudhi::persistent_cohomology::Field_Zp;
  using Cohomology = Gudhi::persistent_cohomology::Persistent_cohomology<Complex, Field>;
  const int D = g.dims();
  const int pad = shell ? 1 : 0;
  std::vector<unsigned> sizes(D);
  std::size_t n = 1;
  for (int d = 0; d < D; ++d) {
    sizes[d] = static_cast<unsigned>(g.shape[d] + 2 * pad);
    n *= sizes[d];
  }
  // Top cells: obstacle (and shell) voxels at filtration 0, free voxels at 1; a lower cell takes the smallest value
  // of the top cells around it, so the sublevel set at 0 is the closed union of the obstacle voxels.
  std::vector<double> top(n, 1.0);
  std::vector<int> p(D);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t r = i;
    bool outside = false;
    for (int d = 0; d < D; ++d) {
      p[d] = static_cast<int>(r % sizes[d]) - pad;
      r /= sizes[d];
      outside = outside || p[d] < 0 || p[d] >= g.shape[d];
    }
    if (outside || g.occupied[g.index(p)]) top[i] = 0.0;
  }
  Complex complex(sizes, top);
  Cohomology pcoh(complex);
  pcoh.init_coefficients(2);
  pcoh.compute_persistent_cohomology(0.0);
  std::vector<int> betti(D, 0);
  for (int k = 0; k < D; ++k) betti[k] = pcoh.persistent_betti_number(k, 0.0, 0.0);
  return betti;
}

}  // namespace hsig::topology
