// Settings that several planners have, declared once: the obstacle prediction of every planner
// that looks ahead, and the robot limits a planner falls back on where the scenario's
// robot.limits has none. A planner puts these rows in its own table (settings_table.h).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "game/core/settings_table.h"
#include "game/robot/kinematics.h"
#include "game/robot/prediction.h"

namespace game::bind {

/// `prediction`: where the planner expects the obstacles over its horizon. The scenario loader
/// finds these rows by their role (oracles refused where no script foretells an agent).
template <class S>
BoundSetting<S> PredictionOf(game::Prediction S::*member, std::string flag = "") {
  BoundSetting<S> row = Choice<S, game::Prediction>(
      "prediction", member,
      {{"oracle", game::Prediction::Oracle},
       {"constant_velocity", game::Prediction::ConstantVelocity}},
      "where the obstacles will be and how fast they go: from their scripts (oracle, the "
      "paper's assumption, method §3) or extrapolated from their observed velocities",
      std::move(flag));
  row.spec.role = SettingRole::Prediction;
  return row;
}

/// A robot limit the planner needs and uses where robot.limits has none: key, the limit in
/// RobotLimits, and what it bounds with its unit ("v, m/s").
template <class S>
BoundSetting<S> FallbackLimit(std::string key, RobotLimits S::*limits, double RobotLimits::*limit,
                              const std::string& what) {
  return Real<S>(
      std::move(key), [limits, limit](S& s) -> double& { return s.*limits.*limit; }, 1e-6, 1e6,
      "bound on " + what + ", where robot.limits has none");
}

}  // namespace game::bind
