// What the Python module's files share.
#include "support.h"

#include <pybind11/stl.h>

#include "engine/input_error.h"
#include "game/core/request_error.h"
#include "game/planners/planner.h"
#include "game/world/simulation.h"

namespace dbugsim_python {

py::object FromJson(const nlohmann::ordered_json& json) {
  if (json.is_null()) return py::none();
  if (json.is_boolean()) return py::bool_(json.get<bool>());
  if (json.is_number_unsigned()) return py::int_(json.get<std::uint64_t>());
  if (json.is_number_integer()) return py::int_(json.get<std::int64_t>());
  if (json.is_number()) return py::float_(json.get<double>());
  if (json.is_string()) return py::str(json.get<std::string>());
  if (json.is_array()) {
    py::list list;
    for (const auto& item : json) list.append(FromJson(item));
    return list;
  }
  py::dict dict;
  for (const auto& [key, value] : json.items()) dict[py::str(key)] = FromJson(value);
  return dict;
}

std::vector<std::string> Assignments(const py::dict& settings) {
  std::vector<std::string> assignments;
  for (const auto& [key, value] : settings) {
    std::string text;
    if (py::isinstance<py::bool_>(value)) {
      text = value.cast<bool>() ? "true" : "false";
    } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      for (const auto& item : value) {
        if (!text.empty()) text += ',';
        text += py::str(item).cast<std::string>();
      }
    } else {
      text = py::str(value).cast<std::string>();
    }
    assignments.push_back(py::str(key).cast<std::string>() + "=" + text);
  }
  return assignments;
}

game::Scenario WithSettings(game::Scenario scenario, const py::dict& settings) {
  game::ApplyAssignments(Assignments(settings), scenario.planner);
  game::CheckSettings(scenario);
  return scenario;
}

std::uint64_t SeedOr(const game::Scenario& scenario, const std::string& planner,
                     std::optional<std::uint64_t> seed) {
  return seed.value_or(game::DefaultSeed(planner, scenario.planner));
}

}  // namespace dbugsim_python
