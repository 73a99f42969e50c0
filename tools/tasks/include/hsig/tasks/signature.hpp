// The signature task: phi_S(W) for two chain files, the linking matrix of a loop collection, or — with no input —
// the paper's 5-D example (section 6.1).  Request in, result out; the JSON in one place.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hsig/io/linking_certificate.hpp"

namespace hsig::tasks {

/// What to evaluate (see the file comment) and how.
struct SignatureRequest {
  std::string singular;  ///< S: a chain file; empty with `cycle` given: the linking matrix of `cycle`'s loops
  std::string cycle;     ///< W: a chain file, OBJ/PLY polylines or BCC curves; both empty: the paper's example
  /// auto | exact | closed-form | quadrature; for linking matrices exact | closed-form | barnes-hut (auto = exact).
  std::string method = "auto";
  std::optional<double> tolerance;        ///< quadrature: target for each entry's error estimate (default 1e-9);
                                          ///< Barnes–Hut linking: largest error estimate per entry (default 0: none)
  std::optional<std::size_t> max_pieces;  ///< quadrature: simplex-pair pieces per entry (default 4,000,000)
  std::optional<int> bcc_samples;         ///< BCC input: points per span (0 or none: certified refinement)
  std::optional<double> theta;            ///< Barnes–Hut opening ratio (default 0.5)
  std::optional<int> threads;             ///< linking matrices: threads (0 or none: every core)
  std::string json_out;                   ///< empty or "-": standard output
  std::string certificate_out;            ///< linking matrices: also write the certificate ("i,j,lk" lines) here
  std::string compare_with;               ///< linking matrices: a certificate to compare with (exit 3 if it differs)
  /// Linking matrices by the exact method: the linked pairs only, no L x L matrix (also chosen by itself above
  /// kDenseLinkingLoops loops); another method refuses it.
  bool sparse = false;
  std::function<void(const std::string&)> progress;  ///< optional status lines
};

/// Loop collections larger than this get a sparse exact result (the linked pairs, no L x L matrix) by themselves.
constexpr std::size_t kDenseLinkingLoops = 4096;

/// The evaluated matrix and how it was obtained.
struct SignatureResult {
  /// What was evaluated.
  enum class Mode {
    Pairwise,     ///< phi_{S_j}(W_i) of two chain files
    Linking,      ///< the linking matrix of one loop collection
    PaperExample  ///< the paper's 5-D example
  };
  Mode mode = Mode::Pairwise;              ///< what was evaluated
  int dimension = 0;                       ///< D
  int N = 0;                               ///< W is an (N-1)-chain
  std::string method;                      ///< the method used ("mixed" when rows differ)
  std::vector<std::string> row_methods;    ///< per row when mixed
  std::vector<std::string> rows;           ///< component names of W (loops for linking matrices)
  std::vector<std::string> columns;        ///< component names of S (loops for linking matrices)
  Eigen::MatrixXd phi;                     ///< rows x columns (empty for a sparse linking result)
  bool sparse = false;                     ///< linking matrices: `linked` is the result, `phi` is empty
  std::vector<kernel::LinkedPair> linked;  ///< exact linking matrices: the linked pairs, increasing (a, b)
  Eigen::MatrixXd error_estimate;          ///< per entry
  std::vector<bool> closed;                ///< per row
  std::size_t evaluations = 0;             ///< quadrature integrand evaluations
  std::size_t degenerate_simplices = 0;    ///< flat simplices in the inputs (valid, counted)
  std::size_t welded_vertices = 0;         ///< vertices at exactly the point of an earlier one, welded into it
  std::size_t segments = 0;                ///< linking matrices: segments over all loops
  std::string bcc_sampling;                ///< BCC input: "certified" (refined until proven) or "fixed" (--bcc-samples)
  std::optional<int> bcc_samples;          ///< BCC input with --bcc-samples: the samples per span used
  std::optional<std::size_t> bcc_spans;    ///< BCC input, certified: the spans of the splines (`segments`: after)
  std::optional<int> bcc_rounds;           ///< BCC input, certified: refinement rounds
  std::optional<double> max_error_estimate;            ///< Barnes–Hut: the largest entry of error_estimate
  std::optional<double> bh_tolerance;                  ///< Barnes–Hut: the tolerance asked for (--tolerance)
  std::size_t refined_pairs = 0;                       ///< Barnes–Hut: loop-pair walks repeated with theta halved
  std::size_t near_pairs = 0;                          ///< Barnes–Hut: segment pairs in closed form
  std::size_t far_pairs = 0;                           ///< Barnes–Hut: cluster pairs by the expansion
  std::string compared_with;                           ///< with compare_with: the certificate file
  std::vector<io::CertificateDifference> differences;  ///< with compare_with: the pairs that differ
  int status = 0;                                      ///< exit status: 0, or 3 when the certificate differs
  std::string example;                                 ///< the paper example's description
  double seconds = 0;                                  ///< wall-clock time
};

/// Runs the request.  Throws OptionError / kernel::InputError for bad input (exit 2), kernel::DegenerateGeometry
/// when W meets S.
SignatureResult signature(const SignatureRequest& request);

/// The JSON the command line prints (docs/json-output.md, schema docs/schema/signature.schema.json).
nlohmann::json signature_json(const SignatureResult& result);
/// Writes the request's outputs (the JSON, and the certificate when asked) together, all or nothing.
void write_signature_outputs(const SignatureRequest& request, const SignatureResult& result);

}  // namespace hsig::tasks
