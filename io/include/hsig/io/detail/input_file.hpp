// Bounded reading of input files (internal): every reader opens through here, so that no read is unbounded — a
// line longer than a limit, a header word too long, a file that is a directory or larger than a limit is an
// InputError naming the file and the place, never a hang or an allocation of the declared size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace hsig::io::detail {

/// Limits shared by the readers (documented in docs/robustness.md).
constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;      ///< 1 MiB per text line
constexpr std::uint64_t kMaxFileBytes = std::uint64_t{4} << 30;  ///< 4 GiB per input file
constexpr std::size_t kMaxJsonBytes = std::size_t{1} << 30;      ///< 1 GiB per JSON document
constexpr std::size_t kMaxJsonDepth = 64;                        ///< nesting of JSON arrays and objects

/// The whitespace-separated words of a line of text.
std::vector<std::string> words(const std::string& line);

/// An input file opened for reading: refuses directories; knows the size of regular files (0 for streams such as
/// FIFOs and devices, which are read up to the same limits).
class InputFile {
 public:
  InputFile(const std::string& path, bool binary);
  std::ifstream& stream() { return in_; }
  const std::string& path() const { return path_; }
  bool regular() const { return regular_; }
  std::uint64_t size() const { return size_; }  ///< bytes, for regular files
  /// Bytes not yet read, for regular files (an upper bound for allocations from declared counts).
  std::uint64_t remaining();
  /// The next line without its end ("\n" or "\r\n"); false at the end of the file.  Throws InputError naming the
  /// line when it is longer than kMaxLineBytes.
  bool next_line(std::string& line);
  std::size_t line_number() const { return line_; }
  /// "path: line N: " for messages about the current line.
  std::string where() const;
  /// Reads the whole file (at most `limit` bytes, else InputError).  `first_block`, when given, sees the text read
  /// so far after the first block (64 KiB) and may throw: a device or FIFO that is not of the kind (/dev/zero as a
  /// .json) is refused then, not after `limit` bytes.
  std::string read_all(std::size_t limit, const std::function<void(const std::string&)>& first_block = {});

 private:
  [[noreturn]] void read_error() const;  // the read failed (badbit): InputError naming the file and the line
  std::string path_;
  std::ifstream in_;
  bool regular_ = false;
  std::uint64_t size_ = 0;
  std::size_t line_ = 0;
};

}  // namespace hsig::io::detail
