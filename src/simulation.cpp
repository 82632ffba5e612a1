// The turret simulator: exact lattice statistics and seeded Monte Carlo (docs/model.md section 6).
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

/// An integer the caller knows to lie in [0, 2P), as ticks.
template <class Int>
ticks narrow(const Int& value) {
  return static_cast<ticks>(value);
}

template <class Int>
Int floor_div(const Int& a, const Int& d) {
  Int q = a / d;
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
      t += r.duration;  // <= period <= max_period_ticks
    }
  }

  template <class Int>
  struct located {
    bool on;
    Int start, end;  // absolute ticks of the run holding the tick
  };

  /// The run holding tick [t, t + 1). Int is ticks, int128 or big_int; the result's
  /// magnitudes are below |t| + 2 P, which the caller bounds.
  template <class Int>
  located<Int> locate(const Int& t) const {
    const Int shifted = t - Int(origin_);
    const ticks phase = narrow(Int(shifted - floor_div(shifted, Int(period_)) * Int(period_)));
    auto it = std::upper_bound(starts_.begin(), starts_.end(), phase);
    std::size_t k = static_cast<std::size_t>(it - starts_.begin()) - 1;
    Int start = t - Int(phase - starts_[k]);  // phase - starts_[k] in [0, P)
    Int end = start + Int(durations_[k]);
    return {static_cast<bool>(on_[k]), std::move(start), std::move(end)};
  }

  ticks period() const { return period_; }

 private:
  ticks origin_, period_;
  std::vector<ticks> starts_, durations_;
  std::vector<char> on_;
};

/// One observation in units of 1/D tick: phase tau_u = tau D, window w_u = W D (both >= 0).
template <class Int>
struct scaled_observation {
  bool detected;
  Int entering, leaving;  // er D and ef D
};

/// Int is int128 only where the caller has proven (2 P + W + 1) D < 2^126 (so every product
/// below stays under 2^127); otherwise big_int, which cannot overflow.
template <class Int>
scaled_observation<Int> observe_scaled(const tick_code& tc, const Int& tau_u, const Int& w_u,
                                       const Int& d) {
  auto first = tc.locate(floor_div(tau_u, d));
  // first.end < tau + 2P: first.end * d < (tau + 2P) D, bounded by the caller.
  Int entering = first.on ? Int(0) : Int(first.end * d - tau_u);
  if (entering >= w_u) return {false, Int(0), Int(0)};  // no ON time of positive length inside
  const Int end_u = tau_u + w_u;                        // (tau + W) D, bounded by the caller
  auto last = tc.locate(floor_div(Int(end_u - 1), d));  // the tick just before the end
  Int leaving = last.on ? Int(0) : Int(last.start * d - end_u);  // last.start * d <= end_u
  return {true, std::move(entering), std::move(leaving)};
}

