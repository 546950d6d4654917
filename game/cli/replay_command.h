// `dbugsim replay`: check, export and show a recording.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cli {

/// What `dbugsim replay` was asked to do.
struct ReplayOptions {
  std::string recording;
  bool verify = false;
  bool info = false;
  bool partial = false;  ///< accept a recording cut off by a stopped run
  std::optional<std::string> csv;
  std::optional<std::string> frames;
  std::optional<std::string> sheet;
  std::optional<std::string> gif;
  std::optional<std::string> mcap;
  std::optional<double> every;  ///< seconds between pictures
  std::vector<double> view;     ///< X0, Y0, X1, Y1 of the plane to draw, or empty
  bool force = false;           ///< --frames may replace the frames in a folder that has some
  bool unlimitedWork = false;   ///< --no-work-budget
};

/// Adds the `replay` command and its options to app.
CLI::App* AddReplayCommand(CLI::App& app, ReplayOptions& options);

/// Runs the replay actions; returns the exit status (0 ok, 1 verify found a difference).
/// Throws engine::InputError / engine::OutputError for bad input or output.
int Replay(const ReplayOptions& options);

}  // namespace cli
