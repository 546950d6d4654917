// `circle_crossing` and `square_crossing`: the two scene layouts of CrowdNav (C. Chen, Y. Liu,
// S. Kreiss, A. Alahi, "Crowd-Robot Interaction: Crowd-aware Robot Navigation with
// Attention-based Deep Reinforcement Learning", ICRA 2019; crowd_sim.py with its default
// configuration), drawn as CrowdNav draws them. The robot goes from (0, -r) to (0, r) among
// humans driven by ORCA who do not see it; an episode ends at the goal (within the robot's
// radius), at the first contact, or at the time limit.
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "engine/decimal.h"
#include "engine/math.h"
#include "game/generators/generator.h"

namespace game {
namespace {

using engine::ShortestDecimal;

struct Placed {
  engine::Vec2 position, goal;
  double radius;
};

// What both layouts share: the robot, the episode and the humans' common fields.
struct Crossing {
  double robotRadius, humanRadius, speed, space;
  std::vector<Placed> placed;  // the robot first

  explicit Crossing(const ParameterValues& p)
      : robotRadius(p.Real("robot_radius")),
        humanRadius(p.Real("human_radius")),
        speed(p.Real("human_speed")),
        space(p.Real("discomfort_distance")) {
    const double r = p.Real("robot_distance");
    placed.push_back({{0.0, -r}, {0.0, r}, robotRadius});
  }
  // CrowdNav's test: nearer than both radii and the discomfort distance to another's start
  // (or, with goals, to its goal too) is too close.
  bool Clear(engine::Vec2 at, bool position, bool goal) const {
    for (const Placed& other : placed) {
      const double least = humanRadius + other.radius + space;
      if (position && engine::Distance(at, other.position) < least) return false;
      if (goal && engine::Distance(at, other.goal) < least) return false;
    }
    return true;
  }
};

constexpr int kMaxDraws = 10000;

std::string Scene(const std::string& name, const ParameterValues& p, const Crossing& crossing) {
  const double r = p.Real("robot_distance");
  std::ostringstream yaml;
  yaml << "name: " << name << "\ndt: " << ShortestDecimal(p.Real("dt"))
       << "\nduration: " << ShortestDecimal(p.Real("time_limit"))
       << "\nrobot:\n  start: {x: 0, y: " << ShortestDecimal(-r)
       << ", theta: " << ShortestDecimal(std::numbers::pi / 2)
       << "}\n  radius: " << ShortestDecimal(crossing.robotRadius)
       << "\n  limits: {v_max: " << ShortestDecimal(p.Real("robot_speed"))
       << ", omega_max: " << ShortestDecimal(p.Real("robot_omega_max"))
       << "}\ngoal: {x: 0, y: " << ShortestDecimal(r)
       << ", tolerance: " << ShortestDecimal(crossing.robotRadius)
       << "}\nepisode: {on_collision: end}\nplanner: {d_min: " << ShortestDecimal(p.Real("d_min"))
       << "}\nobstacles: []\nagents:\n";
  const std::string common = "radius: " + ShortestDecimal(crossing.humanRadius) +
                             ", preferred_speed: " + ShortestDecimal(crossing.speed) +
                             ", behaviour: " + std::get<std::string>(p.Value("behaviour")) +
                             ", sees_robot: " + std::get<std::string>(p.Value("robot_visible"));
  for (std::size_t k = 1; k < crossing.placed.size(); ++k) {
    const Placed& human = crossing.placed[k];
    yaml << "  - {start: [" << ShortestDecimal(human.position.x) << ", "
         << ShortestDecimal(human.position.y) << "], goal: [" << ShortestDecimal(human.goal.x)
         << ", " << ShortestDecimal(human.goal.y) << "], " << common << "}\n";
  }
  return yaml.str();
}

// generate_circle_crossing_human: on the circle at a uniform angle, each coordinate jittered by
// up to half the preferred speed, the goal straight across the centre.
std::string Circle(const ParameterValues& p, Random& random, int index) {
  Crossing crossing(p);
  const double radius = p.Real("circle_radius");
  for (std::int64_t k = 0; k < p.Integer("humans"); ++k) {
    for (int draw = 0;; ++draw) {
      if (draw == kMaxDraws) {
        throw GeneratorError("no room for human " + std::to_string(k + 1) + " on a circle of " +
                             ShortestDecimal(radius) + " m after " + std::to_string(kMaxDraws) +
                             " draws; fewer or smaller humans, or a larger circle");
      }
      const double angle = random.Uniform01() * 2.0 * std::numbers::pi;
      const double jitterX = (random.Uniform01() - 0.5) * crossing.speed;
      const double jitterY = (random.Uniform01() - 0.5) * crossing.speed;
      const engine::Vec2 at{radius * std::cos(angle) + jitterX, radius * std::sin(angle) + jitterY};
      if (!crossing.Clear(at, true, true)) continue;
      crossing.placed.push_back({at, -1.0 * at, crossing.humanRadius});
      break;
    }
  }
  return Scene("circle_crossing-" + std::to_string(index + 1), p, crossing);
}

// generate_square_crossing_human: a start in one half of the square (left or right at random),
// the goal anywhere in the other half, each drawn again while too close to the others'.
std::string Square(const ParameterValues& p, Random& random, int index) {
  Crossing crossing(p);
  const double width = p.Real("square_width");
  for (std::int64_t k = 0; k < p.Integer("humans"); ++k) {
    const double sign = random.Uniform01() > 0.5 ? -1.0 : 1.0;
    auto draw = [&](double side, bool position) {
      for (int attempt = 0; attempt < kMaxDraws; ++attempt) {
        const engine::Vec2 at{random.Uniform01() * width * 0.5 * side,
                              (random.Uniform01() - 0.5) * width};
        if (crossing.Clear(at, position, !position)) return at;
      }
      throw GeneratorError("no room for human " + std::to_string(k + 1) + " in a square of " +
                           ShortestDecimal(width) + " m after " + std::to_string(kMaxDraws) +
                           " draws; fewer or smaller humans, or a larger square");
    };
    const engine::Vec2 start = draw(sign, true);
    const engine::Vec2 goal = draw(-sign, false);
    crossing.placed.push_back({start, goal, crossing.humanRadius});
  }
  return Scene("square_crossing-" + std::to_string(index + 1), p, crossing);
}

// CrowdNav's defaults (env.config); the robot's turn rate is ours, CrowdNav's robot being
// holonomic.
std::vector<SettingSpec> Parameters(const char* sizeKey, double size, const char* sizeHelp) {
  return {RealSetting(sizeKey, size, 0.5, 100.0, sizeHelp),
          IntegerSetting("humans", 5, 0, 100, "how many humans cross"),
          RealSetting("human_radius", 0.3, 0.05, 2.0, "a human's radius, m"),
          RealSetting("human_speed", 1.0, 0.05, 5.0, "a human's preferred speed, m/s"),
          ChoiceSetting("behaviour", {"orca", "social_force", "linear"},
                        "how the humans move (agents' behaviour)"),
          ChoiceSetting("robot_visible", {"false", "true"},
                        "whether the humans see the robot (CrowdNav's invisible robot: false)"),
          RealSetting("discomfort_distance", 0.2, 0.0, 5.0,
                      "extra room kept between starts (and goals) when drawing them, m"),
          RealSetting("robot_distance", 4.0, 0.5, 100.0,
                      "the robot goes from (0, -this) to (0, this), m"),
          RealSetting("robot_radius", 0.3, 0.05, 2.0, "the robot's radius and goal tolerance, m"),
          RealSetting("robot_speed", 1.0, 0.05, 5.0, "the robot's top speed, m/s"),
          RealSetting("robot_omega_max", std::numbers::pi, 0.1, 100.0,
                      "the robot's top turn rate, rad/s"),
          RealSetting("d_min", 1.0, 1e-6, 100.0,
                      "the planners' d_min (planner.d_min): the paper's 0.2 m is for its robot "
                      "of 7.5 cm at 0.03 s ticks, and here two humans close up to 0.5 m a tick"),
          RealSetting("time_limit", 25.0, 1.0, 600.0, "the episode's time limit, s"),
          RealSetting("dt", 0.25, 0.001, 1.0, "the tick, s")};
}

[[maybe_unused]] const bool kCircle = RegisterGenerator({
    "circle_crossing",
    "CrowdNav's circle crossing: humans from a circle to the opposite point, the robot across",
    Parameters("circle_radius", 4.0, "the circle the humans start on, m"),
    Circle,
});

[[maybe_unused]] const bool kSquare = RegisterGenerator({
    "square_crossing",
    "CrowdNav's square crossing: humans from one half of a square to the other, the robot across",
    Parameters("square_width", 10.0, "the square's side, m"),
    Square,
});

}  // namespace
}  // namespace game
