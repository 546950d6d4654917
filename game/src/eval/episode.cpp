// An episode's metrics, measured as it runs.
#include "game/eval/episode.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "engine/assert.h"
#include "game/eval/comparison.h"
#include "game/planners/planner.h"

namespace game {

namespace {

struct AddedRegistry {
  std::vector<EpisodeMetricSpec> specs;  // by key
  bool read = false;                     // MetricColumns() has been built from them
};
AddedRegistry& Added() {
  static AddedRegistry registry;
  return registry;
}

const RunMetricColumn* RunColumn(std::string_view key) {
  for (const RunMetricColumn& column : RunMetricColumns()) {
    if (key == column.key) return &column;
  }
  ENGINE_ASSERT(false && "no run metric of that key");
  return nullptr;
}

}  // namespace

bool RegisterEpisodeMetric(EpisodeMetricSpec spec) {
  AddedRegistry& registry = Added();
  ENGINE_ASSERT(!registry.read && spec.make);
  const auto at = std::lower_bound(
      registry.specs.begin(), registry.specs.end(), spec.key,
      [](const EpisodeMetricSpec& a, const std::string& key) { return a.key < key; });
  ENGINE_ASSERT(at == registry.specs.end() || at->key != spec.key);
  registry.specs.insert(at, std::move(spec));
  return true;
}

const std::vector<EpisodeMetricSpec>& AddedEpisodeMetrics() { return Added().specs; }

const std::vector<MetricColumn>& MetricColumns() {
  using K = MetricColumn::Kind;
  using S = Summary;
  using T = ReportTable;
  // A run metric's row: its kind is the run metric's.
  const auto run = [](Metric metric, const char* key, const char* runKey, S summary, T table,
                      const char* heading, int digits) {
    const RunMetricColumn* column = RunColumn(runKey);
    const K kind = column->kind == RunMetricColumn::Kind::Flag    ? K::Flag
                   : column->kind == RunMetricColumn::Kind::Count ? K::Count
                                                                  : K::Real;
    return MetricColumn{metric,
                        key,
                        kind,
                        false,
                        column,
                        summary,
                        table,
                        heading,
                        digits,
                        1.0,
                        MetricColumn::kBuiltIn};
  };
  const auto own = [](Metric metric, const char* key, K kind, bool timing, S summary, T table,
                      const char* heading, int digits, double scale = 1.0) {
    return MetricColumn{metric,
                        key,
                        kind,
                        timing,
                        nullptr,
                        summary,
                        table,
                        heading,
                        digits,
                        scale,
                        MetricColumn::kBuiltIn};
  };
  static const std::vector<MetricColumn> builtIn = {
      run(Metric::Reached, "reached", "reached", S::None, T::None, nullptr, 0),
      run(Metric::TimeToGoal, "time_to_goal_s", "arrival_time_s", S::MeanOfSuccesses, T::Progress,
          "Time to goal (s)¹", 2),
      run(Metric::PathLength, "path_length_m", "path_length_m", S::MeanOfSuccesses, T::Progress,
          "Path length (m)¹", 3),
      own(Metric::StraightLine, "straight_line_m", K::Real, false, S::None, T::None, nullptr, 0),
      own(Metric::Spl, "spl", K::Real, false, S::Mean, T::Progress, "SPL", 3),
      run(Metric::MinClearance, "min_clearance_m", "min_clearance_m", S::Mean, T::Progress,
          "Min. clearance (m)", -3),
      run(Metric::MinClearanceSwept, "min_clearance_swept_m", "min_clearance_swept_m", S::Mean,
          T::Progress, "Min. clearance, swept (m)", -3),
      run(Metric::CollisionTicks, "collision_ticks", "collision_ticks", S::Mean, T::Safety,
          "Contact ticks", 1),
      run(Metric::CollisionEvents, "collision_events", "collision_events", S::None, T::None,
          nullptr, 0),
      run(Metric::SweptContactEvents, "swept_contact_events", "swept_contact_events", S::None,
          T::None, nullptr, 0),
      own(Metric::Discomfort, "discomfort_frequency", K::Real, false, S::Mean, T::Safety,
          "Discomfort", 3),
      own(Metric::AngularAcceleration, "angular_acceleration_radps2", K::Real, false, S::Mean,
          T::Safety, "Ang. accel. (rad/s²)", 2),
      own(Metric::Jerk, "jerk_mps3", K::Real, false, S::Mean, T::Safety, "Jerk (m/s³)", 1),
      own(Metric::JerkPeak, "jerk_peak_mps3", K::Real, false, S::Mean, T::Social,
          "Peak jerk (m/s³)", 1),
      run(Metric::Ticks, "ticks", "ticks", S::None, T::None, nullptr, 0),
      run(Metric::Optimisations, "optimisations", "optimisations", S::None, T::None, nullptr, 0),
      own(Metric::ExecTime, "exec_time_s", K::Real, true, S::Mean, T::Cost, "Episode (s)", 4),
      own(Metric::PlannerCpuMean, "planner_cpu_mean_s", K::Real, true, S::Mean, T::Cost,
          "CPU/tick mean (µs)", 1, 1e6),
      own(Metric::PlannerCpuP50, "planner_cpu_p50_s", K::Real, true, S::Mean, T::Cost,
          "CPU/tick p50 (µs)", 1, 1e6),
      own(Metric::PlannerCpuP99, "planner_cpu_p99_s", K::Real, true, S::Mean, T::Cost,
          "CPU/tick p99 (µs)", 1, 1e6),
      own(Metric::PlannerCpuMax, "planner_cpu_max_s", K::Real, true, S::Max, T::Cost, "max (µs)", 1,
          1e6),
      // Wall clock per global plan (planner.navigation; issue 27's planning time per plan),
      // empty without the layer.
      own(Metric::GlobalPlanMean, "global_plan_mean_s", K::Real, true, S::Mean, T::Cost,
          "Global plan mean (ms)", 2, 1e3),
      own(Metric::GlobalPlanMax, "global_plan_max_s", K::Real, true, S::Max, T::Cost,
          "Global plan max (ms)", 2, 1e3),
  };
  static const std::vector<MetricColumn> columns = [] {
    std::vector<MetricColumn> all;
    for (const MetricColumn& column : builtIn) {
      if (!column.timing) all.push_back(column);
    }
    AddedRegistry& registry = Added();
    registry.read = true;
    for (std::size_t i = 0; i < registry.specs.size(); ++i) {
      const EpisodeMetricSpec& spec = registry.specs[i];
      all.push_back({static_cast<Metric>(kMetricCount + i), spec.key.c_str(), spec.kind, false,
                     nullptr, spec.summary, spec.table, spec.heading.c_str(), spec.digits, 1.0, i,
                     spec.weight.empty() ? nullptr : spec.weight.c_str()});
    }
    for (const MetricColumn& column : builtIn) {
      if (column.timing) all.push_back(column);
    }
    return all;
  }();
  return columns;
}

EpisodeMeter::EpisodeMeter(const Scenario& scenario, EpisodeOptions options)
    : m_scenario(&scenario), m_options(options) {
  for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
    if (scenario.obstacles[k].agent) m_agents.push_back(k);
  }
  for (const EpisodeMetricSpec& spec : AddedEpisodeMetrics())
    m_added.push_back(spec.make(scenario));
}

