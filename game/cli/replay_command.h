// `dbugsim replay`: check, export and show a recording.
#pragma once

#include <optional>
#include <string>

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
  std::optional<double> every;  ///< seconds between pictures
};

/// Runs the replay actions; returns the exit status (0 ok, 1 verify found a difference).
/// Throws engine::InputError / engine::OutputError for bad input or output.
int Replay(const ReplayOptions& options);

}  // namespace cli
