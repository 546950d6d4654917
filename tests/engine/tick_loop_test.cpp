// The fixed-step tick loop: order of systems and drift-free time.
#include "engine/tick_loop.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

TEST(TickLoop, RunsSystemsInTheOrderTheyWereAdded) {
  engine::TickLoop loop(0.03);
  std::vector<std::string> calls;
  for (const char* name : {"sensing", "brains", "kinematics"}) {
    loop.AddSystem(name, [&calls, name](const engine::TickInfo&) { calls.emplace_back(name); });
  }
  loop.Tick();
  loop.Tick();
  EXPECT_EQ(calls, (std::vector<std::string>{"sensing", "brains", "kinematics", "sensing", "brains",
                                             "kinematics"}));
  EXPECT_EQ(loop.SystemNames(), (std::vector<std::string>{"sensing", "brains", "kinematics"}));
}

TEST(TickLoop, TimeIsTickTimesDtWithoutAccumulatedError) {
  engine::TickLoop loop(0.03);
  std::vector<double> times;
  loop.AddSystem("clock", [&](const engine::TickInfo& info) {
    EXPECT_EQ(info.dt, 0.03);
    EXPECT_EQ(info.nextTime, static_cast<double>(info.tick + 1) * 0.03);
    times.push_back(info.time);
  });
  for (int i = 0; i < 500; ++i) loop.Tick();
  EXPECT_EQ(loop.TickCount(), 500u);
  for (int i = 0; i < 500; ++i) EXPECT_EQ(times[i], i * 0.03);
  EXPECT_EQ(loop.Time(), 500 * 0.03);
}

}  // namespace
