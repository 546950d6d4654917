// Settings bound to a struct: each row names a key, the struct member it sets, its
// bounds or choices and its help, and takes its default from the struct's own default (as nav2
// declares a parameter where it is used, once). The table registers the block (settings.h), so
// the scenario loader, --set, --help, recordings and the docs read the same rows, and Read fills
// the struct from a scenario's values: no planner looks a setting up by its key.
#pragma once

#include <concepts>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/assert.h"
#include "game/core/settings.h"

namespace game {

/// One row: a setting and how its value sets a struct S.
template <class S>
struct BoundSetting {
  SettingSpec spec;
  std::function<void(S&, const SettingValue&)> apply;  ///< empty: read by its key (a seed)
};

namespace bind {

/// The member a row sets: a pointer to a member of S, or a callable S& -> T& for a nested one.
template <class S, class T, class Member>
concept MemberOf = std::is_invocable_r_v<T&, Member, S&>;

/// The member's value in a default-made S.
template <class S, class T, class Member>
T DefaultOf(Member member) {
  S defaults{};
  return std::invoke(member, defaults);
}

/// A real setting in [min, max] (or (min, max] with minOpen).
template <class S, class Member>
requires MemberOf<S, double, Member> BoundSetting<S> Real(std::string key, Member member,
                                                          double min, double max, std::string help,
                                                          std::string flag = "",
                                                          bool minOpen = false) {
  return {RealSetting(std::move(key), DefaultOf<S, double>(member), min, max, std::move(help),
                      std::move(flag), minOpen),
          [member](S& s, const SettingValue& v) { std::invoke(member, s) = std::get<double>(v); }};
}

/// A whole number in [min, max], set into an int member.
template <class S, class Member>
requires MemberOf<S, int, Member> BoundSetting<S> Integer(std::string key, Member member, int min,
                                                          int max, std::string help,
                                                          std::string flag = "") {
  return {IntegerSetting(std::move(key), DefaultOf<S, int>(member), min, max, std::move(help),
                         std::move(flag)),
          [member](S& s, const SettingValue& v) {
            std::invoke(member, s) = static_cast<int>(std::get<std::int64_t>(v));
          }};
}

/// A seed, set into a std::uint64_t member.
template <class S, class Member>
requires MemberOf<S, std::uint64_t, Member> BoundSetting<S> Seed(std::string key, Member member,
                                                                 std::string help) {
  return {SeedSetting(std::move(key), DefaultOf<S, std::uint64_t>(member), std::move(help)),
          [member](S& s, const SettingValue& v) {
            std::invoke(member, s) = std::get<std::uint64_t>(v);
          }};
}

/// A named choice between values of E (an enum, a bool), each with the name scenarios use; the
/// names are listed in the order given, and the struct's default must be one of them.
template <class S, class E, class Member>
requires MemberOf<S, E, Member> BoundSetting<S> Choice(std::string key, Member member,
                                                       std::vector<std::pair<std::string, E>> names,
                                                       std::string help, std::string flag = "") {
  std::vector<std::string> choices;
  const E byDefault = DefaultOf<S, E>(member);
  const std::string* fallback = nullptr;
  for (const auto& [name, value] : names) {
    choices.push_back(name);
    if (value == byDefault) fallback = &name;
  }
  ENGINE_ASSERT(fallback != nullptr);
  SettingSpec spec =
      ChoiceSetting(std::move(key), std::move(choices), std::move(help), std::move(flag));
  spec.defaultValue = *fallback;
  return {std::move(spec), [member, names](S& s, const SettingValue& v) {
            for (const auto& [name, value] : names) {
              if (name == std::get<std::string>(v)) std::invoke(member, s) = value;
            }
          }};
}

/// An interval [lower, upper] whose ends are both within [-limit, limit], read and set through
/// get and set (an interval is often two members of a struct).
template <class S, class Get, class Set>
BoundSetting<S> Interval(std::string key, Get get, Set set, double limit, std::string help,
                         std::string flag = "") {
  const S defaults{};
  return {IntervalSetting(std::move(key), get(defaults), limit, std::move(help), std::move(flag)),
          [set](S& s, const SettingValue& v) { set(s, std::get<Bounds>(v)); }};
}

/// A setting with no member: read by its full key where it is used (a planner's seed setting,
/// which the run's seed overrides).
template <class S>
BoundSetting<S> ByKey(SettingSpec spec) {
  return {std::move(spec), {}};
}

/// The row of a setting added after recordings or files were first made (SettingSpec::addedLater),
/// whose default keeps what ran before it.
template <class S>
BoundSetting<S> AddedLater(BoundSetting<S> row) {
  row.spec.addedLater = true;
  return row;
}

}  // namespace bind

/// A block of settings bound to the members of S. Made at static initialisation, next to the
/// code that uses S; registers its block there.
template <class S>
class SettingsTable {
 public:
  /// everyPlanner: see SettingsBlock.
  SettingsTable(std::string path, std::vector<BoundSetting<S>> rows, bool everyPlanner = false)
      : m_path(std::move(path)), m_rows(std::move(rows)) {
    SettingsBlock block{m_path, {}, everyPlanner};
    for (const BoundSetting<S>& row : m_rows) block.settings.push_back(row.spec);
    RegisterSettingsBlock(std::move(block));
  }
  /// Sets every bound member of s from values (which hold every registered setting).
  void ReadInto(const PlannerSettings& values, S& s) const {
    for (const BoundSetting<S>& row : m_rows) {
      if (row.apply) row.apply(s, values.Value(m_path + "." + row.spec.key));
    }
  }
  /// S with every bound member from values, the others at their defaults.
  S Read(const PlannerSettings& values) const {
    S s{};
    ReadInto(values, s);
    return s;
  }
  const std::string& Path() const { return m_path; }

 private:
  std::string m_path;
  std::vector<BoundSetting<S>> m_rows;
};

/// A table of parameters bound to the members of S, for what keeps its values in a
/// ParameterValues (a generator family's parameters, an agent behaviour's): its specs go into the
/// descriptor, and Read gives S from the values.
template <class S>
class ParameterTable {
 public:
  explicit ParameterTable(std::vector<BoundSetting<S>> rows) : m_rows(std::move(rows)) {
    for (const BoundSetting<S>& row : m_rows) m_specs.push_back(row.spec);
  }
  /// The specs, for the descriptor's `parameters`.
  const std::vector<SettingSpec>& Specs() const { return m_specs; }
  /// S with every bound member from values (made from Specs()).
  S Read(const ParameterValues& values) const {
    S s{};
    for (const BoundSetting<S>& row : m_rows) {
      if (row.apply) row.apply(s, values.Value(row.spec.key));
    }
    return s;
  }

 private:
  std::vector<BoundSetting<S>> m_rows;
  std::vector<SettingSpec> m_specs;
};

}  // namespace game
