// dbugsim: the headless command line. User errors end here as one line and exit status 2.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include "benchmark_command.h"
#include "engine/file_output.h"
#include "engine/input_error.h"
#include "engine/printable.h"
#include "experiment_command.h"
#include "game/core/previous_implementation.h"
#include "generate_command.h"
#include "replay_command.h"
#include "run_command.h"
#include "settings_command.h"
#include "usage_error.h"

namespace {

using cli::UsageError;

constexpr int kUserError = 2;

// The editor links SDL and Dear ImGui; it is its own binary beside this one, so the headless
// CLI links neither.
int Edit(const std::vector<std::string>& arguments) {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path editor =
      (error ? std::filesystem::path(".") : self.parent_path()) / "dbugsim-editor";
  std::vector<char*> argv{const_cast<char*>("dbugsim-editor")};
  for (const auto& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  ::execv(editor.c_str(), argv.data());
  throw UsageError("edit", "cannot run " + editor.string() + ": " + std::strerror(errno));
}

// CLI11's message for a parse error as one line in the form `--option: problem`.
std::string UsageLine(const CLI::ParseError& error) {
  std::string message = error.what();
  for (char& c : message) {
    if (c == '\n') c = ' ';
  }
  static const std::regex required(R"(^(\S+) is required$)");
  static const std::regex converted(R"(^Could not convert: (\S+) = (.*)$)");
  static const std::regex unexpected(
      R"(^The following arguments? (?:was|were) not expected: (.*)$)");
  std::smatch match;
  if (message == "A subcommand is required") {
    return "a command is required: run, experiment, benchmark, merge, generate, replay, settings "
           "or edit "
           "(see "
           "dbugsim --help)";
  }
  if (std::regex_match(message, match, required)) return match[1].str() + ": is required";
  if (std::regex_match(message, match, converted)) {
    return match[1].str() + ": cannot read '" + match[2].str() + "' as a number";
  }
  if (std::regex_match(message, match, unexpected)) {
    const std::string what = match[1].str();
    return what.starts_with("-") ? what + ": unknown option (see --help)"
                                 : "unexpected argument '" + what + "' (see --help)";
  }
  return message;
}

}  // namespace

int main(int argc, char** argv) {
  // A file size limit (or a full quota) then makes write() fail, which we report, instead of
  // killing the process halfway through a file.
  std::signal(SIGXFSZ, SIG_IGN);
  // Ctrl-C removes the temporaries of files being written (a recording keeps its .partial).
  engine::InstallInterruptCleanup();
  CLI::App app{"dbugsim " DBUGSIM_VERSION
               ": a 2D simulator of differential drive robots among moving obstacles, "
               "reference implementation of the D-Bug0 planner."};
  app.require_subcommand(1);
  app.add_flag_callback(
      "--previous-implementation", [] { game::UsePreviousImplementation(true); },
      "Run the hot paths as they were before they were made fast (D-Bug0: one whole scalar "
      "rollout per candidate, no SIMD lanes; DWA and MPPI: every distance to a map exact): the "
      "same results, slower; for measuring against (before the command: "
      "dbugsim --previous-implementation run ...)");
  app.footer("Exit status: 0 on success, 2 for bad input or usage.\n");

  cli::RunOptions run;
  CLI::App* runCommand = cli::AddRunCommand(app, run);
  cli::ExperimentOptions experiment;
  CLI::App* experimentCommand = cli::AddExperimentCommand(app, experiment);
  cli::BenchmarkOptions benchmark;
  CLI::App* benchmarkCommand = cli::AddBenchmarkCommand(app, benchmark);
  cli::MergeOptions merge;
  CLI::App* mergeCommand = cli::AddMergeCommand(app, merge);
  cli::ReplayOptions replay;
  CLI::App* replayCommand = cli::AddReplayCommand(app, replay);
  cli::GenerateOptions generate;
  CLI::App* generateCommand = cli::AddGenerateCommand(app, generate);
  CLI::App* settingsCommand = cli::AddSettingsCommand(app);
  CLI::App* editCommand = app.add_subcommand(
      "edit",
      "Open the interactive editor: dbugsim edit [SCENARIO] [--script FILE --screenshot "
      "OUT.png] (see dbugsim edit --help)");
  editCommand->prefix_command();  // everything after `edit` belongs to the editor
  editCommand->set_help_flag();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error);  // --help
    std::cerr << "dbugsim: " << engine::Printable(UsageLine(error)) << "\n";
    return kUserError;
  }

  try {
    if (*runCommand) return cli::Run(run);
    if (*experimentCommand) return cli::Experiment(experiment);
    if (*editCommand) return Edit(editCommand->remaining());
    if (*replayCommand) return cli::Replay(replay);
    if (*generateCommand) return cli::Generate(generate);
    if (*benchmarkCommand) return cli::Benchmark(benchmark);
    if (*mergeCommand) return cli::Merge(merge);
    if (*settingsCommand) return cli::Settings();
  } catch (const engine::InputError& error) {
    std::cerr << error.what() << "\n";
  } catch (const engine::OutputError& error) {
    std::cerr << engine::Printable(error.what()) << "\n";
  } catch (const UsageError& error) {
    std::cerr << "dbugsim: " << engine::Printable(error.what()) << "\n";
  } catch (const std::bad_alloc&) {
    std::cerr << "dbugsim: out of memory\n";
  } catch (const std::exception& error) {
    // Drawing (SDL) and anything else that fails at run time: one line, never an abort.
    std::cerr << "dbugsim: " << engine::Printable(error.what()) << "\n";
  }
  return kUserError;
}
