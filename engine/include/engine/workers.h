// Independent jobs over a few threads: each thread takes the next index not yet taken, so that
// long and short jobs even out without a plan.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace engine {

/// Runs task(i) for every i in [0, count) on up to jobs threads, the caller's among them, and
/// returns once all have ended. Before taking an index a thread asks stop(); once it says true no
/// new index is taken (those under way finish). The first exception a task throws also stops
/// the taking and is rethrown here, after the other threads have ended.
template <typename Task, typename Stop>
void ForEachIndex(std::size_t count, int jobs, const Task& task, const Stop& stop) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex mutex;
  const auto work = [&] {
    while (!failed && !stop()) {
      const std::size_t i = next++;
      if (i >= count) return;
      try {
        task(i);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        failed = true;
      }
    }
  };
  {
    std::vector<std::jthread> workers;
    const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(jobs, 1)),
                                                      std::max<std::size_t>(count, 1));
    for (std::size_t j = 1; j < threads; ++j) workers.emplace_back(work);
    work();
  }  // joins
  if (failure) std::rethrow_exception(failure);
}

/// ForEachIndex that never stops early.
template <typename Task>
void ForEachIndex(std::size_t count, int jobs, const Task& task) {
  ForEachIndex(count, jobs, task, [] { return false; });
}

}  // namespace engine
