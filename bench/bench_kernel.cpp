// Kernel benchmark: ns per simplex pair and error of each evaluator (closed forms, adaptive quadrature, the paper's
// nested GSL quadrature, the exact count), and the large-link path on the glove model with the direct double sum
// as the baseline measured in the same run.  Errors are against the exact integers (closed cycles) or against a
// tight quadrature (single open pairs).  Run: build/bench/hsig_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "hsig/io/bcc.hpp"
#include "hsig/kernel/closed_forms.hpp"
#include "hsig/kernel/exact.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/kernel/linking.hpp"
#include "hsig/kernel/partition_sum.hpp"
#include "hsig/kernel/quadrature.hpp"
#include "peak_memory.hpp"

using namespace hsig;
using namespace hsig::kernel;

namespace {

benchmark::Counter per_pair(double pairs) {
  return benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// D = 3, N = 2: a torus knot T(3,5) (1000 segments) against its core circle (1000 segments): linking -5.
struct Knot {
  Component w = torus_knot(3, 5, 1000, 2.0, 0.7);
  Component s = polygon_circle(3, 1000, 2.0, Eigen::Vector3d::Zero());
  static constexpr double expected = -5;
};

// D = 3, N = 3: an outward sphere of 2 x 40 x 80 triangles against a point inside.
struct Surface {
  Component w = sphere_surface(3, 1.0, Eigen::Vector3d::Zero(), {0, 1, 2}, 40, 80, false);
  Component s = point_cycle(Eigen::Vector3d(0.1, 0.2, 0.3));
  static constexpr double expected = 1;
};

// D = 5, N = 3: the paper's example, 960 x 1024 triangles, omega(1): -1.
struct Paper5D {
  Component w = paper5d_sphere(1.0);
  Component s = paper5d_torus();
  static constexpr double expected = -1;
};

template <class Case>
void BM_ClosedForm(benchmark::State& state) {
  Case c;
  double v = 0;
  for (auto _ : state) benchmark::DoNotOptimize(v = closed_form_phi(c.w, c.s));
  state.counters["ns_per_pair"] = per_pair(static_cast<double>(c.w.simplex_count() * c.s.simplex_count()));
  state.counters["error"] = std::abs(v - Case::expected);
}

template <class Case>
void BM_Quadrature(benchmark::State& state) {
  Case c;
  QuadratureOptions o;
  o.tolerance = state.range(0) ? std::pow(10.0, -static_cast<double>(state.range(0))) : 1e-3;
  QuadratureResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = quadrature_phi(c.w, c.s, o));
  state.counters["ns_per_pair"] = per_pair(static_cast<double>(c.w.simplex_count() * c.s.simplex_count()));
  state.counters["error"] = std::abs(r.value - Case::expected);
  state.counters["estimate"] = r.error_estimate;
  state.counters["evals_per_pair"] = static_cast<double>(r.evaluations) / (c.w.simplex_count() * c.s.simplex_count());
}

template <class Case>
void BM_Exact(benchmark::State& state) {
  Case c;
  ExactResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = exact_phi(c.w, c.s));
  // Nominal pairs (all simplex pairs) and candidates (the pairs the box cull lets through to the predicates):
  // the first figure says what the user gets per pair, the second what each exact test costs.
  state.counters["ns_per_nominal_pair"] = per_pair(static_cast<double>(c.w.simplex_count() * c.s.simplex_count()));
  state.counters["ns_per_candidate"] = per_pair(static_cast<double>(r.candidates));
  state.counters["candidates"] = static_cast<double>(r.candidates);
  state.counters["error"] = std::abs(static_cast<double>(r.value) - Case::expected);
}

