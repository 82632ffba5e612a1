// Throttled progress reports for long runs.
#include "beams/run_control.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "beams/error.hpp"

namespace beams {

namespace {
constexpr std::int64_t report_interval_ns = 200'000'000;
constexpr std::int64_t first_report_ns = 500'000'000;  // short runs print nothing
}  // namespace

progress_meter::progress_meter(const run_control& control, const char* stage, std::uint64_t total)
    : control_(control), stage_(stage), total_(total) {
  next_report_ns_.store(first_report_ns, std::memory_order_relaxed);
}

void progress_meter::add(std::uint64_t n) {
  add(n, nullptr);
}

void progress_meter::add(std::uint64_t n, const std::function<std::string()>& note) {
  const std::uint64_t done = done_.fetch_add(n, std::memory_order_relaxed) + n;
  if (!control_.on_progress) return;
  const auto elapsed = std::chrono::steady_clock::now() - start_;
  const std::int64_t ns = std::chrono::duration_cast<std::chrono::nanoseconds>(elapsed).count();
  if (ns < next_report_ns_.load(std::memory_order_relaxed)) return;
  std::unique_lock lock(report_, std::try_to_lock);
  if (!lock.owns_lock() || ns < next_report_ns_.load(std::memory_order_relaxed)) return;
  next_report_ns_.store(ns + report_interval_ns, std::memory_order_relaxed);
  control_.on_progress(
      {stage_, done, total_, static_cast<double>(ns) * 1e-9, note ? note() : std::string()});
}

int hardware_threads() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

thread_count checked_threads(long long requested, std::string_view what) {
  if (requested < 0)
    throw input_error(
        fmt::format("invalid {} {}: 0 (all cores) or a positive count", what, requested));
  const int hardware = hardware_threads();
  if (requested > hardware) return {hardware, true};
  return {static_cast<int>(requested), false};
}

int run_control::arena_threads() const {
  return std::clamp(threads, 1, hardware_threads());
}

}  // namespace beams
