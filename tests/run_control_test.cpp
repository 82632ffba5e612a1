// Tests of the long-run controls: the one checked path for thread counts (issue 7).
#include "beams/run_control.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <thread>
#include <vector>

#include "beams/error.hpp"
#include "cli_runner.hpp"

namespace {
using beams::testing::run_cli;

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}
}  // namespace

TEST_SUITE("run_control") {
  TEST_CASE("thread counts above the hardware are capped, negative ones refused") {
    const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    CHECK(beams::hardware_threads() == hardware);
    beams::thread_count t = beams::checked_threads(0, "--threads");
    CHECK(t.threads == 0);
    CHECK_FALSE(t.capped);
    t = beams::checked_threads(1, "--threads");
    CHECK(t.threads == 1);
    CHECK_FALSE(t.capped);
    t = beams::checked_threads(hardware, "--threads");
    CHECK(t.threads == hardware);
    CHECK_FALSE(t.capped);
    for (long long huge :
         {static_cast<long long>(hardware) + 1, 1'000'000LL, 10'000'000LL, (1LL << 62)}) {
      t = beams::checked_threads(huge, "--threads");
      CHECK(t.threads == hardware);
      CHECK(t.capped);
    }
    try {
      beams::checked_threads(-3, "--threads");
      FAIL("negative thread count accepted");
    } catch (const beams::input_error& e) {
      CHECK(std::string(e.what()).find("--threads -3") != std::string::npos);
    }
  }

  TEST_CASE("a task arena never receives a bad thread count, whatever was set") {
    beams::run_control control;
    const int hardware = beams::hardware_threads();
    for (int set : {-5, 0, 1, 10'000'000}) {
      control.threads = set;
      CHECK(control.arena_threads() >= 1);
      CHECK(control.arena_threads() <= hardware);
    }
    control.threads = 1;
    CHECK(control.arena_threads() == 1);
  }

  TEST_CASE("issue 7: --threads far above the cores runs with one note instead of crashing") {
    // search --threads 10000000 and verify --threads 1000000 crashed inside tbb::task_arena.
    auto r = run_cli(
        {"search", "--ncodes", "2", "--length", "8", "--threads", "10000000", "--format", "json"});
    CHECK(r.status == 0);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("beams-design: note: --threads 10000000 is above") == 0);
    r = run_cli({"verify", "--ncodes", "1", "--threads", "1000000", "--format", "json"});
    CHECK((r.status == 0 || r.status == 1));
    CHECK(r.status != -1);
    CHECK(r.err.find("beams-design: note: --threads 1000000 is above") == 0);
    r = run_cli({"turret", "--periods", "998400", "--threads", "5000000", "--format", "json"});
    CHECK(r.status == 0);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("note: --threads 5000000") != std::string::npos);
    for (const char* command : {"search", "verify", "turret"}) {
      CAPTURE(command);
      std::vector<std::string> args{command, "--threads", "-1"};
      if (std::string(command) == "search") args.insert(args.end(), {"--ncodes", "2"});
      if (std::string(command) == "turret") args.insert(args.end(), {"--periods", "998400"});
      r = run_cli(args);
      CHECK(r.status == 2);
      CHECK(lines(r.err) == 1);
      CHECK(r.err.find("beams-design: error: invalid --threads -1") == 0);
      CHECK(r.out.empty());
    }
  }

  TEST_CASE("issue 7: size options refuse overflowing values early, in one short line") {
    struct hostile {
      std::vector<std::string> args;
      std::string names;
    };
    const hostile cases[] = {
        {{"verify", "--ncodes", "1073741821"}, "--ncodes 1073741821"},
        {{"verify", "--ncodes", "2147483647"}, "--ncodes 2147483647"},
        {{"search", "--ncodes", "1073741823"}, "--ncodes 1073741823"},
        {{"search", "--ncodes", "2147483647"}, "--ncodes 2147483647"},
        {{"search", "--ncodes", "5000001", "--length", "10"}, "--ncodes 5000001"},
        {{"search", "--ncodes", "2", "--top", "2147483647"}, "--top 2147483647"},
        {{"search", "--ncodes", "2", "--min-distance", "2147483647"}, "--min-distance 2147483647"},
    };
    for (const hostile& h : cases) {
      CAPTURE(h.args[0] + " " + h.names);
      const auto r = run_cli(h.args);
      CHECK(r.status == 2);
      CHECK(r.out.empty());
      CHECK(lines(r.err) == 1);
      CHECK(r.err.size() < 300);
      CHECK(r.err.find("beams-design: error: invalid " + h.names) == 0);
      CHECK(r.err.find("-2147483648") == std::string::npos);
    }
  }

  TEST_CASE("issue 7: curve refuses a code past its size limit before any work, in one line") {
    std::string bits;
    for (int k = 0; k < 20'000; ++k) bits += "10";  // 40,000 bits: bad_alloc before
    const auto r = run_cli({"curve", "--code", bits});
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(lines(r.err) == 1);
    CHECK(r.err.size() < 400);
    CHECK(r.err.find("beams-design: error: code of 40000 runs with 20000 gaps is too long") == 0);
    const auto help = run_cli(std::vector<std::string>{"curve", "--help"});
    CHECK(help.status == 0);
    CHECK(help.out.find("size limit") != std::string::npos);
    CHECK(help.out.find("2000000 gap pairs") != std::string::npos);
  }
}