void EpisodeMeter::ObserveAdded(const EpisodeTick& tick) {
  for (const auto& measure : m_added) measure->Observe(tick);
}

void EpisodeMeter::Observe(const std::vector<engine::Pose2>& obstacles,
                           const std::vector<bool>& present, engine::Pose2 robot, bool driven,
                           const Twist& applied, double) {
  if (!driven) return;
  ++m_driven;
  m_twists.push_back(applied);
  double nearest = INFINITY;
  for (const std::size_t k : m_agents) {
    if (k < present.size() && !present[k]) continue;
    nearest =
        std::min(nearest, engine::Distance(robot.Position(), obstacles[k].Position()) -
                              m_scenario->robot.radius - m_scenario->obstacles[k].agent->radius);
  }
  if (nearest < m_options.discomfortDistance) ++m_uncomfortable;
}

EpisodeRecord EpisodeMeter::Finish(const RunMetrics& m, double execTime,
                                   std::span<const double> planningTimes) {
  EpisodeRecord record;
  const auto set = [&](Metric metric, std::optional<double> value) {
    if (value && !std::isfinite(*value)) value.reset();
    record.values[static_cast<std::size_t>(metric)] = value;
  };
  record.outcome = m.Result();
  for (const MetricColumn& column : MetricColumns()) {
    if (column.run == nullptr) continue;
    const RunMetricValue value = column.run->value(m);
    if (const auto* flag = std::get_if<bool>(&value)) set(column.metric, *flag ? 1.0 : 0.0);
    if (const auto* count = std::get_if<std::uint64_t>(&value)) {
      set(column.metric, static_cast<double>(*count));
    }
    if (const auto* real = std::get_if<double>(&value)) set(column.metric, *real);
  }
  const double line = std::max(
      0.0, engine::Distance(m_scenario->robot.start.Position(), m_scenario->goal.position) -
               m_scenario->goal.tolerance);
  set(Metric::StraightLine, line);
  const double longer = std::max(m.pathLength, line);
  set(Metric::Spl, record.outcome != Outcome::Success ? 0.0 : longer > 0.0 ? line / longer : 1.0);
  if (!m_agents.empty() && m_driven > 0) {
    set(Metric::Discomfort, static_cast<double>(m_uncomfortable) / static_cast<double>(m_driven));
  }
  if (!m_twists.empty()) {
    // From rest: the twist before the first driven tick, and before that, is zero. A holonomic
    // robot's jerk is the norm of its velocity's second difference; it does not turn.
    const bool holonomic = m_scenario->robot.model == RobotModel::Holonomic;
    const double dt = m_scenario->dt;
    double angular = 0.0, jerk = 0.0, peak = 0.0;
    for (std::size_t k = 0; k < m_twists.size(); ++k) {
      const Twist& t0 = m_twists[k];
      const Twist t1 = k >= 1 ? m_twists[k - 1] : Twist{};
      const Twist t2 = k >= 2 ? m_twists[k - 2] : Twist{};
      angular += std::abs(t0.omega - t1.omega) / dt;
      const double change =
          holonomic ? engine::Length({t0.vx - 2.0 * t1.vx + t2.vx, t0.vy - 2.0 * t1.vy + t2.vy})
                    : std::abs(t0.v - 2.0 * t1.v + t2.v);
      jerk += change / (dt * dt);
      peak = std::max(peak, change / (dt * dt));
    }
    const auto n = static_cast<double>(m_twists.size());
    set(Metric::AngularAcceleration, angular / n);
    set(Metric::Jerk, jerk / n);
    set(Metric::JerkPeak, peak);
  }
  for (std::size_t i = 0; i < m_added.size(); ++i) {
    set(static_cast<Metric>(kMetricCount + i), m_added[i]->Value(m));
  }
  set(Metric::ExecTime, execTime);
  if (!m_cpu.empty()) {
    double sum = 0.0;
    for (const double t : m_cpu) sum += t;
    set(Metric::PlannerCpuMean, sum / static_cast<double>(m_cpu.size()));
    set(Metric::PlannerCpuP50, NearestRank(m_cpu, 0.50));
    set(Metric::PlannerCpuP99, NearestRank(m_cpu, 0.99));
    set(Metric::PlannerCpuMax, *std::max_element(m_cpu.begin(), m_cpu.end()));
  }
  if (!planningTimes.empty()) {
    double sum = 0.0;
    for (const double t : planningTimes) sum += t;
    set(Metric::GlobalPlanMean, sum / static_cast<double>(planningTimes.size()));
    set(Metric::GlobalPlanMax, *std::max_element(planningTimes.begin(), planningTimes.end()));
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

MeasuredEpisode MeasureEpisode(const Scenario& given, const std::string& planner,
                               std::uint64_t seed, const EpisodeOptions& options,
                               const StateObserver& observe) {
  // NAME:MODEL runs NAME on the scene's robot made a robot of MODEL.
  const auto parsed = ParsePlannerEntry(planner);
  if (const auto* problem = std::get_if<std::string>(&parsed))
    throw std::invalid_argument(*problem);
  const PlannerEntry& entry = std::get<PlannerEntry>(parsed);
  std::optional<Scenario> converted;
  if (entry.model && *entry.model != given.robot.model) {
    converted = WithRobotModel(given, *entry.model);
  }
  const Scenario& scenario = converted ? *converted : given;
  const auto start = std::chrono::steady_clock::now();
  EpisodeMeter meter(scenario, options);
  std::vector<RobotSetup> robots = RobotsOf(scenario, entry.planner, seed);
  robots.front().brain = std::make_unique<TimedBrain>(std::move(robots.front().brain), meter);
  std::uint64_t driven = 0;
  MeasuredEpisode measured;
  measured.run =
      RunRobots(scenario, std::move(robots), [&](Simulation& simulation, engine::Entity robot) {
        const RobotState& state = simulation.Robot(robot);
        const std::uint64_t ticks = simulation.Metrics(robot).ticks;
        static const std::vector<engine::Pose2> kNone;
        static const std::vector<bool> kAll;
        const bool needs = meter.NeedsObstacles();
        meter.Observe(needs ? simulation.ObstaclePoses() : kNone,
                      needs ? simulation.ObstaclesPresent() : kAll, state.pose, ticks > driven,
                      state.applied, scenario.dt);
        meter.ObserveAdded({scenario, simulation, robot, ticks > driven});
        driven = ticks;
        if (observe) observe(simulation, robot);
      });
  measured.record =
      meter.Finish(measured.run.metrics,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                   measured.run.planningTimes);
  measured.record.planner = planner;
  measured.record.seed = seed;
  return measured;
}

EpisodeRecord RunEpisode(const Scenario& scenario, const std::string& planner, std::uint64_t seed,
                         const EpisodeOptions& options, const StateObserver& observe) {
  return MeasureEpisode(scenario, planner, seed, options, observe).record;
}

}  // namespace game
