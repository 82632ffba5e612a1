// The receiver's timing distortion (docs/design.md section 7): how measured
// burst and gap durations relate to the true ones, for decoding and for identification.
#pragma once

#include <optional>

#include "beams/code.hpp"
#include "beams/rational.hpp"

namespace beams {

/// A demodulating receiver's timing: a true burst B is measured as some b in
/// [B + m - t(B), B + m + t(B)], a true gap G as some g in [G - m - t(G), G - m + t(G)], each
/// duration independently, with t(D) = max(tolerance, relative * D) and m the mark excess. A
/// burst cut by the window (visible length x) is measured in [x + m - t(x), x + m + t(x)] and
/// stays a lower bound on its burst. All zero (the default) is the exact receiver.
/// Invariants (kept by make_timing_model): tolerance >= 0, 0 <= relative < 1. Ticks.
struct timing_model {
  rational tolerance = 0;    ///< delta_abs, ticks
  rational relative = 0;     ///< delta_rel, a fraction of the duration
  rational mark_excess = 0;  ///< m, ticks: bursts measured longer, gaps shorter (any sign)

  /// All zero: the exact predicate of identification.hpp.
  bool ideal() const { return tolerance == 0 && relative == 0 && mark_excess == 0; }
  /// t(d) = max(tolerance, relative * d). Exact.
  rational slack(const rational& duration) const;

  // The receiver's side: decoding MEASURED durations against a code's true ones.
  /// |b - (B + m)| <= t(B).
  bool burst_matches(const rational& measured, const rational& burst) const;
  /// |g - (G - m)| <= t(G).
  bool gap_matches(const rational& measured, const rational& gap) const;
  /// b <= B + m + t(B): a cut burst measured as b can belong to a burst B.
  bool end_burst_fits(const rational& measured, const rational& burst) const;

  // The designer's side: TRUE durations, robust to every distortion the model allows.
  /// Whether some measurement of a can be accepted as b and vice versa: their measurement
  /// intervals meet, |a - b| <= t(a) + t(b) (the mark excess shifts both alike).
  bool confusable(const rational& a, const rational& b) const;
  /// The longest visible part x of a cut burst that some measurement lets pass as a cut part
  /// of burst B: the largest x with x - t(x) <= B + t(B), i.e. max(R + tolerance, R / (1 -
  /// relative)) for R = B + t(B).
  rational end_limit(const rational& burst) const;

  friend bool operator==(const timing_model&, const timing_model&) = default;
};

/// A model from the user's units: tolerance and mark excess in microseconds, converted to
/// exact ticks of `tick_us`. Throws input_error naming param("tolerance_us") for a negative
/// tolerance, param("tolerance_rel") for a relative tolerance outside [0, 1).
timing_model make_timing_model(const rational& tolerance_us, const rational& relative,
                               const rational& mark_excess_us, const rational& tick_us);

/// The model's thresholds for whole-tick durations as integers, in units of 1/scale ticks
/// (scale = the least common multiple of the denominators that t(D) and end_limit(D) can
/// have), so that identification's hot loops stay in 64-bit integers. `fits` is false when the
/// scale is too large for durations up to max_period_ticks; callers then use rationals.
class scaled_timing {
 public:
  explicit scaled_timing(const timing_model& model = {});
  bool fits() const { return fits_; }
  bool ideal() const { return ideal_; }
  /// 1/scale ticks per unit. REQUIRES: fits().
  ticks scale() const { return scale_; }
  /// t(d) * scale.
  ticks slack(ticks duration) const;
  /// confusable(a, b) of the model, exactly.
  bool confusable(ticks a, ticks b) const;
  /// end_limit(b) * scale, exactly.
  ticks end_limit(ticks burst) const;
  const timing_model& model() const { return model_; }

 private:
  timing_model model_;
  bool fits_ = true, ideal_ = true;
  ticks scale_ = 1, tolerance_ = 0;   ///< tolerance * scale
  ticks relative_num_ = 0, relative_den_ = 1;  ///< relative = num / den
};

}  // namespace beams
