// Recorded runs as MCAP for Foxglove.
#include "game/io/mcap_export.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/input_error.h"
#include "engine/mcap.h"
#include "game/render/scene_figures.h"

#ifndef DBUGSIM_VERSION
#error "DBUGSIM_VERSION must be defined"
#endif

namespace game {

namespace {

using Json = nlohmann::ordered_json;

// JSON Schemas of the parts of Foxglove's schemas (https://docs.foxglove.dev/docs/visualization/
// message-schemas) these messages use; Foxglove picks how to show a topic by the schema's name.
Json Object(Json properties) { return {{"type", "object"}, {"properties", std::move(properties)}}; }
Json Number() { return {{"type", "number"}}; }
Json Array(Json items) { return {{"type", "array"}, {"items", std::move(items)}}; }
Json Time() { return Object({{"sec", {{"type", "integer"}}}, {"nsec", {{"type", "integer"}}}}); }
Json Vector3() { return Object({{"x", Number()}, {"y", Number()}, {"z", Number()}}); }
Json Quaternion() {
  return Object({{"x", Number()}, {"y", Number()}, {"z", Number()}, {"w", Number()}});
}
Json PoseSchema() { return Object({{"position", Vector3()}, {"orientation", Quaternion()}}); }
Json ColorSchema() {
  return Object({{"r", Number()}, {"g", Number()}, {"b", Number()}, {"a", Number()}});
}

std::string SceneUpdateSchema() {
  const Json cylinder = Object({{"pose", PoseSchema()},
                                {"size", Vector3()},
                                {"bottom_scale", Number()},
                                {"top_scale", Number()},
                                {"color", ColorSchema()}});
  const Json line = Object({{"type", {{"type", "integer"}}},
                            {"pose", PoseSchema()},
                            {"thickness", Number()},
                            {"scale_invariant", {{"type", "boolean"}}},
                            {"points", Array(Vector3())},
                            {"color", ColorSchema()}});
  const Json triangles =
      Object({{"pose", PoseSchema()}, {"points", Array(Vector3())}, {"color", ColorSchema()}});
  const Json entity = Object({{"timestamp", Time()},
                              {"frame_id", {{"type", "string"}}},
                              {"id", {{"type", "string"}}},
                              {"lifetime", Time()},
                              {"frame_locked", {{"type", "boolean"}}},
                              {"cylinders", Array(cylinder)},
                              {"lines", Array(line)},
                              {"triangles", Array(triangles)}});
  Json schema = Object({{"deletions", Array(Object({}))}, {"entities", Array(entity)}});
  schema["title"] = "foxglove.SceneUpdate";
  return schema.dump();
}

std::string FrameTransformSchema() {
  Json schema = Object({{"timestamp", Time()},
                        {"parent_frame_id", {{"type", "string"}}},
                        {"child_frame_id", {{"type", "string"}}},
                        {"translation", Vector3()},
                        {"rotation", Quaternion()}});
  schema["title"] = "foxglove.FrameTransform";
  return schema.dump();
}

std::string LaserScanSchema() {
  Json schema = Object({{"timestamp", Time()},
                        {"frame_id", {{"type", "string"}}},
                        {"pose", PoseSchema()},
                        {"start_angle", Number()},
                        {"end_angle", Number()},
                        {"ranges", Array(Number())},
                        {"intensities", Array(Number())}});
  schema["title"] = "foxglove.LaserScan";
  return schema.dump();
}

Json TimeOf(std::uint64_t ns) { return {{"sec", ns / 1000000000u}, {"nsec", ns % 1000000000u}}; }

Json Point(double x, double y, double z = 0.0) { return {{"x", x}, {"y", y}, {"z", z}}; }

// A pose in the plane: at (x, y), turned by theta about z.
Json PlanePose(double x, double y, double theta, double z = 0.0) {
  return {{"position", Point(x, y, z)},
          {"orientation",
           {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(theta / 2)}, {"w", std::cos(theta / 2)}}}};
}

Json ColorOf(engine::Colour c) {
  return {{"r", c.r / 255.0}, {"g", c.g / 255.0}, {"b", c.b / 255.0}, {"a", c.a / 255.0}};
}

Json Entity(const std::string& id, std::uint64_t ns) {
  return {{"timestamp", TimeOf(ns)},    {"frame_id", "world"},    {"id", id},
          {"lifetime", TimeOf(0)},      {"frame_locked", false},  {"metadata", Json::array()},
          {"arrows", Json::array()},    {"cubes", Json::array()}, {"spheres", Json::array()},
          {"cylinders", Json::array()}, {"lines", Json::array()}, {"triangles", Json::array()},
          {"texts", Json::array()},     {"models", Json::array()}};
}

// A disc of radius at (x, y), a little raised so that it shows above the floor.
Json Disc(double x, double y, double radius, double height, engine::Colour colour) {
  return {{"pose", PlanePose(x, y, 0.0, height / 2)},
          {"size", Point(2 * radius, 2 * radius, height)},
          {"bottom_scale", 1.0},
          {"top_scale", 1.0},
          {"color", ColorOf(colour)}};
}

Json Line(const std::vector<engine::Vec2>& points, double thickness, engine::Colour colour,
          int type = 0) {
  Json line = {{"type", type},
               {"pose", PlanePose(0, 0, 0)},
               {"thickness", thickness},
               {"scale_invariant", false},
               {"points", Json::array()},
               {"color", ColorOf(colour)},
               {"colors", Json::array()},
               {"indices", Json::array()}};
  for (const engine::Vec2 p : points) line["points"].push_back(Point(p.x, p.y, 0.01));
  return line;
}

// A convex piece, filled: a fan of triangles from its first corner.
void AddConvex(Json& triangles, const std::vector<engine::Vec2>& piece, engine::Colour colour) {
  Json fan = {{"pose", PlanePose(0, 0, 0)},
              {"points", Json::array()},
              {"color", ColorOf(colour)},
              {"colors", Json::array()},
              {"indices", Json::array()}};
  for (std::size_t i = 1; i + 1 < piece.size(); ++i) {
    for (const engine::Vec2 p : {piece[0], piece[i], piece[i + 1]}) {
      fan["points"].push_back(Point(p.x, p.y));
    }
  }
  triangles.push_back(std::move(fan));
}

// A shape at a pose: a disc for a circle, filled convex pieces for the rest.
void AddShape(Json& entity, const engine::Shape& shape, const engine::Pose2& pose,
              engine::Colour colour) {
  if (const auto* circle = std::get_if<engine::CircleShape>(&shape)) {
    entity["cylinders"].push_back(Disc(pose.x, pose.y, circle->radius, 0.2, colour));
    return;
  }
  for (const auto& piece : WorldParts(shape, pose)) AddConvex(entity["triangles"], piece, colour);
}

// A robot: its disc and a line from its centre along its heading.
Json RobotEntity(const std::string& id, std::uint64_t ns, const engine::Pose2& pose, double radius,
                 engine::Colour colour) {
  Json entity = Entity(id, ns);
  entity["cylinders"].push_back(Disc(pose.x, pose.y, radius, 0.15, colour));
  const engine::Vec2 tip =
      pose.Position() + 1.5 * radius * engine::Vec2{std::cos(pose.theta), std::sin(pose.theta)};
  entity["lines"].push_back(
      Line({pose.Position(), tip}, 0.2 * radius, engine::Colour{255, 255, 255}));
  return entity;
}

// The columns that go to /planner: the state's values that are not positions of other things.
bool PlannerColumn(const std::string& name) {
  for (const char* prefix : {"obstacle", "contact", "lidar", "robot"}) {
    if (name.starts_with(prefix)) return false;
  }
  return name != "tick" && name != "x_m" && name != "y_m" && name != "theta_rad";
}

}  // namespace

