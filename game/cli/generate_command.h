// `dbugsim generate`: a batch of seeded scenes of one family, each a standalone scenario file.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cli {

/// What `dbugsim generate` was asked to do.
struct GenerateOptions {
  std::string family;
  int count = 0;
  std::optional<std::string> seed;  ///< 1 if not given
  std::string out;
  std::vector<std::string> sets;  ///< KEY=VALUE
  bool unlimitedWork = false;     ///< --no-work-budget
};

/// Adds the `generate` command and its options to app.
CLI::App* AddGenerateCommand(CLI::App& app, GenerateOptions& options);

/// Writes the scenes; returns the exit status. Throws UsageError / OutputError.
int Generate(const GenerateOptions& options);

}  // namespace cli