// The paper's method on single pairs of the 5-D case: nested adaptive 1-D GSL quadrature of its partition-sum
// integrand (relative tolerance 1e-6), error against our quadrature at 1e-13.
template <int D>
void BM_PaperNestedGsl(benchmark::State& state) {
  Component w, s;
  if (D == 5) {
    w = paper5d_sphere(1.0);
    s = paper5d_torus();
  } else {
    Knot k;
    w = k.w;
    s = k.s;
  }
  const int N = w.simplex_order;
  const double sign = ((D - N) * (N - 1)) % 2 ? -1.0 : 1.0;
  std::vector<std::pair<Eigen::MatrixXd, Eigen::MatrixXd>> pairs;
  for (int k = 0; k < 8; ++k) {
    const std::size_t i = (k * 97) % w.simplex_count(), j = (k * 131 + 7) % s.simplex_count();
    Eigen::MatrixXd a(D, w.simplex_order), b(D, s.simplex_order);
    for (int l = 0; l < w.simplex_order; ++l) a.col(l) = w.vertices.col(w.simplex(i)[l]);
    for (int l = 0; l < s.simplex_order; ++l) b.col(l) = s.vertices.col(s.simplex(j)[l]);
    pairs.emplace_back(a, b);
  }
  double err = 0;
  long evals = 0;
  for (auto _ : state)
    for (const auto& [a, b] : pairs) {
      long e = 0;
      const double v = paper_nested_quadrature_pair(a, b, 1e-6, &e);
      evals += e;
      state.PauseTiming();
      QuadratureOptions o;
      o.tolerance = 1e-13;
      err = std::max(err, std::abs(sign * v - quadrature_pair(a, b, o).value));
      state.ResumeTiming();
    }
  state.counters["ns_per_pair"] = per_pair(static_cast<double>(pairs.size()));
  state.counters["error"] = err;
  state.counters["evals_per_pair"] = static_cast<double>(evals) / (pairs.size() * state.iterations());
}

const std::string kGlove = std::string(HSIG_SHARED_DATA) + "/curves/glove.bcc";

std::vector<Component> glove_loops() {
  static std::vector<Component> loops = sample_curves(io::read_bcc(kGlove), 1, kGlove);
  return loops;
}

std::size_t segments(const std::vector<Component>& loops) {
  std::size_t n = 0;
  for (const auto& c : loops) n += c.simplex_count();
  return n;
}

// The glove's 70 loops must be pairwise unlinked: the error is the largest |entry|.
void BM_GloveExact(benchmark::State& state) {
  if (!std::filesystem::exists(kGlove)) return state.SkipWithError("shared data not present");
  const auto loops = glove_loops();
  LinkingResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = linking_matrix_exact(loops));
  state.counters["segments"] = static_cast<double>(segments(loops));
  state.counters["max_error"] = r.matrix.cwiseAbs().maxCoeff();
  state.counters["candidates"] = static_cast<double>(r.candidates);
}

// The largest deviation of a ring_chain(rings, n) linking matrix from the known one (neighbours link +-1, the
// sign as generators.hpp works it out).
double ring_chain_error(const LinkingResult& r, int rings) {
  double err = 0;
  for (int a = 0; a < rings; ++a)
    for (int b = 0; b < rings; ++b) {
      const double e = (b == a + 1) ? (a % 2 ? 1 : -1) : (a == b + 1) ? (b % 2 ? 1 : -1) : 0;
      err = std::max(err, std::abs(r.matrix(a, b) - e));
    }
  return err;
}

// 2000 linked rings, 10^5 segments: error = largest deviation from the known matrix (neighbours +-1).
void BM_RingChainExact(benchmark::State& state) {
  const auto rings = ring_chain(2000, 50);
  LinkingResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = linking_matrix_exact(rings));
  state.counters["segments"] = static_cast<double>(segments(rings));
  state.counters["max_error"] = ring_chain_error(r, 2000);
}

// Scaling of the exact linking matrix: a chain of 2000 rings (neighbours link +-1) with 5 ... 5000 segments per
// ring, 10^4 ... 10^7 segments, on 1 or 2 threads; time, peak memory of one run (peak_MB), and the largest
// deviation from the known matrix.
void BM_LinkingScaling(benchmark::State& state) {
  const int per_ring = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  const auto rings = ring_chain(2000, per_ring);
  LinkingResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = linking_matrix_exact(rings, threads));
  state.counters["segments"] = static_cast<double>(segments(rings));
  state.counters["max_error"] = ring_chain_error(r, 2000);
  state.counters["peak_MB"] =
      hsig::bench::peak_extra_mb([&] { benchmark::DoNotOptimize(linking_matrix_exact(rings, threads)); });
}

