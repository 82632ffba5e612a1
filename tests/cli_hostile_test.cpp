// Hostile input at the command line: hundreds of malformed invocations, each refused with one line.
#include <doctest/doctest.h>

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "scratch_dir.hpp"
#include "output/printable.hpp"

namespace {

/// One malformed invocation: the arguments, what the error line must show of the input (any
/// one of `names`, as printed: escaped, and cut when long), and the exit status.
struct hostile_case {
  std::vector<std::string> args;
  std::vector<std::string> names;
  int status = 2;
  std::string category;
};

/// A subcommand (with its picture for plot), valid cheap arguments, and its options by kind.
struct option_spec {
  std::string name;  ///< without "--"
  std::string kind;  ///< integer, unsigned, rational, code, codes, format, range, us_range, ...
};
struct subcommand_spec {
  std::vector<std::string> command;
  std::vector<std::string> base;  ///< a valid invocation, as option/value pairs
  std::vector<option_spec> options;
};

const std::vector<subcommand_spec>& subcommands() {
  static const std::vector<subcommand_spec> all = {
      {{"analyze"},
       {"--code", "1101", "--window", "2"},
       {{"code", "code"},
        {"t1", "integer"},
        {"t0", "integer"},
        {"window", "rational"},
        {"format", "format"},
        {"tick-us", "rational"},
        {"turret-period-us", "rational"}}},
      {{"curve"},
       {"--code", "1101"},
       {{"t1", "integer"},
        {"t0", "integer"},
        {"from", "rational"},
        {"to", "rational"},
        {"format", "format"}}},
      {{"table"},
       {"--code", "1101", "--from", "1", "--to", "2", "--step", "1"},
       {{"code", "code"},
        {"t1", "integer"},
        {"t0", "integer"},
        {"from", "rational"},
        {"to", "rational"},
        {"step", "rational"},
        {"format", "format"},
        {"tick-us", "rational"}}},
      {{"plot", "curve"},
       {"--code", "1101"},
       {{"t1", "integer"}, {"from", "rational"}, {"to", "rational"}}},
      {{"plot", "support"},
       {"--code", "1101", "--window", "2"},
       {{"t0", "integer"}, {"window", "rational"}}},
      {{"simulate"},
       {"--code", "1101", "--turret-period", "3", "--window", "2"},
       {{"code", "code"},
        {"t1", "integer"},
        {"turret-period", "integer"},
        {"offset", "integer"},
        {"turns", "integer"},
        {"window", "rational"},
        {"format", "format"}}},
      {{"simulate"},
       {"--code", "1101", "--random", "10", "--from", "1", "--to", "3"},
       {{"random", "integer"},
        {"seed", "unsigned"},
        {"from", "rational"},
        {"to", "rational"},
        {"step", "rational"}}},
      {{"turret"},
       {"--code", "1101", "--periods", "5"},
       {{"code", "code"},
        {"t1", "integer"},
        {"t0", "integer"},
        {"periods", "rational"},
        {"threshold", "rational"},
        {"metric", "format"},
        {"top", "integer"},
        {"threads", "integer"},
        {"format", "format"}}},
      {{"turret"},
       {"--code", "1101", "--period-from", "4", "--period-to", "5", "--window-from", "1",
        "--window-to", "3"},
       {{"period-from", "rational"},
        {"period-to", "rational"},
        {"window-from", "rational"},
        {"window-to", "rational"},
        {"window-step", "rational"}}},
      {{"candidates"},
       {"--length", "8", "--count"},
       {{"length", "integer"},
        {"format", "format"},
        {"t1-us", "rational"},
        {"t0-us", "rational"},
        {"tick-us", "rational"},
        {"burst-us", "us_range"},
        {"gap-us", "us_range"},
        {"max-zero-run", "integer"}}},
      {{"search"},
       {"--ncodes", "2", "--length", "8"},
       {{"ncodes", "integer"},
        {"length", "integer"},
        {"min-distance", "integer"},
        {"top", "integer"},
        {"threads", "integer"},
        {"time-limit", "rational"},
        {"identify-from", "rational"},
        {"format", "format"},
        {"t1-us", "rational"},
        {"burst-us", "us_range"}}},
      {{"search"},
       {"--ncodes", "2"},
       {{"length-range", "range"}, {"window-range", "range"}, {"gap-us", "us_range"}}},
      {{"verify"},
       {"--ncodes", "1"},
       {{"ncodes", "integer"}, {"threads", "integer"}, {"format", "format"}}},
  };
  return all;
}

const std::string long_code = std::string(3000, '1') + "2";

/// Values no option of the kind accepts.
std::vector<std::string> bad_values(const std::string& kind) {
  if (kind == "integer") return {"abc", "1.5", "99999999999999999999", "\xff\xfe"};
  if (kind == "unsigned") return {"-1", "18446744073709551616", "+1", ""};
  if (kind == "rational") return {"abc", "1/0", "", "2/3/4", "\x1b[2J"};
  if (kind == "code")
    return {"",        "abc",   "1021",     "0000",       "paper:9", "paper:",
            "paper:x", "1\n01", "\xc3\x28", "\x1b[2J101", long_code};
  if (kind == "format") return {"xml", "", "\x07"};
  if (kind == "range") return {"abc", "1:2:3", "9:1", "\x01:2"};
  if (kind == "us_range") return {"abc", "1:2:3", "9:1", "x:"};
  return {};
}

/// How the printed error line shows `text`: escaped, and only a prefix when it is long.
std::string as_printed(const std::string& text) {
  const std::string shown = beams::output::escaped(text);
  return shown.size() > 40 ? shown.substr(0, 40) : shown;
}

std::vector<std::string> with(const std::vector<std::string>& base, const std::string& option,
                              const std::string& value) {
  std::vector<std::string> args;
  for (std::size_t i = 0; i < base.size(); ++i) {
    if (base[i] == option) {
      if (i + 1 < base.size() && !base[i + 1].starts_with("--")) ++i;
      continue;
    }
    args.push_back(base[i]);
  }
  args.push_back(option);
  args.push_back(value);
  return args;
}

std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<hostile_case> hostile_cases() {
  std::vector<hostile_case> cases;
  // 1. Malformed values: every option of every subcommand, every kind of bad value.
  for (const subcommand_spec& s : subcommands())
    for (const option_spec& o : s.options)
      for (const std::string& value : bad_values(o.kind)) {
        std::vector<std::string> names{"--" + o.name};
        if (!value.empty()) names = {as_printed(value)};
        if (value.empty()) names.push_back("''");
        // A range may be refused for one of its ends: naming that end names the input.
        if (o.kind.ends_with("range"))
          for (std::size_t at = 0, colon; at <= value.size(); at = colon + 1) {
            colon = std::min(value.find(':', at), value.size());
            if (colon > at) names.push_back("'" + as_printed(value.substr(at, colon - at)) + "'");
          }
        cases.push_back(
            {join(s.command, with(s.base, "--" + o.name, value)), names, 2, "malformed value"});
      }
  // 2. A value missing at the end, an unknown or misspelt option, a stray argument.
  for (const subcommand_spec& s : subcommands()) {
    for (std::size_t k = 0; k < std::min<std::size_t>(2, s.options.size()); ++k)
      cases.push_back({join(s.command, join(s.base, {"--" + s.options[k].name})),
                       {"--" + s.options[k].name},
                       2,
                       "missing value"});
    cases.push_back({join(s.command, join(s.base, {"--no-such-option", "1"})),
                     {"--no-such-option"},
                     2,
                     "unknown option"});
    const std::string& first = s.options.front().name;
    std::string typo = "--" + first.substr(0, first.size() - 1) + "x";
    cases.push_back({join(s.command, join(s.base, {typo, "1"})), {typo}, 2, "misspelt option"});
    cases.push_back(
        {join(s.command, join(s.base, {"stray"})), {"stray"}, 2, "unexpected argument"});
    cases.push_back({join(s.command, join(s.base, {"-z"})), {"-z"}, 2, "unknown short option"});
    cases.push_back({join(s.command, join(s.base, {"--\x1b]0;pwned\x07"})),
                     {as_printed("\x1b]0;pwned\x07")},
                     2,
                     "control bytes in an option"});
  }
  // 3. Subcommands: missing, misspelt, hostile bytes.
  const std::vector<std::pair<std::string, std::string>> subcommand_typos = {
      {"anlyze", "analyze"},
      {"curv", "curve"},
      {"tabel", "table"},
      {"plto", "plot"},
      {"simulat", "simulate"},
      {"turet", "turret"},
      {"candidate", "candidates"},
      {"serch", "search"},
      {"verfy", "verify"},
      {"xyzzy", "xyzzy"},
      {"", "''"},
      {"\x1b[2J", "\\x1B[2J"},
      {"\xff", "\\xFF"},
      {"-x", "-x"},
      {"--verbose", "--verbose"}};
  for (const auto& [typed, shown] : subcommand_typos)
    cases.push_back({{typed}, {shown}, 2, "unknown subcommand"});
  cases.push_back({{std::string(5000, 'a')}, {std::string(40, 'a')}, 2, "unknown subcommand"});
  cases.push_back({{"--version", "extra"}, {"extra"}, 2, "--version with an argument"});
  cases.push_back({{"plot", "curvy", "--code", "1"}, {"curvy"}, 2, "unknown picture"});
  cases.push_back({{"plot", "\x1b[1m"}, {"\\x1B[1m"}, 2, "unknown picture"});
  // Switches take no value: --exact (the shared output options) and --include-repeats.
  cases.push_back({{"search", "--ncodes", "3", "--exact=yes"}, {"--exact"}, 2, "switch with a value"});
  cases.push_back({{"identify", "--family", "1101", "--exact=1"}, {"--exact"}, 2, "switch with a value"});
  cases.push_back({{"search", "--ncodes", "3", "--include-repeats=no"},
                   {"--include-repeats"},
                   2,
                   "switch with a value"});

  // 4. Required options missing.
  const std::vector<std::pair<std::vector<std::string>, std::string>> required = {
      {{"analyze", "--code", "1101"}, "--window"},
      {{"analyze", "--window", "2"}, "--code"},
      {{"curve"}, "--code"},
      {{"table", "--from", "1", "--to", "2", "--step", "1"}, "--code"},
      {{"table", "--code", "1101", "--to", "2", "--step", "1"}, "--from"},
      {{"table", "--code", "1101", "--from", "1", "--step", "1"}, "--to"},
      {{"table", "--code", "1101", "--from", "1", "--to", "2"}, "--step"},
      {{"plot", "curve"}, "--code"},
      {{"plot", "support", "--code", "1101"}, "--window"},
      {{"simulate", "--turret-period", "3", "--window", "2"}, "--code"},
      {{"simulate", "--code", "1101", "--window", "2"}, "--turret-period"},
      {{"simulate", "--code", "1101", "--turret-period", "3"}, "--window"},
      {{"simulate", "--code", "1101", "--turret-period", "3", "--to", "2"}, "--from"},
      {{"turret", "--code", "1101"}, "--periods"},
      {{"turret", "--code", "1101", "--period-from", "4"}, "--period-to"},
      {{"turret", "--periods", "5", "--window-from", "1"}, "--window-to"},
      {{"candidates"}, "--length"},
      {{"search"}, "--ncodes"},
  };
  for (const auto& [args, name] : required) cases.push_back({args, {name}, 2, "missing option"});

  // 5. Contradictions and options that have no effect without another one.
  const std::vector<std::pair<std::vector<std::string>, std::string>> conflicts = {
      {{"simulate", "--code", "1101", "--turret-period", "3", "--window", "2", "--from", "1"},
       "--window"},
      {{"simulate", "--code", "1101", "--turret-period", "3", "--window", "2", "--seed", "5"},
       "--seed"},
      {{"simulate", "--code", "1101", "--turret-period", "3", "--window", "2", "--title", "t"},
       "--title"},
      {{"simulate", "--code", "1101", "--window", "2", "--turns", "3"}, "--turns"},
      {{"simulate", "--code", "1101", "--window", "2", "--offset", "1", "--random", "5"},
       "--offset"},
      {{"simulate", "--code", "1101", "--turret-period", "3", "--window", "2", "--plot", "x.svg"},
       "--plot"},
      {{"simulate", "--code", "1101", "--turret-period", "3", "--from", "0", "--to", "2", "--plot",
        "-"},
       "--plot"},
      {{"table", "--code", "1101", "--from", "1", "--to", "2", "--step", "1", "--prefix", "x"},
       "--prefix"},
      {{"table", "--code", "1101", "--summary", "--step", "1"}, "--step"},
      {{"table", "--code", "1101", "--summary", "--format", "header"}, "--format"},
      {{"turret", "--code", "1101", "--periods", "5", "--period-from", "4", "--period-to", "5"},
       "--periods"},
      {{"turret", "--code", "1101", "--periods", "5", "--format", "csv", "--top", "3"}, "--top"},
      {{"turret", "--code", "1101", "--periods", "5", "--window-step", "1"}, "--window-from"},
      {{"search", "--ncodes", "2", "--length", "8", "--length-range", "8:9"}, "--length-range"},
      {{"search", "--ncodes", "2", "--length", "8", "--identify-from", "5", "--no-identify"},
       "--identify-from"},
      {{"turret", "--code", "", "--periods", "5"}, "--code"},
  };
  for (const auto& [args, name] : conflicts)
    cases.push_back({args, {name}, 2, "contradiction or no effect"});

  // 6. Values out of range, and sizes that would overflow or blow up.
  const std::vector<std::pair<std::vector<std::string>, std::string>> ranges = {
      {{"analyze", "--code", "1101", "--window", "-1"}, "-1"},
      {{"analyze", "--code", "1101", "--window", "2", "--t1", "0"}, "--t1"},
      {{"analyze", "--code", "1101", "--window", "2", "--t1", "-5"}, "--t1"},
      {{"analyze", "--code", "1101", "--window", "2", "--t0", "9223372036854775807"}, "--t0"},
      {{"analyze", "--code", "1101", "--window", "2", "--tick-us", "0", "--turret-period-us", "9"},
       "--tick-us"},
      {{"analyze", "--code", "1101", "--window", "2", "--t1", "1", "--t0", "1", "--tick-us", "1",
        "--turret-period-us", "-9"},
       "--turret-period-us"},
      {{"curve", "--code", "1101", "--from", "3", "--to", "1"}, "--to"},
      {{"curve", "--code", "1101", "--from", "-1"}, "-1"},
      {{"table", "--code", "1101", "--from", "1", "--to", "2", "--step", "0"}, "--step"},
      {{"table", "--code", "1101", "--from", "1", "--to", "2", "--step", "-1"}, "--step"},
      {{"table", "--code", "1101", "--from", "0", "--to", "2", "--step", "1"}, "--from"},
      {{"table", "--code", "1101", "--from", "1", "--to", "1000000000", "--step", "1/1000"},
       "--step"},
      {{"simulate", "--code", "1101", "--turret-period", "0", "--window", "2"}, "--turret-period"},
      {{"simulate", "--code", "1101", "--turret-period", "-3", "--window", "2"}, "--turret-period"},
      {{"simulate", "--code", "1101", "--turret-period", "3", "--offset", "-1", "--window", "2"},
       "--offset"},
      {{"simulate", "--code", "1101", "--t1", "1", "--t0", "1", "--turret-period", "3", "--offset",
        "4", "--window", "2"},
       "--offset"},
      {{"simulate", "--code", "1101", "--turret-period", "3", "--turns", "0", "--window", "2"},
       "--turns"},
      {{"simulate", "--code", "1101", "--turret-period", "3", "--window", "-2"}, "-2"},
      {{"simulate", "--code", "1101", "--random", "0", "--window", "2"}, "--random"},
      {{"simulate", "--code", "1101", "--random", "-4", "--window", "2"}, "--random"},
      {{"simulate", "--code", "1101", "--random", "5", "--seed", "-1", "--window", "2"}, "-1"},
      {{"simulate", "--code", "1101", "--turret-period", "3", "--from", "1", "--to", "1000000000",
        "--step", "1/1000000"},
       "--step"},
      {{"simulate", "--code", "1101", "--turret-period", "3", "--from", "1", "--step", "0"},
       "--step"},
      {{"turret", "--code", "1101", "--periods", "0"}, "--periods"},
      {{"turret", "--code", "1101", "--periods", "4611686018427387904"}, "--periods"},
      {{"turret", "--code", "1101", "--periods", "5/2"}, "--periods"},
      {{"turret", "--code", "1101", "--period-from", "9", "--period-to", "5"}, "--period-to"},
      {{"turret", "--code", "1101", "--period-from", "1", "--period-to", "100000000000"},
       "period range"},
      {{"turret", "--code", "1101", "--periods", "5", "--threshold", "-1"}, "--threshold"},
      {{"turret", "--code", "1101", "--periods", "5", "--top", "-1"}, "--top"},
      {{"turret", "--code", "1101", "--periods", "5", "--threads", "-1"}, "--threads"},
      {{"turret", "--code", "1101", "--periods", "5", "--window-from", "0", "--window-to", "0"},
       "--window-to"},
      {{"turret", "--code", "1101", "--periods", "5", "--window-from", "3", "--window-to", "1"},
       "--window-to"},
      {{"turret", "--code", "1101", "--periods", "5", "--t1", "0"}, "--t1"},
      {{"candidates", "--length", "0"}, "--length"},
      {{"candidates", "--length", "65"}, "--length"},
      {{"candidates", "--length", "-8"}, "--length"},
      {{"candidates", "--length", "8", "--t1-us", "0"}, "--t1-us"},
      {{"candidates", "--length", "8", "--t1-us", "-3"}, "--t1-us"},
      {{"candidates", "--length", "8", "--tick-us", "0"}, "--tick-us"},
      {{"candidates", "--length", "8", "--t1-us", "30.85"}, "--t1-us"},
      {{"candidates", "--length", "8", "--max-zero-run", "0"}, "--max-zero-run"},
      {{"search", "--ncodes", "0", "--length", "8"}, "--ncodes"},
      {{"search", "--ncodes", "-1", "--length", "8"}, "--ncodes"},
      {{"search", "--ncodes", "1073741823"}, "--ncodes"},
      {{"search", "--ncodes", "2147483647"}, "--ncodes"},
      {{"search", "--ncodes", "2147483648"}, "--ncodes"},
      {{"search", "--ncodes", "2", "--length", "8", "--min-distance", "-1"}, "--min-distance"},
      {{"search", "--ncodes", "2", "--length", "8", "--top", "-1"}, "--top"},
      {{"search", "--ncodes", "2", "--length", "8", "--threads", "-1"}, "--threads"},
      {{"search", "--ncodes", "2", "--length-range", "9:8"}, "--length-range"},
      {{"search", "--ncodes", "2", "--length-range", "0:8"}, "--length-range"},
      {{"search", "--ncodes", "2", "--length-range", "8:99"}, "--length-range"},
      {{"search", "--ncodes", "2", "--length", "8", "--window-range", "5:1"}, "--window-range"},
      {{"search", "--ncodes", "2", "--length", "8", "--window-range", "-1:5"}, "--window-range"},
      {{"verify", "--ncodes", "0"}, "--ncodes"},
      {{"verify", "--ncodes", "-5"}, "--ncodes"},
      {{"verify", "--threads", "-1"}, "--threads"},
      {{"verify", "--ncodes", "3", "--window-range", "5:1"}, "--window-range"},
      {{"verify", "--ncodes", "3", "--window-range", "-1:5"}, "--window-range"},
      {{"verify", "--ncodes", "3", "--window-range", "100:200", "--identify-from", "150"},
       "--identify-from"},
      {{"verify", "--ncodes", "3", "--window-range-deg", "1:10"}, "--window-range-deg"},
  };
  for (const auto& [args, name] : ranges) cases.push_back({args, {name}, 2, "out of range"});

  // 8. identify, decode and plot identify in the user's units (issue 15): windows in ticks, us
  // and degrees, the turret speed.
  {
    const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> commands = {
        {{"identify"}, {"window", "window-us", "window-deg", "from-us", "from-deg", "to-us",
                        "to-deg", "turret-rps", "turret-period-us", "turret-period"}},
        {{"plot", "identify"}, {"from-us", "from-deg", "to", "to-us", "to-deg", "turret-rps"}},
        {{"decode"}, {"turret-rps", "turret-period-us"}},
    };
    for (const auto& [command, names] : commands) {
      std::vector<std::string> base{"--family", "110", "--t1", "1"};
      if (command.front() == "decode") base = join(base, {"--observed", "b 1, g 1, b 1"});
      for (const std::string& name : names)
        for (const std::string& value : bad_values("rational")) {
          // Degrees need a speed; a second speed would be refused for itself.
          const std::vector<std::string> given =
              name.ends_with("-deg") ? join(base, {"--turret-rps", "10"}) : base;
          std::vector<std::string> shown_as{"--" + name};
          if (!value.empty()) shown_as = {as_printed(value)};
          if (value.empty()) shown_as.push_back("''");
          cases.push_back({join(command, with(given, "--" + name, value)), shown_as, 2,
                           "malformed value in a unit"});
        }
    }
    const std::vector<std::pair<std::vector<std::string>, std::string>> units = {
        {{"identify", "--family", "110", "--window-deg", "2"}, "--window-deg"},
        {{"identify", "--family", "110", "--from-deg", "2"}, "--from-deg"},
        {{"plot", "identify", "--family", "110", "--to-deg", "2"}, "--to-deg"},
        {{"identify", "--family", "110", "--window-us", "-1"}, "--window-us"},
        {{"identify", "--family", "110", "--window-deg", "-1", "--turret-rps", "10"},
         "--window-deg"},
        {{"identify", "--family", "110", "--from-us", "-1"}, "--from-us"},
        {{"identify", "--family", "110", "--from-us", "9", "--to-us", "1"}, "--to-us"},
        {{"plot", "identify", "--family", "110", "--from", "9", "--to-deg", "1/10000",
          "--turret-rps", "10"},
         "--to-deg"},
        {{"identify", "--family", "110", "--window-us", "3", "--to-us", "9"}, "--window-us"},
        {{"identify", "--family", "110", "--window", "3", "--window-deg", "1"}, "--window"},
        {{"identify", "--family", "110", "--from", "3", "--from-us", "1"}, "--from"},
        {{"identify", "--family", "110", "--turret-rps", "0", "--window-deg", "1"}, "--turret-rps"},
        {{"identify", "--family", "110", "--turret-rps", "-10"}, "--turret-rps"},
        {{"identify", "--family", "110", "--turret-period-us", "0"}, "--turret-period-us"},
        {{"identify", "--family", "110", "--turret-rps", "10", "--turret-period", "5"},
         "--turret-"},
        {{"decode", "--family", "110", "--observed", "b 1", "--turret-rps", "0"}, "--turret-rps"},
        {{"plot", "identify", "--family", "110", "--window-us", "3"}, "--window-us"},
    };
    for (const auto& [args, name] : units) cases.push_back({args, {name}, 2, "window units"});
  }
  // The field (issue 17): field, assign and plot field on a small fixture field file.
  {
    const std::string f = std::string(BEAMS_SOURCE_DIR) + "/tests/data/field/small.field.json";
    const std::vector<std::pair<std::vector<std::string>, std::string>> field_rows = {
        {{"field"}, "--field"},
        {{"field", "--field", "/nonexistent/f.json"}, "--field"},
        {{"field", "--field", f, "--grid-mm", "0"}, "--grid-mm"},
        {{"field", "--field", f, "--grid-mm", "-5"}, "--grid-mm"},
        {{"field", "--field", f, "--grid-mm", "abc"}, "--grid-mm"},
        {{"field", "--field", f, "--grid-mm", "1/0"}, "--grid-mm"},
        {{"field", "--field", f, "--grid-mm", "0.001"}, "--grid-mm"},
        {{"field", "--field", f, "--monte-carlo", "1"}, "--monte-carlo"},
        {{"field", "--field", f, "--monte-carlo", "-1"}, "--monte-carlo"},
        {{"field", "--field", f, "--monte-carlo", "abc"}, "--monte-carlo"},
        {{"field", "--field", f, "--seed", "3"}, "--seed"},
        {{"field", "--field", f, "--monte-carlo", "5", "--seed", "-3"}, "--seed"},
        {{"field", "--field", f, "--format", "xml"}, "--format"},
        {{"field", "--field", f, "--threads", "-1"}, "--threads"},
        {{"field", "--field", f, "--bogus", "1"}, "--bogus"},
        {{"assign"}, "--field"},
        {{"assign", "--field", f, "--format", "csv"}, "--format"},
        {{"assign", "--field", f, "--grid-mm", "0"}, "--grid-mm"},
        {{"assign", "--field", "/nonexistent/f.json"}, "--field"},
        {{"plot", "field"}, "--field"},
        {{"plot", "field", "--field", f, "--grid-mm", "-1"}, "--grid-mm"},
        {{"plot", "field", "--field", std::string(BEAMS_SOURCE_DIR) + "/tests/data/field/report.family.json"},
         "report.family.json"},
        {{"field", "--field", f, "--time-limit", "-1"}, "--time-limit"},
        {{"assign", "--field", f, "--time-limit", "abc"}, "--time-limit"},
        // search --field: the field gives the timing, turret, timing model and window range.
        {{"search", "--field", f, "--turret-rps", "10"}, "--turret-rps"},
        {{"search", "--field", f, "--window-range", "1:2"}, "--window-range"},
        {{"search", "--field", f, "--tolerance-us", "1"}, "--tolerance-us"},
        {{"search", "--field", f, "--t1-us", "30"}, "--t1-us"},
        {{"search", "--field", f, "--no-identify"}, "--no-identify"},
        {{"search", "--field", f, "--ncodes", "2"}, "--ncodes"},
        {{"search", "--field", f, "--format", "csv"}, "--format"},
        {{"search", "--field", "/nonexistent/f.json"}, "--field"},
        {{"search", "--ncodes", "3", "--grid-mm", "10"}, "--grid-mm"},
        // search --field --plot / --monte-carlo: refused before the search, as field refuses them.
        {{"search", "--field", f, "--monte-carlo", "1"}, "--monte-carlo"},
        {{"search", "--field", f, "--monte-carlo", "abc"}, "--monte-carlo"},
        {{"search", "--field", f, "--seed", "3"}, "--seed"},
        {{"search", "--ncodes", "3", "--plot", "x.svg"}, "--plot"},
        {{"search", "--ncodes", "3", "--monte-carlo", "5"}, "--monte-carlo"},
    };
    for (const auto& [args, name] : field_rows) cases.push_back({args, {name}, 2, "field"});
  }
  // The margin axis and verify under the timing model (issue 15).
  {
    const std::vector<std::pair<std::vector<std::string>, std::string>> margin_rows = {
        {{"search", "--ncodes", "3", "--front-axis", "margins"}, "--front-axis"},
        {{"search", "--ncodes", "3", "--front-axis", ""}, "--front-axis"},
        {{"search", "--ncodes", "3", "--front-axis", "margin"}, "--front-axis"},
        {{"verify", "--ncodes", "3", "--min-margin-us", "-1"}, "--min-margin-us"},
        {{"verify", "--ncodes", "3", "--no-identify", "--min-margin-us", "1"}, "--min-margin-us"},
        {{"verify", "--ncodes", "3", "--tolerance-rel", "1"}, "--tolerance-rel"},
        {{"verify", "--ncodes", "3", "--tolerance-us", "-2"}, "--tolerance-us"},
        {{"verify", "--ncodes", "3", "--window-range-deg", "1:8", "--turret-rps", "12:10"},
         "--turret-rps"},
    };
    for (const auto& [args, name] : margin_rows) cases.push_back({args, {name}, 2, "margin"});
  }

  // 7. Output files that cannot be written (exit 1: the input was fine, the system refused).
  cases.push_back({{"plot", "curve", "--code", "1101", "-o", "/nonexistent/dir/x.svg"},
                   {"/nonexistent/dir/x.svg"},
                   1,
                   "unwritable output"});
  cases.push_back(
      {{"plot", "curve", "--code", "1101", "--output", "/"}, {"'/'"}, 1, "unwritable output"});
  cases.push_back(
      {{"plot", "curve", "--code", "1101", "--output", ""}, {"--output"}, 2, "unwritable output"});
  cases.push_back({{"simulate", "--code", "1101", "--turret-period", "3", "--from", "1", "--to",
                    "2", "--plot", "/nonexistent/p.svg"},
                   {"/nonexistent/p.svg"},
                   1,
                   "unwritable output"});
  cases.push_back({{"search", "--field",
                    std::string(BEAMS_SOURCE_DIR) + "/tests/data/field/small.field.json",
                    "--plot", "/nonexistent/dir/m.svg"},
                   {"/nonexistent/dir/m.svg"},
                   1,
                   "unwritable output"});
  return cases;
}


// ---- issue 16, files and options: hostile family files and option conflicts ----------------
// Kept apart from the table above (its own cases, its own test case) so that each block can
// grow without touching the other.

/// A hostile input whose whole error line is known: `exact` (without the prefix and newline)
/// when not empty, else any of `names`.
struct family_hostile_case {
  std::vector<std::string> args;
  std::vector<std::string> names;
  std::string exact;
  std::string category;
};

/// A folder of hostile family files, removed at the end.
struct family_folder : beams::testing::scratch_dir {
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = dir + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
};

/// A valid family file around `members` (added after the beacons) and `beacon` (the one
/// beacon's members).
std::string family_text(const std::string& members,
                        const std::string& beacon = R"("id": 1, "bits": "1110")") {
  return R"({"format": "beams-family", "version": 1, "timing": {"tick_us": "1/10", "t1_ticks": 308,
      "t0_ticks": 308}, "beacons": [{)" +
         beacon + "}]" + (members.empty() ? "" : ", " + members) + "}";
}

std::vector<family_hostile_case> family_and_option_cases(const family_folder& folder) {
  std::vector<family_hostile_case> cases;
  // 1. Bad family files, each given to every subcommand that reads --family. `problem` is what
  // follows "invalid family file 'PATH': " in the message.
  struct bad_file {
    std::string name, text, problem;
  };
  const std::vector<bad_file> files = {
      {"limits_string.json", family_text(R"("limits": "x")"),
       "limits: expected an object or null, got a string"},
      {"limits_array.json", family_text(R"("limits": [1])"),
       "limits: expected an object or null, got an array"},
      {"provenance_number.json", family_text(R"("provenance": 3)"),
       "provenance: expected an object or null, got the number 3"},
      {"scores_string.json", family_text(R"("scores": "best")"),
       "scores: expected an object or null, got a string"},
      {"zero_run_string.json", family_text(R"("limits": {"max_zero_run": "two"})"),
       "limits.max_zero_run: expected an integer, got a string"},
      {"inverted_burst.json", family_text(R"("limits": {"burst_min_us": "500", "burst_max_us": "22"})"),
       "limits.burst_min_us: 500 us is above limits.burst_max_us 22 us"},
      {"inverted_gap.json", family_text(R"("limits": {"gap_min_us": "90", "gap_max_us": "40"})"),
       "limits.gap_min_us: 90 us is above limits.gap_max_us 40 us"},
      {"negative_limit.json", family_text(R"("limits": {"gap_min_us": "-5"})"),
       "limits.gap_min_us: -5 us is negative: durations are >= 0"},
      {"burst_below_symbol.json", family_text(R"("limits": {"burst_max_us": "10"})"),
       "limits.burst_max_us: 10 us is below one 1 symbol (154/5 us): no code can meet it"},
      {"negative_window.json", family_text(R"("window": {"from_ticks": "-3", "to_ticks": "9"})"),
       "window.from_ticks: -3 is not > 0: a window has a positive width"},
      {"negative_mean.json", family_text(R"("scores": {"mean": "-1"})"),
       "scores.mean: -1 is negative"},
      {"duplicate_key.json", family_text(R"("limits": null, "limits": {"gap_min_us": "1"})"), ""},
      {"duplicate_beacon_key.json", family_text("", R"("id": 1, "bits": "1110", "bits": "1")"), ""},
      {"lone_surrogate.json", family_text(R"("provenance": {"source": "\ud800"})"), ""},
      {"invalid_utf8.json", family_text("\"provenance\": {\"source\": \"\xc3\x28\"}"), ""},
      {"cesu8.json", family_text("\"provenance\": {\"source\": \"\xed\xa0\x80\"}"), ""},
  };
  struct consumer {
    std::vector<std::string> before, after;
  };
  const std::vector<consumer> consumers = {
      {{"check", "--family"}, {}},
      {{"export", "--family"}, {}},
      {{"export", "--format", "json", "--family"}, {}},
      {{"analyze", "--window", "2", "--family"}, {}},
      {{"identify", "--family"}, {}},
  };
  for (std::size_t f = 0; f < files.size(); ++f) {
    const bad_file& file = files[f];
    const std::string path = folder.write(file.name, file.text);
    for (std::size_t c = 0; c < consumers.size(); ++c) {
      std::vector<std::string> args = consumers[c].before;
      args.push_back(path);
      args.insert(args.end(), consumers[c].after.begin(), consumers[c].after.end());
      // The exact message for the first two consumers of each file whose problem is known.
      const std::string exact = !file.problem.empty() && c < 2
                                    ? "invalid family file '" + path + "': " + file.problem
                                    : "";
      cases.push_back({args, {"'" + path + "'"}, exact, "hostile family file"});
    }
  }
  // Duplicate keys and UTF-8: the JSON parser's message, naming the key.
  cases.push_back({{"check", "--family", folder.dir + "/duplicate_key.json"},
                   {},
                   "invalid family file '" + folder.dir +
                       "/duplicate_key.json': not JSON: json: duplicate key \"limits\" at offset 168",
                   "duplicate key"});
  cases.push_back({{"check", "--family", folder.dir + "/duplicate_beacon_key.json"},
                   {"duplicate key \"bits\""},
                   "",
                   "duplicate key"});
  cases.push_back({{"check", "--family", folder.dir + "/lone_surrogate.json"},
                   {"lone high surrogate"},
                   "",
                   "lone surrogate"});
  // 2. Files that are not family files at all: a directory, an endless device, too large,
  // empty, missing. Every reader of --family.
  const std::string big = folder.write("big.json", std::string((8u << 20) + 1, ' '));
  const std::string empty = folder.write("empty.json", "");
  const std::string missing = folder.dir + "/missing.json";
  const std::vector<std::vector<std::string>> readers = {
      {"check", "--family"},       {"export", "--family"},
      {"analyze", "--window", "2", "--family"}, {"curve", "--family"},
      {"identify", "--family"},    {"decode", "--observed", "b 30.8", "--family"},
      {"plot", "identify", "-o", folder.dir + "/p.svg", "--family"}};
  for (std::size_t k = 0; k < readers.size(); ++k) {
    auto with_file = [&](const std::string& path) {
      std::vector<std::string> args = readers[k];
      args.push_back(path);
      return args;
    };
    cases.push_back({with_file(folder.dir), {},
                     "cannot read --family '" + folder.dir + "': it is a directory, not a file",
                     "directory as --family"});
    cases.push_back({with_file(big), {},
                     "invalid --family '" + big + "': larger than 8 MiB, the most this file may hold",
                     "oversized --family"});
    cases.push_back({with_file(missing), {},
                     "cannot read --family '" + missing + "': No such file or directory",
                     "missing --family"});
    cases.push_back({with_file(empty), {"'" + empty + "'"}, "", "empty --family"});
    if (access("/dev/zero", R_OK) == 0 && k < 3)
      cases.push_back({with_file("/dev/zero"), {},
                       "invalid --family '/dev/zero': larger than 8 MiB, the most this file may hold",
                       "endless --family"});
  }
  // 3. Timing given twice: refused identically by every subcommand that takes symbols.
  const std::string both = "give the symbol durations in ticks (--t1/--t0) or in us "
                           "(--t1-us/--t0-us), not both (got --";
  const std::vector<std::vector<std::string>> timed = {
      {"identify", "--family", "1101", "0111"},
      {"decode", "--family", "1101", "0111", "--observed", "b 30.8"},
      {"plot", "identify", "--family", "1101", "0111", "-o", folder.dir + "/t.svg"},
      {"analyze", "--code", "1101", "--window", "2"},
      {"curve", "--code", "1101"},
      {"table", "--code", "1101", "--from", "1", "--to", "2", "--step", "1"},
      {"candidates", "--length", "6"},
  };
  const std::vector<std::pair<std::vector<std::string>, std::string>> pairs = {
      {{"--t1", "1", "--t1-us", "30.8"}, "t1 and --t1-us)"},
      {{"--t0", "2", "--t0-us", "30.8"}, "t0 and --t0-us)"},
      {{"--t1", "308", "--t0-us", "61.6"}, "t1 and --t0-us)"},
  };
  for (const auto& command : timed)
    for (const auto& [extra, tail] : pairs) {
      std::vector<std::string> args = command;
      args.insert(args.end(), extra.begin(), extra.end());
      cases.push_back({args, {}, both + tail, "timing given twice"});
    }
  // A family file brings its own timing: any timing option beside it is refused.
  const std::string good = folder.write("good.json", family_text(""));
  const std::vector<std::vector<std::string>> timing_options = {
      {"--t1", "2"}, {"--t1-us", "61.6"}, {"--tick-us", "0.2"}};
  const std::vector<std::vector<std::string>> file_readers = {
      {"identify", "--family", good}, {"decode", "--observed", "b 30.8", "--family", good}};
  for (const std::vector<std::string>& extra : timing_options)
    for (const std::vector<std::string>& command : file_readers) {
      std::vector<std::string> args = command;
      args.insert(args.end(), extra.begin(), extra.end());
      cases.push_back({args, {"'" + good + "'"}, "", "timing beside a family file"});
    }
  // 4. Options that do not apply.
  cases.push_back({{"export", "--family", good, "--format", "json", "--prefix", "x"},
                   {},
                   "--prefix 'x' names the C header's identifiers: it does not apply to --format "
                   "json",
                   "option that does not apply"});
  cases.push_back({{"export", "--format", "json", "--prefix", "beams", "--family", good},
                   {"--prefix"},
                   "",
                   "option that does not apply"});
  // 5. Negative (and empty) windows, named by the option as typed, in its unit.
  const std::vector<std::pair<std::vector<std::string>, std::string>> windows = {
      {{"identify", "--family", "1101", "0111", "--window=-1"},
       "invalid --window '-1': must be > 0 ticks"},
      {{"identify", "--family", "1101", "0111", "--window", "0"},
       "invalid --window '0': must be > 0 ticks"},
      {{"identify", "--family", "1101", "0111", "--window=-1/2"},
       "invalid --window '-1/2': must be > 0 ticks"},
      {{"identify", "--family", "1101", "0111", "--from=-3", "--to", "5"},
       "invalid --from '-3': must be >= 0 ticks"},
      {{"identify", "--family", "1101", "0111", "--from", "1", "--to", "0"},
       "invalid --to '0': must be > 0 ticks"},
      {{"identify", "--family", "1101", "0111", "--from", "9", "--to", "5"},
       "contradictory --from '9' --to '5': A is above B"},
      {{"identify", "--family", good, "--window=-2"}, "invalid --window '-2': must be > 0 ticks"},
      {{"analyze", "--code", "1101", "--window=-1"},
       "invalid --window '-1': a window width must be >= 0"},
      {{"analyze", "--code", "1101", "--window-us=-30.8"},
       "invalid --window-us '-30.8': a window width must be >= 0"},
      {{"analyze", "--code", "1101", "--turret-rps", "10", "--window-deg=-1"},
       "invalid --window-deg '-1': a window width must be >= 0"},
      {{"analyze", "--family", good, "--window=-5"},
       "invalid --window '-5': a window width must be >= 0"},
  };
  for (const auto& [args, exact] : windows) cases.push_back({args, {}, exact, "negative window"});
  return cases;
}

std::string shown(const std::vector<std::string>& args) {
  std::string text;
  for (const std::string& a : args) text += " [" + beams::output::escaped(a) + "]";
  return text;
}

}  // namespace

