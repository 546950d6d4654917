// The Python module `dbugsim`: scenarios, runs with their per-tick states as numpy arrays,
// experiments as rows for pandas, recordings, and a stepping environment in the style of
// Gymnasium whose robot a planner written in Python can drive. The same code as the CLI runs
// underneath: a run here and `dbugsim run` give the same states bit for bit.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "engine/file_output.h"
#include "engine/input_error.h"
#include "game/core/request_error.h"
#include "game/eval/benchmark.h"
#include "game/eval/experiment.h"
#include "game/io/recorder.h"
#include "game/planners/planner.h"
#include "game/scenario/scenario.h"
#include "game/scenario/scenario_writer.h"
#include "game/world/simulation.h"
#include "overrides.h"
#include "report.h"
#include "usage_error.h"

namespace py = pybind11;

namespace {

// JSON values (the CLI's --json objects) as Python values.
py::object FromJson(const nlohmann::ordered_json& json) {
  if (json.is_null()) return py::none();
  if (json.is_boolean()) return py::bool_(json.get<bool>());
  if (json.is_number_unsigned()) return py::int_(json.get<std::uint64_t>());
  if (json.is_number_integer()) return py::int_(json.get<std::int64_t>());
  if (json.is_number()) return py::float_(json.get<double>());
  if (json.is_string()) return py::str(json.get<std::string>());
  if (json.is_array()) {
    py::list list;
    for (const auto& item : json) list.append(FromJson(item));
    return list;
  }
  py::dict dict;
  for (const auto& [key, value] : json.items()) dict[py::str(key)] = FromJson(value);
  return dict;
}

// A settings dict ({"planner.dbug0.population": 30}) as the CLI's --set assignments.
std::vector<std::string> Assignments(const py::dict& settings) {
  std::vector<std::string> assignments;
  for (const auto& [key, value] : settings) {
    std::string text;
    if (py::isinstance<py::bool_>(value)) {
      text = value.cast<bool>() ? "true" : "false";
    } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      for (const auto& item : value) {
        if (!text.empty()) text += ',';
        text += py::str(item).cast<std::string>();
      }
    } else {
      text = py::str(value).cast<std::string>();
    }
    assignments.push_back(py::str(key).cast<std::string>() + "=" + text);
  }
  return assignments;
}

game::Scenario WithSettings(game::Scenario scenario, const py::dict& settings) {
  game::ApplyAssignments(Assignments(settings), scenario.planner);
  if (const auto problem = game::OracleProblem(scenario, scenario.planner)) {
    throw game::RequestError("settings", problem->message);
  }
  return scenario;
}

// What RunBenchmark and MergeBenchmark left, for Python: the summary as a dict.
py::dict ResultDict(const game::BenchmarkResult& result) {
  using Status = game::BenchmarkResult::Status;
  py::dict dict;
  dict["status"] = result.status == Status::Complete        ? "complete"
                   : result.status == Status::ShardComplete ? "shard_complete"
                                                            : "stopped";
  dict["scope"] = result.scope;
  dict["episodes_done"] = result.done;
  dict["episodes_total"] = result.total;
  dict["episodes_run"] = result.ran;
  dict["seconds"] = result.seconds;
  dict["episodes_csv"] = result.episodes.string();
  dict["summary"] = FromJson(nlohmann::ordered_json::parse(result.summary));
  dict["report"] = result.report.empty() ? py::object(py::none()) : py::str(result.report);
  return dict;
}

std::uint64_t SeedOr(const game::Scenario& scenario, const std::string& planner,
                     std::optional<std::uint64_t> seed) {
  return seed.value_or(game::DefaultSeed(planner, scenario.planner));
}

