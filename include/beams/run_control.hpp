// Long runs (search, verify, turret sweeps): a stop flag checked inside the parallel loops, a
// thread limit, and throttled progress reports.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>

namespace beams {

/// One progress report. `total` is exact when known (candidate counts come from Burnside's
/// lemma before anything is enumerated), 0 when the stage has no known size.
struct progress {
  const char* stage;
  std::uint64_t done = 0, total = 0;
  double elapsed_seconds = 0;
  /// The stage's own state in words (e.g. a search's incumbent, bound and gap); may be empty.
  std::string note;
};

/// How a caller steers a long computation. The library never prints: it reports through
/// `on_progress` (called from any thread, one call at a time, at most about 5 times a
/// second) and stops early, keeping what it found, once `*stop` becomes true.
struct run_control {
  const std::atomic<bool>* stop = nullptr;
  std::function<void(const progress&)> on_progress;
  int threads = 0;  ///< oneTBB worker limit; 0: oneTBB's default. Results never depend on it.
  bool stopped() const { return stop != nullptr && stop->load(std::memory_order_relaxed); }
  /// `threads` as a tbb::task_arena may take it: in [1, hardware threads], whatever was set.
  int arena_threads() const;
};

/// A worker count checked for oneTBB. `threads` is 0 (oneTBB's default: every core) or in
/// [1, hardware_threads()]; `capped` says the request was above the hardware and lowered.
struct thread_count {
  int threads = 0;
  bool capped = false;
};
/// std::thread::hardware_concurrency(), at least 1.
int hardware_threads();
/// The one checked path for a requested number of worker threads. Throws input_error naming
/// `what` when requested < 0; caps values above hardware_threads().
thread_count checked_threads(long long requested, std::string_view what);

/// Counts work done by any thread and forwards throttled reports to run_control.
class progress_meter {
 public:
  progress_meter(const run_control& control, const char* stage, std::uint64_t total);
  /// Thread-safe.
  void add(std::uint64_t n = 1);
  /// The same, with the stage's state: `note` is called only when a report is due.
  void add(std::uint64_t n, const std::function<std::string()>& note);
  std::uint64_t done() const { return done_.load(std::memory_order_relaxed); }

 private:
  const run_control& control_;
  const char* stage_;
  std::uint64_t total_;
  std::atomic<std::uint64_t> done_{0};
  std::atomic<std::int64_t> next_report_ns_{0};
  std::mutex report_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace beams
