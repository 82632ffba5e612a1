// Tests for the output layer's shared pieces: exact text, ranges, CSV fields, the C-header writer,
// the streamed candidate listing.
#include <doctest/doctest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "beams/error.hpp"
#include "beams/json.hpp"
#include "output/c_header.hpp"
#include "output/candidates_output.hpp"
#include "output/text.hpp"

using namespace beams;
using namespace beams::output;

TEST_SUITE("output") {
  TEST_CASE("exact text puts a float beside a fraction and nothing beside an integer") {
    CHECK(exact_text(rational(7, 2)) == "7/2 (~3.5)");
    CHECK(exact_text(rational(-4)) == "-4");
    CHECK(decimal_text(rational(154, 5)) == "30.8");
    CHECK(decimal_text(rational(1, 3)) == "1/3");
    CHECK(range_text(rational(22), std::nullopt) == "22:");
    CHECK(range_text(std::nullopt, rational(1, 10)) == ":0.1");
    CHECK(bits_range(2, 64, 64) == "2.. bits");
    CHECK(bits_range(1, 3, 64) == "1..3 bits");
  }

  TEST_CASE("periodic codes are written as repeats, others as they are") {
    CHECK(repeat_text("011101110111011101110111") == "(0111)^6");
    CHECK(repeat_text("010101") == "(01)^3");
    CHECK(repeat_text("001001") == "(001)^2");
    CHECK(repeat_text("0111") == "0111");
    CHECK(repeat_text("011101110110") == "011101110110");
    CHECK(repeat_text("1") == "1");
  }

  TEST_CASE("text tables: every column lines up whatever its cells, empty optional columns go") {
    const std::string long_fraction = "8050848481849/3024161280";
    const std::string t = text_table({{"rank"}, {"worst"}, {"ties", true, true}, {"codes", false}},
                                     {{"1", long_fraction, "", "0111 011"}, {"10", "2.5", "", "1"}});
    // Split into lines; the columns start at the same offset on every line.
    std::vector<std::string> lines;
    for (std::size_t at = 0, end; (end = t.find('\n', at)) != std::string::npos; at = end + 1)
      lines.push_back(t.substr(at, end - at));
    REQUIRE(lines.size() == 3);
    CHECK(lines[0].find("ties") == std::string::npos);  // all empty: dropped
    const std::size_t codes = lines[0].find("codes");
    CHECK(lines[1].find("0111 011") == codes);
    CHECK(lines[2].rfind('1') == codes);
    // Right-aligned numbers end in the same column.
    CHECK(lines[1].find(long_fraction) + long_fraction.size() == lines[2].find("2.5") + 3);
    CHECK(lines[0].find("worst") + 5 == lines[2].find("2.5") + 3);
    // A column that says something stays.
    CHECK(text_table({{"ties", true, true}}, {{""}, {">=3"}}).find("ties") != std::string::npos);
    // Decimals lead; exact on request; integers as they are.
    CHECK(table_number(rational(7, 3), {}) == "2.33333");
    CHECK(table_number(rational(7, 3), {.exact = true}) == "7/3");
    CHECK(table_number(rational(12), {}) == "12");
  }

  TEST_CASE("CSV fields are quoted only when they hold a separator, quote or line break") {
    CHECK(csv_field("paper:1") == "paper:1");
    CHECK(csv_field("a,b") == "\"a,b\"");
    CHECK(csv_field("say \"x\"") == "\"say \"\"x\"\"\"");
  }

  TEST_CASE("the C-header writer escapes strings and comments and closes its guard") {
    CHECK(c_string("a\"b\\c\n") == "\"a\\\"b\\\\c\\012\"");
    c_header h;
    h.comment({"one */ line"});
    h.comment({"", "inside */", ""});
    h.open_guard("X_H").define("X_N", "2").code("static const int x = 1;\n");
    const std::string text = h.finish();
    CHECK(text ==
          "/* one * / line */\n/*\n * inside * /\n */\n#ifndef X_H\n#define X_H\n\n"
          "#define X_N 2\nstatic const int x = 1;\n\n#endif /* X_H */\n");
    CHECK_THROWS_AS(c_header().open_guard("9lives"), input_error);
    CHECK(is_c_identifier("beams_paper"));
    CHECK_FALSE(is_c_identifier("a-b"));
  }

  TEST_CASE("a candidate listing streamed row by row is one document holding every candidate") {
    const int length = 10;
    const search::receiver_limits limits;
    const search::run_limits runs = search::to_run_limits(limits);
    std::vector<std::uint64_t> seen;
    search::for_each_candidate(length, runs, [&](std::uint64_t bits) {
      seen.push_back(bits);
      return true;
    });
    // The enumeration against Burnside's count, before its listing is checked against it.
    REQUIRE(seen.size() == search::count_candidates(length, runs));
    REQUIRE(seen.size() > 1);
    using listing = candidate_listing;
    for (listing::format kind : {listing::format::json, listing::format::csv, listing::format::text}) {
      listing writer(kind, length, limits, runs, seen.size());
      std::string out = writer.head();
      for (std::uint64_t bits : seen) writer.append_row(out, bits);
      out += writer.tail();
      std::vector<std::string> rows;
      if (kind == listing::format::json) {
        const json doc = json::parse(out);
        CHECK(doc.at("count").number_text() == std::to_string(seen.size()));
        CHECK(doc.at("length").number_text() == "10");
        for (const json& code : doc.at("codes").items()) rows.push_back(code.as_string());
      } else {
        std::size_t start = 0;
        for (std::size_t end; (end = out.find('\n', start)) != std::string::npos; start = end + 1)
          rows.push_back(out.substr(start, out.find(',', start) < end ? out.find(',', start) - start
                                                                        : end - start));
        if (kind == listing::format::csv) {
          REQUIRE_FALSE(rows.empty());
          CHECK(rows.front() == "bits");
          rows.erase(rows.begin());
        }
      }
      REQUIRE(rows.size() == seen.size());
      for (std::size_t k = 0; k < rows.size(); ++k) {
        CAPTURE(k);
        CHECK(rows[k] == search::to_bits(seen[k], length));
      }
    }
  }
}
