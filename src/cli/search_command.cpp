// Placeholder: filled by its issue.
#include <stdexcept>

#include "cli/commands.hpp"

namespace beams::cli {

int run_search(arguments) { throw std::runtime_error("search: not built yet"); }

}  // namespace beams::cli
