#include "hsig/tasks/generate.hpp"

#include <cmath>

#include "hsig/io/chain_files.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/tasks/errors.hpp"

namespace hsig::tasks {

const std::vector<std::string>& generate_kinds() {
  static const std::vector<std::string> kinds = {"circle",         "point",        "torus-knot", "hopf",
                                                 "whitehead",      "borromean",    "sphere",     "torus",
                                                 "paper5d-sphere", "paper5d-torus"};
  return kinds;
}

namespace {

// The sizes and radii of a request, each in its range (OptionError naming the option otherwise).
void check_generate_request(const GenerateRequest& g) {
  if (g.n < 3 || g.n > (1 << 22)) throw OptionError("-n", "must be in 3 .. 4194304");
  if (g.m < 3 || g.m > (1 << 22)) throw OptionError("-m", "must be in 3 .. 4194304");
  const bool surface =
      g.kind == "sphere" || g.kind == "torus" || g.kind == "paper5d-sphere" || g.kind == "paper5d-torus";
  // A surface of n x m vertices is 2 n m triangles: at 2^22 vertices its JSON is about 0.5 GB.
  if (surface && static_cast<long long>(g.n) * g.m > (1LL << 22))
    throw OptionError("-n", "n x m must be at most 4194304 for surfaces (it is " +
                                std::to_string(static_cast<long long>(g.n) * g.m) +
                                "; the chain file would take about " +
                                std::to_string(static_cast<long long>(g.n) * g.m * 110 >> 20) + " MiB)");
  if (g.dimension < 2 || g.dimension > 16) throw OptionError("--dimension", "must be in 2 .. 16");
  for (double x : {g.radius, g.shift, g.R.value_or(1.0), g.r.value_or(1.0)})
    if (!std::isfinite(x)) throw OptionError("--radius", "radii and shifts must be finite");
  if (!(g.radius > 0)) throw OptionError("--radius", "must be positive");
  if (g.R && !(*g.R > 0)) throw OptionError("--R", "must be positive");
  if (g.r && !(*g.r > 0)) throw OptionError("--r", "must be positive");
}

}  // namespace

kernel::Chain generate(const GenerateRequest& g) {
  check_generate_request(g);
  kernel::Chain ch;
  Eigen::VectorXd center;
  auto need_center = [&](int dim) {
    center = Eigen::VectorXd::Zero(dim);
    if (!g.center.empty()) {
      if (static_cast<int>(g.center.size()) != dim)
        throw OptionError("--center", "needs " + std::to_string(dim) + " coordinates");
      for (int i = 0; i < dim; ++i) center(i) = g.center[i];
    }
  };
  auto axes_or = [&](std::vector<int> def, int dim) {
    auto a = g.axes.empty() ? def : g.axes;
    if (a.size() != def.size()) throw OptionError("--axes", "needs " + std::to_string(def.size()) + " entries");
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] < 0 || a[i] >= dim)
        throw OptionError("--axes", "entry " + std::to_string(a[i]) + " is outside 0.." + std::to_string(dim - 1));
      for (std::size_t j = 0; j < i; ++j)
        if (a[i] == a[j]) throw OptionError("--axes", "repeats axis " + std::to_string(a[i]));
    }
    return a;
  };
  const int D = g.dimension;
  if (g.kind == "circle") {
    ch.dimension = D;
    need_center(D);
    auto a = axes_or({0, 1}, D);
    ch.components.push_back(kernel::polygon_circle(D, g.n, g.radius, center, a[0], a[1]));
  } else if (g.kind == "point") {
    ch.dimension = D;
    need_center(D);
    ch.components.push_back(kernel::point_cycle(center));
  } else if (g.kind == "torus-knot") {
    ch.dimension = 3;
    if (g.p == 0 || g.q == 0 || std::abs(g.p) > 1000 || std::abs(g.q) > 1000)
      throw OptionError("--p", "torus knot turns must be non-zero and at most 1000");
    ch.components.push_back(kernel::torus_knot(g.p, g.q, g.n, g.R.value_or(2.0), g.r.value_or(1.0)));
  } else if (g.kind == "hopf") {
    ch = kernel::hopf_link(g.n);
  } else if (g.kind == "whitehead") {
    ch = kernel::whitehead_link(g.n);
  } else if (g.kind == "borromean") {
    ch = kernel::borromean_rings(g.n);
  } else if (g.kind == "sphere") {
    ch.dimension = D;
    if (D < 3) throw OptionError("--dimension", "a sphere needs D >= 3");
    need_center(D);
    auto a = axes_or({0, 1, 2}, D);
    ch.components.push_back(
        kernel::sphere_surface(D, g.radius, center, {a[0], a[1], a[2]}, g.n, g.m, g.parameter_order));
  } else if (g.kind == "torus") {
    ch.dimension = D;
    if (D < 3) throw OptionError("--dimension", "a torus needs D >= 3");
    need_center(D);
    auto a = axes_or({0, 1, 2}, D);
    const double R = g.R.value_or(2.0), r = g.r.value_or(1.0);
    if (!(R > r)) throw OptionError("--R", "the major radius must exceed the minor one");
    ch.components.push_back(kernel::torus_surface(D, R, r, center, {a[0], a[1], a[2]}, g.n, g.m, !g.parameter_order));
  } else if (g.kind == "paper5d-sphere") {
    ch.dimension = 5;
    ch.components.push_back(kernel::paper5d_sphere(g.radius, g.shift, g.n, g.m));
  } else if (g.kind == "paper5d-torus") {
    ch.dimension = 5;
    // The paper's radii unless given: r = 0.8, R_T = 1.6.
    ch.components.push_back(kernel::paper5d_torus(g.r.value_or(0.8), g.R.value_or(1.6), g.n, g.m));
  } else {
    std::string list;
    for (const auto& k : generate_kinds()) list += (list.empty() ? "" : ", ") + k;
    throw OptionError("kind", "unknown kind '" + g.kind + "' (" + list + ")");
  }
  if (g.reverse)
    for (auto& c : ch.components) c = kernel::negated(c);
  kernel::validate(ch, "generated " + g.kind);
  return ch;
}

void generate_to_file(const GenerateRequest& g) {
  if (g.output.empty()) throw OptionError("--output", "is required");
  if (!g.format.empty() && g.format != "json" && g.format != "obj" && g.format != "ply")
    throw OptionError("--format", "'" + g.format + "' is not json, obj or ply");
  io::write_chain_any(g.output, generate(g), g.format);
}

}  // namespace hsig::tasks
