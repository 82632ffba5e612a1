// beams-design field / assign: the field map of a field file (coverage, collisions, the pose
// covariance, a Monte Carlo check) and the assignment of the family's codes to its beacons.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "beams/field.hpp"
#include "beams/field_file.hpp"
#include "beams/family_file.hpp"
#include "beams/text_file.hpp"
#include "cli/commands.hpp"
#include "cli/family_options.hpp"
#include "cli/field_options.hpp"
#include "cli/search_options.hpp"
#include "output/field_output.hpp"

namespace beams::cli {

void add_field_options(po::options_description& options, const char* field_help) {
  options.add_options()("field", po::value<std::string>(), field_help)(
      "grid-mm", po::value<std::string>(), "grid step in mm (default: the file's grid_mm, else 50)");
}

loaded_field read_field(const po::variables_map& values) {
  if (!values.count("field")) throw input_error("missing --field FILE (the field file)");
  loaded_field out;
  out.path = values["field"].as<std::string>();
  // The one bounded reader (a size cap checked before parsing), as for family files.
  const std::string text = read_text_file(out.path, family_file_max_bytes, "--field");
  const std::string directory = std::filesystem::path(out.path).parent_path().string();
  out.file = parse_field_text(text, out.path, directory, [](const std::string& path) {
    return load_family(path);
  });
  double step = out.file.grid_mm;
  if (values.count("grid-mm")) {
    const std::string g = values["grid-mm"].as<std::string>();
    step = to_double(parse_rational(g, "--grid-mm"));
  }
  out.grid = make_field_grid(out.file.model.shape, step);
  return out;
}

void add_monte_carlo_options(po::options_description& options) {
  options.add_options()("monte-carlo", po::value<std::string>(),
                        "also draw N phases per beacon at every fix point and compare the "
                        "sample covariance with Sigma")(
      "seed", po::value<std::string>(), "Monte Carlo: generator seed 0..2^64-1 (default 1)");
}

std::optional<monte_carlo_request> read_monte_carlo(const po::variables_map& values) {
  if (!values.count("monte-carlo")) {
    if (values.count("seed"))
      throw input_error("--seed needs --monte-carlo N (it seeds the Monte Carlo phases)");
    return std::nullopt;
  }
  monte_carlo_request r;
  r.draws = unsigned_option(values, "monte-carlo");
  check_monte_carlo_draws(r.draws);  // before the map or the search, not after
  if (values.count("seed")) r.seed = unsigned_option(values, "seed");
  return r;
}

field_plot_options field_plot_look(const field_file& file, const std::string& path,
                                   const field_evaluation& map) {
  field_plot_options look;
  look.title = file.description.empty() ? "field map: " + path : file.description;
  if (map.partial) look.title += " (partial: stopped before every row was evaluated)";
  for (std::size_t b = 0; b < file.model.beacons.size(); ++b)
    look.beacon_labels.push_back(
        fmt::format("{} (id {})", file.model.beacons[b].name, file.beacon_ids[b]));
  return look;
}

int run_field(arguments args) {
  po::options_description options("field options");
  add_field_options(options);
  add_long_run_options(options);
  add_monte_carlo_options(options);
  options.add_options()("format", po::value<std::string>()->default_value("text"), "text|json|csv");
  po::variables_map values;
  if (!parse("field",
             "--field FILE [--grid-mm G] [--monte-carlo N [--seed S]] [--format text|json|csv]\n\n"
             "Evaluates the field file's layout on a grid: where each beacon is identified (P_id,\n"
             "exact), where windows collide, where the robot has a fix (3 identified, non-colliding\n"
             "beacons), and the pose covariance Sigma = (H^T R^-1 H)^-1 with R = sigma_id^2 +\n"
             "sigma_extra^2. Geometry is floating point; P_id and sigma_id^2 are exact at each\n"
             "window rounded to the file's window_resolution_ticks (default 1/1000 tick).",
             options, args, values))
    return 0;
  const output_format format =
      parse_format(values["format"].as<std::string>(),
                   {output_format::text, output_format::json, output_format::csv});
  const std::optional<monte_carlo_request> mc_request = read_monte_carlo(values);
  loaded_field f = read_field(values);
  struct field_run {
    field_evaluation map;
    std::optional<field_monte_carlo> mc;
    bool partial = false;
  };
  const field_run run = long_run(values, [&](const run_control& control) {
    field_run r;
    r.map = evaluate_field(f.file.model, f.grid, control);
    // A Monte Carlo of a partial map would be partial too: it runs only on a complete one.
    if (mc_request && !r.map.partial)
      r.mc = monte_carlo_field(f.file.model, r.map, mc_request->draws, mc_request->seed, control);
    r.partial = r.map.partial || (r.mc && r.mc->partial);
    return r;
  });
  const field_evaluation& map = run.map;
  const std::optional<field_monte_carlo>& mc = run.mc;
  output::field_report report{.source = f.path, .file = &f.file, .evaluation = &map,
                              .worst_exact = worst_point_exact(f.file.model, map),
                              .monte_carlo = mc ? &*mc : nullptr};
  switch (format) {
    case output_format::json:
      print(output::field_json(report).dump(1) + "\n");
      break;
    case output_format::csv:
      print(output::field_csv(report));
      break;
    default:
      print(output::field_text(report));
  }
  return run.partial ? 1 : 0;
}

std::vector<output::field_exact_beacon> worst_point_exact(const field_model& m,
                                                          const field_evaluation& map) {
  std::vector<output::field_exact_beacon> out;
  if (!map.summary.position_sigma_mm) return out;
  const field_point w = map.summary.position_sigma_mm->worst_at;
  const std::size_t i = static_cast<std::size_t>(std::llround((w.x - map.grid.x0) / map.grid.step_mm));
  const std::size_t j = static_cast<std::size_t>(std::llround((w.y - map.grid.y0) / map.grid.step_mm));
  const field_point_result& r = map.points[j * map.grid.columns + i];
  for (std::size_t b = 0; b < m.beacons.size(); ++b) {
    output::field_exact_beacon x;
    x.window_ticks = window_of_key(m, r.beacons[b].window_key);
    if (r.beacons[b].seen && map.identification)
      x.value = map.identification->at(m.beacons[b].code, x.window_ticks);
    out.push_back(x);
  }
  return out;
}

int run_assign(arguments args) {
  po::options_description options("assign options");
  add_field_options(options);
  add_long_run_options(options);
  options.add_options()("format", po::value<std::string>()->default_value("text"), "text|json");
  po::variables_map values;
  if (!parse("assign",
             "--field FILE [--grid-mm G] [--format text|json]\n\n"
             "The assignment of the family's codes to the field's beacons that maximises the fix\n"
             "coverage on the grid, then minimises the worst position sigma there: exact, by branch\n"
             "and bound over all assignments (at most 8 beacons), with the gain over the file's.",
             options, args, values))
    return 0;
  const output_format format =
      parse_format(values["format"].as<std::string>(), {output_format::text, output_format::json});
  loaded_field f = read_field(values);
  const field_assignment a = long_run(values, [&](const run_control& control) {
    return assign_field_codes(f.file.model, f.grid, control);
  });
  output::assign_report report{.source = f.path, .file = &f.file, .assignment = &a};
  if (format == output_format::json)
    print(output::assign_json(report).dump() + "\n");
  else
    print(output::assign_text(report));
  return a.partial ? 1 : 0;
}

}  // namespace beams::cli
