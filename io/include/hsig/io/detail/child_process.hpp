// Running a hostile-input reader in a forked child (internal): the child does the work under memory and time limits
// and sends its result down a pipe; a crash, a hang or an exhausted limit in the library it calls costs the child,
// not the caller.  Used for assimp's mesh importers and OctoMap's tree readers.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "hsig/io/detail/fd_io.hpp"

namespace hsig::io::detail {

/// Limits of the child.
struct ChildLimits {
  std::size_t memory_bytes = std::size_t{4} << 30;  ///< address space (not applied under AddressSanitizer)
  double seconds = 60;                              ///< SIGALRM beyond it
};

/// Forks; the child runs work(write end) and exits; the parent runs receive(read end), which returns false when the
/// data was incomplete, then reaps the child.  Returns "" when both succeeded, else why not, in words ("took
/// longer than 60 s", "failed on this file (signal 11, a malformed file)", "stopped early (out of memory?)").
std::string run_in_child(const std::function<void(int fd)>& work, const std::function<bool(int fd)>& receive,
                         const ChildLimits& limits);

}  // namespace hsig::io::detail
