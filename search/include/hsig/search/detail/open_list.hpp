// The lifted search's open lists (internal): a 4-ary heap and a monotone radix queue over 16-byte entries.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "hsig/kernel/large_array.hpp"

namespace hsig::search::detail {

// Binary min-heap would do; a 4-ary heap halves its depth, and 16-byte entries keep four children in one cache
// line.  Entries order by f, then larger g (deeper first), then older node: a total order.
struct OpenEntry {
  double f;
  float g;  // tie-break only; the node holds the exact g
  std::uint32_t node;
};
inline bool open_before(const OpenEntry& a, const OpenEntry& b) {
  if (a.f != b.f) return a.f < b.f;
  if (a.g != b.g) return a.g > b.g;
  return a.node < b.node;
}
class HeapOpenList {
 public:
  bool empty() const { return h_.empty(); }
  std::size_t size() const { return h_.size(); }
  const OpenEntry& top() const { return h_.front(); }
  void push(const OpenEntry& e) {
    std::size_t i = h_.size();
    h_.push_back(e);
    while (i > 0) {
      const std::size_t p = (i - 1) / 4;
      if (!open_before(e, h_[p])) break;
      h_[i] = h_[p];
      i = p;
    }
    h_[i] = e;
  }
  void pop() {
    const OpenEntry last = h_.back();
    h_.pop_back();
    if (h_.empty()) return;
    const std::size_t n = h_.size();
    std::size_t i = 0;
    while (true) {
      const std::size_t c = 4 * i + 1;
      if (c >= n) break;
      std::size_t best = c;
      const std::size_t e = std::min(c + 4, n);
      for (std::size_t j = c + 1; j < e; ++j)
        if (open_before(h_[j], h_[best])) best = j;
      if (!open_before(h_[best], last)) break;
      h_[i] = h_[best];
      i = best;
    }
    h_[i] = last;
  }

 private:
  kernel::LargeArray<OpenEntry> h_;
};
// Monotone radix queue on the bit patterns of non-negative f (ordered like the doubles): an entry lives in the
// bucket of the highest bit where its key differs from the last popped minimum, so pushes are appends and a pop
// redistributes one bucket.  Keys below the last minimum (rounding in g + h, at the ulp level for a consistent
// heuristic) are taken as equal to it.  Equal keys pop newest first: the deeper state, as the heap's tie-break.
class RadixOpenList {
 public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  void push(const OpenEntry& e) {
    std::uint64_t k = key(e.f);
    if (k < last_) k = last_;
    buckets_[bucket(k)].push_back({k, e.node, e.g});
    ++size_;
  }
  // The minimum entry (call only when not empty); pop() removes it.
  OpenEntry top() {
    settle();
    const Item& it = buckets_[0].back();
    double f;
    std::memcpy(&f, &it.key, sizeof f);
    return {f, it.g, it.node};
  }
  void pop() {
    settle();
    buckets_[0].pop_back();
    --size_;
  }
  // Empties the list and keeps its buckets' capacity, for repeated short searches.
  void clear() {
    for (auto& b : buckets_) b.clear();
    last_ = 0;
    size_ = 0;
  }

 private:
  struct Item {
    std::uint64_t key;
    std::uint32_t node;
    float g;
  };
  static std::uint64_t key(double f) {
    std::uint64_t k;
    f = f > 0 ? f : 0.0;  // also maps -0.0 to +0.0
    std::memcpy(&k, &f, sizeof k);
    return k;
  }
  int bucket(std::uint64_t k) const { return k == last_ ? 0 : 64 - __builtin_clzll(k ^ last_); }
  void settle() {
    if (!buckets_[0].empty()) return;
    int i = 1;
    while (buckets_[i].empty()) ++i;
    std::uint64_t m = buckets_[i][0].key;
    for (const Item& it : buckets_[i]) m = std::min(m, it.key);
    last_ = m;
    kernel::LargeArray<Item> moving;
    moving.swap(buckets_[i]);
    for (const Item& it : moving) buckets_[bucket(it.key)].push_back(it);
    moving.clear();
    moving.swap(buckets_[i]);  // keep the capacity
  }
  kernel::LargeArray<Item> buckets_[65];
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

// One of the two open lists, chosen at run time.
class OpenList {
 public:
  explicit OpenList(bool radix) : radix_(radix) {}
  bool empty() const { return radix_ ? r_.empty() : h_.empty(); }
  std::size_t size() const { return radix_ ? r_.size() : h_.size(); }
  OpenEntry top() { return radix_ ? r_.top() : h_.top(); }
  void pop() { radix_ ? r_.pop() : h_.pop(); }
  void push(const OpenEntry& e) { radix_ ? r_.push(e) : h_.push(e); }

 private:
  bool radix_;
  RadixOpenList r_;
  HeapOpenList h_;
};
}  // namespace hsig::search::detail
