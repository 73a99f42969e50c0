// Affine simplicial chains in R^D with integer coefficients: the input type of every evaluator.
// A component is a list of oriented simplices (ordered vertex indices) of one dimension over a shared vertex array.
#pragma once

#include "hsig/kernel/errors.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hsig::kernel {

struct Component {
  std::string name;
  Eigen::MatrixXd vertices;          // D x (number of vertices), one column per vertex
  int simplex_order = 0;             // vertices per simplex (k + 1 for k-simplices)
  std::vector<int> indices;          // simplex s uses indices[s*order .. s*order+order-1], orientation = order
  std::vector<std::int64_t> coefficients;  // one per simplex

  int dimension() const { return static_cast<int>(vertices.rows()); }
  int simplex_dimension() const { return simplex_order - 1; }
  std::size_t simplex_count() const { return simplex_order ? indices.size() / simplex_order : 0; }
  const int* simplex(std::size_t s) const { return indices.data() + s * simplex_order; }
  Eigen::VectorXd vertex(int i) const { return vertices.col(i); }

  // Appends an oriented simplex given by vertex indices (coefficient c).
  void add_simplex(std::initializer_list<int> vs, std::int64_t c = 1);
  void add_simplex(const std::vector<int>& vs, std::int64_t c = 1);
  // Appends a vertex and returns its index.
  int add_vertex(const Eigen::VectorXd& p);
};

struct Chain {
  int dimension = 0;  // ambient D
  std::vector<Component> components;
};

// Builds an empty component of k-simplices in R^D.
Component make_component(int D, int k, std::string name = {});

/// Checks indices (in range, no vertex repeated within a simplex), simplex dimension, coefficient count, finite
/// coordinates, and that every component lives in R^D; throws InputError naming `what` and the place.  Flat
/// simplices (affinely dependent vertices) are valid: they have measure zero, and every evaluator gives them 0.
void validate(const Chain& chain, const std::string& what);
void validate(const Component& c, int D, const std::string& what);

/// The number of flat simplices (affinely dependent vertices, to within 1e-14 of the simplex's size).
std::size_t degenerate_simplices(const Component& c);
std::size_t degenerate_simplices(const Chain& chain);

// Boundary of a component: the (k-1)-chain sum_i (-1)^i [a_0..^a_i..a_k], with like faces combined
// (vertex tuples compared up to even permutation).  A 0-chain has empty boundary.
Component boundary(const Component& c);
bool is_closed(const Component& c);

// Negates all coefficients (orientation reversal of the whole component).
Component negated(Component c);
// Applies x -> R x + t to every vertex.
Component transformed(Component c, const Eigen::MatrixXd& R, const Eigen::VectorXd& t);
// Union of two components with the same simplex dimension (vertex arrays concatenated).
Component sum(const Component& a, const Component& b);

// Area of the unit sphere S^{D-1}: A_{D-1} = D pi^{D/2} / Gamma(D/2 + 1).
double unit_sphere_area(int D);

}  // namespace hsig::kernel
