// What a library call refuses with: the message and the parameters of its input_error.
#pragma once

#include <string>
#include <vector>

#include "beams/error.hpp"

namespace beams::testing {

/// The what() of the input_error `f()` throws, or "(nothing thrown)". Other exceptions
/// propagate (a test then fails on them).
std::string error_of(auto&& f) {
  try {
    f();
  } catch (const input_error& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

/// The parameter keys (see beams::param) the input_error `f()` throws names, in order, or
/// {"(nothing thrown)"}.
std::vector<std::string> parameters_of(auto&& f) {
  try {
    f();
  } catch (const input_error& e) {
    return e.parameters();
  }
  return {"(nothing thrown)"};
}

}  // namespace beams::testing
