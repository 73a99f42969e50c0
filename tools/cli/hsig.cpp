// The hsig command line: each subcommand (signature, generate, skeleton, plan) defines its options and calls its
// task in the task library; main parses, runs the one given and turns an error into its exit status: 0 success,
// 1 no path or class within the bounds, 2 bad input or option, 3 a failed correctness check.
#include <iostream>
#include <memory>
#include <vector>

#include "command.hpp"

int main(int argc, char** argv) {
  using namespace hsig::cli;
  CLI::App app{
      "hsig: homology-class invariants of cycles in punctured Euclidean spaces, and topology-aware path "
      "search"};
  app.require_subcommand(0, 1);
  app.footer(kExitStatuses);
  bool version = false;
  app.add_flag("--version", version, "print the version and exit");
  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(signature_command(app));
  commands.push_back(generate_command(app));
  commands.push_back(skeleton_command(app));
  commands.push_back(plan_command(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (version) {
    std::cout << "hsig " << HSIG_VERSION << "\n";
    return 0;
  }
  TerminalProgress progress;
  try {
    for (const auto& c : commands)
      if (*c->app) return c->run(progress);
  } catch (const std::exception& e) {
    progress.finish();
    std::cerr << "hsig: " << hsig::tasks::message_of(e) << "\n";
    return hsig::tasks::exit_status_of(e);
  }
  std::cerr << app.help();
  return 2;
}