TEST_SUITE("cli_hostile") {
  TEST_CASE("every malformed input gets one error line naming it, the right status, nothing else") {
    const std::vector<hostile_case> cases = hostile_cases();
    MESSAGE(cases.size(), " malformed invocations");
    CHECK(cases.size() >= 300);
    std::size_t failures = 0;
    for (const hostile_case& c : cases) {
      const beams::testing::cli_outcome r = beams::testing::run_cli(c.args);
      const std::string& err = r.err;
      const bool one_line =
          !err.empty() && err.back() == '\n' && std::count(err.begin(), err.end(), '\n') == 1;
      const bool prefixed = err.starts_with("beams-design: error: ");
      const bool named = std::any_of(c.names.begin(), c.names.end(), [&](const std::string& n) {
        return err.find(n) != std::string::npos;
      });
      const bool ok = r.status == c.status && one_line && prefixed && named && r.out.empty();
      if (!ok) {
        ++failures;
        INFO(c.category, ":", shown(c.args));
        INFO("status ", r.status, " (expected ", c.status, "), stdout ", r.out.size(), " bytes");
        INFO("stderr: ", beams::output::escaped(err));
        INFO("expected one of:", shown(c.names));
        CHECK(ok);
      }
    }
    CHECK(failures == 0);
  }

  TEST_CASE("a bare beams-design and a plot without picture give one error and one hint line") {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{}, std::vector<std::string>{"plot"}}) {
      const beams::testing::cli_outcome r = beams::testing::run_cli(args);
      CHECK(r.status == 2);
      CHECK(r.out.empty());
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 2);
      CHECK(r.err.starts_with("beams-design: error: "));
      CHECK(r.err.find("\nbeams-design: hint: ") != std::string::npos);
      CHECK(r.err.find("usage") == std::string::npos);
    }
  }

  TEST_CASE("hostile family files and conflicting options: one line naming the input, status 2") {
    const family_folder folder;
    const std::vector<family_hostile_case> cases = family_and_option_cases(folder);
    MESSAGE(cases.size(), " hostile family files and option conflicts");
    CHECK(cases.size() >= 60);
    const auto exact_count = std::count_if(cases.begin(), cases.end(),
                                           [](const family_hostile_case& c) { return !c.exact.empty(); });
    CHECK(exact_count * 4 >= static_cast<std::ptrdiff_t>(cases.size()));  // a quarter, at least
    std::size_t failures = 0;
    for (const family_hostile_case& c : cases) {
      const beams::testing::cli_outcome r = beams::testing::run_cli(c.args);
      const std::string& err = r.err;
      const bool one_line =
          !err.empty() && err.back() == '\n' && std::count(err.begin(), err.end(), '\n') == 1;
      const bool prefixed = err.starts_with("beams-design: error: ");
      const bool named =
          c.exact.empty()
              ? std::any_of(c.names.begin(), c.names.end(),
                            [&](const std::string& n) { return err.find(n) != std::string::npos; })
              : err == "beams-design: error: " + c.exact + "\n";
      const bool ok = r.status == 2 && one_line && prefixed && named && r.out.empty();
      if (!ok) {
        ++failures;
        INFO(c.category, ":", shown(c.args));
        INFO("status ", r.status, ", stdout ", r.out.size(), " bytes");
        INFO("stderr: ", beams::output::escaped(err));
        INFO("expected: ", c.exact.empty() ? shown(c.names) : c.exact);
        CHECK(ok);
      }
    }
    CHECK(failures == 0);
  }
}

