// Sampled tables of sigma^2(W) as CSV and as a C header; per-code summaries as CSV.
#pragma once

#include <string>
#include <vector>

#include "beams/table.hpp"

namespace beams::output {

/// The table as CSV, one row per (code, window), after '#' comment lines that state the
/// model, the units, each code (bits, t1/t0, period, longest gap, bound) and that sigma is a
/// rounded float (sqrt is irrational in general) while sigma^2 is exact.
std::string table_csv(const variance_table& table);

/// The table as a C/C++ header for a filter to include: static const arrays of W and, per
/// code, sigma^2 and sigma as doubles (in degrees when units give them, else ticks), with the
/// codes, t1/t0, grid, units and bounds in comments. `prefix` starts every identifier and
/// the include guard. REQUIRES: prefix is a C identifier (input_error naming `prefix`).
std::string table_header(const variance_table& table, const std::string& prefix = "beams");

/// The summaries as CSV, one row per code, exact values with floats beside them.
std::string summary_csv(const std::vector<code_summary>& summaries);

}  // namespace beams::output
