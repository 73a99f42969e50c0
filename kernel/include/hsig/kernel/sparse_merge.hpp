// Sorted sparse vectors — (index, value) pairs in increasing index order — merged in one pass: the combination
// rule that search's signature arithmetic and topology's column reduction share.
#pragma once

#include <cstddef>
#include <vector>

namespace hsig::kernel {

/// Merges `a` and `b` (each sorted by index, no repeated index) into `out`, sorted: an index of `a` alone keeps its
/// value, one of `b` alone takes `only_b(value)`, one in both takes `both(a_value, b_value)`; entries whose value is
/// zero are dropped.  `both` may throw (an overflow check).
template <class Entry, class EntryB, class Both, class OnlyB>
void merge_sparse(const std::vector<Entry>& a, const std::vector<EntryB>& b, std::vector<Entry>& out, Both both,
                  OnlyB only_b) {
  out.clear();
  out.reserve(a.size() + b.size());
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].first < b[j].first)) {
      out.push_back(a[i++]);
    } else if (i == a.size() || b[j].first < a[i].first) {
      const auto v = only_b(b[j].second);
      if (v != 0) out.emplace_back(b[j].first, v);
      ++j;
    } else {
      const auto v = both(a[i].second, b[j].second);
      if (v != 0) out.emplace_back(a[i].first, v);
      ++i;
      ++j;
    }
  }
}

}  // namespace hsig::kernel
