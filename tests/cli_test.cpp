// End-to-end tests of the beams-design executable: JSON/CSV against the library, bad input.
#include <doctest/doctest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "beams/analysis.hpp"
#include "beams/code.hpp"
#include "beams/curve.hpp"
#include "beams/json.hpp"
#include "beams/rational.hpp"
#include "cli_runner.hpp"

namespace {

using beams::json;
using beams::rational;

using outcome = beams::testing::cli_outcome;

outcome run(const std::vector<std::string>& args) {
  return beams::testing::run_cli(args);
}

rational exact(const json& value) {
  return beams::parse_rational(value.as_string(), "json");
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) fields.push_back(field);
  return fields;
}

/// A usage error: status 2, nothing on stdout, one line on stderr naming `named`.
void check_usage_error(const std::vector<std::string>& args, const std::string& named) {
  std::string shown;
  for (const auto& a : args) shown += " '" + a + "'";
  INFO("beams-design", shown);
  const outcome r = run(args);
  INFO("stderr: ", r.err);
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  REQUIRE_FALSE(r.err.empty());
  CHECK(r.err.back() == '\n');
  CHECK(r.err.find('\n') == r.err.size() - 1);  // exactly one line
  CHECK(r.err.rfind("beams-design: error: ", 0) == 0);
  CHECK(r.err.find(named) != std::string::npos);
}

}  // namespace

