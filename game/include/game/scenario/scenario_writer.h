// Scenarios back to YAML: the schema LoadScenario reads, every field written out, so a saved
// scenario loads to the same values (comments are not kept).
#pragma once

#include <string>

#include "game/scenario/scenario.h"

namespace game {

/// The scenario as YAML text; ParseScenario of it gives back every field exactly.
std::string ScenarioToYaml(const Scenario& scenario);

/// Writes the scenario to path atomically. Throws engine::OutputError.
void SaveScenario(const Scenario& scenario, const std::string& path);

}  // namespace game
