// The worker helpers: ForEachIndex's jobs and exceptions, SpareThread's shared jobs and
// ThreadTeam's parts.
#include "engine/workers.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

TEST(Workers, ForEachIndexRunsEveryIndexOnceAndRethrowsTheFirstFailure) {
  std::vector<std::atomic<int>> runs(1000);
  engine::ForEachIndex(runs.size(), 2, [&](std::size_t i) { ++runs[i]; });
  for (const auto& count : runs) ASSERT_EQ(count.load(), 1);
  EXPECT_THROW(engine::ForEachIndex(100, 2,
                                    [](std::size_t i) {
                                      if (i == 37) throw std::runtime_error("37");
                                    }),
               std::runtime_error);
}

// Thousands of short jobs back to back, as D-Bug0's generations come: every index of every job
// runs exactly once and before Share returns, whichever thread takes it, and with two cores the
// spare thread takes some.
TEST(Workers, SpareThreadRunsEveryIndexOfEveryJobOnceBeforeShareReturns) {
  engine::SpareThread spare;
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<long> byTheSpare{0};
  std::vector<std::atomic<int>> runs(64);
  for (int job = 0; job < 20000; ++job) {
    const auto count = static_cast<std::uint32_t>(job % 7 == 0 ? 0 : 1 + job % 64);
    for (std::uint32_t i = 0; i < count; ++i) runs[i] = 0;
    spare.Share(count, [&](std::uint32_t i) {
      ++runs[i];
      if (std::this_thread::get_id() != caller) ++byTheSpare;
    });
    for (std::uint32_t i = 0; i < count; ++i) ASSERT_EQ(runs[i].load(), 1) << "job " << job;
  }
  if (std::thread::hardware_concurrency() >= 2) {
    EXPECT_GT(byTheSpare.load(), 0);
  }
}

// Thousands of jobs back to back: each member's part of every job runs exactly once, before Run
// returns, and always on the same thread (member 0 on the caller's). More members than cores
// wait for each other's turns, so that case runs a few jobs only.
void CheckTeam(std::size_t members, int jobs) {
  engine::ThreadTeam team(members);
  ASSERT_EQ(team.Size(), members);
  std::vector<std::atomic<int>> runs(members);
  std::vector<std::thread::id> where(members);
  for (int job = 0; job < jobs; ++job) {
    for (auto& count : runs) count = 0;
    team.Run([&](std::size_t member) {
      ++runs[member];
      if (job == 0) where[member] = std::this_thread::get_id();
      EXPECT_EQ(where[member], std::this_thread::get_id());
    });
    for (const auto& count : runs) ASSERT_EQ(count.load(), 1) << "job " << job;
  }
  EXPECT_EQ(where[0], std::this_thread::get_id());
  for (std::size_t a = 0; a < members; ++a)
    for (std::size_t b = a + 1; b < members; ++b) EXPECT_NE(where[a], where[b]);
}

TEST(Workers, AThreadTeamRunsEachMembersPartOfEveryJobOnceAlwaysOnItsThread) {
  CheckTeam(1, 100);
  CheckTeam(2, 20000);
  CheckTeam(3, 200);
}

}  // namespace
