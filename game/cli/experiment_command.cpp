// `dbugsim experiment`.
#include "experiment_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "engine/file_output.h"
#include "engine/input_error.h"
#include "engine/printable.h"
#include "game/eval/experiment.h"
#include "game/eval/suite.h"
#include "game/planners/planner.h"
#include "progress.h"
#include "report.h"
#include "usage_error.h"

namespace cli {

namespace {

// The scenario files named: a folder stands for its *.yaml files in name order. A folder
// without any is an error (a wrong path, most likely), as is the same file twice.
std::vector<std::string> ScenarioFiles(const std::vector<std::string>& named) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const std::string& name : named) {
    std::error_code error;
    if (!fs::is_directory(name, error)) {
      files.push_back(name);
      continue;
    }
    const std::vector<std::string> found = game::SceneFilesIn(name);
    files.insert(files.end(), found.begin(), found.end());
  }
  std::vector<std::string> sorted = files;
  std::sort(sorted.begin(), sorted.end());
  if (const auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end()) {
    throw UsageError("SCENARIO", *twice + " is named twice");
  }
  return files;
}

}  // namespace

CLI::App* AddExperimentCommand(CLI::App& app, ExperimentOptions& options) {
  CLI::App* command = app.add_subcommand(
      "experiment",
      "Run every planner many times with seeds seed-base + run index and print tables in the "
      "layout of the paper's Tables II-IV.");
  command
      ->add_option("SCENARIO", options.scenarios,
                   "Scenario files (YAML), or folders whose *.yaml files are each one (in name "
                   "order), e.g. the output of `dbugsim generate`")
      ->required();
  command->add_option("--runs", options.runs, "Runs per planner")->capture_default_str();
  command
      ->add_option("--planners", options.planners,
                   "Comma-separated planners from " + engine::Joined(game::PlannerNames()) +
                       " (default: the paper's, " + engine::Joined(game::PaperPlanners()) + ")")
      ->delimiter(',')
      ->check(CLI::IsMember(game::PlannerNames()));
  command->add_option("--seed-base", options.seedBase, "Seed of run 1")->capture_default_str();
  command->add_option(
      "--jobs", options.jobs,
      "Parallel workers (default and most: the number of cores); results do not depend on it");
  command->add_option("--out", options.out,
                      "Folder for runs.csv (a row per planner and run, exec_time_s last) and "
                      "summary.json");
  AddSettingOptions(command, options.settings);
  command->footer("Planners:\n" + PlannerHelp() + "\nSettings (--set planner.KEY=VALUE):\n" +
                  SettingsHelp());
  return command;
}

int Experiment(const ExperimentOptions& options) {
  if (options.runs < 1 || options.runs > 100000) {
    throw UsageError("--runs", "must be between 1 and 100000");
  }
  const std::uint64_t seedBase = ParseSeed("--seed-base", options.seedBase);
  if (seedBase > UINT64_MAX - static_cast<std::uint64_t>(options.runs)) {
    throw UsageError("--seed-base", "seed-base + runs must stay below 2^64");
  }
  const int jobs = WorkerCount(options.jobs);
  const std::vector<std::string> files = ScenarioFiles(options.scenarios);
  std::vector<game::Scenario> scenes;
  for (const std::string& file : files) scenes.push_back(LoadWithOverrides(file, options.settings));
  std::vector<const game::Scenario*> scenePointers;
  for (const game::Scenario& scene : scenes) scenePointers.push_back(&scene);
  game::ExperimentPlan plan;
  plan.planners = options.planners.empty() ? game::PaperPlanners() : options.planners;
  plan.runs = options.runs;
  plan.seedBase = seedBase;
  plan.jobs = jobs;
  for (const auto& planner : plan.planners) {
    for (const game::Scenario& scene : scenes) CheckWork(scene, planner, options.settings);
  }
  namespace fs = std::filesystem;
  if (options.out) {
    engine::CreateFolder(*options.out);
  }

  Progress progress("experiment",
                    plan.planners.size() * scenes.size() * static_cast<std::size_t>(plan.runs));
  const auto runs = game::RunExperiment(
      scenePointers, plan, [&](std::size_t done, std::size_t) { progress.Update(done); });
  progress.Done();

  std::cout << ExperimentTables(plan.planners, runs, scenes.size());
  if (options.out) {
    // Both files or neither: a failed write leaves the earlier pair as it was.
    const fs::path out(*options.out);
    engine::OutputBatch batch;
    batch.Add(out / "runs.csv", RunsCsv(runs, files));
    batch.Add(out / "summary.json",
              SummaryJson(scenes.size() == 1 ? std::vector{scenes.front().name} : files, plan, runs)
                      .dump(2) +
                  "\n");
    batch.Commit();
  }
  return 0;
}

}  // namespace cli
