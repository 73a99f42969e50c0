// hsig signature: phi_S(W) of chain files, the paper's 5-D example, or the linking matrix of many loops
// (hsig::tasks::signature), with the pairs that differ from a certificate reported on standard error.
#include <iostream>

#include "command.hpp"
#include "hsig/tasks/parse.hpp"
#include "hsig/tasks/signature.hpp"

namespace hsig::cli {

namespace {

class SignatureCommand : public Command {
 public:
  explicit SignatureCommand(CLI::App& parent) {
    app = parent.add_subcommand("signature",
                                "phi_S(W) for chain files; without inputs, the paper's 5-D example; "
                                "with --cycle LOOPS only, the linking matrix of the loops");
    app->add_option("--singular,-s", q_.singular,
                    "skeleton chain S (.json, .obj, .ply; default: none, the paper's 5-D example without --cycle)");
    app->add_option("--cycle,-w", q_.cycle, "cycle chain W (.json, .obj, .ply, .bcc loops; default: none)");
    app->add_option("--method,-m", q_.method,
                    "auto | exact | closed-form | quadrature; linking matrices: exact | closed-form | barnes-hut")
        ->capture_default_str();
    tol_ = app->add_option(
        "--tolerance,-t", tol_text_,
        "quadrature target for each entry's error estimate (default 1e-9); linking matrices by barnes-hut: the "
        "largest error estimate per entry, entries above it recomputed with theta halved (default: none, one pass)");
    pieces_ = app->add_option("--max-pieces", pieces_text_,
                              "quadrature budget of simplex-pair pieces per entry (default 4000000)");
    bcc_ = app->add_option("--bcc-samples", bcc_text_,
                           "BCC curves: points per spline span (default 0: certified, every span refined until no two "
                           "curves' control hulls meet)");
    threads_ = app->add_option("--threads", threads_text_,
                               "linking matrices: threads (default 0: every core; same result)");
    theta_ = app->add_option("--theta", theta_text_, "Barnes-Hut opening ratio in (0, 1) (default 0.5)");
    app->add_option("--json,-o", q_.json_out, "write the JSON result here ('-': standard output, the default)")
        ->check(kOutputName);
    app->add_option(
           "--certificate", q_.certificate_out,
           "linking matrices: also write the certificate (loop count, then i,j,lk per linked pair; default: none)")
        ->check(kOutputName);
    app->add_option(
        "--compare-with", q_.compare_with,
        "linking matrices: compare with a certificate; the pairs that differ are listed, exit 3 (default: none)");
    app->add_flag("--sparse", q_.sparse,
                  "exact linking matrices: the linked pairs only ('nonzero'), no loops x loops matrix (default: off; "
                  "on by itself above 4096 loops)");
    app->footer(kExitStatuses);
  }

  int run(TerminalProgress& progress) override {
    if (tol_->count()) q_.tolerance = tasks::parse_number(tol_text_, "--tolerance");
    if (pieces_->count())
      q_.max_pieces = static_cast<std::size_t>(tasks::parse_integer(pieces_text_, "--max-pieces", 1, 1LL << 40));
    if (bcc_->count()) q_.bcc_samples = static_cast<int>(tasks::parse_integer(bcc_text_, "--bcc-samples", 0, 4096));
    if (theta_->count()) q_.theta = tasks::parse_number(theta_text_, "--theta");
    if (threads_->count()) q_.threads = static_cast<int>(tasks::parse_integer(threads_text_, "--threads", 0, 1024));
    progress.prefix = "hsig signature";
    q_.progress = progress.callback();
    const auto r = tasks::signature(q_);
    progress.finish();
    tasks::write_signature_outputs(q_, r);
    if (r.status != 0) {
      std::cerr << "hsig signature: the linking matrix differs from " << r.compared_with << " on "
                << r.differences.size() << " pair(s):";
      for (std::size_t k = 0; k < r.differences.size() && k < 20; ++k)
        std::cerr << (k ? "," : "") << " (" << r.differences[k].i << ", " << r.differences[k].j
                  << "): " << r.differences[k].computed << " here, " << r.differences[k].certified << " certified";
      std::cerr << (r.differences.size() > 20 ? ", ..." : "") << "\n";
    }
    return r.status;
  }

 private:
  tasks::SignatureRequest q_;
  std::string tol_text_, pieces_text_, bcc_text_, threads_text_, theta_text_;
  CLI::Option *tol_, *pieces_, *bcc_, *threads_, *theta_;
};

}  // namespace

std::unique_ptr<Command> signature_command(CLI::App& parent) { return std::make_unique<SignatureCommand>(parent); }

}  // namespace hsig::cli
