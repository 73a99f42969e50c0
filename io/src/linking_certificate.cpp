#include "hsig/io/linking_certificate.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "hsig/io/detail/input_file.hpp"
#include "hsig/kernel/errors.hpp"

namespace hsig::io {
namespace {

using kernel::InputError;

// A whole decimal integer of the text (optional sign, digits only, surrounding blanks allowed), in range.
bool parse_integer(std::string text, long long lo, long long hi, long long* out) {
  const auto b = text.find_first_not_of(" \t"), e = text.find_last_not_of(" \t");
  if (b == std::string::npos) return false;
  text = text.substr(b, e - b + 1);
  std::size_t k = (text[0] == '-' || text[0] == '+') ? 1 : 0;
  if (k == text.size() || text.size() > 20) return false;
  for (std::size_t i = k; i < text.size(); ++i)
    if (text[i] < '0' || text[i] > '9') return false;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v < lo || v > hi) return false;
  *out = v;
  return true;
}

}  // namespace

LinkingCertificate read_linking_certificate(const std::string& path) {
  detail::InputFile file(path, false);
  LinkingCertificate c;
  std::string line;
  bool have_count = false;
  while (file.next_line(line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!have_count) {
      long long n = 0;
      if (!parse_integer(line, 0, 1000000000, &n))
        throw InputError(file.where() + "the first line must be the number of loops (0 .. 10^9), not '" +
                         line.substr(0, 40) + "'");
      c.loops = static_cast<std::size_t>(n);
      have_count = true;
      continue;
    }
    std::vector<std::string> parts;
    std::stringstream ss(line);
    std::string part;
    while (std::getline(ss, part, ',') && parts.size() < 4) parts.push_back(part);
    long long i = 0, j = 0, lk = 0;
    if (parts.size() != 3 || !parse_integer(parts[0], 0, static_cast<long long>(c.loops) - 1, &i) ||
        !parse_integer(parts[1], 0, static_cast<long long>(c.loops) - 1, &j) ||
        !parse_integer(parts[2], -(1LL << 40), 1LL << 40, &lk))
      throw InputError(file.where() + "expected 'i,j,lk' with loop indices below " + std::to_string(c.loops) +
                       " and an integer linking number");
    if (i == j) throw InputError(file.where() + "a loop is not linked with itself (i = j = " + std::to_string(i) + ")");
    const auto key =
        std::make_pair(static_cast<std::uint32_t>(std::min(i, j)), static_cast<std::uint32_t>(std::max(i, j)));
    const auto it = c.links.find(key);
    if (it != c.links.end() && it->second != lk)
      throw InputError(file.where() + "the pair " + std::to_string(key.first) + "," + std::to_string(key.second) +
                       " is given twice with different linking numbers");
    if (lk != 0) c.links[key] = lk;
    if (c.links.size() > (std::size_t{1} << 26)) throw kernel::LimitExceeded(path + ": more than 2^26 linked pairs");
  }
  if (!have_count) throw InputError(path + ": empty certificate (the first line must be the number of loops)");
  return c;
}

namespace {

// A matrix's linked pairs: its upper triangle's entries rounded to the nearest integer, the non-zero ones in
// increasing (i, j) — the form the sparse functions below take.
std::vector<kernel::LinkedPair> linked_pairs_of(const Eigen::MatrixXd& linking) {
  std::vector<kernel::LinkedPair> out;
  for (Eigen::Index i = 0; i < linking.rows(); ++i)
    for (Eigen::Index j = i + 1; j < linking.cols(); ++j)
      if (const long long v = std::llround(linking(i, j)); v != 0)
        out.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), v});
  return out;
}

}  // namespace

std::string linking_certificate_text(const Eigen::MatrixXd& linking) {
  return linking_certificate_text(static_cast<std::size_t>(linking.rows()), linked_pairs_of(linking));
}

std::string linking_certificate_text(std::size_t loops, const std::vector<kernel::LinkedPair>& linked) {
  std::string out = std::to_string(loops) + "\n";
  for (const auto& p : linked)
    out += std::to_string(p.a) + "," + std::to_string(p.b) + "," + std::to_string(p.lk) + "\n";
  return out;
}

std::vector<CertificateDifference> compare_with_certificate(std::size_t loops,
                                                            const std::vector<kernel::LinkedPair>& linked,
                                                            const LinkingCertificate& certificate,
                                                            const std::string& what) {
  if (loops != certificate.loops)
    throw InputError(what + ": the certificate is for " + std::to_string(certificate.loops) + " loops, the input has " +
                     std::to_string(loops));
  // Both lists in increasing (i, j): one merge.
  std::vector<CertificateDifference> out;
  auto c = certificate.links.begin();
  std::size_t k = 0;
  while (k < linked.size() || c != certificate.links.end()) {
    const bool take_computed =
        k < linked.size() && (c == certificate.links.end() || std::make_pair(linked[k].a, linked[k].b) <= c->first);
    const bool take_certified =
        c != certificate.links.end() && (k == linked.size() || c->first <= std::make_pair(linked[k].a, linked[k].b));
    const std::uint32_t i = take_computed ? linked[k].a : c->first.first;
    const std::uint32_t j = take_computed ? linked[k].b : c->first.second;
    const std::int64_t v = take_computed ? linked[k].lk : 0, w = take_certified ? c->second : 0;
    if (v != w) out.push_back({i, j, v, w});
    if (take_computed) ++k;
    if (take_certified) ++c;
  }
  return out;
}

std::vector<CertificateDifference> compare_with_certificate(const Eigen::MatrixXd& linking,
                                                            const LinkingCertificate& certificate,
                                                            const std::string& what) {
  return compare_with_certificate(static_cast<std::size_t>(linking.rows()), linked_pairs_of(linking), certificate,
                                  what);
}

}  // namespace hsig::io
