#include "hsig/kernel/bit_vector.hpp"

#include <algorithm>

namespace hsig::kernel {

BitVector::BitVector(std::initializer_list<int> bits) {
  assign(bits.size(), false);
  std::size_t i = 0;
  for (int b : bits) (*this)[i++] = b != 0;
}

BitVector BitVector::from_bytes(const std::vector<std::uint8_t>& bytes) {
  BitVector b(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i)
    if (bytes[i]) b.words_[i >> 6] |= std::uint64_t{1} << (i & 63);
  return b;
}

std::vector<std::uint8_t> BitVector::to_bytes() const {
  std::vector<std::uint8_t> out(size_);
  for (std::size_t i = 0; i < size_; ++i) out[i] = (*this)[i] ? 1 : 0;
  return out;
}

void BitVector::assign(std::size_t n, bool value) {
  size_ = n;
  words_.assign(n / 64 + 2, value ? ~std::uint64_t{0} : 0);  // one word past the last partial one (bits_from)
  clear_tail();
}

void BitVector::resize(std::size_t n, bool value) {
  const std::size_t old = size_;
  words_.resize(n / 64 + 2, 0);
  size_ = n;
  if (n > old) fill(old, n, value);
  clear_tail();
}

void BitVector::fill(std::size_t begin, std::size_t end, bool value) {
  // Whole words where the range covers them, bit by bit at its ends.
  while (begin < end && (begin & 63)) (*this)[begin++] = value;
  for (; begin + 64 <= end; begin += 64) words_[begin >> 6] = value ? ~std::uint64_t{0} : 0;
  while (begin < end) (*this)[begin++] = value;
}

std::size_t BitVector::count() const {
  std::size_t n = 0;
  for (std::uint64_t w : words_) n += static_cast<std::size_t>(__builtin_popcountll(w));
  return n;
}

void BitVector::clear_tail() {
  const std::size_t full = size_ / 64;
  if (size_ & 63) words_[full] &= (std::uint64_t{1} << (size_ & 63)) - 1;
  std::fill(words_.begin() + static_cast<std::ptrdiff_t>(full + ((size_ & 63) ? 1 : 0)), words_.end(), 0);
}

}  // namespace hsig::kernel
