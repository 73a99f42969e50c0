// Affine simplicial chains in R^D with integer coefficients: the input type of every evaluator.
// A component is a list of oriented simplices (ordered vertex indices) of one dimension over a shared vertex array.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "hsig/kernel/errors.hpp"

namespace hsig::kernel {

/// One component of a chain: oriented k-simplices over a vertex array, with integer coefficients.  A skeleton
/// S_j (paper section 2) or one cycle of W is one component.  The orientation of a simplex is the order of its
/// vertex indices (docs/design.md §2).
struct Component {
  std::string name;                        ///< for messages and outputs
  Eigen::MatrixXd vertices;                ///< D x (number of vertices), one column per vertex
  int simplex_order = 0;                   ///< vertices per simplex (k + 1 for k-simplices)
  std::vector<int> indices;                ///< simplex s uses indices[s * order .. s * order + order - 1]
  std::vector<std::int64_t> coefficients;  ///< one per simplex

  /// D, the ambient dimension (rows of `vertices`).
  int dimension() const { return static_cast<int>(vertices.rows()); }
  /// k, the dimension of the simplices.
  int simplex_dimension() const { return simplex_order - 1; }
  /// Number of simplices.
  std::size_t simplex_count() const { return simplex_order ? indices.size() / simplex_order : 0; }
  /// The vertex indices of simplex s (simplex_order of them).
  const int* simplex(std::size_t s) const { return indices.data() + s * simplex_order; }
  /// Vertex i as a vector in R^D.
  Eigen::VectorXd vertex(int i) const { return vertices.col(i); }

  /// Appends an oriented simplex given by vertex indices, with coefficient c.  Throws InputError when the number
  /// of indices is not simplex_order.
  void add_simplex(std::initializer_list<int> vs, std::int64_t c = 1);
  /// As above, from a vector of indices.
  void add_simplex(const std::vector<int>& vs, std::int64_t c = 1);
  /// Appends a vertex and returns its index.
  int add_vertex(const Eigen::VectorXd& p);
};

/// A chain in R^D: a list of components (for a skeleton, one per S_j; for W, one per cycle).
struct Chain {
  int dimension = 0;                  ///< the ambient D
  std::vector<Component> components;  ///< the components, each in R^dimension
};

/// An empty component of k-simplices in R^D.
Component make_component(int D, int k, std::string name = {});

/// Checks indices (in range, no vertex repeated within a simplex), simplex dimension, coefficient count, finite
/// coordinates, and that every component lives in R^D; throws InputError naming `what` and the place.  Flat
/// simplices (affinely dependent vertices) are valid: they have measure zero, and every evaluator gives them 0.
void validate(const Chain& chain, const std::string& what);
/// validate() for one component of a chain in R^D.
void validate(const Component& c, int D, const std::string& what);

/// The number of flat simplices (affinely dependent vertices, to within 1e-14 of the simplex's size).
std::size_t degenerate_simplices(const Component& c);
/// The number of flat simplices over all components.
std::size_t degenerate_simplices(const Chain& chain);

/// Boundary of a component: the (k-1)-chain sum_i (-1)^i [a_0..^a_i..a_k], with like faces combined (vertex
/// tuples compared up to even permutation).  A 0-chain has an empty boundary.
Component boundary(const Component& c);
/// True when the boundary is zero: a cycle.
bool is_closed(const Component& c);

/// The component with exactly coincident vertices (equal coordinates; -0 and +0 alike) welded into one, the first of
/// them, and the simplices that then repeat a vertex dropped: they have measure zero, so every evaluator gives them
/// 0, and boundary simplices of zero measure cancel as they should (a latitude-longitude sphere with a separate pole
/// vertex per meridian is a cycle).  `merged` (optional) receives the number of vertices welded away.
Component welded(const Component& c, std::size_t* merged = nullptr);

/// Negates all coefficients (orientation reversal of the whole component).
Component negated(Component c);
/// Applies x -> R x + t to every vertex (R: D x D, t: D).
Component transformed(Component c, const Eigen::MatrixXd& R, const Eigen::VectorXd& t);
/// Union of two components with the same simplex dimension (vertex arrays concatenated).  Throws InputError
/// when the dimensions differ.
Component sum(const Component& a, const Component& b);

/// Area of the unit sphere S^{D-1}: A_{D-1} = D pi^{D/2} / Gamma(D/2 + 1), the normalisation of the paper's eta.
double unit_sphere_area(int D);

}  // namespace hsig::kernel
