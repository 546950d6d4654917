// Per-run metrics of one robot (the columns of the paper's Tables II-IV).
#pragma once

#include <cstdint>
#include <optional>

#include "engine/math.h"

namespace game {

/// What one robot's run measured.
struct RunMetrics {
  bool reached = false;
  double pathLength = 0.0;            ///< m, sum of the distances between successive states
  std::uint64_t collisionTicks = 0;   ///< states in contact with at least one obstacle
  std::uint64_t collisionEvents = 0;  ///< contacts that began (each obstacle separately)
  std::optional<double> arrivalTime;  ///< s, time of the first state within goal tolerance
  double minClearance = INFINITY;     ///< m, least surface-to-surface gap; negative = overlap
  std::uint64_t ticks = 0;            ///< ticks the robot was driven
  std::uint64_t optimisations = 0;    ///< ticks on which the brain ran an optimisation

  /// Path length / arrival time, m/s; empty if the goal was not reached.
  std::optional<double> Speed() const {
    if (!arrivalTime || *arrivalTime <= 0.0) return std::nullopt;
    return pathLength / *arrivalTime;
  }
};

/// Builds RunMetrics from the sequence of a robot's states.
class MetricsAccumulator {
 public:
  /// Observes one state: the robot's position, its clearance, whether it touches anything and
  /// how many contacts began on the way into this state.
  void Observe(engine::Vec2 position, double clearance, bool inContact,
               std::uint64_t contactsBegun);

  /// Counts one driven tick, and whether its brain optimised on it.
  void CountTick(bool optimised) {
    ++m_metrics.ticks;
    if (optimised) ++m_metrics.optimisations;
  }

  /// Marks the goal reached at time t (first call wins).
  void MarkArrived(double t);

  const RunMetrics& Metrics() const { return m_metrics; }

 private:
  RunMetrics m_metrics;
  std::optional<engine::Vec2> m_last;
};

}  // namespace game
