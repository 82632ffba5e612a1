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
  char out_name[] = "/tmp/beams_stop_out_XXXXXX", err_name[] = "/tmp/beams_stop_err_XXXXXX";
  const int out_fd = mkstemp(out_name), err_fd = mkstemp(err_name);
  REQUIRE(out_fd >= 0);
  REQUIRE(err_fd >= 0);
  unlink(out_name);
  unlink(err_name);
  std::vector<std::string> storage{BEAMS_CLI};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  std::this_thread::sleep_for(after);
  const auto signalled = clock_type::now();
  kill(pid, SIGINT);
  int wstatus = 0;
  REQUIRE(waitpid(pid, &wstatus, 0) == pid);
  timed_outcome t;
  t.seconds = std::chrono::duration<double>(clock_type::now() - signalled).count();
  t.result.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  t.result.out = beams::testing::detail::read_all(out_fd);
  t.result.err = beams::testing::detail::read_all(err_fd);
  t.result.output = t.result.out + t.result.err;
  close(out_fd);
  close(err_fd);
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
    const timed_outcome t = run_timed({"search", "--ncodes", "6", "--window-range", "4000:8000",
                                       "--time-limit", "1", "--threads", "2", "--format",
                                       "json"});
    MESSAGE("identified search --time-limit 1 returned after ", t.seconds, " s");
    CHECK(t.seconds < 1 + stop_bound_seconds);
    CHECK(t.result.status == 1);
    CHECK(t.result.out.find("\"partial\": true") != std::string::npos);
  }
}
