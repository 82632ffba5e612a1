// Shared command-line plumbing for the subcommands.
#include "cli/options.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cstdio>
#include <iostream>

#include "beams/error.hpp"

namespace beams::cli {

bool parse(std::string_view command, std::string_view usage, const po::options_description& options,
           arguments args, po::variables_map& values) {
  po::options_description all;
  all.add_options()("help,h", "print this help and exit");
  all.add(options);
  std::vector<std::string> argv(args.begin(), args.end());
  try {
    po::parsed_options parsed =
        po::command_line_parser(argv)
            .options(all)
            .style(po::command_line_style::unix_style ^ po::command_line_style::allow_guessing)
            .run();
    // No subcommand takes positional arguments; program_options would silently drop them.
    for (const po::option& o : parsed.options)
      if (o.string_key.empty())
        throw input_error(
            fmt::format("{}: unexpected argument '{}'", command,
                        o.original_tokens.empty() ? std::string() : o.original_tokens.front()));
    po::store(parsed, values);
    if (values.count("help")) {
      print(fmt::format("usage: beams-design {} {}\n\n{}\n", command, usage, fmt::streamed(all)));
      return false;
    }
    po::notify(values);
  } catch (const po::error& e) {
    throw input_error(fmt::format("{}: {}", command, e.what()));
  }
  return true;
}

namespace {
constexpr std::pair<output_format, const char*> format_names[] = {
    {output_format::text, "text"},
    {output_format::json, "json"},
    {output_format::csv, "csv"},
    {output_format::md, "md"},
    {output_format::header, "header"}};
}  // namespace

const char* format_name(output_format format) {
  for (auto [f, name] : format_names)
    if (f == format) return name;
  return "?";
}

output_format parse_format(std::string_view text, std::initializer_list<output_format> allowed) {
  std::string choices;
  for (output_format f : allowed) {
    if (text == format_name(f) || (f == output_format::text && text == "table")) return f;
    choices += choices.empty() ? "" : "|";
    choices += f == output_format::text ? "text|table" : format_name(f);
  }
  throw input_error(fmt::format("invalid --format '{}': expected {}", text, choices));
}

void add_code_options(po::options_description& options) {
  options.add_options()(
      "code", po::value<std::string>()->required(),
      "the code: bits such as 111101111110, or paper:I / paper:I/NC for the report's C_I")(
      "t1", po::value<long long>()->default_value(1), "duration of a 1 symbol, ticks")(
      "t0", po::value<long long>()->default_value(1), "duration of a 0 symbol, ticks");
}

code code_from(const po::variables_map& values) {
  ticks t1 = checked_symbol_ticks(values["t1"].as<long long>(), "--t1");
  ticks t0 = checked_symbol_ticks(values["t0"].as<long long>(), "--t0");
  return code::parse(values["code"].as<std::string>(), t1, t0);
}

rational rational_option(const po::variables_map& values, const std::string& name) {
  return parse_rational(values[name].as<std::string>(), "--" + name);
}

std::optional<rational> optional_rational(const po::variables_map& values,
                                          const std::string& name) {
  if (!values.count(name)) return std::nullopt;
  return rational_option(values, name);
}

void add_unit_options(po::options_description& options) {
  options.add_options()("tick-us", po::value<std::string>(),
                        "duration of one tick in microseconds (BeAMS: 0.1)")(
      "turret-period-us", po::value<std::string>(),
      "turret revolution time in microseconds (BeAMS: 99840); with --tick-us, angles in degrees");
}

units units_from(const po::variables_map& values) {
  units u;
  u.tick_us = optional_rational(values, "tick-us");
  u.turret_period_us = optional_rational(values, "turret-period-us");
  if (u.tick_us && *u.tick_us <= 0)
    throw input_error(fmt::format("invalid --tick-us '{}': must be > 0", to_string(*u.tick_us)));
  if (u.turret_period_us && *u.turret_period_us <= 0)
    throw input_error(fmt::format("invalid --turret-period-us '{}': must be > 0",
                                  to_string(*u.turret_period_us)));
  if (u.turret_period_us && !u.tick_us)
    throw input_error("--turret-period-us needs --tick-us to turn ticks into degrees");
  return u;
}

void print(std::string_view text) {
  std::fwrite(text.data(), 1, text.size(), stdout);
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
    throw std::runtime_error("cannot write to standard output");
}

}  // namespace beams::cli
