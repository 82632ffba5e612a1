// Benchmark of `turret`: 20,001 turret periods for the five report codes against simulating each
// period.
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <numeric>
#include <string>
#include <vector>

#include "beams/analysis.hpp"
#include "beams/code.hpp"
#include "beams/simulation.hpp"
#include "beams/turret.hpp"
#include "bench/bench.hpp"

namespace beams::bench {

namespace {

constexpr ticks first_period = 988400, last_period = 1008400;  // 998400 +- 10,000: 20,001 periods

std::vector<code> report_codes() {
  std::vector<code> codes;
  for (int i = 1; i <= 5; ++i) codes.push_back(code::paper(i, 5, 308, 308));
  return codes;
}

window_sweep default_sweep(const code& c) {
  return {rational(c.longest_gap()), rational(c.longest_gap() + c.period()), rational(1)};
}

/// The naive answer for one period: run the simulator for every code and every distinct start
/// (tau0 = 0..g-1, the full cycle of P/g turns each, so every phase the turret can produce is
/// simulated once) over every window, and keep the worst variance relative to the bound.
rational naive_period(const std::vector<code>& codes, ticks turret_period) {
  rational worst = -1;
  for (const code& c : codes) {
    const rational bound = variance_bound(c);
    const ticks g = std::gcd(c.period(), turret_period);
    for (ticks offset = 0; offset < g; ++offset)
      for (const lattice_statistics& s :
           simulate_lattice(c, turret_lattice{turret_period, offset, {}}, default_sweep(c)))
        if (s.detections > 0 && s.variance / bound - 1 > worst) worst = s.variance / bound - 1;
  }
  return worst;
}

/// The engine's kernel, period by period, without sharing results between periods.
rational unshared_period(const std::vector<code>& codes,
                         const std::vector<std::vector<rational>>& windows, ticks turret_period) {
  rational worst = -1;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    lattice_worst w =
        worst_lattice_excess(codes[i], std::gcd(codes[i].period(), turret_period), windows[i]);
    if (w.excess > worst) worst = w.excess;
  }
  return worst;
}

}  // namespace

