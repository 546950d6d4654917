// `dbugsim experiment`: every planner many times on one scenario, or on each of many, in
// parallel (method §5).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "overrides.h"

namespace cli {

/// What `dbugsim experiment` was asked to do.
struct ExperimentOptions {
  std::vector<std::string> scenarios;  ///< files, and folders standing for their *.yaml
  int runs = 30;
  std::vector<std::string> planners;  ///< empty: the paper's planners
  std::string seedBase = "1";
  std::optional<int> jobs;
  std::optional<std::string> out;
  SettingOverrides settings;
};

/// Adds the `experiment` command and its options to app.
CLI::App* AddExperimentCommand(CLI::App& app, ExperimentOptions& options);

/// Runs it; returns the exit status. Throws engine::InputError / OutputError / UsageError.
int Experiment(const ExperimentOptions& options);

}  // namespace cli
