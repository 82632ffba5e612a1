// The turret simulator: what a receiver on a turret of fixed period observes, turn by turn.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "beams/code.hpp"
#include "beams/range.hpp"
#include "beams/rational.hpp"

namespace beams {

/// Largest accepted number of turns, of Monte Carlo samples, and of windows in one sweep.
/// Larger requests are refused (input_error): they add nothing a smaller one does not show.
inline constexpr std::int64_t max_turns = 100'000'000;
inline constexpr std::int64_t max_random_samples = 100'000'000;
inline constexpr std::int64_t max_sweep_windows = 1'000'000;
/// Most observations one call may make: distinct phases (lattice) or samples (Monte Carlo)
/// times windows. Keeps a mistyped sweep from running for hours.
inline constexpr std::int64_t max_observations = 2'000'000'000;

/// What the receiver measures for the window [tau, tau + W]. The beacon is detected when the
/// window holds ON time of positive length; then entering_error = (start of the first such
/// ON time) - tau >= 0 and leaving_error = (end of the last such ON time) - (tau + W) <= 0.
/// An ON run touching the window in one instant only is not seen. Exact.
struct observation {
  bool detected = false;
  rational entering_error, leaving_error;
  /// The angle error e = (er + ef) / 2 (REQUIRES: detected).
  rational error() const { return (entering_error + leaving_error) / 2; }
};

/// The observation at phase tau (any rational, taken modulo the period). REQUIRES: window >= 0
/// (input_error otherwise).
observation observe(const code& c, const rational& tau, const rational& window);

/// The report's eq. (116): the number of turns after which the phases tau0 + k T (mod P)
/// repeat, P / gcd(P, T). REQUIRES: period >= 1, turret_period >= 1.
std::int64_t full_cycle_turns(ticks period, ticks turret_period);

/// A turret turning with period T ticks: turn k (k = 0..turns-1) sees the code at the
/// integer phase tau_k = (offset + k T) mod P.
struct turret_lattice {
  ticks turret_period = 0;            ///< T >= 1
  ticks offset = 0;                   ///< tau0, in [0, P)
  std::optional<std::int64_t> turns;  ///< default: full_cycle_turns(P, T)
};

/// W = from, from + step, ... while <= to: a window range with a step.
struct window_sweep : window_range {
  rational step{1};
};

/// The windows of a sweep. REQUIRES: 0 <= from <= to, step > 0, at most max_sweep_windows
/// values; otherwise input_error naming the parameter `from`, `to` or `step` (param()).
std::vector<rational> sweep_windows(const window_sweep& sweep);

/// Exact statistics of the angle error over the detected turns of a lattice, at one W.
/// Averages weight every turn equally (a phase seen twice counts twice); the variance is
/// the population variance over the detected turns, the quantity the report's simulator
/// plots. Ratios are absent when their denominator is 0 (no gap: bound and variance are 0).
struct lattice_statistics {
  rational window;
  std::int64_t turns = 0;
  std::int64_t detections = 0;
  std::int64_t distinct_phases = 0;  ///< distinct phases among the turns (detected or not)
  /// Meaningful only when detections > 0.
  rational bias;         ///< mean of e
  rational variance;     ///< mean of (e - bias)^2, ticks^2
  rational mean_square;  ///< mean of e^2 = variance + bias^2
  rational bound;        ///< variance_bound(c)
  /// Exact sigma^2(W) for uniform phases (analyze_window); absent when W = 0 detects nothing.
  std::optional<rational> stationary;
  std::optional<rational> ratio_to_bound, ratio_to_stationary;
};

/// The lattice statistics at one window width. Exact. Throws input_error when T < 1, the
/// offset lies outside [0, P), turns is outside 1..max_turns, or W < 0.
lattice_statistics simulate_lattice(const code& c, const turret_lattice& lattice,
                                    const rational& window);

/// The same over a sweep of windows (each entry as simulate_lattice would return it).
/// Throws input_error when min(turns, P / gcd(P, T)) x windows exceeds max_observations.
std::vector<lattice_statistics> simulate_lattice(const code& c, const turret_lattice& lattice,
                                                 const window_sweep& sweep);

/// A small portable pseudo-random generator: xoshiro256** (Blackman and Vigna, 2018)
/// seeded through splitmix64, so a seed gives the same stream on every platform.
class random_generator {
 public:
  explicit random_generator(std::uint64_t seed);
  /// The next 64 random bits.
  std::uint64_t next();
  /// A uniform integer in [0, bound), without modulo bias (Lemire's method).
  /// REQUIRES: bound >= 1.
  std::uint64_t below(std::uint64_t bound);