void check_window(const rational& window) {
  if (window < 0)
    throw input_error(fmt::format("invalid window '{}': must be >= 0", to_string(window)));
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

/// A window W = whole + frac / den (0 <= frac < den) as the lattice sees it. With an integer
/// phase tau, every edge and tau are whole ticks, so er is a whole number of ticks and ef is
/// whole too, minus frac / den when the window ends inside an OFF tick. The observation
/// depends on W only through (tau + W) mod P and whether W >= P (then every window
/// detects: er <= longest gap < P), so `whole` keeps floor(W) below P and is P + floor(W) mod P
/// above: no product ever involves the size of W or of its denominator.
struct lattice_window {
  big_int den, frac;
  ticks whole = 0;  ///< < 2P
  bool fractional = false;
};

lattice_window split_window(const rational& window, ticks period) {
  lattice_window w;
  w.den = denominator(window);
  const big_int whole = numerator(window) / w.den;  // W >= 0: truncation is the floor
  w.frac = numerator(window) - whole * w.den;
  w.fractional = w.frac != 0;
  w.whole = whole < period ? narrow(whole) : period + narrow(big_int(whole % period));
  return w;
}

/// One turn at integer phase tau: detected, and x = 2 den e = den a - frac b, with a a whole
/// number of ticks (|a| <= longest gap < P) and b = 1 when the window ends inside an OFF tick.
struct lattice_turn {
  bool detected = false;
  ticks a = 0;
  bool b = false;
};

lattice_turn observe_lattice(const tick_code& tc, ticks tau, const lattice_window& w) {
  // tau < P and whole < 2P, so every position below is under 3P <= 3 * 10^8: int64 suffices.
  const auto first = tc.locate(tau);
  const ticks er = first.on ? 0 : first.end - tau;                  // in [0, longest gap]
  if (er > w.whole || (er == w.whole && !w.fractional)) return {};  // er >= W: nothing seen
  const ticks end = tau + w.whole;                            // the window ends at end + frac / den
  const auto last = tc.locate(w.fractional ? end : end - 1);  // the tick holding the end
  if (last.on) return {true, er, false};
  // ef = last.start - (end + frac / den); end - last.start is in [0, longest gap].
  return {true, er - (end - last.start), w.fractional};
}

/// Exact sums over a set of turns of the parts of x = den a - frac b: n, sum a, sum a^2,
/// sum a b, sum b. Per turn |a| < P <= 2^27 and at most max(P, max_turns) <= 2^27 turns are
/// summed, so |sum a|, |sum a b| < 2^54 and sum a^2 < 2^81: int64 and int128 never overflow.
struct turn_sums {
  std::int64_t count = 0, sum_a = 0, sum_ab = 0, sum_b = 0;
  int128 sum_a2 = 0;
  void add(const lattice_turn& t) {
    ++count;
    sum_a += t.a;
    sum_a2 += int128(t.a) * t.a;  // < 2^54
    if (t.b) {
      sum_ab += t.a;
      ++sum_b;
    }
  }
  /// `times` copies of `other`: checked, as the bound above covers only the product's result.
  void add(const turn_sums& other, std::int64_t times) {
    count = checked_add(count, checked_mul(other.count, times));
    sum_a = checked_add(sum_a, checked_mul(other.sum_a, times));
    sum_ab = checked_add(sum_ab, checked_mul(other.sum_ab, times));
    sum_b = checked_add(sum_b, checked_mul(other.sum_b, times));
    sum_a2 = checked_add(sum_a2, checked_mul(other.sum_a2, int128(times)));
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
  check_window(window);
  const ticks period = c.period();
  const lattice_window w = split_window(window, period);
  const std::int64_t cycle = full_cycle_turns(period, lattice.turret_period);
  const std::int64_t turns = lattice.turns.value_or(cycle);
  const std::int64_t passes = std::min(turns, cycle);
  const std::int64_t rest = turns % cycle;
  const ticks step = lattice.turret_period % period;

  turn_sums all, partial;
  ticks tau = lattice.offset;
  for (std::int64_t k = 0; k < passes; ++k) {
    if (k == rest) partial = all;
    const lattice_turn t = observe_lattice(tc, tau, w);
    if (t.detected) all.add(t);
    tau += step;  // tau, step < P: no overflow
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
  // With x = den a - frac b (b^2 = b): sum x = den sum a - frac sum b and
  // sum x^2 = den^2 sum a^2 - 2 den frac sum a b + frac^2 sum b, in big integers.
  // mean e = sum x / (2 den n), E[e^2] = sum x^2 / (4 den^2 n).
  const big_int n = total.count;
  const big_int sum_a = total.sum_a, sum_ab = total.sum_ab, sum_b = total.sum_b;
  const big_int sum_x = w.den * sum_a - w.frac * sum_b;
  const big_int sum_x2 = w.den * w.den * to_big_int(total.sum_a2) - 2 * w.den * w.frac * sum_ab +
                         w.frac * w.frac * sum_b;
  s.bias = rational(sum_x, 2 * w.den * n);
  s.mean_square = rational(sum_x2, 4 * w.den * w.den * n);
  s.variance = s.mean_square - s.bias * s.bias;
  if (bound > 0) s.ratio_to_bound = s.variance / bound;
  if (stationary && *stationary > 0) s.ratio_to_stationary = s.variance / *stationary;
  return s;
}

/// A big integer known to be below 2^126 in magnitude, as int128.
int128 to_int128(const big_int& value) {
  assert(msb(abs(value == 0 ? big_int(1) : value)) < 126);
  const big_int magnitude = abs(value);
  unsigned __int128 m = static_cast<std::uint64_t>(magnitude >> 64);
  m = (m << 64) | static_cast<std::uint64_t>(magnitude & big_int(~std::uint64_t(0)));
  return value < 0 ? -static_cast<int128>(m) : static_cast<int128>(m);
}

/// Sums of x^k for k = 1..4 over the detected samples (x = 2 d e), exact.
struct moment_sums {
  std::int64_t detections = 0;
  big_int s1, s2, s3, s4;
};

/// The Monte Carlo loop. Pos holds positions in units of 1/d tick and Sum the power sums;
/// the caller picks the 128- and 512-bit types only where it has proven they cannot overflow,
/// big_int elsewhere.
template <class Pos, class Sum>
moment_sums sample_moments(const tick_code& tc, const random_phases& phases, const Pos& den,
                           const Pos& w_u, const Pos& d) {
  // P <= 10^8 < 2^27, so P 2^32 < 2^59 fits in 64 bits.
  const std::uint64_t phase_count = static_cast<std::uint64_t>(tc.period()) << random_phase_bits;
  random_generator rng(phases.seed);
  moment_sums out;
  Sum s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  for (std::int64_t i = 0; i < phases.samples; ++i) {
    const Pos tau_u = Pos(rng.below(phase_count)) * den;  // < P d, bounded by the caller
    const auto o = observe_scaled(tc, tau_u, w_u, d);
    if (!o.detected) continue;
    ++out.detections;
    const Sum x = Sum(Pos(o.entering + o.leaving));  // |x| <= longest gap * d
    const Sum x2 = x * x;
    s1 += x;
    s2 += x2;
    s3 += x2 * x;
    s4 += x2 * x2;
  }
  out.s1 = s1.template convert_to<big_int>();
  out.s2 = s2.template convert_to<big_int>();
  out.s3 = s3.template convert_to<big_int>();
  out.s4 = s4.template convert_to<big_int>();
  return out;
}

/// Power sums in 512 bits (checked anyway: an overflow would throw, never wrap).
using wide_int = boost::multiprecision::checked_int512_t;

random_statistics random_at(const code& c, const tick_code& tc, const random_phases& phases,
                            const rational& window, const std::optional<rational>& stationary,
                            const rational& bound) {
  check_window(window);
  // Positions in units of 1/d tick, d = den 2^32: phases are k / 2^32 ticks, W = num / den.
  const big_int den = denominator(window);
  const big_int d = den << random_phase_bits;
  const big_int w_u = numerator(window) << random_phase_bits;
  // observe_scaled's largest magnitudes are below (2P + W + 1) d; the power sums below
  // N (G d)^4 (G the longest gap). Each fast type is used only under its bound.
  const big_int ceil_w = (numerator(window) + den - 1) / den;
  const bool fast_positions = msb((2 * big_int(c.period()) + ceil_w + 2) * d) < 125;
  const big_int x_max = big_int(std::max<ticks>(c.longest_gap(), 1)) * d;
  const bool fast_sums = msb(big_int(phases.samples) * x_max * x_max * x_max * x_max) < 509;
  moment_sums m;
  if (fast_positions) {
    const int128 den_f = to_int128(den), w_f = to_int128(w_u), d_f = to_int128(d);
    m = fast_sums ? sample_moments<int128, wide_int>(tc, phases, den_f, w_f, d_f)
                  : sample_moments<int128, big_int>(tc, phases, den_f, w_f, d_f);
  } else {
    m = fast_sums ? sample_moments<big_int, wide_int>(tc, phases, den, w_u, d)
                  : sample_moments<big_int, big_int>(tc, phases, den, w_u, d);
  }
  const std::int64_t detections = m.detections;
  const big_int &s1 = m.s1, &s2 = m.s2, &s3 = m.s3, &s4 = m.s4;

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
  const big_int scale = 2 * d;  // e = x / scale
  const rational m1(s1, n);
  const rational r2(s2, n), r3(s3, n), r4(s4, n);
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
  check_window(window);
  // One observation: big integers throughout, so no size of tau or W can overflow.
  const big_int den = boost::multiprecision::lcm(denominator(tau), denominator(window));
  const rational period(c.period());
  const rational phase = tau - rational(floor(tau / period)) * period;
  const big_int tau_u = numerator(phase * rational(den)), w_u = numerator(window * rational(den));
  const auto o = observe_scaled(tick_code(c), tau_u, w_u, den);
  observation result;
  result.detected = o.detected;
  if (o.detected) {
    result.entering_error = rational(o.entering, den);
    result.leaving_error = rational(o.leaving, den);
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
  check_window(window);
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
  check_window(window);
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
