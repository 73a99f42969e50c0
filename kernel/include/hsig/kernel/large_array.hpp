// An allocator for the engine's large flat arrays (cubical complexes, search states, per-cell tables): requests of
// 4 MiB and more are mapped 2 MiB-aligned and advised for transparent huge pages on Linux, so that filling a fresh
// array of hundreds of MB takes 512 times fewer page faults and reading it scattered fewer TLB misses; smaller ones
// go to operator new.  The hsig program does the same for every large block by replacing operator new
// (tools/cli/large_blocks.cpp), which a library must not do: this allocator gives the libraries' own large arrays those
// pages in any program that links them (users' experiments, the benchmarks).  Also: a prefetch hint for reads
// scattered over such arrays.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hsig::kernel {

/// Starts fetching the cache line of `p` for a read soon (a hint: no effect on results; nothing where the compiler
/// has no prefetch builtin).
inline void prefetch(const void* p) {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

/// A std::allocator replacement (stateless, all instances equal) for large arrays, as described above.
template <class T>
struct LargeArrayAllocator {
  /// The element type.
  using value_type = T;
  /// The huge page size: large buffers start on a multiple of it.
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;
  /// The request size (bytes) from which pages are mapped and advised.
  static constexpr std::size_t kThreshold = std::size_t{4} << 20;

  LargeArrayAllocator() = default;
  /// Rebinding keeps nothing: the allocator has no state.
  template <class U>
  LargeArrayAllocator(const LargeArrayAllocator<U>&) noexcept {}  // NOLINT: converting, as std::allocator's

  /// Room for n objects; throws std::bad_array_new_length past the address space, std::bad_alloc when out of memory.
  T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T) - kHugePage) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__)
    if (bytes >= kThreshold) {
      // Map one huge page more than needed, then unmap the unaligned head and the tail past the rounded length.
      const std::size_t length = mapped_length(bytes);
      void* raw = mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (raw == MAP_FAILED) throw std::bad_alloc();
      const auto begin = reinterpret_cast<std::uintptr_t>(raw);
      const std::uintptr_t aligned = (begin + kHugePage - 1) & ~(std::uintptr_t{kHugePage} - 1);
      if (aligned > begin) munmap(raw, aligned - begin);
      const std::uintptr_t end = begin + length + kHugePage, used = aligned + length;
      if (end > used) munmap(reinterpret_cast<void*>(used), end - used);
      madvise(reinterpret_cast<void*>(aligned), length, MADV_HUGEPAGE);  // advice only: failure leaves small pages
      return reinterpret_cast<T*>(aligned);
    }
#endif
    return static_cast<T*>(::operator new(bytes));
  }
  /// Returns the room of allocate(n).
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__)
    if (bytes >= kThreshold) {
      munmap(p, mapped_length(bytes));
      return;
    }
#endif
    ::operator delete(p);
  }
  /// All instances are interchangeable.
  friend bool operator==(const LargeArrayAllocator&, const LargeArrayAllocator&) { return true; }
  /// All instances are interchangeable.
  friend bool operator!=(const LargeArrayAllocator&, const LargeArrayAllocator&) { return false; }

 private:
  static std::size_t mapped_length(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }
};

/// A std::vector whose large buffers come from LargeArrayAllocator.
template <class T>
using LargeArray = std::vector<T, LargeArrayAllocator<T>>;

}  // namespace hsig::kernel
