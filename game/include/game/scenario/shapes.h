// The shapes an obstacle can have, as a scenario describes them (what the writer writes back),
// in the obstacle's own frame. Each kind is one entry (game/src/scenario/shapes.cpp: its keys,
// how it is read, written, edited and what it becomes for the engine), visited exhaustively:
// a kind added here without an entry there does not compile.
#pragma once

#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "engine/geometry.h"
#include "engine/math.h"

namespace game {

struct CircleSpec {
  double radius = 0.0;
  friend bool operator==(const CircleSpec&, const CircleSpec&) = default;
};
struct BoxSpec {
  double width = 0.0, height = 0.0;
  friend bool operator==(const BoxSpec&, const BoxSpec&) = default;
};
struct PolygonSpec {
  std::vector<engine::Vec2> points;  ///< as given
  friend bool operator==(const PolygonSpec&, const PolygonSpec&) = default;
};
struct WallSpec {
  engine::Vec2 from, to;
  double thickness = 0.0;
  friend bool operator==(const WallSpec&, const WallSpec&) = default;
};
using ShapeSpec = std::variant<CircleSpec, BoxSpec, PolygonSpec, WallSpec>;

/// The shape a description stands for, or the problem with it (a polygon whose edges cross).
std::variant<engine::Shape, std::string> MakeShape(const ShapeSpec& spec);

/// The name a scenario gives the kind (`shape: circle`).
const char* ShapeKindName(const ShapeSpec& spec);

/// Every kind's name, in the order of ShapeSpec's alternatives.
std::vector<std::string> ShapeKindNames();

/// Calls field for each number of the shape a user can edit, with a label and the bounds the
/// loader holds it to (a polygon's points have none: they are edited in the view).
using ShapeNumberField =
    std::function<void(const char* label, double& value, double lo, double hi)>;
void ForEachShapeNumber(ShapeSpec& spec, const ShapeNumberField& field);

}  // namespace game
