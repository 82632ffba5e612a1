// Tests of exact rational parsing and printing.
#include "beams/rational.hpp"

#include <doctest/doctest.h>

#include <string>

#include "beams/error.hpp"

namespace {

using beams::parse_rational;
using beams::rational;

std::string error_of(const std::string& text) {
  try {
    parse_rational(text, "--window");
  } catch (const beams::input_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_SUITE("rational") {
  TEST_CASE("fractions, integers and decimals parse exactly") {
    CHECK(parse_rational("5/2", "W") == rational(5, 2));
    CHECK(parse_rational("10/4", "W") == rational(5, 2));
    CHECK(parse_rational("2.5", "W") == rational(5, 2));
    CHECK(parse_rational("-3", "W") == rational(-3));
    CHECK(parse_rational("007", "W") == rational(7));
    CHECK(parse_rational("+4", "W") == rational(4));
    CHECK(parse_rational("0", "W") == rational(0));
    CHECK(parse_rational("-0", "W") == rational(0));
    CHECK(parse_rational("-0.125", "W") == rational(-1, 8));
    CHECK(parse_rational("-7/3", "W") == rational(-7, 3));
    CHECK(parse_rational("0.1", "W") == rational(1, 10));  // exactly one tenth, not a double
    CHECK(parse_rational(".5", "W") == rational(1, 2));
    CHECK(parse_rational("3.", "W") == rational(3));
    // Leading zeros are decimal, never octal.
    CHECK(parse_rational("010", "W") == rational(10));
    CHECK(parse_rational("08", "W") == rational(8));
    CHECK(parse_rational("0.125", "W") == rational(1, 8));
    CHECK(parse_rational("0.8", "W") == rational(4, 5));
    CHECK(parse_rational("0.09", "W") == rational(9, 100));
    CHECK(parse_rational("-0.5", "W") == rational(-1, 2));
    CHECK(parse_rational("1/010", "W") == rational(1, 10));
    CHECK(parse_rational("09/018", "W") == rational(1, 2));
    CHECK(parse_rational("000", "W") == rational(0));
    CHECK(parse_rational("0/5", "W") == rational(0));
    CHECK(parse_rational("00.00", "W") == rational(0));
    CHECK(parse_rational("12345678901234567890123456789/3", "W") ==
          rational(beams::big_int("12345678901234567890123456789"), beams::big_int(3)));
  }

  TEST_CASE("malformed text throws input_error quoting the text and naming the input") {
    for (const char* bad :
         {"",     "abc",  "1/0", "1/",  "/2", "1.2.3", "1e-3", "1E3",   " 5",    "5 ",  "--5",
          "1/-2", "0x10", "nan", "inf", "-",  "+",     ".",    "1/2/3", "2.5/2", "1,5", "½"}) {
      INFO("input '", bad, "'");
      CHECK_THROWS_AS(parse_rational(bad, "--window"), beams::input_error);
      const std::string message = error_of(bad);
      CHECK(message.find(std::string("'") + bad + "'") != std::string::npos);
      CHECK(message.find("--window") != std::string::npos);
    }
  }

  TEST_CASE("absurdly long numbers are refused instead of growing without limit") {
    const std::string long_digits(200, '9');
    CHECK_THROWS_AS(parse_rational(long_digits, "W"), beams::input_error);
    CHECK(parse_rational(std::string(40, '9'), "W") ==
          rational(beams::big_int(std::string(40, '9'))));
  }

  TEST_CASE("to_string prints reduced p/q, or the integer") {
    CHECK(beams::to_string(rational(10, 4)) == "5/2");
    CHECK(beams::to_string(rational(-10, 4)) == "-5/2");
    CHECK(beams::to_string(rational(8, 4)) == "2");
    CHECK(beams::to_string(rational(0)) == "0");
    CHECK(beams::to_string(rational(-3)) == "-3");
  }

  TEST_CASE("printing and parsing round-trip") {
    for (const rational& r :
         {rational(1, 3), rational(-22, 7), rational(0), rational(1234567, 1000), rational(-5)})
      CHECK(parse_rational(beams::to_string(r), "x") == r);
  }

  TEST_CASE("floor rounds toward minus infinity") {
    CHECK(beams::floor(rational(7, 2)) == 3);
    CHECK(beams::floor(rational(-7, 2)) == -4);
    CHECK(beams::floor(rational(-4)) == -4);
    CHECK(beams::floor(rational(0)) == 0);
    CHECK(beams::floor(rational(-1, 3)) == -1);
  }

  TEST_CASE("to_double is the nearest double") {
    CHECK(beams::to_double(rational(1, 3)) == doctest::Approx(1.0 / 3));
    CHECK(beams::to_double(rational(5, 2)) == 2.5);
  }

}  // TEST_SUITE
