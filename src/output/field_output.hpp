// The field (field, plot field, assign) as text, JSON and CSV: the summary, the exact values at
// the worst point, the grid, the Monte Carlo check and the assignment of codes to beacons.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "beams/field.hpp"
#include "beams/field_file.hpp"
#include "beams/json.hpp"

namespace beams::output {

/// One beacon at the worst point, exactly: its rational window and the engine's P_id and
/// sigma_id^2 there.
struct field_exact_beacon {
  rational window_ticks;
  field_identification::value value;
};

/// Everything `field` shows.
struct field_report {
  std::string source;  ///< the field file as given
  const field_file* file = nullptr;
  const field_evaluation* evaluation = nullptr;
  std::vector<field_exact_beacon> worst_exact;  ///< per beacon, at the worst point (when a fix)
  const field_monte_carlo* monte_carlo = nullptr;
};

/// Text: the setup, the summary (coverage, fractions, position and heading sigma, the codes'
/// share of the error budget), the worst point beacon by beacon (exact), Monte Carlo beside
/// Sigma when run. States that geometry is floating point.
std::string field_text(const field_report& report);
/// JSON: `format` "beams-field-map", `floats` (what is floating point), `field`, `beacons`,
/// `summary`, `worst_point` (exact values as "p/q"), `grid` (x0, y0, step, columns, rows and
/// row arrays of position sigma, heading sigma, usable and identified counts, collision), and
/// `monte_carlo` when run.
json field_json(const field_report& report);
/// CSV, one row per grid point inside the field: x_mm,y_mm,fix,identified,usable,collision,
/// position_sigma_mm,heading_sigma_deg,code_sigma_mm,extra_sigma_mm, then per beacon
/// window_deg_<name>,p_id_<name>; and the Monte Carlo columns when run.
std::string field_csv(const field_report& report);

/// Everything `assign` shows.
struct assign_report {
  std::string source;
  const field_file* file = nullptr;
  const field_assignment* assignment = nullptr;
  /// What the assignment's file_codes are, for the comparison line: the file's own
  /// assignment, or (search --field) the found family's codes in order.
  std::string baseline = "file";
};
std::string assign_text(const assign_report& report);
json assign_json(const assign_report& report);

/// What search --field shows beside the search: the window range derived from the field, then
/// the assignment of the found family's codes to the beacons and the map under it (both null
/// when the search found no family or was stopped).
struct field_design_report {
  std::string source;
  field_window_span span;
  std::size_t beacons = 0;
  const assign_report* assignment = nullptr;
  const field_report* map = nullptr;
  bool search_partial = false;
};
/// Text: the derived range (deg and exact ticks) and what the search required, then
/// assign_text and field_text.
std::string field_design_text(const field_design_report& report);
/// JSON: `format` "beams-field-design", `window_range` (deg, exact ticks, identify_from),
/// `search` (given: the search's own JSON), `assignment` and `field` (or null).
json field_design_json(const field_design_report& report, json search);

}  // namespace beams::output
