// The check every linking-matrix method makes of its input loops (internal): 1-chains in R^3, closed, with unit
// coefficients.
#pragma once

#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"

namespace hsig::kernel::detail {

/// Throws InputError naming the first offending loop (its index and name) when a loop is not a 1-chain in R^3, is
/// not closed, or has a coefficient other than 1; the closedness checks run on `threads` threads.
void check_loops(const std::vector<Component>& loops, int threads);
// "loops 3 ('ring 3') and 7 ('ring 7')": a pair of loops for messages.
std::string loop_pair(const std::vector<Component>& loops, std::size_t a, std::size_t b);

}  // namespace hsig::kernel::detail
