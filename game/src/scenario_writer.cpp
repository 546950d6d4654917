// Scenarios back to YAML with yaml-cpp's emitter.
#include "game/scenario_writer.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>

#include "engine/file_output.h"

namespace game {

namespace {

// The shortest text that reads back to the same double.
std::string Number(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char text[40];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

void Pair(YAML::Emitter& out, const char* key, double value) {
  out << YAML::Key << key << YAML::Value << Number(value);
}

}  // namespace

std::string ScenarioToYaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << s.name;
  Pair(out, "dt", s.dt);
  Pair(out, "duration", s.duration);

  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginMap;
  Pair(out, "x", s.robot.start.x);
  Pair(out, "y", s.robot.start.y);
  Pair(out, "theta", s.robot.start.theta);
  out << YAML::EndMap;
  Pair(out, "axle_length", s.robot.drive.axleLength);
  Pair(out, "wheel_radius", s.robot.drive.wheelRadius);
  Pair(out, "radius", s.robot.radius);
  Pair(out, "sensor_range", s.robot.sensorRange);
  out << YAML::EndMap;

  out << YAML::Key << "goal" << YAML::Value << YAML::Flow << YAML::BeginMap;
  Pair(out, "x", s.goal.position.x);
  Pair(out, "y", s.goal.position.y);
  Pair(out, "tolerance", s.goal.tolerance);
  out << YAML::EndMap;

  out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const auto& obstacle : s.obstacles) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "shape" << YAML::Value << "circle";
    Pair(out, "radius", engine::BoundingRadius(obstacle.shape));
    out << YAML::Key << "motion" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "x" << YAML::Value << YAML::DoubleQuoted << obstacle.motion.X().Text();
    out << YAML::Key << "y" << YAML::Value << YAML::DoubleQuoted << obstacle.motion.Y().Text();
    out << YAML::EndMap << YAML::EndMap;
  }
  out << YAML::EndSeq;

  const PlannerSpec& p = s.planner;
  out << YAML::Key << "planner" << YAML::Value << YAML::BeginMap;
  Pair(out, "d_min", p.dMin);
  out << YAML::Key << "obstacle_distance" << YAML::Value << NameOf(p.obstacleDistance);
  out << YAML::Key << "bug0" << YAML::Value << YAML::Flow << YAML::BeginMap;
  Pair(out, "g1", p.bug0G1);
  Pair(out, "g2", p.bug0G2);
  out << YAML::EndMap;
  const Dbug0Settings& d = p.dbug0;
  out << YAML::Key << "dbug0" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "population" << YAML::Value << d.de.populationSize;
  out << YAML::Key << "generations" << YAML::Value << d.de.generations;
  Pair(out, "F", d.de.F);
  Pair(out, "CR", d.de.CR);
  out << YAML::Key << "horizon" << YAML::Value << d.horizonSteps;
  out << YAML::Key << "bounds" << YAML::Value << YAML::Flow << YAML::BeginMap;
  const char* names[] = {"s", "g1", "g2"};
  for (int j = 0; j < 3; ++j) {
    out << YAML::Key << names[j] << YAML::Value << YAML::Flow << YAML::BeginSeq
        << Number(d.lower[j]) << Number(d.upper[j]) << YAML::EndSeq;
  }
  out << YAML::EndMap;
  out << YAML::Key << "repair" << YAML::Value << NameOf(d.de.repair);
  out << YAML::Key << "prediction" << YAML::Value << NameOf(d.prediction);
  out << YAML::Key << "seed" << YAML::Value << d.seed;
  out << YAML::EndMap;
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void SaveScenario(const Scenario& scenario, const std::string& path) {
  engine::WriteFileAtomically(path, ScenarioToYaml(scenario));
}

}  // namespace game
