#include "hsig/search/integer_lattice.hpp"

#include <algorithm>
#include <climits>
#include <map>
#include <stdexcept>

namespace hsig::search {
namespace {

// Dense-by-map vectors for the elimination: obstacle -> entry, zeros erased.
using Vec = std::map<std::uint32_t, std::int64_t>;

std::int64_t checked_mul(std::int64_t a, std::int64_t b) {
  std::int64_t r;
  if (__builtin_mul_overflow(a, b, &r)) throw std::overflow_error("quotient lattice: an entry left the 64-bit range");
  return r;
}
std::int64_t checked_add(std::int64_t a, std::int64_t b) {
  std::int64_t r;
  if (__builtin_add_overflow(a, b, &r)) throw std::overflow_error("quotient lattice: an entry left the 64-bit range");
  return r;
}

// a * x + b * y, entry by entry.
Vec combine(std::int64_t a, const Vec& x, std::int64_t b, const Vec& y) {
  Vec out;
  for (const auto& [k, v] : x)
    if (const std::int64_t s = checked_mul(a, v)) out[k] = s;
  for (const auto& [k, v] : y) {
    const std::int64_t s = checked_add(out.count(k) ? out[k] : 0, checked_mul(b, v));
    if (s)
      out[k] = s;
    else
      out.erase(k);
  }
  return out;
}

// floor(a / b) for b > 0.
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && (a < 0)) --q;
  return q;
}

// g = gcd(a, b) = s a + t b, g > 0, for a > 0.
void extended_gcd(std::int64_t a, std::int64_t b, std::int64_t* g, std::int64_t* s, std::int64_t* t) {
  std::int64_t r0 = a, r1 = b, s0 = 1, s1 = 0, t0 = 0, t1 = 1;
  while (r1 != 0) {
    const std::int64_t q = r0 / r1;
    std::int64_t tmp = r0 - q * r1;
    r0 = r1;
    r1 = tmp;
    tmp = s0 - checked_mul(q, s1);
    s0 = s1;
    s1 = tmp;
    tmp = t0 - checked_mul(q, t1);
    t0 = t1;
    t1 = tmp;
  }
  if (r0 < 0) {
    r0 = -r0;
    s0 = -s0;
    t0 = -t0;
  }
  *g = r0;
  *s = s0;
  *t = t0;
}

Vec to_vec(const SparseSignature& s) {
  Vec v;
  for (const auto& [k, x] : s)
    if (x) v[k] = x;
  return v;
}

SparseSignature to_sparse(const Vec& v) {
  SparseSignature s;
  for (const auto& [k, x] : v) {
    if (x > INT32_MAX || x < INT32_MIN) throw std::overflow_error("quotient lattice: an entry left the 32-bit range");
    s.emplace_back(k, static_cast<std::int32_t>(x));
  }
  return s;
}

}  // namespace

void IntegerLattice::add(const SparseSignature& generator) {
  std::vector<Vec> rows;
  for (const auto& r : rows_) rows.push_back(to_vec(r.entries));
  Vec v = to_vec(generator);
  // Echelon insertion: eliminate v's leading entry against the row with that pivot by a unimodular 2x2 step
  // (extended gcd), until v vanishes or leads at a column no row has.
  while (!v.empty()) {
    const std::uint32_t col = v.begin()->first;
    auto it = std::find_if(rows.begin(), rows.end(), [&](const Vec& r) { return r.begin()->first == col; });
    if (it == rows.end()) {
      if (v.begin()->second < 0)
        for (auto& [k, x] : v) x = -x;
      const auto pos = std::find_if(rows.begin(), rows.end(), [&](const Vec& r) { return r.begin()->first > col; });
      rows.insert(pos, std::move(v));
      break;
    }
    const std::int64_t a = it->begin()->second, b = v.begin()->second;
    std::int64_t g, s, t;
    extended_gcd(a, b, &g, &s, &t);
    // [s t; -b/g a/g] has determinant (s a + t b) / g = 1.
    Vec row = combine(s, *it, t, v);
    Vec rest = combine(a / g, v, -(b / g), *it);
    *it = std::move(row);
    v = std::move(rest);
  }
  // Hermite normal form: the entries above each pivot reduced into [0, pivot).  Reducing row k by a later row i
  // changes row k only at columns >= pivot_i, so earlier reductions stay.
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::uint32_t p = rows[i].begin()->first;
    const std::int64_t piv = rows[i].begin()->second;
    for (std::size_t k = 0; k < i; ++k) {
      auto e = rows[k].find(p);
      if (e == rows[k].end()) continue;
      const std::int64_t q = floor_div(e->second, piv);
      if (q) rows[k] = combine(1, rows[k], -q, rows[i]);
    }
  }
  std::vector<Row> out;
  for (const auto& r : rows) out.push_back({to_sparse(r), r.begin()->first});
  rows_ = std::move(out);
}

SparseSignature IntegerLattice::reduce(const SparseSignature& c) const {
  if (rows_.empty()) return c;
  Vec v = to_vec(c);
  // Later rows are zero at earlier pivots, so one pass in pivot order brings every pivot entry into range.
  for (const auto& r : rows_) {
    auto e = v.find(r.pivot);
    if (e == v.end()) continue;
    const std::int64_t piv = r.entries.front().second;
    const std::int64_t q = floor_div(e->second, piv);
    if (!q) continue;
    for (const auto& [k, x] : r.entries) {
      const std::int64_t s = checked_add(v.count(k) ? v[k] : 0, checked_mul(-q, x));
      if (s)
        v[k] = s;
      else
        v.erase(k);
    }
  }
  return to_sparse(v);
}

}  // namespace hsig::search
