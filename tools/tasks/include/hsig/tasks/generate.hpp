// The generate task: the kernel's parametric chains (circles, knots, links, spheres, tori, the paper's 5-D
// example) as a chain file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"

namespace hsig::tasks {

/// What to generate: the kind and its parameters, and where to write it.
struct GenerateRequest {
  std::string kind;     ///< circle point torus-knot hopf whitehead borromean sphere torus paper5d-sphere paper5d-torus
  int n = 64;           ///< segments (the first grid resolution of surfaces)
  int m = 32;           ///< the second grid resolution (surfaces)
  double radius = 1.0;  ///< circle, sphere, paper5d-sphere R_C
  std::optional<double> R;       ///< major radius (default per kind)
  std::optional<double> r;       ///< minor radius (default per kind)
  int p = 2;                     ///< torus knot: turns about the z axis
  int q = 3;                     ///< torus knot: turns about the core circle
  int dimension = 3;             ///< ambient D
  std::vector<double> center;    ///< empty: the origin
  std::vector<int> axes;         ///< empty: the kind's default axes
  double shift = 0.0;            ///< paper5d-sphere: x5 offset
  bool parameter_order = false;  ///< surfaces: orient by parameter order instead of outward
  bool reverse = false;          ///< reverse the orientation
  std::string output;            ///< the chain file to write ("-": standard output)
  std::string format;            ///< "json", "obj" or "ply"; empty: by the output's extension (JSON without one)
};

/// The kinds generate() knows, in the order `hsig generate --help` lists them.
const std::vector<std::string>& generate_kinds();

/// The chain of the request.  Throws OptionError naming the option for bad values (sizes are bounded so that the
/// chain and its file fit in memory: n x m <= 2^22 for surfaces).
kernel::Chain generate(const GenerateRequest& request);

/// generate(), then the chain written to request.output (io::chain_file_text: request.format, else by extension).
void generate_to_file(const GenerateRequest& request);

}  // namespace hsig::tasks
