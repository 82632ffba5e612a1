// The turret simulator: exact lattice statistics and seeded Monte Carlo (DESIGN.md fact 6).
//
// Every position is an integer count of a fine unit 1/D tick (D = the common denominator of
// the phase and the window), so a phase is observed exactly as the receiver would: the first
// tick of ON time after tau and the last one before tau + W. The run holding a tick comes
// from a binary search over the run starts. The turret lattice tau_k = tau0 + k T (mod P)
// repeats after n0 = P / gcd(P, T) turns (eq. 116), so n turns are floor(n / n0) full cycles
// plus the first n mod n0 turns: one pass over at most n0 phases gives exact sums over any
// number of turns. Monte Carlo phases are k / 2^32 ticks with k drawn by xoshiro256**, so the
// sample moments are exact integers and only the confidence interval is floating point.
#include "beams/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/multiprecision/cpp_int.hpp>
#include <cassert>
#include <cmath>
#include <numeric>

#include "beams/analysis.hpp"
#include "beams/checked.hpp"
#include "beams/curve.hpp"
#include "beams/error.hpp"

namespace beams {

namespace {

/// An integer that must fit comfortably in 128 bits for the exact fast arithmetic.
int128 to_int128(const big_int& value, std::string_view what) {
  if (msb(abs(value == 0 ? big_int(1) : value)) > 100)
    throw overflow_error(fmt::format("{} is too large for exact simulation", what));
  big_int magnitude = abs(value);
  unsigned __int128 m = static_cast<std::uint64_t>(magnitude >> 64);
  m = (m << 64) | static_cast<std::uint64_t>(magnitude & big_int(~std::uint64_t(0)));
  return value < 0 ? -static_cast<int128>(m) : static_cast<int128>(m);
}

int128 floor_div(int128 a, int128 d) {
  int128 q = a / d;
  if (a % d != 0 && (a < 0) != (d < 0)) --q;
  return q;
}

/// The code seen as runs on the integer time axis, for locating the run holding a tick.
class tick_code {
 public:
  explicit tick_code(const code& c) : origin_(c.origin()), period_(c.period()) {
    ticks t = 0;
    for (const run& r : c.runs()) {
      starts_.push_back(t);
      durations_.push_back(r.duration);
      on_.push_back(r.on);
      t += r.duration;
    }
  }

  struct located {
    bool on;
    int128 start, end;  // absolute ticks of the run holding the tick
  };

  /// The run holding tick [t, t + 1).
  located locate(int128 t) const {
    int128 shifted = t - origin_;
    ticks phase = static_cast<ticks>(shifted - floor_div(shifted, period_) * period_);
    auto it = std::upper_bound(starts_.begin(), starts_.end(), phase);
    std::size_t k = static_cast<std::size_t>(it - starts_.begin()) - 1;
    int128 start = t - (phase - starts_[k]);
    return {static_cast<bool>(on_[k]), start, start + durations_[k]};
  }

  ticks period() const { return period_; }

