// How many threads one run's planner may use. A D-Bug0 run with two evaluates each DE
// generation's candidates half on each (the same results: each candidate's rollout is its own).
// Runs side by side (an experiment's --jobs) already fill the cores, so one is the default; and
// a benchmark's planner CPU time is its calling thread's, which only one thread makes whole.
#pragma once

namespace game {

/// Process-wide: set once before runs start (the CLI's run command), read when a brain is made.
/// 1 or 2; anything above 2 counts as 2.
void SetPlanningThreads(int threads);
int PlanningThreads();

}  // namespace game
