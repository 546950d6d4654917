// What the command line changes of a scenario: planner settings (an option per setting that
// has a flag in its table, and --set planner.KEY=VALUE for any), the work budget, seeds.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "game/core/settings.h"
#include "game/scenario/scenario.h"

namespace cli {

/// The planner settings given on a command line.
struct SettingOverrides {
  struct Flagged {
    std::string key;     ///< full key, "planner.dbug0.population"
    std::string option;  ///< "--population"
    std::optional<std::string> text;
  };
  std::deque<Flagged> flagged;    ///< one per setting with a flag (a deque: CLI11 keeps pointers)
  std::vector<std::string> sets;  ///< --set planner.KEY=VALUE, in order
  bool unlimitedWork = false;     ///< --no-work-budget
};

/// Adds an option for every setting whose table gives it a flag, --set and --no-work-budget.
void AddSettingOptions(CLI::App* command, SettingOverrides& overrides);

/// Applies the overrides, each checked as the scenario loader checks it. Throws UsageError
/// (`--population: population must be between 4 and 10000, got 3`).
void ApplyOverrides(const SettingOverrides& overrides, game::PlannerSettings& settings);

/// Loads a scenario, applies the command line's overrides and prints the scenario's warnings.
game::Scenario LoadWithOverrides(const std::string& path, const SettingOverrides& overrides);

/// Scenario text as LoadWithOverrides loads a file (path names it in messages).
game::Scenario ParseWithOverrides(const std::string& text, const std::string& path,
                                  const SettingOverrides& overrides);

/// The overrides as `planner.KEY=VALUE` in the order they apply (a flag's as its key), so that
/// they can be stored and given again as --set.
std::vector<std::string> Assignments(const SettingOverrides& overrides);

/// Refuses a run whose settings could take longer than the work budget, unless --no-work-budget.
void CheckWork(const game::Scenario& scenario, const std::string& planner,
               const SettingOverrides& overrides);

/// A seed as the user typed it: a whole number from 0 to 2^64 - 1, nothing else. Throws
/// UsageError naming option.
std::uint64_t ParseSeed(const char* option, const std::string& text);

/// How many worker threads to run for --jobs: the number of cores by default; more than that is
/// cut to it with a note on stderr (each worker holds a world of its own: more only cost memory).
/// Throws UsageError for fewer than 1.
int WorkerCount(std::optional<int> jobs);

/// Checks an option's PLANNER or PLANNER:MODEL (game::ParsePlannerEntry), with its problem as the
/// message.
CLI::Validator PlannerEntryCheck();

/// One line per planner: its name and description (for --help).
std::string PlannerHelp();

/// Every setting as `planner.KEY (type, default): help`, one per line (for --help).
std::string SettingsHelp();

}  // namespace cli
