// Placeholder: filled by its issue.
#include <stdexcept>

#include "cli/commands.hpp"

namespace beams::cli {

int run_candidates(arguments) { throw std::runtime_error("candidates: not built yet"); }

}  // namespace beams::cli
