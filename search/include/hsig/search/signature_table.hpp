// Interned homology signatures for the lifted search: sparse integer vectors (obstacle -> crossing count) stored
// once and named by a 32-bit id, with a cache of "signature + edge increment" transitions, so that a lifted state
// is (vertex, id) and equal classes compare as equal integers — no tolerance anywhere.
#pragma once

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace hsig::search {

/// A homology signature: (obstacle, winding / linking number) pairs, sorted by obstacle, zeros left out.
using SparseSignature = std::vector<std::pair<std::uint32_t, std::int32_t>>;

/// Sorts by obstacle, adds up repeated obstacles and drops zeros: any list of pairs as a SparseSignature.
SparseSignature normalized(SparseSignature s);
/// The dense vector over `m` obstacles (entries of obstacles >= m are dropped).
std::vector<std::int64_t> to_dense(const SparseSignature& s, std::size_t m);

/// Interned signatures and edge increments, with cached transitions (see the header comment).
class SignatureTable {
 public:
  SignatureTable() { intern({}); }
  static constexpr std::uint32_t kZero = 0;  ///< the id of the zero signature (the start's)

  /// The id of `s`, which must be normalized (see normalized()).
  std::uint32_t intern(const SparseSignature& s);
  /// The signature of an id.
  const SparseSignature& get(std::uint32_t id) const { return sigs_[id]; }
  /// The number of distinct signatures interned.
  std::size_t size() const { return sigs_.size(); }

  /// Registers an edge increment (a normalized sparse vector; equal ones share an id) and returns its id; 0 is
  /// "crosses nothing".
  std::uint32_t add_increment(const SparseSignature& inc) { return inc.empty() ? 0 : register_increment(inc); }
  /// The id of get(sig) + increment(inc), cached.  Throws std::overflow_error past 32-bit entries.
  std::uint32_t apply(std::uint32_t sig, std::uint32_t inc);
  /// The id of the increment -increment(id), registered on first use and remembered both ways (the reverse of a
  /// crossing move crosses the same obstacles the other way).
  std::uint32_t negation(std::uint32_t id) { return id == 0 ? 0 : negation_of(id); }
  /// The increment of an id from add_increment.
  const SparseSignature& increment(std::uint32_t id) const { return increments_[id]; }
  /// The number of increments registered (ids 0 .. n-1).
  std::size_t increment_count() const { return increments_.size(); }
  /// From now on every signature is interned as `canonical(s)`: a quotient space's representative modulo its
  /// lattice (IntegerLattice::reduce).  Set it before the table interns anything but zero (std::logic_error
  /// otherwise), and canonical(0) must be 0.
  void set_canonical_form(std::function<SparseSignature(const SparseSignature&)> canonical);
  /// The dense form of id over `m` obstacles.
  std::vector<std::int64_t> dense(std::uint32_t id, std::size_t m) const;

 private:
  // add_increment and negation past their inline fast paths (most grid moves cross nothing: id 0, no call).
  std::uint32_t register_increment(const SparseSignature& inc);
  std::uint32_t negation_of(std::uint32_t id);
  struct Hash {
    std::size_t operator()(const SparseSignature& s) const {
      std::uint64_t h = 1469598103934665603ull;
      for (const auto& [k, v] : s) {
        h = (h ^ k) * 1099511628211ull;
        h = (h ^ static_cast<std::uint32_t>(v)) * 1099511628211ull;
      }
      return static_cast<std::size_t>(h);
    }
  };
  std::vector<SparseSignature> sigs_;
  std::unordered_map<SparseSignature, std::uint32_t, Hash> index_;
  std::vector<SparseSignature> increments_{SparseSignature{}};
  std::unordered_map<SparseSignature, std::uint32_t, Hash> increment_index_;
  static constexpr std::uint32_t kNoNegation = 0xFFFFFFFFu;
  std::vector<std::uint32_t> negations_{0};  // per increment id: its negation's id once known, else kNoNegation
  std::unordered_map<std::uint64_t, std::uint32_t> transitions_;
  std::function<SparseSignature(const SparseSignature&)> canonical_;
};

}  // namespace hsig::search
