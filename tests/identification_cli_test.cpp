// End-to-end tests of beams-design identify and decode: outputs against the library, bad input.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "beams/identification.hpp"
#include "beams/json.hpp"
#include "beams/rational.hpp"
#include "cli_runner.hpp"

namespace {

using beams::json;
using beams::rational;

rational exact(const json& value) {
  return beams::parse_rational(value.as_string(), "json");
}

}  // namespace

TEST_SUITE("identification_cli") {
  TEST_CASE("identify gives the report family's W_id of 11 bits in every unit") {
    auto r = beams::testing::run_cli({"identify", "--family", "paper:1", "paper:2", "paper:3",
                                      "paper:4", "paper:5", "--window", "3388",
                                      "--turret-period-us", "99840", "--format", "json"});
    REQUIRE(r.status == 0);
    const json j = json::parse(r.out);
    CHECK(exact(j.at("family_w_id_ticks")) == 3388);
    const json& codes = j.at("codes");
    REQUIRE(codes.size() == 5);
    for (std::size_t i = 0; i < 5; ++i) {
      const json& w = codes.at(i).at("w_id");
      CHECK(exact(w.at("ticks")) == 3388);
      CHECK(exact(w.at("bits")) == 11);
      CHECK(exact(w.at("us")) == rational(33880, 100));
      CHECK(exact(w.at("degrees")) == rational(3388 * 360, 998400));
      CHECK(exact(codes.at(i).at("p_identify")) == 1);
      // sigma^2_id = sigma^2 at W_id.
      CHECK(exact(codes.at(i).at("variance_identified")) == exact(codes.at(i).at("variance")));
    }
  }

  TEST_CASE("identify's pairwise matrix and range summary match the library") {
    auto r =
        beams::testing::run_cli({"identify", "--family", "1101000", "1001110", "--t1", "2", "--t0",
                                 "3", "--from", "1", "--to", "40", "--format", "json"});
    REQUIRE(r.status == 0);
    const json j = json::parse(r.out);
    const std::vector<beams::code> family{beams::code::from_bits("1101000", 2, 3),
                                          beams::code::from_bits("1001110", 2, 3)};
    const json& row = j.at("codes").at(0).at("pairwise_w_id_ticks");
    auto pair = beams::pairwise_identification_window(family[0], family[1]);
    if (pair)
      CHECK(exact(row.at(1)) == *pair);
    else
      CHECK(row.at(1).is_null());
    auto curve = beams::compute_identification_curve(family, 0, 1, 40);
    const json& summary = j.at("codes").at(0).at("summary");
    CHECK(exact(summary.at("mean_p_identify")) == curve.summary.mean_p_identify);
    CHECK(j.at("codes").at(0).at("pieces").size() == curve.pieces.size());
    auto csv = beams::testing::run_cli({"identify", "--family", "1101000", "1001110", "--t1", "2",
                                        "--t0", "3", "--window", "9", "--format", "csv"});
    REQUIRE(csv.status == 0);
    CHECK(csv.out.rfind("code,window,p_identify,bias,variance_identified,variance\n", 0) == 0);
    const auto a = beams::analyze_identification(family, 1, 9);
    CHECK(csv.out.find("1001110,9," + beams::to_string(a.p_identify) + ",") != std::string::npos);
  }

  TEST_CASE("decode recognises a beacon from measured durations in microseconds") {
    // C_2 = 11 0 1^8 0: a cut burst, gap 30.8, the full 8-bit burst, gap, a cut burst.
    auto r = beams::testing::run_cli({"decode", "--family", "paper:1", "paper:2", "paper:3",
                                      "paper:4", "paper:5", "--observed",
                                      "b 12.1, g 30.8, b 246.4, g 30.8, b 5", "--format", "json"});
    REQUIRE(r.status == 0);
    const json j = json::parse(r.out);
    CHECK(j.at("identified").as_string() == "paper:2");
    REQUIRE(j.at("consistent").size() == 1);
    auto ambiguous = beams::testing::run_cli(
        {"decode", "--family", "paper:1", "paper:2", "--observed", "b 12.1, g 30.8, b 5"});
    REQUIRE(ambiguous.status == 0);
    CHECK(ambiguous.out.find("not identified") != std::string::npos);
    // A tolerance of 1 us accepts 31.5 us for a 30.8 us gap; without it nothing fits.
    auto strict = beams::testing::run_cli(
        {"decode", "--family", "paper:2", "--observed", "b 12.1, g 31.5, b 246.4, g 30.8, b 5"});
    CHECK(strict.out.find("consistent codes: none") != std::string::npos);
    auto loose =
        beams::testing::run_cli({"decode", "--family", "paper:2", "--observed",
                                 "b 12.1, g 31.5, b 246.4, g 30.8, b 5", "--tolerance-us", "1"});
    CHECK(loose.out.find("identified: paper:2") != std::string::npos);
  }

  TEST_CASE("identify and decode refuse bad input with one line and status 2") {
    const std::vector<std::vector<std::string>> bad{
        {"identify"},
        {"identify", "--family", "12"},
        {"identify", "--family", "110", "--window", "-1"},
        {"identify", "--family", "110", "--window", "3", "--from", "1"},
        {"identify", "--family", "110", "--tolerance-us", "-1"},
        {"identify", "--family", "110", "--t1-us", "30.85"},
        {"decode", "--family", "110"},
        {"decode", "--family", "110", "--observed", "g 3, b 4"},
        {"decode", "--family", "110", "--observed", "b 3, g 4"},
        {"decode", "--family", "110", "--observed", "b x"},
        {"decode", "--family", "110", "--observed", "b -3"},
    };
    for (const auto& args : bad) {
      CAPTURE(args.back());
      auto r = beams::testing::run_cli(args);
      CHECK(r.status == 2);
      CHECK(r.err.rfind("beams-design: error: ", 0) == 0);
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
  }
}
