// Storage of the lifted search's states (internal): an open-addressing hash of (vertex, signature) keys, and
// per-vertex chains of a vertex's first few states.
#pragma once

#include <cstdint>
#include <vector>

#include "hsig/kernel/large_array.hpp"

namespace hsig::search::detail {

// Open-addressing map from lifted state keys (vertex, signature) to node indices: one probe sequence in a flat
// array, no allocation per state (std::unordered_map spends most of the lifted search's time here).
class StateIndex {
 public:
  StateIndex() { rehash(1u << 12); }
  // The stored value for `key`, or 0xFFFFFFFF.
  std::uint32_t find(std::uint64_t key) const {
    for (std::size_t i = mix(key) & mask_;; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.value == kEmpty || s.key == key) return s.value;
    }
  }
  // Stores `value` for `key`, which is not stored yet.
  void insert(std::uint64_t key, std::uint32_t value) {
    if (2 * (size_ + 1) > slots_.size()) rehash(2 * slots_.size());
    std::size_t i = mix(key) & mask_;
    while (slots_[i].value != kEmpty) i = (i + 1) & mask_;
    slots_[i] = Slot{key, value};
    ++size_;
  }
  std::size_t bytes() const { return slots_.size() * sizeof(Slot); }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  struct Slot {
    std::uint64_t key;
    std::uint32_t value;
  };
  static std::size_t mix(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdull;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  void rehash(std::size_t n) {
    kernel::LargeArray<Slot> old;
    old.swap(slots_);
    slots_.assign(n, Slot{0, kEmpty});
    mask_ = n - 1;
    size_ = 0;
    for (const Slot& s : old)
      if (s.value != kEmpty) insert(s.key, s.value);
  }
  kernel::LargeArray<Slot> slots_;
  std::size_t mask_ = 0, size_ = 0;
};

// Lifted states stored per base vertex: head[v] starts a chain through the nodes of v's first kMaxChain states
// (newest first).  Neighbouring vertices have neighbouring heads, so a lookup touches one nearby word, then the
// nodes it needs anyway.  A vertex with more states (weak heuristics on many classes: dozens per vertex) puts the
// rest in a hash of (vertex, signature), so no lookup walks more than kMaxChain nodes.  Used when the Space
// tells its vertex count (the hash alone serves the others).
class VertexChains {
 public:
  explicit VertexChains(std::size_t n) : head_(n, kNone) {}
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  static constexpr unsigned kMaxChain = 6;
  std::uint32_t& head(std::uint32_t v) { return head_[v]; }
  std::uint32_t* heads() { return head_.data(); }  // head(v) is heads()[v]; the array never moves
  std::size_t bytes() const { return head_.size() * sizeof(std::uint32_t); }

 private:
  kernel::LargeArray<std::uint32_t> head_;  // a chain's length is counted by the lookup that walks it
};

}  // namespace hsig::search::detail
