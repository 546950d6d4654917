// Per-run metrics.
#include "game/world/metrics.h"

#include <algorithm>

namespace game {

const std::vector<std::string>& OutcomeNames() {
  static const std::vector<std::string> names = {"success", "collision", "timeout"};
  return names;
}

void MetricsAccumulator::Observe(engine::Vec2 position, double clearance, bool inContact,
                                 std::uint64_t contactsBegun) {
  if (m_last) m_metrics.pathLength += engine::Distance(*m_last, position);
  m_last = position;
  m_metrics.minClearance = std::min(m_metrics.minClearance, clearance);
  m_metrics.minClearanceSwept = std::min(m_metrics.minClearanceSwept, clearance);
  if (inContact) ++m_metrics.collisionTicks;
  m_metrics.collisionEvents += contactsBegun;
}

void MetricsAccumulator::MarkArrived(double t) {
  if (m_metrics.reached) return;
  m_metrics.reached = true;
  m_metrics.arrivalTime = t;
}

}  // namespace game
