// The field map's speed: grid points per second with exact P_id and sigma_id^2.
#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "beams/field.hpp"
#include "beams/run_control.hpp"
#include "bench/bench.hpp"

namespace beams::bench {

namespace {

// The report's family C_1..C_5 (Nc = 5) on BeAMS timing (308-tick bits of 0.1 us), a
// 99840 us turret (about 10 rev/s), on a 3000 x 2000 mm field with `beacons` beacons
// around it and a Gaussian-gain window law (5 deg at 1 m, gone at 6 m).
field_model report_field(std::size_t beacons) {
  field_model m;
  m.shape = field_shape::rectangle(3000, 2000);
  for (int i = 1; i <= 5; ++i) m.family.push_back(code::paper(i, 5, 308, 308));
  m.units = unit_system(symbol_timing{}, turret_from_period_us(rational(99840)));
  m.law = window_law::gaussian(5, 1000, 6000);
  m.sigma_extra_deg = 0.05;
  const std::vector<field_point> at{{-62, -62}, {-62, 2062}, {3062, 1000}, {1500, 2062}, {1500, -62}};
  for (std::size_t b = 0; b < beacons; ++b)
    m.beacons.push_back({fmt::format("B{}", b + 1), at[b], b});
  return m;
}

}  // namespace

section field_bench() {
  std::string md = fmt::format(
      "`evaluate_field` on a 3000 x 2000 mm field at 10 mm (300 x 200 = 60000 points): the report's "
      "family C_1..C_5 on BeAMS timing, turret 99840 us, a Gaussian-gain window law (5 deg at 1 m, "
      "gone at 6 m); per point and beacon the window, exact P_id and sigma_id^2 (the code's "
      "identification curve over the field's window range, evaluated exactly at W_b rounded to "
      "1/1000 tick), collisions and the pose covariance. Median of 3 runs, all cores ({}). "
      "\"curves\" is the exact identification curves of the beacons' codes over the field's window "
      "range alone (`field_identification`, computed once per map); \"points\" the rest of the "
      "map (the whole map minus the curves). Target: the 300 x 200 map in under 1 s.\n\n"
      "| beacons | points | window range (ticks) | map s | curves s | points s | points/s | "
      "target < 1 s |\n|---|---|---|---|---|---|---|---|\n",
      hardware_threads());
  for (std::size_t beacons : {3u, 5u}) {
    const field_model m = report_field(beacons);
    const field_grid g = make_field_grid(m.shape, 10);
    const std::optional<field_window_span> span = field_window_range(m, g);
    std::size_t fix = 0;
    const double map_s = median_seconds(
        [&] {
          const field_evaluation e = evaluate_field(m, g);
          fix = e.summary.fix;
          keep(fix);
        },
        3);
    const double curves_s = median_seconds(
        [&] {
          const field_identification ident(m, span->min_ticks, span->max_ticks);
          keep(ident);
        },
        3);
    const double points_s = std::max(0.0, map_s - curves_s);
    md += fmt::format("| {} | {} | {:.0f} .. {:.0f} | {:.3f} | {:.3f} | {:.3f} | {:.0f} | {} |\n",
                      beacons, g.size(), to_double(span->min_ticks), to_double(span->max_ticks),
                      map_s, curves_s, points_s, static_cast<double>(g.size()) / map_s,
                      map_s < 1 ? "met" : "not met");
  }
  return {"Field map", md};
}

}  // namespace beams::bench