TEST_SUITE("cli") {
  TEST_CASE("search over an operating range: identified, proven, scores in degrees^2") {
    // The report's hardware (turret period 998400 ticks) at 1..10 degrees: 1 degree is
    // 998400 / 360 ticks. The JSON's deg^2 must be the ticks^2 score times (360/998400)^2.
    // Lengths 8..16: the default under identification runs to 25 bits, slow under sanitizers.
    const outcome o = run({"search", "--ncodes", "5", "--window-range-deg", "1:10",
                           "--turret-period", "998400", "--length-range", "8:16", "--top", "2",
                           "--format", "json"});
    REQUIRE(o.status == 0);
    const json j = json::parse(o.out);
    CHECK(j.at("proven_optimal").as_bool());
    const json& best = j.at("ranked").at(std::size_t{0});
    const rational deg = rational(360, 998400);
    CHECK(exact(best.at("worst_units").at("deg2")) == exact(best.at("worst")) * deg * deg);
    CHECK(exact(best.at("mean_units").at("us2")) == exact(best.at("mean")) * rational(1, 100));
    // Identified from 1 degree on: W_id <= 998400 / 360 ticks.
    CHECK(beams::parse_rational(best.at("w_id_ticks").as_string(), "w_id") <= rational(998400, 360));
    const outcome text = run({"search", "--ncodes", "5", "--window-range-deg", "1:10",
                              "--turret-period", "998400", "--length-range", "8:16", "--top",
                              "1"});
    CHECK(text.out.find("optimality: proven") != std::string::npos);
    CHECK(text.out.find("deg^2") != std::string::npos);
  }

  TEST_CASE("search --time-limit stops like Ctrl-C: a partial result, said so") {
    // 0.7 s in a release build (0.37 s over 16:20 failed once under ASan by finishing first).
    const outcome o = run({"search", "--ncodes", "12", "--min-distance", "3", "--length-range",
                           "16:24", "--time-limit", "0.01", "--top", "1"});
    CHECK(o.status == 1);
    CHECK(o.err.find("time limit of 0.01 s reached") != std::string::npos);
    CHECK(o.out.find("optimality:") != std::string::npos);
    const outcome bad = run({"search", "--ncodes", "2", "--time-limit", "-1"});
    CHECK(bad.status == 2);
    CHECK(bad.err.find("--time-limit") != std::string::npos);
  }

  TEST_CASE("analyze --format json carries the library's exact values") {
    struct probe {
      std::string spec;
      long t1, t0;
      std::string window;
    };
    for (const probe& p :
         {probe{"paper:2", 1, 1, "5/2"}, probe{"paper:4", 308, 308, "3500"},
          probe{"1100101000", 2, 3, "7/3"}, probe{"10001", 1, 1, "0.5"}, probe{"111", 1, 1, "4"}}) {
      INFO(p.spec, " t1=", p.t1, " t0=", p.t0, " W=", p.window);
      const outcome r = run({"analyze", "--code", p.spec, "--t1", std::to_string(p.t1), "--t0",
                             std::to_string(p.t0), "--window", p.window, "--format", "json"});
      REQUIRE(r.status == 0);
      CHECK(r.err.empty());
      const json doc = json::parse(r.out);
      const beams::code c = beams::code::parse(p.spec, p.t1, p.t0);
      const rational w = beams::parse_rational(p.window, "W");
      const beams::window_analysis a = beams::analyze_window(c, w);
      CHECK(doc.at("code").as_string() == c.label());
      CHECK(doc.at("period").number_text() == std::to_string(c.period()));
      CHECK(exact(doc.at("window")) == w);
      CHECK(exact(doc.at("p_detect")) == a.p_detect);
      CHECK(exact(doc.at("bound")) == a.bound);
      CHECK(exact(doc.at("bias")) == a.moments.mean_error);
      CHECK(exact(doc.at("variance")) == a.moments.var_error);
      CHECK(doc.at("case").as_string() == a.case_label);
      const json& m = doc.at("moments");
      CHECK(exact(m.at("mean_entering")) == a.moments.mean_entering);
      CHECK(exact(m.at("mean_leaving")) == a.moments.mean_leaving);
      CHECK(exact(m.at("var_entering")) == a.moments.var_entering);
      CHECK(exact(m.at("var_leaving")) == a.moments.var_leaving);
      CHECK(exact(m.at("covariance")) == a.moments.covariance);
      const json& support = doc.at("support");
      REQUIRE(support.size() == a.support.size());
      rational total = 0;
      for (std::size_t k = 0; k < a.support.size(); ++k) {
        const json& s = support.at(k);
        const beams::support_piece& piece = a.support[k];
        CHECK(s.at("kind").as_string() == beams::to_string(piece.kind));
        CHECK(exact(s.at("er_from")) == piece.er_from);
        CHECK(exact(s.at("ef_from")) == piece.ef_from);
        CHECK(exact(s.at("er_to")) == piece.er_to);
        CHECK(exact(s.at("ef_to")) == piece.ef_to);
        CHECK(exact(s.at("weight")) == piece.weight);
        total += exact(s.at("weight"));
      }
      CHECK(total == 1);
    }
  }

  TEST_CASE("analyze reads decimal and fractional windows alike and prints text by default") {
    const outcome decimal = run({"analyze", "--t1", "1", "--t0", "1", "--code", "paper:1",
                                 "--window", "2.5", "--format", "json"});
    const outcome fraction = run({"analyze", "--t1", "1", "--t0", "1", "--code", "paper:1",
                                  "--window", "5/2", "--format", "json"});
    REQUIRE(decimal.status == 0);
    REQUIRE(fraction.status == 0);
    CHECK(decimal.out == fraction.out);
    // Decimals below 1 and leading zeros are decimal (not octal).
    for (const auto& [text, value] :
         {std::pair{"0.125", "1/8"}, std::pair{"0.8", "4/5"}, std::pair{"010", "10"}}) {
      const outcome r = run({"analyze", "--t1", "1", "--t0", "1", "--code", "paper:1", "--window",
                             text, "--format", "json"});
      REQUIRE(r.status == 0);
      CHECK(json::parse(r.out).at("window").as_string() == value);
    }
    const outcome text =
        run({"analyze", "--t1", "1", "--t0", "1", "--code", "paper:1", "--window", "5/2"});
    REQUIRE(text.status == 0);
    // P_C(1/2) / 36 for C_1 at W = 5/2 = (3 - 3/2 + 3/4 + 1/8) / 4 / 36 = 19/1152.
    CHECK(text.out.find("19/1152") != std::string::npos);
    CHECK(text.out.find("case      C") != std::string::npos);
  }

  TEST_CASE("analyze at W = 0 reports no detection, with null statistics") {
    const outcome r = run({"analyze", "--t1", "1", "--t0", "1", "--code", "paper:3", "--window",
                           "0", "--format", "json"});
    REQUIRE(r.status == 0);
    const json doc = json::parse(r.out);
    CHECK(exact(doc.at("p_detect")) == 0);
    CHECK(doc.at("variance").is_null());
    CHECK(doc.at("support").size() == 0);
    CHECK(doc.at("case").as_string() == "none");
  }

  TEST_CASE("analyze with --tick-us and --turret-period-us gives Table 1's degrees") {
    const outcome r =
        run({"analyze", "--code", "paper:1", "--t1", "308", "--t0", "308", "--window", "3696",
             "--tick-us", "0.1", "--turret-period-us", "99840", "--format", "json"});
    REQUIRE(r.status == 0);
    const json units = json::parse(r.out).at("units");
    CHECK(exact(units.at("degrees_per_tick")) == rational(36, 99840));
    CHECK(units.at("bound_sigma_deg_approx").as_double() == doctest::Approx(0.0185).epsilon(0.003));
    CHECK(units.at("old_bound_sigma_deg_approx").as_double() ==
          doctest::Approx(0.0245).epsilon(0.003));
  }

  TEST_CASE("curve --format json carries the library's exact pieces, worst and mean") {
    struct probe {
      std::string spec;
      long t1, t0;
      std::vector<std::string> range;
    };
    for (const probe& p :
         {probe{"paper:1", 1, 1, {}}, probe{"paper:5", 1, 1, {"--from", "1", "--to", "13"}},
          probe{"1100101000", 2, 3, {"--from", "3/2", "--to", "41.5"}}}) {
      INFO(p.spec);
      std::vector<std::string> args{
          "curve",    "--code", p.spec, "--t1", std::to_string(p.t1), "--t0", std::to_string(p.t0),
          "--format", "json"};
      args.insert(args.end(), p.range.begin(), p.range.end());
      const outcome r = run(args);
      REQUIRE(r.status == 0);
      CHECK(r.err.empty());
      const json doc = json::parse(r.out);
      const beams::code c = beams::code::parse(p.spec, p.t1, p.t0);
      const rational from =
          p.range.empty() ? rational(0) : beams::parse_rational(p.range[1], "from");
      const rational to = p.range.empty() ? beams::default_window_range(c).to
                                          : beams::parse_rational(p.range[3], "to");
      const beams::variance_curve curve = beams::compute_curve(c, from, to);
      CHECK(exact(doc.at("from")) == from);
      CHECK(exact(doc.at("to")) == to);
      CHECK(doc.at("period").number_text() == std::to_string(c.period()));
      CHECK(doc.at("longest_gap").number_text() == std::to_string(c.longest_gap()));
      CHECK(exact(doc.at("bound")) == beams::variance_bound(c));
      const json& pieces = doc.at("pieces");
      REQUIRE(pieces.size() == curve.pieces.size());
      for (std::size_t k = 0; k < curve.pieces.size(); ++k) {
        const json& piece = pieces.at(k);
        const beams::curve_piece& expected = curve.pieces[k];
        CHECK(exact(piece.at("from")) == expected.from);
        CHECK(exact(piece.at("to")) == expected.to);
        CHECK(piece.at("case").as_string() == expected.case_label);
        for (std::size_t j = 0; j < 4; ++j)
          CHECK(exact(piece.at("numerator").at(j)) == expected.numerator[j]);
        for (std::size_t j = 0; j < 2; ++j)
          CHECK(exact(piece.at("denominator").at(j)) == expected.denominator[j]);
      }
      const json& worst = doc.at("worst");
      CHECK(worst.at("exact").as_bool() == curve.worst.exact);
      CHECK(worst.at("value").as_string() == curve.worst.value.to_string());
      CHECK(worst.at("where").as_string() == curve.worst.where.to_string());
      const json& mean = doc.at("mean");
      CHECK(mean.at("exact").as_bool() == curve.mean.exact);
      if (curve.mean.exact)
        CHECK(exact(mean.at("value")) == curve.mean.value);
      else
        CHECK(mean.at("value").is_null());
      CHECK(mean.at("value_approx").as_double() ==
            doctest::Approx(curve.mean.approx).epsilon(1e-12));
    }
  }

  TEST_CASE("curve --format csv has one row per piece with exact coefficients") {
    const outcome r = run({"curve", "--t1", "1", "--t0", "1", "--code", "paper:2", "--from", "0",
                           "--to", "13", "--format", "csv"});
    REQUIRE(r.status == 0);
    const auto lines = lines_of(r.out);
    const beams::variance_curve curve = beams::compute_curve(beams::code::paper(2, 5), 0, 13);
    REQUIRE(lines.size() == curve.pieces.size() + 1);
    CHECK(lines[0] == "from,to,case,n0,n1,n2,n3,d0,d1");
    for (std::size_t k = 0; k < curve.pieces.size(); ++k) {
      const auto fields = split(lines[k + 1], ',');
      REQUIRE(fields.size() == 9);
      const beams::curve_piece& p = curve.pieces[k];
      CHECK(beams::parse_rational(fields[0], "from") == p.from);
      CHECK(beams::parse_rational(fields[1], "to") == p.to);
      CHECK(fields[2] == p.case_label);
      for (int j = 0; j < 4; ++j)
        CHECK(beams::parse_rational(fields[3 + j], "n") == p.numerator[j]);
      for (int j = 0; j < 2; ++j)
        CHECK(beams::parse_rational(fields[7 + j], "d") == p.denominator[j]);
    }
  }

  TEST_CASE("curve text names the worst case and the mean") {
    const outcome r =
        run({"curve", "--t1", "1", "--t0", "1", "--code", "paper:3", "--from", "1", "--to", "13"});
    REQUIRE(r.status == 0);
    CHECK(r.out.find("1/36") != std::string::npos);
    CHECK(r.out.find("7/288") != std::string::npos);
  }

  TEST_CASE("--help of analyze, curve and the program exits 0 with usage on stdout") {
    for (const std::vector<std::string>& args : {std::vector<std::string>{"analyze", "--help"},
                                                 {"curve", "--help"},
                                                 {"analyze", "-h"},
                                                 {"--help"}}) {
      INFO(args[0]);
      const outcome r = run(args);
      CHECK(r.status == 0);
      CHECK(r.out.find("usage: beams-design") != std::string::npos);
      CHECK(r.err.empty());
    }
    CHECK(run({"analyze", "--help"}).out.find("--window") != std::string::npos);
    CHECK(run({"curve", "--help"}).out.find("--from") != std::string::npos);
  }

  TEST_CASE("no arguments prints one error line and one hint line on stderr and exits 2") {
    const outcome r = run({});
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.rfind("beams-design: error: ", 0) == 0);
    CHECK(r.err.find("\nbeams-design: hint: ") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 2);
    CHECK(r.err.find("usage:") == std::string::npos);
  }

  TEST_CASE("bad codes exit 2 with one line naming the code") {
    for (const std::string command : {"analyze", "curve"}) {
      const std::vector<std::string> tail = command == "analyze"
                                                ? std::vector<std::string>{"--window", "2"}
                                                : std::vector<std::string>{};
      auto with = [&](std::vector<std::string> args) {
        args.insert(args.begin(), command);
        args.insert(args.end(), tail.begin(), tail.end());
        return args;
      };
      check_usage_error(with({"--code", ""}), "code ''");
      check_usage_error(with({"--code", "10a1"}), "10a1");
      check_usage_error(with({"--code", "0000"}), "0000");
      check_usage_error(with({"--code", "paper:6"}), "6");
      check_usage_error(with({"--code", "paper:x"}), "paper:x");
      check_usage_error(with({}), "--code");  // missing
    }
  }

  TEST_CASE("bad durations exit 2 with one line naming the option and value") {
    for (const std::string option : {"--t1", "--t0"}) {
      check_usage_error({"analyze", "--code", "10", "--window", "2", option, "0"}, option);
      check_usage_error({"analyze", "--code", "10", "--window", "2", option, "-3"}, "-3");
      check_usage_error({"analyze", "--code", "10", "--window", "2", option, "1000001"}, "1000001");
      check_usage_error({"curve", "--code", "10", option, "99999999999"}, "99999999999");
      check_usage_error({"curve", "--code", "10", option, "99999999999999999999999"},
                        "99999999999999999999999");
      check_usage_error({"analyze", "--code", "10", "--window", "2", option, "two"}, "two");
    }
    // Fine durations, but a period beyond the limit.
    check_usage_error(
        {"analyze", "--code", std::string(150, '1') + "0", "--t1", "1000000", "--window", "2"},
        "period");
  }

  TEST_CASE("malformed or negative windows exit 2 naming the window") {
    check_usage_error({"analyze", "--code", "10", "--window", "abc"}, "abc");
    check_usage_error({"analyze", "--code", "10", "--window", "1/0"}, "1/0");
    check_usage_error({"analyze", "--code", "10", "--window", "1e-3"}, "1e-3");
    check_usage_error({"analyze", "--code", "10", "--window", ""}, "--window ''");
    check_usage_error({"analyze", "--code", "10", "--window", "-1"}, "-1");
    check_usage_error({"analyze", "--code", "10", "--window=-5/2"}, "-5/2");
    check_usage_error({"analyze", "--code", "10"}, "--window");  // missing
  }

  TEST_CASE("bad curve ranges exit 2 naming the bounds") {
    check_usage_error(
        {"curve", "--t1", "1", "--t0", "1", "--code", "10", "--from", "5", "--to", "3"}, "5");
    check_usage_error(
        {"curve", "--t1", "1", "--t0", "1", "--code", "10", "--from", "7/2", "--to", "3"}, "7/2");
    check_usage_error({"curve", "--t1", "1", "--t0", "1", "--code", "10", "--from", "-1"}, "-1");
    check_usage_error({"curve", "--t1", "1", "--t0", "1", "--code", "10", "--from", "x"}, "'x'");
    check_usage_error({"curve", "--t1", "1", "--t0", "1", "--code", "10", "--to", "1..2"}, "1..2");
    check_usage_error({"curve", "--t1", "1", "--t0", "1", "--code", "10", "--to", "0"}, "0");
    check_usage_error({"curve", "--t1", "1", "--t0", "1", "--code", "10", "--to", "1000000"},
                      "1000000");
    check_usage_error({"curve", "--t1", "1", "--t0", "1", "--code", "10", "--from",
                       "90000000000000000000", "--to", "90000000000000000000"},
                      "90000000000000000000");
    // Representable but beyond 128-bit exact arithmetic: refused as an overflow, never wrapped.
    check_usage_error({"curve", "--t1", "1", "--t0", "1", "--code", "10", "--from",
                       "1000000000000000", "--to", "1000000000000000"},
                      "overflow");
  }

  TEST_CASE(
      "a curve too large for the exact fast engine either succeeds or is one error line with "
      "status 2") {
    const std::string bits =
        "001011110010110110010000101001101001101001011011110101101101001110101100000011111010010110"
        "1111101101";
    const outcome r =
        run({"curve", "--code", bits, "--t1", "1000000", "--t0", "1000000", "--format", "json"});
    INFO("stderr: ", r.err);
    if (r.status == 0) {
      CHECK(json::parse(r.out).at("pieces").size() > 0);
    } else {
      CHECK(r.status == 2);
      CHECK(r.out.empty());
      CHECK(r.err.rfind("beams-design: error: ", 0) == 0);
      CHECK(r.err.find('\n') == r.err.size() - 1);
      CHECK(r.err.find("overflow") != std::string::npos);
    }
  }

  TEST_CASE("unknown formats, options and subcommands exit 2 naming them") {
    check_usage_error({"analyze", "--code", "10", "--window", "1", "--format", "xml"}, "xml");
    check_usage_error({"analyze", "--code", "10", "--window", "1", "--format", "csv"}, "csv");
    check_usage_error({"curve", "--t1", "1", "--t0", "1", "--code", "10", "--format", "yaml"},
                      "yaml");
    check_usage_error({"analyze", "--code", "10", "--window", "1", "--bogus"}, "--bogus");
    check_usage_error({"curve", "--t1", "1", "--t0", "1", "--code", "10", "--frm", "1"}, "--frm");
    check_usage_error({"analyze", "--code", "10", "--window", "1", "stray"}, "stray");
    check_usage_error({"frobnicate"}, "frobnicate");
    check_usage_error({"Analyze", "--code", "10"}, "Analyze");
  }

}  // TEST_SUITE
