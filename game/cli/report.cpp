// How the CLI prints runs and experiments.
#include "report.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "engine/csv.h"
#include "engine/decimal.h"
#include "engine/printable.h"
#include "game/eval/confidence_intervals.h"
#include "game/planners/planner.h"

namespace cli {

namespace {

// JSON has no infinity or NaN: a value that is not finite is reported as null.
nlohmann::ordered_json NumberOrNull(std::optional<double> value) {
  if (!value || !std::isfinite(*value)) return nullptr;
  return *value;
}

// digits < 0 asks for scientific notation, for values spanning many magnitudes.
std::string Fixed(double value, int digits) { return engine::FixedDigits(value, digits); }

// Round-trip exact, as runs.csv has always been written; empty where not defined.
std::string Exact(std::optional<double> value) {
  if (!value || !std::isfinite(*value)) return "";
  return engine::SeventeenDigits(*value);
}

// One column of the reports: a per-run value with its key (runs.csv, JSON, summary.json),
// its table heading and digits. Every report is made from this one table.
struct Column {
  enum class Kind {
    Label,  ///< text: in runs.csv and JSON, not in tables or statistics
    Id,     ///< a whole number that names a run (its seed): likewise
    Flag,   ///< true / false
    Count,  ///< a whole number
    Real,   ///< a measurement, possibly undefined
  };
  const char* key;
  const char* heading;  ///< nullptr: not in the per-planner tables
  Kind kind;
  int digits;
  bool optimisingOnly = false;  ///< in JSON and tables only for planners that optimise
  // The value: text for Label, 0/1 for Flag, the number otherwise (nullopt: undefined).
  std::function<std::optional<double>(const game::ExperimentRun&)> number = {};
  std::function<std::string(const game::ExperimentRun&)> text = {};
};

const std::vector<Column>& AllColumns() {
  using K = Column::Kind;
  auto build = [] {
    std::vector<Column> columns = {
        {"planner", nullptr, K::Label, 0, false, {}, [](const auto& r) { return r.planner; }},
        {"seed", nullptr, K::Id, 0, false,
         [](const game::ExperimentRun& r) -> std::optional<double> {
           return static_cast<double>(r.seed);
         },
         [](const auto& r) { return std::to_string(r.seed); }},
    };
    for (const game::RunMetricColumn& metric : game::RunMetricColumns()) {
      using M = game::RunMetricColumn::Kind;
      const auto value = metric.value;
      const K kind = metric.kind == M::Flag    ? K::Flag
                     : metric.kind == M::Count ? K::Count
                     : metric.kind == M::Name  ? K::Label
                                               : K::Real;
      Column column{metric.key, metric.heading, kind, metric.digits, metric.optimisingOnly};
      if (kind == K::Label) {
        column.text = [value](const game::ExperimentRun& r) {
          return std::get<std::string>(value(r.result.metrics));
        };
      } else {
        column.number = [value](const game::ExperimentRun& r) -> std::optional<double> {
          const game::RunMetricValue v = value(r.result.metrics);
          if (const auto* flag = std::get_if<bool>(&v)) return *flag ? 1.0 : 0.0;
          if (const auto* count = std::get_if<std::uint64_t>(&v))
            return static_cast<double>(*count);
          if (const auto* number = std::get_if<double>(&v)) return *number;
          return std::nullopt;
        };
      }
      columns.push_back(std::move(column));
    }
    columns.push_back(
        {"exec_time_s", "Execution time (s)", K::Real, 4, false,
         [](const game::ExperimentRun& r) -> std::optional<double> { return r.result.execTime; }});
    return columns;
  };
  static const std::vector<Column> columns = build();
  return columns;
}

const Column& ColumnNamed(std::string_view key) {
  for (const auto& column : AllColumns()) {
    if (key == column.key) return column;
  }
  throw std::logic_error("no column " + std::string(key));
}

bool Numeric(const Column& column) {
  return column.kind == Column::Kind::Count || column.kind == Column::Kind::Real;
}

std::vector<Column> TableColumns(bool optimises) {
  std::vector<Column> columns;
  for (const auto& column : AllColumns()) {
    if (column.heading != nullptr && (optimises || !column.optimisingOnly)) {
      columns.push_back(column);
    }
  }
  return columns;
}

// A cell of runs.csv: exact, so CSVs from different job counts compare byte for byte.
std::string CsvCell(const Column& column, const game::ExperimentRun& run) {
  switch (column.kind) {
    case Column::Kind::Label:
    case Column::Kind::Id:
      return column.text(run);
    case Column::Kind::Flag:
      return *column.number(run) != 0.0 ? "true" : "false";
    case Column::Kind::Count:
      return std::to_string(static_cast<std::uint64_t>(*column.number(run)));
    case Column::Kind::Real:
      return Exact(column.number(run));
  }
  return {};
}

nlohmann::ordered_json JsonCell(const Column& column, const game::ExperimentRun& run) {
  switch (column.kind) {
    case Column::Kind::Label:
      return column.text(run);
    case Column::Kind::Id:
      return run.seed;
    case Column::Kind::Flag:
      return *column.number(run) != 0.0;
    case Column::Kind::Count:
      return static_cast<std::uint64_t>(*column.number(run));
    case Column::Kind::Real:
      return NumberOrNull(column.number(run));
  }
  return nullptr;
}

std::vector<const game::ExperimentRun*> RunsOf(const std::string& planner,
                                               const std::vector<game::ExperimentRun>& runs) {
  std::vector<const game::ExperimentRun*> selected;
  for (const auto& run : runs) {
    if (run.planner == planner) selected.push_back(&run);
  }
  return selected;
}

// How runs ended: reached, never touched at a tick (the paper's reading), never touched at
// any moment, and each outcome.
struct OutcomeCounts {
  std::size_t reached = 0, freeAtTicks = 0, collisionFree = 0;
  std::vector<std::size_t> outcomes = std::vector<std::size_t>(game::OutcomeNames().size(), 0);
};

OutcomeCounts CountOutcomes(const std::vector<const game::ExperimentRun*>& runs) {
  OutcomeCounts counts;
  for (const auto* run : runs) {
    const game::RunMetrics& m = run->result.metrics;
    counts.reached += m.reached ? 1 : 0;
    counts.freeAtTicks += m.collisionTicks == 0 ? 1 : 0;
    counts.collisionFree += m.CollisionFree() ? 1 : 0;
    ++counts.outcomes[static_cast<std::size_t>(m.Result())];
  }
  return counts;
}

game::Statistics ColumnStatistics(const Column& column,
                                  const std::vector<const game::ExperimentRun*>& runs) {
  std::vector<double> values;
  for (const auto* run : runs) {
    if (const auto value = column.number(*run); value && std::isfinite(*value)) {
      values.push_back(*value);
    }
  }
  return game::Summarise(values);
}

// Over many scenes, what the field reports: each outcome's rate with its Wilson 95 % interval,
// and the mean time to goal of the successes with its bootstrap 95 % interval (seeded with the
// planner's place in the table, from 1, so a report made again is the same).
std::string RatesTable(const std::vector<std::string>& planners,
                       const std::vector<game::ExperimentRun>& runs) {
  std::ostringstream out;
  out << "### Rates (95 % intervals: Wilson for rates, bootstrap for the mean)\n\n"
      << "| Planner | Episodes | Success (%) | Collision (%) | Timeout (%) | Time to goal (s) |\n"
      << "|---|---|---|---|---|---|\n";
  const auto percent = [](std::size_t k, std::size_t n) {
    const game::Interval interval = game::WilsonInterval(k, n);
    return Fixed(100.0 * static_cast<double>(k) / static_cast<double>(n), 1) + " [" +
           Fixed(100.0 * interval.lower, 1) + ", " + Fixed(100.0 * interval.upper, 1) + "]";
  };
  for (std::size_t p = 0; p < planners.size(); ++p) {
    const std::string& planner = planners[p];
    const auto selected = RunsOf(planner, runs);
    if (selected.empty()) continue;
    const OutcomeCounts counts = CountOutcomes(selected);
    std::vector<double> times;
    for (const auto* run : selected) {
      const game::RunMetrics& m = run->result.metrics;
      if (m.Result() == game::Outcome::Success) times.push_back(*m.arrivalTime);
    }
    std::string time = "-";
    if (!times.empty()) {
      const game::Interval interval = game::BootstrapMeanInterval(times, p + 1);
      time = Fixed(game::Summarise(times).mean, 2) + " [" + Fixed(interval.lower, 2) + ", " +
             Fixed(interval.upper, 2) + "]";
    }
    out << "| " << planner << " | " << selected.size() << " | "
        << percent(counts.outcomes[0], selected.size()) << " | "
        << percent(counts.outcomes[1], selected.size()) << " | "
        << percent(counts.outcomes[2], selected.size()) << " | " << time << " |\n";
  }
  return out.str();
}

std::string Cell(std::optional<double> value, int digits) {
  return value && std::isfinite(*value) ? Fixed(*value, digits) : "-";
}

}  // namespace

nlohmann::ordered_json RunJson(const std::string& planner, std::uint64_t seed,
                               const game::RunResult& result) {
  const game::ExperimentRun run{planner, 0, 0, seed, result};
  nlohmann::ordered_json json;
  for (const Column& column : AllColumns()) {
    if (column.optimisingOnly && !game::PlannerOptimises(planner)) continue;
    json[column.key] = JsonCell(column, run);
  }
  return json;
}

std::string RunJsonKeys() {
  std::string keys;
  for (const Column& column : AllColumns()) {
    if (!column.optimisingOnly) keys += (keys.empty() ? "" : ", ") + std::string(column.key);
  }
  return keys;
}

std::string RunSummary(const std::string& scenarioName, const std::string& planner,
                       std::uint64_t seed, const game::RunResult& result) {
  const game::RunMetrics& m = result.metrics;
  std::ostringstream out;
  out << "scenario        " << engine::Printable(scenarioName) << "\n";
  out << "planner         " << planner;
  if (game::PlannerOptimises(planner)) out << " (seed " << seed << ")";
  out << "\n";
  if (m.reached) {
    out << "reached goal    yes, at t = " << Fixed(*m.arrivalTime, 2) << " s\n";
  } else if (m.noPath) {
    out << "reached goal    no (no path: " << result.noPath << ")\n";
  } else {
    out << "reached goal    no (time limit after " << m.ticks << " ticks)\n";
  }
  out << "path length     " << Fixed(m.pathLength, 4) << " m\n";
  out << "collisions      " << m.collisionTicks << " ticks in contact, " << m.collisionEvents
      << " separate contacts\n";
  if (const auto speed = m.Speed()) out << "speed           " << Fixed(*speed, 4) << " m/s\n";
  if (std::isfinite(m.minClearance)) {
    out << "min clearance   " << Fixed(m.minClearance, 4) << " m (surface to surface)\n";
  }
  // The swept check's gaps can be micrometres: three significant digits, not four decimals.
  out << "between ticks   " << m.sweptContactEvents
      << (m.sweptContactEvents == 1 ? " contact" : " contacts");
  if (std::isfinite(m.minClearanceSwept)) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", m.minClearanceSwept);
    out << ", min clearance " << text << " m";
  }
  out << " (every moment, robot and obstacles moving linearly)\n";
  out << "outcome         " << game::OutcomeNames()[static_cast<int>(m.Result())] << "\n";
  out << "ticks           " << m.ticks << "\n";
  if (game::PlannerOptimises(planner)) out << "optimisations   " << m.optimisations << " ticks\n";
  if (!result.planningTimes.empty()) {
    double total = 0.0;
    for (const double t : result.planningTimes) total += t;
    out << "global plans    " << result.planningTimes.size() << ", "
        << Fixed(1e3 * total / static_cast<double>(result.planningTimes.size()), 3)
        << " ms each on average\n";
  }
  out << "execution time  " << Fixed(result.execTime, 4) << " s (planning + simulation)\n";
  return out.str();
}

