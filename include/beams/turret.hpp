// Turret periods ranked by how far the lattice variance can rise above the bound.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "beams/code.hpp"
#include "beams/rational.hpp"
#include "beams/run_control.hpp"
#include "beams/simulation.hpp"

namespace beams {

/// Longest code period the turret engine accepts, in ticks (it keeps per-tick tables).
inline constexpr ticks max_turret_code_period = 1'000'000;
/// Most turret periods ranked in one call.
inline constexpr std::int64_t max_turret_periods = 1'000'000;

/// What is maximised over codes, windows and start offsets.
enum class turret_metric {
  variance,     ///< population variance of e over the full cycle of turns (the report's)
  mean_square,  ///< E[e^2] = variance + bias^2: also counts the systematic error of short cycles
};

/// The worst case of one code for one lattice class: every period T with gcd(P, T) = g visits
/// the phases {r + j g : j = 0..P/g - 1} for a start offset tau0 = r (mod g), whatever T is.
/// Exact. `excess` = value / bound - 1 (0 when the code has no gap and the bound is 0).
struct lattice_worst {
  std::size_t code_index = 0;
  ticks gcd = 0;           ///< g = gcd(P, T)
  std::int64_t turns = 0;  ///< P / g, eq. (116)
  bool detected = false;   ///< false when no window of the set detects anything (W = 0
                           ///< only); then excess is -1 and the other fields are empty
  rational value;          ///< the worst variance (or mean square), ticks^2
  rational excess;         ///< value / bound - 1
  rational window;         ///< where: the smallest such W ...
  ticks offset = 0;        ///< ... and the smallest such offset r in [0, g)
  rational worst_bias;     ///< largest |mean e| over the windows and offsets, ticks
};

/// The worst excess for `c` over `windows` and every offset in [0, g), for full cycles of
/// P / g turns. REQUIRES: g divides c.period(), windows >= 0, c.period() at most
/// max_turret_code_period (input_error otherwise). Exact, single-threaded.
lattice_worst worst_lattice_excess(const code& c, ticks g, const std::vector<rational>& windows,
                                   turret_metric metric = turret_metric::variance);

struct turret_options {
  std::vector<code> codes;            ///< at least one
  std::vector<ticks> turret_periods;  ///< each >= 1; duplicates are ranked once
  /// The windows, the same for every code; default: for each code the integers of
  /// [G, G + P] (G its longest gap, P its period), one period of W where every window detects.
  std::optional<window_sweep> windows;
  turret_metric metric = turret_metric::variance;
  rational threshold = rational(5, 100);  ///< a period passes when its worst excess < threshold
};

/// One turret period: the worst excess over the codes (taking each code's class).
struct turret_period_result {
  ticks turret_period = 0;
  std::size_t rank = 0;         ///< 1 + the number of periods with a strictly smaller excess
  rational excess;              ///< worst over codes, windows and offsets
  std::size_t worst_class = 0;  ///< index into turret_ranking::classes of the worst code's class
  std::size_t group = 0;        ///< index into turret_ranking::groups
  bool passes = false;          ///< excess < threshold, and every code detected
};

/// Periods that share every code's class, hence the whole result (with codes of one period
/// P: the periods with the same gcd(P, T)).
struct turret_group {
  std::vector<std::size_t> classes;  ///< one class index per code
  std::size_t worst_class = 0;  ///< the code whose excess is the group's (lowest index on ties)
  rational excess;
  rational worst_bias;      ///< largest |bias| over the codes' classes, ticks
  std::size_t periods = 0;  ///< how many of the ranked periods fall in the group
  ticks first_period = 0;   ///< the smallest of them
  bool passes = false;
};

struct turret_ranking {
  std::vector<lattice_worst> classes;         ///< every (code, g) computed, by code then g
  std::vector<turret_group> groups;           ///< by excess, then first period
  std::vector<turret_period_result> periods;  ///< ranked: by excess, then period
  std::size_t passing = 0;                    ///< periods with excess < threshold
  rational threshold;
  turret_metric metric = turret_metric::variance;
  std::vector<std::vector<rational>> windows;  ///< the windows used for each code
  /// Stopped before every class was computed (run_control::stop): then nothing is ranked
  /// (groups and periods are empty), and partial_reason says how far it came.
  bool partial = false;
  std::string partial_reason;
};

/// Ranks the turret periods. The result for T depends only on g = gcd(P, T) for each code
/// period P, so each distinct (code, g) is computed once and shared by all its periods; the
/// distinct work runs in parallel with oneTBB (at most control.threads workers) and the
/// result does not depend on the number of threads. Progress goes to control.on_progress
/// (stage "turret", in blocks of windows); control.stop ends the run early (partial). Exact.
/// Throws input_error on no codes, no periods, a period < 1, too many periods, or bad windows.
turret_ranking rank_turret_periods(const turret_options& options, const run_control& control = {});

/// Printable name of a metric ("variance", "mse").
const char* to_string(turret_metric metric);

}  // namespace beams
