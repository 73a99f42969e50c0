// Reader for BCC binary curve collections (yarn models): closed uniform Catmull–Rom ("C0") or cubic B-spline ("BS")
// loops, sampled into polygons.
#pragma once

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/linking.hpp"

#include <string>
#include <vector>

namespace hsig::io {

struct BccCurve {
  bool closed = false;
  Eigen::Matrix3Xd control;  // control points
};

struct BccFile {
  std::string curve_type;  // "C0" or "BS" (others are read but cannot be sampled)
  std::vector<BccCurve> curves;
};

// Parses the 64-byte header and the curves; throws InputError naming the file and byte offset on bad input.
BccFile read_bcc(const std::string& path);
// Samples each curve's spline with `samples_per_segment` points per control-point span; closed curves give closed
// polygons (1-cycles), open ones open polylines.
std::vector<Component> sample_bcc(const BccFile& file, int samples_per_segment, const std::string& source);
std::vector<Component> read_bcc_loops(const std::string& path, int samples_per_segment);

// Exact linking matrix of the file's closed loops at a sampling fine enough that doubling it changes no entry:
// samples per span 1, 2, 4, ... up to max_samples (InputError if it never settles).
struct ConvergedLinking {
  std::vector<Component> loops;  // at the accepted sampling
  LinkingResult linking;
  int samples = 0;
  std::vector<int> tried;        // the samplings computed on the way
};
ConvergedLinking bcc_linking_converged(const BccFile& file, const std::string& source, int max_samples = 256);

}  // namespace hsig::io
