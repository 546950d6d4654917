// `circle_crossing` and `square_crossing`: the two scene layouts of CrowdNav (C. Chen, Y. Liu,
// S. Kreiss, A. Alahi, "Crowd-Robot Interaction: Crowd-aware Robot Navigation with
// Attention-based Deep Reinforcement Learning", ICRA 2019; crowd_sim.py with its default
// configuration), drawn as CrowdNav draws them. The robot goes from (0, -r) to (0, r) among
// humans driven by ORCA who do not see it; an episode ends at the goal (within the robot's
// radius), at the first contact, or at the time limit.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/assert.h"
#include "engine/decimal.h"
#include "engine/math.h"
#include "game/core/numpy_random.h"
#include "game/core/settings_table.h"
#include "game/generators/generator.h"

namespace game {
namespace {

using engine::ShortestDecimal;

struct Placed {
  engine::Vec2 position, goal;
  double radius;
};

// CrowdNav's defaults (env.config); the robot's turn rate is ours, CrowdNav's robot being
// holonomic.
struct CrossingParameters {
  double size = 0.0;  ///< m: the circle's radius or the square's side (each family's default)
  int humans = 5;
  double humanRadius = 0.3;        ///< m
  double humanSpeed = 1.0;         ///< m/s, preferred
  std::string behaviour = "orca";  ///< the agents' behaviour
  std::string robotVisible = "false";
  double discomfortDistance = 0.2;          ///< m kept between starts (and goals) when drawing them
  double robotDistance = 4.0;               ///< m: the robot goes from (0, -this) to (0, this)
  double robotRadius = 0.3;                 ///< m, and the goal tolerance
  double robotSpeed = 1.0;                  ///< m/s
  double robotOmegaMax = std::numbers::pi;  ///< rad/s
  double dMin = 1.0;                        ///< m, the planners' d_min
  double timeLimit = 25.0;                  ///< s
  double dt = 0.25;                         ///< s
};
struct CircleParameters : CrossingParameters {
  CircleParameters() { size = 4.0; }
};
struct SquareParameters : CrossingParameters {
  SquareParameters() { size = 10.0; }
};

// The rows of both families, the size (named sizeKey) first.
template <class S>
std::vector<BoundSetting<S>> CrossingRows(const char* sizeKey, const char* sizeHelp) {
  return {
      bind::Real<S>(sizeKey, &S::size, 0.5, 100.0, sizeHelp),
      bind::Integer<S>("humans", &S::humans, 0, 100, "how many humans cross"),
      bind::Real<S>("human_radius", &S::humanRadius, 0.05, 2.0, "a human's radius, m"),
      bind::Real<S>("human_speed", &S::humanSpeed, 0.05, 5.0, "a human's preferred speed, m/s"),
      bind::Choice<S, std::string>(
          "behaviour", &S::behaviour,
          {{"orca", "orca"}, {"social_force", "social_force"}, {"linear", "linear"}},
          "how the humans move (agents' behaviour)"),
      bind::Choice<S, std::string>(
          "robot_visible", &S::robotVisible, {{"false", "false"}, {"true", "true"}},
          "whether the humans see the robot (CrowdNav's invisible robot: false)"),
      bind::Real<S>("discomfort_distance", &S::discomfortDistance, 0.0, 5.0,
                    "extra room kept between starts (and goals) when drawing them, m"),
      bind::Real<S>("robot_distance", &S::robotDistance, 0.5, 100.0,
                    "the robot goes from (0, -this) to (0, this), m"),
      bind::Real<S>("robot_radius", &S::robotRadius, 0.05, 2.0,
                    "the robot's radius and goal tolerance, m"),
      bind::Real<S>("robot_speed", &S::robotSpeed, 0.05, 5.0, "the robot's top speed, m/s"),
      bind::Real<S>("robot_omega_max", &S::robotOmegaMax, 0.1, 100.0,
                    "the robot's top turn rate, rad/s"),
      bind::Real<S>("d_min", &S::dMin, 1e-6, 100.0,
                    "the planners' d_min (planner.d_min): the paper's 0.2 m is for its robot of "
                    "7.5 cm at 0.03 s ticks, and here two humans close up to 0.5 m a tick"),
      bind::Real<S>("time_limit", &S::timeLimit, 1.0, 600.0, "the episode's time limit, s"),
      bind::Real<S>("dt", &S::dt, 0.001, 1.0, "the tick, s"),
  };
}

const ParameterTable<CircleParameters> kCircleParameters(
    CrossingRows<CircleParameters>("circle_radius", "the circle the humans start on, m"));
const ParameterTable<SquareParameters> kSquareParameters(
    CrossingRows<SquareParameters>("square_width", "the square's side, m"));

// The people placed so far, the robot first, drawn with the parameters both layouts share.
struct Crossing {
  const CrossingParameters& p;
  std::vector<Placed> placed;

