// `dbugsim run`: one scenario, one planner, one seed, headless.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "overrides.h"

namespace cli {

/// What `dbugsim run` was asked to do.
struct RunOptions {
  std::string scenario;
  std::string planner;
  std::optional<std::string> seed;
  bool json = false;
  std::optional<std::string> record;
  std::optional<std::string> recordMcap;
  SettingOverrides settings;
};

/// Adds the `run` command and its options to app.
CLI::App* AddRunCommand(CLI::App& app, RunOptions& options);

/// Runs it; returns the exit status. Throws engine::InputError / OutputError / UsageError.
int Run(const RunOptions& options);

}  // namespace cli
