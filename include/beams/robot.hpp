// The robot side in three calls: load a family file, decode measured durations, look up sigma_id^2.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "beams/family_file.hpp"
#include "beams/identification.hpp"
#include "beams/rational.hpp"
#include "beams/units.hpp"

namespace beams {

/// Reads and parses a family file (family_file.hpp's parse_family_text) from `path`.
/// Throws input_error naming the path when it cannot be read or is not a family file.
family_file load_family(const std::string& path);

/// A measured duration in microseconds, as the double the robot holds, in ticks of `timing`:
/// exactly the double's binary value (every finite double is m * 2^e, a rational) divided by
/// tick_us, with no rounding anywhere (0.1 us is not a double: 30.8 us as a double is
/// 30.800000000000000710542735760100185871124267578125 us, and that is what is converted).
/// Throws input_error naming `what` for a NaN, an infinity or a value <= 0.
rational ticks_from_measured_us(double us, const symbol_timing& timing,
                                const std::string& what = "measured duration");

/// What the robot's receiver measured, b_1, g_1, ..., g_(n-1), b_n in microseconds, as the
/// exact observation of identification.hpp (each value by ticks_from_measured_us). Throws
/// input_error unless gaps_us.size() + 1 == bursts_us.size() (or both are empty).
observed_durations observation_from_us(const std::vector<double>& bursts_us,
                                       const std::vector<double>& gaps_us,
                                       const symbol_timing& timing);

/// The decoding of measured durations against a family, by beacon.
struct beacon_decoding {
  std::optional<int> id;             ///< the identified beacon's ID (the family file's `id`)
  std::optional<std::size_t> index;  ///< its index in family.beacons
  std::vector<int> consistent;       ///< the IDs of every consistent beacon, in file order
  /// No beacon is consistent (none) or several are, or the window showed no gap (ambiguous).
  bool none() const { return consistent.empty(); }
  bool ambiguous() const { return !id && !consistent.empty(); }
};

/// decode() of identification.hpp on observation_from_us(bursts_us, gaps_us) under the
/// receiver's timing model `timing` (timing_model.hpp; default: the one the family file was
/// designed under): the predicate the library's decoding uses (docs/design.md section 4),
/// exact. With the ideal model a gap must equal its code's exactly, and a measured double
/// seldom does (30.8 us is not a double): give the receiver's tolerance.
beacon_decoding decode_measured(const family_file& family, const std::vector<double>& bursts_us,
                                const std::vector<double>& gaps_us,
                                const std::optional<timing_model>& timing = std::nullopt);

/// sigma_id^2 of beacon `index` at one window width, exactly.
struct identified_variance_value {
  rational window;                 ///< W, ticks
  rational p_identify;             ///< P_id(i, W | F)
  std::optional<rational> ticks2;  ///< sigma_id^2(W), ticks^2; nullopt when P_id = 0
  std::optional<rational> deg2;    ///< the same in deg^2, when a turret speed was given
};

/// sigma_id^2(W) of family.beacons[index] within the family, at the TRUE window width W
/// (ticks): the variance of the angle error over the phases whose window identifies the
/// beacon (analyze_identification), in ticks^2 and, with `turret`, deg^2. Look it up by the
/// true window (from the receiver's aperture and the turret speed), not by the span of the
/// edges a window shows: docs/design.md section 4 says why. REQUIRES: index <
/// family.beacons.size(), window >= 0 (input_error otherwise).
identified_variance_value identified_variance(const family_file& family, std::size_t index,
                                              const rational& window,
                                              const std::optional<turret_speed>& turret = {});

/// For a Kalman filter that knows only what the receiver measured: the worst sigma_id^2 of
/// each beacon over every true window a measured span can come from, by cells of span. The
/// span s of a window is b_1 + g_1 + ... + b_n (first edge seen to last edge seen); the true
/// window W is longer by the unseen parts of the gaps before b_1 and after b_n, so
/// s <= W < s + 2 G_max (G_max the beacon's longest gap). Cell k covers the spans
/// [from + k step, from + (k + 1) step) and holds the maximum of sigma_id^2(W) over
/// W in [from + k step, from + (k + 1) step + 2 G_max] (compute_identification_curve's
/// worst: exact, or numerical where a maximum is a root of degree > 2), in ticks^2; nullopt
/// where no such window identifies the beacon. docs/design.md section 4 says why the span.
struct span_variance_table {
  ticks from = 0, step = 1;
  std::size_t cells = 0;
  std::vector<ticks> reach;                               ///< per beacon: 2 G_max, ticks
  std::vector<std::vector<std::optional<double>>> worst;  ///< [beacon][cell], ticks^2
  std::vector<std::vector<bool>> exact;  ///< whether worst is an exact value's double
};

/// The table over the spans [from, to] (ticks) in `cells` cells of equal whole-tick width
/// (step = ceil((to - from) / cells), at least 1). REQUIRES: 0 <= from <= to, cells >= 1
/// (input_error otherwise).
span_variance_table span_variance_table_of(const family_file& family, ticks from, ticks to,
                                           std::size_t cells);

}  // namespace beams
