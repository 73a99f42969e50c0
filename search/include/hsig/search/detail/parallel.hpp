// A minimal parallel loop over index chunks (internal), with exceptions carried back to the caller.
#pragma once

#include <cstddef>
#include <functional>

namespace hsig::search::detail {

// Runs f(begin, end) on `threads` threads over consecutive chunks of [0, n) (inline when threads <= 1); the first
// exception thrown in any chunk is re-thrown here after all threads have finished.
void parallel_for_chunks(std::size_t n, int threads, const std::function<void(std::size_t, std::size_t)>& f);

}  // namespace hsig::search::detail
