// The one-line error text: every byte visible, no terminal control, long quoted inputs cut.
#include "output/printable.hpp"

#include <doctest/doctest.h>

#include <string>

using beams::output::escaped;
using beams::output::printable_line;

TEST_SUITE("printable") {
  TEST_CASE("printable text and valid UTF-8 pass unchanged") {
    CHECK(escaped("invalid --window 'abc': expected p/q") ==
          "invalid --window 'abc': expected p/q");
    CHECK(escaped("\xC2\xB5s and \xCF\x83\xC2\xB2") == "\xC2\xB5s and \xCF\x83\xC2\xB2");  // µs, σ²
    CHECK(escaped("\xF0\x9F\x98\x80") == "\xF0\x9F\x98\x80");  // U+1F600
  }

  TEST_CASE("control bytes, DEL and backslash are escaped") {
    CHECK(escaped("a\nb\tc\rd\x1b[2Je\x7F"
                  "f\\g\x01") == "a\\nb\\tc\\rd\\x1B[2Je\\x7Ff\\\\g\\x01");
    CHECK(escaped(std::string("nul\0byte", 8)) == "nul\\x00byte");
  }

  TEST_CASE("invalid UTF-8 is escaped byte by byte") {
    CHECK(escaped("\xFF") == "\\xFF");
    CHECK(escaped("a\xC3") == "a\\xC3");                           // truncated sequence
    CHECK(escaped("\xC0\xAF") == "\\xC0\\xAF");                    // overlong '/'
    CHECK(escaped("\xED\xA0\x80") == "\\xED\\xA0\\x80");           // UTF-16 surrogate
    CHECK(escaped("\xF4\x90\x80\x80") == "\\xF4\\x90\\x80\\x80");  // above U+10FFFF
    CHECK(escaped("\x80z") == "\\x80z");                           // lone continuation byte
  }

  TEST_CASE("C1 controls, line separators and bidi overrides are escaped as code points") {
    CHECK(escaped("\xC2\x9B"
                  "2J") == "\\u{009B}2J");
    CHECK(escaped("a\xE2\x80\xAE"
                  "b") == "a\\u{202E}b");
    CHECK(escaped("\xE2\x80\xA8") == "\\u{2028}");
  }

  TEST_CASE("a message is one line whatever it holds") {
    const std::string line = printable_line("first\nsecond\r\nthird\n");
    CHECK(line.find('\n') == std::string::npos);
    CHECK(line == "first\\nsecond\\r\\nthird\\n");
  }

  TEST_CASE("a long quoted input is cut to about 80 characters with its length") {
    const std::string code(20000, '1');
    const std::string line = printable_line("invalid --code '" + code + "': too long");
    CHECK(line.size() < 140);
    CHECK(line.starts_with("invalid --code '111"));
    CHECK(line.find("...' (20000 characters): too long") != std::string::npos);
    const auto open = line.find('\''), close = line.find('\'', open + 1);
    CHECK(close - open - 1 <= beams::output::max_quoted_chars);
  }

  TEST_CASE("a quoted input of 80 characters is kept whole") {
    const std::string input(80, 'a');
    CHECK(printable_line("bad '" + input + "'") == "bad '" + input + "'");
    const std::string longer(81, 'a');
    CHECK(printable_line("bad '" + longer + "'").find("(81 characters)") != std::string::npos);
  }

  TEST_CASE("the cut counts characters, not bytes, and never splits an escape or a character") {
    std::string input;
    for (int i = 0; i < 100; ++i) input += "\xCF\x83";  // sigma, 2 bytes
    const std::string line = printable_line("x '" + input + "'");
    CHECK(line.find("(100 characters)") != std::string::npos);
    CHECK(escaped(line) == line);  // still valid UTF-8: nothing half-cut
    const std::string controls(200, '\x01');
    const std::string cut = printable_line("x '" + controls + "'");
    CHECK(cut.find("(200 characters)") != std::string::npos);
    CHECK(cut.find("\\x01\\x01...'") != std::string::npos);
  }

  TEST_CASE("an apostrophe inside a word does not open a quote") {
    const std::string input(100, 'b');
    const std::string line = printable_line("the curve's range is not '" + input + "'");
    CHECK(line.starts_with("the curve's range is not 'bbb"));
    CHECK(line.find("(100 characters)") != std::string::npos);
  }

  TEST_CASE("a long unquoted message is cut with its length") {
    const std::string input(5000, 'z');
    const std::string line = printable_line("unquoted " + input);
    CHECK(line.size() <= beams::output::max_line_bytes);
    CHECK(line.find("(message of 5009 bytes cut)") != std::string::npos);
    const std::string slashes(5000, '\\');
    const std::string cut = printable_line(slashes);
    const std::string kept = cut.substr(0, cut.find("..."));
    CHECK(kept.size() % 2 == 0);  // whole "\\" pairs only
  }
}
