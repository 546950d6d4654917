// Brains and the table of planners by name.
#include "game/brain.h"

#include <stdexcept>

#include "game/dbug0.h"
#include "game/scenario.h"

namespace game {

BrainDecision Bug0Brain::Decide(const BrainInput& input) {
  const Bug0Command command = Bug0Law(input.pose, input.goal, input.nearest, m_params, m_dMin);
  return {command.twist, command.mode, m_params, false};
}

namespace {

struct PlannerEntry {
  const char* name;
  bool optimises;
  std::unique_ptr<Brain> (*make)(const Scenario&, std::uint64_t seed);
};

std::unique_ptr<Brain> MakeBug0(const Scenario& scenario, int side) {
  const Bug0Params params{side, scenario.planner.bug0G1, scenario.planner.bug0G2};
  return std::make_unique<Bug0Brain>(params, scenario.planner.dMin);
}

// Bug0 is deterministic: it takes the seed for a uniform interface and ignores it.
constexpr PlannerEntry kPlanners[] = {
    {"bug0+", false, [](const Scenario& s, std::uint64_t) { return MakeBug0(s, +1); }},
    {"bug0-", false, [](const Scenario& s, std::uint64_t) { return MakeBug0(s, -1); }},
    {"dbug0", true,
     [](const Scenario& s, std::uint64_t seed) -> std::unique_ptr<Brain> {
       // Starts from the Bug0+ defaults until its first optimisation (spec 3).
       const Bug0Params initial{+1, s.planner.bug0G1, s.planner.bug0G2};
       return std::make_unique<Dbug0Brain>(s.planner.dbug0, initial, s.planner.dMin,
                                           s.planner.obstacleDistance, seed);
     }},
};

}  // namespace

std::vector<std::string> PlannerNames() {
  std::vector<std::string> names;
  for (const auto& entry : kPlanners) names.emplace_back(entry.name);
  return names;
}

bool PlannerOptimises(const std::string& planner) {
  for (const auto& entry : kPlanners) {
    if (planner == entry.name) return entry.optimises;
  }
  return false;
}

std::unique_ptr<Brain> MakeBrain(const std::string& planner, const Scenario& scenario,
                                 std::uint64_t seed) {
  for (const auto& entry : kPlanners) {
    if (planner == entry.name) return entry.make(scenario, seed);
  }
  std::string known;
  for (const auto& name : PlannerNames()) known += (known.empty() ? "" : ", ") + name;
  throw std::invalid_argument("unknown planner '" + planner + "' (expected one of: " + known + ")");
}

}  // namespace game
