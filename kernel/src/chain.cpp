#include "hsig/kernel/chain.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace hsig::kernel {

void Component::add_simplex(std::initializer_list<int> vs, std::int64_t c) { add_simplex(std::vector<int>(vs), c); }

void Component::add_simplex(const std::vector<int>& vs, std::int64_t c) {
  if (static_cast<int>(vs.size()) != simplex_order)
    throw InputError("simplex with " + std::to_string(vs.size()) + " vertices added to a component of order " +
                     std::to_string(simplex_order));
  indices.insert(indices.end(), vs.begin(), vs.end());
  coefficients.push_back(c);
}

int Component::add_vertex(const Eigen::VectorXd& p) {
  const int n = static_cast<int>(vertices.cols());
  vertices.conservativeResize(p.size(), n + 1);
  vertices.col(n) = p;
  return n;
}

Component make_component(int D, int k, std::string name) {
  Component c;
  c.name = std::move(name);
  c.vertices.resize(D, 0);
  c.simplex_order = k + 1;
  return c;
}

void validate(const Component& c, int D, const std::string& what) {
  const std::string where = what + ": component '" + c.name + "'";
  if (c.dimension() != D)
    throw InputError(where + " has vertices in R^" + std::to_string(c.dimension()) + " but the chain is in R^" +
                     std::to_string(D));
  if (c.simplex_order < 1 || c.simplex_order > D + 1)
    throw InputError(where + " has simplices of dimension " + std::to_string(c.simplex_order - 1) +
                     ", impossible in R^" + std::to_string(D));
  if (c.indices.size() % c.simplex_order != 0) throw InputError(where + " has a truncated simplex list");
  if (c.coefficients.size() != c.simplex_count())
    throw InputError(where + " has " + std::to_string(c.coefficients.size()) + " coefficients for " +
                     std::to_string(c.simplex_count()) + " simplices");
  for (Eigen::Index j = 0; j < c.vertices.cols(); ++j)
    for (Eigen::Index i = 0; i < c.vertices.rows(); ++i)
      if (!std::isfinite(c.vertices(i, j)))
        throw InputError(where + ": vertex " + std::to_string(j) + " has a non-finite coordinate");
  const int nv = static_cast<int>(c.vertices.cols());
  for (std::size_t s = 0; s < c.simplex_count(); ++s) {
    const int* v = c.simplex(s);
    for (int i = 0; i < c.simplex_order; ++i) {
      if (v[i] < 0 || v[i] >= nv)
        throw InputError(where + ": simplex " + std::to_string(s) + " uses vertex index " + std::to_string(v[i]) +
                         " outside 0.." + std::to_string(nv - 1));
      for (int j = 0; j < i; ++j)
        if (v[i] == v[j])
          throw InputError(where + ": simplex " + std::to_string(s) + " repeats vertex " + std::to_string(v[i]));
    }
  }
}

std::size_t degenerate_simplices(const Component& c) {
  const int D = c.dimension();
  const int k = c.simplex_order - 1;
  if (k < 1) return 0;
  std::size_t n = 0;
  if (k == 1) {
    // A segment's one singular value is its length: flat exactly when its ends coincide (or a coordinate is not
    // finite); no SVD (the linking-matrix path counts these for every segment of a yarn model).  Compared
    // coordinate by coordinate, as a squared length would underflow for segments shorter than 1e-154.
    for (std::size_t s = 0; s < c.simplex_count(); ++s) {
      const int* v = c.simplex(s);
      bool apart = false, finite = true;
      for (int d = 0; d < D; ++d) {
        const double a = c.vertices(d, v[0]), b = c.vertices(d, v[1]);
        finite = finite && std::isfinite(a) && std::isfinite(b);
        apart = apart || a != b;
      }
      if (!finite || !apart) ++n;
    }
    return n;
  }
  Eigen::MatrixXd E(D, k);
  for (std::size_t s = 0; s < c.simplex_count(); ++s) {
    const int* v = c.simplex(s);
    for (int i = 1; i <= k; ++i) E.col(i - 1) = c.vertices.col(v[i]) - c.vertices.col(v[0]);
    // Rank test relative to the simplex's own size: a flat simplex has no orientation and measure zero.
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(E);
    const double smax = svd.singularValues()(0);
    const double smin = svd.singularValues()(k - 1);
    if (!(smax > 0) || smin <= 1e-14 * smax) ++n;
  }
  return n;
}

std::size_t degenerate_simplices(const Chain& chain) {
  std::size_t n = 0;
  for (const auto& c : chain.components) n += degenerate_simplices(c);
  return n;
}

void validate(const Chain& chain, const std::string& what) {
  if (chain.dimension < 1) throw InputError(what + ": dimension must be at least 1");
  for (const auto& c : chain.components) validate(c, chain.dimension, what);
}

