// The firmware header of a family file (export --format header).
#pragma once

#include <string>
#include <string_view>

#include "beams/family_file.hpp"

namespace beams::output {

/// The family as a C99 header for beacon firmware: one `static const` table per beacon (ID,
/// bit string, mask, length, ON/OFF runs in ticks and us, worst/mean sigma^2 as doubles with
/// the exact values in comments) and the provenance. Throws input_error when `prefix` is not a
/// C identifier or a code has more than 64 bits (the mask's width).
std::string family_c_header(const family_file& family, std::string_view prefix);

}  // namespace beams::output
