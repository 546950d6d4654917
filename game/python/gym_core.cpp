// dbugsim._core._NavBatch: the C++ half of dbugsim.gym (game/learning/nav_task.h). Python
// hands it preallocated numpy arrays and it fills them with the GIL released; dbugsim/gym.py
// builds Gymnasium's NavEnv and VectorNavEnv on it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "game/generators/generator.h"
#include "game/learning/nav_task.h"
#include "game/planners/planner.h"
#include "game/robot/kinematics.h"
#include "report.h"
#include "support.h"

namespace dbugsim_python {

namespace {

template <class T>
using Array = py::array_t<T, py::array::c_style>;

// A writable C-ordered array of `count` items of T, or a ValueError naming it.
template <class T>
std::span<T> Out(Array<T>& array, std::size_t count, const char* name) {
  if (!array.writeable() || static_cast<std::size_t>(array.size()) != count) {
    throw py::value_error(std::string(name) + ": a writable array of " + std::to_string(count) +
                          " items");
  }
  return {array.mutable_data(), count};
}

template <class T>
std::span<const T> In(const Array<T>& array, std::size_t count, const char* name) {
  if (static_cast<std::size_t>(array.size()) != count) {
    throw py::value_error(std::string(name) + ": an array of " + std::to_string(count) + " items");
  }
  return {array.data(), count};
}

std::shared_ptr<const game::SceneSource> SourceOf(
    const std::optional<std::vector<game::Scenario>>& scenes,
    const std::optional<std::string>& generator, const py::dict& parameters, int cases,
    const py::dict& settings, const std::optional<std::string>& model, bool endOnCollision) {
  if (scenes.has_value() == generator.has_value())
    throw py::value_error("give scenarios or a generator, not both");
  std::optional<game::SceneSource> source;
  if (scenes) {
    source = game::SceneSource::List(*scenes);
  } else {
    const auto names = game::GeneratorNames();
    if (std::find(names.begin(), names.end(), *generator) == names.end())
      throw py::value_error("generator: no family named '" + *generator + "'");
    const game::GeneratorDescriptor& family = game::GeneratorOf(*generator);
    game::ParameterValues values(family.parameters);
    for (const std::string& assignment : Assignments(parameters)) {
      const std::size_t equals = assignment.find('=');
      if (const auto problem =
              values.Set(assignment.substr(0, equals), assignment.substr(equals + 1))) {
        throw py::value_error("generator " + family.name + ": " + *problem);
      }
    }
    try {
      source = game::SceneSource::Family(family, std::move(values), cases);
    } catch (const game::GeneratorError& error) {
      throw py::value_error("generator " + family.name + ": " + error.what());
    }
  }
  std::optional<game::RobotModel> robotModel;
  if (model) {
    robotModel = game::ParseRobotModel(*model);
    if (!robotModel) throw py::value_error("model: no robot model named '" + *model + "'");
  }
  source->Set(Assignments(settings), robotModel, endOnCollision);
  return std::make_shared<const game::SceneSource>(std::move(*source));
}

game::NavReward RewardOf(const py::dict& given) {
  game::NavReward reward;
  for (const auto& [key, value] : given) {
    const std::string name = py::str(key);
    double* field = name == "success"               ? &reward.success
                    : name == "collision"           ? &reward.collision
                    : name == "timeout"             ? &reward.timeout
                    : name == "discomfort_distance" ? &reward.discomfortDistance
                    : name == "discomfort_factor"   ? &reward.discomfortFactor
                                                    : nullptr;
    if (field == nullptr) {
      throw py::value_error("reward: no term '" + name +
                            "' (success, collision, timeout, discomfort_distance, "
                            "discomfort_factor)");
    }
    *field = value.cast<double>();
    if (!std::isfinite(*field)) throw py::value_error("reward: " + name + " must be finite");
  }
  if (reward.discomfortDistance < 0.0)
    throw py::value_error("reward: discomfort_distance must be at least 0");
  return reward;
}

}  // namespace

void AddNavBatch(py::module_& m) {
  py::class_<game::NavBatch>(m, "_NavBatch",
                             "N navigation tasks stepped together in C++ (dbugsim.gym's core).")
      .def(py::init([](std::optional<std::vector<game::Scenario>> scenes,
                       std::optional<std::string> generator, const py::dict& parameters, int cases,
                       const py::dict& settings, std::optional<std::string> model,
                       bool endOnCollision, std::size_t neighbours, bool lidar,
                       const std::string& actions, const py::dict& reward, double speed,
                       double omega, bool keepPath, std::optional<std::string> expert,
                       std::size_t count, std::size_t threads) {
             if (actions != "continuous" && actions != "discrete")
               throw py::value_error("actions: 'continuous' or 'discrete', got '" + actions + "'");
             if (neighbours > 1000) throw py::value_error("neighbours: at most 1000");
             if (!(speed > 0.0 && std::isfinite(speed)) || !(omega > 0.0 && std::isfinite(omega)))
               throw py::value_error("speed and omega must be positive and finite");
             game::NavTaskConfig config;
             config.neighbours = neighbours;
             config.lidar = lidar;
             config.actions =
                 actions == "discrete" ? game::NavActions::Discrete : game::NavActions::Continuous;
             config.reward = RewardOf(reward);
             config.speed = speed;
             config.omega = omega;
             config.keepPath = keepPath;
             if (expert) game::PlannerOf(*expert);  // an unknown name fails here
             config.expert = expert;
             return std::make_unique<game::NavBatch>(
                 SourceOf(scenes, generator, parameters, cases, settings, model, endOnCollision),
                 config, count, threads);
           }),
           py::arg("scenes"), py::arg("generator"), py::arg("parameters"), py::arg("cases"),
           py::arg("settings"), py::arg("model"), py::arg("end_on_collision"),
           py::arg("neighbours"), py::arg("lidar"), py::arg("actions"), py::arg("reward"),
           py::arg("speed"), py::arg("omega"), py::arg("keep_path"), py::arg("expert"),
           py::arg("num_envs"), py::arg("threads"))
      .def_property_readonly("num_envs", &game::NavBatch::Count)
      .def_property_readonly("size", [](game::NavBatch& b) { return b.Layout().Size(); })
      .def_property_readonly("neighbours", [](game::NavBatch& b) { return b.Layout().neighbours; })
      .def_property_readonly("beams", [](game::NavBatch& b) { return b.Layout().beams; })
      .def_property_readonly("low",
                             [](game::NavBatch& b) {
                               const auto& low = b.Task(0).Low();
                               return Array<float>(static_cast<py::ssize_t>(low.size()),
                                                   low.data());
                             })
      .def_property_readonly("high",
                             [](game::NavBatch& b) {
                               const auto& high = b.Task(0).High();
                               return Array<float>(static_cast<py::ssize_t>(high.size()),
                                                   high.data());
                             })
      .def_property_readonly(
          "model",
          [](game::NavBatch& b) { return std::string(game::RobotModelName(b.Task(0).Model())); })
      .def_property_readonly("action_count",
                             [](game::NavBatch& b) { return b.Task(0).ActionCount(); })
      .def_property_readonly("top_speed", [](game::NavBatch& b) { return b.Task(0).TopSpeed(); })
      .def_property_readonly("top_omega", [](game::NavBatch& b) { return b.Task(0).TopOmega(); })
      .def_property_readonly("dt", [](game::NavBatch& b) { return b.Task(0).Dt(); })
      .def("seed",
           [](game::NavBatch& b, const std::vector<std::uint64_t>& seeds) { b.Seed(seeds); })
      .def(
          "reset",
          [](game::NavBatch& b, Array<float>& observations, std::optional<Array<bool>> mask,
             std::optional<std::size_t> scene) {
            const std::size_t n = b.Count();
            const std::span<float> obs = Out(observations, n * b.Layout().Size(), "observations");
            std::span<const bool> which;
            if (mask) which = In(*mask, n, "reset_mask");
            py::gil_scoped_release release;
            b.Reset(obs, which, scene);
          },
          py::arg("observations"), py::arg("mask") = py::none(), py::arg("scene") = py::none())
      .def("step",
           [](game::NavBatch& b, const Array<float>& actions, Array<float>& observations,
              Array<double>& rewards, Array<bool>& terminated, Array<bool>& truncated) {
             const std::size_t n = b.Count();
             const std::size_t width = b.Task(0).ActionCount() > 0 ? 1 : 2;
             const std::span<const float> in = In(actions, n * width, "actions");
             const std::span<float> obs = Out(observations, n * b.Layout().Size(), "observations");
             const std::span<double> r = Out(rewards, n, "rewards");
             const std::span<bool> term = Out(terminated, n, "terminated");
             const std::span<bool> trunc = Out(truncated, n, "truncated");
             py::gil_scoped_release release;
             b.Step(in, obs, r, term, trunc);
           })
      .def("expert_actions",
           [](game::NavBatch& b, Array<float>& actions) {
             const std::size_t width = b.Task(0).ActionCount() > 0 ? 1 : 2;
             const std::span<float> out = Out(actions, b.Count() * width, "actions");
             py::gil_scoped_release release;
             b.ExpertActions(out);
           })
      .def(
          "episodes",
          [](game::NavBatch& b, Array<std::int8_t>& ends, Array<double>& returns,
             Array<std::int64_t>& lengths) {
            const std::size_t n = b.Count();
            const auto e = Out(ends, n, "ends");
            const auto r = Out(returns, n, "returns");
            const auto l = Out(lengths, n, "lengths");
            for (std::size_t i = 0; i < n; ++i) {
              e[i] = static_cast<std::int8_t>(b.Task(i).End());
              r[i] = b.Task(i).Return();
              l[i] = static_cast<std::int64_t>(b.Task(i).Steps());
            }
          },
          "Each task's episode so far: its end (an index into end_names; 0 while it runs), "
          "its return and its steps.")
      .def("metrics",
           [](game::NavBatch& b, std::size_t i) {
             if (i >= b.Count()) throw py::index_error("no environment " + std::to_string(i));
             game::RunResult result;
             result.metrics = b.Task(i).Metrics();
             py::dict info = FromJson(cli::RunJson("python", 0, result)).cast<py::dict>();
             // What a run of a planner has and a learner's episode has not.
             for (const char* key : {"planner", "seed", "exec_time_s"}) info.attr("pop")(key);
             info["scene"] = b.Task(i).Scene().name;
             return info;
           })
      .def("frame", [](game::NavBatch& b, std::size_t i) {
        if (i >= b.Count()) throw py::index_error("no environment " + std::to_string(i));
        const engine::Image image = b.Task(i).Frame();
        Array<std::uint8_t> rgb({image.height, image.width, 3});
        auto out = rgb.mutable_unchecked<3>();
        for (int y = 0; y < image.height; ++y)
          for (int x = 0; x < image.width; ++x) {
            const engine::Colour c = image.At(x, y);
            out(y, x, 0) = c.r, out(y, x, 1) = c.g, out(y, x, 2) = c.b;
          }
        return rgb;
      });
  py::list ends;
  for (int e = 0; e <= static_cast<int>(game::NavEnd::LeftWorld); ++e)
    ends.append(game::NavEndName(static_cast<game::NavEnd>(e)));
  m.attr("_end_names") = ends;
}

}  // namespace dbugsim_python
