// How the CLI prints runs and experiments: summaries, JSON, Markdown tables and CSV.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "game/eval/experiment.h"
#include "game/world/simulation.h"

namespace cli {

/// The JSON object of one run: the columns of runs.csv (RunJsonKeys) as JSON values, null
/// where not defined; optimising planners add `optimisations`.
nlohmann::ordered_json RunJson(const std::string& planner, std::uint64_t seed,
                               const game::RunResult& result);

/// The keys of RunJson that every planner's run has, as a list for help texts.
std::string RunJsonKeys();

/// A few aligned lines for a person.
std::string RunSummary(const std::string& scenarioName, const std::string& planner,
                       std::uint64_t seed, const game::RunResult& result);

/// One Markdown table per planner in the layout of the paper's Tables II-IV (a row per run,
/// then Mean, Std., Max., Min.), then a comparison table; over several scenes only the
/// comparison (a row per run would be thousands).
std::string ExperimentTables(const std::vector<std::string>& planners,
                             const std::vector<game::ExperimentRun>& runs, std::size_t scenes = 1);

/// runs.csv: a header row, then a row per planner and run. exec_time_s is the last column so
/// the rest can be compared between machines and job counts. Over several scenes (files as
/// given, indexed by ExperimentRun::scene) a first column `scenario` names each run's.
std::string RunsCsv(const std::vector<game::ExperimentRun>& runs,
                    const std::vector<std::string>& scenes = {});

/// summary.json: the plan and per planner the statistics of every column; `scenario` is the
/// scene's name, or over several scenes `scenarios` lists their files.
nlohmann::ordered_json SummaryJson(const std::vector<std::string>& scenarios,
                                   const game::ExperimentPlan& plan,
                                   const std::vector<game::ExperimentRun>& runs);

}  // namespace cli
