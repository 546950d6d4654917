// Repeated seeded runs in parallel.
#include "game/eval/experiment.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "engine/workers.h"

namespace game {

std::vector<ExperimentRun> RunExperiment(const Scenario& scenario, const ExperimentPlan& plan,
                                         const ExperimentProgress& progress) {
  return RunExperiment(std::vector<const Scenario*>{&scenario}, plan, progress);
}

std::vector<ExperimentRun> RunExperiment(const std::vector<const Scenario*>& scenes,
                                         const ExperimentPlan& plan,
                                         const ExperimentProgress& progress) {
  std::vector<ExperimentRun> runs;
  for (const auto& planner : plan.planners) {
    for (std::size_t scene = 0; scene < scenes.size(); ++scene) {
      for (int i = 0; i < plan.runs; ++i) {
        runs.push_back({planner, scene, i, plan.seedBase + static_cast<std::uint64_t>(i), {}});
      }
    }
  }

  std::size_t done = 0;
  std::mutex progressMutex;
  // Runs only read the shared scenario: each Simulation compiles its own copy of the
  // expressions (whose parsers keep evaluation state) from their text.
  engine::ForEachIndex(runs.size(), plan.jobs, [&](std::size_t job) {
    runs[job].result = RunScenario(*scenes[runs[job].scene], runs[job].planner, runs[job].seed);
    if (progress) {
      const std::lock_guard lock(progressMutex);
      progress(++done, runs.size());
    }
  });
  return runs;
}

Statistics Summarise(const std::vector<double>& values) {
  Statistics stats;
  stats.count = values.size();
  if (values.empty()) return stats;
  double sum = 0.0;
  for (const double value : values) sum += value;
  stats.max = *std::max_element(values.begin(), values.end());
  stats.min = *std::min_element(values.begin(), values.end());
  // Identical values have no spread; the rounding of sum / n must not invent one.
  if (stats.max == stats.min) {
    stats.mean = stats.max;
    return stats;
  }
  stats.mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (const double value : values) squares += (value - stats.mean) * (value - stats.mean);
  stats.std = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
  return stats;
}

}  // namespace game