// Recorded rows as numpy arrays, a column each by the recording's names.
py::dict Columns(const std::vector<engine::Field>& fields,
                 const std::vector<engine::Value>& values) {
  py::dict columns;
  const std::size_t rows = fields.empty() ? 0 : values.size() / fields.size();
  for (std::size_t c = 0; c < fields.size(); ++c) {
    if (fields[c].type == engine::FieldType::I64) {
      py::array_t<std::int64_t> column(static_cast<py::ssize_t>(rows));
      auto out = column.mutable_unchecked<1>();
      for (std::size_t r = 0; r < rows; ++r) out(r) = values[r * fields.size() + c].AsI64();
      columns[py::str(fields[c].name)] = column;
    } else {
      py::array_t<double> column(static_cast<py::ssize_t>(rows));
      auto out = column.mutable_unchecked<1>();
      for (std::size_t r = 0; r < rows; ++r) out(r) = values[r * fields.size() + c].AsF64();
      columns[py::str(fields[c].name)] = column;
    }
  }
  return columns;
}

// A recording's summary values as numbers where they are numbers.
py::dict Summary(const engine::Metadata& summary) {
  py::dict dict;
  for (const auto& [key, value] : summary) {
    try {
      dict[py::str(key)] = FromJson(nlohmann::ordered_json::parse(value));
    } catch (const nlohmann::json::exception&) {
      dict[py::str(key)] = py::str(value);
    }
  }
  return dict;
}

// What a run gives: its summary, and its states as a recording holds them.
struct RunOutput {
  py::dict summary;
  py::dict states;
};

RunOutput Run(const game::Scenario& given, const std::string& planner,
              std::optional<std::uint64_t> chosenSeed, const py::dict& settings) {
  const game::Scenario scenario = WithSettings(given, settings);
  const std::uint64_t seed = SeedOr(scenario, planner, chosenSeed);
  const game::PlannerDescriptor& descriptor = game::PlannerOf(planner);
  std::vector<engine::Value> values;
  game::RunResult result;
  {
    py::gil_scoped_release release;
    result = game::RunScenario(scenario, planner, seed,
                               [&](game::Simulation& simulation, engine::Entity robot) {
                                 const auto row = game::StateRow(descriptor, simulation, robot);
                                 values.insert(values.end(), row.begin(), row.end());
                               });
  }
  return {FromJson(cli::RunJson(planner, seed, result)).cast<py::dict>(),
          Columns(game::RecordingFields(descriptor, scenario), values)};
}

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
    std::vector<game::RobotSetup> robots =
        game::RobotsOf(m_scenario, planner, SeedOr(m_scenario, planner, seed));
    m_commanded = nullptr;
    if (!m_planner) {
      auto brain = std::make_unique<CommandedBrain>();
      m_commanded = brain.get();
      robots.front().brain = std::move(brain);
    }
    m_simulation.emplace(m_scenario, std::move(robots));
    return py::make_tuple(Observation(), Info());
  }

  py::tuple Step(const py::object& action) {
    if (!m_simulation) throw std::logic_error("call reset() before step()");
    if (m_commanded) {
      if (action.is_none())
        throw py::value_error("this Env's robot is driven from Python: give (v, omega)");
      const auto twist = action.cast<std::pair<double, double>>();
      if (!std::isfinite(twist.first) || !std::isfinite(twist.second)) {
        throw py::value_error("the action (v, omega) must be finite");
      }
      m_commanded->command = {twist.first, twist.second};
    } else if (!action.is_none()) {
      throw py::value_error("this Env's robot is driven by " + *m_planner + ": give None");
    }
    m_simulation->Tick();
    return py::make_tuple(Observation(), Info(), m_simulation->Done());
  }

 private:
  py::dict Observation() {
    game::Simulation& sim = *m_simulation;
    const engine::Entity robot = sim.Robots().front();
    const game::BrainInput input = sim.NextBrainInput(robot);
    py::dict obs;
    obs["time"] = sim.Time();
    obs["pose"] = py::make_tuple(input.pose.x, input.pose.y, input.pose.theta);
    obs["twist"] = py::make_tuple(input.velocity.v, input.velocity.omega);
    obs["goal"] = py::make_tuple(input.goal.x, input.goal.y);
    obs["goal_tolerance"] = input.goalTolerance;
    obs["nearest"] = py::make_tuple(input.nearest.distance, input.nearest.bearing);
    const std::size_t count = input.obstacles->Count();
    py::array_t<double> poses({static_cast<py::ssize_t>(count), py::ssize_t{3}});
    py::array_t<double> velocities({static_cast<py::ssize_t>(count), py::ssize_t{2}});
    auto p = poses.mutable_unchecked<2>();
    auto v = velocities.mutable_unchecked<2>();
    for (std::size_t i = 0; i < count; ++i) {
      const engine::Pose2 pose = input.obstacles->ObservedPose(i);
      const engine::Vec2 velocity = input.obstacles->ObservedVelocity(i);
      p(i, 0) = pose.x, p(i, 1) = pose.y, p(i, 2) = pose.theta;
      v(i, 0) = velocity.x, v(i, 1) = velocity.y;
    }
    obs["obstacles"] = poses;
    obs["obstacle_velocities"] = velocities;
    if (input.lidar)
      obs["lidar"] =
          py::array_t<double>(static_cast<py::ssize_t>(input.scan.size()), input.scan.data());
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
    return info;
  }

  game::Scenario m_scenario;
  std::optional<std::string> m_planner;
  std::optional<game::Simulation> m_simulation;
  CommandedBrain* m_commanded = nullptr;
};

}  // namespace

