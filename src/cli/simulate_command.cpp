// Placeholder: filled by its issue.
#include <stdexcept>

#include "cli/commands.hpp"

namespace beams::cli {

int run_simulate(arguments) { throw std::runtime_error("simulate: not built yet"); }

}  // namespace beams::cli
