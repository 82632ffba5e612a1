// The receiver's decoder of a family file as C99 (export --format decoder).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "beams/family_file.hpp"
#include "beams/timing_model.hpp"
#include "beams/robot.hpp"
#include "beams/units.hpp"

namespace beams::output {

/// The timing model the decoder is generated for (docs/design.md section 4): a true burst B
/// is measured in [B + m - t(B), B + m + t(B)], a gap G in [G - m - t(G), G - m + t(G)],
/// t(d) = max(tolerance, relative * d), ticks. All zero: the exact predicate.

/// What export --format decoder writes: a header and a source that includes it by name.
struct decoder_files {
  std::string header, source;
};

/// The decoder pair for `family`: `PREFIX_consistent` and `PREFIX_decode` (the library's
/// decode on measured durations in whole ticks, int32_t, no allocation: every bound of the
/// model is precomputed as a whole number of ticks, floor or ceiling of the exact rational,
/// which is exact for whole-tick inputs), and the sigma_id^2 lookup by measured span from
/// `table` (robot.hpp's span_variance_table), in ticks^2 and, with a turret speed, deg^2.
/// `header_name` is the header's file name as the source includes it. Throws input_error
/// when `prefix` is not a C identifier or the family does not fit the 16-bit-safe tables
/// (more than 8191 bursts in all, 65535 beacons, a duration or bound beyond int32_t).
decoder_files family_decoder(const family_file& family, std::string_view prefix,
                             std::string_view header_name, const timing_model& timing,
                             const span_variance_table& table,
                             const std::optional<turret_speed>& turret);

}  // namespace beams::output
