// A sublattice of the signature group Z^m, kept in Hermite normal form, with the canonical representative of a
// signature modulo it: the exact identification of homology classes in a quotient space (paper section 7:
// {v, c} and {v, c'} are one state when c - c' lies in Q), with no tolerance anywhere.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hsig/search/signature_table.hpp"

namespace hsig::search {

/// The integer span of some signature vectors.  Generators are added one at a time; the basis is kept in Hermite
/// normal form (rows in echelon form, each pivot positive, the entries above a pivot in [0, pivot)), which is
/// unique for the lattice, so two lattices are equal exactly when their bases are.
class IntegerLattice {
 public:
  /// One row of the basis: its entries by obstacle (sorted by obstacle, zeros left out) and its pivot.
  struct Row {
    SparseSignature entries;  ///< the vector
    std::uint32_t pivot = 0;  ///< the obstacle of its first non-zero entry (positive)
  };
  /// Adds a generator (a normalized sparse vector; zero adds nothing).  Throws std::overflow_error when an
  /// entry of the basis would leave the 64-bit range (the elimination's intermediate products are checked).
  void add(const SparseSignature& generator);
  /// The basis, rows in increasing pivot order.
  const std::vector<Row>& basis() const { return rows_; }
  /// The number of basis rows.
  std::size_t rank() const { return rows_.size(); }
  /// The canonical representative of c modulo the lattice: c minus the lattice vector that brings every pivot
  /// entry into [0, pivot).  reduce(a) == reduce(b) exactly when a - b lies in the lattice.  Entries of obstacles
  /// no basis row uses are returned unchanged.  Throws std::overflow_error past 32-bit entries.
  SparseSignature reduce(const SparseSignature& c) const;
  /// True when v lies in the lattice (its canonical representative is zero).
  bool contains(const SparseSignature& v) const { return reduce(v).empty(); }

 private:
  std::vector<Row> rows_;
};

}  // namespace hsig::search
