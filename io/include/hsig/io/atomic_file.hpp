// Writes an output file all-or-nothing: content goes to a temporary file beside the target, renamed on success.
#pragma once

#include <string>

namespace hsig::io {

// Throws std::runtime_error naming the path when the file cannot be written.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace hsig::io
