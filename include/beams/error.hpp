// Error types: user errors that name their parameters, and detected arithmetic overflow.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace beams {

/// A parameter's name inside an error message. The library writes
///   throw input_error(fmt::format("invalid {} '{}': must be > 0", param("step"), text));
/// so the message names the parameter by its library key ("invalid step '0': ..." from
/// what()), and a front end can name it its own way: the command line renames every key to
/// its flag ("--step", or "--window-step" where a subcommand spells it so) with
/// input_error::message(). Keys are lower case letters, digits and '_'.
std::string param(std::string_view key);

/// `text` with each parameter param() names in it spelt `name(key)`: how a front end names
/// the parameters of a library text that is not an error (input_error::message for one).
std::string with_parameter_names(std::string_view text,
                                 const std::function<std::string(std::string_view key)>& name);

/// A bad input from the user (option, value, code, window). The message quotes the input
/// and names the parameters it is about (see param()). The command line prints it on one
/// line and exits with status 2.
class input_error : public std::runtime_error {
 public:
  explicit input_error(const std::string& message);
  explicit input_error(const char* message) : input_error(std::string(message)) {}

  /// The keys the message names through param(), in order of appearance.
  const std::vector<std::string>& parameters() const noexcept { return parameters_; }
  /// The message with each named parameter spelt `name(key)`; what() spells it `key`.
  std::string message(const std::function<std::string(std::string_view key)>& name) const;

 private:
  std::string template_;  ///< the message with param() markers
  std::vector<std::string> parameters_;
};

/// Exact integer arithmetic would have overflowed. Never wrapped: the computation stops.
/// Raised for inputs whose magnitudes exceed what the fast engine represents; also exit 2.
class overflow_error : public input_error {
 public:
  using input_error::input_error;
};

}  // namespace beams
