// Command-line overrides of planner settings, generated from the settings tables.
#include "overrides.h"

#include <algorithm>
#include <charconv>
#include <iostream>
#include <thread>

#include "engine/input_error.h"
#include "game/planners/planner.h"
#include "game/world/simulation.h"
#include "game/world/work_budget.h"
#include "usage_error.h"

namespace cli {

void AddSettingOptions(CLI::App* command, SettingOverrides& overrides) {
  const char* group = "Planner settings (override the scenario's planner section)";
  for (const game::SettingsBlock* block : game::SettingsBlocks()) {
    for (const game::SettingSpec& spec : block->settings) {
      if (spec.flag.empty()) continue;
      auto& flagged = overrides.flagged.emplace_back();
      flagged.key = block->path + "." + spec.key;
      flagged.option = "--" + spec.flag;
      command->add_option(flagged.option, flagged.text, spec.help + " (" + flagged.key + ")")
          ->type_name(game::SettingTypeName(spec))
          ->group(group);
    }
  }
  command
      ->add_option("--set", overrides.sets,
                   "Set any planner setting, e.g. --set planner.dbug0.population=30 (see the "
                   "list below); may be given many times")
      ->type_name("planner.KEY=VALUE")
      ->group(group);
  command->add_flag("--no-work-budget", overrides.unlimitedWork,
                    "Run even when the settings could take more than the work budget "
                    "(docs/testing.md, Limits)");
}

void ApplyOverrides(const SettingOverrides& overrides, game::PlannerSettings& settings) {
  for (const auto& flagged : overrides.flagged) {
    if (!flagged.text) continue;
    if (auto problem = game::AssignSetting(flagged.key, *flagged.text, settings)) {
      throw UsageError(flagged.option, *problem);
    }
  }
  try {
    game::ApplyAssignments(overrides.sets, settings);
  } catch (const game::RequestError& error) {
    throw AsUsageError(error);
  }
}

namespace {

game::Scenario WithOverrides(game::Scenario scenario, const SettingOverrides& overrides) {
  ApplyOverrides(overrides, scenario.planner);
  game::CheckSettings(scenario);
  for (const auto& warning : scenario.warnings) std::cerr << warning << "\n";
  return scenario;
}

}  // namespace

game::Scenario LoadWithOverrides(const std::string& path, const SettingOverrides& overrides) {
  game::LoadOptions load;
  load.unlimitedWork = overrides.unlimitedWork;
  return WithOverrides(game::LoadScenario(path, load), overrides);
}

game::Scenario ParseWithOverrides(const std::string& text, const std::string& path,
                                  const SettingOverrides& overrides) {
  game::LoadOptions load;
  load.unlimitedWork = overrides.unlimitedWork;
  return WithOverrides(game::ParseScenario(text, path, load), overrides);
}

std::vector<std::string> Assignments(const SettingOverrides& overrides) {
  std::vector<std::string> assignments;
  for (const auto& flagged : overrides.flagged) {
    if (flagged.text) assignments.push_back(flagged.key + "=" + *flagged.text);
  }
  assignments.insert(assignments.end(), overrides.sets.begin(), overrides.sets.end());
  return assignments;
}

void CheckWork(const game::Scenario& scenario, const std::string& planner,
               const SettingOverrides& overrides) {
  if (overrides.unlimitedWork) return;
  if (const auto problem = game::RunWorkProblem(scenario, planner)) {
    throw engine::InputError(scenario.path, 0, 0, *problem);
  }
}

std::uint64_t ParseSeed(const char* option, const std::string& text) {
  std::uint64_t seed = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    throw UsageError(option,
                     "expected a whole number from 0 to 18446744073709551615, got '" + text + "'");
  }
  return seed;
}

CLI::Validator PlannerEntryCheck() {
  return CLI::Validator(
      [](const std::string& text) {
        const auto entry = game::ParsePlannerEntry(text);
        const auto* problem = std::get_if<std::string>(&entry);
        return problem ? *problem : std::string();
      },
      "PLANNER[:MODEL]");
}

std::string PlannerHelp() {
  std::string help;
  for (const std::string& name : game::PlannerNames()) {
    help += "  " + name + ": " + game::VariantOf(name).description + "\n";
  }
  return help;
}

std::string SettingsHelp() {
  std::string help;
  for (const game::SettingsBlock* block : game::SettingsBlocks()) {
    for (const game::SettingSpec& spec : block->settings) {
      help += "  " + block->path + "." + spec.key + " (" + game::SettingTypeName(spec) +
              ", default " + game::FormatSetting(spec, spec.defaultValue) + "): " + spec.help +
              "\n";
    }
  }
  return help;
}

int WorkerCount(std::optional<int> jobs) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int count = jobs.value_or(cores);
  if (count < 1) throw UsageError("--jobs", "must be at least 1");
  if (count > cores) {
    std::cerr << "dbugsim: --jobs " << count << " is more than the " << cores
              << " cores here; using " << cores << "\n";
    return cores;
  }
  return count;
}

}  // namespace cli
