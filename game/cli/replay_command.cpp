// `dbugsim replay`: check, export and show a recording.
#include "replay_command.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "engine/canvas.h"
#include "engine/file_output.h"
#include "engine/input_error.h"
#include "engine/printable.h"
#include "engine/recording.h"
#include "game/io/mcap_export.h"
#include "game/io/recorder.h"
#include "game/planners/planner.h"
#include "game/render/scene_figures.h"
#include "game/world/work_budget.h"
#include "outputs.h"
#include "progress.h"
#include "usage_error.h"

namespace cli {

namespace {

namespace fs = std::filesystem;

// The per-tick log, streamed a block of rows at a time: memory stays that of the recording.
void WriteCsv(const std::string& path, const engine::Recording& recording) {
  engine::OutputFile file(path);
  const auto& fields = recording.header.fields;
  std::string text;
  for (std::size_t f = 0; f < fields.size(); ++f) text += (f ? "," : "") + fields[f].name;
  text += "\n";
  for (std::size_t row = 0; row < recording.RowCount(); ++row) {
    const auto values = recording.Row(row);
    for (std::size_t f = 0; f < fields.size(); ++f) {
      if (f) text += ',';
      text += game::FormatValue(fields[f], values[f]);
    }
    text += '\n';
    if (text.size() > (1u << 20)) {
      file.Write(text);
      text.clear();
    }
  }
  file.Write(text);
  file.Commit();
}

void PrintInfo(const engine::Recording& recording) {
  std::cout << "format version  " << recording.version << "\n";
  for (const auto& [key, value] : recording.header.metadata) {
    if (key == "scenario_text") continue;
    std::cout << engine::Printable(key) << " = " << engine::Printable(value) << "\n";
  }
  std::cout << "fields          " << recording.header.fields.size() << "\n";
  std::cout << "states          " << recording.RowCount() << "\n";
  if (recording.summary) {
    std::cout << "summary:\n";
    for (const auto& [key, value] : *recording.summary) {
      std::cout << "  " << engine::Printable(key) << " = " << engine::Printable(value) << "\n";
    }
  } else {
    std::cout << "summary:        none (the recording is incomplete)\n";
  }
  if (const auto text = engine::Lookup(recording.header.metadata, "scenario_text")) {
    std::cout << "scenario_text:\n";
    std::istringstream lines(*text);
    for (std::string line; std::getline(lines, line);) {
      std::cout << "  | " << engine::Printable(line) << "\n";
    }
  }
}

std::string Title(const engine::Recording& recording, const game::Scenario& scenario) {
  const auto planner = engine::Lookup(recording.header.metadata, "planner").value_or("?");
  const auto seed = engine::Lookup(recording.header.metadata, "seed").value_or("?");
  return game::Shortened(scenario.name, 100) + ": " + planner +
         (game::PlannerOptimises(planner) ? " (seed " + seed + ")" : "");
}

[[noreturn]] void BadOption(const std::string& option, const std::string& problem) {
  throw UsageError(option, problem);
}

// The plane the pictures show: --view, or the run's own box.
game::PanelLayout Layout(const ReplayOptions& options, const game::RecordedRun& run) {
  if (options.view.empty()) return game::LayoutFor(run.Box());
  const auto& v = options.view;
  for (const double value : v) {
    if (!std::isfinite(value) || std::abs(value) > 1e6) {
      BadOption("--view", "X0,Y0,X1,Y1 must be finite numbers within 1e6 m");
    }
  }
  if (!(v[0] < v[2] && v[1] < v[3])) BadOption("--view", "X0,Y0,X1,Y1 need X0 < X1 and Y0 < Y1");
  return game::LayoutFor({v[0], v[1], v[2], v[3]});
}

// A number as the user would write it (1.5, 1e-09), to 4 digits.
std::string Show(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string Pixels(engine::Vec2 size) {
  return std::to_string(static_cast<long long>(size.x)) + " x " +
         std::to_string(static_cast<long long>(size.y));
}

// The times of the pictures before end, refused above limit with a message naming the option.
std::vector<double> Times(const char* option, double every, double end, std::size_t limit,
                          const char* what) {
  const std::size_t count = game::SampleCount(every, end);
  if (count > limit) {
    char suggestion[64];
    std::snprintf(suggestion, sizeof suggestion, "%.3g", end / static_cast<double>(limit));
    BadOption(option, "--every " + Show(every) + " gives " + std::to_string(count) + " " + what +
                          " over " + Show(end) + " s; the limit is " + std::to_string(limit) +
                          " (use --every " + suggestion + " or more)");
  }
  return game::SampleTimes(every, end);
}

// frame_00012.png -> 12; nullopt for any other name.
std::optional<std::size_t> FrameIndex(const std::string& name) {
  if (!name.starts_with("frame_") || !name.ends_with(".png") || name.size() != 15) return {};
  std::size_t index = 0;
  const auto [end, error] = std::from_chars(name.data() + 6, name.data() + 11, index);
  if (error != std::errc() || end != name.data() + 11) return {};
  return index;
}

std::string FrameName(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.png", index);
  return name;
}

void WriteFrames(const ReplayOptions& options, const game::RecordedRun& run,
                 const game::Scenario& scenario, const game::PanelLayout& layout,
                 const std::vector<double>& times) {
  const fs::path folder(*options.frames);
  engine::CreateFolder(folder);
  // A folder with other files, or frames of an earlier replay, would end up a mixed animation.
  if (!options.force && fs::directory_iterator(folder) != fs::directory_iterator()) {
    BadOption("--frames",
              folder.string() + " is not empty; give --force to replace the frames in it");
  }
  Progress progress("frames", times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    engine::WritePng(folder / FrameName(i),
                     game::RenderFrame(scenario, run.StateAt(times[i]), layout));
    progress.Update(i + 1);
  }
  // --force: the frames of an earlier, longer replay beyond ours go; nothing else is touched.
  for (const auto& entry : fs::directory_iterator(folder)) {
    const auto index = FrameIndex(entry.path().filename().string());
    if (index && *index >= times.size()) fs::remove(entry.path());
  }
}

void Draw(const ReplayOptions& options, const engine::Recording& recording,
          const game::Scenario& scenario) {
  if (options.every && !(*options.every > 0.0 && std::isfinite(*options.every))) {
    BadOption("--every", "must be a positive number of seconds");
  }
  const game::RecordedRun run(recording, scenario, options.recording);
  const game::PanelLayout layout = Layout(options, run);
  if (options.sheet) {
    // The paper's figures show the whole scenario, also after the robot arrived.
    const auto times = Times("--sheet", options.every.value_or(1.5), scenario.duration,
                             game::kMaxSheetPanels, "panels");
    const engine::Vec2 panel = game::PanelSize(layout);
    const engine::Vec2 sheet = game::SheetSize(layout, times.size());
    if (sheet.x * sheet.y > static_cast<double>(engine::kMaxCanvasPixels)) {
      BadOption("--sheet", std::to_string(times.size()) + " panels of " + Pixels(panel) +
                               " pixels make a sheet of " + Pixels(sheet) + ", more than the " +
                               std::to_string(engine::kMaxCanvasPixels) +
                               " pixels of one picture; use a larger --every or a smaller --view");
    }
    engine::WritePng(*options.sheet,
                     game::RenderSheet(run, scenario, times, Title(recording, scenario), layout));
  }
  // Animations show the run, to its last state.
  const double step = options.every.value_or(0.1);
  const double end = run.EndTime() + 2e-6;
  if (options.frames) {
    WriteFrames(options, run, scenario, layout,
                Times("--frames", step, end, game::kMaxFrames, "frames"));
  }
  if (options.gif) {
    const auto times = Times("--gif", step, end, game::kMaxFrames, "frames");
    const engine::Vec2 size = game::PanelSize(layout);
    engine::GifWriter gif(*options.gif, static_cast<int>(size.x), static_cast<int>(size.y), step);
    Progress progress("gif", times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
      gif.Add(game::RenderFrame(scenario, run.StateAt(times[i]), layout));
      progress.Update(i + 1);
    }
    gif.Finish();
  }
}

int Verify(const ReplayOptions& options, const engine::Recording& recording,
           const game::ReplaySource& source) {
  if (!options.unlimitedWork) {
    if (const auto problem = game::RunWorkProblem(source.scenario, source.planner)) {
      throw engine::InputError(options.recording, 0, 0, *problem);
    }
  }
  Progress progress("verify", recording.RowCount());
  std::size_t states = 0;
  const game::Replayed again = game::Resimulate(
      source, [&](game::Simulation&, engine::Entity) { progress.Update(++states); });
  progress.Done();
  if (const auto mismatch = game::FirstMismatch(recording, source, again)) {
    std::cout << engine::Printable(options.recording) << ": " << mismatch->place << ": "
              << engine::Printable(mismatch->field) << " differs: recorded "
              << engine::Printable(mismatch->recorded) << ", replayed "
              << engine::Printable(mismatch->replayed) << "\n";
    return 1;
  }
  std::cout << engine::Printable(options.recording) << ": verified, " << recording.RowCount()
            << " states identical to a fresh run (" << source.planner << ", seed " << source.seed
            << ")\n";
  return 0;
}

}  // namespace

CLI::App* AddReplayCommand(CLI::App& app, ReplayOptions& options) {
  CLI::App* command = app.add_subcommand(
      "replay", "Check, export or show a recording made by `dbugsim run --record`.");
  command->add_option("RECORDING", options.recording, "Recording file")->required();
  command->add_flag("--verify", options.verify,
                    "Re-simulate from the embedded scenario, settings and seed and compare the "
                    "header, every tick bit for bit and the summary; exit 1 naming the first "
                    "difference");
  command->add_option("--csv", options.csv,
                      "Write the per-tick log as CSV with a header row (row k holds the command "
                      "that led to state k; - for standard output)");
  command->add_flag("--info", options.info, "Print the header and the summary");
  command->add_option("--frames", options.frames,
                      "Write one PNG per --every seconds (default 0.1) of the run into DIR");
  command->add_option("--sheet", options.sheet,
                      "Write one PNG of panels at t = 0, --every (default 1.5), ... in the "
                      "layout of the paper's Figures 2-4");
  command->add_option("--gif", options.gif,
                      "Write a looping GIF animation of the run, a frame per --every seconds "
                      "(default 0.1)");
  command->add_option("--mcap", options.mcap,
                      "Write the run as an MCAP file for Foxglove (topics /world, /tf, /lidar, "
                      "/planner in Foxglove's JSON schemas; log times from the simulation clock)");
  command->add_option("--every", options.every, "Seconds between pictures");
  command->add_flag("--partial", options.partial,
                    "Accept a recording cut off by a stopped run and use its complete blocks");
  command
      ->add_option("--view", options.view,
                   "The plane to draw as X0,Y0,X1,Y1 in metres (default: the robot's path, "
                   "start and goal, with the obstacles near them)")
      ->expected(4)
      ->delimiter(',')
      ->allow_extra_args(false);
  command->add_flag("--force", options.force,
                    "Let --frames write into a folder that is not empty (its earlier frames are "
                    "replaced; other files are left alone)");
  command->add_flag("--no-work-budget", options.unlimitedWork,
                    "Verify even when the recorded settings could take more than the work "
                    "budget (docs/testing.md, Limits)");
  command->footer(
      "Exit status: 0 on success, 1 if --verify finds a difference, 2 for a bad recording.\n");
  return command;
}

int Replay(const ReplayOptions& options) {
  if (!options.verify && !options.info && !options.csv && !options.frames && !options.sheet &&
      !options.gif && !options.mcap) {
    throw UsageError(
        "replay",
        "nothing to do; give --verify, --info, --csv, --frames, --sheet, --gif or --mcap");
  }
  CheckDistinctFiles({{"RECORDING", options.recording, false},
                      {"--csv", options.csv},
                      {"--frames", options.frames},
                      {"--sheet", options.sheet},
                      {"--gif", options.gif},
                      {"--mcap", options.mcap}});
  const engine::RecordingRead read = game::ReadRunRecording(options.recording);
  const engine::Recording& recording = read.recording;
  if (read.problem && !(read.truncated && options.partial)) {
    if (options.info && read.truncated) PrintInfo(recording);
    throw *read.problem;
  }
  if (read.problem) std::cerr << "warning: " << read.problem->what() << "\n";

  if (options.info) PrintInfo(recording);
  if (options.csv) WriteCsv(*options.csv, recording);
  if (!options.verify && !options.frames && !options.sheet && !options.gif && !options.mcap) {
    return 0;
  }
  game::LoadOptions load;
  load.unlimitedWork = options.unlimitedWork;
  const game::ReplaySource source = game::ReplaySourceOf(recording, options.recording, load);
  if (options.verify) {
    if (const int status = Verify(options, recording, source); status != 0) return status;
  }
  if (options.frames || options.sheet || options.gif) Draw(options, recording, source.scenario);
  if (options.mcap) game::WriteMcap(*options.mcap, recording, source.scenario, options.recording);
  return 0;
}

}  // namespace cli
