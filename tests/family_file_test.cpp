// Tests for the family file: JSON round trips, refusals naming the member, the C99 header
// compiled by a C compiler, and search -> family file -> every consumer giving the same codes
// and scores.
#include "beams/family_file.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "beams/curve.hpp"
#include "beams/error.hpp"
#include "beams/text_file.hpp"
#include "cli_runner.hpp"
#include "scratch_dir.hpp"
#include "input_errors.hpp"
#include "output/family_output.hpp"

using namespace beams;

namespace {

using beams::testing::run_cli;

using beams::testing::error_of;

using scratch = beams::testing::scratch_dir;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

family_file sample_family() {
  family_file f;
  f.timing = timing_in_ticks(3, 5, rational(1, 10));
  f.beacons = {{1, "110111111110", exact_real(rational(7, 3), rational(1, 2), 5), rational(5, 9),
                rational(11)},
               {4, "0111", exact_real(rational(2)), rational(1, 7), std::nullopt},
               {9, "1", std::nullopt, std::nullopt, std::nullopt}};
  f.limits = family_limits{rational(22), rational(500), rational(26), std::nullopt, 1};
  f.window_from = rational(15);
  f.window_to = rational(77, 2);
  f.worst = exact_real(rational(7, 3), rational(1, 2), 5);
  f.mean = rational(3, 4);
  f.provenance.tool_version = "9.9.9";
  f.provenance.command_line = "beams-design search --ncodes 3 --title '*/ x'";
  f.provenance.source = "a test";
  return f;
}

}  // namespace