Component boundary(const Component& c) {
  Component b = make_component(c.dimension(), std::max(0, c.simplex_order - 2), c.name);
  b.vertices = c.vertices;
  if (c.simplex_order <= 1) return b;
  // Faces as sorted vertex tuples with the sign of the sorting permutation folded into the coefficient; sorting
  // the list brings like faces together (cheaper than a map for the large surfaces this runs on).
  const int k = c.simplex_order - 1;
  std::vector<int> faces;
  std::vector<std::int64_t> coefs;
  faces.reserve(c.simplex_count() * c.simplex_order * k);
  std::vector<int> face(k);
  for (std::size_t s = 0; s < c.simplex_count(); ++s) {
    const int* v = c.simplex(s);
    for (int i = 0; i < c.simplex_order; ++i) {
      int n = 0;
      for (int j = 0; j < c.simplex_order; ++j)
        if (j != i) face[n++] = v[j];
      int sign = (i % 2 == 0) ? 1 : -1;
      for (int a = 1; a < k; ++a)
        for (int q = a; q > 0 && face[q - 1] > face[q]; --q) {
          std::swap(face[q - 1], face[q]);
          sign = -sign;
        }
      faces.insert(faces.end(), face.begin(), face.end());
      coefs.push_back(sign * c.coefficients[s]);
    }
  }
  std::vector<std::size_t> order(coefs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto less = [&](std::size_t x, std::size_t y) {
    return std::lexicographical_compare(faces.begin() + x * k, faces.begin() + (x + 1) * k, faces.begin() + y * k,
                                        faces.begin() + (y + 1) * k);
  };
  std::sort(order.begin(), order.end(), less);
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    std::int64_t total = 0;
    while (j < order.size() && !less(order[i], order[j]) && !less(order[j], order[i])) total += coefs[order[j++]];
    if (total != 0)
      b.add_simplex(std::vector<int>(faces.begin() + order[i] * k, faces.begin() + (order[i] + 1) * k), total);
    i = j;
  }
  return b;
}

bool is_closed(const Component& c) {
  if (c.simplex_order <= 1) return true;
  if (c.simplex_order == 2) {
    // 1-chains: the boundary at each vertex is (coefficients ending there) - (coefficients starting there).
    std::vector<std::int64_t> net(static_cast<std::size_t>(c.vertices.cols()), 0);
    for (std::size_t s = 0; s < c.simplex_count(); ++s) {
      net[c.simplex(s)[1]] += c.coefficients[s];
      net[c.simplex(s)[0]] -= c.coefficients[s];
    }
    for (auto x : net)
      if (x != 0) return false;
    return true;
  }
  return boundary(c).simplex_count() == 0;
}

Component welded(const Component& c, std::size_t* merged) {
  const int D = c.dimension();
  const auto n = static_cast<std::size_t>(c.vertices.cols());
  // Vertices sorted by their coordinates (+0 for -0): equal ones are neighbours, each mapped to the first.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  auto coord = [&](std::size_t i, int d) { return c.vertices(d, static_cast<Eigen::Index>(i)) + 0.0; };
  auto less = [&](std::size_t a, std::size_t b) {
    for (int d = 0; d < D; ++d)
      if (coord(a, d) != coord(b, d)) return coord(a, d) < coord(b, d);
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> to(n);
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    bool same = k > 0;
    for (int d = 0; d < D && same; ++d) same = coord(i, d) == coord(order[k - 1], d);
    if (same) {
      to[i] = to[order[k - 1]];
      ++count;
    } else {
      to[i] = static_cast<int>(i);
    }
  }
  if (merged) *merged = count;
  if (count == 0) return c;
  Component out = c;
  out.indices.clear();
  out.coefficients.clear();
  const int k = c.simplex_order;
  std::vector<int> s(static_cast<std::size_t>(k));
  for (std::size_t j = 0; j < c.simplex_count(); ++j) {
    for (int l = 0; l < k; ++l) s[static_cast<std::size_t>(l)] = to[static_cast<std::size_t>(c.simplex(j)[l])];
    std::vector<int> sorted = s;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;  // a repeated vertex: measure 0
    out.indices.insert(out.indices.end(), s.begin(), s.end());
    out.coefficients.push_back(c.coefficients[j]);
  }
  return out;
}

Component negated(Component c) {
  for (auto& x : c.coefficients) x = -x;
  return c;
}

Component transformed(Component c, const Eigen::MatrixXd& R, const Eigen::VectorXd& t) {
  c.vertices = (R * c.vertices).colwise() + t;
  return c;
}

Component sum(const Component& a, const Component& b) {
  if (a.simplex_order != b.simplex_order || a.dimension() != b.dimension())
    throw InputError("sum of components of different dimensions");
  Component r = a;
  const int off = static_cast<int>(a.vertices.cols());
  r.vertices.conservativeResize(a.dimension(), off + b.vertices.cols());
  r.vertices.rightCols(b.vertices.cols()) = b.vertices;
  for (int i : b.indices) r.indices.push_back(i + off);
  r.coefficients.insert(r.coefficients.end(), b.coefficients.begin(), b.coefficients.end());
  return r;
}

double unit_sphere_area(int D) { return D * std::pow(M_PI, D / 2.0) / std::tgamma(D / 2.0 + 1.0); }

}  // namespace hsig::kernel
