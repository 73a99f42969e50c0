// The resource bounds the tasks take when the user gives none: fractions of what this process can have, not fixed
// sizes, so that a request too large for the machine ends on its bound with a message instead of running out of
// memory.
#pragma once

#include <cstddef>

namespace hsig::tasks {

/// A quarter of the memory this process can have: the smallest of the memory the machine has available now
/// (/proc/meminfo's MemAvailable, else the physical memory) and the address-space and data-segment limits
/// (RLIMIT_AS, RLIMIT_DATA); at least 64 MiB.  The default of plan's --max-memory (the search's states) and of the
/// certified BCC refinement's memory.
std::size_t default_memory_bound();

/// The default bound on the cells of a skeleton's cubical complexes (--max-skeleton-cells): twice
/// default_memory_bound() (half of what the process can have) at 48 bytes a cell — the extraction with its checks
/// peaked at 45 bytes a cell of the subdivision on a 6-D grid of 10^6 cells (85.8 M cells, 3.84 GB) — and at most
/// 2^28 (kDefaultMaxSkeletonCells).  A grid whose complex would not fit is refused before it is built, naming the
/// bound.
std::size_t default_skeleton_cells();

}  // namespace hsig::tasks
