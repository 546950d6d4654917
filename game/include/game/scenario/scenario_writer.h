// Scenarios back to YAML: the schema LoadScenario reads, every field written out, so a saved
// scenario loads to the same values (comments are not kept).
#pragma once

#include <string>

#include "game/scenario/scenario.h"

namespace game {

/// What ScenarioToYaml writes of the planner section.
enum class PlannerSection {
  Every,    ///< every setting: the file keeps its settings whatever later defaults become
  Changed,  ///< only settings that differ from their defaults (a generated scene's)
};

/// The scenario as YAML text; ParseScenario of it gives back every field exactly (with
/// PlannerSection::Changed, every setting left out at its default).
std::string ScenarioToYaml(const Scenario& scenario,
                           PlannerSection planner = PlannerSection::Every);

/// Writes the scenario to path atomically. Throws engine::OutputError.
void SaveScenario(const Scenario& scenario, const std::string& path);

}  // namespace game