TEST_SUITE("family_file") {
  TEST_CASE("a family survives JSON text and back, member by member") {
    const family_file f = sample_family();
    const std::string text = family_json(f).dump();
    const family_file g = parse_family_text(text, "sample");
    CHECK(g.version == family_file_version);
    CHECK(g.timing == f.timing);
    REQUIRE(g.beacons.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(g.beacons[k].id == f.beacons[k].id);
      CHECK(g.beacons[k].bits == f.beacons[k].bits);
      CHECK(g.beacons[k].worst.has_value() == f.beacons[k].worst.has_value());
      if (f.beacons[k].worst) CHECK(*g.beacons[k].worst == *f.beacons[k].worst);
      CHECK(g.beacons[k].mean == f.beacons[k].mean);
      CHECK(g.beacons[k].w_id == f.beacons[k].w_id);
    }
    REQUIRE(g.limits);
    CHECK(g.limits->burst_max_us == rational(500));
    CHECK(!g.limits->gap_max_us);
    CHECK(g.limits->max_zero_run == 1);
    CHECK(g.window_to == rational(77, 2));
    CHECK(*g.worst == *f.worst);
    CHECK(g.mean == f.mean);
    CHECK(g.provenance.command_line == f.provenance.command_line);
    CHECK(family_json(g).dump() == text);
    // Derived members are written for readers: 110111111110 is 0xDFE, 12 bits, 10 ones.
    const json doc = json::parse(text);
    const json& b0 = doc.at("beacons").at(0);
    CHECK(b0.at("mask").as_string() == "0xDFE");
    CHECK(b0.at("length").number_text() == "12");
    CHECK(b0.at("weight").number_text() == "10");
    CHECK(b0.at("period_ticks").number_text() == std::to_string(10 * 3 + 2 * 5));
    CHECK(doc.at("format").as_string() == "beams-family");
  }

  TEST_CASE("exact reals are read back from their text, surds included") {
    for (const exact_real& x :
         {exact_real(rational(3, 7)), exact_real(rational(-1, 2), rational(2, 3), 7),
          exact_real(rational(0), rational(-5), 2), exact_real(rational(4), rational(-1, 9), 11)})
      CHECK(parse_exact_real(x.to_string(), "x") == x);
    CHECK(error_of([] {
            parse_exact_real("1 + 2*sqrt(x)", "scores.worst");
          }).find("scores.worst") != std::string::npos);
  }

  TEST_CASE("a bad family file is refused, naming the file and the member") {
    const std::string good = family_json(sample_family()).dump();
    auto broken = [&](const std::string& from, const std::string& to) {
      std::string text = good;
      const auto at = text.find(from);
      REQUIRE(at != std::string::npos);
      text.replace(at, from.size(), to);
      return error_of([&] { parse_family_text(text, "fam.json"); });
    };
    CHECK(broken("\"beams-family\"", "\"other\"").find("format") != std::string::npos);
    CHECK(broken("\"version\": 1", "\"version\": 2").find("version") != std::string::npos);
    CHECK(broken("\"bits\": \"0111\"", "\"bits\": \"0000\"").find("beacons[1].bits") !=
          std::string::npos);
    CHECK(broken("\"bits\": \"0111\"", "\"bits\": \"01x1\"").find("beacons[1].bits") !=
          std::string::npos);
    CHECK(broken("\"id\": 4", "\"id\": 1").find("appears twice") != std::string::npos);
    CHECK(broken("\"mask\": \"0xDFE\"", "\"mask\": \"0xDFF\"").find("beacons[0].mask") !=
          std::string::npos);
    CHECK(broken("\"t1_ticks\": 3", "\"t1_ticks\": 0").find("timing") != std::string::npos);
    CHECK(broken("\"t1_us\": \"3/10\"", "\"t1_us\": \"1/3\"").find("timing.t1_us") !=
          std::string::npos);
    CHECK(broken("\"mean\": \"3/4\"", "\"mean\": \"three\"").find("scores.mean") !=
          std::string::npos);
    CHECK(error_of([] { parse_family_text("{\"format\": ", "x.json"); }).find("x.json") !=
          std::string::npos);
    CHECK(error_of([] { parse_family_text("[]", "x.json"); }).find("x.json") != std::string::npos);
    const std::string missing = error_of([] {
      parse_family_text(R"({"format": "beams-family", "version": 1, "timing": {"tick_us": "1/10",
          "t1_ticks": 1, "t0_ticks": 1}})",
                        "x.json");
    });
    CHECK(missing.find("beacons") != std::string::npos);
    // A tick whose t1_us and t0_us (written beside it) would take more digits than a number
    // read back may (60 characters, "1/" and 58 digits here; 308 ticks of it need 62): found by
    // fuzz_family as a file accepted and written as one it refuses.
    const std::string long_tick = error_of([] {
      parse_family_text(
          R"({"format": "beams-family", "version": 1, "timing": {"tick_us":
          "1/3333333333333333333333333333333333333333333333333333333310", "t1_ticks": 308,
          "t0_ticks": 616}, "beacons": [{"id": 1, "bits": "1110"}]})",
          "long.json");
    });
    CHECK(long_tick.find("long.json") != std::string::npos);
    CHECK(long_tick.find("timing") != std::string::npos);
    CHECK(long_tick.find("too many digits") != std::string::npos);
    // A hand-written minimal file: IDs and bits only.
    const family_file minimal = parse_family_text(
        R"({"format": "beams-family", "version": 1, "timing": {"tick_us": "0.1", "t1_ticks": 308,
            "t0_ticks": 308}, "beacons": [{"id": 7, "bits": "1110"}]})",
        "hand.json");
    CHECK(minimal.beacons.at(0).id == 7);
    CHECK(!minimal.beacons.at(0).worst);
    CHECK(minimal.codes().at(0).period() == 4 * 308);
  }

  TEST_CASE("a member of the wrong type is refused, naming the member and the file") {
    const std::string head = R"({"format": "beams-family", "version": 1, "timing": {"tick_us": "1/10",
        "t1_ticks": 308, "t0_ticks": 308}, "beacons": [{"id": 1, "bits": "1110"}])";
    const auto with = [&](const std::string& member) {
      return error_of([&] { parse_family_text(head + ", " + member + "}", "typed.json"); });
    };
    CHECK(with(R"("limits": "x")") ==
          "invalid family file 'typed.json': limits: expected an object or null, got a string");
    CHECK(with(R"("limits": [])") ==
          "invalid family file 'typed.json': limits: expected an object or null, got an array");
    CHECK(with(R"("limits": 5)") ==
          "invalid family file 'typed.json': limits: expected an object or null, got the number 5");
    CHECK(with(R"("provenance": true)") ==
          "invalid family file 'typed.json': provenance: expected an object or null, got true");
    CHECK(with(R"("scores": "best")").find("scores: expected an object") != std::string::npos);
    CHECK(with(R"("window": 3)").find("window: expected an object") != std::string::npos);
    CHECK(with(R"("provenance": {"tool": 7})") ==
          "invalid family file 'typed.json': provenance.tool: expected a string, got the number 7");
    CHECK(with(R"("limits": {"max_zero_run": "two"})") ==
          "invalid family file 'typed.json': limits.max_zero_run: expected an integer, got a "
          "string");
    CHECK(with(R"("limits": {"burst_min_us": true})").find("limits.burst_min_us") !=
          std::string::npos);
    CHECK(with(R"("w_id_ticks": [1])").find("w_id_ticks") != std::string::npos);
    // null stays "absent", as the writer writes it.
    CHECK(with(R"("limits": null, "window": null, "scores": null)") == "(nothing thrown)");
    const std::string bad_beacon = error_of([] {
      parse_family_text(R"({"format": "beams-family", "version": 1, "timing": {"tick_us": "1",
          "t1_ticks": 1, "t0_ticks": 1}, "beacons": ["1110"]})",
                        "b.json");
    });
    CHECK(bad_beacon.find("beacons[0]: expected an object") != std::string::npos);
    CHECK(bad_beacon.find("b.json") != std::string::npos);
  }

  TEST_CASE("duplicate keys and invalid UTF-8 are refused, naming the file") {
    const std::string dup = error_of([] {
      parse_family_text(R"({"format": "beams-family", "format": "beams-family"})", "dup.json");
    });
    CHECK(dup == "invalid family file 'dup.json': not JSON: json: duplicate key \"format\" at "
                 "offset 27");
    CHECK(error_of([] {
            parse_family_text("{\"format\": \"beams-family\xff\"}", "utf.json");
          }).find("invalid UTF-8") != std::string::npos);
    CHECK(error_of([] {
            parse_family_text(R"({"format": "\ud800"})", "surrogate.json");
          }).find("lone high surrogate") != std::string::npos);
  }

  TEST_CASE("inverted, negative or impossible limits, windows and scores are refused") {
    // t1 = 3 ticks of 1/10 us = 3/10 us, t0 = 5 ticks = 1/2 us.
    const std::string head = R"({"format": "beams-family", "version": 1, "timing": {"tick_us": "1/10",
        "t1_ticks": 3, "t0_ticks": 5}, "beacons": [{"id": 1, "bits": "1110"}])";
    const auto with = [&](const std::string& member) {
      return error_of([&] { parse_family_text(head + ", " + member + "}", "lim.json"); });
    };
    CHECK(with(R"("limits": {"burst_min_us": "500", "burst_max_us": "22"})") ==
          "invalid family file 'lim.json': limits.burst_min_us: 500 us is above "
          "limits.burst_max_us 22 us");
    CHECK(with(R"("limits": {"gap_min_us": "9/2", "gap_max_us": "4"})") ==
          "invalid family file 'lim.json': limits.gap_min_us: 9/2 us is above limits.gap_max_us "
          "4 us");
    CHECK(with(R"("limits": {"burst_min_us": "-1"})") ==
          "invalid family file 'lim.json': limits.burst_min_us: -1 us is negative: durations are "
          ">= 0");
    CHECK(with(R"("limits": {"burst_max_us": "1/5"})") ==
          "invalid family file 'lim.json': limits.burst_max_us: 1/5 us is below one 1 symbol "
          "(3/10 us): no code can meet it");
    CHECK(with(R"("limits": {"gap_max_us": "2/5"})").find("below one 0 symbol (1/2 us)") !=
          std::string::npos);
    CHECK(with(R"("limits": {"max_zero_run": 0})").find("limits.max_zero_run") !=
          std::string::npos);
    // The boundaries themselves are fine: a burst as long as one symbol, min == max.
    CHECK(with(R"("limits": {"burst_min_us": "3/10", "burst_max_us": "3/10", "gap_max_us": "1/2"})") ==
          "(nothing thrown)");
    CHECK(with(R"("window": {"from_ticks": "-2", "to_ticks": "5"})") ==
          "invalid family file 'lim.json': window.from_ticks: -2 is not > 0: a window has a "
          "positive width");
    CHECK(with(R"("window": {"from_ticks": "0", "to_ticks": "5"})").find("window.from_ticks") !=
          std::string::npos);
    CHECK(with(R"("window": {"from_ticks": "6", "to_ticks": "5"})").find("above") !=
          std::string::npos);
    CHECK(with(R"("scores": {"mean": "-1/2"})") ==
          "invalid family file 'lim.json': scores.mean: -1/2 is negative");
    CHECK(with(R"j("scores": {"worst": "1 - 1*sqrt(2)"})j").find("scores.worst") !=
          std::string::npos);
    CHECK(with(R"("w_id_ticks": "-3")").find("w_id_ticks: -3 is negative") != std::string::npos);
  }

  TEST_CASE("read_family_file reads in bounded memory and names the option and the path") {
    scratch dir;
    const family_file f = sample_family();
    write_text(dir.path("ok.json"), family_json(f).dump());
    CHECK(read_family_file(dir.path("ok.json"), "--family").beacons.size() == 3);
    CHECK(error_of([&] { read_family_file(dir.path("missing.json"), "--family"); }) ==
          "cannot read --family '" + dir.path("missing.json") + "': No such file or directory");
    CHECK(error_of([&] { read_family_file(dir.dir, "--family"); }) ==
          "cannot read --family '" + dir.dir + "': it is a directory, not a file");
    // Just above the cap: refused by its size, before parsing.
    std::string big = family_json(f).dump();
    big.append(family_file_max_bytes + 1 - big.size(), ' ');
    write_text(dir.path("big.json"), big);
    CHECK(error_of([&] { read_family_file(dir.path("big.json"), "--family"); }) ==
          "invalid --family '" + dir.path("big.json") +
              "': larger than 8 MiB, the most this file may hold");
    big.pop_back();  // exactly at the cap: read (white space after the document is fine)
    write_text(dir.path("cap.json"), big);
    CHECK(read_family_file(dir.path("cap.json"), "--family").beacons.size() == 3);
    // An endless device is read only up to the cap.
    if (access("/dev/zero", R_OK) == 0)
      CHECK(error_of([] { read_family_file("/dev/zero", "--family"); }) ==
            "invalid --family '/dev/zero': larger than 8 MiB, the most this file may hold");
    CHECK(error_of([&] { beams::read_text_file(dir.path("ok.json"), 10, "--field"); }) ==
          "invalid --field '" + dir.path("ok.json") + "': larger than 10 bytes, the most this "
          "file may hold");
    CHECK(beams::read_text_file(dir.path("ok.json"), 1u << 20, "--field") == read_text(dir.path("ok.json")));
  }

  TEST_CASE("transmitted runs follow the bits from the first symbol, without wrapping") {
    const symbol_timing t = timing_in_ticks(3, 5, rational(1, 10));
    const std::vector<run> runs = transmitted_runs("0110100", t);
    const std::vector<run> expected{{false, 5}, {true, 6}, {false, 5}, {true, 3}, {false, 10}};
    CHECK(runs == expected);
  }

  TEST_CASE(
      "the firmware header compiles as C99 with every warning an error, and holds the values") {
    scratch dir;
    const family_file f = sample_family();
    write_text(dir.path("fam.h"), beams::output::family_c_header(f, "my_fam"));
    // A C program checks the tables against values computed here independently.
    std::string main_c =
        "#include \"fam.h\"\n#include <stdio.h>\n#include <string.h>\n"
        "int main(void) {\n  int bad = 0;\n"
        "  if (MY_FAM_COUNT != 3) bad |= 1;\n"
        "  if (MY_FAM_T1_TICKS != 3 || MY_FAM_T0_TICKS != 5) bad |= 2;\n";
    for (std::size_t k = 0; k < f.beacons.size(); ++k) {
      const family_beacon& b = f.beacons[k];
      unsigned long long mask = 0;
      long total = 0;
      for (char c : b.bits) {
        mask = mask * 2 + (c == '1');
        total += c == '1' ? 3 : 5;
      }
      main_c += fmt::format(
          "  {{ const struct my_fam_code *b = my_fam_codes[{0}]; long sum = 0; int r;\n"
          "    if (b->id != {1} || strcmp(b->bits, \"{2}\") != 0 || b->mask != {3}ULL ||\n"
          "        b->length != {4}) bad |= 4;\n"
          "    for (r = 0; r < b->runs; ++r) {{ sum += b->run_ticks[r];\n"
          "      if (b->run_us[r] < b->run_ticks[r] * 0.1 - 1e-9 ||\n"
          "          b->run_us[r] > b->run_ticks[r] * 0.1 + 1e-9) bad |= 8;\n"
          "      if (r > 0 && b->run_on[r] == b->run_on[r - 1]) bad |= 16; }}\n"
          "    if (sum != {5}L) bad |= 32;\n"
          "    if (b->has_scores != {6}) bad |= 64;\n"
          "    if (b->has_scores && (b->worst_sigma2 < {7} - 1e-9 || b->worst_sigma2 > {7} + "
          "1e-9))\n"
          "      bad |= 128;\n"
          "    if (b != &my_fam_code_{1}) bad |= 256; }}\n",
          k, b.id, b.bits, mask, b.bits.size(), total, b.worst && b.mean ? 1 : 0,
          b.worst ? b.worst->to_double() : 0.0);
    }
    main_c += "  printf(\"%d\\n\", bad);\n  return bad;\n}\n";
    write_text(dir.path("main.c"), main_c);
    const std::string compile = fmt::format(
        "cc -std=c99 -Wall -Wextra -Werror -pedantic -o '{0}/prog' '{0}/main.c' 2>'{0}/cc.txt'",
        dir.dir);
    const int status = std::system(compile.c_str());
    INFO("compiler: ", read_text(dir.path("cc.txt")));
    INFO("header:\n", read_text(dir.path("fam.h")));
    REQUIRE(status == 0);
    CHECK(std::system(fmt::format("'{}/prog' >/dev/null", dir.dir).c_str()) == 0);
    // The provenance's "*/" cannot close the comment early (the compile above proves it too).
    const std::string header = read_text(dir.path("fam.h"));
    CHECK(header.find("worst sigma^2 = 7/3 + 1/2*sqrt(5)") != std::string::npos);
    // Numbers shortest-exact (0.3 us, not 0.30000000000000004), no doubled prefix.
    CHECK(header.find("0000000") == std::string::npos);
    CHECK(header.find("MY_FAM_MY_FAM") == std::string::npos);
    CHECK(header.find("{0.3}") != std::string::npos);
    CHECK(error_of([&] { beams::output::family_c_header(f, "1x"); }).find("'1x'") !=
          std::string::npos);
  }

  TEST_CASE("search --save, then every consumer of --family sees the same codes and scores") {
    scratch dir;
    const std::string fam = dir.path("fam.json");
    const auto searched = run_cli({"search", "--ncodes", "3", "--save", fam, "--format", "json"});
    REQUIRE(searched.status == 0);
    const json ranked = json::parse(searched.out).at("ranked").at(0);
    const family_file f = parse_family_text(read_text(fam), fam);
    REQUIRE(f.beacons.size() == 3);
    CHECK(f.provenance.command_line.find("beams-design search --ncodes 3 --save") == 0);
    CHECK(f.worst->to_string() == ranked.at("worst").as_string());
    CHECK(to_string(*f.mean) == ranked.at("mean").as_string());
    for (std::size_t k = 0; k < 3; ++k)
      CHECK(f.beacons[k].bits == ranked.at("codes").at(k).as_string());

    // table --summary: exact worst and mean per code over the same default range.
    const auto summary = run_cli({"table", "--summary", "--family", fam});
    REQUIRE(summary.status == 0);
    for (const family_beacon& b : f.beacons) {
      CHECK(summary.out.find(b.bits) != std::string::npos);
      CHECK(summary.out.find(to_string(*b.mean)) != std::string::npos);
    }
    // curve over [G, G + P] of each beacon: the same worst and mean as the file.
    for (const family_beacon& b : f.beacons) {
      const code c = code::from_bits(b.bits, f.timing.t1, f.timing.t0);
      const window_range range = default_window_range(c);
      const auto r =
          run_cli({"curve", "--family", fam, "--id", std::to_string(b.id), "--from",
                   to_string(range.from), "--to", to_string(range.to), "--format", "json"});
      REQUIRE(r.status == 0);
      const json doc = json::parse(r.out);
      CHECK(doc.at("bits").as_string() == b.bits);
      CHECK(doc.at("worst").at("value").as_string() == b.worst->to_string());
      CHECK(doc.at("mean").at("value").as_string() == to_string(*b.mean));
    }
    // analyze and plot read the beacon's code with the file's timing.
    const auto a =
        run_cli({"analyze", "--family", fam, "--id", "1", "--window", "400", "--format", "json"});
    REQUIRE(a.status == 0);
    CHECK(json::parse(a.out).at("bits").as_string() == f.beacons[0].bits);
    CHECK(json::parse(a.out).at("period").number_text() == std::to_string(f.codes()[0].period()));
    const auto p = run_cli({"plot", "curve", "--family", fam, "--id", "2"});
    CHECK(p.status == 0);
    // simulate and turret: the same output as with the codes typed in.
    const auto s1 = run_cli({"simulate", "--family", fam, "--id", "3", "--turret-period", "998400",
                             "--window", "500", "--format", "json"});
    const auto s2 = run_cli({"simulate", "--code", f.beacons[2].bits, "--turret-period", "998400",
                             "--window", "500", "--format", "json"});
    REQUIRE(s1.status == 0);
    CHECK(s1.out == s2.out);
    std::vector<std::string> typed{"turret", "--periods", "998400", "998401", "--format", "csv"};
    for (const family_beacon& b : f.beacons) typed.insert(typed.end(), {"--code", b.bits});
    const auto t1 =
        run_cli({"turret", "--family", fam, "--periods", "998400", "998401", "--format", "csv"});
    const auto t2 = run_cli(typed);
    REQUIRE(t1.status == 0);
    CHECK(t1.out == t2.out);
    // check: the search's rank 1 is rank 1, within the limits, and the file's scores agree.
    const auto chk = run_cli({"check", "--family", fam, "--format", "json"});
    INFO(chk.err);
    REQUIRE(chk.status == 0);
    const json verdict = json::parse(chk.out);
    CHECK(verdict.at("passes").as_bool());
    CHECK(verdict.at("file_scores_agree").as_bool());
    CHECK(verdict.at("rank").at("rank").number_text() == "1");
    CHECK(verdict.at("rank").at("ties_optimum").as_bool());
    CHECK(verdict.at("worst").as_string() == f.worst->to_string());
    // export: the header carries the same codes and exact scores.
    const auto h = run_cli({"export", "--family", fam, "--format", "header", "--prefix", "fam"});
    REQUIRE(h.status == 0);
    for (const family_beacon& b : f.beacons) {
      CHECK(h.out.find(fmt::format("\"{}\"", b.bits)) != std::string::npos);
      CHECK(h.out.find(fmt::format("worst sigma^2 = {}", b.worst->to_string())) !=
            std::string::npos);
    }
    // A family and its timing cannot both be given; nor --code and --family.
    CHECK(run_cli({"analyze", "--family", fam, "--id", "1", "--window", "4", "--t1", "1"}).status ==
          2);
    CHECK(run_cli({"analyze", "--family", fam, "--window", "4"}).err.find("--id") !=
          std::string::npos);
    CHECK(run_cli({"curve", "--family", fam, "--code", "10"}).status == 2);
    CHECK(
        run_cli({"curve", "--family", dir.path("none.json"), "--id", "1"}).err.find("none.json") !=
        std::string::npos);
  }

  TEST_CASE("verify --save writes the report's family; check finds it optimal on worst, not mean") {
    scratch dir;
    const std::string fam = dir.path("report.json");
    REQUIRE(run_cli({"verify", "--ncodes", "5", "--save", fam}).status == 0);
    const family_file f = parse_family_text(read_text(fam), fam);
    REQUIRE(f.beacons.size() == 5);
    // C_i = 1^i 0 1^(10-i) 0 as the report writes it.
    for (int i = 1; i <= 5; ++i)
      CHECK(f.beacons[static_cast<std::size_t>(i - 1)].bits ==
            std::string(static_cast<std::size_t>(i), '1') + "0" +
                std::string(static_cast<std::size_t>(10 - i), '1') + "0");
    const auto chk = run_cli({"check", "--family", fam, "--format", "json"});
    REQUIRE(chk.status == 0);
    const json verdict = json::parse(chk.out);
    CHECK(verdict.at("within_limits").as_bool());
    CHECK(verdict.at("distinct_under_rotation").as_bool());
    CHECK(verdict.at("min_cyclic_distance").number_text() == "2");
    // README: the report's family attains the best worst but not the best mean.
    const json& rank = verdict.at("rank");
    CHECK(rank.at("optimum").at("worst").as_string() == verdict.at("worst").as_string());
    CHECK_FALSE(rank.at("ties_optimum").as_bool());
    CHECK(rank.at("rank").number_text() != "1");
  }

  TEST_CASE("check text leads with decimals in an aligned beacon table; --exact adds p/q") {
    scratch dir;
    const std::string fam = dir.path("report.json");
    REQUIRE(run_cli({"verify", "--ncodes", "5", "--save", fam}).status == 0);
    const auto plain = run_cli({"check", "--family", fam, "--top", "3"});
    const auto exact = run_cli({"check", "--family", fam, "--top", "3", "--exact"});
    REQUIRE(plain.status == 0);
    REQUIRE(exact.status == 0);
    // Each report code's worst is 23716/9 ticks^2 (the verify suite derives it): 2635.11.
    CHECK(plain.out.find("23716/9") == std::string::npos);
    CHECK(plain.out.find("(~") == std::string::npos);
    CHECK(plain.out.find(fmt::format("{:.6g}", 23716.0 / 9)) != std::string::npos);
    CHECK(exact.out.find("23716/9") != std::string::npos);
    // The beacon table: the limits column starts at one place on every row.
    std::istringstream lines(plain.out);
    std::vector<std::string> table;
    for (std::string line; std::getline(lines, line);)
      if (line.starts_with("  id ") || line.ends_with("within limits")) table.push_back(line);
    REQUIRE(table.size() == 6);  // the header and five beacons
    const std::size_t limits = table[0].find("limits");
    REQUIRE(limits != std::string::npos);
    for (std::size_t k = 1; k < table.size(); ++k) {
      CAPTURE(table[k]);
      CHECK(table[k].find("within limits") == limits);
    }
  }

  TEST_CASE("a saved family carries W_id, and identify reads the file as it reads the codes") {
    scratch dir;
    const std::string fam = dir.path("report.json");
    REQUIRE(run_cli({"verify", "--ncodes", "5", "--save", fam}).status == 0);
    const family_file f = parse_family_text(read_text(fam), fam);
    // docs/design.md section 4: every code of the report's Nc = 5 family is identified from 11
    // bits.
    REQUIRE(f.w_id.has_value());
    CHECK(*f.w_id == rational(11 * 308));
    for (const family_beacon& b : f.beacons) CHECK(b.w_id == std::optional<rational>(11 * 308));
    const auto from_file = run_cli({"identify", "--family", fam, "--format", "json"});
    const auto from_codes = run_cli({"identify", "--family", "paper:1", "paper:2", "paper:3",
                                     "paper:4", "paper:5", "--format", "json"});
    REQUIRE(from_file.status == 0);
    REQUIRE(from_codes.status == 0);
    CHECK(json::parse(from_file.out).at("family_w_id_ticks").as_string() ==
          json::parse(from_codes.out).at("family_w_id_ticks").as_string());
    // A family file's timing is its own: the timing options would contradict it.
    const auto both = run_cli({"identify", "--family", fam, "--t1", "1"});
    CHECK(both.status == 2);
    CHECK(both.err.find(fam) != std::string::npos);
  }

  TEST_CASE("check reports broken limits, rotations and the least distance of a user's family") {
    scratch dir;
    const std::string fam = dir.path("mine.json");
    write_text(fam, R"({"format": "beams-family", "version": 1,
      "timing": {"tick_us": "0.1", "t1_ticks": 308, "t0_ticks": 308},
      "beacons": [{"id": 1, "bits": "110111111110"}, {"id": 2, "bits": "101111111110"},
                  {"id": 3, "bits": "011111111101"}, {"id": 4, "bits": "111111111100"}]})");
    const auto r = run_cli({"check", "--family", fam, "--format", "json"});
    CHECK(r.status == 1);
    const json v = json::parse(r.out);
    CHECK_FALSE(v.at("within_limits").as_bool());  // 00 in beacon 4
    CHECK(v.at("beacons").at(3).at("within_limits").as_bool() == false);
    CHECK_FALSE(v.at("distinct_under_rotation").as_bool());
    // 101111111110 and 011111111101 are rotations of each other: ids 2 and 3.
    REQUIRE(v.at("rotation_pairs").size() == 1);
    CHECK(v.at("rotation_pairs").at(0).at(0).number_text() == "2");
    CHECK(v.at("rotation_pairs").at(0).at(1).number_text() == "3");
    CHECK(v.at("min_cyclic_distance").number_text() == "0");
    CHECK_FALSE(v.at("rank").at("ranked").as_bool());
    // Lifting the zero-run limit keeps the rotation failure.
    const auto lifted = run_cli({"check", "--family", fam, "--max-zero-run", "none"});
    CHECK(lifted.status == 1);
    CHECK(lifted.out.find("NOT DISTINCT: ids 2 and 3") != std::string::npos);
  }
}
