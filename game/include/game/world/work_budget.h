// How much work a run can take, estimated before it starts, so that settings that would run
// for days are refused with a message instead of hanging the program.
#pragma once

#include <optional>
#include <string>

#include "game/scenario/scenario.h"

namespace game {

/// The most a run may cost without --no-work-budget, in body-steps: one rollout (or live) step
/// of the robot measured against one body. About two minutes of one core on this project's
/// machine when every tick optimises; the paper's D-Bug0 settings need at most 8e7.
inline constexpr double kMaxRunWork = 1e10;

/// The most work a run of planner on scenario can take, in body-steps: its descriptor's
/// worst-case steps per tick (every tick optimising, for a planner that optimises).
double EstimateRunWork(const Scenario& scenario, const std::string& planner);

/// A one-line problem naming the settings if that estimate is over kMaxRunWork, else nullopt.
std::optional<std::string> RunWorkProblem(const Scenario& scenario, const std::string& planner);

}  // namespace game