std::string ExperimentTables(const std::vector<std::string>& planners,
                             const std::vector<game::ExperimentRun>& runs, std::size_t scenes) {
  std::ostringstream out;
  for (const auto& planner : scenes == 1 ? planners : std::vector<std::string>{}) {
    const auto selected = RunsOf(planner, runs);
    const auto columns = TableColumns(game::PlannerOptimises(planner));
    out << "### " << planner << " (" << selected.size() << " runs)\n\n| Run |";
    for (const auto& column : columns) out << " " << column.heading << " |";
    out << "\n|---|";
    for (std::size_t i = 0; i < columns.size(); ++i) out << "---|";
    out << "\n";
    for (const auto* run : selected) {
      out << "| " << run->index + 1 << " |";
      for (const auto& column : columns) {
        out << " " << Cell(column.number(*run), column.digits) << " |";
      }
      out << "\n";
    }
    std::vector<game::Statistics> stats;
    for (const auto& column : columns) stats.push_back(ColumnStatistics(column, selected));
    const std::pair<const char*, double game::Statistics::*> rows[] = {
        {"Mean", &game::Statistics::mean},
        {"Std.", &game::Statistics::std},
        {"Max.", &game::Statistics::max},
        {"Min.", &game::Statistics::min}};
    for (const auto& [name, field] : rows) {
      out << "| " << name << " |";
      for (std::size_t c = 0; c < columns.size(); ++c) {
        // Spread needs one more digit than the values to be readable.
        int digits = columns[c].digits;
        if (digits >= 0) digits = std::max(digits + (field == &game::Statistics::std ? 1 : 0), 2);
        out << " " << (stats[c].count == 0 ? "-" : Fixed(stats[c].*field, digits)) << " |";
      }
      out << "\n";
    }
    out << "\n";
  }

  out << "### Comparison (mean ± std. over runs";
  if (scenes > 1) out << ", " << scenes << " scenes";
  out << ")\n\n"
      << "| Planner | Reached | Collision-free at ticks | Collision-free | Success / collision / "
         "timeout | Path length (m) | Collisions (ticks) | Arrival time (s) | Speed (m/s) | "
         "Execution time (s) |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& planner : planners) {
    const auto selected = RunsOf(planner, runs);
    const OutcomeCounts counts = CountOutcomes(selected);
    auto meanStd = [&](const char* key, int digits) {
      const auto s = ColumnStatistics(ColumnNamed(key), selected);
      return s.count == 0 ? std::string("-") : Fixed(s.mean, digits) + " ± " + Fixed(s.std, digits);
    };
    std::string of = "/";  // (not "/" + ...: g++ 12 warns wrongly on that, bug 105329)
    of += std::to_string(selected.size());
    out << "| " << planner << " | " << counts.reached << of << " | " << counts.freeAtTicks << of
        << " | " << counts.collisionFree << of << " | " << counts.outcomes[0] << " / "
        << counts.outcomes[1] << " / " << counts.outcomes[2] << " | " << meanStd("path_length_m", 4)
        << " | " << meanStd("collision_ticks", 1) << " | " << meanStd("arrival_time_s", 3) << " | "
        << meanStd("speed_mps", 4) << " | " << meanStd("exec_time_s", 4) << " |\n";
  }
  if (scenes > 1) out << "\n" << RatesTable(planners, runs);
  return out.str();
}

