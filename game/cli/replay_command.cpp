// `dbugsim replay`: check, export and show a recording.
#include "replay_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "engine/canvas.h"
#include "engine/file_output.h"
#include "engine/input_error.h"
#include "engine/recording.h"
#include "game/recorder.h"
#include "game/scene_view.h"

namespace cli {

namespace {

std::string Csv(const engine::Recording& recording) {
  std::ostringstream out;
  const auto& fields = recording.header.fields;
  for (std::size_t f = 0; f < fields.size(); ++f) out << (f ? "," : "") << fields[f].name;
  out << "\n";
  for (std::size_t row = 0; row < recording.RowCount(); ++row) {
    const auto values = recording.Row(row);
    for (std::size_t f = 0; f < fields.size(); ++f) {
      out << (f ? "," : "") << game::FormatValue(fields[f], values[f]);
    }
    out << "\n";
  }
  return out.str();
}

void PrintInfo(const engine::Recording& recording) {
  std::cout << "format version  " << recording.version << "\n";
  for (const auto& [key, value] : recording.header.metadata) {
    if (key == "scenario_text") continue;
    std::cout << key << " = " << value << "\n";
  }
  std::cout << "fields          " << recording.header.fields.size() << "\n";
  std::cout << "states          " << recording.RowCount() << "\n";
  if (recording.summary) {
    std::cout << "summary:\n";
    for (const auto& [key, value] : *recording.summary)
      std::cout << "  " << key << " = " << value << "\n";
  } else {
    std::cout << "summary:        none (the recording is incomplete)\n";
  }
  if (const auto text = engine::Lookup(recording.header.metadata, "scenario_text")) {
    std::cout << "scenario_text:\n";
    std::istringstream lines(*text);
    for (std::string line; std::getline(lines, line);) std::cout << "  | " << line << "\n";
  }
}

std::string Title(const engine::Recording& recording, const game::Scenario& scenario) {
  const auto planner = engine::Lookup(recording.header.metadata, "planner").value_or("?");
  const auto seed = engine::Lookup(recording.header.metadata, "seed").value_or("?");
  return scenario.name + ": " + planner + (planner == "dbug0" ? " (seed " + seed + ")" : "");
}

void Draw(const ReplayOptions& options, const engine::Recording& recording) {
  namespace fs = std::filesystem;
  const game::Scenario scenario = game::ReplaySourceOf(recording, options.recording).scenario;
  if (options.every && !(*options.every > 0.0 && std::isfinite(*options.every))) {
    throw engine::InputError("--every", 0, 0, "must be a positive number of seconds");
  }
  const double animationStep = options.every.value_or(0.1);
  if (options.sheet) {
    engine::WritePng(*options.sheet,
                     game::RenderSheet(recording, scenario, options.every.value_or(1.5),
                                       Title(recording, scenario), options.recording));
  }
  if (options.frames) {
    std::error_code error;
    fs::create_directories(*options.frames, error);
    if (error || !fs::is_directory(*options.frames)) {
      throw engine::OutputError(*options.frames + ": cannot create output folder");
    }
    const auto times = game::SampleTimes(animationStep, scenario.duration);
    for (std::size_t i = 0; i < times.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05zu.png", i);
      engine::WritePng(fs::path(*options.frames) / name,
                       game::RenderFrame(scenario, game::StateAt(recording, scenario, times[i],
                                                                 options.recording)));
    }
  }
  if (options.gif) {
    std::vector<engine::Image> frames;
    for (const double t : game::SampleTimes(animationStep, scenario.duration)) {
      frames.push_back(
          game::RenderFrame(scenario, game::StateAt(recording, scenario, t, options.recording)));
    }
    engine::WriteGif(*options.gif, frames, animationStep);
  }
}

}  // namespace

int Replay(const ReplayOptions& options) {
  const engine::RecordingRead read = engine::ReadRecording(options.recording);
  const engine::Recording& recording = read.recording;
  if (read.problem && !(read.truncated && options.partial)) {
    if (options.info && read.truncated) PrintInfo(recording);
    throw *read.problem;
  }
  if (read.problem) std::cerr << "warning: " << read.problem->what() << "\n";

  if (options.info) PrintInfo(recording);
  if (options.csv) engine::WriteFileAtomically(*options.csv, Csv(recording));
  if (options.verify) {
    const game::ReplaySource source = game::ReplaySourceOf(recording, options.recording);
    if (const auto mismatch = game::FirstMismatch(recording, game::Resimulate(source))) {
      std::cout << options.recording << ": tick " << mismatch->row << ": " << mismatch->field
                << " differs: recorded " << mismatch->recorded << ", replayed "
                << mismatch->replayed << "\n";
      return 1;
    }
    std::cout << options.recording << ": verified, " << recording.RowCount()
              << " states identical to a fresh run (" << source.planner << ", seed " << source.seed
              << ")\n";
  }
  if (options.frames || options.sheet || options.gif) Draw(options, recording);
  return 0;
}

}  // namespace cli
