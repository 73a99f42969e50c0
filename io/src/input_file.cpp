#include "hsig/io/detail/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <vector>

#include "hsig/kernel/errors.hpp"

namespace hsig::io::detail {

using kernel::InputError;

InputFile::InputFile(const std::string& path, bool binary) : path_(path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": cannot open: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file");
  regular_ = S_ISREG(st.st_mode);
  size_ = regular_ ? static_cast<std::uint64_t>(st.st_size) : 0;
  if (size_ > kMaxFileBytes)
    throw InputError(path + ": " + std::to_string(size_) + " bytes, more than the " + std::to_string(kMaxFileBytes) +
                     "-byte limit for input files");
  in_.open(path, binary ? std::ios::in | std::ios::binary : std::ios::in);
  if (!in_) throw InputError(path + ": cannot open: " + std::strerror(errno));
}

std::uint64_t InputFile::remaining() {
  if (!regular_) return kMaxFileBytes;
  const auto pos = in_.tellg();
  if (pos < 0) return 0;
  const auto p = static_cast<std::uint64_t>(pos);
  return p >= size_ ? 0 : size_ - p;
}

bool InputFile::next_line(std::string& line) {
  line.clear();
  if (!in_) return false;
  char buf[4096];
  bool any = false;
  while (true) {
    in_.getline(buf, sizeof buf);
    const std::streamsize got = in_.gcount();
    // A read error (EIO, a file that cannot be read) sets badbit: it would repeat on every retry, so it ends here.
    if (in_.bad()) read_error();
    if (in_.eof()) {
      line.append(buf, static_cast<std::size_t>(got));
      any = any || got > 0;
      break;
    }
    if (in_.fail()) {  // the buffer filled before a newline: keep going
      if (got == 0) read_error();  // failed without reading anything: not a full buffer
      line.append(buf, static_cast<std::size_t>(got));
      in_.clear();
      any = true;
    } else {
      line.append(buf, static_cast<std::size_t>(got > 0 ? got - 1 : 0));  // gcount counts the newline
      any = true;
      break;
    }
    if (line.size() > kMaxLineBytes)
      throw InputError(path_ + ": line " + std::to_string(line_ + 1) + ": a line longer than " +
                       std::to_string(kMaxLineBytes) + " bytes (not a text file of this kind?)");
  }
  if (line.size() > kMaxLineBytes)
    throw InputError(path_ + ": line " + std::to_string(line_ + 1) + ": a line longer than " +
                     std::to_string(kMaxLineBytes) + " bytes (not a text file of this kind?)");
  if (!any) return false;
  ++line_;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

void InputFile::read_error() const {
  const int e = errno;
  throw InputError(path_ + ": line " + std::to_string(line_ + 1) + ": read error" +
                   (e ? std::string(": ") + std::strerror(e) : std::string()));
}

std::string InputFile::where() const { return path_ + ": line " + std::to_string(line_) + ": "; }

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> w;
  std::istringstream ss(line);
  std::string t;
  while (ss >> t) w.push_back(t);
  return w;
}

std::string InputFile::read_all(std::size_t limit, const std::function<void(const std::string&)>& first_block) {
  if (regular_ && size_ > limit)
    throw InputError(path_ + ": " + std::to_string(size_) + " bytes, more than the " + std::to_string(limit) +
                     "-byte limit for this kind of file");
  std::string s;
  if (regular_) s.reserve(static_cast<std::size_t>(size_));
  std::vector<char> buf(1 << 16);
  while (in_) {
    errno = 0;
    in_.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    if (in_.bad()) throw InputError(path_ + ": read error" + (errno ? std::string(": ") + std::strerror(errno) : ""));
    s.append(buf.data(), static_cast<std::size_t>(in_.gcount()));
    if (first_block && s.size() == static_cast<std::size_t>(in_.gcount())) first_block(s);
    if (s.size() > limit)
      throw InputError(path_ + ": more than the " + std::to_string(limit) + "-byte limit for this kind of file");
  }
  if (in_.bad()) throw InputError(path_ + ": read error");
  return s;
}

}  // namespace hsig::io::detail
