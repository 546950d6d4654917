// Reading user YAML with a place for every problem: the one reader behind scenario files and
// map files (game/src only).
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/assert.h"
#include "engine/input_error.h"
#include "engine/math.h"
#include "game/scenario/limits.h"

namespace game {

// One place in the file, 1-based, from a yaml-cpp mark (0-based).
struct Place {
  int line = 0;
  int column = 0;
};

// Numbers in messages as the user would write them (1e+06, 0.03).
inline std::string Show(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}
inline Place PlaceOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return {};
  return {mark.line + 1, mark.column + 1};
}

// Parses user YAML text, problems as InputError naming file and place. A NUL byte is refused
// first: YAML forbids it, and yaml-cpp would report what follows it instead.
inline YAML::Node LoadYaml(const std::string& text, const std::string& file) {
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    const std::size_t lineStart = text.rfind('\n', nul);
    const auto line = static_cast<int>(std::count(text.begin(), text.begin() + nul, '\n') + 1);
    const auto column =
        static_cast<int>(lineStart == std::string::npos ? nul + 1 : nul - lineStart);
    throw engine::InputError(file, line, column, "a NUL byte: this is not a text file");
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw engine::InputError(file, error.mark.line + 1, error.mark.column + 1, error.msg);
  }
}

// Reads one YAML mapping, remembering which keys were consumed so the rest can be rejected.
class MapReader {
 public:
  // Rejects duplicate keys and keys not in allowed, so a typo is reported where it is.
  MapReader(const YAML::Node& node, const std::string& file, const std::string& what,
            const std::vector<std::string>& allowed)
      : m_node(node), m_file(file), m_what(what), m_allowed(allowed.begin(), allowed.end()) {
    if (!node.IsMap()) Fail(node, what + " must be a mapping");
    std::set<std::string> seen;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) Fail(entry.first, "keys must be plain names");
      const std::string key = entry.first.Scalar();
      if (!seen.insert(key).second) Fail(entry.first, "duplicate key '" + key + "'");
      if (!m_allowed.contains(key)) {
        std::string choices;
        for (const auto& known : m_allowed) choices += (choices.empty() ? "" : ", ") + known;
        Fail(entry.first,
             "unknown key '" + key + "' in " + what + " (expected one of: " + choices + ")");
      }
    }
  }

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& problem) const {
    const Place place = PlaceOf(node);
    throw engine::InputError(m_file, place.line, place.column, problem);
  }

  const std::string& File() const { return m_file; }

  // The value under key, or an invalid node if absent.
  YAML::Node Optional(const std::string& key) const {
    ENGINE_ASSERT(m_allowed.contains(key));
    return m_node[key];
  }

  YAML::Node Required(const std::string& key) const {
    YAML::Node value = Optional(key);
    if (!value.IsDefined()) Fail(m_node, m_what + " is missing '" + key + "'");
    return value;
  }

  double Number(const YAML::Node& value, const std::string& key) const {
    if (!value.IsScalar()) Fail(value, "'" + key + "' must be a number");
    double number;
    if (!YAML::convert<double>::decode(value, number)) {
      Fail(value, "'" + key + "' must be a number, got '" + value.Scalar() + "'");
    }
    return number;
  }

  double Finite(const YAML::Node& value, const std::string& key) const {
    const double number = Number(value, key);
    if (!std::isfinite(number)) Fail(value, "'" + key + "' must be a finite number");
    return number;
  }

  double Positive(const YAML::Node& value, const std::string& key) const {
    const double number = Finite(value, key);
    if (number <= 0.0) Fail(value, "'" + key + "' must be positive, got " + value.Scalar());
    return number;
  }

  // A position or an angle: finite and within what the physics world can hold.
  double Coordinate(const YAML::Node& value, const std::string& key) const {
    const double number = Finite(value, key);
    if (std::abs(number) > kMaxMagnitude) {
      Fail(value, "'" + key + "' must be between " + Show(-kMaxMagnitude) + " and " +
                      Show(kMaxMagnitude) + ", got " + value.Scalar());
    }
    return number;
  }

  // A length: positive and within what the physics world can hold.
  double Size(const YAML::Node& value, const std::string& key) const {
    const double number = AtMost(value, key, Positive(value, key), kMaxMagnitude);
    if (number < kMinSize) {
      Fail(value, "'" + key + "' must be at least " + Show(kMinSize) + ", got " + value.Scalar());
    }
    return number;
  }

  double AtMost(const YAML::Node& value, const std::string& key, double number,
                double limit) const {
    if (number > limit) {
      Fail(value, "'" + key + "' must be at most " + Show(limit) + ", got " + value.Scalar());
    }
    return number;
  }

  long long Integer(const YAML::Node& value, const std::string& key) const {
    long long number;
    if (!value.IsScalar() || !YAML::convert<long long>::decode(value, number)) {
      Fail(value, "'" + key + "' must be a whole number");
    }
    return number;
  }

  bool Boolean(const YAML::Node& value, const std::string& key) const {
    bool result;
    if (!value.IsScalar() || !YAML::convert<bool>::decode(value, result)) {
      Fail(value, "'" + key + "' must be true or false");
    }
    return result;
  }

  std::string Text(const YAML::Node& value, const std::string& key) const {
    if (!value.IsScalar()) Fail(value, "'" + key + "' must be a string");
    return value.Scalar();
  }

  // One of a few names.
  std::string Choice(const YAML::Node& value, const std::string& key,
                     const std::vector<std::string>& names) const {
    const std::string text = Text(value, key);
    if (std::find(names.begin(), names.end(), text) != names.end()) return text;
    std::string list;
    for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
    Fail(value, "'" + key + "' must be one of " + list + ", got '" + text + "'");
  }

  double CoordinateOr(const std::string& key, double fallback) const {
    const YAML::Node value = Optional(key);
    return value.IsDefined() ? Coordinate(value, key) : fallback;
  }
  double SizeOr(const std::string& key, double fallback) const {
    const YAML::Node value = Optional(key);
    return value.IsDefined() ? Size(value, key) : fallback;
  }

 private:
  YAML::Node m_node;
  std::string m_file;
  std::string m_what;
  std::set<std::string> m_allowed;
};

// A point [x, y]; `item` (from 1) names its place in a list of them.
inline engine::Vec2 ReadPoint(const MapReader& reader, const YAML::Node& value,
                              const std::string& key, std::size_t item = 0) {
  if (!value.IsSequence() || value.size() != 2) {
    reader.Fail(value, "'" + key + "'" + (item ? " item " + std::to_string(item) : "") +
                           " must be a point [x, y]");
  }
  return {reader.Coordinate(value[0], key), reader.Coordinate(value[1], key)};
}

// A list of at most kMaxPolygonPoints points [x, y] (a polygon's, a path's waypoints).
inline std::vector<engine::Vec2> ReadPoints(const MapReader& reader, const YAML::Node& list,
                                            const std::string& key) {
  if (!list.IsSequence()) reader.Fail(list, "'" + key + "' must be a list of [x, y]");
  if (list.size() > static_cast<std::size_t>(kMaxPolygonPoints)) {
    reader.Fail(list, std::to_string(list.size()) + " " + key + "; the limit is " +
                          std::to_string(kMaxPolygonPoints));
  }
  std::vector<engine::Vec2> points;
  for (std::size_t i = 0; i < list.size(); ++i) {
    points.push_back(ReadPoint(reader, list[i], key, i + 1));
  }
  return points;
}

}  // namespace game
