// Recording rows and replaying them.
#include "game/io/recorder.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string_view>

#include "engine/decimal.h"
#include "engine/elementary.h"
#include "engine/input_error.h"
#include "game/planners/planner_settings.h"
#include "game/scenario/scenario_writer.h"

namespace game {

namespace {

constexpr const char* kFormatName = "dbugsim recording";

}  // namespace

CommandColumns CommandColumnsOf(RobotModel model) {
  if (model == RobotModel::Holonomic) {
    return {"vx_mps", "vy_mps", "vx_applied_mps", "vy_applied_mps"};
  }
  return {"v_mps", "omega_radps", "v_applied_mps", "omega_applied_radps"};
}

std::string OtherRobotPrefix(std::size_t k) { return "robot" + std::to_string(k + 1) + "_"; }

std::string PresenceField(std::size_t k) { return "obstacle" + std::to_string(k + 1) + "_present"; }

std::string PlanKey(std::size_t k) { return "plan" + std::to_string(k + 1); }

std::string FormatPlan(const PlannedPath& plan) {
  std::string text = std::to_string(plan.tick);
  for (const engine::Vec2 p : plan.path) {
    text.append(" ").append(engine::ShortestDecimal(p.x));
    text.append(" ").append(engine::ShortestDecimal(p.y));
  }
  return text;
}

std::optional<PlannedPath> ParsePlan(std::string_view text) {
  std::vector<double> numbers;
  PlannedPath plan;
  std::size_t at = 0;
  bool first = true;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find(' ', at), text.size());
    const std::string_view word = text.substr(at, end - at);
    if (first) {
      if (std::from_chars(word.data(), word.data() + word.size(), plan.tick).ec != std::errc()) {
        return std::nullopt;
      }
      first = false;
    } else {
      double value = 0.0;
      const auto parsed = std::from_chars(word.data(), word.data() + word.size(), value);
      if (parsed.ec != std::errc() || parsed.ptr != word.data() + word.size() ||
          !std::isfinite(value)) {
        return std::nullopt;
      }
      numbers.push_back(value);
    }
    at = end + 1;
  }
  if (first || numbers.size() % 2 != 0 || numbers.size() < 4) return std::nullopt;
  for (std::size_t k = 0; k < numbers.size(); k += 2)
    plan.path.push_back({numbers[k], numbers[k + 1]});
  return plan;
}

std::vector<engine::Field> RecordingFields(const PlannerDescriptor& planner,
                                           const Scenario& scenario) {
  const std::size_t obstacles = scenario.obstacles.size();
  using engine::FieldType;
  const RobotModel model = scenario.robot.model;
  const CommandColumns command = CommandColumnsOf(model);
  std::vector<engine::Field> fields = {
      {"tick", FieldType::I64},         {"time_s", FieldType::F64},
      {"x_m", FieldType::F64},          {"y_m", FieldType::F64},
      {"theta_rad", FieldType::F64},    {command.first, FieldType::F64},
      {command.second, FieldType::F64},
  };
  // Without limits the applied twist is the commanded one: no columns for it (and recordings
  // of the paper's robot keep the layout they always had).
  if (scenario.robot.limits.Any()) {
    fields.push_back({command.firstApplied, FieldType::F64});
    fields.push_back({command.secondApplied, FieldType::F64});
  }
  // Only the differential drive robot has wheels.
  if (model == RobotModel::DifferentialDrive) {
    fields.push_back({"wheel_left_radps", FieldType::F64});
    fields.push_back({"wheel_right_radps", FieldType::F64});
  }
  for (const RecordedValue& value : planner.values) fields.push_back({value.name, value.type});
  // With a global planner: the sub-goal the brain was given in each state, and how many plans
  // have found a path so far (a replan is where it grows).
  if (NavigationConfigFrom(scenario.planner).On()) {
    fields.push_back({"subgoal_x_m", FieldType::F64});
    fields.push_back({"subgoal_y_m", FieldType::F64});
    fields.push_back({"plans", FieldType::I64});
  }
  fields.push_back({"d_obs_m", FieldType::F64});
  fields.push_back({"theta_obs_rad", FieldType::F64});
  for (std::size_t k = 1; k <= obstacles; ++k) {
    const std::string prefix = "obstacle" + std::to_string(k) + "_";
    fields.push_back({prefix + "x_m", FieldType::F64});
    fields.push_back({prefix + "y_m", FieldType::F64});
    fields.push_back({prefix + "theta_rad", FieldType::F64});
    // Whether one that is not always there (a recorded person) is, in each state.
    if (scenario.obstacles[k - 1].motion.Comes()) {
      fields.push_back({PresenceField(k - 1), FieldType::I64});
    }
  }
  for (std::size_t k = 1; k <= obstacles; ++k) {
    fields.push_back({"contact" + std::to_string(k), FieldType::I64});
  }
  if (scenario.map) fields.push_back({"contact_map", FieldType::I64});
  // The lidar's ranges, beam by beam (LidarSpec::Angle), as the robot saw them in each state.
  if (const auto& lidar = scenario.robot.lidar) {
    for (int i = 1; i <= lidar->beams; ++i) {
      fields.push_back({"lidar" + std::to_string(i) + "_m", FieldType::F64});
    }
  }
  // The other robots: each one's pose and the twist it applied.
  for (std::size_t k = 1; k <= scenario.otherRobots.size(); ++k) {
    const std::string prefix = OtherRobotPrefix(k);
    const CommandColumns its = CommandColumnsOf(scenario.otherRobots[k - 1].robot.model);
    for (const char* name : {"x_m", "y_m", "theta_rad", its.first, its.second}) {
      fields.push_back({prefix + name, FieldType::F64});
    }
  }
  return fields;
}

