// The code model: a cyclic On-Off-Keying sequence of runs with integer tick durations.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace beams {

using ticks = std::int64_t;

/// Largest accepted symbol duration and code period, in ticks. Larger inputs are refused
/// (input_error). The exact fast engine can still reach its 128-bit limit for windows far
/// above the period; it then raises overflow_error naming the code and range, never wraps.
inline constexpr ticks max_symbol_ticks = 1'000'000;
inline constexpr ticks max_period_ticks = 100'000'000;

/// One maximal run of equal symbols: the carrier is ON or OFF for `duration` ticks.
struct run {
  bool on;
  ticks duration;
  friend bool operator==(const run&, const run&) = default;
};

/// An OFF run located on the period: it covers [start, start + length) modulo the period.
struct gap {
  ticks start;
  ticks length;
};

/// A periodic OOK code. Time 0 is the start of the first symbol of the text it came from.
/// Invariants: at least one ON run, adjacent runs differ in level (cyclically), every
/// duration >= 1, period <= max_period_ticks.
class code {
 public:
  /// Builds from a string of '0'/'1'; '1' lasts t1 ticks and '0' lasts t0 ticks.
  /// Throws input_error for an empty or non-binary string, no '1', or bad durations.
  static code from_bits(std::string_view bits, ticks t1 = 1, ticks t0 = 1);

  /// Builds from runs starting at time `origin` (0 <= origin < period). Equal adjacent runs
  /// merge. Throws input_error when the runs are empty, have no ON time or a duration < 1.
  static code from_runs(std::vector<run> runs, ticks origin = 0);

  /// The report's C_i = 1^i 0 1^(2nc-i) 0, for 1 <= i <= nc (throws input_error otherwise).
  static code paper(int i, int nc, ticks t1 = 1, ticks t0 = 1);

  /// Parses a user spec: a bit string, `paper:I` (nc = 5) or `paper:I/NC`.
  static code parse(std::string_view spec, ticks t1 = 1, ticks t0 = 1);

  /// Maximal runs in time order, the first starting at origin().
  const std::vector<run>& runs() const { return runs_; }
  /// Start time of runs().front(), in [0, period()).
  ticks origin() const { return origin_; }
  ticks period() const { return period_; }
  /// The OFF runs with their start times in [0, period()), in time order from origin().
  const std::vector<gap>& gaps() const { return gaps_; }
  ticks longest_gap() const { return longest_gap_; }
  /// Number of runs in the shortest repeating block (runs().size() unless the code is a
  /// repetition, such as the report's C_5 = (1^5 0)^2).
  std::size_t primitive_runs() const { return primitive_runs_; }
  /// The bit string it was built from; empty when built from runs.
  const std::string& bits() const { return bits_; }
  /// A printable name: the bit string (with t1/t0 when not 1), or the runs.
  std::string label() const;
  /// Whether the carrier is ON during the tick interval starting at time t (any integer).
  bool on_at(ticks t) const;

 private:
  code() = default;
  void finish();

  std::vector<run> runs_;
  std::vector<gap> gaps_;
  std::string bits_;
  ticks origin_ = 0;
  ticks period_ = 0;
  ticks longest_gap_ = 0;
  std::size_t primitive_runs_ = 1;
  ticks t1_ = 1, t0_ = 1;
};

/// Validates a symbol duration given on the command line; `what` names it.
ticks checked_symbol_ticks(long long value, std::string_view what);

}  // namespace beams
