// An episode metric that lives only in the test tree, made as docs/extending.md says: a measure
// in its own file and a registration. It is how far the robot is left from its goal area at the
// episode's end: the distance from its last position to the goal less the goal's tolerance.
#include <algorithm>
#include <memory>

#include "game/eval/episode.h"

namespace {

class GoalDistance final : public game::EpisodeMeasure {
 public:
  explicit GoalDistance(const game::Scenario& scenario) : m_goal(scenario.goal) {}
  void Observe(const game::EpisodeTick& tick) override {
    m_last = tick.simulation.Robot(tick.robot).pose.Position();
  }
  std::optional<double> Value(const game::RunMetrics&) const override {
    return std::max(0.0, engine::Distance(m_last, m_goal.position) - m_goal.tolerance);
  }

 private:
  game::GoalSpec m_goal;
  engine::Vec2 m_last;
};

[[maybe_unused]] const bool kRegistered = game::RegisterEpisodeMetric({
    .key = "goal_distance_m",
    .kind = game::MetricColumn::Kind::Real,
    .summary = game::Summary::Mean,
    .table = game::ReportTable::Progress,
    .heading = "Left to goal (m)",
    .digits = 3,
    .make = [](const game::Scenario& scenario) { return std::make_unique<GoalDistance>(scenario); },
});

}  // namespace
