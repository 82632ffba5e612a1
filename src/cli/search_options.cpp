// Options and plumbing shared by the search subcommands: receiver limits, long runs.
#include "cli/search_options.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>

#include "beams/error.hpp"
#include "cli/unit_options.hpp"

namespace beams::cli {

void add_limit_options(po::options_description& options, bool timing) {
  if (timing) add_timing_options(options);
  options.add_options()(
      "burst-us", po::value<std::string>()->default_value("22:500"),
      "ON run duration MIN:MAX in us; an empty end is no limit (22: lifts the maximum)")(
      "gap-us", po::value<std::string>()->default_value("26:"), "OFF run duration MIN:MAX in us")(
      "max-zero-run", po::value<std::string>()->default_value("1"),
      "most zeros in a row (bits), or none");
}

search::receiver_limits limits_from(const po::variables_map& values,
                                    const std::optional<symbol_timing>& given) {
  search::receiver_limits limits;
  const symbol_timing timing = given ? *given : read_units(values).units.timing();
  limits.t1_us = timing.t1_us();
  limits.t0_us = timing.t0_us();
  limits.tick_us = timing.tick_us;
  limits.burst_us = search::parse_us_range(values["burst-us"].as<std::string>(), "--burst-us");
  limits.gap_us = search::parse_us_range(values["gap-us"].as<std::string>(), "--gap-us");
  limits.max_zero_run = search::parse_max_zero_run(values["max-zero-run"].as<std::string>());
  search::to_ticks(limits);  // refuse durations that are not whole ticks
  return limits;
}

namespace {

std::atomic<bool> interrupted{false};
bool progress_shown = false;

extern "C" void on_interrupt(int) {
  interrupted.store(true);
}

void show_progress(const progress& p) {
  std::string eta;
  if (p.total > 0 && p.done > 0 && p.done < p.total && p.elapsed_seconds >= 2)
    eta = fmt::format(", ETA {:.0f} s", p.elapsed_seconds * static_cast<double>(p.total - p.done) /
                                            static_cast<double>(p.done));
  const std::string rate =
      p.total == 0 && p.elapsed_seconds > 0
          ? fmt::format(" ({:.3g}/s)", static_cast<double>(p.done) / p.elapsed_seconds)
          : std::string();
  const std::string note = p.note.empty() ? std::string() : "; " + p.note;
  const std::string line =
      p.total > 0
          ? fmt::format("\rbeams-design: {} {}/{} ({:.1f}%){}{}\033[K", p.stage, p.done, p.total,
                        100.0 * static_cast<double>(p.done) / static_cast<double>(p.total), eta,
                        note)
          : fmt::format("\rbeams-design: {} {}{}{}\033[K", p.stage, p.done, rate, note);
  std::fputs(line.c_str(), stderr);
  progress_shown = true;
}

}  // namespace

int threads_option(long long requested) {
  const thread_count count = checked_threads(requested, "--threads");
  if (count.capped)
    std::fputs(fmt::format("beams-design: note: --threads {} is above the {} hardware threads; "
                           "using {}\n",
                           requested, count.threads, count.threads)
                   .c_str(),
               stderr);
  return count.threads;
}

run_control begin_long_run(long long requested_threads) {
  const int threads = threads_option(requested_threads);
  interrupted.store(false);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  action.sa_flags = SA_RESETHAND;  // a second Ctrl-C ends the process at once
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  run_control control;
  control.stop = &interrupted;
  control.threads = threads;
  if (isatty(STDERR_FILENO)) control.on_progress = show_progress;
  return control;
}

void end_long_run() {
  std::signal(SIGINT, SIG_DFL);
  if (progress_shown) std::fputs("\r\033[K", stderr);
  progress_shown = false;
  if (interrupted.load())
    std::fputs("beams-design: interrupted: the output is a partial result\n", stderr);
}

}  // namespace beams::cli
