// `dbugsim generate FAMILY --count N --seed S --out DIR [--set KEY=VALUE ...]`.
#include "generate_command.h"

#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "engine/decimal.h"
#include "engine/file_output.h"
#include "game/generators/generator.h"
#include "game/scenario/scenario.h"
#include "overrides.h"
#include "progress.h"
#include "usage_error.h"

namespace cli {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxScenes = 100000;

std::string FamilyHelp() {
  std::string help;
  for (const std::string& name : game::GeneratorNames()) {
    const game::GeneratorDescriptor& family = game::GeneratorOf(name);
    help += "  " + name + ": " + family.summary + "\n";
    for (const game::SettingSpec& spec : family.parameters) {
      help += "    " + spec.key + " (default " + game::FormatSetting(spec, spec.defaultValue) +
              "): " + spec.help + "\n";
    }
  }
  return help;
}

}  // namespace

CLI::App* AddGenerateCommand(CLI::App& app, GenerateOptions& options) {
  CLI::App* command = app.add_subcommand(
      "generate", "Write N seeded scenes of a family as standalone scenario files");
  command->add_option("FAMILY", options.family, "Scene family (see below)")
      ->required()
      ->check(CLI::IsMember(game::GeneratorNames()));
  command->add_option("--count", options.count, "How many scenes, 1 to 100000")->required();
  command->add_option("--seed", options.seed,
                      "Seed of the batch, 0 to 2^64 - 1 (default 1); scene i is drawn from its "
                      "own engine, so it does not depend on --count");
  command
      ->add_option("--out", options.out,
                   "Folder to write FAMILY-0001.yaml, ... into (created if missing; files "
                   "already there are never replaced)")
      ->required();
  command->add_option("--set", options.sets, "A family parameter, KEY=VALUE (see below)");
  command->add_flag("--no-work-budget", options.unlimitedWork,
                    "Generate even when the scenes could take more than the work budget");
  command->footer("Families and their parameters:\n" + FamilyHelp() +
                  "Exit status: 0 on success, 2 for bad input.\n");
  return command;
}

int Generate(const GenerateOptions& options) {
  if (options.count < 1 || options.count > kMaxScenes) {
    throw UsageError("--count", "must be between 1 and " + std::to_string(kMaxScenes) + ", got " +
                                    std::to_string(options.count));
  }
  const game::GeneratorDescriptor& family = game::GeneratorOf(options.family);
  if (!family.seeded && options.seed) {
    throw UsageError("--seed", family.name +
                                   "'s scenes are drawn from seeds of their own, so --seed "
                                   "does not apply (see its parameters)");
  }
  const std::uint64_t seed = ParseSeed("--seed", options.seed.value_or("1"));
  game::ParameterValues parameters(family.parameters);
  for (const std::string& set : options.sets) {
    const auto equals = set.find('=');
    if (equals == std::string::npos) {
      throw UsageError("--set", "expected KEY=VALUE, got '" + set + "'");
    }
    if (auto problem = parameters.Set(set.substr(0, equals), set.substr(equals + 1))) {
      throw UsageError("--set", *problem);
    }
  }
  if (family.work && !options.unlimitedWork) {
    const double work = options.count * family.work(parameters);
    if (work > game::kMaxGenerateWork) {
      throw UsageError("--count",
                       std::to_string(options.count) + " " + family.name +
                           " scenes with these parameters could take " +
                           engine::ShortestDecimal(work) + " steps, over the budget of " +
                           engine::ShortestDecimal(game::kMaxGenerateWork) +
                           "; ask for fewer or smaller scenes, or pass --no-work-budget");
    }
  }
  // Names padded to the count's digits (at least 4), so that they sort in order.
  const int digits = std::max(4, static_cast<int>(std::to_string(options.count).size()));
  const auto name = [&](int i) {
    std::string number = std::to_string(i + 1);
    return family.name + "-" + std::string(digits - number.size(), '0') + number + ".yaml";
  };
  const fs::path out(options.out);
  if (options.out.empty()) throw UsageError("--out", "must name a folder");
  if (fs::exists(out) && !fs::is_directory(out)) {
    throw UsageError("--out", options.out + " is not a folder");
  }
  for (int i = 0; i < options.count; ++i) {
    if (fs::exists(fs::symlink_status(out / name(i)))) {
      throw UsageError("--out", (out / name(i)).string() +
                                    " exists already; generate into another folder, or remove it");
    }
  }
  // Every scene made and checked before anything is written.
  std::vector<std::string> texts;
  {
    Progress progress("generate", static_cast<std::size_t>(options.count), "scenes");
    for (int i = 0; i < options.count; ++i) {
      try {
        texts.push_back(game::GenerateScene(family, parameters, seed, i, options.count,
                                            (out / name(i)).string()));
      } catch (const game::GeneratorError& problem) {
        throw UsageError("--set", problem.what());
      }
      progress.Update(static_cast<std::size_t>(i) + 1);
    }
  }
  engine::CreateFolder(out);
  engine::OutputBatch batch;
  for (int i = 0; i < options.count; ++i)
    batch.Add(out / name(i), texts[static_cast<std::size_t>(i)]);
  batch.Commit();
  std::cout << "wrote " << options.count << " " << family.name << " scenes to " << out.string();
  if (family.seeded) std::cout << " (seed " << seed << ")";
  std::cout << "\n";
  return 0;
}

}  // namespace cli
