// Placeholder: filled by its issue.
#include <stdexcept>

#include "cli/commands.hpp"

namespace beams::cli {

int run_table(arguments) { throw std::runtime_error("table: not built yet"); }

}  // namespace beams::cli
