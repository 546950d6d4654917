// Reading the planner section: every value by its type, checked against its setting.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string>
#include <vector>

#include "scenario/scenario_reading.h"
#include "scenario/yaml_reader.h"

namespace game {

// One setting's value from YAML, read by its type and checked against its spec (settings.h).
SettingValue ReadSetting(const MapReader& reader, const YAML::Node& value, const SettingSpec& spec,
                         const std::string& key) {
  SettingValue result;
  switch (spec.type) {
    case SettingType::Real:
      result = reader.Number(value, key);
      break;
    case SettingType::Integer:
      result = static_cast<std::int64_t>(reader.Integer(value, key));
      break;
    case SettingType::Seed: {
      unsigned long long seed;
      if (!value.IsScalar() || value.Scalar().starts_with('-') ||
          !YAML::convert<unsigned long long>::decode(value, seed)) {
        reader.Fail(value, "'" + key + "' must be a whole number >= 0");
      }
      result = static_cast<std::uint64_t>(seed);
      break;
    }
    case SettingType::Choice:
      result = reader.Text(value, key);
      break;
    case SettingType::Interval:
      if (!value.IsSequence() || value.size() != 2) {
        reader.Fail(value, "'" + key + "' must be a list [lower, upper]");
      }
      result = Bounds{reader.Number(value[0], key), reader.Number(value[1], key)};
      break;
  }
  if (const auto problem = CheckSetting(spec, result)) reader.Fail(value, *problem);
  return result;
}

// Reads the mapping at `where` of the planner section: the settings of block (those whose key
// starts with prefix; a dot nests them one mapping deeper) and, at a block's own level, the
// blocks under it. Anything else is an unknown key, rejected with what it could have been.
void ReadSettingsMap(const YAML::Node& node, const std::string& file, const SettingsBlock* block,
                     const std::string& blockPath, const std::string& prefix,
                     PlannerSettings& settings) {
  // The mapping's name in messages, "planner.dbug0.bounds" (appended: GCC 12 warns falsely on
  // "." + string).
  std::string where = blockPath;
  if (!prefix.empty()) where.append(".").append(prefix, 0, prefix.size() - 1);
  std::vector<std::string> allowed;
  auto allow = [&](const std::string& key) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) allowed.push_back(key);
  };
  if (block != nullptr) {
    for (const SettingSpec& spec : block->settings) {
      if (!spec.key.starts_with(prefix)) continue;
      const std::string rest = spec.key.substr(prefix.size());
      allow(rest.substr(0, rest.find('.')));
    }
  }
  std::vector<const SettingsBlock*> children;
  if (prefix.empty()) {
    for (const SettingsBlock* child : SettingsBlocks()) {
      const std::string& path = child->path;
      if (path.starts_with(blockPath + ".") &&
          path.find('.', blockPath.size() + 1) == std::string::npos) {
        allow(path.substr(blockPath.size() + 1));
        children.push_back(child);
      }
    }
  }
  const MapReader reader(node, file, where, allowed);
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const YAML::Node value = reader.Optional(key);
    const auto child = std::find_if(children.begin(), children.end(), [&](const SettingsBlock* c) {
      return c->path == blockPath + "." + key;
    });
    if (child != children.end()) {
      ReadSettingsMap(value, file, *child, (*child)->path, "", settings);
      continue;
    }
    const auto spec = std::find_if(block->settings.begin(), block->settings.end(),
                                   [&](const SettingSpec& s) { return s.key == prefix + key; });
    if (spec != block->settings.end()) {
      settings.Set(blockPath + "." + spec->key, ReadSetting(reader, value, *spec, key));
    } else {
      ReadSettingsMap(value, file, block, blockPath, prefix + key + ".", settings);
    }
  }
}

}  // namespace game
