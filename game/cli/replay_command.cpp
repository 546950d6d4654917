// `dbugsim replay`: check, export and show a recording.
#include "replay_command.h"

#include <iostream>
#include <sstream>

#include "engine/file_output.h"
#include "engine/input_error.h"
#include "engine/recording.h"
#include "game/recorder.h"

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
  return 0;
}

}  // namespace cli
