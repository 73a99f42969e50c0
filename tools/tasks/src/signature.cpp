#include "hsig/tasks/signature.hpp"

#include <chrono>
#include <cmath>
#include <optional>

#include "hsig/io/bcc.hpp"
#include "hsig/io/chain_files.hpp"
#include "hsig/io/file_kind.hpp"
#include "hsig/io/output_set.hpp"
#include "hsig/kernel/certified_linking.hpp"
#include "hsig/kernel/curves.hpp"
#include "hsig/kernel/generators.hpp"
#include "hsig/kernel/linking.hpp"
#include "hsig/kernel/signature.hpp"
#include "hsig/tasks/errors.hpp"
#include "hsig/tasks/limits.hpp"

namespace hsig::tasks {

namespace {

// f(), with the kernel's messages about loops prefixed by the file they came from (the kernel knows the loops, not
// the file).
template <class F>
auto naming_file(const std::string& file, F&& f) {
  auto named = [&](const std::string& m) { return m.rfind(file, 0) == 0 ? m : file + ": " + m; };
  try {
    return f();
  } catch (const kernel::DegenerateGeometry& e) {
    throw kernel::DegenerateGeometry(named(e.what()));
  } catch (const kernel::LimitExceeded& e) {
    throw kernel::LimitExceeded(named(e.what()));
  } catch (const kernel::InputError& e) {
    throw kernel::InputError(named(e.what()));
  }
}

using nlohmann::json;

// The paper's section 6.1 example: S the 2-torus (r = 0.8, R_T = 1.6), W the spheres omega(1), omega(2), omega'(1).
void paper_example(kernel::Chain& S, kernel::Chain& W) {
  S.dimension = W.dimension = 5;
  S.components = {kernel::paper5d_torus()};
  W.components = {kernel::paper5d_sphere(1.0), kernel::paper5d_sphere(2.0),
                  kernel::paper5d_sphere(std::sqrt(2.0), 1.0)};
  W.components[0].name = "omega(1)";
  W.components[1].name = "omega(2)";
  W.components[2].name = "omega'(1)";
}

json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json r = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) r.push_back(m(i, j));
    rows.push_back(r);
  }
  return rows;
}

// The linking method and its options as the request gives them; an option another method does not take is refused.
kernel::LinkingOptions linking_options(const SignatureRequest& q) {
  kernel::LinkingOptions opt;
  const std::string m = q.method == "auto" ? "exact" : q.method;
  if (m == "exact")
    opt.method = kernel::LinkingMethod::Exact;
  else if (m == "closed-form")
    opt.method = kernel::LinkingMethod::Direct;
  else if (m == "barnes-hut")
    opt.method = kernel::LinkingMethod::BarnesHut;
  else
    throw OptionError("--method",
                      "linking matrices take auto, exact, closed-form or barnes-hut, not '" + q.method + "'");
  if (q.theta && opt.method != kernel::LinkingMethod::BarnesHut)
    throw OptionError("--theta", "applies to --method barnes-hut only");
  opt.theta = q.theta.value_or(0.5);
  if (q.threads && (*q.threads < 0 || *q.threads > 1024)) throw OptionError("--threads", "must be in 0 .. 1024");
  opt.threads = q.threads.value_or(0);
  if (!(opt.theta > 0 && opt.theta < 1)) throw OptionError("--theta", "must lie in (0, 1)");
  if (q.tolerance && opt.method != kernel::LinkingMethod::BarnesHut)
    throw OptionError("--tolerance", "applies to linking matrices with --method barnes-hut only (and to quadrature)");
  opt.tolerance = q.tolerance.value_or(0.0);
  if (!(opt.tolerance >= 0) || !std::isfinite(opt.tolerance)) throw OptionError("--tolerance", "must be a number >= 0");
  if (q.sparse && opt.method != kernel::LinkingMethod::Exact)
    throw OptionError("--sparse", "applies to exact linking matrices only (the other methods give every entry)");
  return opt;
}

