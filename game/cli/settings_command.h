// `dbugsim settings`: every settings table (planners' blocks, generator families' and agent
// behaviours' parameters) as Markdown, the page docs/settings.md is (a test compares them).
#pragma once

#include <CLI/CLI.hpp>

namespace cli {

/// Adds the `settings` command to app.
CLI::App* AddSettingsCommand(CLI::App& app);

/// Prints the tables; returns the exit status.
int Settings();

}  // namespace cli
