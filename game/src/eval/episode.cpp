// An episode's metrics, measured as it runs.
#include "game/eval/episode.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "game/eval/comparison.h"

namespace game {

const std::vector<MetricColumn>& MetricColumns() {
  using K = MetricColumn::Kind;
  static const std::vector<MetricColumn> columns = {
      {Metric::Reached, "reached", "Reached", K::Flag, false},
      {Metric::TimeToGoal, "time_to_goal_s", "Time to goal (s)", K::Real, false},
      {Metric::PathLength, "path_length_m", "Path length (m)", K::Real, false},
      {Metric::StraightLine, "straight_line_m", "Straight line (m)", K::Real, false},
      {Metric::Spl, "spl", "SPL", K::Real, false},
      {Metric::MinClearance, "min_clearance_m", "Min. clearance (m)", K::Real, false},
      {Metric::MinClearanceSwept, "min_clearance_swept_m", "Min. clearance, swept (m)", K::Real,
       false},
      {Metric::CollisionTicks, "collision_ticks", "Contact ticks", K::Count, false},
      {Metric::CollisionEvents, "collision_events", "Contact events", K::Count, false},
      {Metric::SweptContactEvents, "swept_contact_events", "Contacts between ticks", K::Count,
       false},
      {Metric::Discomfort, "discomfort_frequency", "Discomfort frequency", K::Real, false},
      {Metric::AngularAcceleration, "angular_acceleration_radps2", "Mean abs. ang. accel. (rad/s²)",
       K::Real, false},
      {Metric::Jerk, "jerk_mps3", "Mean abs. jerk (m/s³)", K::Real, false},
      {Metric::Ticks, "ticks", "Ticks", K::Count, false},
      {Metric::Optimisations, "optimisations", "Optimisations", K::Count, false},
      {Metric::ExecTime, "exec_time_s", "Execution time (s)", K::Real, true},
      {Metric::PlannerCpuMean, "planner_cpu_mean_s", "Planner CPU per tick, mean (s)", K::Real,
       true},
      {Metric::PlannerCpuP50, "planner_cpu_p50_s", "Planner CPU per tick, p50 (s)", K::Real, true},
      {Metric::PlannerCpuP99, "planner_cpu_p99_s", "Planner CPU per tick, p99 (s)", K::Real, true},
      {Metric::PlannerCpuMax, "planner_cpu_max_s", "Planner CPU per tick, max (s)", K::Real, true},
  };
  return columns;
}

EpisodeMeter::EpisodeMeter(const Scenario& scenario, EpisodeOptions options)
    : m_scenario(&scenario), m_options(options) {
  for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
    if (scenario.obstacles[k].agent) m_agents.push_back(k);
  }
}

void EpisodeMeter::Observe(const std::vector<engine::Pose2>& obstacles, engine::Pose2 robot,
                           bool driven, const Twist& applied, double) {
  if (!driven) return;
  ++m_driven;
  m_v.push_back(applied.v);
  m_omega.push_back(applied.omega);
  double nearest = INFINITY;
  for (const std::size_t k : m_agents) {
    nearest =
        std::min(nearest, engine::Distance(robot.Position(), obstacles[k].Position()) -
                              m_scenario->robot.radius - m_scenario->obstacles[k].agent->radius);
  }
  if (nearest < m_options.discomfortDistance) ++m_uncomfortable;
}

