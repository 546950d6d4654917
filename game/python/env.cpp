// dbugsim.Env: a stepping environment in the style of Gymnasium, whose robot a planner written
// in Python can drive.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "game/planners/planner.h"
#include "game/scenario/scenario.h"
#include "game/world/simulation.h"
#include "report.h"
#include "support.h"

namespace dbugsim_python {

namespace {

// A brain that does what Python last said.
class CommandedBrain final : public game::Brain {
 public:
  game::BrainDecision Decide(const game::BrainInput&) override {
    game::BrainDecision decision;
    decision.twist = command;
    return decision;
  }
  game::Twist command;
};

// The Gymnasium-style environment: reset(seed) -> (obs, info); step(action) -> (obs, info, done).
class Env {
 public:
  Env(game::Scenario scenario, std::optional<std::string> planner, const py::dict& settings)
      : m_scenario(WithSettings(std::move(scenario), settings)), m_planner(std::move(planner)) {
    if (m_planner) game::PlannerOf(*m_planner);  // an unknown name fails here
  }

  py::tuple Reset(std::optional<std::uint64_t> seed) {
    const std::string planner = m_planner.value_or(game::PaperPlanners().front());
    // Python drives robot 1 whatever its model; the planner drives the rest.
    std::vector<game::RobotSetup> robots =
        game::RobotsOf(m_scenario, planner, SeedOr(m_scenario, planner, seed), m_planner ? 0 : 1);
    m_commanded = nullptr;
    if (!m_planner) {
      auto brain = std::make_unique<CommandedBrain>();
      m_commanded = brain.get();
      robots.front().brain = std::move(brain);
    }
    m_simulation.emplace(m_scenario, std::move(robots));
    m_ended = m_leftWorld = false;
    return py::make_tuple(Observation(), Info());
  }

  py::tuple Step(const py::object& action) {
    if (!m_simulation) throw std::logic_error("call reset() before step()");
    if (m_ended || m_simulation->Done()) {
      throw std::logic_error("the episode has ended: call reset() to start another");
    }
    if (m_commanded) {
      m_commanded->command = Action(action, m_scenario.robot.model);
    } else if (!action.is_none()) {
      throw py::value_error("this Env's robot is driven by " + *m_planner + ": give None");
    }
    try {
      m_simulation->Tick();
    } catch (const game::LeftWorldError&) {
      m_leftWorld = true;  // beyond the world nothing is simulated: the episode ends
    }
    m_ended = m_leftWorld || m_simulation->Done();
    return py::make_tuple(Observation(), Info(), m_ended);
  }

 private:
  // (v, omega), or (vx, vy) for a holonomic robot: a sequence of two real numbers, finite.
  static game::Twist Action(const py::object& action, game::RobotModel model) {
    const std::string name(game::CommandName(model));
    if (action.is_none()) {
      throw py::value_error("this Env's robot is driven from Python: give " + name);
    }
    const auto refuse = [&] {
      throw py::type_error("the action must be " + name + ", two numbers; got " +
                           py::repr(action).cast<std::string>());
    };
    if (!py::isinstance<py::sequence>(action) || py::isinstance<py::str>(action) ||
        py::len(action) != 2) {
      refuse();
    }
    double twist[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
      const py::object item = action[py::int_(k)];
      if (py::isinstance<py::bool_>(item) || py::isinstance<py::str>(item)) refuse();
      try {
        twist[k] = item.cast<double>();
      } catch (const py::cast_error&) {
        refuse();
      }
    }
    if (!std::isfinite(twist[0]) || !std::isfinite(twist[1])) {
      throw py::value_error("the action " + name + " must be finite");
    }
    return game::CommandOf(model, twist[0], twist[1]);
  }

  py::dict Observation() {
    game::Simulation& sim = *m_simulation;
    const engine::Entity robot = sim.Robots().front();
    if (m_leftWorld) return OutsideObservation();
    const game::BrainInput input = sim.NextBrainInput(robot);
    py::dict obs;
    obs["time"] = sim.Time();
    obs["pose"] = py::make_tuple(input.pose.x, input.pose.y, input.pose.theta);
    const auto twist = game::CommandPair(input.model, input.velocity);
    obs["twist"] = py::make_tuple(twist[0], twist[1]);
    const engine::Vec2 goal = sim.Robot(robot).goal.position;
    obs["goal"] = py::make_tuple(goal.x, goal.y);
    obs["goal_tolerance"] = input.goalTolerance;
    // With a global planner the brain steers for the sub-goal on its path (planner.navigation).
    if (const game::Navigator* navigator = sim.NavigatorOf(robot)) {
      obs["subgoal"] = py::make_tuple(input.goal.x, input.goal.y);
      const auto& path = navigator->Path();
      py::array_t<double> points({static_cast<py::ssize_t>(path.size()), py::ssize_t{2}});
      auto at = points.mutable_unchecked<2>();
      for (std::size_t k = 0; k < path.size(); ++k) at(k, 0) = path[k].x, at(k, 1) = path[k].y;
      obs["global_path"] = points;
    }
    obs["nearest"] = py::make_tuple(input.nearest.distance, input.nearest.bearing);
    const std::size_t count = input.obstacles->Count();
    py::array_t<double> poses({static_cast<py::ssize_t>(count), py::ssize_t{3}});
    py::array_t<double> velocities({static_cast<py::ssize_t>(count), py::ssize_t{2}});
    py::array_t<bool> present(static_cast<py::ssize_t>(count));
    auto p = poses.mutable_unchecked<2>();
    auto v = velocities.mutable_unchecked<2>();
    auto there = present.mutable_unchecked<1>();
    for (std::size_t i = 0; i < count; ++i) {
      there(i) = input.obstacles->Present(i);
      const engine::Pose2 pose = input.obstacles->ObservedPose(i);
      const engine::Vec2 velocity = input.obstacles->ObservedVelocity(i);
      p(i, 0) = pose.x, p(i, 1) = pose.y, p(i, 2) = pose.theta;
      v(i, 0) = velocity.x, v(i, 1) = velocity.y;
    }
    obs["obstacles"] = poses;
    obs["obstacle_velocities"] = velocities;
    obs["obstacles_present"] = present;
    if (input.lidar)
      obs["lidar"] =
          py::array_t<double>(static_cast<py::ssize_t>(input.scan.size()), input.scan.data());
    return obs;
  }

