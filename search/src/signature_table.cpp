#include "hsig/search/signature_table.hpp"

#include "hsig/kernel/sparse_merge.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <stdexcept>

namespace hsig::search {

void SignatureTable::set_canonical_form(std::function<SparseSignature(const SparseSignature&)> canonical) {
  if (sigs_.size() > 1 || !transitions_.empty())
    throw std::logic_error("SignatureTable: the canonical form must be set before signatures are interned");
  canonical_ = std::move(canonical);
}

std::uint32_t SignatureTable::intern(const SparseSignature& raw) {
  const SparseSignature reduced = canonical_ ? canonical_(raw) : SparseSignature{};
  const SparseSignature& s = canonical_ ? reduced : raw;
  auto it = index_.find(s);
  if (it != index_.end()) return it->second;
  if (sigs_.size() >= 0xFFFFFFFFu) throw std::length_error("too many homology signatures");
  const auto id = static_cast<std::uint32_t>(sigs_.size());
  sigs_.push_back(s);
  index_.emplace(s, id);
  return id;
}

std::uint32_t SignatureTable::register_increment(const SparseSignature& inc) {
  auto it = increment_index_.find(inc);
  if (it != increment_index_.end()) return it->second;
  increments_.push_back(inc);
  negations_.push_back(kNoNegation);
  const auto id = static_cast<std::uint32_t>(increments_.size() - 1);
  increment_index_.emplace(inc, id);
  return id;
}

std::uint32_t SignatureTable::negation_of(std::uint32_t id) {
  if (negations_.at(id) != kNoNegation) return negations_[id];
  SparseSignature minus = increments_[id];
  for (auto& e : minus) e.second = -e.second;
  const std::uint32_t other = add_increment(minus);  // may grow negations_: indexed afresh below
  negations_[id] = other;
  negations_[other] = id;
  return other;
}

std::uint32_t SignatureTable::apply(std::uint32_t sig, std::uint32_t inc) {
  if (inc == 0) return sig;
  const std::uint64_t key = (static_cast<std::uint64_t>(sig) << 32) | inc;
  auto it = transitions_.find(key);
  if (it != transitions_.end()) return it->second;
  // The sum of two sorted sparse vectors, zeros dropped, each entry within 32 bits.
  SparseSignature out;
  kernel::merge_sparse(
      sigs_[sig], increments_[inc], out,
      [](std::int32_t x, std::int32_t y) {
        const std::int64_t v = std::int64_t{x} + y;
        if (v > INT32_MAX || v < INT32_MIN) throw std::overflow_error("signature entry out of 32-bit range");
        return static_cast<std::int32_t>(v);
      },
      [](std::int32_t y) { return y; });
  const std::uint32_t id = intern(out);
  transitions_.emplace(key, id);
  return id;
}

std::vector<std::int64_t> SignatureTable::dense(std::uint32_t id, std::size_t m) const {
  return to_dense(sigs_[id], m);
}

SparseSignature normalized(SparseSignature s) {
  std::sort(s.begin(), s.end());
  SparseSignature out;
  for (const auto& [k, v] : s) {
    if (!out.empty() && out.back().first == k) {
      const std::int64_t sum = std::int64_t{out.back().second} + v;
      if (sum > INT32_MAX || sum < INT32_MIN) throw std::overflow_error("signature entry out of 32-bit range");
      out.back().second = static_cast<std::int32_t>(sum);
    } else {
      out.emplace_back(k, v);
    }
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const auto& e) { return e.second == 0; }), out.end());
  return out;
}

std::vector<std::int64_t> to_dense(const SparseSignature& s, std::size_t m) {
  std::vector<std::int64_t> d(m, 0);
  for (const auto& [k, v] : s)
    if (k < m) d[k] = v;
  return d;
}

}  // namespace hsig::search
