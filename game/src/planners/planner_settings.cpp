// Planner settings to and from text, read off the settings tables.
#include "game/planners/planner_settings.h"

#include <algorithm>
#include <map>
#include <optional>

#include "engine/decimal.h"
#include "engine/input_error.h"

namespace game {

namespace {

constexpr std::string_view kLower = ".lower";
constexpr std::string_view kUpper = ".upper";

bool Reads(const PlannerDescriptor& planner, const std::string& blockPath) {
  const auto blocks = SettingsBlocksOf(planner);
  return std::find(blocks.begin(), blocks.end(), blockPath) != blocks.end();
}

// The setting a metadata key names: itself, or an interval's end.
std::optional<SettingRef> SettingOfEntry(std::string_view key) {
  if (auto setting = FindSetting(key)) return setting;
  for (const std::string_view end : {kLower, kUpper}) {
    if (!key.ends_with(end)) continue;
    auto setting = FindSetting(key.substr(0, key.size() - end.size()));
    if (setting && setting->spec->type == SettingType::Interval) return setting;
  }
  return std::nullopt;
}

}  // namespace

engine::Metadata EncodePlannerSettings(const PlannerDescriptor& planner,
                                       const PlannerSettings& settings) {
  engine::Metadata metadata;
  for (const std::string& path : SettingsBlocksOf(planner)) {
    const SettingsBlock* block = FindSettingsBlock(path);
    for (const SettingSpec& spec : block->settings) {
      const std::string key = path + "." + spec.key;
      if (spec.type == SettingType::Interval) {
        const Bounds bounds = settings.Interval(key);
        metadata.emplace_back(key + std::string(kLower), engine::ShortestDecimal(bounds.lower));
        metadata.emplace_back(key + std::string(kUpper), engine::ShortestDecimal(bounds.upper));
      } else if (!spec.addedLater || settings.Value(key) != spec.defaultValue) {
        // A setting added later is written only off its default, so that a recording with the
        // defaults is the one made before it existed, byte for byte.
        metadata.emplace_back(key, FormatSetting(spec, settings.Value(key)));
      }
    }
  }
  return metadata;
}

void DecodePlannerSettings(const engine::Metadata& metadata, const std::string& file,
                           const PlannerDescriptor& planner, PlannerSettings& settings) {
  auto fail = [&](const std::string& problem) { throw engine::InputError(file, 0, 0, problem); };
  // Intervals are two entries; collect each setting's text first.
  std::map<std::string, std::string> texts;
  for (const auto& [key, value] : metadata) {
    if (!key.starts_with("planner.")) continue;
    const auto setting = SettingOfEntry(key);
    if (!setting) fail("unknown setting " + key);
    const std::string fullKey = setting->FullKey();
    if (setting->spec->type != SettingType::Interval) {
      texts[fullKey] = value;
    } else {
      texts[fullKey] += key.ends_with(kLower) ? value + "," + texts[fullKey] : value;
    }
  }
  for (const auto& [fullKey, text] : texts) {
    const SettingSpec& spec = *FindSetting(fullKey)->spec;
    const auto parsed = ParseSetting(spec, text);
    if (const auto* problem = std::get_if<std::string>(&parsed)) {
      // A value that is not even of its type is named as it stands in the recording.
      const bool malformed = problem->starts_with("expected");
      fail(malformed ? "bad value '" + text + "' for " + fullKey : fullKey + ": " + *problem);
    }
    settings.Set(fullKey, std::get<SettingValue>(parsed));
  }
  for (const std::string& path : SettingsBlocksOf(planner)) {
    for (const SettingSpec& spec : FindSettingsBlock(path)->settings) {
      const std::string key = path + "." + spec.key;
      if (texts.contains(key)) continue;
      if (!spec.addedLater) fail("missing " + key);
      settings.Set(key, spec.defaultValue);  // not written: it ran with its default
    }
  }
}

bool IsOtherPlannersSetting(std::string_view key, const PlannerDescriptor& planner) {
  if (!key.starts_with("planner.")) return false;
  const auto setting = SettingOfEntry(key);
  return setting && !Reads(planner, setting->block->path);
}

}  // namespace game
