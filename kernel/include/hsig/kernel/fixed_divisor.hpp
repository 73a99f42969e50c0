// Division of 32-bit unsigned numbers by a divisor fixed in advance, by multiplications instead of a division
// instruction: the grids' heuristics split vertex ids into coordinates once per neighbour, where the divisions
// were most of the octile heuristic's cost.
#pragma once

#include <cstdint>

namespace hsig::kernel {

/// a / d and a % d for any a < 2^32 and a fixed d >= 1, exact, by the method of Lemire, Kaser and Kurz ("Faster
/// remainder by direct computation", 2019): with M = floor((2^64 - 1) / d) + 1, a / d is the high word of M a and
/// a % d the high word of (M a mod 2^64) d.  Falls back to the division instruction without 128-bit integers.
class FixedDivisor {
 public:
  /// Divides by d (d >= 1; 0 is taken as 1).
  explicit FixedDivisor(std::uint32_t d = 1) : d_(d ? d : 1), m_(~std::uint64_t{0} / d_ + 1) {}
  /// The divisor.
  std::uint32_t divisor() const { return d_; }
  /// a / d.
  std::uint32_t quotient(std::uint32_t a) const {
#if defined(__SIZEOF_INT128__)
    if (d_ == 1) return a;  // M wraps to 0 for d = 1
    return static_cast<std::uint32_t>((static_cast<Wide>(m_) * a) >> 64);
#else
    return a / d_;
#endif
  }
  /// a % d.
  std::uint32_t remainder(std::uint32_t a) const {
#if defined(__SIZEOF_INT128__)
    const std::uint64_t low = m_ * a;  // M a mod 2^64: the fraction a / d in 64 bits
    return static_cast<std::uint32_t>((static_cast<Wide>(low) * d_) >> 64);
#else
    return a % d_;
#endif
  }

 private:
#if defined(__SIZEOF_INT128__)
  __extension__ typedef unsigned __int128 Wide;  // __extension__: a GCC / Clang type, allowed under -Wpedantic
#endif
  std::uint32_t d_;
  std::uint64_t m_;
};

}  // namespace hsig::kernel