EpisodeRecord EpisodeMeter::Finish(const RunMetrics& m, double execTime) {
  EpisodeRecord record;
  const auto set = [&](Metric metric, std::optional<double> value) {
    if (value && !std::isfinite(*value)) value.reset();
    record.values[static_cast<std::size_t>(metric)] = value;
  };
  record.outcome = m.Result();
  set(Metric::Reached, m.reached ? 1.0 : 0.0);
  set(Metric::TimeToGoal, m.arrivalTime);
  set(Metric::PathLength, m.pathLength);
  const double line = std::max(
      0.0, engine::Distance(m_scenario->robot.start.Position(), m_scenario->goal.position) -
               m_scenario->goal.tolerance);
  set(Metric::StraightLine, line);
  const double longer = std::max(m.pathLength, line);
  set(Metric::Spl, record.outcome != Outcome::Success ? 0.0 : longer > 0.0 ? line / longer : 1.0);
  set(Metric::MinClearance, m.minClearance);
  set(Metric::MinClearanceSwept, m.minClearanceSwept);
  set(Metric::CollisionTicks, static_cast<double>(m.collisionTicks));
  set(Metric::CollisionEvents, static_cast<double>(m.collisionEvents));
  set(Metric::SweptContactEvents, static_cast<double>(m.sweptContactEvents));
  if (!m_agents.empty() && m_driven > 0) {
    set(Metric::Discomfort, static_cast<double>(m_uncomfortable) / static_cast<double>(m_driven));
  }
  if (!m_v.empty()) {
    // From rest: the twist before the first driven tick, and before that, is zero.
    const double dt = m_scenario->dt;
    double angular = 0.0, jerk = 0.0;
    for (std::size_t k = 0; k < m_v.size(); ++k) {
      const double omega1 = k >= 1 ? m_omega[k - 1] : 0.0;
      const double v1 = k >= 1 ? m_v[k - 1] : 0.0;
      const double v2 = k >= 2 ? m_v[k - 2] : 0.0;
      angular += std::abs(m_omega[k] - omega1) / dt;
      jerk += std::abs(m_v[k] - 2.0 * v1 + v2) / (dt * dt);
    }
    const auto n = static_cast<double>(m_v.size());
    set(Metric::AngularAcceleration, angular / n);
    set(Metric::Jerk, jerk / n);
  }
  set(Metric::Ticks, static_cast<double>(m.ticks));
  set(Metric::Optimisations, static_cast<double>(m.optimisations));
  set(Metric::ExecTime, execTime);
  if (!m_cpu.empty()) {
    double sum = 0.0;
    for (const double t : m_cpu) sum += t;
    set(Metric::PlannerCpuMean, sum / static_cast<double>(m_cpu.size()));
    set(Metric::PlannerCpuP50, NearestRank(m_cpu, 0.50));
    set(Metric::PlannerCpuP99, NearestRank(m_cpu, 0.99));
    set(Metric::PlannerCpuMax, *std::max_element(m_cpu.begin(), m_cpu.end()));
  }
  return record;
}

namespace {

double ThreadCpuSeconds() {
  timespec now{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// The robot's own brain, with the CPU time of each decision counted: it decides exactly as the
// brain it holds.
class TimedBrain final : public Brain {
 public:
  TimedBrain(std::unique_ptr<Brain> brain, EpisodeMeter& meter)
      : m_brain(std::move(brain)), m_meter(meter) {}
  BrainDecision Decide(const BrainInput& input) override {
    const double start = ThreadCpuSeconds();
    BrainDecision decision = m_brain->Decide(input);
    m_meter.CountDecision(ThreadCpuSeconds() - start);
    return decision;
  }
  engine::DistanceMode Sensing() const override { return m_brain->Sensing(); }
  void SetTracing(bool on) override { m_brain->SetTracing(on); }
  void Draw(BrainCanvas& canvas, const engine::Pose2& pose) const override {
    m_brain->Draw(canvas, pose);
  }

 private:
  std::unique_ptr<Brain> m_brain;
  EpisodeMeter& m_meter;
};

}  // namespace

MeasuredEpisode MeasureEpisode(const Scenario& scenario, const std::string& planner,
                               std::uint64_t seed, const EpisodeOptions& options,
                               const StateObserver& observe) {
  const auto start = std::chrono::steady_clock::now();
  EpisodeMeter meter(scenario, options);
  std::vector<RobotSetup> robots = RobotsOf(scenario, planner, seed);
  robots.front().brain = std::make_unique<TimedBrain>(std::move(robots.front().brain), meter);
  std::uint64_t driven = 0;
  MeasuredEpisode measured;
  measured.run =
      RunRobots(scenario, std::move(robots), [&](Simulation& simulation, engine::Entity robot) {
        const RobotState& state = simulation.Robot(robot);
        const std::uint64_t ticks = simulation.Metrics(robot).ticks;
        static const std::vector<engine::Pose2> kNone;
        meter.Observe(meter.NeedsObstacles() ? simulation.ObstaclePoses() : kNone, state.pose,
                      ticks > driven, state.applied, scenario.dt);
        driven = ticks;
        if (observe) observe(simulation, robot);
      });
  measured.record =
      meter.Finish(measured.run.metrics,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  measured.record.planner = planner;
  measured.record.seed = seed;
  return measured;
}

EpisodeRecord RunEpisode(const Scenario& scenario, const std::string& planner, std::uint64_t seed,
                         const EpisodeOptions& options, const StateObserver& observe) {
  return MeasureEpisode(scenario, planner, seed, options, observe).record;
}

}  // namespace game
