// Benchmarks of the exact engine: report-code curves against the report's phase simulation,
// and codes scored per second.
#include <fmt/format.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "beams/code.hpp"
#include "beams/curve.hpp"
#include "bench/bench.hpp"

namespace beams::bench {

namespace {

/// The report's method (section 4.4): at each window width, place the window at every integer
/// phase of the code (a coprime turret period visits them all) and take the variance of the
/// observed estimator error. Written for speed: one pass over a tick-level ON table.
double simulated_variance(const std::vector<std::uint8_t>& on, ticks window) {
  const ticks period = static_cast<ticks>(on.size());
  // next_on[t]: ticks from t to the first ON tick at or after t (cyclic); prev_on likewise back.
  static thread_local std::vector<ticks> next_on, last_on;
  next_on.assign(2 * period, 0);
  last_on.assign(2 * period, 0);
  ticks dist = 0;
  for (ticks t = 4 * period - 1; t >= 0; --t) {
    dist = on[t % period] ? 0 : dist + 1;
    if (t < 2 * period) next_on[t] = dist;
  }
  dist = 0;
  for (ticks t = -2 * period; t < 2 * period; ++t) {
    dist = on[((t % period) + period) % period] ? 0 : dist + 1;
    if (t >= 0) last_on[t] = dist;
  }
  double sum = 0, sum2 = 0;
  ticks detected = 0;
  for (ticks tau = 0; tau < period; ++tau) {
    ticks er = next_on[tau];
    if (er >= window) continue;               // no ON tick inside the window
    ticks end = (tau + window - 1) % period;  // last tick inside the window
    ticks ef = -last_on[end];
    double e = 0.5 * static_cast<double>(er + ef);
    sum += e;
    sum2 += e * e;
    ++detected;
  }
  if (detected == 0) return 0;
  double mean = sum / static_cast<double>(detected);
  return sum2 / static_cast<double>(detected) - mean * mean;
}

std::vector<std::uint8_t> tick_table(const code& c) {
  std::vector<std::uint8_t> on(static_cast<std::size_t>(c.period()));
  for (ticks t = 0; t < c.period(); ++t) on[t] = c.on_at(t) ? 1 : 0;
  return on;
}

std::string random_code_without_double_zero(std::mt19937_64& rng, int length) {
  while (true) {
    std::string bits;
    for (int k = 0; k < length; ++k) bits += (rng() & 1) ? '1' : '0';
    bool ok = bits.find('1') != std::string::npos && bits.find('0') != std::string::npos;
    for (int k = 0; k < length && ok; ++k) ok = !(bits[k] == '0' && bits[(k + 1) % length] == '0');
    if (ok) return bits;
  }
}

}  // namespace

section engine_bench() {
  constexpr ticks bit = 308;
  std::string body =
      "Method: the five report codes with 308-tick bits (P = 3696 ticks). *Exact* is "
      "`compute_curve` "
      "on W in [0, G + P] = [0, 4004] ticks: every piece, exact worst case and mean. *Phase "
      "simulation* is the report's own method (section 4.4) at the same tick resolution: for each "
      "integer W in [1, 4004], every integer phase (3696 of them, as a coprime turret visits), the "
      "variance of the observed errors; a tight loop over a precomputed tick table, not a "
      "strawman. "
      "Both run in this process; medians of repeated runs.\n\n"
      "| code | exact curve (us) | pieces | phase simulation (ms) | ratio "
      "|\n|---|---|---|---|---|\n";
  for (int i = 1; i <= 5; ++i) {
    code c = code::paper(i, 5, bit, bit);
    const rational to(c.longest_gap() + c.period());
    std::size_t pieces = 0;
    double exact = median_seconds(
        [&] {
          variance_curve curve = compute_curve(c, 0, to);
          pieces = curve.pieces.size();
          keep(curve);
        },
        21);
    std::vector<std::uint8_t> on = tick_table(c);
    double simulated = median_seconds(
        [&] {
          double acc = 0;
          for (ticks w = 1; w <= c.longest_gap() + c.period(); ++w)
            acc += simulated_variance(on, w);
          keep(acc);
        },
        3);
    body += fmt::format("| C_{} | {:.1f} | {} | {:.1f} | {:.0f}x |\n", i, exact * 1e6, pieces,
                        simulated * 1e3, simulated / exact);
  }

  std::mt19937_64 rng(20261212);
  std::vector<code> codes;
  for (int k = 0; k < 20000; ++k)
    codes.push_back(code::from_bits(random_code_without_double_zero(rng, 24), bit, bit));
  double scoring = median_seconds(
      [&] {
        for (const code& c : codes) keep(score_code(c));
      },
      5);
  body += fmt::format(
      "\nScoring (worst + mean over one period of W above the longest gap, exact), one core: {} "
      "random "
      "24-bit codes without `00` (308-tick bits, seed 20261212) in {:.3f} s median: **{:.0f} "
      "codes/s**.\n",
      codes.size(), scoring, static_cast<double>(codes.size()) / scoring);
  return {"Exact engine", body};
}

}  // namespace beams::bench
