// All the output files of one command, written together only after everything has succeeded: each regular file
// through a temporary file beside its target and a rename (all or nothing), symlinks written through to their
// targets, devices and FIFOs written directly, "-" standard output.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hsig::io {

/// The outputs of one command, queued by add() and written together by commit().
class OutputSet {
 public:
  /// Queues `content` for `path` ("-": standard output).  Throws kernel::InputError when the same path is queued
  /// twice, or when the path is a directory.
  void add(const std::string& path, std::string content);
  /// True when nothing is queued.
  bool empty() const { return files_.empty(); }
  /// Writes every queued file: first all temporary files, then devices, FIFOs and standard output, then the renames
  /// of the temporary files into place — a failure up to the renames removes the temporary files and throws
  /// kernel::InputError naming the path, with no file touched (/dev/full, a closed pipe, a full disk).  The
  /// temporary files are removed if the process is interrupted (SIGINT, SIGTERM, SIGHUP) meanwhile.
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

/// One file written the same way (an OutputSet of one).
void write_output(const std::string& path, const std::string& content);

}  // namespace hsig::io
