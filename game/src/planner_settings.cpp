// Planner settings to and from text: one table of keys, each with its encoder and decoder.
#include "game/planner_settings.h"

#include <charconv>
#include <functional>
#include <type_traits>

#include "engine/input_error.h"

namespace game {

namespace {

std::string Text(double value) {
  char text[40];
  const auto result = std::to_chars(text, text + sizeof text, value);  // shortest exact form
  return std::string(text, result.ptr);
}
template <typename T>
requires std::is_integral_v<T> std::string Text(T value) { return std::to_string(value); }

// Locale-independent, and exact for what Text wrote.
template <typename T>
bool Parse(const std::string& text, T& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

struct Setting {
  const char* key;
  std::function<std::string(const PlannerSpec&)> encode;
  std::function<bool(const std::string&, PlannerSpec&)> decode;
};

// access(planner) is a reference to the setting's member.
template <typename Access>
Setting NumberSetting(const char* key, Access access) {
  return {key, [access](const PlannerSpec& p) { return Text(access(const_cast<PlannerSpec&>(p))); },
          [access](const std::string& text, PlannerSpec& p) { return Parse(text, access(p)); }};
}

template <typename Access, typename Read>
Setting NamedSetting(const char* key, Access access, Read read) {
  return {key,
          [access](const PlannerSpec& p) {
            return std::string(NameOf(access(const_cast<PlannerSpec&>(p))));
          },
          [access, read](const std::string& text, PlannerSpec& p) {
            const auto parsed = read(text);
            if (parsed) access(p) = *parsed;
            return parsed.has_value();
          }};
}

const std::vector<Setting>& Settings() {
  using P = PlannerSpec;
  static const std::vector<Setting> settings = {
      NumberSetting(
          "planner.d_min", [](P & p) -> auto& { return p.dMin; }),
      NamedSetting(
          "planner.obstacle_distance", [](P & p) -> auto& { return p.obstacleDistance; },
          ParseDistanceMode),
      NumberSetting(
          "planner.bug0.g1", [](P & p) -> auto& { return p.bug0G1; }),
      NumberSetting(
          "planner.bug0.g2", [](P & p) -> auto& { return p.bug0G2; }),
      NumberSetting(
          "planner.dbug0.population", [](P & p) -> auto& { return p.dbug0.de.populationSize; }),
      NumberSetting(
          "planner.dbug0.generations", [](P & p) -> auto& { return p.dbug0.de.generations; }),
      NumberSetting(
          "planner.dbug0.F", [](P & p) -> auto& { return p.dbug0.de.F; }),
      NumberSetting(
          "planner.dbug0.CR", [](P & p) -> auto& { return p.dbug0.de.CR; }),
      NamedSetting(
          "planner.dbug0.repair", [](P & p) -> auto& { return p.dbug0.de.repair; },
          ParseBoundRepair),
      NumberSetting(
          "planner.dbug0.horizon", [](P & p) -> auto& { return p.dbug0.horizonSteps; }),
      NumberSetting(
          "planner.dbug0.bounds.s.lower", [](P & p) -> auto& { return p.dbug0.lower[0]; }),
      NumberSetting(
          "planner.dbug0.bounds.s.upper", [](P & p) -> auto& { return p.dbug0.upper[0]; }),
      NumberSetting(
          "planner.dbug0.bounds.g1.lower", [](P & p) -> auto& { return p.dbug0.lower[1]; }),
      NumberSetting(
          "planner.dbug0.bounds.g1.upper", [](P & p) -> auto& { return p.dbug0.upper[1]; }),
      NumberSetting(
          "planner.dbug0.bounds.g2.lower", [](P & p) -> auto& { return p.dbug0.lower[2]; }),
      NumberSetting(
          "planner.dbug0.bounds.g2.upper", [](P & p) -> auto& { return p.dbug0.upper[2]; }),
      NamedSetting(
          "planner.dbug0.prediction", [](P & p) -> auto& { return p.dbug0.prediction; },
          ParsePrediction),
      NumberSetting(
          "planner.dbug0.seed", [](P & p) -> auto& { return p.dbug0.seed; }),
  };
  return settings;
}

}  // namespace

engine::Metadata EncodePlannerSettings(const PlannerSpec& planner) {
  engine::Metadata metadata;
  for (const Setting& setting : Settings())
    metadata.emplace_back(setting.key, setting.encode(planner));
  return metadata;
}

void DecodePlannerSettings(const engine::Metadata& metadata, const std::string& file,
                           PlannerSpec& planner) {
  for (const Setting& setting : Settings()) {
    const auto text = engine::Lookup(metadata, setting.key);
    if (!text) throw engine::InputError(file, 0, 0, std::string("missing ") + setting.key);
    if (!setting.decode(*text, planner)) {
      throw engine::InputError(file, 0, 0,
                               std::string("bad value '") + *text + "' for " + setting.key);
    }
  }
}

}  // namespace game
