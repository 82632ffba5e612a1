// Tests for error messages that name parameters by key, renamed by a front end.
#include "beams/error.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include "beams/simulation.hpp"

using beams::input_error;
using beams::param;

TEST_SUITE("error") {
  TEST_CASE("what() names a parameter by its key; parameters() lists the keys once, in order") {
    const input_error e(fmt::format("invalid range: {} 3 is above {} 2 ({} again)", param("from"),
                                    param("to"), param("from")));
    CHECK(std::string(e.what()) == "invalid range: from 3 is above to 2 (from again)");
    CHECK(e.parameters() == std::vector<std::string>{"from", "to"});
  }

  TEST_CASE("message() spells every parameter the way the front end asks") {
    const input_error e(fmt::format("invalid {} '0': must be > 0", param("min_distance")));
    CHECK(e.message([](std::string_view key) { return "--" + std::string(key) + "!"; }) ==
          "invalid --min_distance! '0': must be > 0");
  }

  TEST_CASE("a message without parameters, and user text holding the marker bytes, stay as given") {
    const input_error plain("invalid --code 'x': not a code");
    CHECK(std::string(plain.what()) == "invalid --code 'x': not a code");
    CHECK(plain.parameters().empty());
    const std::string hostile = "invalid code '\x1e--Bad Key\x1f'";
    const input_error odd(hostile);
    CHECK(std::string(odd.what()) == hostile);
    CHECK(odd.parameters().empty());
  }

  TEST_CASE("the keys survive a copy (oneTBB rethrows copies) and overflow_error carries them") {
    const beams::overflow_error e(fmt::format("{} too large", param("turns")));
    const input_error copy = e;
    CHECK(copy.parameters() == std::vector<std::string>{"turns"});
    CHECK(copy.message([](std::string_view) { return std::string("N"); }) == "N too large");
  }

  TEST_CASE("the library names its parameters, never a command-line flag") {
    try {
      beams::sweep_windows(beams::window_sweep{{beams::rational(1), beams::rational(5)}, 0});
      FAIL("no error");
    } catch (const input_error& e) {
      CHECK(e.parameters() == std::vector<std::string>{"step"});
      CHECK(std::string(e.what()).find("--") == std::string::npos);
    }
  }
}
