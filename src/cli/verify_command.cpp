// Placeholder: filled by its issue.
#include <stdexcept>

#include "cli/commands.hpp"

namespace beams::cli {

int run_verify(arguments) { throw std::runtime_error("verify: not built yet"); }

}  // namespace beams::cli
