// How the CLI prints a run: a human summary or one JSON object.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "game/simulation.h"

namespace cli {

/// The JSON object of one run, keys as documented in `dbugsim run --help`.
nlohmann::ordered_json RunJson(const std::string& planner, std::uint64_t seed,
                               const game::RunResult& result);

/// A few aligned lines for a person.
std::string RunSummary(const std::string& scenarioName, const std::string& planner,
                       std::uint64_t seed, const game::RunResult& result);

}  // namespace cli
