// Where the codes of a subcommand come from: --code specs or a family file (--family FILE).
#include "cli/family_options.hpp"

#include <fmt/format.h>

#include "beams/error.hpp"

namespace beams::cli {

void add_code_list_options(po::options_description& options, bool many) {
  if (many)
    options.add_options()(
        "code", po::value<std::vector<std::string>>()->multitoken(),
        "codes (repeatable, or comma separated): bits such as 111101111110, or paper:I / "
        "paper:I/NC for the report's C_I");
  else
    options.add_options()(
        "code", po::value<std::string>(),
        "the code: bits such as 111101111110, or paper:I / paper:I/NC for the report's C_I");
  options.add_options()("family", po::value<std::string>(),
                        "a family file (search --save, verify --save); instead of --code, and it "
                        "sets the symbol timing");
  if (!many)
    options.add_options()("id", po::value<long long>(),
                          "with --family: the beacon ID to use (default: the only one)");
  add_timing_options(options);
}

family_file load_family(const std::string& path) {
  return read_family_file(path, "--family");
}

code_list read_code_list(const po::variables_map& values, bool single,
                         const std::vector<std::string>& fallback) {
  const unit_choice choice = read_units(values);
  if (choice.turret_fast)
    throw input_error("this command takes one turret speed, not a range A:B (a range is for "
                      "search, verify and check)");
  code_list list;
  list.units = choice.units;
  const bool has_code = values.count("code") > 0;
  if (has_code && values.count("family"))
    throw input_error("give the codes with --code or --family, not both");
  if (values.count("id") && !values.count("family"))
    throw input_error("--id picks a beacon of a --family file");
  if (values.count("family")) {
    const std::string path = values["family"].as<std::string>();
    if (choice.timing_given)
      throw input_error(fmt::format(
          "--family '{}' sets the symbol timing: drop --t1/--t0/--t1-us/--t0-us/--tick-us", path));
    family_file f = load_family(path);
    list.units = unit_system(f.timing, choice.units.turret());
    for (const family_beacon& b : f.beacons) {
      if (single && values.count("id") && b.id != values["id"].as<long long>()) continue;
      list.names.push_back(fmt::format("id {}", b.id));
      list.codes.push_back(code::from_bits(b.bits, f.timing.t1, f.timing.t0));
      list.ids.push_back(b.id);
    }
    if (single && list.codes.empty())
      throw input_error(fmt::format("--id {}: no such beacon in --family '{}'",
                                    values["id"].as<long long>(), path));
    if (single && list.codes.size() > 1)
      throw input_error(
          fmt::format("--family '{}' has {} beacons: pick one with --id", path, list.codes.size()));
    list.family = std::move(f);
    return list;
  }
  std::vector<std::string> specs;
  if (has_code)
    specs = single ? std::vector<std::string>{values["code"].as<std::string>()}
                   : split_list(values["code"].as<std::vector<std::string>>());
  else if (!fallback.empty())
    specs = fallback;
  else
    throw input_error("missing the codes: give --code or --family FILE");
  if (specs.empty()) throw input_error("invalid --code: empty list");
  const symbol_timing& t = list.units.timing();
  for (std::size_t k = 0; k < specs.size(); ++k) {
    list.names.push_back(specs[k]);
    list.codes.push_back(code::parse(specs[k], t.t1, t.t0));
    list.ids.push_back(static_cast<int>(k));
  }
  return list;
}

namespace {

std::string shell_quoted(const std::string& word) {
  if (!word.empty() &&
      word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                             "-_./:=,+@%") == std::string::npos)
    return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

family_provenance provenance_of(std::string_view command, arguments args, std::string source) {
  family_provenance p;
  p.tool_version = BEAMS_VERSION;
  p.command_line = fmt::format("beams-design {}", command);
  for (const std::string& a : args) p.command_line += " " + shell_quoted(a);
  p.source = std::move(source);
  return p;
}

family_limits family_limits_of(const search::receiver_limits& l) {
  family_limits out;
  out.burst_min_us = l.burst_us.min;
  out.burst_max_us = l.burst_us.max;
  out.gap_min_us = l.gap_us.min;
  out.gap_max_us = l.gap_us.max;
  out.max_zero_run = l.max_zero_run;
  return out;
}

family_file family_from_search(const search::search_result& r, std::size_t rank,
                               family_provenance provenance) {
  if (rank < 1 || rank > r.families.ranked.size())
    throw input_error(fmt::format("search --save: no family of rank {} ({} ranked)", rank,
                                  r.families.ranked.size()));
  const search::family& fam = r.families.ranked[rank - 1];
  family_file f;
  f.timing =
      timing_in_us(r.settings.limits.t1_us, r.settings.limits.t0_us, r.settings.limits.tick_us);
  f.limits = family_limits_of(r.settings.limits);
  if (r.settings.window) {
    f.window_from = r.settings.window->from;
    f.window_to = r.settings.window->to;
  }
  int id = 0;
  for (const search::scored_code& c : fam.codes)
    f.beacons.push_back({++id, search::to_bits(c.bits, c.length), c.worst, c.mean, std::nullopt});
  f.worst = fam.worst;
  f.mean = fam.mean;
  // What it was designed under, for check to re-verify (docs/design.md).
  family_design& d = f.design;
  d.timing = r.settings.required_timing();
  d.identify_from = r.settings.identify_from;
  if (r.settings.turret) {
    d.turret_rps_from = r.settings.turret->revolutions_per_second();
    d.turret_rps_to = r.settings.turret_fast ? r.settings.turret_fast->revolutions_per_second()
                                             : *d.turret_rps_from;
  }
  d.min_distance = r.settings.query.min_distance;
  d.constant_weight = r.settings.query.constant_weight;
  d.length_from = r.lengths.from;
  d.length_to = r.lengths.to;
  f.provenance = std::move(provenance);
  set_identification_windows(f);
  return f;
}

family_file family_from_verify(const search::verify_result& r, family_provenance provenance) {
  family_file f;
  f.timing = timing_in_us(r.limits.t1_us, r.limits.t0_us, r.limits.tick_us);
  f.limits = family_limits_of(r.limits);
  for (const search::report_code& c : r.codes)
    f.beacons.push_back({c.index, c.written, c.scores.worst, c.scores.mean, std::nullopt});
  f.worst = r.worst;
  f.mean = r.mean;
  if (r.range.window) {
    f.window_from = r.range.window->from;
    f.window_to = r.range.window->to;
  }
  // What verify judged it under, for check to re-verify: the report's requirements at its
  // length (verify's first set, without identification), the receiver's timing model (for
  // its W_id) and the turret speeds.
  family_design& d = f.design;
  d.timing = r.timing;
  if (r.range.turret) {
    d.turret_rps_from = r.range.turret->revolutions_per_second();
    d.turret_rps_to = r.range.turret_fast ? r.range.turret_fast->revolutions_per_second()
                                          : *d.turret_rps_from;
  }
  d.length_from = d.length_to = r.length;
  f.provenance = std::move(provenance);
  set_identification_windows(f);
  return f;
}

void write_file_option(const std::string& path, const std::string& text, std::string_view option) {
  write_output_file(std::string(option), path, text);
}

}  // namespace beams::cli
