// Benchmark plumbing: repeated timing with medians, and sections of results/bench.md.
#pragma once

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

namespace beams::bench {

/// Runs `work` `repeats` times and returns the median wall time of one run, in seconds.
/// Each bench reports medians and ratios measured in the same process: these machines
/// have 2 noisy cores, so single timings are not quoted.
template <class F>
double median_seconds(F&& work, int repeats = 7) {
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    auto start = std::chrono::steady_clock::now();
    work();
    times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

/// Keeps the optimiser from deleting work whose result is otherwise unused.
template <class T>
void keep(const T& value) {
  asm volatile("" : : "g"(&value) : "memory");
}

/// One section of results/bench.md: a heading and its Markdown body (method, table).
struct section {
  std::string title;
  std::string markdown;
};

}  // namespace beams::bench
