// The floor plans the global planner is measured on (navigation_benchmark, ompl_benchmark).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/occupancy_grid.h"

namespace game_bench {

inline constexpr double kCell = 0.05;

// A floor plan of n x n cells: outer walls, a wall every `room` cells across each way with two
// doors in each span of it (room 40: rooms of 2 m with doors of 0.4 m and 0.25 m, a maze of 625
// rooms at n = 1000; room 200: rooms of 10 m, an office floor).
inline std::shared_ptr<engine::OccupancyGrid> FloorPlan(std::size_t n, std::size_t room = 40) {
  std::vector<std::uint8_t> cells(n * n, 0);
  const auto set = [&](std::size_t i, std::size_t j) { cells[j * n + i] = 1; };
  for (std::size_t k = 0; k < n; ++k) {
    set(k, 0), set(k, n - 1), set(0, k), set(n - 1, k);
    for (std::size_t line = room; line + 1 < n; line += room) {
      if (k % room < 8 || (k % room > room / 2 && k % room < room / 2 + 6)) continue;  // doors
      set(k, line), set(line, k);
    }
  }
  return std::make_shared<engine::OccupancyGrid>(n, n, kCell, std::move(cells));
}

}  // namespace game_bench
