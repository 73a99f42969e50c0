// The exceptions every hsig library throws, by what went wrong: bad input, degenerate geometry, a failed
// correctness check, a resource bound.  The command line maps them to its exit statuses (2, 2, 3, 1).
#pragma once

#include <stdexcept>
#include <string>

namespace hsig::kernel {

/// Malformed or out-of-range input: a file that does not parse, a bad index, mixed dimensions, NaN, an option out
/// of range.  The message names the file (or option) and the place.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Geometry that is degenerate for the invariant: W meets S, or passes too close for the requested tolerance.
class DegenerateGeometry : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A shadow direction (or phi base point) in special position for the input.  Callers retry with the next one;
/// it only reaches a user when every attempt fails, as a DegenerateGeometry.
class DegenerateDirection : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A correctness check failed: e.g. a skeleton that does not generate the obstacles' homology, or skeleton points
/// outside their obstacle.  The message names the check and the evidence.
class CheckFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Input larger than a stated limit (cells, points, vertices): refused before anything is allocated for it.  A kind
/// of bad input (exit status 2); the message gives the limit.
class LimitExceeded : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace hsig::kernel
