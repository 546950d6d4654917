// Settings tables: checking, parsing and formatting values, and the registry of blocks.
#include "game/core/settings.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <deque>
#include <memory>

#include "engine/assert.h"
#include "engine/decimal.h"
#include "engine/printable.h"
#include "game/core/request_error.h"

namespace game {

namespace {

// Numbers in messages as the user would write them (1.5, 1e+06).
std::string Show(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// The name a message uses for a setting: its key's first part ("bounds" of "bounds.s").
std::string MessageName(const SettingSpec& spec) { return spec.key.substr(0, spec.key.find('.')); }

template <typename T>
bool ParseWhole(std::string_view text, T& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && error == std::errc() && end == text.data() + text.size();
}

struct Registry {
  std::deque<SettingsBlock> blocks;  // a deque: pointers stay valid as blocks are added
};

Registry& TheRegistry() {
  static Registry registry;  // first use initialises it, whatever the order of static init
  return registry;
}

}  // namespace

SettingSpec RealSetting(std::string key, double value, double min, double max, std::string help,
                        std::string flag, bool minOpen) {
  SettingSpec spec;
  spec.key = std::move(key);
  spec.type = SettingType::Real;
  spec.defaultValue = value;
  spec.min = min;
  spec.max = max;
  spec.minOpen = minOpen;
  spec.help = std::move(help);
  spec.flag = std::move(flag);
  return spec;
}

SettingSpec IntegerSetting(std::string key, std::int64_t value, std::int64_t min, std::int64_t max,
                           std::string help, std::string flag) {
  SettingSpec spec;
  spec.key = std::move(key);
  spec.type = SettingType::Integer;
  spec.defaultValue = value;
  spec.min = static_cast<double>(min);
  spec.max = static_cast<double>(max);
  spec.help = std::move(help);
  spec.flag = std::move(flag);
  return spec;
}

SettingSpec SeedSetting(std::string key, std::uint64_t value, std::string help) {
  SettingSpec spec;
  spec.key = std::move(key);
  spec.type = SettingType::Seed;
  spec.defaultValue = value;
  spec.min = 0;
  spec.max = 18446744073709551615.0;
  spec.help = std::move(help);
  return spec;
}

SettingSpec ChoiceSetting(std::string key, std::vector<std::string> choices, std::string help,
                          std::string flag) {
  SettingSpec spec;
  spec.key = std::move(key);
  spec.type = SettingType::Choice;
  spec.defaultValue = choices.front();
  spec.choices = std::move(choices);
  spec.help = std::move(help);
  spec.flag = std::move(flag);
  return spec;
}

SettingSpec IntervalSetting(std::string key, Bounds value, double limit, std::string help,
                            std::string flag) {
  SettingSpec spec;
  spec.key = std::move(key);
  spec.type = SettingType::Interval;
  spec.defaultValue = value;
  spec.min = -limit;
  spec.max = limit;
  spec.help = std::move(help);
  spec.flag = std::move(flag);
  return spec;
}

std::string SettingTypeName(const SettingSpec& spec) {
  switch (spec.type) {
    case SettingType::Real:
      return "number";
    case SettingType::Integer:
      return "whole number";
    case SettingType::Seed:
      return "seed";
    case SettingType::Choice: {
      std::string names;
      for (const auto& name : spec.choices) names += (names.empty() ? "" : "|") + name;
      return names;
    }
    case SettingType::Interval:
      return "LO,HI";
  }
  return {};
}

std::string SettingRange(const SettingSpec& spec) {
  switch (spec.type) {
    // Appended rather than "literal" + string: GCC 12 warns falsely on that (-Wrestrict).
    case SettingType::Real: {
      std::string range = spec.minOpen ? "(" : "[";
      return range.append(Show(spec.min)).append(", ").append(Show(spec.max)).append("]");
    }
    case SettingType::Integer:
      return std::to_string(static_cast<std::int64_t>(spec.min)) + " to " +
             std::to_string(static_cast<std::int64_t>(spec.max));
    case SettingType::Interval: {
      std::string range = "ends in [";
      return range.append(Show(spec.min)).append(", ").append(Show(spec.max)).append("]");
    }
    case SettingType::Seed:
    case SettingType::Choice:
      return {};
  }
  return {};
}

std::optional<std::string> CheckSetting(const SettingSpec& spec, const SettingValue& value) {
  ENGINE_ASSERT(value.index() == static_cast<std::size_t>(spec.type));
  const std::string name = MessageName(spec);
  switch (spec.type) {
    case SettingType::Real: {
      const double v = std::get<double>(value);
      const bool aboveMin = spec.minOpen ? v > spec.min : v >= spec.min;
      if (std::isfinite(v) && aboveMin && v <= spec.max) return std::nullopt;
      return name + " must be in " + (spec.minOpen ? "(" : "[") + Show(spec.min) + ", " +
             Show(spec.max) + "], got " + Show(v);
    }
    case SettingType::Integer: {
      const auto v = std::get<std::int64_t>(value);
      if (static_cast<double>(v) >= spec.min && static_cast<double>(v) <= spec.max) {
        return std::nullopt;
      }
      return name + " must be between " + std::to_string(static_cast<std::int64_t>(spec.min)) +
             " and " + std::to_string(static_cast<std::int64_t>(spec.max)) + ", got " +
             std::to_string(v);
    }
    case SettingType::Seed:
      return std::nullopt;
    case SettingType::Choice: {
      const auto& v = std::get<std::string>(value);
      if (std::find(spec.choices.begin(), spec.choices.end(), v) != spec.choices.end()) {
        return std::nullopt;
      }
      return "unknown " + name + " '" + v + "' (expected: " + engine::Joined(spec.choices, ", ") +
             ")";
    }
    case SettingType::Interval: {
      const Bounds b = std::get<Bounds>(value);
      const std::string got = ", got [" + Show(b.lower) + ", " + Show(b.upper) + "]";
      if (!(std::isfinite(b.lower) && std::isfinite(b.upper) && b.lower <= b.upper)) {
        return name + " must be finite with lower <= upper" + got;
      }
      if (b.lower < spec.min || b.upper > spec.max) {
        return name + " must be within [" + Show(spec.min) + ", " + Show(spec.max) + "]" + got;
      }
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::variant<SettingValue, std::string> ParseSetting(const SettingSpec& spec,
                                                     std::string_view text) {
  std::string quoted = "'";  // appended: GCC 12 warns falsely on "'" + string
  quoted.append(text).append("'");
  SettingValue value;
  switch (spec.type) {
    case SettingType::Real: {
      double v;
      if (!ParseWhole(text, v)) return "expected a number, got " + quoted;
      value = v;
      break;
    }
    case SettingType::Integer: {
      std::int64_t v;
      if (!ParseWhole(text, v)) return "expected a whole number, got " + quoted;
      value = v;
      break;
    }
    case SettingType::Seed: {
      std::uint64_t v;
      if (!ParseWhole(text, v)) {
        return "expected a whole number from 0 to 18446744073709551615, got " + quoted;
      }
      value = v;
      break;
    }
    case SettingType::Choice:
      value = std::string(text);
      break;
    case SettingType::Interval: {
      const std::size_t comma = text.find(',');
      Bounds b;
      if (comma == std::string_view::npos || !ParseWhole(text.substr(0, comma), b.lower) ||
          !ParseWhole(text.substr(comma + 1), b.upper)) {
        return "expected LO,HI, got " + quoted;
      }
      value = b;
      break;
    }
  }
  if (auto problem = CheckSetting(spec, value)) return *problem;
  return value;
}

std::string FormatSetting(const SettingSpec& spec, const SettingValue& value) {
  switch (spec.type) {
    case SettingType::Real:
      return engine::ShortestDecimal(std::get<double>(value));
    case SettingType::Integer:
      return std::to_string(std::get<std::int64_t>(value));
    case SettingType::Seed:
      return std::to_string(std::get<std::uint64_t>(value));
    case SettingType::Choice:
      return std::get<std::string>(value);
    case SettingType::Interval: {
      const Bounds b = std::get<Bounds>(value);
      return engine::ShortestDecimal(b.lower) + "," + engine::ShortestDecimal(b.upper);
    }
  }
  return {};
}

bool RegisterSettingsBlock(SettingsBlock block) {
  ENGINE_ASSERT(FindSettingsBlock(block.path) == nullptr);
  for (const SettingSpec& spec : block.settings) {
    ENGINE_ASSERT(!CheckSetting(spec, spec.defaultValue));
  }
  TheRegistry().blocks.push_back(std::move(block));
  return true;
}

std::vector<const SettingsBlock*> SettingsBlocks() {
  std::vector<const SettingsBlock*> blocks;
  for (const SettingsBlock& block : TheRegistry().blocks) blocks.push_back(&block);
  std::sort(blocks.begin(), blocks.end(),
            [](const SettingsBlock* a, const SettingsBlock* b) { return a->path < b->path; });
  return blocks;
}

const SettingsBlock* FindSettingsBlock(std::string_view path) {
  for (const SettingsBlock& block : TheRegistry().blocks) {
    if (block.path == path) return &block;
  }
  return nullptr;
}

std::optional<SettingRef> FindSetting(std::string_view fullKey) {
  for (const SettingsBlock& block : TheRegistry().blocks) {
    if (!fullKey.starts_with(block.path) || fullKey.size() <= block.path.size() ||
        fullKey[block.path.size()] != '.') {
      continue;
    }
    const std::string_view key = fullKey.substr(block.path.size() + 1);
    for (const SettingSpec& spec : block.settings) {
      if (spec.key == key) return SettingRef{&block, &spec};
    }
  }
  return std::nullopt;
}

PlannerSettings::PlannerSettings() {
  for (const SettingsBlock* block : SettingsBlocks()) {
    for (const SettingSpec& spec : block->settings) {
      m_values.emplace(block->path + "." + spec.key, spec.defaultValue);
    }
  }
}

const SettingValue& PlannerSettings::Value(std::string_view fullKey) const {
  const auto it = m_values.find(fullKey);
  ENGINE_ASSERT(it != m_values.end());
  return it->second;
}

double PlannerSettings::Real(std::string_view fullKey) const {
  return std::get<double>(Value(fullKey));
}
std::int64_t PlannerSettings::Integer(std::string_view fullKey) const {
  return std::get<std::int64_t>(Value(fullKey));
}
std::uint64_t PlannerSettings::Seed(std::string_view fullKey) const {
  return std::get<std::uint64_t>(Value(fullKey));
}
const std::string& PlannerSettings::Choice(std::string_view fullKey) const {
  return std::get<std::string>(Value(fullKey));
}
Bounds PlannerSettings::Interval(std::string_view fullKey) const {
  return std::get<Bounds>(Value(fullKey));
}

std::optional<std::string> PlannerSettings::Set(std::string_view fullKey,
                                                const SettingValue& value) {
  const auto setting = FindSetting(fullKey);
  ENGINE_ASSERT(setting.has_value());
  if (auto problem = CheckSetting(*setting->spec, value)) return problem;
  m_values.find(fullKey)->second = value;
  return std::nullopt;
}

std::optional<std::string> AssignSetting(std::string_view fullKey, std::string_view text,
                                         PlannerSettings& settings) {
  const auto setting = FindSetting(fullKey);
  if (!setting) return "no setting " + std::string(fullKey) + " (see --help)";
  auto parsed = ParseSetting(*setting->spec, text);
  if (auto* problem = std::get_if<std::string>(&parsed)) return std::move(*problem);
  return settings.Set(fullKey, std::get<SettingValue>(parsed));
}

void ApplyAssignments(const std::vector<std::string>& assignments, PlannerSettings& settings) {
  for (const std::string& assignment : assignments) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos) {
      throw RequestError("set", "expected planner.KEY=VALUE, got '" + assignment + "'");
    }
    const std::string key = assignment.substr(0, equals);
    if (auto problem =
            AssignSetting(key, std::string_view(assignment).substr(equals + 1), settings)) {
      throw RequestError("set " + key, *problem);
    }
  }
}

ParameterValues::ParameterValues() {
  static const std::vector<SettingSpec> kEmpty;
  m_table = &kEmpty;
}

ParameterValues::ParameterValues(const std::vector<SettingSpec>& table) : m_table(&table) {
  for (const SettingSpec& spec : table) m_values.emplace(spec.key, spec.defaultValue);
}

double ParameterValues::Real(std::string_view key) const {
  return std::get<double>(m_values.find(key)->second);
}

std::int64_t ParameterValues::Integer(std::string_view key) const {
  return std::get<std::int64_t>(m_values.find(key)->second);
}

const SettingSpec* ParameterValues::Spec(std::string_view key) const {
  for (const SettingSpec& spec : *m_table) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

std::optional<std::string> ParameterValues::Set(std::string_view key, std::string_view text) {
  const SettingSpec* spec = Spec(key);
  if (spec == nullptr) {
    std::string known;
    for (const SettingSpec& s : *m_table) known += (known.empty() ? "" : ", ") + s.key;
    return "unknown parameter '" + std::string(key) + "' (known: " + known + ")";
  }
  auto parsed = ParseSetting(*spec, text);
  if (const auto* problem = std::get_if<std::string>(&parsed)) return *problem;
  return SetValue(key, std::get<SettingValue>(parsed));
}

std::optional<std::string> ParameterValues::SetValue(std::string_view key,
                                                     const SettingValue& value) {
  const SettingSpec* spec = Spec(key);
  ENGINE_ASSERT(spec != nullptr);
  if (auto problem = CheckSetting(*spec, value)) return problem;
  m_values.find(key)->second = value;
  return std::nullopt;
}

const SettingValue& ParameterValues::Value(std::string_view key) const {
  return m_values.find(key)->second;
}

std::string ParameterValues::Describe() const {
  std::string text;
  for (const SettingSpec& spec : *m_table) {
    const SettingValue& value = m_values.find(spec.key)->second;
    // One added later, at its default, is what ran before it existed: left out, so that the
    // text (files' first lines, a suite's fingerprint) is what it was.
    if (spec.addedLater && value == spec.defaultValue) continue;
    text += (text.empty() ? "" : " ") + spec.key + "=" + FormatSetting(spec, value);
  }
  return text;
}

}  // namespace game
