// The firmware header of a family file (export --format header).
#pragma once

#include <string>
#include <string_view>

#include "beams/family_file.hpp"

namespace beams::output {

/// The family as a C99 header for beacon firmware: one `static const` table per beacon,
/// PREFIX_code_ID named by the beacon's ID (ID, bit string, mask, length, ON/OFF runs in ticks
/// and us, worst/mean sigma^2 as shortest round-trip doubles with the exact values in
/// comments), PREFIX_codes[] in file order, PREFIX_COUNT, and a comment block with the
/// provenance, the timing, the design constraints and W_id the file records. Throws input_error when `prefix` is not a
/// C identifier or a code has more than 64 bits (the mask's width).
std::string family_c_header(const family_file& family, std::string_view prefix);

}  // namespace beams::output
