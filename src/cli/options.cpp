// Shared command-line plumbing for the subcommands.
#include "cli/options.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <sstream>
#include <iostream>
#include <limits>

#include "beams/error.hpp"
#include "cli/output_files.hpp"
#include "output/atomic_file.hpp"
#include "output/printable.hpp"

namespace beams::cli {

namespace {

/// Optimal string alignment distance: insertions, deletions, substitutions, adjacent swaps.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

std::string did_you_mean(std::string_view typed, const std::vector<std::string>& names,
                         std::string_view fallback) {
  const std::string none = fallback.empty() ? "" : fmt::format(" ({})", fallback);
  if (typed.empty() || typed.size() > 64) return none;  // nothing to compare, or not a typo
  std::vector<std::string> prefixed;
  for (const std::string& name : names)
    if (name.size() > typed.size() && name.starts_with(typed)) prefixed.push_back(name);
  if (prefixed.size() == 1) return fmt::format(" (did you mean '{}'?)", prefixed.front());
  const std::string* best = nullptr;
  std::size_t best_distance = std::max<std::size_t>(1, typed.size() / 3) + 1;
  for (const std::string& name : names) {
    const std::size_t distance = edit_distance(typed, name);
    if (distance < best_distance) best = &name, best_distance = distance;
  }
  return best ? fmt::format(" (did you mean '{}'?)", *best) : none;
}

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
  } catch (const po::unknown_option& e) {
    std::vector<std::string> names;
    for (const auto& option : all.options()) names.push_back("--" + option->long_name());
    const std::string typed = e.get_option_name();
    throw input_error(
        fmt::format("{}: unknown option '{}'{}", command, typed,
                    did_you_mean(typed.substr(0, typed.find('=')), names,
                                 fmt::format("see beams-design {} --help", command))));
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
    {output_format::header, "header"},
    {output_format::decoder, "decoder"}};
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

void add_output_options(po::options_description& options, const std::string& fallback,
                        const std::string& help) {
  options.add_options()("format", po::value<std::string>()->default_value(fallback), help.c_str())(
      "exact", po::bool_switch(),
      "text tables: show the exact rationals (ticks^2) beside the decimals (JSON and CSV always "
      "have both)");
}

output_choice read_output(const po::variables_map& values,
                          std::initializer_list<output_format> allowed) {
  output_choice out;
  out.format = parse_format(values["format"].as<std::string>(), allowed);
  out.style.exact = values.count("exact") && values["exact"].as<bool>();
  return out;
}

std::vector<std::string> split_list(const std::vector<std::string>& tokens) {
  std::vector<std::string> items;
  for (const std::string& token : tokens) {
    std::stringstream stream(token);
    std::string item;
    while (std::getline(stream, item, ','))
      if (!item.empty()) items.push_back(item);
  }
  return items;
}

rational rational_option(const po::variables_map& values, const std::string& name) {
  return parse_rational(values[name].as<std::string>(), "--" + name);
}

std::optional<rational> optional_rational(const po::variables_map& values,
                                          const std::string& name) {
  if (!values.count(name)) return std::nullopt;
  return rational_option(values, name);
}

std::uint64_t unsigned_option(const po::variables_map& values, const std::string& name) {
  const std::string& text = values[name].as<std::string>();
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text.front())) ||
      error != std::errc() || end != text.data() + text.size())
    throw input_error(fmt::format("invalid --{} '{}': expected a whole number 0..{}", name, text,
                                  std::numeric_limits<std::uint64_t>::max()));
  return value;
}

void print(std::string_view text) {
  std::fwrite(text.data(), 1, text.size(), stdout);
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
    throw std::runtime_error("cannot write to standard output");
}

void check_output_file(const std::string& what, const std::string& path) {
  if (path == "-") return;
  if (path.empty())
    throw input_error(fmt::format("invalid {} '': expected a file name or -", what));
  const std::size_t slash = path.find_last_of('/');
  const std::string folder =
      slash == std::string::npos ? std::string(".") : path.substr(0, slash == 0 ? 1 : slash);
  auto refuse = [&](int error_number) {
    throw std::runtime_error(fmt::format("cannot write to {} '{}': {}", what,
                                         output::escaped(path), std::strerror(error_number)));
  };
  struct stat at {};
  if (path.back() == '/' || (stat(path.c_str(), &at) == 0 && S_ISDIR(at.st_mode))) refuse(EISDIR);
  if (stat(folder.c_str(), &at) != 0) refuse(errno);
  if (!S_ISDIR(at.st_mode)) refuse(ENOTDIR);
  if (access(folder.c_str(), W_OK | X_OK) != 0) refuse(errno);
}

void write_output_file(const std::string& what, const std::string& path, std::string_view text) {
  if (path == "-") return print(text);
  if (path.empty())
    throw input_error(fmt::format("invalid {} '': expected a file name or -", what));
  output::write_file_atomically(path, text, what);
}

}  // namespace beams::cli
