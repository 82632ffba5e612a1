// End-to-end tests of beams-design identify and decode: outputs against the library, bad input.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "beams/family_file.hpp"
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
    REQUIRE(ambiguous.status == 3);
    CHECK(ambiguous.out.find("not identified") != std::string::npos);
    // A tolerance of 1 us accepts 31.5 us for a 30.8 us gap; without it nothing fits.
    auto strict = beams::testing::run_cli(
        {"decode", "--family", "paper:2", "--observed", "b 12.1, g 31.5, b 246.4, g 30.8, b 5"});
    CHECK(strict.out.find("consistent codes: none") != std::string::npos);
    auto loose =
        beams::testing::run_cli({"decode", "--family", "paper:2", "--observed",
                                 "b 12.1, g 31.5, b 246.4, g 30.8, b 5", "--tolerance-us", "1"});
    CHECK(loose.out.find("identified: beacon 1 (paper:2)") != std::string::npos);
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

  TEST_CASE("identify and plot identify take windows in us and degrees, and any turret speed") {
    using beams::testing::run_cli;
    const std::vector<std::string> family{"--family", "paper:1", "paper:2", "paper:3", "paper:4",
                                          "paper:5", "--format", "json"};
    auto identify = [&](std::vector<std::string> extra) {
      std::vector<std::string> args{"identify"};
      args.insert(args.end(), family.begin(), family.end());
      args.insert(args.end(), extra.begin(), extra.end());
      return run_cli(args);
    };
    // 3000 ticks = 300 us; at 99840 us per turn, 360 * 300 / 99840 degrees; 99840 us per turn
    // is 10^6 / 99840 = 3125/312 rev/s.
    const std::string deg = beams::to_string(rational(360 * 300, 99840));
    const auto ticks = identify({"--window", "3000", "--turret-period-us", "99840"});
    REQUIRE(ticks.status == 0);
    for (const std::vector<std::string>& same :
         {std::vector<std::string>{"--window-us", "300", "--turret-period-us", "99840"},
          {"--window-deg", deg, "--turret-period-us", "99840"},
          {"--window-deg", deg, "--turret-rps", "3125/312"},
          {"--window-deg", deg, "--turret-period", "998400"}}) {
      CAPTURE(same[0]);
      CAPTURE(same[2]);
      const auto r = identify(same);
      REQUIRE(r.status == 0);
      CHECK(r.out == ticks.out);
    }
    // ... and it is the library's P_id at 3000 ticks, below W_id = 3388.
    const json j = json::parse(ticks.out);
    for (int i = 1; i <= 5; ++i) {
      std::vector<beams::code> codes;
      for (int k = 1; k <= 5; ++k) codes.push_back(beams::code::parse("paper:" + std::to_string(k), 308, 308));
      CHECK(exact(j.at("codes").at(i - 1).at("p_identify")) ==
            beams::analyze_identification(codes, static_cast<std::size_t>(i - 1), 3000).p_identify);
    }
    // A range: ticks, us and degrees give the same curves.
    const auto range = identify({"--from", "1000", "--to", "4000"});
    REQUIRE(range.status == 0);
    CHECK(identify({"--from-us", "100", "--to-us", "400"}).out == range.out);
    const auto in_deg =
        identify({"--from-deg", beams::to_string(rational(360 * 100, 99840)), "--to-deg",
                  beams::to_string(rational(360 * 400, 99840)), "--turret-period-us", "99840"});
    REQUIRE(in_deg.status == 0);
    CHECK(json::parse(in_deg.out).at("codes").at(0).at("summary").dump() ==
          json::parse(range.out).at("codes").at(0).at("summary").dump());
    const auto svg = run_cli({"plot", "identify", "--family", "paper:1", "paper:2", "--from",
                              "1000", "--to", "4000"});
    REQUIRE(svg.status == 0);
    // The same range in us and degrees: the same curves (polylines on the same pixels), the
    // axes in the unit of --from, the first given (tests/plot_test.cpp checks the tick values).
    const auto mixed = run_cli({"plot", "identify", "--family", "paper:1", "paper:2", "--from-us",
                                "100", "--to-deg", beams::to_string(rational(360 * 400, 99840)),
                                "--turret-rps", "3125/312"});
    REQUIRE(mixed.status == 0);
    auto polylines = [](const std::string& text) {  // every vertex, in document order
      std::vector<double> out;
      for (std::size_t at = text.find("points=\""); at != std::string::npos;
           at = text.find("points=\"", at + 1)) {
        std::istringstream points(text.substr(at + 8, text.find('"', at + 8) - at - 8));
        for (std::string pair; points >> pair;) {
          const std::size_t comma = pair.find(',');
          out.push_back(std::stod(pair.substr(0, comma)));
          out.push_back(std::stod(pair.substr(comma + 1)));
        }
      }
      return out;
    };
    const std::vector<double> in_ticks = polylines(svg.out), in_units = polylines(mixed.out);
    CHECK(!in_ticks.empty());
    REQUIRE(in_units.size() == in_ticks.size());
    for (std::size_t k = 0; k < in_ticks.size(); ++k)  // coordinates have two decimals
      CHECK(std::abs(in_units[k] - in_ticks[k]) <= 0.011);
    CHECK(mixed.out.find("window W (µs)") != std::string::npos);
    CHECK(svg.out.find("window W (ticks)") != std::string::npos);
    // Wrong units are refused naming the flag as typed.
    const std::vector<std::pair<std::vector<std::string>, std::string>> refused{
        {{"identify", "--family", "110", "--window-deg", "1"}, "--window-deg"},
        {{"identify", "--family", "110", "--window-us", "-1"}, "--window-us"},
        {{"identify", "--family", "110", "--from-us", "5", "--to-us", "1"}, "--to-us"},
        {{"identify", "--family", "110", "--window-us", "3", "--from", "1"}, "--window-us"},
        {{"identify", "--family", "110", "--window", "3", "--window-us", "1"}, "--window"},
        {{"plot", "identify", "--family", "110", "--to-deg", "2"}, "--to-deg"},
        {{"plot", "identify", "--family", "110", "--from-deg", "-2", "--turret-rps", "10"},
         "--from-deg"},
        {{"identify", "--family", "110", "--turret-rps", "10", "--turret-period-us", "5"},
         "--turret-rps"},
    };
    for (const auto& [args, flag] : refused) {
      CAPTURE(args.back());
      const auto r = run_cli(args);
      CHECK(r.status == 2);
      CHECK(r.err.find(flag) != std::string::npos);
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
  }

  TEST_CASE("decode names the beacon's ID, and its exit status tells identified, ambiguous, none") {
    using beams::testing::run_cli;
    const std::string seen = "b 12.1, g 30.8, b 246.4, g 30.8, b 5";  // C_2 (paper:2)
    auto r = run_cli({"decode", "--family", "paper:1", "paper:2", "paper:3", "--observed", seen});
    CHECK(r.status == 0);
    CHECK(r.out.find("identified: beacon 2 (paper:2)") != std::string::npos);
    auto j = run_cli(
        {"decode", "--family", "paper:1", "paper:2", "--observed", seen, "--format", "json"});
    CHECK(j.status == 0);
    CHECK(json::parse(j.out).at("verdict").as_string() == "identified");
    CHECK(json::parse(j.out).at("identified_id").number_text() == "2");
    auto ambiguous = run_cli({"decode", "--family", "paper:1", "paper:2", "--observed",
                              "b 12.1, g 30.8, b 5", "--format", "json"});
    CHECK(ambiguous.status == 3);
    CHECK(json::parse(ambiguous.out).at("verdict").as_string() == "ambiguous");
    CHECK(json::parse(ambiguous.out).at("identified_id").is_null());
    CHECK(json::parse(ambiguous.out).at("consistent_ids").size() == 2);
    // No gap seen: any code with a burst that long fits, none is identified.
    CHECK(run_cli({"decode", "--family", "paper:1", "paper:2", "--observed", "b 20"}).status == 3);
    auto none = run_cli({"decode", "--family", "paper:2", "--observed",
                         "b 12.1, g 31.5, b 246.4, g 30.8, b 5", "--format", "json"});
    CHECK(none.status == 4);
    CHECK(json::parse(none.out).at("verdict").as_string() == "none");
    // A family file's IDs are the ones printed.
    beams::family_file f;
    for (const auto& [id, bits] : {std::pair{7, "101111111110"}, std::pair{9, "110111111110"}}) {
      beams::family_beacon b;
      b.id = id;
      b.bits = bits;
      f.beacons.push_back(b);
    }
    char dir[] = "/tmp/beams_decode_XXXXXX";
    REQUIRE(mkdtemp(dir) != nullptr);
    const std::string path = std::string(dir) + "/ids.json";
    std::ofstream(path) << beams::family_json(f).dump();
    // paper:2 of Nc = 5 is 11 0 1^8 0: the file's second beacon.
    REQUIRE(beams::code::parse("paper:2", 308, 308).bits() == std::string("110111111110"));
    auto from_file = run_cli({"decode", "--family", path, "--observed", seen, "--format", "json"});
    CHECK(from_file.status == 0);
    CHECK(json::parse(from_file.out).at("identified_id").number_text() == "9");
    CHECK(run_cli({"decode", "--family", path, "--observed", seen}).out.find("beacon 9") !=
          std::string::npos);
    std::remove(path.c_str());
    rmdir(dir);
    const auto help = run_cli(std::vector<std::string>{"decode", "--help"});
    CHECK(help.status == 0);
    CHECK(help.out.find("0 identified, 3 ambiguous") != std::string::npos);
    CHECK(help.out.find("4 none") != std::string::npos);
  }
}
