// Tests of the turret ranking against per-period simulation, thread counts and the report's
// section 4.5.
#include "beams/turret.hpp"

#include <doctest/doctest.h>
#include <sys/wait.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <algorithm>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "beams/analysis.hpp"
#include "beams/code.hpp"
#include "beams/error.hpp"
#include "beams/json.hpp"
#include "beams/simulation.hpp"
#include "cli_runner.hpp"
#include "input_errors.hpp"

namespace {

using beams::code;
using beams::rational;

using outcome = beams::testing::cli_outcome;
using beams::testing::run_cli;

std::vector<code> paper_codes(long bit) {
  std::vector<code> codes;
  for (int i = 1; i <= 5; ++i) codes.push_back(code::paper(i, 5, bit, bit));
  return codes;
}

/// The naive answer for one period: simulate every code at every start offset of [0, P)
/// over the window sweep, and take the worst variance (or mean square) relative to the bound.
rational naive_excess(const std::vector<code>& codes, long turret_period,
                      const beams::window_sweep* sweep, beams::turret_metric metric) {
  rational worst = -1;
  for (const code& c : codes) {
    beams::window_sweep s =
        sweep ? *sweep
              : beams::window_sweep{rational(c.longest_gap()),
                                    rational(c.longest_gap() + c.period()), rational(1)};
    const rational bound = beams::variance_bound(c);
    for (long offset = 0; offset < c.period(); ++offset) {
      for (const auto& row :
           beams::simulate_lattice(c, beams::turret_lattice{turret_period, offset, {}}, s)) {
        if (row.detections == 0) continue;
        rational value = metric == beams::turret_metric::variance ? row.variance : row.mean_square;
        worst = std::max(worst, rational(value / bound - 1));
      }
    }
  }
  return worst;
}

void check_same(const beams::turret_ranking& a, const beams::turret_ranking& b) {
  REQUIRE(a.periods.size() == b.periods.size());
  REQUIRE(a.classes.size() == b.classes.size());
  REQUIRE(a.groups.size() == b.groups.size());
  for (std::size_t k = 0; k < a.periods.size(); ++k) {
    CHECK(a.periods[k].turret_period == b.periods[k].turret_period);
    CHECK(a.periods[k].rank == b.periods[k].rank);
    CHECK(a.periods[k].excess == b.periods[k].excess);
    CHECK(a.periods[k].worst_class == b.periods[k].worst_class);
  }
  for (std::size_t k = 0; k < a.classes.size(); ++k) {
    CHECK(a.classes[k].value == b.classes[k].value);
    CHECK(a.classes[k].window == b.classes[k].window);
    CHECK(a.classes[k].offset == b.classes[k].offset);
    CHECK(a.classes[k].worst_bias == b.classes[k].worst_bias);
  }
  CHECK(a.passing == b.passing);
}

}  // namespace

