// Exact one-window analysis: the joint (er, ef) distribution by shift enumeration.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "beams/code.hpp"
#include "beams/rational.hpp"

namespace beams {

/// The shape of one part of the joint support of (entering_error, leaving_error).
enum class support_kind {
  atom,      ///< the point (0, 0): both window ends fall on ON time
  entering,  ///< axis segment, er varies and ef = 0 (the window starts in a gap)
  leaving,   ///< axis segment, ef varies and er = 0 (the window ends in a gap)
  slanted,   ///< both vary together, er - ef constant (starts and ends in gaps)
};

/// One part of the support: uniform on the segment from `from` to `to` (a point for an
/// atom), carrying probability `weight` conditional on detection. Exact.
struct support_piece {
  support_kind kind;
  rational er_from, ef_from, er_to, ef_to;
  rational weight;
};

/// Exact conditional moments (given detection). e = (er + ef) / 2 is the angle error.
struct error_moments {
  rational mean_entering, mean_leaving, mean_error;
  rational var_entering, var_leaving, covariance, var_error;
};

/// Everything known about one window width W for one code, exactly.
struct window_analysis {
  rational window;
  rational period;
  rational detected_length;  ///< measure of phases tau in [0, P) whose window detects
  rational p_detect;         ///< detected_length / P
  std::vector<support_piece>
      support;             ///< identical parts merged, sorted; empty when nothing is detected
  error_moments moments;   ///< meaningful only when p_detect > 0
  rational bound;          ///< sum(g^3) / (6P), the generalised Theorem 1 bound
  std::string case_label;  ///< "0", "A".."E" or "mixed"; "none" when nothing is detected
  bool detected() const { return p_detect > 0; }
};

/// Exact analysis of `c` at window width `window` by enumerating the phase pieces between
/// the cuts tau = edge and tau = edge - W (mod P). REQUIRES: window >= 0 (input_error
/// otherwise). W = 0 detects nothing.
///
/// Case labels follow the report: "0" when some windows are not detected and no window
/// starts and ends in gaps; "A" when every window is detected and none starts and ends in
/// gaps; otherwise by the slanted parts: "B"/"C" when the window spans two different gaps,
/// "D"/"E" when it spans one gap and its copy a whole number of periods later, "B"/"D"
/// when the end falls before the matching point of the second gap (c < 0), "C"/"E" when at
/// or after it. Parts of different kinds, unequal gap lengths, or undetected windows
/// together with slanted parts give "mixed". The shape only changes at integer W; at an
/// integer W the label is that of the interval [W, W + 1), as the report's half-open case
/// intervals are (a part of zero length there does not change the label).
window_analysis analyze_window(const code& c, const rational& window);

/// The case label by the rule above, from what the support holds at one width: the kinds
/// of its slanted parts ("B".."E", '?' for unequal gap lengths; any order, no repeats) and
/// whether some windows detect nothing. The one place the rule is written (analyze_window
/// and the curve's pieces both label through it).
std::string case_label(std::string_view slanted_kinds, bool undetected_somewhere);

/// The generalised Theorem 1 bound sum(g^3) / (6P) over the gaps g. Exact.
rational variance_bound(const code& c);

/// The report's earlier bound (its eq. 20), var(er) for W >= longest gap:
/// sum(g^3)/(3P) - (sum(g^2)/(2P))^2. Exact. For codes that are mostly ON it is above
/// variance_bound() (the report's 0.0245 vs 0.0185 deg); for mostly-OFF codes it can be below.
rational cauchy_schwarz_bound(const code& c);

/// Printable name of a support kind ("atom", "entering", "leaving", "slanted").
const char* to_string(support_kind kind);

}  // namespace beams