 private:
  std::array<std::uint64_t, 4> state_;
};

/// Phases drawn uniformly on [0, P): each is k / 2^32 ticks with k uniform in [0, P 2^32),
/// a grid far below any tick, so every sample is measured exactly.
inline constexpr int random_phase_bits = 32;

/// Monte Carlo: `samples` phases from the seeded generator. The sample moments are exact
/// functions of the drawn phases; the confidence interval is floating point.
struct random_phases {
  std::int64_t samples = 0;  ///< N, 1..max_random_samples
  std::uint64_t seed = 0;
};

/// Monte Carlo statistics at one window width. Floating point except where noted.
/// The variance is the unbiased sample variance (divides by detections - 1); the 95%
/// interval is the normal approximation from the sample fourth central moment,
/// var +- 1.96 sqrt((m4 - m2^2 (n - 3) / (n - 1)) / n); the bias interval is
/// mean +- 1.96 sqrt(var / n). Intervals are absent below 2 detections.
struct random_statistics {
  rational window;
  std::int64_t samples = 0;
  std::int64_t detections = 0;
  std::uint64_t seed = 0;
  double p_detect = 0;
  double bias = 0, bias_low = 0, bias_high = 0;
  double variance = 0, variance_low = 0, variance_high = 0;
  double confidence = 0.95;
  bool has_interval = false;
  rational bound;                      ///< exact
  std::optional<rational> stationary;  ///< exact sigma^2(W); absent at W = 0
  /// variance / bound and variance / stationary (floating point), when both are positive.
  std::optional<double> ratio_to_bound, ratio_to_stationary;
};

/// REQUIRES: 1 <= samples <= max_random_samples, W >= 0, and for a sweep samples x windows
/// at most max_observations (input_error otherwise).
random_statistics simulate_random(const code& c, const random_phases& phases,
                                  const rational& window);
std::vector<random_statistics> simulate_random(const code& c, const random_phases& phases,
                                               const window_sweep& sweep);

/// One window of a simulation: the exact lattice and the sampled statistics side by side.
struct simulation_row {
  rational window;
  std::optional<rational> stationary;  ///< exact sigma^2(W) for uniform phases, when detected
  std::optional<lattice_statistics> lattice;
  std::optional<random_statistics> random;
};

/// What `simulate` answers: the question, one row per window, and the row of the highest
/// variance (the lattice's when there is one, else the sampled one; none when nothing is
/// detected anywhere).
struct simulation_report {
  code c;
  std::optional<turret_lattice> lattice;
  std::optional<random_phases> random;
  bool sweep = false;  ///< a sweep of windows rather than one W
  rational bound;      ///< variance_bound(c)
  std::vector<simulation_row> rows;
  std::optional<std::size_t> worst;
};

/// Runs the lattice and/or the Monte Carlo simulation over the windows of `windows`.
/// REQUIRES: a lattice or random phases (input_error otherwise); see simulate_lattice and
/// simulate_random for the rest.
simulation_report simulate(const code& c, const std::optional<turret_lattice>& lattice,
                           const std::optional<random_phases>& random, const window_sweep& windows,
                           bool sweep);

}  // namespace beams
