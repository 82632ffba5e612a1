// check's result (a family file against the receiver limits and the exhaustive optimum) as
// text and JSON.
#pragma once

#include <string>
#include <vector>

#include "beams/family_file.hpp"
#include "beams/json.hpp"
#include "beams/search/check.hpp"
#include "beams/units.hpp"
#include "output/text.hpp"

namespace beams::output {

/// A checked family: the file as read, what was asked and what check_family found.
struct check_report {
  std::string path;  ///< the family file, as given
  family_file file;
  unit_system units;
  search::check_request request;
  search::family_check result;
  /// The scores recorded in the file that differ from the computed ones
  /// (file_score_disagreements); empty when they agree or were not compared.
  std::vector<std::string> disagreements;
  /// The design constraints of the file that options replaced, in words.
  std::vector<std::string> overridden;
};

/// One line per score of the file (each beacon's worst and mean, the family's) that is not the
/// one computed in `result`: "id 2: the file's worst 1/2 is not 23716/15". Scores the file
/// does not give are not compared.
std::vector<std::string> file_score_disagreements(const family_file& file,
                                                  const search::family_check& result);

/// The same for the identification numbers the file states (each beacon's W_id, the family's,
/// and the margin), against `result` computed under the file's design.
std::vector<std::string> file_identification_disagreements(const family_file& file,
                                                           const search::family_check& result);

/// Whether the family is within the receiver limits, distinct under rotation, identified
/// from its identify_from (when required), and its file records the numbers computed (no
/// disagreement).
bool check_passes(const check_report& report);

/// JSON: `family`, `units`, `window`, `beacons` (limits, violations, scores), the family's
/// rotations, distance and scores, `file_scores_agree` with the disagreements, `rank` (against
/// the exhaustive search, with the optimum) and `passes`. Exact values are "p/q" strings.
json check_json(const check_report& report);
/// Text: one labelled line per result, the beacons as a table, and a closing verdict line.
/// Decimals lead; `style.exact` adds the exact values (text_style).
std::string check_text(const check_report& report, const text_style& style = {});

}  // namespace beams::output