section turret_bench() {
  const std::vector<code> codes = report_codes();
  turret_options options;
  options.codes = codes;
  for (ticks t = first_period; t <= last_period; ++t) options.turret_periods.push_back(t);
  const double all_periods = static_cast<double>(options.turret_periods.size());

  turret_ranking ranking;
  const double fast_all = median_seconds([&] { ranking = rank_turret_periods(options); }, 5);
  double fast_one = 0;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    fast_one = median_seconds([&] { keep(rank_turret_periods(options)); }, 5);
  }
  auto excess_of = [&](ticks t) {
    for (const turret_period_result& p : ranking.periods)
      if (p.turret_period == t) return p.excess;
    return rational(-2);
  };

  // The engine period by period (no sharing): a spread-out sample of 101 periods, extrapolated.
  std::vector<std::vector<rational>> windows;
  for (const code& c : codes) windows.push_back(sweep_windows(default_sweep(c)));
  std::vector<ticks> unshared_sample;
  for (ticks t = first_period; t <= last_period; t += 400) unshared_sample.push_back(t);
  bool unshared_agree = true;
  const double unshared = median_seconds(
      [&] {
        for (ticks t : unshared_sample)
          unshared_agree = unshared_period(codes, windows, t) == excess_of(t) && unshared_agree;
      },
      3);

  // The simulator period by period: the report's five periods (gcd 48, 24, 16, 12, 1; mean
  // 20.2, close to the mean gcd over the whole range), extrapolated.
  const std::vector<ticks> naive_sample{998400, 999000, 999200, 999300, 998401};
  bool naive_agree = true;
  const double naive = median_seconds(
      [&] {
        for (ticks t : naive_sample)
          naive_agree = naive_period(codes, t) == excess_of(t) && naive_agree;
      },
      3);

  const double unshared_all = unshared / static_cast<double>(unshared_sample.size()) * all_periods;
  const double naive_all = naive / static_cast<double>(naive_sample.size()) * all_periods;
  auto mean_gcd = [](const std::vector<ticks>& periods) {
    double sum = 0;
    for (ticks t : periods) sum += static_cast<double>(std::gcd(ticks(3696), t));
    return sum / static_cast<double>(periods.size());
  };
  std::string naive_gcds;
  for (ticks t : naive_sample)
    naive_gcds += fmt::format("{}{}", naive_gcds.empty() ? "" : ", ", std::gcd(ticks(3696), t));

  std::string md;
  md += fmt::format(
      "`turret` over the {} turret periods T = {}..{} ticks for the report's five codes (308-tick "
      "bits, "
      "P = 3696), every integer window W in [G, G + P] = [308, 4004] and every start offset: the "
      "worst "
      "lattice variance over the bound, exact. The result depends on T only through gcd(P, T), so "
      "the "
      "{} periods need {} (code, gcd) computations, run in parallel with oneTBB.\n\n",
      options.turret_periods.size(), first_period, last_period, options.turret_periods.size(),
      ranking.classes.size());
  md += "Compared in the same run with:\n\n";
  md += fmt::format(
      "- *per period, no sharing*: the same exact kernel (`worst_lattice_excess`) called for each "
      "period; "
      "timed on {} periods spread over the range (every 400th), extrapolated linearly; results {} "
      "the "
      "ranking's.\n",
      unshared_sample.size(), unshared_agree ? "equal" : "DIFFER FROM");
  md += fmt::format(
      "- *naive, simulate each period*: `simulate_lattice` over the window sweep for every code "
      "and every "
      "start offset 0..gcd-1 (a full cycle of P/gcd turns each, so every phase the turret produces "
      "is "
      "observed once per window: 5 x 3697 x 3696 observations per period, plus the exact output of "
      "gcd x 3697 windows per code); timed on the report's {} periods (gcd {}: mean {:.1f}, "
      "against "
      "{:.1f} over the whole range), extrapolated linearly (running all would take hours); results "
      "{} "
      "the ranking's.\n\n",
      naive_sample.size(), naive_gcds, mean_gcd(naive_sample), mean_gcd(options.turret_periods),
      naive_agree ? "equal" : "DIFFER FROM");
  md += "| method | periods timed | median time (s) | for 20,001 periods (s) | vs `turret` |\n";
  md += "|---|---:|---:|---:|---:|\n";
  md +=
      fmt::format("| `turret`, all threads | 20,001 | {:.3f} | {:.3f} | 1 |\n", fast_all, fast_all);
  md += fmt::format("| `turret`, 1 thread | 20,001 | {:.3f} | {:.3f} | {:.2f}x |\n", fast_one,
                    fast_one, fast_one / fast_all);
  md += fmt::format(
      "| per period, no sharing (1 thread) | {} | {:.3f} | {:.1f} (extrapolated) | {:.0f}x |\n",
      unshared_sample.size(), unshared, unshared_all, unshared_all / fast_all);
  md += fmt::format(
      "| naive: simulate each period (1 thread) | {} | {:.3f} | {:.0f} (extrapolated, {:.1f} h) | "
      "{:.0f}x |\n",
      naive_sample.size(), naive, naive_all, naive_all / 3600, naive_all / fast_all);
  md += fmt::format(
      "\nMedians of 5 (`turret`) and 3 (sampled methods) runs. The all-threads row gains over the "
      "1-thread row only when the cores are otherwise idle. Against the 1-thread `turret` run, "
      "sharing per gcd class gives {:.0f}x and the kernel (sums over gap ticks instead of every "
      "phase, "
      "integers instead of rationals) {:.0f}x more.\n",
      unshared_all / fast_one, naive_all / unshared_all);
  return {"Turret period ranking (`turret`)", md};
}

}  // namespace beams::bench
