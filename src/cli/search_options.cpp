// Options and plumbing shared by the search subcommands: receiver limits, long runs.
#include "cli/search_options.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <limits>
#include <mutex>
#include <thread>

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

/// The --time-limit timer: a thread that raises `interrupted` when the limit passes,
/// unless end_long_run wakes it first.
struct run_timer {
  std::mutex mutex;
  std::condition_variable wake;
  bool ended = false;
  bool expired = false;
  double seconds = 0;
  std::thread thread;
};
run_timer timer;

extern "C" void on_interrupt(int) {
  interrupted.store(true);
}

/// Seconds as a rational, also in the form 1e9 or 2.5E-3 (a decimal times a power of ten).
rational parse_seconds(const std::string& text, const std::string& what) {
  const std::size_t e = text.find_first_of("eE");
  if (e == std::string::npos) return parse_rational(text, what);
  const std::string exponent = text.substr(e + 1);
  const bool digits = exponent.size() >= 1 && exponent.size() <= 3 &&
                      exponent.find_first_not_of("+-0123456789") == std::string::npos &&
                      exponent.find_first_of("+-", 1) == std::string::npos &&
                      exponent.find_first_of("0123456789") != std::string::npos;
  const int power = digits ? std::stoi(exponent) : 100;
  const auto bad = [&] {
    return input_error(
        fmt::format("invalid {} '{}': expected seconds such as 30, 2.5 or 1e9", what, text));
  };
  if (power < -12 || power > 12 || e == 0 || text[0] == '/') throw bad();
  rational mantissa;
  try {
    mantissa = parse_rational(text.substr(0, e), what);
  } catch (const input_error&) {
    throw bad();
  }
  rational scale = 1;
  for (int k = 0; k < (power < 0 ? -power : power); ++k) scale *= 10;
  return power < 0 ? rational(mantissa / scale) : rational(mantissa * scale);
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

void add_operating_range_options(po::options_description& options, const std::string& scored) {
  add_quantity_range_option(
      options, "window-range",
      fmt::format("the operating range, the window widths scored (every code identified from "
                  "its start unless --no-identify; default: {}), as",
                  scored));
  add_quantity_option(options, "identify-from",
                      "every code identified from this window width on (default: the start of "
                      "--window-range; none without one)");
  options.add_options()("no-identify", po::bool_switch(),
                        "no identification constraint, even with --window-range");
  add_turret_speed_options(options, "for --window-range-deg");
  add_timing_model_options(options);
  options.add_options()("min-margin-us", po::value<std::string>(),
                        "require a timing margin of at least this, us: every code identified "
                        "from the range's start with --tolerance-us raised to it");
}

namespace {

/// The form of a quantity the user gave ("window-range-deg", ...) and its text; empty if none.
std::pair<std::string, std::string> typed(const po::variables_map& values,
                                          const std::string& name) {
  for (const char* suffix : {"", "-us", "-deg"})
    if (values.count(name + suffix))
      return {"--" + name + suffix, values[name + suffix].as<std::string>()};
  return {};
}

}  // namespace

std::optional<rational> read_min_margin(const po::variables_map& values, const unit_system& units) {
  if (!values.count("min-margin-us")) return std::nullopt;
  const std::string& text = values["min-margin-us"].as<std::string>();
  const rational us = parse_rational(text, "--min-margin-us");
  if (us < 0) throw input_error(fmt::format("invalid --min-margin-us '{}': must be >= 0", text));
  return units.ticks_from_us(us);
}

search::operating_range read_operating_range(const po::variables_map& values) {
  search::operating_range r;
  const unit_choice choice = read_units(values);
  const unit_system& units = choice.units;
  // Over a speed range the narrow end of a range in degrees is shortest at the fast end, the
  // wide end longest at the slow end (docs/design.md).
  const unit_system fast = choice.fast_units();
  r.turret = units.turret();
  r.turret_fast = choice.turret_fast;
  r.timing = read_timing_model(values, units.tick_us());
  r.min_margin = read_min_margin(values, units);
  // The checks of search::check_operating_range, here so that the messages name the option
  // as typed, in its unit.
  const auto [range_flag, range_text] = typed(values, "window-range");
  if (auto range = read_quantity_range(values, "window-range", units)) {
    if (!range->from || !range->to)
      throw input_error(
          fmt::format("invalid {} '{}': expected A:B with both ends", range_flag, range_text));
    if (*range->from < 0)
      throw input_error(fmt::format("invalid {} '{}': A must be >= 0", range_flag, range_text));
    r.window = search::window_option{*range->from, *range->to};
    if (choice.turret_fast) r.window->from = *read_quantity_range(values, "window-range", fast)->from;
    // The curve engine's own limit, checked here so that the message names this option.
    constexpr ticks widest = std::numeric_limits<ticks>::max() / 4;
    if (r.window->to > rational(widest))
      throw input_error(fmt::format(
          "invalid {} '{}': B is above the widest window supported, {} ticks", range_flag,
          range_text, widest));
  }
  r.identify = !values["no-identify"].as<bool>();
  if (!r.identify && has_quantity(values, "identify-from"))
    throw input_error("give --identify-from or --no-identify, not both");
  if (r.identify) {
    r.identify_from = read_quantity(values, "identify-from", fast);
    const auto [from_flag, from_text] = typed(values, "identify-from");
    if (r.identify_from && *r.identify_from < 0)
      throw input_error(fmt::format("invalid {} '{}': a window width is >= 0", from_flag,
                                    from_text));
    if (r.identify_from && r.window && *r.identify_from > r.window->from)
      throw input_error(fmt::format(
          "invalid {} '{}': above the start of {} '{}'; below W_id sigma^2_id depends on the "
          "whole family, so start the range there or identify from its start",
          from_flag, from_text, range_flag, range_text));
    if (!r.identify_from && r.window) r.identify_from = r.window->from;
  }
  return r;
}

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

void add_long_run_options(po::options_description& options) {
  options.add_options()("threads", po::value<long long>()->default_value(0),
                        "worker threads (0: all cores); results do not depend on it")(
      "time-limit", po::value<std::string>()->default_value("0"),
      "stop after this many seconds, as Ctrl-C does: the best found so far, marked not proven "
      "(0: no limit)");
}

run_control begin_long_run(const po::variables_map& values) {
  const int threads = threads_option(values["threads"].as<long long>());
  const std::string limit_text = values["time-limit"].as<std::string>();
  const rational limit = parse_seconds(limit_text, "--time-limit");
  if (limit < 0 || limit > 1'000'000'000)
    throw input_error(fmt::format(
        "invalid --time-limit '{}': expected seconds in 0..1e9 (0: no limit)", limit_text));
  interrupted.store(false);
  timer.ended = false;
  timer.expired = false;
  timer.seconds = to_double(limit);
  if (limit > 0)
    timer.thread = std::thread([] {
      std::unique_lock lock(timer.mutex);
      const auto until = std::chrono::steady_clock::now() +
                         std::chrono::duration<double>(timer.seconds);
      if (!timer.wake.wait_until(lock, until, [] { return timer.ended; })) {
        timer.expired = true;
        interrupted.store(true);
      }
    });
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

void end_long_run(bool partial) {
  std::signal(SIGINT, SIG_DFL);
  if (timer.thread.joinable()) {
    {
      const std::lock_guard lock(timer.mutex);
      timer.ended = true;
    }
    timer.wake.notify_all();
    timer.thread.join();
  }
  if (progress_shown) std::fputs("\r\033[K", stderr);
  progress_shown = false;
  // A stop that came after the work was done changes nothing.
  if (partial && timer.expired)
    std::fputs(fmt::format("beams-design: time limit of {:g} s reached: the output is a partial "
                           "result\n",
                           timer.seconds)
                   .c_str(),
               stderr);
  else if (partial && interrupted.load())
    std::fputs("beams-design: interrupted: the output is a partial result\n", stderr);
}

}  // namespace beams::cli
