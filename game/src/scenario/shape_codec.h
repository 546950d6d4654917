// Shapes in scenario YAML: their keys, reading and writing (game/src only; shapes.cpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "game/scenario/shapes.h"
#include "scenario/yaml_reader.h"

namespace game {

/// The keys of the kind named kind (besides shape, motion and pose), or nullopt for a name that
/// is no kind.
std::optional<std::vector<std::string>> ShapeKeys(const std::string& kind);

/// The description of a shape of kind (one of ShapeKindNames) from an obstacle's keys; what
/// names the obstacle in messages.
ShapeSpec ReadShape(const MapReader& obstacle, const std::string& kind, const std::string& what);

/// `shape: KIND` and the kind's keys.
void WriteShape(YAML::Emitter& out, const ShapeSpec& spec);

}  // namespace game