// The loops of the cycle file: BCC splines certified (their linking counted there when the method is exact: then
// `counted` holds it) or sampled, or a chain file's components welded into loops.
std::vector<kernel::Component> linking_loops(const SignatureRequest& q, const kernel::LinkingOptions& opt,
                                             SignatureResult& r, std::optional<kernel::LinkingResult>& counted) {
  const bool bcc = io::has_extension(q.cycle, ".bcc");
  std::vector<kernel::Component> loops;
  if (bcc && q.bcc_samples.value_or(0) == 0) {
    // The splines' own linking numbers: spans refined until no two curves' control hulls meet (certified_linking).
    const kernel::CurveSet curves = io::read_bcc(q.cycle);
    if (curves.curves.empty()) throw kernel::InputError(q.cycle + ": the file holds no curves");
    kernel::CertifyOptions co;
    co.threads = opt.threads;
    co.max_memory_bytes = default_memory_bound();
    co.count = opt.method == kernel::LinkingMethod::Exact;  // another method counts the polygons itself
    co.sparse = co.count && (q.sparse || curves.curves.size() > kDenseLinkingLoops);
    auto cert = naming_file(q.cycle, [&] { return kernel::certified_linking(curves, q.cycle, co); });
    loops = std::move(cert.loops);
    r.bcc_sampling = "certified";
    r.bcc_spans = cert.spans;
    r.bcc_rounds = cert.rounds;
    if (opt.method == kernel::LinkingMethod::Exact) counted = std::move(cert.linking);
  } else if (bcc) {
    if (*q.bcc_samples < 1 || *q.bcc_samples > 4096) throw OptionError("--bcc-samples", "must be in 0 .. 4096");
    loops = io::read_bcc_loops(q.cycle, *q.bcc_samples);
    r.bcc_samples = *q.bcc_samples;
    r.bcc_sampling = "fixed";
  } else {
    const kernel::Chain W = io::read_chain_any(q.cycle);
    if (W.dimension != 3) throw kernel::InputError(q.cycle + ": linking matrices need loops in R^3");
    for (const auto& c : W.components) {
      std::size_t m = 0;
      loops.push_back(kernel::welded(c, &m));  // closed is a property of the geometry (kernel::welded)
      r.welded_vertices += m;
    }
  }
  if (loops.empty()) throw kernel::InputError(q.cycle + ": no loops to link");
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const auto& c = loops[i];
    if (c.simplex_order != 2 || !kernel::is_closed(c))
      throw kernel::InputError(q.cycle + ": component " + std::to_string(i) + " ('" + c.name +
                               "') is not a closed polygonal loop");
  }
  return loops;
}

SignatureResult linking(const SignatureRequest& q) {
  if (q.max_pieces) throw OptionError("--max-pieces", "does not apply to linking matrices (no quadrature)");
  // The certificate is read first: a bad one must not cost a whole computation.
  std::optional<io::LinkingCertificate> certificate;
  if (!q.compare_with.empty()) certificate = io::read_linking_certificate(q.compare_with);
  kernel::LinkingOptions opt = linking_options(q);
  if (q.bcc_samples && !io::has_extension(q.cycle, ".bcc"))
    throw OptionError("--bcc-samples", "applies to BCC curve files only");
  SignatureResult r;
  r.mode = SignatureResult::Mode::Linking;
  r.dimension = 3;
  r.N = 2;
  r.method = kernel::to_string(opt.method);
  std::optional<kernel::LinkingResult> counted;
  const std::vector<kernel::Component> loops = linking_loops(q, opt, r, counted);
  opt.sparse = opt.method == kernel::LinkingMethod::Exact && (q.sparse || loops.size() > kDenseLinkingLoops);
  kernel::LinkingResult lr =
      counted ? std::move(*counted) : naming_file(q.cycle, [&] { return kernel::linking_matrix(loops, opt); });
  r.sparse = opt.sparse;
  r.linked = std::move(lr.linked);
  for (const auto& c : loops) {
    r.rows.push_back(c.name);
    r.segments += c.simplex_count();
    r.degenerate_simplices += kernel::degenerate_simplices(c);
  }
  r.columns = r.rows;
  r.phi = lr.matrix;
  r.error_estimate = Eigen::MatrixXd::Zero(lr.matrix.rows(), lr.matrix.cols());
  r.closed.assign(loops.size(), true);
  if (opt.method == kernel::LinkingMethod::BarnesHut) {
    r.error_estimate = lr.error_estimate;
    r.max_error_estimate = lr.max_error_estimate;
    if (q.tolerance) r.bh_tolerance = opt.tolerance;
    r.refined_pairs = lr.refined_pairs;
    r.near_pairs = lr.near_pairs;
    r.far_pairs = lr.far_pairs;
  }
  if (certificate) {
    r.compared_with = q.compare_with;
    r.differences = r.sparse ? io::compare_with_certificate(loops.size(), r.linked, *certificate, q.compare_with)
                             : io::compare_with_certificate(lr.matrix, *certificate, q.compare_with);
    r.status = r.differences.empty() ? 0 : 3;
  }
  return r;
}

