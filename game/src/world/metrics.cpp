// Per-run metrics.
#include "game/world/metrics.h"

#include <algorithm>

namespace game {

const std::vector<std::string>& OutcomeNames() {
  static const std::vector<std::string> names = {"success", "collision", "timeout", "no_path"};
  return names;
}

const std::vector<RunMetricColumn>& RunMetricColumns() {
  using M = RunMetrics;
  using V = RunMetricValue;
  using K = RunMetricColumn::Kind;
  static const std::vector<RunMetricColumn> columns = {
      {"reached", K::Flag, nullptr, 0, false, false, [](const M& m) { return V(m.reached); }},
      {"path_length_m", K::Real, "Path length (m)", 4, false, false,
       [](const M& m) { return V(m.pathLength); }},
      {"collision_ticks", K::Count, "Collisions (ticks)", 0, false, false,
       [](const M& m) { return V(m.collisionTicks); }},
      {"collision_events", K::Count, "Contacts (events)", 0, false, false,
       [](const M& m) { return V(m.collisionEvents); }},
      {"arrival_time_s", K::Real, "Arrival time (s)", 2, false, false,
       [](const M& m) { return m.arrivalTime ? V(*m.arrivalTime) : V(); }},
      {"speed_mps", K::Real, "Speed (m/s)", 4, false, false,
       [](const M& m) {
         const std::optional<double> speed = m.Speed();
         return speed ? V(*speed) : V();
       }},
      {"min_clearance_m", K::Real, "Min. clearance (m)", -2, false, false,
       [](const M& m) { return V(m.minClearance); }},
      {"ticks", K::Count, nullptr, 0, false, false, [](const M& m) { return V(m.ticks); }},
      {"optimisations", K::Count, "Optimisations", 0, true, false,
       [](const M& m) { return V(m.optimisations); }},
      {"swept_contact_events", K::Count, nullptr, 0, false, true,
       [](const M& m) { return V(m.sweptContactEvents); }},
      {"min_clearance_swept_m", K::Real, nullptr, -2, false, true,
       [](const M& m) { return V(m.minClearanceSwept); }},
      {"outcome", K::Name, nullptr, 0, false, true,
       [](const M& m) { return V(OutcomeNames()[static_cast<int>(m.Result())]); }},
  };
  return columns;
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
