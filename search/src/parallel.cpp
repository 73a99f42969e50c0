#include "hsig/search/detail/parallel.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hsig::search::detail {

void parallel_for_chunks(std::size_t n, int threads, const std::function<void(std::size_t, std::size_t)>& f) {
  if (threads <= 1 || n < 2) {
    f(0, n);
    return;
  }
  const std::size_t t = std::min<std::size_t>(static_cast<std::size_t>(threads), n);
  std::vector<std::thread> pool;
  std::exception_ptr error;
  std::mutex m;
  for (std::size_t i = 0; i < t; ++i)
    pool.emplace_back([&, i] {
      try {
        f(n * i / t, n * (i + 1) / t);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
      }
    });
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace hsig::search::detail
