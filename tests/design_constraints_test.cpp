// Design constraints from search to check (docs/design.md, "The receiver as it is"): a speed
// range, the timing model, the margin requirement, and the family file that carries them.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "beams/json.hpp"
#include "beams/rational.hpp"
#include "cli_runner.hpp"
#include "scratch_dir.hpp"

namespace {

using beams::json;
using beams::rational;
using beams::testing::run_cli;

rational exact(const json& value) {
  return value.is_string() ? beams::parse_rational(value.as_string(), "test")
                           : rational(std::stoll(value.number_text()));
}

using scratch = beams::testing::scratch_dir;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// "p/q:r/s" of a search's window_range parameter ("A:B ticks").
std::pair<rational, rational> window_range_of(const json& search) {
  const std::string text = search.at("parameters").at("window_range").as_string();
  const std::size_t colon = text.find(':'), space = text.find(' ');
  return {beams::parse_rational(text.substr(0, colon), "from"),
          beams::parse_rational(text.substr(colon + 1, space - colon - 1), "to")};
}

std::string ranked_codes(const json& search, std::size_t rank) {
  std::string out;
  const json& codes = search.at("ranked").at(rank).at("codes");
  for (std::size_t k = 0; k < codes.size(); ++k) out += codes.at(k).as_string() + " ";
  return out;
}

}  // namespace