  explicit Crossing(const CrossingParameters& parameters) : p(parameters) {
    placed.push_back({{0.0, -p.robotDistance}, {0.0, p.robotDistance}, p.robotRadius});
  }
  // CrowdNav's test: nearer than both radii and the discomfort distance to another's start
  // (or, with goals, to its goal too) is too close.
  bool Clear(engine::Vec2 at, bool position, bool goal) const {
    for (const Placed& other : placed) {
      const double least = p.humanRadius + other.radius + p.discomfortDistance;
      if (position && engine::Distance(at, other.position) < least) return false;
      if (goal && engine::Distance(at, other.goal) < least) return false;
    }
    return true;
  }
};

constexpr int kMaxDraws = 10000;

Scenario Scene(const std::string& name, const Crossing& crossing) {
  const CrossingParameters& p = crossing.p;
  const double r = p.robotDistance;
  Scenario scene;
  scene.name = name;
  scene.dt = p.dt;
  scene.duration = p.timeLimit;
  scene.robot.start = {0.0, -r, std::numbers::pi / 2};
  scene.robot.radius = p.robotRadius;
  scene.robot.limits.vMax = p.robotSpeed;
  scene.robot.limits.omegaMax = p.robotOmegaMax;
  scene.goal = {{0.0, r}, p.robotRadius};
  scene.episode.onCollision = EpisodeSpec::OnCollision::End;
  scene.planner.Set("planner.d_min", p.dMin);
  const AgentBehaviourDescriptor& behaviour = *FindAgentBehaviour(p.behaviour);
  for (std::size_t k = 1; k < crossing.placed.size(); ++k) {
    const Placed& human = crossing.placed[k];
    AgentSpec agent;
    agent.start = human.position;
    agent.goals = {human.goal};
    agent.radius = p.humanRadius;
    agent.preferredSpeed = p.humanSpeed;
    agent.behaviour = p.behaviour;
    agent.seesRobot = p.robotVisible == "true";
    agent.parameters = ParameterValues(behaviour.parameters);
    scene.obstacles.push_back(AgentObstacleSpec(std::move(agent)));
  }
  return scene;
}

// generate_circle_crossing_human: on the circle at a uniform angle, each coordinate jittered by
// up to half the preferred speed, the goal straight across the centre. uniform() is a draw in
// [0, 1), CrowdNav's np.random.random(), called in CrowdNav's order.
template <class Uniform>
void DrawCircle(Crossing& crossing, double radius, Uniform&& uniform) {
  const CrossingParameters& p = crossing.p;
  for (int k = 0; k < p.humans; ++k) {
    for (int draw = 0;; ++draw) {
      if (draw == kMaxDraws) {
        throw GeneratorError("no room for human " + std::to_string(k + 1) + " on a circle of " +
                             ShortestDecimal(radius) + " m after " + std::to_string(kMaxDraws) +
                             " draws; fewer or smaller humans, or a larger circle");
      }
      const double angle = uniform() * 2.0 * std::numbers::pi;
      const double jitterX = (uniform() - 0.5) * p.humanSpeed;
      const double jitterY = (uniform() - 0.5) * p.humanSpeed;
      const engine::Vec2 at{radius * std::cos(angle) + jitterX, radius * std::sin(angle) + jitterY};
      if (!crossing.Clear(at, true, true)) continue;
      crossing.placed.push_back({at, -1.0 * at, p.humanRadius});
      break;
    }
  }
}

// generate_square_crossing_human: a start in one half of the square (left or right at random),
// the goal anywhere in the other half, each drawn again while too close to the others'.
template <class Uniform>
void DrawSquare(Crossing& crossing, double width, Uniform&& uniform) {
  const CrossingParameters& p = crossing.p;
  for (int k = 0; k < p.humans; ++k) {
    const double sign = uniform() > 0.5 ? -1.0 : 1.0;
    auto draw = [&](double side, bool position) {
      for (int attempt = 0; attempt < kMaxDraws; ++attempt) {
        const double x = uniform() * width * 0.5 * side;
        const engine::Vec2 at{x, (uniform() - 0.5) * width};
        if (crossing.Clear(at, position, !position)) return at;
      }
      throw GeneratorError("no room for human " + std::to_string(k + 1) + " in a square of " +
                           ShortestDecimal(width) + " m after " + std::to_string(kMaxDraws) +
                           " draws; fewer or smaller humans, or a larger square");
    };
    const engine::Vec2 start = draw(sign, true);
    const engine::Vec2 goal = draw(-sign, false);
    crossing.placed.push_back({start, goal, p.humanRadius});
  }
}

Scenario Circle(const ParameterValues& parameters, Random& random, int index) {
  const CircleParameters p = kCircleParameters.Read(parameters);
  Crossing crossing(p);
  DrawCircle(crossing, p.size, [&] { return random.Uniform01(); });
  return Scene("circle_crossing-" + std::to_string(index + 1), crossing);
}

Scenario Square(const ParameterValues& parameters, Random& random, int index) {
  const SquareParameters p = kSquareParameters.Read(parameters);
  Crossing crossing(p);
  DrawSquare(crossing, p.size, [&] { return random.Uniform01(); });
  return Scene("square_crossing-" + std::to_string(index + 1), crossing);
}

// `crowdnav`: CrowdNav's own test cases, case for case. CrowdNav's reset (crowd_sim.py) seeds
// numpy's global generator with the case's number plus its phase's offset (counter_offset:
// val 0, test case_capacity['val'] = 1000) and draws the humans from it by its test_sim rule;
// env.config's values (the model folder's, as CrowdNav's SARL was tested) are
// CrossingParameters' defaults. CrowdNav's seeds draw every case, so the family is not seeded
// (generate --seed is refused for it).
struct CrowdNavParameters : CrossingParameters {
  bool square = false;  ///< test_sim: circle_crossing (env.config) or square_crossing (--square)
  bool validation = false;  ///< phase: test, or val
  int firstCase = 0;        ///< the case of scene 1
};

using C = CrowdNavParameters;
const ParameterTable<C> kCrowdNavParameters({
    bind::Choice<C, bool>("layout", &C::square,
                          {{"circle_crossing", false}, {"square_crossing", true}},
                          "CrowdNav's test_sim: circle_crossing (env.config) or square_crossing"),
    bind::Choice<C, bool>("phase", &C::validation, {{"test", false}, {"val", true}},
                          "CrowdNav's phase: test (cases seeded 1000 + case) or val (0 + case)"),
    bind::Integer<C>("first_case", &C::firstCase, 0, 999,
                     "the case of the first scene: scene i is case first_case + i - 1"),
});

constexpr int kCrowdNavCases = 1000;  // case_capacity of val and test (crowd_sim.py)
// counter_offset (crowd_sim.py, reset): val 0, test case_capacity['val'].
constexpr std::uint32_t kValOffset = 0, kTestOffset = kCrowdNavCases;
constexpr double kCrowdNavSquareWidth = 10;      // env.config, [sim] square_width
constexpr double kCrowdNavRadiusPadding = 0.01;  // orca.py: radius + 0.01 + safety_space

Scenario CrowdNavCase(const ParameterValues& parameters, Random&, int index) {
  const CrowdNavParameters p = kCrowdNavParameters.Read(parameters);
  const int number = p.firstCase + index;
  if (number >= kCrowdNavCases) {
    throw GeneratorError("case " + std::to_string(number) + " is past CrowdNav's " +
                         std::to_string(kCrowdNavCases) + " cases of a phase (case_capacity)");
  }
  CircleParameters shared;  // env.config: 5 humans of 0.3 m at 1 m/s, circle of 4 m, 0.25 s
  shared.timeLimit = 24.0;  // step() times out once global_time >= time_limit - 1 (25 - 1 s)
  Crossing crossing(shared);
  NumpyLegacyRandom numpy((p.validation ? kValOffset : kTestOffset) +
                          static_cast<std::uint32_t>(number));
  const auto uniform = [&] { return numpy.Random(); };
  if (p.square) {
    DrawSquare(crossing, kCrowdNavSquareWidth, uniform);
  } else {
    DrawCircle(crossing, shared.size, uniform);
  }
  Scenario scene =
      Scene("crowdnav-" + std::string(p.validation ? "val" : "test") + "-" + std::to_string(number),
            crossing);
  for (ObstacleSpec& obstacle : scene.obstacles) {
    const auto problem = obstacle.agent->parameters.Set(
        "radius_padding", engine::ShortestDecimal(kCrowdNavRadiusPadding));
    ENGINE_ASSERT(!problem);
  }
  return scene;
}

[[maybe_unused]] const bool kCircle = RegisterGenerator({
    "circle_crossing",
    "CrowdNav's circle crossing: humans from a circle to the opposite point, the robot across",
    kCircleParameters.Specs(),
    Circle,
});

[[maybe_unused]] const bool kSquare = RegisterGenerator({
    "square_crossing",
    "CrowdNav's square crossing: humans from one half of a square to the other, the robot across",
    kSquareParameters.Specs(),
    Square,
});

[[maybe_unused]] const bool kCrowdNav = RegisterGenerator({
    "crowdnav",
    "CrowdNav's test (or validation) cases themselves, drawn from numpy's generator as CrowdNav "
    "seeds it",
    kCrowdNavParameters.Specs(),
    CrowdNavCase,
    {},
    false,  // CrowdNav's seeds: 1000 + case
});

}  // namespace
}  // namespace game
