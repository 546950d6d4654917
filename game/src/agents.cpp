// The registry of agent behaviours and what they share.
#include "game/agents.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace game {

namespace {

std::vector<std::unique_ptr<AgentBehaviourDescriptor>>& Registry() {
  static std::vector<std::unique_ptr<AgentBehaviourDescriptor>> registry;
  return registry;
}

}  // namespace

engine::Vec2 PreferredVelocity(const AgentInput& input) {
  const engine::Vec2 toGoal = input.goal - input.position;
  const double distance = engine::Length(toGoal);
  if (distance == 0.0) return {};
  const double speed = std::min(input.spec->preferredSpeed, distance);
  return (speed / distance) * toGoal;
}

bool RegisterAgentBehaviour(AgentBehaviourDescriptor descriptor) {
  if (FindAgentBehaviour(descriptor.name) != nullptr) {
    throw std::logic_error("agent behaviour '" + descriptor.name + "' registered twice");
  }
  Registry().push_back(std::make_unique<AgentBehaviourDescriptor>(std::move(descriptor)));
  return true;
}

std::vector<std::string> AgentBehaviourNames() {
  std::vector<std::string> names;
  for (const auto& descriptor : Registry()) names.push_back(descriptor->name);
  std::sort(names.begin(), names.end());
  return names;
}

const AgentBehaviourDescriptor* FindAgentBehaviour(std::string_view name) {
  for (const auto& descriptor : Registry()) {
    if (descriptor->name == name) return descriptor.get();
  }
  return nullptr;
}

bool AgentReacts(const AgentSpec& agent) {
  const AgentBehaviourDescriptor* behaviour = FindAgentBehaviour(agent.behaviour);
  return behaviour != nullptr && static_cast<bool>(behaviour->velocity);
}

}  // namespace game
