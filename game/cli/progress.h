// Progress of long commands on stderr: a bar that updates in place on a terminal, plain lines
// now and then otherwise. Nothing is shown for work that ends within a second.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace cli {

class Progress {
 public:
  /// what names the work ("experiment", "verify"); total counts its units (runs, states), named
  /// by unit for the rate ("episodes": 12.5 episodes/s; empty: no rate shown). already is how
  /// many were done before this started (a resumed benchmark), left out of the rate.
  Progress(std::string what, std::size_t total, std::string unit = "", std::size_t already = 0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// done units of total; cheap enough to call for every unit.
  void Update(std::size_t done);
  /// Ends the line on a terminal (also done by the destructor).
  void Done();

 private:
  using Clock = std::chrono::steady_clock;
  std::string m_what;
  std::size_t m_total;
  std::string m_unit;
  std::size_t m_already;
  bool m_terminal;
  Clock::time_point m_start;
  Clock::time_point m_next;
  bool m_shown = false;
};

}  // namespace cli