// Chain mail: many small rings, sparse exact results (the linked pairs, no L x L matrix): range(0) rings of 50
// segments (2 * 10^4 and 2 * 10^5 rings: 10^6 and 10^7 segments), range(1) threads.  `wrong_pairs` counts the
// linked pairs that are not the known neighbours with their signs, plus the neighbours missing (0 when right).
void BM_ChainMailSparse(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  const auto rings = ring_chain(count, 50);
  LinkingResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = linking_matrix_exact(rings, threads, true));
  std::size_t wrong = static_cast<std::size_t>(count - 1) - std::min<std::size_t>(r.linked.size(), count - 1);
  for (const auto& p : r.linked) wrong += !(p.b == p.a + 1 && p.lk == (p.a % 2 ? 1 : -1));
  state.counters["loops"] = count;
  state.counters["segments"] = static_cast<double>(segments(rings));
  state.counters["wrong_pairs"] = static_cast<double>(wrong);
  state.counters["peak_MB"] =
      hsig::bench::peak_extra_mb([&] { benchmark::DoNotOptimize(linking_matrix_exact(rings, threads, true)); });
}

void BM_GloveBarnesHut(benchmark::State& state) {
  if (!std::filesystem::exists(kGlove)) return state.SkipWithError("shared data not present");
  const auto loops = glove_loops();
  LinkingResult r;
  const double theta = state.range(0) / 10.0;
  for (auto _ : state) benchmark::DoNotOptimize(r = linking_matrix_barnes_hut(loops, theta));
  state.counters["max_error"] = r.matrix.cwiseAbs().maxCoeff();
  state.counters["max_estimate"] = r.max_error_estimate;
  state.counters["far_pairs"] = static_cast<double>(r.far_pairs);
  state.counters["near_pairs"] = static_cast<double>(r.near_pairs);
}

void BM_GloveDirect(benchmark::State& state) {
  if (!std::filesystem::exists(kGlove)) return state.SkipWithError("shared data not present");
  const auto loops = glove_loops();
  LinkingResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = linking_matrix_direct(loops));
  state.counters["max_error"] = r.matrix.cwiseAbs().maxCoeff();
  state.counters["ns_per_pair"] = per_pair(static_cast<double>(r.near_pairs));
}

