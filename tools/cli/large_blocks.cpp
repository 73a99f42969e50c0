// The hsig program's operator new for large blocks: from 1 MiB up, a block is its own mapping advised onto
// transparent huge pages (madvise MADV_HUGEPAGE, the system's "madvise" THP mode).  On virtual machines the first
// touch of each 4 KiB page is a costly fault; the command's big arrays (segments, boxes, trees, search states)
// are written once right after they are allocated, so 2 MiB pages take most of that cost away (the glove's
// certified linking matrix on 2 threads: 176 -> 125 ms).  Smaller blocks go to malloc as before.  Only the
// program links this file, not the libraries; sanitizer builds keep their own allocator.
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define HSIG_KEEP_ALLOCATOR 1
#endif
#endif
#ifndef HSIG_KEEP_ALLOCATOR
#include <sys/mman.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kThreshold = std::size_t{1} << 20;
constexpr std::size_t kHeader = 64;  // before the user's block: keeps 16-byte (and cache-line) alignment
constexpr int kMaxBlocks = 1024;     // live large blocks tracked; beyond it, large blocks come from malloc

// The live large blocks: the user pointer, the mapping and its length.  Few and long-lived, so a small array
// under a mutex; operator delete looks here only for pointers inside the address range large blocks have used.
struct Block {
  void* user;
  void* base;
  std::size_t length;
};
std::mutex registry_mutex;
Block registry[kMaxBlocks];
int registry_count = 0;
std::atomic<std::uintptr_t> range_lo{UINTPTR_MAX}, range_hi{0};

void* allocate_large(std::size_t n) {
  // A mapping of whole huge pages with one spare, so that the block can start on a huge-page boundary.
  const std::size_t length = (n + kHeader + kHugePage - 1) / kHugePage * kHugePage + kHugePage;
  void* map = ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (map == MAP_FAILED) return nullptr;
  const auto m = reinterpret_cast<std::uintptr_t>(map);
  const std::uintptr_t aligned = (m + kHugePage - 1) / kHugePage * kHugePage;
  // Give back the unaligned head and the spare tail.
  if (aligned > m) ::munmap(map, aligned - m);
  const std::size_t used = (n + kHeader + kHugePage - 1) / kHugePage * kHugePage;
  const std::uintptr_t end = m + length, used_end = aligned + used;
  if (end > used_end) ::munmap(reinterpret_cast<void*>(used_end), end - used_end);
  void* base = reinterpret_cast<void*>(aligned);
  ::madvise(base, used, MADV_HUGEPAGE);  // advice only: without THP the block is ordinary pages
  void* user = reinterpret_cast<void*>(aligned + kHeader);
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    if (registry_count == kMaxBlocks) {
      ::munmap(base, used);
      return nullptr;
    }
    registry[registry_count++] = {user, base, used};
    std::uintptr_t lo = range_lo.load(), hi = range_hi.load();
    if (aligned < lo) range_lo.store(aligned);
    if (used_end > hi) range_hi.store(used_end);
  }
  return user;
}

// True (and the block unmapped) when p is a live large block.
bool release_large(void* p) {
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  if (a < range_lo.load(std::memory_order_relaxed) || a >= range_hi.load(std::memory_order_relaxed)) return false;
  Block b{nullptr, nullptr, 0};
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    for (int i = 0; i < registry_count; ++i)
      if (registry[i].user == p) {
        b = registry[i];
        registry[i] = registry[--registry_count];
        break;
      }
  }
  if (!b.user) return false;
  ::munmap(b.base, b.length);
  return true;
}

void* allocate(std::size_t n) {
  if (n >= kThreshold)
    if (void* p = allocate_large(n)) return p;
  return std::malloc(n ? n : 1);
}

void release(void* p) {
  if (p && !release_large(p)) std::free(p);
}

}  // namespace

void* operator new(std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }

#endif
#endif
