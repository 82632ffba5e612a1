// Error types: user errors that name their input, and detected arithmetic overflow.
#pragma once

#include <stdexcept>
#include <string>

namespace beams {

/// A bad input from the user (option, value, code, window). The message quotes the input.
/// The command line prints it on one line and exits with status 2.
class input_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Exact integer arithmetic would have overflowed. Never wrapped: the computation stops.
/// Raised for inputs whose magnitudes exceed what the fast engine represents; also exit 2.
class overflow_error : public input_error {
 public:
  using input_error::input_error;
};

}  // namespace beams