 private:
  ticks origin_, period_;
  std::vector<ticks> starts_, durations_;
  std::vector<char> on_;
};

/// One observation in units of 1/D tick: phase tau_u = tau D, window w_u = W D (both >= 0).
struct scaled_observation {
  bool detected;
  int128 entering, leaving;  // er D and ef D
};

scaled_observation observe_scaled(const tick_code& tc, int128 tau_u, int128 w_u, int128 d) {
  tick_code::located first = tc.locate(floor_div(tau_u, d));
  int128 entering = first.on ? 0 : first.end * d - tau_u;
  if (entering >= w_u) return {false, 0, 0};  // no ON time of positive length inside
  int128 end_u = tau_u + w_u;
  tick_code::located last = tc.locate(floor_div(end_u - 1, d));  // the tick just before the end
  int128 leaving = last.on ? 0 : -(end_u - last.start * d);
  return {true, entering, leaving};
}

/// A window width as numerator / denominator in 128 bits.
struct scaled_window {
  int128 num, den;
};

scaled_window scale_window(const rational& window) {
  if (window < 0)
    throw input_error(fmt::format("invalid window '{}': must be >= 0", to_string(window)));
  std::string text = to_string(window);
  return {to_int128(numerator(window), fmt::format("window '{}'", text)),
          to_int128(denominator(window), fmt::format("window '{}'", text))};
}

void check_lattice(const code& c, const turret_lattice& lattice) {
  if (lattice.turret_period < 1)
    throw input_error(fmt::format("invalid {} '{}': must be >= 1 tick", param("turret_period"),
                                  lattice.turret_period));
  if (lattice.offset < 0 || lattice.offset >= c.period())
    throw input_error(fmt::format("invalid {} '{}': must be in [0, {}), the code period",
                                  param("offset"), lattice.offset, c.period()));
  if (lattice.turns && (*lattice.turns < 1 || *lattice.turns > max_turns))
    throw input_error(
        fmt::format("invalid {} '{}': expected 1..{}", param("turns"), *lattice.turns, max_turns));
}

/// Exact sums over a set of turns, in units of 1/(2 den) tick for x = 2 den e.
struct turn_sums {
  std::int64_t count = 0;
  int128 sum = 0, sum_squares = 0;
  void add(int128 x) {
    ++count;
    sum = checked_add(sum, x);
    sum_squares = checked_add(sum_squares, checked_mul(x, x));
  }
  void add(const turn_sums& other, std::int64_t times) {
    count = checked_add(count, checked_mul(other.count, times));
    sum = checked_add(sum, checked_mul(other.sum, int128(times)));
    sum_squares = checked_add(sum_squares, checked_mul(other.sum_squares, int128(times)));
  }
};

/// The exact stationary sigma^2(W) for a list of windows: from one exact curve when the
/// range allows it, else window by window.
std::vector<std::optional<rational>> stationary_values(const code& c,
                                                       const std::vector<rational>& windows) {
  std::vector<std::optional<rational>> values(windows.size());
  if (windows.empty()) return values;
  rational lo = *std::min_element(windows.begin(), windows.end());
  rational hi = *std::max_element(windows.begin(), windows.end());
  std::optional<variance_curve> curve;
  if (windows.size() > 4 && hi > 0 && hi - lo <= rational(max_curve_periods) * c.period())
    curve = compute_curve(c, lo, hi);
  for (std::size_t i = 0; i < windows.size(); ++i) {
    if (windows[i] == 0) continue;
    if (curve) {
      values[i] = curve_value(*curve, windows[i]);
    } else {
      window_analysis a = analyze_window(c, windows[i]);
      if (a.detected()) values[i] = a.moments.var_error;
    }
  }
  return values;
}

lattice_statistics lattice_at(const code& c, const tick_code& tc, const turret_lattice& lattice,
                              const rational& window, const std::optional<rational>& stationary,
                              const rational& bound) {
  scaled_window w = scale_window(window);
  const ticks period = c.period();
  const std::int64_t cycle = full_cycle_turns(period, lattice.turret_period);
  const std::int64_t turns = lattice.turns.value_or(cycle);
  const std::int64_t passes = std::min(turns, cycle);
  const std::int64_t rest = turns % cycle;
  const ticks step = lattice.turret_period % period;

  turn_sums all, partial;
  ticks tau = lattice.offset;
  for (std::int64_t k = 0; k < passes; ++k) {
    if (k == rest) partial = all;
    scaled_observation o = observe_scaled(tc, int128(tau) * w.den, w.num, w.den);
    if (o.detected) all.add(o.entering + o.leaving);
    tau += step;
    if (tau >= period) tau -= period;
  }
  turn_sums total;
  if (turns >= cycle) {
    total.add(all, turns / cycle);
    total.add(partial, 1);
  } else {
    total = all;
  }

  lattice_statistics s;
  s.window = window;
  s.turns = turns;
  s.detections = total.count;
  s.distinct_phases = passes;
  s.bound = bound;
  s.stationary = stationary;
  if (total.count == 0) return s;
  // x = 2 den e: mean e = sum / (2 den n), E[e^2] = sum_squares / (4 den^2 n).
  const big_int n = total.count, den = to_big_int(w.den);
  s.bias = rational(to_big_int(total.sum), 2 * den * n);
  s.mean_square = rational(to_big_int(total.sum_squares), 4 * den * den * n);
  s.variance = s.mean_square - s.bias * s.bias;
  if (bound > 0) s.ratio_to_bound = s.variance / bound;
  if (stationary && *stationary > 0) s.ratio_to_stationary = s.variance / *stationary;
  return s;
}

/// Sums of x^k for k = 1..4 over the samples, exact (checked: overflow throws).
using wide_int = boost::multiprecision::checked_int512_t;

random_statistics random_at(const code& c, const tick_code& tc, const random_phases& phases,
                            const rational& window, const std::optional<rational>& stationary,
                            const rational& bound) {
  scaled_window w = scale_window(window);
  const int128 grid = int128(1) << random_phase_bits;
  const int128 d = checked_mul(w.den, grid);  // positions in units of 1/(den 2^32) tick
  const int128 w_u = checked_mul(w.num, grid);
  const std::uint64_t phase_count = static_cast<std::uint64_t>(c.period()) << random_phase_bits;
  random_generator rng(phases.seed);
  std::int64_t detections = 0;
  wide_int s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  try {
    for (std::int64_t i = 0; i < phases.samples; ++i) {
      int128 tau_u = checked_mul(int128(rng.below(phase_count)), w.den);
      scaled_observation o = observe_scaled(tc, tau_u, w_u, d);
      if (!o.detected) continue;
      ++detections;
      const wide_int x = o.entering + o.leaving;  // 2 d e
      wide_int x2 = x * x;
      s1 += x;
      s2 += x2;
      s3 += x2 * x;
      s4 += x2 * x2;
    }
  } catch (const std::overflow_error&) {
    throw overflow_error(fmt::format(
        "window '{}': Monte Carlo sums overflow (denominator too large)", to_string(window)));
  }

  random_statistics s;
  s.window = window;
  s.samples = phases.samples;
  s.seed = phases.seed;
  s.detections = detections;
  s.bound = bound;
  s.stationary = stationary;
  s.p_detect = static_cast<double>(detections) / static_cast<double>(phases.samples);
  if (detections == 0) return s;
  const big_int n = detections;
  const big_int scale = 2 * to_big_int(d);  // e = x / scale
  const rational m1(s1.convert_to<big_int>(), n);
  const rational r2(s2.convert_to<big_int>(), n), r3(s3.convert_to<big_int>(), n),
      r4(s4.convert_to<big_int>(), n);
  const rational m2 = r2 - m1 * m1;  // biased central
  const rational m4 = r4 - 4 * m1 * r3 + 6 * m1 * m1 * r2 - 3 * m1 * m1 * m1 * m1;  // central
  const rational scale2 = rational(scale * scale);
  s.bias = to_double(m1 / scale);
  s.variance = detections > 1 ? to_double(m2 * n / (n - 1) / scale2) : 0.0;
  if (detections > 1 && bound > 0) s.ratio_to_bound = to_double(m2 * n / (n - 1) / scale2 / bound);
  if (detections > 1 && stationary && *stationary > 0)
    s.ratio_to_stationary = to_double(m2 * n / (n - 1) / scale2 / *stationary);
  s.bias_low = s.bias_high = s.bias;
  s.variance_low = s.variance_high = s.variance;
  if (detections < 2) return s;
  constexpr double z = 1.959963984540054;  // two-sided 95% normal quantile
  const rational variance = m2 * n / (n - 1) / scale2;
  rational var_of_var = (m4 - m2 * m2 * (n - 3) / (n - 1)) / n / (scale2 * scale2);
  if (var_of_var < 0) var_of_var = 0;
  const double half_var = z * std::sqrt(to_double(var_of_var));
  const double half_bias = z * std::sqrt(to_double(variance / n));
  const rational bias = m1 / scale;
  s.variance_low = to_double(variance - rational(half_var));
  s.variance_high = to_double(variance + rational(half_var));
  s.bias_low = to_double(bias - rational(half_bias));
  s.bias_high = to_double(bias + rational(half_bias));
  s.has_interval = true;
  return s;
}

void check_random(const random_phases& phases) {
  if (phases.samples < 1 || phases.samples > max_random_samples)
    throw input_error(fmt::format("invalid {} '{}': expected 1..{} samples", param("random"),
                                  phases.samples, max_random_samples));
}

}  // namespace

observation observe(const code& c, const rational& tau, const rational& window) {
  if (window < 0)
    throw input_error(fmt::format("invalid window '{}': must be >= 0", to_string(window)));
  big_int den = boost::multiprecision::lcm(denominator(tau), denominator(window));
  const rational period(c.period());
  rational phase = tau - rational(floor(tau / period)) * period;
  int128 d = to_int128(den, "phase and window denominator");
  int128 tau_u =
      to_int128(numerator(phase * rational(den)), fmt::format("phase '{}'", to_string(tau)));
  int128 w_u =
      to_int128(numerator(window * rational(den)), fmt::format("window '{}'", to_string(window)));
  scaled_observation o = observe_scaled(tick_code(c), tau_u, w_u, d);
  observation result;
  result.detected = o.detected;
  if (o.detected) {
    result.entering_error = rational(to_big_int(o.entering), den);
    result.leaving_error = rational(to_big_int(o.leaving), den);
  }
  return result;
}

std::int64_t full_cycle_turns(ticks period, ticks turret_period) {
  assert(period >= 1 && turret_period >= 1);
  return period / std::gcd(period, turret_period);
}

std::vector<rational> sweep_windows(const window_sweep& sweep) {
  if (sweep.from < 0)
    throw input_error(
        fmt::format("invalid {} '{}': must be >= 0", param("from"), to_string(sweep.from)));
  if (sweep.to < sweep.from)
    throw input_error(fmt::format("invalid {} '{}': below {} {}", param("to"), to_string(sweep.to),
                                  param("from"), to_string(sweep.from)));
  if (sweep.step <= 0)
    throw input_error(
        fmt::format("invalid {} '{}': must be > 0", param("step"), to_string(sweep.step)));
  big_int count = floor((sweep.to - sweep.from) / sweep.step) + 1;
  if (count > max_sweep_windows)
    throw input_error(fmt::format("invalid {} '{}': {} windows from {} to {}, at most {} allowed",
                                  param("step"), to_string(sweep.step), count.str(),
                                  to_string(sweep.from), to_string(sweep.to), max_sweep_windows));
  std::vector<rational> windows;
  for (std::int64_t k = 0; k < count; ++k) windows.push_back(sweep.from + sweep.step * k);
  return windows;
}

lattice_statistics simulate_lattice(const code& c, const turret_lattice& lattice,
                                    const rational& window) {
  check_lattice(c, lattice);
  scale_window(window);
  return lattice_at(c, tick_code(c), lattice, window, stationary_values(c, {window})[0],
                    variance_bound(c));
}

namespace {

void check_work(std::int64_t per_window, std::size_t windows, std::string_view what) {
  if (static_cast<double>(per_window) * static_cast<double>(windows) >
      static_cast<double>(max_observations))
    throw input_error(
        fmt::format("too much work: {} {} x {} windows is above {} observations; "
                    "use fewer windows (a larger {})",
                    per_window, what, windows, max_observations, param("step")));
}

}  // namespace

std::vector<lattice_statistics> simulate_lattice(const code& c, const turret_lattice& lattice,
                                                 const window_sweep& sweep) {
  check_lattice(c, lattice);
  std::vector<rational> windows = sweep_windows(sweep);
  check_work(std::min(lattice.turns.value_or(max_turns),
                      full_cycle_turns(c.period(), lattice.turret_period)),
             windows.size(), "distinct phases");
  std::vector<std::optional<rational>> stationary = stationary_values(c, windows);
  const tick_code tc(c);
  const rational bound = variance_bound(c);
  std::vector<lattice_statistics> result;
  for (std::size_t i = 0; i < windows.size(); ++i)
    result.push_back(lattice_at(c, tc, lattice, windows[i], stationary[i], bound));
  return result;
}

random_statistics simulate_random(const code& c, const random_phases& phases,
                                  const rational& window) {
  check_random(phases);
  scale_window(window);
  return random_at(c, tick_code(c), phases, window, stationary_values(c, {window})[0],
                   variance_bound(c));
}

std::vector<random_statistics> simulate_random(const code& c, const random_phases& phases,
                                               const window_sweep& sweep) {
  check_random(phases);
  std::vector<rational> windows = sweep_windows(sweep);
  check_work(phases.samples, windows.size(), "samples");
  std::vector<std::optional<rational>> stationary = stationary_values(c, windows);
  const tick_code tc(c);
  const rational bound = variance_bound(c);
  std::vector<random_statistics> result;
  for (std::size_t i = 0; i < windows.size(); ++i)
    result.push_back(random_at(c, tc, phases, windows[i], stationary[i], bound));
  return result;
}

namespace {
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}
}  // namespace

