// Linking-number certificates in the sparse text format of Qu & James's fast-linking-numbers tool (and of the
// `.linking.txt` files beside the yarn models): the number of loops on the first line, then "i,j,lk" for every pair
// of loops with a non-zero linking number.  Read (hostile-safe) and written, and compared with a linking matrix.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "hsig/kernel/linking.hpp"

namespace hsig::io {

/// A certificate: the loop count and the non-zero entries, keyed (i, j) with i < j.
struct LinkingCertificate {
  std::size_t loops = 0;                                                  ///< n
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::int64_t> links;  ///< (i, j), i < j -> Lk != 0
};

/// Reads a certificate.  Throws kernel::InputError naming the file and line for anything else: a missing or
/// non-integer count, a malformed triple, an index >= n, i == j, a pair given twice with different values, a
/// zero... (zeros are accepted and dropped), more than 10^9 loops, lines longer than the readers' limit.
LinkingCertificate read_linking_certificate(const std::string& path);

/// The certificate of a linking matrix (entries rounded to the nearest integer; pairs in increasing (i, j)).
std::string linking_certificate_text(const Eigen::MatrixXd& linking);
/// The certificate of a sparse exact result: `loops` loops, the linked pairs in increasing (a, b).
std::string linking_certificate_text(std::size_t loops, const std::vector<kernel::LinkedPair>& linked);

/// A pair on which a matrix and a certificate disagree.
struct CertificateDifference {
  std::uint32_t i = 0;         ///< one loop
  std::uint32_t j = 0;         ///< the other loop, j > i
  std::int64_t computed = 0;   ///< the matrix's entry (rounded)
  std::int64_t certified = 0;  ///< the certificate's (0 when absent)
};
/// Every pair where `linking` (rounded) differs from the certificate, in increasing (i, j).  Throws
/// kernel::InputError naming `what` when the loop counts differ.
std::vector<CertificateDifference> compare_with_certificate(const Eigen::MatrixXd& linking,
                                                            const LinkingCertificate& certificate,
                                                            const std::string& what);
/// The same for a sparse exact result (`loops` loops, the linked pairs in increasing (a, b)).
std::vector<CertificateDifference> compare_with_certificate(std::size_t loops,
                                                            const std::vector<kernel::LinkedPair>& linked,
                                                            const LinkingCertificate& certificate,
                                                            const std::string& what);

}  // namespace hsig::io
