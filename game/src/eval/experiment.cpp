// Repeated seeded runs in parallel.
#include "game/eval/experiment.h"

#include <algorithm>
#include <cmath>

#include "game/eval/batch.h"

namespace game {

std::vector<ExperimentRun> RunExperiment(const Scenario& scenario, const ExperimentPlan& plan,
                                         const ExperimentProgress& progress) {
  return RunExperiment(std::vector<const Scenario*>{&scenario}, plan, progress);
}

std::vector<ExperimentRun> RunExperiment(const std::vector<const Scenario*>& scenes,
                                         const ExperimentPlan& plan,
                                         const ExperimentProgress& progress) {
  // A batch of episodes in the experiment's order: planner, then scene, then run index.
  std::vector<Episode> episodes;
  for (std::size_t planner = 0; planner < plan.planners.size(); ++planner) {
    for (std::size_t scene = 0; scene < scenes.size(); ++scene) {
      for (int i = 0; i < plan.runs; ++i) {
        episodes.push_back(
            {episodes.size(), scene, planner, plan.seedBase + static_cast<std::uint64_t>(i)});
      }
    }
  }
  std::vector<ExperimentRun> runs(episodes.size());
  BatchOptions options;
  options.jobs = plan.jobs;
  std::size_t done = 0;
  RunBatch(
      scenes, plan.planners, episodes, options, [&](const Episode& e, MeasuredEpisode&& measured) {
        const auto index = static_cast<int>(e.seed - plan.seedBase);
        runs[e.index] = {plan.planners[e.planner], e.scene, index, e.seed, std::move(measured.run)};
        if (progress) progress(++done, runs.size());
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