PYBIND11_MODULE(dbugsim, m) {
  m.doc() =
      "dbugsim: a 2D simulator of differential drive robots among moving obstacles, reference "
      "implementation of the D-Bug0 planner. Runs here are the CLI's runs: the same scenario, "
      "planner and seed give the same states bit for bit.";
  static py::exception<engine::InputError> inputError(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const engine::InputError& error) {
      inputError(error.what());
    } catch (const cli::UsageError& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    } catch (const engine::OutputError& error) {
      PyErr_SetString(PyExc_OSError, error.what());
    } catch (const std::invalid_argument& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    }
  });
  m.attr("__version__") = DBUGSIM_VERSION;
  m.attr("planners") = game::PlannerNames();

  py::class_<game::Scenario>(m, "Scenario",
                             "A scenario, validated as the CLI validates it (see "
                             "docs/scenario-format.md).")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& path) {
            return game::ParseScenario(text, path);
          },
          py::arg("text"), py::arg("path") = "<string>",
          "Parses scenario YAML; problems raise dbugsim.InputError('path:line:col: problem'). "
          "A map is found relative to path's folder.")
      .def(
          "to_yaml", [](const game::Scenario& s) { return game::ScenarioToYaml(s); },
          "The scenario as YAML that loads back to it exactly.")
      .def_readonly("name", &game::Scenario::name)
      .def_readonly("path", &game::Scenario::path)
      .def_readonly("dt", &game::Scenario::dt, "The tick, s.")
      .def_readonly("duration", &game::Scenario::duration, "s")
      .def_property_readonly("obstacle_count",
                             [](const game::Scenario& s) { return s.obstacles.size(); })
      .def_readonly("warnings", &game::Scenario::warnings)
      .def("__repr__", [](const game::Scenario& s) { return "<dbugsim.Scenario " + s.name + ">"; });

  m.def(
      "load_scenario", [](const std::string& path) { return game::LoadScenario(path); },
      py::arg("path"),
      "Reads and validates a scenario file; problems raise dbugsim.InputError("
      "'file:line:col: problem').");

  m.def(
      "run",
      [](const game::Scenario& scenario, const std::string& planner,
         std::optional<std::uint64_t> seed, const py::dict& settings) {
        RunOutput out = Run(scenario, planner, seed, settings);
        return py::make_tuple(out.summary, out.states);
      },
      py::arg("scenario"), py::arg("planner") = "dbug0", py::arg("seed") = py::none(),
      py::arg("settings") = py::dict(),
      "Runs the scenario's robot with a planner (dbugsim.planners) and seed (default: the "
      "planner's seed setting) and returns (summary, states): summary is the dict of `dbugsim "
      "run --json` (outcome, path_length_m, arrival_time_s, ...), states a dict of numpy arrays, "
      "one per column of a recording (tick, time_s, x_m, y_m, theta_rad, v_mps, omega_radps, "
      "wheel_left_radps, wheel_right_radps, the planner's values, d_obs_m, theta_obs_rad, "
      "obstacleK_x_m / _y_m / _theta_rad, contactK, ...), a row per state. settings overrides "
      "planner settings as --set does: {'planner.dbug0.population': 30}.");

  m.def(
      "read_recording",
      [](const std::string& path) {
        const engine::RecordingRead read = game::ReadRunRecording(path);
        if (read.problem) throw *read.problem;
        return py::make_tuple(
            read.recording.summary ? Summary(*read.recording.summary) : py::dict(),
            Columns(read.recording.header.fields, read.recording.values));
      },
      py::arg("path"),
      "Reads a recording (`dbugsim run --record`) with every check the CLI makes; returns "
      "(summary, states) as run() does. A damaged file raises dbugsim.InputError naming the byte "
      "and the problem.");

  m.def(
      "experiment",
      [](const std::vector<game::Scenario>& scenarios,
         std::optional<std::vector<std::string>> planners, int runs, std::uint64_t seedBase,
         std::optional<int> jobs, const py::dict& settings) {
        if (runs < 1 || runs > 100000) throw py::value_error("runs must be between 1 and 100000");
        std::vector<game::Scenario> scenes;
        for (const auto& scenario : scenarios) scenes.push_back(WithSettings(scenario, settings));
        std::vector<const game::Scenario*> pointers;
        for (const auto& scene : scenes) pointers.push_back(&scene);
        game::ExperimentPlan plan;
        plan.planners = planners.value_or(game::PaperPlanners());
        for (const auto& planner : plan.planners) game::PlannerOf(planner);
        plan.runs = runs;
        plan.seedBase = seedBase;
        plan.jobs = cli::WorkerCount(jobs);
        std::vector<game::ExperimentRun> done;
        {
          py::gil_scoped_release release;
          done = game::RunExperiment(pointers, plan);
        }
        py::list rows;
        for (const auto& run : done) {
          py::dict row;
          row["scenario"] = scenes[run.scene].path;
          row["run"] = run.index + 1;
          for (const auto item :
               FromJson(cli::RunJson(run.planner, run.seed, run.result)).cast<py::dict>()) {
            row[item.first] = item.second;
          }
          rows.append(row);
        }
        return rows;
      },
      py::arg("scenarios"), py::arg("planners") = py::none(), py::arg("runs") = 30,
      py::arg("seed_base") = 1, py::arg("jobs") = py::none(), py::arg("settings") = py::dict(),
      "Runs every planner (default the paper's) `runs` times on each scenario with seeds "
      "seed_base + run index, on `jobs` workers, and returns a row per run (a dict: scenario, "
      "run, then the columns of runs.csv); pandas.DataFrame(rows) takes them as they are.");

  m.def(
      "benchmark",
      [](const std::string& suite, const std::string& out,
         std::optional<std::vector<std::string>> planners, std::uint64_t seeds,
         std::uint64_t seedBase, const py::dict& settings, bool noWorkBudget,
         double discomfortDistance, std::optional<std::string> shard, bool resume,
         std::optional<int> jobs) {
        game::BenchmarkRequest request;
        request.suite = suite;
        request.out = out;
        request.planners = planners.value_or(std::vector<std::string>{});
        request.seeds = seeds;
        request.seedBase = seedBase;
        request.settings = Assignments(settings);
        request.unlimitedWork = noWorkBudget;
        request.discomfortDistance = discomfortDistance;
        if (shard) {
          request.shard = game::ParseShard(*shard);
          if (!request.shard) {
            throw game::RequestError(
                "shard", "expected K/N with 1 <= K <= N <= " + std::to_string(game::kMaxShards) +
                             ", got '" + *shard + "'");
          }
        }
        request.resume = resume;
        request.jobs = cli::WorkerCount(jobs);
        std::vector<std::string> warnings;
        game::BenchmarkResult result;
        {
          py::gil_scoped_release release;
          // Ctrl-C stops it as it stops the CLI's: after the episodes under way, with what is
          // done kept for resume=True.
          const engine::InterruptRequest interrupt(
              "\ndbugsim: stopping once the episodes under way end (Ctrl-C again to abandon "
              "them)\n");
          game::BenchmarkHooks hooks;
          hooks.warning = [&](const std::string& warning) { warnings.push_back(warning); };
          hooks.stop = [] { return engine::InterruptRequest::Requested(); };
          result = game::RunBenchmark(request, hooks);
        }
        const py::object warn = py::module_::import("warnings").attr("warn");
        for (const std::string& warning : warnings) warn(warning);
        if (result.status == game::BenchmarkResult::Status::Stopped) {
          PyErr_SetString(PyExc_KeyboardInterrupt,
                          ("benchmark stopped with " + std::to_string(result.done) + " of " +
                           std::to_string(result.total) + " episodes done, kept in " +
                           result.episodes.string() + "; call it again with resume=True")
                              .c_str());
          throw py::error_already_set();
        }
        return ResultDict(result);
      },
      py::arg("suite"), py::arg("out"), py::arg("planners") = py::none(), py::arg("seeds") = 1,
      py::arg("seed_base") = 1, py::arg("settings") = py::dict(), py::arg("no_work_budget") = false,
      py::arg("discomfort_distance") = 0.2, py::arg("shard") = py::none(),
      py::arg("resume") = false, py::arg("jobs") = py::none(),
      "Runs a benchmark as `dbugsim benchmark` does (the same function underneath): every "
      "(scene, planner, seed) of the suite (a folder, suite file or scenario) as an episode, into "
      "the folder out (episodes.csv, summary.json, and for a whole benchmark report.md and "
      "figures/). shard is 'K/N'; resume=True continues the benchmark in out. Returns a dict: "
      "status ('complete' or 'shard_complete'), the episode counts, the path of episodes.csv, "
      "summary (summary.json as a dict) and report (report.md's text, or None). Ctrl-C stops it "
      "after the episodes under way and raises KeyboardInterrupt; what is done is kept.");

  m.def(
      "merge",
      [](const std::vector<std::string>& shards, const std::string& out,
         std::optional<std::string> suite, std::optional<int> jobs) {
        game::MergeRequest request;
        request.shards = shards;
        request.out = out;
        request.suite = suite;
        request.jobs = cli::WorkerCount(jobs);
        game::BenchmarkResult result;
        {
          py::gil_scoped_release release;
          result = game::MergeBenchmark(request);
        }
        return ResultDict(result);
      },
      py::arg("shards"), py::arg("out"), py::arg("suite") = py::none(),
      py::arg("jobs") = py::none(),
      "Merges the folders of a benchmark's shards (benchmark(..., shard='K/N')) into one "
      "benchmark in out with its report, as `dbugsim merge` does. Returns benchmark()'s dict.");

  py::class_<Env>(m, "Env",
                  "A stepping environment in the style of Gymnasium. With planner=None the robot "
                  "is driven from Python: step((v, omega)) commands a twist (m/s, rad/s) for one "
                  "tick, applied within the robot's limits as any planner's is; with a planner's "
                  "name it drives itself and step(None) advances a tick.")
      .def(py::init<game::Scenario, std::optional<std::string>, const py::dict&>(),
           py::arg("scenario"), py::arg("planner") = py::none(), py::arg("settings") = py::dict())
      .def("reset", &Env::Reset, py::arg("seed") = py::none(),
           "Starts a new episode at t = 0; returns (obs, info). obs: time, pose (x, y, theta), "
           "twist (the applied v, omega), goal, goal_tolerance, nearest (d_obs, theta_obs), "
           "obstacles (K x 3 poses: obstacles, agents, other robots), obstacle_velocities "
           "(K x 2) and, with a lidar, lidar (its ranges). info: the metrics so far, as run()'s "
           "summary, and tick.")
      .def("step", &Env::Step, py::arg("action") = py::none(),
           "Advances one tick; returns (obs, info, done). done: the goal is reached, a contact "
           "ended the episode, or time is up.");
}
