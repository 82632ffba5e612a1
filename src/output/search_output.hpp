// Search and verify results as text, JSON, CSV, Markdown and a C header, with their parameters.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "beams/json.hpp"
#include "beams/search/search.hpp"
#include "beams/search/verify.hpp"
#include "output/text.hpp"

namespace beams::output {

/// The settings that produced a result, as (name, value) text pairs, and as the equivalent
/// command line (every file records them so it can be regenerated).
std::vector<std::pair<std::string, std::string>> search_parameters(
    const search::search_result& result);
std::string search_command_line(const search::search_result& result);

/// Receiver limits as JSON, the one shape every output uses: durations as decimal strings,
/// ranges "A:B", `max_zero_run` a number or null, the ON/OFF run bounds in bits (null: none).
json limits_json(const search::receiver_limits& limits, const search::run_limits& runs);

/// Search results. Exact values are "p/q" (or "a + b*sqrt(m)") strings in ticks^2, with
/// floats beside them for reading. JSON: `parameters`, `candidates` (per length),
/// `ranked` and `pareto` (families with `length`, `codes`, `masks`, `worst`, `mean`, `ties`,
/// per-code scores and bounds), `partial`. CSV: `# name: value` parameter lines, then one
/// row per family (table = ranked | pareto). The C header defines one struct per family
/// (codes as bit strings and MSB-first masks, durations, exact and float scores, bounds).
/// Text: decimals lead; `style.exact` adds the exact values (text_style).
std::string search_text(const search::search_result& result, const text_style& style = {});
json search_json(const search::search_result& result);
std::string search_csv(const search::search_result& result);
std::string search_markdown(const search::search_result& result);
std::string search_c_header(const search::search_result& result);

/// Verdicts. JSON per constraint set: `name`, the report family's `worst` and `mean`,
/// `optimal_worst`, `optimal_mean`, `optimal`, `unique`, `on_front`, `best`, `better`...;
/// `parameters` holds limits_json() with the tick durations and the command.
/// Text: decimals lead; `style.exact` adds the exact values (text_style).
std::string verify_text(const search::verify_result& result, const text_style& style = {});
json verify_json(const search::verify_result& result);
std::string verify_markdown(const search::verify_result& result);
/// One line: "NC = 5: report-length: rank 1, unique; ..." (each set's verdict in a few words).
std::string verify_summary(const search::verify_result& result);

}  // namespace beams::output
