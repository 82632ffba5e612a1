// Parallel work under a run_control's worker limit. oneTBB is an implementation detail of
// the libraries: this header is not installed.
#pragma once

#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "beams/run_control.hpp"

namespace beams::detail {

/// Runs `work` (which may start oneTBB parallel loops) in a task arena of control.threads
/// workers, or in oneTBB's default arena (every core) when that is 0.
template <class Work>
void with_worker_limit(const run_control& control, Work&& work) {
  if (control.threads > 0)
    tbb::task_arena(control.arena_threads()).execute(work);
  else
    work();
}

/// The distinct values of `values`, ascending (sorted in parallel, in the caller's arena: the
/// union of every code's keys is a few hundred thousand values).
inline std::vector<std::uint64_t> sorted_distinct(std::vector<std::uint64_t> values) {
  tbb::parallel_sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

}  // namespace beams::detail
