// The exact piecewise variance curve sigma^2(W), its worst case and its mean.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "beams/code.hpp"
#include "beams/exact_real.hpp"
#include "beams/rational.hpp"

namespace beams {

/// sigma^2(W) on [from, to) as an exact rational function
///   (n[0] + n[1] W + n[2] W^2 + n[3] W^3) / (d[0] + d[1] W),
/// d[1] == 0 (a cubic) once W >= longest gap. W is in ticks, sigma^2 in ticks^2.
struct curve_piece {
  rational from, to;
  std::array<rational, 4> numerator;
  std::array<rational, 2> denominator;
  std::string case_label;  ///< as window_analysis::case_label in the piece's interior
};

/// A maximum of sigma^2: exact (possibly a quadratic surd) unless `exact` is false, which
/// happens only below the longest gap, where the critical points are roots of a cubic;
/// then `approx` is the value to double precision and `value` its nearest rational.
struct curve_extreme {
  bool exact = true;
  exact_real value;
  exact_real where;
  double approx = 0;
  double where_approx = 0;
};

/// The average of sigma^2 over the range: exact, except when the range reaches below the
/// longest gap, where a logarithm appears and `approx` alone is meaningful.
struct curve_mean {
  bool exact = true;
  rational value;
  double approx = 0;
};

struct variance_curve {
  rational from, to;
  std::vector<curve_piece> pieces;
  curve_extreme worst;
  curve_mean mean;
};

/// Longest range accepted by variance_curve, in code periods (the curve is periodic in W
/// above the longest gap, so longer ranges add nothing).
inline constexpr int max_curve_periods = 1000;

/// Most gap pairs (bump copies) one exact curve may combine: G^2 (K + 2) for a code with G
/// gaps over a range of K periods. Cost grows with this count (about 16 bytes and a few
/// operations each: a 20,000-bit code over one period needed 57 s and 2.1 GB), so a larger
/// request is refused up front (input_error) instead of running out of memory. Over one
/// period this allows about 800 gaps.
inline constexpr std::int64_t max_curve_gap_pairs = 2'000'000;

/// The exact curve of `c` on [from, to]. REQUIRES: 0 <= from <= to, to - from at most
/// max_curve_periods periods, and at most max_curve_gap_pairs gap pairs (input_error
/// otherwise). W = 0 itself detects nothing and is
/// excluded from the worst case.
variance_curve compute_curve(const code& c, const rational& from, const rational& to);

/// The default window range of the search: one period of W starting at the longest gap,
/// [G, G + P], where every window detects.
struct window_range {
  rational from, to;
};
window_range default_window_range(const code& c);

/// sigma^2 at W from the curve's pieces, exactly. REQUIRES: from <= W <= to and W > 0
/// (input_error otherwise: the pieces say nothing outside their range).
rational curve_value(const variance_curve& curve, const rational& window);

/// Worst-case and mean sigma^2 of a code over default_window_range(c), exactly.
/// The fast path the search uses: 128-bit checked integer arithmetic, no allocation per
/// piece beyond one event buffer.
struct code_score {
  exact_real worst;
  rational mean;
};
code_score score_code(const code& c);

}  // namespace beams
