// Tests for the output layer's shared pieces: exact text, ranges, CSV fields, the C-header writer.
#include <doctest/doctest.h>

#include "beams/error.hpp"
#include "output/c_header.hpp"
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
}
