// A field on disk: reading the versioned JSON field file (the family file parser reads its codes).
#include "beams/field_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <set>

#include "beams/error.hpp"
#include "json_reader.hpp"

namespace beams {

namespace {

struct reader : detail::json_reader {
  explicit reader(std::string_view source) : json_reader("field file", source) {}
};

}  // namespace

field_file parse_field(const json& doc, std::string_view source, std::string_view directory,
                       const family_loader& load) {
  const reader r(source);
  field_file f;
  field_model& m = f.model;
  if (!doc.is_object()) r.fail("document", "expected a JSON object");
  const std::string format = r.string(r.member(doc, "format", "file"), "format");
  if (format != field_file_format)
    r.fail("format", fmt::format("'{}' is not '{}'", format, field_file_format));
  f.version = static_cast<int>(r.integer(r.member(doc, "version", "file"), "version"));
  if (f.version < 1 || f.version > field_file_version)
    r.fail("version", fmt::format("{} is not supported (this tool reads 1..{})", f.version,
                                  field_file_version));
  if (const json* d = r.optional_member(doc, "description", "file"))
    f.description = r.string(*d, "description");

  // The shape.
  const json& shape = r.member(doc, "field", "file");
  if (const json* poly = r.optional_member(shape, "polygon_mm", "field")) {
    if (!poly->is_array()) r.fail("field.polygon_mm", "expected an array of [x, y]");
    std::vector<field_point> corners;
    for (std::size_t k = 0; k < poly->size(); ++k) {
      const std::string where = fmt::format("field.polygon_mm[{}]", k);
      const json& c = poly->at(k);
      if (!c.is_array() || c.size() != 2) r.fail(where, "expected [x, y]");
      corners.push_back({r.real(c.at(0), where), r.real(c.at(1), where)});
    }
    m.shape = r.checked("field.polygon_mm", [&] { return field_shape::polygon(corners); });
  } else {
    const double w = r.real(r.member(shape, "width_mm", "field"), "field.width_mm");
    const double h = r.real(r.member(shape, "height_mm", "field"), "field.height_mm");
    m.shape = r.checked("field", [&] { return field_shape::rectangle(w, h); });
  }

  // The family: a path relative to the field file, or embedded.
  const json& family = r.member(doc, "family", "file");
  if (family.is_string()) {
    f.family_path = family.as_string();
    if (f.family_path.empty()) r.fail("family", "empty path");
    std::filesystem::path p(f.family_path);
    if (p.is_relative() && !directory.empty()) p = std::filesystem::path(directory) / p;
    f.family = load(p.string());
  } else if (family.is_object()) {
    f.family = parse_family(family, fmt::format("{} (family)", source));
  } else {
    r.fail("family", "expected a family file path or an embedded family file object");
  }
  m.family = f.family.codes();
  for (const family_beacon& b : f.family.beacons) m.family_ids.push_back(b.id);

  // The turret speed.
  const json& turret = r.member(doc, "turret", "file");
  std::optional<turret_speed> speed;
  if (const json* v = r.optional_member(turret, "rps", "turret")) {
    const rational rps = r.exact_rational(*v, "turret.rps");
    speed = r.checked("turret.rps", [&] { return turret_from_rps(rps); });
  } else if (const json* p = r.optional_member(turret, "period_us", "turret")) {
    const rational us = r.exact_rational(*p, "turret.period_us");
    speed = r.checked("turret.period_us", [&] { return turret_from_period_us(us); });
  } else {
    r.fail("turret", "expected rps or period_us");
  }
  m.units = unit_system(f.family.timing, speed);

  // The timing model.
  if (const json* t = r.optional_member(doc, "timing_model", "file")) {
    if (const json* v = r.optional_member(*t, "tolerance_us", "timing_model"))
      f.timing_model.tolerance_us = r.exact_rational(*v, "timing_model.tolerance_us");
    if (const json* v = r.optional_member(*t, "tolerance_rel", "timing_model"))
      f.timing_model.tolerance_rel = r.exact_rational(*v, "timing_model.tolerance_rel");
    if (const json* v = r.optional_member(*t, "mark_excess_us", "timing_model"))
      f.timing_model.mark_excess_us = r.exact_rational(*v, "timing_model.mark_excess_us");
  }
  try {
    m.timing = make_timing_model(f.timing_model.tolerance_us, f.timing_model.tolerance_rel,
                                 f.timing_model.mark_excess_us, m.units.tick_us());
  } catch (const input_error& e) {
    r.fail("timing_model", e.what());
  }

  // The window law.
  const json& window = r.member(doc, "window", "file");
  if (const json* table = r.optional_member(window, "table", "window")) {
    if (!table->is_array()) r.fail("window.table", "expected an array of [distance_mm, window_deg]");
    std::vector<window_law::calibration_point> rows;
    for (std::size_t k = 0; k < table->size(); ++k) {
      const std::string where = fmt::format("window.table[{}]", k);
      const json& row = table->at(k);
      if (!row.is_array() || row.size() != 2) r.fail(where, "expected [distance_mm, window_deg]");
      rows.push_back({r.real(row.at(0), where), r.real(row.at(1), where)});
    }
    m.law = r.checked("window.table", [&] { return window_law::table(rows); });
  } else {
    const double w = r.real(r.member(window, "w_ref_deg", "window"), "window.w_ref_deg");
    const double d = r.real(r.member(window, "d_ref_mm", "window"), "window.d_ref_mm");
    const double x = r.real(r.member(window, "d_max_mm", "window"), "window.d_max_mm");
    m.law = r.checked("window", [&] { return window_law::gaussian(w, d, x); });
  }

  // The beacons.
  const json& beacons = r.member(doc, "beacons", "file");
  if (!beacons.is_array() || beacons.size() == 0) r.fail("beacons", "expected a non-empty array");
  if (beacons.size() > 64) r.fail("beacons", fmt::format("{} beacons, at most 64", beacons.size()));
  std::set<std::string> names;
  for (std::size_t k = 0; k < beacons.size(); ++k) {
    const std::string where = fmt::format("beacons[{}]", k);
    const json& item = beacons.at(k);
    field_beacon b;
    b.name = r.optional_member(item, "name", where) ? r.string(item.at("name"), where + ".name")
                                            : fmt::format("B{}", k + 1);
    if (!names.insert(b.name).second) r.fail(where + ".name", fmt::format("'{}' appears twice", b.name));
    b.at.x = r.real(r.member(item, "x_mm", where), where + ".x_mm");
    b.at.y = r.real(r.member(item, "y_mm", where), where + ".y_mm");
    const long long id = r.integer(r.member(item, "id", where), where + ".id");
    const auto it = std::find(m.family_ids.begin(), m.family_ids.end(), id);
    if (it == m.family_ids.end())
      r.fail(where + ".id", fmt::format("{} is not a beacon ID of the family", id));
    b.code = static_cast<std::size_t>(it - m.family_ids.begin());
    f.beacon_ids.push_back(static_cast<int>(id));
    m.beacons.push_back(std::move(b));
  }

  if (const json* v = r.optional_member(doc, "sigma_extra_deg", "file"))
    m.sigma_extra_deg = r.real(*v, "sigma_extra_deg");
  if (const json* v = r.optional_member(doc, "min_p_identify", "file"))
    m.min_p_identify = r.exact_rational(*v, "min_p_identify");
  if (const json* v = r.optional_member(doc, "window_resolution_ticks", "file"))
    m.window_resolution_ticks = r.exact_rational(*v, "window_resolution_ticks");
  if (const json* v = r.optional_member(doc, "grid_mm", "file")) f.grid_mm = r.real(*v, "grid_mm");
  r.checked("grid_mm", [&] { return make_field_grid(m.shape, f.grid_mm).size(); });
  r.checked("file", [&] {
    validate(m);
    return 0;
  });
  return f;
}

field_file parse_field_text(std::string_view text, std::string_view source,
                            std::string_view directory, const family_loader& load) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const std::exception& e) {
    throw input_error(fmt::format("invalid field file '{}': not JSON: {}", source, e.what()));
  }
  return parse_field(doc, source, directory, load);
}

field_file with_family(field_file f, family_file family, const std::vector<std::size_t>& codes) {
  field_model& m = f.model;
  if (codes.size() != m.beacons.size())
    throw input_error(fmt::format("invalid {}: {} codes for {} beacons", param("beacons"),
                                  codes.size(), m.beacons.size()));
  f.family = std::move(family);
  f.family_path.clear();
  m.family = f.family.codes();
  m.family_ids.clear();
  for (const family_beacon& b : f.family.beacons) m.family_ids.push_back(b.id);
  m.units = unit_system(f.family.timing, m.units.turret());
  m.timing = make_timing_model(f.timing_model.tolerance_us, f.timing_model.tolerance_rel,
                               f.timing_model.mark_excess_us, m.units.tick_us());
  f.beacon_ids.clear();
  for (std::size_t b = 0; b < codes.size(); ++b) {
    if (codes[b] >= m.family.size())
      throw input_error(fmt::format("invalid {} '{}': code {} is not in the family of {}",
                                    param("beacons"), m.beacons[b].name, codes[b], m.family.size()));
    m.beacons[b].code = codes[b];
    f.beacon_ids.push_back(m.family_ids[codes[b]]);
  }
  validate(m);
  return f;
}

}  // namespace beams
