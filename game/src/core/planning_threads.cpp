// The number of threads a run's planner may use.
#include "game/core/planning_threads.h"

#include <algorithm>
#include <atomic>

namespace game {

namespace {
std::atomic<int> g_threads{1};
}  // namespace

void SetPlanningThreads(int threads) { g_threads = std::clamp(threads, 1, 2); }
int PlanningThreads() { return g_threads; }

}  // namespace game
