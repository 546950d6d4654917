// Per-run metrics of one robot (the columns of the paper's Tables II-IV).
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "engine/math.h"

namespace game {

/// How a run ended: success (reached the goal without a contact of either kind), collision
/// (touched an obstacle, at a tick or between two), timeout (neither, when time ran out),
/// no path (the global planner found none at the start, so the robot was never driven).
enum class Outcome { Success, Collision, Timeout, NoPath };
inline constexpr std::size_t kOutcomeCount = 4;

/// The outcomes' names, in the enum's order (runs.csv, JSON, reports).
const std::vector<std::string>& OutcomeNames();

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
  /// Contacts that began in the continuous check of every tick interval (each obstacle
  /// separately; a contact at a tick counts too), which sees what passes between two ticks.
  std::uint64_t sweptContactEvents = 0;
  double minClearanceSwept = INFINITY;  ///< m, least gap over every moment of the run
  /// The global planner found no path from the start (planner.navigation): never driven.
  bool noPath = false;

  /// Collision-free: no contact at a tick and none between ticks.
  bool CollisionFree() const { return collisionTicks == 0 && sweptContactEvents == 0; }
  Outcome Result() const {
    if (noPath) return Outcome::NoPath;
    if (!CollisionFree()) return Outcome::Collision;
    return reached ? Outcome::Success : Outcome::Timeout;
  }

  /// Path length / arrival time, m/s; empty if the goal was not reached.
  std::optional<double> Speed() const {
    if (!arrivalTime || *arrivalTime <= 0.0) return std::nullopt;
    return pathLength / *arrivalTime;
  }
};

/// A run metric's value: undefined (an arrival time never reached), a flag, a count, a
/// measurement or a name.
using RunMetricValue = std::variant<std::monostate, bool, std::uint64_t, double, std::string>;

/// One metric of a run, as runs.csv, `run --json`, the console tables and a recording's summary
/// name it. Each metric is one row of RunMetricColumns, which all of them iterate.
struct RunMetricColumn {
  enum class Kind { Flag, Count, Real, Name };  ///< the value's alternative (Real: or undefined)
  const char* key;
  Kind kind;
  const char* heading;  ///< in the per-planner tables, or nullptr: not in them
  int digits;           ///< in those tables; negative: that many significant digits
  bool optimisingOnly;  ///< in JSON and tables only for planners that optimise
  bool sweptCheck;      ///< came with the swept check: recordings made before lack it
  RunMetricValue (*value)(const RunMetrics&);
};

/// Every run metric, in the order of runs.csv's columns.
const std::vector<RunMetricColumn>& RunMetricColumns();

/// Builds RunMetrics from the sequence of a robot's states.
class MetricsAccumulator {
 public:
  /// Observes one state: the robot's position, its clearance, whether it touches anything and
  /// how many contacts began on the way into this state.
  void Observe(engine::Vec2 position, double clearance, bool inContact,
               std::uint64_t contactsBegun);

  /// Observes the continuous check of the tick interval just ended: its least gap (exact where
  /// it is below the least so far or below zero; see SweptFloor) and how many contacts began.
  void ObserveSwept(double gap, std::uint64_t contactsBegun) {
    m_metrics.minClearanceSwept = std::min(m_metrics.minClearanceSwept, gap);
    m_metrics.sweptContactEvents += contactsBegun;
  }
  /// Below what an interval's gap must be measured exactly: no larger gap changes the metrics.
  double SweptFloor() const { return std::max(0.0, m_metrics.minClearanceSwept); }

  /// Counts one driven tick, and whether its brain optimised on it.
  void CountTick(bool optimised) {
    ++m_metrics.ticks;
    if (optimised) ++m_metrics.optimisations;
  }

  /// Marks the run as one the global planner found no path for.
  void MarkNoPath() { m_metrics.noPath = true; }
  /// Marks the goal reached at time t (first call wins).
  void MarkArrived(double t);

  const RunMetrics& Metrics() const { return m_metrics; }

 private:
  RunMetrics m_metrics;
  std::optional<engine::Vec2> m_last;
};

}  // namespace game
