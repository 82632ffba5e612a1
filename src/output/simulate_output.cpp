// Simulation reports (turret lattice, Monte Carlo) as text, JSON, CSV and an SVG picture.
#include "output/simulate_output.hpp"

#include <fmt/format.h>

#include <numeric>

#include "beams/analysis.hpp"
#include "beams/plot.hpp"
#include "output/text.hpp"
#include "output/units_output.hpp"

namespace beams::output {

namespace {

void lattice_members(json& out, const lattice_statistics& s, const unit_system& u) {
  out.set("turns", s.turns)
      .set("detections", s.detections)
      .set("distinct_phases", s.distinct_phases);
  bool seen = s.detections > 0;
  out.set("bias", seen ? exact_json(s.bias) : json())
      .set("bias_approx", seen ? json(to_double(s.bias)) : json());
  out.set("variance", seen ? exact_json(s.variance) : json())
      .set("variance_approx", seen ? json(to_double(s.variance)) : json())
      .set("variance_units", seen ? variance_units_json(s.variance, u) : json());
  out.set("mean_square", seen ? exact_json(s.mean_square) : json());
  out.set("ratio_to_bound", exact_or_null(s.ratio_to_bound))
      .set("ratio_to_bound_approx", approx_or_null(s.ratio_to_bound));
  out.set("ratio_to_stationary", exact_or_null(s.ratio_to_stationary))
      .set("ratio_to_stationary_approx", approx_or_null(s.ratio_to_stationary));
}

json random_json(const random_statistics& s) {
  json out = json::make_object();
  out.set("floating_point", true)
      .set("samples", s.samples)
      .set("seed", static_cast<unsigned long long>(s.seed));
  out.set("detections", s.detections).set("p_detect", s.p_detect);
  if (s.detections == 0) return out.set("bias", nullptr).set("variance", nullptr);
  out.set("bias", s.bias).set("variance", s.variance);
  if (s.has_interval) {
    out.set("confidence", s.confidence);
    out.set("bias_interval", json::make_array().push(s.bias_low).push(s.bias_high));
    out.set("variance_interval", json::make_array().push(s.variance_low).push(s.variance_high));
  }
  out.set("ratio_to_bound", s.ratio_to_bound ? json(*s.ratio_to_bound) : json());
  out.set("ratio_to_stationary", s.ratio_to_stationary ? json(*s.ratio_to_stationary) : json());
  return out;
}

void row_members(json& out, const simulation_row& r, const rational& bound,
                 const unit_system& u) {
  out.set("window", exact_json(r.window)).set("window_approx", to_double(r.window));
  out.set("window_units", quantity_json(r.window, u));
  out.set("stationary", exact_or_null(r.stationary))
      .set("stationary_approx", approx_or_null(r.stationary))
      .set("stationary_units", r.stationary ? variance_units_json(*r.stationary, u) : json());
  out.set("bound", exact_json(bound)).set("bound_approx", to_double(bound));
  if (r.lattice) lattice_members(out, *r.lattice, u);
  if (r.random) out.set("random", random_json(*r.random));
}

json header_json(const simulation_report& q, const unit_system& u) {
  json out = json::make_object();
  out.set("code", q.c.label()).set("bits", q.c.bits()).set("period", q.c.period());
  out.set("longest_gap", q.c.longest_gap());
  out.set("units", units_json(u)).set("period_units", quantity_json(q.c.period(), u));
  if (q.lattice) {
    out.set("mode", q.random ? "lattice+random" : "lattice");
    out.set("turret_period", q.lattice->turret_period)
        .set("turret_period_units", quantity_json(q.lattice->turret_period, u))
        .set("gcd", std::gcd(q.c.period(), q.lattice->turret_period));
    out.set("offset", q.lattice->offset);
    out.set("full_cycle_turns", full_cycle_turns(q.c.period(), q.lattice->turret_period));
    out.set("turns_default", !q.lattice->turns.has_value());
  } else {
    out.set("mode", "random");
  }
  return out;
}

json output_json(const simulation_report& q, const std::vector<simulation_row>& rows,
                 const rational& bound, const unit_system& u) {
  json out = header_json(q, u);
  if (!q.sweep) {
    row_members(out, rows.front(), bound, u);
    return out;
  }
  json list = json::make_array();
  for (const simulation_row& r : rows) {
    json item = json::make_object();
    row_members(item, r, bound, u);
    list.push(item);
  }
  out.set("bound", exact_json(bound)).set("bound_approx", to_double(bound));
  out.set("windows", list);
  if (auto w = q.worst) {
    json item = json::make_object();
    row_members(item, rows[*w], bound, u);
    out.set("worst", item);
  } else {
    out.set("worst", nullptr);
  }
  return out;
}

std::string opt_text(const std::optional<rational>& v) {
  return v ? to_string(*v) : "";
}
std::string opt_approx(const std::optional<rational>& v) {
  return v ? fmt::format("{:.9g}", to_double(*v)) : "";
}

std::string output_csv(const simulation_report& q, const std::vector<simulation_row>& rows) {
  std::string out = "window,window_approx,stationary,stationary_approx";
  if (q.lattice)
    out +=
        ",turns,detections,distinct_phases,bias,variance,variance_approx,ratio_to_bound,ratio_to_"
        "bound_approx,"
        "ratio_to_stationary,ratio_to_stationary_approx";
  if (q.random)
    out +=
        ",random_samples,random_detections,random_variance,random_variance_low,random_variance_"
        "high";
  out += "\n";
  for (const simulation_row& r : rows) {
    out += fmt::format("{},{:.9g},{},{}", to_string(r.window), to_double(r.window),
                       opt_text(r.stationary), opt_approx(r.stationary));
    if (r.lattice) {
      const lattice_statistics& s = *r.lattice;
      bool seen = s.detections > 0;
      out += fmt::format(",{},{},{},{},{},{},{},{},{},{}", s.turns, s.detections, s.distinct_phases,
                         seen ? to_string(s.bias) : "", seen ? to_string(s.variance) : "",
                         seen ? fmt::format("{:.9g}", to_double(s.variance)) : "",
                         opt_text(s.ratio_to_bound), opt_approx(s.ratio_to_bound),
                         opt_text(s.ratio_to_stationary), opt_approx(s.ratio_to_stationary));
    }
    if (r.random) {
      const random_statistics& s = *r.random;
      out += fmt::format(",{},{},{}", s.samples, s.detections,
                         s.detections > 0 ? fmt::format("{:.9g}", s.variance) : "");
      out += s.has_interval ? fmt::format(",{:.9g},{:.9g}", s.variance_low, s.variance_high) : ",,";
    }
    out += "\n";
  }
  return out;
}

std::string header_text(const simulation_report& q, const rational& bound, const unit_system& u) {
  const code& c = q.c;
  std::string out = fmt::format("code        {}  (period {}, longest gap {} ticks)\n", c.label(),
                                quantity_text(c.period(), u), c.longest_gap());
  out += fmt::format("units       {}\n", units_text(u));
  out += fmt::format("bound       sum(g^3)/(6P) = {} ticks^2   {}\n", exact_text(bound),
                     sigma_text(bound, u));
  if (q.lattice) {
    const turret_lattice& l = *q.lattice;
    ticks g = std::gcd(c.period(), l.turret_period);
    std::int64_t cycle = full_cycle_turns(c.period(), l.turret_period);
    out += fmt::format(
        "lattice     T = {}, gcd(P, T) = {}, offset tau0 = {}, phases tau0 + k T mod P\n",
        quantity_text(l.turret_period, u), g, l.offset);
    if (l.turns)
      out += fmt::format("turns       {} (a full cycle is P/gcd(P, T) = {}, eq. 116)\n", *l.turns,
                         cycle);
    else
      out += fmt::format(
          "turns       {} (default: P/gcd(P, T) = {}/{}, eq. 116, every phase this turret can "
          "see)\n",
          cycle, c.period(), g);
  }
  if (q.random)
    out += fmt::format(
        "random      {} uniform phases, seed {} (floating-point statistics, 95% intervals)\n",
        q.random->samples, q.random->seed);
  return out;
}

std::string single_text(const simulation_report& q, const simulation_row& r,
                        const rational& bound, const unit_system& u) {
  std::string out = header_text(q, bound, u);
  out += fmt::format("window      W = {}\n", quantity_text(r.window, u));
  if (r.stationary)
    out += fmt::format("stationary  sigma^2 = {} ticks^2 (exact, uniform phases)   {}\n",
                       exact_text(*r.stationary), sigma_text(*r.stationary, u));
  else
    out += "stationary  nothing is detected at this width\n";
  if (r.lattice) {
    const lattice_statistics& s = *r.lattice;
    out += fmt::format("lattice     {} detections in {} turns, {} distinct phases\n", s.detections,
                       s.turns, s.distinct_phases);
    if (s.detections > 0) {
      out += fmt::format("  bias      E[e] = {} ticks\n", exact_text(s.bias));
      out += fmt::format("  variance  sigma^2 = {} ticks^2   {}\n", exact_text(s.variance),
                         sigma_text(s.variance, u));
      if (s.ratio_to_bound)
        out += fmt::format("  vs bound  ratio {} ({} of the bound)\n",
                           exact_text(*s.ratio_to_bound), percent_of(s.ratio_to_bound));
      if (s.ratio_to_stationary)
        out += fmt::format("  vs exact  ratio {} ({} of the stationary value)\n",
                           exact_text(*s.ratio_to_stationary), percent_of(s.ratio_to_stationary));
    }
  }
  if (r.random) {
    const random_statistics& s = *r.random;
    out += fmt::format("random      {} detections in {} samples (floating point)\n", s.detections,
                       s.samples);
    if (s.detections > 0) {
      out += fmt::format("  bias      E[e] ~ {:.6g} ticks", s.bias);
      out +=
          s.has_interval ? fmt::format("  95% [{:.6g}, {:.6g}]\n", s.bias_low, s.bias_high) : "\n";
      out += fmt::format("  variance  sigma^2 ~ {:.6g} ticks^2", s.variance);
      out += s.has_interval
                 ? fmt::format("  95% [{:.6g}, {:.6g}]\n", s.variance_low, s.variance_high)
                 : "\n";
    }
  }
  return out;
}

std::string sweep_text(const simulation_report& q, const std::vector<simulation_row>& rows,
                       const rational& bound, const unit_system& u, const text_style& style) {
  std::string out = header_text(q, bound, u);
  out += fmt::format(
      "windows     W = {} .. {}, {} values, W and sigma^2 in ticks (decimals for reading; "
      "--exact, --format json|csv for exact values)\n",
      quantity_text(rows.front().window, u), quantity_text(rows.back().window, u), rows.size());
  std::vector<text_column> columns{{"W"}, {"stationary"}};
  if (style.exact) columns.push_back({"stationary (exact)", false});
  if (q.lattice)
    for (const char* h : {"detected", "lattice", "vs bound", "vs exact"}) columns.push_back({h});
  if (style.exact && q.lattice) columns.push_back({"lattice (exact)", false});
  if (q.random) {
    columns.push_back({"random"});
    columns.push_back({"95% interval"});
  }
  std::vector<std::vector<std::string>> table;
  for (const simulation_row& r : rows) {
    std::vector<std::string> row{table_number(r.window, style), opt_approx(r.stationary)};
    if (style.exact) row.push_back(opt_text(r.stationary));
    if (r.lattice) {
      const lattice_statistics& s = *r.lattice;
      row.push_back(std::to_string(s.detections));
      row.push_back(s.detections > 0 ? fmt::format("{:.9g}", to_double(s.variance)) : "-");
      row.push_back(percent_of(s.ratio_to_bound));
      row.push_back(percent_of(s.ratio_to_stationary));
      if (style.exact) row.push_back(s.detections > 0 ? to_string(s.variance) : "-");
    }
    if (r.random) {
      const random_statistics& s = *r.random;
      row.push_back(s.detections > 0 ? fmt::format("{:.9g}", s.variance) : "-");
      row.push_back(s.has_interval
                        ? fmt::format("[{:.6g}, {:.6g}]", s.variance_low, s.variance_high)
                        : "");
    }
    table.push_back(std::move(row));
  }
  out += "\n" + text_table(std::move(columns), std::move(table));
  if (auto w = q.worst) {
    const simulation_row& r = rows[*w];
    if (r.lattice)
      out += fmt::format("\nworst       lattice sigma^2 = {} at W = {} ({} of the bound)   {}\n",
                         exact_text(r.lattice->variance), quantity_text(r.window, u),
                         percent_of(r.lattice->ratio_to_bound), sigma_text(r.lattice->variance, u));
    else
      out += fmt::format("\nworst       sampled sigma^2 ~ {:.6g} at W = {}\n", r.random->variance,
                         quantity_text(r.window, u));
  }
  return out;
}

/// The exact curve as a line with the lattice and sampled variances as markers.
std::string sweep_svg(const simulation_report& q, const std::vector<simulation_row>& rows,
                      const variance_curve& curve, const std::string& title,
                      const plot_units& units) {
  curve_plot_options options;
  options.title = title;
  options.units = units;
  if (q.lattice) {
    point_series s;
    const turret_lattice& l = *q.lattice;
    s.label =
        fmt::format("turret T = {}, {} turns, offset {}", l.turret_period,
                    l.turns.value_or(full_cycle_turns(q.c.period(), l.turret_period)), l.offset);
    for (const simulation_row& r : rows)
      if (r.lattice && r.lattice->detections > 0)
        s.points.push_back({to_double(r.window), to_double(r.lattice->variance)});
    options.series.push_back(std::move(s));
  }
  if (q.random) {
    point_series s;
    s.label = fmt::format("Monte Carlo, {} phases, seed {}", q.random->samples, q.random->seed);
    for (const simulation_row& r : rows)
      if (r.random && r.random->detections > 1)
        s.points.push_back({to_double(r.window), r.random->variance});
    options.series.push_back(std::move(s));
  }
  return plot_curve_svg(q.c, curve, options);
}

}  // namespace

std::string simulate_text(const simulation_report& report, const unit_system& units,
                          const text_style& style) {
  return report.sweep ? sweep_text(report, report.rows, report.bound, units, style)
                      : single_text(report, report.rows.front(), report.bound, units);
}

json simulate_json(const simulation_report& report, const unit_system& units) {
  return output_json(report, report.rows, report.bound, units);
}

std::string simulate_csv(const simulation_report& report) {
  return output_csv(report, report.rows);
}

std::string simulate_svg(const simulation_report& report, const variance_curve& curve,
                         const std::string& title, const plot_units& units) {
  return sweep_svg(report, report.rows, curve, title, units);
}

}  // namespace beams::output