SignatureResult pairwise(const SignatureRequest& q) {
  if (q.sparse) throw OptionError("--sparse", "applies to linking matrices (one loop collection) only");
  if (q.theta) throw OptionError("--theta", "applies to linking matrices with --method barnes-hut only");
  if (!q.certificate_out.empty())
    throw OptionError("--certificate", "applies to linking matrices (one loop collection) only");
  if (!q.compare_with.empty())
    throw OptionError("--compare-with", "applies to linking matrices (one loop collection) only");
  if (q.threads) throw OptionError("--threads", "applies to linking matrices (one loop collection) only");
  kernel::Chain S, W;
  std::string s_name = q.singular, w_name = q.cycle;
  SignatureResult r;
  if (q.singular.empty() && q.cycle.empty()) {
    paper_example(S, W);
    s_name = "paper torus";
    w_name = "paper spheres";
    r.mode = SignatureResult::Mode::PaperExample;
    r.example = "paper section 6.1: D = 5, N = 3, torus r = 0.8, R_T = 1.6";
  } else {
    if (q.singular.empty() || q.cycle.empty())
      throw OptionError("--singular", "give both --singular and --cycle (or neither)");
    const bool bcc = io::has_extension(q.singular, ".bcc") || io::has_extension(q.cycle, ".bcc");
    if (q.bcc_samples && !bcc) throw OptionError("--bcc-samples", "applies to BCC curve files only");
    const int samples = q.bcc_samples.value_or(0) == 0 ? 4 : *q.bcc_samples;
    S = io::read_chain_any(q.singular, samples);
    W = io::read_chain_any(q.cycle, samples);
  }
  kernel::SignatureOptions opt;
  try {
    opt.method = kernel::method_from_string(q.method);
  } catch (const kernel::InputError&) {
    throw OptionError("--method", "must be auto, exact, closed-form or quadrature, not '" + q.method + "'");
  }
  opt.tolerance = q.tolerance.value_or(1e-9);
  if (!(opt.tolerance > 0) || !std::isfinite(opt.tolerance))
    throw OptionError("--tolerance", "must be a positive number");
  opt.max_pieces = q.max_pieces.value_or(4000000);
  if (opt.max_pieces < 1) throw OptionError("--max-pieces", "must be at least 1");
  opt.progress = q.progress;
  const kernel::SignatureResult s = kernel::signature(S, W, opt, s_name, w_name);
  r.dimension = s.dimension;
  r.N = s.N;
  bool uniform = true;
  for (auto m : s.row_method) uniform = uniform && m == s.row_method.front();
  r.method = uniform ? kernel::to_string(s.row_method.front()) : "mixed";
  if (!uniform)
    for (auto m : s.row_method) r.row_methods.push_back(kernel::to_string(m));
  for (const auto& c : W.components) r.rows.push_back(c.name);
  for (const auto& c : S.components) r.columns.push_back(c.name);
  r.phi = s.phi;
  r.error_estimate = s.error_estimate;
  r.closed = s.closed;
  r.evaluations = s.evaluations;
  r.degenerate_simplices = s.degenerate_simplices;
  r.welded_vertices = s.welded_vertices;
  return r;
}

}  // namespace

