// Whole reads and writes on file descriptors (internal), retrying after EINTR: the pipes of the sandboxed readers
// and the output files of OutputSet.
#pragma once

#include <cstddef>

namespace hsig::io::detail {

/// Writes or reads exactly n bytes; false on an error or an early end of the data.
bool write_all(int fd, const void* data, std::size_t n);
bool read_all(int fd, void* data, std::size_t n);

}  // namespace hsig::io::detail