std::string RunsCsv(const std::vector<game::ExperimentRun>& runs,
                    const std::vector<std::string>& scenes) {
  std::ostringstream out;
  const auto& columns = AllColumns();
  const bool named = scenes.size() > 1;
  if (named) out << "scenario,";
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c].key;
  out << "\n";
  for (const auto& run : runs) {
    if (named) out << engine::CsvField(scenes[run.scene]) << ",";
    for (std::size_t c = 0; c < columns.size(); ++c) {
      out << (c ? "," : "") << CsvCell(columns[c], run);
    }
    out << "\n";
  }
  return out.str();
}

nlohmann::ordered_json SummaryJson(const std::vector<std::string>& scenarios,
                                   const game::ExperimentPlan& plan,
                                   const std::vector<game::ExperimentRun>& runs) {
  nlohmann::ordered_json json;
  if (scenarios.size() == 1) {
    json["scenario"] = scenarios.front();
  } else {
    json["scenarios"] = scenarios;
  }
  json[scenarios.size() == 1 ? "runs_per_planner" : "runs_per_scene"] = plan.runs;
  json["seed_base"] = plan.seedBase;
  json["planners"] = nlohmann::ordered_json::object();
  for (const auto& planner : plan.planners) {
    const auto selected = RunsOf(planner, runs);
    nlohmann::ordered_json entry;
    entry["runs"] = selected.size();
    const OutcomeCounts counts = CountOutcomes(selected);
    entry["reached"] = counts.reached;
    entry["collision_free_at_ticks"] = counts.freeAtTicks;
    entry["collision_free"] = counts.collisionFree;
    entry["outcomes"] = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < counts.outcomes.size(); ++i) {
      entry["outcomes"][game::OutcomeNames()[i]] = counts.outcomes[i];
    }
    for (const auto& column : AllColumns()) {
      if (!Numeric(column)) continue;
      const auto stats = ColumnStatistics(column, selected);
      entry[column.key] = {{"count", stats.count},
                           {"mean", stats.mean},
                           {"std", stats.std},
                           {"max", stats.max},
                           {"min", stats.min}};
    }
    json["planners"][planner] = std::move(entry);
  }
  return json;
}

}  // namespace cli