std::vector<engine::Value> StateRow(const PlannerDescriptor& planner, Simulation& simulation,
                                    engine::Entity robot) {
  using engine::Value;
  const RobotState& state = simulation.Robot(robot);
  const bool initial = simulation.TickCount() == 0;
  const BrainDecision none;
  const BrainDecision& decision = initial ? none : state.decision;
  const WheelSpeeds wheels = initial ? WheelSpeeds{} : state.wheels;
  const Perception sensed = initial ? Perception{} : state.nearest;
  std::vector<Value> row = {
      Value::I64(static_cast<std::int64_t>(simulation.TickCount())),
      Value::F64(simulation.Time()),
      Value::F64(state.pose.x),
      Value::F64(state.pose.y),
      Value::F64(state.pose.theta),
  };
  const RobotModel model = state.spec.model;
  const auto pair = [&](const Twist& twist) {
    for (const double value : CommandPair(model, twist)) row.push_back(Value::F64(value));
  };
  pair(decision.twist);
  if (state.spec.limits.Any()) pair(initial ? Twist{} : state.applied);
  if (model == RobotModel::DifferentialDrive) {
    row.push_back(Value::F64(wheels.left));
    row.push_back(Value::F64(wheels.right));
  }
  // Before the first command (row 0) every planner value is zero.
  const auto values = decision.values.View();
  for (std::size_t i = 0; i < planner.values.size(); ++i) {
    row.push_back(i < values.size() ? values[i] : Value{});
  }
  if (const Navigator* navigator = simulation.NavigatorOf(robot)) {
    const engine::Vec2 subGoal = state.subGoal.value_or(state.goal.position);
    row.push_back(Value::F64(subGoal.x));
    row.push_back(Value::F64(subGoal.y));
    row.push_back(Value::I64(static_cast<std::int64_t>(navigator->Plans())));
  }
  row.push_back(Value::F64(sensed.distance));
  row.push_back(Value::F64(sensed.bearing));
  const auto obstacles = simulation.ObstaclePoses();
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const engine::Pose2& pose = obstacles[k];
    row.push_back(Value::F64(pose.x));
    row.push_back(Value::F64(pose.y));
    row.push_back(Value::F64(pose.theta));
    const ObstacleState& obstacle = simulation.Obstacle(k);
    if (obstacle.motion.Comes()) row.push_back(Value::I64(obstacle.present ? 1 : 0));
  }
  std::vector<std::int64_t> contacts(obstacles.size() + (simulation.HasMap() ? 1 : 0), 0);
  for (const std::size_t k : simulation.ObstaclesTouching(robot)) contacts[k] = 1;
  for (const std::int64_t contact : contacts) row.push_back(Value::I64(contact));
  for (const double range : state.scan) row.push_back(Value::F64(range));
  for (std::size_t k = 1; k < simulation.Robots().size(); ++k) {
    const RobotState& other = simulation.Robot(simulation.Robots()[k]);
    const auto [first, second] = CommandPair(other.spec.model, initial ? Twist{} : other.applied);
    for (const double value : {other.pose.x, other.pose.y, other.pose.theta, first, second}) {
      row.push_back(Value::F64(value));
    }
  }
  return row;
}