TEST_SUITE("turret") {
  TEST_CASE("the ranking matches the naive per-period simulation on a small range") {
    const std::vector<code> codes = paper_codes(2);  // P = 24, gaps of 2 ticks
    beams::turret_options o;
    o.codes = codes;
    for (long t = 1; t <= 60; ++t) o.turret_periods.push_back(t);
    o.threshold = rational(1, 10);
    beams::turret_ranking r = beams::rank_turret_periods(o);
    REQUIRE(r.periods.size() == 60);
    std::size_t passing = 0;
    for (const auto& p : r.periods) {
      CAPTURE(p.turret_period);
      CHECK(p.excess ==
            naive_excess(codes, p.turret_period, nullptr, beams::turret_metric::variance));
      CHECK(p.passes == (p.excess < o.threshold));
      passing += p.passes;
    }
    CHECK(passing == r.passing);
    // Ranked by excess, ties by period, equal excess sharing a rank.
    for (std::size_t k = 1; k < r.periods.size(); ++k) {
      const auto &prev = r.periods[k - 1], &cur = r.periods[k];
      CHECK((prev.excess < cur.excess ||
             (prev.excess == cur.excess && prev.turret_period < cur.turret_period)));
      CHECK(cur.rank == (prev.excess == cur.excess ? prev.rank : k + 1));
    }
  }

  TEST_CASE(
      "rational window steps, windows below the longest gap and the mse metric match the naive "
      "sweep") {
    const std::vector<code> codes{code::from_bits("1100101110", 3, 2), code::paper(2, 5, 2, 2)};
    const beams::window_sweep sweep{rational(0), rational(31), rational(5, 3)};
    for (auto metric : {beams::turret_metric::variance, beams::turret_metric::mean_square}) {
      beams::turret_options o;
      o.codes = codes;
      o.windows = sweep;
      o.metric = metric;
      for (long t = 1; t <= 40; ++t) o.turret_periods.push_back(t);
      beams::turret_ranking r = beams::rank_turret_periods(o);
      for (const auto& p : r.periods) {
        CAPTURE(p.turret_period);
        CAPTURE(beams::to_string(metric));
        CHECK(p.excess == naive_excess(codes, p.turret_period, &sweep, metric));
      }
    }
  }

  TEST_CASE("the worst case of a class is attained at the reported window and offset") {
    const code c = code::paper(4, 5, 308, 308);
    std::vector<rational> windows;
    for (long w = 308; w <= 4004; ++w) windows.push_back(rational(w));
    beams::lattice_worst w = beams::worst_lattice_excess(c, 48, windows);
    REQUIRE(w.detected);
    CHECK(w.turns == 77);
    auto s = beams::simulate_lattice(c, beams::turret_lattice{998400, w.offset, {}}, w.window);
    CHECK(s.variance == w.value);
    CHECK(*s.ratio_to_bound - 1 == w.excess);
    CHECK(beams::to_double(w.excess) == doctest::Approx(0.2235).epsilon(0.001));
    // Every offset of the same class: none is worse.
    for (long offset = 0; offset < 48; ++offset)
      CHECK(beams::simulate_lattice(c, beams::turret_lattice{998400, offset, {}}, w.window)
                .variance <= w.value);
  }

  TEST_CASE("section 4.5 through the turret ranking: the report's periods") {
    beams::turret_options o;
    o.codes = paper_codes(308);
    o.turret_periods = {998400, 999000, 999200, 999300, 998401};
    beams::turret_ranking r = beams::rank_turret_periods(o);
    auto excess_of = [&](std::size_t code_index, long g) {
      for (const auto& c : r.classes)
        if (c.code_index == code_index && c.gcd == g) return beams::to_double(c.excess);
      FAIL("class not computed");
      return 0.0;
    };
    // Over every start offset the worst is above the report's offset-0 figure of ~14%.
    CHECK(excess_of(1, 48) >= 0.1377);
    CHECK(excess_of(3, 48) >= 0.1377);
    CHECK(excess_of(3, 48) == doctest::Approx(0.22348).epsilon(1e-4));
    CHECK(excess_of(1, 48) == doctest::Approx(0.18042).epsilon(1e-4));
    // The coprime period only shows the tick discretisation.
    for (std::size_t i = 0; i < 5; ++i) CHECK(excess_of(i, 1) < 0.005);
    REQUIRE(r.periods.front().turret_period == 998401);
    CHECK(r.periods.back().turret_period == 998400);
    CHECK(r.passing == 1);
  }

  TEST_CASE("tens of thousands of periods collapse to one computation per divisor class") {
    beams::turret_options o;
    o.codes = paper_codes(308);
    for (long t = 988400; t <= 1008400; ++t) o.turret_periods.push_back(t);
    beams::turret_ranking r = beams::rank_turret_periods(o);
    CHECK(r.periods.size() == 20001);
    CHECK(r.classes.size() == 200);  // 40 divisors of 3696, 5 codes
    CHECK(r.groups.size() == 40);
    std::size_t in_groups = 0;
    for (const auto& g : r.groups) in_groups += g.periods;
    CHECK(in_groups == 20001);
    // Periods with the same gcd(P, T) get the same result.
    for (const auto& p : r.periods) {
      const auto& g = r.groups[p.group];
      CHECK(p.excess == g.excess);
      CHECK(r.classes[g.classes[0]].gcd == std::gcd(3696L, p.turret_period));
    }
  }

  TEST_CASE("the ranking is identical for 1 and 2 threads") {
    beams::turret_options o;
    o.codes = paper_codes(308);
    o.windows = beams::window_sweep{rational(300), rational(1200), rational(1)};
    for (long t = 998000; t <= 998800; ++t) o.turret_periods.push_back(t);
    beams::turret_ranking one, two;
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      one = beams::rank_turret_periods(o);
    }
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
      two = beams::rank_turret_periods(o);
    }
    check_same(one, two);
    const std::vector<std::string> args{"turret", "--period-from", "998000", "--period-to",
                                        "998800", "--window-from", "300",    "--window-to",
                                        "1200",   "--format",      "csv"};
    std::vector<std::string> args1 = args, args2 = args;
    args1.insert(args1.end(), {"--threads", "1"});
    args2.insert(args2.end(), {"--threads", "2"});
    outcome a = run_cli(args1), b = run_cli(args2);
    REQUIRE(a.status == 0);
    CHECK(a.out == b.out);
    CHECK(a.err.empty());  // no progress line when stderr is not a terminal
  }

  TEST_CASE("a synchronised turret has no variance but a bias, which the mse metric counts") {
    beams::turret_options o;
    o.codes = paper_codes(308);
    o.turret_periods = {3696 * 270};  // gcd = P: every turn sees the same phase
    beams::turret_ranking v = beams::rank_turret_periods(o);
    CHECK(v.periods[0].excess == -1);
    CHECK(v.groups[0].worst_bias == 154);
    o.metric = beams::turret_metric::mean_square;
    beams::turret_ranking m = beams::rank_turret_periods(o);
    CHECK(m.periods[0].excess == 8);  // (G/2)^2 / (G^2/36) - 1
    CHECK_FALSE(m.periods[0].passes);
  }

  TEST_CASE("bad turret input is refused and names the input; the command exits 2") {
    using beams::testing::error_of;
    beams::turret_options o;
    o.codes = paper_codes(308);
    CHECK(error_of([&] { beams::rank_turret_periods(o); }).find("turret periods") !=
          std::string::npos);
    o.turret_periods = {0};
    CHECK(error_of([&] { beams::rank_turret_periods(o); }).find("turret period '0'") !=
          std::string::npos);
    o.turret_periods = {998400};
    o.windows = beams::window_sweep{rational(10), rational(20), rational(0)};
    CHECK(error_of([&] { beams::rank_turret_periods(o); }).find("invalid step '0'") !=
          std::string::npos);
    o.windows = beams::window_sweep{rational(-3), rational(20), rational(1)};
    CHECK(error_of([&] { beams::rank_turret_periods(o); }).find("invalid from '-3'") !=
          std::string::npos);
    o.windows.reset();
    o.codes.clear();
    CHECK(error_of([&] { beams::rank_turret_periods(o); }).find("invalid codes: no code given") != std::string::npos);
    CHECK(error_of([&] {
            beams::worst_lattice_excess(code::paper(1, 5, 308, 308), 5, {rational(400)});
          }).find("g = 5") != std::string::npos);

    const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
        {{"--period-from", "0", "--period-to", "10"}, "--period-from '0'"},
        {{"--periods", "998400", "-5"}, ""},
        {{"--periods=998400,-5"}, "--periods '-5'"},
        {{"--period-from", "20", "--period-to", "10"}, "--period-to"},
        {{"--periods", "998400", "--window-from", "5", "--window-to", "9", "--window-step", "0"},
         "--window-step '0'"},
        {{"--periods", "998400", "--window-from=-1", "--window-to", "9"}, "--window-from '-1'"},
        {{"--periods", "998400", "--threads=-1"}, "--threads -1"},
        {{"--periods", "998400", "--threshold", "five"}, "--threshold 'five'"},
        {{"--periods", "998400", "--metric", "max"}, "--metric 'max'"},
        {{"--periods", "998400", "--code", "10x1"}, "'10x1'"},
        {{"--periods", "998400", "--t1", "0"}, "--t1 '0'"},
        {{}, "--period-from"},
    };
    for (const auto& [args, text] : bad) {
      std::vector<std::string> full{"turret"};
      full.insert(full.end(), args.begin(), args.end());
      outcome r = run_cli(full);
      CAPTURE(text);
      CHECK(r.status == 2);
      CHECK(r.err.find("beams-design: error:") == 0);
      CHECK(r.err.find(text) != std::string::npos);
    }
  }

  TEST_CASE("the turret command: JSON with classes, ranking and the passing periods") {
    outcome o = run_cli({"turret", "--periods", "998400", "999000", "999200", "999300", "998401",
                         "--threshold", "0.05", "--format", "json"});
    REQUIRE(o.status == 0);
    beams::json j = beams::json::parse(o.out);
    CHECK(j.at("periods").number_text() == "5");
    CHECK(j.at("passing").number_text() == "1");
    CHECK(j.at("passing_periods").size() == 1);
    CHECK(j.at("passing_periods").at(0).number_text() == "998401");
    CHECK(j.at("top").at(0).at("turret_period").number_text() == "998401");
    CHECK(j.at("top").at(4).at("turret_period").number_text() == "998400");
    CHECK(j.at("top").at(4).at("gcd").number_text() == "48");
    CHECK(j.at("classes").size() == 25);
    outcome t = run_cli({"turret", "--code", "paper:2,paper:4", "--periods", "998400"});
    REQUIRE(t.status == 0);
    CHECK(t.out.find("2 code x class computations") != std::string::npos);
  }

  TEST_CASE("turret gives us (and degrees with a nominal speed) beside its periods in ticks") {
    const rational tick(1, 5);
    auto q = [](const beams::json& v) { return beams::parse_rational(v.as_string(), "json"); };
    const std::vector<std::string> args{"turret", "--code",  "paper:1",  "--tick-us", "0.2",
                                        "--periods", "499200", "499201", "--turret-rps", "20"};
    std::vector<std::string> json_args = args;
    json_args.insert(json_args.end(), {"--format", "json"});
    outcome o = run_cli(json_args);
    REQUIRE(o.status == 0);
    const beams::json j = beams::json::parse(o.out);
    CHECK(q(j.at("units").at("tick_us")) == tick);
    const beams::json& c = j.at("codes").at(0);
    CHECK(q(c.at("period_units").at("us")) ==
          beams::parse_rational(c.at("period").number_text(), "json") * tick);
    // 20 rev/s: a revolution is 50000 us = 250000 ticks of 0.2 us.
    CHECK(q(j.at("units").at("turret_period_ticks")) == rational(50000) / tick);
    REQUIRE(j.at("top").size() == 2);
    for (const beams::json& p : j.at("top").items()) {
      const rational t = beams::parse_rational(p.at("turret_period").number_text(), "json");
      CHECK(q(p.at("turret_period_units").at("us")) == t * tick);
      CHECK(q(p.at("turret_period_units").at("deg")) == t * tick * 360 / 50000);
    }
    o = run_cli(args);
    REQUIRE(o.status == 0);
    CHECK(o.out.find("units      1 tick = 0.2 us") != std::string::npos);
    // The ranking's rows: rank, T in ticks, T in us, excess, gcd, code, pass.
    int rows = 0;
    std::istringstream lines(o.out.substr(o.out.find("T ticks")));
    for (std::string line; std::getline(lines, line);) {
      std::istringstream cells(line);
      std::string rank, t, us;
      if (!(cells >> rank >> t >> us) || t == "ticks") continue;
      CAPTURE(line);
      CHECK(us == beams::to_decimal(beams::parse_rational(t, "T") * tick));
      ++rows;
    }
    CHECK(rows == 2);
  }
}
