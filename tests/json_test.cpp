// Tests of the JSON model: building, writing, strict parsing, and the round trip.
#include "beams/json.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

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

  TEST_CASE("a key that appears twice in one object is refused, naming the key") {
    const auto error = [](std::string_view text) {
      try {
        json::parse(text);
      } catch (const std::runtime_error& e) {
        return std::string(e.what());
      }
      return std::string("(accepted)");
    };
    CHECK(error(R"({"limits": null, "limits": {}})") == "json: duplicate key \"limits\" at offset 17");
    CHECK(error(R"({"a": {"b": 1, "c": 2, "b": 3}})").find("duplicate key \"b\"") !=
          std::string::npos);
    // The same key in different objects is fine, and escapes are compared decoded.
    CHECK(json::parse(R"({"a": {"x": 1}, "b": {"x": 2}})").at("b").at("x").number_text() == "2");
    CHECK(error(R"({"\u0061": 1, "a": 2})").find("duplicate key \"a\"") != std::string::npos);
    // Many distinct keys stay fast (no quadratic scan).
    std::string many = "{";
    for (int k = 0; k < 20000; ++k) many += (k ? ",\"k" : "\"k") + std::to_string(k) + "\":0";
    CHECK(json::parse(many + "}").size() == 20000);
    CHECK(error(many + ",\"k7\":1}").find("duplicate key \"k7\"") != std::string::npos);
  }

  TEST_CASE("strings must be well-formed UTF-8; \\u surrogates must pair") {
    const auto refused = [](std::string_view text) {
      try {
        json::parse(text);
      } catch (const std::runtime_error&) {
        return true;
      }
      return false;
    };
    // Well-formed: 2-, 3- and 4-byte sequences at the edges of their ranges.
    for (const char* ok : {"\"\xc2\x80\"", "\"\xdf\xbf\"", "\"\xe0\xa0\x80\"", "\"\xed\x9f\xbf\"",
                           "\"\xee\x80\x80\"", "\"\xef\xbf\xbf\"", "\"\xf0\x90\x80\x80\"",
                           "\"\xf4\x8f\xbf\xbf\""}) {
      CAPTURE(ok);
      CHECK_FALSE(refused(ok));
    }
    // Ill-formed (RFC 3629, table 3-7 of Unicode): stray continuation, overlong forms,
    // encoded surrogates (CESU-8), beyond U+10FFFF, truncated sequences, invalid bytes.
    for (const char* bad : {"\"\x80\"", "\"\xc0\xaf\"", "\"\xc1\xbf\"", "\"\xe0\x9f\xbf\"",
                            "\"\xed\xa0\x80\"", "\"\xed\xbf\xbf\"", "\"\xf0\x8f\xbf\xbf\"",
                            "\"\xf4\x90\x80\x80\"", "\"\xf5\x80\x80\x80\"", "\"\xc3\"", "\"\xe2\x82\"",
                            "\"\xff\"", "\"\xfe\"", "\"a\xc3(\""}) {
      CAPTURE(bad);
      CHECK(refused(bad));
    }
    // \u escapes: a pair is one code point (4 UTF-8 bytes, not CESU-8); a lone half is refused.
    CHECK(json::parse(R"("\ud83d\ude00")").as_string() == "\xf0\x9f\x98\x80");
    CHECK(json::parse(R"("\uD800\uDC00")").as_string() == "\xf0\x90\x80\x80");
    CHECK(json::parse(R"("\udbff\udfff")").as_string() == "\xf4\x8f\xbf\xbf");
    for (const char* bad : {R"("\ud800")", R"("\udc00")", R"("\ud800x")", R"("\ud800\u0041")",
                            R"("\ud800\ud800")", R"("\udfff\ud800")", R"("\ud800\u")"}) {
      CAPTURE(bad);
      CHECK(refused(bad));
    }
  }

  TEST_CASE("written JSON is always well-formed UTF-8: invalid bytes become U+FFFD") {
    // Independent check: a decoder of its own, code point by code point.
    const auto well_formed = [](const std::string& s) {
      for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (n == 0 || i + n > s.size()) return false;
        unsigned long cp = n == 1 ? c : c & (0x7F >> n);
        for (std::size_t k = 1; k < n; ++k) {
          const unsigned char d = static_cast<unsigned char>(s[i + k]);
          if ((d & 0xC0) != 0x80) return false;
          cp = (cp << 6) | (d & 0x3F);
        }
        const unsigned long least[] = {0, 0, 0x80, 0x800, 0x10000};
        if (cp < least[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
        i += n;
      }
      return true;
    };
    const std::string bytes = "ok \xc3\xa9 bad \xff \xed\xa0\x80 \xc3 end \xf0\x9f\x98\x80";
    const std::string written = json::make_object().set("s", bytes).dump(-1);
    CHECK(well_formed(written));
    CHECK(written == "{\"s\":\"ok \xc3\xa9 bad \xef\xbf\xbd \xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd "
                     "\xef\xbf\xbd end \xf0\x9f\x98\x80\"}");
    CHECK(json::parse(written).at("s").as_string().find("\xef\xbf\xbd") != std::string::npos);
    // Every single byte, and every pair of bytes, written alone: always well-formed output.
    for (int a = 0; a < 256; ++a)
      for (int b = 0; b < 256; b += 15) {
        const std::string s{static_cast<char>(a), static_cast<char>(b)};
        const std::string out = json(s).dump();
        if (!well_formed(out)) {
          CAPTURE(a);
          CAPTURE(b);
          CHECK(well_formed(out));
        }
        CHECK_NOTHROW(json::parse(out));
      }
  }
}  // TEST_SUITE
