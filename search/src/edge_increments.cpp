#include "hsig/search/edge_increments.hpp"

#include "hsig/kernel/signature.hpp"

#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace hsig::search {

std::string to_string(EdgeSignatureKind k) { return k == EdgeSignatureKind::Exact ? "exact" : "phi"; }

EdgeSignatureKind edge_signature_kind_from_string(const std::string& s) {
  if (s == "exact") return EdgeSignatureKind::Exact;
  if (s == "phi") return EdgeSignatureKind::Phi;
  throw InputError("--signatures must be exact or phi, not '" + s + "'");
}

EdgeIncrements::EdgeIncrements(const Chain& skeleton, EdgeSignatureKind kind, int attempt)
    : kind_(kind), components_(skeleton.components.size()) {
  if (kind == EdgeSignatureKind::Exact) {
    shadows_ = std::make_unique<ShadowIndex>(skeleton, attempt);
    return;
  }
  skeleton_ = &skeleton;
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

SparseSignature EdgeIncrements::segment(const double* a, const double* b) const {
  SparseSignature inc;
  if (kind_ == EdgeSignatureKind::Exact) {
    const double* ends[2] = {a, b};
    std::vector<std::int64_t> counts(components_, 0);
    shadows_->crossings(ends, 1, counts.data());
    for (std::size_t k = 0; k < counts.size(); ++k)
      if (counts[k]) inc.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::int32_t>(counts[k]));
    return inc;
  }
  const int D = skeleton_->dimension;
  Chain w;
  w.dimension = D;
  Component tri = make_component(D, 1, "edge triangle");
  tri.add_vertex(base_);
  tri.add_vertex(Eigen::Map<const Eigen::VectorXd>(a, D));
  tri.add_vertex(Eigen::Map<const Eigen::VectorXd>(b, D));
  tri.add_simplex({0, 1});
  tri.add_simplex({1, 2});
  tri.add_simplex({2, 0});
  w.components.push_back(std::move(tri));
  SignatureOptions opt;
  opt.method = D <= 3 ? Method::ClosedForm : Method::Quadrature;
  opt.tolerance = 1e-6;
  opt.check_contact = false;  // rounding below catches near contact; real contact of the edge fails every attempt
  SignatureResult r;
  try {
    r = signature(*skeleton_, w, opt);
  } catch (const DegenerateGeometry& e) {
    throw DegenerateDirection(std::string("edge triangle too close to the skeleton: ") + e.what());
  }
  for (std::size_t k = 0; k < components_; ++k) {
    const double x = r.phi(0, static_cast<Eigen::Index>(k));
    const double n = std::round(x);
    if (!(std::abs(x - n) <= 0.25))
      throw DegenerateDirection("phi of an edge triangle is " + std::to_string(x) + ", not near an integer");
    if (n != 0) inc.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::int32_t>(n));
  }
  return inc;
}

void parallel_for_chunks(std::size_t n, int threads, const std::function<void(std::size_t, std::size_t)>& f) {
  if (threads <= 1 || n < 2) {
    f(0, n);
    return;
  }
  const std::size_t t = std::min<std::size_t>(static_cast<std::size_t>(threads), n);
  std::vector<std::thread> pool;
  std::exception_ptr error;
  std::mutex m;
  for (std::size_t i = 0; i < t; ++i)
    pool.emplace_back([&, i] {
      try {
        f(n * i / t, n * (i + 1) / t);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
      }
    });
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace hsig::search
