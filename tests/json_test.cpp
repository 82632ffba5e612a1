// Tests of the JSON model: building, writing, strict parsing, and the round trip.
#include "beams/json.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace {
using beams::json;
}  // namespace

TEST_SUITE("json") {
  TEST_CASE("objects keep insertion order and numbers keep their text") {
    json doc = json::make_object();
    doc.set("zeta", 1)
        .set("alpha", "5/2")
        .set("list", json::make_array().push(true).push(nullptr).push(json::raw_number("1.50")));
    CHECK(doc.dump(-1) == R"({"zeta":1,"alpha":"5/2","list":[true,null,1.50]})");
    CHECK(doc.members()[0].first == "zeta");
    CHECK(doc.at("list").at(2).number_text() == "1.50");
    CHECK(doc.at("list").at(2).as_double() == 1.5);
    CHECK(doc.at("alpha").as_string() == "5/2");
    CHECK(doc.at("list").size() == 3);
    CHECK(doc.size() == 3);
    CHECK(doc.contains("alpha"));
    CHECK_FALSE(doc.contains("beta"));
  }

  TEST_CASE("pretty printing indents by two spaces and empty containers stay compact") {
    json doc = json::make_object();
    doc.set("a", json::make_array().push(1))
        .set("b", json::make_object())
        .set("c", json::make_array());
    CHECK(doc.dump() == "{\n  \"a\": [\n    1\n  ],\n  \"b\": {},\n  \"c\": []\n}");
  }

  TEST_CASE("strings are escaped and parsed back, including control characters and \\u escapes") {
    const std::string text = std::string("quote\" backslash\\ newline\n tab\t cr\r bell\x07 end");
    json doc = json::make_object().set("s", text);
    const std::string written = doc.dump(-1);
    CHECK(written.find("\\u0007") != std::string::npos);
    CHECK(json::parse(written).at("s").as_string() == text);
    CHECK(json::parse(R"("\u00e9\/\b\f")").as_string() == "\xc3\xa9/\b\f");
    CHECK(json::parse(R"("\u20AC")").as_string() == "\xe2\x82\xac");
  }

  TEST_CASE("doubles are written as numbers, non-finite ones as null") {
    CHECK(json(0.5).dump() == "0.5");
    CHECK(json(std::numeric_limits<double>::infinity()).is_null());
    CHECK(json(std::nan("")).is_null());
    CHECK(json::parse(json(0.1).dump()).as_double() == 0.1);
    CHECK(json(-3).dump() == "-3");
    CHECK(json(12345678901234LL).dump() == "12345678901234");
  }

  TEST_CASE("parse accepts RFC 8259 documents with surrounding white space") {
    const json doc = json::parse(
        " \n{ \"a\" : [ 1 , -2.5e+3 , 0 , -0.0 , 1E2 ] , \"b\" : { } , \"c\" : false }\t");
    CHECK(doc.at("a").size() == 5);
    CHECK(doc.at("a").at(1).as_double() == -2500);
    CHECK(doc.at("a").at(1).number_text() == "-2.5e+3");
    CHECK(doc.at("b").is_object());
    CHECK_FALSE(doc.at("c").as_bool());
    CHECK(json::parse("null").is_null());
    CHECK(json::parse("\"\"").as_string().empty());
  }

  TEST_CASE("parse refuses malformed text with a runtime_error naming the offset") {
    for (const char* bad : {"",
                            " ",
                            "{",
                            "}",
                            "[1,]",
                            "[1 2]",
                            "{\"a\":1,}",
                            "{\"a\" 1}",
                            "{a:1}",
                            "{\"a\":}",
                            "tru",
                            "nul",
                            "\"abc",
                            "\"a\\x\"",
                            "[1] x",
                            "01",
                            "-",
                            "1.",
                            ".5",
                            "1e",
                            "+1",
                            "NaN",
                            "'a'",
                            "\"\\u12\"",
                            "\"\\u12G4\"",
                            "\"\\uzzzz\"",
                            "\"tab\there\"",
                            "[",
                            "[[]"}) {
      INFO("text: ", std::string(bad));
      CHECK_THROWS_AS(json::parse(bad), std::runtime_error);
      try {
        json::parse(bad);
      } catch (const std::runtime_error& e) {
        CHECK(std::string(e.what()).find("offset") != std::string::npos);
      } catch (...) {
        FAIL("not a runtime_error");
      }
    }
  }

  TEST_CASE("accessors throw runtime_error on the wrong type or a missing key") {
    const json doc = json::parse(R"({"a": 1, "b": [2], "c": "x"})");
    CHECK_THROWS_AS(doc.at("missing"), std::runtime_error);
    CHECK_THROWS_AS(doc.at("a").as_string(), std::runtime_error);
    CHECK_THROWS_AS(doc.at("c").number_text(), std::runtime_error);
    CHECK_THROWS_AS(doc.at("b").at("x"), std::runtime_error);
    CHECK_THROWS_AS(doc.at("a").at(0), std::runtime_error);
    CHECK_THROWS_AS(doc.at("a").size(), std::runtime_error);
    CHECK_THROWS_AS(doc.at("a").as_bool(), std::runtime_error);
    CHECK_THROWS_AS(doc.at("a").items(), std::runtime_error);
    CHECK_THROWS_AS(doc.at("b").members(), std::runtime_error);
  }

  TEST_CASE("dump then parse is the identity on nested documents") {
    json doc = json::make_object();
    json inner = json::make_array();
    for (int k = 0; k < 5; ++k)
      inner.push(
          json::make_object().set("k", k).set("s", std::string(k, 'x')).set("b", k % 2 == 0));
    doc.set("inner", inner).set("unicode", "\xc3\xa9\xe2\x82\xac").set("empty", "");
    for (int indent : {-1, 0, 2, 4}) {
      INFO("indent ", indent);
      CHECK(json::parse(doc.dump(indent)).dump(-1) == doc.dump(-1));
    }
  }

  TEST_CASE("deep nesting is refused with a clear error instead of exhausting the stack") {
    // 100,000 nested '[' overflowed the stack of the recursive parser (issue 7).
    const std::string deep(100'000, '[');
    try {
      json::parse(deep);
      FAIL("parsed 100,000 nested arrays");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()).find("nesting deeper than 256 levels") != std::string::npos);
    }
    CHECK_THROWS_AS(json::parse(std::string(257, '{')), std::runtime_error);
    // The limit itself is accepted, arrays and objects alike.
    const int n = json::max_parse_depth;
    const std::string arrays = std::string(n, '[') + std::string(n, ']');
    CHECK(json::parse(arrays).dump(-1) == arrays);
    std::string objects;
    for (int k = 0; k < n - 1; ++k) objects += "{\"a\":";
    objects += "{}" + std::string(n - 1, '}');
    CHECK(json::parse(objects).dump(-1) == objects);
    CHECK_THROWS_AS(json::parse("[" + objects + "]"), std::runtime_error);
  }
}  // TEST_SUITE
