// The robot side in three calls: load a family file, decode measured durations, look up sigma_id^2.
#include "beams/robot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "beams/error.hpp"

namespace beams {

family_file load_family(const std::string& path) {
  // The one bounded reader of family files (a size cap, checked before parsing).
  return read_family_file(path, "family file");
}

rational ticks_from_measured_us(double us, const symbol_timing& timing, const std::string& what) {
  if (!std::isfinite(us) || !(us > 0))
    throw input_error(fmt::format("invalid {} '{}' us: must be a finite duration > 0", what, us));
  // us = mantissa * 2^(exponent - 53) exactly, with a 53-bit integer mantissa.
  int exponent = 0;
  const double fraction = std::frexp(us, &exponent);
  const auto mantissa = static_cast<std::int64_t>(std::ldexp(fraction, 53));
  rational value(mantissa);
  const int shift = exponent - 53;
  if (shift >= 0)
    value *= rational(big_int(1) << shift);
  else
    value /= rational(big_int(1) << -shift);
  return value / timing.tick_us;
}

observed_durations observation_from_us(const std::vector<double>& bursts_us,
                                       const std::vector<double>& gaps_us,
                                       const symbol_timing& timing) {
  if (!(bursts_us.empty() && gaps_us.empty()) && gaps_us.size() + 1 != bursts_us.size())
    throw input_error(fmt::format(
        "invalid measurement: {} bursts need {} gaps between them, not {}", bursts_us.size(),
        bursts_us.empty() ? 0 : bursts_us.size() - 1, gaps_us.size()));
  observed_durations o;
  for (std::size_t k = 0; k < bursts_us.size(); ++k)
    o.bursts.push_back(
        ticks_from_measured_us(bursts_us[k], timing, fmt::format("burst b_{}", k + 1)));
  for (std::size_t k = 0; k < gaps_us.size(); ++k)
    o.gaps.push_back(ticks_from_measured_us(gaps_us[k], timing, fmt::format("gap g_{}", k + 1)));
  return o;
}

beacon_decoding decode_measured(const family_file& family, const std::vector<double>& bursts_us,
                                const std::vector<double>& gaps_us,
                                const std::optional<timing_model>& timing) {
  const decoding d = decode(family.codes(), observation_from_us(bursts_us, gaps_us, family.timing),
                            timing ? *timing : family.design.timing);
  beacon_decoding out;
  for (std::size_t j : d.consistent) out.consistent.push_back(family.beacons[j].id);
  if (d.identified) {
    out.index = *d.identified;
    out.id = family.beacons[*d.identified].id;
  }
  return out;
}

identified_variance_value identified_variance(const family_file& family, std::size_t index,
                                              const rational& window,
                                              const std::optional<turret_speed>& turret) {
  if (index >= family.beacons.size())
    throw input_error(fmt::format("invalid beacon index {}: the family has {} beacons", index,
                                  family.beacons.size()));
  const identification_analysis a = analyze_identification(family.codes(), index, window);
  identified_variance_value out{window, a.p_identify, std::nullopt, std::nullopt};
  if (a.p_identify > 0) {
    out.ticks2 = a.identified.moments.var_error;
    if (turret) {
      const rational per_tick = unit_system(family.timing, turret).degrees_per_tick();
      out.deg2 = *out.ticks2 * per_tick * per_tick;
    }
  }
  return out;
}

span_variance_table span_variance_table_of(const family_file& family, ticks from, ticks to,
                                           std::size_t cells) {
  if (from < 0 || to < from)
    throw input_error(
        fmt::format("invalid span range [{}, {}] ticks: need 0 <= from <= to", from, to));
  if (cells < 1) throw input_error("invalid span table: at least one cell");
  span_variance_table table;
  table.from = from;
  table.cells = cells;
  const ticks width = to - from;
  const auto n = static_cast<ticks>(cells);
  table.step = std::max<ticks>(1, (width + n - 1) / n);
  const std::vector<code> codes = family.codes();
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const ticks reach = 2 * codes[i].longest_gap();
    table.reach.push_back(reach);
    std::vector<std::optional<double>> row;
    std::vector<bool> exact;
    for (std::size_t k = 0; k < cells; ++k) {
      const ticks lo = from + static_cast<ticks>(k) * table.step;
      const ticks hi = lo + table.step + reach;
      const identification_curve curve =
          compute_identification_curve(codes, i, rational(lo), rational(hi));
      const std::optional<curve_extreme>& worst = curve.summary.worst;
      if (!worst) {
        row.push_back(std::nullopt);
        exact.push_back(true);
        continue;
      }
      row.push_back(worst->exact ? worst->value.to_double() : worst->approx);
      exact.push_back(worst->exact);
    }
    table.worst.push_back(std::move(row));
    table.exact.push_back(std::move(exact));
  }
  return table;
}

}  // namespace beams
