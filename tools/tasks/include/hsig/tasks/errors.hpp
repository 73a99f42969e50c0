// Errors of the task layer, and the exit status the command line gives each kind of failure (docs/design.md §8):
// 0 success, 1 no path or class within the bounds, 2 bad input or option, 3 a failed correctness check.
#pragma once

#include <exception>
#include <string>

#include "hsig/kernel/errors.hpp"

namespace hsig::tasks {

/// An option that is malformed, out of range, or does not apply to the input: the message starts with the
/// option's name ("--threads: ...").
class OptionError : public kernel::InputError {
 public:
  /// `option` as the command line spells it ("--threads"), `why` in words.
  OptionError(const std::string& option, const std::string& why)
      : kernel::InputError(option + ": " + why), option_(option) {}
  /// The option's name.
  const std::string& option() const { return option_; }

 private:
  std::string option_;
};

/// The command line's exit statuses.
enum ExitStatus : int {
  kSuccess = 0,     ///< the task succeeded
  kNoResult = 1,    ///< no path or class within the bounds
  kBadInput = 2,    ///< bad input or option
  kCheckFailed = 3  ///< a correctness check failed
};

/// The exit status for an exception thrown by a task: kCheckFailed for kernel::CheckFailed, kBadInput otherwise.
int exit_status_of(const std::exception& e);
/// A one-line message for the user: "error: ...", "degenerate geometry: ...", "check failed: ...".
std::string message_of(const std::exception& e);

}  // namespace hsig::tasks
