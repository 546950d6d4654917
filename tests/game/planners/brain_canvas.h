// A BrainCanvas that counts what a brain draws, for tests of Brain::Draw.
#pragma once

#include <vector>

#include "game/robot/brain.h"

namespace game_test {

struct CountingCanvas final : game::BrainCanvas {
  struct Stroke {
    std::size_t points = 0;
    engine::Colour colour;
    double width = 0.0;
  };
  std::vector<Stroke> paths;
  int circles = 0;

  void Path(std::span<const engine::Vec2> points, engine::Colour colour, double width) override {
    paths.push_back({points.size(), colour, width});
  }
  void Circle(engine::Vec2, double, engine::Colour, double) override { ++circles; }
  int Bold() const {
    int bold = 0;
    for (const Stroke& stroke : paths) bold += stroke.width > 3.0 ? 1 : 0;
    return bold;
  }
};

}  // namespace game_test
