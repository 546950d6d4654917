// What the Python module's files share: JSON as Python values, settings dicts as --set
// assignments, and a scenario with them applied.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "game/scenario/scenario.h"

namespace dbugsim_python {

namespace py = pybind11;

/// JSON values (the CLI's --json objects) as Python values.
py::object FromJson(const nlohmann::ordered_json& json);

/// A settings dict ({"planner.dbug0.population": 30}) as the CLI's --set assignments.
std::vector<std::string> Assignments(const py::dict& settings);

/// The scenario with the settings applied, checked as the CLI checks --set.
game::Scenario WithSettings(game::Scenario scenario, const py::dict& settings);

/// The seed given, or the planner's default seed in the scenario's settings.
std::uint64_t SeedOr(const game::Scenario& scenario, const std::string& planner,
                     std::optional<std::uint64_t> seed);

/// Adds dbugsim.Env to the module.
void AddEnv(py::module_& m);

/// Adds _NavBatch, dbugsim.gym's core, to the module.
void AddNavBatch(py::module_& m);

}  // namespace dbugsim_python
