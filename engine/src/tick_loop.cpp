// The fixed-step tick loop.
#include "engine/tick_loop.h"

#include "engine/assert.h"

namespace engine {

TickLoop::TickLoop(double dt) : m_dt(dt) { ENGINE_ASSERT(dt > 0.0); }

void TickLoop::AddSystem(std::string name, System system) {
  m_systems.push_back({std::move(name), std::move(system)});
}

void TickLoop::Tick() {
  const TickInfo info{m_tick, Time(), m_dt, static_cast<double>(m_tick + 1) * m_dt};
  for (const auto& system : m_systems) system.run(info);
  ++m_tick;
}

std::vector<std::string> TickLoop::SystemNames() const {
  std::vector<std::string> names;
  names.reserve(m_systems.size());
  for (const auto& system : m_systems) names.push_back(system.name);
  return names;
}

}  // namespace engine