std::string EmbeddedScenarioText(const Scenario& scenario) {
  const std::string written = ScenarioToYaml(scenario);
  // The file names its map relative to its own folder, which a recording does not have; the
  // written scene names the map as resolved.
  if (!scenario.sourceText.empty() && !scenario.map) {
    try {
      LoadOptions options;
      options.unlimitedWork = true;  // it loaded once already
      if (ScenarioToYaml(ParseScenario(scenario.sourceText, scenario.path, options)) == written) {
        return scenario.sourceText;
      }
    } catch (const engine::InputError&) {
      // The text no longer describes a valid scene: the written one is what ran.
    }
  }
  return written;
}

engine::RecordingHeader MakeRecordingHeader(const Scenario& scenario, const std::string& planner,
                                            std::uint64_t seed) {
  engine::RecordingHeader header;
  header.metadata = {
      {"format", kFormatName},
      {"program_version", DBUGSIM_VERSION},
      {"elementary_functions", engine::kElementaryFunctions},
      {"scenario_path", scenario.path},
      {"scenario_name", scenario.name},
      {"scenario_text", EmbeddedScenarioText(scenario)},
      {"planner", planner},
      {"seed", std::to_string(seed)},
  };
  if (scenario.map) {
    // The embedded scenario names the map's file; its checksum says if the file a replay
    // finds there is the one that ran.
    char crc[16];
    std::snprintf(crc, sizeof crc, "%08x", static_cast<unsigned>(scenario.map->loaded.crc32));
    header.metadata.push_back({"map_crc32", crc});
  }
  const PlannerDescriptor& descriptor = PlannerOf(planner);
  for (auto& entry : EncodePlannerSettings(descriptor, scenario.planner)) {
    header.metadata.push_back(std::move(entry));
  }
  header.fields = RecordingFields(descriptor, scenario);
  return header;
}

namespace {

engine::Metadata MetricsSummary(const RunMetrics& m) {
  engine::Metadata summary;
  for (const RunMetricColumn& column : RunMetricColumns()) {
    const RunMetricValue value = column.value(m);
    std::string text;
    if (const auto* flag = std::get_if<bool>(&value)) text = *flag ? "true" : "false";
    if (const auto* count = std::get_if<std::uint64_t>(&value)) text = std::to_string(*count);
    if (const auto* number = std::get_if<double>(&value)) {
      text = FormatValue({"", engine::FieldType::F64}, engine::Value::F64(*number));
    }
    if (const auto* name = std::get_if<std::string>(&value)) text = *name;
    summary.push_back({column.key, std::move(text)});
  }
  return summary;
}

}  // namespace

engine::Metadata SummaryOf(const RunResult& result) {
  engine::Metadata summary = MetricsSummary(result.metrics);
  summary.push_back({"exec_time_s", FormatValue({"", engine::FieldType::F64},
                                                engine::Value::F64(result.execTime))});
  for (std::size_t k = 0; k < result.others.size(); ++k) {
    const std::string prefix = OtherRobotPrefix(k + 1);
    for (auto& [key, value] : MetricsSummary(result.others[k])) {
      summary.push_back({prefix + key, std::move(value)});
    }
  }
  for (std::size_t k = 0; k < result.plans.size(); ++k) {
    summary.push_back({PlanKey(k), FormatPlan(result.plans[k])});
  }
  return summary;
}

