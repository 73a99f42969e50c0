// The test program's global operator new, counting the bytes requested (allocation_counter.hpp); malloc does the
// allocating.  Left out under the sanitizers, which replace operator new themselves.
#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define HSIG_TEST_NO_COUNTER 1
#endif
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define HSIG_TEST_NO_COUNTER 1
#endif
#endif

namespace {
std::atomic<std::size_t> bytes{0};
}  // namespace

namespace hsig::test {
#ifdef HSIG_TEST_NO_COUNTER
bool allocation_counting_available() { return false; }
#else
bool allocation_counting_available() { return true; }
#endif
std::size_t allocated_bytes() { return bytes.load(std::memory_order_relaxed); }
}  // namespace hsig::test

#ifndef HSIG_TEST_NO_COUNTER
void* operator new(std::size_t n) {
  bytes.fetch_add(n, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  bytes.fetch_add(n, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
#endif
