// Hostile input at the command line: hundreds of malformed invocations, each refused with one line.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cli_runner.hpp"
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
    };
    for (const auto& [args, name] : field_rows) cases.push_back({args, {name}, 2, "field"});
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
}