ReplaySource ReplaySourceOf(const engine::Recording& recording, const std::string& file,
                            const LoadOptions& options) {
  const auto& metadata = recording.header.metadata;
  auto require = [&](const char* key) {
    const auto value = engine::Lookup(metadata, key);
    if (!value) throw engine::InputError(file, 0, 0, std::string("recording lacks ") + key);
    return *value;
  };
  if (require("format") != kFormatName) {
    throw engine::InputError(file, 0, 0, "not a dbugsim run recording");
  }
  // Errors in the embedded scenario name it as part of the recording.
  ReplaySource source{
      ParseScenario(require("scenario_text"), file + " (embedded scenario)", options),
      require("planner"), 0};
  const std::string seed = require("seed");
  const auto [end, error] = std::from_chars(seed.data(), seed.data() + seed.size(), source.seed);
  if (error != std::errc() || end != seed.data() + seed.size()) {
    throw engine::InputError(file, 0, 0, "bad seed '" + seed + "'");
  }
  const PlannerDescriptor* descriptor = FindPlanner(source.planner);
  if (descriptor == nullptr) {
    throw engine::InputError(file, 0, 0, "unknown planner '" + source.planner + "'");
  }
  DecodePlannerSettings(metadata, file, *descriptor, source.scenario.planner);
  return source;
}

std::optional<engine::InputError> CheckRunRows(const engine::Recording& recording,
                                               const std::string& file) {
  const auto& fields = recording.header.fields;
  if (fields.empty() || fields[0].name != "tick" || fields[0].type != engine::FieldType::I64) {
    return engine::InputError(file, 0, 0, "not a dbugsim run recording (no tick column)");
  }
  for (std::size_t row = 0; row < recording.RowCount(); ++row) {
    const std::int64_t tick = recording.Row(row)[0].AsI64();
    if (tick != static_cast<std::int64_t>(row)) {
      return engine::InputError(file, 0, 0,
                                "row " + std::to_string(row) + " holds tick " +
                                    std::to_string(tick) + ", expected " + std::to_string(row) +
                                    " (rows missing, repeated or out of order)");
    }
  }
  if (recording.summary) {
    // The run lasts as long as its longest-driven robot (robotK_ticks for those after the
    // first).
    const auto ticks = engine::Lookup(*recording.summary, "ticks");
    std::uint64_t count = 0;
    bool read =
        ticks.has_value() &&
        std::from_chars(ticks->data(), ticks->data() + ticks->size(), count).ec == std::errc();
    std::string said = ticks.value_or("?");
    for (const auto& [key, value] : *recording.summary) {
      if (!key.starts_with("robot") || !key.ends_with("_ticks")) continue;
      std::uint64_t other = 0;
      read = read &&
             std::from_chars(value.data(), value.data() + value.size(), other).ec == std::errc();
      if (other > count) said = value;
      count = std::max(count, other);
    }
    if (!read || count + 1 != recording.RowCount()) {
      return engine::InputError(file, 0, 0,
                                "the summary says " + said + " ticks but the recording holds " +
                                    std::to_string(recording.RowCount()) +
                                    " states (rows missing or repeated)");
    }
  }
  return std::nullopt;
}

engine::RecordingRead ReadRunRecording(const std::filesystem::path& path) {
  engine::RecordingRead read = engine::ReadRecording(path);
  // Rows read before a problem are checked too: --partial uses them.
  if (!read.problem || read.truncated) {
    if (auto problem = CheckRunRows(read.recording, path.string())) {
      if (!read.problem || !read.recording.header.fields.empty()) {
        read.problem = std::move(problem);
        read.truncated = false;
      }
    }
  }
  return read;
}

Replayed Resimulate(const ReplaySource& source, const StateObserver& observe) {
  const PlannerDescriptor& planner = PlannerOf(source.planner);
  Replayed again{{RecordingFields(planner, source.scenario), {}}, {}};
  again.result =
      RunScenario(source.scenario, source.planner, source.seed,
                  [&](Simulation& simulation, engine::Entity robot) {
                    const auto row = StateRow(planner, simulation, robot);
                    again.rows.values.insert(again.rows.values.end(), row.begin(), row.end());
                    if (observe) observe(simulation, robot);
                  });
  return again;
}