  // Out of the world the robot senses nothing: its pose and twist, the goal, and the rest as
  // observations of nothing (no nearest obstacle, no obstacles, every beam without a hit).
  py::dict OutsideObservation() {
    game::Simulation& sim = *m_simulation;
    const game::RobotState& state = sim.Robot(sim.Robots().front());
    py::dict obs;
    obs["time"] = sim.Time();
    obs["pose"] = py::make_tuple(state.pose.x, state.pose.y, state.pose.theta);
    const auto twist = game::CommandPair(state.spec.model, state.applied);
    obs["twist"] = py::make_tuple(twist[0], twist[1]);
    obs["goal"] = py::make_tuple(m_scenario.goal.position.x, m_scenario.goal.position.y);
    obs["goal_tolerance"] = m_scenario.goal.tolerance;
    obs["nearest"] = py::make_tuple(INFINITY, 0.0);
    obs["obstacles"] = py::array_t<double>(std::vector<py::ssize_t>{0, 3});
    obs["obstacle_velocities"] = py::array_t<double>(std::vector<py::ssize_t>{0, 2});
    obs["obstacles_present"] = py::array_t<bool>(0);
    if (const auto& lidar = m_scenario.robot.lidar) {
      obs["lidar"] = py::array_t<double>(
          static_cast<py::ssize_t>(lidar->beams),
          std::vector<double>(static_cast<std::size_t>(lidar->beams), INFINITY).data());
    }
    return obs;
  }

  py::dict Info() {
    game::Simulation& sim = *m_simulation;
    const game::RunMetrics& m = sim.Metrics(sim.Robots().front());
    game::RunResult result;
    result.metrics = m;
    py::dict info =
        FromJson(cli::RunJson(m_planner.value_or("python"), 0, result)).cast<py::dict>();
    info.attr("pop")("exec_time_s");
    info["tick"] = sim.TickCount();
    if (m_leftWorld) info["outcome"] = "left_world";
    return info;
  }

  game::Scenario m_scenario;
  std::optional<std::string> m_planner;
  std::optional<game::Simulation> m_simulation;
  CommandedBrain* m_commanded = nullptr;
  bool m_ended = false;      // done was returned: step() again is an error
  bool m_leftWorld = false;  // the robot went beyond engine::kExactExtent
};

}  // namespace

void AddEnv(py::module_& m) {
  py::class_<Env>(m, "Env",
                  "A stepping environment in the style of Gymnasium. With planner=None the robot "
                  "is driven from Python: step((v, omega)) commands a twist (m/s, rad/s) for one "
                  "tick, or step((vx, vy)) a world-frame velocity (m/s) for a holonomic robot "
                  "(robot.model), applied within the robot's limits as any planner's is; with a "
                  "planner's "
                  "name it drives itself and step(None) advances a tick.")
      .def(py::init<game::Scenario, std::optional<std::string>, const py::dict&>(),
           py::arg("scenario"), py::arg("planner") = py::none(), py::arg("settings") = py::dict())
      .def("reset", &Env::Reset, py::arg("seed") = py::none(),
           "Starts a new episode at t = 0; returns (obs, info). obs: time, pose (x, y, theta), "
           "twist (the applied v, omega; vx, vy for a holonomic robot), goal, goal_tolerance, "
           "nearest (d_obs, theta_obs), "
           "obstacles (K x 3 poses: obstacles, agents, other robots), obstacle_velocities "
           "(K x 2), obstacles_present (K: false for a recorded person not in the world now), "
           "with a global planner (planner.navigation) subgoal (what the planner steers for) and "
           "global_path (N x 2, the path now), "
           "and, with a lidar, lidar (its ranges). info: the metrics so far, as run()'s "
           "summary, and tick.")
      .def("step", &Env::Step, py::arg("action") = py::none(),
           "Advances one tick; returns (obs, info, done). done: the goal is reached, a contact "
           "ended the episode, or time is up.");
}

}  // namespace dbugsim_python
