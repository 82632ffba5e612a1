// Identification (docs/design.md section 4): which windows tell the receiver which beacon it sees.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "beams/analysis.hpp"
#include "beams/code.hpp"
#include "beams/curve.hpp"
#include "beams/exact_real.hpp"
#include "beams/rational.hpp"
#include "beams/timing_model.hpp"

namespace beams {

/// The cyclic burst/gap sequence of a code: burst k starts at start[k] (absolute time in
/// [origin, origin + P)), lasts burst[k], and is followed by gap[k]. A code without a gap
/// has one burst and an empty `gap`. Every identification question is asked of it; build
/// it once when asking many (a search's compatibility graph).
struct burst_profile {
  std::vector<ticks> burst, gap, start;
  ticks period = 0;
  explicit burst_profile(const code& c);
  std::size_t size() const { return burst.size(); }
  bool has_gap() const { return !gap.empty(); }
};

// ---- the predicate ----------------------------------------------------------------------

/// What a window shows: the ON intervals clipped to it, b_1, g_1, b_2, ..., g_(n-1), b_n, in
/// ticks. `bursts` holds b_1..b_n, `gaps` g_1..g_(n-1) (so gaps.size() + 1 == bursts.size(),
/// or both empty when nothing is seen). b_1 and b_n are lower bounds on their bursts (the
/// window may have cut them); the interior bursts and every gap are exact.
struct observed_durations {
  std::vector<rational> bursts;
  std::vector<rational> gaps;
  friend bool operator==(const observed_durations&, const observed_durations&) = default;
};

/// Reads an observation as a user types it, in microseconds: "b 12.1, g 30.8, b 61.6" (items
/// separated by commas, each 'b' or 'g', a blank and a positive duration: integer, p/q or
/// decimal; bursts and gaps alternate, starting and ending with a burst). Durations become
/// ticks of `tick_us`, exactly. Throws input_error naming param("observed") and the item.
/// REQUIRES: tick_us > 0.
observed_durations parse_observed(std::string_view text, const rational& tick_us);

/// The observation of code `c` through the window [tau, tau + window] (any rational tau,
/// window >= 0). ON intervals of zero length inside the window (an edge on a window end)
/// are not seen. Exact. Throws input_error for a negative window.
observed_durations observe_window(const code& c, const rational& tau, const rational& window);

/// Whether code `j` is consistent with the MEASURED durations `o` under `timing`
/// (timing_model.hpp): some cyclic position k of j's burst/gap sequence (burst k followed by
/// gap k) has b_1 <= B_k + m + t(B_k), |g_1 - (G_k - m)| <= t(G_k), |b_2 - (B_(k+1) + m)| <=
/// t(B_(k+1)), ..., b_n <= B_(k+n-1) + m + t(B_(k+n-1)) (indices modulo j's number of bursts;
/// the observation may span several periods). With the ideal model: B_k >= b_1, G_k = g_1,
/// ..., B_(k+n-1) >= b_n. An observation with no burst is consistent with nothing.
bool consistent(const code& j, const observed_durations& o, const timing_model& timing = {});

/// The result of decoding an observation against a family.
struct decoding {
  std::vector<std::size_t> consistent;    ///< indices into the family, increasing
  std::optional<std::size_t> identified;  ///< the code, when o shows a gap and only it fits
};

/// Decoding: the consistent codes of `family`, and the identified one when the observation
/// shows at least one gap (n >= 2) and exactly one code is consistent. This is the one
/// predicate robot-side code calls on measured durations (ticks, rational). Identification
/// (everything below) asks it of every measurement the model allows for a true observation:
/// a window identifies i when all of them decode to i (docs/design.md section 7).
decoding decode(const std::vector<code>& family, const observed_durations& o,
                const timing_model& timing = {});

/// Whether the window whose TRUE durations are `o` identifies family[i] under `timing`: it
/// shows a gap and every measurement the model allows decodes to i alone (docs/design.md section 7). With
/// the ideal model, decode(family, o).identified == i. REQUIRES: i < family.size().
bool identifies(const std::vector<code>& family, std::size_t i, const observed_durations& o,
                const timing_model& timing = {});

// ---- one window, exactly -----------------------------------------------------------------

/// Identification of code `family[i]` at one window width, exactly (shift enumeration with
/// the extra cuts where b_1 or b_n crosses end_limit of a burst length of the family).
struct identification_analysis {
  rational window;
  timing_model timing;
  rational p_identify;  ///< P_id(i, W | F): fraction of phases in [0, P_i) that identify i
  window_analysis all;  ///< the plain analysis, conditional on detection (sigma^2(W))
  /// The analysis conditional on identification: its p_detect is P_id, moments.mean_error is
  /// the bias and moments.var_error is sigma^2_id(W); support is the joint (er, ef) support
  /// given identification. Moments are meaningful only when p_identify > 0.
  window_analysis identified;
};

/// REQUIRES: i < family.size(), window >= 0 (input_error otherwise).
identification_analysis analyze_identification(const std::vector<code>& family, std::size_t i,
                                               const rational& window,
                                               const timing_model& timing = {});

// ---- across W, exactly ------------------------------------------------------------------

/// One piece [from, to) of the identification curve of a code. With L the identified length
/// of phases, S1 and S2 the integrals of e and e^2 over the identifying phases (ticks):
///   L(W) = length[0] + length[1] W,  S1(W) = sum_k first[k] W^k,  S2(W) = sum_k second[k] W^k,
/// exactly; P_id = L / P, bias = S1 / L, sigma^2_id = S2 / L - (S1 / L)^2 (where L > 0).
/// The plain sigma^2(W) is the curve of curve.hpp.
struct identification_piece {
  rational from, to;
  std::array<rational, 2> length;
  std::array<rational, 3> first;
  std::array<rational, 4> second;
};

/// Extremes and averages of the identification curve over its range.
struct identification_summary {
  /// Worst sigma^2_id over the windows of the range where P_id > 0. Exact (possibly a
  /// quadratic surd) when `exact`; otherwise the maximum lies at a root of a polynomial of
  /// degree > 2, found numerically: `approx`/`where_approx` hold it and value/where the
  /// nearest rationals. nullopt when no window of the range identifies.
  std::optional<curve_extreme> worst;
  /// Mean of sigma^2_id over the part of the range where P_id > 0: exact when P_id is
  /// constant on every piece of that part, else by 16-point Gauss-Legendre per piece
  /// (`exact` false, `approx` meaningful).
  std::optional<curve_mean> mean;
  rational min_p_identify;   ///< P_id at the range's start (P_id is nondecreasing in W)
  rational mean_p_identify;  ///< the average of P_id over the range, exact
};

struct identification_curve {
  rational from, to;
  timing_model timing;
  rational period;
  std::vector<identification_piece> pieces;  ///< adjacent identical pieces merged
  identification_summary summary;
};

/// The exact P_id(W) and sigma^2_id(W) of family[i] on [from, to]. The W-breakpoints are the
/// differences (mod P) between the fixed phase cuts (edges, thresholds of b_1) and the moving
/// ones (edges - W, thresholds of b_n - W); between two of them each piece is interpolated
/// exactly from analyze_identification at interior points and checked at one more.
/// REQUIRES: 0 <= from <= to, to - from at most max_curve_periods periods.
identification_curve compute_identification_curve(const std::vector<code>& family, std::size_t i,
                                                  const rational& from, const rational& to,
                                                  const timing_model& timing = {});

/// P_id, bias and sigma^2_id at W from the curve's pieces, exactly. REQUIRES: W in the range.
struct identification_value {
  rational p_identify;
  std::optional<rational> bias, variance;  ///< nullopt when P_id = 0
};
identification_value identification_value_at(const identification_curve& curve,
                                             const rational& window);

// ---- identification windows -----------------------------------------------------------

/// W_id(i | {i}): the least W from which every window of `c` shows a gap,
/// max over bursts k of (G_(k-1) + B_k + G_k). nullopt for a code without a gap.
std::optional<ticks> self_identification_window(const code& c);

/// W_id(i | {i, j}) for the ideal receiver, exactly, in ticks: the least W from which
/// (almost) every phase of i's window identifies i against j. nullopt when no width does (j
/// repeats a stretch of i's burst/gap sequence forever, e.g. j is a rotation of i, or i has
/// no gap). Fast: integer arithmetic, O(m_i m_j) for m bursts, no allocation beyond a few
/// small vectors; meant for all pairs of thousands of candidates (a compatibility graph: edge
/// {i, j} when both W_id(i | {i, j}) and W_id(j | {i, j}) are <= W_lo).
std::optional<ticks> pairwise_identification_window(const code& i, const code& j);

/// The same under a timing model, exactly (a rational: the model's thresholds need not be
/// whole ticks). 64-bit integers in units of 1/scale ticks where they hold it, else rationals.
std::optional<rational> pairwise_identification_window(const code& i, const code& j,
                                                       const timing_model& timing);

/// Whether W_id(i | {i, j}) <= limit for the ideal receiver: the same terms, each alignment
/// followed only while it can still fit in `limit`, and the first term over it decides. No
/// table, no allocation: O(m_i m_j t), t the bursts of i a window of width `limit` spans (at
/// most m_i m_j: a longer match is infinite).
bool identified_within(const burst_profile& i, const burst_profile& j, ticks limit);

/// The same under a timing model prepared as integers: `scaled_limit` is the limit in units
/// of 1/timing.scale() ticks (floor(W_lo * scale) asks W_id <= W_lo). Integers where they
/// hold the codes' positions, else rationals. REQUIRES: timing.fits() (std::logic_error).
bool identified_within(const burst_profile& i, const burst_profile& j, ticks scaled_limit,
                       const scaled_timing& timing);

/// W_id(i | F) = max over j != i of W_id(i | {i, j}) (and W_id(i | {i}) when F = {i}).
/// Exact; nullopt when some pair never identifies. REQUIRES: i < family.size().
std::optional<rational> identification_window(const std::vector<code>& family, std::size_t i,
                                              const timing_model& timing = {});

/// The family's W_id: the max over its codes. nullopt when some code is never identified.
std::optional<rational> family_identification_window(const std::vector<code>& family,
                                                     const timing_model& timing = {});

// ---- the timing margin ------------------------------------------------------------------

/// How much timing error a family survives (docs/design.md section 7): the supremum of the
/// absolute tolerance, with the model's relative tolerance and mark excess, at which every
/// code is identified from W_lo. Identification holds for every tolerance below it and fails
/// for every tolerance above; `attained` says whether it holds at the margin itself.
struct timing_margin {
  std::optional<rational> tolerance;  ///< ticks; nullopt: no tolerance breaks it (unbounded)
  bool attained = true;
  /// The ordered pair (i identified against j) that sets it; j == i for a code alone.
  std::size_t code = 0, against = 0;
};

/// Orders margins from the least: a smaller tolerance, or the same one not attained (an
/// unbounded margin is above every bounded one). Identification at tolerance d holds exactly
/// for the margins not below {d, attained}. The pair fields are ignored.
bool margin_below(const timing_margin& a, const timing_margin& b);

/// The margin of identifying `family[i]` against `family[j]` from `from` (j == i: the code
/// alone, whose windows show a gap or not whatever the timing), exactly. The model's own
/// tolerance is ignored (it is what the margin measures). nullopt when the pair is not
/// identified from `from` even at tolerance 0.
std::optional<timing_margin> pairwise_margin(const code& i, const code& j, const rational& from,
                                             const timing_model& timing = {});
/// The same from the codes' burst profiles (built once by a caller testing many pairs).
std::optional<timing_margin> pairwise_margin(const burst_profile& i, const burst_profile& j,
                                             const rational& from, const timing_model& timing = {});

/// The family's margin: the least over its ordered pairs (and its codes alone). nullopt when
/// some code is not identified from `from` even at tolerance 0.
std::optional<timing_margin> family_margin(const std::vector<code>& family, const rational& from,
                                           const timing_model& timing = {});

/// family_margin's fold, from its ordered pairs' margins given by `pair(i, j)` (i != j, the
/// pairwise_margin of family[i] against family[j], computed or looked up by the caller): the
/// least of them, the pair that sets it in `code` and `against`; nullopt when a code alone or
/// a pair is not identified from `from`. The pairs are asked in family_margin's order, and
/// not past the first that is not identified.
std::optional<timing_margin> least_margin(
    const std::vector<code>& family, const rational& from,
    const std::function<std::optional<timing_margin>(std::size_t, std::size_t)>& pair);

}  // namespace beams
