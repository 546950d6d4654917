// The fixed-step tick loop: named systems run once per tick in the order they were added.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace engine {

/// What a system is told about the tick it runs in.
struct TickInfo {
  std::uint64_t tick = 0;  ///< index of the tick, 0 for the first
  double time = 0.0;       ///< time at the start of the tick, tick * dt (never accumulated)
  double dt = 0.0;         ///< fixed step in seconds
  double nextTime = 0.0;   ///< time of the state the tick produces, (tick + 1) * dt
};

/// Runs systems in a fixed, visible order at a fixed dt. Time is tick * dt so that long runs
/// do not drift.
class TickLoop {
 public:
  using System = std::function<void(const TickInfo&)>;

  /// dt must be positive; it is checked where user input enters (scenario loading).
  explicit TickLoop(double dt);

  /// Appends a system; systems run in the order they were added.
  void AddSystem(std::string name, System system);

  /// Runs every system once and advances the tick counter.
  void Tick();

  /// Number of ticks run so far.
  std::uint64_t TickCount() const { return m_tick; }

  /// Time at the start of the next tick (= time of the current state).
  double Time() const { return static_cast<double>(m_tick) * m_dt; }

  /// The fixed step.
  double Dt() const { return m_dt; }

  /// Names of the systems in the order they run.
  std::vector<std::string> SystemNames() const;

 private:
  struct NamedSystem {
    std::string name;
    System run;
  };

  double m_dt;
  std::uint64_t m_tick = 0;
  std::vector<NamedSystem> m_systems;
};

}  // namespace engine
