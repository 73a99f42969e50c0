// Division of 32-bit cell indices by a fixed axis length with one multiply-high instead of a division, one per axis
// of a grid: how the grid spaces turn a vertex into a cell on every expansion and every geometric heuristic call.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hsig/kernel/errors.hpp"
#include "hsig/kernel/grid.hpp"

namespace hsig::kernel {

/// a / d and a % d for any 32-bit a and a fixed 32-bit d >= 1.  The quotient is the high word of a * m with
/// m = ceil(2^64 / d) (Lemire, Kaser and Kurz, "Faster remainder by direct computation", 2019, which proves it exact
/// for every 32-bit a and d: 64 fraction bits are at least the 32 of the dividend plus the 32 of the divisor), so
/// it costs a multiply where the hardware division takes tens of cycles; d = 1 (an axis of one cell), whose m would
/// need 65 bits, is its own case.
class IndexDivider {
 public:
  /// Divides by 1.
  IndexDivider() = default;
  /// Throws InputError for d = 0.
  explicit IndexDivider(std::uint32_t d) : d_(d), m_(d > 1 ? ~std::uint64_t{0} / d + 1 : 0) {
    if (d == 0) throw InputError("IndexDivider: division by zero");
  }
  /// The divisor.
  std::uint32_t divisor() const { return d_; }
  /// a / d.
  std::uint32_t quotient(std::uint32_t a) const {
    if (d_ == 1) return a;
    // The high word of m a from m's two halves (no 128-bit type in ISO C++): m_hi a + (m_lo a >> 32) < 2^64, and
    // dropping m_lo a's low word cannot change the quotient's floor.
    return static_cast<std::uint32_t>(((m_ >> 32) * a + (((m_ & 0xFFFFFFFFu) * a) >> 32)) >> 32);
  }
  /// a % d.
  std::uint32_t remainder(std::uint32_t a) const { return a - quotient(a) * d_; }
  /// a / d into q and a % d into r.
  void divide(std::uint32_t a, std::uint32_t& q, std::uint32_t& r) const {
    q = quotient(a);
    r = a - q * d_;
  }

 private:
  std::uint32_t d_ = 1;
  std::uint64_t m_ = 0;
};

/// One IndexDivider per axis of a grid of `shape` (first axis fastest, at most kMaxGridDimensions + 1 axes: a time
/// grid's), the lengths checked: what the grid spaces take a vertex's cell coordinates with.
class AxisDividers {
 public:
  /// No axes.
  AxisDividers() = default;
  /// Throws InputError naming `what` for more than kMaxGridDimensions + 1 axes or an axis of length < 1.
  AxisDividers(const std::vector<int>& shape, const std::string& what) {
    if (shape.size() > kMaxGridDimensions + 1)
      throw InputError(what + ": at most " + std::to_string(kMaxGridDimensions + 1) + " axes, not " +
                       std::to_string(shape.size()));
    for (std::size_t d = 0; d < shape.size(); ++d) {
      if (shape[d] < 1)
        throw InputError(what + ": axis " + std::to_string(d) + " has length " + std::to_string(shape[d]) +
                         ", not >= 1");
      axis_[d] = IndexDivider(static_cast<std::uint32_t>(shape[d]));
    }
  }
  /// Division by the length of axis d.
  const IndexDivider& operator[](int d) const { return axis_[d]; }

 private:
  IndexDivider axis_[kMaxGridDimensions + 1];
};

}  // namespace hsig::kernel
