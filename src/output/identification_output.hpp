// Identification (identify) and decoding (decode) as text, JSON and CSV: W_id per code and for
// the family, the pairwise W_id matrix, P_id(W) and sigma^2_id(W) beside sigma^2(W).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "beams/code.hpp"
#include "beams/curve.hpp"
#include "beams/identification.hpp"
#include "beams/json.hpp"
#include "beams/rational.hpp"
#include "beams/timing_model.hpp"
#include "output/text.hpp"

namespace beams::output {

/// The family of identify and decode as given on the command line, and its time units.
struct identification_family {
  std::vector<code> codes;
  std::vector<std::string> specs;  ///< the --family words as given, one per code
  std::vector<int> ids;            ///< the beacons' IDs, one per code (a family file's)
  rational tick_us;                ///< microseconds per tick
  timing_model timing;             ///< the receiver's timing model, ticks
  ticks bit_ticks = 1;             ///< duration of a 1 symbol: the unit of "bits"
  std::optional<rational> degrees_per_tick;
};

/// What identify found for one code of the family: its W_id, its row of the pairwise matrix,
/// and either the analysis at one window or the curves over a range of windows.
struct code_identification {
  std::optional<rational> w_id;  ///< W_id(i | F), ticks; none when some phase never identifies
  /// W_id(i | {i, j}) for each j; the diagonal is W_id(i | {i}).
  std::vector<std::optional<rational>> pairwise;
  std::optional<identification_analysis> at_window;  ///< identify --window
  rational from, to;                                 ///< otherwise: the range of W, ticks
  std::optional<identification_curve> curve;         ///< P_id(W), sigma^2_id(W) on the range
  std::optional<variance_curve> plain;               ///< sigma^2(W) on the same range
};

/// Everything identify shows; `window` is set when the codes were analysed at one window.
struct identification_report {
  identification_family family;
  std::optional<rational> family_w_id;
  std::optional<rational> window;
  std::vector<code_identification> codes;  ///< one per code of the family, in order
  /// The family's timing margin from `margin_from` (the window, or the range's start when it
  /// is above 0); nullopt when not identified there even at tolerance 0, or no width to ask.
  std::optional<rational> margin_from;
  std::optional<timing_margin> margin;
};

/// JSON: `tick_us`, `timing` (units_output's timing_model_json), `family_w_id_ticks` and `codes`, each with `code`,
/// `label`, `period`, `w_id` (ticks, us, bits, degrees) and `pairwise_w_id_ticks`, then the
/// window's P_detect, P_id, bias and variances, or the range's pieces and summary. Exact
/// values are "p/q" strings; null for what does not exist.
json identification_json(const identification_report& report);
/// Text: the family's W_id, one block per code, then the pairwise matrix.
/// Text; the pairwise W_id matrix is a text_table (exact under style.exact).
std::string identification_text(const identification_report& report, const text_style& style = {});
/// CSV: at one window `code,window,p_identify,bias,variance_identified,variance`; over a range
/// one row per curve piece, `code,from,to,l0,l1,s1_0,s1_1,s1_2,s2_0,s2_1,s2_2,s2_3`.
std::string identification_csv(const identification_report& report);

/// decode's verdict: the one code identified, several (or, without a gap seen, any) codes fit,
/// or none of the family fits.
enum class decoding_verdict { identified, ambiguous, none };
decoding_verdict verdict_of(const decoding& result);
/// "identified", "ambiguous", "none".
const char* verdict_name(decoding_verdict verdict);

/// decode's result as JSON: the observation in ticks, the timing model, `verdict`, the consistent
/// codes (as given) and their IDs (`consistent_ids`), the identified code and its ID
/// (`identified`, `identified_id`; null when none).
json decoding_json(const identification_family& family, const observed_durations& observed,
                   const decoding& result);
/// The same as text: the consistent beacons (ID and code), then the identified one or why
/// there is none.
std::string decoding_text(const identification_family& family, const observed_durations& observed,
                          const decoding& result);

}  // namespace beams::output
