// Writing scenario YAML with yaml-cpp's emitter: numbers as the shortest text that reads back
// to the same double (game/src only).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "engine/decimal.h"
#include "engine/math.h"

namespace game {

// The shortest text that reads back to the same double, in YAML's spelling.
inline std::string Number(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return engine::ShortestDecimal(value);
}

inline void Pair(YAML::Emitter& out, const char* key, double value) {
  out << YAML::Key << key << YAML::Value << Number(value);
}

inline void Point(YAML::Emitter& out, const char* key, engine::Vec2 p) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << Number(p.x)
      << Number(p.y) << YAML::EndSeq;
}

}  // namespace game
