// A field on disk: a versioned JSON file of the field's shape, beacons, window law, turret
// speed, timing model and noise, naming (or embedding) the family file of its codes.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "beams/family_file.hpp"
#include "beams/field.hpp"
#include "beams/json.hpp"
#include "beams/rational.hpp"

namespace beams {

/// The `format` member of every field file, and the version this library writes.
inline constexpr const char* field_file_format = "beams-field";
inline constexpr int field_file_version = 1;

/// The timing model of the receiver as the file states it (docs/field.md), in microseconds:
/// the library's full model (timing_model.hpp, docs/design.md section 7), converted to exact
/// ticks in field_model::timing.
struct field_timing_model {
  rational tolerance_us = 0, tolerance_rel = 0, mark_excess_us = 0;
};

/// A field file, read.
struct field_file {
  int version = field_file_version;
  field_model model;        ///< ready to evaluate (codes built, units, tolerance in ticks)
  family_file family;       ///< the family file of the codes
  std::string family_path;  ///< as written in the file; empty when embedded
  std::vector<int> beacon_ids;  ///< the family ID each beacon sends, as the file says
  field_timing_model timing_model;
  double grid_mm = 50;          ///< the file's grid step (default 50 mm)
  std::string description;
};

/// Loads a family file by path (the CLI's reader); the path is already resolved.
using family_loader = std::function<family_file(const std::string& path)>;

/// Reads a field file. `source` names it in messages; `directory` is where it lies (a family
/// named by a relative path is looked up there). Members:
///   format "beams-field", version, description (optional),
///   field: {width_mm, height_mm} or {polygon_mm: [[x, y], ...]},
///   family: "path/to/family.json" or an embedded family file object,
///   beacons: [{name, x_mm, y_mm, id}] (id: the family beacon whose code it sends),
///   window: {table: [[distance_mm, window_deg], ...]} or {w_ref_deg, d_ref_mm, d_max_mm},
///   turret: {rps: "10"} or {period_us: "99840"} (exact, strings or integers),
///   timing_model: {tolerance_us, tolerance_rel, mark_excess_us} (optional, default 0),
///   sigma_extra_deg (optional, default 0), min_p_identify (optional "p/q", default 1),
///   window_resolution_ticks (optional "p/q", default 1/1000), grid_mm (optional, default 50).
/// Throws input_error naming `source` and the member on any problem.
field_file parse_field(const json& document, std::string_view source, std::string_view directory,
                       const family_loader& load);
/// The same from JSON text (a syntax error is an input_error naming `source`).
field_file parse_field_text(std::string_view text, std::string_view source,
                            std::string_view directory, const family_loader& load);

/// The same field with another family: `family` embedded (family_path empty), beacon b sending
/// its code codes[b] (an index into family.beacons; beacon_ids follow), the symbol timing and
/// the timing model in ticks from the family's timing, the turret unchanged. Throws
/// input_error when codes does not give one distinct code per beacon (validate).
field_file with_family(field_file file, family_file family, const std::vector<std::size_t>& codes);

}  // namespace beams
