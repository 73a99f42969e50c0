// hsig generate: a parametric example chain (circle, torus, sphere, torus knot, the paper's 5-D torus and sphere)
// written to a chain file (hsig::tasks::generate_to_file).
#include <cmath>

#include "command.hpp"
#include "hsig/tasks/generate.hpp"
#include "hsig/tasks/parse.hpp"

namespace hsig::cli {

namespace {

class GenerateCommand : public Command {
 public:
  explicit GenerateCommand(CLI::App& parent) {
    app = parent.add_subcommand("generate", "write a parametric example chain (.json, .obj or .ply)");
    std::string kinds;
    for (const auto& k : tasks::generate_kinds()) kinds += (kinds.empty() ? "" : ", ") + k;
    app->add_option("kind", q_.kind, kinds)->required();
    app->add_option("-o,--output", q_.output,
                    "output chain file: .json (any D), .obj or .ply (D = 3); '-' or a name without an extension (a "
                    "device, a pipe) is JSON unless --format says otherwise")
        ->required()
        ->check(kOutputName);
    app->add_option("--format", q_.format,
                    "json, obj or ply, whatever the output's name (default: by its extension, JSON without one)");
    app->add_option("-n", n_, "segments (first grid resolution), 3 .. 4194304")->capture_default_str();
    app->add_option("-m", m_, "second grid resolution (surfaces), 3 .. 4194304, n x m at most 4194304")
        ->capture_default_str();
    app->add_option("--radius", radius_, "radius (circle, sphere, paper5d-sphere R_C)")->capture_default_str();
    big_r_ = app->add_option("--R", big_r_text_, "major radius (torus, torus knot: default 2; paper5d-torus R_T: 1.6)");
    small_r_ = app->add_option("--r", small_r_text_, "minor radius (default 1; paper5d-torus: 0.8)");
    app->add_option("--p", p_, "torus knot: turns about the z axis")->capture_default_str();
    app->add_option("--q", qq_, "torus knot: turns about the core circle")->capture_default_str();
    app->add_option("--dimension,-D", dimension_, "ambient dimension, 2 .. 16")->capture_default_str();
    app->add_option("--center", center_, "centre, comma separated (default: the origin)");
    app->add_option("--axes", axes_,
                    "coordinate axes of the plane / 3-space, comma separated (default: 0,1 or 0,1,2)");
    app->add_option("--shift", shift_, "paper5d-sphere: x5 offset")->capture_default_str();
    app->add_flag("--parameter-order", q_.parameter_order,
                  "surfaces: orient by parameter order instead of outward (default: outward)");
    app->add_flag("--reverse", q_.reverse, "reverse the orientation (default: as generated)");
    app->footer(kExitStatuses);
  }

  int run(TerminalProgress&) override {
    q_.n = static_cast<int>(tasks::parse_integer(n_, "-n", 3, 1 << 22));
    q_.m = static_cast<int>(tasks::parse_integer(m_, "-m", 3, 1 << 22));
    q_.radius = tasks::parse_number(radius_, "--radius");
    if (big_r_->count()) q_.R = tasks::parse_number(big_r_text_, "--R");
    if (small_r_->count()) q_.r = tasks::parse_number(small_r_text_, "--r");
    q_.p = static_cast<int>(tasks::parse_integer(p_, "--p", -1000, 1000));
    q_.q = static_cast<int>(tasks::parse_integer(qq_, "--q", -1000, 1000));
    q_.dimension = static_cast<int>(tasks::parse_integer(dimension_, "--dimension", 2, 16));
    q_.shift = tasks::parse_number(shift_, "--shift");
    if (!center_.empty()) q_.center = tasks::parse_numbers(center_, "--center");
    if (!axes_.empty())
      for (double a : tasks::parse_numbers(axes_, "--axes")) {
        if (a != std::floor(a) || a < 0 || a > 15)
          throw tasks::OptionError("--axes", "entries are axis numbers 0 .. 15");
        q_.axes.push_back(static_cast<int>(a));
      }
    tasks::generate_to_file(q_);
    return 0;
  }

 private:
  tasks::GenerateRequest q_;
  std::string n_ = "64", m_ = "32", radius_ = "1", big_r_text_, small_r_text_, p_ = "2", qq_ = "3", dimension_ = "3",
              shift_ = "0", center_, axes_;
  CLI::Option *big_r_, *small_r_;
};

}  // namespace

std::unique_ptr<Command> generate_command(CLI::App& parent) { return std::make_unique<GenerateCommand>(parent); }

}  // namespace hsig::cli