TEST_SUITE("design_constraints") {
  TEST_CASE("a degree range over a speed range is the time range from its fast narrow end") {
    // 1.5 degrees at 12 rev/s and 8 degrees at 10 rev/s, in ticks of 0.1 us, by hand.
    const rational narrow = rational(3, 2) / 360 * rational(10000000, 12);
    const rational wide = rational(8) / 360 * rational(10000000, 10);
    const std::vector<std::string> base{"search", "--ncodes", "3", "--length-range", "8:12",
                                        "--format", "json", "--window-range-deg", "1.5:8"};
    auto with = [&](std::vector<std::string> extra) {
      std::vector<std::string> args = base;
      args.insert(args.end(), extra.begin(), extra.end());
      return run_cli(args);
    };
    const auto range = with({"--turret-rps", "10:12"});
    REQUIRE(range.status == 0);
    const json r = json::parse(range.out);
    CHECK(window_range_of(r) == std::pair{narrow, wide});
    CHECK(exact(r.at("parameters").at("identify_from").as_string().substr(
              0, r.at("parameters").at("identify_from").as_string().find(' '))) == narrow);
    // The same range in ticks and the same requirement give the same families.
    const auto ticks = run_cli({"search", "--ncodes", "3", "--length-range", "8:12", "--format",
                                "json", "--window-range",
                                beams::to_string(narrow) + ":" + beams::to_string(wide)});
    REQUIRE(ticks.status == 0);
    const json t = json::parse(ticks.out);
    CHECK(ranked_codes(r, 0) == ranked_codes(t, 0));
    CHECK(r.at("ranked").at(0).at("worst").as_string() == t.at("ranked").at(0).at("worst").as_string());
    // Either speed alone asks less: its range is inside the combined one.
    for (const char* speed : {"10", "12"}) {
      const auto one = with({"--turret-rps", speed});
      REQUIRE(one.status == 0);
      const auto [from, to] = window_range_of(json::parse(one.out));
      CHECK(from >= narrow);
      CHECK(to <= wide);
      CHECK((from == narrow) == (std::string(speed) == "12"));
      CHECK((to == wide) == (std::string(speed) == "10"));
    }
    // deg^2 at both speeds: the fast one is (12/10)^2 times the slow one.
    const json& best = r.at("ranked").at(0);
    CHECK(exact(best.at("worst_units_fast").at("deg2")) ==
          exact(best.at("worst_units").at("deg2")) * rational(144, 100));
  }

  TEST_CASE("search --save rank 1 checks as rank 1 under the constraints it was designed with") {
    scratch s;
    const std::string file = s.path("robust.json");
    const auto search = run_cli({"search", "--ncodes", "3", "--length-range", "8:12",
                                 "--window-range-us", "400:1000", "--tolerance-us", "3",
                                 "--mark-excess-us", "20", "--save", file, "--format", "json"});
    REQUIRE(search.status == 0);
    const json found = json::parse(search.out);
    const auto check = run_cli({"check", "--family", file, "--format", "json"});
    CHECK(check.status == 0);
    const json c = json::parse(check.out);
    CHECK(c.at("rank").at("rank").number_text() == "1");
    CHECK(c.at("identification").at("identified").as_bool());
    CHECK(c.at("overridden").size() == 0);
    // The margin check computes is the one search printed, and it covers the design's +-3 us.
    const json& margin = c.at("identification").at("margin");
    CHECK(margin.at("tolerance_ticks").as_string() ==
          found.at("ranked").at(0).at("margin").at("tolerance_ticks").as_string());
    CHECK(exact(margin.at("tolerance_us")) >= 3);
    // Without the timing model the same file is judged against the ideal receiver, and says so.
    const auto ideal = run_cli({"check", "--family", file, "--format", "json", "--tolerance-us",
                                "0"});
    const json i = json::parse(ideal.out);
    CHECK(i.at("overridden").size() == 1);
  }

  TEST_CASE("check recomputes the numbers a file states, and export writes computed ones") {
    scratch s;
    const std::string file = s.path("f.json"), bad = s.path("bad.json");
    REQUIRE(run_cli({"search", "--ncodes", "3", "--length-range", "8:10", "--window-range-us",
                     "400:1000", "--save", file})
                .status == 0);
    std::string text = read_text(file);
    const std::string key = "\"w_id_ticks\":";
    const std::size_t at = text.find(key);
    REQUIRE(at != std::string::npos);
    const std::size_t end = text.find(',', at);
    text.replace(at, end - at, key + "\"5\"");
    std::ofstream(bad) << text;
    const auto check = run_cli({"check", "--family", bad});
    CHECK(check.status == 1);
    CHECK(check.out.find("DISAGREES: the file's family W_id 5 ticks") != std::string::npos);
    CHECK(check.out.find("verdict   OK") == std::string::npos);
    const auto header = run_cli({"export", "--family", bad, "--format", "header"});
    REQUIRE(header.status == 0);
    const auto original = run_cli({"export", "--family", file, "--format", "header"});
    CHECK(header.out == original.out);
    CHECK(header.out.find("W_id = 5 ticks") == std::string::npos);
  }

  TEST_CASE("a margin requirement keeps only families whose margin reaches it") {
    const std::vector<std::string> base{"search", "--ncodes", "3", "--length-range", "8:12",
                                        "--window-range-us", "400:1000", "--format", "json"};
    const auto free = run_cli(base);
    REQUIRE(free.status == 0);
    const json f = json::parse(free.out);
    const rational best = exact(f.at("ranked").at(0).at("margin").at("tolerance_us"));
    REQUIRE(best > 0);
    // Asking for the rank-1 margin keeps rank 1 when it is attained; asking for more drops it.
    std::vector<std::string> more = base;
    more.insert(more.end(), {"--min-margin-us", beams::to_decimal(best + rational(1, 10))});
    const auto strict = run_cli(more);
    if (strict.status == 0) {
      const json s = json::parse(strict.out);
      for (std::size_t k = 0; k < s.at("ranked").size(); ++k)
        CHECK(exact(s.at("ranked").at(k).at("margin").at("tolerance_us")) >= best + rational(1, 10));
      CHECK(ranked_codes(s, 0) != ranked_codes(f, 0));
    } else {
      CHECK(strict.status == 2);  // no family has that margin: proven, and said
    }
  }

  TEST_CASE("timing model options are refused with one line naming them") {
    const auto negative = run_cli({"search", "--ncodes", "3", "--window-range-us", "400:1000",
                                   "--tolerance-us", "-1"});
    CHECK(negative.status == 2);
    CHECK(negative.err.find("--tolerance-us") != std::string::npos);
    const auto relative = run_cli({"search", "--ncodes", "3", "--window-range-us", "400:1000",
                                   "--tolerance-rel", "1"});
    CHECK(relative.status == 2);
    CHECK(relative.err.find("--tolerance-rel") != std::string::npos);
    const auto no_id = run_cli({"search", "--ncodes", "3", "--window-range-us", "400:1000",
                                "--no-identify", "--min-margin-us", "1"});
    CHECK(no_id.status == 2);
    CHECK(no_id.err.find("--min-margin-us") != std::string::npos);
    const auto inverted = run_cli({"search", "--ncodes", "3", "--window-range-deg", "1:8",
                                   "--turret-rps", "12:10"});
    CHECK(inverted.status == 2);
    CHECK(inverted.err.find("--turret-rps") != std::string::npos);
    const auto one_speed = run_cli({"identify", "--family", "110", "--turret-rps", "10:12"});
    CHECK(one_speed.status == 2);
    // verify takes the timing model too, and refuses a margin without identification.
    const auto verify = run_cli({"verify", "--ncodes", "3", "--tolerance-us", "1", "--format",
                                 "json"});
    CHECK(verify.status == 0);
    CHECK(json::parse(verify.out).at("parameters").at("command").as_string().find(
              "--tolerance-us 1") != std::string::npos);
    const auto verify_no_id = run_cli({"verify", "--ncodes", "3", "--no-identify",
                                       "--min-margin-us", "1"});
    CHECK(verify_no_id.status == 2);
    CHECK(verify_no_id.err.find("--min-margin-us") != std::string::npos);
    const auto axis = run_cli({"search", "--ncodes", "3", "--front-axis", "margins"});
    CHECK(axis.status == 2);
    CHECK(axis.err.find("--front-axis") != std::string::npos);
    const auto axis_no_id = run_cli({"search", "--ncodes", "3", "--front-axis", "margin"});
    CHECK(axis_no_id.status == 2);
    CHECK(axis_no_id.err.find("--front-axis") != std::string::npos);
    // A field file is read through the bounded reader: /dev/zero is refused at once.
    const auto zero = run_cli({"field", "--field", "/dev/zero"});
    CHECK(zero.status == 2);
    CHECK(zero.err.find("--field") != std::string::npos);
  }
}
