// The hsig command's parts (internal to tools/cli/): a subcommand defines its options on the CLI11 app, turns what
// was given into its task's request and reports the result; what every subcommand shares is here.  A subcommand
// calls the task library (hsig::tasks) only.
#pragma once

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>

#include "hsig/tasks/errors.hpp"

namespace hsig::cli {

inline constexpr const char* kExitStatuses =
    "Exit status: 0 success; 1 no path or class found within the bounds; 2 bad input or option; 3 a correctness "
    "check failed.";

/// A status line on a terminal, overwritten in place; finished with a newline when the task ends.
struct TerminalProgress {
  bool tty = ::isatty(2) != 0;
  bool dirty = false;
  std::string prefix;
  std::function<void(const std::string&)> callback() {
    if (!tty) return {};
    return [this](const std::string& s) {
      std::fprintf(stderr, "\r%s: %s   ", prefix.c_str(), s.c_str());
      dirty = true;
    };
  }
  void finish() {
    if (dirty) std::fprintf(stderr, "\n");
    dirty = false;
  }
  ~TerminalProgress() { finish(); }
};

/// One subcommand: its options are bound to the object's members when it is made; run() builds the request from
/// them, calls the task, writes the outputs and returns the exit status.  Numeric options arrive as text and are
/// converted by the task library's parsers, so that NaN, infinity, trailing junk and out-of-range values are
/// refused with the option's name (CLI11 would accept "nan" for a double).
class Command {
 public:
  virtual ~Command() = default;
  CLI::App* app = nullptr;  ///< the subcommand, owned by the parent app
  virtual int run(TerminalProgress& progress) = 0;
};

std::unique_ptr<Command> signature_command(CLI::App& parent);
std::unique_ptr<Command> generate_command(CLI::App& parent);
std::unique_ptr<Command> skeleton_command(CLI::App& parent);
std::unique_ptr<Command> plan_command(CLI::App& parent);

/// The value a named choice stands for; anything else is an OptionError listing the names ("must be a, b or c").
template <class T>
T choice(const std::string& text, const std::string& option, std::initializer_list<std::pair<const char*, T>> values) {
  std::string names;
  std::size_t i = 0;
  for (const auto& [name, value] : values) {
    if (text == name) return value;
    names += std::string(i == 0 ? "" : i + 1 == values.size() ? " or " : ", ") + name;
    ++i;
  }
  throw tasks::OptionError(option, "must be " + names + ", not '" + text + "'");
}

/// Output options: an empty name writes nothing, so it is refused (a path, or '-' for standard output).
inline const CLI::Validator kOutputName(
    [](std::string& name) {
      return name.empty() ? std::string("names no file (give a path, or '-' for standard output)") : std::string();
    },
    "");

}  // namespace hsig::cli