SignatureResult signature(const SignatureRequest& q) {
  const auto t0 = std::chrono::steady_clock::now();
  SignatureResult r = !q.cycle.empty() && q.singular.empty() ? linking(q) : pairwise(q);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

namespace {

// Closed rows are integers up to the evaluator's error: printed as integers, with the largest deviation.
void add_integer_rows(json& j, const SignatureResult& r) {
  json integer = json::array();
  double max_dev = 0;
  bool any_closed = false;
  for (Eigen::Index i = 0; i < r.phi.rows(); ++i) {
    if (!r.closed[static_cast<std::size_t>(i)]) {
      integer.push_back(nullptr);
      continue;
    }
    any_closed = true;
    json row = json::array();
    for (Eigen::Index k = 0; k < r.phi.cols(); ++k) {
      const double v = std::round(r.phi(i, k));
      row.push_back(static_cast<long long>(v));
      max_dev = std::max(max_dev, std::abs(r.phi(i, k) - v));
    }
    integer.push_back(row);
  }
  if (any_closed && !r.sparse) {
    j["integer"] = integer;
    j["max_deviation"] = max_dev;
  }
}

// What a linking matrix adds: its loops and segments, the spline sampling, Barnes–Hut's estimates, the linked pairs
// and the comparison with a certificate.
void add_linking_fields(json& j, const SignatureResult& r) {
  j["loops"] = r.rows.size();
  j["segments"] = r.segments;
  if (!r.bcc_sampling.empty()) j["bcc_sampling"] = r.bcc_sampling;
  if (r.bcc_samples) j["bcc_samples"] = *r.bcc_samples;
  if (r.bcc_spans) j["bcc_spans"] = *r.bcc_spans;
  if (r.bcc_rounds) j["bcc_refinement_rounds"] = *r.bcc_rounds;
  if (r.max_error_estimate) {
    // Barnes–Hut: each entry's estimated error, and whether every entry's estimate keeps it nearer its integer
    // than any other (deviation + estimate < 1/2): an estimate, not a proof (the exact method is).
    j["error_estimate"] = matrix_json(r.error_estimate);
    j["max_error_estimate"] = *r.max_error_estimate;
    if (r.bh_tolerance) j["tolerance"] = *r.bh_tolerance;
    bool safe = true;
    for (Eigen::Index a = 0; a < r.phi.rows(); ++a)
      for (Eigen::Index b = 0; b < r.phi.cols(); ++b)
        safe = safe && std::abs(r.phi(a, b) - std::round(r.phi(a, b))) + r.error_estimate(a, b) < 0.5;
    j["rounding_within_estimate"] = safe;
    j["refined_pairs"] = r.refined_pairs;
    j["near_pairs"] = r.near_pairs;
    j["far_pairs"] = r.far_pairs;
  }
  json nz = json::array();
  if (r.sparse) {
    for (const auto& p : r.linked) nz.push_back({p.a, p.b, p.lk});
  } else {
    for (Eigen::Index a = 0; a < r.phi.rows(); ++a)
      for (Eigen::Index b = a + 1; b < r.phi.cols(); ++b) {
        const long long v = std::llround(r.phi(a, b));
        if (v != 0) nz.push_back({a, b, v});
      }
  }
  j["nonzero"] = nz;
  j["sparse"] = r.sparse;
  if (!r.compared_with.empty()) {
    json diff = json::array();
    for (const auto& d : r.differences) diff.push_back({d.i, d.j, d.computed, d.certified});
    j["comparison"] =
        json{{"certificate", r.compared_with}, {"matches", r.differences.empty()}, {"differences", diff}};
  }
}

}  // namespace

json signature_json(const SignatureResult& r) {
  json j;
  if (!r.example.empty()) j["example"] = r.example;
  j["mode"] = r.mode == SignatureResult::Mode::Linking ? "linking-matrix" : "signature";
  j["dimension"] = r.dimension;
  j["N"] = r.N;
  j["method"] = r.method;
  if (!r.row_methods.empty()) j["row_methods"] = r.row_methods;
  j["rows"] = r.rows;
  j["columns"] = r.columns;
  if (!r.sparse) j["phi"] = matrix_json(r.phi);
  if (r.mode != SignatureResult::Mode::Linking) j["error_estimate"] = matrix_json(r.error_estimate);
  json closed = json::array();
  for (bool c : r.closed) closed.push_back(c);
  j["closed"] = closed;
  add_integer_rows(j, r);
  if (r.evaluations) j["evaluations"] = r.evaluations;
  j["degenerate_simplices"] = r.degenerate_simplices;
  j["welded_vertices"] = r.welded_vertices;
  if (r.mode == SignatureResult::Mode::Linking) add_linking_fields(j, r);
  j["seconds"] = r.seconds;
  return j;
}

void write_signature_outputs(const SignatureRequest& request, const SignatureResult& result) {
  io::OutputSet out;
  out.add(request.json_out.empty() ? "-" : request.json_out,
          signature_json(result).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  if (!request.certificate_out.empty())
    out.add(request.certificate_out, result.sparse ? io::linking_certificate_text(result.rows.size(), result.linked)
                                                   : io::linking_certificate_text(result.phi));
  out.commit();
}

}  // namespace hsig::tasks