void WriteMcap(const std::filesystem::path& out, const engine::Recording& recording,
               const Scenario& scenario, const std::string& file) {
  const RecordedRun run(recording, scenario, file);
  const std::size_t time = engine::FieldIndex(recording, "time_s", file);
  std::vector<std::size_t> plannerColumns;
  for (std::size_t i = 0; i < recording.header.fields.size(); ++i) {
    if (PlannerColumn(recording.header.fields[i].name)) plannerColumns.push_back(i);
  }
  Json plannerProperties = Json::object();
  for (const std::size_t c : plannerColumns) {
    plannerProperties[recording.header.fields[c].name] = Number();
  }
  Json plannerSchema = Object(plannerProperties);
  plannerSchema["title"] = "dbugsim.PlannerValues";

  engine::McapWriter mcap(out, "", "dbugsim " DBUGSIM_VERSION);
  const auto world =
      mcap.AddChannel(mcap.AddSchema("foxglove.SceneUpdate", "jsonschema", SceneUpdateSchema()),
                      kWorldTopic, "json");
  const auto transforms = mcap.AddChannel(
      mcap.AddSchema("foxglove.FrameTransform", "jsonschema", FrameTransformSchema()),
      kTransformTopic, "json");
  const auto& lidar = scenario.robot.lidar;
  std::uint16_t scans = 0;
  if (lidar) {
    scans = mcap.AddChannel(mcap.AddSchema("foxglove.LaserScan", "jsonschema", LaserScanSchema()),
                            kScanTopic, "json");
  }
  const auto planner = mcap.AddChannel(
      mcap.AddSchema("dbugsim.PlannerValues", "jsonschema", plannerSchema.dump()), kPlannerTopic,
      "json",
      {{"planner", engine::Lookup(recording.header.metadata, "planner").value_or("")},
       {"robot_model", std::string(RobotModelName(scenario.robot.model))}});

  // Every row's state first: the first message carries the whole driven path.
  std::vector<SceneState> states;
  std::vector<engine::Vec2> path;
  for (std::size_t row = 0; row < recording.RowCount(); ++row) {
    states.push_back(run.StateAt(recording.Row(row)[time].AsF64()));
    path.push_back(states.back().robot.Position());
  }
  for (std::size_t row = 0; row < recording.RowCount(); ++row) {
    const auto values = recording.Row(row);
    const double t = values[time].AsF64();
    const auto ns = static_cast<std::uint64_t>(std::llround(std::max(0.0, t) * 1e9));
    const SceneState& state = states[row];

    Json update = {{"deletions", Json::array()}, {"entities", Json::array()}};
    if (row == 0) {
      // What stays: an entity with no lifetime lasts until replaced.
      Json goal = Entity("goal", ns);
      goal["cylinders"].push_back(Disc(scenario.goal.position.x, scenario.goal.position.y,
                                       std::max(scenario.goal.tolerance, 0.02), 0.02,
                                       palette::kGoal));
      update["entities"].push_back(std::move(goal));
      Json driven = Entity("path", ns);
      driven["lines"].push_back(Line(path, 0.02, palette::kPath));
      update["entities"].push_back(std::move(driven));
      if (scenario.map) {
        Json map = Entity("map", ns);
        AddShape(map, MapShape(*scenario.map), scenario.map->loaded.origin, palette::kWall);
        update["entities"].push_back(std::move(map));
      }
    }
    Json obstacles = Entity("obstacles", ns);
    for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
      if (!PresentIn(state, k)) continue;
      AddShape(obstacles, scenario.obstacles[k].shape, state.obstacles[k],
               scenario.obstacles[k].agent ? palette::kAgent : palette::kObstacle);
    }
    update["entities"].push_back(std::move(obstacles));
    // The global path in effect and the sub-goal on it (planner.navigation).
    if (!state.globalPath.empty()) {
      Json global = Entity("global_path", ns);
      global["lines"].push_back(
          Line({state.globalPath.begin(), state.globalPath.end()}, 0.03, palette::kGlobalPath));
      if (state.subGoal) {
        global["cylinders"].push_back(
            Disc(state.subGoal->x, state.subGoal->y, 0.04, 0.05, palette::kGlobalPath));
      }
      update["entities"].push_back(std::move(global));
    }
    update["entities"].push_back(
        RobotEntity("robot", ns, state.robot, scenario.robot.radius, palette::kRobot));
    for (std::size_t k = 0; k < state.others.size(); ++k) {
      update["entities"].push_back(RobotEntity("robot" + std::to_string(k + 2), ns, state.others[k],
                                               scenario.otherRobots[k].robot.radius,
                                               palette::kOtherRobot));
    }
    mcap.Write(world, ns, update.dump());

    const Json transform = {{"timestamp", TimeOf(ns)},
                            {"parent_frame_id", "world"},
                            {"child_frame_id", "robot"},
                            {"translation", Point(state.robot.x, state.robot.y)},
                            {"rotation", PlanePose(0, 0, state.robot.theta)["orientation"]}};
    mcap.Write(transforms, ns, transform.dump());

    if (lidar) {
      // Beams evenly spread from the first to the last angle, as LaserScan lays them out.
      Json scan = {{"timestamp", TimeOf(ns)},
                   {"frame_id", "robot"},
                   {"pose", PlanePose(0, 0, 0)},
                   {"start_angle", lidar->Angle(0)},
                   {"end_angle", lidar->Angle(lidar->beams - 1)},
                   {"ranges", Json::array()},
                   {"intensities", Json::array()}};
      for (const double range : state.scan) scan["ranges"].push_back(range);
      mcap.Write(scans, ns, scan.dump());
    }

    Json planned = Json::object();
    for (const std::size_t c : plannerColumns) {
      const engine::Field& field = recording.header.fields[c];
      if (field.type == engine::FieldType::I64) {
        planned[field.name] = values[c].AsI64();
      } else {
        const double v = values[c].AsF64();
        planned[field.name] = std::isfinite(v) ? Json(v) : Json(nullptr);
      }
    }
    mcap.Write(planner, ns, planned.dump());
  }
  mcap.Finish();
}

}  // namespace game
