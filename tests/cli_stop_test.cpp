// Stopping on time: --time-limit and Ctrl-C end a long run promptly, with what it found.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"

namespace {

using clock_type = std::chrono::steady_clock;

/// A generous bound for a loaded machine: the contract is 1 s past the stop.
constexpr double stop_bound_seconds = 4;

struct timed_outcome {
  beams::testing::cli_outcome result;
  double seconds = 0;  ///< wall time from the start (or from the SIGINT) to the exit
};

/// Runs BEAMS_CLI with `args`; measures the wall time it takes.
timed_outcome run_timed(const std::vector<std::string>& args) {
  const auto start = clock_type::now();
  timed_outcome t{beams::testing::run_cli(args), 0};
  t.seconds = std::chrono::duration<double>(clock_type::now() - start).count();
  return t;
}

/// Starts BEAMS_CLI with `args`, sends it SIGINT after `after`, and measures the time from
/// the signal to its exit.
timed_outcome run_interrupted(const std::vector<std::string>& args,
                              std::chrono::milliseconds after) {
  clock_type::time_point signalled;
  timed_outcome t;
  t.result = beams::testing::run_cli_with(args, [&](pid_t pid) {
    std::this_thread::sleep_for(after);
    signalled = clock_type::now();
    kill(pid, SIGINT);
  });
  t.seconds = std::chrono::duration<double>(clock_type::now() - signalled).count();
  return t;
}

}  // namespace

TEST_SUITE("cli_stop") {
  TEST_CASE("--time-limit 1 ends a long pairwise search promptly, partial, with its families") {
    // Without a limit this search runs for minutes (the audit stopped it at 5 s: 15.8 s).
    const timed_outcome t = run_timed({"search", "--ncodes", "32", "--min-distance", "2",
                                       "--window-range-deg", "2:10", "--turret-rps", "10",
                                       "--time-limit", "1", "--threads", "2"});
    MESSAGE("search --time-limit 1 returned after ", t.seconds, " s");
    CHECK(t.seconds < 1 + stop_bound_seconds);
    CHECK(t.result.status == 1);
    CHECK(t.result.out.find("PARTIAL RESULT") != std::string::npos);
    CHECK(t.result.err.find("time limit of 1 s reached") != std::string::npos);
  }

  TEST_CASE("Ctrl-C ends verify promptly: the sets it settled, and the ones it did not") {
    const timed_outcome t =
        run_interrupted({"verify", "--ncodes", "9", "--threads", "2"}, std::chrono::seconds(1));
    MESSAGE("verify returned ", t.seconds, " s after SIGINT");
    CHECK(t.seconds < stop_bound_seconds);
    CHECK(t.result.status == 1);
    CHECK(t.result.out.find("PARTIAL RESULT: stopped:") != std::string::npos);
    CHECK(t.result.out.find("not settled") != std::string::npos);
    CHECK(t.result.err.find("interrupted: the output is a partial result") != std::string::npos);
  }

  TEST_CASE("a stopped identified search returns promptly, marked partial") {
    // About 8 s unstopped on 2 cores (the lengths past the default's 26 bits).
    const timed_outcome t = run_timed({"search", "--ncodes", "6", "--window-range", "4000:8000",
                                       "--length-range", "8:30", "--time-limit", "1",
                                       "--threads", "2", "--format", "json"});
    MESSAGE("identified search --time-limit 1 returned after ", t.seconds, " s");
    CHECK(t.seconds < 1 + stop_bound_seconds);
    CHECK(t.result.status == 1);
    CHECK(t.result.out.find("\"partial\": true") != std::string::npos);
  }
}