// ---- Round two (docs/cli.md): identify, decode, plot identify, check, export, the operating
// range, refusals before a blow-up and stopping options. A case with `exact` must print that
// one message and nothing else.

namespace {

struct exact_case {
  hostile_case c;
  std::string exact;  ///< the whole message after "beams-design: error: ", or empty
};

/// The message parse_rational gives each malformed rational (src/rational.cpp).
std::string rational_message(const std::string& option, const std::string& value) {
  if (value == "abc" || value.empty())
    return "invalid --" + option + " '" + value + "': expected a number such as 5, 5/2 or 2.5";
  if (value == "1/0") return "invalid --" + option + " '1/0': zero denominator";
  if (value == "2/3/4") return "invalid --" + option + " '2/3/4': expected p/q with integers p and q";
  return "";
}

std::vector<subcommand_spec> round_two_subcommands(const std::string& family_path) {
  return {
      {{"identify"},
       {"--family", "11010", "11110", "--window", "3000"},
       {{"t1-us", "rational"},
        {"t0-us", "rational"},
        {"tick-us", "rational"},
        {"tolerance-us", "rational"},
        {"turret-period-us", "rational"},
        {"window", "rational"},
        {"from", "rational"},
        {"to", "rational"},
        {"t1", "integer"},
        {"t0", "integer"},
        {"format", "format"}}},
      {{"decode"},
       {"--family", "11010", "11110", "--observed", "b 30.8, g 30.8, b 30.8"},
       {{"t1-us", "rational"},
        {"t0-us", "rational"},
        {"tick-us", "rational"},
        {"tolerance-us", "rational"},
        {"turret-period-us", "rational"},
        {"t1", "integer"},
        {"t0", "integer"},
        {"format", "format"}}},
      {{"plot", "identify"},
       {"--family", "11010", "11110", "--to", "3000"},
       {{"from", "rational"},
        {"to", "rational"},
        {"t1-us", "rational"},
        {"tick-us", "rational"},
        {"tolerance-us", "rational"},
        {"t1", "integer"}}},
      {{"check"},
       {"--family", family_path},
       {{"burst-us", "us_range"},
        {"gap-us", "us_range"},
        {"window-range", "range"},
        {"window-range-us", "range"},
        {"top", "integer"},
        {"min-distance", "integer"},
        {"threads", "integer"},
        {"time-limit", "rational"},
        {"format", "format"}}},
      {{"export"}, {"--family", family_path}, {{"format", "format"}}},
      {{"search"},
       {"--ncodes", "2", "--length", "8", "--turret-rps", "10"},
       {{"window-range-us", "range"},
        {"window-range-deg", "range"},
        {"identify-from", "rational"},
        {"identify-from-us", "rational"},
        {"identify-from-deg", "rational"},
        {"turret-rps", "rational"},
        {"time-limit", "rational"}}},
      {{"search"},
       {"--ncodes", "2", "--length", "8"},
       {{"turret-period-us", "rational"}, {"turret-period", "rational"}}},
      {{"verify"},
       {"--ncodes", "1"},
       {{"window-range-us", "range"},
        {"identify-from", "rational"},
        {"time-limit", "rational"},
        {"save-no-such", "format"}}},
  };
}

std::vector<exact_case> round_two_cases(const std::string& family_path) {
  std::vector<exact_case> cases;
  // 1. Malformed values of every option of the new subcommands and of the operating range.
  for (const subcommand_spec& s : round_two_subcommands(family_path))
    for (const option_spec& o : s.options) {
      if (o.name == "save-no-such") continue;
      for (const std::string& value : bad_values(o.kind)) {
        std::vector<std::string> names{"--" + o.name};
        if (!value.empty()) names = {as_printed(value)};
        if (value.empty()) names.push_back("''");
        if (o.kind.ends_with("range"))
          for (std::size_t at = 0, colon; at <= value.size(); at = colon + 1) {
            colon = std::min(value.find(':', at), value.size());
            if (colon > at) names.push_back("'" + as_printed(value.substr(at, colon - at)) + "'");
          }
        std::string exact;
        if (o.kind == "rational") exact = rational_message(o.name, value);
        if (o.kind == "range" && value == "9:1")
          exact = "contradictory --" + o.name + " '9:1': A is above B";
        cases.push_back(
            {{join(s.command, with(s.base, "--" + o.name, value)), names, 2, "malformed value"},
             exact});
      }
    }
  // 2. Hand-written: observations, sizes that would blow up, conflicts, ranges in the user's
  // unit, stopping options. {args, a name the message shows, the exact message or ""}.
  const std::vector<std::string> fam{"--family", "01111111", "01011111"};
  // A 1000-bit code with runs of every length (a fixed pseudo-random draw), and a 20k-bit one
  // of 10000 bursts.
  std::string code_1000;
  for (std::uint32_t x = 12345; code_1000.size() < 1000;) {
    x = x * 1103515245u + 12345u;
    code_1000 += (x >> 16) % 3 == 0 ? '0' : '1';
  }
  std::string code_20k;
  for (int k = 0; k < 10000; ++k) code_20k += "01";
  struct row {
    std::vector<std::string> args;
    std::string name, exact;
  };
  const std::vector<row> rows = {
      // decode --observed
      {join({"decode"}, join(fam, {"--observed", ""})), "--observed", ""},
      {join({"decode"}, join(fam, {"--observed", "x 5"})), "x 5",
       "invalid --observed 'x 5': item 1 'x 5' is not 'b DURATION' or 'g DURATION' (us)"},
      {join({"decode"}, join(fam, {"--observed", "g 5"})), "g 5",
       "invalid --observed 'g 5': item 1 should be a burst 'b' (bursts and gaps alternate, "
       "starting and ending with a burst)"},
      {join({"decode"}, join(fam, {"--observed", "b 5, b 5"})), "b 5, b 5",
       "invalid --observed 'b 5, b 5': item 2 should be a gap 'g' (bursts and gaps alternate, "
       "starting and ending with a burst)"},
      {join({"decode"}, join(fam, {"--observed", "b 5, g 5"})), "b 5, g 5",
       "invalid --observed 'b 5, g 5': it must end with a burst 'b DURATION'"},
      {join({"decode"}, join(fam, {"--observed", "b 0"})), "b 0",
       "invalid --observed 'b 0': duration '0' must be > 0 us"},
      {join({"decode"}, join(fam, {"--observed", "b -5"})), "b -5",
       "invalid --observed 'b -5': duration '-5' must be > 0 us"},
      {join({"decode"}, join(fam, {"--observed", "b abc"})), "abc",
       "invalid --observed 'abc': expected a number such as 5, 5/2 or 2.5"},
      {join({"decode"}, join(fam, {"--observed", "b 5,"})), "b 5,", ""},
      {join({"decode"}, join(fam, {"--observed", "b5"})), "b5", ""},
      {join({"decode"}, join(fam, {"--observed", "b 1/0"})), "1/0",
       "invalid --observed '1/0': zero denominator"},
      {join({"decode"}, join(fam, {"--observed", "\x1b[2J"})), "\\x1B[2J", ""},
      {{"decode", "--observed", "b 5"}, "--family", ""},
      {join({"decode"}, fam), "--observed",
       "missing --observed: give the durations, e.g. --observed \"b 20, g 30.8, b 5\""},
      // identify and plot identify: sizes refused before the work, naming what was typed
      {join({"identify"}, join(fam, {"--window", "1000000000000"})), "--window '1000000000000'",
       ""},
      {join({"identify"}, join(fam, {"--from", "0", "--to", "1000000"})),
       "--from '0' --to '1000000'", ""},
      {join({"plot", "identify"}, join(fam, {"--from", "0", "--to", "1000000"})),
       "--from 0 --to 1000000", ""},
      {{"identify", "--family", code_1000, "01011111"}, "piece evaluations", ""},
      {{"plot", "identify", "--family", code_1000, "01011111"}, "piece evaluations", ""},
      {{"identify", "--family", code_20k, "01011111"}, "--family", ""},
      {{"identify", "--family", code_20k, "01011111", "--window", "5000"}, "--family", ""},
      {join({"identify"}, join(fam, {"--window", "-1"})), "-1", ""},
      {join({"identify"}, join(fam, {"--from", "-1"})), "-1", ""},
      {join({"identify"}, join(fam, {"--from", "9", "--to", "3"})), "--to", ""},
      {join({"identify"}, join(fam, {"--window", "5", "--from", "1"})), "--window",
       "give either --window or --from/--to, not both (got --window '5' and --from '1')"},
      {join({"identify"}, join(fam, {"--tolerance-us", "-1"})), "--tolerance-us",
       "invalid --tolerance-us '-1': must be >= 0"},
      {join({"identify"}, join(fam, {"--tick-us", "0"})), "--tick-us",
       "invalid --tick-us '0': must be > 0"},
      {join({"identify"}, join(fam, {"--turret-period-us", "0"})), "--turret-period-us",
       "invalid --turret-period-us '0': must be > 0"},
      {join({"identify"}, join(fam, {"--t0", "5", "--t1-us", "30.8"})), "--t0", ""},
      {join({"identify"}, join(fam, {"--t1", "0"})), "--t1", ""},
      {join({"identify"}, join(fam, {"--t1-us", "30.85"})), "--t1-us", ""},
      {{"identify"}, "--family",
       "missing --family: give the codes, e.g. --family paper:1 paper:2"},
      {{"identify", "--family", "0000"}, "0000", ""},
      {{"identify", "--family", "1021", "11"}, "1021", ""},
      {{"identify", "--family", "paper:9"}, "paper:9", ""},
      {join({"plot", "identify"}, join(fam, {"--from", "-1"})), "-1", ""},
      {join({"plot", "identify"}, join(fam, {"--tolerance-us", "-1"})), "--tolerance-us",
       "invalid --tolerance-us '-1': must be >= 0"},
      {join({"plot", "identify"}, join(fam, {"--output", ""})), "--output",
       "invalid --output '': expected a file name or -"},
      // candidates: a listing that would not end
      {{"candidates", "--length", "64"}, "--length 64", ""},
      {{"candidates", "--length", "40", "--format", "csv"}, "--length 40", ""},
      // verify: the ceiling up front, naming --ncodes
      {{"verify", "--ncodes", "11"}, "--ncodes 11", ""},
      {{"verify", "--ncodes", "12", "--format", "json"}, "--ncodes 12", ""},
      // search: --save and --save-rank before the work
      {{"search", "--ncodes", "2", "--length", "8", "--save-rank", "99", "--save", "x.json"},
       "--save-rank 99", "invalid --save-rank 99: above --top 10, the ranks computed"},
      {{"search", "--ncodes", "2", "--length", "8", "--save-rank", "0", "--save", "x.json"},
       "--save-rank 0", "invalid --save-rank 0: must be >= 1"},
      {{"search", "--ncodes", "2", "--length", "8", "--save-rank", "2"}, "--save-rank",
       "--save-rank needs --save FILE"},
      {{"search", "--ncodes", "2", "--length", "8", "--save", ""}, "--save",
       "invalid --save '': expected a file name or -"},
      // the stopping options
      {{"search", "--ncodes", "2", "--length", "8", "--time-limit", "2e9"}, "2e9",
       "invalid --time-limit '2e9': expected seconds in 0..1e9 (0: no limit)"},
      {{"search", "--ncodes", "2", "--length", "8", "--time-limit", "-1"}, "-1",
       "invalid --time-limit '-1': expected seconds in 0..1e9 (0: no limit)"},
      {{"search", "--ncodes", "2", "--length", "8", "--time-limit", "1e999"}, "1e999",
       "invalid --time-limit '1e999': expected seconds such as 30, 2.5 or 1e9"},
      {{"search", "--ncodes", "2", "--length", "8", "--time-limit", "1e"}, "1e",
       "invalid --time-limit '1e': expected seconds such as 30, 2.5 or 1e9"},
      {{"search", "--ncodes", "2", "--length", "8", "--time-limit", "e5"}, "e5",
       "invalid --time-limit 'e5': expected seconds such as 30, 2.5 or 1e9"},
      {{"search", "--ncodes", "2", "--length", "8", "--time-limit", "1e+-3"}, "1e+-3",
       "invalid --time-limit '1e+-3': expected seconds such as 30, 2.5 or 1e9"},
      // the operating range, named as typed, in the user's unit
      {{"search", "--ncodes", "2", "--length", "8", "--window-range-us", "-1:5"},
       "--window-range-us", "invalid --window-range-us '-1:5': A must be >= 0"},
      {{"search", "--ncodes", "2", "--length", "8", "--window-range-deg", "-1:5", "--turret-rps",
        "10"},
       "--window-range-deg", "invalid --window-range-deg '-1:5': A must be >= 0"},
      {{"search", "--ncodes", "2", "--length", "8", "--window-range-us", "5:"},
       "--window-range-us", "invalid --window-range-us '5:': expected A:B with both ends"},
      {{"search", "--ncodes", "2", "--length", "8", "--window-range-us", "100:200",
        "--identify-from-us", "150"},
       "--identify-from-us",
       "invalid --identify-from-us '150': above the start of --window-range-us '100:200'; below "
       "W_id sigma^2_id depends on the whole family, so start the range there or identify from "
       "its start"},
      {{"verify", "--ncodes", "3", "--window-range-deg", "1:10", "--turret-rps", "10",
        "--identify-from-deg", "2"},
       "--identify-from-deg", ""},
      {{"search", "--ncodes", "2", "--length", "8", "--identify-from-us", "-3"},
       "--identify-from-us", "invalid --identify-from-us '-3': a window width is >= 0"},
      {{"search", "--ncodes", "2", "--length", "8", "--window-range-us", "1:1e30"}, "1e30", ""},
      {{"search", "--ncodes", "2", "--length", "8", "--window-range", "1:9", "--window-range-us",
        "1:9"},
       "--window-range-us", ""},
      {{"search", "--ncodes", "2", "--length", "8", "--identify-from", "1", "--identify-from-us",
        "1"},
       "--identify-from-us", ""},
      {{"search", "--ncodes", "2", "--length", "8", "--window-range-deg", "1:9"},
       "--window-range-deg", ""},
      {{"search", "--ncodes", "2", "--length", "8", "--turret-rps", "0", "--window-range-deg",
        "1:9"},
       "--turret-rps", ""},
      {{"search", "--ncodes", "2", "--length", "8", "--turret-rps", "10", "--turret-period-us",
        "5"},
       "--turret", ""},
      // check and export
      {{"check", "--family", family_path, "--top", "0"}, "--top", "invalid --top 0: must be >= 1"},
      {{"check", "--family", family_path, "--window-range", "5:"}, "--window-range",
       "invalid --window-range: expected A:B with both ends"},
      {{"check", "--family", family_path, "--format", "csv"}, "csv", ""},
      {{"check"}, "--family", ""},
      {{"export", "--family", family_path, "--format", "csv"}, "csv", ""},
      {{"export"}, "--family", ""},
  };
  for (const row& r : rows) cases.push_back({{r.args, {r.name}, 2, "round two"}, r.exact});
  return cases;
}

}  // namespace

