// A packed vector of bits, the occupancy of D-dimensional grids: a bit per cell (a 256^3 grid in 2 MiB, not 16), and
// any run of up to 57 consecutive bits read by one load, which is how the grid spaces test a cell's neighbours.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <vector>

namespace hsig::kernel {

/// A vector of bits, 64 to a word (bit i is bit i % 64 of word i / 64), with the parts of std::vector's interface
/// grids use.  One zero word past the last keeps bits_from() inside the allocation; bits past size() are always 0.
class BitVector {
 public:
  /// A writable bit, as std::vector<bool>'s.
  class reference {
   public:
    /// The bit of `word` that `mask` selects.
    reference(std::uint64_t* word, std::uint64_t mask) : word_(word), mask_(mask) {}
    /// A copy refers to the same bit.
    reference(const reference&) = default;
    /// The bit's value.
    operator bool() const { return (*word_ & mask_) != 0; }  // NOLINT: a bit converts like a bool
    /// Sets the bit to `v`.
    reference& operator=(bool v) {
      *word_ = v ? (*word_ | mask_) : (*word_ & ~mask_);
      return *this;
    }
    /// Sets the bit to the other bit's value (not the reference: as std::vector<bool>'s).
    reference& operator=(const reference& other) { return *this = static_cast<bool>(other); }

   private:
    std::uint64_t* word_;
    std::uint64_t mask_;
  };

  BitVector() = default;
  /// n bits, each `value`.
  explicit BitVector(std::size_t n, bool value = false) { assign(n, value); }
  /// The bits listed (non-zero: 1), as std::vector's list constructor: `occupied = {1, 0, 1}`.
  BitVector(std::initializer_list<int> bits);
  /// The bits of a byte per bit (non-zero: 1).
  static BitVector from_bytes(const std::vector<std::uint8_t>& bytes);
  /// A byte per bit, 0 or 1.
  std::vector<std::uint8_t> to_bytes() const;

  std::size_t size() const { return size_; }                                   ///< number of bits
  bool empty() const { return size_ == 0; }                                    ///< no bits
  std::size_t bytes() const { return words_.size() * sizeof(std::uint64_t); }  ///< memory held
  /// n bits, each `value`.
  void assign(std::size_t n, bool value);
  /// n bits: the first min(n, size()) kept, new ones `value`.
  void resize(std::size_t n, bool value = false);
  /// Bits [begin, end) set to `value` (begin <= end <= size()).
  void fill(std::size_t begin, std::size_t end, bool value);

  /// Bit i (i < size()).
  bool operator[](std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1u; }
  /// Bit i, writable (i < size()).
  reference operator[](std::size_t i) { return {&words_[i >> 6], std::uint64_t{1} << (i & 63)}; }

  /// Bits i, i + 1, ... in the low bits of the result, bit i lowest: 57 bits or more (as many as lie before the end,
  /// 0 past it); i < size().  One unaligned load: the words' bytes, little-endian, form one stream of bits.
  std::uint64_t bits_from(std::size_t i) const {
    std::uint64_t w;
    std::memcpy(&w, reinterpret_cast<const unsigned char*>(words_.data()) + (i >> 3), sizeof w);
    return w >> (i & 7);
  }

  /// The number of bits set.
  std::size_t count() const;
  /// Same size and bits.
  bool operator==(const BitVector& o) const { return size_ == o.size_ && words_ == o.words_; }
  bool operator!=(const BitVector& o) const { return !(*this == o); }  ///< size or a bit differs

 private:
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "bits_from reads the words' bytes as one bit stream");
  void clear_tail();  // bits past size_ to 0
  std::vector<std::uint64_t> words_;
  std::size_t size_ = 0;
};

}  // namespace hsig::kernel
