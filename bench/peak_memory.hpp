// Peak memory of one benchmark run, measured in a forked child (shared by the benchmarks).
#pragma once

#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace hsig::bench {

// A field of /proc/self/status in kB (VmRSS, VmHWM), or -1.
inline long status_kb(const char* field) {
  long kb = -1;
  if (FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    const std::size_t n = std::strlen(field);
    while (std::fgets(line, sizeof line, f))
      if (std::strncmp(line, field, n) == 0 && line[n] == ':') {
        kb = std::strtol(line + n + 1, nullptr, 10);
        break;
      }
    std::fclose(f);
  }
  return kb;
}

// The memory `run` adds at its peak, in MB: run once in a forked child that first returns its free heap to the
// system (malloc_trim) and resets its peak resident set (/proc/self/clear_refs, "5"), so that the peak it reaches
// less its resident set before the run is what the run allocated and touched — pages the benchmark's earlier
// iterations left resident cannot hide it.  -1 where the kernel does not allow the reset.
template <class F>
double peak_extra_mb(F&& run) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    malloc_trim(0);
    double mb = -1;
    if (FILE* c = std::fopen("/proc/self/clear_refs", "w")) {
      const bool reset = std::fputs("5", c) >= 0;
      if (std::fclose(c) == 0 && reset) {
        const long before = status_kb("VmRSS");
        run();
        const long peak = status_kb("VmHWM");
        if (before >= 0 && peak >= 0) mb = std::max(0L, peak - before) / 1024.0;
      }
    }
    if (write(fds[1], &mb, sizeof mb) != static_cast<ssize_t>(sizeof mb)) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  double mb = -1;
  if (pid < 0 || read(fds[0], &mb, sizeof mb) != static_cast<ssize_t>(sizeof mb)) mb = -1;
  close(fds[0]);
  int status = 0;
  if (pid > 0) waitpid(pid, &status, 0);
  return mb;
}

}  // namespace hsig::bench
