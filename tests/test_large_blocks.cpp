// The hsig program's large-block operator new (tools/cli/large_blocks.cpp), linked into this test program alone: blocks
// of every size keep their contents, alignment and independence across threads; large ones start 64 bytes into a
// huge-page-aligned mapping; freeing returns them; and a full registry falls back to malloc.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <random>
#include <thread>
#include <vector>

namespace {

bool allocator_replaced() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
  return false;
#else
  return true;
#endif
#else
  return true;
#endif
}

TEST(LargeBlocks, LargeBlocksSitOnHugePageBoundaries) {
  if (!allocator_replaced()) GTEST_SKIP() << "sanitizer builds keep the sanitizer's allocator";
  for (const std::size_t n : {std::size_t{1} << 20, (std::size_t{3} << 20) + 17, std::size_t{64} << 20}) {
    std::unique_ptr<std::uint8_t[]> p(new std::uint8_t[n]);
    const auto a = reinterpret_cast<std::uintptr_t>(p.get());
    EXPECT_EQ(a % (std::size_t{2} << 20), 64u) << n;
    p[0] = 1;
    p[n - 1] = 2;  // the whole block is mapped
    EXPECT_EQ(p[0] + p[n - 1], 3);
  }
  std::unique_ptr<std::uint8_t[]> small(new std::uint8_t[1000]);
  EXPECT_NE(reinterpret_cast<std::uintptr_t>(small.get()) % (std::size_t{2} << 20), 64u);  // from malloc
}

TEST(LargeBlocks, ContentsSurviveMixedSizesOnFourThreads) {
  auto work = [](unsigned seed, bool* ok) {
    std::mt19937 rng(seed);
    std::vector<std::vector<std::uint32_t>> live;
    for (int step = 0; step < 400; ++step) {
      if (live.size() > 12 || (rng() % 3 == 0 && !live.empty())) {
        const std::size_t i = rng() % live.size();
        for (std::size_t k = 0; k < live[i].size(); k += 4099)
          if (live[i][k] != static_cast<std::uint32_t>(k ^ live[i].size())) *ok = false;
        live.erase(live.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        // Sizes on both sides of the 1 MiB threshold, and vectors grown through it by doubling.
        const std::size_t n = (rng() % 2 ? 1 + rng() % 300000 : 1 + rng() % 3000000);
        std::vector<std::uint32_t> v;
        if (rng() % 2)
          v.resize(n);
        else
          for (std::size_t k = 0; k < n; ++k) v.push_back(0);
        for (std::size_t k = 0; k < v.size(); k += 4099) v[k] = static_cast<std::uint32_t>(k ^ v.size());
        live.push_back(std::move(v));
      }
    }
  };
  bool ok[4] = {true, true, true, true};
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < 4; ++t) threads.emplace_back(work, 100 + t, &ok[t]);
  for (auto& t : threads) t.join();
  for (bool b : ok) EXPECT_TRUE(b);
}

TEST(LargeBlocks, MoreLiveBlocksThanTheRegistryHoldsFallBackToMalloc) {
  // 1100 live blocks of 1 MiB (the registry tracks 1024): all usable, all freed.
  std::vector<std::unique_ptr<std::uint8_t[]>> blocks;
  for (int i = 0; i < 1100; ++i) {
    blocks.emplace_back(new std::uint8_t[std::size_t{1} << 20]);
    blocks.back()[0] = static_cast<std::uint8_t>(i);
    blocks.back()[(std::size_t{1} << 20) - 1] = static_cast<std::uint8_t>(i);
  }
  std::size_t on_huge_pages = 0;
  for (int i = 0; i < 1100; ++i) {
    EXPECT_EQ(blocks[i][0], static_cast<std::uint8_t>(i));
    on_huge_pages += reinterpret_cast<std::uintptr_t>(blocks[i].get()) % (std::size_t{2} << 20) == 64;
  }
  if (allocator_replaced()) {
    EXPECT_EQ(on_huge_pages, 1024u);
  }
  blocks.clear();
  // Freed: the registry takes new large blocks again.
  std::unique_ptr<std::uint8_t[]> again(new std::uint8_t[std::size_t{2} << 20]);
  if (allocator_replaced()) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(again.get()) % (std::size_t{2} << 20), 64u);
  }
}

}  // namespace
