// Reader of BCC binary curve collections (yarn models): a 64-byte header, then per curve a signed point count
// (negative = closed) and float32 xyz control points, into kernel::CurveSet (types C0, BS, BZ, PL).
#pragma once

#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/curves.hpp"

namespace hsig::io {

/// Parses the header and the curves; throws kernel::InputError naming the file and byte offset on bad input.
kernel::CurveSet read_bcc(const std::string& path);
/// read_bcc, then kernel::sample_curves with `samples_per_span` points per span.
std::vector<kernel::Component> read_bcc_loops(const std::string& path, int samples_per_span);

}  // namespace hsig::io
