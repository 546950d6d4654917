// dbugsim: the headless command line. User errors end here as one line and exit status 2.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <string>

#include "engine/input_error.h"
#include "game/brain.h"
#include "game/scenario.h"
#include "game/simulation.h"
#include "report.h"

namespace {

constexpr int kUserError = 2;

std::string JoinNames() {
  std::string names;
  for (const auto& name : game::PlannerNames()) names += (names.empty() ? "" : "|") + name;
  return names;
}

struct RunOptions {
  std::string scenario;
  std::string planner;
  std::uint64_t seed = 1;
  bool json = false;
};

int Run(const RunOptions& options) {
  const game::Scenario scenario = game::LoadScenario(options.scenario);
  const game::RunResult result = game::RunScenario(scenario, options.planner, options.seed);
  if (options.json) {
    std::cout << cli::RunJson(options.planner, options.seed, result).dump() << "\n";
  } else {
    std::cout << cli::RunSummary(scenario.name, options.planner, options.seed, result);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dbugsim " DBUGSIM_VERSION
               ": a 2D simulator of differential drive robots among moving obstacles, "
               "reference implementation of the D-Bug0 planner."};
  app.require_subcommand(1);

  RunOptions run;
  CLI::App* runCommand =
      app.add_subcommand("run", "Run a scenario headless with one planner and print its metrics.");
  runCommand
      ->add_option("SCENARIO", run.scenario, "Scenario file (YAML), e.g. scenarios/paper.yaml")
      ->required();
  runCommand->add_option("--planner", run.planner, "Planner: " + JoinNames())
      ->required()
      ->check(CLI::IsMember(game::PlannerNames()));
  runCommand
      ->add_option("--seed", run.seed,
                   "Seed of the planner's random engine (stochastic planners only)")
      ->capture_default_str();
  runCommand->add_flag("--json", run.json,
                       "Print one JSON object with keys planner, seed, reached, path_length_m, "
                       "collision_ticks, collision_events, arrival_time_s, speed_mps, "
                       "min_clearance_m, exec_time_s, ticks (null where not defined)");
  runCommand->footer(
      "Metrics: collision_ticks counts states in contact with any obstacle, collision_events "
      "counts contacts that began; min_clearance_m is the least surface-to-surface gap "
      "(negative while overlapping).\nExit status: 0 on success, 2 for bad input.");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int status = app.exit(error);
    return status == 0 ? 0 : kUserError;
  }

  try {
    if (*runCommand) return Run(run);
  } catch (const engine::InputError& error) {
    std::cerr << error.what() << "\n";
    return kUserError;
  }
  return kUserError;
}
