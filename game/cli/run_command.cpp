// `dbugsim run`.
#include "run_command.h"

#include <iostream>
#include <thread>

#include "engine/recording.h"
#include "game/core/planning_threads.h"
#include "game/io/mcap_export.h"
#include "game/io/recorder.h"
#include "game/planners/planner.h"
#include "game/world/simulation.h"
#include "outputs.h"
#include "progress.h"
#include "report.h"

namespace cli {

CLI::App* AddRunCommand(CLI::App& app, RunOptions& options) {
  CLI::App* command =
      app.add_subcommand("run", "Run a scenario headless with one planner and print its metrics.");
  command
      ->add_option("SCENARIO", options.scenario, "Scenario file (YAML), e.g. scenarios/paper.yaml")
      ->required();
  std::string names;
  for (const auto& name : game::PlannerNames()) names += (names.empty() ? "" : "|") + name;
  command
      ->add_option("--planner", options.planner,
                   "Planner: " + names +
                       " (see below); NAME:MODEL drives the scenario's robot made a robot of "
                       "MODEL (" +
                       game::RobotModelList(game::RobotModels()) + "), e.g. orca:holonomic")
      ->required()
      ->check(PlannerEntryCheck());
  command->add_option("--seed", options.seed,
                      "Seed of the run's random engines (the planner's, and the lidar's noise), "
                      "0 to 2^64 - 1 (default: the planner's seed setting, e.g. "
                      "planner.dbug0.seed, or 1)");
  command->add_flag("--json", options.json,
                    "Print one JSON object with keys " + RunJsonKeys() +
                        "; optimising planners add optimisations (ticks on which they "
                        "optimised); null where not defined. A scene with several robots "
                        "prints an object per robot, a line each, with a first key robot (1, "
                        "2, ...)");
  command->add_option("--record", options.record,
                      "Record every tick to FILE (written to FILE.partial, moved into place "
                      "when the run is complete)");
  command->add_option("--record-mcap", options.recordMcap,
                      "Write the run as an MCAP file for Foxglove (as `replay --mcap` does)");
  AddSettingOptions(command, options.settings);
  command->footer(
      "Planners:\n" + PlannerHelp() + "\nSettings (--set planner.KEY=VALUE):\n" + SettingsHelp() +
      "\nMetrics: collision_ticks counts states in contact with any obstacle, collision_events "
      "counts contacts that began; min_clearance_m is the least surface-to-surface gap "
      "(negative while overlapping).\nD-Bug0 shares each DE generation's rollouts with a "
      "second thread where the machine has two cores (the same results).\nExit status: 0 on "
      "success, 2 for bad input.\n");
  return command;
}

int Run(const RunOptions& options) {
  CheckDistinctFiles({{"SCENARIO", options.scenario, false},
                      {"--record", options.record},
                      {"--record-mcap", options.recordMcap}});
  const std::optional<std::uint64_t> chosenSeed =
      options.seed ? std::optional(ParseSeed("--seed", *options.seed)) : std::nullopt;
  const game::PlannerEntry entry =
      std::get<game::PlannerEntry>(game::ParsePlannerEntry(options.planner));
  const std::string& name = entry.planner;
  game::Scenario scenario = LoadWithOverrides(options.scenario, options.settings);
  if (entry.model) scenario = game::WithRobotModel(std::move(scenario), *entry.model);
  game::CheckPlannerDrives(scenario, name);  // before any file is begun
  CheckWork(scenario, name, options.settings);
  const std::uint64_t seed = chosenSeed.value_or(game::DefaultSeed(name, scenario.planner));
  const game::PlannerDescriptor& planner = game::PlannerOf(name);
  std::optional<engine::RecordingWriter> recorder;
  if (options.record) {
    recorder.emplace(*options.record, game::MakeRecordingHeader(scenario, name, seed));
  }
  // The MCAP export reads the rows a recording holds: kept in memory for it.
  engine::Recording rows;
  if (options.recordMcap) {
    rows.header = game::MakeRecordingHeader(scenario, name, seed);
  }
  // One run alone: its planner may take a second core (game/core/planning_threads.h).
  game::SetPlanningThreads(static_cast<int>(std::thread::hardware_concurrency()));
  Progress progress("run", scenario.TickLimit());
  const game::RunResult result = game::RunScenario(
      scenario, name, seed, [&](game::Simulation& simulation, engine::Entity robot) {
        if (recorder || options.recordMcap) {
          const auto row = game::StateRow(planner, simulation, robot);
          if (recorder) recorder->Append(row);
          if (options.recordMcap) rows.values.insert(rows.values.end(), row.begin(), row.end());
        }
        progress.Update(simulation.TickCount());
      });
  progress.Done();
  if (result.metrics.noPath) {
    std::cerr << options.scenario
              << ": no path from the robot's start to its goal: " << result.noPath << "\n";
  }
  if (recorder) recorder->Finish(game::SummaryOf(result));
  if (options.recordMcap) game::WriteMcap(*options.recordMcap, rows, scenario, options.scenario);
  if (scenario.otherRobots.empty()) {
    if (options.json) {
      std::cout << RunJson(name, seed, result).dump() << "\n";
    } else {
      std::cout << RunSummary(scenario.name, name, seed, result);
    }
    return 0;
  }
  // Several robots: each one's result, the first robot's first.
  for (std::size_t k = 0; k <= result.others.size(); ++k) {
    const std::string& planner = game::PlannerOfRobot(scenario, k, name);
    const std::uint64_t robotSeed = game::SeedOfRobot(seed, k);
    game::RunResult own;
    own.metrics = k == 0 ? result.metrics : result.others[k - 1];
    own.execTime = result.execTime;
    if (options.json) {
      nlohmann::ordered_json json = {{"robot", k + 1}};
      json.update(RunJson(planner, robotSeed, own));
      std::cout << json.dump() << "\n";
    } else {
      std::cout << (k ? "\n" : "") << "robot " << k + 1 << "\n"
                << RunSummary(scenario.name, planner, robotSeed, own);
    }
  }
  return 0;
}

}  // namespace cli