TEST_SUITE("cli_hostile") {
  TEST_CASE("round two: identify, decode, plot identify, check, export, sizes and stopping") {
    const std::string family_path =
        "/tmp/beams_hostile_family_" + std::to_string(::getpid()) + ".json";
    const beams::testing::cli_outcome saved = beams::testing::run_cli(
        {"search", "--ncodes", "2", "--length", "8", "--save", family_path, "--top", "1"});
    REQUIRE(saved.status == 0);
    const std::vector<exact_case> cases = round_two_cases(family_path);
    const auto exact = std::count_if(cases.begin(), cases.end(),
                                     [](const exact_case& c) { return !c.exact.empty(); });
    MESSAGE(cases.size(), " malformed invocations, ", exact, " with their exact message");
    CHECK(cases.size() >= 150);
    CHECK(4 * exact >= static_cast<long>(cases.size()));
    std::size_t failures = 0;
    for (const exact_case& e : cases) {
      const hostile_case& c = e.c;
      const beams::testing::cli_outcome r = beams::testing::run_cli(c.args);
      const std::string& err = r.err;
      const bool one_line =
          !err.empty() && err.back() == '\n' && std::count(err.begin(), err.end(), '\n') == 1;
      const bool prefixed = err.starts_with("beams-design: error: ");
      const bool named = std::any_of(c.names.begin(), c.names.end(), [&](const std::string& n) {
        return err.find(n) != std::string::npos;
      });
      const bool as_expected =
          e.exact.empty() || err == "beams-design: error: " + e.exact + "\n";
      const bool ok =
          r.status == c.status && one_line && prefixed && named && as_expected && r.out.empty();
      if (!ok) {
        ++failures;
        INFO(c.category, ":", shown(c.args));
        INFO("status ", r.status, " (expected ", c.status, "), stdout ", r.out.size(), " bytes");
        INFO("stderr: ", beams::output::escaped(err));
        INFO("expected one of:", shown(c.names), e.exact.empty() ? "" : " exactly: " + e.exact);
        CHECK(ok);
      }
    }
    CHECK(failures == 0);
    std::remove(family_path.c_str());
  }
}
