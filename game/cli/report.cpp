// How the CLI prints a run.
#include "report.h"

#include <cmath>
#include <sstream>

namespace cli {

namespace {

// JSON has no infinity or NaN: a value that is not finite is reported as null.
nlohmann::ordered_json NumberOrNull(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json RunJson(const std::string& planner, std::uint64_t seed,
                               const game::RunResult& result) {
  const game::RunMetrics& m = result.metrics;
  nlohmann::ordered_json json;
  json["planner"] = planner;
  json["seed"] = seed;
  json["reached"] = m.reached;
  json["path_length_m"] = m.pathLength;
  json["collision_ticks"] = m.collisionTicks;
  json["collision_events"] = m.collisionEvents;
  json["arrival_time_s"] = m.arrivalTime ? NumberOrNull(*m.arrivalTime) : nullptr;
  json["speed_mps"] = m.Speed() ? NumberOrNull(*m.Speed()) : nullptr;
  json["min_clearance_m"] = NumberOrNull(m.minClearance);
  json["exec_time_s"] = result.execTime;
  json["ticks"] = m.ticks;
  return json;
}

std::string RunSummary(const std::string& scenarioName, const std::string& planner,
                       std::uint64_t seed, const game::RunResult& result) {
  const game::RunMetrics& m = result.metrics;
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(4);
  out << "scenario        " << scenarioName << "\n";
  out << "planner         " << planner << " (seed " << seed << ")\n";
  if (m.reached) {
    out << "reached goal    yes, at t = " << *m.arrivalTime << " s\n";
  } else {
    out << "reached goal    no (time limit after " << m.ticks << " ticks)\n";
  }
  out << "path length     " << m.pathLength << " m\n";
  out << "collisions      " << m.collisionTicks << " ticks in contact, " << m.collisionEvents
      << " separate contacts\n";
  if (const auto speed = m.Speed()) out << "speed           " << *speed << " m/s\n";
  if (std::isfinite(m.minClearance)) {
    out << "min clearance   " << m.minClearance << " m (surface to surface)\n";
  }
  out << "ticks           " << m.ticks << "\n";
  out << "execution time  " << result.execTime << " s (planning + simulation)\n";
  return out.str();
}

}  // namespace cli
