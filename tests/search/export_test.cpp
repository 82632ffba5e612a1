// Tests for the exports: every format parses back to the same exact numbers and parameters.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <sstream>

#include "beams/json.hpp"
#include "output/search_output.hpp"
#include "search/search_test_util.hpp"

namespace {

using namespace beams;
using namespace beams::search;
using namespace beams::output;

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.push_back("");
  return parts;
}

std::string joined_bits(const family& f) {
  std::string out;
  for (const scored_code& c : f.codes) out += (out.empty() ? "" : " ") + to_bits(c.bits, c.length);
  return out;
}

search_result sample() {
  search_settings s;
  s.query.ncodes = 4;
  s.query.top = 6;
  s.lengths = length_range{8, 13};
  return run_search(s, run_control{});
}

}  // namespace

TEST_SUITE("export") {
  TEST_CASE("JSON parses back to the same families, exact scores and parameters") {
    const search_result r = sample();
    const json doc = json::parse(search_json(r).dump());
    CHECK(doc.at("parameters").at("ncodes").as_string() == "4");
    CHECK(doc.at("parameters").at("command").as_string() == search_command_line(r));
    CHECK(!doc.at("partial").as_bool());
    for (const char* table : {"ranked", "pareto"}) {
      const std::vector<family>& families =
          std::string(table) == "ranked" ? r.families.ranked : r.families.pareto;
      REQUIRE(doc.at(table).size() == families.size());
      for (std::size_t k = 0; k < families.size(); ++k) {
        const json& f = doc.at(table).at(k);
        CHECK(std::stoi(f.at("length").number_text()) == families[k].length);
        CHECK(f.at("worst").as_string() == families[k].worst.to_string());
        CHECK(parse_rational(f.at("mean").as_string(), "mean") == families[k].mean);
        CHECK(big_int(f.at("ties").number_text()) == families[k].ties);
        REQUIRE(f.at("codes").size() == families[k].codes.size());
        for (std::size_t i = 0; i < families[k].codes.size(); ++i) {
          const scored_code& c = families[k].codes[i];
          CHECK(from_bits(f.at("codes").at(i).as_string()) == c.bits);
          CHECK(std::stoull(f.at("masks").at(i).as_string(), nullptr, 16) == c.bits);
          CHECK(parse_rational(f.at("code_scores").at(i).at("mean").as_string(), "mean") == c.mean);
          // The report's bound is sum(g^3)/(6P); for these no-00 codes every gap is 308 ticks.
          const rational zeros = c.length - c.weight(), period = rational(c.length) * 308;
          CHECK(parse_rational(f.at("code_scores").at(i).at("bound").as_string(), "bound") ==
                zeros * 308 * 308 * 308 / (6 * period));
        }
      }
    }
  }

  TEST_CASE("CSV rows split back to the same numbers, parameters in # lines") {
    const search_result r = sample();
    const std::vector<std::string> lines = split(search_csv(r), '\n');
    std::vector<std::vector<std::string>> rows;
    bool saw_ncodes = false, saw_header = false;
    for (const std::string& line : lines) {
      if (line.empty()) continue;
      if (line[0] == '#') {
        saw_ncodes = saw_ncodes || line == "# ncodes: 4";
        continue;
      }
      if (!saw_header) {
        CHECK(line ==
              "table,rank,length,ties,worst,worst_approx,mean,mean_approx,worst_sigma_us_approx,"
              "codes,masks,w_id_ticks,worst_us2_approx,mean_us2_approx,worst_deg2_approx,"
              "mean_deg2_approx,margin_us,margin_attained,worst_deg2_fast_approx");
        saw_header = true;
        continue;
      }
      rows.push_back(split(line, ','));
    }
    CHECK(saw_ncodes);
    REQUIRE(rows.size() == r.families.ranked.size() + r.families.pareto.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const bool ranked = k < r.families.ranked.size();
      const family& f =
          ranked ? r.families.ranked[k] : r.families.pareto[k - r.families.ranked.size()];
      REQUIRE(rows[k].size() == 19);
      CHECK(rows[k][0] == (ranked ? "ranked" : "pareto"));
      CHECK(rows[k][1] == (ranked ? std::to_string(k + 1) : "0"));
      CHECK(std::stoi(rows[k][2]) == f.length);
      CHECK(rows[k][3] == (f.ties_exact ? f.ties.str() : ">=" + f.ties.str()));
      CHECK(rows[k][4] == f.worst.to_string());
      CHECK(std::abs(std::stod(rows[k][5]) - f.worst.to_double()) <= 1e-9 * f.worst.to_double());
      CHECK(parse_rational(rows[k][6], "mean") == f.mean);
      CHECK(rows[k][9] == joined_bits(f));
      // W_id, and the scores in us^2: ticks^2 times the tick (in us) squared.
      CHECK(rows[k][11] ==
            (f.identification_window ? beams::to_string(*f.identification_window) : ""));
      const double tick = to_double(r.settings.limits.tick_us);
      CHECK(std::stod(rows[k][12]) == doctest::Approx(f.worst.to_double() * tick * tick));
      CHECK(std::stod(rows[k][13]) == doctest::Approx(to_double(f.mean) * tick * tick));
      CHECK(rows[k][14].empty());  // no turret speed: no degrees
    }
  }

  TEST_CASE("Markdown and the C header carry the parameters and the exact values") {
    const search_result r = sample();
    const std::string md = search_markdown(r);
    CHECK(md.find("| ncodes | 4 |") != std::string::npos);
    CHECK(md.find(search_command_line(r)) != std::string::npos);
    for (const family& f : r.families.ranked) CHECK(md.find(joined_bits(f)) != std::string::npos);
    const std::string header = search_c_header(r);
    CHECK(header.find(" *   ncodes: 4\n") != std::string::npos);
    CHECK(header.find("#define BEAMS_T1_TICKS 308") != std::string::npos);
    CHECK(header.find("#define BEAMS_NCODES 4") != std::string::npos);
    // Each code appears as its bit string followed by its mask; both denote the same word.
    for (const family& f : r.families.ranked)
      for (const scored_code& c : f.codes) {
        const std::string entry =
            fmt::format("{{\"{}\", UINT64_C(0x{:X}), {}, \"{}\"", to_bits(c.bits, c.length), c.bits,
                        c.weight(), c.worst.to_string());
        CHECK(header.find(entry) != std::string::npos);
      }
    CHECK(header.find(fmt::format("\"{}\"", to_string(r.families.ranked[0].mean))) !=
          std::string::npos);
  }

  TEST_CASE("verify JSON and Markdown parse back to the verdicts") {
    const verify_result v = verify_report(4, run_control{});
    const json doc = json::parse(verify_json(v).dump());
    REQUIRE(doc.at("sets").size() == v.sets.size());
    for (std::size_t k = 0; k < v.sets.size(); ++k) {
      const json& s = doc.at("sets").at(k);
      CHECK(s.at("name").as_string() == v.sets[k].name);
      CHECK(s.at("worst").as_string() == v.worst.to_string());
      CHECK(parse_rational(s.at("mean").as_string(), "mean") == v.mean);
      CHECK(s.at("optimal_worst").as_bool() == v.sets[k].optimal_worst);
      CHECK(s.at("optimal_mean").as_bool() == v.sets[k].optimal_mean);
      CHECK(s.at("unique").as_bool() == v.sets[k].unique);
      CHECK(s.at("better").size() == v.sets[k].better.size());
      if (v.sets[k].worst_ties)
        CHECK(big_int(s.at("worst_ties").number_text()) == *v.sets[k].worst_ties);
      else
        CHECK(s.at("worst_ties").is_null());
    }
    const std::string md = verify_markdown(v);
    CHECK(md.find("## Nc = 4 (length 10)") != std::string::npos);
    for (const constraint_verdict& s : v.sets)
      CHECK(md.find("| " + s.name + " |") != std::string::npos);
  }

  TEST_CASE("beams-design search writes every export format") {
    using beams::search::testing::run_cli;
    for (const char* format : {"table", "json", "csv", "md", "header"}) {
      CAPTURE(format);
      const auto r = run_cli(std::string("search --ncodes 3 --format ") + format);
      CHECK(r.status == 0);
      CHECK(r.out.find("0111") != std::string::npos);
    }
  }
}
