// The Python module `dbugsim`: scenarios, runs with their per-tick states as numpy arrays,
// experiments as rows for pandas, benchmarks, recordings, and (env.cpp) a stepping environment
// in the style of Gymnasium whose robot a planner written in Python can drive. The same code as
// the CLI runs underneath: a run here and `dbugsim run` give the same states bit for bit.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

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
#include "support.h"
#include "usage_error.h"

namespace py = pybind11;
using namespace dbugsim_python;

namespace {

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

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "dbugsim: a 2D simulator of differential drive robots among moving obstacles, reference "
      "implementation of the D-Bug0 planner. Runs here are the CLI's runs: the same scenario, "
      "planner and seed give the same states bit for bit.";
  static py::exception<engine::InputError> inputError(m, "InputError", PyExc_ValueError);
  // Shown as the package's: dbugsim.InputError (the package re-exports _core's names).
  inputError.attr("__module__") = "dbugsim";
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
        if (scenarios.empty()) throw py::value_error("scenarios: give at least one");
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

  AddEnv(m);
  AddNavBatch(m);
}
