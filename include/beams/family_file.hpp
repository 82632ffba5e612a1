// A code family on disk: a versioned JSON file of beacons, timing, limits, scores, provenance.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "beams/code.hpp"
#include "beams/exact_real.hpp"
#include "beams/identification.hpp"
#include "beams/json.hpp"
#include "beams/rational.hpp"
#include "beams/timing_model.hpp"
#include "beams/units.hpp"

namespace beams {

/// The `format` member of every family file, and the version this library writes. A file
/// with a newer version is refused (input_error), an older one is read.
inline constexpr const char* family_file_format = "beams-family";
inline constexpr int family_file_version = 1;

/// One beacon of a family: its ID and its code as it is transmitted (first symbol first).
struct family_beacon {
  int id = 0;
  std::string bits;                 ///< '0'/'1', at least one '1'
  std::optional<exact_real> worst;  ///< max sigma^2 over the family's window range, ticks^2
  std::optional<rational> mean;     ///< mean sigma^2 over the range, ticks^2
  std::optional<rational> w_id;     ///< identification window W_id(i | F), ticks, when known
};

/// The receiver limits the family was designed for (all optional: absent is no limit).
struct family_limits {
  std::optional<rational> burst_min_us, burst_max_us;  ///< ON run durations
  std::optional<rational> gap_min_us, gap_max_us;      ///< OFF run durations
  std::optional<int> max_zero_run;                     ///< zeros in a row, bits
};

/// What a family was designed under (docs/design.md, "Design constraints travel with the
/// family"): `check` re-verifies exactly these and ranks the family under them. All optional
/// in a file (absent: the ideal receiver, no identification requirement, no speed known).
struct family_design {
  timing_model timing;                    ///< the receiver's timing model, ticks
  std::optional<rational> identify_from;  ///< ticks: every code identified from this width on
  std::optional<rational> turret_rps_from, turret_rps_to;  ///< the turret speed range, rev/s
  int min_distance = 0;                   ///< least cyclic Hamming distance required
  bool constant_weight = false;           ///< every code of one weight required
  std::optional<int> length_from, length_to;  ///< the lengths it was ranked among
  friend bool operator==(const family_design&, const family_design&) = default;
};

/// Where the file came from: the tool and the command line that wrote it.
struct family_provenance {
  std::string tool = "beams-design";
  std::string tool_version;
  std::string command_line;
  std::string source;  ///< what it is, e.g. "search rank 1", "the report's family"
};

/// A family file. The scores are over `window` (ticks) when given, else over each code's
/// default range (one period of W above its longest gap); they are optional so that a
/// user can write a file by hand with only IDs and bits.
struct family_file {
  int version = family_file_version;
  symbol_timing timing;
  std::vector<family_beacon> beacons;
  std::optional<family_limits> limits;
  std::optional<rational> window_from, window_to;  ///< the scores' window range, ticks
  std::optional<exact_real> worst;                 ///< max over the beacons
  std::optional<rational> mean;                    ///< average over the beacons
  std::optional<rational> w_id;                    ///< max over the beacons, when known
  family_design design;
  /// The timing margin from design.identify_from, when identification is required and it
  /// was computed (timing_margin: tolerance nullopt = unbounded).
  std::optional<timing_margin> margin;
  family_provenance provenance;

  /// The beacons' codes with this timing. Throws input_error for a bad bit string.
  std::vector<code> codes() const;
};

/// Sets every beacon's w_id to W_id(i | F) and the family's w_id to their maximum, exactly
/// (identification.hpp, under design.timing), and the margin from design.identify_from. A beacon that some phase never identifies (a code
/// that is a rotation of another) leaves its w_id and the family's empty.
void set_identification_windows(family_file& family);

/// The file as JSON: `format`, `version`, `provenance`, `timing` (tick_us, t1/t0 in ticks
/// and us), `limits`, `window`, `scores` (worst, mean exact with floats beside), `w_id`, and
/// `beacons`, each with `id`, `bits`, `length`, `weight`, `mask` (hex, MSB = first symbol,
/// for up to 64 bits), `period_ticks`, `period_us`, `worst`, `mean`, `w_id`. Exact values
/// are "p/q" strings ("a + b*sqrt(m)" for a worst case that is a quadratic surd).
json family_json(const family_file& family);

/// Reads a family back. Throws input_error naming `source` and the member on: another
/// format, a newer version, a missing or mistyped member, bad bits, duplicate IDs, timing
/// that is not whole ticks, or derived members (length, mask, period) that contradict the
/// bits. Members it does not know are ignored (a newer writer may add some).
family_file parse_family(const json& document, std::string_view source);
/// The same from JSON text (a syntax error is an input_error naming `source`).
family_file parse_family_text(std::string_view text, std::string_view source);
/// The largest family file read (bytes): a 1,000-beacon family of 64-bit codes with all its
/// scores takes well under 1 MiB. Larger files are refused before parsing (read_text_file).
inline constexpr std::size_t family_file_max_bytes = 8u << 20;
/// Reads and parses the family file at `path` in bounded memory (read_text_file with
/// family_file_max_bytes). Throws input_error naming `what` (the option, e.g. "--family") and
/// the path: unreadable, a directory, too large, or not a valid family file.
family_file read_family_file(const std::string& path, std::string_view what);

/// A timing model as the family file and every JSON output write it: `tolerance_ticks`,
/// `tolerance_us`, `tolerance_rel`, `mark_excess_ticks`, `mark_excess_us` ("p/q" strings) and
/// `ideal`.
json timing_model_json(const timing_model& timing, const rational& tick_us);

/// Parses an exact real as written by exact_real::to_string(): "p/q", "a + b*sqrt(m)",
/// "a - b*sqrt(m)", "b*sqrt(m)" or "-b*sqrt(m)". Throws input_error naming `what`.
exact_real parse_exact_real(std::string_view text, std::string_view what);

/// The ON/OFF runs of a bit string as transmitted from its first symbol: equal adjacent
/// symbols merge, but the last run does not wrap onto the first (when the code starts and
/// ends with the same symbol, those two runs join on the loop). Durations in ticks.
std::vector<run> transmitted_runs(std::string_view bits, const symbol_timing& timing);

}  // namespace beams
