// beams-design simulate: what a turret of fixed period observes (lattice), and Monte Carlo.
#include <fmt/format.h>

#include <fstream>
#include <numeric>
#include <optional>

#include "beams/analysis.hpp"
#include "beams/curve.hpp"
#include "beams/error.hpp"
#include "beams/plot.hpp"
#include "beams/simulation.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"

namespace beams::cli {

namespace {

struct simulate_request {
  code c;
  unit_system units;
  std::optional<turret_lattice> lattice;
  std::optional<random_phases> random;
  std::vector<rational> windows;
  bool sweep = false;
};

/// The rows of the output, one per window: exact lattice and sampled statistics side by side.
struct row {
  rational window;
  std::optional<rational> stationary;
  std::optional<lattice_statistics> lattice;
  std::optional<random_statistics> random;
};

json optional_exact(const std::optional<rational>& value) {
  return value ? exact_json(*value) : json();
}
json optional_approx(const std::optional<rational>& value) {
  return value ? json(to_double(*value)) : json();
}

void lattice_members(json& out, const lattice_statistics& s) {
  out.set("turns", s.turns)
      .set("detections", s.detections)
      .set("distinct_phases", s.distinct_phases);
  bool seen = s.detections > 0;
  out.set("bias", seen ? exact_json(s.bias) : json())
      .set("bias_approx", seen ? json(to_double(s.bias)) : json());
  out.set("variance", seen ? exact_json(s.variance) : json())
      .set("variance_approx", seen ? json(to_double(s.variance)) : json());
  out.set("mean_square", seen ? exact_json(s.mean_square) : json());
  out.set("ratio_to_bound", optional_exact(s.ratio_to_bound))
      .set("ratio_to_bound_approx", optional_approx(s.ratio_to_bound));
  out.set("ratio_to_stationary", optional_exact(s.ratio_to_stationary))
      .set("ratio_to_stationary_approx", optional_approx(s.ratio_to_stationary));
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

void row_members(json& out, const row& r, const rational& bound) {
  out.set("window", exact_json(r.window)).set("window_approx", to_double(r.window));
  out.set("stationary", optional_exact(r.stationary))
      .set("stationary_approx", optional_approx(r.stationary));
  out.set("bound", exact_json(bound)).set("bound_approx", to_double(bound));
  if (r.lattice) lattice_members(out, *r.lattice);
  if (r.random) out.set("random", random_json(*r.random));
}

/// The row whose lattice variance is highest relative to the bound (or the sampled one).
std::optional<std::size_t> worst_row(const std::vector<row>& rows) {
  std::optional<std::size_t> worst;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const row& r = rows[i];
    if (r.lattice) {
      if (r.lattice->detections == 0) continue;
      if (!worst || r.lattice->variance > rows[*worst].lattice->variance) worst = i;
    } else if (r.random && r.random->detections > 0) {
      if (!worst || r.random->variance > rows[*worst].random->variance) worst = i;
    }
  }
  return worst;
}

json header_json(const simulate_request& q) {
  json out = json::make_object();
  out.set("code", q.c.label()).set("bits", q.c.bits()).set("period", q.c.period());
  out.set("longest_gap", q.c.longest_gap());
  out.set("units", units_json(q.units)).set("period_units", quantity_json(q.c.period(), q.units));
  if (q.lattice) {
    out.set("mode", q.random ? "lattice+random" : "lattice");
    out.set("turret_period", q.lattice->turret_period)
        .set("gcd", std::gcd(q.c.period(), q.lattice->turret_period));
    out.set("offset", q.lattice->offset);
    out.set("full_cycle_turns", full_cycle_turns(q.c.period(), q.lattice->turret_period));
    out.set("turns_default", !q.lattice->turns.has_value());
  } else {
    out.set("mode", "random");
  }
  return out;
}

std::string output_json(const simulate_request& q, const std::vector<row>& rows,
                        const rational& bound) {
  json out = header_json(q);
  if (!q.sweep) {
    row_members(out, rows.front(), bound);
    return out.dump() + "\n";
  }
  json list = json::make_array();
  for (const row& r : rows) {
    json item = json::make_object();
    row_members(item, r, bound);
    list.push(item);
  }
  out.set("bound", exact_json(bound)).set("bound_approx", to_double(bound));
  out.set("windows", list);
  if (auto w = worst_row(rows)) {
    json item = json::make_object();
    row_members(item, rows[*w], bound);
    out.set("worst", item);
  } else {
    out.set("worst", nullptr);
  }
  return out.dump() + "\n";
}

std::string opt_text(const std::optional<rational>& v) {
  return v ? to_string(*v) : "";
}
std::string opt_approx(const std::optional<rational>& v) {
  return v ? fmt::format("{:.9g}", to_double(*v)) : "";
}

std::string output_csv(const simulate_request& q, const std::vector<row>& rows) {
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
  for (const row& r : rows) {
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

std::string percent(const std::optional<rational>& ratio) {
  if (!ratio) return "n/a";
  return fmt::format("{:+.3f}%", 100 * (to_double(*ratio) - 1));
}

std::string header_text(const simulate_request& q, const rational& bound) {
  const code& c = q.c;
  std::string out = fmt::format("code        {}  (period {}, longest gap {} ticks)\n", c.label(),
                                quantity_text(c.period(), q.units), c.longest_gap());
  out += fmt::format("units       {}\n", units_text(q.units));
  out += fmt::format("bound       sum(g^3)/(6P) = {} ticks^2\n", exact_text(bound));
  if (q.lattice) {
    const turret_lattice& l = *q.lattice;
    ticks g = std::gcd(c.period(), l.turret_period);
    std::int64_t cycle = full_cycle_turns(c.period(), l.turret_period);
    out += fmt::format(
        "lattice     T = {} ticks, gcd(P, T) = {}, offset tau0 = {}, phases tau0 + k T mod P\n",
        l.turret_period, g, l.offset);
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

std::string single_text(const simulate_request& q, const row& r, const rational& bound) {
  std::string out = header_text(q, bound);
  out += fmt::format("window      W = {}\n", quantity_text(r.window, q.units));
  if (r.stationary)
    out += fmt::format("stationary  sigma^2 = {} ticks^2 (exact, uniform phases)\n",
                       exact_text(*r.stationary));
  else
    out += "stationary  nothing is detected at this width\n";
  if (r.lattice) {
    const lattice_statistics& s = *r.lattice;
    out += fmt::format("lattice     {} detections in {} turns, {} distinct phases\n", s.detections,
                       s.turns, s.distinct_phases);
    if (s.detections > 0) {
      out += fmt::format("  bias      E[e] = {} ticks\n", exact_text(s.bias));
      out += fmt::format("  variance  sigma^2 = {} ticks^2\n", exact_text(s.variance));
      if (s.ratio_to_bound)
        out += fmt::format("  vs bound  ratio {} ({} of the bound)\n",
                           exact_text(*s.ratio_to_bound), percent(s.ratio_to_bound));
      if (s.ratio_to_stationary)
        out += fmt::format("  vs exact  ratio {} ({} of the stationary value)\n",
                           exact_text(*s.ratio_to_stationary), percent(s.ratio_to_stationary));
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

std::string sweep_text(const simulate_request& q, const std::vector<row>& rows,
                       const rational& bound) {
  std::string out = header_text(q, bound);
  out += fmt::format(
      "windows     W = {} .. {}, {} values (floats for reading; --format json|csv for exact "
      "values)\n",
      to_string(rows.front().window), to_string(rows.back().window), rows.size());
  out += fmt::format("\n{:>12} {:>14}", "W", "stationary");
  if (q.lattice)
    out +=
        fmt::format(" {:>9} {:>14} {:>10} {:>10}", "detected", "lattice", "vs bound", "vs exact");
  if (q.random) out += fmt::format(" {:>14} {:>31}", "random", "95% interval");
  out += "\n";
  for (const row& r : rows) {
    out += fmt::format("{:>12} {:>14}", to_string(r.window), opt_approx(r.stationary));
    if (r.lattice) {
      const lattice_statistics& s = *r.lattice;
      out += fmt::format(" {:>9} {:>14} {:>10} {:>10}", s.detections,
                         s.detections > 0 ? fmt::format("{:.9g}", to_double(s.variance)) : "-",
                         percent(s.ratio_to_bound), percent(s.ratio_to_stationary));
    }
    if (r.random) {
      const random_statistics& s = *r.random;
      out += fmt::format(
          " {:>14} {:>31}", s.detections > 0 ? fmt::format("{:.9g}", s.variance) : "-",
          s.has_interval ? fmt::format("[{:.6g}, {:.6g}]", s.variance_low, s.variance_high) : "");
    }
    out += "\n";
  }
  if (auto w = worst_row(rows)) {
    const row& r = rows[*w];
    if (r.lattice)
      out += fmt::format("\nworst       lattice sigma^2 = {} at W = {} ({} of the bound)\n",
                         exact_text(r.lattice->variance), to_string(r.window),
                         percent(r.lattice->ratio_to_bound));
    else
      out += fmt::format("\nworst       sampled sigma^2 ~ {:.6g} at W = {}\n", r.random->variance,
                         to_string(r.window));
  }
  return out;
}

/// The exact curve as a line with the lattice and sampled variances as markers.
std::string sweep_svg(const simulate_request& q, const std::vector<row>& rows,
                      const std::string& title) {
  variance_curve curve = compute_curve(q.c, rows.front().window, rows.back().window);
  curve_plot_options options;
  options.title = title;
  if (q.lattice) {
    point_series s;
    const turret_lattice& l = *q.lattice;
    s.label =
        fmt::format("turret T = {}, {} turns, offset {}", l.turret_period,
                    l.turns.value_or(full_cycle_turns(q.c.period(), l.turret_period)), l.offset);
    for (const row& r : rows)
      if (r.lattice && r.lattice->detections > 0)
        s.points.push_back({to_double(r.window), to_double(r.lattice->variance)});
    options.series.push_back(std::move(s));
  }
  if (q.random) {
    point_series s;
    s.label = fmt::format("Monte Carlo, {} phases, seed {}", q.random->samples, q.random->seed);
    for (const row& r : rows)
      if (r.random && r.random->detections > 1)
        s.points.push_back({to_double(r.window), r.random->variance});
    options.series.push_back(std::move(s));
  }
  return plot_curve_svg(q.c, curve, options);
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  if (file) file << text;
  if (file) file.flush();
  if (!file) throw std::runtime_error(fmt::format("cannot write --plot '{}'", path));
}

}  // namespace

int run_simulate(arguments args) {
  po::options_description options("simulate options");
  add_code_list_options(options, false);
  add_turret_speed_options(options, "lattice mode: the turret period must be whole ticks");
  options.add_options()("offset", po::value<long long>()->default_value(0),
                        "start phase tau0 in ticks, in [0, P)")(
      "turns", po::value<long long>(),
      "number of turns n (default P/gcd(P, T), a full cycle, eq. 116)");
  add_quantity_option(options, "window", "one window width W");
  add_quantity_option(options, "from", "sweep: first W");
  add_quantity_option(options, "to", "sweep: last W (default longest gap + period)");
  add_quantity_option(options, "step", "sweep: step of W (default 1 tick)");
  options.add_options()("random", po::value<long long>(),
                        "Monte Carlo: N continuous uniform phases")(
      "seed", po::value<unsigned long long>()->default_value(1), "Monte Carlo: generator seed")(
      "format", po::value<std::string>()->default_value("text"), "text|json|csv")(
      "plot", po::value<std::string>(),
      "sweep: also write an SVG of the exact curve with the simulated points")(
      "title", po::value<std::string>(), "title of the --plot picture");
  po::variables_map values;
  if (!parse("simulate",
             "(--code BITS | --family FILE [--id K]) (--turret-period T | --turret-period-us T | "
             "--turret-rps R) [--offset TAU0] [--turns N] | --random N [--seed S]) (--window W | "
             "--from A [--to B] [--step S]) [options]\n\nUnits: symbols default to BeAMS (30.8 us "
             "= 308 ticks of 0.1 us). Windows in ticks, us (--window-us) or degrees\n"
             "(--window-deg); results in ticks and ticks^2 with us and degrees beside.",
             options, args, values))
    return 0;
  output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::text, output_format::json, output_format::csv});
  const code_list codes = read_code_list(values, true);
  simulate_request q{codes.codes.front(), codes.units, {}, {}, {}, false};
  const unit_system& u = q.units;
  if (u.has_degrees()) {
    turret_lattice l;
    l.turret_period = u.whole_turret_period_ticks();
    l.offset = values["offset"].as<long long>();
    if (values.count("turns")) l.turns = values["turns"].as<long long>();
    q.lattice = l;
  } else if (values.count("turns") || !values["offset"].defaulted()) {
    throw input_error("--turns and --offset need a turret speed (--turret-period T and the like)");
  }
  if (values.count("random"))
    q.random =
        random_phases{values["random"].as<long long>(), values["seed"].as<unsigned long long>()};
  if (!q.lattice && !q.random)
    throw input_error("simulate needs --turret-period T (lattice) or --random N (Monte Carlo)");

  bool has_range =
      has_quantity(values, "from") || has_quantity(values, "to") || has_quantity(values, "step");
  if (has_quantity(values, "window") && has_range)
    throw input_error("give either --window W or --from/--to/--step, not both");
  window_sweep sweep;
  if (has_quantity(values, "window")) {
    rational w = *read_quantity(values, "window", u);
    sweep = {w, w, rational(1)};
  } else if (has_range) {
    if (!has_quantity(values, "from")) throw input_error("a sweep needs --from A");
    sweep.from = *read_quantity(values, "from", u);
    sweep.to = read_quantity(values, "to", u).value_or(rational(q.c.longest_gap() + q.c.period()));
    sweep.step = read_quantity(values, "step", u).value_or(rational(1));
    q.sweep = true;
  } else {
    throw input_error("simulate needs --window W or --from A [--to B] [--step S]");
  }
  if (!q.sweep && sweep.from < 0)
    throw input_error(fmt::format("invalid --window '{}': must be >= 0", to_string(sweep.from)));

  std::vector<lattice_statistics> lattice;
  std::vector<random_statistics> random;
  if (q.lattice) lattice = simulate_lattice(q.c, *q.lattice, sweep);
  if (q.random) random = simulate_random(q.c, *q.random, sweep);
  std::vector<rational> windows = sweep_windows(sweep);
  std::vector<row> rows(windows.size());
  for (std::size_t i = 0; i < windows.size(); ++i) {
    rows[i].window = windows[i];
    if (q.lattice) {
      rows[i].lattice = lattice[i];
      rows[i].stationary = lattice[i].stationary;
    }
    if (q.random) {
      rows[i].random = random[i];
      rows[i].stationary = random[i].stationary;
    }
  }
  const rational bound = variance_bound(q.c);
  if (values.count("plot")) {
    if (!q.sweep) throw input_error("--plot needs a sweep (--from/--to/--step)");
    if (rows.back().window == 0) throw input_error("--plot needs a sweep reaching above W = 0");
    write_file(
        values["plot"].as<std::string>(),
        sweep_svg(q, rows,
                  values.count("title") ? values["title"].as<std::string>() : std::string()));
  }
  switch (format) {
    case output_format::json:
      print(output_json(q, rows, bound));
      break;
    case output_format::csv:
      print(output_csv(q, rows));
      break;
    default:
      print(q.sweep ? sweep_text(q, rows, bound) : single_text(q, rows.front(), bound));
  }
  return 0;
}

}  // namespace beams::cli