namespace {

// Summary entries that came with the swept check (recordings made before it lack them).
bool IsSweptSummaryKey(std::string_view key) {
  for (const RunMetricColumn& column : RunMetricColumns()) {
    if (column.sweptCheck && key == column.key) return true;
  }
  return false;
}

// The first difference between two key-value lists, skipping the keys ignored says.
std::optional<Mismatch> FirstMetadataMismatch(
    const engine::Metadata& recorded, const engine::Metadata& replayed, const std::string& place,
    const std::function<bool(std::string_view key)>& ignored) {
  auto kept = [&](const engine::Metadata& metadata) {
    engine::Metadata out;
    for (const auto& entry : metadata) {
      if (!ignored(entry.first)) out.push_back(entry);
    }
    return out;
  };
  const engine::Metadata a = kept(recorded);
  const engine::Metadata b = kept(replayed);
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    if (i >= a.size()) return Mismatch{place, b[i].first, "(missing)", b[i].second};
    if (i >= b.size()) return Mismatch{place, a[i].first, a[i].second, "(none)"};
    if (a[i].first != b[i].first) {
      return Mismatch{place, "entry " + std::to_string(i + 1), a[i].first, b[i].first};
    }
    if (a[i].second != b[i].second) return Mismatch{place, a[i].first, a[i].second, b[i].second};
  }
  return std::nullopt;
}

}  // namespace

std::optional<Mismatch> FirstMismatch(const engine::Recording& recording,
                                      const ReplaySource& source, const Replayed& again) {
  // A recording made with other elementary functions (glibc's libm, before engine/elementary.h)
  // drifts from its replay in the last bits: say why rather than name the first tick that does.
  const auto functions = engine::Lookup(recording.header.metadata, "elementary_functions");
  if (functions != engine::kElementaryFunctions) {
    return Mismatch{"header", "elementary_functions",
                    functions.value_or("(none: glibc's libm, a recording of an earlier dbugsim)"),
                    engine::kElementaryFunctions};
  }
  const engine::RecordingHeader header =
      MakeRecordingHeader(source.scenario, source.planner, source.seed);
  // scenario_path says only where the scenario was read from; a format-1 recording also holds
  // the settings of planners that did not run.
  const PlannerDescriptor& planner = PlannerOf(source.planner);
  if (auto mismatch = FirstMetadataMismatch(
          recording.header.metadata, header.metadata, "header", [&](std::string_view key) {
            return key == "scenario_path" || IsOtherPlannersSetting(key, planner);
          })) {
    return mismatch;
  }
  const auto& fields = recording.header.fields;
  if (fields != again.rows.fields) {
    return Mismatch{"header", "fields", std::to_string(fields.size()) + " fields",
                    std::to_string(again.rows.fields.size()) + " fields"};
  }
  const std::vector<engine::Value>& replayed = again.rows.values;
  const std::size_t width = fields.size();
  const std::size_t rows = std::min(recording.values.size(), replayed.size()) / width;
  for (std::size_t row = 0; row < rows; ++row) {
    for (std::size_t f = 0; f < width; ++f) {
      const engine::Value recorded = recording.values[row * width + f];
      const engine::Value value = replayed[row * width + f];
      if (recorded != value) {
        return Mismatch{"tick " + std::to_string(row), fields[f].name,
                        FormatValue(fields[f], recorded), FormatValue(fields[f], value)};
      }
    }
  }
  if (recording.values.size() != replayed.size()) {
    return Mismatch{"tick " + std::to_string(rows), "row count",
                    std::to_string(recording.RowCount()), std::to_string(replayed.size() / width)};
  }
  if (recording.summary) {
    // Recordings made before the swept check have no entries for it; they verify on the rest.
    const engine::Metadata& recorded = *recording.summary;
    return FirstMetadataMismatch(
        recorded, SummaryOf(again.result), "summary", [&](std::string_view key) {
          return key == "exec_time_s" ||
                 (IsSweptSummaryKey(key) && !engine::Lookup(recorded, std::string(key)));
        });
  }
  return std::nullopt;
}

std::string FormatValue(const engine::Field& field, engine::Value value) {
  if (field.type == engine::FieldType::I64) return std::to_string(value.AsI64());
  return engine::ShortestDecimal(value.AsF64());
}

}  // namespace game
