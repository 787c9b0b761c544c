// Running independent tasks on a few threads: the one worker pool of the analysis (per
// performer, per boundary list, per window of a long mixture fit). Results do not depend on the
// number of threads: tasks write disjoint data and failures are reported as a serial run would.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

#include "core/base/result.h"

namespace kosei {

// Runs task(i) for every i in [0, count) on up to `threads` threads (>= 1; the calling thread is
// one of them, so threads = 1 runs everything in order on it); tasks must touch disjoint data.
// After every task has finished, an exception of a task is rethrown on the calling thread, the
// lowest index's.
template <typename Task>
void run_indexed(int count, int threads, const Task& task) {
  const int workers = std::clamp(threads, 1, std::max(count, 1));
  if (workers == 1) {
    for (int i = 0; i < count; ++i) task(i);
    return;
  }
  std::vector<std::exception_ptr> thrown(static_cast<std::size_t>(count));
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        task(i);
      } catch (...) {
        thrown[static_cast<std::size_t>(i)] = std::current_exception();
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
  }
  for (const std::exception_ptr& e : thrown)
    if (e) std::rethrow_exception(e);
}

// run_indexed() for tasks returning a Status: the failure of the lowest failing index (the one a
// serial run stops at), after every task has finished (an exception of a task is rethrown
// first); on one thread it stops at that index.
template <typename Task>
Status for_each_index(int count, int threads, const Task& task) {
  if (std::clamp(threads, 1, std::max(count, 1)) == 1) {
    for (int i = 0; i < count; ++i)
      if (Status s = task(i); !s) return s;
    return Ok{};
  }
  std::vector<Status> status(static_cast<std::size_t>(count), Ok{});
  run_indexed(count, threads, [&](int i) { status[static_cast<std::size_t>(i)] = task(i); });
  for (Status& s : status)
    if (!s) return s;
  return Ok{};
}

}  // namespace kosei
