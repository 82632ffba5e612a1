// Tests for the units: exact conversions, errors that name parameters, and the same question
// asked of the command line in ticks, microseconds and degrees giving the same exact answer.
#include "beams/units.hpp"

#include <doctest/doctest.h>

#include <random>
#include <string>
#include <vector>

#include "beams/error.hpp"
#include "beams/json.hpp"
#include "cli_runner.hpp"
#include "input_errors.hpp"

using namespace beams;

namespace {

rational q(const char* text) {
  return parse_rational(text, "test value");
}

using beams::testing::error_of;
using beams::testing::parameters_of;

json run_json(std::vector<std::string> args) {
  args.push_back("--format");
  args.push_back("json");
  const beams::testing::cli_outcome r = beams::testing::run_cli(args);
  INFO("stderr: ", r.err);
  REQUIRE(r.status == 0);
  return json::parse(r.out);
}

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

}  // namespace

TEST_SUITE("units") {
  TEST_CASE("BeAMS timing: 30.8 us symbols are 308 ticks of 0.1 us, exactly") {
    const symbol_timing t = timing_in_us(q("30.8"), q("30.8"), q("0.1"));
    CHECK(t.t1 == 308);
    CHECK(t.t0 == 308);
    CHECK(t.t1_us() == rational(154, 5));
    CHECK(t == symbol_timing{});  // the default is BeAMS
    const symbol_timing u = timing_in_us(q("25"), q("35"), q("0.1"));
    CHECK(u.t1 == 250);
    CHECK(u.t0 == 350);
    CHECK(timing_in_ticks(250, 350, q("0.1")) == u);
  }

  TEST_CASE("unit errors name their parameters through param(), never a command-line flag") {
    using keys = std::vector<std::string>;
    const auto not_whole = [] { timing_in_us(q("30.85"), q("30.8"), q("0.1")); };
    CHECK(parameters_of(not_whole) == keys{"t1_us", "tick_us"});
    const std::string message = error_of(not_whole);
    CHECK(message.rfind("invalid t1_us '30.85' us: not a whole number of ticks", 0) == 0);
    CHECK(message.find("--") == std::string::npos);
    CHECK(parameters_of([] { timing_in_us(q("30.8"), q("0"), q("0.1")); }) == keys{"t0_us"});
    CHECK(parameters_of([] { timing_in_us(q("30.8"), q("30.8"), q("0")); }) == keys{"tick_us"});
    // 200000 us of 0.1 us ticks is 2000000 ticks, above max_symbol_ticks.
    CHECK(parameters_of([] { timing_in_us(q("200000"), q("30.8"), q("0.1")); }) ==
          keys{"t1_us", "tick_us"});
    CHECK(parameters_of([] { timing_in_ticks(0, 1, q("0.1")); }) == keys{"t1"});
    CHECK(parameters_of([] { timing_in_ticks(1, max_symbol_ticks + 1, q("0.1")); }) ==
          keys{"t0"});
    CHECK(parameters_of([] { timing_in_ticks(1, 1, q("0")); }) == keys{"tick_us"});
    CHECK(parameters_of([] { turret_from_rps(q("0")); }) == keys{"turret_rps"});
    CHECK(error_of([] { turret_from_rps(q("-0.5")); }).find("'-0.5'") != std::string::npos);
    CHECK(parameters_of([] { turret_from_period_us(q("-1")); }) == keys{"turret_period_us"});
    CHECK(parameters_of([] { turret_from_period_ticks(q("0"), q("0.1")); }) ==
          keys{"turret_period"});
    CHECK(parameters_of([] { turret_from_period_ticks(q("9"), q("0")); }) == keys{"tick_us"});
    const unit_system no_turret;
    const auto no_speed = [&] { no_turret.ticks_from_degrees(q("1"), "W"); };
    CHECK(error_of(no_speed).rfind("W in degrees needs a turret speed", 0) == 0);
    CHECK(parameters_of(no_speed) == keys{"turret_rps", "turret_period_us", "turret_period"});
  }

  TEST_CASE("degrees per tick is 360 tick_us / revolution time, whichever way the speed is given") {
    // The report's Table 1 setting: T = 998400 ticks = 99840 us, so 1 tick = 36/99840 deg.
    const unit_system beams_units(symbol_timing{}, turret_from_period_us(q("99840")));
    CHECK(beams_units.degrees_per_tick() == rational(36, 99840));
    CHECK(beams_units.whole_turret_period_ticks() == 998400);
    // 12 rev/s: 1/12 s = 250000/3 us, the same as 2500000/3 ticks of 0.1 us.
    const turret_speed by_rps = turret_from_rps(q("12"));
    CHECK(by_rps.period_us == rational(250000, 3));
    CHECK(by_rps == turret_from_period_us(rational(250000, 3)));
    CHECK(by_rps == turret_from_period_ticks(rational(2500000, 3), q("0.1")));
    CHECK(by_rps.revolutions_per_second() == 12);
    const unit_system twelve(symbol_timing{}, by_rps);
    CHECK(twelve.degrees_per_tick() == rational(360) * rational(1, 10) / rational(250000, 3));
    // One revolution is 360 degrees; a 308-tick bit is 308 * 36 * 3 / 250000 deg.
    CHECK(twelve.degrees_from_ticks(twelve.turret_period_ticks()) == 360);
    CHECK(twelve.degrees_from_ticks(308) == rational(308 * 36 * 3, 250000));
    // Not whole ticks: the turret lattice refuses it, naming the parameters.
    CHECK(parameters_of([&] { twelve.whole_turret_period_ticks(); }) ==
          std::vector<std::string>{"turret_period", "tick_us"});
  }

  TEST_CASE("ticks, us and degrees convert both ways exactly") {
    std::mt19937 random(7);
    std::uniform_int_distribution<int> numerator(-100000, 100000), denominator(1, 997);
    const unit_system u(timing_in_ticks(3, 5, rational(7, 10)), turret_from_rps(rational(37, 3)));
    for (int k = 0; k < 200; ++k) {
      const rational value(numerator(random), denominator(random));
      for (unit unit_kind : {unit::tick, unit::us, unit::deg}) {
        CHECK(u.to_ticks(u.from_ticks(value, unit_kind), unit_kind, "x") == value);
        CHECK(u.from_ticks(u.to_ticks(value, unit_kind, "x"), unit_kind) == value);
      }
      CHECK(u.us_from_ticks(value) == value * rational(7, 10));
    }
  }

  TEST_CASE("analyze: the same window in ticks, us and degrees gives the same exact answer") {
    // BeAMS timing, T = 99840 us. W = 336 ticks = 33.6 us = 336 * 36 / 99840 = 63/520 deg.
    const std::vector<std::string> base{"analyze", "--code", "paper:2", "--turret-period-us",
                                        "99840"};
    const json ticks = run_json(with(base, {"--window", "336"}));
    const json us = run_json(with(base, {"--window-us", "33.6"}));
    const json deg = run_json(with(base, {"--window-deg", "63/520"}));
    for (const json* other : {&us, &deg}) {
      CHECK(other->at("window").as_string() == "336");
      CHECK(other->at("variance").as_string() == ticks.at("variance").as_string());
      CHECK(other->at("p_detect").as_string() == ticks.at("p_detect").as_string());
      CHECK(other->at("units").at("variance_deg2").as_string() ==
            ticks.at("units").at("variance_deg2").as_string());
    }
    CHECK(ticks.at("window_units").at("us").as_string() == "168/5");
    CHECK(ticks.at("window_units").at("deg").as_string() == "63/520");
    // The BeAMS default timing is 308-tick bits: the same as asking for them.
    const json explicit_ticks =
        run_json({"analyze", "--code", "paper:2", "--t1", "308", "--t0", "308", "--window", "336"});
    const json explicit_us = run_json(
        {"analyze", "--code", "paper:2", "--t1-us", "30.8", "--tick-us", "0.1", "--window", "336"});
    CHECK(explicit_ticks.at("variance").as_string() == ticks.at("variance").as_string());
    CHECK(explicit_us.at("variance").as_string() == ticks.at("variance").as_string());
    CHECK(ticks.at("period").number_text() == "3696");
  }

  TEST_CASE("the turret speed as rev/s, us or ticks gives the same degrees") {
    const std::vector<std::string> base{"analyze", "--code", "paper:1", "--window-deg", "1/8"};
    const json rps = run_json(with(base, {"--turret-rps", "12"}));
    const json us = run_json(with(base, {"--turret-period-us", "250000/3"}));
    const json ticks = run_json(with(base, {"--turret-period", "2500000/3"}));
    for (const json* other : {&us, &ticks}) {
      CHECK(other->at("window").as_string() == rps.at("window").as_string());
      CHECK(other->at("variance").as_string() == rps.at("variance").as_string());
      CHECK(other->at("units").at("degrees_per_tick").as_string() ==
            rps.at("units").at("degrees_per_tick").as_string());
    }
    // 1/8 deg at 12 rev/s: (1/8) / 360 of 2500000/3 ticks = 15625/54 ticks.
    CHECK(rps.at("window").as_string() == "15625/54");
  }

  TEST_CASE("curve, table and simulate: ranges in ticks, us and degrees agree exactly") {
    const std::vector<std::string> curve{"curve", "--code", "paper:3", "--turret-period", "998400"};
    const json a = run_json(with(curve, {"--from", "308", "--to", "4004"}));
    const json b = run_json(with(curve, {"--from-us", "30.8", "--to-us", "400.4"}));
    // 308 ticks = 308 * 36 / 99840 deg = 231/2080 deg; 4004 ticks = 3003/2080 deg.
    const json c = run_json(with(curve, {"--from-deg", "231/2080", "--to-deg", "3003/2080"}));
    for (const json* other : {&b, &c}) {
      CHECK(other->at("from").as_string() == "308");
      CHECK(other->at("to").as_string() == "4004");
      CHECK(other->at("worst").at("value").as_string() == a.at("worst").at("value").as_string());
      CHECK(other->at("mean").at("value").as_string() == a.at("mean").at("value").as_string());
      CHECK(other->at("pieces").size() == a.at("pieces").size());
    }
    const std::vector<std::string> sim{"simulate", "--code", "paper:2", "--turret-period",
                                       "998400"};
    const json s1 = run_json(with(sim, {"--window", "336"}));
    const json s2 = run_json(with(sim, {"--window-us", "33.6"}));
    const json s3 = run_json(
        {"simulate", "--code", "paper:2", "--turret-period-us", "99840", "--window-deg", "63/520"});
    // The report's section 4.5: 362760/121 ticks^2 for code 2 at W = 336, T = 998400.
    for (const json* s : {&s1, &s2, &s3}) CHECK(s->at("variance").as_string() == "362760/121");

    const beams::testing::cli_outcome t1 = beams::testing::run_cli(
        {"table", "--code", "paper:1", "--from", "308", "--to", "616", "--step", "77"});
    const beams::testing::cli_outcome t2 = beams::testing::run_cli(
        {"table", "--code", "paper:1", "--from-us", "30.8", "--to-us", "61.6", "--step-us", "7.7"});
    REQUIRE(t1.status == 0);
    CHECK(t1.out == t2.out);
  }

  TEST_CASE("unit options refuse conflicts and bad values with one line naming the flags") {
    struct bad {
      std::vector<std::string> args;
      std::string names;
    };
    for (const bad& b : std::vector<bad>{
             {{"--window", "3", "--window-us", "3"}, "--window-us"},
             {{"--window-deg", "1"}, "turret speed"},
             {{"--window", "3", "--t1", "308", "--t1-us", "30.8"}, "not both"},
             {{"--window", "3", "--t1-us", "30.85"}, "--t1-us '30.85'"},
             {{"--window", "3", "--tick-us", "0"}, "--tick-us '0'"},
             {{"--window", "3", "--turret-rps", "12", "--turret-period", "9"}, "one turret speed"},
             {{"--window", "3", "--turret-rps", "-1"}, "--turret-rps '-1'"},
             {{"--window-us", "x"}, "--window-us 'x'"},
         }) {
      std::vector<std::string> args{"analyze", "--code", "paper:1"};
      args.insert(args.end(), b.args.begin(), b.args.end());
      const beams::testing::cli_outcome r = beams::testing::run_cli(args);
      CAPTURE(b.names);
      CHECK(r.status == 2);
      CHECK(r.err.rfind("beams-design: error: ", 0) == 0);
      CHECK(r.err.find(b.names) != std::string::npos);
      CHECK(r.err.find('\n') == r.err.size() - 1);
    }
  }

  TEST_CASE("the command line names each unit parameter by its flag, with no prefix") {
    struct bad {
      std::vector<std::string> args;
      std::string message_start;  ///< the message after "beams-design: error: "
      std::string also;           ///< another flag the message names ("" for none)
    };
    for (const bad& b : std::vector<bad>{
             {{"--t1-us", "30.85"}, "invalid --t1-us '30.85' us: not a whole number", "--tick-us"},
             {{"--t0-us", "0"}, "invalid --t0-us '0': must be > 0", ""},
             {{"--tick-us", "0.3"}, "invalid --t1-us '30.8' us: not a whole number", "--tick-us"},
             {{"--t1-us", "200000"}, "invalid --t1-us '200000' us", "--tick-us"},
             {{"--turret-rps", "0"}, "invalid --turret-rps '0': must be > 0", ""},
             {{"--turret-period-us", "-9"}, "invalid --turret-period-us '-9': must be > 0", ""},
             {{"--turret-period", "0"}, "invalid --turret-period '0': must be > 0", ""},
             {{"--window-deg", "1"},
              "--window-deg '1' in degrees needs a turret speed (--turret-rps, --turret-period-us "
              "or --turret-period)",
              ""},
         }) {
      std::vector<std::string> args{"analyze", "--code", "paper:1"};
      if (b.message_start.find("--window-deg") == std::string::npos)
        args.insert(args.end(), {"--window", "3"});
      args.insert(args.end(), b.args.begin(), b.args.end());
      const beams::testing::cli_outcome r = beams::testing::run_cli(args);
      CAPTURE(r.err);
      CHECK(r.status == 2);
      CHECK(r.err.rfind("beams-design: error: " + b.message_start, 0) == 0);
      if (!b.also.empty()) CHECK(r.err.find(b.also) != std::string::npos);
      for (const char* key : {"t1_us", "t0_us", "tick_us", "turret_rps", "turret_period"})
        CHECK(r.err.find(key) == std::string::npos);
      CHECK(r.err.find('\n') == r.err.size() - 1);
    }
    // The lattice needs a whole turret period: 12 rev/s is 2500000/3 ticks of 0.1 us.
    const beams::testing::cli_outcome r = beams::testing::run_cli(
        {"simulate", "--code", "paper:1", "--turret-rps", "12", "--window", "3"});
    CHECK(r.status == 2);
    CHECK(r.err.rfind("beams-design: error: invalid --turret-period '2500000/3' ticks", 0) == 0);
    CHECK(r.err.find("with --tick-us = 0.1 us") != std::string::npos);
  }

  TEST_CASE("every subcommand's --help states its units") {
    for (const std::vector<std::string>& args :
         std::vector<std::vector<std::string>>{{"analyze", "--help"},
                                               {"curve", "--help"},
                                               {"table", "--help"},
                                               {"plot", "curve", "--help"},
                                               {"plot", "support", "--help"},
                                               {"simulate", "--help"},
                                               {"turret", "--help"},
                                               {"candidates", "--help"},
                                               {"search", "--help"},
                                               {"verify", "--help"},
                                               {"check", "--help"},
                                               {"export", "--help"}}) {
      const beams::testing::cli_outcome r = beams::testing::run_cli(args);
      CAPTURE(args[0]);
      CHECK(r.status == 0);
      CHECK(r.out.find("Units:") != std::string::npos);
    }
  }
}
