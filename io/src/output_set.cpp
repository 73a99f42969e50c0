#include "hsig/io/output_set.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>

#include "hsig/io/detail/fd_io.hpp"
#include "hsig/kernel/errors.hpp"

namespace fs = std::filesystem;

namespace hsig::io {

namespace {

using kernel::InputError;

// Temporary files in flight, removed by the signal handler: fixed storage, since a handler may not allocate.
constexpr int kMaxPending = 16;
constexpr std::size_t kMaxPath = 4096;
char g_pending[kMaxPending][kMaxPath];
volatile std::sig_atomic_t g_pending_count = 0;

extern "C" void remove_pending_and_reraise(int sig) {
  for (int i = 0; i < g_pending_count; ++i) ::unlink(g_pending[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

struct PendingGuard {
  PendingGuard() {
    for (int s : {SIGINT, SIGTERM, SIGHUP}) old_[n_++] = {s, std::signal(s, remove_pending_and_reraise)};
  }
  ~PendingGuard() {
    g_pending_count = 0;
    for (int i = 0; i < n_; ++i) std::signal(old_[i].first, old_[i].second);
  }
  std::pair<int, void (*)(int)> old_[3];
  int n_ = 0;
};

// The file a path finally names: symlinks followed (relative ones against their own folder).
std::string resolve_links(const std::string& path) {
  fs::path p = path;
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p.string();
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) throw InputError(path + ": cannot read the symbolic link: " + ec.message());
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  throw InputError(path + ": too many levels of symbolic links");
}

}  // namespace

void OutputSet::add(const std::string& path, std::string content) {
  if (path.empty()) throw InputError("an output path is empty");
  // /dev/null may take any number of outputs (a shell user discards several at once); any other file only one.
  for (const auto& f : files_)
    if (f.first == path && path != "/dev/null")
      throw InputError(path + ": the same file is given for two outputs");
  std::error_code ec;
  if (path != "-" && fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a file to write");
  files_.emplace_back(path, std::move(content));
}

void OutputSet::commit() {
  struct Job {
    std::string shown, target, tmp;
    const std::string* content;
    bool direct;  // device, FIFO or standard output: written as is
  };
  std::vector<Job> jobs;
  for (const auto& [path, content] : files_) {
    Job j{path, path, "", &content, path == "-"};
    if (!j.direct) {
      // stat() follows every link as open() will, the kernel's own too (/dev/stdout -> /proc/self/fd/1 -> a pipe,
      // whose link text names no file): a device, FIFO or socket is written through the path as given.
      struct stat st {};
      if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file to write");
        j.direct = true;
      } else {
        j.target = resolve_links(path);
      }
    }
    jobs.push_back(std::move(j));
  }
  if (static_cast<int>(jobs.size()) > kMaxPending) throw InputError("too many output files for one command");
  const mode_t mask = ::umask(0);
  ::umask(mask);
  PendingGuard guard;
  auto cleanup = [&] {
    for (const auto& j : jobs)
      if (!j.tmp.empty()) ::unlink(j.tmp.c_str());
  };
  for (auto& j : jobs) {
    if (j.direct) continue;
    const fs::path t(j.target);
    const std::string dir = t.parent_path().empty() ? "." : t.parent_path().string();
    std::string tmpl = dir + "/." + t.filename().string() + ".hsig-XXXXXX";
    if (tmpl.size() >= kMaxPath) {
      cleanup();
      throw InputError(j.shown + ": the path is too long");
    }
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    const int fd = ::mkstemp(buf.data());
    if (fd < 0) {
      const std::string why = std::strerror(errno);
      cleanup();
      throw InputError(j.shown + ": cannot write here: " + why);
    }
    j.tmp = buf.data();
    std::strcpy(g_pending[g_pending_count], j.tmp.c_str());
    g_pending_count = g_pending_count + 1;
    // The permissions the file would get from a plain open, or those of the file it replaces.
    struct stat old {};
    ::fchmod(fd, ::stat(j.target.c_str(), &old) == 0 ? (old.st_mode & 07777) : (0666 & ~mask));
    const bool ok = detail::write_all(fd, j.content->data(), j.content->size()) && ::fsync(fd) == 0;
    const std::string why = ok ? "" : std::strerror(errno);
    if (::close(fd) != 0 || !ok) {
      cleanup();
      throw InputError(j.shown + ": write failed: " + (why.empty() ? "close failed" : why));
    }
  }
  // Devices, FIFOs and standard output next, while every file is still a temporary one: a write that fails there
  // (/dev/full, a closed pipe) leaves no file behind.  Only then are the files moved into place.
  for (const auto& j : jobs) {
    if (!j.direct) continue;
    if (j.target == "-") {
      std::cout << *j.content << std::flush;
      if (!std::cout) {
        cleanup();
        throw InputError("standard output: write failed");
      }
      continue;
    }
    const int fd = ::open(j.target.c_str(), O_WRONLY | O_NOCTTY);
    if (fd < 0) {
      const std::string why = std::strerror(errno);
      cleanup();
      throw InputError(j.shown + ": cannot open for writing: " + why);
    }
    const bool ok = detail::write_all(fd, j.content->data(), j.content->size());
    const std::string why = ok ? "" : std::strerror(errno);
    ::close(fd);
    if (!ok) {
      cleanup();
      throw InputError(j.shown + ": write failed: " + why);
    }
  }
  // The files into place, all or none: each existing target is first moved aside (an immutable or undeletable one
  // fails here, before any target changed), then each finished file moved in; a failure puts the old files back.
  std::vector<std::pair<std::string, std::string>> aside;  // (backup, target)
  std::vector<std::string> placed;
  auto restore = [&] {
    for (const auto& t : placed) ::unlink(t.c_str());
    for (const auto& [backup, target] : aside) std::rename(backup.c_str(), target.c_str());
  };
  for (auto& j : jobs) {
    if (j.direct) continue;
    struct stat st {};
    if (::lstat(j.target.c_str(), &st) != 0) continue;
    const std::string backup = j.tmp + "-old";
    if (std::rename(j.target.c_str(), backup.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      restore();
      cleanup();
      throw InputError(j.shown + ": cannot replace the file: " + why);
    }
    aside.emplace_back(backup, j.target);
  }
  for (auto& j : jobs) {
    if (j.direct) continue;
    if (std::rename(j.tmp.c_str(), j.target.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      restore();
      cleanup();
      throw InputError(j.shown + ": cannot move the finished file into place: " + why);
    }
    placed.push_back(j.target);
    j.tmp.clear();
  }
  for (const auto& a : aside) ::unlink(a.first.c_str());
  files_.clear();
}

void write_output(const std::string& path, const std::string& content) {
  OutputSet s;
  s.add(path, content);
  s.commit();
}

}  // namespace hsig::io
