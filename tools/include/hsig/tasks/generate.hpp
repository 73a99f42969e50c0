// The generate task: the kernel's parametric chains (circles, knots, links, spheres, tori, the paper's 5-D
// example) as a chain file.
#pragma once

#include "hsig/kernel/chain.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hsig::tasks {

struct GenerateRequest {
  std::string kind;   ///< circle point torus-knot hopf whitehead borromean sphere torus paper5d-sphere paper5d-torus
  int n = 64, m = 32;  ///< segments (first grid resolution), second grid resolution (surfaces)
  double radius = 1.0;
  std::optional<double> R, r;  ///< major / minor radius (defaults per kind)
  int p = 2, q = 3;            ///< torus knot turns
  int dimension = 3;
  std::vector<double> center;  ///< empty: the origin
  std::vector<int> axes;       ///< empty: the kind's default axes
  double shift = 0.0;          ///< paper5d-sphere: x5 offset
  bool parameter_order = false, reverse = false;
  std::string output;          ///< the chain file to write (.json)
};

/// The kinds generate() knows, in the order `hsig generate --help` lists them.
const std::vector<std::string>& generate_kinds();

/// The chain of the request.  Throws OptionError naming the option for bad values (sizes are bounded so that the
/// chain fits in memory: n x m <= 2^24).
kernel::Chain generate(const GenerateRequest& request);

/// generate(), then the chain written to request.output (format by extension).
void generate_to_file(const GenerateRequest& request);

}  // namespace hsig::tasks
