// Fixed-size chunks of an index range run on a few threads: the chunks, not the threads, decide what is summed
// together, so results that are merged in chunk order do not depend on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace hsig::kernel::detail {

/// The thread count to use for a request of `threads` (0: every core the machine reports, at least 1).
inline int resolve_threads(int threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw ? static_cast<int>(hw) : 1;
}

/// Calls work(chunk, begin, end) for the chunks [k * chunk_size, min(n, (k + 1) * chunk_size)) of [0, n), on up to
/// `threads` threads taking chunks in turn.  The exception of the lowest-numbered chunk that threw, if any, is
/// rethrown once all threads have stopped (the others stop taking chunks after the first exception).
template <class Work>
void for_each_chunk(std::size_t n, std::size_t chunk_size, int threads, Work&& work) {
  const std::size_t chunks = (n + chunk_size - 1) / chunk_size;
  const int t = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), chunks));
  std::vector<std::exception_ptr> errors(chunks);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  auto run = [&] {
    for (;;) {
      if (failed.load(std::memory_order_relaxed)) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= chunks) return;
      try {
        work(k, k * chunk_size, std::min(n, (k + 1) * chunk_size));
      } catch (...) {
        errors[k] = std::current_exception();
        failed = true;
      }
    }
  };
  if (t <= 1) {
    run();
  } else {
    std::vector<std::thread> pool;
    for (int i = 1; i < t; ++i) pool.emplace_back(run);
    run();
    for (auto& th : pool) th.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace hsig::kernel::detail
