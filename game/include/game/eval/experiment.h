// Repeated seeded runs of several planners on one scenario (method §5), or on many, in parallel.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace game {

/// What to run: every planner `runs` times with seeds seedBase + run index.
struct ExperimentPlan {
  std::vector<std::string> planners;
  int runs = 30;
  std::uint64_t seedBase = 1;
  int jobs = 1;  ///< worker threads; results do not depend on it
};

/// One run of an experiment.
struct ExperimentRun {
  std::string planner;
  std::size_t scene = 0;  ///< which of the experiment's scenarios, from 0
  int index = 0;          ///< 0-based run index within its planner
  std::uint64_t seed = 0;
  RunResult result;
};

/// Called from worker threads, one at a time, after each run.
using ExperimentProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Runs the plan on `jobs` threads. Results come in plan order (planner, then run index),
/// identical for any number of jobs apart from execution times.
std::vector<ExperimentRun> RunExperiment(const Scenario& scenario, const ExperimentPlan& plan,
                                         const ExperimentProgress& progress = {});

/// Runs the plan on every scene (each planner `runs` times on each, seeds seedBase + run
/// index). Results come in order of planner, then scene, then run index.
std::vector<ExperimentRun> RunExperiment(const std::vector<const Scenario*>& scenes,
                                         const ExperimentPlan& plan,
                                         const ExperimentProgress& progress = {});

/// Mean, sample standard deviation (n - 1), maximum and minimum of some values.
struct Statistics {
  std::size_t count = 0;
  double mean = 0.0;
  double std = 0.0;
  double max = 0.0;
  double min = 0.0;
};

/// Statistics of the values given; count 0 (and zeros) for none.
Statistics Summarise(const std::vector<double>& values);

}  // namespace game