// Edge labels by the exact shadow index (what a roadmap or grid search asks per edge): a skeleton of random
// obstacles — 400 points in a 1000 x 1000 square (D = 2), or 40 rings of 16 segments in a 100^3 cube (D = 3) —
// against 4096 random edges, short (length ~1.4, a grid move) or long (both ends anywhere in the domain); range(2)
// multiplies the obstacles (16: 6400 points, 640 rings), which shows how each kind of query grows with them.  The
// figure is ns per edge-simplex pair (time per edge over the skeleton's simplices), per edge and per simplex
// crossing, with `crossings_per_edge` the per-obstacle counts' sum of moduli and `simplex_crossings_per_edge` the
// single simplices' shadows crossed; range(0) is D, range(1) 0 short / 1 long.
void BM_EdgeLabels(benchmark::State& state) {
  const int D = static_cast<int>(state.range(0));
  const bool long_edges = state.range(1) != 0;
  const int scale = static_cast<int>(state.range(2));  // obstacles: 400 / 40 times this, in the same domain
  state.SetLabel(std::string(long_edges ? "long" : "short") + " edges, D = " + std::to_string(D) + ", " +
                 std::to_string((D == 2 ? 400 : 40) * scale) + " obstacles");
  std::mt19937_64 rng(11);
  const double side = D == 2 ? 1000.0 : 100.0;
  std::uniform_real_distribution<double> u(0.0, side), unit(-1.0, 1.0);
  Chain skeleton;
  skeleton.dimension = D;
  std::size_t simplices = 0;
  if (D == 2) {
    for (int k = 0; k < 400 * scale; ++k) {
      Component c = point_cycle(Eigen::Vector2d(u(rng), u(rng)));
      simplices += c.simplex_count();
      skeleton.components.push_back(c);
    }
  } else {
    for (int k = 0; k < 40 * scale; ++k) {
      const Eigen::Vector3d centre(u(rng), u(rng), u(rng));
      Component ring = polygon_circle(3, 16, 3.0, centre);
      simplices += ring.simplex_count();
      skeleton.components.push_back(ring);
    }
  }
  const ShadowIndex index(skeleton, 0);
  std::vector<std::vector<double>> ends;
  for (int e = 0; e < 4096; ++e) {
    std::vector<double> a(D), b(D);
    for (int d = 0; d < D; ++d) {
      a[d] = u(rng);
      b[d] = long_edges ? u(rng) : a[d] + unit(rng);
    }
    ends.push_back(a);
    ends.push_back(b);
  }
  std::vector<std::int64_t> counts(skeleton.components.size());
  // The crossings per edge, once, untimed (a sanity figure: the same on every route).
  std::size_t crossings = 0;
  for (std::size_t e = 0; e < ends.size(); e += 2) {
    std::fill(counts.begin(), counts.end(), 0);
    const double* p[2] = {ends[e].data(), ends[e + 1].data()};
    index.crossings(p, 1, counts.data());
    for (const auto c : counts) crossings += static_cast<std::size_t>(std::abs(c));
  }
  // The crossings of the edges with single simplices' shadows, by the bare predicate (untimed): what the query must
  // decide one by one, as the per-component counts only net them (a segment through a ring's shadow tube crosses
  // it twice, with opposite signs).
  std::size_t simplex_crossings = 0;
  {
    const std::vector<double> v = shadow_direction(D, 0);
    std::vector<const double*> tau;
    for (const auto& c : skeleton.components)
      for (std::size_t k = 0; k < c.simplex_count(); ++k) {
        tau.clear();
        for (int i = 0; i < c.simplex_order; ++i) tau.push_back(c.vertices.col(c.simplex(k)[i]).data());
        for (std::size_t e = 0; e < ends.size(); e += 2) {
          const double* p[2] = {ends[e].data(), ends[e + 1].data()};
          const CrossingKind x = shadow_crossing(p, 1, tau.data(), c.simplex_order - 1, D, v.data());
          simplex_crossings += x == CrossingKind::Positive || x == CrossingKind::Negative;
        }
      }
  }
  // Timed: the index's queries alone (counts accumulate; resetting one slot per component is the caller's cost).
  for (auto _ : state)
    for (std::size_t e = 0; e < ends.size(); e += 2) {
      const double* p[2] = {ends[e].data(), ends[e + 1].data()};
      index.crossings(p, 1, counts.data());
    }
  state.counters["ns_per_pair"] = per_pair(static_cast<double>(ends.size() / 2 * simplices));
  state.counters["crossings_per_edge"] = static_cast<double>(crossings) / (ends.size() / 2);
  // Per edge, and per simplex crossing: each is a decision the query must make whatever the index — the
  // like-for-like figure between short edges (which cross almost nothing) and long ones.
  state.counters["ns_per_edge"] =
      benchmark::Counter(static_cast<double>(ends.size() / 2),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["simplex_crossings_per_edge"] = static_cast<double>(simplex_crossings) / (ends.size() / 2);
  state.counters["ns_per_simplex_crossing"] =
      benchmark::Counter(static_cast<double>(std::max<std::size_t>(simplex_crossings, 1)),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_ClosedForm<Knot>)->Name("closed_form/D3N2")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClosedForm<Surface>)->Name("closed_form/D3N3")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Quadrature<Knot>)->Name("quadrature/D3N2/tol1e-9")->Arg(9)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Quadrature<Surface>)->Name("quadrature/D3N3/tol1e-9")->Arg(9)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Quadrature<Paper5D>)->Name("quadrature/D5N3/base-rules")->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Quadrature<Paper5D>)
    ->Name("quadrature/D5N3/tol1e-6")
    ->Arg(6)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_PaperNestedGsl<3>)->Name("paper_nested_gsl/D3N2")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperNestedGsl<5>)->Name("paper_nested_gsl/D5N3")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Exact<Knot>)->Name("exact/D3N2")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Exact<Surface>)->Name("exact/D3N3")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Exact<Paper5D>)->Name("exact/D5N3")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GloveExact)->Name("glove/exact")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RingChainExact)->Name("ring_chain_2000/exact")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LinkingScaling)
    ->Name("linking_scaling/ring_chain_2000")
    ->ArgsProduct({{5, 50, 500, 5000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_ChainMailSparse)
    ->Name("linking_scaling/chain_mail_sparse")
    ->ArgsProduct({{20000, 200000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_GloveBarnesHut)
    ->Name("glove/barnes_hut/theta")
    ->Arg(5)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_EdgeLabels)->Name("edge_labels")->ArgsProduct({{2, 3}, {0, 1}, {1, 16}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GloveDirect)->Name("glove/direct_baseline")->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