random_generator::random_generator(std::uint64_t seed) {
  for (std::uint64_t& word : state_) word = splitmix64(seed);
}

std::uint64_t random_generator::next() {
  const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
  const std::uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = rotl(state_[3], 45);
  return result;
}

std::uint64_t random_generator::below(std::uint64_t bound) {
  assert(bound >= 1);
  unsigned __int128 m = static_cast<unsigned __int128>(next()) * bound;
  std::uint64_t low = static_cast<std::uint64_t>(m);
  if (low < bound) {
    const std::uint64_t threshold = (0 - bound) % bound;
    while (low < threshold) {
      m = static_cast<unsigned __int128>(next()) * bound;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

simulation_report simulate(const code& c, const std::optional<turret_lattice>& lattice,
                           const std::optional<random_phases>& random, const window_sweep& windows,
                           bool sweep) {
  if (!lattice && !random)
    throw input_error(fmt::format("simulate needs a {} (lattice) or {} phases (Monte Carlo)",
                                  param("turret_period"), param("random")));
  simulation_report report{c, lattice, random, sweep, variance_bound(c), {}, {}};
  std::vector<lattice_statistics> on_lattice;
  std::vector<random_statistics> sampled;
  if (lattice) on_lattice = simulate_lattice(c, *lattice, windows);
  if (random) sampled = simulate_random(c, *random, windows);
  const std::vector<rational> widths = sweep_windows(windows);
  report.rows.resize(widths.size());
  for (std::size_t i = 0; i < widths.size(); ++i) {
    simulation_row& row = report.rows[i];
    row.window = widths[i];
    if (lattice) {
      row.lattice = on_lattice[i];
      row.stationary = on_lattice[i].stationary;
    }
    if (random) {
      row.random = sampled[i];
      row.stationary = sampled[i].stationary;
    }
  }
  for (std::size_t i = 0; i < report.rows.size(); ++i) {
    const simulation_row& r = report.rows[i];
    const std::optional<std::size_t>& worst = report.worst;
    if (r.lattice) {
      if (r.lattice->detections == 0) continue;
      if (!worst || r.lattice->variance > report.rows[*worst].lattice->variance) report.worst = i;
    } else if (r.random && r.random->detections > 0) {
      if (!worst || r.random->variance > report.rows[*worst].random->variance) report.worst = i;
    }
  }
  return report;
}

}  // namespace beams
