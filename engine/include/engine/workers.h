// Independent jobs over a few threads: each thread takes the next index not yet taken, so that
// long and short jobs even out without a plan. And a spare thread that takes part of many short
// jobs in the same way.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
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

namespace detail {

// Until done(): about a millisecond of pauses (20,000), then block() each time round.
template <class Done, class Block>
void SpinThen(const Done& done, const Block& block) {
  constexpr int kSpins = 20000;
  for (int spins = 0; !done(); ++spins) {
    if (spins < kSpins) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();  // spins gently: yields the core's pipeline to its sibling
#endif
    } else {
      block();
    }
  }
}

// Until `posted` says stop: waits for it to post a job other than the last (spinning, then
// sleeping on it), then run(job). Jobs start from 0, what `posted` holds before the first.
template <class Run>
void ServeJobs(std::atomic<std::uint32_t>& posted, std::uint32_t stop, const Run& run) {
  std::uint32_t seen = 0;
  for (;;) {
    std::uint32_t job = seen;
    SpinThen([&] { return (job = posted.load()) != seen; }, [&] { posted.wait(seen); });
    if (job == stop) return;
    seen = job;
    run(job);
  }
}

}  // namespace detail

/// A second thread for jobs too short to wake a sleeping thread for (a D-Bug0 generation takes
/// microseconds, a wake-up from sleep about as long): between jobs it spins for a while, then
/// sleeps until the next. Share is called from one thread at a time; tasks must not throw.
class SpareThread {
 public:
  SpareThread() : m_thread([this] { Serve(); }) {}
  ~SpareThread() {
    m_posted.store(kStop);
    m_posted.notify_one();
  }
  SpareThread(const SpareThread&) = delete;
  SpareThread& operator=(const SpareThread&) = delete;

  /// Runs task(i) for every i in [0, count), on the calling thread and the spare one, each
  /// taking the next index not yet taken; returns once all have run. The caller takes every
  /// index the spare thread has not, so a spare thread that is slow to wake (or not scheduled)
  /// delays a job by at most the task it took.
  void Share(std::uint32_t count, const std::function<void(std::uint32_t)>& task) {
    // No claim of the last job can succeed once claims are closed, so it is safe to set the
    // next one up; every access here is sequentially consistent, which makes that so (Work).
    m_claims.store(kClosed);
    m_task.store(&task);
    m_count.store(count);
    m_finished.store(0);
    const std::uint32_t job = m_job = m_job == kStop - 1 ? 1 : m_job + 1;
    m_claims.store(std::uint64_t{job} << 32);
    m_posted.store(job);
    m_posted.notify_one();
    Work(job);
    // Once spinning is over, yield: the spare thread may be waiting for this core.
    detail::SpinThen([&] { return m_finished.load() == count; }, [] { std::this_thread::yield(); });
  }

 private:
  static constexpr std::uint32_t kStop = UINT32_MAX;  // jobs are numbered 1 to kStop - 1
  static constexpr std::uint64_t kClosed = 0;         // job 0: none

  // Takes and runs indices of job until none is left. A claim is the job and the index in one
  // word, taken by compare-exchange. The task and count read before a claim that succeeds are
  // its job's: the job cannot have ended (its index has not run), so Share has not yet closed
  // the claims, let alone set up the next job, and all of it is in one sequentially consistent
  // order.
  void Work(std::uint32_t job) {
    std::uint64_t claim = m_claims.load();
    for (;;) {
      if (static_cast<std::uint32_t>(claim >> 32) != job) return;
      const auto index = static_cast<std::uint32_t>(claim);
      const std::function<void(std::uint32_t)>* task = m_task.load();
      if (index >= m_count.load()) return;
      if (!m_claims.compare_exchange_weak(claim, claim + 1)) continue;
      (*task)(index);
      m_finished.fetch_add(1);
      claim = m_claims.load();
    }
  }

  void Serve() {
    detail::ServeJobs(m_posted, kStop, [this](std::uint32_t job) { Work(job); });
  }

  // Set by Share before it posts a job, read by both threads while the job runs.
  std::atomic<const std::function<void(std::uint32_t)>*> m_task{nullptr};
  std::atomic<std::uint32_t> m_count{0};
  std::uint32_t m_job = 0;                       // Share's side: the last job posted
  std::atomic<std::uint64_t> m_claims{kClosed};  // job << 32 | the next index to take
  std::atomic<std::uint32_t> m_finished{0};
  std::atomic<std::uint32_t> m_posted{0};
  std::jthread m_thread;  // last: it starts once the members it reads exist
};

/// A fixed team of threads, the caller's among them, for jobs that come often and split into one
/// part per member: Run(task) calls task(member) once for each member 0 to Size() - 1, member 0 on
/// the calling thread and every other always on the same thread of its own, so that what a member
/// works on job after job stays in its core's cache (where SpareThread's tasks go to whichever
/// thread is free). Between jobs the members spin for a while, then sleep. Run is called from one
/// thread at a time; tasks must not throw.
class ThreadTeam {
 public:
  explicit ThreadTeam(std::size_t size) {
    for (std::size_t member = 1; member < std::max<std::size_t>(size, 1); ++member)
      m_threads.emplace_back([this, member] { Serve(member); });
  }
  ~ThreadTeam() {
    m_posted.store(kStop);
    m_posted.notify_all();
  }
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  std::size_t Size() const { return m_threads.size() + 1; }

  void Run(const std::function<void(std::size_t)>& task) {
    // Every member finished the last job before the last Run returned, so the task and the count
    // may be set up anew before the job is posted (sequentially consistent, as SpareThread's).
    m_task.store(&task);
    m_finished.store(0);
    m_job = m_job == kStop - 1 ? 1 : m_job + 1;
    m_posted.store(m_job);
    m_posted.notify_all();
    task(0);
    detail::SpinThen([&] { return m_finished.load() == m_threads.size(); },
                     [] { std::this_thread::yield(); });
  }

 private:
  static constexpr std::uint32_t kStop = UINT32_MAX;  // jobs are numbered 1 to kStop - 1

  void Serve(std::size_t member) {
    detail::ServeJobs(m_posted, kStop, [this, member](std::uint32_t) {
      (*m_task.load())(member);
      m_finished.fetch_add(1);
    });
  }

  std::atomic<const std::function<void(std::size_t)>*> m_task{nullptr};
  std::atomic<std::size_t> m_finished{0};
  std::uint32_t m_job = 0;  // Run's side: the last job posted
  std::atomic<std::uint32_t> m_posted{0};
  std::vector<std::jthread> m_threads;  // last: they start once the members they read exist
};

}  // namespace engine
