// Reading obstacles: their shapes and their motions, each read by its kind's codec.
#include <yaml-cpp/yaml.h>

#include <sstream>
#include <string>
#include <vector>

#include "game/scenario/limits.h"
#include "scenario/motion_codec.h"
#include "scenario/scenario_reading.h"
#include "scenario/shape_codec.h"
#include "scenario/yaml_reader.h"

namespace game {

void ReadObstacles(const YAML::Node& list, const MapReader& top, const LoadOptions& options,
                   Scenario& scenario) {
  if (!list.IsSequence()) top.Fail(list, "'obstacles' must be a list");
  const std::uint64_t ticks = scenario.DurationTicks();
  if (list.size() > kMaxObstacles) {
    top.Fail(list, std::to_string(list.size()) + " obstacles; the limit is " +
                       std::to_string(kMaxObstacles));
  }
  if (list.size() * (ticks + 1) > kMaxObstacleTicks) {
    top.Fail(list, std::to_string(list.size()) + " obstacles over " + std::to_string(ticks) +
                       " ticks is more than this dbugsim simulates (" +
                       std::to_string(kMaxObstacleTicks) + " obstacle-ticks)");
  }
  if (const double work = MotionWork(list, ticks);
      !options.unlimitedWork && work > kMaxExpressionWork) {
    std::ostringstream problem;
    problem << "evaluating the motion expressions at each of the " << ticks + 1 << " ticks is "
            << work << " expression characters, over the budget of " << kMaxExpressionWork
            << "; shorten the expressions or the duration, or pass --no-work-budget";
    top.Fail(list, problem.str());
  }
  MotionScratch scratch;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string what = "obstacle " + std::to_string(i + 1);
    const YAML::Node node = list[i];
    // The keys allowed depend on the shape, so it is read first.
    std::string kind;
    if (node.IsMap() && node["shape"].IsDefined() && node["shape"].IsScalar()) {
      kind = node["shape"].Scalar();
    }
    const auto keys = ShapeKeys(kind);
    // An unknown shape allows every shape's keys, so its name is what the message is about.
    std::vector<std::string> allowed = {"shape"};
    for (const std::string& key : MotionKeys()) allowed.push_back(key);
    std::string kinds;
    for (const std::string& name : ShapeKindNames()) {
      const std::vector<std::string> shapeKeys = *ShapeKeys(name);
      if (!keys || name == kind) allowed.insert(allowed.end(), shapeKeys.begin(), shapeKeys.end());
      kinds += (kinds.empty() ? "" : ", ") + name;
    }
    const MapReader obstacle(node, top.File(), what, allowed);
    const YAML::Node shapeNode = obstacle.Required("shape");
    if (!keys) {
      obstacle.Fail(shapeNode, "unknown shape '" + obstacle.Text(shapeNode, "shape") +
                                   "' (expected: " + kinds + ")");
    }
    const ShapeSpec description = ReadShape(obstacle, kind, what);
    auto made = MakeShape(description);
    if (const auto* problem = std::get_if<std::string>(&made)) {
      obstacle.Fail(obstacle.Optional("points"), what + ": " + *problem);
    }
    engine::Shape shape = std::get<engine::Shape>(std::move(made));
    Trajectory motion = ReadMotion(obstacle, what, ticks, scenario, scratch);
    scenario.obstacles.push_back({description, std::move(shape), std::move(motion), {}});
  }
}

}  // namespace game
