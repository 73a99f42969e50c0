#include "hsig/io/detail/child_process.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>

// AddressSanitizer reserves terabytes of address space: an address-space limit on the child would break it.
#if defined(__SANITIZE_ADDRESS__)
#define HSIG_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HSIG_ASAN 1
#endif
#endif

namespace hsig::io::detail {

std::string run_in_child(const std::function<void(int)>& work, const std::function<bool(int)>& receive,
                         const ChildLimits& limits) {
  int fds[2];
  if (::pipe(fds) != 0) return std::string("cannot start the reader: ") + std::strerror(errno);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return std::string("cannot start the reader: ") + std::strerror(errno);
  }
  if (pid == 0) {
    ::close(fds[0]);
#ifndef HSIG_ASAN
    rlimit mem{static_cast<rlim_t>(limits.memory_bytes), static_cast<rlim_t>(limits.memory_bytes)};
    ::setrlimit(RLIMIT_AS, &mem);
#endif
    ::alarm(static_cast<unsigned>(std::max(1.0, std::ceil(limits.seconds))));
    work(fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);
  const bool complete = receive(fds[0]);
  ::close(fds[0]);
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(st)) {
    const int sig = WTERMSIG(st);
    if (sig == SIGALRM) return "took longer than " + std::to_string(static_cast<long>(limits.seconds)) + " s";
    return "failed on this file (signal " + std::to_string(sig) +
           (sig == SIGSEGV || sig == SIGABRT || sig == SIGBUS ? ", a malformed file" : "") + ")";
  }
  if (!complete) return "stopped early (out of memory?)";
  return "";
}

}  // namespace hsig::io::detail
