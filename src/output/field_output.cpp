// The field as text, JSON and CSV (output/field_output.hpp).
#include "output/field_output.hpp"

#include <fmt/format.h>

#include "beams/family_file.hpp"

#include <cmath>

#include "output/text.hpp"
#include "output/units_output.hpp"

namespace beams::output {

namespace {

constexpr const char* floats_note =
    "geometry is floating point (distances, bearings, W(d), the pose covariance: doubles); "
    "P_id and sigma_id^2 are exact at W_b rounded to the window resolution, then rounded once "
    "to double";

std::string pct(double fraction) { return fmt::format("{:.2f}%", 100 * fraction); }

std::string mm(double v) { return rounded(v, 4); }

std::string point_text(field_point p) { return fmt::format("({}, {}) mm", mm(p.x), mm(p.y)); }

json stat_json(const std::optional<field_statistic>& s) {
  if (!s) return json();
  return json::make_object()
      .set("worst", s->worst)
      .set("median", s->median)
      .set("p95", s->p95)
      .set("worst_at_mm", json::make_array().push(s->worst_at.x).push(s->worst_at.y));
}

std::string stat_text(const std::optional<field_statistic>& s, std::string_view unit) {
  if (!s) return "none (no fix anywhere)";
  return fmt::format("worst {} {} at {}, median {}, 95th percentile {}", rounded(s->worst, 4), unit,
                     point_text(s->worst_at), rounded(s->median, 4), rounded(s->p95, 4));
}

std::string beacon_code(const field_file& f, std::size_t b) {
  const std::size_t c = f.model.beacons[b].code;
  return fmt::format("id {} ({})", f.model.family_ids[c], f.family.beacons[c].bits);
}

}  // namespace

std::string field_text(const field_report& r) {
  const field_file& f = *r.file;
  const field_model& m = f.model;
  const field_evaluation& e = *r.evaluation;
  const field_summary& s = e.summary;
  std::string out;
  out += fmt::format("field '{}'{}\n", r.source, f.description.empty() ? "" : ": " + f.description);
  out += fmt::format("  shape: {} ({} x {} mm bounding box), grid {} mm: {} points inside\n",
                     m.shape.is_rectangle() ? "rectangle" : fmt::format("polygon of {} corners", m.shape.corners().size()),
                     mm(m.shape.max_x() - m.shape.min_x()), mm(m.shape.max_y() - m.shape.min_y()),
                     mm(e.grid.step_mm), s.points);
  out += fmt::format("  turret {} rev/s, window law {}, sigma_extra {} deg, identified when P_id >= {}\n",
                     exact_text(m.units.turret()->revolutions_per_second()),
                     m.law.is_table() ? fmt::format("calibration table of {} rows", m.law.rows().size())
                                      : fmt::format("Gaussian gain (W_ref {} deg at {} mm, gone at {} mm)",
                                                    rounded(m.law.w_ref_deg(), 6), mm(m.law.d_ref_mm()),
                                                    mm(m.law.d_max_mm())),
                     rounded(m.sigma_extra_deg, 6), exact_text(m.min_p_identify));
  out += fmt::format("  timing {}; windows rounded to {} tick\n",
                     timing_model_text(m.timing, m.units.tick_us()), exact(m.window_resolution_ticks));
  for (std::size_t b = 0; b < m.beacons.size(); ++b)
    out += fmt::format("  beacon {}: {} at {}\n", m.beacons[b].name, beacon_code(f, b),
                       point_text(m.beacons[b].at));
  out += fmt::format("  windows on the field: {} .. {} deg ({} .. {} ticks)\n",
                     rounded(s.window_min_deg, 5), rounded(s.window_max_deg, 5),
                     exact_text(s.window_min_ticks), exact_text(s.window_max_ticks));
  if (e.partial)
    out += fmt::format("partial: stopped before every row was evaluated; the summary covers the {} "
                       "points evaluated\n",
                       s.points);
  out += "summary\n";
  out += fmt::format("  fix coverage: {} of the field ({} of {} points)\n", pct(s.fix_fraction), s.fix,
                     s.points);
  out += fmt::format("  fewer than 3 identified: {}\n", pct(s.fewer_than_three_fraction));
  out += fmt::format("  a collision: {}\n", pct(s.collision_fraction));
  out += fmt::format("  position sigma: {}\n", stat_text(s.position_sigma_mm, "mm"));
  out += fmt::format("  heading sigma: {}\n", stat_text(s.heading_sigma_deg, "deg"));
  out += fmt::format("  from the codes alone: {}\n", stat_text(s.code_sigma_mm, "mm"));
  out += fmt::format("  from sigma_extra alone: {}\n", stat_text(s.extra_sigma_mm, "mm"));
  if (s.position_sigma_mm)
    out += fmt::format("  the codes' share of the position variance: median {}, at the worst point {}\n",
                       pct(s.code_share_median), pct(s.code_share_at_worst));
  if (!r.worst_exact.empty()) {
    out += "worst point, beacon by beacon (exact at the rounded window)\n";
    const std::size_t k = [&] {
      const field_point w = s.position_sigma_mm->worst_at;
      const std::size_t i = static_cast<std::size_t>(std::llround((w.x - e.grid.x0) / e.grid.step_mm));
      const std::size_t j = static_cast<std::size_t>(std::llround((w.y - e.grid.y0) / e.grid.step_mm));
      return j * e.grid.columns + i;
    }();
    for (std::size_t b = 0; b < m.beacons.size(); ++b) {
      const beacon_view& v = e.points[k].beacons[b];
      const field_exact_beacon& x = r.worst_exact[b];
      out += fmt::format("  {}: d {} mm, bearing {} deg, W {} deg = {} ticks, P_id {}, sigma_id^2 {}{}\n",
                         m.beacons[b].name, mm(v.distance_mm), rounded(v.bearing_deg, 6),
                         rounded(v.window_deg, 6), exact_text(x.window_ticks),
                         exact_text(x.value.p_identify),
                         x.value.variance ? exact_text(*x.value.variance) + " ticks^2" : "none",
                         v.collides ? " (collides)" : v.usable() ? "" : " (not used)");
    }
  }
  if (r.monte_carlo) {
    const field_monte_carlo& mc = *r.monte_carlo;
    out += fmt::format("Monte Carlo ({} draws per point, seed {}): {} fix points compared{}\n",
                       mc.draws, mc.seed, mc.compared,
                       mc.partial ? " (partial: stopped before every fix point was drawn)" : "");
    if (mc.compared > 0)
      out += fmt::format(
          "  sample position sigma / Sigma's: median {}, range {} .. {}; sample variance within "
          "Sigma's 95% interval at {} of the points\n",
          rounded(mc.ratio_median, 4), rounded(mc.ratio_min, 4), rounded(mc.ratio_max, 4),
          pct(mc.within_interval));
  }
  out += fmt::format("note: {}\n", floats_note);
  return out;
}

json field_json(const field_report& r) {
  const field_file& f = *r.file;
  const field_model& m = f.model;
  const field_evaluation& e = *r.evaluation;
  const field_summary& s = e.summary;
  json out = json::make_object();
  out.set("format", "beams-field-map").set("version", 1).set("source", r.source);
  out.set("partial", e.partial);
  out.set("floats", floats_note);
  json corners = json::make_array();
  for (const field_point& p : m.shape.corners())
    corners.push(json::make_array().push(p.x).push(p.y));
  out.set("field", json::make_object()
                       .set("rectangle", m.shape.is_rectangle())
                       .set("corners_mm", corners)
                       .set("area_mm2", m.shape.area()));
  out.set("turret_rps", exact_json(m.units.turret()->revolutions_per_second()));
  out.set("sigma_extra_deg", m.sigma_extra_deg);
  out.set("min_p_identify", exact_json(m.min_p_identify));
  out.set("timing", timing_model_json(m.timing, m.units.tick_us()));
  out.set("window_resolution_ticks", exact_json(m.window_resolution_ticks));
  json beacons = json::make_array();
  for (std::size_t b = 0; b < m.beacons.size(); ++b) {
    const std::size_t c = m.beacons[b].code;
    beacons.push(json::make_object()
                     .set("name", m.beacons[b].name)
                     .set("x_mm", m.beacons[b].at.x)
                     .set("y_mm", m.beacons[b].at.y)
                     .set("id", m.family_ids[c])
                     .set("bits", f.family.beacons[c].bits));
  }
  out.set("beacons", beacons);
  json sum = json::make_object();
  sum.set("points", s.points).set("fix", s.fix).set("fix_fraction", s.fix_fraction);
  sum.set("fewer_than_three_identified_fraction", s.fewer_than_three_fraction);
  sum.set("collision_fraction", s.collision_fraction);
  sum.set("position_sigma_mm", stat_json(s.position_sigma_mm));
  sum.set("heading_sigma_deg", stat_json(s.heading_sigma_deg));
  sum.set("code_sigma_mm", stat_json(s.code_sigma_mm));
  sum.set("extra_sigma_mm", stat_json(s.extra_sigma_mm));
  sum.set("code_share_median", s.code_share_median);
  sum.set("code_share_at_worst", s.code_share_at_worst);
  sum.set("window_min_deg", s.window_min_deg).set("window_max_deg", s.window_max_deg);
  sum.set("window_min_ticks", exact_json(s.window_min_ticks));
  sum.set("window_max_ticks", exact_json(s.window_max_ticks));
  out.set("summary", sum);
  json worst = json::make_array();
  for (std::size_t b = 0; b < r.worst_exact.size(); ++b) {
    const field_exact_beacon& x = r.worst_exact[b];
    worst.push(json::make_object()
                   .set("beacon", m.beacons[b].name)
                   .set("window_ticks", exact_json(x.window_ticks))
                   .set("p_identify", exact_json(x.value.p_identify))
                   .set("variance_ticks2", exact_or_null(x.value.variance))
                   .set("bias_ticks", exact_or_null(x.value.bias)));
  }
  out.set("worst_point", worst);
  json grid = json::make_object();
  grid.set("x0_mm", e.grid.x0).set("y0_mm", e.grid.y0).set("step_mm", e.grid.step_mm);
  grid.set("columns", e.grid.columns).set("rows", e.grid.rows);
  json pos = json::make_array(), head = json::make_array(), usable = json::make_array(),
       ident = json::make_array(), coll = json::make_array();
  for (std::size_t j = 0; j < e.grid.rows; ++j) {
    json a = json::make_array(), b = json::make_array(), c = json::make_array(),
         d = json::make_array(), g = json::make_array();
    for (std::size_t i = 0; i < e.grid.columns; ++i) {
      const field_point_result& p = e.points[j * e.grid.columns + i];
      a.push(p.fix ? json(p.position_sigma_mm) : json());
      b.push(p.fix ? json(p.heading_sigma_deg) : json());
      c.push(p.inside ? json(p.usable) : json());
      d.push(p.inside ? json(p.identified) : json());
      g.push(p.inside ? json(p.collision) : json());
    }
    pos.push(a), head.push(b), usable.push(c), ident.push(d), coll.push(g);
  }
  grid.set("position_sigma_mm", pos).set("heading_sigma_deg", head);
  grid.set("usable", usable).set("identified", ident).set("collision", coll);
  out.set("grid", grid);
  if (r.monte_carlo) {
    const field_monte_carlo& mc = *r.monte_carlo;
    out.set("monte_carlo", json::make_object()
                               .set("draws", mc.draws)
                               .set("seed", static_cast<unsigned long long>(mc.seed))
                               .set("compared", mc.compared)
                               .set("ratio_median", mc.ratio_median)
                               .set("ratio_min", mc.ratio_min)
                               .set("ratio_max", mc.ratio_max)
                               .set("within_interval", mc.within_interval)
                               .set("partial", mc.partial));
  } else {
    out.set("monte_carlo", nullptr);
  }
  return out;
}

std::string field_csv(const field_report& r) {
  const field_model& m = r.file->model;
  const field_evaluation& e = *r.evaluation;
  std::string out =
      "x_mm,y_mm,fix,identified,usable,collision,position_sigma_mm,heading_sigma_deg,code_sigma_mm,"
      "extra_sigma_mm";
  for (const field_beacon& b : m.beacons)
    out += fmt::format(",window_deg_{0},p_id_{0}", csv_field(b.name));
  if (r.monte_carlo) out += ",mc_kept,mc_position_sigma_mm,mc_heading_sigma_deg";
  out += "\n";
  auto num = [](bool have, double v) { return have ? float_text(v) : std::string(); };
  for (std::size_t k = 0; k < e.points.size(); ++k) {
    const field_point_result& p = e.points[k];
    if (!p.inside) continue;
    const field_point at = e.grid.at(k % e.grid.columns, k / e.grid.columns);
    out += fmt::format("{},{},{},{},{},{},{},{},{},{}", float_text(at.x), float_text(at.y),
                       p.fix ? 1 : 0, p.identified, p.usable, p.collision ? 1 : 0,
                       num(p.fix, p.position_sigma_mm), num(p.fix, p.heading_sigma_deg),
                       num(p.fix, p.code_sigma_mm), num(p.fix, p.extra_sigma_mm));
    for (const beacon_view& v : p.beacons)
      out += fmt::format(",{},{}", float_text(v.window_deg), float_text(v.p_identify));
    if (r.monte_carlo) {
      const monte_carlo_point& q = r.monte_carlo->points[k];
      const bool have = p.fix && q.kept >= 2;
      out += fmt::format(",{},{},{}", q.kept, num(have, q.position_sigma_mm),
                         num(have, q.heading_sigma_deg));
    }
    out += "\n";
  }
  return out;
}

std::string assign_text(const assign_report& r) {
  const field_file& f = *r.file;
  const field_model& m = f.model;
  const field_assignment& a = *r.assignment;
  auto codes_text = [&](const std::vector<std::size_t>& codes) {
    std::string t;
    for (std::size_t b = 0; b < codes.size(); ++b)
      t += fmt::format("{}{} <- id {} ({})", b ? ", " : "", m.beacons[b].name, m.family_ids[codes[b]],
                       f.family.beacons[codes[b]].bits);
    return t;
  };
  auto score = [&](std::size_t covered, double worst) {
    return fmt::format("coverage {} ({} of {} points), worst position sigma {}",
                       pct(a.points ? static_cast<double>(covered) / static_cast<double>(a.points) : 0),
                       covered, a.points, covered ? rounded(worst, 5) + " mm" : "none");
  };
  std::string out = fmt::format("assignment of the family's codes to the beacons of '{}'\n", r.source);
  if (a.partial)
    out += "partial: stopped early; the best assignment scored so far, not proven optimal\n";
  out += fmt::format("  best: {}\n        {}\n", codes_text(a.codes), score(a.covered, a.worst_sigma_mm));
  out += fmt::format("  {}: {}\n        {}\n", r.baseline, codes_text(a.file_codes),
                     score(a.file_covered, a.file_worst_sigma_mm));
  out += fmt::format("  gain: {} more points with a fix, worst sigma {}\n",
                     static_cast<long long>(a.covered) - static_cast<long long>(a.file_covered),
                     a.covered == a.file_covered && a.covered
                         ? fmt::format("{} mm lower ({} -> {})", rounded(a.file_worst_sigma_mm - a.worst_sigma_mm, 5),
                                       rounded(a.file_worst_sigma_mm, 5), rounded(a.worst_sigma_mm, 5))
                         : std::string("not compared (coverage differs)"));
  if (!a.partial)
    out += fmt::format(
        "proof: depth-first branch and bound over all {} assignments of distinct codes; {} nodes, "
        "{} complete assignments scored, {} subtrees pruned. A subtree is pruned only when its "
        "coverage upper bound (each unassigned beacon identified wherever some unused code is, "
        "with the least variance among them: a larger usable set and a Loewner-larger information "
        "matrix, so a smaller covariance) is below the best coverage, or equal to it while its "
        "lower bound on the worst sigma (that optimistic sigma over the points every completion "
        "covers) is not below the best: no completion there beats the incumbent, so the result is "
        "optimal over the grid.\n",
        a.assignments, a.nodes, a.leaves, a.pruned);
  out += fmt::format("note: {}\n", floats_note);
  return out;
}

json assign_json(const assign_report& r) {
  const field_model& m = r.file->model;
  const field_assignment& a = *r.assignment;
  auto codes_json = [&](const std::vector<std::size_t>& codes) {
    json arr = json::make_array();
    for (std::size_t b = 0; b < codes.size(); ++b)
      arr.push(json::make_object()
                   .set("beacon", m.beacons[b].name)
                   .set("id", m.family_ids[codes[b]])
                   .set("bits", r.file->family.beacons[codes[b]].bits));
    return arr;
  };
  json out = json::make_object();
  out.set("format", "beams-field-assignment").set("version", 1).set("source", r.source);
  out.set("partial", a.partial);
  out.set("floats", floats_note);
  out.set("points", a.points);
  out.set("baseline", r.baseline);
  out.set("best", json::make_object()
                      .set("assignment", codes_json(a.codes))
                      .set("covered", a.covered)
                      .set("worst_sigma_mm", a.covered ? json(a.worst_sigma_mm) : json()));
  out.set("file", json::make_object()
                      .set("assignment", codes_json(a.file_codes))
                      .set("covered", a.file_covered)
                      .set("worst_sigma_mm", a.file_covered ? json(a.file_worst_sigma_mm) : json()));
  out.set("proof", json::make_object()
                       .set("method", "depth-first branch and bound over assignments, exhaustive")
                       .set("assignments", static_cast<unsigned long long>(a.assignments))
                       .set("nodes", static_cast<unsigned long long>(a.nodes))
                       .set("leaves", static_cast<unsigned long long>(a.leaves))
                       .set("pruned", static_cast<unsigned long long>(a.pruned)));
  return out;
}

std::string field_design_text(const field_design_report& r) {
  const field_window_span& w = r.span;
  std::string out = fmt::format(
      "field design for '{}': the window range from the field (the narrowest and widest W_b over "
      "the grid points and the beacons that see them): {} .. {} deg = {} .. {} ticks; the "
      "search above scored that range, every code identified from its narrow end under the "
      "field's timing model\n",
      r.source, rounded(w.min_deg, 6), rounded(w.max_deg, 6), exact_text(w.min_ticks),
      exact_text(w.max_ticks));
  if (!r.assignment || !r.map) {
    out += r.search_partial
               ? "the search was stopped: no assignment and no map (run it to the end)\n"
               : fmt::format("no family of codes is identified from {} ticks under these limits: "
                             "nothing to assign to the {} beacons\n",
                             exact_text(w.min_ticks), r.beacons);
    return out;
  }
  out += "\n" + assign_text(*r.assignment) + "\n" + field_text(*r.map);
  return out;
}

json field_design_json(const field_design_report& r, json search) {
  const field_window_span& w = r.span;
  json out = json::make_object();
  out.set("format", "beams-field-design").set("version", 1).set("source", r.source);
  out.set("window_range", json::make_object()
                              .set("from_deg", w.min_deg)
                              .set("to_deg", w.max_deg)
                              .set("from_ticks", exact_json(w.min_ticks))
                              .set("to_ticks", exact_json(w.max_ticks))
                              .set("identify_from_ticks", exact_json(w.min_ticks)));
  out.set("search", std::move(search));
  out.set("assignment", r.assignment ? assign_json(*r.assignment) : json());
  out.set("field", r.map ? field_json(*r.map) : json());
  return out;
}

}  // namespace beams::output
