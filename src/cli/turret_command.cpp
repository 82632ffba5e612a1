// Placeholder: filled by its issue.
#include <stdexcept>

#include "cli/commands.hpp"

namespace beams::cli {

int run_turret(arguments) { throw std::runtime_error("turret: not built yet"); }

}  // namespace beams::cli
