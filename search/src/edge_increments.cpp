#include "hsig/search/edge_increments.hpp"

#include <algorithm>
#include <cmath>

#include "hsig/kernel/closed_forms.hpp"
#include "hsig/kernel/quadrature.hpp"

namespace hsig::search {

using kernel::Chain;
using kernel::Component;
using kernel::DegenerateDirection;
using kernel::DegenerateGeometry;
using kernel::InputError;

namespace {
// `inc` becomes the increment of per-obstacle crossing counts: their non-zero entries in obstacle order (it keeps its
// capacity; counts all 0 allocate nothing).
void sparse_increment(const std::int64_t* counts, std::size_t components, SparseSignature& inc) {
  inc.clear();
  std::int64_t any = 0;  // most segments cross nothing: an OR over the counts (which vectorises) tells so first
  for (std::size_t k = 0; k < components; ++k) any |= counts[k];
  if (!any) return;
  inc.reserve(
      static_cast<std::size_t>(std::count_if(counts, counts + components, [](std::int64_t c) { return c != 0; })));
  for (std::size_t k = 0; k < components; ++k)
    if (counts[k]) inc.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::int32_t>(counts[k]));
}

// The increment from per-obstacle crossing counts that count(counts) adds up, the counts on the stack for up to 64
// obstacles (most edges cross nothing: no allocation at all then).
template <class Count>
SparseSignature signed_counts(std::size_t components, Count&& count) {
  std::int64_t small[64] = {};
  std::vector<std::int64_t> large(components > 64 ? components : 0, 0);
  std::int64_t* counts = components > 64 ? large.data() : small;
  count(counts);
  SparseSignature inc;
  sparse_increment(counts, components, inc);
  return inc;
}
}  // namespace

std::string to_string(EdgeSignatureKind k) { return k == EdgeSignatureKind::Exact ? "exact" : "phi"; }

EdgeIncrements::EdgeIncrements(const Chain& skeleton, EdgeSignatureKind kind, int attempt)
    : kind_(kind), components_(skeleton.components.size()), skeleton_(skeleton) {
  if (kind == EdgeSignatureKind::Exact) {
    shadows_ = std::make_unique<kernel::ShadowIndex>(skeleton, attempt);
    return;
  }
  const int D0 = skeleton.dimension;
  kernel::validate(skeleton, "skeleton");
  for (const auto& c : skeleton.components) {
    if (c.simplex_order != D0 - 1)
      throw InputError("skeleton component '" + c.name + "' is not a (D-2)-chain in R^" + std::to_string(D0));
  }
  if (D0 == 3)
    for (const auto& c : skeleton.components) soa_.push_back(kernel::segments_of(c));
  // b: outside the skeleton's bounding box, in a direction with irrational-looking coordinates that changes with
  // the attempt, so that no grid or roadmap vertex lines up with b and a skeleton vertex.
  const int D = skeleton.dimension;
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(D, 0.0), hi = lo;
  bool any = false;
  for (const auto& c : skeleton.components)
    if (c.vertices.cols() > 0) {
      const Eigen::VectorXd mn = c.vertices.rowwise().minCoeff(), mx = c.vertices.rowwise().maxCoeff();
      lo = any ? lo.cwiseMin(mn).eval() : mn;
      hi = any ? hi.cwiseMax(mx).eval() : mx;
      any = true;
    }
  Eigen::VectorXd dir(D);
  for (int d = 0; d < D; ++d) dir(d) = std::sin(1.0 + 2.399963 * (attempt * D + d + 1));  // golden-angle steps
  dir.normalize();
  base_ = 0.5 * (lo + hi) + (0.5 * (hi - lo).norm() + 1.618034) * dir;
}

EdgeIncrements::~EdgeIncrements() = default;

void EdgeIncrements::fan(const double* centre, const double* const* targets, int count,
                         std::vector<SparseSignature>& out) const {
  out.resize(static_cast<std::size_t>(std::max(0, count)));
  if (components_ == 0) {
    for (auto& o : out) o.clear();
    return;
  }
  if (kind_ != EdgeSignatureKind::Exact) {
    for (int i = 0; i < count; ++i) out[i] = segment(centre, targets[i]);
    return;
  }
  // Every segment's counts at once (most are all 0: no allocation for their increments).
  thread_local std::vector<std::int64_t> counts;
  counts.assign(out.size() * components_, 0);
  shadows_->fan_crossings(centre, targets, count, counts.data());
  for (std::size_t i = 0; i < out.size(); ++i) sparse_increment(counts.data() + i * components_, components_, out[i]);
}

SparseSignature EdgeIncrements::polyline(const Eigen::MatrixXd& points) const {
  SparseSignature sum;
  for (Eigen::Index i = 0; i + 1 < points.cols(); ++i) {
    const Eigen::VectorXd a = points.col(i), b = points.col(i + 1);
    if (a == b) continue;
    for (const auto& e : segment(a.data(), b.data())) sum.push_back(e);
  }
  return normalized(std::move(sum));
}

SparseSignature EdgeIncrements::segment(const double* a, const double* b) const {
  if (components_ == 0) return {};  // an empty skeleton (obstacles touching the grid's boundary): nothing to cross
  if (kind_ == EdgeSignatureKind::Exact) {
    const double* ends[2] = {a, b};
    return signed_counts(components_, [&](std::int64_t* counts) { shadows_->crossings(ends, 1, counts); });
  }
  SparseSignature inc;
  // The closed triangle b -> a -> c -> b against each component: closed forms in R^2 and R^3 (with the skeleton's
  // segments laid out once), quadrature beyond.
  const int D = skeleton_.dimension;
  const double* tri[4] = {base_.data(), a, b, base_.data()};
  std::vector<double> phi(components_, 0.0);
  // Beyond R^3: the triangle as a chain for the quadrature, built once for all components.
  Component triangle;
  kernel::QuadratureOptions q;
  q.tolerance = 1e-6;
  if (D > 3) {
    triangle = kernel::make_component(D, 1, "edge triangle");
    for (int e = 0; e < 3; ++e) triangle.add_vertex(Eigen::Map<const Eigen::VectorXd>(tri[e], D));
    triangle.add_simplex({0, 1});
    triangle.add_simplex({1, 2});
    triangle.add_simplex({2, 0});
  }
  try {
    for (std::size_t k = 0; k < components_; ++k) {
      const Component& c = skeleton_.components[k];
      double x = 0;
      if (D == 2) {
        for (std::size_t j = 0; j < c.simplex_count(); ++j)
          for (int e = 0; e < 3; ++e)
            x += c.coefficients[j] *
                 kernel::winding_angle_2d(tri[e], tri[e + 1], c.vertices.col(c.simplex(j)[0]).data());
      } else if (D == 3) {
        for (int e = 0; e < 3; ++e) x += kernel::segment_row_sum(tri[e], tri[e + 1], soa_[k]);
      } else {
        x = kernel::quadrature_phi(triangle, c, q).value;
      }
      phi[k] = x;
    }
  } catch (const DegenerateGeometry& e) {
    throw DegenerateDirection(std::string("edge triangle too close to the skeleton: ") + e.what());
  }
  for (std::size_t k = 0; k < components_; ++k) {
    const double x = phi[k];
    const double n = std::round(x);
    if (!(std::abs(x - n) <= 0.25))
      throw DegenerateDirection("phi of an edge triangle is " + std::to_string(x) + ", not near an integer");
    if (n != 0) inc.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::int32_t>(n));
  }
  return inc;
}

}  // namespace hsig::search
