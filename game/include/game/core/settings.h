// Planner settings as tables: every setting a planner has is declared once, with its type,
// default, bounds or allowed names and a help line, in a block registered next to the planner.
// The scenario loader and writer, the command line, recordings and the editor all read these
// tables, so a planner's settings are spelled out in one place.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace game {

/// A search interval [lower, upper].
struct Bounds {
  double lower = 0.0;
  double upper = 0.0;
  friend bool operator==(const Bounds&, const Bounds&) = default;
};

/// The value of one setting: a real, a whole number, a seed, a named choice or an interval.
using SettingValue = std::variant<double, std::int64_t, std::uint64_t, std::string, Bounds>;

/// What kind of value a setting holds (the index of its SettingValue alternative).
enum class SettingType { Real, Integer, Seed, Choice, Interval };

/// What a setting is to code other than its owner's, which finds it by this, never by its key.
enum class SettingRole {
  None,
  Prediction,  ///< where a planner expects obstacles (game/planners/shared_settings.h)
};

/// One setting: its key within its block (dots nest: "bounds.s" is `bounds: {s: ...}`), type,
/// default, limits and help. Start from RealSetting, IntegerSetting, ... below.
struct SettingSpec {
  std::string key;
  SettingType type = SettingType::Real;
  SettingValue defaultValue;
  double min = -INFINITY;            ///< Real, Integer; Interval: both ends at least this
  double max = INFINITY;             ///< Real, Integer; Interval: both ends at most this
  bool minOpen = false;              ///< Real: the minimum itself is not allowed
  std::vector<std::string> choices;  ///< Choice: the names allowed, the first the default
  std::string help;                  ///< one line for --help and the editor
  std::string flag;                  ///< a command-line option of its own (no "--"), or empty
  SettingRole role = SettingRole::None;
  /// Added after recordings were first made, with a default that keeps what ran before it: a
  /// recording without it ran with its default.
  bool addedLater = false;
};

SettingSpec RealSetting(std::string key, double value, double min, double max, std::string help,
                        std::string flag = "", bool minOpen = false);
SettingSpec IntegerSetting(std::string key, std::int64_t value, std::int64_t min, std::int64_t max,
                           std::string help, std::string flag = "");
SettingSpec SeedSetting(std::string key, std::uint64_t value, std::string help);
SettingSpec ChoiceSetting(std::string key, std::vector<std::string> choices, std::string help,
                          std::string flag = "");
SettingSpec IntervalSetting(std::string key, Bounds value, double limit, std::string help,
                            std::string flag = "");

/// The problem with value for spec (out of bounds, an unknown name, lower > upper), or nullopt.
/// Messages name the setting by its last key ("population must be between 4 and 10000, got 3").
std::optional<std::string> CheckSetting(const SettingSpec& spec, const SettingValue& value);

/// Reads a value from text as a user or a recording writes it (Interval: "LO,HI"); on failure
/// the problem, naming what was expected.
std::variant<SettingValue, std::string> ParseSetting(const SettingSpec& spec,
                                                     std::string_view text);

/// The text ParseSetting reads back to exactly the same value (shortest exact decimals).
std::string FormatSetting(const SettingSpec& spec, const SettingValue& value);

/// What a value of spec is written as, for help: "number", "whole number", "seed", the choices
/// joined by "|", "LO,HI".
std::string SettingTypeName(const SettingSpec& spec);

/// The values spec allows, for help: "[0, 1]", "(0, 2]", "4 to 10000", "ends in [-1e+06, 1e+06]";
/// empty for a seed or a choice (its type name lists the choices).
std::string SettingRange(const SettingSpec& spec);

/// The settings at one place of a scenario's planner section: `planner` itself
/// (`planner.d_min`) or a block under it (`planner.dbug0.population`).
struct SettingsBlock {
  std::string path;  ///< "planner", "planner.bug0", ...
  std::vector<SettingSpec> settings;
  /// Read by every run whatever its planner (the navigation layer's, game/world/navigation.h),
  /// so that every planner's recordings carry it; otherwise read by the planners that list it.
  bool everyPlanner = false;
};

/// Adds a block (at static initialisation, next to the planner that owns it). Returns true so
/// it can initialise a static. Two blocks with one path are a programming error.
bool RegisterSettingsBlock(SettingsBlock block);

/// Every registered block, ordered by path (so `planner` comes first).
std::vector<const SettingsBlock*> SettingsBlocks();

/// The block at path, or nullptr.
const SettingsBlock* FindSettingsBlock(std::string_view path);

/// A setting named by its full key ("planner.dbug0.population"), and its block.
struct SettingRef {
  const SettingsBlock* block = nullptr;
  const SettingSpec* spec = nullptr;
  std::string FullKey() const { return block->path + "." + spec->key; }
};

/// The setting with that full key, or nullopt.
std::optional<SettingRef> FindSetting(std::string_view fullKey);

/// The values of every registered setting: a scenario's planner section. Starts with every
/// default; values are checked against their specs when set.
class PlannerSettings {
 public:
  PlannerSettings();

  /// The value of a setting by full key; the key must name a registered setting of that type.
  double Real(std::string_view fullKey) const;
  std::int64_t Integer(std::string_view fullKey) const;
  std::uint64_t Seed(std::string_view fullKey) const;
  const std::string& Choice(std::string_view fullKey) const;
  Bounds Interval(std::string_view fullKey) const;
  const SettingValue& Value(std::string_view fullKey) const;

  /// Sets a value, or returns its problem (CheckSetting) and leaves the old one.
  std::optional<std::string> Set(std::string_view fullKey, const SettingValue& value);

  friend bool operator==(const PlannerSettings&, const PlannerSettings&) = default;

 private:
  std::map<std::string, SettingValue, std::less<>> m_values;
};

/// Sets the setting named by its full key from text, checked as the scenario loader checks it;
/// returns the problem (no such setting, or the loader's message for the value) and changes
/// nothing then.
std::optional<std::string> AssignSetting(std::string_view fullKey, std::string_view text,
                                         PlannerSettings& settings);

/// Applies `planner.KEY=VALUE` assignments in order. Throws RequestError (parameter `set`, or
/// `set planner.KEY` for a bad key or value).
void ApplyAssignments(const std::vector<std::string>& assignments, PlannerSettings& settings);

/// The values of one table of settings that is not the planner section's (a generator family's
/// parameters, an agent behaviour's): every setting of the table, defaults first.
class ParameterValues {
 public:
  /// The values of an empty table.
  ParameterValues();
  explicit ParameterValues(const std::vector<SettingSpec>& table);
  double Real(std::string_view key) const;
  std::int64_t Integer(std::string_view key) const;
  const SettingValue& Value(std::string_view key) const;
  /// The spec of a key, or nullptr if the table has none.
  const SettingSpec* Spec(std::string_view key) const;
  const std::vector<SettingSpec>& Table() const { return *m_table; }
  /// Sets a value from text (`--set KEY=VALUE`), or returns the problem.
  std::optional<std::string> Set(std::string_view key, std::string_view text);
  /// Sets a value of a key the table has, or returns its problem (CheckSetting).
  std::optional<std::string> SetValue(std::string_view key, const SettingValue& value);
  /// KEY=VALUE for every parameter, in the table's order (for the files' first line), but one
  /// added later that is at its default.
  std::string Describe() const;

  friend bool operator==(const ParameterValues&, const ParameterValues&) = default;

 private:
  const std::vector<SettingSpec>* m_table;
  std::map<std::string, SettingValue, std::less<>> m_values;
};

}  // namespace game
