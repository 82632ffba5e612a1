// Placeholder: filled by its issue.
#include <stdexcept>

#include "cli/commands.hpp"

namespace beams::cli {

int run_plot(arguments) { throw std::runtime_error("plot: not built yet"); }

}  // namespace beams::cli
