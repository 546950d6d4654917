// D-Bug0 (method §3).
#include "game/planners/dbug0.h"

#include <cmath>
#include <limits>
#include <string>

#include "game/core/planning_threads.h"
#include "game/core/previous_implementation.h"
#include "game/planners/shared_settings.h"

namespace game {

namespace {

// The box of p = [s, g1, g2] and every DE setting are the paper's (method §3). Limits: rand/1
// needs the target and three others, all different (eq. 15); beyond the upper ones a run takes
// hours, which is never what a user meant.
using D = Dbug0Settings;

// One interval setting of the box, its ends at index j of lower and upper.
template <class S>
BoundSetting<S> BoxSetting(const char* name, int j, const std::string& help, std::string flag) {
  return bind::Interval<S>(
      std::string("bounds.") + name,
      [j](const S& d) {
        return Bounds{d.lower[j], d.upper[j]};
      },
      [j](S& d, Bounds b) {
        d.lower[j] = b.lower;
        d.upper[j] = b.upper;
      },
      1e6, help, std::move(flag));
}

// An extension of ours (issue 30; docs/method.md, Extensions): off is the paper's D-Bug0, and
// recordings made before it ran with it off.
template <class S>
BoundSetting<S> Extension(std::string key, bool D::*member, std::string off, std::string on,
                          std::string help) {
  BoundSetting<S> row = bind::Choice<S, bool>(
      std::move(key), member, {{std::move(off), false}, {std::move(on), true}}, std::move(help));
  row.spec.addedLater = true;
  return row;
}

// The rows of a block of D-Bug0's settings, their defaults S's; the command-line flags only for
// the paper's planner (flagged = false leaves them to --set).
template <class S>
std::vector<BoundSetting<S>> Dbug0Rows(bool flagged) {
  const auto flag = [flagged](const char* name) { return flagged ? std::string(name) : ""; };
  BoundSetting<S> margin = bind::Real<S>(
      "safety_margin", &D::safetyMargin, 0.0, 10.0,
      "surface distance each rollout step must keep from every obstacle, m (ours: 0 is "
      "the paper's eq. 14)");
  margin.spec.addedLater = true;  // recordings before it ran with 0
  return {
      bind::Integer<S>(
          "population", [](S& d) -> int& { return d.de.populationSize; }, 4, 10000,
          "DE population size NP (method §3)", flag("population")),
      bind::Integer<S>(
          "generations", [](S& d) -> int& { return d.de.generations; }, 0, 100000,
          "DE generations G_max (method §3)", flag("generations")),
      bind::Real<S>(
          "F", [](S& d) -> double& { return d.de.F; }, 0.0, 2.0,
          "DE differential weight F (method §3, eq. 15)", flag("F"), true),
      bind::Real<S>(
          "CR", [](S& d) -> double& { return d.de.CR; }, 0.0, 1.0,
          "DE crossover rate CR (method §3, eq. 16)", flag("CR")),
      bind::Choice<S, BoundRepair>(
          "repair", [](S& d) -> BoundRepair& { return d.de.repair; },
          {{"resample", BoundRepair::Resample}, {"clip", BoundRepair::Clip}},
          "mutants outside the box: resample or clip (the paper is silent; method §3)",
          flag("repair")),
      bind::Integer<S>("horizon", &D::horizonSteps, 1, 10000,
                       "rollout horizon h, ticks (method §3, eq. 13)", flag("horizon")),
      BoxSetting<S>("s", 0, "search box of s (method §3), LO,HI", flag("bound-s")),
      BoxSetting<S>("g1", 1, "search box of g1, m/s (method §3), LO,HI", flag("bound-g1")),
      BoxSetting<S>("g2", 2, "search box of g2, 1/s (method §3), LO,HI", flag("bound-g2")),
      bind::PredictionOf<S>(&D::prediction, flag("prediction")),
      std::move(margin),
      Extension<S>("constraint", &D::swept, "ticks", "swept",
                   "where eq. 14 is tested: at the rollout's ticks (the paper's) or over every "
                   "moment between them too (ours)"),
      Extension<S>("trigger", &D::predictedContactTrigger, "d_min", "predicted_contact",
                   "when DE runs: while d_obs < d_min (the paper's) or also while the parameters "
                   "in use, rolled out over the horizon, would touch an obstacle (ours)"),
      Extension<S>("goal_gain", &D::capGoalGain, "distance", "capped",
                   "the goal law's gain: d_g / 2 (the paper's) or, on the ticks DE runs and in "
                   "its rollouts, min(d_g / 2, g1), so that DE can slow the robot (ours)"),
      bind::ByKey<S>(SeedSetting("seed", 1, "the run's seed when none is given"))};
}

const SettingsTable<D> kSettings("planner.dbug0", Dbug0Rows<D>(true));
const SettingsTable<Dbug0SafeSettings> kSafeSettings("planner.dbug0_safe",
                                                     Dbug0Rows<Dbug0SafeSettings>(false));

// The planner of a block of D-Bug0's settings: dbug0 (the paper's) or dbug0-safe.
template <class S>
PlannerDescriptor Dbug0Planner(const SettingsTable<S>& table, PlannerVariant variant) {
  const std::string block = table.Path();
  return {
      .variants = {std::move(variant)},
      .settingsBlocks = {"planner", "planner.bug0", block},
      .optimises = true,
      .values = Bug0RecordedValues(),
      .seedSetting = block + ".seed",
      .make = [&table](const PlannerContext& context) -> std::unique_ptr<Brain> {
        const Bug0Config bug0 = Bug0ConfigFrom(context.settings);
        // Starts from the Bug0+ gains until its first optimisation (method §3, our
        // reading).
        return std::make_unique<Dbug0Brain>(table.Read(context.settings), bug0.gains, bug0.dMin,
                                            bug0.obstacleDistance, context.seed);
      },
      .work =
          [&table](const PlannerSettings& settings, double) {
            const Dbug0Settings d = table.Read(settings);
            // NP evaluations for the initial population, NP per generation; h steps each (method
            // §3), and one more rollout to test the predicted-contact trigger.
            return WorkEstimate{static_cast<double>(d.de.populationSize) *
                                        (static_cast<double>(d.de.generations) + 1.0) *
                                        static_cast<double>(d.horizonSteps) +
                                    (d.predictedContactTrigger ? d.horizonSteps : 0),
                                table.Path() + ": population " +
                                    std::to_string(d.de.populationSize) + " x (generations " +
                                    std::to_string(d.de.generations) + " + 1) x horizon " +
                                    std::to_string(d.horizonSteps),
                                "lower population, generations or horizon"};
          },
  };
}

[[maybe_unused]] const bool kRegistered = RegisterPlanner(Dbug0Planner(
    kSettings, {"dbug0",
                "D-Bug0: Bug0 whose s, g1 and g2 are re-optimised by Differential Evolution "
                "while an obstacle is within d_min (method §3)",
                1}));
[[maybe_unused]] const bool kSafeRegistered = RegisterPlanner(Dbug0Planner(
    kSafeSettings,
    {"dbug0-safe",
     "D-Bug0 with the extensions our measurements chose (docs/method.md, "
     "Extensions): eq. 14 swept between ticks with a 2 cm margin, DE also run on a predicted "
     "contact, and its g1 capping the goal law's speed"}));

}  // namespace

Dbug0Settings Dbug0SettingsFrom(const PlannerSettings& settings) {
  return kSettings.Read(settings);
}

Dbug0Settings Dbug0SafeSettingsFrom(const PlannerSettings& settings) {
  return kSafeSettings.Read(settings);
}

Dbug0SafeSettings::Dbug0SafeSettings() {
  // Chosen by tools/dbug0_selection.sh (docs/method.md, Extensions): the most successes on
  // scenarios/suites/selection.yaml of the combinations that keep the paper's claims on its
  // scene. The safety margin is left out: with the trigger it collides there.
  swept = true;
  predictedContactTrigger = true;
  capGoalGain = true;
}

Bug0Params ParamsFromDesign(const Dbug0Settings::Vector& p) {
  return {p[0] >= 0.0 ? +1 : -1, p[1], p[2]};  // method §3, eq. 18
}

namespace {

// method §3, eq. 13: J = distance from the goal to the position at t + h dt; eq. 17: phi = sum
// |h_j| over the equality constraints of eq. 14. A stopped rollout has no final position; its
// objective is never read (Deb's rules decide on its violation).
Evaluation EvaluationOf(const RolloutOutcome& outcome, engine::Vec2 goal) {
  return {outcome.stopped ? INFINITY : engine::Distance(outcome.final.Position(), goal),
          static_cast<double>(outcome.collisions)};
}

}  // namespace

Evaluation EvaluateDesign(const Dbug0Problem& problem, const Dbug0Settings::Vector& p,
                          std::vector<double>& scratch) {
  return EvaluationOf(
      Rollout(problem.pose, ParamsFromDesign(p), problem.model, problem.forecast, scratch),
      problem.model.goal);
}

DeResult<3> OptimiseBug0(const Dbug0Problem& problem, const Dbug0Settings& settings, Random& random,
                         Dbug0Evaluation evaluation, DeSelections* selections,
                         engine::SpareThread* spare) {
  using Vector = Dbug0Settings::Vector;
  if (evaluation == Dbug0Evaluation::Reference) {
    std::vector<double> scratch;
    return MinimiseDeBatch<3>(
        [&](std::span<const Vector> points, std::span<const double>, std::span<Evaluation> scores) {
          for (std::size_t i = 0; i < points.size(); ++i) {
            scores[i] = EvaluateDesign(problem, points[i], scratch);
          }
        },
        settings.lower, settings.upper, settings.de, random, selections);
  }
  RolloutBatch rollouts;
  // Every candidate lies in the box (DE's mutants are repaired into it), so g1 <= its upper end.
  rollouts.Prepare(problem.pose, problem.model, problem.forecast, settings.upper[1]);
  std::vector<Bug0Params> params;
  std::vector<RolloutOutcome> outcomes;
  return MinimiseDeBatch<3>(
      [&](std::span<const Vector> points, std::span<const double> bounds,
          std::span<Evaluation> scores) {
        params.clear();
        for (const Vector& p : points) params.push_back(ParamsFromDesign(p));
        outcomes.resize(points.size());
        // Violations are collision counts: past the target's, a trial has lost.
        rollouts.RunMany(params, bounds, outcomes, evaluation == Dbug0Evaluation::Vector ? 0 : 1,
                         spare);
        for (std::size_t i = 0; i < points.size(); ++i) {
          scores[i] = EvaluationOf(outcomes[i], problem.model.goal);
        }
      },
      settings.lower, settings.upper, settings.de, random, selections);
}

void BuildProblem(const BrainInput& input, const Dbug0Settings& settings, double dMin,
                  engine::DistanceMode obstacleDistance, Dbug0Problem& problem) {
  problem.pose = input.pose;
  RolloutModel& model = problem.model;
  model.goal = input.goal;
  model.velocity = input.velocity;
  model.drive = input.drive;
  model.limits = input.limits;
  model.dt = input.dt;
  model.dMin = dMin;
  model.robotRadius = input.robotRadius;
  model.margin = settings.safetyMargin;
  model.swept = settings.swept;
  model.capGoalGain = settings.capGoalGain;
  model.sensorRange = input.sensorRange;
  model.obstacleDistance = obstacleDistance;
  // What RolloutBatch::Prepare would leave out need not be forecast: a circle no candidate in
  // the box can reach (the other shapes are measured whole).
  const double reach =
      RolloutBatch::Reach(problem.pose, model, settings.horizonSteps, settings.upper[1]).back();
  const ForecastRegion region{
      problem.pose.Position(), [&](const engine::Shape& shape) {
        const auto* circle = std::get_if<engine::CircleShape>(&shape);
        return circle ? reach + RolloutBatch::MattersWithin(model, circle->radius) : INFINITY;
      }};
  Forecast(*input.obstacles, input.time, input.dt, settings.prediction, settings.horizonSteps,
           problem.forecast, &region);
}

Dbug0Brain::Dbug0Brain(const Dbug0Settings& settings, const Bug0Params& initial, double dMin,
                       engine::DistanceMode obstacleDistance, std::uint64_t seed)
    : m_settings(settings),
      m_params(initial),
      m_dMin(dMin),
      m_obstacleDistance(obstacleDistance),
      m_random(seed),
      m_evaluation(PreviousImplementation() ? Dbug0Evaluation::Reference : Dbug0Evaluation::Vector),
      m_spare(PlanningThreads() > 1 ? std::make_unique<engine::SpareThread>() : nullptr) {}

BrainDecision Dbug0Brain::Decide(const BrainInput& input) {
  BrainDecision decision;
  bool optimise = input.nearest.distance < m_dMin;  // method §3, "When"
  bool built = false;
  if (!optimise && m_settings.predictedContactTrigger && input.obstacles != nullptr) {
    // Ours: would the law as it drives now (the paper's goal gain, the parameters in use) touch
    // an obstacle within the horizon, by the test in force?
    BuildProblem(input, m_settings, m_dMin, m_obstacleDistance, m_problem);
    m_problem.model.capGoalGain = false;
    optimise = Rollout(m_problem.pose, m_params, m_problem.model, m_problem.forecast, m_scratch)
                   .collisions > 0;
    m_problem.model.capGoalGain = m_settings.capGoalGain;
    built = true;
  }
  if (optimise && input.obstacles != nullptr) {
    if (!built) BuildProblem(input, m_settings, m_dMin, m_obstacleDistance, m_problem);
    const DeResult<3> result =
        OptimiseBug0(m_problem, m_settings, m_random, m_evaluation, nullptr, m_spare.get());
    m_params = ParamsFromDesign(result.best);
    decision.optimised = true;
    if (m_tracing) {
      Dbug0Trace trace;
      trace.tick = input.tick;
      std::vector<double> scratch;
      auto rollout = [&](const Dbug0Settings::Vector& p) {
        std::vector<engine::Pose2> path;
        Rollout(m_problem.pose, ParamsFromDesign(p), m_problem.model, m_problem.forecast, scratch,
                &path);
        return path;
      };
      for (const auto& candidate : result.initial) trace.candidates.push_back(rollout(candidate));
      for (const auto& candidate : result.population)
        trace.candidates.push_back(rollout(candidate));
      trace.chosen = rollout(result.best);
      m_trace = std::move(trace);
    }
  }
  const bool capped = decision.optimised && m_settings.capGoalGain;
  const Bug0Command command = Bug0Law(input.pose, input.goal, input.nearest, m_params, m_dMin,
                                      capped ? m_params.g1 : INFINITY);
  decision.twist = command.twist;
  RecordBug0(decision, command.mode, m_params);
  return decision;
}

void Dbug0Brain::Draw(BrainCanvas& canvas, const engine::Pose2& robot) const {
  if (m_trace) {
    auto positions = [](const std::vector<engine::Pose2>& poses) {
      std::vector<engine::Vec2> points;
      for (const auto& pose : poses) points.push_back(pose.Position());
      return points;
    };
    for (const auto& candidate : m_trace->candidates) {
      canvas.Path(positions(candidate), {60, 130, 230, 110}, 1.0);
    }
    canvas.Path(positions(m_trace->chosen), {240, 130, 0, 255}, 3.5);
  }
  DrawDMin(canvas, robot, m_dMin);
}

}  // namespace game
