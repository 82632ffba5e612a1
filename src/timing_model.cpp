// The receiver's timing distortion: slack, the decoding and identification predicates' terms,
// and their integer form for whole-tick durations.
#include "beams/timing_model.hpp"

#include <fmt/format.h>

#include <numeric>

#include "beams/error.hpp"

namespace beams {

namespace {

rational abs_of(const rational& x) { return x < 0 ? rational(-x) : x; }

}  // namespace

rational timing_model::slack(const rational& duration) const {
  const rational proportional = relative * duration;
  return proportional > tolerance ? proportional : tolerance;
}

bool timing_model::burst_matches(const rational& measured, const rational& burst) const {
  return abs_of(measured - (burst + mark_excess)) <= slack(burst);
}

bool timing_model::gap_matches(const rational& measured, const rational& gap) const {
  return abs_of(measured - (gap - mark_excess)) <= slack(gap);
}

bool timing_model::end_burst_fits(const rational& measured, const rational& burst) const {
  return measured <= burst + mark_excess + slack(burst);
}

bool timing_model::confusable(const rational& a, const rational& b) const {
  return abs_of(a - b) <= slack(a) + slack(b);
}

rational timing_model::end_limit(const rational& burst) const {
  // x - t(x) = min(x - tolerance, (1 - relative) x) is increasing in x (relative < 1), and
  // <= R exactly when x <= R + tolerance or x <= R / (1 - relative).
  const rational reach = burst + slack(burst);
  const rational by_absolute = reach + tolerance, by_relative = reach / (1 - relative);
  return by_absolute > by_relative ? by_absolute : by_relative;
}

timing_model make_timing_model(const rational& tolerance_us, const rational& relative,
                               const rational& mark_excess_us, const rational& tick_us) {
  if (tolerance_us < 0)
    throw input_error(fmt::format("invalid {} '{}': must be >= 0", param("tolerance_us"),
                                  to_decimal(tolerance_us)));
  if (relative < 0 || relative >= 1)
    throw input_error(fmt::format("invalid {} '{}': must be in [0, 1) (a fraction of the duration)",
                                  param("tolerance_rel"), to_decimal(relative)));
  if (tick_us <= 0)
    throw input_error(
        fmt::format("invalid {} '{}': must be > 0", param("tick_us"), to_decimal(tick_us)));
  return timing_model{tolerance_us / tick_us, relative, mark_excess_us / tick_us};
}

// ---- scaled_timing ----------------------------------------------------------------------

scaled_timing::scaled_timing(const timing_model& model) : model_(model) {
  // Identification never uses the mark excess (it shifts a measurement and the acceptance
  // alike), so only the tolerances matter here.
  ideal_ = model.tolerance == 0 && model.relative == 0;
  if (ideal_) return;
  // t(D) * scale is whole when scale is a multiple of den(tolerance) and den(relative), and
  // end_limit's R / (1 - relative) = R den / (den - num) too when scale also carries the
  // factor den - num (coprime to den).
  const big_int rel_num = numerator(model.relative), rel_den = denominator(model.relative);
  const big_int scale = boost::multiprecision::lcm(denominator(model.tolerance), rel_den) *
                        (rel_den - rel_num);
  // Headroom: durations and positions of a few periods of up to max_period_ticks, times the
  // scale, and sums of a few of them, stay far inside 63 bits.
  if (scale > (big_int(1) << 20) || model.tolerance * scale > rational(big_int(1) << 48)) {
    fits_ = false;
    return;
  }
  scale_ = static_cast<ticks>(scale);
  tolerance_ = static_cast<ticks>(numerator(rational(model.tolerance * scale)));
  relative_num_ = static_cast<ticks>(rel_num);
  relative_den_ = static_cast<ticks>(rel_den);
}

ticks scaled_timing::slack(ticks duration) const {
  if (ideal_) return 0;
  // relative * duration * scale, whole by the choice of scale.
  const int128 proportional = int128(relative_num_) * duration * (scale_ / relative_den_);
  return proportional > tolerance_ ? static_cast<ticks>(proportional) : tolerance_;
}

bool scaled_timing::confusable(ticks a, ticks b) const {
  if (ideal_) return a == b;
  const int128 difference = a < b ? int128(b) - a : int128(a) - b;
  return difference * scale_ <= int128(slack(a)) + slack(b);
}

ticks scaled_timing::end_limit(ticks burst) const {
  if (ideal_) return burst;
  const int128 reach = int128(burst) * scale_ + slack(burst);
  const int128 by_absolute = reach + tolerance_;
  const int128 by_relative = reach * relative_den_ / (relative_den_ - relative_num_);
  return static_cast<ticks>(by_absolute > by_relative ? by_absolute : by_relative);
}

}  // namespace beams
